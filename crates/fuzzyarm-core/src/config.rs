//! The configuration document: one JSON file holding the arm, the plant's mismatch and
//! disturbances, the trajectory, the controllers and their gains, and the simulation settings.
//!
//! Parameters are plain serde structs with defaults (as Rapier's `IntegrationParameters`): the
//! same structs are the JSON, the JSON Schema (`assets/config.schema.json`) and the library's
//! parameters. [`Config::from_json`] parses *and* validates, reporting every problem with its
//! field path and allowed range, so a document is either accepted whole or not at all.

pub use crate::check::FieldError;
use crate::check::{ANGLE, Checker, Range, SPEED, TIME};
use crate::control::{ControlParameters, ControllerKind};
use crate::format::short_number;
use crate::model::plant::ArmLinks;
use crate::model::spatial::Vec3;
use crate::model::urdf::{self, UrdfOptions};
use crate::model::{ArmError, ArmModel, LinkParameters, PlantParameters};
use crate::robots;
use crate::script::{Entry, Script};
use crate::trajectory::{ToolPath, Trajectory};
use crate::uncertainty::Uncertainty;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The schema version this build reads and writes.
pub const SCHEMA_VERSION: u32 = 1;

/// Most samples a recorder may hold for a run (protects memory: a sample is up to 52 numbers).
pub const MAX_RECORDED_SAMPLES: f64 = 2.0e6;
/// Most integration steps in one horizon.
pub const MAX_STEPS: f64 = 1.0e9;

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
    /// One trajectory per joint, or `{"kind": "script", "source": ...}` for them all (unset
    /// with a `path`).
    #[serde(default, skip_serializing_if = "Trajectory::is_unset")]
    pub trajectory: Trajectory,
    /// A point of a link along a path in task space, resolved into the joints' reference by
    /// inverse kinematics (instead of `trajectory`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub path: Option<ToolPath>,
    #[serde(default)]
    pub initial: InitialState,
    /// Controllers to run on this scenario, each in its own simulation.
    pub controllers: Vec<ControllerKind>,
    pub control: ControlParameters,
    #[serde(default)]
    pub simulation: SimulationSettings,
    /// The plant's fields known only within distributions, for Monte-Carlo runs and robust
    /// tuning (absent: the plant is known).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub uncertainty: Option<Uncertainty>,
}

/// The nominal arm: what the controller's model M0, C0, G0 is built from. Either planar
/// `links` (the paper's arms) or a `urdf` (a serial arm in 3-D).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ArmParameters {
    /// Magnitude of gravity, m/s^2: along -y for planar links (the paper's scaled arm: 1), along
    /// -z for a URDF. 9.81 when left out.
    #[serde(default = "ArmParameters::standard_gravity")]
    #[schemars(transform = ArmParameters::GRAVITY.schema())]
    pub gravity: f64,
    /// A planar arm: 1 to 7 links, base first. Empty with a URDF.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    #[schemars(length(max = crate::linalg::MAX_JOINTS))]
    pub links: Vec<LinkParameters>,
    /// A serial arm in 3-D: the URDF document itself, or a file name (`ur5_robot.urdf` and
    /// `panda.urdf` are shipped; the command line reads other files beside the configuration).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub urdf: Option<String>,
    /// Joints of the URDF held still, by name, at a value (rad, or m for prismatic joints):
    /// the Panda's fingers. At most 7 joints may be left moving.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub locked_joints: BTreeMap<String, f64>,
}

impl ArmParameters {
    pub const GRAVITY: Range = Range::non_negative(100.0);

    fn standard_gravity() -> f64 {
        9.81
    }

    /// A planar arm of `links` under `gravity` along -y.
    pub fn planar(links: Vec<LinkParameters>, gravity: f64) -> Self {
        Self {
            gravity,
            links,
            urdf: None,
            locked_joints: BTreeMap::new(),
        }
    }

    /// A URDF arm (`source` is the document or a file name) under 9.81 m/s^2 along -z.
    pub fn urdf(source: String, locked_joints: BTreeMap<String, f64>) -> Self {
        Self {
            gravity: Self::standard_gravity(),
            links: Vec::new(),
            urdf: Some(source),
            locked_joints,
        }
    }

    pub fn check(&self, check: &mut Checker) {
        check.range("gravity", self.gravity, Self::GRAVITY);
        match &self.urdf {
            None => {
                if !self.locked_joints.is_empty() {
                    check.fail("locked_joints", "only a URDF arm has joints to lock");
                }
                check.field("links", |check| {
                    LinkParameters::check_chain(&self.links, check, LinkParameters::check)
                });
            }
            Some(_) if !self.links.is_empty() => {
                check.fail("links", "give either planar links or a URDF, not both");
            }
            Some(_) => {
                if let Err(ArmError(errors)) = self.model() {
                    for error in errors {
                        check.fail(&error.path, error.message);
                    }
                }
            }
        }
    }

    /// The nominal arm model (a URDF is read here, or taken from the reader's cache).
    pub fn model(&self) -> Result<ArmModel, ArmError> {
        let Some(source) = &self.urdf else {
            return ArmModel::planar(&self.links, self.gravity);
        };
        let urdf_error = |message: String| ArmError(vec![FieldError::new("urdf", message)]);
        let text = robots::text(source).ok_or_else(|| {
            urdf_error(format!(
                "no URDF named '{source}' is at hand (shipped: {}; the command line reads other files beside the configuration, the app opens them from the file menu or a drop)",
                robots::shipped_names()
            ))
        })?;
        let options = UrdfOptions {
            locked_joints: &self.locked_joints,
            gravity: Vec3::new(0.0, 0.0, -self.gravity),
        };
        let chain =
            urdf::read_cached(&text, &options).map_err(|error| urdf_error(error.message))?;
        Ok(ArmModel::Spatial(chain))
    }

    /// Number of moving joints (0 when the arm cannot be built).
    pub fn dof(&self) -> usize {
        match &self.urdf {
            None => self.links.len(),
            Some(_) => self.model().map_or(0, |model| model.dof()),
        }
    }
}

/// Initial joint state; empty vectors mean zeros.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(deny_unknown_fields, default)]
pub struct InitialState {
    /// rad, one per joint.
    #[schemars(transform = ANGLE.schema())]
    pub q: Vec<f64>,
    /// rad/s, one per joint.
    #[schemars(transform = SPEED.schema())]
    pub dq: Vec<f64>,
}

impl InitialState {
    pub fn check(&self, joints: usize, check: &mut Checker) {
        for (field, values, range) in [("q", &self.q, ANGLE), ("dq", &self.dq, SPEED)] {
            if !values.is_empty() {
                check.joint_values(field, values, joints, range);
            }
        }
    }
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
    /// Fixed RK4 step, s. The default 1e-4 s resolves the fastest closed-loop rate of the paper
    /// presets ~50 times over (the stability predictor warns well before RK4's limit).
    #[schemars(transform = SimulationSettings::DT.schema())]
    pub dt: f64,
    /// Length of a run and of the metrics window, s; at most 1e9 steps of dt.
    #[schemars(transform = SimulationSettings::HORIZON.schema())]
    pub horizon: f64,
    pub evaluation: Evaluation,
    /// Control period for sampled evaluation, s; an integer multiple of dt. Null means dt.
    #[schemars(transform = SimulationSettings::DT.schema())]
    pub control_period: Option<f64>,
    /// Recorded samples per second of simulated time, at most 1 / dt, and at most 2e6 samples
    /// per horizon.
    #[schemars(transform = SimulationSettings::RECORD_RATE.schema())]
    pub record_rate: f64,
    /// A joint faster than this (rad/s) counts as diverged.
    #[schemars(transform = SimulationSettings::MAX_VELOCITY.schema())]
    pub max_velocity: f64,
    /// Velocity-error metric starts after this time, s (paper: 0.15).
    #[schemars(transform = TIME.schema())]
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
    pub const DT: Range = Range::closed(1e-7, 0.1);
    pub const HORIZON: Range = Range::positive(1e6);
    pub const RECORD_RATE: Range = Range::positive(1e7);
    pub const MAX_VELOCITY: Range = Range::positive(1e9);

    /// Each field's range, then how they fit together: whole control periods, the step and
    /// sample budgets.
    pub fn check(&self, check: &mut Checker) {
        let dt_ok = check.range("dt", self.dt, Self::DT);
        let horizon_ok = check.range("horizon", self.horizon, Self::HORIZON);
        check.range("max_velocity", self.max_velocity, Self::MAX_VELOCITY);
        check.range("settle_time", self.settle_time, TIME);
        if !dt_ok {
            return;
        }
        let rate_ok = check.range(
            "record_rate",
            self.record_rate,
            Range::positive(1.0 / self.dt * (1.0 + 1e-9)),
        );
        if horizon_ok && self.horizon / self.dt > MAX_STEPS {
            check.fail(
                "horizon",
                format!(
                    "horizon / dt must be at most {MAX_STEPS:e} steps, got {:e}",
                    self.horizon / self.dt
                ),
            );
        }
        if horizon_ok && rate_ok && self.horizon * self.record_rate > MAX_RECORDED_SAMPLES {
            check.fail(
                "record_rate",
                format!(
                    "horizon * record_rate must be at most {MAX_RECORDED_SAMPLES:e} samples, got {:e}",
                    self.horizon * self.record_rate
                ),
            );
        }
        if let Some(period) = self.control_period {
            let ratio = period / self.dt;
            if !period.is_finite()
                || ratio < 1.0 - 1e-9
                || (ratio - ratio.round()).abs() > 1e-6 * ratio
            {
                check.fail(
                    "control_period",
                    format!(
                        "must be a whole multiple (>= 1) of simulation.dt = {}, got {}",
                        short_number(self.dt),
                        short_number(period)
                    ),
                );
            }
        }
    }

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

impl Config {
    /// `script` as the scripted law, run as `script` (after the other controllers, unless it
    /// is among them already).
    pub fn set_scripted_law(&mut self, script: crate::control::ScriptedLawParameters) {
        self.control.script = Some(script);
        if !self.controllers.contains(&ControllerKind::Script) {
            self.controllers.push(ControllerKind::Script);
        }
    }

    /// The name to show: its own, or "(unnamed)".
    pub fn shown_name(&self) -> &str {
        if self.name.is_empty() {
            "(unnamed)"
        } else {
            &self.name
        }
    }

    /// Parses and validates a JSON document. Unknown fields are errors.
    pub fn from_json(text: &str) -> Result<Config, ConfigError> {
        let deserializer = &mut serde_json::Deserializer::from_str(text);
        let config: Config = serde_path_to_error::deserialize(deserializer).map_err(|error| {
            let path = error.path().to_string();
            let path = if path == "." {
                "(document)".into()
            } else {
                path
            };
            ConfigError::Parse(FieldError::new(path, error.into_inner().to_string()))
        })?;
        config.validate()?;
        Ok(config)
    }

    /// The canonical JSON text (pretty, trailing newline). Parsing it gives back an equal config,
    /// and writing that again gives the same bytes.
    pub fn to_json(&self) -> String {
        #[expect(
            clippy::expect_used,
            reason = "plain structs with string keys and numbers: serde_json cannot fail on them"
        )]
        let mut text = serde_json::to_string_pretty(self).expect("a Config always serialises");
        text.push('\n');
        text
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.arm.dof()
    }

    /// Checks every field; returns all problems at once. Each part checks itself; what is
    /// left here is how the parts fit together (one entry per joint, the controller list).
    pub fn validate(&self) -> Result<(), ConfigError> {
        let mut check = Checker::default();
        if self.schema_version != SCHEMA_VERSION {
            check.fail(
                "schema_version",
                format!("must be {SCHEMA_VERSION}, got {}", self.schema_version),
            );
        }
        let n = self.dof();
        check.field("arm", |check| self.arm.check(check));
        // A push or a path names a link: the arm is built to know them (a URDF's is read
        // once, cached).
        let links = (!self.plant.pushes.is_empty() || self.path.is_some())
            .then(|| self.arm.model().ok().map(|arm| ArmLinks::of(&arm)))
            .flatten();
        check.field("plant", |check| self.plant.check(n, links.as_ref(), check));
        match &self.path {
            Some(path) => {
                if !self.trajectory.is_unset() {
                    check.fail(
                        "trajectory",
                        "give either a trajectory per joint or a path, not both",
                    );
                }
                check.field("path", |check| path.check(n, links.as_ref(), check));
            }
            None => match self.trajectory.script() {
                Some(script) => {
                    if let Err(error) = Script::compile(script.source(), Entry::Reference) {
                        check.fail("trajectory.source", error.to_string());
                    }
                }
                None => {
                    check.per_joint("trajectory", self.trajectory.len(), n);
                }
            },
        }
        for (i, joint) in self.trajectory.iter().enumerate() {
            check.field("trajectory", |check| {
                check.index(i, |check| joint.check(check))
            });
        }
        check.field("initial", |check| self.initial.check(n, check));
        if self.controllers.is_empty() {
            check.fail(
                "controllers",
                "must name at least one of pd, smc, l2, proposed, conventional, script",
            );
        }
        if self.controllers.contains(&ControllerKind::Script) && self.control.script.is_none() {
            check.fail(
                "control.script",
                "controllers names script: give its source as control.script.source",
            );
        }
        for (i, kind) in self.controllers.iter().enumerate() {
            if self.controllers[..i].contains(kind) {
                check.fail(
                    &format!("controllers[{i}]"),
                    format!("{kind} is listed twice"),
                );
            }
        }
        check.field("control", |check| {
            let before = check.error_count();
            self.control.check(n, check);
            let conventional = self.controllers.contains(&ControllerKind::Conventional);
            if conventional && n > 0 && check.error_count() == before {
                check.field("observer", |check| {
                    self.control.observer.check_conventional_rules(n, check)
                });
            }
        });
        check.field("simulation", |check| self.simulation.check(check));
        if let Some(uncertainty) = &self.uncertainty {
            self.check_uncertainty_into(uncertainty, &mut check);
        }
        check.finish().map_err(ConfigError::Invalid)
    }

    /// A copy with a dotted-path field replaced (`control.c=30`, `simulation.dt=5e-4`,
    /// `control.pd.kp=[50,50]`, `controllers=["pd","smc"]`). The value is parsed as JSON, or taken
    /// as a string if that fails. The result is validated; `self` is untouched on error.
    pub fn with_override(&self, assignment: &str) -> Result<Config, ConfigError> {
        let (path, raw) = assignment
            .split_once('=')
            .ok_or_else(|| ConfigError::Parse(FieldError::new(assignment, "expected key=value")))?;
        let value: serde_json::Value = serde_json::from_str(raw.trim())
            .unwrap_or_else(|_| serde_json::Value::String(raw.trim().to_string()));
        self.with_changes([(path.trim(), &value)])
    }

    /// A copy with several dotted-path fields (`control.pd.kp`, `controllers[0]`) set to JSON
    /// values, validated once when all are set; `self` is untouched on error.
    pub fn with_changes<'a>(
        &self,
        changes: impl IntoIterator<Item = (&'a str, &'a serde_json::Value)>,
    ) -> Result<Config, ConfigError> {
        let field_error =
            |path: &str, message: String| ConfigError::Parse(FieldError::new(path, message));
        let mut document = serde_json::to_value(self)
            .map_err(|error| field_error("(document)", error.to_string()))?;
        let mut added: Vec<(&str, &str)> = Vec::new();
        for (path, value) in changes {
            let mut slot = &mut document;
            let last = path.split('.').count() - 1;
            for (depth, key) in path.split('.').enumerate() {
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
                // A field left out when empty (`plant.pushes`, `plant.link_mass_scale`) is
                // written in; a name no field has is then refused below.
                if let Some(object) = slot.as_object_mut()
                    && depth == last
                    && index.is_none()
                    && !object.contains_key(name)
                {
                    object.insert(name.to_string(), serde_json::Value::Null);
                    added.push((path, name));
                }
                slot = slot
                    .get_mut(name)
                    .ok_or_else(|| field_error(path, format!("no field '{name}' here")))?;
                if let Some(index) = index {
                    slot = slot.get_mut(index).ok_or_else(|| {
                        field_error(path, format!("index {index} is out of range"))
                    })?;
                }
            }
            *slot = value.clone();
        }
        Config::from_json(&document.to_string()).map_err(|error| {
            let unknown = |name: &str| format!("unknown field `{name}`");
            match added
                .iter()
                .find(|(_, name)| error.to_string().contains(&unknown(name)))
            {
                Some((path, name)) => field_error(path, format!("no field '{name}' here")),
                None => error,
            }
        })
    }

    /// Checks `uncertainty` over this configuration's plant, as [`Config::validate`] does with
    /// it set (the paths start at `uncertainty`); the rest of the document is not checked again.
    pub fn check_uncertainty(&self, uncertainty: &Uncertainty) -> Result<(), ConfigError> {
        let mut check = Checker::default();
        self.check_uncertainty_into(uncertainty, &mut check);
        check.finish().map_err(ConfigError::Invalid)
    }

    fn check_uncertainty_into(&self, uncertainty: &Uncertainty, check: &mut Checker) {
        check.field("uncertainty", |check| {
            uncertainty.check(&self.plant, self.dof(), check)
        });
    }

    /// This configuration on sample `index` of `uncertainty`'s plants, with no `uncertainty`
    /// of its own: a configuration that reproduces that plant alone.
    pub fn sampled_plant(&self, uncertainty: &Uncertainty, index: usize) -> Config {
        self.with_plant_values(uncertainty, &uncertainty.sample(index))
    }

    /// This configuration with `uncertainty`'s parameters set to `values` (one per parameter,
    /// in order), with no `uncertainty` of its own.
    pub fn with_plant_values(&self, uncertainty: &Uncertainty, values: &[f64]) -> Config {
        let mut config = self.clone();
        config.uncertainty = None;
        // The joint count fills a per-link list; a URDF arm's is read to know it.
        let per_link = uncertainty
            .parameters
            .iter()
            .any(|p| p.path.starts_with("plant.link_"));
        let joints = if per_link { self.dof() } else { 0 };
        uncertainty.apply(&mut config.plant, joints, values);
        config
    }

    /// The JSON Schema of the document, as shipped in `assets/config.schema.json`.
    pub fn json_schema() -> String {
        schema_text::<Config>()
    }

    /// The controllers' names, `pd, smc, l2`.
    pub fn controller_names(&self) -> String {
        self.controllers
            .iter()
            .map(|k| k.name())
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// A document type's JSON Schema as shipped: pretty, with a trailing newline.
pub fn schema_text<T: schemars::JsonSchema>() -> String {
    let schema = schemars::schema_for!(T);
    #[expect(
        clippy::expect_used,
        reason = "a schema is a JSON value already: serialising it cannot fail"
    )]
    let mut text = serde_json::to_string_pretty(&schema).expect("a schema serialises");
    text.push('\n');
    text
}
