//! Accessibility. Natively, eframe hands egui's AccessKit tree to the platform (AT-SPI,
//! UI Automation, NSAccessibility). In the page, eframe drops it: [`PageMirror`], an egui
//! plugin, turns each frame's tree into hidden ARIA elements over the canvas ([`mirror`] says
//! what changed, `dom` writes it), and turns what happens to them back into egui's input.

#[cfg(target_arch = "wasm32")]
mod dom;
pub mod mirror;

use eframe::egui;

/// The page's mirror of egui's accessibility tree, as an egui plugin: it needs nothing of the
/// app and no change to eframe.
pub struct PageMirror;

impl egui::Plugin for PageMirror {
    fn debug_name(&self) -> &'static str {
        "fuzzyarm-page-mirror"
    }

    fn setup(&mut self, ctx: &egui::Context) {
        ctx.enable_accesskit();
        #[cfg(target_arch = "wasm32")]
        dom::install(ctx);
    }

    fn input_hook(&mut self, _ctx: &egui::Context, _input: &mut egui::RawInput) {
        #[cfg(target_arch = "wasm32")]
        dom::input(_input);
    }

    fn output_hook(&mut self, _ctx: &egui::Context, _output: &mut egui::FullOutput) {
        #[cfg(target_arch = "wasm32")]
        if let Some(update) = &_output.platform_output.accesskit_update {
            dom::output(update, _output.pixels_per_point);
        }
    }
}

/// Marks the widget `id` drew as a live region: a screen reader says its text when it
/// appears or changes, natively through AccessKit and in the page through the mirror's
/// `aria-live` regions. `Assertive` only for what stops a run.
pub fn mark_live(ctx: &egui::Context, id: egui::Id, live: egui::accesskit::Live) {
    ctx.accesskit_node_builder(id, |node| node.set_live(live));
}

/// Names a drawn view (the arm, a plot) and describes what it shows, as an image in the
/// accessibility tree; `description` runs only while a screen reader or the page's mirror
/// reads the tree.
pub fn describe(
    ctx: &egui::Context,
    id: egui::Id,
    name: &str,
    description: impl FnOnce() -> String,
) {
    ctx.accesskit_node_builder(id, |node| {
        node.set_role(egui::accesskit::Role::Image);
        node.set_label(name);
        node.set_description(description());
    });
}

/// As [`describe`], for a view named by a caption drawn beside it (a plot's title): the
/// caption is its name (`aria-labelledby`), not a second copy of the text.
pub fn describe_by(
    ctx: &egui::Context,
    id: egui::Id,
    caption: egui::Id,
    description: impl FnOnce() -> String,
) {
    ctx.accesskit_node_builder(id, |node| {
        node.set_role(egui::accesskit::Role::Image);
        node.push_labelled_by(caption.accesskit_id());
        node.set_description(description());
    });
}

/// Installs the page's mirror (in the page only: natively, eframe's AccessKit adapter serves).
pub fn install(ctx: &egui::Context) {
    if cfg!(target_arch = "wasm32") {
        ctx.add_plugin(PageMirror);
    }
}
