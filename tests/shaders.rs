//! The arm view's WGSL shaders parse and validate, as wgpu would check them when the app starts
//! (the UI tests draw without a GPU, so nothing else compiles them).
#![cfg(feature = "app")]
#![allow(clippy::unwrap_used, reason = "a test fails by panicking")]

fn validate(name: &str, source: &str) {
    let module = naga::front::wgsl::parse_str(source)
        .unwrap_or_else(|error| panic!("{name}: {}", error.emit_to_string(source)));
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .unwrap_or_else(|error| panic!("{name}: {error:?}"));
}

#[test]
fn the_arm_views_shaders_validate() {
    use fuzzyarm::render::gpu;
    validate("capsule.wgsl + arm.wgsl", gpu::ARM_SHADER);
    validate("capsule.wgsl + arm3d.wgsl", gpu::ARM3D_SHADER);
    validate("composite.wgsl", gpu::COMPOSITE_SHADER);
    validate("capsule.wgsl + arm3d.wgsl + mesh.wgsl", gpu::MESH_SHADER);
}
