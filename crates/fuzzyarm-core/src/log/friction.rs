//! Friction fitted to a log's residual by least squares: per joint
//! `r_j = coulomb_j sgn(q'_j) + viscous_j q'_j + offset_j`, the offset taking a constant bias
//! (a sensor's zero, a gravity term the model lacks on average), and optionally one payload
//! `m` at the tip shared by every joint (`+ m * payload_torque_j`): a tool or a part the
//! configuration does not know would otherwise leak into the friction wherever the motion
//! makes its torque correlate with sgn(q') or q'.

use super::data::{LogError, MIN_SAMPLES, median_step};
use super::residual::Residual;
use crate::format::{significant, with_error};
use crate::model::plant::{FrictionParameters, JointFriction, PlantParameters};
use nalgebra::{DMatrix, DVector};

/// Samples slower than this, rad/s (m/s), and those within the smoothing window of one, are
/// left out of a friction fit: at a reversal the sign of q' is noise, and static friction is
/// not Coulomb's.
pub const DEFAULT_MIN_SPEED: f64 = 0.05;

/// What a fit fits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitOptions {
    /// rad/s (m/s): [`DEFAULT_MIN_SPEED`].
    pub min_speed: f64,
    /// Fit a point payload at the tip as well.
    pub payload: bool,
}

impl Default for FitOptions {
    fn default() -> Self {
        Self {
            min_speed: DEFAULT_MIN_SPEED,
            payload: true,
        }
    }
}

/// One joint's fitted friction, N m and N m s/rad (N and N s/m for a prismatic joint), with
/// standard errors.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct JointFrictionFit {
    pub name: String,
    pub coulomb: f64,
    pub viscous: f64,
    pub offset: f64,
    pub coulomb_se: f64,
    pub viscous_se: f64,
    pub offset_se: f64,
    /// The samples fitted (those moving one way faster than the least speed).
    pub samples: usize,
    /// The residual's RMS left after the fit, N m (N).
    pub rms_left: f64,
    pub prismatic: bool,
}

impl JointFrictionFit {
    /// The units of a force and of a viscous coefficient on this joint.
    pub fn units(&self) -> (&'static str, &'static str) {
        match self.prismatic {
            true => ("N", "N s/m"),
            false => ("N m", "N m s/rad"),
        }
    }

    /// The row of a fit's table after the joint's name, with units: Coulomb, viscous and
    /// offset each ± its standard error, the samples fitted, the RMS left.
    pub fn cells(&self) -> [String; 5] {
        let (force, rate) = self.units();
        [
            format!("{} {force}", with_error(self.coulomb, self.coulomb_se)),
            format!("{} {rate}", with_error(self.viscous, self.viscous_se)),
            format!("{} {force}", with_error(self.offset, self.offset_se)),
            self.samples.to_string(),
            format!("{} {force}", significant(self.rms_left, 3)),
        ]
    }
}

/// The tip's payload as fitted, kg.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PayloadFit {
    pub mass: f64,
    pub mass_se: f64,
}

/// Every joint's fitted friction, and the payload when it was fitted.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FrictionFit {
    pub joints: Vec<JointFrictionFit>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub payload: Option<PayloadFit>,
}

/// One equation of the fit: sample `k` of joint `j`.
struct Row {
    k: usize,
    j: usize,
}

/// Fits every joint's friction (and the payload) to the residual over the samples each joint
/// moves one way faster than `min_speed` ([`Residual::moving`]). The standard errors are
/// robust to the residual's correlation in time: the smoothing makes neighbours alike, and
/// plain least squares would claim several times the precision. The scores are summed over
/// blocks of four smoothing windows, and the blocks taken as independent (clustered errors,
/// with CR1's small-sample factor); a 4-SE miss then follows Student's t with one fewer degree
/// than there are blocks.
pub fn fit_friction(residual: &Residual, options: FitOptions) -> Result<FrictionFit, LogError> {
    let joints = residual.joints.len();
    let unknowns = 3 * joints + options.payload as usize;
    let step = median_step(&residual.t);
    let window = (2.0 * residual.half_window / step).ceil();
    let block = (4.0 * window).clamp(1.0, residual.t.len().max(1) as f64) as usize;
    let rows = fitted_rows(residual, options.min_speed, block)?;
    let regressors = |row: &Row| -> [(usize, f64); 4] {
        let v = residual.dq[row.j][row.k];
        let payload = if options.payload {
            (3 * joints, residual.payload_torque[row.j][row.k])
        } else {
            (0, 0.0)
        };
        let base = 3 * row.j;
        [(base, v.signum()), (base + 1, v), (base + 2, 1.0), payload]
    };
    let mut normal = DMatrix::<f64>::zeros(unknowns, unknowns);
    let mut right = DVector::<f64>::zeros(unknowns);
    for row in &rows {
        let x = regressors(row);
        let y = residual.r[row.j][row.k];
        for &(a, xa) in &x {
            right[a] += xa * y;
            for &(b, xb) in &x {
                normal[(a, b)] += xa * xb;
            }
        }
    }
    let singular = || {
        let message = if options.payload {
            "the log does not tell the tip's payload from friction (too little motion against gravity or acceleration): fit without the payload"
        } else {
            "the friction regressors are singular"
        };
        LogError::new(None, None, message)
    };
    let inverse = normal.clone().try_inverse().ok_or_else(singular)?;
    let theta = &inverse * &right;
    // Scores summed per block of samples; the blocks' outer products estimate the scores'
    // long-run covariance.
    let mut meat = DMatrix::<f64>::zeros(unknowns, unknowns);
    let mut block_score = DVector::<f64>::zeros(unknowns);
    let mut block_start = rows.first().map_or(0, |row| row.k);
    let mut blocks = 1usize;
    let mut sum_squares = vec![0.0; joints];
    let mut counts = vec![0usize; joints];
    for row in &rows {
        if row.k >= block_start.saturating_add(block) {
            meat += &block_score * block_score.transpose();
            block_score.fill(0.0);
            block_start = row.k;
            blocks += 1;
        }
        let x = regressors(row);
        let fitted: f64 = x.iter().map(|&(a, xa)| xa * theta[a]).sum();
        let error = residual.r[row.j][row.k] - fitted;
        for &(a, xa) in &x {
            block_score[a] += xa * error;
        }
        sum_squares[row.j] += error * error;
        counts[row.j] += 1;
    }
    meat += &block_score * block_score.transpose();
    // The usual small-sample factor of clustered errors (CR1): G / (G - 1) (n - 1) / (n - p).
    let (n, g, p) = (rows.len() as f64, blocks as f64, unknowns as f64);
    let factor = g / (g - 1.0).max(1.0) * (n - 1.0) / (n - p).max(1.0);
    let covariance = &inverse * meat * &inverse * factor;
    let se = |a: usize| covariance[(a, a)].max(0.0).sqrt();
    if theta.iter().any(|v| !v.is_finite()) {
        return Err(singular());
    }
    let fits = (residual.joints.iter().enumerate())
        .map(|(j, name)| JointFrictionFit {
            name: name.clone(),
            coulomb: theta[3 * j],
            viscous: theta[3 * j + 1],
            offset: theta[3 * j + 2],
            coulomb_se: se(3 * j),
            viscous_se: se(3 * j + 1),
            offset_se: se(3 * j + 2),
            samples: counts[j],
            rms_left: (sum_squares[j] / counts[j].max(1) as f64).sqrt(),
            prismatic: residual.prismatic[j],
        })
        .collect();
    Ok(FrictionFit {
        joints: fits,
        payload: options.payload.then(|| PayloadFit {
            mass: theta[3 * joints],
            mass_se: se(3 * joints),
        }),
    })
}

/// Every joint's moving samples ([`Residual::moving`]) in time order, or why a joint has too
/// few each way to tell Coulomb friction from the offset (two blocks of the error estimate).
fn fitted_rows(residual: &Residual, min_speed: f64, block: usize) -> Result<Vec<Row>, LogError> {
    let mut rows = Vec::new();
    for (j, name) in residual.joints.iter().enumerate() {
        let moving = residual.moving(j, min_speed);
        let forward = moving.iter().filter(|&&k| residual.dq[j][k] > 0.0).count();
        let backward = moving.len() - forward;
        let needed = block.saturating_mul(2).max(MIN_SAMPLES);
        if forward < needed || backward < needed {
            let message = format!(
                "joint {name} moves one way faster than {} in {forward} samples forward and {backward} backward; a fit needs {needed} each way, or Coulomb friction and the offset cannot be told apart",
                min_speed
            );
            return Err(LogError::new(None, None, message));
        }
        rows.extend(moving.into_iter().map(|k| Row { k, j }));
    }
    rows.sort_by_key(|row| (row.k, row.j));
    Ok(rows)
}

/// A fitted value a plant cannot take, set to 0: a Coulomb or viscous coefficient, or the
/// payload, fitted below zero.
#[derive(Debug, Clone, PartialEq)]
pub struct Clamped {
    /// The joint's name; None for the payload.
    pub joint: Option<String>,
    pub term: ClampedTerm,
    pub fitted: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ClampedTerm {
    Coulomb,
    Viscous,
    Payload,
}

impl std::fmt::Display for Clamped {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let value = significant(self.fitted, 3);
        let joint = self.joint.as_deref().unwrap_or_default();
        match self.term {
            ClampedTerm::Coulomb => write!(f, "{joint}'s Coulomb friction"),
            ClampedTerm::Viscous => write!(f, "{joint}'s viscous friction"),
            ClampedTerm::Payload => write!(f, "the payload"),
        }?;
        write!(f, " fitted at {value} is set to 0")
    }
}

impl FrictionFit {
    /// The plant the log describes, on the nominal arm it was fitted against: the fitted
    /// friction as each joint's own and the fitted payload, nothing else (the log's residual
    /// already holds whatever the configuration's plant added). Coulomb's and the viscous
    /// coefficient cannot be negative in a plant, nor a payload: a fit below zero becomes 0,
    /// and the notes say so. `smoothing` is kept from `plant`.
    pub fn plant(&self, plant: &PlantParameters) -> (PlantParameters, Vec<Clamped>) {
        let mut clamped = Vec::new();
        let mut at_least_zero = |fitted: f64, joint: Option<&str>, term| {
            if fitted < 0.0 {
                let joint = joint.map(str::to_string);
                clamped.push(Clamped {
                    joint,
                    term,
                    fitted,
                });
            }
            fitted.max(0.0)
        };
        let joints = (self.joints.iter())
            .map(|joint| {
                let name = Some(joint.name.as_str());
                JointFriction {
                    coulomb: at_least_zero(joint.coulomb, name, ClampedTerm::Coulomb),
                    viscous: at_least_zero(joint.viscous, name, ClampedTerm::Viscous),
                    offset: joint.offset,
                }
            })
            .collect();
        let payload_mass = self
            .payload
            .map_or(0.0, |p| at_least_zero(p.mass, None, ClampedTerm::Payload));
        let fitted = PlantParameters {
            payload_mass,
            friction: FrictionParameters {
                smoothing: plant.friction.smoothing,
                joints,
                ..FrictionParameters::default()
            },
            ..PlantParameters::default()
        };
        (fitted, clamped)
    }
}
