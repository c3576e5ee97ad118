//! Uncertain plants: the true plant's fields known only within a distribution, sampled the same
//! way on every platform (MATLAB's `ureal` and `usample`, for this model).
//!
//! A document's optional `uncertainty` names plant fields by path, each with a distribution
//! (uniform, or normal truncated to the field's range), a sample count and a seed. Sample `k`
//! is drawn from its own ChaCha8 stream (stream `k` of the seed), so it is the same whether it
//! is drawn alone, in a shard or among all of them. Its normal deviates use `libm`'s `log` and
//! `cos`, Rust code on every target, so a wasm page draws the bits a native run does.

use crate::check::{Checker, Range};
use crate::format::short_number;
use crate::model::{ExternalTorque, FrictionParameters, PlantParameters};
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// How uncertain the plant is, and how many plants a Monte-Carlo run draws.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Uncertainty {
    /// The uncertain fields, each drawn independently of the others.
    pub parameters: Vec<UncertainParameter>,
    /// Plants a Monte-Carlo run draws.
    #[serde(default = "Uncertainty::default_samples")]
    #[schemars(transform = Uncertainty::SAMPLES.schema())]
    pub samples: usize,
    /// The generator's seed: the same seed gives the same plants on every platform.
    #[serde(default)]
    pub seed: u64,
}

/// One uncertain field.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct UncertainParameter {
    /// One of [`UNCERTAIN_FIELDS`]: `plant.mass_scale`, `plant.link_mass_scale[j]`,
    /// `plant.link_inertia_scale[j]`, `plant.payload_mass`, `plant.friction.coulomb`,
    /// `plant.friction.viscous`, `plant.external.torque[j]` (a step) or
    /// `plant.external.amplitude[j]` (a sine); without `[j]`, one value for every joint or link.
    pub path: String,
    pub distribution: Distribution,
}

/// A field's distribution.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Distribution {
    /// Every value in `[low, high]` equally likely.
    Uniform { low: f64, high: f64 },
    /// Normal, truncated to the field's range (a draw outside it is drawn again).
    Normal { mean: f64, sd: f64 },
}

impl std::fmt::Display for Distribution {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Distribution::Uniform { low, high } => {
                write!(f, "{}..{}", short_number(low), short_number(high))
            }
            Distribution::Normal { mean, sd } => {
                write!(f, "{}~{}", short_number(mean), short_number(sd))
            }
        }
    }
}

impl std::str::FromStr for UncertainParameter {
    type Err = String;

    /// `plant.mass_scale=0.7..1.5` (uniform) or `plant.friction.coulomb=30~10` (normal: mean,
    /// standard deviation); the values are checked with the document.
    fn from_str(text: &str) -> Result<Self, String> {
        let (path, distribution) = text
            .split_once('=')
            .ok_or_else(|| format!("'{text}': expected PATH=LOW..HIGH or PATH=MEAN~SD"))?;
        let number = |part: &str| {
            part.trim()
                .parse::<f64>()
                .map_err(|_| format!("'{text}': '{}' is not a number", part.trim()))
        };
        let distribution = if let Some((low, high)) = distribution.split_once("..") {
            Distribution::Uniform {
                low: number(low)?,
                high: number(high)?,
            }
        } else if let Some((mean, sd)) = distribution.split_once('~') {
            Distribution::Normal {
                mean: number(mean)?,
                sd: number(sd)?,
            }
        } else {
            return Err(format!(
                "'{text}': expected LOW..HIGH (uniform) or MEAN~SD (normal) after '='"
            ));
        };
        Ok(Self {
            path: path.trim().to_string(),
            distribution,
        })
    }
}

/// A field that may be uncertain: its path without an index, what it is, and its range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UncertainField {
    pub path: &'static str,
    pub label: &'static str,
    pub range: Range,
    /// Takes a joint index (`[j]`), or none for every joint.
    pub per_joint: bool,
}

/// Every field `uncertainty` may name.
pub const UNCERTAIN_FIELDS: &[UncertainField] = &[
    UncertainField {
        path: "plant.mass_scale",
        label: "mass and inertia factor",
        range: PlantParameters::MASS_SCALE,
        per_joint: false,
    },
    UncertainField {
        path: "plant.payload_mass",
        label: "payload, kg",
        range: PlantParameters::PAYLOAD_MASS,
        per_joint: false,
    },
    UncertainField {
        path: "plant.link_mass_scale",
        label: "a link's mass and inertia factor",
        range: PlantParameters::MASS_SCALE,
        per_joint: true,
    },
    UncertainField {
        path: "plant.link_inertia_scale",
        label: "a link's inertia factor",
        range: PlantParameters::MASS_SCALE,
        per_joint: true,
    },
    UncertainField {
        path: "plant.friction.coulomb",
        label: "Coulomb friction, N m",
        range: FrictionParameters::COULOMB,
        per_joint: false,
    },
    UncertainField {
        path: "plant.friction.viscous",
        label: "viscous friction, N m s/rad",
        range: FrictionParameters::VISCOUS,
        per_joint: false,
    },
    UncertainField {
        path: "plant.external.torque",
        label: "external step torque, N m",
        range: ExternalTorque::TORQUE,
        per_joint: true,
    },
    UncertainField {
        path: "plant.external.amplitude",
        label: "external sine amplitude, N m",
        range: ExternalTorque::TORQUE,
        per_joint: true,
    },
];

/// A parsed path: the field and the joint (`None`: every joint, or a field of the whole plant).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Target {
    pub field: &'static UncertainField,
    pub joint: Option<usize>,
}

impl Target {
    /// Reads `plant.friction.coulomb` or `plant.external.amplitude[1]`.
    pub fn parse(path: &str) -> Result<Self, String> {
        let (name, joint) = match path.split_once('[') {
            Some((name, rest)) => {
                let joint = rest
                    .strip_suffix(']')
                    .and_then(|index| index.parse::<usize>().ok())
                    .ok_or_else(|| format!("bad joint index in '{path}'"))?;
                (name, Some(joint))
            }
            None => (path, None),
        };
        let field = UNCERTAIN_FIELDS
            .iter()
            .find(|field| field.path == name)
            .ok_or_else(|| format!("'{path}' cannot be uncertain: use one of {}", field_list()))?;
        if joint.is_some() && !field.per_joint {
            return Err(format!("{} takes no joint index", field.path));
        }
        Ok(Self { field, joint })
    }

    /// Checks that the plant has this field (an external torque of the right kind) and the joint.
    fn check_against(&self, plant: &PlantParameters, joints: usize) -> Result<(), String> {
        let kind = match (&plant.external, self.field.path) {
            (ExternalTorque::Step { .. }, "plant.external.torque")
            | (ExternalTorque::Sine { .. }, "plant.external.amplitude") => None,
            (_, "plant.external.torque") => Some("step"),
            (_, "plant.external.amplitude") => Some("sine"),
            _ => None,
        };
        if let Some(kind) = kind {
            return Err(format!(
                "{} needs plant.external of kind {kind}",
                self.field.path
            ));
        }
        match self.joint {
            Some(joint) if joint >= joints => Err(format!(
                "joint index {joint} is out of range: the arm has {joints} joints"
            )),
            _ => Ok(()),
        }
    }

    /// Sets the field to `value` in `plant` of an arm of `joints` joints.
    fn apply(&self, plant: &mut PlantParameters, joints: usize, value: f64) {
        let values = match (self.field.path, &mut plant.external) {
            ("plant.mass_scale", _) => return plant.mass_scale = value,
            ("plant.payload_mass", _) => return plant.payload_mass = value,
            ("plant.link_mass_scale", _) => link_factors(&mut plant.link_mass_scale, joints),
            ("plant.link_inertia_scale", _) => link_factors(&mut plant.link_inertia_scale, joints),
            ("plant.friction.coulomb", _) => return plant.friction.coulomb = value,
            ("plant.friction.viscous", _) => return plant.friction.viscous = value,
            ("plant.external.torque", ExternalTorque::Step { torque, .. }) => torque,
            ("plant.external.amplitude", ExternalTorque::Sine { amplitude, .. }) => amplitude,
            // Checked away by `check_against`.
            _ => return,
        };
        match self.joint {
            Some(joint) => {
                if let Some(slot) = values.get_mut(joint) {
                    *slot = value;
                }
            }
            None => values.iter_mut().for_each(|slot| *slot = value),
        }
    }
}

/// A per-link factor list to set entries of: an empty one (every link at 1) filled out first.
fn link_factors(factors: &mut Vec<f64>, joints: usize) -> &mut Vec<f64> {
    if factors.is_empty() {
        factors.resize(joints, 1.0);
    }
    factors
}

fn field_list() -> String {
    UNCERTAIN_FIELDS
        .iter()
        .map(|field| {
            if field.per_joint {
                format!("{}[j]", field.path)
            } else {
                field.path.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// Draws left before a truncated normal falls back on its mean. With the standard deviation
/// at most the range's width and the mean inside, a draw lands inside with probability at least
/// P(0 < Z < 1) = 0.34, so 0.66^1000 (1e-181) never happens in practice.
const MAX_DRAWS: usize = 1000;

impl Uncertainty {
    /// Most samples a run may draw.
    pub const SAMPLES: Range = Range::closed(1.0, 100_000.0);

    fn default_samples() -> usize {
        64
    }

    /// An uncertainty of parameters in their command-line form (`plant.mass_scale=0.7..1.5`,
    /// `plant.friction.coulomb=30~10`), unchecked: [`Config::validate`] checks it with the
    /// document's plant.
    ///
    /// [`Config::validate`]: crate::config::Config::validate
    pub fn parse(parameters: &[&str], samples: usize, seed: u64) -> Result<Self, String> {
        Ok(Self {
            parameters: parameters
                .iter()
                .map(|text| text.parse())
                .collect::<Result<_, _>>()?,
            samples,
            seed,
        })
    }

    pub fn check(&self, plant: &PlantParameters, joints: usize, check: &mut Checker) {
        check.range("samples", self.samples as f64, Self::SAMPLES);
        if self.parameters.is_empty() {
            check.fail("parameters", "must name at least one uncertain field");
        }
        check.field("parameters", |check| {
            for (i, parameter) in self.parameters.iter().enumerate() {
                check.index(i, |check| {
                    // The same field twice, or a joint's and every joint's: which wins
                    // would depend on the order.
                    let target = Target::parse(&parameter.path).ok();
                    let overlapped = self.parameters[..i].iter().find(|other| {
                        match (target, Target::parse(&other.path).ok()) {
                            (Some(a), Some(b)) => {
                                a.field.path == b.field.path
                                    && (a.joint.is_none()
                                        || b.joint.is_none()
                                        || a.joint == b.joint)
                            }
                            _ => false,
                        }
                    });
                    if let Some(other) = overlapped {
                        check.fail(
                            "path",
                            format!("{} sets what {} sets", parameter.path, other.path),
                        );
                    }
                    parameter.check(plant, joints, check);
                });
            }
        });
    }

    /// The values of sample `index`, one per parameter in order.
    pub fn sample(&self, index: usize) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        rng.set_stream(index as u64);
        self.parameters
            .iter()
            .map(|parameter| parameter.draw(&mut rng))
            .collect()
    }

    /// Sets the parameters of `plant`, of an arm of `joints` joints, to `values` (one per
    /// parameter, in order).
    pub fn apply(&self, plant: &mut PlantParameters, joints: usize, values: &[f64]) {
        for (parameter, &value) in self.parameters.iter().zip(values) {
            if let Ok(target) = Target::parse(&parameter.path) {
                target.apply(plant, joints, value);
            }
        }
    }

    /// The corners of the uniform parameters' box, the normal ones at their means: 2^k value
    /// lists for k uniform parameters, the first parameter's low end first.
    pub fn corners(&self) -> Vec<Vec<f64>> {
        let mut corners = vec![Vec::new()];
        for parameter in &self.parameters {
            let ends = match parameter.distribution {
                Distribution::Uniform { low, high } => vec![low, high],
                Distribution::Normal { mean, .. } => vec![mean],
            };
            corners = corners
                .into_iter()
                .flat_map(|corner| {
                    ends.iter().map(move |&end| {
                        let mut corner = corner.clone();
                        corner.push(end);
                        corner
                    })
                })
                .collect();
        }
        corners
    }
}

impl UncertainParameter {
    fn check(&self, plant: &PlantParameters, joints: usize, check: &mut Checker) {
        let target = match Target::parse(&self.path)
            .and_then(|target| target.check_against(plant, joints).map(|()| target))
        {
            Ok(target) => target,
            Err(message) => return check.fail("path", message),
        };
        let range = target.field.range;
        check.field("distribution", |check| match self.distribution {
            Distribution::Uniform { low, high } => {
                let low_ok = check.range("low", low, range);
                let high_ok = check.range("high", high, range);
                if low_ok && high_ok && low > high {
                    check.fail(
                        "high",
                        format!(
                            "must be at least low ({}), got {}",
                            short_number(low),
                            short_number(high)
                        ),
                    );
                }
            }
            Distribution::Normal { mean, sd } => {
                check.range("mean", mean, range);
                // At most the range's width, so the truncated draws end (MAX_DRAWS).
                check.range("sd", sd, Range::positive(range.high - range.low));
            }
        });
    }

    fn draw(&self, rng: &mut ChaCha8Rng) -> f64 {
        let range = Target::parse(&self.path)
            .map(|target| target.field.range)
            .unwrap_or(Range::symmetric(f64::MAX));
        match self.distribution {
            Distribution::Uniform { low, high } => low + (high - low) * unit(rng),
            Distribution::Normal { mean, sd } => (0..MAX_DRAWS)
                .map(|_| mean + sd * standard_normal(rng))
                .find(|&value| range.contains(value))
                .unwrap_or(mean),
        }
    }
}

/// A uniform number in [0, 1): the generator's top 53 bits.
fn unit(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// A standard normal deviate (Box-Muller, one of the pair), with `libm`'s portable functions.
pub(crate) fn standard_normal(rng: &mut ChaCha8Rng) -> f64 {
    let radius_draw = 1.0 - unit(rng); // in (0, 1]: its log is finite
    let angle_draw = unit(rng);
    (-2.0 * libm::log(radius_draw)).sqrt() * libm::cos(std::f64::consts::TAU * angle_draw)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn uncertainty(parameters: &[&str]) -> Uncertainty {
        Uncertainty::parse(parameters, 64, 1).expect("parses")
    }

    const MASS: Distribution = Distribution::Uniform {
        low: 0.7,
        high: 1.5,
    };

    #[test]
    fn a_sample_is_its_own_stream_and_stays_in_its_distribution() {
        let u = uncertainty(&["plant.mass_scale=0.7..1.5", "plant.friction.coulomb=5~30"]);
        let all: Vec<Vec<f64>> = (0..200).map(|k| u.sample(k)).collect();
        // Drawn alone, sample 17 is what it is among all of them (sharding relies on it).
        assert_eq!(u.sample(17), all[17]);
        for values in &all {
            assert!((0.7..1.5).contains(&values[0]), "{values:?}");
            // Truncated to the field's range, [0, 1e4]: never negative.
            assert!(values[1] >= 0.0, "{values:?}");
        }
        // The samples differ from each other and from another seed's.
        assert_ne!(all[0], all[1]);
        let other = Uncertainty {
            seed: 2,
            ..u.clone()
        };
        assert_ne!(other.sample(0), all[0]);
        // Uniform over [0.7, 1.5): 200 draws have a mean within 4 standard errors of 1.1
        // (sd of the uniform 0.8 / sqrt(12) = 0.23, standard error 0.016).
        let mean = all.iter().map(|v| v[0]).sum::<f64>() / all.len() as f64;
        assert!((mean - 1.1).abs() < 4.0 * 0.231 / 200f64.sqrt(), "{mean}");
    }

    #[test]
    fn the_corners_are_every_end_of_the_uniform_box() {
        let u = uncertainty(&[
            "plant.mass_scale=0.7..1.5",
            "plant.payload_mass=2~1",
            "plant.friction.coulomb=0..60",
        ]);
        assert_eq!(
            u.corners(),
            [
                [0.7, 2.0, 0.0],
                [0.7, 2.0, 60.0],
                [1.5, 2.0, 0.0],
                [1.5, 2.0, 60.0]
            ]
        );
    }

    #[test]
    fn the_normal_deviates_have_unit_variance() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let draws: Vec<f64> = (0..20_000).map(|_| standard_normal(&mut rng)).collect();
        let n = draws.len() as f64;
        let mean = draws.iter().sum::<f64>() / n;
        let variance = draws.iter().map(|z| (z - mean).powi(2)).sum::<f64>() / n;
        // Standard errors: 1/sqrt(n) = 0.007 for the mean, sqrt(2/n) = 0.01 for the variance.
        assert!(mean.abs() < 0.03, "{mean}");
        assert!((variance - 1.0).abs() < 0.04, "{variance}");
    }

    #[test]
    fn a_command_line_parameter_reads_as_a_document_writes_it() {
        let uniform: UncertainParameter = "plant.mass_scale=0.7..1.5".parse().expect("reads");
        assert_eq!(uniform.distribution, MASS);
        assert_eq!(
            format!("{}={}", uniform.path, uniform.distribution),
            "plant.mass_scale=0.7..1.5"
        );
        let normal: UncertainParameter =
            " plant.friction.coulomb = 30 ~ 10".parse().expect("reads");
        assert_eq!(normal.path, "plant.friction.coulomb");
        assert_eq!(
            normal.distribution,
            Distribution::Normal {
                mean: 30.0,
                sd: 10.0
            }
        );
        for bad in [
            "plant.mass_scale",
            "plant.mass_scale=1",
            "plant.mass_scale=a..2",
        ] {
            assert!(bad.parse::<UncertainParameter>().is_err(), "{bad}");
        }
    }
}
