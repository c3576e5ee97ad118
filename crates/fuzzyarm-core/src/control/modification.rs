//! Robust modifications of the adaptive law (Ioannou and Sun, "Robust Adaptive Control",
//! ch. 8), beyond the paper. Eq. 13, `w' = -beta s phi`, integrates whatever `s` does not
//! explain, so under a disturbance the observer cannot represent (friction seen from (e, s))
//! the weights drift without bound until a fast loop bursts (`docs/robots.md`). Each
//! modification bounds them:
//!
//! - sigma-modification: `w' = -beta (s phi + sigma w)`, a leak toward 0 always;
//! - e-modification: `w' = -beta (s phi + nu |s| w)`, a leak that fades as `s` does;
//! - projection: the paper's law, each joint's weight vector put back onto the ball
//!   `|w_i| <= radius` after every update (the discrete form of the projection operator);
//! - dead-zone: the paper's law while `|s_i| > width`, the weights held inside it.
//!
//! The leaks change the Lyapunov argument: V' gains `-sigma w~'w`, which bounds W but leaves
//! a residual (the estimate is biased toward 0), so the L2 account still measures the bound
//! rather than assume it.

use crate::check::{Checker, Range};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The observer's robust modification (none: the paper's law).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Modification {
    #[default]
    None,
    /// `w' = -beta (s phi + sigma w)`.
    Sigma {
        /// Leak rate per unit beta, 1/(rad/s) like s phi over w.
        #[schemars(transform = Modification::LEAK.schema())]
        sigma: f64,
    },
    /// `w' = -beta (s phi + nu |s| w)`.
    EModification {
        #[schemars(transform = Modification::LEAK.schema())]
        nu: f64,
    },
    /// Each joint's weights kept within `|w_i| <= radius`, N m.
    Projection {
        #[schemars(transform = Modification::RADIUS.schema())]
        radius: f64,
    },
    /// No adaptation while `|s_i| <= width`, rad/s.
    DeadZone {
        #[schemars(transform = Modification::WIDTH.schema())]
        width: f64,
    },
}

impl Modification {
    pub const LEAK: Range = Range::positive(1e3);
    pub const RADIUS: Range = Range::positive(1e7);
    pub const WIDTH: Range = Range::positive(1e3);

    pub fn is_none(&self) -> bool {
        *self == Modification::None
    }

    pub fn check(&self, check: &mut Checker) {
        match *self {
            Modification::None => {}
            Modification::Sigma { sigma } => {
                check.range("sigma", sigma, Self::LEAK);
            }
            Modification::EModification { nu } => {
                check.range("nu", nu, Self::LEAK);
            }
            Modification::Projection { radius } => {
                check.range("radius", radius, Self::RADIUS);
            }
            Modification::DeadZone { width } => {
                check.range("width", width, Self::WIDTH);
            }
        }
    }

    /// For joint `i` with sliding variable `s_i` under gain `beta`: the gain its pass adapts
    /// with, and the leak `l` in `w' = -beta s phi - l w`.
    #[inline(always)]
    pub fn rates(&self, beta: f64, s_i: f64) -> (f64, f64) {
        match *self {
            Modification::None | Modification::Projection { .. } => (beta, 0.0),
            Modification::Sigma { sigma } => (beta, beta * sigma),
            Modification::EModification { nu } => (beta, beta * nu * s_i.abs()),
            Modification::DeadZone { width } if s_i.abs() <= width => (0.0, 0.0),
            Modification::DeadZone { .. } => (beta, 0.0),
        }
    }

    /// Puts a joint's `weights` back onto the ball (projection; the others leave them).
    #[inline]
    pub fn project(&self, weights: &mut [f64]) {
        if let Modification::Projection { radius } = *self {
            let norm = weights.iter().map(|w| w * w).sum::<f64>().sqrt();
            if norm > radius {
                let factor = radius / norm;
                weights.iter_mut().for_each(|w| *w *= factor);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_modification_gives_its_gain_and_leak() {
        assert_eq!(Modification::None.rates(800.0, 0.3), (800.0, 0.0));
        assert_eq!(
            Modification::Sigma { sigma: 0.5 }.rates(800.0, 0.3),
            (800.0, 400.0)
        );
        let (beta, leak) = Modification::EModification { nu: 2.0 }.rates(800.0, -0.25);
        assert_eq!((beta, leak), (800.0, 400.0));
        let zone = Modification::DeadZone { width: 0.1 };
        assert_eq!(zone.rates(800.0, 0.05), (0.0, 0.0));
        assert_eq!(zone.rates(800.0, -0.2), (800.0, 0.0));
        let mut w = [3.0, 4.0];
        Modification::Projection { radius: 2.5 }.project(&mut w);
        assert!((w[0] - 1.5).abs() < 1e-15 && (w[1] - 2.0).abs() < 1e-15);
        let mut inside = [0.3, 0.4];
        Modification::Projection { radius: 2.5 }.project(&mut inside);
        assert_eq!(inside, [0.3, 0.4]);
    }

    #[test]
    fn the_json_names_the_kind_and_its_parameter() {
        let sigma: Modification = serde_json::from_str(r#"{"kind": "sigma", "sigma": 0.01}"#)
            .expect("a sigma-modification");
        assert_eq!(sigma, Modification::Sigma { sigma: 0.01 });
        assert!(serde_json::from_str::<Modification>(r#"{"kind": "sigma", "nu": 1}"#).is_err());
        let mut check = Checker::default();
        Modification::DeadZone { width: -1.0 }.check(&mut check);
        assert!(!check.is_clean());
    }
}
