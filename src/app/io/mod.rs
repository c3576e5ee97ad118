//! In and out: files picked, dropped and saved; the web page around the app (its fragment, its
//! status, its links); pictures and clips.

pub mod clip_gif;
pub mod export;
pub mod files;
pub mod page;
pub mod pictures;
pub mod video;
