//! The wgpu objects both arm views make, in one place: their shaders (each after the shared
//! `capsule.wgsl`), a uniform and its binding, vertex buffers, the render pipelines (with a depth
//! test where a view has one) and the offscreen targets.

use super::scene::Piece;
use eframe::egui;
use eframe::egui_wgpu::{self, wgpu};

/// The planar view's shader: the shared capsule code, then `arm.wgsl`.
pub const ARM_SHADER: &str = concat!(include_str!("capsule.wgsl"), include_str!("arm.wgsl"));
/// The spatial view's shader: the shared capsule code, then `arm3d.wgsl`.
pub const ARM3D_SHADER: &str = concat!(include_str!("capsule.wgsl"), include_str!("arm3d.wgsl"));
/// A robot's shape in the spatial view: the capsule code and the spatial camera, then `mesh.wgsl`.
pub const MESH_SHADER: &str = concat!(
    include_str!("capsule.wgsl"),
    include_str!("arm3d.wgsl"),
    include_str!("mesh.wgsl")
);
/// The spatial view's offscreen picture drawn into egui's pass.
pub const COMPOSITE_SHADER: &str = include_str!("composite.wgsl");

/// How a view maps its plane to clip space and lights it: `Screen` in `capsule.wgsl`, the start
/// of both views' uniforms.
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
pub struct ScreenUniform {
    scale: [f32; 2],
    offset: [f32; 2],
    light: [f32; 3],
    pixel: f32,
}

impl ScreenUniform {
    /// The plane's point `centre` at the middle of `rect`, `points_per_metre` points a metre
    /// of it on a screen of `pixels_per_point`; lit from the upper left, in front.
    pub fn new(
        rect: egui::Rect,
        centre: [f64; 2],
        points_per_metre: f64,
        pixels_per_point: f64,
    ) -> Self {
        let scale =
            [rect.width(), rect.height()].map(|side| 2.0 * points_per_metre / f64::from(side));
        Self {
            scale: scale.map(|v| v as f32),
            offset: [0, 1].map(|k| (-centre[k] * scale[k]) as f32),
            light: [-0.45, 0.55, 0.7],
            pixel: (1.0 / (points_per_metre * pixels_per_point)) as f32,
        }
    }
}

/// A capsule (a segment with a radius), as each of its six vertices carries it: `Capsule` in
/// `capsule.wgsl`. The planar view's lie in z = 0.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Capsule {
    pub a: [f32; 3],
    pub b: [f32; 3],
    pub radius: f32,
    /// Unmultiplied RGBA in 0..1.
    pub color: [f32; 4],
    /// 1 shades a lit tube (or sphere), 0 a flat fill (a background, the grid).
    pub shading: f32,
    /// How far its surface is brought toward the viewer, m: a thinner arm inside a thicker one
    /// in the same pose shows through it, as a ring does in the planar view (3-D only).
    pub lift: f32,
}

impl Capsule {
    /// A scene's piece, shaded as a tube, lifted by `lift`.
    pub fn lit(piece: Piece, lift: f32) -> Self {
        let point = |p: [f64; 3]| p.map(|v| v as f32);
        Self {
            a: point(piece.a),
            b: point(piece.b),
            radius: piece.radius as f32,
            color: piece.color,
            shading: 1.0,
            lift,
        }
    }

    /// A flat capsule in the plane z = 0.
    pub fn flat(a: [f64; 2], b: [f64; 2], radius: f64, color: [f32; 4]) -> Self {
        let point = |p: [f64; 2]| [p[0] as f32, p[1] as f32, 0.0];
        Self {
            a: point(a),
            b: point(b),
            radius: radius as f32,
            color,
            shading: 0.0,
            lift: 0.0,
        }
    }
}

/// One vertex of a capsule's quad. The capsules go to the GPU as one plain triangle list, not
/// as instances: SwiftShader (WebGL2 without a GPU) runs an instanced draw as one draw per
/// instance, and the trails' thousand instances cost 28 ms a frame there (docs/performance.md,
/// "The browser's frame").
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct CapsuleVertex {
    pub capsule: Capsule,
    pub corner: [f32; 2],
}

/// A capsule vertex's size and attributes: a, b, radius, color, shading, lift, corner.
pub const CAPSULE_VERTEX: (u64, &[wgpu::VertexAttribute]) = (
    std::mem::size_of::<CapsuleVertex>() as u64,
    &wgpu::vertex_attr_array![
        0 => Float32x3, 1 => Float32x3, 2 => Float32, 3 => Float32x4, 4 => Float32, 5 => Float32,
        6 => Float32x2
    ],
);

/// A capsule's quad as two triangles: each of its six vertices' corner.
pub const QUAD_CORNERS: [[f32; 2]; 6] = [
    [0.0, 0.0],
    [1.0, 0.0],
    [1.0, 1.0],
    [0.0, 0.0],
    [1.0, 1.0],
    [0.0, 1.0],
];

/// The depth target's format, where a view has one.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

pub fn shader(device: &wgpu::Device, label: &str, source: &'static str) -> wgpu::ShaderModule {
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(label),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    })
}

/// A uniform buffer of one `T`, bound at 0 for both stages, with its layout and bind group.
pub struct Uniform {
    pub layout: wgpu::BindGroupLayout,
    pub buffer: wgpu::Buffer,
    pub group: wgpu::BindGroup,
}

impl Uniform {
    pub fn new<T>(device: &wgpu::Device, label: &str) -> Self {
        let size = std::mem::size_of::<T>() as u64;
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some(label),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: std::num::NonZeroU64::new(size),
                },
                count: None,
            }],
        });
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(label),
            layout: &layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: buffer.as_entire_binding(),
            }],
        });
        Self {
            layout,
            buffer,
            group,
        }
    }
}

/// A vertex buffer with room for `capacity` vertices of type `V`.
pub fn vertex_buffer<V>(device: &wgpu::Device, label: &str, capacity: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: (capacity * std::mem::size_of::<V>()) as u64,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// Vertices of type `V` in a buffer that grows as a frame needs, the frame's vertices kept to
/// reuse their allocation.
pub struct Vertices<V> {
    pub buffer: wgpu::Buffer,
    /// Vertices the buffer holds room for.
    capacity: usize,
    pub list: Vec<V>,
    label: &'static str,
}

/// Vertices a view's buffer starts with room for: six a capsule.
const INITIAL_CAPACITY: usize = 6 * 1024;

impl<V: bytemuck::Pod> Vertices<V> {
    pub fn new(device: &wgpu::Device, label: &'static str) -> Self {
        Self {
            buffer: vertex_buffer::<V>(device, label, INITIAL_CAPACITY),
            capacity: INITIAL_CAPACITY,
            list: Vec::new(),
            label,
        }
    }

    /// Writes the list into the buffer, grown (doubled) first where it has no room.
    pub fn upload(&mut self, device: &wgpu::Device, queue: &wgpu::Queue) {
        if self.list.len() > self.capacity {
            self.capacity = self.list.len().next_power_of_two();
            self.buffer = vertex_buffer::<V>(device, self.label, self.capacity);
        }
        if !self.list.is_empty() {
            queue.write_buffer(&self.buffer, 0, bytemuck::cast_slice(&self.list));
        }
    }
}

impl Vertices<CapsuleVertex> {
    /// Adds each capsule's quad: its six vertices.
    pub fn push_quads(&mut self, capsules: &[Capsule]) {
        self.list.extend(
            capsules
                .iter()
                .flat_map(|&capsule| QUAD_CORNERS.map(|corner| CapsuleVertex { capsule, corner })),
        );
    }
}

/// What a pipeline draws: its shader's entry points, vertices and target.
pub struct PipelineSpec<'a> {
    pub label: &'a str,
    pub shader: &'a wgpu::ShaderModule,
    pub entry_points: (&'a str, &'a str),
    pub bindings: &'a [&'a wgpu::BindGroupLayout],
    /// One vertex's size and attributes; None: the vertex shader makes its own.
    pub vertices: Option<(u64, &'a [wgpu::VertexAttribute])>,
    pub format: wgpu::TextureFormat,
    /// The depth test, writing depth or not; None: no depth target.
    pub depth_write: Option<bool>,
}

/// A pipeline blending premultiplied colours, as egui's render pass does.
pub fn pipeline(device: &wgpu::Device, spec: &PipelineSpec<'_>) -> wgpu::RenderPipeline {
    let bindings: Vec<Option<&wgpu::BindGroupLayout>> =
        spec.bindings.iter().map(|&layout| Some(layout)).collect();
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(spec.label),
        bind_group_layouts: &bindings,
        ..Default::default()
    });
    let buffers: Vec<Option<wgpu::VertexBufferLayout<'_>>> = spec
        .vertices
        .iter()
        .map(|&(stride, attributes)| {
            Some(wgpu::VertexBufferLayout {
                array_stride: stride,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes,
            })
        })
        .collect();
    let depth_stencil = spec.depth_write.map(|write| wgpu::DepthStencilState {
        format: DEPTH_FORMAT,
        depth_write_enabled: Some(write),
        depth_compare: Some(wgpu::CompareFunction::LessEqual),
        stencil: wgpu::StencilState::default(),
        bias: wgpu::DepthBiasState::default(),
    });
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(spec.label),
        layout: Some(&layout),
        vertex: wgpu::VertexState {
            module: spec.shader,
            entry_point: Some(spec.entry_points.0),
            compilation_options: Default::default(),
            buffers: &buffers,
        },
        fragment: Some(wgpu::FragmentState {
            module: spec.shader,
            entry_point: Some(spec.entry_points.1),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: spec.format,
                blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil,
        multisample: wgpu::MultisampleState::default(),
        multiview_mask: None,
        cache: None,
    })
}

/// A pipeline drawing capsules (`vs_main`, `fs_main` of `shader`) with one uniform bound.
pub fn capsule_pipeline(
    device: &wgpu::Device,
    (label, shader): (&str, &wgpu::ShaderModule),
    uniform: &Uniform,
    format: wgpu::TextureFormat,
    depth_write: Option<bool>,
) -> wgpu::RenderPipeline {
    let spec = PipelineSpec {
        label,
        shader,
        entry_points: ("vs_main", "fs_main"),
        bindings: &[&uniform.layout],
        vertices: Some(CAPSULE_VERTEX),
        format,
        depth_write,
    };
    pipeline(device, &spec)
}

/// An offscreen target of `size` pixels.
pub fn target(
    device: &wgpu::Device,
    label: &str,
    size: [u32; 2],
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
) -> wgpu::TextureView {
    let extent = wgpu::Extent3d {
        width: size[0],
        height: size[1],
        depth_or_array_layers: 1,
    };
    device
        .create_texture(&wgpu::TextureDescriptor {
            label: Some(label),
            size: extent,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage,
            view_formats: &[],
        })
        .create_view(&wgpu::TextureViewDescriptor::default())
}

/// What a frame is prepared with: the device, its queue, and the frame's encoder for what goes
/// offscreen.
pub struct Prepare<'a> {
    pub device: &'a wgpu::Device,
    pub queue: &'a wgpu::Queue,
    pub encoder: &'a mut wgpu::CommandEncoder,
}

/// One frame of a view for the GPU, with the resources its view registered once.
pub trait ViewFrame: Send + Sync + 'static {
    type Resources: Send + Sync + 'static;

    /// Uploads the frame, and draws what goes offscreen.
    fn prepare(&self, gpu: Prepare<'_>, resources: &mut Self::Resources);

    /// Draws the frame in egui's pass.
    fn paint(&self, pass: &mut wgpu::RenderPass<'static>, resources: &Self::Resources);
}

/// A view's frame as egui_wgpu's paint callback; a frame whose resources were never registered
/// draws nothing.
pub struct Callback<F>(pub F);

impl<F: ViewFrame> egui_wgpu::CallbackTrait for Callback<F> {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(resources) = resources.get_mut::<F::Resources>() {
            let gpu = Prepare {
                device,
                queue,
                encoder,
            };
            self.0.prepare(gpu, resources);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(resources) = resources.get::<F::Resources>() {
            self.0.paint(pass, resources);
        }
    }
}

/// Adds `frame` to `painter` over `rect`.
pub fn add_frame(painter: &egui::Painter, rect: egui::Rect, frame: impl ViewFrame) {
    painter.add(egui_wgpu::Callback::new_paint_callback(
        rect,
        Callback(frame),
    ));
}
