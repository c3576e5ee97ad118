//! The bars above the views: the whole app's (the transport, the Lessons and Save PNG menus,
//! the workbench's windows, the readout and the top bar's message) and an embedded page's
//! (play, reset, the time and a link to the whole app).

use super::record_menu;
use crate::app::access;
use crate::app::action::{Action, Window};
use crate::app::error::Notice;
use crate::app::io::export;
use crate::app::lab::transport::SPEEDS;
use crate::app::lang::tr;
use crate::app::layout::Sheet;
use crate::app::layout::rects;
use crate::app::style::highlight;
use crate::app::teaching::library::MenuEntry;
use crate::app::workbench::WindowRow;
use eframe::egui;

/// What the bars read.
pub struct BarInputs<'a> {
    pub transport: TransportInputs,
    /// The open lesson's name.
    pub lesson: Option<&'a str>,
    /// The Lessons menu.
    pub lessons: &'a [MenuEntry<'a>],
    pub pictures: PictureInputs<'a>,
    /// The workbench's toggles (`Workbench::toggles`) and whether each window is open.
    pub windows: &'a [(&'static WindowRow, bool)],
    /// The observer's toggle is what the lesson's step points at.
    pub observer_marked: bool,
    /// The simulated time, the real-time factor, frames per second and the app's own time.
    pub readout: String,
    pub notice: Option<&'a Notice>,
    /// A link to the whole app on this configuration (the page only).
    pub full_app_link: Option<String>,
    /// The sheet open over a narrow screen's views.
    pub sheet: Option<Sheet>,
}

/// What the transport shows.
pub struct TransportInputs {
    pub time: f64,
    pub playing: bool,
    pub speed: f64,
    pub horizon: f64,
    pub horizon_reached: bool,
}

/// What Save PNG and Record offer.
pub struct PictureInputs<'a> {
    /// Whether the arm view is shown, and the plots shown by name.
    pub arm_shown: bool,
    pub plots: &'a [&'static str],
    /// Whether either is shown (`Layout::shows_arm_or_plots`).
    pub views_shown: bool,
    pub exporting: bool,
    /// The Record menu's setting, and a recording's frames taken and to take.
    pub clip: crate::app::io::video::Clip,
    pub recording: Option<(usize, usize)>,
}

/// The whole app's bar.
pub fn top_bar_ui(ui: &mut egui::Ui, inputs: &BarInputs<'_>) -> Vec<Action> {
    let mut actions = Vec::new();
    ui.horizontal_wrapped(|ui| {
        ui.heading("fuzzyarm");
        ui.separator();
        actions.extend(transport_ui(ui, inputs));
        ui.separator();
        actions.extend(lessons_menu_ui(ui, inputs));
        actions.extend(save_png_menu_ui(ui, inputs));
        actions.extend(record_menu::record_menu_ui(
            ui,
            inputs.pictures.clip,
            inputs.pictures.recording,
            inputs.pictures.views_shown,
        ));
        actions.extend(windows_ui(ui, inputs));
        ui.separator();
        // One line: on a narrow window the whole readout moves to the next row.
        ui.add(egui::Label::new(&inputs.readout).extend())
            .on_hover_text(tr!("views-readout-hover"));
    });
    actions.extend(notice_ui(ui, inputs.notice));
    actions
}

/// The embedded page's bar: play, reset, the time, and the way to the whole app.
pub fn embed_bar_ui(ui: &mut egui::Ui, inputs: &BarInputs<'_>) -> Vec<Action> {
    let mut actions = Vec::new();
    ui.horizontal(|ui| {
        actions.extend(play_ui(ui, inputs.transport.playing));
        if ui
            .button(tr!("views-reset"))
            .on_hover_text(tr!("views-reset-embed-hover"))
            .clicked()
        {
            actions.push(Action::Reset);
        }
        ui.label(format!("t = {:.2} s", inputs.transport.time));
        match &inputs.full_app_link {
            Some(link) => {
                ui.hyperlink_to("fuzzyarm", link)
                    .on_hover_text(tr!("views-full-app-link-hover"));
            }
            None => {
                ui.weak("fuzzyarm");
            }
        }
    });
    if let Some(Notice::Error(error)) = inputs.notice {
        ui.colored_label(ui.visuals().error_fg_color, error.message());
    }
    actions
}

fn play_ui(ui: &mut egui::Ui, playing: bool) -> Option<Action> {
    let label = if playing {
        tr!("views-pause")
    } else {
        tr!("views-play")
    };
    let play = ui.button(label).on_hover_text(tr!("views-play-hover"));
    rects::record(ui.ctx(), "play_button", play.rect);
    play.clicked().then_some(Action::TogglePlay)
}

/// Play/pause, step, reset, speed, run to the end.
fn transport_ui(ui: &mut egui::Ui, inputs: &BarInputs<'_>) -> Vec<Action> {
    let mut actions: Vec<Action> = play_ui(ui, inputs.transport.playing).into_iter().collect();
    actions.extend(step_ui(ui));
    actions.extend(reset_ui(ui));
    actions.extend(speed_ui(ui, inputs));
    actions
}

fn step_ui(ui: &mut egui::Ui) -> Option<Action> {
    ui.button(tr!("views-step"))
        .on_hover_text(tr!("views-step-hover"))
        .clicked()
        .then_some(Action::Step)
}

fn reset_ui(ui: &mut egui::Ui) -> Option<Action> {
    let reset = ui
        .button(tr!("views-reset"))
        .on_hover_text(tr!("views-reset-hover"));
    rects::record(ui.ctx(), "reset_button", reset.rect);
    reset.clicked().then_some(Action::Reset)
}

/// The speed and Run to the end.
fn speed_ui(ui: &mut egui::Ui, inputs: &BarInputs<'_>) -> Vec<Action> {
    let mut actions = Vec::new();
    let mut speed = inputs.transport.speed;
    let rail = egui::Slider::new(&mut speed, SPEEDS)
        .logarithmic(true)
        .text(tr!("views-speed"))
        .suffix("x");
    let slider = ui.add(rail);
    let ends = (*SPEEDS.start(), *SPEEDS.end());
    let slider = super::slider_keys::jump(ui, slider, &mut speed, ends, true);
    if slider.on_hover_text(tr!("views-speed-hover")).changed() {
        actions.push(Action::SetSpeed(speed));
    }
    if ui
        .add_enabled(
            !inputs.transport.horizon_reached,
            egui::Button::new(tr!(
                "views-run-to-end",
                horizon = inputs.transport.horizon.to_string()
            )),
        )
        .on_hover_text(tr!("views-run-to-end-hover"))
        .clicked()
    {
        actions.push(Action::RunToEnd);
    }
    actions
}

/// The Lessons menu: the shipped lessons and the site's, then a lesson from a file.
fn lessons_menu_ui(ui: &mut egui::Ui, inputs: &BarInputs<'_>) -> Option<Action> {
    let mut chosen = None;
    let response = ui.menu_button(tr!("views-lessons"), |ui| {
        chosen = lesson_entries_ui(ui, inputs);
        if chosen.is_some() {
            ui.close();
        }
    });
    rects::record(ui.ctx(), "lessons_menu", response.response.rect);
    chosen
}

/// Each lesson of the menu, then recording one and a lesson from a file.
fn lesson_entries_ui(ui: &mut egui::Ui, inputs: &BarInputs<'_>) -> Option<Action> {
    let (entries, current) = (inputs.lessons, inputs.lesson);
    let mut chosen = None;
    {
        for entry in entries {
            let title = if entry.problems > 0 {
                egui::RichText::new(tr!("views-lesson-does-not-check", title = entry.title))
                    .color(ui.visuals().error_fg_color)
            } else if entry.loading {
                egui::RichText::new(tr!("views-lesson-loading", title = entry.title)).weak()
            } else {
                egui::RichText::new(entry.title)
            };
            let item = ui
                .selectable_label(current == Some(entry.name), title)
                .on_hover_text(entry.summary.as_ref());
            rects::record(ui.ctx(), format!("lessons_menu.{}", entry.name), item.rect);
            if item.clicked() {
                chosen = Some(Action::OpenLesson {
                    name: entry.name.to_string(),
                    step: 0,
                });
            }
        }
        ui.separator();
        let record = ui
            .button(tr!("views-record-lesson"))
            .on_hover_text(tr!("views-record-lesson-hover"));
        rects::record(ui.ctx(), "lessons_menu.record", record.rect);
        if record.clicked() {
            chosen = Some(Action::SetWindow(Window::Record, true));
        }
        let file = ui
            .button(tr!("views-open-lesson-file"))
            .on_hover_text(tr!("views-open-lesson-file-hover"));
        rects::record(ui.ctx(), "lessons_menu.file", file.rect);
        if file.clicked() {
            chosen = Some(Action::PickLesson);
        }
    }
    chosen
}

/// The toggles of the workbench's windows (the sweep map, the auto-tune, the robustness and the
/// observer).
fn windows_ui(ui: &mut egui::Ui, inputs: &BarInputs<'_>) -> Vec<Action> {
    let mut actions = Vec::new();
    for &(row, open) in inputs.windows {
        let Some((_, name, _)) = row.toggle else {
            continue;
        };
        // The toggle's label is its window's title, in the workbench's words.
        let (label, hint) = (row.shown_title(), row.toggle_hover());
        let mut toggled = open;
        let toggle = ui.toggle_value(&mut toggled, label).on_hover_text(hint);
        if row.window == Window::Observer && inputs.observer_marked {
            highlight(ui, toggle.rect.expand(2.0));
        }
        rects::record(ui.ctx(), name, toggle.rect);
        if toggled != open {
            actions.push(Action::SetWindow(row.window, toggled));
        }
    }
    actions
}

/// The "Save PNG" menu of the top bar: the whole window, the arm and plots, the arm view if
/// shown, and each plot shown (`plots`, by name).
fn save_png_menu_ui(ui: &mut egui::Ui, inputs: &BarInputs<'_>) -> Option<Action> {
    let mut chosen = None;
    ui.add_enabled_ui(!inputs.pictures.exporting, |ui| {
        let response = ui
            .menu_button(tr!("views-save-png"), |ui| {
                chosen = picture_entries_ui(ui, inputs);
                if chosen.is_some() {
                    ui.close();
                }
            })
            .response
            .on_hover_text(tr!("views-save-png-hover"));
        rects::record(ui.ctx(), "export.menu", response.rect);
    });
    chosen.map(Action::SavePicture)
}

/// The pictures Save PNG offers.
fn picture_entries_ui(ui: &mut egui::Ui, inputs: &BarInputs<'_>) -> Option<export::Target> {
    let mut chosen = None;
    let mut entry = |ui: &mut egui::Ui, target: export::Target| {
        let response = ui.button(target.menu_label());
        rects::record(
            ui.ctx(),
            format!("export.{}", target.label()),
            response.rect,
        );
        if response.clicked() {
            chosen = Some(target);
        }
    };
    entry(ui, export::Target::Window);
    if inputs.pictures.views_shown {
        entry(ui, export::Target::Views);
    }
    if inputs.pictures.arm_shown {
        entry(ui, export::Target::Arm);
    }
    for &name in inputs.pictures.plots {
        entry(ui, export::Target::Plot(name));
    }
    chosen
}

/// A narrow screen's bar: play or pause, reset, the time, and a menu holding the rest of the
/// whole app's bar (the transport, the lessons, the pictures, the windows, the readout).
pub fn compact_bar_ui(ui: &mut egui::Ui, inputs: &BarInputs<'_>) -> Vec<Action> {
    let mut actions = Vec::new();
    ui.horizontal(|ui| {
        actions.extend(play_ui(ui, inputs.transport.playing));
        actions.extend(reset_ui(ui));
        ui.label(format!("t = {:.2} s", inputs.transport.time));
        ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
            // A sheet, as the controls are: taller than a phone, it scrolls under a finger.
            let shown = inputs.sheet == Some(Sheet::Menu);
            let menu = ui.add(egui::Button::selectable(shown, Sheet::Menu.title()));
            rects::record(ui.ctx(), "menu", menu.rect);
            if menu.clicked() {
                actions.push(Action::SetSheet((!shown).then_some(Sheet::Menu)));
            }
        });
    });
    // Its own row: a phone's bar has no room beside Menu.
    if let Some((frame, frames)) = inputs.pictures.recording {
        ui.horizontal(|ui| actions.extend(record_menu::progress_ui(ui, frame, frames)));
    }
    actions.extend(notice_ui(ui, inputs.notice));
    actions
}

/// The compact bar's menu, one entry under the other, in its sheet.
pub fn menu_ui(ui: &mut egui::Ui, inputs: &BarInputs<'_>) -> Vec<Action> {
    let mut actions: Vec<Action> = step_ui(ui).into_iter().collect();
    actions.extend(speed_ui(ui, inputs));
    ui.separator();
    ui.weak(tr!("views-lessons"));
    actions.extend(lesson_entries_ui(ui, inputs));
    ui.separator();
    ui.weak(tr!("views-save-png"));
    ui.add_enabled_ui(!inputs.pictures.exporting, |ui| {
        let picture = picture_entries_ui(ui, inputs);
        actions.extend(picture.map(Action::SavePicture));
    });
    ui.separator();
    ui.weak(tr!("views-record"));
    match inputs.pictures.recording {
        Some((frame, frames)) => {
            ui.horizontal(|ui| actions.extend(record_menu::progress_ui(ui, frame, frames)));
        }
        None if inputs.pictures.views_shown => {
            actions.extend(record_menu::clip_settings_ui(ui, inputs.pictures.clip));
        }
        None => {
            ui.weak(tr!("views-record-nothing-shown"));
        }
    }
    ui.separator();
    actions.extend(windows_ui(ui, inputs));
    ui.separator();
    ui.add(egui::Label::new(egui::RichText::new(&inputs.readout).small()).wrap());
    actions
}

/// The top bar's message and its dismiss button.
fn notice_ui(ui: &mut egui::Ui, notice: Option<&Notice>) -> Option<Action> {
    let notice = notice?;
    let dismissed = ui
        .horizontal_wrapped(|ui| {
            let said = match notice {
                Notice::Info(text) => ui.label(text),
                Notice::Error(error) => {
                    ui.colored_label(ui.visuals().error_fg_color, error.message())
                }
            };
            access::mark_live(ui.ctx(), said.id, egui::accesskit::Live::Polite);
            let dismiss = ui.small_button(tr!("views-dismiss"));
            rects::record(ui.ctx(), "notice.dismiss", dismiss.rect);
            dismiss.clicked()
        })
        .inner;
    dismissed.then_some(Action::Dismiss)
}

/// A narrow screen's bottom bar: the sheets that open over the views.
pub fn sheet_tabs_ui(
    ui: &mut egui::Ui,
    open: Option<Sheet>,
    lesson_marked: bool,
) -> Option<Action> {
    let mut chosen = None;
    ui.columns(2, |columns| {
        for (ui, sheet) in columns.iter_mut().zip([Sheet::Controls, Sheet::Lesson]) {
            let shown = open == Some(sheet);
            let tab = ui.add_sized(
                [ui.available_width(), ui.spacing().interact_size.y],
                egui::Button::selectable(shown, sheet.title()),
            );
            if sheet == Sheet::Lesson && lesson_marked && !shown {
                highlight(ui, tab.rect.expand(1.0));
            }
            rects::record(ui.ctx(), format!("sheet.{}", sheet.label()), tab.rect);
            if tab.clicked() {
                chosen = Some(Action::SetSheet((!shown).then_some(sheet)));
            }
        }
    });
    chosen
}
