//! A push by the pointer. The grabbed point of a link is pulled toward the pointer by a
//! spring-damper, its force capped. The force, computed from the run the pointer grabbed, acts
//! at the same link point on every live run's plant, so the controllers compare under one push.
//!
//! The push is recorded into the configuration's `plant.pushes` as it pushes, which the runs
//! apply live: a new sample at most [`SAMPLES_PER_SECOND`] times a simulated second (the first
//! at once), each held until the next. A hand changes its push a few times a second, and ten
//! samples keep a 10 s push to about a hundred entries (about 11 kB). Each sample starts a
//! quarter step into the step the frame stands at, after that step's first RK4 stage and
//! before its second, and the configuration changes before that step is taken, so the runs
//! saw exactly what the configuration says: a link, a lesson or `simulate --config` replays the
//! push bit for bit. A fork keeps the recorded pushes (those after its time act again).

use crate::config::Config;
use crate::model::arm::{ArmData, ArmModel};
use crate::model::frames::{self, BodyPoint};
use crate::model::plant::Push;
use crate::render::scene::PushArrow;
use crate::session::Session;
use crate::sim::{JointSignal, ScalarSignal, Signal};
use serde::Serialize;

/// New samples a simulated second, at most.
pub const SAMPLES_PER_SECOND: f64 = 10.0;
/// How long a sample is held unless a newer one or the release ends it, s: a frame that
/// stalls longer lets the push lapse, live and in a replay alike.
const HOLD_SECONDS: f64 = 1.0;
/// Forces are recorded to a tenth of a newton.
const FORCE_STEP: f64 = 0.1;

/// The spring that pulls the grabbed point: it reaches its cap, twice the arm's weight, when
/// the pointer is a quarter of the reach away; critically damped for the arm's whole mass.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Spring {
    /// N/m
    stiffness: f64,
    /// N s/m
    damping: f64,
    /// N
    cap: f64,
}

impl Spring {
    fn for_arm(arm: &ArmModel) -> Self {
        let mass = arm_mass(arm).max(1e-3);
        let cap = 2.0 * mass * 9.81;
        let stiffness = cap / (0.25 * arm.reach().max(1e-3));
        Self {
            stiffness,
            damping: 2.0 * (stiffness * mass).sqrt(),
            cap,
        }
    }

    /// `k (target - p) - c v`, capped at `cap`, to a tenth of a newton toward zero (so the
    /// cap holds).
    fn force(&self, target: [f64; 3], position: [f64; 3], velocity: [f64; 3]) -> [f64; 3] {
        let raw: [f64; 3] = std::array::from_fn(|k| {
            self.stiffness * (target[k] - position[k]) - self.damping * velocity[k]
        });
        let size = raw.iter().map(|f| f * f).sum::<f64>().sqrt();
        let scale = if size > self.cap {
            self.cap / size
        } else {
            1.0
        };
        raw.map(|f| (f * scale / FORCE_STEP).trunc() * FORCE_STEP)
    }
}

/// The arm's moving mass, kg.
fn arm_mass(arm: &ArmModel) -> f64 {
    match arm {
        ArmModel::Planar(planar) => planar.links().iter().map(|l| l.mass).sum(),
        ArmModel::Spatial(chain) => chain.inertias().iter().map(|b| b.mass).sum(),
    }
}

/// A push the pointer holds.
#[derive(Debug, Clone, PartialEq)]
pub struct PointerPush {
    /// The grabbed run, whose state the spring reads.
    run: usize,
    pub link: String,
    /// The grabbed point in the link's frame, m.
    pub point: [f64; 3],
    at: BodyPoint,
    /// Where the pointer pulls, world frame, m.
    pub target: [f64; 3],
    /// The grabbed point now, world frame, m.
    pub grip: [f64; 3],
    /// The force acting now, world frame, N.
    pub force: [f64; 3],
    spring: Spring,
    /// The sample being held: its index in `plant.pushes`.
    sample: Option<usize>,
    /// The runs' time at the frame that read the pointer for that sample, s.
    read_at: f64,
}

/// The push for the page's status.
#[derive(Debug, Clone, Serialize)]
pub struct PushStatus {
    pub link: String,
    pub point: [f64; 3],
    pub force: [f64; 3],
    pub newtons: f64,
    /// The cap of the spring's force, N.
    pub cap: f64,
    /// The pushes recorded into the configuration so far.
    pub samples: usize,
    /// The grabbed run's latest true disturbance and its observer's estimate, per joint, N m.
    pub d: Vec<f64>,
    pub dhat: Vec<f64>,
    pub timing: PushTiming,
}

/// When the newest sample of the force reaches the plant.
#[derive(Debug, Clone, Serialize)]
pub struct PushTiming {
    /// When the frame that read the pointer for it ran (the runs' time), when it acts from,
    /// and the control period, s: it acts from the next step.
    pub read_at: f64,
    pub acts_from: f64,
    pub control_period: f64,
    /// The first sample the grabbed run recorded at or after that start, and the push force
    /// it recorded there, N (NaN until it has): what the plant was given.
    pub first_recorded_at: f64,
    pub first_recorded_force: [f64; 3],
}

/// The body that a segment of the view's arm belongs to: a planar arm's segment `k` is link
/// `k + 1`; a spatial arm's first segment is the base's post, then joint to joint.
fn segment_body(arm: &ArmModel, segment: usize) -> Option<usize> {
    let body = match arm {
        ArmModel::Planar(_) => Some(segment),
        ArmModel::Spatial(_) => segment.checked_sub(1),
    };
    body.filter(|&b| b < arm.dof())
}

/// The link that is body `body`'s own frame (the child link of its moving joint).
fn body_link(arm: &ArmModel, body: usize) -> Option<String> {
    arm.link_frames()
        .into_iter()
        .find(|f| f.body == Some(body) && f.placement == crate::model::spatial::Placement::IDENTITY)
        .map(|f| f.name)
}

impl PointerPush {
    /// Run `run`'s point under the pointer at `at` (world), on the link of the view's segment
    /// `segment`; None off the arm's moving links.
    pub fn grab(session: &Session, run: usize, segment: usize, at: [f64; 3]) -> Option<Self> {
        let simulation = &session.runs().get(run)?.simulation;
        let arm = simulation.plant_arm();
        let body = segment_body(arm, segment)?;
        let link = body_link(arm, body)?;
        let mut data = ArmData::new(arm);
        let q = simulation.state().q;
        let point = frames::world_to_body(arm, &mut data, &q, body, at);
        Some(Self {
            run,
            link,
            point,
            at: BodyPoint {
                body: Some(body),
                point,
            },
            target: at,
            grip: at,
            force: [0.0; 3],
            spring: Spring::for_arm(arm),
            sample: None,
            read_at: 0.0,
        })
    }

    /// The frame's pull: the spring's force from the grabbed run's state, and the session's
    /// configuration with it recorded, which the runs apply from their next step. None where
    /// the runs went back in time (a reset, a restart) or the grabbed run is gone: the push
    /// lets go.
    pub fn pull(&mut self, session: &Session) -> Option<Config> {
        let simulation = &session.runs().get(self.run)?.simulation;
        let arm = simulation.plant_arm();
        let n = arm.dof();
        let mut data = ArmData::new(arm);
        let state = simulation.state();
        let jacobian = frames::point_jacobian(arm, &mut data, &state.q, &self.at);
        let velocity = jacobian
            .rows
            .map(|row| (0..n).map(|j| row[j] * state.dq[j]).sum());
        self.grip = jacobian.position;
        let wanted = self.spring.force(self.target, self.grip, velocity);
        let mut config = session.config().clone();
        let (t, dt) = (session.time(), config.simulation.dt);
        let start = t + 0.25 * dt;
        let pushes = &mut config.plant.pushes;
        let held = self.sample.and_then(|i| pushes.get_mut(i));
        if held.as_ref().is_some_and(|sample| sample.from > start) {
            return None;
        }
        match held.filter(|sample| sample.to > t) {
            // (Half a step of slack: frames a sample period apart take a sample each.)
            Some(sample)
                if sample.force == wanted
                    || start - sample.from < 1.0 / SAMPLES_PER_SECOND - 0.5 * dt =>
            {
                // The held sample goes on; a change waits for the next sample.
                sample.to = start + HOLD_SECONDS;
                self.force = sample.force;
            }
            held => {
                if let Some(sample) = held {
                    sample.to = start;
                }
                pushes.push(Push {
                    link: self.link.clone(),
                    point: self.point,
                    force: wanted,
                    from: start,
                    to: start + HOLD_SECONDS,
                });
                self.sample = Some(pushes.len() - 1);
                self.force = wanted;
                self.read_at = t;
            }
        }
        Some(config)
    }

    /// Lets go: the session's configuration with the held sample ending a quarter step after
    /// now (None: nothing to change).
    pub fn release(self, session: &Session) -> Option<Config> {
        let mut config = session.config().clone();
        let t = session.time();
        let end = t + 0.25 * config.simulation.dt;
        let sample = self.sample.and_then(|i| config.plant.pushes.get_mut(i))?;
        // Lapsed, or the runs went back before it (a reset in the same frame).
        if sample.to <= t || sample.from > end {
            return None;
        }
        sample.to = end;
        Some(config)
    }

    fn newtons(&self) -> f64 {
        self.force.iter().map(|f| f * f).sum::<f64>().sqrt()
    }

    /// The push drawn as an arrow.
    pub fn arrow(&self) -> PushArrow {
        PushArrow {
            from: self.grip,
            to: self.target,
            newtons: self.newtons(),
        }
    }

    pub fn status(&self, session: &Session) -> Option<PushStatus> {
        let run = session.runs().get(self.run)?;
        let recorder = run.simulation.recorder();
        let latest = |signal| -> Vec<f64> {
            (0..session.config().dof())
                .map(|j| recorder.last(Signal::Joint(signal, j)).unwrap_or(f64::NAN))
                .collect()
        };
        let config = session.config();
        let acts_from = (self.sample)
            .and_then(|i| config.plant.pushes.get(i))
            .map_or(f64::NAN, |sample| sample.from);
        let first = recorder.first_at_or_after(acts_from);
        let recorded = |signal| match first < recorder.len() {
            true => recorder.value(signal, first),
            false => f64::NAN,
        };
        let force = [
            ScalarSignal::PushX,
            ScalarSignal::PushY,
            ScalarSignal::PushZ,
        ];
        Some(PushStatus {
            timing: PushTiming {
                read_at: self.read_at,
                acts_from,
                control_period: config.simulation.control_period(),
                first_recorded_at: recorded(Signal::Time),
                first_recorded_force: force.map(|f| recorded(Signal::Scalar(f))),
            },
            d: latest(JointSignal::Disturbance),
            dhat: latest(JointSignal::Estimate),
            link: self.link.clone(),
            point: self.point,
            force: self.force,
            newtons: self.newtons(),
            cap: self.spring.cap,
            samples: session.config().plant.pushes.len(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The spring's force points from the grabbed point to the pointer, grows with the
    /// distance, and never passes its cap, rounded or not.
    #[test]
    fn the_spring_pulls_toward_the_pointer_within_its_cap() {
        let spring = Spring {
            stiffness: 100.0,
            damping: 10.0,
            cap: 39.24,
        };
        let near = spring.force([0.1, 0.0, 0.0], [0.0; 3], [0.0; 3]);
        assert_eq!(near, [10.0, 0.0, 0.0]);
        for target in [[0.307, -0.245, 0.0], [5.0, 3.0, 0.0], [-2.0, 0.1, 0.7]] {
            let force = spring.force(target, [0.0; 3], [0.0; 3]);
            let size = force.iter().map(|f| f * f).sum::<f64>().sqrt();
            assert!(size <= spring.cap, "{force:?}: {size}");
            assert!(size > spring.cap - 0.2, "{force:?}: {size}");
            assert!((0..3).all(|k| force[k] * target[k] >= 0.0), "{force:?}");
        }
        // Moving toward the pointer, the damper holds it back.
        let moving = spring.force([0.1, 0.0, 0.0], [0.0; 3], [0.5, 0.0, 0.0]);
        assert_eq!(moving, [5.0, 0.0, 0.0]);
    }
}
