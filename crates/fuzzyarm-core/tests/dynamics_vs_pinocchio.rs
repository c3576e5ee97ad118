//! The arm's dynamics against Pinocchio (fixtures written by scripts/pinocchio_fixtures.py).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

mod pinocchio;

use fuzzyarm_core::linalg::{JointVector, vector_from_slice};
use fuzzyarm_core::model::arm::{self, ArmData, ArmModel, DynamicsKernel, LinkParameters};
use pinocchio::State;
use serde::Deserialize;

/// A fixture of a shipped planar preset's arm.
#[derive(Deserialize)]
struct PresetFixture {
    preset: String,
    arm: Arm,
    states: Vec<State>,
}

#[derive(Deserialize)]
struct Arm {
    gravity: f64,
    links: Vec<LinkParameters>,
}

const TOLERANCE: f64 = 1e-12;

fn close(what: &str, got: f64, expected: f64) {
    assert!(
        (got - expected).abs() <= TOLERANCE * expected.abs().max(1.0),
        "{what}: fuzzyarm {got:.17e} vs Pinocchio {expected:.17e}"
    );
}

fn check(file: &str) {
    let fixture: PresetFixture = pinocchio::fixture(file);
    // The fixture must be of the arm the preset ships (same parameters), or it proves nothing.
    let preset = fuzzyarm_core::presets::load(&fixture.preset).unwrap();
    assert_eq!(
        preset.arm.links, fixture.arm.links,
        "fixture arm differs from preset {}",
        fixture.preset
    );
    assert_eq!(preset.arm.gravity, fixture.arm.gravity);

    for kernel in [DynamicsKernel::Fastest, DynamicsKernel::General] {
        let mut model = ArmModel::planar(&fixture.arm.links, fixture.arm.gravity).unwrap();
        model.set_kernel(kernel);
        // The closed form exists for two links only; a three-link arm stays general.
        let expected = if model.dof() == 2 {
            kernel
        } else {
            DynamicsKernel::General
        };
        assert_eq!(model.kernel(), expected);
        check_model(&model, &fixture, &format!("{kernel:?}"));
    }
}

fn check_model(model: &ArmModel, fixture: &PresetFixture, label: &str) {
    let n = model.dof();
    let mut data = ArmData::new(model);
    assert!(fixture.states.len() >= 20);
    for (k, s) in fixture.states.iter().enumerate() {
        let (q, dq): (JointVector, JointVector) =
            (vector_from_slice(&s.q), vector_from_slice(&s.dq));
        arm::kinematics(model, &mut data, &q);
        arm::mass_matrix(model, &mut data);
        arm::coriolis_matrix(model, &mut data, &dq);
        arm::coriolis_torque(model, &mut data, &dq);
        arm::gravity_torque(model, &mut data);
        for j in 0..n {
            close(
                &format!("{label} state {k} G[{j}]"),
                data.terms().gravity[j],
                s.G[j],
            );
            close(
                &format!("{label} state {k} (Cq'+G)[{j}]"),
                data.terms().coriolis_torque[j] + data.terms().gravity[j],
                s.nle[j],
            );
            for i in 0..n {
                close(
                    &format!("{label} state {k} M[{j}][{i}]"),
                    data.terms().mass[j][i],
                    s.M[j][i],
                );
                close(
                    &format!("{label} state {k} C[{j}][{i}]"),
                    data.terms().coriolis[j][i],
                    s.C[j][i],
                );
            }
        }
        let tau = arm::inverse_dynamics(model, &mut data, &q, &dq, &vector_from_slice(&s.ddq));
        for j in 0..n {
            close(&format!("{label} state {k} rnea[{j}]"), tau[j], s.rnea[j]);
        }
        arm::forward_dynamics(model, &mut data, &q, &dq, &vector_from_slice(&s.tau)).unwrap();
        for j in 0..n {
            close(
                &format!("{label} state {k} aba[{j}]"),
                data.terms().acceleration[j],
                s.aba[j],
            );
        }
    }
}

#[test]
fn two_link_paper_arm_matches_pinocchio() {
    check("pinocchio_paper-nominal.json");
}

#[test]
fn three_link_arm_matches_pinocchio() {
    check("pinocchio_three-link.json");
}
