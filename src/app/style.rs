//! The app's look in one place: the controllers' colours, the lesson's highlight, the colours of
//! better and worse, and frames a software renderer can afford.

use crate::control::ControllerKind;
use crate::render::scene::BACKGROUND;
use eframe::egui::{self, Color32};

/// The colour that marks the views a lesson's step points at.
pub const HIGHLIGHT: Color32 = Color32::from_rgb(245, 190, 40);
/// A figure better than the compared design's, and a claim that held.
pub const BETTER: Color32 = Color32::from_rgb(60, 170, 90);
/// A lesson's condition that holds, and its goal met.
pub const MET: Color32 = Color32::from_rgb(60, 180, 90);
/// How much of its colour a pinned design's trace or arm keeps.
pub const GHOST_OPACITY: f32 = 0.35;

/// One colour per controller, the same in every view and figure.
pub fn controller_color(kind: ControllerKind) -> Color32 {
    let [r, g, b] = kind.rgb();
    Color32::from_rgb(r, g, b)
}

/// The app's themes: egui's, with weak text (hints, captions), warnings and errors dark
/// enough to read at 4.5:1 (egui's light theme draws them at 2.9, 2.9 and 3.8:1).
pub fn readable_theme(visuals: &mut egui::Visuals) {
    let (background, ink) = (visuals.panel_fill, visuals.text_color());
    let weak = over(visuals.weak_text_color(), background);
    visuals.weak_text_color = Some(readable(weak, background, ink));
    visuals.warn_fg_color = readable(visuals.warn_fg_color, background, ink);
    visuals.error_fg_color = readable(visuals.error_fg_color, background, ink);
}

/// The UI scales a user may choose (egui's zoom factor): 50% to 200%.
pub const SCALES: (f32, f32) = (0.5, 2.0);

/// The context's light and dark themes: egui's made readable, or both high contrast.
pub fn set_themes(ctx: &egui::Context, high: bool) {
    for theme in [egui::Theme::Light, egui::Theme::Dark] {
        ctx.style_mut_of(theme, |style| {
            style.visuals = match (high, theme) {
                (true, _) => high_contrast(),
                (false, egui::Theme::Light) => egui::Visuals::light(),
                (false, egui::Theme::Dark) => egui::Visuals::dark(),
            };
            readable_theme(&mut style.visuals);
        });
    }
}

/// White text on black, a white frame around every control and a yellow one on the one
/// hovered or in focus: for a student who needs more than egui's themes give (a projector in
/// a bright room, low vision).
pub fn high_contrast() -> egui::Visuals {
    let mut visuals = egui::Visuals::dark();
    let (ink, paper) = (Color32::WHITE, Color32::BLACK);
    visuals.override_text_color = Some(ink);
    visuals.weak_text_color = Some(Color32::from_gray(215));
    visuals.panel_fill = paper;
    visuals.window_fill = paper;
    visuals.extreme_bg_color = paper;
    visuals.faint_bg_color = Color32::from_gray(28);
    visuals.window_stroke = egui::Stroke::new(2.0, ink);
    visuals.hyperlink_color = Color32::from_rgb(130, 200, 255);
    visuals.warn_fg_color = Color32::from_rgb(255, 200, 60);
    visuals.error_fg_color = Color32::from_rgb(255, 120, 120);
    visuals.selection.bg_fill = Color32::from_rgb(0, 90, 170);
    visuals.selection.stroke = egui::Stroke::new(2.0, ink);
    let focus = Color32::from_rgb(255, 220, 0);
    let widgets = &mut visuals.widgets;
    widgets.noninteractive.fg_stroke = egui::Stroke::new(1.0, ink);
    widgets.noninteractive.bg_stroke = egui::Stroke::new(1.0, Color32::from_gray(160));
    for (state, stroke) in [
        (&mut widgets.inactive, egui::Stroke::new(1.5, ink)),
        (&mut widgets.hovered, egui::Stroke::new(2.0, focus)),
        (&mut widgets.active, egui::Stroke::new(2.5, focus)),
        (&mut widgets.open, egui::Stroke::new(2.0, focus)),
    ] {
        state.bg_fill = Color32::from_gray(20);
        state.weak_bg_fill = Color32::from_gray(20);
        state.bg_stroke = stroke;
        state.fg_stroke = egui::Stroke::new(stroke.width.max(1.5), ink);
    }
    visuals
}

/// What a translucent colour looks like over an opaque `background` (egui's colours are
/// premultiplied).
pub fn over(color: Color32, background: Color32) -> Color32 {
    let a = f32::from(color.a()) / 255.0;
    let mix = |c: u8, b: u8| (f32::from(c) + f32::from(b) * (1.0 - a)).round().min(255.0) as u8;
    Color32::from_rgb(
        mix(color.r(), background.r()),
        mix(color.g(), background.g()),
        mix(color.b(), background.b()),
    )
}

/// `color` for text on `ui`'s panels: itself where it reads at 4.5:1, else toward the text.
pub fn text_color_on(ui: &egui::Ui, color: Color32) -> Color32 {
    let visuals = ui.visuals();
    readable(color, visuals.panel_fill, visuals.text_color())
}

/// A controller's name in the arm view's legend, readable on its dark background.
pub fn legend_color(kind: ControllerKind) -> Color32 {
    readable(controller_color(kind), BACKGROUND, Color32::WHITE)
}

/// A controller's name in its colour, readable on the panel behind it.
pub fn controller_label(
    ui: &mut egui::Ui,
    kind: ControllerKind,
    text: impl Into<egui::RichText>,
) -> egui::Response {
    ui.colored_label(text_color_on(ui, controller_color(kind)), text)
}

/// The least step from `color` toward `ink` (the theme's text colour) that reads on
/// `background` at WCAG's 4.5:1 for text; `ink` itself if none does.
pub fn readable(color: Color32, background: Color32, ink: Color32) -> Color32 {
    const STEPS: u8 = 20;
    (0..=STEPS)
        .map(|k| color.lerp_to_gamma(ink, f32::from(k) / f32::from(STEPS)))
        .find(|c| contrast(*c, background) >= TEXT_CONTRAST)
        .unwrap_or(ink)
}

/// WCAG 2.1's contrast for text (1.4.3).
pub const TEXT_CONTRAST: f64 = 4.5;

/// WCAG 2.1's contrast ratio of two opaque colours, 1 to 21.
pub fn contrast(a: Color32, b: Color32) -> f64 {
    let (la, lb) = (luminance(a), luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

/// WCAG 2.1's relative luminance of an sRGB colour (ecolor's sRGB decoding is WCAG's).
fn luminance(color: Color32) -> f64 {
    let linear = |channel| f64::from(egui::ecolor::linear_f32_from_gamma_u8(channel));
    0.2126 * linear(color.r()) + 0.7152 * linear(color.g()) + 0.0722 * linear(color.b())
}

/// The workbench windows' frame: without smooth drawing, no shadow (a software renderer pays
/// for its blur per pixel).
pub fn window_frame(ctx: &egui::Context, smooth: bool) -> egui::Frame {
    let frame = egui::Frame::window(&ctx.global_style());
    if smooth {
        frame
    } else {
        frame.shadow(egui::Shadow::NONE)
    }
}

/// A window of the whole app (the sweep map, the auto-tune, the observer), open while `open`,
/// its frame without a shadow unless `smooth`; the contents' result while it is shown. Its id
/// is `(id, title)`'s English `id`, so its place survives a change of language.
pub fn window<R>(
    ctx: &egui::Context,
    (id, title): (&str, &str),
    (smooth, open): (bool, &mut bool),
    (width, position): (f32, [f32; 2]),
    contents: impl FnOnce(&mut egui::Ui) -> R,
) -> Option<R> {
    let screen = ctx.content_rect();
    let window = egui::Window::new(title)
        .id(egui::Id::unique(id))
        .frame(window_frame(ctx, smooth))
        .open(open)
        .resizable(false);
    // On a narrow screen, the screen's width under the bar, scrolling both ways (a form row
    // wider than a phone scrolls sideways rather than pass the edge).
    let window = if crate::app::layout::is_narrow(screen.size()) {
        let width = screen.width() - 24.0;
        window
            .fixed_pos([8.0, 56.0])
            .fixed_size([width, (screen.height() - 140.0).max(160.0)])
            .scroll([true, true])
    } else {
        window.default_width(width).default_pos(position)
    };
    window.show(ctx, contents).and_then(|shown| shown.inner)
}

/// A panel's frame, unfilled without smooth drawing: the clear colour is the same, and a filled
/// panel is a textured fill of its whole area, which a software renderer pays for per pixel.
pub fn panel_frame(frame: egui::Frame, smooth: bool) -> egui::Frame {
    if smooth {
        frame
    } else {
        frame.fill(Color32::TRANSPARENT)
    }
}

/// Marks a view a lesson's step points at.
pub fn highlight(ui: &egui::Ui, rect: egui::Rect) {
    ui.painter().rect_stroke(
        rect.shrink(1.0),
        4.0,
        egui::Stroke::new(2.0, HIGHLIGHT),
        egui::StrokeKind::Inside,
    );
}

/// Spacing for fingers (targets at least 40 points, sliders wider) on a narrow screen, or
/// egui's own.
pub fn set_touch_spacing(ctx: &egui::Context, touch: bool) {
    ctx.all_styles_mut(|style| {
        let mut spacing = egui::style::Spacing::default();
        if touch {
            spacing.interact_size = egui::vec2(40.0, 40.0);
            spacing.button_padding = egui::vec2(10.0, 6.0);
            spacing.item_spacing = egui::vec2(8.0, 6.0);
            spacing.icon_width = 24.0;
            spacing.icon_width_inner = 14.0;
            spacing.slider_width = 170.0;
        }
        style.spacing = spacing;
    });
}

/// Whether to draw smoothly by default: a renderer without a GPU (SwiftShader in a browser,
/// llvmpipe or lavapipe) draws without anti-aliasing unless the user turns it on.
pub fn smooth_by_default(render_state: Option<&eframe::egui_wgpu::RenderState>) -> bool {
    render_state.is_none_or(|render_state| {
        render_state.adapter.get_info().device_type != eframe::wgpu::DeviceType::Cpu
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// WCAG 2.1's contrast for graphics such as plot lines (1.4.11).
    const GRAPHICS_CONTRAST: f64 = 3.0;

    /// The app's themes, as it sets them.
    fn themes() -> [(&'static str, egui::Visuals); 3] {
        [
            ("light", egui::Visuals::light()),
            ("dark", egui::Visuals::dark()),
            ("high-contrast", high_contrast()),
        ]
        .map(|(name, mut visuals)| {
            readable_theme(&mut visuals);
            (name, visuals)
        })
    }

    /// The high-contrast theme's text reads at WCAG's enhanced 7:1 (1.4.6), its controls'
    /// frames at 3:1 (1.4.11).
    #[test]
    fn the_high_contrast_theme_reads_at_7_to_1() {
        let visuals = high_contrast();
        let paper = visuals.panel_fill;
        for (what, color) in [
            ("text", visuals.text_color()),
            ("weak text", over(visuals.weak_text_color(), paper)),
            ("a warning", visuals.warn_fg_color),
            ("an error", visuals.error_fg_color),
        ] {
            let ratio = contrast(color, paper);
            assert!(ratio >= 7.0, "{what}: {ratio:.2}:1");
        }
        let widgets = &visuals.widgets;
        for (what, stroke) in [
            ("a control", widgets.inactive.bg_stroke),
            ("the hovered control", widgets.hovered.bg_stroke),
        ] {
            let ratio = contrast(stroke.color, paper);
            assert!(
                ratio >= GRAPHICS_CONTRAST && stroke.width >= 1.0,
                "{what}: {ratio:.2}:1"
            );
        }
    }

    #[test]
    fn contrast_is_wcag_s() {
        assert!((contrast(Color32::BLACK, Color32::WHITE) - 21.0).abs() < 1e-9);
        assert!((contrast(Color32::WHITE, Color32::WHITE) - 1.0).abs() < 1e-12);
        // WCAG's own example: #767676 on white is the lightest grey at 4.5:1.
        let grey = Color32::from_gray(0x76);
        assert!((contrast(grey, Color32::WHITE) - 4.54).abs() < 0.01);
    }

    /// Every controller's line keeps 3:1 against what a plot is drawn on in either theme (the
    /// app opens in the system's): the panel, the filled plot background when smooth, a
    /// window; and against the arm view.
    #[test]
    fn every_controllers_line_keeps_3_to_1_on_every_background() {
        for kind in ControllerKind::EVERY {
            let line = controller_color(kind);
            for (theme, visuals) in themes() {
                for (what, background) in [
                    ("panel", visuals.panel_fill),
                    ("filled plot", visuals.extreme_bg_color),
                    ("window", visuals.window_fill),
                ] {
                    let ratio = contrast(line, background);
                    assert!(
                        ratio >= GRAPHICS_CONTRAST,
                        "{} on the {theme} {what}: {ratio:.2}:1",
                        kind.name()
                    );
                }
            }
            let ratio = contrast(line, BACKGROUND);
            assert!(
                ratio >= GRAPHICS_CONTRAST,
                "{} on the arm view: {ratio:.2}:1",
                kind.name()
            );
        }
    }

    /// The theme's text, its weak text, warnings, errors and every controller's name keep
    /// 4.5:1 on the panels and windows they are written on.
    #[test]
    fn text_keeps_4_5_to_1() {
        for (theme, visuals) in themes() {
            for (what, background) in [
                ("panel", visuals.panel_fill),
                ("window", visuals.window_fill),
            ] {
                let text = visuals.text_color();
                let weak = over(visuals.weak_text_color(), background);
                for (which, color) in [
                    ("text", text),
                    ("weak text", weak),
                    ("a warning", visuals.warn_fg_color),
                    ("an error", visuals.error_fg_color),
                ] {
                    let ratio = contrast(color, background);
                    assert!(
                        ratio >= TEXT_CONTRAST,
                        "{theme} {which} on its {what}: {ratio:.2}:1"
                    );
                }
                for (which, color) in [("met", MET), ("better", BETTER), ("highlight", HIGHLIGHT)] {
                    let ratio = contrast(readable(color, background, text), background);
                    assert!(
                        ratio >= TEXT_CONTRAST,
                        "{which} in the {theme} {what}: {ratio:.2}:1"
                    );
                }
                for kind in ControllerKind::EVERY {
                    let name = readable(controller_color(kind), background, text);
                    let ratio = contrast(name, background);
                    assert!(
                        ratio >= TEXT_CONTRAST,
                        "{} in the {theme} {what}: {ratio:.2}:1",
                        kind.name()
                    );
                }
            }
        }
        // The arm view's legend, on its own dark background.
        for kind in ControllerKind::EVERY {
            let name = legend_color(kind);
            assert!(
                contrast(name, BACKGROUND) >= TEXT_CONTRAST,
                "{}",
                kind.name()
            );
        }
    }
}
