// Capsule impostors for the arm view: each capsule is a segment a-b with a radius and colour,
// drawn as a quad around it (six vertices, each carrying the capsule and its corner). The fragment shader finds the distance to the segment, shades the
// capsule as a lit 3D tube (or a sphere when a = b), and anti-aliases its edge. Colours are
// written premultiplied, as egui's render pass blends them.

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
    let corner = capsule.corner;
    let delta = capsule.b - capsule.a;
    let length = length(delta);
    var direction = vec2<f32>(1.0, 0.0);
    if (length > 1e-6) {
        direction = delta / length;
    }
    let across = vec2<f32>(-direction.y, direction.x);
    let pad = capsule.radius + 2.0 * view.pixel;
    let u = mix(-pad, length + pad, corner.x);
    let v = mix(-pad, pad, corner.y);
    let world = capsule.a + direction * u + across * v;
    var out: Varyings;
    out.position = vec4<f32>(world * view.scale + view.offset, 0.0, 1.0);
    out.local = vec2<f32>(u, v);
    out.length = length;
    out.radius = capsule.radius;
    out.color = capsule.color;
    out.direction = direction;
    out.shading = capsule.shading;
    return out;
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    let along = clamp(in.local.x, 0.0, in.length);
    let relative = vec2<f32>(in.local.x - along, in.local.y);
    let distance = length(relative);
    let coverage = clamp((in.radius - distance) / view.pixel + 0.5, 0.0, 1.0);
    if (coverage <= 0.0) {
        discard;
    }
    if (in.shading < 0.5) {
        let flat_alpha = in.color.a * coverage;
        return vec4<f32>(in.color.rgb * flat_alpha, flat_alpha);
    }
    let q = clamp(distance / max(in.radius, 1e-6), 0.0, 1.0);
    let across = vec2<f32>(-in.direction.y, in.direction.x);
    let flat_normal = (in.direction * relative.x + across * relative.y) / max(in.radius, 1e-6);
    let normal = normalize(vec3<f32>(flat_normal, sqrt(max(1.0 - q * q, 0.0)) + 1e-3));
    let light = normalize(view.light.xyz);
    let diffuse = max(dot(normal, light), 0.0);
    let halfway = normalize(light + vec3<f32>(0.0, 0.0, 1.0));
    let specular = pow(max(dot(normal, halfway), 0.0), 40.0) * 0.45;
    let rim = smoothstep(0.82, 1.0, q) * 0.45;
    let rgb = in.color.rgb * (0.32 + 0.68 * diffuse) * (1.0 - rim) + vec3<f32>(specular);
    let alpha = in.color.a * coverage;
    return vec4<f32>(rgb * alpha, alpha);
}
