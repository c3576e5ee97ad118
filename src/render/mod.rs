//! Drawing the arm: a custom wgpu pipeline inside egui (egui_wgpu `CallbackTrait`).
pub mod arm_view;
