// Capsule impostors for the planar arm view (after capsule.wgsl): each capsule is a segment a-b
// with a radius and colour, drawn as a quad around it (six vertices, each carrying the capsule
// and its corner). The fragment shader finds the distance to the segment, shades the capsule as
// a lit 3D tube (or a sphere when a = b), and anti-aliases its edge.

struct View {
    // clip = world * scale + offset
    scale: vec2<f32>,
    offset: vec2<f32>,
    // Light direction (x, y, z toward the viewer), w unused.
    light: vec4<f32>,
    // World units per physical pixel, for anti-aliasing.
    pixel: f32,
    pad0: f32,
    pad1: f32,
    pad2: f32,
};

@group(0) @binding(0) var<uniform> view: View;

struct Capsule {
    @location(0) a: vec2<f32>,
    @location(1) b: vec2<f32>,
    @location(2) radius: f32,
    @location(3) color: vec4<f32>,
    // 1: a lit tube; 0: a flat fill.
    @location(4) shading: f32,
    // The vertex's corner of the quad, (0 or 1, 0 or 1).
    @location(5) corner: vec2<f32>,
};

struct Varyings {
    @builtin(position) position: vec4<f32>,
    // Position in the segment's frame: x along a->b, y across.
    @location(0) local: vec2<f32>,
    @location(1) length: f32,
    @location(2) radius: f32,
    @location(3) color: vec4<f32>,
    @location(4) direction: vec2<f32>,
    @location(5) shading: f32,
};

@vertex
fn vs_main(capsule: Capsule) -> Varyings {
    let quad = capsule_quad(capsule.a, capsule.b, capsule.radius, view.pixel, capsule.corner);
    var out: Varyings;
    out.position = vec4<f32>(quad.world * view.scale + view.offset, 0.0, 1.0);
    out.local = quad.local;
    out.length = quad.length;
    out.radius = capsule.radius;
    out.color = capsule.color;
    out.direction = quad.direction;
    out.shading = capsule.shading;
    return out;
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    let along = clamp(in.local.x, 0.0, in.length);
    let relative = vec2<f32>(in.local.x - along, in.local.y);
    let distance = length(relative);
    let coverage = edge_coverage(in.radius, distance, view.pixel);
    if (coverage <= 0.0) {
        discard;
    }
    if (in.shading < 0.5) {
        return flat_fill(in.color, coverage);
    }
    let q = clamp(distance / max(in.radius, 1e-6), 0.0, 1.0);
    let bulge = sqrt(max(1.0 - q * q, 0.0));
    let light = view.light.xyz;
    return lit_tube(in.color, coverage, in.direction, relative, in.radius, q, bulge, light);
}
