//! A new configuration for any serial arm from a URDF, every default argued from the arm
//! (README, "Your own robot"): what the CLI's `--urdf` and the app's import of a `.urdf` open.

use crate::config::{ArmParameters, Config, ConfigError, FieldError};
use crate::control::{ControlParameters, ControllerKind, ObserverParameters, SlidingWeighting};
use crate::model::PlantParameters;
use crate::model::arm::{ArmModel, InertiaBounds, inertia_bounds};
use crate::model::spatial::{JointKind, SpatialJoint};
use crate::presets::{self, PresetError};
use crate::trajectory::JointTrajectory;

/// The closed loop's fastest rate a new URDF arm's defaults aim at, as a fraction of the
/// sampled loop's limit `HOLD_LIMIT / Ts` ([`crate::sim::stability`]): a fifth leaves room for
/// a lighter plant and for the observer.
const DEFAULT_RATE_FRACTION: f64 = 0.2;
/// The defaults' control period and step: 1 kHz, as the Panda's controller runs.
const DEFAULT_STEP: f64 = 1e-3;

/// A new configuration for a URDF arm (`source`: the document or a file name), every default
/// argued from the arm rather than copied from the paper's:
/// - the reference: cosines of 1 rad/s about the middle of each joint's range, of amplitude
///   0.5 rad (0.05 m) or a quarter of the range, whichever is smaller, and at most half the
///   velocity limit;
/// - friction: Coulomb of 5% of the largest effort limit, scaled per joint by its effort limit;
/// - gains: every loop at about a fifth of the sampled loop's stability limit on the inertia
///   its joint drives at the lightest configuration: PD critically damped; Eq. 12 weighted by
///   inertia ([`SlidingWeighting::Inertia`]) with `k = rate * lambda_min(M0)`; SMC with a
///   boundary layer of that rate; beta a hundredth of the observer's critical value
///   `lambda_min rate^2 / 4`;
/// - the controllers: all five, the conventional observer only if its `m^(2n)` rules fit.
pub fn for_urdf(
    name: &str,
    source: String,
    locked_joints: std::collections::BTreeMap<String, f64>,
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
    config.trajectory = reference(joints);
    config.initial.q = config
        .trajectory
        .iter()
        .map(|joint| joint.at(0.0).position)
        .collect();
    config.initial.dq = Vec::new();
    let efforts: Vec<f64> = joints.iter().map(|j| j.limits.effort).collect();
    config.plant = plant(&efforts);
    let ts = DEFAULT_STEP;
    let rate = DEFAULT_RATE_FRACTION * crate::sim::stability::HOLD_LIMIT / ts;
    set_gains(&mut config.control, &inertia_bounds(&model), rate, &efforts);
    config.controllers = controllers(&config.control.observer, joints.len());
    config.simulation.dt = ts;
    config.simulation.control_period = None;
    config.simulation.record_rate = 1.0 / ts;
    config.validate()?;
    Ok(config)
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
                    message: e.message,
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

/// The reference: per joint, a cosine of 1 rad/s about the middle of its range (0 for an
/// unbounded one), of amplitude 0.5 rad (0.05 m) or a quarter of the range, whichever is
/// smaller, and at most half the velocity limit.
fn reference(joints: &[SpatialJoint]) -> Vec<JointTrajectory> {
    joints
        .iter()
        .map(|joint| {
            let (low, high) = (joint.limits.lower, joint.limits.upper);
            let offset = if low.is_finite() && high.is_finite() {
                0.5 * (low + high)
            } else {
                0.0
            };
            let largest: f64 = match joint.kind {
                JointKind::Revolute => 0.5,
                JointKind::Prismatic => 0.05,
            };
            let range = joint.limits.upper - joint.limits.lower;
            let amplitude = largest.min(0.25 * range).min(0.5 * joint.limits.velocity);
            // A cosine: the reference starts at rest, where the arm does.
            JointTrajectory::Sine {
                amplitude,
                angular_frequency: 1.0,
                phase: std::f64::consts::FRAC_PI_2,
                offset,
            }
        })
        .collect()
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
    plant.friction.coulomb = 0.05 * largest_effort;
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
    // A hundredth of the linear loop's critical value lambda_min rate^2 / 4. Eq. 13 has no
    // leakage: on these arms its weights drift until the wrist's loop bursts, after a time
    // about inverse to beta (README, "Your own robot"); at a hundredth that is minutes away.
    control.observer.beta = bounds.smallest * rate * rate / 400.0;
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

/// [`for_urdf`] for a URDF document as a user hands it over (a dropped or picked file): the
/// joints it must hold are locked first ([`crate::model::urdf::joints_to_lock`]); returns the
/// configuration, with the text inline so that it is self-contained, and the locked joints.
pub fn for_urdf_text(
    name: &str,
    text: &str,
) -> Result<(Config, std::collections::BTreeMap<String, f64>), ConfigError> {
    let gravity = crate::model::spatial::Vec3::new(0.0, 0.0, -9.81);
    let locked = crate::model::urdf::joints_to_lock(text, gravity).map_err(|error| {
        ConfigError::Invalid(vec![FieldError {
            path: "arm.urdf".into(),
            message: error.message,
        }])
    })?;
    let config = for_urdf(name, text.to_string(), locked.clone())?;
    Ok((config, locked))
}
