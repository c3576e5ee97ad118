//! The command-line front end, run as a user would.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

mod common;

use std::process::{Command, Output};

fn fuzzyarm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fuzzyarm"))
        .args(args)
        .output()
        .unwrap()
}

fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// Runs fuzzyarm and asserts that it succeeded, showing its stderr if not.
#[track_caller]
fn succeeds(args: &[&str]) -> Output {
    let out = fuzzyarm(args);
    assert!(out.status.success(), "{}", stderr(&out));
    out
}

/// Asserts that a run's stderr holds `needle`, showing it if not.
#[track_caller]
fn assert_stderr_has(out: &Output, needle: &str) {
    assert!(stderr(out).contains(needle), "{}", stderr(out));
}

/// The JSON document in a file a run wrote.
fn json_file(path: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Runs fuzzyarm with `args` and `--json` the temporary file `name`, asserts that it
/// succeeded, and returns its stdout and the document it wrote.
#[track_caller]
fn succeeds_with_json(args: Vec<&str>, name: &str) -> (String, serde_json::Value) {
    let json = temp(name);
    let mut args = args; // rebound: the path lives shorter than the words
    args.extend(["--json", arg(&json)]);
    let out = succeeds(&args);
    (stdout(&out), json_file(&json))
}

/// The JSON document a run printed.
fn stdout_json(out: &Output) -> serde_json::Value {
    serde_json::from_str(&stdout(out)).unwrap()
}

/// A path as one argument.
fn arg(path: &std::path::Path) -> &str {
    path.to_str().unwrap()
}

/// The arguments of a command line as a user types it: its words (split at spaces), each `{}`
/// standing for the next of `values`, whole (a path may hold a space).
#[track_caller]
fn line<'a>(template: &'a str, values: &[&'a str]) -> Vec<&'a str> {
    let mut values = values.iter();
    let args = words(template)
        .into_iter()
        .map(|word| match word {
            "{}" => *values.next().expect("a value for each {}"),
            word => word,
        })
        .collect();
    assert!(values.next().is_none(), "a {{}} for each value");
    args
}

/// The words of a command line, as a user types it.
fn words(line: &str) -> Vec<&str> {
    line.split_whitespace().collect()
}

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("fuzzyarm-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn compare_prints_the_table_with_the_papers_claims_and_writes_json() {
    let (text, document) =
        succeeds_with_json(words("compare --preset paper-friction"), "compare.json");
    for needle in [
        "max |e| (rad)",
        "proposed",
        "conventional",
        "0.1155",
        "verdict",
        "not held",
        "claims held",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
    assert_eq!(document["scenario"], "paper-friction");
    let runs = document["runs"].as_array().unwrap();
    let names: Vec<&str> = runs
        .iter()
        .map(|r| r["controller"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["pd", "smc", "l2", "proposed", "conventional"]);
    for run in runs {
        let metrics = &run["metrics"];
        for key in [
            "max_abs_e",
            "max_abs_de_after_settle",
            "rms_e",
            "max_abs_e_after_2s",
            "peak_abs_tau",
            "tau_pp_after_2s",
        ] {
            assert_eq!(metrics[key].as_array().unwrap().len(), 2, "{key}");
        }
        assert!(metrics["sim_seconds_per_wall_second"].as_f64().unwrap() > 0.0);
        let has_observer =
            ["proposed", "conventional"].contains(&run["controller"].as_str().unwrap());
        assert_eq!(metrics["rms_dhat_error_after_1s"].is_null(), !has_observer);
    }
    assert!(document["claims"].as_array().unwrap().len() >= 10);
}

#[test]
fn every_metric_of_the_table_is_in_compare_and_its_json_for_the_laws_that_measure_it() {
    use fuzzyarm::metrics::{METRICS, Shape};
    // Past the observer's window of 1 s, so its error is measured.
    let (text, document) = succeeds_with_json(
        words("compare --preset paper-friction --set simulation.horizon=1.5"),
        "every-metric.json",
    );
    for metric in METRICS {
        assert!(
            text.contains(&metric.row_label()),
            "no row {}",
            metric.row_label()
        );
        for run in document["runs"].as_array().unwrap() {
            let kind =
                fuzzyarm::ControllerKind::from_name(run["controller"].as_str().unwrap()).unwrap();
            let value = &run["metrics"][metric.key];
            let context = format!("{} of {kind}: {value}", metric.key);
            if !(metric.measured_by)(kind) {
                assert!(value.is_null(), "{context}");
                continue;
            }
            match metric.shape {
                Shape::PerJoint => {
                    let values = value.as_array().expect(&context);
                    assert_eq!(values.len(), 2, "{context}");
                    assert!(values.iter().all(|v| v.as_f64().is_some()), "{context}");
                }
                Shape::Scalar => assert!(value.as_f64().is_some(), "{context}"),
            }
        }
    }
}

#[test]
fn simulate_writes_csv_and_json() {
    let csv = temp("run.csv");
    let (_, document) = succeeds_with_json(
        line(
            "simulate --preset paper-nominal --controller smc --set simulation.horizon=1 --csv {}",
            &[arg(&csv)],
        ),
        "run.json",
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(&header[..7], ["t", "q1", "q2", "dq1", "dq2", "qd1", "qd2"]);
    assert!(header.contains(&"dhat2") && header.contains(&"lyapunov"));
    // Samples are taken at step starts over [0, horizon): t = 0, 1 ms, ..., 999 ms.
    assert_eq!(lines.count(), 1000);
    assert_eq!(document["runs"][0]["controller"], "smc");
}

/// The simulator's own CSV is a log: `log import` reads it with its joints, rate and span, and
/// refuses it, naming the line and column, once a position is in degrees or rows are missing.
#[test]
fn log_import_reads_the_simulators_csv_and_names_a_bad_line() {
    let csv = temp("log.csv");
    succeeds(&line(
        "simulate --preset paper-friction --controller proposed --set simulation.horizon=2 --csv {}",
        &[arg(&csv)],
    ));
    let out = succeeds(&["log", "import", arg(&csv)]);
    let said = stdout(&out);
    assert!(
        said.contains("CSV log: 2 joints (joint1, joint2), 2000 samples at 1000 Hz over 1.999 s"),
        "{said}"
    );
    let summary = stdout_json(&succeeds(&["log", "import", arg(&csv), "--json"]));
    assert_eq!(summary["samples"], 2000);
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut rows: Vec<String> = text.lines().map(str::to_string).collect();
    // Line 500 (row 498) with q1 in degrees.
    let fields: Vec<&str> = rows[499].split(',').collect();
    let degrees = [&[fields[0], "185.2"][..], &fields[2..]].concat().join(",");
    rows[499] = degrees;
    let bad = temp("log-degrees.csv");
    std::fs::write(&bad, rows.join("\n")).unwrap();
    let out = fuzzyarm(&["log", "import", arg(&bad)]);
    assert_eq!(out.status.code(), Some(2));
    assert_stderr_has(&out, "line 500: q1: 185.2 is outside [-100, 100] rad");
    // Ten rows (10 ms) missing after line 700: a gap of 11 median steps.
    let mut gapped: Vec<&str> = text.lines().collect();
    gapped.drain(700..710);
    let gap = temp("log-gap.csv");
    std::fs::write(&gap, gapped.join("\n")).unwrap();
    let out = fuzzyarm(&["log", "import", arg(&gap)]);
    assert_eq!(out.status.code(), Some(2));
    assert_stderr_has(&out, "line 701: t: a gap of 0.011 s after t = 0.698");
}

/// A CSV's column `name`, as numbers.
fn csv_column(path: &std::path::Path, name: &str) -> Vec<f64> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let index = header.iter().position(|h| *h == name).unwrap();
    lines
        .map(|l| l.split(',').nth(index).unwrap().parse().unwrap())
        .collect()
}

/// Issue 34's measure: a log recorded from `ur5` with a payload and viscous friction its preset
/// does not have, fitted, and used as the plant, gives the logged torque back within twice the
/// log's torque noise; the preset's own plant does not.
#[test]
fn a_ur5_log_fitted_and_used_as_plant_gives_its_torque_back_within_twice_its_noise() {
    let (log, fit, fitted) = (
        temp("ur5-log.csv"),
        temp("ur5-fit.json"),
        temp("ur5-plant.json"),
    );
    let noise = 0.5;
    let truth = "--set plant.payload_mass=2 --set plant.friction.viscous=2";
    succeeds(&line(
        &format!(
            "log record --preset ur5 --controller proposed {truth} --torque-noise {noise} --out {{}}"
        ),
        &[arg(&log)],
    ));
    let said = stdout(&succeeds(&line(
        "log fit {} --preset ur5 --json {} --use-as-plant {}",
        &[arg(&log), arg(&fit), arg(&fitted)],
    )));
    assert!(said.contains("joints matched by order"), "{said}");
    let out = fuzzyarm(&["log", "fit", arg(&log), "--preset", "paper-friction"]);
    assert_eq!(out.status.code(), Some(2));
    assert_stderr_has(
        &out,
        "the log has 6 joints (joint1, joint2, joint3, joint4, joint5, joint6) and the arm 2 (joint1, joint2)",
    );
    // The preset's friction: 7.5 N m Coulomb, times 0.1867 on the wrist; the viscous 2 N m
    // s/rad set above takes the same factors.
    let document = json_file(&fit);
    let joints = document["joints"].as_array().unwrap();
    assert_eq!(joints.len(), 6);
    for (j, joint) in joints.iter().enumerate() {
        let factor = if j < 3 { 1.0 } else { 0.18666666666666668 };
        let value = |key: &str| joint[key].as_f64().unwrap();
        for (key, truth) in [("coulomb", 7.5 * factor), ("viscous", 2.0 * factor)] {
            // Four standard errors: with some 200 blocks (log::fit_friction), a 1 in 15,000
            // miss. The drive's differenced velocity is half a sample late: at ur5's 1 rad/s a
            // phase of 5e-4 rad, a bias far below these errors.
            let (fitted, se) = (value(key), value(&format!("{key}_se")));
            assert!(
                (fitted - truth).abs() < 4.0 * se,
                "{j} {key}: {fitted} ± {se}"
            );
        }
        assert!(
            (value("coulomb") / (7.5 * factor) - 1.0).abs() < 0.05,
            "{joint}"
        );
    }
    let mass = document["payload"]["mass"].as_f64().unwrap();
    let mass_se = document["payload"]["mass_se"].as_f64().unwrap();
    assert!((mass - 2.0).abs() < 4.0 * mass_se, "{mass} ± {mass_se}");
    // Replayed on the fitted plant, and on the preset's own, with the same law.
    let rms_difference = |plant: &str, name: &str| -> Vec<f64> {
        let replay = temp(name);
        succeeds(&line(
            &format!("simulate {plant} --controller proposed --csv {{}}"),
            &[arg(&replay)],
        ));
        (1..=6)
            .map(|j| {
                let key = format!("tau{j}");
                let (logged, run) = (csv_column(&log, &key), csv_column(&replay, &key));
                assert_eq!(logged.len(), run.len());
                let squares: f64 = logged.iter().zip(&run).map(|(a, b)| (a - b).powi(2)).sum();
                (squares / run.len() as f64).sqrt()
            })
            .collect()
    };
    let fitted_rms = rms_difference(&format!("--config {}", arg(&fitted)), "ur5-replay.csv");
    assert!(
        fitted_rms.iter().all(|&rms| rms < 2.0 * noise),
        "{fitted_rms:?}"
    );
    // Tighter: what the plant leaves beyond the log's own noise, sqrt(rms^2 - noise^2), is a
    // fifth of the joint's Coulomb friction at most. The noise's RMS over 10,000 samples is
    // itself known to 1 / sqrt(2 n) = 0.7%, which alone can show as 0.06 N m here.
    for (j, rms) in fitted_rms.iter().enumerate() {
        let coulomb = 7.5 * if j < 3 { 1.0 } else { 0.18666666666666668 };
        let left = (rms * rms - noise * noise).max(0.0).sqrt();
        assert!(
            left < 0.2 * coulomb,
            "joint {j}: {left} N m beyond the noise"
        );
    }
    let preset_rms = rms_difference("--preset ur5", "ur5-preset.csv");
    assert!(
        preset_rms.iter().any(|&rms| rms > 2.0 * noise),
        "{preset_rms:?}"
    );
}

#[test]
fn user_errors_exit_nonzero_with_one_clear_line() {
    for (args, needle) in [
        ("compare --preset nope", "no preset named 'nope'"),
        (
            "simulate --preset paper-friction --controller mpc",
            "unknown controller 'mpc'",
        ),
        (
            "simulate --preset paper-friction --set control.l2.lambda=-0.5",
            "control.l2.lambda: must be in",
        ),
        (
            "validate /nonexistent/file.json",
            "cannot read /nonexistent/file.json",
        ),
        ("dynamics --preset paper-nominal --q 1", "--q: needs 2"),
        (
            "dynamics --preset paper-nominal --q 0,0 --point link3:0,0,0",
            "--point: the arm has no link 'link3' (its links: link1, link2)",
        ),
        (
            "dynamics --preset paper-nominal --q 0,0 --point link2:1,2",
            "--point: x,y,z must be three",
        ),
        (
            "dynamics --preset paper-nominal --q 0,0 --point link2",
            "--point: expected LINK:x,y,z",
        ),
    ] {
        let args = words(args);
        let out = fuzzyarm(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = stderr(&out);
        assert!(
            err.starts_with("error: ") && err.contains(needle),
            "{args:?}: {err}"
        );
        assert!(
            !err.contains("panicked") && !err.contains("backtrace"),
            "{err}"
        );
    }
}

#[test]
fn a_diverging_run_reports_when_and_fails() {
    let out = fuzzyarm(&words(
        "simulate --preset paper-friction --controller l2 --set simulation.control_period=1e-3",
    ));
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains("exceeds the stability limit") && err.contains("diverged at t = "),
        "{err}"
    );
}

#[test]
fn validate_reports_every_problem() {
    let file = temp("bad.json");
    let text = fuzzyarm::presets::text("paper-friction")
        .unwrap()
        .replace("\"lambda\": 0.03", "\"lambda\": -1.0")
        .replace("\"memberships\": 5", "\"memberships\": 1");
    std::fs::write(&file, text).unwrap();
    let out = fuzzyarm(&["validate", arg(&file)]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains("control.l2.lambda") && err.contains("control.observer.memberships"),
        "{err}"
    );
    succeeds(&["validate", "assets/presets/three-link.json"]);
}

#[test]
fn dynamics_prints_the_papers_matrices() {
    let out = succeeds(&words(
        "dynamics --preset paper-nominal --q 0.5,-1 --dq 0.2,0.3 --json",
    ));
    let v = stdout_json(&out);
    let m11 = v["M"][0][0].as_f64().unwrap();
    assert!(
        (m11 - (4.5 + 3.0 * (-1.0f64).cos())).abs() < 1e-12,
        "M11 = p1 + p2 + 2 p3 cos q2"
    );
    let g2 = v["G"][1].as_f64().unwrap();
    assert!((g2 - (-0.5f64).cos()).abs() < 1e-12, "G2 = g2 cos(q1 + q2)");
    assert!(v.get("J").is_none(), "no point, no Jacobian");
}

/// The tip of link 2 at q = (q1, q2): p = (l1 cos q1 + l2 cos(q1 + q2), l1 sin q1 + l2 sin(q1 +
/// q2)), and J its derivative, rows x, y, z.
#[test]
fn dynamics_gives_a_point_s_jacobian() {
    let links = fuzzyarm::presets::load("paper-nominal").unwrap().arm.links;
    let (l1, l2) = (links[0].length, links[1].length);
    let out = succeeds(&words(&format!(
        "dynamics --preset paper-nominal --q 0.5,-1 --point link2:{l2},0,0 --json"
    )));
    let v = stdout_json(&out);
    let (q1, q12) = (0.5f64, -0.5f64);
    let expected_position = [
        l1 * q1.cos() + l2 * q12.cos(),
        l1 * q1.sin() + l2 * q12.sin(),
        0.0,
    ];
    let expected_j = [
        [-l1 * q1.sin() - l2 * q12.sin(), -l2 * q12.sin()],
        [l1 * q1.cos() + l2 * q12.cos(), l2 * q12.cos()],
        [0.0, 0.0],
    ];
    for k in 0..3 {
        let p = v["position"][k].as_f64().unwrap();
        assert!((p - expected_position[k]).abs() < 1e-12, "{v}");
        for j in 0..2 {
            let got = v["J"][k][j].as_f64().unwrap();
            assert!(
                (got - expected_j[k][j]).abs() < 1e-12,
                "J[{k}][{j}] {got}: {v}"
            );
        }
    }
}

/// `simulate` adds the pushes' force to its CSV.
#[test]
fn simulate_s_csv_carries_the_push() {
    let csv = temp("push.csv");
    succeeds(&[
        "simulate",
        "--preset",
        "paper-nominal",
        "--controller",
        "l2",
        "--set",
        "simulation.horizon=0.3",
        "--set",
        r#"plant.pushes=[{"link":"link2","point":[0.5,0,0],"force":[3,-4,0],"from":0.1,"to":0.2}]"#,
        "--csv",
        arg(&csv),
    ]);
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (t, fx, fy, fz) = (
        column("t"),
        column("push_fx"),
        column("push_fy"),
        column("push_fz"),
    );
    for line in lines {
        let row: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
        let acting = (0.1..0.2).contains(&row[t]);
        let expected = if acting { [3.0, -4.0, 0.0] } else { [0.0; 3] };
        assert_eq!([row[fx], row[fy], row[fz]], expected, "t = {}", row[t]);
    }
}

/// `ur5-circle` with the proposed law: the tool's point, from the CSV's q by forward
/// kinematics, within 1 mm of the circle once the start has passed (2 s).
#[test]
fn ur5_circle_keeps_the_tool_on_its_circle() {
    use fuzzyarm::model::arm::ArmData;
    use fuzzyarm::model::frames::point_jacobian;
    use fuzzyarm::trajectory::PathShape;
    let csv = temp("circle.csv");
    let out = succeeds(&[
        "simulate",
        "--preset",
        "ur5-circle",
        "--controller",
        "proposed",
        "--csv",
        arg(&csv),
    ]);
    assert!(!stderr(&out).contains("warning (path)"), "{}", stderr(&out));
    let config = fuzzyarm::presets::load("ur5-circle").unwrap();
    let path = config.path.clone().unwrap();
    let PathShape::Circle { plane, radius, .. } = path.shape else {
        panic!("ur5-circle is a circle");
    };
    let (center, normal) = (plane.center, plane.normal);
    let model = config.arm.model().unwrap();
    let at = model.body_point(&path.link, path.point).unwrap();
    let mut data = ArmData::new(&model);
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (t, q1) = (column("t"), column("q1"));
    let mut worst: f64 = 0.0;
    let mut rows = 0;
    for line in lines {
        let row: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
        if row[t] < 2.0 {
            continue;
        }
        let q = fuzzyarm::linalg::vector_from_slice(&row[q1..q1 + 6]);
        let p = point_jacobian(&model, &mut data, &q, &at).position;
        // Distance to the circle: out of its plane, and in it from the radius.
        let offset: [f64; 3] = std::array::from_fn(|i| p[i] - center[i]);
        let n = normal.map(|x| x / normal.iter().map(|y| y * y).sum::<f64>().sqrt());
        let across: f64 = (0..3).map(|i| offset[i] * n[i]).sum();
        let in_plane: f64 = (0..3)
            .map(|i| (offset[i] - across * n[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        worst = worst.max(across.hypot(in_plane - radius));
        rows += 1;
    }
    assert!(rows > 5000, "{rows} rows after 2 s");
    // The figure docs/model.md gives (`-- --nocapture` shows it).
    eprintln!("ur5-circle, proposed: the tool at most {worst:.3e} m from its circle after 2 s");
    assert!(worst < 1e-3, "the tool strays {worst} m from the circle");
}

#[test]
fn presets_schema_and_sweep() {
    let out = fuzzyarm(&["preset", "list"]);
    let text = stdout(&out);
    for name in [
        "paper-nominal",
        "paper-friction",
        "paper-mismatch",
        "three-link",
    ] {
        assert!(text.contains(name));
    }
    let out = fuzzyarm(&["preset", "show", "paper-mismatch"]);
    assert_eq!(
        stdout(&out),
        fuzzyarm::presets::text("paper-mismatch").unwrap()
    );
    let out = fuzzyarm(&["schema"]);
    assert_eq!(stdout(&out), include_str!("../assets/config.schema.json"));

    let csv = temp("sweep.csv");
    let out = succeeds(&line(
        "sweep --preset paper-friction --controller l2 --set simulation.horizon=0.5 \
         --grid control.c=10,40 --grid simulation.control_period=1e-4,1e-3 --csv {}",
        &[arg(&csv)],
    ));
    assert!(stdout(&out).contains("4 runs of l2") && stdout(&out).contains("diverged"));
    // Piped, so no progress bar may appear.
    assert!(!stderr(&out).contains("runs,"), "{}", stderr(&out));
    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 5);
    assert!(lines[0].starts_with("control.c,simulation.control_period,diverged_at,max_abs_e_1"));
    // Ts = 1e-3 is beyond the sampled limit: those rows record a divergence time.
    assert!(
        lines
            .iter()
            .skip(1)
            .filter(|l| l.split(',').nth(2) != Some(""))
            .count()
            == 2,
        "{text}"
    );
}

#[test]
fn sweep_spreads_ranges_on_their_scale_and_draws_the_map_as_a_png() {
    let csv = temp("map.csv");
    let png = temp("map.png");
    let out = succeeds(&line(
        "sweep --preset paper-nominal --controller l2 --set simulation.horizon=0.5 \
         --grid control.c=5..80:3 --grid simulation.control_period=1e-4..4e-3:3 --csv {} --png {} \
         --metric l2_margin",
        &[arg(&csv), arg(&png)],
    ));
    assert!(stdout(&out).contains("the map of l2_margin drawn in"));
    let text = std::fs::read_to_string(&csv).unwrap();
    let labels: Vec<String> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').take(2).collect::<Vec<_>>().join(","))
        .collect();
    // c on its logarithmic default scale (5, sqrt(5 * 80), 80); the period in whole steps,
    // written to four significant digits.
    assert_eq!(labels[0], "\"5\",\"1e-4\"");
    assert_eq!(labels[3], "\"20\",\"1e-4\"");
    assert_eq!(labels[8], "\"80\",\"4e-3\"");
    assert_eq!(
        labels[1], "\"5\",\"6e-4\"",
        "sqrt(1e-4 * 4e-3) = 6.3e-4, 6 steps of 1e-4"
    );
    let picture = image::open(&png).unwrap().to_rgb8();
    assert_eq!(picture.dimensions(), (960, 760));
    let colours: std::collections::HashSet<[u8; 3]> = picture.pixels().map(|p| p.0).collect();
    assert!(colours.len() > 100, "{} colours", colours.len());
    // A control period of 4 ms is beyond the hold limit (about 0.54 ms at c = 20): those runs
    // diverge and are drawn grey.
    assert!(colours.contains(&[150, 150, 150]), "no diverged cell drawn");

    for (grids, needle) in [
        (
            "--grid control.c=5..80:3",
            "--png draws a map of two grids, 1 given",
        ),
        (
            "--grid control.c=5..80:3 --grid control.observer.beta=1..x:3",
            "--grid control.observer.beta=1..x:3",
        ),
        (
            "--grid control.c=5..80:1 --grid control.observer.beta=1..9:3",
            "cells must be in 2..=64",
        ),
    ] {
        let mut command = line(
            "sweep --preset paper-nominal --controller l2 --csv {} --png {}",
            &[arg(&csv), arg(&png)],
        );
        command.extend(words(grids));
        let out = fuzzyarm(&command);
        assert_eq!(out.status.code(), Some(2));
        assert_stderr_has(&out, needle);
    }
    let out = fuzzyarm(&line(
        "sweep --preset paper-nominal --controller l2 --grid control.c=5,10 \
         --grid control.observer.beta=1,9 --csv {} --png {} --metric nope",
        &[arg(&csv), arg(&png)],
    ));
    assert_stderr_has(&out, "--metric nope: use one of max_abs_e,");
}

#[test]
fn tune_lowers_the_cost_within_its_limits_and_its_best_config_reproduces_the_cost() {
    let (_, document) = succeeds_with_json(
        words(
            "tune --preset paper-friction --set simulation.horizon=3 --controller proposed \
             --params control.c,control.l2.lambda,control.observer.beta \
             --cost max_abs_e_after_2s --limit peak_abs_tau<=1000 --evaluations 30",
        ),
        "tune.json",
    );
    let keys: Vec<&String> = document.as_object().unwrap().keys().collect();
    assert_eq!(keys, ["at_edge", "best", "evaluations", "seconds", "start"]);
    let (start, best) = (&document["start"], &document["best"]);
    let (start_cost, best_cost) = (
        start["cost"].as_f64().unwrap(),
        best["cost"].as_f64().unwrap(),
    );
    // The first simplex already holds a vertex with beta 32 times the paper's (a quarter of
    // the log range 1..1e6); a faster observer cuts the steady error (the paper's own
    // argument for adaptation), so 30 runs must find a clearly lower cost.
    assert!(
        best_cost < 0.8 * start_cost,
        "best {best_cost:e} against start {start_cost:e}"
    );
    let evaluations = document["evaluations"].as_u64().unwrap();
    // An iteration under way may add up to one more run than the parameter count.
    assert!((2..=34).contains(&evaluations), "{evaluations} runs");
    for tau in best["metrics"]["peak_abs_tau"].as_array().unwrap() {
        assert!(tau.as_f64().unwrap() <= 1000.0, "limit broken: {tau}");
    }
    // The cost is the largest over the joints.
    assert_eq!(max_of(&best["metrics"]["max_abs_e_after_2s"]), best_cost);

    // best.config, given to simulate --config, gives the same cost to the bit.
    let again = simulated_worst(&best["config"], "proposed", "max_abs_e_after_2s", "tuned");
    assert_eq!(again.to_bits(), best_cost.to_bits());
}

#[test]
fn tune_names_the_bad_argument() {
    let json = temp("tune-bad.json");
    let base = line(
        "tune --preset paper-friction --controller proposed --json {}",
        &[arg(&json)],
    );
    for (extra, needle) in [
        (
            "--params control.c --cost max_error",
            "--cost max_error: unknown metric",
        ),
        (
            "--params control.c --cost rms_e --limit peak_abs_tau=<850",
            "--limit peak_abs_tau=<850",
        ),
        (
            "--params plant.payload_mass --cost rms_e",
            "--range plant.payload_mass",
        ),
        (
            "--params control.c --cost rms_e --range control.c=9..3",
            "low < high",
        ),
        (
            "--params control.nothing --cost rms_e --range control.nothing=1..2",
            "control.nothing",
        ),
    ] {
        let mut args = base.clone();
        args.extend(words(extra));
        let out = fuzzyarm(&args);
        assert!(!out.status.success(), "{args:?} succeeded");
        assert!(
            stderr(&out).contains(needle),
            "{args:?}: {needle:?} not in {}",
            stderr(&out)
        );
    }
    // The controller must measure the cost: PD has no observer error.
    let out = fuzzyarm(&line(
        "tune --preset paper-friction --controller pd --params control.pd.kp \
         --cost rms_dhat_error_after_1s --json {}",
        &[arg(&json)],
    ));
    assert_stderr_has(&out, "does not measure");
}

#[test]
fn figures_and_report_write_every_figure_with_its_labels_and_a_self_contained_page() {
    let dir = temp("figures");
    succeeds(&line(
        "figures --preset paper-friction --set simulation.horizon=1 --out {}",
        &[arg(&dir)],
    ));
    let names = [
        "position_error",
        "velocity_error",
        "torque",
        "disturbance",
        "l2_bound",
    ];
    for name in names {
        let picture = image::open(dir.join(format!("{name}.png")))
            .unwrap()
            .to_rgb8();
        assert_eq!(picture.dimensions(), (1100, 720), "{name}");
        let colours: std::collections::HashSet<[u8; 3]> = picture.pixels().map(|p| p.0).collect();
        assert!(colours.len() > 50, "{name}: {} colours", colours.len());
        // The conventional law, drawn last, is in every figure in its app colour.
        assert!(
            colours.contains(&fuzzyarm::control::ControllerKind::Conventional.rgb()),
            "{name}: no line in the conventional law's colour"
        );
        let svg = std::fs::read_to_string(dir.join(format!("{name}.svg"))).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
            "{name}"
        );
        assert!(
            svg.contains("paper-friction") && svg.contains("time t, s"),
            "{name}"
        );
        assert!(svg.contains("L2 + conventional fuzzy"), "{name}: no legend");
    }
    // And every plot of the table has its figure, but the scripted law's without a script.
    let scripted = |plot: &&fuzzyarm::plots::Plot| plot.runs == fuzzyarm::plots::Runs::Script;
    for plot in fuzzyarm::plots::PLOTS.iter().filter(|p| !scripted(p)) {
        assert!(
            dir.join(format!("{}.png", plot.figure)).exists(),
            "{}",
            plot.figure
        );
        assert!(
            dir.join(format!("{}.svg", plot.figure)).exists(),
            "{}",
            plot.figure
        );
    }
    let svg = |name: &str| std::fs::read_to_string(dir.join(format!("{name}.svg"))).unwrap();
    assert!(svg("position_error").contains("joint 2: e, rad"));
    assert!(svg("torque").contains("PD + gravity") && svg("torque").contains("tau, N m"));
    assert!(svg("disturbance").contains("true d"));
    assert!(svg("l2_bound").contains("J_s, L2 robust, no observer"));
    assert!(!dir.join("script_signals.png").exists());
    // With a law that returns a signal, its figure draws it by name.
    let law = temp("signals.rhai");
    std::fs::write(
        &law,
        "fn control(x) {\n  let tau = sub(x.G, add(scale(400.0, x.e), scale(40.0, x.de)));\n  \
         #{ tau: tau, signals: #{ e1: x.e[0] } }\n}\n",
    )
    .unwrap();
    let with_law = temp("figures-law");
    succeeds(&line(
        "figures --preset paper-friction --set simulation.horizon=1 --law {} --out {}",
        &[arg(&law), arg(&with_law)],
    ));
    let script = std::fs::read_to_string(with_law.join("script_signals.svg")).unwrap();
    assert!(script.contains("e1, "), "the signal's name in the legend");

    let page = temp("report.html");
    succeeds(&line(
        "report --preset paper-friction --set simulation.horizon=1 --out {}",
        &[arg(&page)],
    ));
    let text = std::fs::read_to_string(&page).unwrap();
    assert!(text.starts_with("<!DOCTYPE html>") && text.trim_end().ends_with("</html>"));
    assert_eq!(
        text.matches("<svg").count(),
        fuzzyarm::plots::PLOTS
            .iter()
            .filter(|p| !scripted(p))
            .count(),
        "every figure inline"
    );
    assert!(names.len() <= fuzzyarm::plots::PLOTS.len());
    for needle in [
        "max |e| after 2 s (rad)",
        "sliding mode",
        "L2 + adaptive fuzzy (per joint)",
        "<th>verdict</th>",
        "differs from the shipped preset",
    ] {
        assert!(text.contains(needle), "report lacks {needle:?}");
    }
    assert!(text.contains("held</td>"), "no claim verdicts");
    // Self-contained: nothing to fetch.
    for reference in ["src=\"http", "href=\"http", "<img", "<link", "<script"] {
        assert!(
            !text.contains(reference),
            "the report refers out: {reference}"
        );
    }
}

#[test]
fn lesson_lists_checks_and_prints_the_schema() {
    let out = succeeds(&["lesson", "list"]);
    let listed = stdout(&out);
    for name in fuzzyarm::lesson::names() {
        assert!(listed.contains(name), "{name} not listed");
    }
    assert!(
        listed.contains("goal: simulation.evaluation = continuous and smc.chattering_index < 1e3")
    );

    let out = fuzzyarm(&["lesson", "schema"]);
    assert_eq!(stdout(&out), include_str!("../assets/lesson.schema.json"));

    // A teacher's file: valid, then with a misspelt metric, which is named with its path.
    let shipped = include_str!("../assets/lessons/three-laws.json");
    let file = temp("lesson.json");
    std::fs::write(&file, shipped).unwrap();
    let out = succeeds(&["lesson", "check", arg(&file)]);
    assert!(stdout(&out).contains("valid, \"Three laws on one arm\", 3 steps"));
    for lang in fuzzyarm::lesson::LANGUAGES {
        let complete = format!("translated: {lang}, complete");
        assert!(stdout(&out).contains(&complete), "{}", stdout(&out));
    }
    // The same lesson in English alone is valid, and each text it lacks is named.
    let mut english: serde_json::Value = serde_json::from_str(shipped).unwrap();
    english.as_object_mut().unwrap().remove("translations");
    for step in english["steps"].as_array_mut().unwrap() {
        step.as_object_mut().unwrap().remove("translations");
    }
    std::fs::write(&file, english.to_string()).unwrap();
    let out = succeeds(&["lesson", "check", arg(&file)]);
    for lang in fuzzyarm::lesson::LANGUAGES {
        let missing = format!("missing in {lang} (");
        assert!(stdout(&out).contains(&missing), "{}", stdout(&out));
    }
    assert!(stdout(&out).contains("title, summary, steps[0].title, steps[0].text"));
    std::fs::write(&file, shipped).unwrap();
    std::fs::write(
        &file,
        shipped.replace("pd.max_abs_e_after_2s < 1e-2", "pd.max_abs_e_after < 1e-2"),
    )
    .unwrap();
    let out = fuzzyarm(&["lesson", "check", arg(&file)]);
    assert!(!out.status.success());
    assert_stderr_has(
        &out,
        "steps[1].goal.all[0]: 'pd.max_abs_e_after < 1e-2': unknown metric 'max_abs_e_after'",
    );
}

#[test]
fn a_urdf_on_the_command_line_gives_its_dynamics_runs_and_a_configuration_to_edit() {
    let ur5 = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/robots/ur5_robot.urdf");
    // dynamics --urdf: M, C, G of the moving joints in URDF order; G agrees with the preset's.
    let out = succeeds(&line(
        "dynamics --urdf {} --q 0,-1.57,1.57,0,0,0 --dq 1,0,0,0,0,0 --json",
        &[ur5],
    ));
    let v = stdout_json(&out);
    assert_eq!(v["M"].as_array().unwrap().len(), 6);
    assert_eq!(v["C"][0].as_array().unwrap().len(), 6);
    let m = |i: usize, j: usize| v["M"][i][j].as_f64().unwrap();
    assert!(
        (m(1, 2) - m(2, 1)).abs() < 1e-12 && m(0, 0) > 0.0,
        "M is symmetric"
    );
    // The shoulder pan turns about gravity: it carries no gravity torque.
    assert!(v["G"][0].as_f64().unwrap().abs() < 1e-12);
    // simulate --urdf runs with the defaults argued from the arm.
    let (_, run) = succeeds_with_json(
        line(
            "simulate --urdf {} --controller l2 --set simulation.horizon=1",
            &[ur5],
        ),
        "ur5.json",
    );
    assert_eq!(
        run["runs"][0]["metrics"]["max_abs_e"]
            .as_array()
            .unwrap()
            .len(),
        6
    );
    assert!(
        run["runs"][0]["limit_warnings"]
            .as_array()
            .unwrap()
            .is_empty()
    );
    // preset urdf prints a configuration that validates and names the file.
    let out = succeeds(&["preset", "urdf", "--urdf", ur5]);
    let config = fuzzyarm::Config::from_json(&stdout(&out));
    assert!(
        config.is_err(),
        "the file name is registered only in the process that read it"
    );
    let document = stdout_json(&out);
    assert_eq!(document["arm"]["urdf"].as_str().unwrap(), ur5);
    assert_eq!(document["control"]["l2"]["weighting"], "inertia");
    // The Panda's fingers are locked as a dropped file's would be, and named.
    let panda = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/robots/panda.urdf");
    let out = succeeds(&line(
        "simulate --urdf {} --controller pd --set simulation.horizon=0.2",
        &[panda],
    ));
    assert_stderr_has(&out, "locked panda_finger_joint1=0, panda_finger_joint2=0");
    let out = succeeds(&line(
        "compare --urdf {} --locked panda_finger_joint1=0 --locked panda_finger_joint2=0 \
         --set simulation.horizon=0.5",
        &[panda],
    ));
    assert_stderr_has(&out, "conventional: not run");
    assert!(stdout(&out).contains("proposed"));
    let out = fuzzyarm(&["dynamics", "--urdf", panda, "--locked", "elbow", "--q", "0"]);
    assert_eq!(out.status.code(), Some(2));
    assert_stderr_has(&out, "expected NAME=VALUE");
}

#[test]
fn a_configuration_naming_a_urdf_beside_it_reads_that_file() {
    let dir = temp("beside");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy(
        concat!(env!("CARGO_MANIFEST_DIR"), "/assets/robots/ur5_robot.urdf"),
        dir.join("my_arm.urdf"),
    )
    .unwrap();
    let mut config: serde_json::Value =
        serde_json::from_str(fuzzyarm::presets::text("ur5").unwrap()).unwrap();
    config["arm"]["urdf"] = "my_arm.urdf".into();
    config["simulation"]["horizon"] = 0.5.into();
    let path = dir.join("config.json");
    std::fs::write(&path, config.to_string()).unwrap();
    succeeds(&["simulate", "--config", arg(&path), "--controller", "pd"]);
    // Elsewhere the name means nothing, and the error says where such files are read.
    std::fs::remove_file(dir.join("my_arm.urdf")).unwrap();
    let out = fuzzyarm(&["simulate", "--config", arg(&path), "--controller", "pd"]);
    assert_eq!(out.status.code(), Some(2));
    assert_stderr_has(&out, "arm.urdf: no URDF named 'my_arm.urdf'");
}

/// The uncertain plants of the robust runs and tunings on paper-friction: mass and friction.
const MASS_AND_FRICTION: &str =
    "--uncertain plant.mass_scale=0.7..1.5 --uncertain plant.friction.coulomb=0..60";

/// `fuzzyarm robust` on paper-friction, 3 s, over mass and friction.
fn robust_args<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    let mut args =
        words("robust --preset paper-friction --set simulation.horizon=3 --controller l2");
    args.extend(words(MASS_AND_FRICTION));
    args.extend(words("--samples 9 --seed 1"));
    args.extend(extra);
    args
}

/// A configuration document written to the temporary file `name-config.json`.
fn config_file(config: &serde_json::Value, name: &str) -> std::path::PathBuf {
    let path = temp(&format!("{name}-config.json"));
    std::fs::write(&path, config.to_string()).unwrap();
    path
}

/// The worst joint's `metric` of `controller` on `config` (a configuration document), run by
/// `simulate`.
fn simulated_worst(config: &serde_json::Value, controller: &str, metric: &str, name: &str) -> f64 {
    let path = config_file(config, name);
    let (_, simulated) = succeeds_with_json(
        line(
            "simulate --config {} --controller {}",
            &[arg(&path), controller],
        ),
        &format!("{name}-metrics.json"),
    );
    max_of(&simulated["runs"][0]["metrics"][metric])
}

/// The report of `robust` of `controller` on `config` (a configuration document) over the
/// plants `plants` gives (`--uncertain`, `--samples`, `--seed`).
fn robust_report(
    config: &serde_json::Value,
    controller: &str,
    plants: &str,
    name: &str,
) -> serde_json::Value {
    let path = config_file(config, name);
    let mut args = line(
        "robust --config {} --controller {}",
        &[arg(&path), controller],
    );
    args.extend(words(plants));
    succeeds_with_json(args, &format!("{name}-robust.json")).1
}

/// Temporary paths for the `--partial` files of `shards` shards, `name-K.part`.
fn part_files(name: &str, shards: usize) -> Vec<String> {
    (0..shards)
        .map(|k| arg(&temp(&format!("{name}-{k}.part"))).to_string())
        .collect()
}

/// The largest of a per-joint list.
fn max_of(values: &serde_json::Value) -> f64 {
    values
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .fold(f64::MIN, f64::max)
}

#[test]
fn robust_gives_each_metric_s_spread_and_its_worst_plant_as_a_configuration_that_reproduces_it() {
    let (text, document) = succeeds_with_json(robust_args(&[]), "robust.json");
    assert!(
        text.contains("over 9 plants") && text.contains("no sample diverged"),
        "{text}"
    );
    assert_eq!(document["samples"], 9);
    assert_eq!(document["seed"], 1);
    assert_eq!(document["diverged"].as_array().unwrap().len(), 0);
    let error = &document["metrics"]["max_abs_e_after_2s"];
    let [min, p50, p95, max] = ["min", "p50", "p95", "max"].map(|k| error[k].as_f64().unwrap());
    assert!(min <= p50 && p50 <= p95 && p95 <= max, "{error}");
    // Without an observer the L2 law's steady error grows with what its model lacks, here
    // friction from 0 to 60 N m: nine plants spread it at least twofold.
    assert!(max > 2.0 * min, "{error}");
    // The worst plant for it, run alone, gives the spread's max to the bit.
    let worst = document["worst"]
        .as_array()
        .unwrap()
        .iter()
        .find(|w| w["metric"] == "max_abs_e_after_2s")
        .unwrap();
    assert_eq!(worst["value"].as_f64().unwrap().to_bits(), max.to_bits());
    assert!(worst["config"].get("uncertainty").is_none());
    let again = simulated_worst(&worst["config"], "l2", "max_abs_e_after_2s", "robust-worst");
    assert_eq!(again.to_bits(), max.to_bits());
}

#[test]
fn sharded_robust_and_sweep_runs_merge_into_the_bytes_of_the_whole_run() {
    let whole = temp("robust-whole.json");
    succeeds(&robust_args(&["--json", arg(&whole)]));
    let parts = part_files("robust", 3);
    // Run the shards in an order of their own: a merge does not depend on it.
    for k in [2, 0, 1] {
        let shard = format!("{k}/3");
        succeeds(&robust_args(&["--shard", &shard, "--partial", &parts[k]]));
    }
    let merged = temp("robust-merged.json");
    succeeds(&line(
        "merge {} {} {} --json {}",
        &[&parts[1], &parts[0], &parts[2], arg(&merged)],
    ));
    let read = |path: &std::path::Path| std::fs::read_to_string(path).unwrap();
    assert!(
        read(&merged) == read(&whole),
        "{}\n---\n{}",
        read(&merged),
        read(&whole)
    );
    // A shard missing, or one given twice, is named.
    let out = fuzzyarm(&["merge", &parts[0], &parts[1], "--json", "/dev/null"]);
    assert_stderr_has(&out, "missing shards: 2/3");
    let out = fuzzyarm(&line(
        "merge {} {} {} --json /dev/null",
        &[&parts[0], &parts[0], &parts[1]],
    ));
    assert_stderr_has(&out, "shard 0/3 is given twice");
    let not_partial = temp("not-a-partial.part");
    std::fs::write(&not_partial, "{}").unwrap();
    let out = fuzzyarm(&["merge", arg(&not_partial), "--json", "/dev/null"]);
    assert_stderr_has(&out, "not a fuzzyarm partial result");

    let sweep = |extra: &[&str]| {
        let mut args = words(
            "sweep --preset paper-nominal --controller proposed --set simulation.horizon=0.5 \
             --grid control.c=5..80:3 --grid control.observer.beta=10,1e9",
        );
        args.extend(extra);
        succeeds(&args);
    };
    let (csv, png) = (temp("sweep-whole.csv"), temp("sweep-whole.png"));
    sweep(&line(
        "--csv {} --png {} --metric rms_e",
        &[arg(&csv), arg(&png)],
    ));
    let parts = part_files("sweep", 4);
    for (k, part) in parts.iter().enumerate() {
        sweep(&["--shard", &format!("{k}/4"), "--partial", part]);
    }
    let (merged_csv, merged_png) = (temp("sweep-merged.csv"), temp("sweep-merged.png"));
    let mut args = vec!["merge"];
    args.extend(parts.iter().map(String::as_str));
    args.extend(line(
        "--csv {} --png {} --metric rms_e",
        &[arg(&merged_csv), arg(&merged_png)],
    ));
    succeeds(&args);
    let whole_csv = std::fs::read_to_string(&csv).unwrap();
    // beta = 1e9 diverges: a divergence crosses the merge too.
    assert!(
        whole_csv
            .lines()
            .skip(1)
            .any(|row| row.split(',').nth(2) != Some("")),
        "{whole_csv}"
    );
    assert!(
        read(&merged_csv) == whole_csv,
        "{}\n---\n{whole_csv}",
        read(&merged_csv)
    );
    assert_eq!(
        std::fs::read(&merged_png).unwrap(),
        std::fs::read(&png).unwrap()
    );
}

#[test]
fn robust_arguments_name_the_field_and_the_range() {
    for (uncertain, needle) in [
        (
            "plant.mass_scale=0.05..1",
            "--uncertain plant.mass_scale=0.05..1: uncertainty.parameters[0].distribution.low: must be in [0.1, 10]",
        ),
        (
            "plant.mass=1..2",
            "'plant.mass' cannot be uncertain: use one of plant.mass_scale",
        ),
        (
            "plant.mass_scale=1",
            "expected LOW..HIGH (uniform) or MEAN~SD (normal)",
        ),
        (
            "plant.external.torque=0..5",
            "needs plant.external of kind step",
        ),
    ] {
        let out = fuzzyarm(&line(
            "robust --preset paper-friction --controller l2 --uncertain {}",
            &[uncertain],
        ));
        assert_eq!(out.status.code(), Some(2), "{uncertain}");
        assert!(
            stderr(&out).contains(needle),
            "{uncertain}: {}",
            stderr(&out)
        );
    }
    let tune = |extra: &str| {
        let mut args =
            words("tune --preset paper-friction --controller l2 --cost rms_e --json /dev/null");
        args.extend(words(extra));
        stderr(&fuzzyarm(&args))
    };
    let err = tune("--params control.c --statistic p95");
    assert!(err.contains("give --uncertain PATH=LOW..HIGH too"), "{err}");
    let err = tune("--params plant.mass_scale --uncertain plant.mass_scale=1..2");
    assert!(err.contains("plant.mass_scale: is uncertain too"), "{err}");
    // The corners are the default, and are refused rather than cut when they outnumber the
    // plants; --corners (the default, still accepted) says the same.
    for corners in ["", "--corners"] {
        let err = tune(&format!(
            "--params control.c --uncertain plant.mass_scale=1..2 --samples 1 {corners}"
        ));
        assert!(
            err.contains("--samples 1: the box has 2 corners") && err.contains("--no-corners"),
            "{err}"
        );
    }
    let err = tune("--params control.c --no-corners");
    assert!(err.contains("give --uncertain PATH=LOW..HIGH too"), "{err}");
    let out = fuzzyarm(&["robust", "--preset", "paper-friction", "--controller", "l2"]);
    assert_stderr_has(&out, "nothing is uncertain");
}

#[test]
fn a_robust_tuning_s_cost_is_its_statistic_over_the_same_plants_and_is_checked_on_fresh_ones() {
    let mut args = words(
        "tune --preset paper-friction --set simulation.horizon=3 --controller l2 \
         --params control.c,control.l2.lambda --cost max_abs_e_after_2s \
         --limit peak_abs_tau<=1000",
    );
    args.extend(words(MASS_AND_FRICTION));
    // Random plants only, the ones `robust` draws (by default the four corners of the box
    // would be the four plants).
    args.extend(words(
        "--samples 4 --seed 1 --statistic max --no-corners --evaluations 12",
    ));
    let (text, document) = succeeds_with_json(args, "tune-robust.json");
    assert!(
        text.contains("max over 4 plants of max_abs_e_after_2s"),
        "{text}"
    );
    assert!(
        text.contains("checked on 16 fresh plants (seed 2)"),
        "{text}"
    );
    let robust = &document["robust"];
    assert_eq!(
        (robust["samples"].as_u64(), robust["seed"].as_u64()),
        (Some(4), Some(1))
    );
    assert_eq!(robust["fresh"]["samples"], 16);
    assert_eq!(robust["fresh"]["seed"], 2);
    let best = &document["best"];
    assert_eq!(best["robust"]["samples"], 4);
    // Common random numbers: `robust` on the best configuration's same four plants gives the
    // tuner's cost as the largest of their costs, to the bit.
    let plants = format!("{MASS_AND_FRICTION} --samples 4 --seed 1");
    let checked = robust_report(&best["config"], "l2", &plants, "tune-robust-best");
    let worst_cost = checked["metrics"]["max_abs_e_after_2s"]["max"]
        .as_f64()
        .unwrap();
    assert_eq!(
        worst_cost.to_bits(),
        best["cost"].as_f64().unwrap().to_bits()
    );
    // The limit held on every plant it was tuned on.
    assert!(checked["metrics"]["peak_abs_tau"]["max"].as_f64().unwrap() <= 1000.0);
    assert!(best["feasible"].as_bool().unwrap());
}

/// `fuzzyarm tune` of PD's Kp on paper-nominal with the reference at rest at the initial
/// state, q = (0, 0) (the arm horizontal, where `fuzzyarm dynamics` gives G = (3.5, 1) N m),
/// for 2 s, over uncertain mass scales: the start's gains alone (`--evaluations 1`). PD with
/// gravity compensation applies G0(q); on the nominal plant G = G0 and the arm stays, e = 0.
/// On a plant of mass scale s, gravity is s G0: the arm sags towards Kp e = (1 - s) G0 (Kp =
/// 100 N m/rad), so |e| grows with |s - 1|, about 0.035 |s - 1| rad on joint 1. Its stdout
/// and the document it writes to the temporary file `name`.
fn tune_at_rest(name: &str, extra: &str) -> (String, serde_json::Value) {
    let mut args = line(
        "tune --preset paper-nominal --set {} --set simulation.horizon=2 --controller pd \
         --params control.pd.kp --evaluations 1",
        &[
            r#"trajectory=[{"kind":"sine","amplitude":0,"angular_frequency":1},{"kind":"sine","amplitude":0,"angular_frequency":1}]"#,
        ],
    );
    args.extend(words(extra));
    succeeds_with_json(args, name)
}

#[test]
fn a_robust_tuning_puts_the_box_s_corners_among_its_plants_unless_told_not_to() {
    let run = |name: &str, extra: &str| {
        tune_at_rest(
            name,
            &format!("--cost max_abs_e --uncertain plant.mass_scale=0.9..1.1 --samples 2 {extra}"),
        )
    };
    // By default the two plants are the box's two corners, mass scales 0.9 and 1.1: the cost,
    // the worst plant's max |e|, is the larger of the two simulated alone, to the bit.
    let (text, document) = run("tune-corners.json", "");
    let first = text.lines().next().unwrap();
    // No limit, and PD with gravity compensation is stable on both: the fresh check holds.
    assert!(
        first.starts_with("PD + gravity on paper-nominal: max over 2 plants (the box's 2 corners among them) of max_abs_e"),
        "{text}"
    );
    let robust = &document["robust"];
    assert_eq!(
        (&robust["corners"], &robust["corner_plants"]),
        (&true.into(), &2.into())
    );
    let mut config = document["best"]["config"].clone();
    let corner_costs: Vec<f64> = ["0.9", "1.1"]
        .iter()
        .map(|scale| {
            config["plant"]["mass_scale"] = serde_json::from_str(scale).unwrap();
            simulated_worst(&config, "pd", "max_abs_e", "tune-corner")
        })
        .collect();
    let cost = document["best"]["cost"].as_f64().unwrap();
    assert_eq!(
        cost.to_bits(),
        corner_costs[0].max(corner_costs[1]).to_bits()
    );
    // --corners, the default, is still accepted and changes nothing.
    let (_, explicit) = run("tune-corners-explicit.json", "--corners");
    assert_eq!(explicit["best"]["cost"], document["best"]["cost"]);
    assert_eq!(explicit["robust"]["corner_plants"], 2);

    // --no-corners: two random plants, those `robust` draws for the same seed (0).
    let (text, document) = run("tune-no-corners.json", "--no-corners");
    assert!(
        text.lines()
            .next()
            .unwrap()
            .contains("max over 2 plants of max_abs_e"),
        "{text}"
    );
    assert!(!text.contains("corners"), "{text}");
    let robust = &document["robust"];
    assert_eq!(
        (&robust["corners"], &robust["corner_plants"]),
        (&false.into(), &0.into())
    );
    let checked = robust_report(
        &document["best"]["config"],
        "pd",
        "--uncertain plant.mass_scale=0.9..1.1 --samples 2 --seed 0",
        "tune-no-corners",
    );
    let random_cost = document["best"]["cost"].as_f64().unwrap();
    assert_eq!(
        random_cost.to_bits(),
        checked["metrics"]["max_abs_e"]["max"]
            .as_f64()
            .unwrap()
            .to_bits()
    );
    // Random plants lie inside the box, where |s - 1| < 0.1: each sags less than a corner.
    assert!(
        random_cost < cost,
        "{random_cost:e} against the corners' {cost:e}"
    );
}

#[test]
fn a_fresh_check_that_fails_says_so_on_the_first_line() {
    // One plant, the box's one "corner": with no uniform field, the normal mass scale at its
    // mean, 1, the nominal plant, where the arm stays at rest (e = 0 to rounding) and |e| <=
    // 1e-6 rad holds. The fresh check's four plants draw s from N(1, 0.2): each sags about
    // 0.035 |s - 1| rad, beyond 1e-6 unless |s - 1| < 3e-5 (probability about 1e-4 a plant), so
    // the limit breaks on the fresh plants.
    let (text, document) = tune_at_rest(
        "tune-fresh-fails.json",
        "--cost peak_abs_tau --limit max_abs_e<=1e-6 --uncertain plant.mass_scale=1~0.2 --samples 1",
    );
    let first = text.lines().next().unwrap();
    assert!(
        first.starts_with("the fresh check failed: on 4 fresh plants (seed 1) the best is infeasible, breaking max_abs_e<=0.000001"),
        "{text}"
    );
    // It held on the plant it was tuned on, and not on the fresh ones.
    assert_eq!(document["robust"]["corner_plants"], 1);
    assert_eq!(document["best"]["feasible"], true);
    assert_eq!(document["robust"]["fresh"]["best"]["feasible"], false);
}

/// The entries of a zip, in order, with their bytes.
fn zip_entries(path: &std::path::Path) -> Vec<(String, Vec<u8>)> {
    use std::io::Read;
    let mut archive = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    (0..archive.len())
        .map(|k| {
            let mut entry = archive.by_index(k).unwrap();
            let mut data = Vec::new();
            entry.read_to_end(&mut data).unwrap();
            (entry.name().unwrap().to_string(), data)
        })
        .collect()
}

#[test]
fn scorm_writes_a_scorm_1_2_package_of_the_page_and_the_lesson() {
    // A stand-in web build: what `trunk build` writes, a page and its files in folders.
    let web = temp("scorm-web");
    std::fs::create_dir_all(web.join("assets")).unwrap();
    std::fs::write(
        web.join("index.html"),
        "<!doctype html><title>fuzzyarm</title>",
    )
    .unwrap();
    std::fs::write(web.join("fuzzyarm_bg.wasm"), [0u8, 97, 115, 109]).unwrap();
    std::fs::write(web.join("assets/icon.png"), [137u8, 80, 78, 71]).unwrap();
    // The shipped lessons the build serves, beside which a teacher's travels.
    std::fs::create_dir_all(web.join("lessons")).unwrap();
    std::fs::write(web.join("lessons/l2-bound.json"), "{}").unwrap();
    let zip = temp("l2-bound.zip");
    let args = |lesson: &str, zip: &std::path::Path| -> Vec<String> {
        let args = line(
            "scorm --lesson {} --out {} --web {}",
            &[lesson, arg(zip), arg(&web)],
        );
        args.into_iter().map(String::from).collect()
    };
    let run = |args: Vec<String>| fuzzyarm(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let out = run(args("l2-bound", &zip));
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        stdout(&out).contains("a SCORM 1.2 package of"),
        "{}",
        stdout(&out)
    );
    let entries = zip_entries(&zip);
    let names: Vec<&str> = entries.iter().map(|(name, _)| name.as_str()).collect();
    assert_eq!(
        names,
        [
            "imsmanifest.xml",
            "assets/icon.png",
            "fuzzyarm_bg.wasm",
            "index.html",
            "launcher.html",
            "lessons/l2-bound.json"
        ]
    );
    assert_eq!(
        entries[2].1,
        [0u8, 97, 115, 109],
        "the build's bytes, unchanged"
    );
    let manifest = String::from_utf8(entries[0].1.clone()).unwrap();
    for needle in [
        "<schemaversion>1.2</schemaversion>",
        r#"adlcp:scormtype="sco" href="launcher.html""#,
        "<title>lambda and the L2 bound</title>",
    ] {
        assert!(manifest.contains(needle), "{needle} in\n{manifest}");
    }
    // Every file listed, and nothing listed that the zip lacks.
    for name in &names[1..] {
        assert!(
            manifest.contains(&format!("<file href=\"{name}\"/>")),
            "{name}"
        );
    }
    assert_eq!(manifest.matches("<file href=").count(), names.len() - 1);
    assert!(
        !manifest.contains("masteryscore"),
        "a mastery score fails a partial score"
    );
    // The launcher opens the lesson and passes once each step with a goal is met.
    let lesson = fuzzyarm::lesson::load("l2-bound").unwrap();
    let goals: Vec<usize> = (1..=lesson.steps.len())
        .filter(|&k| lesson.steps[k - 1].goal.is_some())
        .collect();
    let launcher = String::from_utf8(entries[4].1.clone()).unwrap();
    assert!(launcher.contains(r#""name":"l2-bound""#));
    assert!(launcher.contains(r#""fragment":"index.html#lesson=l2-bound&step=1""#));
    assert!(launcher.contains(&format!(
        "\"goals\":{}",
        serde_json::to_string(&goals).unwrap()
    )));
    // The same build packs to the same bytes.
    let again = temp("l2-bound-again.zip");
    assert!(run(args("l2-bound", &again)).status.success());
    assert_eq!(std::fs::read(&zip).unwrap(), std::fs::read(&again).unwrap());

    // A teacher's own lesson travels in the package and opens from it.
    let own = temp("my-lesson.json");
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/lessons/l2-bound.json"
    ))
    .unwrap()
    .replace("lambda and the L2 bound", "My <own> lesson");
    std::fs::write(&own, &text).unwrap();
    let own_zip = temp("my-lesson.zip");
    let out = run(args(arg(&own), &own_zip));
    assert!(out.status.success(), "{}", stderr(&out));
    let entries = zip_entries(&own_zip);
    let carried = entries
        .iter()
        .find(|(name, _)| name == "scorm/lesson.json")
        .unwrap();
    assert_eq!(carried.1, text.as_bytes());
    let manifest = String::from_utf8(entries[0].1.clone()).unwrap();
    assert!(
        manifest.contains("<title>My &lt;own&gt; lesson</title>"),
        "{manifest}"
    );
    let launcher = &entries
        .iter()
        .find(|(name, _)| name == "launcher.html")
        .unwrap()
        .1;
    let launcher = String::from_utf8_lossy(launcher);
    assert!(launcher.contains("index.html#lesson-url=scorm/lesson.json&step=1"));
    assert!(
        launcher.contains(r#""name":"lesson""#),
        "the app's name of it"
    );
    assert!(
        launcher.contains(r#"My \u003cown> lesson"#),
        "no text closes the script"
    );

    // Refused by name: an unknown lesson, a folder with no build.
    let out = run(args("no-such-lesson", &temp("x.zip")));
    assert!(!out.status.success());
    assert_stderr_has(&out, "--lesson no-such-lesson: no shipped lesson");
    let mut no_build = args("l2-bound", &temp("y.zip"));
    *no_build.last_mut().unwrap() = arg(&temp("empty-web")).to_string();
    let out = run(no_build);
    assert!(!out.status.success());
    assert_stderr_has(&out, "no index.html there");
}

#[test]
fn video_records_a_run_as_a_gif_of_seconds_times_fps_frames_that_move() {
    let gif = temp("run.gif");
    let out = fuzzyarm(&line(
        "video --preset paper-friction --views arm,error --seconds 0.4 --fps 10 --size 480x270 \
         --from 0.5 --out {}",
        &[arg(&gif)],
    ));
    if !out.status.success() && stderr(&out).contains("no wgpu adapter") {
        // CI installs lavapipe (scripts/ensure-tools.sh): there a missing adapter is a failure.
        assert!(std::env::var_os("CI").is_none(), "{}", stderr(&out));
        eprintln!("skipped: {}", stderr(&out));
        return;
    }
    assert!(out.status.success(), "{}", stderr(&out));
    // 0.4 s at 10 frames/s from t = 0.5 s: frames at 0.5, 0.6, 0.7 and 0.8 s.
    assert!(
        stdout(&out).contains("4 frames, t = 0.50 to 0.80 s"),
        "{}",
        stdout(&out)
    );
    let frames = common::gif_frames(&std::fs::read(&gif).unwrap());
    assert_eq!(frames.len(), 4);
    for (picture, delay) in &frames {
        assert_eq!(*delay, 100, "a frame lasts 1 / fps");
        // The views under the embedded page's bar, at the size asked for.
        assert_eq!((picture.width(), picture.height()), (480, 270));
    }
    // The arm moves and the error's trace grows from frame to frame.
    for pair in frames.windows(2) {
        let changed = pair[0]
            .0
            .pixels()
            .zip(pair[1].0.pixels())
            .filter(|(a, b)| a != b)
            .count();
        assert!(changed > 200, "{changed} pixels changed between two frames");
    }

    // Bad input is refused by name, and nothing is written.
    for (bad, refusal) in [
        (["--fps", "30"], "fps must be one of 5, 10, 20, 25, 50"),
        (["--views", "arm,torq"], "unknown view 'torq'"),
        (["--views", "metrics"], "neither the arm view nor a plot"),
        (["--size", "20x20"], "each 64 to 4096"),
    ] {
        let mut args = vec!["video", "--preset", "paper-friction", "--out", "x.gif"];
        args.extend(bad);
        let out = fuzzyarm(&args);
        assert!(!out.status.success());
        assert_stderr_has(&out, refusal);
    }
    assert!(!std::path::Path::new("x.gif").exists());
}
