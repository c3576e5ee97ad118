//! What both arm views do with the pointer alike.

use super::scene::{ArmScene, PushArrow};
use eframe::egui;

/// Zooms by a wheel, or a pinch on a touch screen (egui's zoom delta; also ctrl + wheel), over
/// the view, within 0.2 to 20 times the view that fits the reach.
pub fn zoom(ui: &egui::Ui, response: &egui::Response, zoom: &mut f64) {
    if !response.hovered() {
        return;
    }
    let (scroll, pinch) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
    let factor = (f64::from(scroll) * 0.003).exp() * f64::from(pinch);
    if factor != 1.0 {
        zoom_by(zoom, factor);
    }
}

/// Zooms by `factor`, within a fifth and twenty times the view that fits the arm.
pub fn zoom_by(zoom: &mut f64, factor: f64) {
    *zoom = (*zoom * factor).clamp(0.2, 20.0);
}

/// How a view maps the world (m) to its screen: view coordinates (x right, y up, depth away
/// from the viewer) about the world point `origin`, `points_per_metre` points a metre about the
/// middle of `rect`. The planar view looks along -z; the spatial one by its orbit's axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewMap {
    pub rect: egui::Rect,
    pub points_per_metre: f64,
    pub origin: [f64; 3],
    /// Right, up and forward in world coordinates.
    pub axes: [[f64; 3]; 3],
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

impl ViewMap {
    /// The planar view, centred on `centre` of the x-y plane.
    pub fn planar(rect: egui::Rect, points_per_metre: f64, centre: [f64; 2]) -> Self {
        Self {
            rect,
            points_per_metre,
            origin: [centre[0], centre[1], 0.0],
            axes: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]],
        }
    }

    /// A world point in view coordinates.
    pub fn to_view(&self, p: [f64; 3]) -> [f64; 3] {
        let relative = [0, 1, 2].map(|k| p[k] - self.origin[k]);
        self.axes.map(|axis| dot(relative, axis))
    }

    /// A point of view coordinates in the world.
    pub fn to_world(&self, v: [f64; 3]) -> [f64; 3] {
        [0, 1, 2].map(|k| self.origin[k] + (0..3).map(|a| v[a] * self.axes[a][k]).sum::<f64>())
    }

    pub fn to_screen(&self, p: [f64; 3]) -> egui::Pos2 {
        let [x, y, _] = self.to_view(p);
        let ppm = self.points_per_metre;
        self.rect.center() + egui::vec2((x * ppm) as f32, (-y * ppm) as f32)
    }

    /// The world point under `pos` at view depth `depth`.
    pub fn from_screen(&self, pos: egui::Pos2, depth: f64) -> [f64; 3] {
        let offset = pos - self.rect.center();
        let ppm = self.points_per_metre;
        let view = [f64::from(offset.x) / ppm, -f64::from(offset.y) / ppm, depth];
        self.to_world(view)
    }
}

/// What the pointer asks of the arm: grab a point, pull it toward a target, let go. Points are
/// in world coordinates, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PushGesture {
    /// The scene's arm `arm` grabbed on its segment `segment` (from its point `segment` to the
    /// next) at `at`.
    Grab {
        arm: usize,
        segment: usize,
        at: [f64; 3],
    },
    /// Where the pointer pulls the grabbed point toward.
    Pull {
        target: [f64; 3],
    },
    Release,
}

/// The segment of the scene's arms under `pos` (within its radius and a few points), the
/// nearest to the viewer where several are: the arm, the segment, the point on its axis.
pub fn pick(scene: &ArmScene, map: &ViewMap, pos: egui::Pos2) -> Option<(usize, usize, [f64; 3])> {
    const SLACK_POINTS: f64 = 4.0;
    let ppm = map.points_per_metre;
    let pointer = {
        let offset = pos - map.rect.center();
        [f64::from(offset.x) / ppm, -f64::from(offset.y) / ppm]
    };
    let mut best: Option<(f64, usize, usize, [f64; 3])> = None;
    // A spatial arm's first segment is the base's post, which does not move.
    let first = usize::from(scene.spatial);
    for (k, arm) in scene.arms.iter().enumerate() {
        for (s, pair) in arm.points.windows(2).enumerate().skip(first) {
            let (a, b) = (map.to_view(pair[0]), map.to_view(pair[1]));
            let along = [b[0] - a[0], b[1] - a[1]];
            let length2 = along[0] * along[0] + along[1] * along[1];
            let u = if length2 > 0.0 {
                (((pointer[0] - a[0]) * along[0] + (pointer[1] - a[1]) * along[1]) / length2)
                    .clamp(0.0, 1.0)
            } else {
                0.0
            };
            let nearest = [0, 1, 2].map(|i| a[i] + u * (b[i] - a[i]));
            let distance = (pointer[0] - nearest[0]).hypot(pointer[1] - nearest[1]);
            if distance > arm.link_radius + SLACK_POINTS / ppm {
                continue;
            }
            if best.is_none_or(|(depth, ..)| nearest[2] < depth) {
                let world = [0, 1, 2].map(|i| pair[0][i] + u * (pair[1][i] - pair[0][i]));
                best = Some((nearest[2], k, s, world));
            }
        }
    }
    best.map(|(_, arm, segment, at)| (arm, segment, at))
}

/// A drag that starts on an arm with Ctrl (Cmd on a Mac) held, or a long press on it on a
/// touch screen, grabs it and pulls it until the button or the finger lifts; `grabbed` keeps the
/// grabbed point's view depth meanwhile (the pointer pulls in the plane through it that faces
/// the viewer). Other drags are left to turning and panning. (egui ends a drag at a long press,
/// so a push follows the pointer itself, not the view's drag.)
pub fn push(
    ui: &egui::Ui,
    response: &egui::Response,
    map: &ViewMap,
    scene: &ArmScene,
    grabbed: &mut Option<f64>,
) -> Option<PushGesture> {
    let (command, origin, down, latest) = pointer_now(ui);
    if grabbed.is_some() && !down {
        *grabbed = None;
        return Some(PushGesture::Release);
    }
    if let (Some(depth), Some(pos)) = (*grabbed, latest) {
        return Some(PushGesture::Pull {
            target: map.from_screen(pos, depth),
        });
    }
    if (response.drag_started() && command) || response.long_touched() {
        // Where the press began, not where the drag was first noticed.
        let pos = origin.or(response.interact_pointer_pos())?;
        let (arm, segment, at) = pick(scene, map, pos)?;
        *grabbed = Some(map.to_view(at)[2]);
        return Some(PushGesture::Grab { arm, segment, at });
    }
    None
}

/// Whether Ctrl (Cmd) is held, where the press began, whether the primary button is down,
/// where the pointer is.
fn pointer_now(ui: &egui::Ui) -> (bool, Option<egui::Pos2>, bool, Option<egui::Pos2>) {
    ui.input(|i| {
        let pointer = &i.pointer;
        (
            i.modifiers.command,
            pointer.press_origin(),
            pointer.primary_down(),
            pointer.latest_pos(),
        )
    })
}

/// How near the tool path's target disc a drag must start to move the path, points.
const TARGET_REACH: f32 = 14.0;

/// A plain drag (no modifier) that starts on the tool path's target moves the path with the
/// pointer, in the plane through the target that faces the viewer; `held` keeps the target's
/// view depth and where the drag took it from. Returns the offset so far (world, m) and
/// whether the button was let go (the path then moves there).
pub fn drag_target(
    ui: &egui::Ui,
    response: &egui::Response,
    map: &ViewMap,
    scene: &ArmScene,
    held: &mut Option<(f64, [f64; 3])>,
) -> Option<([f64; 3], bool)> {
    let (command, origin, down, latest) = pointer_now(ui);
    if held.is_none() && response.drag_started() && !command {
        let target = scene.tool_path.as_ref()?.target;
        let pos = origin.or(response.interact_pointer_pos())?;
        if map.to_screen(target).distance(pos) <= TARGET_REACH {
            let depth = map.to_view(target)[2];
            *held = Some((depth, map.from_screen(pos, depth)));
        }
    }
    let (depth, start) = (*held)?;
    let now = latest.map_or(start, |pos| map.from_screen(pos, depth));
    let offset = std::array::from_fn(|k| now[k] - start[k]);
    if !down {
        *held = None;
    }
    Some((offset, !down))
}

/// The tool's path where a drag is taking it: its outline moved by `offset`, and its target.
pub fn paint_moved_path(
    painter: &egui::Painter,
    map: &ViewMap,
    path: &super::scene::ToolPathLine,
    offset: [f64; 3],
) {
    let moved = |p: &[f64; 3]| map.to_screen(std::array::from_fn(|k| p[k] + offset[k]));
    let color = egui::Color32::from_rgb(250, 215, 120);
    let points: Vec<egui::Pos2> = path.points.iter().map(moved).collect();
    painter.add(egui::Shape::dashed_line(
        &points,
        egui::Stroke::new(1.5, color),
        6.0,
        4.0,
    ));
    painter.circle_stroke(moved(&path.target), 6.0, egui::Stroke::new(2.0, color));
}

/// A followed target's goal, where the hand puts it: a ring, joined to the disc that follows.
pub fn paint_goal(painter: &egui::Painter, map: &ViewMap, path: &super::scene::ToolPathLine) {
    let Some(goal) = path.goal else {
        return;
    };
    let color = egui::Color32::from_rgb(250, 215, 120);
    let (at, disc) = (map.to_screen(goal), map.to_screen(path.target));
    painter.add(egui::Shape::dashed_line(
        &[disc, at],
        egui::Stroke::new(1.0, color),
        4.0,
        3.0,
    ));
    painter.circle_stroke(at, 8.0, egui::Stroke::new(2.0, color));
}

/// The push drawn as an arrow from the grabbed point toward the pointer, with its force in N.
pub fn paint_push(painter: &egui::Painter, map: &ViewMap, arrow: &PushArrow) {
    let (from, to) = (map.to_screen(arrow.from), map.to_screen(arrow.to));
    let color = egui::Color32::from_rgb(255, 196, 64);
    painter.arrow(from, to - from, egui::Stroke::new(2.5, color));
    painter.circle_filled(from, 4.0, color);
    painter.text(
        to + egui::vec2(8.0, -8.0),
        egui::Align2::LEFT_BOTTOM,
        format!("{:.1} N", arrow.newtons),
        egui::FontId::proportional(13.0),
        color,
    );
}
