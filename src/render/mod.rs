//! Drawing the arm: custom wgpu pipelines inside egui (egui_wgpu `CallbackTrait`), from plain
//! scene data; nothing here knows the app.
pub mod arm_view;
pub mod gesture;
pub mod gpu;
pub mod mesh;
#[cfg(not(target_arch = "wasm32"))]
pub mod offscreen;
pub mod scene;
pub mod spatial_view;
