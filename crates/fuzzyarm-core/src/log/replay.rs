//! The observer replayed on a log: a law of the lab fed the log's states against the
//! configuration's reference, sample by sample, its weights adapting on the log's `s` as
//! `w' = -beta s phi` (Eq. 13). Its `d_hat` is what that observer would have estimated from
//! what the arm did; only if the log was recorded under that very law is it also what the
//! arm's torque contained. Beside the residual it shows how much of the true d the observer
//! can follow.

use super::data::{JointLog, LogError, median_step};
use super::residual::Residual;
use crate::config::Config;
use crate::control::observer::{BasisEvaluation, WeightUpdate};
use crate::control::{ControlInput, ControlOutput, ControllerKind, Law};
use crate::linalg::{JointVector, MAX_JOINTS, ZERO_VECTOR, with_dof};
use crate::trajectory::{JointReference, Plan};
use crate::trig::CellSinCos;

/// `d_hat` per arm joint at each of the log's samples, N m (N).
#[derive(Debug, Clone, PartialEq)]
pub struct ObserverReplay {
    pub kind: ControllerKind,
    pub d_hat: Vec<Vec<f64>>,
}

/// Replays `kind`'s observer on `log` (paired with the arm as `residual` found). Positions
/// and velocities are the log's own (the smoothed derivative where it has no velocities);
/// the reference is the configuration's, from the log's first time as 0; the weights are
/// updated once per sample over the time to the next.
pub fn replay_observer(
    config: &Config,
    kind: ControllerKind,
    log: &JointLog,
    residual: &Residual,
) -> Result<ObserverReplay, LogError> {
    let fail = |message: String| LogError::new(None, None, message);
    let nominal = config.arm.model().map_err(|e| fail(e.to_string()))?;
    let mut law = Law::build(kind, &nominal, &config.control, BasisEvaluation::Fast)
        .map_err(|e| fail(e.to_string()))?;
    if law.controller().observer().is_none() {
        return Err(fail(format!("{} has no observer to replay", kind.label())));
    }
    let plan = Plan::new(
        &nominal,
        &config.trajectory,
        config.path.as_ref(),
        &ZERO_VECTOR,
    )
    .map_err(|e| fail(e.to_string()))?;
    let joints = residual.joints.len().min(MAX_JOINTS);
    let samples = log.t.len();
    let consistent = residual.t.len() == samples
        && joints == nominal.dof()
        && residual.dq.iter().all(|dq| dq.len() == samples)
        && (residual.matched.log_joint.iter()).all(|&k| {
            log.q.get(k).is_some_and(|q| q.len() == samples)
                && (log.dq.as_ref()).is_none_or(|dq| dq.get(k).is_some_and(|v| v.len() == samples))
        });
    if !consistent {
        return Err(fail(
            "the residual was not made from this log on this configuration's arm".into(),
        ));
    }
    let signals = Signals {
        log,
        residual,
        plan: &plan,
    };
    let mut d_hat = vec![Vec::with_capacity(log.t.len()); joints];
    with_dof!(joints, replay_n(&mut law, &signals, &mut d_hat)).map_err(fail)?;
    Ok(ObserverReplay { kind, d_hat })
}

/// What a replay reads.
struct Signals<'a> {
    log: &'a JointLog,
    residual: &'a Residual,
    plan: &'a Plan,
}

fn replay_n<const N: usize>(
    law: &mut Law,
    signals: &Signals<'_>,
    d_hat: &mut [Vec<f64>],
) -> Result<(), String> {
    let Signals {
        log,
        residual,
        plan,
    } = signals;
    let (t, start) = (&log.t, log.t.first().copied().unwrap_or(0.0));
    let last_step = median_step(t);
    let mut phases = [CellSinCos::default(); MAX_JOINTS];
    let mut reference = JointReference::default();
    let mut output = ControlOutput::default();
    for k in 0..t.len() {
        let (mut q, mut dq): (JointVector, JointVector) = (ZERO_VECTOR, ZERO_VECTOR);
        for (j, &from) in residual.matched.log_joint.iter().enumerate().take(N) {
            q[j] = log.q[from][k];
            dq[j] = match &log.dq {
                Some(velocities) => velocities[from][k],
                None => residual.dq[j][k],
            };
        }
        plan.evaluate_n::<N>(t[k] - start, &mut phases, &mut reference)?;
        let period = t.get(k + 1).map_or(last_step, |next| next - t[k]);
        let input = ControlInput {
            t: t[k] - start,
            q: &q,
            dq: &dq,
            reference: &reference,
            update: WeightUpdate::Sampled { period },
        };
        law.compute_n::<N>(&input, &mut output);
        for (j, joint) in d_hat.iter_mut().enumerate().take(N) {
            joint.push(output.estimate[j]);
        }
    }
    Ok(())
}
