//! The table of the fields a person sets, tunes or sweeps: for each, its path, its default
//! range and scale, its label and unit, what it does, and how it holds its values. The tuner
//! and the sweep maps take their default ranges from it (`fuzzyarm-tune` re-exports it under
//! the same names), `fuzzyarm parameters` prints it (README's table is that output), and it has
//! what a slider needs.

use std::ops::RangeInclusive;

/// How a field holds its values: any number, a whole count, or a whole number (at least one)
/// of integration steps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Values {
    Real,
    /// A count (a slider of integers).
    Whole,
    /// A time in seconds that is a whole number (at least one) of the integration step `dt`.
    StepsOfDt,
}

/// A field one sets, tunes or sweeps, with its default range: wider than a slider needs,
/// narrower than what a document may hold, logarithmic where it spans decades. Every shipped
/// preset's value lies within it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tunable {
    /// A path as `--set` takes it. A per-joint list (`control.pd.kp`) is one field.
    pub path: &'static str,
    /// A short label with the unit, for a picker and README's table: `c, 1/s`.
    pub label: &'static str,
    /// What a slider calls it, without the unit: `c (sliding slope)`.
    pub name: &'static str,
    /// The unit, empty for a number without one: `1/s`, `N m`.
    pub unit: &'static str,
    /// What the field does, for a hover text.
    pub help: &'static str,
    pub low: f64,
    pub high: f64,
    /// Logarithmic scale (the range spans decades); else linear.
    pub log: bool,
    pub values: Values,
}

impl Tunable {
    /// The default range, `low..=high`.
    pub fn range(&self) -> RangeInclusive<f64> {
        self.low..=self.high
    }

    /// Whether the field is a whole count ([`Values::Whole`]).
    pub fn is_count(&self) -> bool {
        self.values == Values::Whole
    }

    /// The unit after a number, with its space: `" 1/s"`, or empty.
    pub fn suffix(&self) -> String {
        if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        }
    }
}

/// Every field of the table, in the pickers' order. A field not listed can still be tuned or
/// swept with an explicit range (`--range`).
pub const TUNABLE: &[Tunable] = &[
    Tunable {
        path: "control.c",
        label: "c, 1/s",
        name: "c (sliding slope)",
        unit: "1/s",
        help: "s = e' + c e (Eq. 6; the printed Eq. 6 reads c e', a misprint: with c e' the \
               sliding variable would not contain the position error). Used by SMC and the L2 \
               laws.",
        low: 1.0,
        high: 200.0,
        log: true,
        values: Values::Real,
    },
    // Up to 1e6: at the presets' dt of 1e-4 s the observer's adaptation outruns the RK4 step
    // beyond about 3e6 (a sweep of paper-friction diverges from 5.6e6), so 1e6 keeps a
    // factor of three from it. 1e5 cut off the best point of paper-friction (1.3e5).
    Tunable {
        path: "control.observer.beta",
        label: "beta",
        name: "beta (adaptation)",
        unit: "",
        help: "Eq. 13: w' = -beta s phi (sign as printed; it cancels the cross term of V)",
        low: 1.0,
        high: 1e6,
        log: true,
        values: Values::Real,
    },
    Tunable {
        path: "control.l2.lambda",
        label: "lambda",
        name: "lambda (L2 level)",
        unit: "",
        help: "Eq. 12: the gain on s is 1/(2 lambda^2) + 1/2. The printed Eqs. 15-16 square beta \
               where lambda^2 completes the square; the bound shown under the metrics uses \
               lambda^2.",
        low: 0.005,
        high: 1.0,
        log: true,
        values: Values::Real,
    },
    Tunable {
        path: "control.smc.k",
        label: "K (SMC), N m",
        name: "K (SMC)",
        unit: "N m",
        help: "the paper gives no SMC gain; 50 N m is ours",
        low: 1.0,
        high: 1e3,
        log: true,
        values: Values::Real,
    },
    // Up to 2: the panda preset's is 1.34 rad/s.
    Tunable {
        path: "control.smc.boundary_layer",
        label: "boundary layer, rad/s",
        name: "SMC boundary layer",
        unit: "rad/s",
        help: "0 = exact sgn(s); otherwise sat(s / width)",
        low: 0.0,
        high: 2.0,
        log: false,
        values: Values::Real,
    },
    // Up to 1e5: the ur5 preset's gains, each on its joint's inertia, reach 3.2e4.
    Tunable {
        path: "control.pd.kp",
        label: "Kp, N m/rad",
        name: "Kp (PD)",
        unit: "N m/rad",
        help: "PD's stiffness, per joint; the paper gives no PD gains: 100 N m/rad is ours",
        low: 1.0,
        high: 1e5,
        log: true,
        values: Values::Real,
    },
    Tunable {
        path: "control.pd.kd",
        label: "Kd, N m s/rad",
        name: "Kd (PD)",
        unit: "N m s/rad",
        help: "PD's damping, per joint; the paper gives no PD gains: 20 N m s/rad is ours",
        low: 0.1,
        high: 1e3,
        log: true,
        values: Values::Real,
    },
    Tunable {
        path: "control.observer.memberships",
        label: "memberships m",
        name: "membership functions per input",
        unit: "",
        help: "the fuzzy observer's membership functions per input: m^2 rules per joint for the \
               proposed observer, m^(2n) for the conventional one; changing it restarts from \
               t = 0",
        low: crate::fuzzy::MIN_MEMBERSHIPS as f64,
        high: crate::fuzzy::MAX_MEMBERSHIPS as f64,
        log: false,
        values: Values::Whole,
    },
    Tunable {
        path: "control.observer.width_factor",
        label: "membership width",
        name: "membership width",
        unit: "",
        help: "each Gaussian membership function's width as a multiple of the centres' spacing \
               (1: width = spacing)",
        low: 0.25,
        high: 4.0,
        log: true,
        values: Values::Real,
    },
    Tunable {
        path: "plant.friction.coulomb",
        label: "Coulomb friction, N m",
        name: "Coulomb friction",
        unit: "N m",
        help: "d = F sgn(q') per joint (paper section 4.2: 30 N m); applies live",
        low: 0.0,
        high: 100.0,
        log: false,
        values: Values::Real,
    },
    Tunable {
        path: "plant.mass_scale",
        label: "mass mismatch (scale)",
        name: "mass and inertia scale",
        unit: "",
        help: "true link masses and inertias relative to the controller's model; restarts",
        low: 0.5,
        high: 2.0,
        log: true,
        values: Values::Real,
    },
    // The app's slider's range.
    Tunable {
        path: "simulation.dt",
        label: "dt, s",
        name: "dt",
        unit: "s",
        help: "the fixed RK4 step; the control period is a whole number of them; restarts",
        low: 1e-5,
        high: 1e-3,
        log: true,
        values: Values::Real,
    },
    Tunable {
        path: "simulation.control_period",
        label: "control period, s",
        name: "control period",
        unit: "s",
        help: "how often the sampled controller runs, a whole number of dt (zero-order hold in \
               between); restarts",
        low: 1e-4,
        high: 1e-2,
        log: true,
        values: Values::StepsOfDt,
    },
    // The app's slider's range.
    Tunable {
        path: "simulation.horizon",
        label: "metrics horizon, s",
        name: "metrics horizon",
        unit: "s",
        help: "the length of a run and of the metrics' window; restarts",
        low: 1.0,
        high: 60.0,
        log: false,
        values: Values::Real,
    },
];

/// The table's row of the field at `path`.
pub fn tunable_at(path: &str) -> Option<&'static Tunable> {
    TUNABLE.iter().find(|t| t.path == path)
}

/// [`TUNABLE`] as README's Markdown table (`fuzzyarm parameters` prints it; a test keeps
/// README's copy the same).
pub fn tunable_table() -> String {
    let mut table = String::from(
        "| field | label | default range | scale | values |\n| --- | --- | --- | --- | --- |\n",
    );
    for t in TUNABLE {
        let values = match t.values {
            Values::Real => "any",
            Values::Whole => "whole numbers",
            Values::StepsOfDt => "whole steps of dt",
        };
        table.push_str(&format!(
            "| `{}` | {} | {} .. {} | {} | {values} |\n",
            t.path,
            t.label,
            t.low,
            t.high,
            if t.log { "log" } else { "linear" },
        ));
    }
    table
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;
    use crate::presets;

    /// The values of the field at `path` in `config`: a number, every entry of a per-joint
    /// list, and for a control period left unset, dt.
    fn values_at(config: &Config, path: &str) -> Vec<f64> {
        let document = serde_json::to_value(config).unwrap();
        let pointer = format!("/{}", path.replace('.', "/"));
        match document.pointer(&pointer) {
            Some(serde_json::Value::Number(n)) => vec![n.as_f64().unwrap()],
            Some(serde_json::Value::Array(items)) => {
                items.iter().map(|v| v.as_f64().unwrap()).collect()
            }
            Some(serde_json::Value::Null) if path == "simulation.control_period" => {
                vec![config.simulation.control_period()]
            }
            other => panic!("{path}: {other:?} is not a number or a list of numbers"),
        }
    }

    #[test]
    fn every_preset_s_value_of_every_row_lies_within_its_range() {
        for name in presets::names() {
            let config = presets::load(name).unwrap();
            for row in TUNABLE {
                for value in values_at(&config, row.path) {
                    assert!(
                        row.range().contains(&value),
                        "{name}: {} = {value} is outside {}..{}",
                        row.path,
                        row.low,
                        row.high
                    );
                    if row.is_count() {
                        assert_eq!(value.fract(), 0.0, "{name}: {}", row.path);
                    }
                }
            }
        }
    }

    #[test]
    fn every_row_is_a_range_on_its_scale_with_its_unit_in_its_label() {
        for (index, row) in TUNABLE.iter().enumerate() {
            assert!(row.low < row.high, "{}", row.path);
            assert!(
                !row.log || row.low > 0.0,
                "{}: log from {}",
                row.path,
                row.low
            );
            assert!(!row.name.is_empty() && !row.help.is_empty(), "{}", row.path);
            if row.unit.is_empty() {
                assert!(!row.label.contains(", "), "{}: {}", row.path, row.label);
                assert_eq!(row.suffix(), "");
            } else {
                assert!(
                    row.label.ends_with(&format!(", {}", row.unit)),
                    "{}: {} without {}",
                    row.path,
                    row.label,
                    row.unit
                );
            }
            let first = TUNABLE.iter().position(|t| t.path == row.path);
            assert_eq!(first, Some(index), "{}: one row per path", row.path);
        }
        assert_eq!(tunable_at("control.nothing"), None);
    }
}
