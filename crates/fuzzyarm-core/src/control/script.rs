//! A student's law: `fn control(x)` in Rhai (issue 32, beyond the paper).
//!
//! Each evaluation hands the script a map `x` of the step's state and the nominal model's terms
//! (see [`ScriptedLaw::compute_n`]) and reads its torque back. The script may keep a `state` map
//! from one call to the next; it is the law's, so a run's snapshot (a fork, a scrub) keeps it
//! and a reset forgets it. The built-in per-joint observer can run beside the script and hand
//! it its estimate as `x.dhat`.
//!
//! A script that fails (a runtime fault, a wrong return value, the sandbox's limits) leaves a
//! non-finite torque and its [`fault`](ScriptedLaw::fault), which the simulation reports as the
//! run's divergence: the run stops with when and why, and the others go on.

use rhai::{Dynamic, Map};

use super::gains::ControlParameters;
use super::law::{ControlInput, ControlOutput, Controller, TrackingErrors, observe};
use super::observer::{BasisEvaluation, FuzzyObserver, ObserverError, Structure, WeightUpdate};
use crate::linalg::ZERO_VECTOR;
use crate::model::arm::{self, ArmData, ArmModel};
use crate::script::{self, Entry, Script, ScriptError};

/// Named signals a script may return to plot.
pub const MAX_SIGNALS: usize = 4;

#[derive(Clone)]
pub struct ScriptedLaw {
    nominal: ArmModel,
    data: ArmData,
    script: Script,
    /// The gains the sliders set, handed to the script as `x.gains`.
    gains: Dynamic,
    c: f64,
    observer: Option<FuzzyObserver>,
    /// What the last step-start call returned as `state` (an empty map before the first).
    state: Dynamic,
    /// The named signals in the order the script first returned them, and their last values.
    signal_names: Vec<String>,
    signal_values: [f64; MAX_SIGNALS],
    fault: Option<String>,
}

impl ScriptedLaw {
    pub fn new(
        nominal: &ArmModel,
        parameters: &ControlParameters,
        basis: BasisEvaluation,
    ) -> Result<Self, LawError> {
        let settings = parameters.script.as_ref().ok_or(LawError::MissingScript)?;
        let script = Script::compile(&settings.source, Entry::Control)?;
        let observer = settings
            .observer
            .then(|| {
                FuzzyObserver::new(
                    Structure::PerJoint,
                    nominal.dof(),
                    &parameters.observer,
                    basis,
                )
            })
            .transpose()?;
        Ok(Self {
            nominal: nominal.clone(),
            data: ArmData::new(nominal),
            script,
            gains: gains_map(parameters),
            c: parameters.c,
            observer,
            state: Dynamic::from_map(Map::new()),
            signal_names: Vec::new(),
            signal_values: [0.0; MAX_SIGNALS],
            fault: None,
        })
    }

    /// Why the script stopped the run, with the time of the call that failed.
    pub fn fault(&self) -> Option<&str> {
        self.fault.as_deref()
    }

    /// The signals the script returned at its last call, by name.
    pub fn signals(&self) -> impl ExactSizeIterator<Item = (&str, f64)> + Clone {
        self.signal_names
            .iter()
            .map(String::as_str)
            .zip(self.signal_values)
    }

    /// The torque of `fn control(x)`, with `x` holding `t`, `q`, `dq`, `qd`, `dqd`, `ddqd`, `e`,
    /// `de`, `s` (Eq. 6), the nominal `M`, `C` (rows) and `G` at `(q, q')`, `dt` (the control
    /// period, or the step under continuous evaluation), `gains` (the sliders'), `state` and,
    /// with the observer, `dhat`.
    pub(crate) fn compute_n<const N: usize>(
        &mut self,
        input: &ControlInput,
        out: &mut ControlOutput,
    ) {
        out.estimate = ZERO_VECTOR;
        if self.fault.is_some() {
            out.tau = [f64::NAN; crate::linalg::MAX_JOINTS];
            return;
        }
        let errors = TrackingErrors::new(N, (input.q, input.dq), input.reference, self.c);
        if let Some(observer) = &mut self.observer {
            observe(observer, input, &errors, &mut out.estimate);
        }
        let x = self.argument::<N>(input, &errors, &out.estimate);
        // A call at a step's start (or sampled) is the one whose state goes on; an RK4 stage's
        // call in between sees the same state and its returned state is dropped.
        let keeps_state =
            !matches!(input.update, WeightUpdate::Rk4Stage { stage, .. } if stage > 0);
        let outcome = self
            .script
            .call(x)
            .map_err(|error| error.to_string())
            .and_then(|value| self.read_output::<N>(value, keeps_state, &mut out.tau));
        if let Err(reason) = outcome {
            self.fault = Some(format!(
                "the script's fn control(x) failed at t = {:.4} s: {reason}",
                input.t
            ));
            out.tau = [f64::NAN; crate::linalg::MAX_JOINTS];
        }
    }

    fn argument<const N: usize>(
        &mut self,
        input: &ControlInput,
        errors: &TrackingErrors,
        estimate: &crate::linalg::JointVector,
    ) -> Dynamic {
        arm::kinematics(&self.nominal, &mut self.data, input.q);
        arm::mass_matrix(&self.nominal, &mut self.data);
        arm::coriolis_matrix(&self.nominal, &mut self.data, input.dq);
        arm::gravity_torque(&self.nominal, &mut self.data);
        let terms = self.data.terms();
        let reference = input.reference;
        let mut x = Map::new();
        let mut put = |name: &str, value: Dynamic| {
            x.insert(name.into(), value);
        };
        put("t", Dynamic::from_float(input.t));
        put("q", script::array(&input.q[..N]));
        put("dq", script::array(&input.dq[..N]));
        put("qd", script::array(&reference.position[..N]));
        put("dqd", script::array(&reference.velocity[..N]));
        put("ddqd", script::array(&reference.acceleration[..N]));
        put("e", script::array(&errors.e[..N]));
        put("de", script::array(&errors.de[..N]));
        put("s", script::array(&errors.s[..N]));
        put("M", script::rows(N, &terms.mass));
        put("C", script::rows(N, &terms.coriolis));
        put("G", script::array(&terms.gravity[..N]));
        let dt = match input.update {
            WeightUpdate::Sampled { period } => period,
            WeightUpdate::Rk4Stage { dt, .. } => dt,
        };
        put("dt", Dynamic::from_float(dt));
        put("gains", self.gains.clone());
        put("state", self.state.clone());
        if self.observer.is_some() {
            put("dhat", script::array(&estimate[..N]));
        }
        Dynamic::from_map(x)
    }

    /// `tau` from what the script returned: an array of N numbers, or a map with `tau` and
    /// optionally `signals` and `state`.
    fn read_output<const N: usize>(
        &mut self,
        value: Dynamic,
        keeps_state: bool,
        tau: &mut crate::linalg::JointVector,
    ) -> Result<(), String> {
        *tau = ZERO_VECTOR;
        // The signals of the step start's call, as its torque and state; one it leaves out
        // is NaN until it comes back.
        if keeps_state {
            self.signal_values = [f64::NAN; MAX_SIGNALS];
        }
        if value.is_array() {
            return script::read_numbers(&value, "tau", &mut tau[..N]);
        }
        let returned = script::read_map(&value, "fn control(x)'s result (tau, or a map with tau)")?;
        for key in returned.keys() {
            if !["tau", "signals", "state"].contains(&key.as_str()) {
                return Err(format!(
                    "the result has `{key}`: only tau, signals and state are read"
                ));
            }
        }
        let Some(torque) = returned.get("tau") else {
            return Err("the result's map has no tau".to_string());
        };
        script::read_numbers(torque, "tau", &mut tau[..N])?;
        if keeps_state && let Some(signals) = returned.get("signals") {
            self.read_signals(signals)?;
        }
        if keeps_state && let Some(state) = returned.get("state") {
            script::read_map(state, "state")?;
            self.state = state.clone();
        }
        Ok(())
    }

    fn read_signals(&mut self, signals: &Dynamic) -> Result<(), String> {
        let signals = script::read_map(signals, "signals")?;
        for (name, value) in &signals {
            let Some(v) = script::number(value) else {
                return Err(format!(
                    "signals.{name} is {}, not a number",
                    value.type_name()
                ));
            };
            let slot = match self
                .signal_names
                .iter()
                .position(|known| known == name.as_str())
            {
                Some(slot) => slot,
                None if self.signal_names.len() < MAX_SIGNALS => {
                    if !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
                        return Err(format!(
                            "signals.{name}: a signal's name is letters, digits and _"
                        ));
                    }
                    self.signal_names.push(name.to_string());
                    self.signal_names.len() - 1
                }
                None => {
                    return Err(format!(
                        "signals.{name}: a script plots at most {MAX_SIGNALS} signals ({})",
                        self.signal_names.join(", ")
                    ));
                }
            };
            self.signal_values[slot] = v;
        }
        Ok(())
    }
}

/// The gains as the script sees them, `x.gains`: `c`, `kp`, `kd`, `k`, `boundary_layer`,
/// `lambda` and `beta`.
fn gains_map(parameters: &ControlParameters) -> Dynamic {
    let mut gains = Map::new();
    let number = Dynamic::from_float;
    gains.insert("c".into(), number(parameters.c));
    gains.insert("kp".into(), script::array(&parameters.pd.kp));
    gains.insert("kd".into(), script::array(&parameters.pd.kd));
    gains.insert("k".into(), number(parameters.smc.k));
    gains.insert(
        "boundary_layer".into(),
        number(parameters.smc.boundary_layer),
    );
    gains.insert("lambda".into(), number(parameters.l2.lambda));
    gains.insert("beta".into(), number(parameters.observer.beta));
    Dynamic::from_map(gains)
}

impl Controller for ScriptedLaw {
    fn set_gains(&mut self, parameters: &ControlParameters) {
        self.c = parameters.c;
        self.gains = gains_map(parameters);
        if let Some(observer) = &mut self.observer {
            observer.set_adaptation(&parameters.observer);
        }
    }

    fn reset(&mut self) {
        if let Some(observer) = &mut self.observer {
            observer.reset();
        }
        self.state = Dynamic::from_map(Map::new());
        self.signal_names.clear();
        self.signal_values = [0.0; MAX_SIGNALS];
        self.fault = None;
    }

    fn observer(&self) -> Option<&FuzzyObserver> {
        self.observer.as_ref()
    }
}

/// Why a law could not be built: its observer's rules, or its script.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LawError {
    #[error(transparent)]
    Observer(#[from] ObserverError),
    #[error("controllers names script, but control.script (its source) is missing")]
    MissingScript,
    #[error("control.script.source: {0}")]
    Script(#[from] ScriptError),
}
