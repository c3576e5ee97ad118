// Capsule impostors for the planar arm view (after capsule.wgsl): each capsule is a segment a-b
// with a radius and colour, drawn as a quad around it (six vertices, each carrying the capsule
// and its corner). The fragment shader finds the distance to the segment, shades the capsule as
// a lit 3D tube (or a sphere when a = b), and anti-aliases its edge.

struct View {
    screen: Screen,
};

@group(0) @binding(0) var<uniform> view: View;

@vertex
fn vs_main(capsule: Capsule) -> Varyings {
    let quad = capsule_quad(capsule.a.xy, capsule.b.xy, capsule.radius, view.screen.pixel, capsule.corner);
    return capsule_vertex(quad, view.screen, 0.0, capsule.radius, capsule.color, capsule.shading);
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    let surface = capsule_surface(in, view.screen.pixel);
    if (surface.coverage <= 0.0) {
        discard;
    }
    return capsule_color(in, surface, view.screen.light);
}
