//! Nothing but the benchmarks under `benches/`: `cargo bench -p fuzzyarm-bench`.
