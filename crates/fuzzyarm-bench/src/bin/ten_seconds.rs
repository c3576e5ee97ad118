//! 10 s of `paper-friction` per controller, the median of 7 runs, one line per controller:
//! `<controller> <median ms>`. Controller names as arguments run only those (for `perf`);
//! `--batch` times batch runs (`sim::run_metrics`: the metrics only) instead of full ones,
//! `--hand` the hand-written loops of `fuzzyarm_bench::reference` (l2, proposed and
//! conventional).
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
    let mut chosen: Vec<String> = std::env::args().skip(1).collect();
    let batch = chosen.iter().any(|a| a == "--batch");
    let hand = chosen.iter().any(|a| a == "--hand");
    chosen.retain(|a| a != "--batch" && a != "--hand");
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
            let run = match (hand, batch) {
                (true, _) => match hand_loop(&config, kind) {
                    Some(Ok(result)) => Ok(std::hint::black_box(result).q[0].is_nan().then(|| {
                        fuzzyarm_core::sim::Divergence {
                            time: f64::NAN,
                            reason: "the hand loop's state is not finite".into(),
                            breach: None,
                        }
                    })),
                    Some(Err(error)) => {
                        eprintln!("error: {kind}: {error}");
                        return ExitCode::FAILURE;
                    }
                    None => break,
                },
                (false, true) => {
                    fuzzyarm_core::sim::run_metrics(&config, kind).map(|run| run.divergence)
                }
                (false, false) => fuzzyarm_core::sim::run(&config, kind).map(|run| run.divergence),
            };
            match run {
                Ok(None) => {}
                Ok(Some(divergence)) => {
                    eprintln!("error: {kind} diverged: {divergence}");
                    return ExitCode::FAILURE;
                }
                Err(error) => {
                    eprintln!("error: {kind}: {error}");
                    return ExitCode::FAILURE;
                }
            }
            times.push(started.elapsed().as_secs_f64() * 1000.0);
        }
        if times.is_empty() {
            continue;
        }
        times.sort_by(f64::total_cmp);
        println!("{} {:.1}", kind.name(), times[RUNS / 2]);
    }
    ExitCode::SUCCESS
}

/// The hand-written loop of `kind`, where there is one.
fn hand_loop(
    config: &fuzzyarm_core::config::Config,
    kind: ControllerKind,
) -> Option<Result<fuzzyarm_bench::reference::LoopResult, String>> {
    match kind {
        ControllerKind::L2 => Some(fuzzyarm_bench::reference::l2(config)),
        ControllerKind::Proposed => Some(fuzzyarm_bench::reference::proposed::<5>(config)),
        ControllerKind::Conventional => Some(fuzzyarm_bench::reference::conventional::<5>(config)),
        _ => None,
    }
}
