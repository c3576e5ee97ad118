//! The arm view: arms, a ghost pose and end-effector trails, drawn by a custom wgpu
//! pipeline (capsule impostors, `arm.wgsl`) through egui_wgpu's `CallbackTrait`, as in egui's
//! `custom3d_wgpu` demo. Mouse or touch: drag to pan, scroll or pinch to zoom, double-click or
//! double-tap to reset. Without a
//! wgpu renderer (a test harness with no GPU) the same scene is drawn with egui's painter.
//!
//! It draws an [`ArmScene`] of plain values and knows nothing of simulations or of the app,
//! which builds the scene (as rerun's `re_renderer` knows nothing of its viewer).
//!
//! A planar arm needs no depth buffer (egui's render pass has none): the scene is drawn back to
//! front, the shading gives the links and joints their depth. A spatial arm is drawn with one,
//! offscreen ([`super::spatial_view`]).

use super::gesture;
use super::gpu::{self, Capsule};
use super::scene::{ArmPose, ArmScene, BACKGROUND, ToolPathLine, Trail, rgba};
use super::spatial_view::{self, Orbit};
use eframe::egui;
use eframe::egui_wgpu::{self, wgpu};

/// GPU resources, created once and kept in egui_wgpu's callback resources.
struct ArmResources {
    pipeline: wgpu::RenderPipeline,
    view: gpu::Uniform,
    vertices: gpu::Vertices<gpu::CapsuleVertex>,
}

/// Creates the pipeline for the window's format and stores it for the callbacks.
pub fn register(render_state: &egui_wgpu::RenderState) {
    let device = &render_state.device;
    let shader = gpu::shader(device, "fuzzyarm arm shader", gpu::ARM_SHADER);
    let view = gpu::Uniform::new::<gpu::ScreenUniform>(device, "fuzzyarm view");
    let format = render_state.target_format;
    let pipeline = gpu::capsule_pipeline(device, ("fuzzyarm arm", &shader), &view, format, None);
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(ArmResources {
            pipeline,
            view,
            vertices: gpu::Vertices::new(device, "fuzzyarm capsules"),
        });
    spatial_view::register(render_state);
}

/// One frame's scene for the GPU.
struct ArmCallback {
    view: gpu::ScreenUniform,
    capsules: Vec<Capsule>,
}

impl gpu::ViewFrame for ArmCallback {
    type Resources = ArmResources;

    fn prepare(&self, gpu: gpu::Prepare<'_>, arm: &mut ArmResources) {
        arm.vertices.list.clear();
        arm.vertices.push_quads(&self.capsules);
        arm.vertices.upload(gpu.device, gpu.queue);
        (gpu.queue).write_buffer(&arm.view.buffer, 0, bytemuck::bytes_of(&self.view));
    }

    fn paint(&self, pass: &mut wgpu::RenderPass<'static>, arm: &ArmResources) {
        if arm.vertices.list.is_empty() {
            return;
        }
        pass.set_pipeline(&arm.pipeline);
        pass.set_bind_group(0, &arm.view.group, &[]);
        pass.set_vertex_buffer(0, arm.vertices.buffer.slice(..));
        pass.draw(0..arm.vertices.list.len() as u32, 0..1);
    }
}

/// Zoom and pan of the planar view, the orbit camera of the spatial one.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmView {
    /// World point at the centre of the planar view, m.
    pub centre: [f64; 2],
    /// 1 = the whole reach fits.
    pub zoom: f64,
    /// The spatial view's camera.
    pub orbit: Orbit,
    /// The reach the orbit camera was last reset for (a new arm resets it).
    orbit_reach: f64,
    /// Whether a wgpu renderer registered the pipeline.
    pub gpu: bool,
    /// While a push holds the arm: the grabbed point's view depth.
    grabbed: Option<f64>,
    /// While a drag moves the tool's path: the target's view depth and where the drag began.
    target_held: Option<(f64, [f64; 3])>,
    /// The frame's move of the tool's path: the offset (world, m), and whether it was let go
    /// (the caller then moves the path by it).
    pub path_moved: Option<([f64; 3], bool)>,
    /// How the last frame mapped the world to the view.
    pub map: Option<gesture::ViewMap>,
    /// What the keys asked since the last frame (`ArmView::key`), and whether a push by keys
    /// holds the tool.
    keys: Keyed,
}

/// What a key asks of the arm view, in the view's own directions (right, up).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ArmKey {
    /// Turn a spatial arm's camera (pan a planar view) by a step each way.
    Turn { right: f64, up: f64 },
    /// Zoom in (a factor above 1) or out.
    Zoom(f64),
    /// Pull the first run's tool along the view's right and up while held.
    Push { right: f64, up: f64 },
}

/// The keys' asks gathered for the next frame.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Keyed {
    turn: [f64; 2],
    /// The zoom's factor (1: none asked).
    zoom: f64,
    push: Option<[f64; 2]>,
    /// A push by keys holds the tool, at this view depth.
    pushing: Option<f64>,
}

impl Default for Keyed {
    fn default() -> Self {
        Self {
            turn: [0.0; 2],
            zoom: 1.0,
            push: None,
            pushing: None,
        }
    }
}

/// A held turn key turns the camera this much a frame, rad (a planar view pans this
/// fraction of the reach).
const TURN_STEP: f64 = 0.04;
/// A push key pulls the tool toward a point this far from it on the screen, points: the
/// push's spring stretched as a short pointer drag stretches it.
const PUSH_POINTS: f64 = 60.0;

impl Default for ArmView {
    fn default() -> Self {
        Self {
            centre: [0.0, 0.0],
            zoom: 1.0,
            orbit: Orbit::default(),
            orbit_reach: 0.0,
            gpu: false,
            grabbed: None,
            target_held: None,
            path_moved: None,
            map: None,
            keys: Keyed::default(),
        }
    }
}

/// Straight pieces of the reach circle: at 96 a circle of 300 points' radius strays 0.16 points.
const CIRCLE_SEGMENTS: usize = 96;

/// The scene as capsules, back to front: base, ghost, ghost arms, trails, links (in the arms' order, so
/// thicker arms drawn first show as rings around coincident thinner ones), joints and tips.
pub fn capsules(scene: &ArmScene) -> Vec<Capsule> {
    let reach = scene.reach as f32;
    let mut capsules = vec![Capsule {
        a: [-0.08 * reach, -0.02 * reach, 0.0],
        b: [0.08 * reach, -0.02 * reach, 0.0],
        radius: 0.04 * reach,
        color: [0.35, 0.37, 0.42, 1.0],
        shading: 1.0,
        lift: 0.0,
    }];
    let lit = |piece| Capsule::lit(piece, 0.0);
    let behind = scene.ghost.iter().chain(&scene.ghost_arms);
    capsules.extend(behind.flat_map(ArmPose::links).map(lit));
    capsules.extend(scene.trails.iter().flat_map(Trail::pieces).map(lit));
    capsules.extend(
        scene
            .tool_path
            .iter()
            .flat_map(ToolPathLine::pieces)
            .map(lit),
    );
    capsules.extend(scene.arms.iter().flat_map(ArmPose::links).map(lit));
    capsules.extend(scene.arms.iter().flat_map(|arm| arm.joints(0)).map(lit));
    capsules
}

impl ArmView {
    /// The view's widget id (one arm view a frame).
    pub fn id() -> egui::Id {
        egui::Id::unique("fuzzyarm arm view")
    }

    /// Pixels (points) per metre in a rectangle.
    fn points_per_metre(&self, rect: egui::Rect, reach: f64) -> f64 {
        rect.width().min(rect.height()) as f64 / (2.3 * reach) * self.zoom
    }

    /// Draws `scene` in all of `ui`'s space: a drag pans (turns a spatial arm), a wheel or a
    /// pinch zooms, a double click resets, and a Ctrl-drag (Cmd-drag) that starts on an arm
    /// pushes it. Returns the view's response (its rectangle) and the push asked, if any.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        scene: &ArmScene,
    ) -> (egui::Response, Option<gesture::PushGesture>) {
        let size = ui.available_size();
        let (rect, _) = ui.allocate_exact_size(size, egui::Sense::hover());
        // One id, so the keys can tell when the view has the focus: a click or a drag gives
        // it, Tab reaches it.
        let response = ui.interact(rect, Self::id(), egui::Sense::click_and_drag());
        if response.clicked() || response.drag_started() {
            response.request_focus();
        }
        // In focus it keeps the arrow keys (the app's: a step), as Tab still leaves it.
        if response.has_focus() {
            let arrows = egui::EventFilter {
                horizontal_arrows: true,
                vertical_arrows: true,
                ..Default::default()
            };
            ui.memory_mut(|m| m.set_focus_lock_filter(Self::id(), arrows));
        }
        let reach = scene.reach;
        if reach <= 0.0 {
            return (response, None);
        }
        let painter = ui.painter_at(rect);
        if scene.spatial {
            // A new arm: the camera fits it (and its path) as it stands.
            if self.orbit_reach != reach {
                self.orbit.fit(rect, reach, scene);
                self.orbit_reach = reach;
            }
            let map = self.orbit.view_map(rect, reach);
            let keyed = self.keyed(&map, scene);
            let (push, free) = self.pointer_gestures(ui, &response, &map, scene);
            let push = push.or(keyed);
            if free {
                self.orbit.interact(ui, &response, rect, reach);
            }
            // A double click fits again, next frame (the scene then carries what to fit).
            if response.double_clicked() {
                self.orbit_reach = 0.0;
            }
            spatial_view::paint(ui, &painter, rect, &self.orbit, scene, self.gpu);
            let map = self.orbit.view_map(rect, reach);
            self.overlay(&painter, &map, scene);
            self.map = Some(map);
            return (response, push);
        }
        let map = gesture::ViewMap::planar(rect, self.points_per_metre(rect, reach), self.centre);
        let keyed = self.keyed(&map, scene);
        let (push, free) = self.pointer_gestures(ui, &response, &map, scene);
        let push = push.or(keyed);
        if free {
            self.interact(ui, &response, rect, reach);
        }
        let ppm = self.points_per_metre(rect, reach);
        let capsules = capsules(scene);
        if self.gpu {
            self.paint_gpu(ui, &painter, rect, ppm, reach, capsules);
        } else {
            // With wgpu the background is the first capsule, flat and covering the view:
            // egui's fill samples its font texture at every pixel, which costs a software
            // renderer more than the whole arm (34 ms a frame in SwiftShader at 1400x900).
            painter.rect_filled(rect, 4.0, BACKGROUND);
            self.paint_cpu(&painter, rect, ppm, reach, &capsules);
        }
        let map = gesture::ViewMap::planar(rect, ppm, self.centre);
        self.overlay(&painter, &map, scene);
        self.map = Some(map);
        (response, push)
    }

    /// The pointer's drags on the scene, first that of the tool path's target, else a push:
    /// the push asked, and whether neither took the pointer (the view then turns or pans).
    fn pointer_gestures(
        &mut self,
        ui: &egui::Ui,
        response: &egui::Response,
        map: &gesture::ViewMap,
        scene: &ArmScene,
    ) -> (Option<gesture::PushGesture>, bool) {
        self.path_moved = gesture::drag_target(ui, response, map, scene, &mut self.target_held);
        if self.path_moved.is_some() {
            return (None, false);
        }
        let push = gesture::push(ui, response, map, scene, &mut self.grabbed);
        let free = push.is_none();
        (push, free)
    }

    /// Gathers what a key asks, for the next frame (the root applies the key map's actions
    /// after the view has drawn).
    pub fn key(&mut self, key: ArmKey) {
        let keys = &mut self.keys;
        match key {
            ArmKey::Turn { right, up } => {
                keys.turn[0] += right;
                keys.turn[1] += up;
            }
            ArmKey::Zoom(factor) => keys.zoom *= factor,
            ArmKey::Push { right, up } => {
                let [r, u] = keys.push.unwrap_or_default();
                keys.push = Some([r + right, u + up]);
            }
        }
    }

    /// Carries out the keys' turn and zoom; the push they ask as a gesture on the first run's
    /// tool: grabbed when a push key goes down, pulled while held, let go when none is.
    fn keyed(&mut self, map: &gesture::ViewMap, scene: &ArmScene) -> Option<gesture::PushGesture> {
        let keys = std::mem::take(&mut self.keys);
        let [right, up] = keys.turn;
        if scene.spatial {
            self.orbit.turn(-right * TURN_STEP, up * TURN_STEP);
        } else {
            let step = TURN_STEP * scene.reach / self.zoom;
            self.centre = [self.centre[0] + right * step, self.centre[1] + up * step];
        }
        if keys.zoom != 1.0 {
            let zoom = if scene.spatial {
                &mut self.orbit.zoom
            } else {
                &mut self.zoom
            };
            gesture::zoom_by(zoom, keys.zoom);
        }
        let tool = scene.arms.first().and_then(|arm| {
            let segment = arm.points.len().checked_sub(2)?;
            Some((segment, *arm.points.last()?))
        });
        match (keys.push, keys.pushing, tool) {
            (Some(_), None, Some((segment, at))) => {
                self.keys.pushing = Some(map.to_view(at)[2]);
                Some(gesture::PushGesture::Grab {
                    arm: 0,
                    segment,
                    at,
                })
            }
            (Some([r, u]), Some(depth), Some((_, at))) => {
                self.keys.pushing = Some(depth);
                let from = map.to_screen(at);
                let pulled = from + egui::vec2(r as f32, -u as f32) * PUSH_POINTS as f32;
                Some(gesture::PushGesture::Pull {
                    target: map.from_screen(pulled, depth),
                })
            }
            (None, Some(_), _) => Some(gesture::PushGesture::Release),
            _ => None,
        }
    }

    /// Whether the next frame fits the camera to a spatial arm of `reach` (a new arm, or a
    /// double click): the scene must then carry its extent.
    pub fn will_fit(&self, reach: f64) -> bool {
        self.orbit_reach != reach
    }

    /// How the planar view maps the world to `rect` for an arm of `reach`.
    pub fn planar_map(&self, rect: egui::Rect, reach: f64) -> gesture::ViewMap {
        gesture::ViewMap::planar(rect, self.points_per_metre(rect, reach), self.centre)
    }

    /// What goes over the arm: the push's arrow, the tool's path where a drag is moving it,
    /// the legend.
    fn overlay(&self, painter: &egui::Painter, map: &gesture::ViewMap, scene: &ArmScene) {
        if let Some(arrow) = &scene.push {
            gesture::paint_push(painter, map, arrow);
        }
        match &scene.tool_path {
            Some(path) if path.goal.is_some() => gesture::paint_goal(painter, map, path),
            Some(path) => {
                if let Some((offset, false)) = self.path_moved {
                    gesture::paint_moved_path(painter, map, path, offset);
                }
            }
            None => {}
        }
        legend(painter, map.rect, scene);
        if painter.ctx().memory(|m| m.focused()) == Some(Self::id()) {
            let stroke = egui::Stroke::new(2.0, egui::Color32::from_rgb(120, 170, 255));
            painter.rect_stroke(map.rect.shrink(1.0), 4.0, stroke, egui::StrokeKind::Inside);
        }
    }

    /// Pan by a drag, zoom by a wheel or a pinch, reset by a double click.
    fn interact(&mut self, ui: &egui::Ui, response: &egui::Response, rect: egui::Rect, reach: f64) {
        let ppm = self.points_per_metre(rect, reach);
        if response.dragged() {
            let delta = response.drag_delta();
            self.centre[0] -= delta.x as f64 / ppm;
            self.centre[1] += delta.y as f64 / ppm;
        }
        gesture::zoom(ui, response, &mut self.zoom);
        if response.double_clicked() {
            self.zoom = 1.0;
            self.centre = [0.0, 0.0];
        }
    }

    /// The scene as capsules in the view's own pipeline, over a background stadium, the reach
    /// circle and the horizontal axis drawn as flat capsules.
    fn paint_gpu(
        &self,
        ui: &egui::Ui,
        painter: &egui::Painter,
        rect: egui::Rect,
        ppm: f64,
        reach: f64,
        mut capsules: Vec<Capsule>,
    ) {
        let (half_width, half_height) = (
            f64::from(rect.width()) / 2.0 / ppm,
            f64::from(rect.height()) / 2.0 / ppm,
        );
        // The background: a stadium around the view's horizontal midline, wider than its
        // diagonal. Then the reach circle and the horizontal axis as flat capsules of one
        // point's width, so they are drawn over it.
        let [x, y] = self.centre;
        let flat = |a, b, radius, color| Capsule::flat(a, b, radius, rgba(color));
        let half_point = 0.5 / ppm;
        let mut underlay = vec![
            flat(
                [x - half_width, y],
                [x + half_width, y],
                2.0 * half_width.hypot(half_height),
                BACKGROUND,
            ),
            flat(
                [-reach * 1.1, 0.0],
                [reach * 1.1, 0.0],
                half_point,
                AXIS_COLOR,
            ),
        ];
        let on_circle = |k: usize| {
            let angle = std::f64::consts::TAU * k as f64 / CIRCLE_SEGMENTS as f64;
            [reach * angle.cos(), reach * angle.sin()]
        };
        underlay.extend(
            (0..CIRCLE_SEGMENTS)
                .map(|k| flat(on_circle(k), on_circle(k + 1), half_point, CIRCLE_COLOR)),
        );
        capsules.splice(0..0, underlay);
        let pixels_per_point = f64::from(ui.ctx().pixels_per_point());
        let view = gpu::ScreenUniform::new(rect, self.centre, ppm, pixels_per_point);
        gpu::add_frame(painter, rect, ArmCallback { view, capsules });
    }

    /// The scene with egui's painter, where no wgpu renderer is.
    fn paint_cpu(
        &self,
        painter: &egui::Painter,
        rect: egui::Rect,
        ppm: f64,
        reach: f64,
        capsules: &[Capsule],
    ) {
        let to_screen = |p: [f64; 2]| {
            rect.center()
                + egui::vec2(
                    ((p[0] - self.centre[0]) * ppm) as f32,
                    (-(p[1] - self.centre[1]) * ppm) as f32,
                )
        };
        painter.circle_stroke(
            to_screen([0.0, 0.0]),
            (reach * ppm) as f32,
            egui::Stroke::new(1.0, CIRCLE_COLOR),
        );
        painter.line_segment(
            [
                to_screen([-reach * 1.1, 0.0]),
                to_screen([reach * 1.1, 0.0]),
            ],
            egui::Stroke::new(1.0, AXIS_COLOR),
        );
        for c in capsules {
            let color = egui::Color32::from_rgba_unmultiplied(
                (c.color[0] * 255.0) as u8,
                (c.color[1] * 255.0) as u8,
                (c.color[2] * 255.0) as u8,
                (c.color[3] * 255.0) as u8,
            );
            let (a, b) = (
                to_screen([c.a[0] as f64, c.a[1] as f64]),
                to_screen([c.b[0] as f64, c.b[1] as f64]),
            );
            let width = 2.0 * c.radius * ppm as f32;
            painter.line_segment([a, b], egui::Stroke::new(width, color));
            painter.circle_filled(a, width / 2.0, color);
            painter.circle_filled(b, width / 2.0, color);
        }
    }
}

/// The scene's lines of text at the view's top left.
fn legend(painter: &egui::Painter, rect: egui::Rect, scene: &ArmScene) {
    // Wrapped at the view's width, so a narrow view keeps its hints inside.
    let wrap = (rect.width() - 16.0).max(40.0);
    let mut y = 6.0;
    for (k, (text, color)) in scene.legend.iter().enumerate() {
        let font = egui::FontId::proportional(12.0);
        let galley = painter.layout(text.clone(), font, *color, wrap);
        let height = galley.size().y;
        painter.galley(rect.left_top() + egui::vec2(8.0, y), galley, *color);
        y += height + if k == 0 { 4.0 } else { 1.0 };
    }
}

/// The reach circle's and the horizontal axis's colours.
const CIRCLE_COLOR: egui::Color32 = egui::Color32::from_gray(55);
const AXIS_COLOR: egui::Color32 = egui::Color32::from_gray(50);
