//! The arm view of a spatial arm: the same capsule impostors as the planar view, seen by an
//! orthographic orbit camera, drawn with a depth buffer of their own in an offscreen pass that
//! is then composited into egui's render pass (egui's pass has no depth attachment). The
//! ground is a grid on z = 0. Opaque capsules write depth; translucent ones (the ghost pose,
//! pinned designs, trails) are tested against it and drawn back to front after them.
//!
//! Without a wgpu renderer (a test harness) the capsules are projected on the CPU and painted
//! back to front by their depth.

use super::gesture;
use super::gpu::{self, Capsule};
use super::mesh::{BodyMesh, Frame3, MESH_BODIES, MeshVertex};
use super::scene::{ArmPose, ArmScene, BACKGROUND, ToolPathLine, Trail, rgba};
use eframe::egui;
use eframe::egui_wgpu::{self, wgpu};
use std::sync::Arc;

/// The camera as `arm3d.wgsl` reads it.
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
struct CameraUniform {
    right: [f32; 4],
    up: [f32; 4],
    forward: [f32; 4],
    target: [f32; 4],
    screen: gpu::ScreenUniform,
    depth_half_range: f32,
    pad: [f32; 3],
}

/// An orthographic camera orbiting a target point.
#[derive(Debug, Clone, PartialEq)]
pub struct Orbit {
    /// Angle about the world's z axis of the direction the camera looks from, rad.
    pub yaw: f64,
    /// Elevation of that direction above the ground, rad.
    pub pitch: f64,
    /// The point the camera turns about, m.
    pub target: [f64; 3],
    /// 1 = the whole reach fits.
    pub zoom: f64,
}

impl Default for Orbit {
    fn default() -> Self {
        Self {
            yaw: -0.9,
            pitch: 0.35,
            target: [0.0, 0.0, 0.0],
            zoom: 1.0,
        }
    }
}

type Vec3 = [f64; 3];

fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

impl Orbit {
    /// Turns the camera about its target by `yaw` and `pitch`, rad; the pitch stays short of
    /// looking straight down or up.
    pub fn turn(&mut self, yaw: f64, pitch: f64) {
        self.yaw += yaw;
        self.pitch = (self.pitch + pitch).clamp(-1.5, 1.5);
    }

    /// Right, up and forward (away from the viewer) in world coordinates.
    pub fn axes(&self) -> [Vec3; 3] {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        let from = [cp * cy, cp * sy, sp];
        let right = [-sy, cy, 0.0];
        let forward = from.map(|v| -v);
        // up = right x forward
        let up = [
            right[1] * forward[2] - right[2] * forward[1],
            right[2] * forward[0] - right[0] * forward[2],
            right[0] * forward[1] - right[1] * forward[0],
        ];
        [right, up, forward]
    }

    /// A world point in view coordinates relative to the target: x right, y up, depth away.
    pub fn project(&self, p: Vec3) -> Vec3 {
        let [right, up, forward] = self.axes();
        let relative = [
            p[0] - self.target[0],
            p[1] - self.target[1],
            p[2] - self.target[2],
        ];
        [
            dot(relative, right),
            dot(relative, up),
            dot(relative, forward),
        ]
    }

    fn points_per_metre(&self, rect: egui::Rect, reach: f64) -> f64 {
        rect.width().min(rect.height()) as f64 / (2.3 * reach) * self.zoom
    }

    /// How this camera maps the world to `rect`.
    pub fn view_map(&self, rect: egui::Rect, reach: f64) -> gesture::ViewMap {
        gesture::ViewMap {
            rect,
            points_per_metre: self.points_per_metre(rect, reach),
            origin: self.target,
            axes: self.axes(),
        }
    }

    /// The view at its start for an arm of `reach`: from the front and a little above, aimed
    /// at the middle of the arm's height.
    pub fn reset(&mut self, reach: f64) {
        *self = Self {
            target: [0.0, 0.0, 0.45 * reach],
            zoom: 1.3,
            ..Self::default()
        };
    }

    /// The start view (see [`Orbit::reset`]), aimed at the middle of what `scene` shows (its
    /// arms, where they are going and the tool's path) and zoomed so that it fills most of
    /// `rect`, below the legend.
    pub fn fit(&mut self, rect: egui::Rect, reach: f64, scene: &ArmScene) {
        self.reset(reach);
        self.target = [0.0; 3];
        let points = (scene.arms.iter().flat_map(|arm| arm.points.iter()))
            .chain(&scene.extent)
            .chain(scene.tool_path.iter().flat_map(|path| path.points.iter()));
        let (mut low, mut high) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in points {
            let [x, y, _] = self.project(*p);
            low = [low[0].min(x), low[1].min(y)];
            high = [high[0].max(x), high[1].max(y)];
        }
        if !(low[0].is_finite() && low[1].is_finite()) {
            self.reset(reach);
            return;
        }
        let [right, up, _] = self.axes();
        let (x, y) = (0.5 * (low[0] + high[0]), 0.5 * (low[1] + high[1]));
        // The legend takes some 20 points a line at the top; the rest is shared out.
        let legend = 20.0 * scene.legend.len() as f64;
        let (width, height) = (f64::from(rect.width()), f64::from(rect.height()));
        let room = [0.8 * width, (0.85 * height - legend).max(0.4 * height)];
        let size = [
            (high[0] - low[0]).max(0.05 * reach),
            (high[1] - low[1]).max(0.05 * reach),
        ];
        let wanted = (room[0] / size[0]).min(room[1] / size[1]);
        let unit = self.points_per_metre(rect, reach) / self.zoom;
        self.zoom = (wanted / unit).clamp(0.3, 8.0);
        // Aimed below the middle by half the legend, so the arm sits under it.
        let lift = 0.5 * legend / (unit * self.zoom);
        for k in 0..3 {
            self.target[k] = x * right[k] + (y + lift) * up[k];
        }
    }

    /// A drag turns the view, a shift-drag, a secondary-button drag or two fingers pan it, a
    /// wheel or a pinch zooms (the view's double click fits it again).
    pub fn interact(
        &mut self,
        ui: &egui::Ui,
        response: &egui::Response,
        rect: egui::Rect,
        reach: f64,
    ) {
        let ppm = self.points_per_metre(rect, reach);
        let (shift, touch) = ui.input(|i| (i.modifiers.shift, i.multi_touch()));
        let pan = |orbit: &mut Orbit, delta: egui::Vec2| {
            let [right, up, _] = orbit.axes();
            for k in 0..3 {
                orbit.target[k] -=
                    (f64::from(delta.x) * right[k] - f64::from(delta.y) * up[k]) / ppm;
            }
        };
        if let Some(touch) = touch {
            pan(self, touch.translation_delta);
        } else if response.dragged() {
            let delta = response.drag_delta();
            if shift || response.dragged_by(egui::PointerButton::Secondary) {
                pan(self, delta);
            } else {
                self.turn(-f64::from(delta.x) * 0.01, f64::from(delta.y) * 0.01);
            }
        }
        gesture::zoom(ui, response, &mut self.zoom);
    }
}

/// The capsules of a spatial scene: the opaque ones, and the translucent ones back to front.
/// With `shape` (the robot's shape is drawn), the arms are thin lines lifted through it, so
/// each controller's arm shows, and the shape stands for the base's post.
pub fn capsules(scene: &ArmScene, orbit: &Orbit, shape: bool) -> (Vec<Capsule>, Vec<Capsule>) {
    let reach = scene.reach;
    let mut opaque = grid(reach);
    let mut translucent = Vec::new();
    if !shape {
        // The base: a short post under the first joint.
        opaque.push(Capsule {
            a: [0.0, 0.0, -0.03 * reach as f32],
            b: [0.0, 0.0, 0.0],
            radius: 0.06 * reach as f32,
            color: [0.35, 0.37, 0.42, 1.0],
            shading: 1.0,
            lift: 0.0,
        });
    }
    let thickest = scene.arms.first().map_or(0.0, |arm| arm.link_radius);
    // A thinner arm's surface lifted toward the viewer, so it shows through a thicker one;
    // through the robot's shape (which reaches about twice as far from the joints' line as
    // the thickest capsule).
    let lifted = |arm: &ArmPose| {
        let through = if shape { 3.0 * thickest } else { 0.0 };
        (1.1 * (thickest - arm.link_radius) + through) as f32
    };
    let lit = |lift: f32| move |piece| Capsule::lit(piece, lift);
    let behind = scene.ghost.iter().chain(&scene.ghost_arms);
    let mut pieces: Vec<Capsule> = behind.flat_map(ArmPose::links).map(lit(0.0)).collect();
    for arm in &scene.arms {
        // The base's point is the post; the joints are the points between it and the tip.
        let thin = ArmPose {
            link_radius: SHAPE_LINES * arm.link_radius,
            joint_radius: SHAPE_LINES * arm.joint_radius,
            ..arm.clone()
        };
        let arm = if shape { &thin } else { arm };
        let whole = arm.links().chain(arm.joints(1));
        pieces.extend(whole.map(lit(lifted(arm))));
    }
    for capsule in pieces {
        if capsule.color[3] < 1.0 {
            translucent.push(capsule);
        } else {
            opaque.push(capsule);
        }
    }
    translucent.extend(scene.trails.iter().flat_map(Trail::pieces).map(lit(0.0)));
    translucent.extend(
        (scene.tool_path.iter())
            .flat_map(ToolPathLine::pieces)
            .map(lit(0.0)),
    );
    sort_back_to_front(&mut translucent, orbit);
    (opaque, translucent)
}

/// How thin the arms are drawn through the robot's shape, of their width without it.
const SHAPE_LINES: f64 = 0.3;

/// Farther capsules first, by the depth of their midpoint.
fn sort_back_to_front(capsules: &mut [Capsule], orbit: &Orbit) {
    let depth = |c: &Capsule| {
        let mid = [0, 1, 2].map(|k| 0.5 * f64::from(c.a[k] + c.b[k]));
        orbit.project(mid)[2]
    };
    capsules.sort_by(|x, y| depth(y).total_cmp(&depth(x)));
}

/// A ground grid on z = 0 under the arm, as flat lines.
fn grid(reach: f64) -> Vec<Capsule> {
    const CELLS: i32 = 8;
    let half = (1.2 * reach) as f32;
    let step = 2.0 * half / CELLS as f32;
    let width = 0.004 * reach as f32;
    let mut lines = Vec::new();
    for k in 0..=CELLS {
        let at = -half + k as f32 * step;
        let color = if k == CELLS / 2 {
            [0.30, 0.32, 0.37, 1.0]
        } else {
            [0.20, 0.22, 0.26, 1.0]
        };
        for (a, b) in [
            ([at, -half, 0.0], [at, half, 0.0]),
            ([-half, at, 0.0], [half, at, 0.0]),
        ] {
            lines.push(Capsule {
                a,
                b,
                radius: width,
                color,
                shading: 0.0,
                lift: 0.0,
            });
        }
    }
    lines
}

/// The offscreen picture and its depth, at the view's size in pixels.
struct Offscreen {
    size: [u32; 2],
    color: wgpu::TextureView,
    depth: wgpu::TextureView,
    composite: wgpu::BindGroup,
}

/// GPU resources of the spatial view, created once.
struct SpatialResources {
    opaque_pipeline: wgpu::RenderPipeline,
    translucent_pipeline: wgpu::RenderPipeline,
    composite_pipeline: wgpu::RenderPipeline,
    composite_layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    camera: gpu::Uniform,
    vertices: gpu::Vertices<gpu::CapsuleVertex>,
    format: wgpu::TextureFormat,
    offscreen: Option<Offscreen>,
    shape: ShapeResources,
}

/// The bodies' placements as `mesh.wgsl` reads them.
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
struct BodiesUniform {
    placements: [[f32; 16]; MESH_BODIES],
    srgb: f32,
    pad: [f32; 3],
}

/// What draws a robot's shape: its pipeline, the bodies' uniform, and the buffers of the last
/// shape drawn (its id, vertices, indices and their count).
struct ShapeResources {
    pipeline: wgpu::RenderPipeline,
    bodies: gpu::Uniform,
    buffers: Option<(u64, wgpu::Buffer, wgpu::Buffer, u32)>,
}

/// A shape's vertex: position, normal, colour (sRGB bytes) and body.
const MESH_VERTEX: (u64, &[wgpu::VertexAttribute]) = (
    std::mem::size_of::<MeshVertex>() as u64,
    &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Unorm8x4, 3 => Uint32],
);

impl ShapeResources {
    fn new(device: &wgpu::Device, camera: &gpu::Uniform, format: wgpu::TextureFormat) -> Self {
        let shader = gpu::shader(device, "fuzzyarm robot shape shader", gpu::MESH_SHADER);
        let bodies = gpu::Uniform::new::<BodiesUniform>(device, "fuzzyarm bodies");
        let pipeline = gpu::pipeline(
            device,
            &gpu::PipelineSpec {
                label: "fuzzyarm robot shape",
                shader: &shader,
                entry_points: ("vs_mesh", "fs_mesh"),
                bindings: &[&camera.layout, &bodies.layout],
                vertices: Some(MESH_VERTEX),
                format,
                depth_write: Some(true),
            },
        );
        Self {
            pipeline,
            bodies,
            buffers: None,
        }
    }

    /// The shape's buffers, made anew for a shape not drawn before; the bodies' placements.
    fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        (mesh, bodies): (&BodyMesh, &BodiesUniform),
    ) {
        use wgpu::util::DeviceExt as _;
        if self.buffers.as_ref().is_none_or(|b| b.0 != mesh.id) {
            let buffer = |label, contents: &[u8], usage| {
                device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some(label),
                    contents,
                    usage,
                })
            };
            let vertices = buffer(
                "fuzzyarm shape vertices",
                bytemuck::cast_slice(&mesh.vertices),
                wgpu::BufferUsages::VERTEX,
            );
            let indices = buffer(
                "fuzzyarm shape indices",
                bytemuck::cast_slice(&mesh.indices),
                wgpu::BufferUsages::INDEX,
            );
            self.buffers = Some((mesh.id, vertices, indices, mesh.indices.len() as u32));
        }
        queue.write_buffer(&self.bodies.buffer, 0, bytemuck::bytes_of(bodies));
    }

    fn draw(&self, pass: &mut wgpu::RenderPass<'_>, camera: &gpu::Uniform) {
        let Some((_, vertices, indices, count)) = &self.buffers else {
            return;
        };
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &camera.group, &[]);
        pass.set_bind_group(1, &self.bodies.group, &[]);
        pass.set_vertex_buffer(0, vertices.slice(..));
        pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(0..*count, 0, 0..1);
    }
}

/// Creates the spatial view's pipelines for the window's format.
pub fn register(render_state: &egui_wgpu::RenderState) {
    let device = &render_state.device;
    let format = render_state.target_format;
    let camera = gpu::Uniform::new::<CameraUniform>(device, "fuzzyarm camera");
    let shader = gpu::shader(device, "fuzzyarm 3-D arm shader", gpu::ARM3D_SHADER);
    // Into the offscreen target, writing depth (opaque) or testing against it (translucent).
    let capsules = |label, depth_write| {
        gpu::capsule_pipeline(device, (label, &shader), &camera, format, Some(depth_write))
    };
    let (composite_pipeline, composite_layout) = composite_pipeline(device, format);
    let shape = ShapeResources::new(device, &camera, format);
    let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("fuzzyarm composite"),
        ..Default::default()
    });
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(SpatialResources {
            opaque_pipeline: capsules("fuzzyarm 3-D opaque", true),
            translucent_pipeline: capsules("fuzzyarm 3-D translucent", false),
            composite_pipeline,
            composite_layout,
            sampler,
            camera,
            vertices: gpu::Vertices::new(device, "fuzzyarm 3-D capsules"),
            format,
            offscreen: None,
            shape,
        });
}

/// The pipeline that draws the offscreen picture into egui's pass, and its texture's layout.
fn composite_pipeline(
    device: &wgpu::Device,
    format: wgpu::TextureFormat,
) -> (wgpu::RenderPipeline, wgpu::BindGroupLayout) {
    let shader = gpu::shader(device, "fuzzyarm composite shader", gpu::COMPOSITE_SHADER);
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("fuzzyarm composite"),
        entries: &[
            wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: true },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            },
            wgpu::BindGroupLayoutEntry {
                binding: 1,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                count: None,
            },
        ],
    });
    let pipeline = gpu::pipeline(
        device,
        &gpu::PipelineSpec {
            label: "fuzzyarm composite",
            shader: &shader,
            entry_points: ("vs_composite", "fs_composite"),
            bindings: &[&layout],
            vertices: None,
            format,
            depth_write: None,
        },
    );
    (pipeline, layout)
}

impl SpatialResources {
    /// The offscreen targets at `size` pixels, made anew when the view's size changes.
    fn offscreen(&mut self, device: &wgpu::Device, size: [u32; 2]) -> &Offscreen {
        if self.offscreen.as_ref().is_none_or(|o| o.size != size) {
            let color = gpu::target(
                device,
                "fuzzyarm 3-D picture",
                size,
                self.format,
                wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
            );
            let depth = gpu::target(
                device,
                "fuzzyarm 3-D depth",
                size,
                gpu::DEPTH_FORMAT,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            );
            let composite = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("fuzzyarm composite"),
                layout: &self.composite_layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: wgpu::BindingResource::TextureView(&color),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: wgpu::BindingResource::Sampler(&self.sampler),
                    },
                ],
            });
            self.offscreen = Some(Offscreen {
                size,
                color,
                depth,
                composite,
            });
        }
        #[expect(clippy::unwrap_used, reason = "set just above")]
        self.offscreen.as_ref().unwrap()
    }
}

/// A robot's shape in one frame: its triangles and its bodies' placements.
struct ShapeFrame {
    mesh: Arc<BodyMesh>,
    bodies: BodiesUniform,
}

/// One frame of the spatial view for the GPU.
struct SpatialCallback {
    camera: CameraUniform,
    shape: Option<ShapeFrame>,
    opaque: Vec<Capsule>,
    translucent: Vec<Capsule>,
    /// The view's size in physical pixels.
    size: [u32; 2],
}

impl gpu::ViewFrame for SpatialCallback {
    type Resources = SpatialResources;

    fn prepare(&self, gpu: gpu::Prepare<'_>, view: &mut SpatialResources) {
        let gpu::Prepare {
            device,
            queue,
            encoder,
        } = gpu;
        view.vertices.list.clear();
        view.vertices.push_quads(&self.opaque);
        let opaque_vertices = view.vertices.list.len() as u32;
        view.vertices.push_quads(&self.translucent);
        // An sRGB target takes linear colours (the scene's are sRGB), as egui's own pass does.
        let srgb = view.format.is_srgb();
        if srgb {
            for vertex in &mut view.vertices.list {
                for channel in &mut vertex.capsule.color[..3] {
                    *channel = srgb_to_linear(*channel) as f32;
                }
            }
        }
        let total = view.vertices.list.len() as u32;
        view.vertices.upload(device, queue);
        if let Some(shape) = &self.shape {
            let bodies = BodiesUniform {
                srgb: if srgb { 1.0 } else { 0.0 },
                ..shape.bodies
            };
            view.shape.upload(device, queue, (&shape.mesh, &bodies));
        }
        queue.write_buffer(&view.camera.buffer, 0, bytemuck::bytes_of(&self.camera));
        // A clear colour is written as given: linear for an sRGB target, as is otherwise.
        let [r, g, b, _] = rgba(BACKGROUND).map(|c| {
            if srgb {
                srgb_to_linear(c)
            } else {
                f64::from(c)
            }
        });
        let offscreen = view.offscreen(device, self.size);
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("fuzzyarm 3-D arm"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &offscreen.color,
                resolve_target: None,
                depth_slice: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a: 1.0 }),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &offscreen.depth,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        if self.shape.is_some() {
            view.shape.draw(&mut pass, &view.camera);
        }
        pass.set_bind_group(0, &view.camera.group, &[]);
        pass.set_vertex_buffer(0, view.vertices.buffer.slice(..));
        pass.set_pipeline(&view.opaque_pipeline);
        pass.draw(0..opaque_vertices, 0..1);
        pass.set_pipeline(&view.translucent_pipeline);
        pass.draw(opaque_vertices..total, 0..1);
    }

    fn paint(&self, pass: &mut wgpu::RenderPass<'static>, view: &SpatialResources) {
        let Some(offscreen) = &view.offscreen else {
            return;
        };
        pass.set_pipeline(&view.composite_pipeline);
        pass.set_bind_group(0, &offscreen.composite, &[]);
        pass.draw(0..3, 0..1);
    }
}

/// An sRGB channel as linear light.
fn srgb_to_linear(c: f32) -> f64 {
    let c = f64::from(c);
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// Draws a spatial `scene` in `rect` through the GPU (`gpu`) or egui's painter.
pub fn paint(
    ui: &egui::Ui,
    painter: &egui::Painter,
    rect: egui::Rect,
    orbit: &Orbit,
    scene: &ArmScene,
    gpu: bool,
) {
    let reach = scene.reach;
    let ppm = orbit.points_per_metre(rect, reach);
    // Without a GPU the shape is left out: egui's painter has no depth to draw it with.
    let shape = scene.shape.as_ref().filter(|_| gpu);
    let (opaque, translucent) = capsules(scene, orbit, shape.is_some());
    if !gpu {
        painter.rect_filled(rect, 4.0, BACKGROUND);
        paint_cpu(painter, rect, ppm, orbit, opaque, translucent);
        return;
    }
    let pixels_per_point = f64::from(ui.ctx().pixels_per_point());
    let size = [
        ((f64::from(rect.width()) * pixels_per_point).round() as u32).max(1),
        ((f64::from(rect.height()) * pixels_per_point).round() as u32).max(1),
    ];
    let [right, up, forward] = orbit.axes();
    let target = [
        dot(orbit.target, right),
        dot(orbit.target, up),
        dot(orbit.target, forward),
    ];
    let four = |v: Vec3| [v[0] as f32, v[1] as f32, v[2] as f32, 0.0];
    let camera = CameraUniform {
        right: four(right),
        up: four(up),
        forward: four(forward),
        target: four(target),
        screen: gpu::ScreenUniform::new(rect, [0.0, 0.0], ppm, pixels_per_point),
        depth_half_range: (3.0 * reach) as f32,
        pad: [0.0; 3],
    };
    let shape = shape.map(|pose| {
        let mut placements = [Frame3::IDENTITY.column_major(); MESH_BODIES];
        for (slot, body) in placements.iter_mut().zip(&pose.bodies) {
            *slot = body.column_major();
        }
        ShapeFrame {
            mesh: pose.mesh.clone(),
            bodies: BodiesUniform {
                placements,
                srgb: 0.0,
                pad: [0.0; 3],
            },
        }
    });
    let frame = SpatialCallback {
        camera,
        shape,
        opaque,
        translucent,
        size,
    };
    gpu::add_frame(painter, rect, frame);
}

/// The capsules projected and painted back to front, where no wgpu renderer is.
fn paint_cpu(
    painter: &egui::Painter,
    rect: egui::Rect,
    ppm: f64,
    orbit: &Orbit,
    opaque: Vec<Capsule>,
    translucent: Vec<Capsule>,
) {
    let mut all = opaque;
    all.extend(translucent);
    sort_back_to_front(&mut all, orbit);
    let to_screen = |p: [f32; 3]| {
        let v = orbit.project(p.map(f64::from));
        rect.center() + egui::vec2((v[0] * ppm) as f32, (-v[1] * ppm) as f32)
    };
    for c in &all {
        let [r, g, b, a] = c.color.map(|v| (v * 255.0) as u8);
        let color = egui::Color32::from_rgba_unmultiplied(r, g, b, a);
        let (a, b) = (to_screen(c.a), to_screen(c.b));
        let width = 2.0 * c.radius * ppm as f32;
        painter.line_segment([a, b], egui::Stroke::new(width, color));
        if c.shading > 0.5 {
            painter.circle_filled(a, width / 2.0, color);
            painter.circle_filled(b, width / 2.0, color);
        }
    }
}
