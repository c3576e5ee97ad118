// What both arm views' shaders share (arm.wgsl in the plane, arm3d.wgsl in 3-D; each is this
// file followed by its own): the quad around a capsule's projected segment, the anti-aliased
// edge, and the lighting of a tube. Colours are premultiplied, as egui's render pass blends them.

// How a view maps its plane to clip space and lights it (the start of both views' uniforms).
struct Screen {
    // clip = plane * scale + offset
    scale: vec2<f32>,
    offset: vec2<f32>,
    // Light direction (x right, y up, z toward the viewer).
    light: vec3<f32>,
    // World units per physical pixel, for anti-aliasing.
    pixel: f32,
};

// A capsule as each of its six vertices carries it (gpu::CapsuleVertex); the planar view's lie
// in z = 0.
struct Capsule {
    @location(0) a: vec3<f32>,
    @location(1) b: vec3<f32>,
    @location(2) radius: f32,
    @location(3) color: vec4<f32>,
    // 1: a lit tube; 0: a flat fill.
    @location(4) shading: f32,
    // Toward the viewer, world units (a thinner arm shows through a thicker one; 3-D only).
    @location(5) lift: f32,
    // The vertex's corner of the quad, (0 or 1, 0 or 1).
    @location(6) corner: vec2<f32>,
};

// What a capsule's vertex hands its fragments, in both views.
struct Varyings {
    @builtin(position) position: vec4<f32>,
    // Position in the segment's frame: x along a->b, y across.
    @location(0) local: vec2<f32>,
    @location(1) length: f32,
    @location(2) radius: f32,
    @location(3) color: vec4<f32>,
    @location(4) direction: vec2<f32>,
    // 1: a lit tube; 0: a flat fill.
    @location(5) shading: f32,
    // Depths of the two ends (view units, larger is farther; 0 in the plane).
    @location(6) depths: vec2<f32>,
};

// A corner of the quad around the segment a-b, padded by the radius and two pixels.
struct Quad {
    // Where the corner lies in the view's plane.
    world: vec2<f32>,
    // The corner in the segment's frame: x along a->b, y across.
    local: vec2<f32>,
    length: f32,
    direction: vec2<f32>,
};

fn capsule_quad(a: vec2<f32>, b: vec2<f32>, radius: f32, pixel: f32, corner: vec2<f32>) -> Quad {
    let delta = b - a;
    let length = length(delta);
    var direction = vec2<f32>(1.0, 0.0);
    if (length > 1e-6) {
        direction = delta / length;
    }
    let across = vec2<f32>(-direction.y, direction.x);
    let pad = radius + 2.0 * pixel;
    let u = mix(-pad, length + pad, corner.x);
    let v = mix(-pad, pad, corner.y);
    var quad: Quad;
    quad.world = a + direction * u + across * v;
    quad.local = vec2<f32>(u, v);
    quad.length = length;
    quad.direction = direction;
    return quad;
}

// The vertex at `quad`'s corner, at clip depth `depth`.
fn capsule_vertex(
    quad: Quad,
    screen: Screen,
    depth: f32,
    radius: f32,
    color: vec4<f32>,
    shading: f32,
) -> Varyings {
    var out: Varyings;
    out.position = vec4<f32>(quad.world * screen.scale + screen.offset, depth, 1.0);
    out.local = quad.local;
    out.length = quad.length;
    out.radius = radius;
    out.color = color;
    out.direction = quad.direction;
    out.shading = shading;
    out.depths = vec2<f32>(0.0);
    return out;
}

// Where a fragment lies on its capsule.
struct Surface {
    // The share of the pixel the capsule covers.
    coverage: f32,
    // The nearest point of the segment, along it; the fragment relative to that point.
    along: f32,
    relative: vec2<f32>,
    // The distance over the radius, and the surface's height toward the viewer, sqrt(1 - q^2).
    q: f32,
    bulge: f32,
};

fn capsule_surface(in: Varyings, pixel: f32) -> Surface {
    var surface: Surface;
    surface.along = clamp(in.local.x, 0.0, in.length);
    surface.relative = vec2<f32>(in.local.x - surface.along, in.local.y);
    let distance = length(surface.relative);
    surface.coverage = edge_coverage(in.radius, distance, pixel);
    surface.q = clamp(distance / max(in.radius, 1e-6), 0.0, 1.0);
    surface.bulge = sqrt(max(1.0 - surface.q * surface.q, 0.0));
    return surface;
}

// The fragment's colour, premultiplied: flat or a lit tube, as the capsule asks.
fn capsule_color(in: Varyings, surface: Surface, light: vec3<f32>) -> vec4<f32> {
    if (in.shading < 0.5) {
        return flat_fill(in.color, surface.coverage);
    }
    let s = surface;
    return lit_tube(in.color, s.coverage, in.direction, s.relative, in.radius, s.q, s.bulge, light);
}

// The share of a pixel at `distance` from the segment that the capsule covers.
fn edge_coverage(radius: f32, distance: f32, pixel: f32) -> f32 {
    return clamp((radius - distance) / pixel + 0.5, 0.0, 1.0);
}

// A flat fill, premultiplied.
fn flat_fill(color: vec4<f32>, coverage: f32) -> vec4<f32> {
    let alpha = color.a * coverage;
    return vec4<f32>(color.rgb * alpha, alpha);
}

// A lit tube at `relative` from its axis (q: the distance over the radius; bulge: the surface's
// height toward the viewer, sqrt(1 - q^2)): diffuse, a highlight and a darker rim, premultiplied.
fn lit_tube(
    color: vec4<f32>,
    coverage: f32,
    direction: vec2<f32>,
    relative: vec2<f32>,
    radius: f32,
    q: f32,
    bulge: f32,
    light_direction: vec3<f32>,
) -> vec4<f32> {
    let across = vec2<f32>(-direction.y, direction.x);
    let flat_normal = (direction * relative.x + across * relative.y) / max(radius, 1e-6);
    let normal = normalize(vec3<f32>(flat_normal, bulge + 1e-3));
    let light = normalize(light_direction);
    let diffuse = max(dot(normal, light), 0.0);
    let halfway = normalize(light + vec3<f32>(0.0, 0.0, 1.0));
    let specular = pow(max(dot(normal, halfway), 0.0), 40.0) * 0.45;
    let rim = smoothstep(0.82, 1.0, q) * 0.45;
    let rgb = color.rgb * (0.32 + 0.68 * diffuse) * (1.0 - rim) + vec3<f32>(specular);
    let alpha = color.a * coverage;
    return vec4<f32>(rgb * alpha, alpha);
}

