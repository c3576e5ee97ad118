//! What surrounds the views: the embedded page's list, the screen's size, a narrow screen's
//! sheet, the look (smooth drawing or not) and where the views drew last frame.

use super::embed::Embed;
use super::rects::Rects;
use super::{Layout, Sheet, is_narrow};
use crate::app::error::AppError;
use crate::app::io::page::Fragment;
use crate::app::lang::{self, Lang, font::CjkFont};
use crate::app::style;
use crate::lesson::Step;
use eframe::egui;

pub struct Shell {
    /// Only these views, under a minimal bar (`#embed=`); None: the whole app.
    pub embed: Option<Embed>,
    /// The screen's size last frame, points: narrow ones get one column (`layout::is_narrow`).
    pub screen: egui::Vec2,
    /// The UI's scale last frame (egui's zoom factor), which Display keeps.
    pub zoom: f32,
    /// The sheet open over a narrow screen's views.
    pub sheet: Option<Sheet>,
    /// Anti-aliased drawing (egui's feathering), filled panels and plot backgrounds. Off by
    /// default on a renderer without a GPU, where they cost most of the frame.
    pub smooth: bool,
    /// White on black, with strokes around every control (`style::high_contrast`).
    pub high_contrast: bool,
    /// The tracking error heard as pitch (off unless chosen).
    pub sound: crate::app::io::sound::Sound,
    /// Where the views drew last frame.
    pub rects: Rects,
    /// The font Chinese needs, added when Chinese is chosen.
    pub font: CjkFont,
    /// The language came from the link or the menu (not the browser): links and the next
    /// visit keep it.
    pub lang_chosen: bool,
}

impl Default for Shell {
    fn default() -> Self {
        Self {
            embed: None,
            screen: egui::Vec2::INFINITY,
            zoom: 1.0,
            sheet: None,
            smooth: true,
            high_contrast: false,
            sound: Default::default(),
            rects: Rects::default(),
            font: CjkFont::default(),
            lang_chosen: false,
        }
    }
}

/// What Display keeps from one visit to the next (eframe's storage: the browser's local
/// storage in the page, a file natively): the scale, the theme, the volume and the run heard.
/// The sound itself starts off: a page may only sound after a click.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct KeptDisplay {
    pub scale: f32,
    pub high_contrast: bool,
    pub volume: f32,
    pub heard: Option<crate::control::ControllerKind>,
}

impl Default for KeptDisplay {
    fn default() -> Self {
        let sound = crate::app::io::sound::SoundSettings::default();
        Self {
            scale: 1.0,
            high_contrast: false,
            volume: sound.volume,
            heard: sound.controller,
        }
    }
}

impl KeptDisplay {
    /// What `text` keeps, field by field: a field that is missing, of another type, not finite
    /// or out of its range (a volume outside [0, 1], a controller of another version) keeps its
    /// default, and is logged.
    pub fn read(text: &str) -> Self {
        let mut kept = Self::default();
        let Ok(serde_json::Value::Object(fields)) = serde_json::from_str(text) else {
            log::warn!("the kept display settings are not a JSON object: the defaults stand");
            return kept;
        };
        let number = |name: &str| fields.get(name).and_then(serde_json::Value::as_f64);
        let scale = number("scale").filter(|s| s.is_finite() && *s > 0.0);
        let volume = number("volume").filter(|v| (0.0..=1.0).contains(v));
        let high_contrast = fields
            .get("high_contrast")
            .and_then(serde_json::Value::as_bool);
        let heard = fields
            .get("heard")
            .map(|h| serde_json::from_value(h.clone()));
        kept.scale = scale.map_or(kept.scale, |s| s as f32);
        kept.volume = volume.map_or(kept.volume, |v| v as f32);
        kept.high_contrast = high_contrast.unwrap_or(kept.high_contrast);
        match heard {
            Some(Ok(heard)) => kept.heard = heard,
            Some(Err(error)) => log::warn!("the kept heard run does not read: {error}"),
            None => {}
        }
        for (name, read) in [
            ("scale", scale.is_some()),
            ("volume", volume.is_some()),
            ("high_contrast", high_contrast.is_some()),
        ] {
            if fields.contains_key(name) && !read {
                log::warn!("the kept {name} does not read: its default stands");
            }
        }
        kept
    }

    pub fn to_json(&self) -> String {
        // Plain numbers, a bool and a name: serde_json writes them always (a NaN as null).
        serde_json::to_string(self).unwrap_or_default()
    }
}

impl Shell {
    /// What Display keeps.
    pub fn kept_display(&self) -> KeptDisplay {
        KeptDisplay {
            scale: self.zoom,
            high_contrast: self.high_contrast,
            volume: self.sound.settings.volume,
            heard: self.sound.settings.controller,
        }
    }

    /// The views this frame shows, for the lesson's `step` and the plots the user chose; with
    /// the lesson's panel when a lesson from outside was `rejected`.
    pub fn layout(&self, step: Option<&Step>, chosen: &[&'static str], rejected: bool) -> Layout {
        let layout = Layout::new(self.embed.as_ref(), step, chosen).for_screen(self.screen);
        if rejected {
            layout.with_lesson_panel()
        } else {
            layout
        }
    }

    /// Before the views: egui's feathering as the look says, and on a narrow screen (touched)
    /// targets a finger can hit.
    pub fn start_frame(&mut self, ctx: &egui::Context) {
        // Feathering (egui's anti-aliasing) triples the triangles of every line; a software
        // renderer pays for each (docs/performance.md, "The browser's frame").
        if ctx.tessellation_options(|o| o.feathering) != self.smooth {
            ctx.tessellation_options_mut(|o| o.feathering = self.smooth);
        }
        let screen = ctx.content_rect().size();
        let narrow = |size| self.embed.is_none() && is_narrow(size);
        if narrow(screen) != narrow(self.screen) || self.screen.x.is_infinite() {
            style::set_touch_spacing(ctx, narrow(screen));
        }
        self.screen = screen;
        self.zoom = ctx.zoom_factor();
    }

    /// Only the views the link's `#embed=` list names; an unknown one is an error, and the
    /// whole app is shown.
    pub fn embed_from(&mut self, fragment: &Fragment) -> Option<AppError> {
        let parsed = Embed::parse(fragment.embed.as_deref()?);
        parsed
            .map(|embed| self.embed = Some(embed))
            .err()
            .map(Into::into)
    }

    /// Puts the app's words in `lang`, with the font its script needs, and says so to the
    /// page (`<html lang>`, which a screen reader's voice follows). `chosen`: by the link or
    /// the menu, kept for links and the next visit.
    pub fn set_lang(&mut self, ctx: &egui::Context, lang: Lang, chosen: bool) {
        lang::set(lang);
        self.lang_chosen |= chosen;
        if lang.needs_cjk_font() {
            self.font.ensure(ctx);
        }
        #[cfg(target_arch = "wasm32")]
        if let Some(root) = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.document_element())
            && let Err(error) = root.set_attribute("lang", lang.code())
        {
            log::warn!("could not set the page's language: {error:?}");
        }
        ctx.request_repaint();
    }

    /// The fragment's field of the language, once chosen: `lang=zh-CN&`.
    pub fn lang_field(&self) -> String {
        if self.lang_chosen {
            format!("lang={}&", lang::current().code())
        } else {
            String::new()
        }
    }

    /// The fragment's field of the embedded page: `embed=...&`.
    pub fn embed_field(&self) -> String {
        self.embed
            .as_ref()
            .map_or_else(String::new, |embed| format!("embed={embed}&"))
    }
}

#[cfg(test)]
mod tests {
    use super::KeptDisplay;

    /// Display's settings come back as written; a value that does not read leaves its default
    /// and the others stand; nothing panics.
    #[test]
    fn kept_display_settings_read_back_field_by_field() {
        let kept = KeptDisplay {
            scale: 1.5,
            high_contrast: true,
            volume: 0.7,
            heard: Some(crate::control::ControllerKind::Smc),
        };
        assert_eq!(KeptDisplay::read(&kept.to_json()), kept);
        let defaults = KeptDisplay::default();
        let partly = KeptDisplay::read(
            r#"{"scale": null, "volume": 3, "high_contrast": true, "heard": "nonesuch"}"#,
        );
        assert_eq!(
            partly,
            KeptDisplay {
                high_contrast: true,
                ..defaults.clone()
            }
        );
        for text in ["", "[]", "nan", "{\"scale\": -1}", "{\"scale\": 1e999}"] {
            assert_eq!(KeptDisplay::read(text), defaults, "{text}");
        }
    }
}
