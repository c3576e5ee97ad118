// Capsule impostors in 3-D for the arm view of a spatial arm (after capsule.wgsl). Each capsule is a segment a-b in
// world coordinates with a radius; an orthographic orbit camera projects both ends (a capsule
// projects to a 2-D capsule of the same radius), the quad around the projected segment is
// shaded as a lit tube, and each fragment writes the depth of the tube's surface facing the
// camera, so capsules hide each other where they cross, as a depth buffer would have it.

struct Camera {
    // View axes in world coordinates: right, up, and forward (away from the viewer); w unused.
    right: vec4<f32>,
    up: vec4<f32>,
    forward: vec4<f32>,
    // The orbit's target in view coordinates (x, y, depth), w unused.
    centre: vec4<f32>,
    screen: Screen,
    // The depth range mapped onto 0..1 (half its width).
    depth_half_range: f32,
    pad0: f32,
    pad1: f32,
    pad2: f32,
};

@group(0) @binding(0) var<uniform> camera: Camera;

fn to_view(p: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(dot(p, camera.right.xyz), dot(p, camera.up.xyz), dot(p, camera.forward.xyz))
        - camera.centre.xyz;
}

@vertex
fn vs_main(capsule: Capsule) -> Varyings {
    let a = to_view(capsule.a);
    let b = to_view(capsule.b);
    let screen = camera.screen;
    let quad = capsule_quad(a.xy, b.xy, capsule.radius, screen.pixel, capsule.corner);
    var out = capsule_vertex(quad, screen, 0.5, capsule.radius, capsule.color, capsule.shading);
    out.depths = vec2<f32>(a.z, b.z) - vec2<f32>(capsule.lift);
    return out;
}

struct Fragment {
    @location(0) color: vec4<f32>,
    @builtin(frag_depth) depth: f32,
};

@fragment
fn fs_main(in: Varyings) -> Fragment {
    let surface = capsule_surface(in, camera.screen.pixel);
    if (surface.coverage <= 0.0) {
        discard;
    }
    let t = select(0.0, surface.along / in.length, in.length > 1e-6);
    let depth = mix(in.depths.x, in.depths.y, t) - in.radius * surface.bulge;
    var out: Fragment;
    out.depth = clamp(0.5 + 0.5 * depth / camera.depth_half_range, 0.0, 1.0);
    out.color = capsule_color(in, surface, camera.screen.light);
    return out;
}
