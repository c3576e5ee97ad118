//! The configuration document: one JSON file holding the arm, the plant's mismatch and
//! disturbances, the trajectory, the controllers and their gains, and the simulation settings.
//!
//! Parameters are plain serde structs with defaults (as Rapier's `IntegrationParameters`): the
//! same structs are the JSON, the JSON Schema (`assets/config.schema.json`) and the library's
//! parameters. [`Config::from_json`] parses *and* validates, reporting every problem with its
//! field path and allowed range, so a document is either accepted whole or not at all.

use crate::control::{ControlParameters, ControllerKind};
use crate::fuzzy::{MAX_MEMBERSHIPS, MIN_MEMBERSHIPS, RULE_LIMIT};
use crate::linalg::MAX_JOINTS;
use crate::model::{ExternalTorque, LinkParameters, PlantParameters};
use crate::trajectory::JointTrajectory;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The schema version this build reads and writes.
pub const SCHEMA_VERSION: u32 = 1;

/// Most samples a recorder may hold for a run (protects memory: a sample is up to 52 numbers).
pub const MAX_RECORDED_SAMPLES: f64 = 2.0e6;
/// Most integration steps in one horizon.
pub const MAX_STEPS: f64 = 1.0e9;
/// Largest joint angle a document may give (reference positions, offsets, phases, spans), rad:
/// 16 turns, far beyond any arm's motion; larger values are typing errors, and near 1e16 the
/// trigonometry of the model loses every digit.
pub const MAX_ANGLE: f64 = 100.0;
/// Largest joint speed a document may give (initial velocity, spans), rad/s.
pub const MAX_SPEED: f64 = 1.0e4;
/// Largest external torque, N m.
pub const MAX_TORQUE: f64 = 1.0e6;

/// A complete fuzzyarm setup.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Must be 1.
    pub schema_version: u32,
    /// Short name (presets use theirs; the paper's claims are shown for the paper presets).
    #[serde(default)]
    pub name: String,
    #[serde(default)]
    pub description: String,
    pub arm: ArmParameters,
    #[serde(default)]
    pub plant: PlantParameters,
    /// One trajectory per joint.
    pub trajectory: Vec<JointTrajectory>,
    #[serde(default)]
    pub initial: InitialState,
    /// Controllers to run on this scenario, each in its own simulation.
    pub controllers: Vec<ControllerKind>,
    pub control: ControlParameters,
    #[serde(default)]
    pub simulation: SimulationSettings,
}

/// The nominal arm: what the controller's model M0, C0, G0 is built from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ArmParameters {
    /// Magnitude of gravity along -y, m/s^2 (the paper's scaled arm: 1).
    pub gravity: f64,
    /// 1 to 6 links, base first.
    pub links: Vec<LinkParameters>,
}

/// Initial joint state; empty vectors mean zeros.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(deny_unknown_fields, default)]
pub struct InitialState {
    /// rad
    pub q: Vec<f64>,
    /// rad/s
    pub dq: Vec<f64>,
}

/// Where the controller is evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum Evaluation {
    /// Once per control period with zero-order hold (a digital controller; shows chattering).
    #[default]
    Sampled,
    /// At every RK4 stage, observer weights integrated with the plant.
    Continuous,
}

/// Integration, sampling, recording and metric settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct SimulationSettings {
    /// Fixed RK4 step, s.
    pub dt: f64,
    /// Length of a run and of the metrics window, s.
    pub horizon: f64,
    pub evaluation: Evaluation,
    /// Control period for sampled evaluation, s; an integer multiple of dt. Null means dt.
    pub control_period: Option<f64>,
    /// Recorded samples per second of simulated time.
    pub record_rate: f64,
    /// A joint faster than this (rad/s) counts as diverged.
    pub max_velocity: f64,
    /// Velocity-error metric starts after this time, s (paper: 0.15).
    pub settle_time: f64,
}

impl Default for SimulationSettings {
    fn default() -> Self {
        Self {
            dt: 1e-4,
            horizon: 10.0,
            evaluation: Evaluation::Sampled,
            control_period: None,
            record_rate: 1000.0,
            max_velocity: 1000.0,
            settle_time: 0.15,
        }
    }
}

impl SimulationSettings {
    pub fn control_period(&self) -> f64 {
        self.control_period.unwrap_or(self.dt)
    }

    /// Integration steps per control period (validated to be a whole number >= 1).
    pub fn steps_per_control(&self) -> usize {
        ((self.control_period() / self.dt).round() as usize).max(1)
    }

    /// Integration steps between recorded samples.
    pub fn steps_per_record(&self) -> usize {
        ((1.0 / (self.record_rate * self.dt)).round() as usize).max(1)
    }

    /// Integration steps in one horizon.
    pub fn horizon_steps(&self) -> u64 {
        (self.horizon / self.dt).round() as u64
    }
}

/// A number as short text that reads back as the same value to 12 significant digits: `1e300`,
/// not 301 digits; `30`, not `30.000000000000004`; `0.03`, `2000000`, `1e-7`.
pub fn short_number(value: f64) -> String {
    if !value.is_finite() {
        return format!("{value}");
    }
    let trimmed: f64 = format!("{value:.11e}").parse().unwrap_or(value);
    let magnitude = trimmed.abs();
    if magnitude != 0.0 && !(1e-4..1e7).contains(&magnitude) {
        format!("{trimmed:e}")
    } else {
        format!("{trimmed}")
    }
}

/// One problem with a configuration: the field's path and what is wrong.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FieldError {
    pub path: String,
    pub message: String,
}

impl std::fmt::Display for FieldError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.path, self.message)
    }
}

/// Why a configuration was rejected; lists every problem found.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ConfigError {
    #[error("{0}")]
    Parse(FieldError),
    #[error("{}", .0.iter().map(ToString::to_string).collect::<Vec<_>>().join("\n"))]
    Invalid(Vec<FieldError>),
}

impl ConfigError {
    pub fn errors(&self) -> Vec<FieldError> {
        match self {
            ConfigError::Parse(e) => vec![e.clone()],
            ConfigError::Invalid(errors) => errors.clone(),
        }
    }
}

/// Collects field errors with a readable range check.
#[derive(Default)]
struct Checker {
    errors: Vec<FieldError>,
}

impl Checker {
    fn fail(&mut self, path: impl Into<String>, message: impl Into<String>) {
        self.errors.push(FieldError {
            path: path.into(),
            message: message.into(),
        });
    }

    fn finite(&mut self, path: &str, value: f64) -> bool {
        if value.is_finite() {
            true
        } else {
            self.fail(
                path,
                format!("must be a finite number, got {}", short_number(value)),
            );
            false
        }
    }

    /// `low < value <= high` (or `low <= value` when `closed_low`).
    fn range(&mut self, path: &str, value: f64, low: f64, high: f64, closed_low: bool) {
        if !self.finite(path, value) {
            return;
        }
        let above_low = if closed_low {
            value >= low
        } else {
            value > low
        };
        if !above_low || value > high {
            let open = if closed_low { "[" } else { "(" };
            let (low, high, value) = (short_number(low), short_number(high), short_number(value));
            let message = format!("must be in {open}{low}, {high}], got {value}");
            self.fail(path, message);
        }
    }

    fn positive(&mut self, path: &str, value: f64, high: f64) {
        self.range(path, value, 0.0, high, false);
    }

    fn non_negative(&mut self, path: &str, value: f64, high: f64) {
        self.range(path, value, 0.0, high, true);
    }

    fn length(&mut self, path: &str, len: usize, expected: usize) -> bool {
        if len == expected {
            true
        } else {
            self.fail(
                path,
                format!("must have {expected} entries (one per joint), got {len}"),
            );
            false
        }
    }

    /// `-limit <= value <= limit`.
    fn within(&mut self, path: &str, value: f64, limit: f64) {
        self.range(path, value, -limit, limit, true);
    }

    fn within_all(&mut self, path: &str, values: &[f64], limit: f64) {
        for (i, &v) in values.iter().enumerate() {
            self.within(&format!("{path}[{i}]"), v, limit);
        }
    }

    fn span(&mut self, path: &str, span: [f64; 2], limit: f64) {
        let before = self.errors.len();
        self.within(&format!("{path}[0]"), span[0], limit);
        self.within(&format!("{path}[1]"), span[1], limit);
        if self.errors.len() == before && span[0] >= span[1] {
            self.fail(
                path,
                format!(
                    "must be [low, high] with low < high, got [{}, {}]",
                    short_number(span[0]),
                    short_number(span[1])
                ),
            );
        }
    }
}

impl Config {
    /// Parses and validates a JSON document. Unknown fields are errors.
    pub fn from_json(text: &str) -> Result<Config, ConfigError> {
        let deserializer = &mut serde_json::Deserializer::from_str(text);
        let config: Config = serde_path_to_error::deserialize(deserializer).map_err(|error| {
            let path = error.path().to_string();
            ConfigError::Parse(FieldError {
                path: if path == "." {
                    "(document)".into()
                } else {
                    path
                },
                message: error.into_inner().to_string(),
            })
        })?;
        config.validate()?;
        Ok(config)
    }

    /// The canonical JSON text (pretty, trailing newline). Parsing it gives back an equal config,
    /// and writing that again gives the same bytes.
    pub fn to_json(&self) -> String {
        let mut text = serde_json::to_string_pretty(self).expect("a Config always serialises");
        text.push('\n');
        text
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.arm.links.len()
    }

    /// Checks every field; returns all problems at once.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let mut check = Checker::default();
        if self.schema_version != SCHEMA_VERSION {
            check.fail(
                "schema_version",
                format!("must be {SCHEMA_VERSION}, got {}", self.schema_version),
            );
        }

        // Arm.
        let n = self.arm.links.len();
        check.non_negative("arm.gravity", self.arm.gravity, 100.0);
        if n == 0 || n > MAX_JOINTS {
            check.fail(
                "arm.links",
                format!("must have 1 to {MAX_JOINTS} links, got {n}"),
            );
        }
        for (i, link) in self.arm.links.iter().enumerate() {
            let path = |field: &str| format!("arm.links[{i}].{field}");
            check.positive(&path("mass"), link.mass, 1e4);
            check.positive(&path("length"), link.length, 100.0);
            check.non_negative(&path("inertia"), link.inertia, 1e6);
            if check.finite(&path("com"), link.com) && (link.com < 0.0 || link.com > link.length) {
                check.fail(
                    path("com"),
                    format!("must be in [0, length = {}], got {}", link.length, link.com),
                );
            }
            if link.inertia + link.mass * link.com * link.com <= 0.0 {
                check.fail(
                    path("inertia"),
                    "inertia + mass * com^2 must be > 0 (the link needs inertia about its joint)",
                );
            }
        }

        // Plant.
        let plant = &self.plant;
        check.range("plant.mass_scale", plant.mass_scale, 0.1, 10.0, true);
        check.non_negative("plant.payload_mass", plant.payload_mass, 1e4);
        check.non_negative("plant.friction.coulomb", plant.friction.coulomb, 1e4);
        check.non_negative("plant.friction.smoothing", plant.friction.smoothing, 100.0);
        check.non_negative("plant.friction.viscous", plant.friction.viscous, 1e4);
        match &plant.external {
            ExternalTorque::None => {}
            ExternalTorque::Step { start_time, torque } => {
                check.non_negative("plant.external.start_time", *start_time, 1e6);
                if check.length("plant.external.torque", torque.len(), n) {
                    check.within_all("plant.external.torque", torque, MAX_TORQUE);
                }
            }
            ExternalTorque::Sine {
                amplitude,
                angular_frequency,
            } => {
                check.non_negative("plant.external.angular_frequency", *angular_frequency, 1e5);
                if check.length("plant.external.amplitude", amplitude.len(), n) {
                    check.within_all("plant.external.amplitude", amplitude, MAX_TORQUE);
                }
            }
        }

        // Trajectory and initial state.
        check.length("trajectory", self.trajectory.len(), n);
        for (i, joint) in self.trajectory.iter().enumerate() {
            let path = |field: &str| format!("trajectory[{i}].{field}");
            match *joint {
                JointTrajectory::Sine {
                    amplitude,
                    angular_frequency,
                    phase,
                    offset,
                } => {
                    check.non_negative(&path("amplitude"), amplitude, 100.0);
                    check.non_negative(&path("angular_frequency"), angular_frequency, 1e4);
                    check.within(&path("phase"), phase, MAX_ANGLE);
                    check.within(&path("offset"), offset, MAX_ANGLE);
                }
                JointTrajectory::Step {
                    initial,
                    target,
                    time,
                } => {
                    check.within(&path("initial"), initial, MAX_ANGLE);
                    check.within(&path("target"), target, MAX_ANGLE);
                    check.non_negative(&path("time"), time, 1e6);
                }
                JointTrajectory::MinimumJerk {
                    start,
                    goal,
                    start_time,
                    duration,
                } => {
                    check.within(&path("start"), start, MAX_ANGLE);
                    check.within(&path("goal"), goal, MAX_ANGLE);
                    check.non_negative(&path("start_time"), start_time, 1e6);
                    check.positive(&path("duration"), duration, 1e6);
                }
            }
        }
        for (field, values, limit) in [
            ("initial.q", &self.initial.q, MAX_ANGLE),
            ("initial.dq", &self.initial.dq, MAX_SPEED),
        ] {
            if !values.is_empty() && check.length(field, values.len(), n) {
                check.within_all(field, values, limit);
            }
        }

        // Controllers.
        if self.controllers.is_empty() {
            check.fail(
                "controllers",
                "must name at least one of pd, smc, l2, proposed, conventional",
            );
        }
        for (i, kind) in self.controllers.iter().enumerate() {
            if self.controllers[..i].contains(kind) {
                check.fail(
                    format!("controllers[{i}]"),
                    format!("{kind} is listed twice"),
                );
            }
        }
        let control = &self.control;
        check.positive("control.c", control.c, 1e4);
        for (field, gains) in [
            ("control.pd.kp", &control.pd.kp),
            ("control.pd.kd", &control.pd.kd),
        ] {
            if check.length(field, gains.len(), n) {
                for (i, &g) in gains.iter().enumerate() {
                    check.non_negative(&format!("{field}[{i}]"), g, 1e7);
                }
            }
        }
        check.non_negative("control.smc.k", control.smc.k, 1e6);
        check.non_negative(
            "control.smc.boundary_layer",
            control.smc.boundary_layer,
            1e3,
        );
        check.range("control.l2.lambda", control.l2.lambda, 1e-4, 1e3, true);
        let observer = &control.observer;
        check.non_negative("control.observer.beta", observer.beta, 1e9);
        let m = observer.memberships;
        if !(MIN_MEMBERSHIPS..=MAX_MEMBERSHIPS).contains(&m) {
            check.fail(
                "control.observer.memberships",
                format!("must be in {MIN_MEMBERSHIPS}..={MAX_MEMBERSHIPS}, got {m}"),
            );
        } else if self.controllers.contains(&ControllerKind::Conventional) && n > 0 {
            match observer.conventional_rules(n) {
                Some(rules) if rules <= RULE_LIMIT => {}
                rules => check.fail(
                    "control.observer.memberships",
                    format!(
                        "the conventional observer needs m^(2n) = {m}^{} = {} rules, above the limit of {RULE_LIMIT}; use fewer membership functions or drop the conventional controller",
                        2 * n,
                        rules.map_or("more than 2^64".to_string(), |r| r.to_string())
                    ),
                ),
            }
        }
        // Every span, the unused pair too: switching the inputs must not reach an invalid one.
        for (path, span, limit) in [
            (
                "control.observer.error_span",
                observer.error_span,
                MAX_ANGLE,
            ),
            (
                "control.observer.sliding_span",
                observer.sliding_span,
                MAX_SPEED,
            ),
            (
                "control.observer.position_span",
                observer.position_span,
                MAX_ANGLE,
            ),
            (
                "control.observer.velocity_span",
                observer.velocity_span,
                MAX_SPEED,
            ),
        ] {
            check.span(path, span, limit);
        }
        check.range(
            "control.observer.width_factor",
            observer.width_factor,
            0.0,
            100.0,
            false,
        );

        // Simulation.
        let sim = &self.simulation;
        check.range("simulation.dt", sim.dt, 1e-7, 0.1, true);
        check.positive("simulation.horizon", sim.horizon, 1e6);
        check.positive("simulation.max_velocity", sim.max_velocity, 1e9);
        check.non_negative("simulation.settle_time", sim.settle_time, 1e6);
        if sim.dt.is_finite() && sim.dt > 0.0 {
            check.positive(
                "simulation.record_rate",
                sim.record_rate,
                1.0 / sim.dt * (1.0 + 1e-9),
            );
            if sim.horizon.is_finite() && sim.horizon / sim.dt > MAX_STEPS {
                check.fail(
                    "simulation.horizon",
                    format!(
                        "horizon / dt must be at most {MAX_STEPS:e} steps, got {:e}",
                        sim.horizon / sim.dt
                    ),
                );
            }
            if sim.horizon.is_finite()
                && sim.record_rate.is_finite()
                && sim.horizon * sim.record_rate > MAX_RECORDED_SAMPLES
            {
                check.fail(
                    "simulation.record_rate",
                    format!(
                        "horizon * record_rate must be at most {MAX_RECORDED_SAMPLES:e} samples, got {:e}",
                        sim.horizon * sim.record_rate
                    ),
                );
            }
            if let Some(period) = sim.control_period {
                let ratio = period / sim.dt;
                if !period.is_finite()
                    || ratio < 1.0 - 1e-9
                    || (ratio - ratio.round()).abs() > 1e-6 * ratio
                {
                    check.fail(
                        "simulation.control_period",
                        format!(
                            "must be a whole multiple (>= 1) of simulation.dt = {}, got {}",
                            short_number(sim.dt),
                            short_number(period)
                        ),
                    );
                }
            }
        }

        if check.errors.is_empty() {
            Ok(())
        } else {
            Err(ConfigError::Invalid(check.errors))
        }
    }

    /// A copy with a dotted-path field replaced (`control.c=30`, `simulation.dt=5e-4`,
    /// `control.pd.kp=[50,50]`, `controllers=["pd","smc"]`). The value is parsed as JSON, or taken
    /// as a string if that fails. The result is validated; `self` is untouched on error.
    pub fn with_override(&self, assignment: &str) -> Result<Config, ConfigError> {
        let field_error = |path: &str, message: String| {
            ConfigError::Parse(FieldError {
                path: path.to_string(),
                message,
            })
        };
        let (path, raw) = assignment
            .split_once('=')
            .ok_or_else(|| field_error(assignment, "expected key=value".into()))?;
        let path = path.trim();
        let value: serde_json::Value = serde_json::from_str(raw.trim())
            .unwrap_or_else(|_| serde_json::Value::String(raw.trim().to_string()));
        let mut document = serde_json::to_value(self).expect("a Config always serialises");
        let mut slot = &mut document;
        for key in path.split('.') {
            let (name, index) = match key.split_once('[') {
                Some((name, rest)) => {
                    let index = rest
                        .strip_suffix(']')
                        .and_then(|i| i.parse::<usize>().ok())
                        .ok_or_else(|| field_error(path, format!("bad index in '{key}'")))?;
                    (name, Some(index))
                }
                None => (key, None),
            };
            slot = slot
                .get_mut(name)
                .ok_or_else(|| field_error(path, format!("no field '{name}' here")))?;
            if let Some(index) = index {
                slot = slot
                    .get_mut(index)
                    .ok_or_else(|| field_error(path, format!("index {index} is out of range")))?;
            }
        }
        *slot = value;
        Config::from_json(&document.to_string())
    }

    /// The JSON Schema of the document, as shipped in `assets/config.schema.json`.
    pub fn json_schema() -> String {
        let schema = schemars::schema_for!(Config);
        let mut text = serde_json::to_string_pretty(&schema).expect("a schema serialises");
        text.push('\n');
        text
    }
}
