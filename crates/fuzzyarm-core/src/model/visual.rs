//! A robot's own shape, as its URDF's `<visual>` elements give it: boxes, cylinders, spheres,
//! capsules and meshes, each placed on the moving body it rides on (what a front end draws in
//! the body's frame). Drawing is never fatal: a visual that cannot be read is left out with a
//! note, and a robot without any is drawn as capsules.

use crate::model::spatial::{Placement, SpatialModel};
use crate::model::urdf;

/// One `<visual>` of a link.
#[derive(Debug, Clone, PartialEq)]
pub struct Visual {
    /// The link it belongs to, as the URDF names it.
    pub link: String,
    /// The moving body it rides on (None: the base).
    pub body: Option<usize>,
    /// Its frame in that body's frame: the link's placement, then the visual's `<origin>`.
    pub placement: Placement,
    pub shape: VisualShape,
    /// The `<material>`'s colour (its own, or the robot's material of that name), unmultiplied
    /// RGBA in 0..1; None: the mesh's own colours, or a neutral grey.
    pub color: Option<[f32; 4]>,
}

/// A visual's geometry, in its own frame, m (URDF's conventions: a cylinder and a capsule along
/// z, centred at the origin).
#[derive(Debug, Clone, PartialEq)]
pub enum VisualShape {
    Box {
        size: [f64; 3],
    },
    Cylinder {
        radius: f64,
        length: f64,
    },
    Capsule {
        radius: f64,
        length: f64,
    },
    Sphere {
        radius: f64,
    },
    /// A mesh file as the URDF names it (`package://...`, `file://...` or a relative path),
    /// scaled per axis.
    Mesh {
        filename: String,
        scale: [f64; 3],
    },
}

/// What a robot's visuals are, and what of them was left out.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Visuals {
    pub visuals: Vec<Visual>,
    /// Why a visual was left out, one line each, naming its link.
    pub skipped: Vec<String>,
}

impl Visuals {
    /// The mesh files the visuals name, each once, in order.
    pub fn mesh_files(&self) -> Vec<&str> {
        let mut files: Vec<&str> = Vec::new();
        for visual in &self.visuals {
            if let VisualShape::Mesh { filename, .. } = &visual.shape
                && !files.contains(&filename.as_str())
            {
                files.push(filename);
            }
        }
        files
    }
}

/// The visuals of `text` (a URDF document) on `model` (the chain read from it, with the same
/// locked joints). A document that cannot be read has none.
pub fn visuals(text: &str, model: &SpatialModel) -> Visuals {
    let Ok(robot) = urdf::parse(text) else {
        return Visuals::default();
    };
    let named_color = |name: &str| {
        robot
            .materials
            .iter()
            .find(|m| m.name == name)
            .and_then(|m| m.color.as_ref())
            .map(|c| c.rgba.0)
    };
    let mut out = Visuals::default();
    for link in &robot.links {
        let Some(frame) = model.links().iter().find(|f| f.name == link.name) else {
            continue;
        };
        for visual in &link.visual {
            let at = |what: &str| format!("link '{}': {what}", link.name);
            let shape = match shape(&visual.geometry) {
                Ok(shape) => shape,
                Err(why) => {
                    out.skipped.push(at(&why));
                    continue;
                }
            };
            let (xyz, rpy) = (visual.origin.xyz.0, visual.origin.rpy.0);
            if !xyz.iter().chain(&rpy).all(|v| v.is_finite()) {
                out.skipped.push(at("a visual's <origin> is not finite"));
                continue;
            }
            let color = visual.material.as_ref().and_then(|m| {
                (m.color.as_ref().map(|c| c.rgba.0)).or_else(|| named_color(&m.name))
            });
            out.visuals.push(Visual {
                link: link.name.clone(),
                body: frame.body,
                placement: frame.placement.compose(&Placement::from_xyz_rpy(xyz, rpy)),
                shape,
                color: color
                    .filter(|c| c.iter().all(|v| v.is_finite()))
                    .map(|c| c.map(|v| v.clamp(0.0, 1.0) as f32)),
            });
        }
    }
    out
}

/// A geometry as drawn, or why it is not: sizes must be finite and positive.
fn shape(geometry: &urdf_rs::Geometry) -> Result<VisualShape, String> {
    use urdf_rs::Geometry as G;
    let positive = |what: &str, values: &[f64]| {
        if values.iter().all(|v| v.is_finite() && *v > 0.0) {
            Ok(())
        } else {
            Err(format!(
                "a {what} needs finite, positive sizes, got {values:?}"
            ))
        }
    };
    Ok(match geometry {
        G::Box { size } => {
            positive("box", &size.0)?;
            VisualShape::Box { size: size.0 }
        }
        G::Cylinder { radius, length } => {
            positive("cylinder", &[*radius, *length])?;
            VisualShape::Cylinder {
                radius: *radius,
                length: *length,
            }
        }
        G::Capsule { radius, length } => {
            positive("capsule", &[*radius, *length])?;
            VisualShape::Capsule {
                radius: *radius,
                length: *length,
            }
        }
        G::Sphere { radius } => {
            positive("sphere", &[*radius])?;
            VisualShape::Sphere { radius: *radius }
        }
        G::Mesh { filename, scale } => {
            let scale = scale.map_or([1.0; 3], |s| s.0);
            if filename.trim().is_empty() {
                return Err("a mesh without a filename".into());
            }
            if !scale.iter().all(|v| v.is_finite() && *v != 0.0) {
                return Err(format!(
                    "mesh '{filename}' needs a finite, non-zero scale, got {scale:?}"
                ));
            }
            VisualShape::Mesh {
                filename: filename.clone(),
                scale,
            }
        }
    })
}
