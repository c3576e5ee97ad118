//! The robot's own shape: its URDF's `<visual>` elements, the mesh files they name found
//! (shipped with the app, dropped with the robot, or beside its file natively), read off the
//! UI thread natively and fetched after the first frame in the page, then built into one
//! [`BodyMesh`]. A shape is drawn only whole: while a file is missing the arm stays capsules,
//! and a notice names the files.

use crate::config::Config;
use crate::model::arm::{ArmData, ArmModel, body_placements};
use crate::model::spatial::Placement;
use crate::model::visual::{self, VisualShape, Visuals};
use crate::render::mesh::{self, BodyMesh, Frame3, Part, Triangles};
use crate::render::scene::ShapePose;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::mpsc::{Receiver, Sender, channel};

/// A mesh file's triangles (one list per mesh in it), or why it has none.
type Loaded = Result<Vec<Arc<Triangles>>, String>;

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
    /// Mesh files dropped on the app (from a zip, by their path in it), with their bytes.
    dropped: Vec<(String, Arc<[u8]>)>,
    /// Natively: folders robots were opened from, where their meshes are looked for.
    roots: Vec<PathBuf>,
    /// Frames seen: the page fetches meshes after its first.
    frames: u64,
    sender: Sender<Arrival>,
    receiver: Receiver<Arrival>,
}

impl Default for Shapes {
    fn default() -> Self {
        let (sender, receiver) = channel();
        Self {
            shown: true,
            robot: None,
            dropped: Vec::new(),
            roots: Vec::new(),
            frames: 0,
            sender,
            receiver,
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
    /// Whether the notice about it was given.
    told: bool,
    /// The triangles its files and shapes have, before simplifying.
    read_triangles: usize,
}

/// The triangles a robot's shape is drawn with at most: a few ms of a software renderer's
/// frame (SwiftShader drew the UR5's 96,000 in 50 ms more a frame at 1400 x 900, its 17,000
/// in 10 ms more).
const SHAPE_TRIANGLES: usize = 12_000;

impl Shapes {
    /// Follows the configuration's robot: starts reading its meshes (in the page after the
    /// first frame), takes the files that arrived, and builds the shape once all are in.
    /// Returns, once a robot's files are all in, a notice naming those it lacks.
    pub fn update(&mut self, config: &Config) -> Option<String> {
        self.frames += 1;
        let key = robot_key(config);
        if self.robot.as_ref().map(|r| r.key) != key {
            self.robot = key.and_then(|key| Robot::new(key, config));
        }
        while let Ok((key, name, loaded)) = self.receiver.try_recv() {
            if let Some(robot) = self.robot.as_mut().filter(|r| r.key == key)
                && let Some(slot) = robot.files.get_mut(&name)
            {
                *slot = Some(loaded);
            }
        }
        let wait = cfg!(target_arch = "wasm32") && self.frames < 2;
        let robot = self.robot.as_mut()?;
        if !robot.started && !wait {
            robot.started = true;
            for name in robot.files.keys() {
                let found = locate(name, &self.dropped, &self.roots);
                load(
                    robot.key,
                    name.clone(),
                    found,
                    &self.dropped,
                    self.sender.clone(),
                );
            }
        }
        robot.finish()
    }

    /// The shape in the pose `q` of `model` (the first run's arm), where it is drawn.
    pub fn pose(&self, model: &ArmModel, q: &[f64]) -> Option<ShapePose> {
        let mesh = self.robot.as_ref()?.mesh.clone().filter(|_| self.shown)?;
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
                Some(Err(why)) => Some(format!("{name}: {why}")),
                _ => None,
            })
            .collect();
        Some(ShapeStatus {
            visuals: robot.visuals.visuals.len(),
            files: robot.files.len(),
            arrived: robot.files.values().filter(|slot| slot.is_some()).count(),
            failed,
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
        self.dropped.retain(|(kept, _)| *kept != name);
        self.dropped.push((name, bytes.into()));
        self.retry_missing();
    }

    /// Natively: a robot opened from `path`; its meshes are looked for around it.
    pub fn add_root(&mut self, path: &Path) {
        let folder = if path.is_dir() {
            Some(path)
        } else {
            path.parent()
        };
        if let Some(folder) = folder.filter(|f| !f.as_os_str().is_empty())
            && !self.roots.iter().any(|r| r == folder)
        {
            self.roots.insert(0, folder.to_path_buf());
            self.retry_missing();
        }
    }

    /// Reads the files the robot could not find that are found now.
    fn retry_missing(&mut self) {
        let Some(robot) = self.robot.as_mut().filter(|r| r.started) else {
            return;
        };
        for (name, slot) in &mut robot.files {
            if !matches!(slot, Some(Err(why)) if why.starts_with(NOT_FOUND)) {
                continue;
            }
            let found = locate(name, &self.dropped, &self.roots);
            if let Found::Nowhere(_) = found {
                continue;
            }
            *slot = None;
            robot.mesh = None;
            robot.told = false;
            load(
                robot.key,
                name.clone(),
                found,
                &self.dropped,
                self.sender.clone(),
            );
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

/// What a file that is nowhere to be found says (so a drop of more files tries it again).
const NOT_FOUND: &str = "not found";

impl Robot {
    fn new(key: u64, config: &Config) -> Option<Self> {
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
                Some(Err(why)) if why.starts_with(NOT_FOUND) => missing.push(short_name(name)),
                Some(Err(why)) => unreadable.push(why.as_str()),
                _ => {}
            }
        }
        if !(missing.is_empty() && unreadable.is_empty()) {
            let mut problems = Vec::new();
            if !missing.is_empty() {
                problems.push(format!(
                    "{} missing ({})",
                    missing.len(),
                    missing.join(", ")
                ));
            }
            if !unreadable.is_empty() {
                let count = unreadable.len();
                problems.push(format!("{count} unreadable ({})", unreadable.join("; ")));
            }
            return Some(format!(
                "the robot is drawn as capsules: of its {} meshes, {}. Drop them on the app (or a \
                 zip of the URDF and its meshes)",
                self.files.len(),
                problems.join(", and ")
            ));
        }
        let parts = self.parts();
        if parts.is_empty() {
            return None;
        }
        let whole = BodyMesh::new(&parts, self.key);
        self.read_triangles = whole.triangle_count();
        self.mesh = Some(Arc::new(whole.simplified(SHAPE_TRIANGLES)));
        None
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
    /// Dropped: its index among the dropped files.
    Dropped(usize),
    /// A file natively, a URL (relative to the page) in the page.
    At(String),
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

/// Where the file the URDF calls `name` is: shipped with the app, dropped (the dropped file
/// whose path ends with most of its components), or natively below a folder a robot was opened
/// from (or one above it).
fn locate(name: &str, dropped: &[(String, Arc<[u8]>)], roots: &[PathBuf]) -> Found {
    let parts = components(name);
    let joined = parts.join("/");
    if let Some(inside) = joined.strip_prefix(SHIPPED_PACKAGE)
        && SHIPPED.iter().any(|folder| inside.starts_with(folder))
        && let Some(at) = shipped(inside)
    {
        return Found::At(at);
    }
    let matching = |path: &str| {
        let theirs: Vec<&str> = components(path);
        (parts.iter().rev())
            .zip(theirs.iter().rev())
            .take_while(|(a, b)| a.eq_ignore_ascii_case(b))
            .count()
    };
    let best = (dropped.iter().enumerate())
        .map(|(k, (path, _))| (matching(path), k))
        .filter(|(count, _)| *count > 0)
        .max_by_key(|(count, k)| (*count, usize::MAX - k));
    if let Some((_, k)) = best {
        return Found::Dropped(k);
    }
    if let Some(at) = on_disk(name, &parts, roots) {
        return Found::At(at);
    }
    Found::Nowhere(format!("{NOT_FOUND}: {}", short_name(name)))
}

/// A shipped mesh's place: a URL beside the page, or natively the first `assets/` folder of
/// the source tree, beside the program or in the working folder that holds it.
fn shipped(inside: &str) -> Option<String> {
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

/// Natively, the file below one of `roots` (or up to four folders above one) whose path ends
/// with the most of the name's components; or a `file://` path as it is.
fn on_disk(name: &str, parts: &[&str], roots: &[PathBuf]) -> Option<String> {
    if cfg!(target_arch = "wasm32") {
        return None;
    }
    if let Some(path) = name.strip_prefix("file://").map(Path::new)
        && path.is_file()
    {
        return Some(path.display().to_string());
    }
    for root in roots {
        for folder in root.ancestors().take(5) {
            for skip in 0..parts.len() {
                let path = parts[skip..]
                    .iter()
                    .fold(folder.to_path_buf(), |p, c| p.join(c));
                if path.is_file() {
                    return Some(path.display().to_string());
                }
            }
        }
    }
    None
}

/// Reads the file `found` names (natively on a thread of its own, in the page after fetching
/// it) and sends its triangles.
fn load(
    key: u64,
    name: String,
    found: Found,
    dropped: &[(String, Arc<[u8]>)],
    sender: Sender<Arrival>,
) {
    let send = move |loaded: Loaded, sender: Sender<Arrival>, name: String| {
        // The app is closing when nobody takes it.
        let _ = sender.send((key, name, loaded));
    };
    // An OBJ's materials come from the dropped files (or beside it on disk).
    let companions: Vec<(String, Arc<[u8]>)> = dropped.to_vec();
    match found {
        Found::Nowhere(why) => send(Err(why), sender, name),
        Found::Dropped(k) => {
            let (path, bytes) = dropped[k].clone();
            send(parse(&path, &bytes, &companions), sender, name);
        }
        Found::At(at) => {
            #[cfg(not(target_arch = "wasm32"))]
            std::thread::spawn(move || {
                let loaded = std::fs::read(&at)
                    .map_err(|e| format!("{}: {e}", short_name(&at)))
                    .and_then(|bytes| parse(&at, &bytes, &companions));
                send(loaded, sender, name);
            });
            #[cfg(target_arch = "wasm32")]
            wasm_bindgen_futures::spawn_local(async move {
                let loaded = crate::app::io::fetch::bytes(&at)
                    .await
                    .and_then(|bytes| parse(&at, &bytes, &companions));
                send(loaded, sender, name);
            });
        }
    }
}

/// A mesh file's triangles, one list per mesh in it, each with its material's colour; an
/// OBJ's material file is looked for among `companions` (natively, beside it too).
pub fn parse(path: &str, bytes: &[u8], companions: &[(String, Arc<[u8]>)]) -> Loaded {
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

    #[test]
    fn a_mesh_is_found_where_it_was_dropped_by_the_longest_match() {
        let bytes: Arc<[u8]> = Arc::from(&b""[..]);
        let dropped = vec![
            ("other/visual/base.stl".to_string(), bytes.clone()),
            ("robot/meshes/visual/base.stl".to_string(), bytes.clone()),
            ("robot/meshes/collision/base.stl".to_string(), bytes),
        ];
        let name = "package://robot/meshes/visual/base.stl";
        assert_eq!(locate(name, &dropped, &[]), Found::Dropped(1));
        assert_eq!(locate("BASE.STL", &dropped[2..], &[]), Found::Dropped(0));
        let Found::Nowhere(why) = locate("package://robot/arm.stl", &dropped, &[]) else {
            panic!("found a file never dropped")
        };
        assert_eq!(why, "not found: arm.stl");
    }

    #[test]
    fn the_shipped_meshes_are_found_and_read() {
        let name = "package://example-robot-data/robots/ur_description/meshes/ur5/visual/base.dae";
        let Found::At(path) = locate(name, &[], &[]) else {
            panic!("the UR5's base is shipped")
        };
        let bytes = std::fs::read(&path).unwrap();
        let lists = parse(&path, &bytes, &[]).unwrap();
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
    }
}
