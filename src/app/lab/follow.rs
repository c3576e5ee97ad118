//! Follow mode: the tool leads where a hand puts its target (the view's disc dragged, or the
//! keys). The configuration's `path` becomes a followed target (`PathShape::Follow`) that
//! starts where the tool is at t = 0; the hand's goal is sampled into it as the runs go, so a
//! link, a lesson or `simulate --config` replays the motion bit for bit:
//! - a sample at most every [`follow::STEP_TIME`] of simulated time, moved toward the goal by at
//!   most the path's speed times that (the configuration's own check), so the followed point's
//!   acceleration, and with it q_d'', stays under [`follow::acceleration_bound`];
//! - each sample stamped on the second knot after the runs' time
//!   ([`follow_path::earliest_new_sample`]), so the knots the runs have used stay as they were:
//!   the samples apply live, and a replay resolves the same knots;
//! - the last sample held again before the runs reach the span's end, which would otherwise
//!   move under them.

use crate::config::Config;
use crate::model::arm::{ArmData, ArmModel};
use crate::model::frames;
use crate::session::Session;
use crate::trajectory::follow;
use crate::trajectory::follow_path;
use crate::trajectory::{PathShape, ToolPath, Trajectory, Waypoint};

/// The hand's goal and what the configuration held before following.
#[derive(Debug, Clone, PartialEq)]
pub struct Follower {
    /// Where the hand wants the tool (world frame, m).
    pub goal: [f64; 3],
    /// The goal when a drag of the disc began.
    dragged_from: Option<[f64; 3]>,
    /// How far the goal may go from the base: a little past the arm's reach, m.
    bound: f64,
    /// The path this follower last wrote: one the configuration no longer holds (another was
    /// loaded) ends follow mode.
    pub written: Option<ToolPath>,
    before: (Trajectory, Option<ToolPath>),
}

impl Follower {
    /// Follow mode on `config`: its path (or the arm's tip) becomes a followed target that
    /// starts where that point is at the initial state; the runs restart on it.
    pub fn start(config: &Config) -> Option<(Self, Config)> {
        let model = config.arm.model().ok()?;
        let q = crate::linalg::vector_from_slice(&config.initial.q);
        let (link, point, orientation, posture) = match &config.path {
            Some(path) => (
                path.link.clone(),
                path.point,
                path.orientation,
                path.posture.clone(),
            ),
            None => {
                let (link, point) = tip(&model)?;
                (link, point, false, Vec::new())
            }
        };
        let at = model.body_point(&link, point)?;
        let start = frames::point_jacobian(&model, &mut ArmData::new(&model), &q, &at).position;
        let mut next = config.clone();
        next.trajectory.clear();
        next.path = Some(ToolPath {
            link,
            point,
            orientation,
            posture,
            shape: PathShape::Follow {
                samples: vec![Waypoint {
                    time: 0.0,
                    position: start,
                }],
                bandwidth: 6.0,
                speed: 0.5,
            },
        });
        let follower = Self {
            goal: start,
            dragged_from: None,
            bound: 1.1 * model.reach(),
            written: next.path.clone(),
            before: (config.trajectory.clone(), config.path.clone()),
        };
        Some((follower, next))
    }

    /// Follow mode off: the configuration as it was before, its runs restarted.
    pub fn stop(self, config: &Config) -> Config {
        let mut config = config.clone();
        (config.trajectory, config.path) = self.before;
        config
    }

    /// A drag of the disc by `offset` (world frame, m) from where it began.
    pub fn drag(&mut self, offset: [f64; 3], released: bool) {
        let from = *self.dragged_from.get_or_insert(self.goal);
        self.goal = std::array::from_fn(|k| from[k] + offset[k]);
        self.keep_in_reach();
        if released {
            self.dragged_from = None;
        }
    }

    /// Moves the goal by `direction` (world frame, a unit or less) at the path's speed for
    /// `seconds`, a planar arm's in its plane.
    pub fn nudge(&mut self, config: &Config, direction: [f64; 3], seconds: f64) {
        let speed = match config.path.as_ref().map(|p| &p.shape) {
            Some(PathShape::Follow { speed, .. }) => *speed,
            _ => return,
        };
        let planar = config.arm.urdf.is_none();
        for k in 0..3 {
            if !(planar && k == 2) {
                self.goal[k] += direction[k] * speed * seconds;
            }
        }
        self.keep_in_reach();
    }

    /// The goal brought back within [`Follower::bound`] of the base (a key held on does not
    /// send it off).
    fn keep_in_reach(&mut self) {
        let distance = self.goal.iter().map(|g| g * g).sum::<f64>().sqrt();
        if distance > self.bound {
            let scale = self.bound / distance;
            self.goal = self.goal.map(|g| g * scale);
        }
    }

    /// The frame's sample, where one is due: the session's configuration with it added (None:
    /// nothing to add, or the configuration follows no target any more). One is due where the
    /// goal is away from the last, or where the runs near the span's end (the last sample held
    /// again): the runs then never pass an end that a later sample moves, which a replay of the
    /// whole would not hold at.
    pub fn sample(&mut self, session: &Session) -> Option<Config> {
        let Some(ToolPath {
            shape:
                PathShape::Follow {
                    samples,
                    speed,
                    bandwidth,
                },
            ..
        }) = session.config().path.as_ref()
        else {
            return None;
        };
        let last = *samples.last()?;
        let start = samples.first().map_or(0.0, |s| s.time);
        let time = follow_path::earliest_new_sample(start, session.time());
        if time < last.time + follow::STEP_TIME - 1e-9 {
            return None;
        }
        let away: [f64; 3] = std::array::from_fn(|k| self.goal[k] - last.position[k]);
        let distance = away.iter().map(|d| d * d).sum::<f64>().sqrt();
        // The span ends SETTLING / w after the last sample; a frame steps at most a second.
        let end = last.time + follow::SETTLING / *bandwidth;
        if distance < 1e-6 && time < end - HOLD_AHEAD {
            return None;
        }
        // Just under the most the check allows, so rounding never refuses it.
        let most = *speed * follow::STEP_TIME * (1.0 - 1e-6);
        let scale = (most / distance).min(1.0);
        let sample = Waypoint {
            time,
            position: std::array::from_fn(|k| last.position[k] + away[k] * scale),
        };
        // The configuration is copied only for a sample that is due, not every frame.
        let mut config = session.config().clone();
        if let Some(ToolPath {
            shape: PathShape::Follow { samples, .. },
            ..
        }) = config.path.as_mut()
        {
            samples.push(sample);
        }
        self.written = config.path.clone();
        Some(config)
    }
}

/// How long before a followed target's span ends the last sample is held again, s: longer
/// than a frame's steps (at most a second of simulated time).
const HOLD_AHEAD: f64 = 1.1;

/// The arm's tip as a link and a point on it: a planar arm's end (`linkN` at its length); a
/// URDF's link that rides farthest out on the last moving body (its tool frame, where it has
/// one), at the link's origin.
fn tip(model: &ArmModel) -> Option<(String, [f64; 3])> {
    match model {
        ArmModel::Planar(arm) => {
            let n = arm.dof();
            let length = arm.links().last()?.length;
            Some((format!("link{n}"), [length, 0.0, 0.0]))
        }
        ArmModel::Spatial(chain) => {
            let last = chain.dof().checked_sub(1)?;
            let farthest = (chain.links().iter())
                .filter(|frame| frame.body == Some(last))
                .max_by(|a, b| {
                    let reach = |f: &&frames::LinkFrame| f.placement.translation.norm();
                    reach(a).total_cmp(&reach(b))
                })?;
            Some((farthest.name.clone(), [0.0; 3]))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The follower as the app drives it, a frame of 1/60 s at a time: the hand moves, rests
    /// longer than the filter's settling, and moves again. Every sample applies live, and a
    /// replay of the finished configuration from t = 0 matches the runs bit for bit.
    #[test]
    fn a_followed_hand_with_a_rest_replays_bit_for_bit() {
        let mut config = crate::presets::load("three-link").unwrap();
        config.controllers = vec![crate::control::ControllerKind::Proposed];
        let (mut follower, config) = Follower::start(&config).unwrap();
        let mut session = Session::new(config).unwrap();
        let frame = 1.0 / 60.0;
        let steps = (frame / session.config().simulation.dt).round() as u64;
        let mut frames = 0;
        while session.time() < 6.0 {
            // Left for a second, still for three and a half, then up.
            let moving = match session.time() {
                t if t < 1.0 => Some([-1.0, 0.0, 0.0]),
                t if t >= 4.5 => Some([0.0, 1.0, 0.0]),
                _ => None,
            };
            if let Some(direction) = moving {
                let config = session.config().clone();
                follower.nudge(&config, direction, frame);
            }
            if let Some(config) = follower.sample(&session) {
                let applied = session.apply(config).unwrap();
                assert!(
                    matches!(applied, crate::session::Applied::Live),
                    "at {}",
                    session.time()
                );
            }
            session.step_for(steps, f64::INFINITY);
            frames += 1;
        }
        assert!(frames > 300);
        let samples = match &session.config().path.as_ref().unwrap().shape {
            PathShape::Follow { samples, .. } => samples.len(),
            _ => unreachable!(),
        };
        assert!(samples > 20, "{samples} samples, the rest held among them");
        let mut replay = Session::new(session.config().clone()).unwrap();
        let left = ((session.time() - replay.time()) / session.config().simulation.dt).round();
        replay.step_for(left as u64, f64::INFINITY);
        assert_eq!(replay.time(), session.time());
        let state = |s: &Session| *s.runs()[0].simulation.state();
        assert_eq!(state(&replay).q, state(&session).q);
        assert_eq!(state(&replay).dq, state(&session).dq);
    }
}
