//! In and out: files picked, dropped and saved; the web page around the app (its fragment, its
//! status, its links); a robot's meshes; gamepads; pictures and clips; the error as sound.

pub mod clip_gif;
pub mod export;
#[cfg(target_arch = "wasm32")]
pub mod fetch;
pub mod files;
pub mod gamepad;
pub mod page;
pub mod pictures;
pub mod shapes;
pub mod sound;
pub mod video;
