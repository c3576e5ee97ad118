//! The fonts for Chinese. egui's own fonts have no CJK glyphs; two cuts of Noto Sans SC
//! (`scripts/font-subset.py`, SIL Open Font License in `assets/fonts/OFL.txt`) fill in:
//! - the app's own, the glyphs the catalogue and the shipped lessons use (323 KiB), added when
//!   Chinese is chosen;
//! - the common one, GB 2312's 6,763 hanzi besides (2.7 MiB), added when a text a user
//!   brings (a lesson, a configuration and its scripts, the law being typed, a robot's file)
//!   has a CJK character no installed font draws, in any language.
//!
//! Both are built into the native app and fetched by the page only then, so the wasm carries
//! neither. In the page, a character beyond both is drawn by the browser's own fonts (eframe's
//! canvas rasterizer, after every installed font); natively it shows as a box.

use eframe::egui;
use egui::epaint::text::{FontInsert, FontPriority, InsertFontFamily};

/// The language menu's 简体中文, which every language lists: four glyphs (2.5 KiB), always
/// built in.
const ENDONYM: &[u8] = include_bytes!("../../../assets/fonts/NotoSansSC-endonym.otf");

/// Adds the language menu's Chinese glyphs to egui, at start-up.
pub fn install_endonyms(ctx: &egui::Context) {
    install(ctx, "noto-sans-sc-endonym", ENDONYM.to_vec());
}

/// One cut of the font: its name among egui's fonts, where the page fetches it (relative to
/// the page; Trunk copies `assets/`), and its bytes in the native app.
struct Cut {
    name: &'static str,
    #[cfg(target_arch = "wasm32")]
    url: &'static str,
    #[cfg(not(target_arch = "wasm32"))]
    bytes: &'static [u8],
}

/// The app's own words and lessons.
const OWN: Cut = Cut {
    name: "noto-sans-sc-fuzzyarm",
    #[cfg(target_arch = "wasm32")]
    url: "assets/fonts/NotoSansSC-fuzzyarm.otf",
    #[cfg(not(target_arch = "wasm32"))]
    bytes: include_bytes!("../../../assets/fonts/NotoSansSC-fuzzyarm.otf"),
};

/// GB 2312's 6,763 hanzi and the app's own.
const COMMON: Cut = Cut {
    name: "noto-sans-sc-common",
    #[cfg(target_arch = "wasm32")]
    url: "assets/fonts/NotoSansSC-common.otf",
    #[cfg(not(target_arch = "wasm32"))]
    bytes: include_bytes!("../../../assets/fonts/NotoSansSC-common.otf"),
};

/// Whether a cut is in egui, on its way, or failed.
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

/// A cut's state, shared with the fetch that brings it.
#[derive(Default, Clone)]
struct Slot(std::sync::Arc<std::sync::Mutex<FontState>>);

impl Slot {
    fn state(&self) -> FontState {
        self.0.lock().map(|s| s.clone()).unwrap_or_default()
    }

    fn set(&self, state: FontState) {
        if let Ok(mut slot) = self.0.lock() {
            *slot = state;
        }
    }

    fn settled(&self) -> bool {
        matches!(
            self.state(),
            FontState::Loading | FontState::Installed { .. }
        )
    }

    /// Adds `cut` to egui: at once natively, once fetched in the page.
    fn load(&self, ctx: &egui::Context, cut: &'static Cut) {
        #[cfg(not(target_arch = "wasm32"))]
        match is_font(cut.bytes.to_vec()) {
            Ok(bytes) => {
                let size = bytes.len();
                install(ctx, cut.name, bytes);
                self.set(FontState::Installed {
                    bytes: size,
                    fetch_ms: 0.0,
                });
            }
            Err(why) => {
                log::warn!("the font {} was not added: {why}", cut.name);
                self.set(FontState::Failed(why));
            }
        }
        #[cfg(target_arch = "wasm32")]
        {
            self.set(FontState::Loading);
            let (slot, ctx) = (self.clone(), ctx.clone());
            let started = js_sys::Date::now();
            wasm_bindgen_futures::spawn_local(async move {
                match crate::app::io::fetch::bytes(cut.url)
                    .await
                    .and_then(is_font)
                {
                    Ok(bytes) => {
                        let size = bytes.len();
                        install(&ctx, cut.name, bytes);
                        slot.set(FontState::Installed {
                            bytes: size,
                            fetch_ms: js_sys::Date::now() - started,
                        });
                    }
                    Err(why) => {
                        let why = format!("{}: {why}", cut.url);
                        log::warn!("the font was not added: {why}");
                        slot.set(FontState::Failed(why));
                    }
                }
                ctx.request_repaint();
            });
        }
    }
}

/// The fonts for Chinese, and what of the users' texts was last looked at.
#[derive(Default, Clone)]
pub struct CjkFont {
    own: Slot,
    common: Slot,
    /// A hash of the texts last looked at, and when, s (egui's time).
    looked: Option<(u64, f64)>,
}

impl CjkFont {
    /// The app's own cut's state.
    pub fn state(&self) -> FontState {
        self.own.state()
    }

    /// The common cut's state.
    pub fn common_state(&self) -> FontState {
        self.common.state()
    }

    /// Adds the app's own cut once, the first time Chinese is chosen (again after a failure:
    /// the next choice of Chinese fetches it again).
    pub fn ensure(&self, ctx: &egui::Context) {
        // The common cut holds every character of the own one.
        if !self.own.settled() && !self.common.settled() {
            self.own.load(ctx, &OWN);
        }
    }

    /// Adds the common cut when one of the `texts` has a CJK character that no installed font
    /// draws. The texts are asked for twice a second at most and looked at only when they
    /// changed; a failed fetch is tried again when they change.
    pub fn cover(&mut self, ctx: &egui::Context, texts: impl FnOnce() -> Vec<String>) {
        let now = ctx.input(|i| i.time);
        if self.common.settled() || self.looked.is_some_and(|(_, at)| now - at < 0.5) {
            return;
        }
        let texts = texts();
        let hash = {
            use std::hash::{Hash, Hasher};
            let mut hasher = std::collections::hash_map::DefaultHasher::new();
            texts.hash(&mut hasher);
            hasher.finish()
        };
        let changed = self.looked.is_none_or(|(seen, _)| seen != hash);
        self.looked = Some((hash, now));
        if !changed {
            return;
        }
        let wanted: std::collections::BTreeSet<char> = (texts.iter())
            .flat_map(|text| text.chars())
            .filter(|&c| is_cjk(c))
            .collect();
        let font = egui::FontId::proportional(14.0);
        let lacking = ctx.fonts_mut(|fonts| wanted.iter().any(|&c| !fonts.has_glyph(&font, c)));
        if lacking {
            self.common.load(ctx, &COMMON);
        }
    }
}

/// A character of the blocks the common cut draws from: CJK punctuation, the unified
/// ideographs (where GB 2312's hanzi are) and the full-width forms. Kana, hangul and the rarer
/// ideographs are not in the cut: they bring nothing, and the page's browser fonts draw them.
pub fn is_cjk(c: char) -> bool {
    matches!(c as u32, 0x3000..=0x303F | 0x4E00..=0x9FFF | 0xFF00..=0xFFEF)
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
        assert!(is_font(OWN.bytes.to_vec()).is_ok());
        assert!(is_font(COMMON.bytes.to_vec()).is_ok());
        assert!(is_font(ENDONYM.to_vec()).is_ok());
        assert!(is_font(b"<!doctype html>".to_vec()).is_err());
        assert!(is_font(Vec::new()).is_err());
    }
}
