//! A parameter of the workbench's forms (the sweep's axes, the tuner's gains): its default
//! range and its label, from the table of tunable fields.

use fuzzyarm_tune::Parameter;

/// A parameter with its default range (`TUNABLE`'s; 0..1 for another).
pub fn default_parameter(path: &str) -> Parameter {
    Parameter::new(path, None).unwrap_or(Parameter {
        path: path.to_string(),
        low: 0.0,
        high: 1.0,
        log: false,
    })
}

/// A parameter's label (its path when it has none).
pub fn parameter_label(path: &str) -> &str {
    fuzzyarm_tune::tunable_at(path).map_or(path, |t| t.label)
}
