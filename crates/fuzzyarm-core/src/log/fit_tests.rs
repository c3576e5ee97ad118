//! The residual and the friction fit against logs of known friction, from a pendulum simulated
//! here (not the lab's simulator), with a payload the nominal model does not know.

use super::*;
use crate::model::arm::{ArmModel, LinkParameters};
use crate::uncertainty::standard_normal;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::SeedableRng;

const GRAVITY: f64 = 9.81;
const LINK: LinkParameters = LinkParameters {
    mass: 4.0,
    length: 0.6,
    com: 0.3,
    inertia: 0.12,
};

/// The friction the test's pendulum has, N m and N m s/rad.
const COULOMB: f64 = 3.0;
const VISCOUS: f64 = 1.5;
const OFFSET: f64 = 0.4;

/// Encoder noise: a 17-bit absolute encoder's step (2 pi / 2^17 = 4.8e-5 rad), as on UR's and
/// Franka's joints; positions are logged rounded to it.
const ENCODER_STEP: f64 = std::f64::consts::TAU / 131_072.0;
/// Torque noise, N m: a drive's current-based estimate to about 1% of a 50 N m joint.
const TORQUE_NOISE: f64 = 0.5;

/// One revolute link in a vertical plane, angle from the horizontal, with a point payload at
/// its tip: `(J + m_p l^2) q'' + (m c + m_p l) g cos q + friction = tau`.
struct Pendulum {
    payload: f64,
}

impl Pendulum {
    fn acceleration(&self, q: f64, dq: f64, tau: f64) -> f64 {
        let inertia = LINK.inertia
            + LINK.mass * LINK.com * LINK.com
            + self.payload * LINK.length * LINK.length;
        let gravity = (LINK.mass * LINK.com + self.payload * LINK.length) * GRAVITY * q.cos();
        let friction = COULOMB * dq.signum() * (dq != 0.0) as u8 as f64 + VISCOUS * dq + OFFSET;
        (tau - gravity - friction) / inertia
    }

    /// 20 s at 1 kHz under the test's own PD law on a two-sine reference, integrated by RK4 at
    /// 10 kHz with the torque held over each millisecond. The log rounds positions to the
    /// encoder's step, takes velocities as the drive does (the difference of rounded positions)
    /// when `velocities`, and adds white noise to the torque.
    fn log(&self, velocities: bool, seed: u64) -> JointLog {
        let (rate, substeps, seconds) = (1000.0, 10, 20.0);
        let h = 1.0 / (rate * substeps as f64);
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let reference = |t: f64| {
            let (a, b) = (std::f64::consts::PI, 2.3);
            (
                0.8 * (a * t).sin() + 0.3 * (b * t + 0.5).sin(),
                0.8 * a * (a * t).cos() + 0.3 * b * (b * t + 0.5).cos(),
            )
        };
        let (mut q, mut dq) = (reference(0.0).0, reference(0.0).1);
        let (mut t_log, mut q_log, mut dq_log, mut tau_log) = (vec![], vec![], vec![], vec![]);
        let mut previous = (q / ENCODER_STEP).round() * ENCODER_STEP;
        for k in 0..(rate * seconds) as usize {
            let t = k as f64 / rate;
            let (qd, dqd) = reference(t);
            let tau = 400.0 * (qd - q) + 40.0 * (dqd - dq) + 11.8 * q.cos();
            let measured = (q / ENCODER_STEP).round() * ENCODER_STEP;
            t_log.push(t);
            q_log.push(measured);
            dq_log.push((measured - previous) * rate);
            tau_log.push(tau + TORQUE_NOISE * standard_normal(&mut rng));
            previous = measured;
            for _ in 0..substeps {
                let f = |q: f64, dq: f64| (dq, self.acceleration(q, dq, tau));
                let k1 = f(q, dq);
                let k2 = f(q + 0.5 * h * k1.0, dq + 0.5 * h * k1.1);
                let k3 = f(q + 0.5 * h * k2.0, dq + 0.5 * h * k2.1);
                let k4 = f(q + h * k3.0, dq + h * k3.1);
                q += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
                dq += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
            }
        }
        JointLog {
            format: LogFormat::Csv,
            joints: vec!["joint1".into()],
            t: t_log,
            q: vec![q_log],
            dq: velocities.then(|| vec![dq_log]),
            tau: vec![tau_log],
            ignored: vec![],
            columns: LogColumns {
                t: "t".into(),
                q: vec!["q1".into()],
                dq: velocities.then(|| vec!["dq1".into()]),
                tau: vec!["tau1".into()],
            },
        }
    }
}

fn nominal() -> ArmModel {
    ArmModel::planar(&[LINK], GRAVITY).unwrap()
}

#[test]
fn the_smoothing_keeps_a_sines_derivatives_to_its_stated_loss_and_delays_nothing() {
    let (f, h) = (2.0, 0.02);
    let w = std::f64::consts::TAU * f;
    // Over a continuous window a sine keeps 1 - (w h)^4 / 280 of its value, 1 - (w h)^2 / 10
    // of its first derivative and 1 - (w h)^2 / 14 of its second (smooth.rs); 41 samples at
    // 1 kHz reach half a step further each side, about (20.5 / 20)^2 = 1.05 times those losses.
    let wh2 = (w * h).powi(2);
    let losses = [wh2 * wh2 / 280.0, wh2 / 10.0, wh2 / 14.0].map(|loss| 1.05 * loss);
    let check = |t: &[f64], tolerance: f64| {
        let x: Vec<f64> = t.iter().map(|t| (w * t).sin()).collect();
        let s = smooth(t, &x, h);
        for k in 100..t.len() - 100 {
            let (sin, cos) = (w * t[k]).sin_cos();
            let estimates = [s.value[k], s.first[k] / w, s.second[k] / (-w * w)];
            for (order, ((estimate, truth), loss)) in estimates
                .into_iter()
                .zip([sin, cos, sin])
                .zip(losses)
                .enumerate()
            {
                let kept = (1.0 - loss) * truth;
                assert!(
                    (estimate - kept).abs() < tolerance * wh2,
                    "derivative {order} at {k}: {estimate} for {truth}"
                );
            }
        }
    };
    // On a regular clock the losses are as stated, to 1% of (w h)^2 (the discrete window's
    // moments are not exactly 1.05 times the continuous ones, and (w h)^4 terms are left out).
    let regular: Vec<f64> = (0..2000).map(|k| k as f64 * 1e-3).collect();
    check(&regular, 0.01);
    // A recorder on a busy PC jitters by up to 0.2 ms: the window's samples are no longer
    // symmetric, and some of the odd part leaks into the even estimates and back: up to w times
    // the jitter (0.25%, 4% of (w h)^2), on top of the 1% above.
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let jittered: Vec<f64> = (regular.iter())
        .map(|t| t + 2e-4 * (standard_normal(&mut rng) / 3.0).clamp(-1.0, 1.0))
        .collect();
    check(&jittered, 0.05);
}

#[test]
fn the_residual_of_a_log_is_the_pendulums_friction() {
    let log = Pendulum { payload: 0.0 }.log(false, 1);
    let residual = residual(&nominal(), &log, ResidualOptions::default()).unwrap();
    // Without a payload r is the friction, plus the torque's noise averaged by the smoothing
    // (0.5 N m over about 41 samples' quadratic: 0.5 * sqrt(2.25 / 41) = 0.12 N m), plus the
    // acceleration's loss (under 1% of J q'' = 0.48 * 10 rad/s^2: 0.05 N m).
    let mut worst: f64 = 0.0;
    let moving = residual.moving(0, DEFAULT_MIN_SPEED);
    assert!(
        moving.len() > log.t.len() / 2,
        "{} of {}",
        moving.len(),
        log.t.len()
    );
    for k in moving {
        let dq = residual.dq[0][k];
        let friction = COULOMB * dq.signum() + VISCOUS * dq + OFFSET;
        worst = worst.max((residual.r[0][k] - friction).abs());
    }
    assert!(worst < 0.6, "worst residual error {worst} N m");
}

#[test]
fn friction_is_fitted_within_five_percent_with_an_unknown_payload_and_noise() {
    for (velocities, payload) in [(false, 0.0), (true, 0.0), (false, 1.5), (true, 1.5)] {
        let log = Pendulum { payload }.log(velocities, 7);
        let residual = residual(&nominal(), &log, ResidualOptions::default()).unwrap();
        let fit = fit_friction(&residual, FitOptions::default()).unwrap();
        let (joint, mass) = (&fit.joints[0], fit.payload.unwrap());
        let case = format!("velocities {velocities}, payload {payload} kg: {joint:?} {mass:?}");
        assert!((joint.coulomb - COULOMB).abs() < 0.05 * COULOMB, "{case}");
        assert!((joint.viscous - VISCOUS).abs() < 0.05 * VISCOUS, "{case}");
        // From positions alone only noise is left, so the standard errors cover the truth: with
        // some 400 blocks (fit_friction), 4 of them miss about 1 in 16,000. (The fitted velocity's 0.6% loss at
        // 2 Hz, smooth.rs, biases the viscous term by under 0.01 N m s/rad, below its error.)
        // The drive's differenced velocity is half a sample late, a bias no standard error
        // covers: there the 5% above is the claim.
        if velocities {
            continue;
        }
        for (value, se, truth) in [
            (joint.coulomb, joint.coulomb_se, COULOMB),
            (joint.viscous, joint.viscous_se, VISCOUS),
            (joint.offset, joint.offset_se, OFFSET),
            (mass.mass, mass.mass_se, payload),
        ] {
            assert!(se > 0.0 && (value - truth).abs() < 4.0 * se, "{case}");
        }
    }
    // Left out of the fit, the same payload biases the friction: the test can fail.
    let log = Pendulum { payload: 1.5 }.log(false, 7);
    let residual = residual(&nominal(), &log, ResidualOptions::default()).unwrap();
    let options = FitOptions {
        payload: false,
        ..FitOptions::default()
    };
    let blind = fit_friction(&residual, options).unwrap();
    assert!(blind.payload.is_none());
    assert!((blind.joints[0].offset - OFFSET).abs() > 1.0, "{blind:?}");
}

#[test]
fn a_log_moving_one_way_only_is_refused_by_name() {
    let mut log = Pendulum { payload: 0.0 }.log(false, 2);
    // 0.4 s of the first rise only.
    for signal in [&mut log.t, &mut log.q[0], &mut log.tau[0]] {
        signal.truncate(400);
    }
    let residual = residual(&nominal(), &log, ResidualOptions::default()).unwrap();
    let error = fit_friction(&residual, FitOptions::default()).unwrap_err();
    assert!(error.message.contains("joint joint1"), "{error}");
    assert!(error.message.contains("cannot be told apart"), "{error}");
}

#[test]
fn joints_match_by_name_or_by_order_and_a_partial_match_is_refused() {
    let names = |list: &[&str]| list.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let arm = names(&["a", "b", "c"]);
    let swapped = match_joints(&names(&["c", "a", "b"]), &arm).unwrap();
    assert_eq!(swapped.log_joint, vec![1, 2, 0]);
    assert!(swapped.by_name);
    let ordered = match_joints(&names(&["joint1", "joint2", "joint3"]), &arm).unwrap();
    assert_eq!((ordered.log_joint, ordered.by_name), (vec![0, 1, 2], false));
    let partial = match_joints(&names(&["a", "x", "c"]), &arm).unwrap_err();
    assert!(
        partial.message.contains("not b") && partial.message.contains("x"),
        "{partial}"
    );
    let short = match_joints(&names(&["joint1", "joint2"]), &arm).unwrap_err();
    assert!(
        short.message.contains("2 joints") && short.message.contains("arm 3"),
        "{short}"
    );
}

#[test]
fn a_log_written_as_csv_reads_back_to_the_same_numbers() {
    let log = Pendulum { payload: 0.0 }.log(true, 4);
    let mut text = Vec::new();
    log.write_csv(&mut text).unwrap();
    let back = read(&String::from_utf8(text).unwrap()).unwrap();
    assert_eq!(
        (back.t, back.q, back.dq, back.tau),
        (log.t, log.q, log.dq, log.tau)
    );
}

/// Replayed on an exact log of its own run, the observer gives the run's estimate back: the
/// same law, states, reference and updates, when the law was sampled at the log's rate.
#[test]
fn the_observer_replayed_on_its_own_runs_log_gives_its_estimate_back() {
    use crate::control::ControllerKind;
    use crate::sim::{JointSignal, Signal};
    // ur5 steps, controls and records at 1 kHz.
    let mut config = crate::presets::load("ur5").unwrap();
    config.simulation.horizon = 2.0;
    let run = crate::sim::run(&config, ControllerKind::Proposed).unwrap();
    assert!(run.divergence.is_none(), "{:?}", run.divergence);
    assert_eq!(run.recorder.len(), 2000);
    let names = config.arm.model().unwrap().joint_names();
    let exact = SensorNoise {
        encoder_bits: 0,
        torque: 0.0,
    };
    let log = JointLog::recorded(&run.recorder, &names, exact, 1);
    let residual = residual(
        &config.arm.model().unwrap(),
        &log,
        ResidualOptions::default(),
    )
    .unwrap();
    let replay = replay_observer(&config, ControllerKind::Proposed, &log, &residual).unwrap();
    for (j, replayed) in replay.d_hat.iter().enumerate() {
        let recorded: Vec<f64> = run
            .recorder
            .values(Signal::Joint(JointSignal::Estimate, j))
            .collect();
        let peak = recorded.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        // Its weights have learned something to compare: 0.01 to 0.4 N m in 2 s.
        assert!(peak > 1e-3, "joint {j} estimates nothing: {peak}");
        for (k, (a, b)) in replayed.iter().zip(&recorded).enumerate() {
            assert!(
                (a - b).abs() <= 1e-9 * peak,
                "joint {j} sample {k}: {a} against {b}"
            );
        }
    }
    let pd = replay_observer(&config, ControllerKind::Pd, &log, &residual).unwrap_err();
    assert!(pd.message.contains("no observer"), "{pd}");
}

/// A run written as MCAP reads back as its exact log: the joints by the arm's names, q, q' and
/// tau to the bit, the times to the nanosecond MCAP keeps; a broken file is refused.
#[test]
fn a_run_written_as_mcap_reads_back_as_its_log() {
    let mut config = crate::presets::load("ur5").unwrap();
    config.simulation.horizon = 0.5;
    let run = crate::sim::run(&config, crate::control::ControllerKind::Proposed).unwrap();
    let names = config.arm.model().unwrap().joint_names();
    let mut file = std::io::Cursor::new(Vec::new());
    let runs = [McapRun {
        topic: "proposed",
        recorder: &run.recorder,
    }];
    write_mcap(&mut file, &runs, &names, &config.to_json()).unwrap();
    let back = read_bytes(file.get_ref()).unwrap();
    let exact = SensorNoise {
        encoder_bits: 0,
        torque: 0.0,
    };
    let log = JointLog::recorded(&run.recorder, &names, exact, 1);
    assert_eq!(back.format, LogFormat::Mcap);
    assert_eq!(back.joints, names);
    assert_eq!((&back.q, &back.dq, &back.tau), (&log.q, &log.dq, &log.tau));
    assert!(back.t.iter().zip(&log.t).all(|(a, b)| (a - b).abs() < 1e-9));
    assert_eq!(back.ignored, vec!["/proposed/signals".to_string()]);
    let broken = read_bytes(&file.get_ref()[..200]).unwrap_err();
    assert!(broken.message.contains("not a readable MCAP"), "{broken}");
    let neither = read_bytes(&[0xff, 0xfe, 0x00]).unwrap_err();
    assert!(
        neither.message.contains("neither MCAP nor UTF-8"),
        "{neither}"
    );
}
