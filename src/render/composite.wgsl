// The arm view's offscreen picture (arm3d.wgsl) onto egui's pass: one triangle covering the
// view's viewport, which egui_wgpu sets to the callback's rectangle.
struct Composite {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@group(0) @binding(0) var picture: texture_2d<f32>;
@group(0) @binding(1) var picture_sampler: sampler;

@vertex
fn vs_composite(@builtin(vertex_index) index: u32) -> Composite {
    let x = f32((index << 1u) & 2u);
    let y = f32(index & 2u);
    var out: Composite;
    out.position = vec4<f32>(x * 2.0 - 1.0, 1.0 - y * 2.0, 0.0, 1.0);
    out.uv = vec2<f32>(x, y);
    return out;
}

@fragment
fn fs_composite(in: Composite) -> @location(0) vec4<f32> {
    return textureSample(picture, picture_sampler, in.uv);
}
