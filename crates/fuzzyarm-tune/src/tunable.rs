//! The fields one tunes or sweeps by default: each with its range, its scale and how it holds
//! its values.

/// How a field holds its values: any number, a whole count, or a whole number (at least one)
/// of integration steps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Values {
    Real,
    Whole,
    StepsOfDt,
}

/// A field one tunes or sweeps, with its default range: wider than the sliders, narrower than
/// what a document may hold, logarithmic where it spans decades.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tunable {
    /// A path as `--set` takes it.
    pub path: &'static str,
    /// A label with the unit, for a picker.
    pub label: &'static str,
    pub low: f64,
    pub high: f64,
    pub log: bool,
    pub values: Values,
}

const fn tunable(
    path: &'static str,
    label: &'static str,
    (low, high): (f64, f64),
    log: bool,
    values: Values,
) -> Tunable {
    Tunable {
        path,
        label,
        low,
        high,
        log,
        values,
    }
}

/// Every field the tuner and the sweep maps offer by default, in the pickers' order. A field
/// not listed can still be tuned with an explicit range (`--range`).
pub const TUNABLE: &[Tunable] = &[
    tunable("control.c", "c, 1/s", (1.0, 200.0), true, Values::Real),
    // Up to 1e6: at the presets' dt of 1e-4 s the observer's adaptation outruns the RK4 step
    // beyond about 3e6 (a sweep of paper-friction diverges from 5.6e6), so 1e6 keeps a
    // factor of three from it. 1e5 cut off the best point of paper-friction (1.3e5).
    tunable(
        "control.observer.beta",
        "beta",
        (1.0, 1e6),
        true,
        Values::Real,
    ),
    tunable(
        "control.l2.lambda",
        "lambda",
        (0.005, 1.0),
        true,
        Values::Real,
    ),
    tunable(
        "control.smc.k",
        "K (SMC), N m",
        (1.0, 1e3),
        true,
        Values::Real,
    ),
    tunable(
        "control.smc.boundary_layer",
        "boundary layer, rad/s",
        (0.0, 1.0),
        false,
        Values::Real,
    ),
    tunable(
        "control.pd.kp",
        "Kp, N m/rad",
        (1.0, 1e4),
        true,
        Values::Real,
    ),
    tunable(
        "control.pd.kd",
        "Kd, N m s/rad",
        (0.1, 1e3),
        true,
        Values::Real,
    ),
    tunable(
        "control.observer.memberships",
        "memberships m",
        (2.0, 9.0),
        false,
        Values::Whole,
    ),
    tunable(
        "control.observer.width_factor",
        "membership width",
        (0.25, 4.0),
        true,
        Values::Real,
    ),
    tunable(
        "plant.friction.coulomb",
        "Coulomb friction, N m",
        (0.0, 100.0),
        false,
        Values::Real,
    ),
    tunable(
        "plant.mass_scale",
        "mass mismatch (scale)",
        (0.5, 2.0),
        true,
        Values::Real,
    ),
    tunable(
        "simulation.control_period",
        "control period, s",
        (1e-4, 1e-2),
        true,
        Values::StepsOfDt,
    ),
];

/// The tunable field at `path`.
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
