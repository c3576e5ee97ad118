//! 10 s of `paper-friction` at dt = 1e-4 s (100 000 RK4 steps) for each controller (and the L2
//! template as a script), as the
//! issue's targets are stated: proposed under 20 ms (500x real time), the 625-rule conventional
//! observer under 65 ms (150x); 10 s of `ur5` and `panda` at dt = 1e-3 s (10 000 steps) for each
//! controller they run; and one evaluation of the spatial algorithms (forward dynamics by CRBA
//! and LDL' against ABA, RNEA, the Coriolis matrix); and batch runs against the hand-written
//! loops of `fuzzyarm_bench::reference`. `cargo bench -p fuzzyarm-bench`; medians in
//! docs/performance.md.

#![allow(
    clippy::unwrap_used,
    reason = "a benchmark whose setup fails must stop"
)]

use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion, criterion_group, criterion_main};
use fuzzyarm_core::config::Config;
use fuzzyarm_core::control::ControllerKind;
use fuzzyarm_core::control::observer::BasisEvaluation;
use fuzzyarm_core::sim::{SimulationOptions, run_with};
use std::hint::black_box;
use std::time::Duration;

/// A group of whole runs: ten samples in 4 s, after a second's warm-up.
fn runs_group(c: &mut Criterion, name: String) -> BenchmarkGroup<'_, WallTime> {
    let mut group = c.benchmark_group(name);
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(4))
        .warm_up_time(Duration::from_secs(1));
    group
}

/// A run of `kind` on `config`, named after the law; it must not diverge.
fn bench_run(group: &mut BenchmarkGroup<'_, WallTime>, config: &Config, kind: ControllerKind) {
    group.bench_function(kind.name(), |b| {
        b.iter(|| {
            let run = run_with(black_box(config), kind, SimulationOptions::default()).unwrap();
            assert!(run.divergence.is_none());
            black_box(run.metrics.max_abs_e[0])
        })
    });
}

fn ten_seconds(c: &mut Criterion) {
    let config = fuzzyarm_core::presets::load("paper-friction").unwrap();
    let mut group = runs_group(c, "paper-friction 10 s".into());
    for kind in ControllerKind::ALL {
        bench_run(&mut group, &config, kind);
    }
    // The L2 law as a script (its template), against the compiled `l2` above.
    let mut scripted = config.clone();
    scripted.control.script = Some(fuzzyarm_core::control::ScriptedLawParameters {
        source: fuzzyarm_core::control::templates::template("l2")
            .unwrap()
            .source
            .to_string(),
        observer: false,
    });
    bench_run(&mut group, &scripted, ControllerKind::Script);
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

fn robots_ten_seconds(c: &mut Criterion) {
    for preset in ["ur5", "panda"] {
        let config = fuzzyarm_core::presets::load(preset).unwrap();
        let mut group = runs_group(c, format!("{preset} 10 s"));
        for &kind in &config.controllers {
            bench_run(&mut group, &config, kind);
        }
        group.finish();
    }
}

fn spatial_algorithms(c: &mut Criterion) {
    use fuzzyarm_core::linalg::vector_from_slice;
    use fuzzyarm_core::model::arm::{ArmData, ArmModel};
    use fuzzyarm_core::model::spatial;
    for preset in ["ur5", "panda"] {
        let config = fuzzyarm_core::presets::load(preset).unwrap();
        let ArmModel::Spatial(chain) = config.arm.model().unwrap() else {
            unreachable!("a URDF preset")
        };
        let n = chain.dof();
        let model = ArmModel::Spatial(chain.clone());
        let ArmData::Spatial(mut data) = ArmData::new(&model) else {
            unreachable!()
        };
        let q = vector_from_slice(&[0.3, -1.1, 0.9, -1.4, 0.5, 1.2, 0.7][..n]);
        let dq = vector_from_slice(&[0.4, -0.3, 0.8, 0.2, -0.6, 0.5, 0.1][..n]);
        let tau = vector_from_slice(&[5.0, -20.0, 8.0, 1.0, -0.5, 0.3, 0.2][..n]);
        let mut group = c.benchmark_group(format!("{preset} dynamics"));
        group
            .sample_size(30)
            .measurement_time(Duration::from_secs(2))
            .warm_up_time(Duration::from_millis(500));
        group.bench_function("forward dynamics, CRBA + LDL'", |b| {
            b.iter(|| {
                spatial::forward_dynamics(&chain, &mut data, black_box(&q), &dq, &tau).unwrap();
                black_box(data.terms.acceleration[0])
            })
        });
        group.bench_function("forward dynamics, ABA", |b| {
            b.iter(|| {
                spatial::aba(&chain, &mut data, black_box(&q), &dq, &tau).unwrap();
                black_box(data.terms.acceleration[0])
            })
        });
        group.bench_function("RNEA", |b| {
            b.iter(|| {
                spatial::rnea(&chain, &mut data, black_box(&q), &dq, &tau);
                black_box(data.tau[0])
            })
        });
        group.bench_function(
            "kinematics + M + C + G (the computed torque's terms)",
            |b| {
                b.iter(|| {
                    spatial::forward_kinematics(&chain, &mut data, black_box(&q));
                    spatial::crba(&chain, &mut data);
                    spatial::coriolis_matrix(&chain, &mut data, &dq);
                    black_box(data.terms.coriolis[0][0])
                })
            },
        );
        group.finish();
    }
}

/// `ur5-circle`'s path: resolving it (the inverse kinematics at every knot of a period, once
/// per run), and a step's reference read from the spline against `ur5`'s six sines.
fn tool_path(c: &mut Criterion) {
    use fuzzyarm_core::linalg::vector_from_slice;
    use fuzzyarm_core::trajectory::{JointReference, Plan, resolve};
    let circle = fuzzyarm_core::presets::load("ur5-circle").unwrap();
    let sines = fuzzyarm_core::presets::load("ur5").unwrap();
    let model = circle.arm.model().unwrap();
    let initial = vector_from_slice(&circle.initial.q);
    let mut group = c.benchmark_group("ur5-circle reference");
    group
        .sample_size(20)
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_millis(500));
    // Uncached: Plan::new keeps the last few paths it resolved.
    let path = circle.path.as_ref().unwrap();
    group.bench_function("resolve the path (inverse kinematics at every knot)", |b| {
        b.iter(|| black_box(resolve::resolve(&model, black_box(path), &initial)))
    });
    for (name, plan) in [
        (
            "a step's reference, the path's spline",
            Plan::new(&model, &Default::default(), circle.path.as_ref(), &initial).unwrap(),
        ),
        (
            "a step's reference, six sines",
            Plan::new(&model, &sines.trajectory, None, &initial).unwrap(),
        ),
    ] {
        let mut out = JointReference::default();
        let mut phases = Default::default();
        let mut t = 0.0;
        group.bench_function(name, |b| {
            b.iter(|| {
                t += 1e-3;
                plan.evaluate_n::<6>(black_box(t), &mut phases, &mut out)
                    .unwrap();
                black_box(out.acceleration[0])
            })
        });
    }
    group.finish();
}

/// A batch run (the metrics only) against the hand-written loop of the same algorithm, 10 s of
/// `paper-friction`: what the core costs beyond the algorithm.
fn batch_against_hand_loops(c: &mut Criterion) {
    use fuzzyarm_bench::reference;
    use fuzzyarm_core::sim::run_metrics;
    let config = fuzzyarm_core::presets::load("paper-friction").unwrap();
    let mut group = runs_group(c, "paper-friction 10 s, batch and hand loop".into());
    for kind in [
        ControllerKind::L2,
        ControllerKind::Proposed,
        ControllerKind::Conventional,
    ] {
        group.bench_function(format!("{}-batch", kind.name()), |b| {
            b.iter(|| {
                black_box(
                    run_metrics(black_box(&config), kind)
                        .unwrap()
                        .metrics
                        .max_abs_e[0],
                )
            })
        });
    }
    group.bench_function("l2-hand", |b| {
        b.iter(|| black_box(reference::l2(black_box(&config)).unwrap().q[0]))
    });
    group.bench_function("proposed-hand", |b| {
        b.iter(|| black_box(reference::proposed::<5>(black_box(&config)).unwrap().q[0]))
    });
    group.bench_function("conventional-hand", |b| {
        b.iter(|| black_box(reference::conventional::<5>(black_box(&config)).unwrap().q[0]))
    });
    group.finish();
}

criterion_group!(
    benches,
    ten_seconds,
    batch_against_hand_loops,
    robots_ten_seconds,
    spatial_algorithms,
    tool_path
);
criterion_main!(benches);
