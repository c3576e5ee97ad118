//! A tuned parameter: a configuration path, the range searched and its scale, and the mapping
//! between its values and the search's coordinates in [0, 1].

use crate::error::TuneError;
use fuzzyarm_core::tunable::{TUNABLE, Values, tunable_at};
use serde::{Deserialize, Serialize};

/// A tuned parameter: a configuration path and the range searched.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Parameter {
    /// A path as `--set` takes it, e.g. `control.observer.beta`. A per-joint list (e.g.
    /// `control.pd.kp`) is set to one value on every joint.
    pub path: String,
    pub low: f64,
    pub high: f64,
    /// Searched on a logarithmic scale.
    pub log: bool,
}

impl Parameter {
    /// The parameter with its default range, or `--range`'s text `low..high` (logarithmic when
    /// the default is, or when the range spans more than a decade and is positive).
    pub fn new(path: &str, range: Option<&str>) -> Result<Self, TuneError> {
        let default = tunable_at(path);
        let (low, high, log) = match (range, default) {
            (Some(text), _) => {
                let (low, high) = parse_range(text).ok_or_else(|| TuneError::Range {
                    path: path.to_string(),
                    message: format!("expected low..high, got '{text}'"),
                })?;
                let log = default.map_or(low > 0.0 && high / low > 10.0, |d| d.log && low > 0.0);
                (low, high, log)
            }
            (None, Some(default)) => (default.low, default.high, default.log),
            (None, None) => {
                return Err(TuneError::Range {
                    path: path.to_string(),
                    message: format!(
                        "no default range; give one with --range {path}=low..high (defaults exist for {})",
                        TUNABLE
                            .iter()
                            .map(|t| t.path)
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                });
            }
        };
        if !(low.is_finite() && high.is_finite() && low < high) {
            return Err(TuneError::Range {
                path: path.to_string(),
                message: format!("the range must be finite with low < high, got {low}..{high}"),
            });
        }
        Ok(Self {
            path: path.to_string(),
            low,
            high,
            log,
        })
    }

    /// The value at scaled coordinate `x` (clamped to [0, 1]).
    pub fn value(&self, x: f64) -> f64 {
        let x = if x.is_nan() { 0.5 } else { x.clamp(0.0, 1.0) };
        // The ends exactly (exp of a log is a rounding away).
        if x == 0.0 || x == 1.0 {
            return if x == 0.0 { self.low } else { self.high };
        }
        let value = if self.log {
            (self.low.ln() + x * (self.high.ln() - self.low.ln())).exp()
        } else {
            self.low + x * (self.high - self.low)
        };
        // The ends exactly, not a rounding beyond them.
        value.clamp(self.low, self.high)
    }

    /// The nearest value the field can hold: a count is whole, a control period a whole
    /// number (at least one) of integration steps `dt`.
    pub fn quantised(&self, value: f64, dt: f64) -> f64 {
        match tunable_at(&self.path).map_or(Values::Real, |t| t.values) {
            Values::Whole => value.round(),
            Values::StepsOfDt => (value / dt).round().max(1.0) * dt,
            Values::Real => value,
        }
    }

    /// The scaled coordinate of `value` (clamped to [0, 1]).
    pub fn coordinate(&self, value: f64) -> f64 {
        let x = if self.log {
            (value.max(self.low).ln() - self.low.ln()) / (self.high.ln() - self.low.ln())
        } else {
            (value - self.low) / (self.high - self.low)
        };
        if x.is_nan() { 0.5 } else { x.clamp(0.0, 1.0) }
    }
}

fn parse_range(text: &str) -> Option<(f64, f64)> {
    let (low, high) = text.split_once("..")?;
    Some((low.trim().parse().ok()?, high.trim().parse().ok()?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scaled_coordinates_round_trip_on_both_scales() {
        for parameter in [
            Parameter::new("control.observer.beta", None).unwrap(),
            Parameter::new("control.smc.boundary_layer", None).unwrap(),
        ] {
            for x in [0.0, 0.25, 0.5, 1.0] {
                let back = parameter.coordinate(parameter.value(x));
                assert!(
                    (back - x).abs() < 1e-12,
                    "{}: {x} -> {back}",
                    parameter.path
                );
            }
            assert_eq!(parameter.value(-1.0), parameter.low);
            assert_eq!(parameter.value(2.0), parameter.high);
        }
        let beta = Parameter::new("control.observer.beta", None).unwrap();
        // Logarithmic: the middle of 1..1e6 is 1000, not 500 000.
        assert!((beta.value(0.5) - 1e3).abs() < 1e-9);
    }

    #[test]
    fn ranges_parse_or_name_the_problem() {
        let c = Parameter::new("control.c", Some("5..200")).unwrap();
        assert_eq!((c.low, c.high, c.log), (5.0, 200.0, true));
        assert!(Parameter::new("control.c", Some("200..5")).is_err());
        // A field without a default range needs one, and is linear unless it spans decades.
        assert!(Parameter::new("plant.payload_mass", None).is_err());
        let custom = Parameter::new("plant.payload_mass", Some("0.5..2")).unwrap();
        assert!(!custom.log);
        assert!(
            Parameter::new("plant.payload_mass", Some("0.1..20"))
                .unwrap()
                .log
        );
        // A default's scale holds for a given range too.
        assert!(
            Parameter::new("plant.mass_scale", Some("0.8..1.2"))
                .unwrap()
                .log
        );
    }
}
