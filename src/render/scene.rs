//! What the arm view draws, as plain values: the app builds an [`ArmScene`] from its runs, the
//! renderers (planar in `arm_view`, spatial in `spatial_view`) draw it.

use eframe::egui;

/// One arm in one colour: the points its links join.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmPose {
    /// The base, every joint, then the tip, in world coordinates, m (z = 0 for a planar arm).
    pub points: Vec<[f64; 3]>,
    pub color: egui::Color32,
    /// Half the width of a link, m.
    pub link_radius: f64,
    /// Radius of a joint's disc, m; 0 draws no joints.
    pub joint_radius: f64,
}

/// A polyline fading from transparent (oldest point) to its colour (newest).
#[derive(Debug, Clone, PartialEq)]
pub struct Trail {
    /// World points, m, oldest first.
    pub points: Vec<[f64; 3]>,
    pub color: egui::Color32,
    /// Half the line's width, m.
    pub radius: f64,
}

/// Everything the view draws, in world coordinates (m, base at the origin): a planar arm in
/// the z = 0 plane with y up, seen from the front; a spatial arm with z up, seen by an orbit
/// camera ([`super::spatial_view`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ArmScene {
    /// How far the arm reaches from its base, m: the scale of the view.
    pub reach: f64,
    /// A spatial arm: drawn in 3-D.
    pub spatial: bool,
    /// Drawn first, behind everything (the desired pose).
    pub ghost: Option<ArmPose>,
    /// Drawn next, links only (pinned designs' arms).
    pub ghost_arms: Vec<ArmPose>,
    pub trails: Vec<Trail>,
    /// Drawn in order, each over the ones before; joints over all links.
    pub arms: Vec<ArmPose>,
    /// Lines of text at the top left, each in its colour.
    pub legend: Vec<(String, egui::Color32)>,
}

/// The view's background.
pub const BACKGROUND: egui::Color32 = egui::Color32::from_rgb(24, 27, 33);

pub fn rgba(color: egui::Color32) -> [f32; 4] {
    // Unmultiplied: the shader premultiplies.
    let [r, g, b, a] = color.to_srgba_unmultiplied();
    [r, g, b, a].map(|c| c as f32 / 255.0)
}
