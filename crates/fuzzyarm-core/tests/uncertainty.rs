//! Uncertain plants in a configuration: a sample is a configuration of its own, and a bad
//! uncertainty is refused naming the field and the range.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::config::Config;
use fuzzyarm_core::model::ExternalTorque;
use fuzzyarm_core::presets;
use fuzzyarm_core::uncertainty::Uncertainty;

fn uncertainty(parameters: &[&str]) -> Uncertainty {
    Uncertainty::parse(parameters, 64, 1).expect("parses")
}

fn with(uncertainty: Uncertainty) -> Config {
    let mut config = presets::load("paper-friction").expect("a preset");
    config.uncertainty = Some(uncertainty);
    config
}

#[test]
fn a_sample_is_a_configuration_that_validates_and_has_no_uncertainty() {
    let config = with(uncertainty(&["plant.mass_scale=0.7..1.5"]));
    config.validate().expect("valid");
    let plant = config.sampled_plant(config.uncertainty.as_ref().expect("set"), 3);
    plant.validate().expect("a sample validates");
    assert_eq!(plant.uncertainty, None);
    assert_ne!(plant.plant.mass_scale, config.plant.mass_scale);
    assert_eq!(plant.control, config.control);
}

#[test]
fn bad_uncertainty_names_the_field_and_the_range() {
    // One row a refusal: the uncertain parameters, the field path, the message.
    let cases: [(&[&str], &str, &str); 5] = [
        (
            &["plant.mass=0.7..1.5"],
            "uncertainty.parameters[0].path",
            "cannot be uncertain",
        ),
        (
            &["plant.mass_scale=0.05..1"],
            "uncertainty.parameters[0].distribution.low",
            "must be in [0.1, 10]",
        ),
        (
            &["plant.friction.coulomb=60..0"],
            "uncertainty.parameters[0].distribution.high",
            "must be at least low",
        ),
        (
            &["plant.external.amplitude[0]=0..5"],
            "uncertainty.parameters[0].path",
            "needs plant.external of kind sine",
        ),
        (
            &["plant.mass_scale=1..2", "plant.mass_scale=1..2"],
            "uncertainty.parameters[1].path",
            "plant.mass_scale sets what plant.mass_scale sets",
        ),
    ];
    for (parameters, path, message) in cases {
        let errors = with(uncertainty(parameters))
            .validate()
            .expect_err("rejected")
            .errors();
        assert!(
            errors
                .iter()
                .any(|e| e.path == path && e.message.contains(message)),
            "{path}: {errors:?}"
        );
    }
}

#[test]
fn a_joint_s_value_and_every_joint_s_are_not_both_uncertain() {
    let stepped = presets::load("paper-friction")
        .unwrap()
        .with_override(r#"plant.external={"kind":"step","start_time":1,"torque":[5,-3]}"#)
        .unwrap();
    let mut config = stepped.clone();
    config.uncertainty = Some(uncertainty(&[
        "plant.external.torque[1]=-5..5",
        "plant.external.torque[0]=0..10",
    ]));
    config.validate().expect("two joints, one each");
    let plant = config.sampled_plant(config.uncertainty.as_ref().unwrap(), 0);
    let ExternalTorque::Step { torque, .. } = &plant.plant.external else {
        panic!("{:?}", plant.plant.external)
    };
    assert!(
        (-5.0..5.0).contains(&torque[1]) && (0.0..10.0).contains(&torque[0]),
        "{torque:?}"
    );
    config.uncertainty = Some(uncertainty(&[
        "plant.external.torque[1]=-5..5",
        "plant.external.torque=0..10",
    ]));
    let errors = config.validate().unwrap_err().errors();
    assert!(
        errors
            .iter()
            .any(|e| e.path == "uncertainty.parameters[1].path"
                && e.message == "plant.external.torque sets what plant.external.torque[1] sets"),
        "{errors:?}"
    );
}

#[test]
fn a_link_s_mass_and_inertia_may_be_uncertain_one_link_or_all() {
    let config = with(uncertainty(&[
        "plant.link_mass_scale[1]=0.5..2",
        "plant.link_inertia_scale=0.8~0.3",
    ]));
    config.validate().expect("valid");
    for index in 0..8 {
        let plant = config.sampled_plant(config.uncertainty.as_ref().unwrap(), index);
        plant.validate().expect("a sample validates");
        let (mass, inertia) = (
            &plant.plant.link_mass_scale,
            &plant.plant.link_inertia_scale,
        );
        // Link 0 keeps its model's mass; link 1's is drawn. One draw sets every link's inertia.
        assert_eq!(mass[0], 1.0, "{mass:?}");
        assert!((0.5..2.0).contains(&mass[1]), "{mass:?}");
        assert_eq!(inertia.len(), 2);
        assert_eq!(inertia[0], inertia[1]);
        assert!((0.1..=10.0).contains(&inertia[0]), "{inertia:?}");
    }
    // A link the arm does not have, and a factor out of range, are named.
    for (text, path, message) in [
        (
            "plant.link_mass_scale[2]=0.5..2",
            "uncertainty.parameters[0].path",
            "joint index 2 is out of range: the arm has 2 joints",
        ),
        (
            "plant.link_inertia_scale[0]=0..2",
            "uncertainty.parameters[0].distribution.low",
            "must be in [0.1, 10]",
        ),
    ] {
        let errors = with(uncertainty(&[text])).validate().unwrap_err().errors();
        assert!(
            errors
                .iter()
                .any(|e| e.path == path && e.message.contains(message)),
            "{text}: {errors:?}"
        );
    }
    // In the document itself, a list of the wrong length is refused by name too.
    let mut wrong = with(uncertainty(&["plant.mass_scale=1..2"]));
    wrong.plant.link_mass_scale = vec![1.0, 1.0, 1.0];
    let errors = wrong.validate().unwrap_err().errors();
    assert!(
        errors.iter().any(|e| e.path == "plant.link_mass_scale"),
        "{errors:?}"
    );
}
