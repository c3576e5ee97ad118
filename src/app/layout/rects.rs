//! Where the views drew what a test clicks, by name, filled by the views as they draw and
//! published in the page status (eframe has no accessibility tree on the web).

use eframe::egui;
use std::collections::BTreeMap;

/// The rectangles of one frame, by name (`c_slider`, `plot:error`, `lesson.next`, ...).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Rects(BTreeMap<String, egui::Rect>);

impl Rects {
    pub fn get(&self, name: &str) -> Option<egui::Rect> {
        self.0.get(name).copied()
    }

    /// The names under `prefix` (`plot:`), with the prefix taken off, in name order.
    pub fn under<'a>(&'a self, prefix: &'a str) -> impl Iterator<Item = (&'a str, egui::Rect)> {
        self.0
            .iter()
            .filter_map(move |(name, rect)| Some((name.strip_prefix(prefix)?, *rect)))
    }
}

/// `{name: [x, y, width, height]}`, in points (CSS pixels at zoom 1).
impl serde::Serialize for Rects {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_map(
            (self.0.iter()).map(|(name, r)| (name, [r.min.x, r.min.y, r.width(), r.height()])),
        )
    }
}

fn id() -> egui::Id {
    egui::Id::unique("fuzzyarm rects")
}

/// Records where `name` was drawn this frame.
pub fn record(ctx: &egui::Context, name: impl Into<String>, rect: egui::Rect) {
    ctx.data_mut(|data| {
        data.get_temp_mut_or_default::<Rects>(id())
            .0
            .insert(name.into(), rect);
    });
}

/// This frame's rectangles so far.
pub fn current(ctx: &egui::Context) -> Rects {
    ctx.data(|data| data.get_temp::<Rects>(id()).unwrap_or_default())
}

/// This frame's rectangles, and a clean registry for the next.
pub fn take(ctx: &egui::Context) -> Rects {
    ctx.data_mut(|data| data.remove_temp::<Rects>(id()).unwrap_or_default())
}
