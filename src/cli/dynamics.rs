//! `fuzzyarm dynamics`: M(q), C(q, q') and G(q) of a scenario's arm at one state.

use super::common::Scenario;
use anyhow::{Result, bail};
use fuzzyarm::linalg::{JointMatrix, ZERO_VECTOR, vector_from_slice};
use fuzzyarm::model::Plant;
use fuzzyarm::model::arm::{self, ArmData};
use serde_json::json;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    scenario: Scenario,
    /// Joint positions, comma-separated, rad.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    q: Vec<f64>,
    /// Joint velocities, comma-separated, rad/s (default zeros).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    dq: Vec<f64>,
    /// Use the true plant (with mismatch) instead of the nominal arm.
    #[arg(long)]
    plant: bool,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

pub fn run(args: &Args) -> Result<()> {
    let config = args.scenario.load()?;
    let (q, dq, plant, as_json) = (&args.q, &args.dq, args.plant, args.json);
    let n = config.dof();
    if q.len() != n {
        bail!(
            "--q: needs {n} comma-separated values (one per joint), got {}",
            q.len()
        );
    }
    if !dq.is_empty() && dq.len() != n {
        bail!(
            "--dq: needs {n} comma-separated values (one per joint), got {}",
            dq.len()
        );
    }
    if let Some(v) = q.iter().chain(dq).find(|v| !v.is_finite()) {
        bail!("--q/--dq: values must be finite, got {v}");
    }
    let nominal = config.arm.model()?;
    let model = if plant {
        Plant::new(&nominal, &config.plant)?.arm
    } else {
        nominal
    };
    let (q, dq) = (
        vector_from_slice(q),
        if dq.is_empty() {
            ZERO_VECTOR
        } else {
            vector_from_slice(dq)
        },
    );
    let mut data = ArmData::new(&model);
    arm::kinematics(&model, &mut data, &q);
    arm::mass_matrix(&model, &mut data);
    arm::coriolis_matrix(&model, &mut data, &dq);
    arm::gravity_torque(&model, &mut data);
    let matrix =
        |m: &JointMatrix| -> Vec<Vec<f64>> { (0..n).map(|j| m[j][..n].to_vec()).collect() };
    let terms = data.terms();
    let (mass, coriolis, gravity) = (
        matrix(&terms.mass),
        matrix(&terms.coriolis),
        terms.gravity[..n].to_vec(),
    );
    if as_json {
        println!(
            "{:#}",
            json!({"q": &q[..n], "dq": &dq[..n], "M": mass, "C": coriolis, "G": gravity})
        );
    } else {
        let print_matrix = |name: &str, rows: &[Vec<f64>]| {
            println!("{name} =");
            for row in rows {
                println!(
                    "  [{}]",
                    row.iter()
                        .map(|v| format!("{v:>20.15}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                );
            }
        };
        print_matrix("M(q)", &mass);
        print_matrix("C(q, q')", &coriolis);
        println!(
            "G(q) =\n  [{}]",
            gravity
                .iter()
                .map(|v| format!("{v:>20.15}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    Ok(())
}
