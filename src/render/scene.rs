//! What the arm view draws, as plain values: the app builds an [`ArmScene`] from its runs, the
//! renderers (planar in `arm_view`, spatial in `spatial_view`) draw it.

use super::mesh::{BodyMesh, Frame3};
use eframe::egui;
use std::sync::Arc;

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
    /// A push under way, drawn over everything.
    pub push: Option<PushArrow>,
    /// The tool's path and its target now, drawn with the trails.
    pub tool_path: Option<ToolPathLine>,
    /// Points the arm passes on its way (the desired poses over its first seconds), not
    /// drawn: what a camera fits.
    pub extent: Vec<[f64; 3]>,
    /// The robot's own shape in the first arm's pose, where it is drawn (the arms are then
    /// thin lines through it).
    pub shape: Option<ShapePose>,
}

/// A robot's shape and where its bodies are: the base's frame, then each moving body's.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapePose {
    pub mesh: Arc<BodyMesh>,
    pub bodies: Vec<Frame3>,
}

/// A path in task space as a line of one colour, and a disc where its point should be now.
#[derive(Debug, Clone, PartialEq)]
pub struct ToolPathLine {
    /// World points, m, in order along the path.
    pub points: Vec<[f64; 3]>,
    pub target: [f64; 3],
    pub color: egui::Color32,
    /// Half the line's width, m; the target's disc is three times that.
    pub radius: f64,
    /// In follow mode, where the hand puts the target (drawn as a ring the disc follows).
    pub goal: Option<[f64; 3]>,
}

/// A push drawn as an arrow: from the grabbed point toward where the pointer pulls it, m, and
/// the force it makes, N.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PushArrow {
    pub from: [f64; 3],
    pub to: [f64; 3],
    pub newtons: f64,
}

/// A segment of the scene (a point, where its ends meet) with a radius and an unmultiplied
/// colour: what both views turn into their capsules.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    pub a: [f64; 3],
    pub b: [f64; 3],
    pub radius: f64,
    pub color: [f32; 4],
}

impl ArmPose {
    /// Its links, base to tip.
    pub fn links(&self) -> impl Iterator<Item = Piece> + '_ {
        let color = rgba(self.color);
        self.points.windows(2).map(move |pair| Piece {
            a: pair[0],
            b: pair[1],
            radius: self.link_radius,
            color,
        })
    }

    /// Discs at its points after the first `skip`, light grey, then a smaller one at its tip in
    /// its colour; none where it has no joint radius.
    pub fn joints(&self, skip: usize) -> impl Iterator<Item = Piece> + '_ {
        let color = rgba(self.color);
        let disc = |p: [f64; 3], radius: f64, color| Piece {
            a: p,
            b: p,
            radius,
            color,
        };
        let (tip, inner) = match self.points.split_last() {
            Some((tip, inner)) if self.joint_radius > 0.0 => (Some(*tip), inner),
            _ => (None, &[][..]),
        };
        let grey = [0.82, 0.84, 0.88, color[3]];
        let inner = inner.iter().skip(skip);
        inner
            .map(move |&p| disc(p, self.joint_radius, grey))
            .chain(tip.map(|p| disc(p, 0.6 * self.joint_radius, color)))
    }
}

impl Trail {
    /// Its segments, oldest first, each more opaque than the one before.
    pub fn pieces(&self) -> impl Iterator<Item = Piece> + '_ {
        let segments = self.points.len().saturating_sub(1).max(1) as f32;
        let [r, g, b, a] = rgba(self.color);
        self.points
            .windows(2)
            .enumerate()
            .map(move |(k, pair)| Piece {
                a: pair[0],
                b: pair[1],
                radius: self.radius,
                color: [r, g, b, a * (k + 1) as f32 / segments],
            })
    }
}

impl ToolPathLine {
    /// Its segments, then the target's disc.
    pub fn pieces(&self) -> impl Iterator<Item = Piece> + '_ {
        let color = rgba(self.color);
        let line = self.points.windows(2).map(move |pair| Piece {
            a: pair[0],
            b: pair[1],
            radius: self.radius,
            color,
        });
        line.chain(std::iter::once(Piece {
            a: self.target,
            b: self.target,
            radius: 3.0 * self.radius,
            color,
        }))
    }
}

/// The view's background.
pub const BACKGROUND: egui::Color32 = egui::Color32::from_rgb(24, 27, 33);

pub fn rgba(color: egui::Color32) -> [f32; 4] {
    // Unmultiplied: the shader premultiplies.
    let [r, g, b, a] = color.to_srgba_unmultiplied();
    [r, g, b, a].map(|c| c as f32 / 255.0)
}
