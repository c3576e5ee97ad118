//! What a log says about the plant: the model residual.
//!
//! Eq. 1 with the nominal model, `tau = M0 q'' + C0 q' + G0 + d`, gives the residual
//! `r = tau - (M0 q'' + C0 q' + G0)`: the true d (friction, what acts from outside, and the
//! model's mismatch) as the log saw it.

use super::data::{JointLog, LogError, median_step};
use super::smooth::{Smoothed, smooth_over, window_side};
use crate::linalg::{JointVector, MAX_JOINTS, ZERO_VECTOR};
use crate::model::arm::{ArmData, ArmModel, inverse_dynamics};
use crate::model::plant::{Plant, PlantParameters};

/// How the residual is made: the smoothing's half window, s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResidualOptions {
    pub half_window: f64,
}

impl ResidualOptions {
    /// 20 ms either side: a 2 Hz motion keeps 99.5% of its acceleration (see [`smooth`]),
    /// while a 1 kHz log averages 41 samples of its noise.
    pub const DEFAULT_HALF_WINDOW: f64 = 0.02;
}

impl Default for ResidualOptions {
    fn default() -> Self {
        Self {
            half_window: Self::DEFAULT_HALF_WINDOW,
        }
    }
}

/// Which of the log's joints is each of the arm's, and how they were paired.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct JointMatch {
    /// `log_joint[k]`: the log's joint for the arm's joint `k`.
    pub log_joint: Vec<usize>,
    pub by_name: bool,
}

/// Pairs a log's joints with an arm's: by name when the log names every one of the arm's
/// joints, else by order when the log names none of them and has as many.
pub fn match_joints(log: &[String], arm: &[String]) -> Result<JointMatch, LogError> {
    if log.len() != arm.len() {
        let message = format!(
            "the log has {} joints ({}) and the arm {} ({})",
            log.len(),
            log.join(", "),
            arm.len(),
            arm.join(", ")
        );
        return Err(LogError::new(Some(1), None, message));
    }
    let by_name: Vec<Option<usize>> = arm
        .iter()
        .map(|name| log.iter().position(|l| l == name))
        .collect();
    let named = by_name.iter().filter(|k| k.is_some()).count();
    if named == arm.len() {
        return Ok(JointMatch {
            log_joint: by_name.into_iter().flatten().collect(),
            by_name: true,
        });
    }
    if named > 0 {
        let missing: Vec<&str> = (arm.iter().zip(&by_name))
            .filter(|(_, k)| k.is_none())
            .map(|(name, _)| name.as_str())
            .collect();
        let extra: Vec<&str> = (log.iter())
            .filter(|l| !arm.contains(l))
            .map(String::as_str)
            .collect();
        let message = format!(
            "the log names some of the arm's joints but not {} (it has {} instead): name all {} as the arm does ({}), or none to pair them by order",
            missing.join(", "),
            extra.join(", "),
            arm.len(),
            arm.join(", ")
        );
        return Err(LogError::new(Some(1), None, message));
    }
    Ok(JointMatch {
        log_joint: (0..arm.len()).collect(),
        by_name: false,
    })
}

/// The log seen through the nominal model, per arm joint: the smoothed signals and the
/// residual, all at the log's times.
#[derive(Debug, Clone, PartialEq)]
pub struct Residual {
    /// The arm's names for its joints.
    pub joints: Vec<String>,
    pub prismatic: Vec<bool>,
    pub matched: JointMatch,
    pub t: Vec<f64>,
    pub dq: Vec<Vec<f64>>,
    pub ddq: Vec<Vec<f64>>,
    /// The torque smoothed over the same window (its quadratic's value), so r holds no more of
    /// the torque's noise than the window lets through.
    pub tau: Vec<Vec<f64>>,
    /// `r = tau - (M0 q'' + C0 q' + G0)`, N m (N).
    pub r: Vec<Vec<f64>>,
    /// The half window the smoothing took, s: the samples it took on each side times the
    /// median step (the asked one, rounded to whole samples).
    pub half_window: f64,
    /// What 1 kg more at the tip adds to the torque at each sample, N m/kg: inverse dynamics is
    /// linear in a point mass, so a payload of m adds m times this to r.
    pub payload_torque: Vec<Vec<f64>>,
    pub options: ResidualOptions,
}

/// [`Residual`] of `log` on the nominal arm `model`. Velocities are the log's own, smoothed,
/// where it has them (an encoder's or the drive's estimate beats a derivative of positions),
/// and the derivative of q otherwise; q'' is the derivative of the velocity.
pub fn residual(
    model: &ArmModel,
    log: &JointLog,
    options: ResidualOptions,
) -> Result<Residual, LogError> {
    let h = options.half_window;
    if !(h.is_finite() && h > 0.0) {
        let message = format!("the smoothing's half window {h} s is not a positive time");
        return Err(LogError::new(None, None, message));
    }
    // The fields are public: a log made by hand is checked as a read one is.
    log.check(&[])?;
    let joints = model.joint_names();
    let matched = match_joints(&log.joints, &joints)?;
    if joints.len() > MAX_JOINTS {
        let message = format!("the arm has {} joints; at most {MAX_JOINTS}", joints.len());
        return Err(LogError::new(None, None, message));
    }
    // One window for every signal: the log's times are shared.
    let side = window_side(&log.t, h);
    let mut q = Vec::with_capacity(joints.len());
    let mut dq = Vec::with_capacity(joints.len());
    let mut ddq = Vec::with_capacity(joints.len());
    let mut tau = Vec::with_capacity(joints.len());
    for &k in &matched.log_joint {
        let position = smooth_over(&log.t, &log.q[k], side, h);
        let (velocity, acceleration) = match &log.dq {
            Some(dq) => {
                let Smoothed { value, first, .. } = smooth_over(&log.t, &dq[k], side, h);
                (value, first)
            }
            None => (position.first, position.second),
        };
        q.push(position.value);
        dq.push(velocity);
        ddq.push(acceleration);
        tau.push(smooth_over(&log.t, &log.tau[k], side, h).value);
    }
    let r = model_residual(model, &q, &dq, &ddq, &tau);
    let unit_payload = PlantParameters {
        payload_mass: 1.0,
        ..PlantParameters::default()
    };
    let loaded = Plant::new(model, &unit_payload)
        .map_err(|error| LogError::new(None, None, error.to_string()))?
        .arm;
    let payload_torque = (r.iter().zip(model_residual(&loaded, &q, &dq, &ddq, &tau)))
        .map(|(unloaded, loaded)| (unloaded.iter().zip(loaded)).map(|(u, l)| u - l).collect())
        .collect();
    Ok(Residual {
        prismatic: (0..joints.len()).map(|j| model.is_prismatic(j)).collect(),
        joints,
        matched,
        t: log.t.clone(),
        dq,
        ddq,
        tau,
        r,
        payload_torque,
        half_window: side as f64 * median_step(&log.t),
        options,
    })
}

impl Residual {
    /// The samples at which joint `j` moves one way faster than `min_speed` over the whole
    /// smoothing window: the filter blurs friction's jump at a reversal over the window, so a
    /// sample nearer than that to a slow one holds some of the other direction's friction.
    /// The log's ends count as slow: there the window is not centred.
    pub fn moving(&self, j: usize, min_speed: f64) -> Vec<usize> {
        let Some(dq) = self.dq.get(j) else {
            return Vec::new();
        };
        let (t, h) = (&self.t, self.half_window);
        let (Some(&first), Some(&end)) = (t.first(), t.last()) else {
            return Vec::new();
        };
        let slow = |k: usize| dq[k].abs() <= min_speed;
        // The time since the last slow sample, forward, and until the next, backward.
        let mut since = vec![f64::INFINITY; t.len()];
        let mut last = first;
        for k in 0..t.len() {
            if slow(k) {
                last = t[k];
            }
            since[k] = t[k] - last;
        }
        let mut next = end;
        let mut usable = Vec::with_capacity(t.len());
        for k in (0..t.len()).rev() {
            if slow(k) {
                next = t[k];
            }
            if since[k] > h && next - t[k] > h {
                usable.push(k);
            }
        }
        usable.reverse();
        usable
    }
}

/// `tau - (M0 q'' + C0 q' + G0)` at every sample (Eq. 1 solved for d).
fn model_residual(
    model: &ArmModel,
    q: &[Vec<f64>],
    dq: &[Vec<f64>],
    ddq: &[Vec<f64>],
    tau: &[Vec<f64>],
) -> Vec<Vec<f64>> {
    let samples = tau.first().map_or(0, Vec::len);
    let mut data = ArmData::new(model);
    let mut r = vec![vec![0.0; samples]; tau.len()];
    let at = |signal: &[Vec<f64>], k: usize| -> JointVector {
        let mut v = ZERO_VECTOR;
        for (j, joint) in signal.iter().enumerate() {
            v[j] = joint[k];
        }
        v
    };
    for k in 0..samples {
        let nominal = inverse_dynamics(model, &mut data, &at(q, k), &at(dq, k), &at(ddq, k));
        for (j, joint) in r.iter_mut().enumerate() {
            joint[k] = tau[j][k] - nominal[j];
        }
    }
    r
}
