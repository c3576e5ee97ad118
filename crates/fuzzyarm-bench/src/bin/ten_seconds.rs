//! 10 s of `paper-friction` per controller, the median of 7 runs, one line per controller:
//! `<controller> <median ms>`. Controller names as arguments run only those (for `perf`).
//! `scripts/wasm-vs-native.sh` builds it natively and for
//! wasm32-wasip1 with the web build's profile, and prints the two side by side.

use fuzzyarm_core::control::ControllerKind;
use std::process::ExitCode;
use std::time::Instant;

const RUNS: usize = 7;

fn main() -> ExitCode {
    let config = match fuzzyarm_core::presets::load("paper-friction") {
        Ok(config) => config,
        Err(error) => {
            eprintln!("error: {error}");
            return ExitCode::FAILURE;
        }
    };
    let chosen: Vec<String> = std::env::args().skip(1).collect();
    if let Some(unknown) = chosen.iter().find(|name| {
        !ControllerKind::ALL
            .iter()
            .any(|k| k.name() == name.as_str())
    }) {
        eprintln!("error: unknown controller {unknown:?}");
        return ExitCode::FAILURE;
    }
    for kind in ControllerKind::ALL {
        if !chosen.is_empty() && !chosen.iter().any(|name| name == kind.name()) {
            continue;
        }
        let mut times = Vec::with_capacity(RUNS);
        for _ in 0..RUNS {
            let started = Instant::now();
            match fuzzyarm_core::sim::run(&config, kind) {
                Ok(output) if output.divergence.is_none() => {}
                Ok(output) => {
                    eprintln!("error: {kind} diverged: {:?}", output.divergence);
                    return ExitCode::FAILURE;
                }
                Err(error) => {
                    eprintln!("error: {kind}: {error}");
                    return ExitCode::FAILURE;
                }
            }
            times.push(started.elapsed().as_secs_f64() * 1000.0);
        }
        times.sort_by(f64::total_cmp);
        println!("{} {:.1}", kind.name(), times[RUNS / 2]);
    }
    ExitCode::SUCCESS
}
