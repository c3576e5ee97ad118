//! The views and where they go. Each view reads what it is given and returns the actions it
//! asks for; [`Views::show`] places one [`Phase`] of the frame (the bar, the side panels, the
//! arm and the plots) and hands its actions back, so the app applies them before the next
//! phase is drawn (a lesson opened from the bar shows in this very frame).

pub mod arm_scene;
pub mod config_io;
pub mod controls;
pub mod decimate;
pub mod describe;
pub mod markers;
pub mod metrics;
pub mod plots;
pub mod record_menu;
pub mod slider_keys;
pub mod table;
pub mod top_bar;

use crate::app::access;
use crate::app::action::{Action, FollowAction};
use crate::app::io::page;
use crate::app::io::pictures::Pictures;
use crate::app::lab::Lab;
use crate::app::lang::tr;
use crate::app::layout::shell::Shell;
use crate::app::layout::{Layout, Place, Sheet, rects};
use crate::app::profile::{self, FrameProfile};
use crate::app::style::{highlight, panel_frame};
use crate::app::teaching::Teaching;
use crate::app::teaching::lesson::{self, LessonInputs};
use crate::app::workbench::WindowRow;
use crate::app::workbench::observer::ObserverView;
use crate::render::arm_view::ArmView;
use crate::view::View;
use controls::{ControlsInputs, ControlsView};
use eframe::egui;
use plots::{PlotInputs, PlotsView};
use top_bar::{BarInputs, PictureInputs, TransportInputs};
use web_time::Instant;

/// Share of a narrow screen's height a sheet covers: the views above it stay in sight.
const SHEET_SHARE: f32 = 0.55;
/// Each plot's height in a narrow screen's stacked views, points.
const STACKED_PLOT_HEIGHT: f32 = 170.0;

/// The frame's views in the order they are placed; each phase's actions are applied before the
/// next is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// The whole app's bar, a narrow screen's compact one, or an embedded page's.
    Bar,
    /// The left panel of controls; on a narrow screen, the sheet tabs at the bottom.
    Controls,
    /// The lesson's panel; on a narrow screen, the open sheet.
    Lesson,
    /// The observer's and the metrics' panels, the arm and the plots; on a narrow screen, the
    /// stacked column.
    Main,
}

impl Phase {
    pub const ALL: [Phase; 4] = [Phase::Bar, Phase::Controls, Phase::Lesson, Phase::Main];
}

/// What the views read this frame.
pub struct Frame<'a> {
    pub lab: &'a Lab,
    pub teaching: &'a Teaching,
    pub pictures: &'a Pictures,
    pub shell: &'a Shell,
    pub layout: &'a Layout,
    /// The workbench's toggles for the bar (`Workbench::toggles`).
    pub windows: &'a [(&'static WindowRow, bool)],
    pub observer_open: bool,
    /// The robot's own shape, where it has one.
    pub shapes: &'a crate::app::io::shapes::Shapes,
}

/// The views' own state.
#[derive(Default)]
pub struct Views {
    pub controls: ControlsView,
    pub plots: PlotsView,
    /// The arm view's zoom and pan.
    pub arm: ArmView,
}

impl Views {
    /// Places `phase`'s views; what they ask for. The observer's panel (a lesson step may show
    /// it beside the plots) is the workbench window's own state.
    pub fn show(
        &mut self,
        phase: Phase,
        ui: &mut egui::Ui,
        frame: &Frame<'_>,
        observer: &mut ObserverView,
        profile: &mut FrameProfile,
    ) -> Vec<Action> {
        let layout = frame.layout;
        let style = ui.ctx().global_style();
        let side = panel_frame(egui::Frame::side_top_panel(&style), frame.shell.smooth);
        let central = panel_frame(egui::Frame::central_panel(&style), frame.shell.smooth);
        match (phase, layout.narrow) {
            (Phase::Bar, _) => {
                egui::Panel::top("top")
                    .show(ui, |ui| bar_ui(ui, frame, profile))
                    .inner
            }
            (Phase::Controls, false) if layout.whole_app => {
                egui::Panel::left("controls")
                    .frame(side)
                    .resizable(true)
                    .default_size(300.0)
                    .show(ui, |ui| {
                        egui::ScrollArea::vertical()
                            .show(ui, |ui| self.controls_ui(ui, frame))
                            .inner
                    })
                    .inner
            }
            (Phase::Controls, false) => Vec::new(),
            (Phase::Controls, true) => {
                let marked = layout.lesson.is_some();
                let sheet = frame.shell.sheet;
                egui::Panel::bottom("sheet tabs")
                    .frame(side)
                    .show(ui, |ui| top_bar::sheet_tabs_ui(ui, sheet, marked))
                    .inner
                    .into_iter()
                    .collect()
            }
            (Phase::Lesson, false) => match layout.lesson {
                Some(Place::Side) => {
                    egui::Panel::right("lesson")
                        .frame(side)
                        .resizable(true)
                        .default_size(330.0)
                        .show(ui, |ui| lesson_panel_ui(ui, frame))
                        .inner
                }
                Some(Place::Centre) => {
                    egui::CentralPanel::default()
                        .frame(central)
                        .show(ui, |ui| lesson_panel_ui(ui, frame))
                        .inner
                }
                None => Vec::new(),
            },
            (Phase::Lesson, true) => match frame.shell.sheet {
                Some(sheet) => {
                    let height = (ui.ctx().content_rect().height() * SHEET_SHARE).max(200.0);
                    egui::Panel::bottom("sheet")
                        .frame(side)
                        .resizable(false)
                        .exact_size(height)
                        .show(ui, |ui| self.sheet_ui(ui, sheet, frame, profile))
                        .inner
                }
                None => Vec::new(),
            },
            (Phase::Main, false) => {
                self.side_panels_ui(ui, frame, observer, (side, central));
                if !layout.shows_arm_or_plots() {
                    return Vec::new();
                }
                let shown = egui::CentralPanel::default()
                    .frame(central)
                    .show(ui, |ui| self.central_ui(ui, frame, profile));
                // What Record records, and Save PNG's "arm and plots".
                rects::record(ui.ctx(), "views", shown.response.rect);
                shown.inner
            }
            (Phase::Main, true) => {
                let shown = egui::CentralPanel::default()
                    .frame(central)
                    .show(ui, |ui| self.stacked_ui(ui, frame, profile));
                if layout.shows_arm_or_plots() {
                    rects::record(ui.ctx(), "views", shown.response.rect);
                }
                shown.inner
            }
        }
    }

    /// The observer's and the metrics' panels, where the layout places them.
    fn side_panels_ui(
        &mut self,
        ui: &mut egui::Ui,
        frame: &Frame<'_>,
        observer: &mut ObserverView,
        (side, central): (egui::Frame, egui::Frame),
    ) {
        let layout = frame.layout;
        let (session, scrub) = (&frame.lab.session, frame.lab.scrub);
        let observer_ui = |ui: &mut egui::Ui| {
            egui::ScrollArea::vertical().show(ui, |ui| observer.show(ui, session, scrub));
        };
        match layout.observer {
            Some(Place::Side) => {
                egui::Panel::right("observer")
                    .frame(side)
                    .resizable(true)
                    .default_size(600.0)
                    .show(ui, observer_ui);
            }
            Some(Place::Centre) => {
                egui::CentralPanel::default()
                    .frame(central)
                    .show(ui, observer_ui);
            }
            None => {}
        }
        let joints = &self.plots.joints;
        match layout.metrics {
            Some(Place::Side) => {
                egui::Panel::bottom("metrics")
                    .frame(side)
                    .resizable(true)
                    .default_size(220.0)
                    .show(ui, |ui| {
                        metrics_in(ui, egui::ScrollArea::both(), frame, joints);
                        if layout.highlights(View::Metrics) {
                            highlight(ui, ui.min_rect());
                        }
                    });
            }
            Some(Place::Centre) => {
                egui::CentralPanel::default().frame(central).show(ui, |ui| {
                    metrics_in(ui, egui::ScrollArea::both(), frame, joints)
                });
            }
            None => {}
        }
    }

    /// The left panel.
    fn controls_ui(&mut self, ui: &mut egui::Ui, frame: &Frame<'_>) -> Vec<Action> {
        let lab = frame.lab;
        let rows = lab.designs.rows();
        let inputs = ControlsInputs {
            config: lab.session.config(),
            preset: &lab.preset,
            designs: &rows,
            rejected: lab.rejected.as_ref(),
            high_contrast: frame.shell.high_contrast,
            lang: crate::app::lang::current(),
            sound: frame.shell.sound.settings,
            sound_refused: frame.shell.sound.refused(),
        };
        self.controls.show(ui, &inputs)
    }

    /// A sheet: its title and Hide, its view scrolling under them.
    fn sheet_ui(
        &mut self,
        ui: &mut egui::Ui,
        sheet: Sheet,
        frame: &Frame<'_>,
        profile: &FrameProfile,
    ) -> Vec<Action> {
        let mut actions = Vec::new();
        ui.horizontal(|ui| {
            ui.strong(sheet.title());
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                // "Hide": the lesson panel has its own Close, which closes the lesson.
                let close = ui
                    .button(tr!("views-sheet-hide"))
                    .on_hover_text(tr!("views-sheet-hide-hover"));
                rects::record(ui.ctx(), "sheet.close", close.rect);
                if close.clicked() {
                    actions.push(Action::SetSheet(None));
                }
            });
        });
        ui.separator();
        actions.extend(match sheet {
            Sheet::Controls => {
                egui::ScrollArea::vertical()
                    .id_salt("controls sheet")
                    .show(ui, |ui| self.controls_ui(ui, frame))
                    .inner
            }
            Sheet::Lesson => lesson_panel_ui(ui, frame),
            Sheet::Menu => {
                let mut chosen = with_bar_inputs(frame, profile, |inputs| {
                    egui::ScrollArea::vertical()
                        .id_salt("menu sheet")
                        .show(ui, |ui| top_bar::menu_ui(ui, inputs))
                        .inner
                });
                // A choice closes the menu (a lesson's sheet or a window opens instead);
                // the speed slider leaves it open.
                if chosen.iter().any(|a| !matches!(a, Action::SetSpeed(_))) {
                    chosen.insert(0, Action::SetSheet(None));
                }
                chosen
            }
        });
        actions
    }

    /// The arm view beside the plot column.
    // Alike in signature to `stacked_ui`, the other way to place the same views.
    fn central_ui(
        &mut self,
        ui: &mut egui::Ui,
        frame: &Frame<'_>,
        profile: &mut FrameProfile,
    ) -> Vec<Action> {
        let layout = frame.layout;
        let height = ui.available_height();
        let lab = Shown::of(frame);
        let solo: Vec<&'static crate::plots::Plot> = frame
            .pictures
            .export
            .solo_plot()
            .and_then(crate::plots::plot)
            .into_iter()
            .collect();
        let mut actions = Vec::new();
        let mut pushed = None;
        let spatial = frame.lab.config().arm.urdf.is_some();
        ui.horizontal_top(|ui| {
            let total = ui.available_width();
            if layout.arm {
                let side = if layout.plot_column() {
                    // Whole points, so the plots beside it do not sit between pixels.
                    (total * arm_share(ui.ctx(), spatial))
                        .clamp(120.0, (total - 240.0).max(120.0))
                        .round()
                } else {
                    total
                };
                pushed = arm_ui(
                    ui,
                    &mut self.arm,
                    (frame, &lab.designs),
                    egui::vec2(side, height),
                );
                if layout.plot_column() {
                    splitter_ui(ui, spatial, total, height);
                }
            }
            if !layout.plot_column() {
                return;
            }
            let plots = if solo.is_empty() {
                &layout.plots
            } else {
                &solo
            };
            let shown = (&lab.designs[..], &plots[..], &lab.highlighted[..]);
            let controls = (layout.whole_app, None);
            actions = ui
                .vertical(|ui| self.plots_ui(ui, frame, shown, controls, profile))
                .inner;
        });
        actions.extend(pushed);
        actions
    }

    /// A narrow screen's views, one under the other at the full width: the arm, the plots
    /// with the timeline, the metrics; the column scrolls under a finger.
    fn stacked_ui(
        &mut self,
        ui: &mut egui::Ui,
        frame: &Frame<'_>,
        profile: &mut FrameProfile,
    ) -> Vec<Action> {
        let layout = frame.layout;
        let width = ui.available_width();
        let screen = ui.ctx().content_rect().height();
        let lab = Shown::of(frame);
        let mut actions = Vec::new();
        egui::ScrollArea::vertical()
            .id_salt("stacked views")
            .auto_shrink([false, false])
            .show(ui, |ui| {
                ui.set_max_width(width);
                let side = width.min(screen * 0.45).max(160.0);
                let pushed = arm_ui(
                    ui,
                    &mut self.arm,
                    (frame, &lab.designs),
                    egui::vec2(width, side),
                );
                let shown = (&lab.designs[..], &layout.plots[..], &lab.highlighted[..]);
                let controls = (true, Some(STACKED_PLOT_HEIGHT));
                actions = self.plots_ui(ui, frame, shown, controls, profile);
                actions.extend(pushed);
                ui.separator();
                let sideways = egui::ScrollArea::horizontal().id_salt("stacked metrics");
                let table = metrics_in(ui, sideways, frame, &self.plots.joints);
                if layout.highlights(View::Metrics) {
                    highlight(ui, table);
                }
            });
        actions
    }

    /// The plots, timed for the frame's profile; `(controls, stacked)` as [`plot_inputs`] takes
    /// them.
    fn plots_ui(
        &mut self,
        ui: &mut egui::Ui,
        frame: &Frame<'_>,
        shown: PlotsShown<'_>,
        (controls, stacked): (bool, Option<f32>),
        profile: &mut FrameProfile,
    ) -> Vec<Action> {
        let started = Instant::now();
        let inputs = plot_inputs(frame, shown, controls, stacked);
        let actions = self.plots.show(ui, &inputs);
        profile.plots.record(profile::ms(started.elapsed()));
        actions
    }
}

/// Where the arm view's share of the central width is remembered (egui's persisted memory:
/// across reloads).
const ARM_SHARE_ID: &str = "arm view share";
/// The arm view's share when none was chosen: a planar arm's, and one in 3-D's (a robot needs
/// the room more than a two-link arm).
const ARM_SHARE: [f32; 2] = [0.38, 0.5];

/// The share of the central width the arm view takes beside the plots.
fn arm_share(ctx: &egui::Context, spatial: bool) -> f32 {
    let chosen = ctx.data_mut(|d| d.get_persisted::<f32>(egui::Id::unique(ARM_SHARE_ID)));
    chosen.unwrap_or(ARM_SHARE[usize::from(spatial)])
}

/// The handle between the arm view and the plots: a drag (or the arrow keys once focused)
/// moves it, within a fifth and four fifths of the width; a double click goes back to the
/// default.
fn splitter_ui(ui: &mut egui::Ui, spatial: bool, total: f32, height: f32) {
    let (rect, response) =
        ui.allocate_exact_size(egui::vec2(8.0, height), egui::Sense::click_and_drag());
    let share = arm_share(ui.ctx(), spatial);
    response.widget_info(|| {
        egui::WidgetInfo::slider(true, f64::from(share), tr!("views-arm-splitter"))
    });
    let keys = if response.has_focus() {
        // The arrows move the handle, not the focus.
        let arrows = egui::EventFilter {
            horizontal_arrows: true,
            ..Default::default()
        };
        ui.memory_mut(|m| m.set_focus_lock_filter(response.id, arrows));
        ui.input(|i| {
            f32::from(u8::from(i.key_pressed(egui::Key::ArrowRight)))
                - f32::from(u8::from(i.key_pressed(egui::Key::ArrowLeft)))
        })
    } else {
        0.0
    };
    let moved = response.drag_delta().x / total.max(1.0) + 0.02 * keys;
    let id = egui::Id::unique(ARM_SHARE_ID);
    if response.double_clicked() {
        ui.ctx().data_mut(|d| d.remove::<f32>(id));
    } else if moved != 0.0 {
        let share = (share + moved).clamp(0.2, 0.8);
        ui.ctx().data_mut(|d| d.insert_persisted(id, share));
    }
    let active = response.hovered() || response.dragged() || response.has_focus();
    if active {
        ui.ctx().set_cursor_icon(egui::CursorIcon::ResizeColumn);
    }
    let stroke = if active {
        ui.visuals().widgets.active.fg_stroke
    } else {
        ui.visuals().widgets.noninteractive.bg_stroke
    };
    ui.painter().vline(rect.center().x, rect.y_range(), stroke);
}

/// What the main views show beside the live runs: the pinned designs (as ghosts) and the plots a
/// lesson highlights.
struct Shown<'a> {
    designs: Vec<(&'a str, &'a crate::session::Session)>,
    highlighted: Vec<&'static str>,
}

impl<'a> Shown<'a> {
    fn of(frame: &'a Frame<'_>) -> Self {
        Self {
            designs: frame.lab.designs.shown(),
            highlighted: frame.layout.highlighted_plots(),
        }
    }
}

/// What the plot column reads: the live runs and the `shown` designs (as ghosts), plots and
/// highlighted plots; with the window's and joints' `controls`; `stacked` on a phone.
fn plot_inputs<'a>(
    frame: &'a Frame<'_>,
    (designs, plots, highlighted): PlotsShown<'a>,
    controls: bool,
    stacked: Option<f32>,
) -> PlotInputs<'a> {
    PlotInputs {
        session: &frame.lab.session,
        designs,
        plots,
        highlighted,
        scrub: frame.lab.scrub,
        smooth: frame.shell.smooth,
        controls,
        choose: !frame.layout.plots_by_step,
        labelled: frame.pictures.picturing(),
        stacked,
    }
}

/// The shown designs, the plots and the highlighted plots' names.
type PlotsShown<'a> = (
    &'a [(&'a str, &'a crate::session::Session)],
    &'a [&'static crate::plots::Plot],
    &'a [&'static str],
);

/// The bar above the views: the whole app's, a narrow screen's compact one, or an embedded
/// page's.
fn bar_ui(ui: &mut egui::Ui, frame: &Frame<'_>, profile: &FrameProfile) -> Vec<Action> {
    let layout = frame.layout;
    with_bar_inputs(frame, profile, |inputs| {
        if layout.embedded {
            top_bar::embed_bar_ui(ui, inputs)
        } else if layout.narrow {
            top_bar::compact_bar_ui(ui, inputs)
        } else {
            top_bar::top_bar_ui(ui, inputs)
        }
    })
}

/// What the bars and a narrow screen's menu read, handed to `show`.
fn with_bar_inputs<R>(
    frame: &Frame<'_>,
    profile: &FrameProfile,
    show: impl FnOnce(&BarInputs<'_>) -> R,
) -> R {
    let (lab, layout, pictures) = (frame.lab, frame.layout, frame.pictures);
    let plots: Vec<&'static str> = layout.plots.iter().map(|plot| plot.name).collect();
    let lessons = frame.teaching.library.entries();
    let summary = profile.summary();
    let recording = pictures.recording();
    let inputs = BarInputs {
        transport: TransportInputs {
            time: lab.session.time(),
            playing: lab.transport.playing,
            speed: lab.transport.speed,
            horizon: lab.config().simulation.horizon,
            horizon_reached: lab.session.horizon_reached(),
        },
        lesson: frame.teaching.lesson.as_ref().map(|l| l.name.as_str()),
        lessons: &lessons,
        pictures: PictureInputs {
            arm_shown: layout.arm,
            plots: &plots,
            views_shown: layout.shows_arm_or_plots(),
            exporting: pictures.export.busy() || recording,
            clip: pictures.video.clip,
            recording: pictures.video.progress(),
        },
        windows: frame.windows,
        observer_marked: layout.highlights(View::Observer),
        // Of one width while recording: a readout that grew would move the views down.
        readout: if recording {
            tr!("views-readout-recording")
        } else {
            tr!(
                "views-readout",
                time = format!("{:.3}", lab.session.time()),
                factor = format!("{:.2}", lab.transport.real_time_factor),
                fps = format!("{:.1}", summary.frames_per_second),
                app = format!("{:.2}", profile.app.median()),
                max = format!("{:.1}", profile.app.max()),
            )
        },
        // Nothing moves the views down while a clip is recorded.
        notice: lab.notice.as_ref().filter(|_| !recording),
        full_app_link: layout
            .embedded
            .then(|| page::full_app_link(lab.config()))
            .flatten(),
        sheet: frame.shell.sheet,
    };
    show(&inputs)
}

fn lesson_panel_ui(ui: &mut egui::Ui, frame: &Frame<'_>) -> Vec<Action> {
    let inputs = LessonInputs {
        open: frame.teaching.lesson.as_ref(),
        rejected: frame.teaching.rejected.as_ref(),
        session: &frame.lab.session,
        embedded: frame.layout.embedded,
        observer_open: frame.observer_open,
    };
    egui::ScrollArea::vertical()
        .id_salt("lesson panel")
        .show(ui, |ui| lesson::lesson_ui(ui, &inputs))
        .inner
}

/// The arm view in `size`: the live runs and the shown designs, framed when the lesson's step
/// points at it; the push the pointer asks.
fn arm_ui(
    ui: &mut egui::Ui,
    arm: &mut ArmView,
    (frame, designs): (&Frame<'_>, &[(&str, &crate::session::Session)]),
    size: egui::Vec2,
) -> Option<Action> {
    let lab = frame.lab;
    let hints = !frame.pictures.picturing();
    let mut scene = arm_scene::arm_scene(&lab.session, designs, lab.scrub, hints);
    scene.push = lab.push_arrow();
    scene.shape = arm_scene::shape(&lab.session, frame.shapes, lab.scrub);
    if let (Some(path), Some(follower)) = (scene.tool_path.as_mut(), &lab.follow) {
        path.goal = Some(follower.goal);
    }
    let target = scene.tool_path.as_ref().map(|path| path.target);
    if scene.spatial && arm.will_fit(scene.reach) {
        scene.extent = arm_scene::extent(&lab.session);
    }
    let (drawn, push) = ui.allocate_ui(size, |ui| arm.ui(ui, &scene)).inner;
    rects::record(ui.ctx(), "arm_view", drawn.rect);
    access::describe(ui.ctx(), drawn.id, &tr!("views-arm-view"), || {
        describe::arm(lab.session.runs().iter(), lab.scrub)
    });
    // Where the tool path's disc is, for a test to grab.
    if let (Some(map), Some(target)) = (arm.map, target) {
        let at = egui::Rect::from_center_size(map.to_screen(target), egui::Vec2::splat(4.0));
        rects::record(ui.ctx(), "arm_view.target", at);
    }
    let toggle = corner_toggles_ui(
        ui,
        drawn.rect,
        (
            frame.shapes,
            lab.follow.is_some(),
            frame.shell.high_contrast,
        ),
    );
    // The middle of each of the first run's segments, where a test grabs a link.
    if let (Some(map), Some(first)) = (arm.map, scene.arms.first()) {
        for (k, pair) in first.points.windows(2).enumerate() {
            let middle = std::array::from_fn(|i| 0.5 * (pair[0][i] + pair[1][i]));
            let at = egui::Rect::from_center_size(map.to_screen(middle), egui::Vec2::splat(4.0));
            rects::record(ui.ctx(), format!("arm_view.segment{k}"), at);
        }
    }
    if frame.layout.highlights(View::Arm) {
        highlight(ui, drawn.rect);
    }
    // In follow mode a drag of the disc leads the target; else the tool's path let go where
    // a drag took it: the runs restart on the moved path.
    if let (Some((offset, released)), Some(_)) = (arm.path_moved, &lab.follow) {
        return Some(Action::Follow(FollowAction::Drag { offset, released }));
    }
    if let (Some((offset, true)), Some(path)) = (arm.path_moved, &lab.config().path)
        && offset.iter().any(|x| *x != 0.0)
    {
        let mut config = lab.config().clone();
        let moved = path.shape.translated(offset);
        if let Some(path) = config.path.as_mut() {
            path.shape = moved;
        }
        return Some(Action::ApplyAndSay {
            config: Box::new(config),
            note: tr!(
                "views-path-moved",
                x = format!("{:.3}", offset[0]),
                y = format!("{:.3}", offset[1]),
                z = format!("{:.3}", offset[2]),
            ),
        });
    }
    push.map(Action::Push).or(toggle)
}

/// The view's toggles at its lower left: follow mode, and the robot's shape or capsules
/// where a robot has one (without a GPU the view draws capsules either way).
fn corner_toggles_ui(
    ui: &mut egui::Ui,
    view: egui::Rect,
    (shapes, following, high_contrast): (&crate::app::io::shapes::Shapes, bool, bool),
) -> Option<Action> {
    // As tall as a checkbox is here (a phone's are taller), inside the view's lower edge.
    let height = ui.spacing().interact_size.y.max(18.0) + 4.0;
    let corner = egui::Rect::from_min_size(
        view.left_bottom() + egui::vec2(8.0, -height - 4.0),
        egui::vec2((view.width() - 16.0).max(40.0), height),
    );
    // A child over the view's corner, taking no room in the row beside it; on the view's dark
    // ground whatever the theme, as its legend is.
    let mut corner_ui = ui.new_child(
        egui::UiBuilder::new()
            .max_rect(corner)
            .layout(egui::Layout::left_to_right(egui::Align::Center)),
    );
    corner_ui.style_mut().visuals = if high_contrast {
        crate::app::style::high_contrast()
    } else {
        egui::Visuals::dark()
    };
    crate::app::style::readable_theme(&mut corner_ui.style_mut().visuals);
    let mut follow = following;
    let mut action = None;
    let toggle = corner_ui
        .checkbox(&mut follow, tr!("views-follow"))
        .on_hover_text(tr!("views-follow-hover"));
    rects::record(ui.ctx(), "arm_view.follow_toggle", toggle.rect);
    if toggle.changed() {
        action = Some(Action::Follow(FollowAction::Set(follow)));
    }
    if shapes.available() {
        let mut shown = shapes.shown;
        let toggle = corner_ui
            .checkbox(&mut shown, tr!("views-robot-shape"))
            .on_hover_text(tr!("views-robot-shape-hover"));
        rects::record(ui.ctx(), "arm_view.shape_toggle", toggle.rect);
        if toggle.changed() {
            action = Some(Action::ShowShape(shown));
        }
    }
    action
}

/// The metrics table in `scroll` (both ways in its panel; sideways in a phone's column),
/// compared with the design the table compares with; where it drew.
fn metrics_in(
    ui: &mut egui::Ui,
    scroll: egui::ScrollArea,
    frame: &Frame<'_>,
    joints: &[bool],
) -> egui::Rect {
    let designs = &frame.lab.designs;
    let compared = designs.compared().map(|d| (d.name.as_str(), &d.session));
    scroll
        .show(ui, |ui| {
            metrics::metrics_ui(ui, &frame.lab.session, compared, frame.shell.smooth, joints)
        })
        .inner_rect
}
