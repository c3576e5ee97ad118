//! Serial arms from URDF against Pinocchio (fixtures written by scripts/pinocchio_fixtures.py on
//! the shipped robots), the skew property of C, and the planar presets written as URDF against
//! the planar model.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

mod pinocchio;

use fuzzyarm_core::config::ArmParameters;
use fuzzyarm_core::linalg::{JointMatrix, JointVector, ZERO_VECTOR, vector_from_slice};
use fuzzyarm_core::model::arm::{self, ArmData, ArmModel};
use fuzzyarm_core::model::spatial;
use fuzzyarm_core::model::{Plant, PlantParameters};
use pinocchio::State;
use serde::Deserialize;
use std::collections::BTreeMap;

/// A fixture of a URDF arm, its joints locked as given.
#[derive(Deserialize)]
struct UrdfFixture {
    urdf: String,
    locked_joints: BTreeMap<String, f64>,
    joints: Vec<String>,
    gravity: [f64; 3],
    states: Vec<State>,
}

/// The bound: relative to the size of the quantity compared (its largest entry), so
/// that entries near zero are held to the same absolute accuracy as the large ones.
const RELATIVE: f64 = 1e-10;

fn assert_close(what: &str, got: &[f64], expected: &[f64]) {
    assert_eq!(got.len(), expected.len(), "{what}: lengths");
    let scale = expected.iter().fold(1e-300_f64, |m, v| m.max(v.abs()));
    for (k, (g, e)) in got.iter().zip(expected).enumerate() {
        assert!(
            (g - e).abs() <= RELATIVE * scale,
            "{what}[{k}]: fuzzyarm {g:.17e} vs Pinocchio {e:.17e} (scale {scale:.3e})"
        );
    }
}

fn rows(n: usize, m: &JointMatrix) -> Vec<f64> {
    (0..n).flat_map(|i| m[i][..n].to_vec()).collect()
}

fn load(file: &str) -> (UrdfFixture, ArmModel) {
    let fixture: UrdfFixture = pinocchio::fixture(file);
    let arm = ArmParameters::urdf(fixture.urdf.clone(), fixture.locked_joints.clone());
    let model = arm.model().unwrap();
    let ArmModel::Spatial(chain) = &model else {
        panic!("a URDF builds a spatial arm");
    };
    let names: Vec<&str> = chain.joints().iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, fixture.joints, "the moving joints, in URDF order");
    assert_eq!(chain.gravity().as_slice(), &fixture.gravity);
    (fixture, model)
}

fn check_against_pinocchio(file: &str) {
    let (fixture, model) = load(file);
    let n = model.dof();
    let mut data = ArmData::new(&model);
    for (k, state) in fixture.states.iter().enumerate() {
        let (q, dq) = (vector_from_slice(&state.q), vector_from_slice(&state.dq));
        let (ddq, tau) = (vector_from_slice(&state.ddq), vector_from_slice(&state.tau));
        arm::kinematics(&model, &mut data, &q);
        arm::mass_matrix(&model, &mut data);
        arm::coriolis_matrix(&model, &mut data, &dq);
        arm::coriolis_torque(&model, &mut data, &dq);
        arm::gravity_torque(&model, &mut data);
        let terms = data.terms().clone();
        let at = |what: &str| format!("{file} state {k}: {what}");
        let flat = |m: &[Vec<f64>]| m.concat();
        assert_close(&at("M"), &rows(n, &terms.mass), &flat(&state.M));
        assert_close(&at("C"), &rows(n, &terms.coriolis), &flat(&state.C));
        assert_close(&at("G"), &terms.gravity[..n], &state.G);
        let c_dq: Vec<f64> = (0..n).map(|j| state.nle[j] - state.G[j]).collect();
        assert_close(&at("C q'"), &terms.coriolis_torque[..n], &c_dq);
        let tau_rnea = arm::inverse_dynamics(&model, &mut data, &q, &dq, &ddq);
        assert_close(&at("RNEA"), &tau_rnea[..n], &state.rnea);
        arm::forward_dynamics(&model, &mut data, &q, &dq, &tau).unwrap();
        assert_close(
            &at("forward dynamics (CRBA + LDL')"),
            &data.terms().acceleration[..n],
            &state.aba,
        );
        let (ArmModel::Spatial(chain), ArmData::Spatial(spatial_data)) = (&model, &mut data) else {
            unreachable!()
        };
        spatial::aba(chain, spatial_data, &q, &dq, &tau).unwrap();
        assert_close(
            &at("ABA"),
            &spatial_data.terms.acceleration[..n],
            &state.aba,
        );
        spatial::rnea(chain, spatial_data, &q, &dq, &ddq);
        assert_close(&at("spatial::rnea"), &spatial_data.tau[..n], &state.rnea);
    }
}

#[test]
fn ur5_matches_pinocchio() {
    check_against_pinocchio("pinocchio_urdf_ur5.json");
}

#[test]
fn panda_with_locked_fingers_matches_pinocchio() {
    check_against_pinocchio("pinocchio_urdf_panda.json");
}

fn mass_at(model: &ArmModel, data: &mut ArmData, q: &JointVector) -> JointMatrix {
    arm::kinematics(model, data, q);
    arm::mass_matrix(model, data);
    data.terms().mass
}

/// `M' - 2C` is skew-symmetric, with `M'` by central differences along `q'`: what the L2
/// proof's `s' (M' - 2C) s = 0` needs.
#[test]
fn m_dot_minus_two_c_is_skew_on_the_shipped_robots() {
    for file in ["pinocchio_urdf_ur5.json", "pinocchio_urdf_panda.json"] {
        let (fixture, model) = load(file);
        let n = model.dof();
        let mut data = ArmData::new(&model);
        for state in &fixture.states {
            let (q, dq) = (vector_from_slice(&state.q), vector_from_slice(&state.dq));
            // Fourth-order central differences along q': they err by h^4 |M^(5)| / 30
            // (truncation) + 1.5 eps |M| / h (round-off), both about 1e-12 |M| at h = 1e-3,
            // three orders below the bound. Second-order ones, h^2 |M'''| / 6, reach 6e-9 on
            // these states at the h where round-off starts to dominate.
            let h = 1e-3;
            let mut shifted = |steps: f64| {
                let mut at = q;
                for j in 0..n {
                    at[j] += steps * h * dq[j];
                }
                mass_at(&model, &mut data, &at)
            };
            let (m_1, m_m1, m_2, m_m2) = (shifted(1.0), shifted(-1.0), shifted(2.0), shifted(-2.0));
            let m_dot = |i: usize, j: usize| {
                (8.0 * (m_1[i][j] - m_m1[i][j]) - (m_2[i][j] - m_m2[i][j])) / (12.0 * h)
            };
            arm::kinematics(&model, &mut data, &q);
            arm::coriolis_matrix(&model, &mut data, &dq);
            let c = data.terms().coriolis;
            let speed = dq[..n].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            let size = (0..n)
                .flat_map(|i| (0..n).map(move |j| (i, j)))
                .fold(0.0_f64, |m, (i, j)| m.max(m_1[i][j].abs()));
            let scale = (size * speed).max(1.0);
            for i in 0..n {
                for j in 0..n {
                    let skew_sum = (m_dot(i, j) - 2.0 * c[i][j]) + (m_dot(j, i) - 2.0 * c[j][i]);
                    assert!(
                        skew_sum.abs() <= 1e-9 * scale,
                        "{file}: (M' - 2C) + (M' - 2C)' = {skew_sum:e} at ({i}, {j})"
                    );
                }
            }
        }
    }
}

/// A planar preset's links as a URDF: revolute joints about z, each link along x, turned by a
/// quarter turn about x so that the plane's -y (its gravity) is the world's -z.
fn planar_as_urdf(links: &[fuzzyarm_core::model::LinkParameters]) -> String {
    let mut text = String::from(
        "<robot name=\"planar\"><link name=\"base\"/><link name=\"plane\"/>\
         <joint name=\"turn\" type=\"fixed\"><parent link=\"base\"/><child link=\"plane\"/>\
         <origin rpy=\"1.5707963267948966 0 0\"/></joint>",
    );
    let mut parent = "plane".to_string();
    let mut offset = 0.0;
    for (i, link) in links.iter().enumerate() {
        let name = format!("link{i}");
        text += &format!(
            "<link name=\"{name}\"><inertial><origin xyz=\"{com:e} 0 0\"/><mass value=\"{m:e}\"/>\
             <inertia ixx=\"{inertia:e}\" ixy=\"0\" ixz=\"0\" iyy=\"{inertia:e}\" iyz=\"0\" izz=\"{inertia:e}\"/>\
             </inertial></link>\
             <joint name=\"joint{i}\" type=\"continuous\"><parent link=\"{parent}\"/><child link=\"{name}\"/>\
             <origin xyz=\"{offset:e} 0 0\"/><axis xyz=\"0 0 1\"/></joint>",
            com = link.com,
            m = link.mass,
            inertia = link.inertia,
        );
        parent = name;
        offset = link.length;
    }
    // The end effector at the last link's end, where the planar model puts a payload.
    let tip = format!(
        "<link name=\"tip\"/><joint name=\"tool\" type=\"fixed\"><parent link=\"{parent}\"/>\
         <child link=\"tip\"/><origin xyz=\"{offset:e} 0 0\"/></joint></robot>"
    );
    text + tip.as_str()
}

#[test]
fn planar_presets_written_as_urdf_match_the_planar_model() {
    for preset in ["paper-nominal", "three-link"] {
        let config = fuzzyarm_core::presets::load(preset).unwrap();
        let planar = config.arm.model().unwrap();
        let mut urdf = ArmParameters::urdf(planar_as_urdf(&config.arm.links), BTreeMap::new());
        urdf.gravity = config.arm.gravity;
        let spatial = urdf.model().unwrap();
        assert!(spatial.is_spatial());
        assert_same_dynamics(preset, &planar, &spatial);
        // The true plants of both, each link's mass and inertia scaled its own way and a
        // payload at the tip: the planar links and the URDF bodies are scaled alike.
        let n = planar.dof();
        let plant = PlantParameters {
            mass_scale: 1.2,
            payload_mass: 1.5,
            link_mass_scale: [0.8, 1.5, 1.1][..n].to_vec(),
            link_inertia_scale: [2.0, 0.5, 3.0][..n].to_vec(),
            ..Default::default()
        };
        let [planar_plant, spatial_plant] =
            [&planar, &spatial].map(|model| Plant::new(model, &plant).unwrap().arm);
        assert_same_dynamics(
            &format!("{preset}, true plant"),
            &planar_plant,
            &spatial_plant,
        );
    }
}

/// M, C, C q', G and q'' of two models of one arm agree to 1e-12 of their size at 100 random
/// states.
fn assert_same_dynamics(what: &str, planar: &ArmModel, spatial: &ArmModel) {
    let n = planar.dof();
    assert_eq!(spatial.dof(), n);
    let (mut planar_data, mut spatial_data) = (ArmData::new(planar), ArmData::new(spatial));
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut uniform = |low: f64, high: f64| {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        low + (high - low) * (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..100 {
        let mut q = ZERO_VECTOR;
        let mut dq = ZERO_VECTOR;
        let mut tau = ZERO_VECTOR;
        for j in 0..n {
            q[j] = uniform(-3.2, 3.2);
            dq[j] = uniform(-3.0, 3.0);
            tau[j] = uniform(-20.0, 20.0);
        }
        let mut results = Vec::new();
        for (model, data) in [(planar, &mut planar_data), (spatial, &mut spatial_data)] {
            arm::kinematics(model, data, &q);
            arm::coriolis_matrix(model, data, &dq);
            arm::forward_dynamics(model, data, &q, &dq, &tau).unwrap();
            results.push(data.terms().clone());
        }
        let (p, s) = (&results[0], &results[1]);
        let pairs: [(&str, Vec<f64>, Vec<f64>); 5] = [
            ("M", rows(n, &p.mass), rows(n, &s.mass)),
            ("C", rows(n, &p.coriolis), rows(n, &s.coriolis)),
            (
                "C q'",
                p.coriolis_torque[..n].to_vec(),
                s.coriolis_torque[..n].to_vec(),
            ),
            ("G", p.gravity[..n].to_vec(), s.gravity[..n].to_vec()),
            (
                "q''",
                p.acceleration[..n].to_vec(),
                s.acceleration[..n].to_vec(),
            ),
        ];
        for (term, planar_values, spatial_values) in pairs {
            let scale = planar_values.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
            for (a, b) in planar_values.iter().zip(&spatial_values) {
                assert!(
                    (a - b).abs() <= 1e-12 * scale,
                    "{what} {term}: planar {a:.17e} vs URDF {b:.17e}"
                );
            }
        }
    }
}
