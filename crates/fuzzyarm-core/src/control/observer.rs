//! The adaptive fuzzy disturbance observers (Eq. 8-11, 13).
//!
//! The estimate is `d_hat_i = w_i . phi(x)` and the adaptive law `w_i' = -beta s_i phi(x)` (Eq. 13;
//! its sign cancels the cross term of `V = 1/2 s'Ms + 1/(2 beta) |W~|^2`; docs/model.md).
//! - **Per joint** (the paper's proposal): joint `i` has its own fuzzy system on `x_i = (e_i, s_i)`,
//!   `m x m` rules.
//! - **Conventional**: one fuzzy system on all `2n` inputs, `m^(2n)` rules, one basis shared by
//!   every joint's weight vector.
//!
//! Both walk their rules in one fused pass per evaluation: the basis value of a rule, its
//! contribution to the estimate and its weight update are computed together, and the full basis
//! vector is never stored (the conventional observer keeps only the `m^(2n-2)` products of its
//! leading inputs and the `m^2` products of the last two).

use super::modification::Modification;
use crate::check::{ANGLE, Checker, FieldError, Range, SPEED};
use crate::fuzzy::{self, MAX_MEMBERSHIPS, MIN_MEMBERSHIPS, MembershipGrid, RULE_LIMIT};
use crate::linalg::{JointVector, MAX_JOINTS};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// How an adaptive controller advances its weights at this evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WeightUpdate {
    /// Sampled control: one explicit update over `period` after computing the estimate.
    Sampled { period: f64 },
    /// Continuous control: RK4 stage `stage` (0..4) of a step of length `dt`; the weights are
    /// part of the integrated state and are committed at stage 3.
    Rk4Stage { stage: usize, dt: f64 },
}

/// Which signals feed each joint's fuzzy system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum ObserverInputs {
    /// `(e_i, s_i)`, the paper's choice.
    #[default]
    ErrorAndSliding,
    /// `(q_i, q_i')`: can represent friction `sgn(q')`, which `(e, s)` cannot.
    PositionAndVelocity,
}

/// The fuzzy observer's parameters (shared by the per-joint and the conventional structure).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ObserverParameters {
    /// Adaptation gain beta of Eq. 13 (0 freezes the weights).
    #[schemars(transform = ObserverParameters::BETA.schema())]
    pub beta: f64,
    /// Membership functions per input.
    #[schemars(range(min = MIN_MEMBERSHIPS, max = MAX_MEMBERSHIPS))]
    pub memberships: usize,
    #[serde(default)]
    pub inputs: ObserverInputs,
    /// Span of the membership centres for e, rad.
    #[schemars(transform = ANGLE.schema())]
    pub error_span: [f64; 2],
    /// Span for s, rad/s.
    #[schemars(transform = SPEED.schema())]
    pub sliding_span: [f64; 2],
    /// Span for q (state inputs), rad.
    #[schemars(transform = ANGLE.schema())]
    pub position_span: [f64; 2],
    /// Span for q' (state inputs), rad/s.
    #[schemars(transform = SPEED.schema())]
    pub velocity_span: [f64; 2],
    /// Gaussian width as a multiple of the centre spacing (default 1: width = spacing).
    #[serde(default = "one")]
    #[schemars(transform = ObserverParameters::WIDTH_FACTOR.schema())]
    pub width_factor: f64,
    /// A robust modification of Eq. 13 (beyond the paper): sigma, e-modification, projection
    /// or a dead-zone; none by default.
    #[serde(default, skip_serializing_if = "Modification::is_none")]
    pub modification: Modification,
}

fn one() -> f64 {
    1.0
}

impl ObserverParameters {
    pub const BETA: Range = Range::non_negative(1e9);
    pub const WIDTH_FACTOR: Range = Range::positive(100.0);

    /// Every field; every span too, the unused pair as well, so switching the inputs cannot
    /// reach an invalid one.
    pub fn check(&self, check: &mut Checker) {
        check.range("beta", self.beta, Self::BETA);
        self.check_memberships(check);
        check.span("error_span", self.error_span, ANGLE);
        check.span("sliding_span", self.sliding_span, SPEED);
        check.span("position_span", self.position_span, ANGLE);
        check.span("velocity_span", self.velocity_span, SPEED);
        check.range("width_factor", self.width_factor, Self::WIDTH_FACTOR);
        check.field("modification", |check| self.modification.check(check));
    }

    fn check_memberships(&self, check: &mut Checker) {
        let m = self.memberships;
        if !(MIN_MEMBERSHIPS..=MAX_MEMBERSHIPS).contains(&m) {
            check.fail(
                "memberships",
                format!("must be in {MIN_MEMBERSHIPS}..={MAX_MEMBERSHIPS}, got {m}"),
            );
        }
    }

    /// The conventional observer's `m^(2n)` rules within [`RULE_LIMIT`].
    pub fn check_conventional_rules(&self, joints: usize, check: &mut Checker) {
        let m = self.memberships;
        match self.conventional_rules(joints) {
            Some(rules) if rules <= RULE_LIMIT => {}
            rules => check.fail(
                "memberships",
                format!(
                    "the conventional observer needs m^(2n) = {m}^{} = {} rules, above the limit of {RULE_LIMIT}; use fewer membership functions or drop the conventional controller",
                    2 * joints,
                    rules.map_or("more than 2^64".to_string(), |r| r.to_string())
                ),
            ),
        }
    }

    fn spans(&self) -> ([f64; 2], [f64; 2]) {
        match self.inputs {
            ObserverInputs::ErrorAndSliding => (self.error_span, self.sliding_span),
            ObserverInputs::PositionAndVelocity => (self.position_span, self.velocity_span),
        }
    }

    /// Rules per joint of the per-joint observer, `m^2`.
    pub fn per_joint_rules(&self) -> usize {
        self.memberships * self.memberships
    }

    /// Rules of the conventional observer on an `n`-joint arm, `m^(2n)` (None on overflow).
    pub fn conventional_rules(&self, joints: usize) -> Option<usize> {
        fuzzy::rule_count(self.memberships, 2 * joints)
    }
}

/// How the basis is computed: the fast separable path, or the paper's plain formula (for tests).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BasisEvaluation {
    #[default]
    Fast,
    Reference,
}

/// Why an observer could not be built: its membership count, or its rule count.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}", .0.iter().map(ToString::to_string).collect::<Vec<_>>().join("; "))]
pub struct ObserverError(pub Vec<FieldError>);

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Structure {
    PerJoint,
    Conventional,
}

/// The adaptive law, Eq. 13: the rate of one rule's weight, `w' = -beta s_i phi`, for joint
/// `i`'s sliding variable `s_i` and the rule's basis value `phi`. Every pass calls it, the fused
/// fast path and the plain reference alike: changing the law is this one edit, and
/// `tests/fast_path.rs` still compares two independent integrations of it.
#[inline(always)]
pub fn weight_rate(beta: f64, s_i: f64, phi: f64) -> f64 {
    -beta * s_i * phi
}

/// The weights' share of the Lyapunov function V = 1/2 s'M0 s + |W|^2 / (2 beta), the ideal
/// weights taken as 0, for weights of norm `norm` at adaptation gain `beta`: zero for zero
/// weights, infinite for nonzero weights that beta = 0 froze.
pub fn weight_energy(norm: f64, beta: f64) -> f64 {
    if norm == 0.0 {
        0.0
    } else if beta > 0.0 {
        norm * norm / (2.0 * beta)
    } else {
        f64::INFINITY
    }
}

/// One fused pass's update of a joint's weights, each integrating [`weight_rate`] less the
/// robust modification's leak `leak w` (0 for the paper's law).
#[derive(Clone, Copy)]
enum Pass {
    /// Sampled: after the estimate, one explicit step over the control period, `w += period w'`.
    Sampled {
        beta: f64,
        s: f64,
        leak: f64,
        period: f64,
    },
    /// RK4 stage 0 at the step's weights: `k0 = w'`.
    First { beta: f64, s: f64, leak: f64 },
    /// RK4 stages 1 and 2 at `w + alpha k_prev`.
    Middle {
        beta: f64,
        s: f64,
        leak: f64,
        alpha: f64,
    },
    /// RK4 stage 3 at `w + dt k_prev`, then `w += dt/6 (k0 + 2 k1 + 2 k2 + k3)`.
    Last {
        beta: f64,
        s: f64,
        leak: f64,
        alpha: f64,
        sixth: f64,
    },
}

impl Pass {
    fn new(update: WeightUpdate, modification: Modification, beta: f64, s: f64) -> Self {
        let (beta, leak) = modification.rates(beta, s);
        match update {
            WeightUpdate::Sampled { period } => Pass::Sampled {
                beta,
                s,
                leak,
                period,
            },
            WeightUpdate::Rk4Stage { stage: 0, .. } => Pass::First { beta, s, leak },
            WeightUpdate::Rk4Stage { stage: 1 | 2, dt } => Pass::Middle {
                beta,
                s,
                leak,
                alpha: 0.5 * dt,
            },
            WeightUpdate::Rk4Stage { dt, .. } => Pass::Last {
                beta,
                s,
                leak,
                alpha: dt,
                sixth: dt / 6.0,
            },
        }
    }

    fn leak(&self) -> f64 {
        match *self {
            Pass::Sampled { leak, .. }
            | Pass::First { leak, .. }
            | Pass::Middle { leak, .. }
            | Pass::Last { leak, .. } => leak,
        }
    }

    /// Whether the pass commits the step's weights (where a projection applies).
    fn commits(&self) -> bool {
        matches!(self, Pass::Sampled { .. } | Pass::Last { .. })
    }
}

/// The rate of a weight at its stage value `w`: [`weight_rate`], less `leak w` when `LEAKY`
/// (the paper's law compiles without the term, so it stays bit for bit).
#[inline(always)]
fn leaky_rate<const LEAKY: bool>(beta: f64, s: f64, phi: f64, leak: f64, w: f64) -> f64 {
    let rate = weight_rate(beta, s, phi);
    if LEAKY { rate - leak * w } else { rate }
}

/// The fused kernel on one contiguous chunk of rules whose basis values are `prefix * tail[r]`.
/// Returns the chunk's contribution to the estimate. (Splitting the sum over several
/// accumulators was measured slower: it defeats the unrolling of the fixed-length chunks.)
#[inline(always)]
fn fused_chunk<const LEAKY: bool>(
    prefix: f64,
    tail: &[f64],
    weights: &mut [f64],
    previous: &mut [f64],
    sum: &mut [f64],
    pass: Pass,
) -> f64 {
    let mut estimate = 0.0;
    match pass {
        Pass::Sampled {
            beta,
            s,
            leak,
            period,
        } => {
            for (w, &t) in weights.iter_mut().zip(tail) {
                estimate += *w * t;
                *w += period * leaky_rate::<LEAKY>(beta, s, prefix * t, leak, *w);
            }
            return estimate * prefix;
        }
        Pass::First { beta, s, leak } => {
            for (((w, k), acc), &t) in weights.iter().zip(previous).zip(sum).zip(tail) {
                let phi = prefix * t;
                estimate += w * phi;
                let rate = leaky_rate::<LEAKY>(beta, s, phi, leak, *w);
                *k = rate;
                *acc = rate;
            }
        }
        Pass::Middle {
            beta,
            s,
            leak,
            alpha,
        } => {
            for (((w, k), acc), &t) in weights.iter().zip(previous).zip(sum).zip(tail) {
                let phi = prefix * t;
                let stage = w + alpha * *k;
                estimate += stage * phi;
                let rate = leaky_rate::<LEAKY>(beta, s, phi, leak, stage);
                *k = rate;
                *acc += 2.0 * rate;
            }
        }
        Pass::Last {
            beta,
            s,
            leak,
            alpha,
            sixth,
        } => {
            for (((w, k), acc), &t) in weights.iter_mut().zip(previous).zip(sum).zip(tail) {
                let phi = prefix * t;
                let stage = *w + alpha * *k;
                estimate += stage * phi;
                *w += sixth * (*acc + leaky_rate::<LEAKY>(beta, s, phi, leak, stage));
            }
        }
    }
    estimate
}

/// [`fused_chunk`] with the leak where the pass has one.
#[inline(always)]
fn chunk(
    prefix: f64,
    tail: &[f64],
    (weights, previous, sum): (&mut [f64], &mut [f64], &mut [f64]),
    pass: Pass,
) -> f64 {
    if pass.leak() == 0.0 {
        fused_chunk::<false>(prefix, tail, weights, previous, sum, pass)
    } else {
        fused_chunk::<true>(prefix, tail, weights, previous, sum, pass)
    }
}

/// [`with_const`] over the membership count `$m` (2..=9), so the rule loops have fixed lengths
/// and unroll.
macro_rules! with_memberships {
    ($m:expr, $($call:tt)*) => {
        crate::linalg::with_const!($m, [2, 3, 4, 5, 6, 7, 8] else 9, $($call)*)
    };
}

/// Joint `i`'s `M x M` rules in one fused pass: basis `scale * u_a * v_b`.
#[inline(always)]
fn per_joint_pass<const M: usize>(
    basis: &BasisWorkspace,
    weights: &mut Weights,
    (i, scale): (usize, f64),
    pass: Pass,
    modification: Modification,
) -> f64 {
    let rules = M * M;
    let u = basis.mu[2 * i];
    let v = basis.mu[2 * i + 1];
    let (weights, previous, sum) = weights.joint(i * rules..(i + 1) * rules);
    let mut estimate = 0.0;
    for a in 0..M {
        let rows = a * M..(a + 1) * M;
        estimate += chunk(
            scale * u[a],
            &v[..M],
            (
                &mut weights[rows.clone()],
                &mut previous[rows.clone()],
                &mut sum[rows],
            ),
            pass,
        );
    }
    if pass.commits() {
        modification.project(weights);
    }
    estimate
}

/// Joint `i`'s weight vector (of `rules` rules) against the shared conventional basis
/// `prefix[o] * tail[r]`.
// Alike in shape to `per_joint_pass`: one pass over both, chunked by a run-time length, ran the
// conventional observer 11-17% slower (criterion, `paper-friction 10 s/conventional`).
#[inline(always)]
fn conventional_pass<const M: usize>(
    basis: &BasisWorkspace,
    weights: &mut Weights,
    (rules, i): (usize, usize),
    pass: Pass,
    modification: Modification,
) -> f64 {
    let tail = &basis.tail[..M * M];
    let (weights, previous, sum) = weights.joint(i * rules..(i + 1) * rules);
    let mut estimate = 0.0;
    for (o, &p) in basis.prefix.iter().enumerate() {
        let rows = o * M * M..(o + 1) * M * M;
        estimate += chunk(
            p,
            tail,
            (
                &mut weights[rows.clone()],
                &mut previous[rows.clone()],
                &mut sum[rows],
            ),
            pass,
        );
    }
    if pass.commits() {
        modification.project(weights);
    }
    estimate
}

/// An adaptive fuzzy observer, per joint or conventional: its fixed rule base, the gain and
/// the weights it adapts, and the buffers an evaluation overwrites.
#[derive(Clone)]
pub struct FuzzyObserver {
    rule_base: RuleBase,
    /// Adaptation gain beta of Eq. 13 and its robust modification (both change live).
    beta: f64,
    modification: Modification,
    weights: Weights,
    /// Each joint's two inputs at the last evaluation (to show where they sit on the grids).
    last_inputs: [[f64; 2]; MAX_JOINTS],
    basis: BasisWorkspace,
    reference: ReferenceWorkspace,
}

/// The observer's rules, fixed when it is built.
#[derive(Clone)]
struct RuleBase {
    structure: Structure,
    joints: usize,
    /// Membership functions per input, m.
    memberships: usize,
    inputs: ObserverInputs,
    /// Grids of the two inputs of a joint (the same for every joint).
    grids: [MembershipGrid; 2],
    /// Length of each joint's weight vector: `m^2` or `m^(2n)`.
    rules: usize,
    /// The fast separable basis, or the paper's plain formula.
    evaluation: BasisEvaluation,
}

/// The adapted weights W, `joints x rules`, joint-major, with their RK4 stage state.
#[derive(Clone)]
struct Weights {
    w: Vec<f64>,
    /// RK4: the previous stage's weight slope k, and the running weighted sum of the slopes.
    k: Vec<f64>,
    k_sum: Vec<f64>,
}

impl Weights {
    fn new(len: usize) -> Self {
        Self {
            w: vec![0.0; len],
            k: vec![0.0; len],
            k_sum: vec![0.0; len],
        }
    }

    /// One joint's `(w, k, k_sum)` over its `range` of rules.
    #[inline(always)]
    fn joint(&mut self, range: std::ops::Range<usize>) -> (&mut [f64], &mut [f64], &mut [f64]) {
        (
            &mut self.w[range.clone()],
            &mut self.k[range.clone()],
            &mut self.k_sum[range],
        )
    }
}

/// The fast path's basis, from the memberships to the products the fused passes read.
#[derive(Clone)]
struct BasisWorkspace {
    /// Normalised memberships mu of every input, `2n x m`.
    mu: [[f64; MAX_MEMBERSHIPS]; 2 * MAX_JOINTS],
    /// Conventional: basis products of the leading `2n - 2` inputs.
    prefix: Vec<f64>,
    /// Basis products of a joint's two inputs (`m^2`).
    tail: [f64; MAX_MEMBERSHIPS * MAX_MEMBERSHIPS],
}

/// The reference path's basis vector phi and RK4 stage rates (empty on the fast path).
#[derive(Clone)]
struct ReferenceWorkspace {
    phi: Vec<f64>,
    stages: Vec<[f64; 4]>,
}

impl FuzzyObserver {
    pub fn new(
        structure: Structure,
        joints: usize,
        parameters: &ObserverParameters,
        basis: BasisEvaluation,
    ) -> Result<Self, ObserverError> {
        let mut check = Checker::at("control.observer");
        parameters.check_memberships(&mut check);
        if structure == Structure::Conventional && check.is_clean() {
            parameters.check_conventional_rules(joints, &mut check);
        }
        check.finish().map_err(ObserverError)?;
        let m = parameters.memberships;
        let rules = match structure {
            Structure::PerJoint => m * m,
            // Checked just above to be within the limit.
            Structure::Conventional => parameters.conventional_rules(joints).unwrap_or(0),
        };
        let (first, second) = parameters.spans();
        let grids = [
            MembershipGrid::new(m, first[0], first[1], parameters.width_factor),
            MembershipGrid::new(m, second[0], second[1], parameters.width_factor),
        ];
        let prefix_len = match structure {
            Structure::PerJoint => 1,
            Structure::Conventional => rules / (m * m),
        };
        Ok(Self {
            rule_base: RuleBase {
                structure,
                joints,
                memberships: m,
                inputs: parameters.inputs,
                grids,
                rules,
                evaluation: basis,
            },
            beta: parameters.beta,
            modification: parameters.modification,
            weights: Weights::new(joints * rules),
            last_inputs: [[0.0; 2]; MAX_JOINTS],
            basis: BasisWorkspace {
                mu: [[0.0; MAX_MEMBERSHIPS]; 2 * MAX_JOINTS],
                prefix: vec![0.0; prefix_len],
                tail: [0.0; MAX_MEMBERSHIPS * MAX_MEMBERSHIPS],
            },
            reference: ReferenceWorkspace {
                phi: Vec::new(),
                stages: Vec::new(),
            },
        })
    }

    pub fn structure(&self) -> Structure {
        self.rule_base.structure
    }

    pub fn inputs(&self) -> ObserverInputs {
        self.rule_base.inputs
    }

    /// Rules per weight vector.
    pub fn rules(&self) -> usize {
        self.rule_base.rules
    }

    pub fn beta(&self) -> f64 {
        self.beta
    }

    pub fn set_beta(&mut self, beta: f64) {
        self.beta = beta;
    }

    /// The gains that change live: beta and the robust modification.
    pub fn set_adaptation(&mut self, parameters: &ObserverParameters) {
        self.beta = parameters.beta;
        self.modification = parameters.modification;
    }

    pub fn modification(&self) -> Modification {
        self.modification
    }

    pub fn reset(&mut self) {
        self.weights.w.fill(0.0);
        self.weights.k.fill(0.0);
        self.weights.k_sum.fill(0.0);
        self.reference.stages.fill([0.0; 4]);
    }

    pub fn weights(&self) -> &[f64] {
        &self.weights.w
    }

    pub fn weight_norm(&self) -> f64 {
        self.weights.w.iter().map(|w| w * w).sum::<f64>().sqrt()
    }

    /// The weights' share of the Lyapunov function at adaptation gain `beta`
    /// ([`weight_energy`]).
    pub fn weight_energy(&self, beta: f64) -> f64 {
        weight_energy(self.weight_norm(), beta)
    }

    pub fn joints(&self) -> usize {
        self.rule_base.joints
    }

    /// Membership functions per input, m.
    pub fn memberships(&self) -> usize {
        self.rule_base.memberships
    }

    /// The grids of a joint's two inputs (every joint shares them).
    pub fn grids(&self) -> &[MembershipGrid; 2] {
        &self.rule_base.grids
    }

    /// Joint `i`'s weights, one per rule (per joint: rule `a * m + b` pairs the first input's
    /// membership `a` with the second's `b`).
    pub fn joint_weights(&self, i: usize) -> &[f64] {
        let rules = self.rule_base.rules;
        &self.weights.w[i * rules..(i + 1) * rules]
    }

    /// Joint `i`'s two inputs at the last evaluation.
    pub fn last_inputs(&self, i: usize) -> [f64; 2] {
        self.last_inputs[i]
    }

    /// Joint `i`'s rule activations phi at its last inputs (Eq. 9), rule `a * m + b`, into
    /// `out`; they sum to 1, and `d_hat_i = sum_k w_k phi_k` (Eq. 11). None for the
    /// conventional observer, whose rules span every joint's inputs. Allocates (for display).
    pub fn joint_activations(&self, i: usize) -> Option<Vec<f64>> {
        let rule_base = &self.rule_base;
        if rule_base.structure != Structure::PerJoint || i >= rule_base.joints {
            return None;
        }
        let m = rule_base.memberships;
        let [first, second] = self.last_inputs[i];
        let (mut u, mut v) = ([0.0; MAX_MEMBERSHIPS], [0.0; MAX_MEMBERSHIPS]);
        rule_base.grids[0].normalized(first, &mut u);
        rule_base.grids[1].normalized(second, &mut v);
        Some((0..m * m).map(|rule| u[rule / m] * v[rule % m]).collect())
    }

    /// Computes `d_hat` from each joint's inputs `(first[i], second[i])` and sliding variable
    /// `s[i]`, advancing the weights as `update` says. Allocation-free on the fast path.
    pub fn estimate(
        &mut self,
        first: &JointVector,
        second: &JointVector,
        s: &JointVector,
        update: WeightUpdate,
        out: &mut JointVector,
    ) {
        let (beta, modification) = (self.beta, self.modification);
        let pass_for = |s_i: f64| Pass::new(update, modification, beta, s_i);
        let (n, m) = (self.rule_base.joints, self.rule_base.memberships);
        for i in 0..n {
            self.last_inputs[i] = [first[i], second[i]];
        }
        if self.rule_base.evaluation == BasisEvaluation::Reference {
            self.estimate_reference(first, second, s, update, out);
            return;
        }
        let (grids, basis, weights) = (&self.rule_base.grids, &mut self.basis, &mut self.weights);
        // Relative memberships of every input; one reciprocal per joint (per-joint structure)
        // or overall (conventional) normalises them.
        let mut scale = [1.0; MAX_JOINTS];
        for i in 0..n {
            let sum_first = grids[0].relative(first[i], &mut basis.mu[2 * i]);
            let sum_second = grids[1].relative(second[i], &mut basis.mu[2 * i + 1]);
            scale[i] = 1.0 / (sum_first * sum_second);
        }
        match self.rule_base.structure {
            Structure::PerJoint => {
                for i in 0..n {
                    out[i] = with_memberships!(
                        m,
                        per_joint_pass(basis, weights, (i, scale[i]), pass_for(s[i]), modification)
                    );
                }
            }
            Structure::Conventional => {
                let overall: f64 = scale[..n].iter().product();
                // Leading inputs' products, expanded in place (last input fastest).
                let mut len = 1;
                basis.prefix[0] = overall;
                for input in 0..2 * n - 2 {
                    let mu = &basis.mu[input];
                    for idx in (0..len).rev() {
                        let value = basis.prefix[idx];
                        for k in (0..m).rev() {
                            basis.prefix[idx * m + k] = value * mu[k];
                        }
                    }
                    len *= m;
                }
                let (u, v) = (basis.mu[2 * n - 2], basis.mu[2 * n - 1]);
                for a in 0..m {
                    for b in 0..m {
                        basis.tail[a * m + b] = u[a] * v[b];
                    }
                }
                let rules = self.rule_base.rules;
                for i in 0..n {
                    out[i] = with_memberships!(
                        m,
                        conventional_pass(basis, weights, (rules, i), pass_for(s[i]), modification)
                    );
                }
            }
        }
    }

    /// The paper's plain formula: one exp per membership function and the full normalising sum
    /// over every rule, a stored basis vector, and the weights integrated by a plain explicit
    /// step or a textbook RK4 that keeps its four stage rates (allocates; checks the fast path).
    fn estimate_reference(
        &mut self,
        first: &JointVector,
        second: &JointVector,
        s: &JointVector,
        update: WeightUpdate,
        out: &mut JointVector,
    ) {
        let rule_base = &self.rule_base;
        let (n, rules, modification) = (rule_base.joints, rule_base.rules, self.modification);
        let mut phi = std::mem::take(&mut self.reference.phi);
        if self.reference.stages.len() != self.weights.w.len() {
            self.reference.stages = vec![[0.0; 4]; self.weights.w.len()];
        }
        if rule_base.structure == Structure::Conventional {
            let grids: Vec<MembershipGrid> =
                (0..2 * n).map(|k| rule_base.grids[k % 2].clone()).collect();
            let inputs: Vec<f64> = (0..n).flat_map(|i| [first[i], second[i]]).collect();
            fuzzy::reference_basis(&grids, &inputs, &mut phi);
        }
        for i in 0..n {
            if rule_base.structure == Structure::PerJoint {
                fuzzy::reference_basis(&rule_base.grids, &[first[i], second[i]], &mut phi);
            }
            let range = i * rules..(i + 1) * rules;
            let weights = &mut self.weights.w[range.clone()];
            let stages = &mut self.reference.stages[range];
            let (beta, leak) = modification.rates(self.beta, s[i]);
            let rate = |w: f64, p: f64| weight_rate(beta, s[i], p) - leak * w;
            out[i] = match update {
                WeightUpdate::Sampled { period } => {
                    let estimate = weights.iter().zip(&phi).map(|(w, p)| w * p).sum();
                    for (w, &p) in weights.iter_mut().zip(&phi) {
                        *w += period * rate(*w, p);
                    }
                    modification.project(weights);
                    estimate
                }
                WeightUpdate::Rk4Stage { stage, dt } => {
                    // The stage's weights: w, w + dt/2 k0, w + dt/2 k1, w + dt k2.
                    let offset = |k: &[f64; 4]| match stage {
                        0 => 0.0,
                        1 | 2 => 0.5 * dt * k[stage - 1],
                        _ => dt * k[2],
                    };
                    let estimate = weights
                        .iter()
                        .zip(stages.iter())
                        .zip(&phi)
                        .map(|((w, k), p)| (w + offset(k)) * p)
                        .sum();
                    for ((w, k), &p) in weights.iter_mut().zip(stages.iter_mut()).zip(&phi) {
                        k[stage.min(3)] = rate(*w + offset(k), p);
                        if stage >= 3 {
                            *w += dt / 6.0 * (k[0] + 2.0 * k[1] + 2.0 * k[2] + k[3]);
                        }
                    }
                    if stage >= 3 {
                        modification.project(weights);
                    }
                    estimate
                }
            };
        }
        self.reference.phi = phi;
    }
}
