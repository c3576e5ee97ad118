//! A target moved by hand, followed: the samples of where the hand put it, each held from its
//! time, and the point that follows them through a critically damped filter of bandwidth w,
//! `r'' = w^2 (p - r) - 2 w r'` (docs/model.md, "A target followed"). Between two samples the
//! filter has a closed form, so r, r' and r'' at any time are exact and depend only on the
//! samples up to it: a sample added later changes nothing before its time.

use crate::check::Range;
use crate::model::spatial::Vec3;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Positions within 100 m of the world's origin (of a link's frame for a point on it).
pub const POSITION: Range = Range::symmetric(100.0);

/// Where the point is at a time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Waypoint {
    /// s
    #[schemars(transform = crate::check::TIME.schema())]
    pub time: f64,
    /// m, world frame.
    #[schemars(transform = POSITION.schema())]
    pub position: [f64; 3],
}

/// Where the followed point is, how fast it moves and accelerates (world frame, m, m/s, m/s^2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Followed {
    pub position: Vec3,
    pub velocity: Vec3,
    pub acceleration: Vec3,
}

/// The filter walked forward through the samples: asked at times that do not decrease, each
/// answer costs the samples passed since the last.
#[derive(Debug, Clone)]
pub struct FollowWalker<'a> {
    samples: &'a [Waypoint],
    bandwidth: f64,
    /// The sample whose target acts now, and the filter's state at its time.
    index: usize,
    position: Vec3,
    velocity: Vec3,
}

impl<'a> FollowWalker<'a> {
    /// At the first sample, at rest on it (no samples: at rest at the origin).
    pub fn new(samples: &'a [Waypoint], bandwidth: f64) -> Self {
        let position = samples
            .first()
            .map_or(Vec3::zeros(), |s| Vec3::from(s.position));
        Self {
            samples,
            bandwidth,
            index: 0,
            position,
            velocity: Vec3::zeros(),
        }
    }

    /// The filter's state `tau` after the current sample's time, toward its target:
    /// `x = (A + B tau) e^(-w tau)` with `x = r - p`, `A = x(0)`, `B = x'(0) + w A`.
    fn response(&self, tau: f64) -> Followed {
        let w = self.bandwidth;
        let target = self
            .samples
            .get(self.index)
            .map_or(self.position, |s| Vec3::from(s.position));
        let a = self.position - target;
        let b = self.velocity + w * a;
        let decay = (-w * tau).exp();
        Followed {
            position: target + (a + b * tau) * decay,
            velocity: (self.velocity - w * b * tau) * decay,
            acceleration: (w * w * a + (w * w * tau - 2.0 * w) * b) * decay,
        }
    }

    /// The followed point at `t` (not before the last time asked). Before the first sample it
    /// rests there.
    pub fn at(&mut self, t: f64) -> Followed {
        let Some(first) = self.samples.first() else {
            return self.response(0.0);
        };
        if t <= first.time {
            return Followed {
                position: Vec3::from(first.position),
                velocity: Vec3::zeros(),
                acceleration: Vec3::zeros(),
            };
        }
        // Move on to the sample acting at t, the state carried to each sample's time.
        while let Some(next) = self.samples.get(self.index + 1)
            && next.time <= t
        {
            let carried = self.response(next.time - self.samples[self.index].time);
            self.position = carried.position;
            self.velocity = carried.velocity;
            self.index += 1;
        }
        self.response(t - self.samples[self.index].time)
    }
}

/// The followed point at `t`, walked from the first sample.
pub fn followed_at(samples: &[Waypoint], bandwidth: f64, t: f64) -> Followed {
    FollowWalker::new(samples, bandwidth).at(t)
}

/// How much of the filter's settling a follow path's span holds after its last sample, in
/// time constants 1/w: the last step's response is then below 5e-4 of it (`(1 + 10) e^-10`).
pub const SETTLING: f64 = 10.0;

/// The time over which a sample's step is capped: a sample moves at most `speed` times the
/// time since the one before, and never more than `speed` times this (s).
pub const STEP_TIME: f64 = 0.1;

/// The largest acceleration the followed point can have, m/s^2, when each sample moves at most
/// `speed * min(gap, STEP_TIME)` from the one before. The filter is linear: a step D at time
/// t_k accelerates it by `D w^2 (1 - w tau) e^(-w tau)` a time `tau` later, so
/// `|r''| <= w^2 speed sum_k min(gap_k, STEP_TIME) g(tau_k)` with `g(tau) = |1 - w tau|
/// e^(-w tau)`. The sum is one of g over disjoint intervals no longer than STEP_TIME, so it is
/// at most g's integral, `2 / (e w)`, plus its total variation `1 + 2 e^-2` times STEP_TIME.
pub fn acceleration_bound(bandwidth: f64, speed: f64) -> f64 {
    let w = bandwidth;
    let variation = 1.0 + 2.0 * (-2.0f64).exp();
    w * w * speed * (2.0 / (std::f64::consts::E * w) + variation * STEP_TIME)
}
