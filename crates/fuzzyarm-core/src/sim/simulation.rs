//! One controller on one scenario, stepped with fixed-step RK4 on the augmented state
//! `(q, q', observer weights)`.
//!
//! The per-step loop allocates nothing: every buffer is sized when the simulation is built. The
//! batch [`run`] and the incremental [`Simulation::step`] are the same code, so an app stepping
//! frame by frame gets the batch results.

use crate::config::{Config, Evaluation};
use crate::control::{
    self, ControlInput, ControlOutput, Controller, ControllerKind, Law, TrackingErrors,
    WeightUpdate, observer::BasisEvaluation,
};
use crate::linalg::{
    JointVector, MAX_JOINTS, NotPositiveDefinite, ZERO_VECTOR, quadratic_form, with_dof,
};
use crate::metrics::{L2Account, Metrics, MetricsAccumulator};
use crate::model::arm::{self, ArmData, ArmModel, DynamicsKernel, InertiaBounds};
use crate::model::plant::Plant;
use crate::sim::limits::{self, LimitWarning};
use crate::sim::recorder::Recorder;
use crate::sim::stability::{self, StabilityReport};
use crate::trajectory::{JointReference, Plan};
use crate::trig::CellSinCos;
use serde::Serialize;
use web_time::Instant;

/// Why a simulation could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BuildError {
    #[error(transparent)]
    Config(#[from] crate::config::ConfigError),
    #[error("arm: {0}")]
    Arm(#[from] crate::model::ArmError),
    #[error(transparent)]
    Law(#[from] control::LawError),
    #[error("trajectory: {0}")]
    Reference(#[from] crate::script::ScriptError),
}

/// A run that stopped because the state left the physically meaningful range.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize, thiserror::Error)]
#[error("diverged at t = {time:.4} s: {reason}")]
pub struct Divergence {
    /// Simulated time of the last good state, s.
    pub time: f64,
    /// Which quantity and why, e.g. "joint 2 velocity is 1.3e3 rad/s, beyond the 1000 rad/s
    /// bound", in English; a failed script's own message.
    pub reason: String,
    /// The same as data when the simulator found it (`None` for a script's failure and for
    /// reasons made elsewhere), so the app can say it in the reader's language. Always
    /// written: a batch worker's replies are postcard, which reads fields by position.
    #[serde(default)]
    pub breach: Option<Breach>,
}

/// What left the physically meaningful range; `Display` is the English of
/// [`Divergence::reason`]. Joints count from 1.
// Externally tagged (serde's default): postcard, a batch worker's format, cannot read a tag
// inside the fields.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Breach {
    TorqueNotFinite {
        joint: usize,
    },
    MassMatrix,
    PositionNotFinite {
        joint: usize,
    },
    VelocityNotFinite {
        joint: usize,
    },
    /// `|q'|` beyond `simulation.max_velocity`, rad/s.
    VelocityBound {
        joint: usize,
        velocity: f64,
        bound: f64,
    },
}

impl std::fmt::Display for Breach {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Breach::TorqueNotFinite { joint } => write!(f, "joint {joint} torque is not finite"),
            Breach::MassMatrix => f.write_str("the plant's mass matrix is not positive definite"),
            Breach::PositionNotFinite { joint } => {
                write!(f, "joint {joint} position is not finite")
            }
            Breach::VelocityNotFinite { joint } => {
                write!(f, "joint {joint} velocity is not finite")
            }
            Breach::VelocityBound {
                joint,
                velocity,
                bound,
            } => write!(
                f,
                "joint {joint} velocity is {velocity:.3e} rad/s, beyond the {bound} rad/s bound (simulation.max_velocity)"
            ),
        }
    }
}

/// Where a simulation stands.
#[derive(Debug, Clone, PartialEq)]
pub enum Status {
    Running,
    Diverged(Divergence),
}

/// Options that are not part of the configuration document.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SimulationOptions {
    /// Samples the recorder keeps (default: the whole horizon at the record rate).
    pub record_capacity: Option<usize>,
    /// A batch run: the metrics only (a sweep cell, a tuner's evaluation). Nothing is recorded,
    /// and what only the recorder reads (its L2 account, V, the weights' norm) is not computed;
    /// the metrics are those of a full run to the bit.
    pub metrics_only: bool,
    /// Fast separable basis (default) or the paper's plain formula (for tests).
    pub basis: BasisEvaluation,
    /// The two-link closed form (default) or the general dynamics (for tests).
    pub dynamics: DynamicsKernel,
}

/// The integrated state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    pub step: u64,
    pub q: JointVector,
    pub dq: JointVector,
}

/// One RK4 stage's derivative of `(q, q')` over the step's `N` joints: the stage state's
/// velocity and the plant's acceleration there.
struct StageDerivative<const N: usize> {
    velocity: [f64; N],
    acceleration: [f64; N],
}

impl<const N: usize> StageDerivative<N> {
    /// The next stage's state, `h` along this derivative from the step start `(q, q')`; the
    /// joints past `N` stay zero.
    #[inline(always)]
    fn advance(&self, q: &JointVector, dq: &JointVector, h: f64) -> (JointVector, JointVector) {
        let mut q_stage = ZERO_VECTOR;
        let mut dq_stage = ZERO_VECTOR;
        for j in 0..N {
            q_stage[j] = q[j] + h * self.velocity[j];
            dq_stage[j] = dq[j] + h * self.acceleration[j];
        }
        (q_stage, dq_stage)
    }
}

/// One controller on one scenario: what the build fixed, the configuration in effect, the
/// plant and the controller, the integrated state, the step's workspace and what the run
/// produced (as Pinocchio keeps a read-only model apart from its mutable data). The fields are
/// the `sim` module's: `snapshot.rs` implements the snapshot and the restore, `live.rs` the
/// live change.
pub struct Simulation {
    pub(super) setup: Setup,
    /// The configuration in effect (a live change replaces it) and its step-size prediction.
    pub(super) config: Config,
    pub(super) stability: StabilityReport,
    /// The true plant (a live change sets its friction).
    pub(super) plant: Plant,
    pub(super) controller: Law,
    pub(super) state: State,
    /// Controller output held over the control period (sampled), or at the step start.
    pub(super) held: ControlOutput,
    pub(super) workspace: Workspace,
    pub(super) outputs: Outputs,
    pub(super) status: Status,
}

/// What the build fixed, until a restart rebuilds it: the law, the time grid, the nominal
/// model, the reference trajectory and the initial state.
pub(super) struct Setup {
    pub(super) kind: ControllerKind,
    pub(super) options: SimulationOptions,
    pub(super) joints: usize,
    pub(super) dt: f64,
    pub(super) steps_per_control: u64,
    pub(super) steps_per_record: u64,
    /// The controller's model of the arm (read-only; its workspace is `nominal_data`).
    pub(super) nominal: ArmModel,
    pub(super) plan: Plan,
    pub(super) initial: State,
    /// How light the true plant's arm gets over its configurations.
    pub(super) inertia_bounds: InertiaBounds,
}

/// What every step overwrites: the dynamics' workspaces, the references and a stage's output.
pub(super) struct Workspace {
    /// The dynamics algorithms' data for the plant's arm and for the nominal model.
    pub(super) plant_data: ArmData,
    pub(super) nominal_data: ArmData,
    /// The reference at the step start, and at an RK4 stage (continuous evaluation).
    pub(super) reference: JointReference,
    pub(super) stage_reference: JointReference,
    /// The trajectory's phase per joint (see [`CellSinCos`]).
    pub(super) reference_phases: [CellSinCos; MAX_JOINTS],
    /// The controller's output at an RK4 stage (continuous evaluation).
    pub(super) stage_output: ControlOutput,
    /// Why a scripted reference failed (the run stops).
    pub(super) reference_fault: Option<String>,
}

impl Workspace {
    /// The reference at `t` into the step start's slot, or an RK4 stage's; its first fault
    /// is kept.
    #[inline(always)]
    fn evaluate_reference<const N: usize>(&mut self, plan: &Plan, t: f64, stage: bool) {
        let slot = match stage {
            true => &mut self.stage_reference,
            false => &mut self.reference,
        };
        if let Err(fault) = plan.evaluate_n::<N>(t, &mut self.reference_phases, slot) {
            self.reference_fault.get_or_insert(fault);
        }
    }
}

/// What the run has produced so far.
pub(super) struct Outputs {
    pub(super) recorder: Recorder,
    pub(super) metrics: MetricsAccumulator,
    /// The L2 bound's running account for the recorder (the metrics keep their own over the
    /// horizon); None for PD and SMC.
    pub(super) l2: Option<L2Account>,
    /// Wall time spent stepping, s.
    pub(super) wall_seconds: f64,
}

impl Simulation {
    /// Builds a simulation of `kind` on a validated copy of `config`.
    pub fn new(config: &Config, kind: ControllerKind) -> Result<Self, BuildError> {
        Self::with_options(config, kind, SimulationOptions::default())
    }

    pub fn with_options(
        config: &Config,
        kind: ControllerKind,
        options: SimulationOptions,
    ) -> Result<Self, BuildError> {
        config.validate()?;
        let joints = config.dof();
        let mut nominal = config.arm.model()?;
        nominal.set_kernel(options.dynamics);
        let mut plant = Plant::new(&nominal, &config.plant)?;
        plant.arm.set_kernel(options.dynamics);
        let controller = Law::build(kind, &nominal, &config.control, options.basis)?;
        let sim = &config.simulation;
        let capacity = match options.metrics_only {
            true => 0,
            false => options
                .record_capacity
                .unwrap_or((sim.horizon * sim.record_rate).ceil() as usize + 1),
        };
        let mut initial = State {
            step: 0,
            q: ZERO_VECTOR,
            dq: ZERO_VECTOR,
        };
        initial.q[..config.initial.q.len()].copy_from_slice(&config.initial.q);
        initial.dq[..config.initial.dq.len()].copy_from_slice(&config.initial.dq);
        // Depends on the plant's arm only, which live changes never alter: computed once.
        let inertia_bounds = arm::inertia_bounds(&plant.arm);
        let stability = stability::predict(config, &inertia_bounds, kind);
        let plan = Plan::new(
            &nominal,
            &config.trajectory,
            config.path.as_ref(),
            &initial.q,
        )?;
        let workspace = Workspace {
            plant_data: ArmData::new(&plant.arm),
            nominal_data: ArmData::new(&nominal),
            reference: JointReference::default(),
            stage_reference: JointReference::default(),
            reference_phases: [CellSinCos::default(); MAX_JOINTS],
            stage_output: ControlOutput::default(),
            reference_fault: None,
        };
        Ok(Self {
            setup: Setup {
                kind,
                options,
                joints,
                dt: sim.dt,
                steps_per_control: sim.steps_per_control() as u64,
                steps_per_record: sim.steps_per_record() as u64,
                nominal,
                plan,
                initial,
                inertia_bounds,
            },
            config: config.clone(),
            stability,
            plant,
            controller,
            state: initial,
            held: ControlOutput::default(),
            workspace,
            outputs: Outputs {
                recorder: Recorder::new(joints, capacity),
                metrics: Self::new_metrics(config, kind),
                l2: Self::new_l2_account(config, kind).filter(|_| !options.metrics_only),
                wall_seconds: 0.0,
            },
            status: Status::Running,
        })
    }

    fn new_metrics(config: &Config, kind: ControllerKind) -> MetricsAccumulator {
        let sim = &config.simulation;
        MetricsAccumulator::new(
            config.dof(),
            sim.dt,
            sim.horizon_steps(),
            sim.settle_time,
            config.control.observes(kind),
            Self::new_l2_account(config, kind),
        )
    }

    /// The bound's account for the laws of Eq. 12 and a script: |s|^2 at every step, d at
    /// every sample.
    fn new_l2_account(config: &Config, kind: ControllerKind) -> Option<L2Account> {
        let sim = &config.simulation;
        kind.has_l2_account()
            .then(|| L2Account::new(sim.dt, sim.steps_per_record() as f64 * sim.dt))
    }

    pub fn kind(&self) -> ControllerKind {
        self.setup.kind
    }

    pub fn config(&self) -> &Config {
        &self.config
    }

    pub fn time(&self) -> f64 {
        self.state.step as f64 * self.setup.dt
    }

    pub fn state(&self) -> &State {
        &self.state
    }

    pub fn status(&self) -> &Status {
        &self.status
    }

    pub fn stability(&self) -> &StabilityReport {
        &self.stability
    }

    pub fn recorder(&self) -> &Recorder {
        &self.outputs.recorder
    }

    pub fn controller(&self) -> &dyn Controller {
        self.controller.controller()
    }

    /// The arm's joint limits (a URDF's) that the recorded run went beyond.
    pub fn limit_warnings(&self) -> Vec<LimitWarning> {
        limits::limit_warnings(&self.setup.nominal, &self.outputs.recorder)
    }

    /// What resolving the configuration's tool path warned of (none for joint trajectories).
    pub fn path_warnings(&self) -> &[crate::trajectory::PathWarning] {
        self.setup.plan.warnings()
    }

    /// The true plant's arm (for drawing).
    pub fn plant_arm(&self) -> &ArmModel {
        &self.plant.arm
    }

    /// The desired joint positions at `t` (any time: the view frames what the arm will do).
    pub fn desired_at(&self, t: f64) -> JointVector {
        let mut reference = JointReference::default();
        let mut phases = [CellSinCos::default(); MAX_JOINTS];
        match self.setup.plan.evaluate(t, &mut phases, &mut reference) {
            Ok(()) => reference.position,
            // A failed script's reference: where the arm started, for drawing.
            Err(_) => self.setup.initial.q,
        }
    }

    /// Whether the metrics window `[0, horizon]` is complete.
    pub fn horizon_reached(&self) -> bool {
        self.state.step >= self.config.simulation.horizon_steps()
    }

    /// The figures over `[0, min(t, horizon)]`.
    pub fn metrics(&self) -> Metrics {
        self.outputs.metrics.metrics(self.outputs.wall_seconds)
    }

    /// Back to t = 0 with the same configuration: state, weights, recorder and metrics.
    pub fn reset(&mut self) {
        self.state = self.setup.initial;
        self.controller.reset();
        self.plant.forget_script_sample();
        self.workspace.reference_fault = None;
        self.held = ControlOutput::default();
        self.outputs.recorder.clear();
        self.outputs.metrics = Self::new_metrics(&self.config, self.setup.kind);
        self.outputs.l2 = Self::new_l2_account(&self.config, self.setup.kind)
            .filter(|_| !self.setup.options.metrics_only);
        self.status = Status::Running;
        self.outputs.wall_seconds = 0.0;
    }

    /// Runs to the end of the horizon (or the divergence).
    pub fn run(&mut self) -> Result<(), Divergence> {
        let remaining = self
            .config
            .simulation
            .horizon_steps()
            .saturating_sub(self.state.step);
        self.step(remaining).map(|_| ())
    }

    /// Advances `steps` integration steps; returns how many were taken. A diverged simulation
    /// takes none and returns its divergence again.
    pub fn step(&mut self, steps: u64) -> Result<u64, Divergence> {
        if let Status::Diverged(divergence) = &self.status {
            return Err(divergence.clone());
        }
        let started = Instant::now();
        let mut taken = 0;
        let mut outcome = Ok(());
        while taken < steps {
            outcome = self.step_once();
            if outcome.is_err() {
                break;
            }
            taken += 1;
        }
        self.outputs.wall_seconds += started.elapsed().as_secs_f64();
        match outcome {
            Ok(()) => Ok(taken),
            Err(divergence) => {
                self.status = Status::Diverged(divergence.clone());
                Err(divergence)
            }
        }
    }

    /// The plant's acceleration for a torque at one RK4 stage state (its `N` joints: the step
    /// reads no more). Inlined: a call's prologue and epilogue were a fifth of its cost.
    #[inline(always)]
    fn plant_acceleration<const N: usize>(
        &mut self,
        t: f64,
        q: &JointVector,
        dq: &JointVector,
        tau: &JointVector,
    ) -> Result<[f64; N], NotPositiveDefinite> {
        let disturbance = self.plant.disturbance_n::<N>(t, dq);
        let mut net = ZERO_VECTOR;
        for j in 0..N {
            net[j] = tau[j] - disturbance[j];
        }
        // A push acts as tau_push = J' F beside the controller's torque (its d: -J' F).
        (self.plant).add_push_torque(t, q, &mut self.workspace.plant_data, &mut net);
        arm::forward_dynamics(&self.plant.arm, &mut self.workspace.plant_data, q, dq, &net)?;
        let acceleration = &self.workspace.plant_data.terms().acceleration;
        Ok(std::array::from_fn(|j| acceleration[j]))
    }

    /// The torque at one RK4 stage, evaluated afresh (continuous evaluation; sampled, the step
    /// holds the step's sample instead).
    #[inline]
    fn continuous_torque<const N: usize>(
        &mut self,
        stage: usize,
        t: f64,
        q: &JointVector,
        dq: &JointVector,
    ) -> JointVector {
        self.workspace
            .evaluate_reference::<N>(&self.setup.plan, t, true);
        let input = ControlInput {
            t,
            q,
            dq,
            reference: &self.workspace.stage_reference,
            update: WeightUpdate::Rk4Stage {
                stage,
                dt: self.setup.dt,
            },
        };
        (self.controller).compute_n::<N>(&input, &mut self.workspace.stage_output);
        if stage == 0 {
            self.held = self.workspace.stage_output;
        }
        self.workspace.stage_output.tau
    }

    fn step_once(&mut self) -> Result<(), Divergence> {
        with_dof!(self.setup.joints, self.step_once_n())
    }

    /// One RK4 step for the compile-time joint count `N`: the stage loops unroll.
    #[inline(always)]
    fn step_once_n<const N: usize>(&mut self) -> Result<(), Divergence> {
        let dt = self.setup.dt;
        let step = self.state.step;
        let t = step as f64 * dt;
        let (q, dq) = (self.state.q, self.state.dq);
        let sampled = self.config.simulation.evaluation == Evaluation::Sampled;
        self.start_step::<N>(step, t, &q, &dq, sampled);
        if self.plant.fault().is_some() || self.workspace.reference_fault.is_some() {
            // Before the metrics read the failed script's NaN.
            return Err(self.diverged(None));
        }

        // Stage 0 at the step start: its values feed the metrics and the recorder, which read
        // the plant's terms there, so before stage 1 overwrites them.
        let (tau0, k1) = self.rk4_stage::<N>(0, t, &q, &dq, sampled)?;
        self.account_step_start::<N>(step, t, &q, &dq, &tau0, &k1.acceleration);
        let half = 0.5 * dt;
        let (q2, dq2) = k1.advance(&q, &dq, half);
        let (_, k2) = self.rk4_stage::<N>(1, t + half, &q2, &dq2, sampled)?;
        let (q3, dq3) = k2.advance(&q, &dq, half);
        let (_, k3) = self.rk4_stage::<N>(2, t + half, &q3, &dq3, sampled)?;
        let (q4, dq4) = k3.advance(&q, &dq, dt);
        let (_, k4) = self.rk4_stage::<N>(3, t + dt, &q4, &dq4, sampled)?;

        let sixth = dt / 6.0;
        let (v1, v2, v3, v4) = (&k1.velocity, &k2.velocity, &k3.velocity, &k4.velocity);
        let next_q: [f64; N] =
            std::array::from_fn(|j| q[j] + sixth * (v1[j] + 2.0 * v2[j] + 2.0 * v3[j] + v4[j]));
        let (a1, a2, a3, a4) = (
            &k1.acceleration,
            &k2.acceleration,
            &k3.acceleration,
            &k4.acceleration,
        );
        let next_dq: [f64; N] =
            std::array::from_fn(|j| dq[j] + sixth * (a1[j] + 2.0 * a2[j] + 2.0 * a3[j] + a4[j]));
        self.check_next_state::<N>(&next_q, &next_dq)?;
        // A diverging step leaves the state where it was; the joints past N stay as they are.
        self.state.q[..N].copy_from_slice(&next_q);
        self.state.dq[..N].copy_from_slice(&next_dq);
        self.state.step = step + 1;
        Ok(())
    }

    /// The step's reference, and the controller's sample when one is due (sampled evaluation):
    /// what every stage of the step reads.
    #[inline(always)]
    fn start_step<const N: usize>(
        &mut self,
        step: u64,
        t: f64,
        q: &JointVector,
        dq: &JointVector,
        sampled: bool,
    ) {
        self.workspace
            .evaluate_reference::<N>(&self.setup.plan, t, false);
        self.plant.sample_script::<N>(t, q, dq);
        // A torque sampled at every step (the paper's) skips the division.
        if sampled
            && (self.setup.steps_per_control == 1
                || step.is_multiple_of(self.setup.steps_per_control))
        {
            let period = self.setup.steps_per_control as f64 * self.setup.dt;
            let input = ControlInput {
                t,
                q,
                dq,
                reference: &self.workspace.reference,
                update: WeightUpdate::Sampled { period },
            };
            self.controller.compute_n::<N>(&input, &mut self.held);
        }
    }

    /// One RK4 stage at the stage state `(t, q, q')`: its torque (sampled, the step's held
    /// sample; continuous, evaluated afresh) and the derivative of `(q, q')` it gives. Stage 0's
    /// torque is checked before the plant sees it; a later stage's shows in the next state.
    #[inline(always)]
    fn rk4_stage<const N: usize>(
        &mut self,
        stage: usize,
        t: f64,
        q: &JointVector,
        dq: &JointVector,
        sampled: bool,
    ) -> Result<(JointVector, StageDerivative<N>), Divergence> {
        let tau = if sampled {
            self.held.tau
        } else {
            self.continuous_torque::<N>(stage, t, q, dq)
        };
        if stage == 0
            && let Some(j) = (0..N).find(|&j| !tau[j].is_finite())
        {
            return Err(self.diverged(Some(Breach::TorqueNotFinite { joint: j + 1 })));
        }
        // Built only when a run diverges: the step's hot path carries a zero-sized error.
        let acceleration = self
            .plant_acceleration::<N>(t, q, dq, &tau)
            .map_err(|_: NotPositiveDefinite| self.diverged(Some(Breach::MassMatrix)))?;
        let derivative = StageDerivative {
            velocity: std::array::from_fn(|j| dq[j]),
            acceleration,
        };
        Ok((tau, derivative))
    }

    /// The step-start sample's share of the metrics, the L2 account and (at the record rate)
    /// the recorder, from stage 0's torque `tau0` and acceleration `a1`.
    #[inline(always)]
    fn account_step_start<const N: usize>(
        &mut self,
        step: u64,
        t: f64,
        q: &JointVector,
        dq: &JointVector,
        tau0: &JointVector,
        a1: &[f64; N],
    ) {
        let reference = &self.workspace.reference;
        let errors = TrackingErrors::new(N, (q, dq), reference, self.config.control.c);
        self.outputs.metrics.step_n::<N>(step, &errors, tau0);
        if let Some(l2) = &mut self.outputs.l2 {
            l2.add_sliding::<N>(&errors.s);
        }
        if step.is_multiple_of(self.setup.steps_per_record) {
            let mut acceleration = ZERO_VECTOR;
            acceleration[..N].copy_from_slice(a1);
            let d = self.sample_metrics(step, q, dq, tau0, &acceleration, &errors);
            if !self.setup.options.metrics_only {
                self.record(t, q, dq, tau0, &d, &errors);
            }
        }
    }

    /// Whether the step's result is a state to go on from: finite, and within the velocity
    /// bound.
    #[inline(always)]
    fn check_next_state<const N: usize>(
        &self,
        next_q: &[f64; N],
        next_dq: &[f64; N],
    ) -> Result<(), Divergence> {
        let bound = self.config.simulation.max_velocity;
        for j in 0..N {
            if !next_q[j].is_finite() {
                return Err(self.diverged(Some(Breach::PositionNotFinite { joint: j + 1 })));
            }
            if !next_dq[j].is_finite() {
                return Err(self.diverged(Some(Breach::VelocityNotFinite { joint: j + 1 })));
            }
            if next_dq[j].abs() > bound {
                return Err(self.diverged(Some(Breach::VelocityBound {
                    joint: j + 1,
                    velocity: next_dq[j],
                    bound,
                })));
            }
        }
        Ok(())
    }

    /// A divergence in the current step, dated at its start (the last good state). A script
    /// that failed is the reason: the reference's first (a scripted law fails on its NaN).
    #[cold]
    fn diverged(&self, breach: Option<Breach>) -> Divergence {
        let fault = (self.workspace.reference_fault.as_deref())
            .or(self.controller.fault())
            .or(self.plant.fault());
        let (reason, breach) = match (fault, breach) {
            (Some(fault), _) => (fault.to_string(), None),
            (None, Some(breach)) => (breach.to_string(), Some(breach)),
            (None, None) => (String::new(), None),
        };
        Divergence {
            time: self.time(),
            reason,
            breach,
        }
    }

    /// The metrics' share of a step-start sample; returns the true total disturbance relative
    /// to the nominal model, `d = tau - M0 q'' - C0 q' - G0` (Eq. 1), with `a1` the true
    /// acceleration there.
    fn sample_metrics(
        &mut self,
        step: u64,
        q: &JointVector,
        dq: &JointVector,
        tau: &JointVector,
        a1: &JointVector,
        errors: &TrackingErrors,
    ) -> JointVector {
        let n = self.setup.joints;
        let nominal_torque = arm::inverse_dynamics(
            &self.setup.nominal,
            &mut self.workspace.nominal_data,
            q,
            dq,
            a1,
        );
        let mut d = ZERO_VECTOR;
        for j in 0..n {
            d[j] = tau[j] - nominal_torque[j];
        }
        if step == 0 {
            // nominal_data holds M0(q(0)) from the inverse dynamics above.
            let start = quadratic_form(n, &self.workspace.nominal_data.terms().mass, &errors.s);
            self.outputs
                .l2
                .iter_mut()
                .for_each(|l2| l2.set_start(start));
            if let Some(l2) = self.outputs.metrics.l2_account() {
                l2.set_start(start);
            }
        }
        let lambda = self.config.control.l2.lambda;
        self.outputs
            .metrics
            .sample(step, lambda, &d, &self.held.estimate);
        d
    }
}

/// Everything a finished batch run produces.
#[derive(Debug, Clone)]
pub struct RunOutput {
    pub kind: ControllerKind,
    pub metrics: Metrics,
    pub recorder: Recorder,
    pub stability: StabilityReport,
    /// Set if the run stopped early; the metrics and recorder hold what came before.
    pub divergence: Option<Divergence>,
    /// The URDF's joint limits the run went beyond.
    pub limit_warnings: Vec<LimitWarning>,
    /// What resolving the tool path warned of.
    pub path_warnings: Vec<crate::trajectory::PathWarning>,
}

/// Runs `kind` on `config` over the horizon.
pub fn run(config: &Config, kind: ControllerKind) -> Result<RunOutput, BuildError> {
    run_with(config, kind, SimulationOptions::default())
}

pub fn run_with(
    config: &Config,
    kind: ControllerKind,
    options: SimulationOptions,
) -> Result<RunOutput, BuildError> {
    let mut simulation = Simulation::with_options(config, kind, options)?;
    let divergence = simulation.run().err();
    Ok(RunOutput {
        kind,
        metrics: simulation.metrics(),
        stability: simulation.stability.clone(),
        limit_warnings: simulation.limit_warnings(),
        path_warnings: simulation.path_warnings().to_vec(),
        recorder: simulation.outputs.recorder,
        divergence,
    })
}

/// What a batch run reports (a sweep cell, a tuner's evaluation): no recorder.
#[derive(Debug, Clone)]
pub struct BatchOutput {
    pub kind: ControllerKind,
    pub metrics: Metrics,
    pub stability: StabilityReport,
    /// Set if the run stopped early; the metrics hold what came before.
    pub divergence: Option<Divergence>,
}

/// Runs `kind` on `config` over the horizon for its metrics alone
/// ([`SimulationOptions::metrics_only`]): the metrics of [`run`] to the bit.
pub fn run_metrics(config: &Config, kind: ControllerKind) -> Result<BatchOutput, BuildError> {
    let options = SimulationOptions {
        metrics_only: true,
        ..SimulationOptions::default()
    };
    let mut simulation = Simulation::with_options(config, kind, options)?;
    let divergence = simulation.run().err();
    Ok(BatchOutput {
        kind,
        metrics: simulation.metrics(),
        stability: simulation.stability,
        divergence,
    })
}
