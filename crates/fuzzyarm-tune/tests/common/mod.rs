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
