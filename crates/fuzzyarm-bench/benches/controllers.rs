//! 10 s of `paper-friction` at dt = 1e-4 s (100 000 RK4 steps) for each controller, as the
//! issue's targets are stated: proposed under 20 ms (500x real time), the 625-rule conventional
//! observer under 65 ms (150x). `cargo bench -p fuzzyarm-bench`; medians in docs/performance.md.

#![allow(
    clippy::unwrap_used,
    reason = "a benchmark whose setup fails must stop"
)]

use criterion::{Criterion, criterion_group, criterion_main};
use fuzzyarm_core::control::ControllerKind;
use fuzzyarm_core::control::observer::BasisEvaluation;
use fuzzyarm_core::sim::{SimulationOptions, run_with};
use std::hint::black_box;
use std::time::Duration;

fn ten_seconds(c: &mut Criterion) {
    let config = fuzzyarm_core::presets::load("paper-friction").unwrap();
    let mut group = c.benchmark_group("paper-friction 10 s");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(4))
        .warm_up_time(Duration::from_secs(1));
    for kind in ControllerKind::ALL {
        group.bench_function(kind.name(), |b| {
            b.iter(|| {
                let run = run_with(black_box(&config), kind, SimulationOptions::default()).unwrap();
                assert!(run.divergence.is_none());
                black_box(run.metrics.max_abs_e[0])
            })
        });
    }
    // The plain formula (exp per membership function, full normalising sum), for the ratio.
    for kind in [ControllerKind::Proposed, ControllerKind::Conventional] {
        group.bench_function(format!("{}-plain-basis", kind.name()), |b| {
            let options = SimulationOptions {
                basis: BasisEvaluation::Reference,
                ..Default::default()
            };
            b.iter(|| {
                black_box(
                    run_with(black_box(&config), kind, options)
                        .unwrap()
                        .metrics
                        .max_abs_e[0],
                )
            })
        });
    }
    group.finish();
}

criterion_group!(benches, ten_seconds);
criterion_main!(benches);
