//! A new configuration for any serial arm from a URDF, every default argued from the arm
//! (README, "Your own robot"): what the CLI's `--urdf` and the app's import of a `.urdf` open.

use crate::config::{ArmParameters, Config, ConfigError, FieldError};
use crate::control::{
    ControlParameters, ControllerKind, ObserverParameters, SlidingWeighting,
    modification::Modification,
};
use crate::linalg::ZERO_VECTOR;
use crate::model::PlantParameters;
use crate::model::arm::{ArmModel, InertiaBounds, inertia_bounds};
use crate::model::spatial::{JointKind, SpatialJoint};
use crate::presets::{self, PresetError};
use crate::sim::stability::HOLD_LIMIT;
use crate::trajectory::JointTrajectory;
use std::collections::BTreeMap;

/// The closed loop's fastest rate a new URDF arm's defaults aim at, as a fraction of the
/// sampled loop's limit `HOLD_LIMIT / Ts` ([`crate::sim::stability`]): a fifth leaves room for
/// a lighter plant and for the observer.
const DEFAULT_RATE_FRACTION: f64 = 0.2;
/// The gains' design step: 1 kHz, as the Panda's controller runs. The loops' rates follow
/// from it; the step itself may be shorter ([`STEPS`]).
const DEFAULT_STEP: f64 = 1e-3;
/// The steps the defaults choose from, longest first: the longest at which every controller's
/// fastest rate is within [`step_fraction`] of the sampled loop's limit.
const STEPS: [f64; 4] = [1e-3, 5e-4, 2.5e-4, 1e-4];

/// The share of the sampled loop's limit a controller's predicted rate may reach: half, and a
/// quarter for PD, whose rate is an estimate (the stiffest damping and the stiffest spring
/// together, where they need not be).
fn step_fraction(kind: ControllerKind) -> f64 {
    match kind {
        ControllerKind::Pd => 0.25,
        _ => 0.5,
    }
}
/// The largest boundary layer the defaults give SMC, rad/s: beyond it sat(s / width) never
/// saturates, and the switching gain is lowered instead to keep the loop's rate.
const LARGEST_BOUNDARY_LAYER: f64 = 100.0;
/// The observer's weights are projected onto a ball of this fraction of the weakest joint's
/// effort limit, so that no estimate exceeds it.
const PROJECTION_FRACTION: f64 = 0.5;
/// The plant's Coulomb friction, as a share of each joint's effort limit.
const COULOMB_FRACTION: f64 = 0.05;
/// The largest share of an effort limit the defaults' reference asks for.
const REFERENCE_EFFORT_FRACTION: f64 = 0.5;

/// A new configuration for a URDF arm (`source`: the document or a file name), every default
/// argued from the arm rather than copied from the paper's, so that every default controller
/// holds and stays within the effort limits (`tests/urdf_defaults.rs`, on 23 arms of
/// example-robot-data: the adaptive laws for 600 s, the others for ten periods of the reference):
/// - the reference: cosines of 1 rad/s ([`reference`]), smaller where the move would ask for
///   more than half an effort limit;
/// - friction: Coulomb of 5% of the largest effort limit, scaled per joint by its effort limit;
/// - gains: every loop at about a fifth of the 1 kHz loop's stability limit on the inertia
///   its joint drives at the lightest configuration: PD critically damped; Eq. 12 weighted by
///   inertia ([`SlidingWeighting::Inertia`]) with `k = rate * lambda_min(M0)`; SMC with a
///   boundary layer of that rate (at most [`LARGEST_BOUNDARY_LAYER`], the switching gain
///   lowered instead); beta a hundredth of the observer's critical value `lambda_min rate^2 / 4`,
///   its weights projected onto a ball of half the weakest effort limit (beyond the paper);
/// - the step: the longest of 1, 0.5, 0.25 and 0.1 ms at which every controller's predicted
///   rate is within half the sampled loop's limit, a quarter for PD ([`choose_step`]);
/// - the controllers: all five, the conventional observer only if a second of its `m^(2n)`
///   rules costs no more than the paper preset's, and the L2 laws only if the shortest step
///   holds them.
pub fn for_urdf(
    name: &str,
    source: String,
    locked_joints: BTreeMap<String, f64>,
) -> Result<Config, ConfigError> {
    let arm = ArmParameters::urdf(source, locked_joints);
    let model = urdf_model(&arm)?;
    let ArmModel::Spatial(chain) = &model else {
        unreachable!("a URDF builds a spatial arm")
    };
    // The paper preset's structure, then every field that depends on the arm.
    let mut config = default_preset()?;
    config.name = name.to_string();
    config.description = format!(
        "{}: defaults argued from its URDF (fuzzyarm preset urdf).",
        chain.name
    );
    config.arm = arm;
    let joints = chain.joints();
    let efforts: Vec<f64> = joints.iter().map(|j| j.limits.effort).collect();
    config.trajectory = reference(joints, &model, &efforts).into();
    config.initial.q = config
        .trajectory
        .iter()
        .map(|joint| joint.at(0.0).position)
        .collect();
    config.initial.dq = Vec::new();
    config.plant = plant(&efforts);
    let rate = DEFAULT_RATE_FRACTION * HOLD_LIMIT / DEFAULT_STEP;
    let bounds = inertia_bounds(&model);
    set_gains(&mut config.control, &bounds, rate, &efforts);
    config.controllers = controllers(&config.control.observer, joints.len());
    config.simulation.control_period = None;
    config.simulation.record_rate = 1.0 / DEFAULT_STEP;
    choose_step(&mut config, &bounds);
    leave_out_slow_conventional(&mut config);
    config.validate()?;
    Ok(config)
}

/// The longest of [`STEPS`] at which every default controller's predicted rate is within
/// [`step_fraction`] of the sampled loop's limit; a controller too fast even at the shortest
/// (Eq. 12's gain on `s` is at least 1/2, so on a very light arm the L2 laws' rate is at least
/// `1 / (2 lambda_min)`) is left out, and the description says why.
fn choose_step(config: &mut Config, bounds: &InertiaBounds) {
    let rates: Vec<(ControllerKind, f64)> = (config.controllers.iter())
        .filter_map(|&kind| {
            let rate = crate::sim::stability::predict(config, bounds, kind).fastest_rate?;
            Some((kind, rate))
        })
        .collect();
    let holds = |step: f64, (kind, rate): (ControllerKind, f64)| {
        step * rate <= step_fraction(kind) * HOLD_LIMIT
    };
    let shortest = STEPS[STEPS.len() - 1];
    // Only the L2 laws' rate has a floor (the design rate sets PD's and SMC's).
    let (too_fast, rates): (Vec<_>, Vec<_>) = (rates.into_iter())
        .partition(|&(kind, rate)| kind.is_l2_family() && !holds(shortest, (kind, rate)));
    config.simulation.dt = STEPS
        .into_iter()
        .find(|&step| rates.iter().all(|&rate| holds(step, rate)))
        .unwrap_or(shortest);
    if too_fast.is_empty() {
        return;
    }
    config
        .controllers
        .retain(|kind| too_fast.iter().all(|(fast, _)| fast != kind));
    let names: Vec<&str> = too_fast.iter().map(|(kind, _)| kind.name()).collect();
    let fastest = too_fast.iter().map(|&(_, rate)| rate).fold(0.0, f64::max);
    config.description.push_str(&format!(
        " Left out: {} (Eq. 12's gain on s is at least 1/2, so on this arm, whose lightest \
         inertia is {:.2e} kg m^2, their loop closes at {fastest:.3e} 1/s and needs a step \
         under {:.1e} s; add them with a shorter simulation.dt).",
        names.join(", "),
        bounds.smallest,
        step_fraction(ControllerKind::L2) * HOLD_LIMIT / fastest,
    ));
}

/// The URDF arm's model, its errors as the configuration's fields under `arm`.
fn urdf_model(arm: &ArmParameters) -> Result<ArmModel, ConfigError> {
    arm.model().map_err(|error| {
        ConfigError::Invalid(
            error
                .0
                .into_iter()
                .map(|e| FieldError {
                    path: format!("arm.{}", e.path),
                    ..e
                })
                .collect(),
        )
    })
}

/// The default preset, whose structure a URDF arm's configuration starts from.
fn default_preset() -> Result<Config, ConfigError> {
    presets::load(presets::DEFAULT_PRESET).map_err(|error| match error {
        PresetError::Invalid { error, .. } => error,
        PresetError::Unknown { .. } => unreachable!("the default preset is shipped"),
    })
}

/// The reference: per joint, a cosine of 1 rad/s of amplitude 0.5 rad (0.05 m) or a quarter of
/// the range, whichever is smaller, and at most half the velocity limit; about the middles of
/// the joints' ranges or about 0 (as near as the range leaves room for the amplitude),
/// whichever asks less of the arm, and if that is over [`REFERENCE_EFFORT_FRACTION`] of an
/// effort limit, wherever [`lighten_centre`] finds less.
/// While the torque the move asks of the nominal arm, with the plant's Coulomb friction, is
/// over [`REFERENCE_EFFORT_FRACTION`] of an effort limit, the amplitudes are halved (down to a
/// sixteenth): the rest of the limit is the feedback's.
fn reference(joints: &[SpatialJoint], model: &ArmModel, efforts: &[f64]) -> Vec<JointTrajectory> {
    let middle = |joint: &SpatialJoint| {
        let (low, high) = (joint.limits.lower, joint.limits.upper);
        match low.is_finite() && high.is_finite() {
            true => 0.5 * (low + high),
            false => 0.0,
        }
    };
    let amplitudes: Vec<f64> = (joints.iter())
        .map(|joint| {
            let largest: f64 = match joint.kind {
                JointKind::Revolute => 0.5,
                JointKind::Prismatic => 0.05,
            };
            let range = joint.limits.upper - joint.limits.lower;
            largest.min(0.25 * range).min(0.5 * joint.limits.velocity)
        })
        .collect();
    let centres = [
        joints.iter().map(middle).collect::<Vec<f64>>(),
        (joints.iter().zip(&amplitudes))
            .map(|(joint, &amplitude)| {
                let (low, high) = (
                    joint.limits.lower + amplitude,
                    joint.limits.upper - amplitude,
                );
                match low <= high {
                    true => 0.0_f64.clamp(low, high),
                    false => middle(joint),
                }
            })
            .collect(),
    ];
    // A cosine: the reference starts at rest, where the arm does.
    let cosines = |centre: &[f64], scale: f64| -> Vec<JointTrajectory> {
        (centre.iter().zip(&amplitudes))
            .map(|(&offset, &amplitude)| JointTrajectory::Sine {
                amplitude: scale * amplitude,
                angular_frequency: 1.0,
                phase: std::f64::consts::FRAC_PI_2,
                offset,
            })
            .collect()
    };
    let load = |trajectory: &[JointTrajectory]| effort_load(model, trajectory, efforts);
    let [middles, zeros] = centres;
    let mut centre = match load(&cosines(&zeros, 1.0)) < load(&cosines(&middles, 1.0)) {
        true => zeros,
        false => middles,
    };
    if load(&cosines(&centre, 1.0)) > REFERENCE_EFFORT_FRACTION {
        lighten_centre(joints, &amplitudes, &mut centre, |centre| {
            load(&cosines(centre, 0.0))
        });
    }
    let mut scale = 1.0;
    while scale > 1.0 / 16.0 && load(&cosines(&centre, scale)) > REFERENCE_EFFORT_FRACTION {
        scale *= 0.5;
    }
    cosines(&centre, scale)
}

/// Moves `centre` to where holding the arm still there loads its joints least (`load`), one
/// joint at a time over a grid of its range that leaves room for the amplitude: gravity at the
/// middle of the ranges can exceed an effort limit (a PR2's shoulder, which its counterbalance
/// spring relieves, or a humanoid's waist carrying the torso).
fn lighten_centre(
    joints: &[SpatialJoint],
    amplitudes: &[f64],
    centre: &mut [f64],
    load: impl Fn(&[f64]) -> f64,
) {
    const POINTS: usize = 16;
    const SWEEPS: usize = 3;
    for _ in 0..SWEEPS {
        for (j, joint) in joints.iter().enumerate() {
            // An unlimited joint's centre within a turn about 0.
            let (low, high) =
                (joint.limits.range()).unwrap_or((-std::f64::consts::PI, std::f64::consts::PI));
            let (low, high) = (low + amplitudes[j], high - amplitudes[j]);
            if low > high {
                continue;
            }
            let mut best = (load(centre), centre[j]);
            for point in 0..=POINTS {
                centre[j] = low + (high - low) * point as f64 / POINTS as f64;
                let trial = load(centre);
                if trial < best.0 {
                    best = (trial, centre[j]);
                }
            }
            centre[j] = best.1;
        }
    }
}

/// The largest share of an effort limit that following `trajectory` over one period asks of
/// the nominal arm, `(|M qd'' + C qd' + G| + Coulomb) / effort` (0 where no limit is given).
fn effort_load(model: &ArmModel, trajectory: &[JointTrajectory], efforts: &[f64]) -> f64 {
    const SAMPLES: usize = 64;
    let mut data = crate::model::ArmData::new(model);
    let mut load: f64 = 0.0;
    for sample in 0..SAMPLES {
        // One period of the slowest cosine (1 rad/s for all of them).
        let t = sample as f64 / SAMPLES as f64 * std::f64::consts::TAU;
        let (mut q, mut dq, mut ddq) = (ZERO_VECTOR, ZERO_VECTOR, ZERO_VECTOR);
        for (j, joint) in trajectory.iter().enumerate() {
            let r = joint.at(t);
            (q[j], dq[j], ddq[j]) = (r.position, r.velocity, r.acceleration);
        }
        let tau = crate::model::arm::inverse_dynamics(model, &mut data, &q, &dq, &ddq);
        for (j, &effort) in efforts.iter().enumerate() {
            if effort.is_finite() && effort > 0.0 {
                load = load.max((tau[j].abs() + COULOMB_FRACTION * effort) / effort);
            }
        }
    }
    load
}

/// The plant: Coulomb friction of 5% of the largest finite effort limit, scaled per joint by
/// its effort limit (1 for an unlimited joint); nothing else beyond the nominal arm.
fn plant(efforts: &[f64]) -> PlantParameters {
    let largest_effort = efforts
        .iter()
        .copied()
        .filter(|e| e.is_finite())
        .fold(0.0, f64::max);
    let mut plant = PlantParameters::default();
    plant.friction.coulomb = COULOMB_FRACTION * largest_effort;
    if largest_effort > 0.0 {
        plant.friction.per_joint = efforts
            .iter()
            .map(|e| {
                if e.is_finite() {
                    e / largest_effort
                } else {
                    1.0
                }
            })
            .collect();
    }
    plant
}

/// Every loop's gains for the closed-loop `rate` on the inertia its joint drives at the
/// lightest configuration (`bounds`), SMC's switching gain from the smallest effort limit.
fn set_gains(control: &mut ControlParameters, bounds: &InertiaBounds, rate: f64, efforts: &[f64]) {
    let joints = efforts.len();
    // The error loop at a quarter of the sliding loop's rate: its stiffness k c M0 / lambda_min
    // then matches the PD's.
    control.c = 0.25 * rate;
    control.pd.kp = (0..joints)
        .map(|j| bounds.joint[j] * (0.5 * rate).powi(2))
        .collect();
    control.pd.kd = (0..joints).map(|j| bounds.joint[j] * rate).collect();
    let k = (rate * bounds.smallest).max(0.5 + 1e-6);
    control.l2.lambda = (1.0 / (2.0 * (k - 0.5))).sqrt().clamp(1e-4, 1e3);
    control.l2.weighting = SlidingWeighting::Inertia;
    let smallest_effort = efforts.iter().copied().fold(f64::INFINITY, f64::min);
    control.smc.k = if smallest_effort.is_finite() {
        0.2 * smallest_effort
    } else {
        10.0
    };
    control.smc.boundary_layer = control.smc.k / (rate * bounds.smallest);
    if control.smc.boundary_layer > LARGEST_BOUNDARY_LAYER {
        control.smc.boundary_layer = LARGEST_BOUNDARY_LAYER;
        control.smc.k = LARGEST_BOUNDARY_LAYER * rate * bounds.smallest;
    }
    // A hundredth of the linear loop's critical value lambda_min rate^2 / 4. Eq. 13 has no
    // leakage: on these arms its weights drift until the wrist's loop bursts, after a time
    // about inverse to beta (README, "Your own robot"); at a hundredth that is minutes away.
    control.observer.beta = bounds.smallest * rate * rate / 400.0;
    // Even so, on a UR5 the paper's law bursts within 600 s; a ball bounds the weights.
    if smallest_effort.is_finite() {
        control.observer.modification = Modification::Projection {
            radius: PROJECTION_FRACTION * smallest_effort,
        };
    }
}

/// All five controllers, the conventional observer only if its `m^(2n)` rules fit.
fn controllers(observer: &ObserverParameters, joints: usize) -> Vec<ControllerKind> {
    ControllerKind::ALL
        .iter()
        .copied()
        .filter(|kind| *kind != ControllerKind::Conventional || control_fits(observer, joints))
        .collect()
}

fn control_fits(observer: &ObserverParameters, joints: usize) -> bool {
    observer
        .conventional_rules(joints)
        .is_some_and(|rules| rules <= crate::fuzzy::RULE_LIMIT)
}

/// The rules a second of the conventional observer may evaluate in the defaults: the paper
/// preset's, 625 rules at 10 kHz, which the page plays in real time beside the four others.
/// Beyond it (a third joint's 15 625 rules at 1 kHz) it is left out, and the description says so.
const CONVENTIONAL_RULES_PER_SECOND: f64 = 6.25e6;

/// Leaves the conventional observer out where a second of it costs more than
/// [`CONVENTIONAL_RULES_PER_SECOND`] at the chosen step.
fn leave_out_slow_conventional(config: &mut Config) {
    let rules = (config.control.observer)
        .conventional_rules(config.dof())
        .unwrap_or(usize::MAX) as f64;
    if config.controllers.contains(&ControllerKind::Conventional)
        && rules / config.simulation.dt > CONVENTIONAL_RULES_PER_SECOND
    {
        config
            .controllers
            .retain(|kind| *kind != ControllerKind::Conventional);
        config.description.push_str(&format!(
            " Left out: conventional (its {rules} rules every {:.1e} s would not keep real time).",
            config.simulation.dt
        ));
    }
}

/// [`for_urdf`] for a URDF document as a user hands it over (a dropped or picked file): the
/// joints it must hold are locked first ([`crate::model::urdf::joints_to_lock`]); returns the
/// configuration, with the text inline so that it is self-contained, and the locked joints.
pub fn for_urdf_text(
    name: &str,
    text: &str,
) -> Result<(Config, BTreeMap<String, f64>), ConfigError> {
    for_urdf_document(name, text, text.to_string(), &BTreeMap::new())
}

/// [`for_urdf_text`] with the joints the user holds already (`given`, the command line's
/// `--locked`), the others chosen around them
/// ([`crate::model::urdf::joints_to_lock_besides`]); the configuration names `source`, the text
/// or a registered file name. Returns it and every locked joint.
pub fn for_urdf_document(
    name: &str,
    text: &str,
    source: String,
    given: &BTreeMap<String, f64>,
) -> Result<(Config, BTreeMap<String, f64>), ConfigError> {
    let gravity = crate::model::spatial::Vec3::new(0.0, 0.0, -9.81);
    let locked = crate::model::urdf::joints_to_lock_besides(text, gravity, given)
        .map_err(|error| ConfigError::Invalid(vec![FieldError::new("arm.urdf", error.message)]))?;
    let config = for_urdf(name, source, locked.clone())?;
    Ok((config, locked))
}
