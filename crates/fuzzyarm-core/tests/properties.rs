//! Physics invariants of the arm on random arms and states (proptest).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::linalg::{JointMatrix, JointVector, ZERO_VECTOR, smallest_eigenvalue};
use fuzzyarm_core::model::arm::{self, ArmData, ArmModel, LinkParameters};
use fuzzyarm_core::model::planar;
use proptest::prelude::*;

fn link() -> impl Strategy<Value = LinkParameters> {
    (0.1..5.0f64, 0.2..2.0f64, 0.0..1.0f64, 0.0..0.5f64).prop_map(|(mass, length, com, inertia)| {
        LinkParameters {
            mass,
            length,
            com: com * length,
            // Keep inertia about the joint positive even with com = 0.
            inertia: inertia * mass * length * length + 1e-3,
        }
    })
}

fn arm_and_state() -> impl Strategy<Value = (ArmModel, JointVector, JointVector)> {
    (1usize..=fuzzyarm_core::linalg::MAX_JOINTS).prop_flat_map(|n| {
        (
            proptest::collection::vec(link(), n),
            0.0..10.0f64,
            proptest::collection::vec(-4.0..4.0f64, n),
            proptest::collection::vec(-3.0..3.0f64, n),
        )
            .prop_map(|(links, gravity, q, dq)| {
                (
                    ArmModel::planar(&links, gravity).unwrap(),
                    fuzzyarm_core::linalg::vector_from_slice(&q),
                    fuzzyarm_core::linalg::vector_from_slice(&dq),
                )
            })
    })
}

fn mass_at(model: &ArmModel, q: &JointVector) -> JointMatrix {
    let mut data = ArmData::new(model);
    arm::kinematics(model, &mut data, q);
    arm::mass_matrix(model, &mut data);
    data.terms().mass
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn mass_matrix_is_symmetric_positive_definite((model, q, _dq) in arm_and_state()) {
        let n = model.dof();
        let m = mass_at(&model, &q);
        for j in 0..n {
            for k in 0..n {
                prop_assert!((m[j][k] - m[k][j]).abs() <= 1e-12 * m[j][j].abs().max(1.0));
            }
        }
        prop_assert!(smallest_eigenvalue(n, &m) > 0.0);
    }

    #[test]
    fn m_dot_minus_two_c_is_skew_symmetric((model, q, dq) in arm_and_state()) {
        let n = model.dof();
        let mut data = ArmData::new(&model);
        arm::kinematics(&model, &mut data, &q);
        arm::coriolis_matrix(&model, &mut data, &dq);
        arm::coriolis_torque(&model, &mut data, &dq);
        let m_dot = match (&model, &data) {
            (ArmModel::Planar(arm), ArmData::Planar(data)) => planar::mass_matrix_derivative(arm, data, &dq),
            _ => unreachable!("the strategy builds planar arms"),
        };
        // M' from the model agrees with a central difference along q'.
        let h = 1e-6;
        let mut ahead = q;
        let mut behind = q;
        for j in 0..n {
            ahead[j] += h * dq[j];
            behind[j] -= h * dq[j];
        }
        let (m_ahead, m_behind) = (mass_at(&model, &ahead), mass_at(&model, &behind));
        let scale = m_dot.iter().flatten().fold(1.0f64, |a, b| a.max(b.abs()));
        for j in 0..n {
            for k in 0..n {
                let numeric = (m_ahead[j][k] - m_behind[j][k]) / (2.0 * h);
                prop_assert!((numeric - m_dot[j][k]).abs() < 1e-6 * scale);
                let skew = (m_dot[j][k] - 2.0 * data.terms().coriolis[j][k]) + (m_dot[k][j] - 2.0 * data.terms().coriolis[k][j]);
                prop_assert!(skew.abs() < 1e-11 * scale, "N + N' = {skew} at ({j}, {k})");
            }
            // C q' formed from the matrix equals the matrix-free version.
            let from_matrix: f64 = (0..n).map(|k| data.terms().coriolis[j][k] * dq[k]).sum();
            prop_assert!((from_matrix - data.terms().coriolis_torque[j]).abs() < 1e-11 * scale.max(1.0) * 10.0);
        }
    }

}

proptest! {
    // Two integrations of 0.2 s each per case: fewer cases.
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn energy_is_conserved_to_integrator_accuracy((model, q, dq) in arm_and_state()) {
        // Free motion under gravity (tau = 0, no friction): E = T + V is constant, so RK4's
        // energy drift is its truncation error. On random arms, whose stiffness varies by orders
        // of magnitude, the sound check is convergence: halving dt must cut the drift by about
        // 2^4 = 16 (asserted: 8), unless it is already at round-off. A sign error in C or G
        // drifts E by O(1) and fails both this and the absolute bound.
        let (e0, scale) = {
            let mut data = ArmData::new(&model);
            arm::kinematics(&model, &mut data, &q);
            arm::mass_matrix(&model, &mut data);
            let kinetic = arm::kinetic_energy(&model, &data, &dq);
            (kinetic + arm::potential_energy(&model, &data), kinetic + planar_gravity(&model) * 10.0 + 1.0)
        };
        let coarse = (energy_after(&model, q, dq, 1e-4, 2000) - e0).abs();
        let fine = (energy_after(&model, q, dq, 5e-5, 4000) - e0).abs();
        let round_off = 1e-10 * scale;
        prop_assert!(coarse < 1e-3 * scale, "E drifted by {coarse} (scale {scale})");
        prop_assert!(fine <= coarse / 8.0 + round_off, "drift {coarse} at dt = 1e-4 but {fine} at 5e-5");
    }
}

/// Energy after `steps` RK4 steps of free motion from (q, q').
fn energy_after(
    model: &ArmModel,
    mut q: JointVector,
    mut dq: JointVector,
    dt: f64,
    steps: usize,
) -> f64 {
    let n = model.dof();
    let mut data = ArmData::new(model);
    let mut accel = |q: &JointVector, dq: &JointVector| {
        arm::forward_dynamics(model, &mut data, q, dq, &ZERO_VECTOR).unwrap();
        data.terms().acceleration
    };
    let step = |base: &JointVector, slope: &JointVector, h: f64| {
        let mut out = *base;
        for j in 0..n {
            out[j] += h * slope[j];
        }
        out
    };
    for _ in 0..steps {
        let a1 = accel(&q, &dq);
        let (q2, v2) = (step(&q, &dq, dt / 2.0), step(&dq, &a1, dt / 2.0));
        let a2 = accel(&q2, &v2);
        let (q3, v3) = (step(&q, &v2, dt / 2.0), step(&dq, &a2, dt / 2.0));
        let a3 = accel(&q3, &v3);
        let (q4, v4) = (step(&q, &v3, dt), step(&dq, &a3, dt));
        let a4 = accel(&q4, &v4);
        for j in 0..n {
            q[j] += dt / 6.0 * (dq[j] + 2.0 * v2[j] + 2.0 * v3[j] + v4[j]);
            dq[j] += dt / 6.0 * (a1[j] + 2.0 * a2[j] + 2.0 * a3[j] + a4[j]);
        }
    }
    let mut data = ArmData::new(model);
    arm::kinematics(model, &mut data, &q);
    arm::mass_matrix(model, &mut data);
    arm::kinetic_energy(model, &data, &dq) + arm::potential_energy(model, &data)
}

fn planar_gravity(model: &ArmModel) -> f64 {
    match model {
        ArmModel::Planar(arm) => arm.gravity(),
        ArmModel::Spatial(_) => unreachable!("the strategy builds planar arms"),
    }
}
