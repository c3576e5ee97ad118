//! The Record menu beside Save PNG: a clip's duration and rate, then Start; while recording,
//! its progress and Cancel.

use crate::app::action::Action;
use crate::app::io::video::{Clip, LONGEST_SECONDS, RATES};
use crate::app::lang::tr;
use crate::app::layout::rects;
use eframe::egui;

/// The Record menu beside Save PNG: the duration and the rate, then Start; while recording, the
/// progress and Cancel in its place. `shown`: whether the arm view or a plot is shown.
pub fn record_menu_ui(
    ui: &mut egui::Ui,
    clip: Clip,
    progress: Option<(usize, usize)>,
    shown: bool,
) -> Option<Action> {
    if let Some((frame, frames)) = progress {
        return progress_ui(ui, frame, frames);
    }
    let mut chosen = None;
    ui.add_enabled_ui(shown, |ui| {
        // Open while its fields are edited; Start closes it.
        let config = egui::containers::menu::MenuConfig::new()
            .close_behavior(egui::PopupCloseBehavior::CloseOnClickOutside);
        let (response, _) = egui::containers::menu::MenuButton::new(tr!("views-record"))
            .config(config)
            .ui(ui, |ui| chosen = clip_settings_ui(ui, clip));
        let response = response
            .on_hover_text(tr!("views-record-hover"))
            .on_disabled_hover_text(tr!("views-record-nothing-shown"));
        rects::record(ui.ctx(), "record.menu", response.rect);
    });
    chosen
}

/// A recording's progress bar and Cancel.
pub fn progress_ui(ui: &mut egui::Ui, frame: usize, frames: usize) -> Option<Action> {
    let share = frame as f32 / frames.max(1) as f32;
    // No tooltip: it would drop over the views being recorded.
    ui.add(egui::ProgressBar::new(share).desired_width(110.0).text(tr!(
        "views-recording-progress",
        frame = frame.to_string(),
        frames = frames.to_string()
    )));
    let cancel = ui.button(tr!("views-record-cancel"));
    rects::record(ui.ctx(), "record.cancel", cancel.rect);
    cancel.clicked().then_some(Action::CancelRecording)
}

/// The duration, the rate and Start (in the menu and in a narrow screen's sheet); a changed
/// setting is kept for the next time.
pub fn clip_settings_ui(ui: &mut egui::Ui, mut clip: Clip) -> Option<Action> {
    let before = clip;
    ui.horizontal(|ui| {
        ui.label(tr!("views-record-duration"));
        let seconds = ui.add(
            egui::DragValue::new(&mut clip.seconds)
                .range(0.2..=LONGEST_SECONDS)
                .speed(0.1)
                .max_decimals(1)
                .suffix(" s"),
        );
        rects::record(ui.ctx(), "record.seconds", seconds.rect);
    });
    egui::ComboBox::new("views-record-fps", tr!("views-record-fps"))
        .selected_text(clip.fps.to_string())
        .show_ui(ui, |ui| {
            for rate in RATES {
                ui.selectable_value(&mut clip.fps, rate, rate.to_string());
            }
        });
    ui.weak(tr!("views-record-frames", count = clip.frames()));
    let start = ui.button(tr!("views-record-start"));
    rects::record(ui.ctx(), "record.start", start.rect);
    if start.clicked() {
        ui.close();
        return Some(Action::Record(clip));
    }
    (clip != before).then_some(Action::SetClip(clip))
}
