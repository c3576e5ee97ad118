//! The interactive app: eframe's `App`, owning the simulations, the configuration and the clock.
//! Panels live in their own files; functions that draw are named `*_ui` and take `ui: &mut Ui`
//! first (after `self`), as in egui's demo.

mod arm_scene;
pub mod background;
mod controls_ui;
pub mod designs;
pub mod embed;
pub mod error;
pub mod export;
pub mod io;
pub mod lesson_ui;
mod metrics_ui;
pub mod observer_ui;
pub mod plots_ui;
pub mod profile;
pub mod sweep_ui;
pub mod tune_ui;

use crate::config::Config;
use crate::control::ControllerKind;
use crate::presets;
use crate::render::arm_view::{self, ArmView};
use crate::session::{Applied, Session};
use crate::sim::BuildError;
use eframe::egui;
use error::AppError;
use web_time::Instant;

/// Share of the frame interval the simulations may take: when frames are slow (a browser
/// rasterising without a GPU), the simulation still keeps real time and the rest of the
/// interval stays for drawing. Beyond it the real-time factor drops.
pub const STEP_SHARE_OF_FRAME: f64 = 0.4;
/// The simulations' wall-time budget per frame lies within these, s.
pub const STEP_BUDGET_SECONDS: std::ops::RangeInclusive<f64> = 0.008..=0.1;
/// The speeds the transport bar offers, simulated seconds per real second.
pub const SPEEDS: std::ops::RangeInclusive<f64> = 0.1..=10.0;
/// Longest frame the simulations catch up on, s: a longer gap (a hidden tab) is not replayed.
const LONGEST_FRAME_SECONDS: f64 = 0.5;
/// The pinned designs' least budget per frame, s.
const DESIGNS_LEAST_BUDGET_SECONDS: f64 = 0.002;
/// Budget per frame while running to the end of the horizon.
const RUN_TO_END_BUDGET_SECONDS: f64 = 0.030;
/// Storage key of the last configuration.
const CONFIG_KEY: &str = "fuzzyarm-config";
/// Storage key of the pinned designs.
const DESIGNS_KEY: &str = "fuzzyarm-designs";

/// One colour per controller, the same in every view.
pub fn controller_color(kind: ControllerKind) -> egui::Color32 {
    let [r, g, b] = kind.rgb();
    egui::Color32::from_rgb(r, g, b)
}

/// The workbench windows' frame: without smooth drawing, no shadow (a software renderer pays
/// for its blur per pixel).
fn window_frame(ctx: &egui::Context, smooth: bool) -> egui::Frame {
    let frame = egui::Frame::window(&ctx.global_style());
    if smooth {
        frame
    } else {
        frame.shadow(egui::Shadow::NONE)
    }
}

/// Marks a view a lesson's step points at.
fn highlight(ui: &egui::Ui, rect: egui::Rect) {
    ui.painter().rect_stroke(
        rect.shrink(1.0),
        4.0,
        egui::Stroke::new(2.0, lesson_ui::HIGHLIGHT),
        egui::StrokeKind::Inside,
    );
}

/// A message shown in the top bar until dismissed or replaced.
#[derive(Debug, Clone, PartialEq)]
pub enum Notice {
    Info(String),
    Error(AppError),
}

/// Measures the real-time factor over about a second.
pub struct FrameClock {
    window_started: Instant,
    window_sim_start: f64,
    pub real_time_factor: f64,
}

impl FrameClock {
    fn new() -> Self {
        Self {
            window_started: Instant::now(),
            window_sim_start: 0.0,
            real_time_factor: 0.0,
        }
    }

    fn observe(&mut self, sim_time: f64) {
        let elapsed = self.window_started.elapsed().as_secs_f64();
        if elapsed >= 1.0 || sim_time < self.window_sim_start {
            self.real_time_factor = ((sim_time - self.window_sim_start) / elapsed).max(0.0);
            self.window_started = Instant::now();
            self.window_sim_start = sim_time;
        }
    }
}

pub struct FuzzyArmApp {
    session: Session,
    preset: String,
    pub playing: bool,
    /// Simulated seconds per real second.
    pub speed: f64,
    running_to_end: bool,
    /// Simulated time owed to the simulations from real time passed.
    time_debt: f64,
    pub clock: FrameClock,
    /// Where the frames go (spans, published in the page status).
    pub profile: profile::FrameProfile,
    notice: Option<Notice>,
    pub plots: plots_ui::PlotSettings,
    /// Pinned designs, simulated beside the live runs.
    pub designs: designs::Designs,
    /// The workbench: a sweep map and an auto-tune, each in its window.
    pub sweep: sweep_ui::SweepPanel,
    pub tune: tune_ui::TunePanel,
    /// The observer window: memberships, weights, d_hat's rules, V(t).
    pub observer: observer_ui::ObserverPanel,
    /// The lesson under way, in a panel at the right.
    pub lesson: lesson_ui::LessonPanel,
    /// PNG pictures of the window, the arm view or a plot.
    pub export: export::Export,
    /// Only these views, under a minimal transport bar (`#embed=`); None: the whole app.
    embed: Option<embed::Embed>,
    arm_view: ArmView,
    io: io::Io,
    /// Rectangle of the c slider, published to the web page for the browser test.
    pub c_slider_rect: Option<egui::Rect>,
    /// Rectangle of the Play/Pause button, likewise.
    pub play_rect: Option<egui::Rect>,
    frame_started: Option<Instant>,
    last_input_time: Option<f64>,
}

impl FuzzyArmApp {
    /// The app on `config` (already validated), playing.
    pub fn with_config(config: Config, preset: &str) -> Result<Self, BuildError> {
        let session = Session::new(config)?;
        Ok(Self {
            session,
            preset: preset.to_string(),
            playing: true,
            speed: 1.0,
            running_to_end: false,
            time_debt: 0.0,
            clock: FrameClock::new(),
            profile: profile::FrameProfile::default(),
            notice: None,
            plots: plots_ui::PlotSettings::default(),
            designs: designs::Designs::default(),
            sweep: sweep_ui::SweepPanel::default(),
            tune: tune_ui::TunePanel::default(),
            observer: observer_ui::ObserverPanel::default(),
            lesson: lesson_ui::LessonPanel::default(),
            export: export::Export::default(),
            embed: None,
            arm_view: ArmView::default(),
            io: io::Io::default(),
            c_slider_rect: None,
            play_rect: None,
            frame_started: None,
            last_input_time: None,
        })
    }

    /// The app on the default preset.
    pub fn with_default_preset() -> Self {
        #[expect(
            clippy::expect_used,
            reason = "the shipped presets are validated by tests/config.rs, and the app tests open this one"
        )]
        let config = presets::load(presets::DEFAULT_PRESET).expect("the default preset is valid");
        #[expect(clippy::expect_used, reason = "as above")]
        Self::with_config(config, presets::DEFAULT_PRESET).expect("the default preset builds")
    }

    /// Built by eframe: registers the wgpu arm renderer, then restores the configuration from
    /// the URL (web), else the last session, else the default preset.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        if let Some(render_state) = cc.wgpu_render_state.as_ref() {
            arm_view::register(render_state);
        }
        let mut notice = None;
        let mut start = |text: &str, origin: &str| match Config::from_json(text) {
            Ok(config) => Some(config),
            Err(error) => {
                notice = Some(Notice::Error(AppError::Restore {
                    origin: origin.to_string(),
                    error,
                }));
                None
            }
        };
        let from_url =
            io::config_from_url().and_then(|text| start(&text, "configuration in the URL"));
        let from_url_config = from_url.clone();
        let stored = || {
            cc.storage
                .and_then(|s| s.get_string(CONFIG_KEY))
                .and_then(|text| Config::from_json(&text).ok())
        };
        let restored = from_url.or_else(stored).map(|config| {
            let preset = if presets::names().any(|n| n == config.name) {
                config.name.clone()
            } else {
                String::new()
            };
            Self::with_config(config, &preset)
        });
        let mut app = match restored {
            Some(Ok(app)) => app,
            Some(Err(error)) => {
                notice = Some(Notice::Error(AppError::Build(error)));
                Self::with_default_preset()
            }
            None => Self::with_default_preset(),
        };
        // A shared link's designs, else the ones kept from the last session.
        let stored_designs =
            io::designs_from_url().or_else(|| cc.storage.and_then(|s| s.get_string(DESIGNS_KEY)));
        if let Some(text) = stored_designs {
            let (designs, dropped) = designs::Designs::from_storage(&text);
            app.designs = designs;
            if !dropped.is_empty() && notice.is_none() {
                notice = Some(Notice::Info(format!(
                    "pinned designs left out, their configuration no longer valid: {}",
                    dropped.join("; ")
                )));
            }
        }
        match io::embed_from_url().map(|text| embed::Embed::parse(&text)) {
            Some(Ok(embed)) => app.set_embed(Some(embed)),
            Some(Err(error)) => notice = Some(Notice::Error(AppError::Embed(error))),
            None => {}
        }
        // `#lesson=NAME&step=K` opens the lesson at that step; a configuration in the same
        // link (the page keeps one there) then restores what was changed within the step.
        if let Some(name) = io::lesson_from_url() {
            let step = io::step_from_url();
            let opened = match step {
                Ok(step) => app.open_lesson(&name, step).map_err(AppError::Lesson),
                Err(error) => Err(error),
            };
            match opened {
                Ok(()) => {
                    if let Some(config) = from_url_config {
                        app.apply_config(config);
                    }
                }
                Err(error) => notice = Some(Notice::Error(error)),
            }
        }
        app.notice = notice;
        app.arm_view.gpu = cc.wgpu_render_state.is_some();
        // A renderer without a GPU (SwiftShader in a browser, llvmpipe or lavapipe) draws
        // without anti-aliasing unless the user turns it on.
        app.plots.smooth = cc.wgpu_render_state.as_ref().is_none_or(|render_state| {
            render_state.adapter.get_info().device_type != eframe::wgpu::DeviceType::Cpu
        });
        app
    }

    /// Shows only `embed`'s views under a minimal transport bar, or the whole app (None).
    pub fn set_embed(&mut self, embed: Option<embed::Embed>) {
        self.plots.shown = embed
            .as_ref()
            .map_or([true; plots_ui::PLOT_COUNT], embed::Embed::plots);
        self.plots.controls = embed.is_none();
        self.embed = embed;
    }

    /// The arm view's zoom and pan.
    pub fn arm_view(&self) -> &ArmView {
        &self.arm_view
    }

    pub fn embed(&self) -> Option<&embed::Embed> {
        self.embed.as_ref()
    }

    pub fn session(&self) -> &Session {
        &self.session
    }

    pub fn config(&self) -> &Config {
        self.session.config()
    }

    pub fn notice(&self) -> Option<&Notice> {
        self.notice.as_ref()
    }

    pub fn preset(&self) -> &str {
        &self.preset
    }

    /// Applies a configuration to the running simulations: live, or a restart that says why.
    /// On error nothing changes and the error is shown.
    pub fn apply_config(&mut self, config: Config) {
        if let Err(error) = self.try_apply(config) {
            self.notice = Some(Notice::Error(error));
        }
    }

    fn try_apply(&mut self, config: Config) -> Result<(), AppError> {
        match self.session.apply(config)? {
            Applied::Restarted(reasons) => {
                let reasons: Vec<String> = reasons.iter().map(ToString::to_string).collect();
                self.notice = Some(Notice::Info(format!(
                    "restarted from t = 0: {}",
                    reasons.join(", ")
                )));
                self.time_debt = 0.0;
            }
            Applied::Live | Applied::Unchanged => {}
        }
        Ok(())
    }

    /// Replaces the configuration by an imported JSON text; invalid text changes nothing, and
    /// its problems are shown in the top bar and listed under the JSON box.
    pub fn import_json(&mut self, origin: &str, text: &str) {
        let outcome = Config::from_json(text)
            .map_err(|error| AppError::Rejected {
                origin: origin.to_string(),
                errors: error.errors(),
            })
            .and_then(|config| {
                let preset = if presets::load(&config.name).is_ok_and(|p| p == config) {
                    config.name.clone()
                } else {
                    String::new()
                };
                self.try_apply(config)?;
                self.preset = preset;
                Ok(())
            });
        match outcome {
            Ok(()) => {
                self.notice = Some(Notice::Info(format!("imported {origin}")));
                self.io.rejected = None;
            }
            Err(error) => {
                if let AppError::Rejected { .. } = &error {
                    self.io.rejected = Some(error.clone());
                }
                self.notice = Some(Notice::Error(error));
            }
        }
    }

    pub fn load_preset(&mut self, name: &str) {
        let outcome = presets::load(name)
            .map_err(AppError::Preset)
            .and_then(|config| self.try_apply(config));
        match outcome {
            Ok(()) => self.preset = name.to_string(),
            Err(error) => self.notice = Some(Notice::Error(error)),
        }
    }

    /// Forks every run at simulated time `t` with the current configuration, and leaves
    /// scrubbing; a refused fork changes nothing and says why.
    pub fn fork_at(&mut self, t: f64) {
        let config = self.config().clone();
        match self.session.fork_at(t, config) {
            Ok(()) => {
                self.plots.scrub = None;
                self.time_debt = 0.0;
                self.notice = Some(Notice::Info(format!(
                    "forked at t = {t:.3} s: the history before it is kept"
                )));
            }
            Err(error) => self.notice = Some(Notice::Error(AppError::Fork(error))),
        }
    }

    pub fn reset(&mut self) {
        self.plots.scrub = None;
        self.session.reset();
        self.time_debt = 0.0;
        self.running_to_end = false;
    }

    /// One control period forward (paused stepping).
    pub fn step_control_period(&mut self) {
        let steps = self.config().simulation.steps_per_control() as u64;
        self.session.step_for(steps, f64::INFINITY);
    }

    /// Plots the whole kept history instead of a scrolling window.
    pub fn show_full_history(&mut self) {
        self.plots.window = plots_ui::PlotWindow::FullHistory;
    }

    /// Exactly `steps` integration steps, whatever the time they take (tests, scripted runs).
    pub fn step_exact(&mut self, steps: u64) {
        self.session.step_for(steps, f64::INFINITY);
    }

    pub fn run_to_end(&mut self) {
        self.running_to_end = true;
    }

    /// Advances the simulations for `real_dt` seconds of real time at the current speed.
    pub fn advance(&mut self, real_dt: f64) {
        let dt = self.config().simulation.dt;
        if self.running_to_end {
            let remaining = self.config().simulation.horizon_steps() as f64
                - (self.session.time() / dt).round();
            if remaining <= 0.0 || self.session.all_stopped() {
                self.running_to_end = false;
            } else {
                self.session
                    .step_for(remaining as u64, RUN_TO_END_BUDGET_SECONDS);
            }
            return;
        }
        if !self.playing || self.session.all_stopped() {
            self.time_debt = 0.0;
            return;
        }
        self.time_debt += real_dt * self.speed;
        let steps = (self.time_debt / dt).floor();
        if steps >= 1.0 {
            let budget = self.step_budget();
            let taken = self.session.step_for(steps as u64, budget);
            // What the budget did not allow is dropped: the real-time factor falls instead.
            self.time_debt = if (taken as f64) < steps {
                0.0
            } else {
                self.time_debt - steps * dt
            };
        }
    }

    /// The simulations' wall-time budget this frame: a share of the frame interval.
    fn step_budget(&self) -> f64 {
        (STEP_SHARE_OF_FRAME * self.profile.frame_interval_seconds())
            .clamp(*STEP_BUDGET_SECONDS.start(), *STEP_BUDGET_SECONDS.end())
    }

    fn handle_keys(&mut self, ctx: &egui::Context) {
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        let (space, right, backspace, faster, slower) = ctx.input(|i| {
            (
                i.key_pressed(egui::Key::Space),
                i.key_pressed(egui::Key::ArrowRight),
                i.key_pressed(egui::Key::Backspace),
                i.key_pressed(egui::Key::CloseBracket),
                i.key_pressed(egui::Key::OpenBracket),
            )
        });
        if faster {
            self.speed = (self.speed * 2.0).min(*SPEEDS.end());
        }
        if slower {
            self.speed = (self.speed / 2.0).max(*SPEEDS.start());
        }
        if space {
            self.playing = !self.playing;
        }
        if right {
            self.playing = false;
            self.step_control_period();
        }
        if backspace {
            self.reset();
        }
    }

    /// The embedded page's bar: play, reset, the time, and the way to the whole app.
    fn embed_bar_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            let label = if self.playing { "Pause" } else { "Play" };
            let play = ui.button(label).on_hover_text("Space");
            self.play_rect = Some(play.rect);
            if play.clicked() {
                self.playing = !self.playing;
            }
            if ui.button("Reset").on_hover_text("back to t = 0").clicked() {
                self.reset();
            }
            ui.label(format!("t = {:.2} s", self.session.time()));
            if let Some(link) = io::full_app_link(self) {
                ui.hyperlink_to("fuzzyarm", link)
                    .on_hover_text("the whole app on this configuration");
            } else {
                ui.weak("fuzzyarm");
            }
        });
        if let Some(Notice::Error(error)) = &self.notice {
            ui.colored_label(ui.visuals().error_fg_color, error.to_string());
        }
    }

    fn top_bar_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.heading("fuzzyarm");
            ui.separator();
            controls_ui::transport_ui(ui, self);
            ui.separator();
            lesson_ui::lessons_menu_ui(ui, self);
            export::export_menu_ui(ui, self);
            self.sweep.toggle_rect = Some(
                ui.toggle_value(&mut self.sweep.open, "Sweep map")
                    .on_hover_text(
                        "a metric over a grid of two parameters, computed in the background",
                    )
                    .rect,
            );
            self.tune.toggle_rect = Some(
                ui.toggle_value(&mut self.tune.open, "Auto-tune")
                    .on_hover_text("minimise a metric over chosen gains, under limits on others")
                    .rect,
            );
            let observer_marked = self.lesson.highlights(embed::View::Observer);
            let toggle = ui
                .toggle_value(&mut self.observer.open, "Inside the observer")
                .on_hover_text(
                    "inside the fuzzy observer: memberships, weights, d_hat's strongest rules, \
                     V(t); follows the scrubbed time",
                );
            if observer_marked {
                highlight(ui, toggle.rect.expand(2.0));
            }
            self.observer.toggle_rect = Some(toggle.rect);
            ui.separator();
            let summary = self.profile.summary();
            // One line: on a narrow window the whole readout moves to the next row.
            ui.add(
                egui::Label::new(format!(
                    "t = {:.3} s   {:.2}x real time   {:.1} frames/s   app {:.2} ms (max {:.1})",
                    self.session.time(),
                    self.clock.real_time_factor,
                    summary.frames_per_second,
                    self.profile.app.median(),
                    self.profile.app.max(),
                ))
                .extend(),
            )
            .on_hover_text(
                "simulated time; measured real-time factor; frames per second (median interval \
                 of the last 60 frames); the app's own CPU time per frame, simulation included \
                 (median and max of the last 60 frames; tessellation, painting and the GPU \
                 come on top)",
            );
        });
        let mut dismiss = false;
        if let Some(notice) = &self.notice {
            ui.horizontal(|ui| {
                match notice {
                    Notice::Info(text) => ui.label(text),
                    Notice::Error(error) => {
                        ui.colored_label(ui.visuals().error_fg_color, error.to_string())
                    }
                };
                dismiss = ui.small_button("dismiss").clicked();
            });
        }
        if dismiss {
            self.notice = None;
        }
    }
}

impl eframe::App for FuzzyArmApp {
    fn logic(&mut self, ctx: &egui::Context, frame: &mut eframe::Frame) {
        self.frame_started = Some(self.profile.start_frame(frame.info().cpu_usage));
        self.export_poll(ctx);
        self.plots.labelled = self.export.labelling();
        self.plots.solo = self.export.solo_plot();
        self.handle_keys(ctx);
        for (origin, text) in self.io.poll(ctx) {
            match text {
                Ok(text) => self.import_json(&origin, &text),
                Err(reason) => self.notice = Some(Notice::Error(AppError::Read { origin, reason })),
            }
        }
        // By input time, not unstable_dt: a frame that egui lays out twice (two passes, two
        // calls of `logic`) must not advance the simulation twice.
        let now = ctx.input(|i| i.time);
        let real_dt = self
            .last_input_time
            .map_or(0.0, |last| (now - last).clamp(0.0, LONGEST_FRAME_SECONDS));
        self.last_input_time = Some(now);
        let started = Instant::now();
        self.advance(real_dt);
        // The designs follow the live time in what the live runs left of the budget (at least
        // DESIGNS_LEAST_BUDGET_SECONDS, so they catch up when the live runs take it all).
        if !self.designs.list.is_empty() {
            let left = self.step_budget() - started.elapsed().as_secs_f64();
            self.designs
                .step_to(self.session.time(), left.max(DESIGNS_LEAST_BUDGET_SECONDS));
        }
        self.profile.simulate.record(profile::ms(started.elapsed()));
        self.clock.observe(self.session.time());
        // The workbench's jobs: collected here, worked on here in the browser.
        self.sweep.poll(sweep_ui::SWEEP_BUDGET_SECONDS);
        self.tune.poll(tune_ui::TUNE_BUDGET_SECONDS);
        let working = self.sweep.running() || self.tune.running();
        if self.playing || self.running_to_end || working {
            ctx.request_repaint();
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        // Feathering (egui's anti-aliasing) triples the triangles of every line; a software
        // renderer pays for each (README, "The browser's frame").
        if ui.ctx().tessellation_options(|o| o.feathering) != self.plots.smooth {
            ui.ctx()
                .tessellation_options_mut(|o| o.feathering = self.plots.smooth);
        }
        let embed = self.embed.clone();
        let shows = |view| embed.as_ref().is_none_or(|e| e.shows(view));
        let (arm, plots) = (
            shows(embed::View::Arm),
            embed.as_ref().is_none_or(embed::Embed::has_plots),
        );
        egui::Panel::top("top").show(ui, |ui| {
            if embed.is_some() {
                self.embed_bar_ui(ui);
            } else {
                self.top_bar_ui(ui);
            }
        });
        // Without smooth drawing the panels leave their fill to the clear colour, which is the
        // same colour: a filled panel is a textured fill of its whole area, which a software
        // renderer pays for per pixel.
        let style = ui.ctx().global_style();
        let smooth = self.plots.smooth;
        let unfilled = move |frame: egui::Frame| {
            if smooth {
                frame
            } else {
                frame.fill(egui::Color32::TRANSPARENT)
            }
        };
        let side_frame = unfilled(egui::Frame::side_top_panel(&style));
        if embed.is_none() {
            egui::Panel::left("controls")
                .frame(side_frame)
                .resizable(true)
                .default_size(300.0)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| controls_ui::controls_ui(ui, self));
                });
        }
        let metrics = |ui: &mut egui::Ui, session: &Session, designs: &designs::Designs| {
            egui::ScrollArea::both().show(ui, |ui| {
                metrics_ui::metrics_ui(
                    ui,
                    session,
                    designs.compared().map(|d| (d.name.as_str(), &d.session)),
                    smooth,
                )
            });
        };
        // An embedded page's observer view: a panel at the right, or the page if alone.
        let observer_view = embed
            .as_ref()
            .is_some_and(|e| e.shows(embed::View::Observer));
        // The lesson: a panel at the right while one is open, or an embedded page's view.
        let lesson_view = match &embed {
            Some(e) => e.shows(embed::View::Lesson),
            None => self.lesson.open.is_some(),
        };
        let others = arm || plots || observer_view || shows(embed::View::Metrics);
        if lesson_view {
            let panel = |ui: &mut egui::Ui, app: &mut Self| {
                egui::ScrollArea::vertical()
                    .id_salt("lesson panel")
                    .show(ui, |ui| lesson_ui::lesson_ui(ui, app));
            };
            if others {
                egui::Panel::right("lesson")
                    .frame(side_frame)
                    .resizable(true)
                    .default_size(330.0)
                    .show(ui, |ui| panel(ui, self));
            } else {
                egui::CentralPanel::default()
                    .frame(unfilled(egui::Frame::central_panel(&style)))
                    .show(ui, |ui| panel(ui, self));
            }
        }
        self.plots.highlighted = std::array::from_fn(|i| {
            embed::View::ALL
                .into_iter()
                .any(|v| v.plot() == Some(i) && self.lesson.highlights(v))
        });
        if observer_view && (arm || plots) {
            egui::Panel::right("observer")
                .frame(side_frame)
                .resizable(true)
                .default_size(600.0)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| observer_ui::observer_ui(ui, self));
                });
        }
        // An embedded page of the metrics alone gives them the whole page.
        let metrics_alone = shows(embed::View::Metrics) && !arm && !plots && !observer_view;
        if !plots {
            self.plots.drawn.clear();
        }
        if !arm {
            self.arm_view.rect = None;
        }
        if shows(embed::View::Metrics) && !metrics_alone {
            egui::Panel::bottom("metrics")
                .frame(side_frame)
                .resizable(true)
                .default_size(220.0)
                .show(ui, |ui| {
                    metrics(ui, &self.session, &self.designs);
                    if self.lesson.highlights(embed::View::Metrics) {
                        highlight(ui, ui.min_rect());
                    }
                });
        }
        let central = unfilled(egui::Frame::central_panel(&style));
        if observer_view && !arm && !plots {
            egui::CentralPanel::default().frame(central).show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| observer_ui::observer_ui(ui, self));
            });
        }
        let designs: Vec<(&str, &Session)> = self
            .designs
            .list
            .iter()
            .filter(|d| d.visible)
            .map(|d| (d.name.as_str(), &d.session))
            .collect();
        let mut fork_at = None;
        let central_views = arm || plots || metrics_alone;
        if central_views {
            egui::CentralPanel::default().frame(central).show(ui, |ui| {
                if metrics_alone {
                    metrics(ui, &self.session, &self.designs);
                    return;
                }
                let height = ui.available_height();
                ui.horizontal_top(|ui| {
                    if arm {
                        let side = if plots {
                            (ui.available_width() * 0.38).min(height).max(120.0)
                        } else {
                            ui.available_width()
                        };
                        let drawn = ui.allocate_ui(egui::vec2(side, height), |ui| {
                            self.arm_view.ui(
                                ui,
                                &arm_scene::arm_scene(&self.session, &designs, self.plots.scrub),
                            );
                        });
                        if self.lesson.highlights(embed::View::Arm) {
                            highlight(ui, drawn.response.rect);
                        }
                    }
                    if !plots {
                        return;
                    }
                    let started = Instant::now();
                    let timeline = ui
                        .vertical(|ui| {
                            plots_ui::plots_ui(ui, &self.session, &designs, &mut self.plots)
                        })
                        .inner;
                    if timeline.scrubbed {
                        self.playing = false;
                    }
                    if let Some(t) = timeline.fork {
                        fork_at = Some(t);
                    }
                    self.profile.plots.record(profile::ms(started.elapsed()));
                });
            });
        }
        if let Some(t) = fork_at {
            self.fork_at(t);
        }
        if embed.is_none() {
            sweep_ui::sweep_window(ui.ctx(), self);
            tune_ui::tune_window(ui.ctx(), self);
            observer_ui::observer_window(ui.ctx(), self);
        }
        self.export_end_of_frame(ui.ctx());
        io::publish_to_page(self);
        if let Some(started) = self.frame_started.take() {
            self.profile.app.record(profile::ms(started.elapsed()));
        }
    }

    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        visuals.panel_fill.to_normalized_gamma_f32()
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        storage.set_string(CONFIG_KEY, self.session.config().to_json());
        storage.set_string(DESIGNS_KEY, self.designs.to_storage());
    }
}
