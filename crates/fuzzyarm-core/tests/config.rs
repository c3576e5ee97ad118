//! The configuration document: round trips, validation with field paths, schema, presets.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::config::{Config, ConfigError};

fn preset_text(name: &str) -> &'static str {
    fuzzyarm_core::presets::text(name).unwrap()
}

#[test]
fn shipped_presets_are_valid_canonical_and_round_trip_byte_for_byte() {
    for name in fuzzyarm_core::presets::names() {
        let text = preset_text(name);
        let config = Config::from_json(text).unwrap();
        assert_eq!(config.name, name);
        // Presets are stored as the exporter writes them ...
        assert_eq!(
            config.to_json(),
            text,
            "{name} is not canonical: run `fuzzyarm preset show {name}`"
        );
        // ... and export is stable: parse(export(c)) == c and export again is the same bytes.
        let again = Config::from_json(&config.to_json()).unwrap();
        assert_eq!(again, config);
        assert_eq!(again.to_json(), config.to_json());
    }
}

#[test]
fn a_hand_written_config_is_byte_stable_after_its_first_write() {
    let mut value: serde_json::Value = serde_json::from_str(preset_text("paper-nominal")).unwrap();
    value["control"]["c"] = serde_json::json!(17.25);
    value["simulation"]["dt"] = serde_json::json!(0.00005);
    let first = Config::from_json(&value.to_string()).unwrap().to_json();
    let second = Config::from_json(&first).unwrap().to_json();
    assert_eq!(first, second);
}

#[test]
fn validation_lists_every_error_with_its_path_and_range() {
    let mut config = Config::from_json(preset_text("paper-friction")).unwrap();
    config.control.l2.lambda = -0.5;
    config.control.observer.memberships = 12;
    config.simulation.dt = 0.0;
    config.arm.links[1].com = 2.0;
    config.control.pd.kp = vec![100.0];
    let errors = config.validate().unwrap_err().errors();
    let text: Vec<String> = errors.iter().map(ToString::to_string).collect();
    let has = |needle: &str| text.iter().any(|line| line.contains(needle));
    assert!(
        has("control.l2.lambda: must be in [0.0001, 1000], got -0.5"),
        "{text:#?}"
    );
    assert!(
        has("control.observer.memberships: must be in 2..=9, got 12"),
        "{text:#?}"
    );
    assert!(
        has("simulation.dt: must be in [1e-7, 0.1], got 0"),
        "{text:#?}"
    );
    assert!(
        has("arm.links[1].com: must be in [0, length = 1.5], got 2"),
        "{text:#?}"
    );
    assert!(
        has("control.pd.kp: must have 2 entries (one per joint), got 1"),
        "{text:#?}"
    );
    assert_eq!(errors.len(), 5, "{text:#?}");
}

#[test]
fn the_conventional_rule_limit_is_enforced_with_an_error() {
    let mut config = Config::from_json(preset_text("three-link")).unwrap();
    // 7^6 = 117 649 rules per joint: above the limit of 50 000.
    config.control.observer.memberships = 7;
    let text = config.validate().unwrap_err().to_string();
    assert!(
        text.contains("control.observer.memberships")
            && text.contains("117649")
            && text.contains("50000"),
        "{text}"
    );
    // Without the conventional controller the same membership count is fine (7^2 per joint).
    config
        .controllers
        .retain(|k| *k != fuzzyarm_core::ControllerKind::Conventional);
    config.validate().unwrap();
    // 5 on 3 joints is 15 625 rules: allowed.
    let mut config = Config::from_json(preset_text("three-link")).unwrap();
    config.control.observer.memberships = 5;
    config.validate().unwrap();
}

#[test]
fn parse_errors_name_the_field() {
    let unknown = preset_text("paper-nominal").replace("\"horizon\"", "\"horizn\"");
    let error = Config::from_json(&unknown).unwrap_err();
    let ConfigError::Parse(field) = &error else {
        panic!("{error}")
    };
    assert!(
        field.path.starts_with("simulation") && field.message.contains("horizn"),
        "{error}"
    );
    let wrong_type = preset_text("paper-nominal").replacen("\"c\": 20.0", "\"c\": \"twenty\"", 1);
    let text = Config::from_json(&wrong_type).unwrap_err().to_string();
    assert!(text.starts_with("control.c:"), "{text}");
    let text = Config::from_json("{not json").unwrap_err().to_string();
    assert!(!text.is_empty());
    let text = Config::from_json(
        &preset_text("paper-nominal").replace("\"schema_version\": 1", "\"schema_version\": 2"),
    )
    .unwrap_err()
    .to_string();
    assert!(text.contains("schema_version: must be 1, got 2"), "{text}");
}

#[test]
fn overrides_set_nested_fields_and_reject_bad_ones_without_change() {
    let config = Config::from_json(preset_text("paper-friction")).unwrap();
    let changed = config.with_override("control.pd.kp=[50, 60]").unwrap();
    assert_eq!(changed.control.pd.kp, vec![50.0, 60.0]);
    let changed = config.with_override("trajectory[1].amplitude=0.5").unwrap();
    assert!(
        matches!(changed.trajectory[1], fuzzyarm_core::trajectory::JointTrajectory::Sine { amplitude, .. } if amplitude == 0.5)
    );
    assert!(
        config
            .with_override("control.nope=1")
            .unwrap_err()
            .to_string()
            .contains("no field 'nope'")
    );
    assert!(
        config
            .with_override("control.c=-1")
            .unwrap_err()
            .to_string()
            .contains("control.c")
    );
    assert!(
        config
            .with_override("controllers=[\"pd\",\"pd\"]")
            .unwrap_err()
            .to_string()
            .contains("listed twice")
    );
}

#[test]
fn non_finite_and_extreme_values_are_rejected_not_panicked_on() {
    let base = Config::from_json(preset_text("paper-friction")).unwrap();
    for (path, value) in [
        ("arm.links[0].mass", "0"),
        ("arm.gravity", "1e308"),
        ("simulation.horizon", "1e300"),
        ("simulation.record_rate", "1e9"),
        ("control.observer.error_span", "[0.1, -0.1]"),
        ("simulation.control_period", "1.5e-4"),
        ("plant.mass_scale", "0"),
    ] {
        let error = base
            .with_override(&format!("{path}={value}"))
            .unwrap_err()
            .to_string();
        assert!(error.contains(path), "{path}={value}: {error}");
    }
    // serde_json refuses NaN literals; a huge exponent is a parse error, not a panic.
    assert!(
        Config::from_json(&preset_text("paper-friction").replace("\"c\": 20.0", "\"c\": 1e999"))
            .is_err()
    );
}

#[test]
fn values_far_outside_any_physical_range_are_refused_in_short_form() {
    let base = Config::from_json(preset_text("paper-friction")).unwrap();
    for (path, value, message) in [
        (
            "trajectory[0].offset",
            "1e300",
            "must be in [-100, 100], got 1e300",
        ),
        (
            "trajectory[1].phase",
            "-4e12",
            "must be in [-100, 100], got -4e12",
        ),
        (
            "initial.q",
            "[0, 1e200]",
            "must be in [-100, 100], got 1e200",
        ),
        (
            "initial.dq",
            "[1e30, 0]",
            "must be in [-10000, 10000], got 1e30",
        ),
        (
            "plant.external",
            r#"{"kind":"step","start_time":0,"torque":[1e20,0]}"#,
            "must be in [-1000000, 1000000], got 1e20",
        ),
        ("control.c", "1e300", "must be in (0, 10000], got 1e300"),
    ] {
        let error = base
            .with_override(&format!("{path}={value}"))
            .unwrap_err()
            .to_string();
        assert!(error.contains(path), "{path}={value}: {error}");
        assert!(error.contains(message), "{path}={value}: {error}");
        assert!(error.len() < 200, "short numbers: {error}");
    }
}

#[test]
fn spans_unused_by_the_current_inputs_are_checked_too() {
    // The app switches the observer's inputs live: every span must be valid beforehand.
    let base = Config::from_json(preset_text("paper-friction")).unwrap();
    assert_eq!(
        base.control.observer.inputs,
        fuzzyarm_core::control::ObserverInputs::ErrorAndSliding
    );
    for path in [
        "control.observer.position_span",
        "control.observer.velocity_span",
    ] {
        let error = base
            .with_override(&format!("{path}=[1, -1]"))
            .unwrap_err()
            .to_string();
        assert!(
            error.contains(&format!(
                "{path}: must be [low, high] with low < high, got [1, -1]"
            )),
            "{error}"
        );
    }
}

/// The shipped schema (tests/schemas.rs checks that it is up to date) describes the document:
/// every top-level field is in it.
#[test]
fn shipped_schema_has_every_top_level_field() {
    let schema: serde_json::Value =
        serde_json::from_str(include_str!("../../../assets/config.schema.json")).unwrap();
    for field in [
        "schema_version",
        "arm",
        "plant",
        "trajectory",
        "controllers",
        "control",
        "simulation",
    ] {
        assert!(
            schema["properties"].get(field).is_some(),
            "{field} missing from schema"
        );
    }
}

#[test]
fn the_schema_shows_the_ranges_validation_enforces() {
    use fuzzyarm_core::control::{ControlParameters, L2Gains, PdGains};
    use fuzzyarm_core::model::LinkParameters;
    let schema: serde_json::Value = serde_json::from_str(&Config::json_schema()).unwrap();
    let definitions = &schema["$defs"];
    let base = Config::from_json(preset_text("paper-friction")).unwrap();
    for (definition, field, items, path, range) in [
        (
            "ControlParameters",
            "c",
            false,
            "control.c",
            ControlParameters::C,
        ),
        (
            "L2Gains",
            "lambda",
            false,
            "control.l2.lambda",
            L2Gains::LAMBDA,
        ),
        ("PdGains", "kp", true, "control.pd.kp[1]", PdGains::GAIN),
        (
            "LinkParameters",
            "mass",
            false,
            "arm.links[0].mass",
            LinkParameters::MASS,
        ),
    ] {
        let mut property = &definitions[definition]["properties"][field];
        if items {
            property = &property["items"];
        }
        let low_key = if range.low_open {
            "exclusiveMinimum"
        } else {
            "minimum"
        };
        let shown = |key: &str| property[key].as_f64();
        assert_eq!(shown(low_key), Some(range.low), "{path}: {property}");
        assert_eq!(shown("maximum"), Some(range.high), "{path}: {property}");
        // The ends as the schema states them, and just past each.
        let just_past_high = range.high * (1.0 + 1e-9);
        let just_below_low = range.low - 1e-9 * range.low.abs().max(1.0);
        assert!(
            base.with_override(&format!("{path}={}", range.high))
                .is_ok(),
            "{path}"
        );
        for outside in [just_past_high, just_below_low] {
            let error = base
                .with_override(&format!("{path}={outside:e}"))
                .unwrap_err()
                .to_string();
            assert!(error.contains(path), "{path}={outside}: {error}");
        }
        if range.low_open {
            assert!(
                base.with_override(&format!("{path}={}", range.low))
                    .is_err()
            );
        } else {
            assert!(base.with_override(&format!("{path}={}", range.low)).is_ok());
        }
    }
}
