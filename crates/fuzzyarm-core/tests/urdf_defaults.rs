//! The defaults argued for a URDF arm hold on any arm: on every serial arm of
//! example-robot-data 6.0.0 (`tests/fixtures/example-robot-data/`) and on arms written here
//! (a light last link, a gripper at the tip, seven joints, a 200 kg industrial arm), every
//! default controller runs without diverging and within every joint's effort limit: the
//! adaptive laws for 600 s, the others for ten periods of the reference (below).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::config::Config;
use fuzzyarm_core::control::ControllerKind;
use fuzzyarm_core::defaults::for_urdf_text;
use fuzzyarm_core::model::ArmModel;
use fuzzyarm_core::sim::{self, SimulationOptions};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// How long the adaptive laws must hold: their weights integrate what the observer cannot
/// represent, and on a UR5 the paper's law bursts after 360 s (`docs/robots.md`).
const ADAPTIVE_HORIZON: f64 = 600.0;
/// How long the laws without adaptation run: their closed loop is driven by the reference
/// alone, periodic in 2 pi s, and its fastest and slowest modes (1/400 s and 1/c = 1/100 s)
/// settle within the first; ten periods show any drift the friction's stick-slip could cause.
/// `FUZZYARM_FIXED_HORIZON=600 cargo test --release --test urdf_defaults` runs them for 600 s
/// too (14 min on two cores).
const FIXED_HORIZON: f64 = 20.0 * std::f64::consts::PI;

fn fixed_horizon() -> f64 {
    match std::env::var("FUZZYARM_FIXED_HORIZON") {
        Ok(value) => value.parse().expect("FUZZYARM_FIXED_HORIZON: seconds"),
        Err(_) => FIXED_HORIZON,
    }
}

/// The serial arms of example-robot-data 6.0.0 (its manipulators, and one arm of its
/// dual-arm robots), copied unchanged.
const ROBOTS: [&str; 23] = [
    "TwoDofs",
    "baxter",
    "borinot_flying_arm_2",
    "double_pendulum",
    "double_pendulum_continuous",
    "double_pendulum_simple",
    "finger_edu",
    "hextilt_flying_arm_5",
    "kinova",
    "panda",
    "pr2",
    "so100",
    "so101",
    "ur10_joint_limited_robot",
    "ur10_robot",
    "ur3_gripper",
    "ur3_joint_limited_robot",
    "ur3_robot",
    "ur5_gripper",
    "ur5_joint_limited_robot",
    "ur5_robot",
    "xarm7",
    "z1",
];

fn fixture(name: &str) -> String {
    let path = format!(
        "{}/tests/fixtures/example-robot-data/{name}.urdf",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// One link of a written arm: a rod of `mass` kg and `length` m along z, driven by a revolute
/// joint about `axis` with an effort limit in N m.
struct Link {
    joint: &'static str,
    axis: &'static str,
    mass: f64,
    length: f64,
    effort: f64,
}

const fn link(
    joint: &'static str,
    axis: &'static str,
    mass: f64,
    length: f64,
    effort: f64,
) -> Link {
    Link {
        joint,
        axis,
        mass,
        length,
        effort,
    }
}

/// A serial arm of rods, each link's inertia that of a rod of radius `length / 10` about its
/// centre; a `gripper` adds a prismatic finger of 50 g at the tip.
fn written_arm(name: &str, links: &[Link], gripper: bool) -> String {
    let mut text = format!("<robot name=\"{name}\">\n<link name=\"base\"/>\n");
    let mut parent = "base".to_string();
    let mut offset = 0.1;
    for (i, l) in links.iter().enumerate() {
        let child = format!("link{}", i + 1);
        let radius = l.length / 10.0;
        let axial = 0.5 * l.mass * radius * radius;
        let transverse = l.mass * (3.0 * radius * radius + l.length * l.length) / 12.0;
        text += &format!(
            "<joint name=\"{joint}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"{child}\"/>\
             <origin xyz=\"0 0 {offset}\"/><axis xyz=\"{axis}\"/>\
             <limit lower=\"-2.8\" upper=\"2.8\" effort=\"{effort}\" velocity=\"3\"/></joint>\n\
             <link name=\"{child}\"><inertial><origin xyz=\"0 0 {half}\"/><mass value=\"{mass}\"/>\
             <inertia ixx=\"{transverse}\" iyy=\"{transverse}\" izz=\"{axial}\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>\
             </inertial></link>\n",
            joint = l.joint,
            axis = l.axis,
            effort = l.effort,
            half = 0.5 * l.length,
            mass = l.mass,
        );
        parent = child;
        offset = l.length;
    }
    if gripper {
        text += &format!(
            "<joint name=\"gripper_finger_joint\" type=\"prismatic\"><parent link=\"{parent}\"/>\
             <child link=\"finger\"/><origin xyz=\"0 0 {offset}\"/><axis xyz=\"1 0 0\"/>\
             <limit lower=\"0\" upper=\"0.04\" effort=\"20\" velocity=\"0.2\"/></joint>\n\
             <link name=\"finger\"><inertial><mass value=\"0.05\"/>\
             <inertia ixx=\"1e-6\" iyy=\"1e-6\" izz=\"1e-6\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n"
        );
    }
    text + "</robot>\n"
}

/// A six-joint arm of about 30 kg and 1.3 m of reach (a UR10's proportions).
fn six_joints(last_mass: f64) -> Vec<Link> {
    vec![
        link("shoulder_pan", "0 0 1", 7.0, 0.15, 330.0),
        link("shoulder_lift", "0 1 0", 12.0, 0.6, 330.0),
        link("elbow", "0 1 0", 5.0, 0.57, 150.0),
        link("wrist_1", "0 1 0", 2.0, 0.12, 54.0),
        link("wrist_2", "0 0 1", 2.0, 0.12, 54.0),
        link("wrist_3", "0 1 0", last_mass, 0.1, 54.0),
    ]
}

fn written_arms() -> Vec<(&'static str, String)> {
    let light_tip = written_arm("light_tip", &six_joints(0.005), false);
    let gripper = written_arm("with_gripper", &six_joints(0.6), true);
    let mut seven = six_joints(0.6);
    seven.insert(3, link("forearm_roll", "0 0 1", 3.0, 0.3, 100.0));
    let seven = written_arm("seven_joints", &seven, false);
    // 200 kg over 3 m of reach; the efforts of a 200 kg-payload arm's (a KUKA KR 210's order).
    let industrial = written_arm(
        "industrial_200kg",
        &[
            link("axis_1", "0 0 1", 70.0, 0.7, 8000.0),
            link("axis_2", "0 1 0", 60.0, 1.25, 8000.0),
            link("axis_3", "0 1 0", 40.0, 1.1, 4000.0),
            link("axis_4", "0 0 1", 15.0, 0.3, 900.0),
            link("axis_5", "0 1 0", 10.0, 0.25, 900.0),
            link("axis_6", "0 0 1", 5.0, 0.15, 450.0),
        ],
        false,
    );
    vec![
        ("light_tip", light_tip),
        ("with_gripper", gripper),
        ("seven_joints", seven),
        ("industrial_200kg", industrial),
    ]
}

fn effort_limits(config: &Config) -> Vec<(String, f64)> {
    let ArmModel::Spatial(chain) = config.arm.model().expect("the defaults' arm builds") else {
        unreachable!("a URDF arm is spatial")
    };
    (chain.joints().iter())
        .map(|joint| (joint.name.clone(), joint.limits.effort))
        .collect()
}

/// Runs every (arm, default controller) pair on two threads, for [`ADAPTIVE_HORIZON`] or
/// [`FIXED_HORIZON`]; returns what went wrong, one line each.
fn failures(arms: &[(String, Config)]) -> Vec<String> {
    let jobs: Vec<(usize, ControllerKind)> = (arms.iter().enumerate())
        .flat_map(|(i, (_, config))| config.controllers.iter().map(move |&kind| (i, kind)))
        .collect();
    let next = AtomicUsize::new(0);
    let found = Mutex::new(Vec::new());
    let options = SimulationOptions {
        metrics_only: true,
        ..SimulationOptions::default()
    };
    std::thread::scope(|scope| {
        for _ in 0..2 {
            scope.spawn(|| {
                while let Some(&(arm, kind)) = jobs.get(next.fetch_add(1, Ordering::Relaxed)) {
                    let (name, config) = &arms[arm];
                    let mut config = config.clone();
                    config.simulation.horizon = match kind.has_observer() {
                        true => ADAPTIVE_HORIZON,
                        false => fixed_horizon(),
                    };
                    let mut problems = Vec::new();
                    match sim::run_with(&config, kind, options) {
                        Err(error) => problems.push(format!("does not build: {error}")),
                        Ok(run) => {
                            if let Some(divergence) = &run.divergence {
                                problems.push(format!("diverged: {divergence}"));
                            }
                            let limits = effort_limits(&config);
                            for (j, peak) in run.metrics.peak_abs_tau.iter().enumerate() {
                                let (joint, effort) = &limits[j];
                                if peak > effort {
                                    problems.push(format!(
                                        "{joint}: |tau| reached {peak:.4e} N m, over its effort limit {effort}"
                                    ));
                                }
                            }
                        }
                    }
                    let mut found = found.lock().unwrap();
                    for problem in problems {
                        found.push(format!("{name} {}: {problem}", kind.name()));
                    }
                }
            });
        }
    });
    found.into_inner().unwrap()
}

fn defaults(name: &str, text: &str) -> Config {
    match for_urdf_text(name, text) {
        Ok((config, _locked)) => config,
        Err(error) => panic!("{name}: the defaults are not a valid configuration:\n{error}"),
    }
}

#[test]
fn the_defaults_hold_on_every_arm() {
    let mut arms: Vec<(String, Config)> = ROBOTS
        .iter()
        .map(|name| (name.to_string(), defaults(name, &fixture(name))))
        .collect();
    for (name, text) in written_arms() {
        arms.push((name.to_string(), defaults(name, &text)));
    }
    for (name, config) in &arms {
        // The reference stays within the joints' ranges.
        let ArmModel::Spatial(chain) = config.arm.model().unwrap() else {
            unreachable!()
        };
        for (joint, trajectory) in chain.joints().iter().zip(config.trajectory.iter()) {
            let fuzzyarm_core::trajectory::JointTrajectory::Sine {
                amplitude, offset, ..
            } = *trajectory
            else {
                panic!("{name}: the defaults give cosines")
            };
            let (low, high) = (joint.limits.lower, joint.limits.upper);
            assert!(
                offset - amplitude >= low - 1e-12 && offset + amplitude <= high + 1e-12,
                "{name} {}: {offset} +- {amplitude} leaves [{low}, {high}]",
                joint.name
            );
        }
        assert!(
            config.controllers.contains(&ControllerKind::Pd)
                && config.controllers.contains(&ControllerKind::Smc),
            "{name}: PD and SMC are always among the defaults, got {:?}",
            config.controllers
        );
    }
    let failures = failures(&arms);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The written arms exercise what the defaults do for them: the gripper at the tip is locked;
/// the proposed law runs on each but the one whose last link weighs 5 g, where Eq. 12's gain on
/// `s` (at least 1/2) over its lightest inertia would need a step under 0.1 ms, and the
/// description says so.
#[test]
fn the_written_arms_lock_the_gripper_and_say_which_laws_they_leave_out() {
    for (name, text) in written_arms() {
        let (config, locked) = for_urdf_text(name, &text).expect("valid defaults");
        let expected: Vec<&str> = match name {
            "with_gripper" => vec!["gripper_finger_joint"],
            _ => Vec::new(),
        };
        assert_eq!(
            locked.keys().map(String::as_str).collect::<Vec<_>>(),
            expected,
            "{name}"
        );
        let light = name == "light_tip";
        assert_eq!(
            config.controllers.contains(&ControllerKind::Proposed),
            !light,
            "{name}: {:?} ({})",
            config.controllers,
            config.description
        );
        assert_eq!(
            config
                .description
                .contains("Left out: l2, proposed (Eq. 12's gain on s"),
            light,
            "{name}: {}",
            config.description
        );
    }
}
