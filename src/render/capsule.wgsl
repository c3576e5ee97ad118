// What both arm views' shaders share (arm.wgsl in the plane, arm3d.wgsl in 3-D; each is this
// file followed by its own): the quad around a capsule's projected segment, the anti-aliased
// edge, and the lighting of a tube. Colours are premultiplied, as egui's render pass blends them.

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

