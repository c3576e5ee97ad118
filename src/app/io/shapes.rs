//! The robot's own shape: its URDF's `<visual>` elements, the mesh files they name found
//! (shipped with the app, dropped with the robot, or beside its file natively), read off the
//! UI thread natively and fetched after the first frame in the page, then built into one
//! [`BodyMesh`]. A shape is drawn only whole: while a file is missing the arm stays capsules,
//! and a notice names the files.

use crate::app::lang::tr;
use crate::config::Config;
use crate::model::arm::{ArmData, ArmModel, body_placements};
use crate::model::spatial::Placement;
use crate::model::visual::{self, VisualShape, Visuals};
use crate::render::mesh::{self, BodyMesh, Frame3, Part, Triangles};
use crate::render::scene::ShapePose;
use eframe::egui;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::mpsc::{Receiver, Sender, channel};

/// A mesh file's triangles (one list per mesh in it), or why it has none.
type Loaded = Result<Vec<Arc<Triangles>>, Failure>;

/// Why a mesh file has no triangles.
#[derive(Debug, Clone, PartialEq)]
struct Failure {
    why: String,
    /// Nowhere to be found (or its shipped copy could not be fetched): a drop may bring it.
    missing: bool,
    /// Its shipped copy failed: look for it elsewhere next.
    shipped: bool,
}

impl Failure {
    fn unreadable(why: String) -> Self {
        Self {
            why,
            missing: false,
            shipped: false,
        }
    }
}

/// A mesh file dropped on the app (from a zip, by its path in it), with its bytes and the
/// robots opened when it came: it serves that robot and the next one opened.
#[derive(Debug, Clone)]
struct Dropped {
    name: String,
    bytes: Arc<[u8]>,
    opened: u64,
}

/// Tells one built shape from another (the GPU keeps the buffers of the last it drew).
static SHAPES_BUILT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

/// A mesh file that arrived: the robot it was asked for, its name in the URDF, its triangles.
type Arrival = (u64, String, Loaded);

/// The file extensions read as meshes (and an OBJ's materials).
pub const MESH_EXTENSIONS: &[&str] = &["stl", "obj", "mtl", "dae"];

/// Whether `name` is a mesh file by its extension.
pub fn is_mesh_file(name: &str) -> bool {
    let lower = name.to_ascii_lowercase();
    MESH_EXTENSIONS
        .iter()
        .any(|extension| lower.ends_with(&format!(".{extension}")))
}

/// Where the shipped robots' meshes are, below the app's `assets/robots/` (the page's
/// `assets/robots/` beside it), as their URDFs name them after `package://example-robot-data/robots/`.
const SHIPPED: &[&str] = &[
    "ur_description/meshes/ur5/visual/",
    "panda_description/meshes/visual/",
];
const SHIPPED_PACKAGE: &str = "example-robot-data/robots/";

pub struct Shapes {
    /// Whether a robot's shape is drawn where it has one (the view's toggle).
    pub shown: bool,
    robot: Option<Robot>,
    /// Robots opened so far.
    opened: u64,
    dropped: Vec<Dropped>,
    /// Natively: the folder the last robot was opened from, where its meshes are looked for.
    root: Option<PathBuf>,
    /// Frames seen: the page fetches meshes after its first.
    frames: u64,
    sender: Sender<Arrival>,
    receiver: Receiver<Arrival>,
    /// What a file's arrival wakes (a paused app draws no frame of its own).
    ctx: Option<egui::Context>,
}

impl Default for Shapes {
    fn default() -> Self {
        let (sender, receiver) = channel();
        Self {
            shown: true,
            robot: None,
            opened: 0,
            dropped: Vec::new(),
            root: None,
            frames: 0,
            sender,
            receiver,
            ctx: None,
        }
    }
}

/// How far a robot's shape is.
#[derive(Debug, Clone, serde::Serialize)]
pub struct ShapeStatus {
    pub visuals: usize,
    /// Mesh files its visuals name, and how many arrived (read, or failed).
    pub files: usize,
    pub arrived: usize,
    /// Each failed file and why.
    pub failed: Vec<String>,
    /// The visuals left out, and why.
    pub skipped: Vec<String>,
    /// Once built: the triangles drawn, and those read (before simplifying).
    pub triangles: Option<usize>,
    pub read_triangles: usize,
    /// The toggle.
    pub shown: bool,
}

/// The robot the configuration names and how far its shape is.
struct Robot {
    /// Its URDF and locked joints, hashed: a new robot starts again.
    key: u64,
    visuals: Visuals,
    /// Each mesh file by its name in the URDF: None while on its way.
    files: BTreeMap<String, Option<Loaded>>,
    started: bool,
    /// Built once every file is in, if none failed.
    mesh: Option<Arc<BodyMesh>>,
    /// The robots opened before it (dropped files serve it if they came after the one before).
    opened: u64,
    /// Files whose shipped copy could not be fetched.
    not_shipped: std::collections::BTreeSet<String>,
    /// Whether the notice about it was given.
    told: bool,
    /// The triangles its files and shapes have, before simplifying.
    read_triangles: usize,
}

/// The triangles a robot's shape is drawn with at most: a few ms of a software renderer's
/// frame (SwiftShader drew the UR5's 96,000 in 50 ms more a frame at 1400 x 900, 17,000 in
/// 10 ms more).
const SHAPE_TRIANGLES: usize = 12_000;

impl Shapes {
    /// Follows the configuration's robot: starts reading its meshes (in the page after the
    /// first frame), takes the files that arrived, and builds the shape once all are in.
    /// Returns, once a robot's files are all in, a notice naming those it lacks.
    pub fn update(&mut self, ctx: &egui::Context, config: &Config) -> Option<String> {
        self.frames += 1;
        if self.ctx.is_none() {
            self.ctx = Some(ctx.clone());
        }
        let key = robot_key(config);
        if self.robot.as_ref().map(|r| r.key) != key {
            self.opened += 1;
            let opened = self.opened;
            // Files dropped before the robot before this one serve no more.
            self.dropped.retain(|file| file.opened + 1 >= opened);
            self.robot = key.and_then(|key| Robot::new(key, config, opened));
        }
        self.take_arrivals();
        let wait = cfg!(target_arch = "wasm32") && self.frames < 2;
        if self.robot.as_ref().is_some_and(|r| !r.started) && !wait {
            if let Some(robot) = self.robot.as_mut() {
                robot.started = true;
            }
            self.look_for(|_| true);
        }
        self.robot.as_mut()?.finish()
    }

    /// The files that arrived for the robot (those for an earlier robot are let go).
    fn take_arrivals(&mut self) {
        while let Ok((key, name, loaded)) = self.receiver.try_recv() {
            if let Some(robot) = self.robot.as_mut().filter(|r| r.key == key)
                && let Some(slot) = robot.files.get_mut(&name)
            {
                if let Err(failure) = &loaded
                    && failure.shipped
                {
                    robot.not_shipped.insert(name.clone());
                }
                *slot = Some(loaded);
            }
        }
    }

    /// Starts reading each of the robot's files that `wanted` picks; one found nowhere is
    /// missing at once.
    fn look_for(&mut self, wanted: impl Fn(&Option<Loaded>) -> bool) {
        let Some(robot) = self.robot.as_mut() else {
            return;
        };
        let usable: Vec<&Dropped> = (self.dropped.iter())
            .filter(|file| file.opened + 1 >= robot.opened)
            .collect();
        for (name, slot) in &mut robot.files {
            if !wanted(slot) {
                continue;
            }
            let shipped = !robot.not_shipped.contains(name);
            match locate(name, &usable, self.root.as_deref(), shipped) {
                Found::Nowhere(why) => {
                    let failure = Failure {
                        why,
                        missing: true,
                        shipped: false,
                    };
                    *slot = Some(Err(failure));
                }
                found => {
                    *slot = None;
                    robot.mesh = None;
                    robot.told = false;
                    let reply = (robot.key, name.clone(), self.sender.clone());
                    load(found, &usable, reply, self.ctx.clone());
                }
            }
        }
    }

    /// The shape of `config`'s robot in the pose `q` of `model` (the first run's arm), where
    /// it is drawn (not the last robot's, in the frame a new one opens).
    pub fn pose(&self, config: &Config, model: &ArmModel, q: &[f64]) -> Option<ShapePose> {
        let robot = self
            .robot
            .as_ref()
            .filter(|r| Some(r.key) == robot_key(config))?;
        let mesh = robot.mesh.clone().filter(|_| self.shown)?;
        let mut data = ArmData::new(model);
        let bodies = std::iter::once(Frame3::IDENTITY)
            .chain(body_placements(model, &mut data, q).iter().map(frame))
            .collect();
        Some(ShapePose { mesh, bodies })
    }

    /// How far the robot's shape is, for the page's status.
    pub fn status(&self) -> Option<ShapeStatus> {
        let robot = self.robot.as_ref()?;
        let failed = (robot.files.iter())
            .filter_map(|(name, slot)| match slot {
                Some(Err(failure)) => Some(format!("{name}: {}", failure.why)),
                _ => None,
            })
            .collect();
        Some(ShapeStatus {
            visuals: robot.visuals.visuals.len(),
            files: robot.files.len(),
            arrived: robot.files.values().filter(|slot| slot.is_some()).count(),
            failed,
            skipped: robot.visuals.skipped.clone(),
            triangles: robot.mesh.as_ref().map(|mesh| mesh.triangle_count()),
            read_triangles: robot.read_triangles,
            shown: self.shown,
        })
    }

    /// Whether the robot has a shape to draw (the toggle shows then).
    pub fn available(&self) -> bool {
        self.robot.as_ref().is_some_and(|r| r.mesh.is_some())
    }

    /// Mesh files dropped on the app: kept for this robot and the next; a robot that lacked
    /// one of them looks again.
    pub fn add_dropped(&mut self, name: String, bytes: Vec<u8>) {
        self.dropped.retain(|file| file.name != name);
        let opened = self.opened;
        let bytes = bytes.into();
        self.dropped.push(Dropped {
            name,
            bytes,
            opened,
        });
        self.retry_missing();
    }

    /// Natively: a robot opened from the file or folder `path`; its meshes are looked for
    /// around it.
    pub fn add_root(&mut self, path: &Path) {
        let folder = if path.is_dir() {
            Some(path)
        } else {
            path.parent()
        };
        // A robot from a zip has no folder of its own.
        if let Some(folder) = folder.filter(|f| f.is_dir())
            && self.root.as_deref() != Some(folder)
        {
            self.root = Some(folder.to_path_buf());
            self.retry_missing();
        }
    }

    /// Reads again the files the robot found nowhere (once it has looked), where they are now.
    fn retry_missing(&mut self) {
        self.take_arrivals();
        if self.robot.as_ref().is_some_and(|r| r.started) {
            self.look_for(|slot| matches!(slot, Some(Err(failure)) if failure.missing));
        }
    }
}

/// A configuration's robot, hashed with its locked joints; None for a planar arm.
fn robot_key(config: &Config) -> Option<u64> {
    use std::hash::{Hash as _, Hasher as _};
    let source = config.arm.urdf.as_ref()?;
    let mut hasher = std::collections::hash_map::DefaultHasher::new();
    source.hash(&mut hasher);
    for (joint, value) in &config.arm.locked_joints {
        joint.hash(&mut hasher);
        value.to_bits().hash(&mut hasher);
    }
    Some(hasher.finish())
}

impl Robot {
    fn new(key: u64, config: &Config, opened: u64) -> Option<Self> {
        let text = crate::robots::text(config.arm.urdf.as_ref()?)?;
        let ArmModel::Spatial(chain) = config.arm.model().ok()? else {
            return None;
        };
        let visuals = visual::visuals(&text, &chain);
        let files = (visuals.mesh_files().into_iter())
            .map(|name| (name.to_string(), None))
            .collect();
        Some(Self {
            key,
            visuals,
            files,
            started: false,
            mesh: None,
            opened,
            not_shipped: Default::default(),
            told: false,
            read_triangles: 0,
        })
    }

    /// The shape once every file is in and none failed; a notice, once, naming those that did.
    fn finish(&mut self) -> Option<String> {
        if self.told || self.files.values().any(Option::is_none) {
            return None;
        }
        self.told = true;
        let (mut missing, mut unreadable) = (Vec::new(), Vec::new());
        for (name, slot) in &self.files {
            match slot {
                Some(Err(failure)) if failure.missing => missing.push(short_name(name)),
                Some(Err(failure)) => unreadable.push(failure.why.as_str()),
                _ => {}
            }
        }
        if !(missing.is_empty() && unreadable.is_empty()) {
            let mut problems = Vec::new();
            if !missing.is_empty() {
                let (count, files) = (missing.len(), missing.join(", "));
                problems.push(tr!("lab-shape-missing", count = count, files = files));
            }
            if !unreadable.is_empty() {
                let (count, files) = (unreadable.len(), unreadable.join("; "));
                problems.push(tr!("lab-shape-unreadable", count = count, files = files));
            }
            let (count, problems) = (self.files.len(), problems.join(&tr!("lab-shape-and")));
            let said = tr!("lab-shape-capsules", count = count, problems = problems);
            return Some(said);
        }
        let parts = self.parts();
        if parts.is_empty() {
            return None;
        }
        let id = SHAPES_BUILT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let whole = BodyMesh::new(&parts, id);
        self.read_triangles = whole.triangle_count();
        self.mesh = Some(Arc::new(whole.simplified(SHAPE_TRIANGLES)));
        // What of the URDF's visuals was left out, said once the shape is drawn.
        let skipped = &self.visuals.skipped;
        (!skipped.is_empty()).then(|| {
            let (count, visuals) = (skipped.len(), skipped.join("; "));
            tr!("lab-shape-skipped", count = count, visuals = visuals)
        })
    }

    /// Each visual's triangles on its body.
    fn parts(&self) -> Vec<Part> {
        let mut parts = Vec::new();
        for visual in &self.visuals.visuals {
            let body = visual.body.map_or(0, |b| b + 1);
            let (scale, triangles) = match &visual.shape {
                VisualShape::Box { size } => ([1.0; 3], vec![mesh::box_triangles(*size)]),
                VisualShape::Cylinder { radius, length } => {
                    ([1.0; 3], vec![mesh::cylinder_triangles(*radius, *length)])
                }
                VisualShape::Capsule { radius, length } => {
                    ([1.0; 3], vec![mesh::capsule_triangles(*radius, *length)])
                }
                VisualShape::Sphere { radius } => ([1.0; 3], vec![mesh::sphere_triangles(*radius)]),
                VisualShape::Mesh { filename, scale } => {
                    let Some(Some(Ok(loaded))) = self.files.get(filename) else {
                        continue;
                    };
                    let loaded = loaded.iter().map(|t| (**t).clone()).collect();
                    (*scale, loaded)
                }
            };
            parts.extend(triangles.into_iter().map(|triangles| Part {
                body,
                frame: frame(&visual.placement),
                scale,
                triangles: Arc::new(triangles),
                color: visual.color,
            }));
        }
        parts
    }
}

fn frame(placement: &Placement) -> Frame3 {
    let r = &placement.rotation;
    Frame3 {
        rotation: [0, 1, 2].map(|row| [0, 1, 2].map(|column| r[(row, column)])),
        translation: placement.translation.into(),
    }
}

/// A file's last name, for messages.
fn short_name(name: &str) -> &str {
    name.rsplit(['/', '\\']).next().unwrap_or(name)
}

/// Where a mesh file is.
#[derive(Debug, Clone, PartialEq)]
enum Found {
    /// Dropped: its name there and its bytes.
    Dropped(String, Arc<[u8]>),
    /// A file natively, a URL (relative to the page) in the page; whether it is a shipped one.
    At {
        at: String,
        shipped: bool,
    },
    Nowhere(String),
}

/// A URDF's file name as path components: after `package://` (the package's name first),
/// after `file://`, or as written.
fn components(name: &str) -> Vec<&str> {
    let rest = (name.strip_prefix("package://"))
        .or_else(|| name.strip_prefix("file://"))
        .unwrap_or(name);
    rest.split(['/', '\\'])
        .filter(|c| !c.is_empty() && *c != ".")
        .collect()
}

/// Where the file the URDF calls `name` is: shipped with the app (with `shipped`, while its
/// shipped copy has not failed), dropped (the dropped file whose path ends with most of its
/// components), or natively below the folder the robot was opened from (or one above it).
fn locate(name: &str, dropped: &[&Dropped], root: Option<&Path>, shipped: bool) -> Found {
    let parts = components(name);
    let joined = parts.join("/");
    if shipped
        && let Some(inside) = joined.strip_prefix(SHIPPED_PACKAGE)
        && SHIPPED.iter().any(|folder| inside.starts_with(folder))
        && let Some(at) = shipped_copy(inside)
    {
        return Found::At { at, shipped: true };
    }
    let matching = |path: &str| {
        let theirs: Vec<&str> = components(path);
        (parts.iter().rev())
            .zip(theirs.iter().rev())
            .take_while(|(a, b)| a.eq_ignore_ascii_case(b))
            .count()
    };
    let best = (dropped.iter().enumerate())
        .map(|(k, file)| (matching(&file.name), k))
        .filter(|(count, _)| *count > 0)
        .max_by_key(|(count, k)| (*count, usize::MAX - k));
    if let Some((_, k)) = best {
        return Found::Dropped(dropped[k].name.clone(), dropped[k].bytes.clone());
    }
    if let Some(at) = on_disk(name, &parts, root) {
        return Found::At { at, shipped: false };
    }
    Found::Nowhere(format!("not found: {}", short_name(name)))
}

/// A shipped mesh's place: a URL beside the page, or natively the first `assets/` folder of
/// the source tree, beside the program or in the working folder that holds it.
fn shipped_copy(inside: &str) -> Option<String> {
    let relative = format!("assets/robots/{inside}");
    if cfg!(target_arch = "wasm32") {
        return Some(relative);
    }
    let mut bases = vec![PathBuf::from(env!("CARGO_MANIFEST_DIR"))];
    if let Some(folder) = std::env::current_exe()
        .ok()
        .and_then(|e| e.parent().map(Path::to_path_buf))
    {
        bases.push(folder);
    }
    bases.push(PathBuf::from("."));
    bases
        .into_iter()
        .map(|base| base.join(&relative))
        .find(|path| path.is_file())
        .map(|path| path.display().to_string())
}

/// Natively, a `file://` path as it is; else the file below `root` (or up to four folders
/// above it) whose path ends with the most of the name's components, the nearest folder first
/// among equals.
fn on_disk(name: &str, parts: &[&str], root: Option<&Path>) -> Option<String> {
    if cfg!(target_arch = "wasm32") {
        return None;
    }
    if let Some(path) = name.strip_prefix("file://").map(Path::new)
        && path.is_file()
    {
        return Some(path.display().to_string());
    }
    let root = root?;
    for skip in 0..parts.len() {
        for folder in root.ancestors().take(5) {
            let path = (parts[skip..].iter()).fold(folder.to_path_buf(), |p, c| p.join(c));
            if path.is_file() {
                return Some(path.display().to_string());
            }
        }
    }
    None
}

/// Reads the file `found` names (natively on a thread of its own, in the page after fetching
/// it), sends its triangles to `reply` (the robot, the file's name in its URDF, where), and
/// wakes `ctx`.
fn load(
    found: Found,
    dropped: &[&Dropped],
    (key, name, sender): (u64, String, Sender<Arrival>),
    ctx: Option<egui::Context>,
) {
    let send = move |loaded: Loaded| {
        // The app is closing when nobody takes it.
        let _ = sender.send((key, name, loaded));
        if let Some(ctx) = &ctx {
            ctx.request_repaint();
        }
    };
    // An OBJ's materials come from the dropped files (or beside it on disk).
    let companions: Vec<(String, Arc<[u8]>)> = (dropped.iter())
        .map(|file| (file.name.clone(), file.bytes.clone()))
        .collect();
    let read = move |path: &str, bytes: &[u8]| {
        guarded_parse(path, bytes, &companions).map_err(Failure::unreadable)
    };
    // A shipped copy that cannot be had: missing, so a drop may bring it.
    let fetch_failed = |at: &str, why: String, shipped: bool| Failure {
        why: format!("{}: {why}", short_name(at)),
        missing: shipped,
        shipped,
    };
    match found {
        Found::Nowhere(why) => send(Err(Failure {
            why,
            missing: true,
            shipped: false,
        })),
        Found::Dropped(path, bytes) => {
            #[cfg(not(target_arch = "wasm32"))]
            std::thread::spawn(move || send(read(&path, &bytes)));
            #[cfg(target_arch = "wasm32")]
            send(read(&path, &bytes));
        }
        Found::At { at, shipped } => {
            #[cfg(not(target_arch = "wasm32"))]
            std::thread::spawn(move || {
                let loaded = std::fs::read(&at)
                    .map_err(|e| fetch_failed(&at, e.to_string(), shipped))
                    .and_then(|bytes| read(&at, &bytes));
                send(loaded);
            });
            #[cfg(target_arch = "wasm32")]
            wasm_bindgen_futures::spawn_local(async move {
                let loaded = crate::app::io::fetch::bytes(&at)
                    .await
                    .map_err(|why| fetch_failed(&at, why, shipped))
                    .and_then(|bytes| read(&at, &bytes));
                send(loaded);
            });
        }
    }
}

/// [`parse`], natively with a reader that panics (mesh-loader's Collada reader has bare panics
/// on index lists that run short) reported as a failure to read the file. In the page a panic
/// cannot be caught: it stops the page.
fn guarded_parse(
    path: &str,
    bytes: &[u8],
    companions: &[(String, Arc<[u8]>)],
) -> Result<Vec<Arc<Triangles>>, String> {
    if cfg!(target_arch = "wasm32") {
        return parse(path, bytes, companions);
    }
    let parsed = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        parse(path, bytes, companions)
    }));
    parsed.unwrap_or_else(|_| {
        Err(format!(
            "{}: the mesh reader failed on it",
            short_name(path)
        ))
    })
}

/// A mesh file's triangles, one list per mesh in it, each with its material's colour; an
/// OBJ's material file is looked for among `companions` (natively, beside it too).
pub fn parse(
    path: &str,
    bytes: &[u8],
    companions: &[(String, Arc<[u8]>)],
) -> Result<Vec<Arc<Triangles>>, String> {
    let at = Path::new(path);
    let reader = |wanted: &Path| -> std::io::Result<Vec<u8>> {
        let wanted_name = wanted.file_name().map(|n| n.to_string_lossy().into_owned());
        let companion = companions
            .iter()
            .find(|(name, _)| Some(short_name(name).to_string()) == wanted_name);
        match companion {
            Some((_, bytes)) => Ok(bytes.to_vec()),
            None if cfg!(not(target_arch = "wasm32")) => std::fs::read(wanted),
            None => Err(std::io::Error::from(std::io::ErrorKind::NotFound)),
        }
    };
    let scene = mesh_loader::Loader::default()
        .load_from_slice_with_reader(bytes, at, reader)
        .map_err(|e| format!("{}: {e}", short_name(path)))?;
    let lists: Vec<Arc<Triangles>> = (scene.meshes.into_iter())
        .zip(
            scene
                .materials
                .into_iter()
                .map(Some)
                .chain(std::iter::repeat(None)),
        )
        .filter(|(mesh, _)| !mesh.faces.is_empty())
        .map(|(mesh, material)| {
            Arc::new(Triangles {
                positions: mesh.vertices,
                normals: mesh.normals,
                faces: mesh.faces,
                color: material.and_then(|m| m.color.diffuse),
            })
        })
        .collect();
    if lists.is_empty() {
        return Err(format!("{}: no triangles in it", short_name(path)));
    }
    Ok(lists)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dropped(names: &[&str]) -> Vec<Dropped> {
        (names.iter())
            .map(|name| Dropped {
                name: name.to_string(),
                bytes: Arc::from(&b""[..]),
                opened: 0,
            })
            .collect()
    }

    #[test]
    fn a_mesh_is_found_where_it_was_dropped_by_the_longest_match() {
        let files = dropped(&[
            "other/visual/base.stl",
            "robot/meshes/visual/base.stl",
            "robot/meshes/collision/base.stl",
        ]);
        let all: Vec<&Dropped> = files.iter().collect();
        let name = "package://robot/meshes/visual/base.stl";
        let found = |name, files: &[&Dropped]| match locate(name, files, None, true) {
            Found::Dropped(path, _) => path,
            other => panic!("{other:?}"),
        };
        assert_eq!(found(name, &all), "robot/meshes/visual/base.stl");
        assert_eq!(
            found("BASE.STL", &all[2..]),
            "robot/meshes/collision/base.stl"
        );
        let nowhere = locate("package://robot/arm.stl", &all, None, true);
        assert_eq!(nowhere, Found::Nowhere("not found: arm.stl".into()));
        // A shipped robot's mesh is the shipped copy, unless that failed: then a dropped one.
        let shipped =
            "package://example-robot-data/robots/ur_description/meshes/ur5/visual/base.dae";
        let ours = dropped(&["base.dae"]);
        let ours: Vec<&Dropped> = ours.iter().collect();
        assert!(matches!(
            locate(shipped, &ours, None, true),
            Found::At { shipped: true, .. }
        ));
        let Found::Dropped(path, _) = locate(shipped, &ours, None, false) else {
            panic!("the dropped copy")
        };
        assert_eq!(path, "base.dae");
    }

    #[test]
    fn the_shipped_meshes_are_found_and_read() {
        let name = "package://example-robot-data/robots/ur_description/meshes/ur5/visual/base.dae";
        let Found::At { at, shipped: true } = locate(name, &[], None, true) else {
            panic!("the UR5's base is shipped")
        };
        let bytes = std::fs::read(&at).unwrap();
        let lists = parse(&at, &bytes, &[]).unwrap();
        let triangles: usize = lists.iter().map(|t| t.faces.len()).sum();
        // The file declares its <triangles count>: 1,932 in all.
        assert_eq!(triangles, 1932);
        assert!(
            lists.iter().all(|t| t.color.is_some()),
            "its materials' colours"
        );
    }

    #[test]
    fn a_broken_mesh_is_an_error_naming_it_never_a_panic() {
        for bytes in [
            &b""[..],
            b"solid x\nfacet normal 0 0 nan",
            b"<COLLADA><library_geometries>",
            &[0xff; 90],
        ] {
            for name in ["m.stl", "m.dae", "m.obj", "m.xyz"] {
                if let Ok(lists) = parse(name, bytes, &[]) {
                    assert!(lists.iter().all(|t| !t.faces.is_empty()));
                } else {
                    assert!(parse(name, bytes, &[]).unwrap_err().starts_with("m."));
                }
            }
        }
        // A real file cut short anywhere, or with its index lists emptied (where mesh-loader's
        // Collada reader panics): read, or an error naming the file; natively never a panic.
        let at = "assets/robots/ur_description/meshes/ur5/visual/wrist3.dae";
        let text = std::fs::read_to_string(at).unwrap();
        let emptied = text
            .replace("<p>", "<p>0 ")
            .replacen("</p>", " 99999999</p>", 1);
        let mut variants: Vec<String> = (1..20)
            .map(|k| text[..text.len() * k / 20].to_string())
            .collect();
        variants.push(emptied);
        variants.push(text.replace(
            "<input semantic=\"VERTEX\"",
            "<input semantic=\"NORMAL\" source=\"#x\" offset=\"5\"/><input semantic=\"VERTEX\"",
        ));
        for variant in &variants {
            match guarded_parse("wrist3.dae", variant.as_bytes(), &[]) {
                Ok(lists) => assert!(lists.iter().all(|t| !t.faces.is_empty())),
                Err(why) => assert!(why.starts_with("wrist3.dae: "), "{why}"),
            }
        }
    }
}
