//! The laws on the shipped URDF arms: they track, within what the law guarantees.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::control::{ControllerKind, SlidingWeighting};
use fuzzyarm_core::sim::{self, JointSignal, Signal};

/// On `ur5` (its true plant is its nominal model plus Coulomb friction), Eq. 12 weighted by
/// inertia gives `M s' + C s = -(k / mu) M s - (d - d_hat)` with `mu = lambda_min(M)`. With
/// `V = 1/2 s' M s`, `V' = -(2 k / mu) V - s' (d - d_hat)` (C's skew part drops out), so once
/// the transient of rate `k / mu` has passed, `|s| <= max |d - d_hat| / k`, and from
/// `e' = -c e + s`, `|e| <= max |s| / c` after a transient of rate `c`. By 2 s both have decayed
/// by e^-200 at least. The law is sampled at 1 kHz with `Ts k / mu = 0.4`; a zero-order hold of
/// that size delays the feedback by half a period, which at most doubles the ultimate bound
/// (a factor `1 / (1 - Ts k / mu)` = 1.7). So the test asserts
/// `max_{t > 2 s} |e(t)| <= 2 max_t |d - d_hat| / (k c)`, with `d - d_hat` as recorded.
#[test]
fn eq_12_tracks_ur5_within_its_bound_with_friction() {
    let config = fuzzyarm_core::presets::load("ur5").unwrap();
    assert_eq!(config.control.l2.weighting, SlidingWeighting::Inertia);
    assert!(config.plant.friction.coulomb > 0.0);
    let n = config.dof();
    let (k, c) = (config.control.l2.sliding_gain(), config.control.c);
    for kind in [ControllerKind::L2, ControllerKind::Proposed] {
        let run = sim::run(&config, kind).unwrap();
        assert!(run.divergence.is_none(), "{kind}: {:?}", run.divergence);
        let recorder = &run.recorder;
        let value = |signal, j, i| recorder.value(Signal::Joint(signal, j), i);
        let mut worst_mismatch: f64 = 0.0;
        let mut worst_error: f64 = 0.0;
        for i in 0..recorder.len() {
            let norm = |f: &dyn Fn(usize) -> f64| (0..n).map(|j| f(j).powi(2)).sum::<f64>().sqrt();
            worst_mismatch = worst_mismatch.max(norm(&|j| {
                value(JointSignal::Disturbance, j, i) - value(JointSignal::Estimate, j, i)
            }));
            if recorder.value(Signal::Time, i) > 2.0 {
                worst_error = worst_error.max(norm(&|j| value(JointSignal::Error, j, i)));
            }
        }
        let bound = 2.0 * worst_mismatch / (k * c);
        assert!(
            worst_error > 0.0 && worst_error <= bound,
            "{kind}: max |e| after 2 s = {worst_error:.3e} rad, bound {bound:.3e} (max |d - d_hat| = {worst_mismatch:.3} N m, k = {k:.3}, c = {c})"
        );
    }
}

/// Every controller a preset lists runs its 10 s without diverging, on both robots.
#[test]
fn every_listed_controller_runs_on_the_shipped_robots() {
    for preset in ["ur5", "panda"] {
        let config = fuzzyarm_core::presets::load(preset).unwrap();
        assert!(!config.controllers.contains(&ControllerKind::Conventional));
        for &kind in &config.controllers {
            let run = sim::run(&config, kind).unwrap();
            assert!(
                run.divergence.is_none(),
                "{preset} {kind}: {:?}",
                run.divergence
            );
            assert!(
                run.stability.warning.is_none(),
                "{preset} {kind}: {:?}",
                run.stability.warning
            );
        }
        // The conventional observer is refused with its rule count.
        let mut with_conventional = config.clone();
        with_conventional
            .controllers
            .push(ControllerKind::Conventional);
        let message = with_conventional.validate().unwrap_err().to_string();
        assert!(message.contains("m^(2n) = 5^"), "{message}");
    }
}
