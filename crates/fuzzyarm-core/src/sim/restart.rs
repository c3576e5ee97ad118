//! Which configuration changes apply to running simulations, and which restart them from t = 0.
//! The one place that decides: [`restart_reasons`]. Gains (c, Kp, Kd, K and its boundary layer,
//! lambda, beta) and friction apply live; everything that shapes the model, the observer's rule
//! grid, the scenario or the integration restarts.

use crate::config::Config;
use crate::control::{ControlParameters, Modification, ObserverParameters};
use crate::model::PlantParameters;
use crate::trajectory::ToolPath;

/// Why a change of configuration restarts the runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RestartReason {
    SchemaVersion,
    Controllers,
    Script,
    Arm,
    Memberships,
    ObserverInputs,
    PlantMismatch,
    ExternalTorque,
    Trajectory,
    InitialState,
    Simulation,
}

impl std::fmt::Display for RestartReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            RestartReason::SchemaVersion => "the schema version changed",
            RestartReason::Controllers => "the controller set changed",
            RestartReason::Script => "the script changed",
            RestartReason::Arm => "the arm changed",
            RestartReason::Memberships => "the membership count changed",
            RestartReason::ObserverInputs => "the observer's inputs changed",
            RestartReason::PlantMismatch => "the plant mismatch changed",
            RestartReason::ExternalTorque => "the external torque changed",
            RestartReason::Trajectory => "the trajectory changed",
            RestartReason::InitialState => "the initial state changed",
            RestartReason::Simulation => "the simulation settings changed",
        })
    }
}

/// Why going from `old` to `new` restarts the runs, in a fixed order; empty when the change
/// applies live. The destructuring names every field, so a new field does not compile until it
/// is sorted here into live or restart.
pub fn restart_reasons(old: &Config, new: &Config) -> Vec<RestartReason> {
    let Config {
        schema_version,
        name: _,        // a label: live
        description: _, // a label: live
        arm,
        plant,
        trajectory,
        path,
        initial,
        controllers,
        control,
        simulation,
        uncertainty: _, // read by Monte-Carlo runs only: live
    } = new;
    let PlantParameters {
        mass_scale,
        payload_mass,
        link_mass_scale,
        link_inertia_scale,
        friction: _, // live
        external,
        pushes: _, // live: a pointer's push is recorded as it pushes
    } = plant;
    let ControlParameters {
        c: _,  // live
        pd: _, // live
        smc: _,
        l2: _, // live, lambda and its weighting
        observer,
        script,
    } = control;
    let ObserverParameters {
        beta: _, // live
        memberships,
        // The rest restarts, compared as the observer's inputs below.
        inputs: _,
        error_span: _,
        sliding_span: _,
        position_span: _,
        velocity_span: _,
        width_factor: _,
        modification: _, // live
    } = observer;
    let (old_observer, old_plant) = (&old.control.observer, &old.plant);
    [
        (
            *schema_version != old.schema_version,
            RestartReason::SchemaVersion,
        ),
        (*controllers != old.controllers, RestartReason::Controllers),
        (*script != old.control.script, RestartReason::Script),
        (*arm != old.arm, RestartReason::Arm),
        (
            *memberships != old_observer.memberships,
            RestartReason::Memberships,
        ),
        (
            observer_inputs(observer) != observer_inputs(old_observer),
            RestartReason::ObserverInputs,
        ),
        (
            (mass_scale, payload_mass) != (&old_plant.mass_scale, &old_plant.payload_mass)
                || !same_link_factors(link_mass_scale, &old_plant.link_mass_scale)
                || !same_link_factors(link_inertia_scale, &old_plant.link_inertia_scale),
            RestartReason::PlantMismatch,
        ),
        (
            *external != old_plant.external,
            RestartReason::ExternalTorque,
        ),
        (
            *trajectory != old.trajectory || !(*path == old.path || follows_on(path, &old.path)),
            RestartReason::Trajectory,
        ),
        (*initial != old.initial, RestartReason::InitialState),
        (*simulation != old.simulation, RestartReason::Simulation),
    ]
    .into_iter()
    .filter_map(|(changed, reason)| changed.then_some(reason))
    .collect()
}

/// Whether `new` is the followed target `old` with samples added (a hand moving it on): live,
/// the knots before the new samples staying as they were.
fn follows_on(new: &Option<ToolPath>, old: &Option<ToolPath>) -> bool {
    match (new, old) {
        (Some(new), Some(old)) => new.extends(old),
        _ => false,
    }
}

/// The observer's parameters but its gain and its modification (live) and its membership count
/// (a reason of its own).
fn observer_inputs(observer: &ObserverParameters) -> ObserverParameters {
    ObserverParameters {
        beta: 0.0,
        memberships: 0,
        modification: Modification::None,
        ..observer.clone()
    }
}

/// Two per-link factor lists alike, an empty one (or a missing entry) being 1.
fn same_link_factors(a: &[f64], b: &[f64]) -> bool {
    let at = |list: &[f64], j: usize| list.get(j).copied().unwrap_or(1.0);
    (0..a.len().max(b.len())).all(|j| at(a, j) == at(b, j))
}

/// Whether going from `old` to `new` restarts the runs.
pub fn needs_restart(old: &Config, new: &Config) -> bool {
    !restart_reasons(old, new).is_empty()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets::paper_friction;

    #[test]
    fn gains_friction_and_labels_apply_live() {
        let old = paper_friction();
        let mut new = old.clone();
        new.name = "mine".into();
        new.description = "tuned".into();
        new.control.c = 7.0;
        new.control.pd.kp[0] = 1.0;
        new.control.smc.k = 3.0;
        new.control.smc.boundary_layer = 0.5;
        new.control.l2.lambda = 0.2;
        new.control.observer.beta = 9.0;
        new.control.observer.modification = Modification::Sigma { sigma: 0.01 };
        new.plant.friction.coulomb = 1.0;
        // Every link at 1 written out is the empty list's plant.
        new.plant.link_mass_scale = vec![1.0, 1.0];
        assert_eq!(restart_reasons(&old, &new), vec![]);
        assert!(!needs_restart(&old, &new));
    }

    #[test]
    fn each_structural_change_names_its_reason() {
        let old = paper_friction();
        type Change = fn(&mut Config);
        let cases: [(Change, RestartReason); 9] = [
            (|c| c.controllers.truncate(1), RestartReason::Controllers),
            (|c| c.arm.gravity += 1.0, RestartReason::Arm),
            (
                |c| c.control.observer.memberships = 3,
                RestartReason::Memberships,
            ),
            (
                |c| c.control.observer.width_factor = 2.0,
                RestartReason::ObserverInputs,
            ),
            (|c| c.plant.payload_mass = 0.5, RestartReason::PlantMismatch),
            (
                |c| c.plant.link_inertia_scale = vec![1.0, 2.0],
                RestartReason::PlantMismatch,
            ),
            (
                |c| c.initial.dq = vec![1.0, 1.0],
                RestartReason::InitialState,
            ),
            (|c| c.simulation.horizon = 3.0, RestartReason::Simulation),
            (|c| c.trajectory.truncate(1), RestartReason::Trajectory),
        ];
        for (change, reason) in cases {
            let mut new = old.clone();
            change(&mut new);
            assert_eq!(restart_reasons(&old, &new), vec![reason]);
            assert!(needs_restart(&old, &new));
        }
    }
}
