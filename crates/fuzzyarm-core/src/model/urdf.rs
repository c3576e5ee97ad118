//! A URDF robot as a [`SpatialModel`], read with the `urdf-rs` crate.
//!
//! The robot must be a tree whose moving joints form one serial chain: fixed joints, locked
//! joints and branches without moving joints (a tool frame, a hand with locked fingers) are
//! folded into the body they hang from. The base and whatever is fixed to it do not move and
//! are left out. Meshes are ignored: a view draws capsules between the joints' origins.
//! Anything else is refused with an error that names the element: floating, planar or
//! spherical joints, mimic joints, closed chains, branches of moving joints.

use crate::linalg::MAX_JOINTS;
use crate::model::spatial::{
    self, BodyInertia, JointKind, JointLimits, LinkFrame, Mat3, Placement, SpatialJoint,
    SpatialModel, Vec3,
};
use std::collections::{BTreeMap, HashMap};
use std::sync::Mutex;

/// Why a URDF could not be read: what and where, in the robot's own names.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct UrdfError {
    pub message: String,
    pub kind: UrdfErrorKind,
    /// For the kinds that locking cures: the joints whose locking would, best first.
    pub lock: Vec<String>,
}

/// What kind of problem: the last three go away by locking joints.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UrdfErrorKind {
    Unsupported,
    MimicJoint,
    TooManyJoints,
    Branches,
}

fn fail<T>(message: impl Into<String>) -> Result<T, UrdfError> {
    fail_as(UrdfErrorKind::Unsupported, message)
}

fn fail_as<T>(kind: UrdfErrorKind, message: impl Into<String>) -> Result<T, UrdfError> {
    fail_locking(kind, message, Vec::new())
}

fn fail_locking<T>(
    kind: UrdfErrorKind,
    message: impl Into<String>,
    lock: Vec<String>,
) -> Result<T, UrdfError> {
    Err(UrdfError {
        message: message.into(),
        kind,
        lock,
    })
}

/// More links than any arm has: a document this deep is refused before it is walked.
const MAX_LINKS: usize = 1000;

/// How to read a robot: which joints to hold, and gravity.
#[derive(Debug, Clone, PartialEq)]
pub struct UrdfOptions<'a> {
    /// Joint name and the value it is held at (rad or m).
    pub locked_joints: &'a BTreeMap<String, f64>,
    /// Gravity's acceleration in the world frame, m/s^2.
    pub gravity: Vec3,
}

/// Reads `text` (a URDF document) into a serial chain.
pub fn read(text: &str, options: &UrdfOptions<'_>) -> Result<SpatialModel, UrdfError> {
    let robot = parse(text)?;
    Chain::new(&robot, options)?.build(&robot, options)
}

/// The document as urdf-rs reads it. Materials are for drawing: where urdf-rs cannot read one
/// (a `<texture/>` without a file, as example-robot-data's iCub has), they are left out, never
/// fatal. An empty robot is named as such.
pub(crate) fn parse(text: &str) -> Result<urdf_rs::Robot, UrdfError> {
    let unreadable = |error: urdf_rs::UrdfError| UrdfError {
        message: format!("not a readable URDF: {error}"),
        kind: UrdfErrorKind::Unsupported,
        lock: Vec::new(),
    };
    let robot = match urdf_rs::read_from_string(text) {
        Ok(robot) => robot,
        Err(error) => match without_elements(text, b"material") {
            Some(plain) => urdf_rs::read_from_string(&plain).map_err(|_| unreadable(error))?,
            None => return Err(unreadable(error)),
        },
    };
    if robot.links.is_empty() {
        return Err(UrdfError {
            message: "the robot has no links (an empty <robot>: a xacro file's output without \
                      its macros expanded?)"
                .into(),
            kind: UrdfErrorKind::Unsupported,
            lock: Vec::new(),
        });
    }
    Ok(robot)
}

/// `text` without its `name` elements (and what they hold), or None where it has none or is
/// not well-formed XML.
fn without_elements(text: &str, name: &[u8]) -> Option<String> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(text);
    let mut cuts = Vec::new();
    loop {
        let start = reader.buffer_position() as usize;
        match reader.read_event().ok()? {
            Event::Empty(element) if element.local_name().as_ref() == name => {
                cuts.push(start..reader.buffer_position() as usize);
            }
            Event::Start(element) if element.local_name().as_ref() == name => {
                reader.read_to_end(element.name()).ok()?;
                cuts.push(start..reader.buffer_position() as usize);
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if cuts.is_empty() {
        return None;
    }
    let mut kept = String::with_capacity(text.len());
    let mut from = 0;
    for cut in cuts {
        kept.push_str(text.get(from..cut.start)?);
        from = cut.end;
    }
    kept.push_str(text.get(from..)?);
    Some(kept)
}

/// [`read`], remembering the last few robots read: a configuration is validated and built
/// many times (each run, each sweep cell), its URDF parsed once.
pub fn read_cached(text: &str, options: &UrdfOptions<'_>) -> Result<SpatialModel, UrdfError> {
    type Entry = (
        String,
        BTreeMap<String, f64>,
        [u64; 3],
        Result<SpatialModel, UrdfError>,
    );
    static CACHE: Mutex<Vec<Entry>> = Mutex::new(Vec::new());
    const KEPT: usize = 8;
    let gravity = options.gravity.map(f64::to_bits);
    let gravity = [gravity.x, gravity.y, gravity.z];
    let same =
        |entry: &Entry| entry.2 == gravity && entry.1 == *options.locked_joints && entry.0 == text;
    if let Ok(cache) = CACHE.lock()
        && let Some(entry) = cache.iter().find(|e| same(e))
    {
        return entry.3.clone();
    }
    let result = read(text, options);
    if let Ok(mut cache) = CACHE.lock() {
        if cache.len() == KEPT {
            cache.drain(..1);
        }
        cache.push((
            text.to_string(),
            options.locked_joints.clone(),
            gravity,
            result.clone(),
        ));
    }
    result
}

/// The robot's tree, indexed.
struct Chain<'a> {
    links: HashMap<&'a str, &'a urdf_rs::Link>,
    /// Child joints of each link, in document order.
    children: HashMap<&'a str, Vec<&'a urdf_rs::Joint>>,
    root: &'a str,
}

impl<'a> Chain<'a> {
    fn new(robot: &'a urdf_rs::Robot, options: &UrdfOptions<'_>) -> Result<Self, UrdfError> {
        if robot.links.len() > MAX_LINKS {
            return fail(format!(
                "the robot has {} links; at most {MAX_LINKS} are read",
                robot.links.len()
            ));
        }
        let links: HashMap<&str, &urdf_rs::Link> =
            robot.links.iter().map(|l| (l.name.as_str(), l)).collect();
        let mut children: HashMap<&str, Vec<&urdf_rs::Joint>> = HashMap::new();
        let mut parent_of: HashMap<&str, &str> = HashMap::new();
        for joint in &robot.joints {
            let name = &joint.name;
            for end in [&joint.parent.link, &joint.child.link] {
                if !links.contains_key(end.as_str()) {
                    return fail(format!(
                        "joint '{name}' names a link '{end}' the robot lacks"
                    ));
                }
            }
            if let Some(first) = parent_of.insert(&joint.child.link, name) {
                return fail(format!(
                    "link '{}' is the child of joints '{first}' and '{name}': closed chains are not supported",
                    joint.child.link
                ));
            }
            if joint.mimic.is_some()
                && joint.joint_type != urdf_rs::JointType::Fixed
                && !options.locked_joints.contains_key(name)
            {
                return fail_as(
                    UrdfErrorKind::MimicJoint,
                    format!(
                        "joint '{name}' is a mimic joint: not supported (lock it: locked_joints in a configuration, --locked NAME=VALUE on the command line)"
                    ),
                );
            }
            let unsupported = match joint.joint_type {
                urdf_rs::JointType::Floating => Some("floating"),
                urdf_rs::JointType::Planar => Some("planar"),
                urdf_rs::JointType::Spherical => Some("spherical"),
                _ => None,
            };
            if let Some(kind) = unsupported {
                return fail(format!(
                    "joint '{name}' is {kind}: only revolute, continuous, prismatic and fixed joints are supported"
                ));
            }
            children.entry(&joint.parent.link).or_default().push(joint);
        }
        for (name, value) in options.locked_joints {
            match robot.joints.iter().find(|j| &j.name == name) {
                None => {
                    return fail(format!(
                        "locked_joints: the robot has no joint named '{name}'"
                    ));
                }
                Some(j) if j.joint_type == urdf_rs::JointType::Fixed => {
                    return fail(format!("locked_joints: joint '{name}' is fixed already"));
                }
                Some(j) if Vec3::from(j.axis.xyz.0).norm() < 1e-12 || !value.is_finite() => {
                    return fail(format!(
                        "locked_joints: joint '{name}' needs a non-zero <axis xyz> and a finite value to be held at"
                    ));
                }
                Some(_) => {}
            }
        }
        let roots: Vec<&str> = robot
            .links
            .iter()
            .map(|l| l.name.as_str())
            .filter(|l| !parent_of.contains_key(l))
            .collect();
        let root = match roots.as_slice() {
            [root] => *root,
            [] => return fail("every link has a parent joint: the robot is a closed loop"),
            many => {
                return fail(format!(
                    "the robot has {} root links ({}); a robot is one tree",
                    many.len(),
                    many.join(", ")
                ));
            }
        };
        Ok(Self {
            links,
            children,
            root,
        })
    }

    fn is_moving(joint: &urdf_rs::Joint, options: &UrdfOptions<'_>) -> bool {
        use urdf_rs::JointType::*;
        matches!(joint.joint_type, Revolute | Continuous | Prismatic)
            && !options.locked_joints.contains_key(&joint.name)
    }

    /// Whether a moving joint hangs below `link`.
    fn moves_below(&self, link: &str, options: &UrdfOptions<'_>) -> bool {
        self.children.get(link).is_some_and(|joints| {
            joints
                .iter()
                .any(|j| Self::is_moving(j, options) || self.moves_below(&j.child.link, options))
        })
    }

    /// The moving joints from `joint` down, itself first if it moves.
    fn moving_joints_from(&self, joint: &urdf_rs::Joint, options: &UrdfOptions<'_>) -> Vec<String> {
        let mut out = Vec::new();
        let mut stack = vec![joint];
        while let Some(j) = stack.pop() {
            if Self::is_moving(j, options) {
                out.push(j.name.clone());
            }
            if let Some(children) = self.children.get(j.child.link.as_str()) {
                stack.extend(children.iter().copied());
            }
        }
        out
    }

    /// A fixed or locked joint's placement, its parent's frame to its child's.
    fn held_placement(joint: &urdf_rs::Joint, options: &UrdfOptions<'_>) -> Placement {
        let origin = Placement::from_xyz_rpy(joint.origin.xyz.0, joint.origin.rpy.0);
        let Some(&value) = options.locked_joints.get(&joint.name) else {
            return origin;
        };
        let axis = Vec3::from(joint.axis.xyz.0);
        let axis = if axis.norm() > 0.0 {
            axis.normalize()
        } else {
            axis
        };
        let motion = match joint.joint_type {
            urdf_rs::JointType::Prismatic => Placement {
                rotation: Mat3::identity(),
                translation: axis * value,
            },
            _ => Placement {
                rotation: *nalgebra::Rotation3::from_axis_angle(
                    &nalgebra::Unit::new_normalize(axis),
                    value,
                )
                .matrix(),
                translation: Vec3::zeros(),
            },
        };
        origin.compose(&motion)
    }

    /// The link's inertia in its own frame.
    fn link_inertia(link: &urdf_rs::Link) -> Result<BodyInertia, UrdfError> {
        let inertial = &link.inertial;
        let i = &inertial.inertia;
        let tensor = Mat3::new(
            i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
        );
        let mass = inertial.mass.value;
        let name = &link.name;
        if !mass.is_finite() || mass < 0.0 {
            return fail(format!(
                "link '{name}': <mass value> must be >= 0, got {mass}"
            ));
        }
        if tensor.iter().any(|v| !v.is_finite()) {
            return fail(format!("link '{name}': <inertia> must be finite"));
        }
        let smallest = tensor.symmetric_eigenvalues().min();
        // Rounding allowed, relative to the tensor; a tensor below 1e-12 kg m^2 altogether (a
        // gram 30 um from its axis) is a point mass written with rounding, as iCub's head has
        // (2.4e-35 off the diagonal).
        let norm = tensor.norm();
        if norm >= 1e-12 && smallest < -1e-12 * norm {
            return fail(format!(
                "link '{name}': <inertia> must be positive semi-definite (smallest eigenvalue {smallest:.3e})"
            ));
        }
        let frame = Placement::from_xyz_rpy(inertial.origin.xyz.0, inertial.origin.rpy.0);
        Ok(BodyInertia {
            mass,
            com: Vec3::zeros(),
            inertia: tensor,
        }
        .placed(&frame))
    }

    /// Folds `link` and every link held to it by fixed or locked joints, up to the next moving
    /// joint, into one body in `link`'s frame; returns the body and the frame farthest from the
    /// link's origin among the branches that end there (the tip, when this is the last body).
    fn fold(
        &self,
        link: &str,
        options: &UrdfOptions<'_>,
    ) -> Result<(BodyInertia, Placement), UrdfError> {
        let mut body = match self.links.get(link) {
            Some(l) => Self::link_inertia(l)?,
            None => BodyInertia::ZERO,
        };
        let mut tip = Placement::IDENTITY;
        for joint in self.children.get(link).map(Vec::as_slice).unwrap_or(&[]) {
            if Self::is_moving(joint, options) {
                continue;
            }
            // A held link on the way to the next moving joint still moves with this body.
            let placement = Self::held_placement(joint, options);
            let (child, child_tip) = self.fold(&joint.child.link, options)?;
            body = body.plus(&child.placed(&placement));
            let candidate = placement.compose(&child_tip);
            let leads_on = self.moves_below(&joint.child.link, options);
            if !leads_on && candidate.translation.norm() > tip.translation.norm() {
                tip = candidate;
            }
        }
        Ok((body, tip))
    }

    /// From `link`, the way to the next moving joint: the placement of the fixed path and the
    /// joint, or None at the chain's end.
    fn next_moving(
        &self,
        link: &str,
        options: &UrdfOptions<'_>,
    ) -> Result<Option<(Placement, &'a urdf_rs::Joint)>, UrdfError> {
        let branches: Vec<&urdf_rs::Joint> = self
            .children
            .get(link)
            .map(Vec::as_slice)
            .unwrap_or(&[])
            .iter()
            .copied()
            .filter(|j| Self::is_moving(j, options) || self.moves_below(&j.child.link, options))
            .collect();
        match branches.as_slice() {
            [] => Ok(None),
            [joint] if Self::is_moving(joint, options) => Ok(Some((Placement::IDENTITY, joint))),
            [joint] => {
                let held = Self::held_placement(joint, options);
                Ok(self
                    .next_moving(&joint.child.link, options)?
                    .map(|(rest, next)| (held.compose(&rest), next)))
            }
            [first, second, ..] => {
                // Lock the smaller branch first (a gripper's fingers, not the arm).
                let mut moving: Vec<Vec<String>> = branches
                    .iter()
                    .map(|j| self.moving_joints_from(j, options))
                    .collect();
                moving.sort_by_key(Vec::len);
                fail_locking(
                    UrdfErrorKind::Branches,
                    format!(
                        "link '{link}' branches into moving parts (through joints '{}' and '{}'): only serial chains are supported; lock one branch (locked_joints, or --locked NAME=VALUE)",
                        first.name, second.name
                    ),
                    moving.into_iter().next().unwrap_or_default(),
                )
            }
        }
    }

    fn build(
        &self,
        robot: &urdf_rs::Robot,
        options: &UrdfOptions<'_>,
    ) -> Result<SpatialModel, UrdfError> {
        let mut joints = Vec::new();
        let mut inertias = Vec::new();
        let mut tip = Placement::IDENTITY;
        let mut link = self.root;
        while let Some((path, joint)) = self.next_moving(link, options)? {
            if joints.len() == MAX_JOINTS {
                return fail_locking(
                    UrdfErrorKind::TooManyJoints,
                    format!(
                        "the chain has more than {MAX_JOINTS} moving joints (joint '{}' is the {}th): lock the rest (locked_joints, or --locked NAME=VALUE)",
                        joint.name,
                        MAX_JOINTS + 1
                    ),
                    vec![joint.name.clone()],
                );
            }
            joints.push(moving_joint(joint, path)?);
            link = &joint.child.link;
            let (body, body_tip) = self.fold(link, options)?;
            inertias.push(body);
            tip = body_tip;
        }
        if joints.is_empty() {
            return fail(format!(
                "robot '{}' has no moving joint (revolute, continuous or prismatic, not locked)",
                robot.name
            ));
        }
        if let Some((joint, _)) = joints
            .iter()
            .zip(&inertias)
            .rev()
            .take_while(|(_, body)| body.mass <= 0.0 && body.inertia.norm() <= 0.0)
            .last()
        {
            return fail(format!(
                "joint '{}' moves no mass: its links need an <inertial> with mass or inertia",
                joint.name
            ));
        }
        let links = self.link_frames(robot, &joints, options);
        let model = SpatialModel::new(robot.name.clone(), joints, inertias, options.gravity, tip)
            .with_links(links);
        check_inertia(&model)?;
        Ok(model)
    }

    /// Every link's frame, in document order: the root and what is held to it ride on the
    /// base; a moving joint's child is its body's own frame; a held link rides on its parent's
    /// body, at the held joint's placement.
    fn link_frames(
        &self,
        robot: &urdf_rs::Robot,
        joints: &[SpatialJoint],
        options: &UrdfOptions<'_>,
    ) -> Vec<LinkFrame> {
        let mut frames: HashMap<&str, (Option<usize>, Placement)> = HashMap::new();
        let mut stack = vec![(self.root, None, Placement::IDENTITY)];
        while let Some((link, body, placement)) = stack.pop() {
            frames.insert(link, (body, placement));
            for joint in self.children.get(link).map(Vec::as_slice).unwrap_or(&[]) {
                let child = if Self::is_moving(joint, options) {
                    let index = joints.iter().position(|j| j.name == joint.name);
                    (index, Placement::IDENTITY)
                } else {
                    (
                        body,
                        placement.compose(&Self::held_placement(joint, options)),
                    )
                };
                stack.push((joint.child.link.as_str(), child.0, child.1));
            }
        }
        robot
            .links
            .iter()
            .filter_map(|link| {
                let &(body, placement) = frames.get(link.name.as_str())?;
                Some(LinkFrame {
                    name: link.name.clone(),
                    body,
                    placement,
                })
            })
            .collect()
    }
}

/// A moving joint, with the fixed path from the previous moving joint's frame to its own.
fn moving_joint(joint: &urdf_rs::Joint, path: Placement) -> Result<SpatialJoint, UrdfError> {
    let name = &joint.name;
    let axis = Vec3::from(joint.axis.xyz.0);
    if !axis.iter().all(|v| v.is_finite()) || axis.norm() < 1e-12 {
        return fail(format!(
            "joint '{name}': <axis xyz> must be a non-zero vector"
        ));
    }
    let kind = match joint.joint_type {
        urdf_rs::JointType::Prismatic => JointKind::Prismatic,
        _ => JointKind::Revolute,
    };
    let limit = &joint.limit;
    let positive_or_none = |v: f64| {
        if v.is_finite() && v > 0.0 {
            v
        } else {
            f64::INFINITY
        }
    };
    let limits = match joint.joint_type {
        urdf_rs::JointType::Continuous => JointLimits {
            velocity: positive_or_none(limit.velocity),
            effort: positive_or_none(limit.effort),
            ..JointLimits::NONE
        },
        _ => {
            let bounded =
                limit.lower.is_finite() && limit.upper.is_finite() && limit.lower < limit.upper;
            JointLimits {
                lower: if bounded {
                    limit.lower
                } else {
                    f64::NEG_INFINITY
                },
                upper: if bounded { limit.upper } else { f64::INFINITY },
                velocity: positive_or_none(limit.velocity),
                effort: positive_or_none(limit.effort),
            }
        }
    };
    let origin = Placement::from_xyz_rpy(joint.origin.xyz.0, joint.origin.rpy.0);
    Ok(SpatialJoint {
        name: name.clone(),
        kind,
        axis: axis.normalize(),
        placement: path.compose(&origin),
        limits,
    })
}

/// The joints to hold so that `text` reads as a serial chain of at most 7 moving joints: its
/// mimic joints, then, while the moving joints branch, every moving joint of the smaller branch
/// (a gripper's fingers), and while they are too many, those beyond the seventh; then a gripper
/// at the chain's tip ([`gripper_at_the_tip`]); each at 0 or the nearest limit. An import and
/// the command line's `--urdf` use this and say which joints they locked.
pub fn joints_to_lock(text: &str, gravity: Vec3) -> Result<BTreeMap<String, f64>, UrdfError> {
    joints_to_lock_besides(text, gravity, &BTreeMap::new())
}

/// [`joints_to_lock`] when the user holds `given` already (the command line's `--locked`): they
/// are locked at their values first, and the rest is chosen around them.
pub fn joints_to_lock_besides(
    text: &str,
    gravity: Vec3,
    given: &BTreeMap<String, f64>,
) -> Result<BTreeMap<String, f64>, UrdfError> {
    let robot = parse(text)?;
    let held_at = |joint: &urdf_rs::Joint| {
        let (low, high) = (joint.limit.lower, joint.limit.upper);
        if low.is_finite()
            && high.is_finite()
            && low <= high
            && joint.joint_type != urdf_rs::JointType::Continuous
        {
            0.0_f64.clamp(low, high)
        } else {
            0.0
        }
    };
    let mut locked: BTreeMap<String, f64> = robot
        .joints
        .iter()
        .filter(|j| j.mimic.is_some() && j.joint_type != urdf_rs::JointType::Fixed)
        .map(|j| (j.name.clone(), held_at(j)))
        .collect();
    locked.extend(given.iter().map(|(name, value)| (name.clone(), *value)));
    loop {
        let options = UrdfOptions {
            locked_joints: &locked,
            gravity,
        };
        match read(text, &options) {
            Ok(chain) => {
                if let Some((name, value)) = gripper_at_the_tip(&chain, &robot, held_at) {
                    locked.insert(name, value);
                }
                return Ok(locked);
            }
            Err(error)
                if matches!(
                    error.kind,
                    UrdfErrorKind::TooManyJoints | UrdfErrorKind::Branches
                ) && !error.lock.is_empty() =>
            {
                for name in &error.lock {
                    if let Some(joint) = robot.joints.iter().find(|j| &j.name == name) {
                        locked.insert(name.clone(), held_at(joint));
                    }
                }
            }
            Err(error) => return Err(error),
        }
    }
}

/// The chain's last moving joint when its name says it is a tool's (gripper, finger, jaw,
/// claw, hand) and the joint before it says not: a gripper at the wrist, which the defaults'
/// reference would open and close as if it were part of the arm, driving a link far lighter
/// than the arm's. A finger robot (every joint a finger's) keeps its joints.
fn gripper_at_the_tip(
    chain: &SpatialModel,
    robot: &urdf_rs::Robot,
    held_at: impl Fn(&urdf_rs::Joint) -> f64,
) -> Option<(String, f64)> {
    const TOOL_WORDS: [&str; 5] = ["gripper", "finger", "jaw", "claw", "hand"];
    let is_tool = |name: &str| {
        let name = name.to_ascii_lowercase();
        TOOL_WORDS.iter().any(|word| name.contains(word))
    };
    let joints = chain.joints();
    let [.., before, last] = joints else {
        return None;
    };
    if !is_tool(&last.name) || is_tool(&before.name) {
        return None;
    }
    let joint = robot.joints.iter().find(|j| j.name == last.name)?;
    Some((last.name.clone(), held_at(joint)))
}

/// Refuses a chain whose mass matrix is singular at `q = 0`: a joint that drives no inertia
/// (a massless link on its axis) would make the dynamics and every gain divide by zero.
fn check_inertia(model: &SpatialModel) -> Result<(), UrdfError> {
    let n = model.dof();
    let mut data = spatial::SpatialData::new(model);
    spatial::forward_kinematics(model, &mut data, &crate::linalg::ZERO_VECTOR);
    spatial::crba(model, &mut data);
    let mass = &data.terms.mass;
    let largest = (0..n).map(|j| mass[j][j]).fold(0.0_f64, f64::max);
    let smallest = crate::linalg::smallest_eigenvalue(n, mass);
    if smallest.is_finite() && smallest > 1e-12 * largest.max(1e-300) {
        return Ok(());
    }
    let lightest = (0..n)
        .min_by(|&a, &b| mass[a][a].total_cmp(&mass[b][b]))
        .map_or("?", |j| model.joints()[j].name.as_str());
    fail(format!(
        "the arm's mass matrix is singular at q = 0 (smallest eigenvalue {smallest:.3e} kg m^2): joint '{lightest}' drives almost no inertia; its links need an <inertial> that it moves"
    ))
}
