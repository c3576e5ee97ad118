//! What the tuner's test files share.

use fuzzyarm_core::config::Config;
use fuzzyarm_core::control::ControllerKind;
use fuzzyarm_core::metrics::metric;
use fuzzyarm_core::presets;
use fuzzyarm_tune::Parameter;
use fuzzyarm_tune::sweep::{Axis, SweepSpec};

/// A preset over a shorter horizon, s.
pub fn short(preset: &str, horizon: f64) -> Config {
    presets::load(preset)
        .unwrap()
        .with_override(&format!("simulation.horizon={horizon}"))
        .unwrap()
}

/// An axis of `cells` over `range` (`low..high`) of the field at `path`.
pub fn axis(path: &str, range: &str, cells: usize) -> Axis {
    Axis::new(Parameter::new(path, Some(range)).unwrap(), cells).unwrap()
}

/// A map of `controller`'s `metric` over the axes `x` and `y`, each `(path, range, cells)` as
/// [`axis`] takes them.
pub fn sweep_spec(
    controller: ControllerKind,
    x: (&str, &str, usize),
    y: (&str, &str, usize),
    metric_key: &str,
) -> SweepSpec {
    SweepSpec {
        controller,
        x: axis(x.0, x.1, x.2),
        y: axis(y.0, y.1, y.2),
        metric: metric(metric_key).unwrap(),
    }
}

/// The proposed law's `metric` over c (5 to 80, `c_cells` cells) and beta (10 to 1e4, two).
pub fn c_beta_map(c_cells: usize, metric_key: &str) -> SweepSpec {
    let c = ("control.c", "5..80", c_cells);
    let beta = ("control.observer.beta", "10..1e4", 2);
    sweep_spec(ControllerKind::Proposed, c, beta, metric_key)
}

/// The L2 law's margin over the control period (1e-4 and 4e-3 s: a held law within its limit
/// and past it) and c over `c_range`, two cells each.
pub fn hold_limit_map(c_range: &str) -> SweepSpec {
    let period = ("simulation.control_period", "1e-4..4e-3", 2);
    sweep_spec(
        ControllerKind::L2,
        period,
        ("control.c", c_range, 2),
        "l2_margin",
    )
}

/// PD's `metric` over its two gains, two cells each.
pub fn pd_gains_map(metric_key: &str) -> SweepSpec {
    let (kp, kd) = (
        ("control.pd.kp", "10..100", 2),
        ("control.pd.kd", "1..10", 2),
    );
    sweep_spec(ControllerKind::Pd, kp, kd, metric_key)
}
