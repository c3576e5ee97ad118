//! The font for Chinese. egui's own fonts have no CJK glyphs; a subset of Noto Sans SC with
//! the glyphs the catalogue and the shipped lessons use (`scripts/font-subset.py`, SIL Open
//! Font License in `assets/fonts/OFL.txt`) is added when Chinese is chosen: built into the
//! native app, fetched by the page only then, so the wasm does not carry it. In the page, a
//! glyph the subset lacks (a name a user typed, a teacher's lesson) is drawn by the browser's
//! own fonts (eframe's canvas rasterizer, after every installed font).

use eframe::egui;
use egui::epaint::text::{FontInsert, FontPriority, InsertFontFamily};

/// The language menu's 简体中文, which every language lists: four glyphs (2.5 KiB), always
/// built in.
const ENDONYM: &[u8] = include_bytes!("../../../assets/fonts/NotoSansSC-endonym.otf");

/// Adds the language menu's Chinese glyphs to egui, at start-up.
pub fn install_endonyms(ctx: &egui::Context) {
    install(ctx, "noto-sans-sc-endonym", ENDONYM.to_vec());
}

/// Where the page fetches the subset, relative to it (Trunk copies `assets/`).
pub const URL: &str = "assets/fonts/NotoSansSC-fuzzyarm.otf";
/// Its name among egui's fonts.
const NAME: &str = "noto-sans-sc-fuzzyarm";

/// Whether the font is in egui, on its way, or failed.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FontState {
    #[default]
    Absent,
    Loading,
    /// Installed, with the bytes it took and how long the fetch took (0 natively).
    Installed {
        bytes: usize,
        fetch_ms: f64,
    },
    Failed(String),
}

/// The font for Chinese, shared with the fetch that brings it.
#[derive(Default, Clone)]
pub struct CjkFont {
    state: std::sync::Arc<std::sync::Mutex<FontState>>,
}

impl CjkFont {
    pub fn state(&self) -> FontState {
        self.state.lock().map(|s| s.clone()).unwrap_or_default()
    }

    fn set(&self, state: FontState) {
        if let Ok(mut slot) = self.state.lock() {
            *slot = state;
        }
    }

    /// Adds the font to egui once, the first time it is needed (again after a failure: the
    /// next choice of Chinese fetches it again).
    pub fn ensure(&self, ctx: &egui::Context) {
        if matches!(
            self.state(),
            FontState::Loading | FontState::Installed { .. }
        ) {
            return;
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            let bytes = include_bytes!("../../../assets/fonts/NotoSansSC-fuzzyarm.otf");
            match is_font(bytes.to_vec()) {
                Ok(bytes) => {
                    let size = bytes.len();
                    install(ctx, NAME, bytes);
                    self.set(FontState::Installed {
                        bytes: size,
                        fetch_ms: 0.0,
                    });
                }
                Err(why) => self.set(FontState::Failed(why)),
            }
        }
        #[cfg(target_arch = "wasm32")]
        {
            self.set(FontState::Loading);
            let (font, ctx) = (self.clone(), ctx.clone());
            let started = js_sys::Date::now();
            wasm_bindgen_futures::spawn_local(async move {
                match crate::app::io::fetch::bytes(URL).await.and_then(is_font) {
                    Ok(bytes) => {
                        let size = bytes.len();
                        install(&ctx, NAME, bytes);
                        font.set(FontState::Installed {
                            bytes: size,
                            fetch_ms: js_sys::Date::now() - started,
                        });
                    }
                    Err(why) => font.set(FontState::Failed(format!("{URL}: {why}"))),
                }
                ctx.request_repaint();
            });
        }
    }
}

/// `bytes` if they begin as an OpenType or TrueType font does (a server's page of HTML in
/// its place is not one).
fn is_font(bytes: Vec<u8>) -> Result<Vec<u8>, String> {
    let known = [*b"OTTO", [0, 1, 0, 0], *b"true"];
    match bytes.get(..4) {
        Some(head) if known.iter().any(|k| k == head) => Ok(bytes),
        _ => Err(format!(
            "the answer ({} bytes) is not an OpenType font",
            bytes.len()
        )),
    }
}

/// The font after egui's own in every family, so Latin text keeps its look.
fn install(ctx: &egui::Context, name: &str, bytes: Vec<u8>) {
    let families = [egui::FontFamily::Proportional, egui::FontFamily::Monospace]
        .into_iter()
        .map(|family| InsertFontFamily {
            family,
            priority: FontPriority::Lowest,
        })
        .collect();
    ctx.add_font(FontInsert::new(
        name,
        egui::FontData::from_owned(bytes),
        families,
    ));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_fonts_are_fonts_and_a_page_is_not() {
        let subset = include_bytes!("../../../assets/fonts/NotoSansSC-fuzzyarm.otf");
        assert!(is_font(subset.to_vec()).is_ok());
        assert!(is_font(ENDONYM.to_vec()).is_ok());
        assert!(is_font(b"<!doctype html>".to_vec()).is_err());
        assert!(is_font(Vec::new()).is_err());
    }
}
