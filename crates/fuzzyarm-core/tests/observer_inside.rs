//! Looking into the observer: a joint's activations at its last inputs sum to 1, and with the
//! weights they give the estimate the controller applied (Eq. 11), up to the one update made
//! after it; a scrubbed time's controller is its snapshot's.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::control::ControllerKind;
use fuzzyarm_core::presets;
use fuzzyarm_core::session::{SNAPSHOT_SECONDS, Session};
use fuzzyarm_core::sim::{JointSignal, Signal, Simulation};

#[test]
fn activations_and_weights_give_the_applied_estimate() {
    let config = presets::load("paper-friction").unwrap();
    let mut simulation = Simulation::new(&config, ControllerKind::Proposed).unwrap();
    // Every step is a control instant (control period dt), and a step's sample is recorded at
    // its start, after the controller computed: one step past a recorded one, the last sample
    // holds the last computation.
    let record_every = config.simulation.steps_per_record() as u64;
    simulation.step(2_000 * record_every + 1).unwrap();
    let observer = simulation.controller().observer().unwrap();
    let (beta, period) = (observer.beta(), config.simulation.control_period());
    for joint in 0..config.dof() {
        let phi = observer.joint_activations(joint).unwrap();
        assert_eq!(phi.len(), 25);
        assert!((phi.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        let split: f64 = observer
            .joint_weights(joint)
            .iter()
            .zip(&phi)
            .map(|(w, p)| w * p)
            .sum();
        let applied = simulation
            .recorder()
            .last(Signal::Joint(JointSignal::Estimate, joint))
            .unwrap();
        // After computing, the weights made one explicit step of Eq. 13, w' = -beta s phi:
        // the sum moved by -period beta s sum phi_k^2 (s, an input, is the last one's).
        let s = observer.last_inputs(joint)[1];
        let moved = -period * beta * s * phi.iter().map(|p| p * p).sum::<f64>();
        assert!(
            (split - applied - moved).abs() <= 1e-12 * (1.0 + applied.abs()),
            "joint {joint}: split {split}, applied {applied}, moved {moved}"
        );
        // The weights have learned something by now.
        assert!(split.abs() > 0.1, "joint {joint}: {split}");
    }
    let conventional = Simulation::new(&config, ControllerKind::Conventional).unwrap();
    assert!(
        conventional
            .controller()
            .observer()
            .unwrap()
            .joint_activations(0)
            .is_none()
    );
}

#[test]
fn a_scrubbed_time_shows_its_snapshot_s_weights() {
    let config = presets::load("paper-friction").unwrap();
    let mut session = Session::new(config).unwrap();
    session.step_for(10_000, f64::INFINITY);
    let run = session
        .runs()
        .iter()
        .find(|r| r.kind == ControllerKind::Proposed)
        .unwrap();
    let (at, controller) = run.controller_at(0.6).unwrap();
    assert!(at <= 0.6 && 0.6 - at < SNAPSHOT_SECONDS + 1e-9, "{at}");
    let then = controller.observer().unwrap().weight_norm();
    let now = run
        .simulation
        .controller()
        .observer()
        .unwrap()
        .weight_norm();
    assert!(then > 0.0 && then != now, "{then} {now}");
    assert_eq!(run.controller_at(0.0).unwrap().0, 0.0);
    assert_eq!(
        run.controller_at(0.0)
            .unwrap()
            .1
            .observer()
            .unwrap()
            .weight_norm(),
        0.0
    );
}

/// 1/2 s'M0 s is the controller's view of the tracking energy: the true plant's 1/2 s'M s
/// when the model is exact, and scaled with the mismatch when the plant's links are heavier
/// (M = mass_scale M0 for this arm, whose inertias scale with its masses).
#[test]
fn the_nominal_tracking_energy_is_the_true_one_without_mismatch() {
    use fuzzyarm_core::sim::ScalarSignal;
    let energies = |config: &fuzzyarm_core::Config| {
        let mut simulation = Simulation::new(config, ControllerKind::Proposed).unwrap();
        simulation.step(5_000).unwrap();
        let recorder = simulation.recorder();
        let last = |signal| recorder.last(Signal::Scalar(signal)).unwrap();
        (
            last(ScalarSignal::TrackingEnergy),
            last(ScalarSignal::NominalTrackingEnergy),
        )
    };
    let exact = presets::load("paper-friction").unwrap();
    let (true_energy, nominal) = energies(&exact);
    assert!(true_energy > 0.0);
    assert!(
        (nominal - true_energy).abs() <= 1e-12 * true_energy,
        "{nominal} vs {true_energy}"
    );
    let heavier = exact.with_override("plant.mass_scale=1.5").unwrap();
    let (true_energy, nominal) = energies(&heavier);
    assert!(
        (true_energy / nominal - 1.5).abs() < 1e-9,
        "{true_energy} / {nominal}"
    );
}
