//! Reading URDF: what is refused, with an error naming the element, and what is folded.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::config::ArmParameters;
use fuzzyarm_core::model::ArmModel;
use std::collections::BTreeMap;

const LINK: &str = r#"<inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>"#;

/// A joint: `(name, type, parent, child, extra xml)`.
type Joint<'a> = (&'a str, &'a str, &'a str, &'a str, &'a str);

/// A robot of links `names` and `joints`.
fn robot(names: &[&str], joints: &[Joint]) -> String {
    let mut text = String::from("<robot name=\"test\">");
    for name in names {
        text += &format!("<link name=\"{name}\">{LINK}</link>");
    }
    for (name, kind, parent, child, extra) in joints {
        text += &format!(
            "<joint name=\"{name}\" type=\"{kind}\"><parent link=\"{parent}\"/><child link=\"{child}\"/>\
             <axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/>{extra}</joint>"
        );
    }
    text + "</robot>"
}

/// Revolute joints from link a to b and from b to c: the chain of [`three_links`].
const J1: Joint = ("j1", "revolute", "a", "b", "");
const J2: Joint = ("j2", "revolute", "b", "c", "");

/// A robot of links a, b and c and `joints`.
fn three_links(joints: &[Joint]) -> String {
    robot(&["a", "b", "c"], joints)
}

/// Link a with two children: b by joint `left`, c by joint `right`.
fn branching() -> String {
    three_links(&[
        ("left", "revolute", "a", "b", ""),
        ("right", "revolute", "a", "c", ""),
    ])
}

fn error_of(text: &str, locked: &[(&str, f64)]) -> String {
    let locked: BTreeMap<String, f64> = locked.iter().map(|(n, v)| (n.to_string(), *v)).collect();
    let arm = ArmParameters::urdf(text.to_string(), locked);
    arm.model()
        .expect_err("the robot must be refused")
        .to_string()
}

#[test]
fn unsupported_content_is_refused_by_name() {
    let floating = robot(&["a", "b"], &[("free", "floating", "a", "b", "")]);
    assert!(error_of(&floating, &[]).contains("joint 'free' is floating"));
    let planar = robot(&["a", "b"], &[("slide", "planar", "a", "b", "")]);
    assert!(error_of(&planar, &[]).contains("joint 'slide' is planar"));
    let mimic = three_links(&[J1, ("j2", "revolute", "b", "c", "<mimic joint=\"j1\"/>")]);
    assert!(error_of(&mimic, &[]).contains("joint 'j2' is a mimic joint"));
    let closed = three_links(&[J1, J2, ("j3", "revolute", "a", "c", "")]);
    assert!(error_of(&closed, &[]).contains("closed chains are not supported"));
    let message = error_of(&branching(), &[]);
    assert!(message.contains("link 'a' branches") && message.contains("'left'"));
    assert!(error_of("<robot", &[]).contains("not a readable URDF"));
    let fixed_only = robot(&["a", "b"], &[("weld", "fixed", "a", "b", "")]);
    assert!(error_of(&fixed_only, &[]).contains("no moving joint"));
}

#[test]
fn materials_never_make_a_robot_unreadable_and_an_empty_one_is_named() {
    // A <texture/> without a file (example-robot-data's iCub has them), a colour without its
    // rgba: the materials are left out and the chain reads as without them.
    let plain = three_links(&[J1, J2]);
    let visual = r#"<visual><geometry><box size="0.1 0.1 0.1"/></geometry><material name="skin"><texture/></material></visual>"#;
    let textured = plain
        .replacen(LINK, &format!("{LINK}{visual}"), 1)
        .replacen(
            "</robot>",
            r#"<material name="odd"><color/></material></robot>"#,
            1,
        );
    assert_ne!(textured, plain);
    let read = |text: &str| ArmParameters::urdf(text.to_string(), BTreeMap::new()).model();
    assert_eq!(read(&textured).unwrap(), read(&plain).unwrap());
    // A point mass written with rounding off the diagonal (iCub's head) is no negative inertia.
    let point_mass = r#"<inertial><mass value="1.3"/><inertia ixx="0" ixy="0" ixz="2.4e-35" iyy="0" iyz="0" izz="0"/></inertial>"#;
    assert!(read(&plain.replacen(LINK, point_mass, 1)).is_ok());
    // An empty robot (example-robot-data's ur3.urdf, a xacro file's comment) is no closed loop.
    let message = error_of("<robot name=\"ur3\"><!-- a comment --></robot>", &[]);
    assert!(message.contains("the robot has no links"), "{message}");
}

#[test]
fn locked_joints_are_checked_and_held() {
    let tree = branching();
    assert!(error_of(&tree, &[("elbow", 0.0)]).contains("no joint named 'elbow'"));
    // Locking one branch leaves a serial chain of the other.
    let arm = ArmParameters::urdf(tree, [("right".to_string(), 0.5)].into());
    assert_eq!(arm.model().unwrap().dof(), 1);
    // Eight moving joints: one too many, unless one is locked.
    let names: Vec<String> = (0..9).map(|i| format!("l{i}")).collect();
    let joints: Vec<(String, String, String)> = (0..8)
        .map(|i| (format!("j{i}"), names[i].clone(), names[i + 1].clone()))
        .collect();
    let joint_refs: Vec<Joint> = joints
        .iter()
        .map(|(j, p, c)| (j.as_str(), "revolute", p.as_str(), c.as_str(), ""))
        .collect();
    let long = robot(
        &names.iter().map(String::as_str).collect::<Vec<_>>(),
        &joint_refs,
    );
    assert!(error_of(&long, &[]).contains("more than 7 moving joints"));
    let arm = ArmParameters::urdf(long, [("j7".to_string(), 0.0)].into());
    assert_eq!(arm.model().unwrap().dof(), 7);
}

#[test]
fn a_massless_end_is_refused() {
    let text = "<robot name=\"t\"><link name=\"a\"/><link name=\"b\"/>\
        <joint name=\"spin\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/></joint></robot>";
    assert!(error_of(text, &[]).contains("joint 'spin' moves no mass"));
}

#[test]
fn the_configuration_reports_urdf_errors_at_arm_urdf() {
    let mut config = fuzzyarm_core::presets::load("paper-nominal").unwrap();
    config.arm = ArmParameters::urdf("missing.urdf".into(), BTreeMap::new());
    let errors = config.validate().unwrap_err().errors();
    let urdf = errors.iter().find(|e| e.path == "arm.urdf").unwrap();
    assert!(
        urdf.message.contains("no URDF named 'missing.urdf'"),
        "{urdf}"
    );
    // Planar links and a URDF together are refused, and so are locks on a planar arm.
    let mut both = fuzzyarm_core::presets::load("paper-nominal").unwrap();
    both.arm.urdf = Some("ur5_robot.urdf".into());
    let errors = both.validate().unwrap_err().errors();
    assert!(errors.iter().any(|e| e.path == "arm.links"));
    let mut locked = fuzzyarm_core::presets::load("paper-nominal").unwrap();
    locked.arm.locked_joints.insert("elbow".into(), 0.0);
    let errors = locked.validate().unwrap_err().errors();
    assert!(errors.iter().any(|e| e.path == "arm.locked_joints"));
}

#[test]
fn the_shipped_robots_read_with_their_limits() {
    let ur5 = ArmParameters::urdf("ur5_robot.urdf".into(), BTreeMap::new());
    let ArmModel::Spatial(chain) = ur5.model().unwrap() else {
        panic!("spatial")
    };
    assert_eq!(chain.dof(), 6);
    let efforts: Vec<f64> = chain.joints().iter().map(|j| j.limits.effort).collect();
    assert_eq!(efforts, [150.0, 150.0, 150.0, 28.0, 28.0, 28.0]);
    assert_eq!(chain.gravity().z, -9.81);
    // The Panda's fingers must be locked: a mimic joint, and two moving branches at the hand.
    let panda = ArmParameters::urdf("panda.urdf".into(), BTreeMap::new());
    assert!(
        panda
            .model()
            .unwrap_err()
            .to_string()
            .contains("locked_joints")
    );
    let locked = [
        ("panda_finger_joint1".to_string(), 0.0),
        ("panda_finger_joint2".to_string(), 0.0),
    ];
    let panda = ArmParameters::urdf("panda.urdf".into(), locked.into());
    assert_eq!(panda.model().unwrap().dof(), 7);
    // Inline text and the file name give the same arm.
    let inline = ArmParameters::urdf(
        fuzzyarm_core::robots::text("ur5_robot.urdf").unwrap(),
        BTreeMap::new(),
    );
    assert_eq!(inline.model().unwrap(), ur5.model().unwrap());
}

#[test]
fn an_imported_urdf_locks_what_it_must_and_says_so() {
    let text = fuzzyarm_core::robots::text("panda.urdf").unwrap();
    let (config, locked) = fuzzyarm_core::defaults::for_urdf_text("panda", &text).unwrap();
    let names: Vec<&str> = locked.keys().map(String::as_str).collect();
    assert_eq!(names, ["panda_finger_joint1", "panda_finger_joint2"]);
    assert_eq!(config.dof(), 7);
    assert!(fuzzyarm_core::robots::is_inline(
        config.arm.urdf.as_deref().unwrap()
    ));
    // A robot that needs nothing locked gets nothing locked.
    let text = fuzzyarm_core::robots::text("ur5_robot.urdf").unwrap();
    let (config, locked) = fuzzyarm_core::defaults::for_urdf_text("ur5", &text).unwrap();
    assert!(locked.is_empty());
    assert_eq!(config.dof(), 6);
    // The round trip of an imported configuration keeps it whole.
    assert_eq!(
        fuzzyarm_core::Config::from_json(&config.to_json()).unwrap(),
        config
    );
}

#[test]
fn a_locked_joint_without_an_axis_and_a_singular_arm_are_refused_by_name() {
    let text = three_links(&[J1, J2]).replacen("<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 0\"/>", 1);
    assert!(error_of(&text, &[("j1", 0.3)]).contains("joint 'j1' needs a non-zero <axis xyz>"));
    // The last link: a point mass on its joint's axis drives no inertia about it.
    let point = "<inertial><mass value=\"1\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial>";
    let text = format!(
        "<robot name=\"t\"><link name=\"a\">{LINK}</link><link name=\"b\">{LINK}</link><link name=\"c\">{point}</link>\
         <joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 1 0\"/></joint>\
         <joint name=\"spin\" type=\"continuous\"><parent link=\"b\"/><child link=\"c\"/><axis xyz=\"0 0 1\"/></joint></robot>"
    );
    let message = error_of(&text, &[]);
    assert!(
        message.contains("singular") && message.contains("joint 'spin'"),
        "{message}"
    );
}

#[test]
fn an_import_locks_the_smaller_branch_whatever_the_document_order() {
    // A gripper written before the arm: its two fingers branch off the hand; locking must take
    // the fingers, not the arm's joints.
    let names = ["base", "l1", "l2", "hand", "left", "right"];
    let fingers_first = robot(
        &names,
        &[
            ("finger_left", "prismatic", "hand", "left", ""),
            ("finger_right", "prismatic", "hand", "right", ""),
            ("shoulder", "revolute", "base", "l1", ""),
            ("elbow", "revolute", "l1", "l2", ""),
            ("wrist", "revolute", "l2", "hand", ""),
        ],
    );
    let locked = fuzzyarm_core::model::urdf::joints_to_lock(
        &fingers_first,
        fuzzyarm_core::model::spatial::Vec3::new(0.0, 0.0, -9.81),
    )
    .unwrap();
    // One finger locked leaves a serial chain; the other is then a gripper at its tip.
    let names: Vec<&str> = locked.keys().map(String::as_str).collect();
    assert_eq!(names, ["finger_left", "finger_right"]);
}

/// The chain `text` reads as, with nothing locked.
fn chain(text: &str) -> fuzzyarm_core::model::spatial::SpatialModel {
    match ArmParameters::urdf(text.to_string(), BTreeMap::new()).model() {
        Ok(ArmModel::Spatial(chain)) => chain,
        other => panic!("not a spatial arm: {other:?}"),
    }
}

#[test]
fn visuals_are_read_on_the_body_they_ride_with_their_colours() {
    use fuzzyarm_core::model::visual::{VisualShape, visuals};
    // b moves with j1; c is held to b by a fixed joint 0.5 m along x, turned a quarter about z.
    let text = robot(&["a", "b", "c"], &[J1, ("hold", "fixed", "b", "c", r#"<origin xyz="0.5 0 0" rpy="0 0 1.5707963267948966"/>"#)])
        .replace(
            "<link name=\"a\">",
            r#"<material name="blue"><color rgba="0 0 1 1"/></material><link name="a"><visual><geometry><box size="0.1 0.2 0.3"/></geometry><material name="blue"/></visual>"#,
        )
        .replace(
            "<link name=\"c\">",
            r#"<link name="c"><visual><origin xyz="0 0.1 0"/><geometry><cylinder radius="0.05" length="0.2"/></geometry><material name="red"><color rgba="1 0 0 0.5"/></material></visual><visual><geometry><sphere radius="-1"/></geometry></visual><visual><geometry><mesh filename="package://x/m.stl" scale="0.001 0.001 0.001"/></geometry></visual>"#,
        );
    let model = chain(&text);
    let read = visuals(&text, &model);
    assert_eq!(read.visuals.len(), 3, "{read:?}");
    let [base, cylinder, mesh] = &read.visuals[..] else {
        unreachable!()
    };
    assert_eq!((base.link.as_str(), base.body), ("a", None));
    assert_eq!(
        base.shape,
        VisualShape::Box {
            size: [0.1, 0.2, 0.3]
        }
    );
    assert_eq!(
        base.color,
        Some([0.0, 0.0, 1.0, 1.0]),
        "the robot's material by name"
    );
    assert_eq!(cylinder.body, Some(0), "c rides on j1's body");
    assert_eq!(cylinder.color, Some([1.0, 0.0, 0.0, 0.5]));
    // The visual's origin (0, 0.1, 0) in c, turned a quarter about z, lies at (-0.1, 0) from
    // c's origin, which is 0.5 m along b's x.
    let at = cylinder.placement.translation;
    assert!(
        (at - nalgebra::Vector3::new(0.4, 0.0, 0.0)).norm() < 1e-12,
        "{at}"
    );
    assert_eq!(
        mesh.shape,
        VisualShape::Mesh {
            filename: "package://x/m.stl".into(),
            scale: [0.001; 3]
        }
    );
    assert_eq!(read.skipped.len(), 1, "{:?}", read.skipped);
    assert!(read.skipped[0].contains("link 'c'") && read.skipped[0].contains("sphere"));
    assert_eq!(read.mesh_files(), ["package://x/m.stl"]);
}

#[test]
fn the_shipped_robots_name_their_visual_meshes_on_each_body() {
    use fuzzyarm_core::model::visual::visuals;
    for (name, bodies) in [("ur5_robot.urdf", 6), ("panda.urdf", 7)] {
        let text = fuzzyarm_core::robots::text(name).unwrap();
        let (config, _) = fuzzyarm_core::defaults::for_urdf_text(name, &text).unwrap();
        let ArmModel::Spatial(model) = config.arm.model().unwrap() else {
            unreachable!()
        };
        let read = visuals(&text, &model);
        assert!(read.skipped.is_empty(), "{name}: {:?}", read.skipped);
        let files = read.mesh_files();
        assert!(
            files
                .iter()
                .all(|f| f.ends_with(".dae") && f.contains("/visual/")),
            "{files:?}"
        );
        // Every moving body has a visual of its own, and the base one.
        for body in (0..bodies).map(Some).chain([None]) {
            assert!(
                read.visuals.iter().any(|v| v.body == body),
                "{name}: body {body:?}"
            );
        }
    }
}
