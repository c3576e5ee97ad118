//! The app's look in one place: the controllers' colours, the lesson's highlight, the colours of
//! better and worse, and frames a software renderer can afford.

use crate::control::ControllerKind;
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
/// its frame without a shadow unless `smooth`; the contents' result while it is shown.
pub fn window<R>(
    ctx: &egui::Context,
    title: &str,
    (smooth, open): (bool, &mut bool),
    (width, position): (f32, [f32; 2]),
    contents: impl FnOnce(&mut egui::Ui) -> R,
) -> Option<R> {
    let screen = ctx.content_rect();
    let window = egui::Window::new(title)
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
