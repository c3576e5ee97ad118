// A robot's own shape in 3-D (after capsule.wgsl and arm3d.wgsl): triangles in the frames of
// the bodies they ride on, each vertex carried to the world by its body's placement this frame,
// then seen by the same orthographic camera as the capsules, with the same depth, so meshes and
// capsules hide each other where they cross.

struct Bodies {
    // Each body's frame in the world (column-major; 0 is the base).
    placements: array<mat4x4<f32>, 8>,
    // 1: the target takes linear colours (an sRGB format); the vertices' are sRGB.
    srgb: f32,
    pad0: f32,
    pad1: f32,
    pad2: f32,
};

@group(1) @binding(0) var<uniform> bodies: Bodies;

struct MeshVertex {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
    @location(3) body: u32,
};

struct MeshVaryings {
    @builtin(position) position: vec4<f32>,
    // In view coordinates, z toward the viewer.
    @location(0) normal: vec3<f32>,
    @location(1) color: vec4<f32>,
};

fn linear_from_srgb(c: vec3<f32>) -> vec3<f32> {
    let low = c / 12.92;
    let high = pow((c + vec3<f32>(0.055)) / 1.055, vec3<f32>(2.4));
    return select(high, low, c <= vec3<f32>(0.04045));
}

@vertex
fn vs_mesh(vertex: MeshVertex) -> MeshVaryings {
    let placement = bodies.placements[min(vertex.body, 7u)];
    let world = (placement * vec4<f32>(vertex.position, 1.0)).xyz;
    let normal = (placement * vec4<f32>(vertex.normal, 0.0)).xyz;
    let view = to_view(world);
    let screen = camera.screen;
    var out: MeshVaryings;
    let depth = clamp(0.5 + 0.5 * view.z / camera.depth_half_range, 0.0, 1.0);
    out.position = vec4<f32>(view.xy * screen.scale + screen.offset, depth, 1.0);
    out.normal = vec3<f32>(
        dot(normal, camera.right.xyz),
        dot(normal, camera.up.xyz),
        -dot(normal, camera.forward.xyz),
    );
    var rgb = vertex.color.rgb;
    if (bodies.srgb > 0.5) {
        rgb = linear_from_srgb(rgb);
    }
    out.color = vec4<f32>(rgb, 1.0);
    return out;
}

@fragment
fn fs_mesh(in: MeshVaryings) -> @location(0) vec4<f32> {
    // Lit from both sides: a mesh's normals may face either way.
    var normal = normalize(in.normal + vec3<f32>(0.0, 0.0, 1e-6));
    if (normal.z < 0.0) {
        normal = -normal;
    }
    let light = normalize(camera.screen.light);
    let diffuse = max(dot(normal, light), 0.0);
    // A highlight as (n.h)^32 by squaring, cheaper than pow for a software renderer.
    let halfway = normalize(light + vec3<f32>(0.0, 0.0, 1.0));
    var shine = max(dot(normal, halfway), 0.0);
    shine = shine * shine;
    shine = shine * shine;
    shine = shine * shine;
    shine = shine * shine;
    shine = shine * shine;
    let rgb = in.color.rgb * (0.3 + 0.7 * diffuse) + vec3<f32>(0.25 * shine);
    return vec4<f32>(rgb, 1.0);
}
