//! `fuzzyarm dynamics`: M(q), C(q, q') and G(q) of a scenario's arm at one state.

use super::common::Scenario;
use anyhow::{Result, bail};
use fuzzyarm::linalg::{JointMatrix, JointVector, ZERO_VECTOR, vector_from_slice};
use fuzzyarm::model::Plant;
use fuzzyarm::model::arm::{self, ArmData, ArmModel};
use fuzzyarm::model::frames;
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
    /// A point on a link, in the link's frame, m (a planar arm's links: link1 ... linkN): adds
    /// its world position and its 3 x n position Jacobian J (rows x, y, z, a column per moving
    /// joint in URDF order).
    #[arg(long, value_name = "LINK:x,y,z", allow_hyphen_values = true)]
    point: Option<String>,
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
    let at = match &args.point {
        Some(point) => Some(point_jacobian(&model, &mut data, &q, point)?),
        None => None,
    };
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
    let jacobian = at.map(|at| {
        let rows: Vec<Vec<f64>> = at.rows.iter().map(|row| row[..n].to_vec()).collect();
        (at.position, rows)
    });
    if as_json {
        let mut out = json!({"q": &q[..n], "dq": &dq[..n], "M": mass, "C": coriolis, "G": gravity});
        if let Some((position, rows)) = &jacobian {
            out["position"] = json!(position);
            out["J"] = json!(rows);
        }
        println!("{out:#}");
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
        if let Some((position, rows)) = &jacobian {
            println!("point in the world = {position:?}");
            print_matrix("J (rows x, y, z)", rows);
        }
    }
    Ok(())
}

/// The point `LINK:x,y,z` at `q`: its world position and Jacobian.
fn point_jacobian(
    model: &ArmModel,
    data: &mut ArmData,
    q: &JointVector,
    point: &str,
) -> Result<frames::PointJacobian> {
    let (link, point) = parse_point(point)?;
    let Some(at) = model.body_point(&link, point) else {
        let links: Vec<String> = model.link_frames().into_iter().map(|f| f.name).collect();
        bail!(
            "--point: the arm has no link '{link}' (its links: {})",
            links.join(", ")
        );
    };
    Ok(frames::point_jacobian(model, data, q, &at))
}

/// `LINK:x,y,z` as a link's name and a point.
fn parse_point(text: &str) -> Result<(String, [f64; 3])> {
    let Some((link, numbers)) = text.rsplit_once(':') else {
        bail!(
            "--point: expected LINK:x,y,z (a link's name, then the point in its frame, m), got '{text}'"
        );
    };
    let values: Vec<f64> = numbers
        .split(',')
        .map(|v| v.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| anyhow::anyhow!("--point: x,y,z must be three numbers, got '{numbers}'"))?;
    match values.as_slice() {
        &[x, y, z] if values.iter().all(|v| v.is_finite()) => Ok((link.to_string(), [x, y, z])),
        _ => bail!("--point: x,y,z must be three finite numbers, got '{numbers}'"),
    }
}
