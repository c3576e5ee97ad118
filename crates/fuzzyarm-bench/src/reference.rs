//! Hand-written loops of three runs on the two-link planar arm, the measure of what the core's
//! batch run costs beyond the algorithm itself: the L2 law without an observer (Eq. 2 + 12),
//! the proposed law with its per-joint observer fused into one pass per joint (estimate and
//! weight step together, Eq. 11 and 13), and the conventional observer over all inputs.
//! Everything is on the stack, for two joints, with no trait object, no recorder and no check
//! a metric does not need. The true plant is the nominal one with Coulomb and viscous friction,
//! and the sliding term the paper's `-k s`.
//!
//! They cover what the paper simulates: planar links, sine references, a torque sampled at
//! every integration step, the true plant the nominal one with Coulomb and viscous friction.
//! `tests/reference.rs` holds them to the core's run to 1e-12. Sines and cosines go through
//! the core's cell trigonometry (`trig::CellSinCos`, exact to a rounding), as a hand-tuned
//! loop would: `sin_cos` at each of the 15 angles of a step would be most of its time.

use fuzzyarm_core::config::{Config, Evaluation};
use fuzzyarm_core::control::{ObserverInputs, SlidingWeighting};
use fuzzyarm_core::model::plant::ExternalTorque;
use fuzzyarm_core::trajectory::JointTrajectory;
use fuzzyarm_core::trig::CellSinCos;

/// What a hand loop measures: the final state and two of the core's metrics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopResult {
    pub q: [f64; 2],
    pub dq: [f64; 2],
    /// max |e| over the steps, rad.
    pub max_abs_e: [f64; 2],
    /// max |tau| over the steps, N m.
    pub peak_abs_tau: [f64; 2],
}

/// The arm's closed-form constants (Eq. 17-20): p1 + p2, p2, p3, g1, g2.
#[derive(Debug, Clone, Copy)]
struct Arm {
    p12: f64,
    p2: f64,
    p3: f64,
    g1: f64,
    g2: f64,
}

/// The cells of the absolute link angles `q1` and `q1 + q2`.
#[derive(Default)]
struct LinkAngles {
    q1: CellSinCos,
    q12: CellSinCos,
}

impl Arm {
    /// M, the Coriolis matrix C(q, q') and G at `(q, q')`.
    #[inline(always)]
    fn terms(
        &self,
        angles: &mut LinkAngles,
        q: [f64; 2],
        dq: [f64; 2],
    ) -> ([[f64; 2]; 2], [[f64; 2]; 2], [f64; 2]) {
        let (s1, c1) = angles.q1.sin_cos(q[0]);
        let (s12, c12) = angles.q12.sin_cos(q[0] + q[1]);
        let (c2, s2) = (c12 * c1 + s12 * s1, s12 * c1 - c12 * s1);
        let off = self.p2 + self.p3 * c2;
        let mass = [[self.p12 + 2.0 * self.p3 * c2, off], [off, self.p2]];
        let h = self.p3 * s2;
        let coriolis = [[-h * dq[1], -h * (dq[0] + dq[1])], [h * dq[0], 0.0]];
        let g12 = self.g2 * c12;
        let gravity = [self.g1 * c1 + g12, g12];
        (mass, coriolis, gravity)
    }
}

/// The scenario a loop runs, read off a configuration it covers.
struct Scenario {
    arm: Arm,
    /// Per joint: amplitude, angular frequency, phase, offset.
    sines: [[f64; 4]; 2],
    q0: [f64; 2],
    dq0: [f64; 2],
    coulomb: f64,
    smoothing: f64,
    viscous: f64,
    friction_factor: [f64; 2],
    dt: f64,
    steps: u64,
    c: f64,
    /// `1 / (2 lambda^2) + 1/2`.
    sliding_gain: f64,
}

impl Scenario {
    fn new(config: &Config) -> Result<Self, String> {
        let refuse = |what: &str| Err(format!("the hand loop covers {what}"));
        let links = &config.arm.links;
        if links.len() != 2 || config.arm.urdf.is_some() {
            return refuse("the two-link planar arm");
        }
        let nominal_links = |factors: &[f64]| factors.iter().all(|&f| f == 1.0);
        if config.plant.mass_scale != 1.0
            || config.plant.payload_mass != 0.0
            || !nominal_links(&config.plant.link_mass_scale)
            || !nominal_links(&config.plant.link_inertia_scale)
        {
            return refuse("a plant with the nominal masses");
        }
        if config.plant.external != ExternalTorque::None {
            return refuse("a plant without external torque");
        }
        if config.control.l2.weighting != SlidingWeighting::Identity {
            return refuse("the paper's sliding term, -k s");
        }
        let sim = &config.simulation;
        if sim.evaluation != Evaluation::Sampled || sim.steps_per_control() != 1 {
            return refuse("a torque sampled at every step");
        }
        let mut sines = [[0.0; 4]; 2];
        for (sine, trajectory) in sines.iter_mut().zip(&config.trajectory) {
            let &JointTrajectory::Sine {
                amplitude,
                angular_frequency,
                phase,
                offset,
            } = trajectory
            else {
                return refuse("sine references");
            };
            *sine = [amplitude, angular_frequency, phase, offset];
        }
        let (l1, l2) = (links[0], links[1]);
        let g = config.arm.gravity;
        let arm = Arm {
            p12: l1.mass * l1.com * l1.com
                + l1.inertia
                + l2.mass * (l1.length * l1.length + l2.com * l2.com)
                + l2.inertia,
            p2: l2.mass * l2.com * l2.com + l2.inertia,
            p3: l2.mass * l1.length * l2.com,
            g1: (l1.mass * l1.com + l2.mass * l1.length) * g,
            g2: l2.mass * l2.com * g,
        };
        let state = |values: &[f64]| [0, 1].map(|j| values.get(j).copied().unwrap_or(0.0));
        let friction = &config.plant.friction;
        Ok(Self {
            arm,
            sines,
            q0: state(&config.initial.q),
            dq0: state(&config.initial.dq),
            coulomb: friction.coulomb,
            smoothing: friction.smoothing,
            viscous: friction.viscous,
            friction_factor: [0, 1].map(|j| friction.factor(j)),
            dt: sim.dt,
            steps: sim.horizon_steps(),
            c: config.control.c,
            sliding_gain: config.control.l2.sliding_gain(),
        })
    }

    /// The reference's position, velocity and acceleration at `t`.
    #[inline(always)]
    fn reference(&self, phases: &mut [CellSinCos; 2], t: f64) -> [[f64; 2]; 3] {
        let mut r = [[0.0; 2]; 3];
        for j in 0..2 {
            let [amplitude, w, phase, offset] = self.sines[j];
            let (s, c) = phases[j].sin_cos(w * t + phase);
            r[0][j] = offset + amplitude * s;
            r[1][j] = amplitude * w * c;
            r[2][j] = -amplitude * w * w * s;
        }
        r
    }

    /// The true plant's acceleration under `tau`, its friction at `dq`.
    // The state as `Arm::terms` and `step` take it: alike in signature, not in what they do.
    #[inline(always)]
    fn acceleration(
        &self,
        angles: &mut LinkAngles,
        q: [f64; 2],
        dq: [f64; 2],
        tau: [f64; 2],
    ) -> Option<[f64; 2]> {
        let (mass, coriolis, gravity) = self.arm.terms(angles, q, dq);
        let mut b = [0.0; 2];
        for j in 0..2 {
            let direction = if self.smoothing > 0.0 {
                (dq[j] / self.smoothing).tanh()
            } else if dq[j] > 0.0 {
                1.0
            } else if dq[j] < 0.0 {
                -1.0
            } else {
                0.0
            };
            let friction =
                self.friction_factor[j] * (self.coulomb * direction + self.viscous * dq[j]);
            b[j] =
                tau[j] - friction - (coriolis[j][0] * dq[0] + coriolis[j][1] * dq[1]) - gravity[j];
        }
        let det = mass[0][0] * mass[1][1] - mass[0][1] * mass[1][0];
        (mass[1][1] > 0.0 && det > 0.0).then(|| {
            let inverse = 1.0 / det;
            [
                (mass[1][1] * b[0] - mass[0][1] * b[1]) * inverse,
                (mass[0][0] * b[1] - mass[1][0] * b[0]) * inverse,
            ]
        })
    }

    /// RK4 from `(q, dq)` under the held `tau`.
    #[inline(always)]
    fn step(
        &self,
        angles: &mut LinkAngles,
        q: [f64; 2],
        dq: [f64; 2],
        tau: [f64; 2],
    ) -> Option<([f64; 2], [f64; 2])> {
        let (dt, half) = (self.dt, 0.5 * self.dt);
        let along = |x: [f64; 2], h: f64, v: [f64; 2]| [x[0] + h * v[0], x[1] + h * v[1]];
        let a1 = self.acceleration(angles, q, dq, tau)?;
        let v2 = along(dq, half, a1);
        let a2 = self.acceleration(angles, along(q, half, dq), v2, tau)?;
        let v3 = along(dq, half, a2);
        let a3 = self.acceleration(angles, along(q, half, v2), v3, tau)?;
        let v4 = along(dq, dt, a3);
        let a4 = self.acceleration(angles, along(q, dt, v3), v4, tau)?;
        let sixth = dt / 6.0;
        let mut next = (q, dq);
        for j in 0..2 {
            next.0[j] = q[j] + sixth * (dq[j] + 2.0 * v2[j] + 2.0 * v3[j] + v4[j]);
            next.1[j] = dq[j] + sixth * (a1[j] + 2.0 * a2[j] + 2.0 * a3[j] + a4[j]);
        }
        Some(next)
    }

    /// The loop: `law(e, s, M0 (qd'' - c e') + C0 (qd' - c e) + G0)` gives the torque.
    fn run(&self, mut law: impl FnMut([f64; 2], [f64; 2], [f64; 2]) -> [f64; 2]) -> LoopResult {
        let (mut q, mut dq) = (self.q0, self.dq0);
        let mut result = LoopResult {
            q,
            dq,
            max_abs_e: [0.0; 2],
            peak_abs_tau: [0.0; 2],
        };
        let c = self.c;
        // The controller's nominal model and the plant each keep their cells, as in the core.
        let (mut nominal_angles, mut plant_angles) = (LinkAngles::default(), LinkAngles::default());
        let mut phases = [CellSinCos::default(); 2];
        for step in 0..self.steps {
            let [qd, dqd, ddqd] = self.reference(&mut phases, step as f64 * self.dt);
            let (mass, coriolis, gravity) = self.arm.terms(&mut nominal_angles, q, dq);
            let mut e = [0.0; 2];
            let mut s = [0.0; 2];
            let mut acceleration = [0.0; 2];
            let mut velocity = [0.0; 2];
            for j in 0..2 {
                e[j] = q[j] - qd[j];
                let de = dq[j] - dqd[j];
                s[j] = de + c * e[j];
                acceleration[j] = ddqd[j] - c * de;
                velocity[j] = dqd[j] - c * e[j];
            }
            let mut computed = [0.0; 2];
            for j in 0..2 {
                computed[j] = mass[j][0] * acceleration[0]
                    + mass[j][1] * acceleration[1]
                    + (coriolis[j][0] * velocity[0] + coriolis[j][1] * velocity[1])
                    + gravity[j];
            }
            let tau = law(e, s, computed);
            for j in 0..2 {
                result.max_abs_e[j] = result.max_abs_e[j].max(e[j].abs());
                result.peak_abs_tau[j] = result.peak_abs_tau[j].max(tau[j].abs());
            }
            match self.step(&mut plant_angles, q, dq, tau) {
                Some(next) => (q, dq) = next,
                None => break,
            }
        }
        result.q = q;
        result.dq = dq;
        result
    }
}

/// The L2 law without an observer (Eq. 2 + 12 with d_hat = 0).
pub fn l2(config: &Config) -> Result<LoopResult, String> {
    let scenario = Scenario::new(config)?;
    let gain = scenario.sliding_gain;
    Ok(scenario.run(|_, s, computed| [0, 1].map(|j| computed[j] - gain * s[j])))
}

/// Gaussian memberships on one input, normalised: `m` centres evenly over `[low, high]`.
#[derive(Clone, Copy)]
struct Grid<const M: usize> {
    low: f64,
    spacing: f64,
    inverse_width: f64,
    /// `exp(-(j spacing / width)^2)`.
    decay: [f64; M],
    ratio: f64,
}

impl<const M: usize> Grid<M> {
    fn new(low: f64, high: f64, width_factor: f64) -> Self {
        let spacing = (high - low) / (M - 1) as f64;
        let width = spacing * width_factor;
        let ratio = spacing / width;
        Self {
            low,
            spacing,
            inverse_width: 1.0 / width,
            decay: std::array::from_fn(|j| {
                let x = j as f64 * ratio;
                (-x * x).exp()
            }),
            ratio,
        }
    }

    /// The memberships relative to the nearest centre's (one exp), and their sum.
    #[inline(always)]
    fn relative(&self, x: f64) -> ([f64; M], f64) {
        let position = (x - self.low) / self.spacing;
        let nearest = if position > 0.0 {
            ((position + 0.5) as usize).min(M - 1)
        } else {
            0
        };
        let v = (x - (self.low + nearest as f64 * self.spacing)) * self.inverse_width;
        let a = (2.0 * self.ratio * v).exp();
        let mut out = [0.0; M];
        out[nearest] = 1.0;
        let (mut sum, mut power) = (1.0, 1.0);
        for j in 1..(M - nearest) {
            power *= a;
            out[nearest + j] = power * self.decay[j];
            sum += out[nearest + j];
        }
        power = 1.0;
        for j in 1..=nearest {
            power /= a;
            out[nearest - j] = power * self.decay[j];
            sum += out[nearest - j];
        }
        (out, sum)
    }
}

/// The proposed law: the L2 law plus per joint an `M x M`-rule observer on `(e_i, s_i)`, whose
/// estimate and weight step (`w += T (-beta s_i phi)`, the weights before the step in the
/// estimate) are one pass over the rules. The configuration's memberships must be `M`.
pub fn proposed<const M: usize>(config: &Config) -> Result<LoopResult, String> {
    let scenario = Scenario::new(config)?;
    let observer = &config.control.observer;
    if observer.memberships != M {
        return Err(format!("this hand loop has {M} memberships per input"));
    }
    let width = observer.width_factor;
    let error = Grid::<M>::new(observer.error_span[0], observer.error_span[1], width);
    let sliding = Grid::<M>::new(observer.sliding_span[0], observer.sliding_span[1], width);
    let (gain, beta, period) = (scenario.sliding_gain, observer.beta, scenario.dt);
    let mut weights = [[[0.0; M]; M]; 2];
    Ok(scenario.run(|e, s, computed| {
        let mut tau = [0.0; 2];
        for j in 0..2 {
            let (u, u_sum) = error.relative(e[j]);
            let (v, v_sum) = sliding.relative(s[j]);
            let scale = 1.0 / (u_sum * v_sum);
            let mut estimate = 0.0;
            for (row, &u_a) in weights[j].iter_mut().zip(&u) {
                let prefix = scale * u_a;
                let mut partial = 0.0;
                for (w, &v_b) in row.iter_mut().zip(&v) {
                    partial += *w * v_b;
                    *w += period * (-beta * s[j] * (prefix * v_b));
                }
                estimate += partial * prefix;
            }
            tau[j] = computed[j] - gain * s[j] + estimate;
        }
        tau
    }))
}

/// The conventional observer's law: the L2 law plus, per joint, an observer over all four
/// inputs `(e_1, s_1, e_2, s_2)`, `M^4` rules whose basis is the product of the four
/// normalised memberships (`w += T (-beta s_i phi)`, the weights before the step in the
/// estimate). Its weights are the core's in the same order, rule `((a M + b) M + c) M + d`
/// for memberships `a` of `e_1`, `b` of `s_1`, `c` of `e_2` and `d` of `s_2`.
pub fn conventional<const M: usize>(config: &Config) -> Result<LoopResult, String> {
    let scenario = Scenario::new(config)?;
    let observer = &config.control.observer;
    if observer.memberships != M {
        return Err(format!("this hand loop has {M} memberships per input"));
    }
    if observer.inputs != ObserverInputs::ErrorAndSliding {
        return Err("this hand loop's observer reads (e, s)".into());
    }
    let width = observer.width_factor;
    let error = Grid::<M>::new(observer.error_span[0], observer.error_span[1], width);
    let sliding = Grid::<M>::new(observer.sliding_span[0], observer.sliding_span[1], width);
    let (gain, beta, period) = (scenario.sliding_gain, observer.beta, scenario.dt);
    // Per joint, rules indexed [a][b][c][d] (10 kB for five memberships).
    let mut weights = [[[[[0.0; M]; M]; M]; M]; 2];
    Ok(scenario.run(|e, s, computed| {
        let (u1, u1_sum) = error.relative(e[0]);
        let (v1, v1_sum) = sliding.relative(s[0]);
        let (u2, u2_sum) = error.relative(e[1]);
        let (v2, v2_sum) = sliding.relative(s[1]);
        let overall = 1.0 / (u1_sum * v1_sum) * (1.0 / (u2_sum * v2_sum));
        let mut tail = [[0.0; M]; M];
        for (row, &u) in tail.iter_mut().zip(&u2) {
            for (t, &v) in row.iter_mut().zip(&v2) {
                *t = u * v;
            }
        }
        let mut tau = [0.0; 2];
        for j in 0..2 {
            let mut estimate = 0.0;
            for (block, &u) in weights[j].iter_mut().zip(&u1) {
                let leading = overall * u;
                for (rows, &v) in block.iter_mut().zip(&v1) {
                    let prefix = leading * v;
                    let mut partial = 0.0;
                    for (row, tail_row) in rows.iter_mut().zip(&tail) {
                        for (w, &t) in row.iter_mut().zip(tail_row) {
                            partial += *w * t;
                            *w += period * (-beta * s[j] * (prefix * t));
                        }
                    }
                    estimate += partial * prefix;
                }
            }
            tau[j] = computed[j] - gain * s[j] + estimate;
        }
        tau
    }))
}
