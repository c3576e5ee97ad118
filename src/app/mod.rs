//! The interactive app: eframe's `App`. It owns the session (the live runs, the pinned designs,
//! the lesson under way, the clock) and the views. Each frame it places the views the
//! [`Layout`](layout::Layout) shows, collects the [`Action`]s they return, applies them in one
//! place ([`FuzzyArmApp::apply`]) and reports each error once ([`FuzzyArmApp::report`]). Views
//! are structs with their own state that read what they are given, as in egui's demo app; no
//! file of the app imports this one.

mod action;
mod arm_scene;
mod clip_gif;
mod config_io;
mod controls;
pub mod course;
mod decimate;
pub mod designs;
pub mod embed;
pub mod error;
pub mod export;
mod files;
pub mod job;
pub mod layout;
pub mod lesson;
pub mod library;
mod metrics;
mod observer;
mod page;
pub mod plots;
#[cfg(target_arch = "wasm32")]
mod pool;
pub mod predict;
pub mod profile;
pub mod record;
mod record_menu;
pub mod rects;
pub mod robustness;
mod style;
pub mod sweep;
mod top_bar;
pub mod transport;
pub mod tune;
pub mod tuning;
pub mod video;

pub use action::{Action, DesignAction, Window};
pub use error::{AppError, Notice};

use crate::config::Config;
use crate::render::arm_view::{self, ArmView};
use crate::session::{Applied, Session};
use crate::sim::BuildError;
use crate::view::View;
use crate::{defaults, presets};
use controls::{ControlsInputs, ControlsView};
use course::{Command, Course, Outcome};
use designs::Designs;
use eframe::egui;
use embed::Embed;
use error::LessonOpenError;
use export::Export;
use files::Inbox;
use layout::{Layout, Place, Sheet};
use lesson::{LessonInputs, OpenLesson};
use library::{Arrived, LessonSource, Library, Listed, Request};
use observer::ObserverView;
use page::{Fragment, Publisher};
use plots::{PlotInputs, PlotWindow, PlotsView};
use profile::FrameProfile;
use rects::Rects;
use robustness::{ROBUST_BUDGET_SECONDS, RobustnessView};
use style::{highlight, panel_frame};
use sweep::{SWEEP_BUDGET_SECONDS, SweepView};
use top_bar::BarInputs;
use transport::Transport;
use tune::TuneView;
use tuning::TUNE_BUDGET_SECONDS;
use web_time::Instant;

/// Share of the frame interval the simulations may take: when frames are slow (a browser
/// rasterising without a GPU), the simulation still keeps real time and the rest of the
/// interval stays for drawing. Beyond it the real-time factor drops.
pub const STEP_SHARE_OF_FRAME: f64 = 0.4;
/// How often a paused page looks at its batch workers when none replies (a frame comes after
/// each reply: `pool::wake_on_replies`): a worker that never starts is found.
const WORKERS_POLL: std::time::Duration = std::time::Duration::from_secs(2);

/// The simulations' wall-time budget per frame lies within these, s.
pub const STEP_BUDGET_SECONDS: std::ops::RangeInclusive<f64> = 0.008..=0.1;
/// The pinned designs' least budget per frame, s.
const DESIGNS_LEAST_BUDGET_SECONDS: f64 = 0.002;
/// Share of a narrow screen's height a sheet covers: the views above it stay in sight.
const SHEET_SHARE: f32 = 0.55;
/// Each plot's height in a narrow screen's stacked views, points.
const STACKED_PLOT_HEIGHT: f32 = 170.0;
/// Storage key of the last configuration.
const CONFIG_KEY: &str = "fuzzyarm-config";
/// Storage key of the pinned designs.
const DESIGNS_KEY: &str = "fuzzyarm-designs";

/// The views' own state.
#[derive(Default)]
pub struct Views {
    pub controls: ControlsView,
    pub plots: PlotsView,
    /// The arm view's zoom and pan.
    pub arm: ArmView,
    pub observer: ObserverView,
    pub sweep: SweepView,
    pub tune: TuneView,
    pub robustness: RobustnessView,
    pub record: record::RecordView,
}

pub struct FuzzyArmApp {
    session: Session,
    /// The preset's name while the configuration is exactly it (empty: a custom one).
    preset: String,
    /// Pinned designs, simulated beside the live runs.
    designs: Designs,
    transport: Transport,
    lesson: Option<OpenLesson>,
    /// The lessons of the menu beyond the shipped ones, and the lessons being fetched.
    library: Library,
    /// The last lesson from outside that did not check, listed in the lesson panel.
    rejected_lesson: Option<LessonOpenError>,
    /// A lesson asked for by its link that is on its way or was refused: its fragment field
    /// (`lesson` or `lesson-url`), value and step stay in the page's link, so a reload asks
    /// again (a teacher fixing the file reloads).
    pending_link: Option<(&'static str, String, usize)>,
    /// Only these views, under a minimal bar (`#embed=`); None: the whole app.
    embed: Option<Embed>,
    /// The scrubbed time, s (None: the live time).
    scrub: Option<f64>,
    /// Anti-aliased drawing (egui's feathering), filled panels and plot backgrounds. Off by
    /// default on a renderer without a GPU, where they cost most of the frame.
    smooth: bool,
    views: Views,
    /// Pictures of the window, the arm view or a plot.
    export: Export,
    /// Clips of the arm and the plots.
    video: video::Recorder,
    /// Picked and dropped files.
    inbox: Inbox,
    notice: Option<Notice>,
    /// The last rejected import, listed under the JSON box until the next import.
    rejected: Option<AppError>,
    /// Where the frames go.
    profile: FrameProfile,
    publisher: Publisher,
    /// Where the views drew last frame.
    rects: Rects,
    /// The course page the app reports to (`#lms-origin=`).
    course: Option<Course>,
    /// The screen's size last frame, points: narrow ones get one column (`layout::is_narrow`).
    screen: egui::Vec2,
    /// The sheet open over a narrow screen's views.
    sheet: Option<Sheet>,
}

impl FuzzyArmApp {
    /// The app on `config` (already validated), playing.
    pub fn with_config(config: Config, preset: &str) -> Result<Self, BuildError> {
        Ok(Self {
            session: Session::new(config)?,
            preset: preset.to_string(),
            designs: Designs::default(),
            transport: Transport::default(),
            lesson: None,
            library: Library::default(),
            rejected_lesson: None,
            pending_link: None,
            embed: None,
            scrub: None,
            smooth: true,
            views: Views::default(),
            export: Export::default(),
            video: video::Recorder::default(),
            inbox: Inbox::default(),
            notice: None,
            rejected: None,
            profile: FrameProfile::default(),
            publisher: Publisher::default(),
            rects: Rects::default(),
            course: None,
            screen: egui::Vec2::INFINITY,
            sheet: None,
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
    /// the URL (web), else the last session, else the default preset; then the designs, the
    /// embedded page and the lesson the link names.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        if let Some(render_state) = cc.wgpu_render_state.as_ref() {
            arm_view::register(render_state);
        }
        let fragment = Fragment::read();
        let stored = |key| cc.storage.and_then(|s| s.get_string(key));
        let (mut app, problem) = Self::restored(&fragment, stored(CONFIG_KEY));
        // Reported once the app is built, in the order met: the last one shows.
        let mut problems: Vec<AppError> = problem.into_iter().collect();
        let mut left_out = None;
        // A shared link's designs, else the ones kept from the last session.
        if let Some(text) = fragment.designs.clone().or_else(|| stored(DESIGNS_KEY)) {
            let (designs, dropped) = Designs::from_storage(&text);
            app.designs = designs;
            if !dropped.is_empty() {
                left_out = Some(format!(
                    "pinned designs left out, their configuration no longer valid: {}",
                    dropped.join("; ")
                ));
            }
        }
        if let Some(text) = &fragment.embed {
            match Embed::parse(text) {
                Ok(embed) => app.set_embed(Some(embed)),
                Err(error) => problems.push(error.into()),
            }
        }
        if let Some(origin) = &fragment.lms_origin {
            match Course::new(origin, page::page_address(), &cc.egui_ctx) {
                Ok(course) => app.course = Some(course),
                Err(why) => problems.push(AppError::Course(why)),
            }
        }
        // The site's lessons join the menu when they arrive.
        app.library.fetch_index();
        // `#lesson=NAME&step=K` (or `#lesson-url=URL&step=K`) opens the lesson at that step; a
        // configuration in the same link (the page keeps one there) then restores what was
        // changed within the step.
        let link_lesson = fragment
            .lesson_url
            .as_ref()
            .map(|url| {
                let source = LessonSource::Url(url.clone());
                (crate::lesson::name_of(url), source)
            })
            .or_else(|| fragment.lesson.clone().map(|n| (n, LessonSource::Site)));
        if let Some((name, source)) = link_lesson {
            let opened = fragment
                .step_index()
                .map_err(AppError::from)
                .and_then(|step| {
                    app.request_lesson(Request {
                        name,
                        source,
                        step,
                        config: fragment.config.clone(),
                    })
                });
            if let Err(error) = opened {
                problems.push(error);
            }
        }
        // What the start-up said on its way (a restart to the link's configuration) is no
        // news; the designs left out are, unless a problem comes before them.
        app.notice = None;
        if let Some(text) = left_out.filter(|_| problems.is_empty()) {
            app.say(text);
        }
        for problem in problems {
            app.report(problem);
        }
        app.views.arm.gpu = cc.wgpu_render_state.is_some();
        // A renderer without a GPU (SwiftShader in a browser, llvmpipe or lavapipe) draws
        // without anti-aliasing unless the user turns it on.
        app.smooth = cc.wgpu_render_state.as_ref().is_none_or(|render_state| {
            render_state.adapter.get_info().device_type != eframe::wgpu::DeviceType::Cpu
        });
        app
    }

    /// The app on the link's configuration, else the stored one, else the default preset;
    /// with what could not be restored.
    fn restored(fragment: &Fragment, stored: Option<String>) -> (Self, Option<AppError>) {
        let mut problem = None;
        let from_url = fragment
            .config
            .as_deref()
            .and_then(|text| match Config::from_json(text) {
                Ok(config) => Some(config),
                Err(error) => {
                    problem = Some(AppError::Restore {
                        origin: "configuration in the URL".into(),
                        error,
                    });
                    None
                }
            });
        let from_preset = || {
            let name = fragment.preset.as_deref()?;
            match presets::load(name) {
                Ok(config) => Some(config),
                Err(error) => {
                    problem = Some(AppError::Preset(error));
                    None
                }
            }
        };
        let restored = from_url
            .or_else(from_preset)
            .or_else(|| stored.and_then(|text| Config::from_json(&text).ok()))
            .map(|config| {
                let preset = if presets::names().any(|n| n == config.name) {
                    config.name.clone()
                } else {
                    String::new()
                };
                Self::with_config(config, &preset)
            });
        match restored {
            Some(Ok(app)) => (app, problem),
            Some(Err(error)) => (Self::with_default_preset(), Some(error.into())),
            None => (Self::with_default_preset(), problem),
        }
    }

    /// Shows only `embed`'s views under a minimal bar, or the whole app (None).
    pub fn set_embed(&mut self, embed: Option<Embed>) {
        self.embed = embed;
    }

    pub fn embed(&self) -> Option<&Embed> {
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

    pub fn designs(&self) -> &Designs {
        &self.designs
    }

    pub fn designs_mut(&mut self) -> &mut Designs {
        &mut self.designs
    }

    /// The course page the app reports to, for a test to play it (natively there is none
    /// unless set).
    pub fn course_mut(&mut self) -> &mut Option<Course> {
        &mut self.course
    }

    pub fn lesson(&self) -> Option<&OpenLesson> {
        self.lesson.as_ref()
    }

    pub fn views(&self) -> &Views {
        &self.views
    }

    pub fn views_mut(&mut self) -> &mut Views {
        &mut self.views
    }

    pub fn export(&self) -> &Export {
        &self.export
    }

    pub fn export_mut(&mut self) -> &mut Export {
        &mut self.export
    }

    pub fn video(&self) -> &video::Recorder {
        &self.video
    }

    pub fn video_mut(&mut self) -> &mut video::Recorder {
        &mut self.video
    }

    pub fn profile(&self) -> &FrameProfile {
        &self.profile
    }

    /// Where the views drew last frame, by name.
    pub fn rects(&self) -> &Rects {
        &self.rects
    }

    pub fn playing(&self) -> bool {
        self.transport.playing
    }

    pub fn set_playing(&mut self, playing: bool) {
        self.transport.playing = playing;
    }

    pub fn speed(&self) -> f64 {
        self.transport.speed
    }

    pub fn set_speed(&mut self, speed: f64) {
        self.transport.speed = speed;
    }

    pub fn smooth(&self) -> bool {
        self.smooth
    }

    pub fn set_smooth(&mut self, smooth: bool) {
        self.smooth = smooth;
    }

    /// The scrubbed time (None: the live time).
    pub fn scrub(&self) -> Option<f64> {
        self.scrub
    }

    pub fn set_scrub(&mut self, scrub: Option<f64>) {
        self.scrub = scrub;
    }

    /// The views this frame shows.
    pub fn layout(&self) -> Layout {
        let layout = Layout::new(
            self.embed.as_ref(),
            self.lesson.as_ref().map(OpenLesson::current),
            &self.views.plots.chosen,
        )
        .for_screen(self.screen);
        if self.rejected_lesson.is_some() {
            layout.with_lesson_panel()
        } else {
            layout
        }
    }

    /// The sheet open over a narrow screen's views.
    pub fn sheet(&self) -> Option<Sheet> {
        self.sheet
    }

    /// The last lesson from outside that did not check.
    pub fn rejected_lesson(&self) -> Option<&LessonOpenError> {
        self.rejected_lesson.as_ref()
    }

    /// Shows `error` in the top bar (an embedded page's bar too): every error goes through
    /// here, once.
    pub fn report(&mut self, error: impl Into<AppError>) {
        let error = error.into();
        log::warn!("{error}");
        self.notice = Some(Notice::Error(error));
    }

    /// Says `text` in the top bar.
    fn say(&mut self, text: impl Into<String>) {
        self.notice = Some(Notice::Info(text.into()));
    }

    /// Carries out what a view asked for; what fails is reported.
    pub fn apply(&mut self, ctx: &egui::Context, action: Action) {
        if let Err(error) = self.try_apply(ctx, action) {
            self.report(error);
        }
    }

    fn try_apply(&mut self, ctx: &egui::Context, action: Action) -> Result<(), AppError> {
        // A recording holds the runs: only Cancel is taken (the views' own pan and zoom, which
        // are no actions, still act).
        if self.video.recording() && !matches!(action, Action::CancelRecording) {
            return Ok(());
        }
        let runs = matches!(
            action,
            Action::TogglePlay | Action::Step | Action::RunToEnd | Action::Record(_)
        );
        if runs
            && self
                .lesson
                .as_ref()
                .is_some_and(OpenLesson::awaiting_prediction)
        {
            return Err(AppError::AwaitingPrediction);
        }
        match action {
            Action::TogglePlay => self.transport.playing = !self.transport.playing,
            Action::Step => {
                self.transport.playing = false;
                self.step_control_period();
            }
            Action::Reset => self.reset(),
            Action::SetSpeed(speed) => self.transport.speed = speed,
            Action::RunToEnd => self.transport.run_to_end(),
            Action::Apply(config) => self.configure(*config)?,
            Action::ApplyAndSay { config, note } => {
                self.configure(*config)?;
                self.say(note);
            }
            Action::LoadPreset(name) => {
                self.configure(presets::load(name)?)?;
                self.preset = name.to_string();
            }
            Action::Import { origin, text } => self.import_file(&origin, &text),
            Action::PickFile => self.inbox.pick_file(files::Picked::Configuration),
            Action::ExportConfig => files::save_text(
                &format!("{}.json", files::file_stem(&self.config().name)),
                "application/json",
                self.config().to_json(),
            )?,
            Action::ExportCsv => files::save_text(
                &format!("{}-signals.csv", files::file_stem(&self.config().name)),
                "text/csv",
                self.session.signals_csv(),
            )?,
            Action::Design(action) => self.apply_to_designs(ctx, action)?,
            Action::Scrub(t) => {
                if t.is_some() && t != self.scrub {
                    self.transport.playing = false;
                }
                self.scrub = t;
            }
            Action::Fork(t) => self.fork_at(t)?,
            Action::OpenLesson(name) => self.open_lesson(&name, 0)?,
            Action::PickLesson => self.inbox.pick_file(files::Picked::Lesson),
            Action::DismissLessonProblems => {
                self.rejected_lesson = None;
                self.pending_link = None;
            }
            Action::ExportLesson(text) => self.export_lesson(text)?,
            Action::Predict(choice) => self.predict(choice),
            Action::GoToStep { step, solved } => self.go_to_step(step, solved)?,
            Action::CloseLesson => self.lesson = None,
            Action::SetWindow(window, open) => match window {
                Window::Sweep => self.views.sweep.open = open,
                Window::Tune => self.views.tune.open = open,
                Window::Robustness => self.views.robustness.open = open,
                Window::Observer => self.views.observer.open = open,
                Window::Record => self.views.record.open = open,
            },
            Action::SetSheet(sheet) => self.set_sheet(sheet),
            Action::SetSmooth(smooth) => self.smooth = smooth,
            Action::SavePicture(target) => {
                self.export.request(target);
                ctx.request_repaint();
            }
            Action::SetClip(clip) => self.video.clip = clip,
            Action::Record(clip) => self.record(clip)?,
            Action::CancelRecording => {
                if self.video.cancel() {
                    self.say("recording cancelled: nothing was saved");
                }
            }
            Action::Dismiss => self.notice = None,
            Action::Fail(error) => return Err(error),
        }
        Ok(())
    }

    /// The course page's commands carried out and answered, then what changed told to it.
    fn course_frame(&mut self) {
        let Some(received) = self.course.as_mut().map(Course::take_commands) else {
            return;
        };
        for message in received {
            let outcome = match &message.command {
                Ok(command) => self.run_course_command(command),
                Err(problem) => Outcome::Failed(vec![(String::new(), problem.clone())]),
            };
            if let Some(course) = &mut self.course {
                course.answer(&message, outcome);
            }
        }
        if let Some(course) = &mut self.course {
            course.observe(self.lesson.as_ref(), &self.session);
        }
    }

    /// A command of the course page, carried out as the app's own controls would.
    fn run_course_command(&mut self, command: &Command) -> Outcome {
        // A clip holds the runs: the course page hears why (the bar shows the recording).
        if self.video.recording() && *command != Command::GetState {
            return Outcome::failed(&error::VideoError::Recording.into());
        }
        let carried = match command {
            Command::OpenLesson { lesson, step } => {
                let opened = self.open_lesson(lesson, *step);
                // A lesson of the site's that is not here yet opens when it arrives.
                let here = self
                    .lesson
                    .as_ref()
                    .is_some_and(|open| open.name == *lesson);
                if opened.is_ok() && !here {
                    return Outcome::Opening(lesson.clone());
                }
                opened
            }
            Command::LoadConfig(text) => self.load_json("the course page's configuration", text),
            Command::Play
                if self
                    .lesson
                    .as_ref()
                    .is_some_and(OpenLesson::awaiting_prediction) =>
            {
                Err(AppError::AwaitingPrediction)
            }
            Command::Play | Command::Pause => {
                self.transport.playing = *command == Command::Play;
                Ok(())
            }
            Command::Reset => {
                self.reset();
                Ok(())
            }
            Command::GetState => {
                return Outcome::State(serde_json::json!({
                    "t": self.session.time(),
                    "playing": self.transport.playing,
                    "lesson": self.lesson.as_ref().map(|open| open.status(&self.session)),
                    "config": self.config(),
                }));
            }
        };
        match carried {
            Ok(()) => Outcome::Done,
            Err(error) => {
                let outcome = Outcome::failed(&error);
                self.report(error);
                outcome
            }
        }
    }

    /// Opens a narrow screen's sheet, or closes it. On a phone a window would cover the
    /// sheet: the sheet takes its place (a sweep or a tune goes on behind it).
    fn set_sheet(&mut self, sheet: Option<Sheet>) {
        if sheet.is_some() && self.layout().narrow {
            let views = &mut self.views;
            for open in [
                &mut views.sweep.open,
                &mut views.tune.open,
                &mut views.robustness.open,
                &mut views.observer.open,
                &mut views.record.open,
            ] {
                *open = false;
            }
        }
        self.sheet = sheet;
    }

    /// The student's answer to the step's prediction: the runs start.
    fn predict(&mut self, choice: crate::lesson::Choice) {
        let prediction = self.lesson.as_mut().and_then(|l| l.prediction.as_mut());
        if let Some(prediction) = prediction.filter(|p| p.waiting()) {
            prediction.chosen = Some(choice);
            self.transport.playing = true;
            if let Some(Notice::Error(AppError::AwaitingPrediction)) = &self.notice {
                self.notice = None;
            }
        }
    }

    /// Saves a recorded lesson's JSON under its title.
    fn export_lesson(&self, text: String) -> Result<(), AppError> {
        let title = self
            .views
            .record
            .recording
            .as_ref()
            .map_or("", |r| r.title.as_str());
        let stem = files::file_stem(&title.trim().to_lowercase().replace(' ', "-"));
        files::save_text(&format!("{stem}.json"), "application/json", text)?;
        Ok(())
    }

    /// The pinned designs' actions.
    fn apply_to_designs(
        &mut self,
        ctx: &egui::Context,
        action: DesignAction,
    ) -> Result<(), AppError> {
        let designs = &mut self.designs;
        match action {
            DesignAction::Pin => designs.pin(designs.next_name(), self.session.config().clone())?,
            DesignAction::PinTuned { start, best, note } => {
                let taken = |k: &usize| designs.list.iter().any(|d| d.name == format!("tuned {k}"));
                let number = (1..).find(|k| !taken(k)).unwrap_or(1);
                designs.pin(format!("before tune {number}"), *start)?;
                designs.pin(format!("tuned {number}"), (*best).clone())?;
                // The live runs become the tuned design; the table compares them with the start.
                designs.compare = Some(designs.list.len() - 2);
                self.configure(*best)?;
                self.say(note);
            }
            DesignAction::Remove(index) => designs.remove(index),
            DesignAction::Rename(index, name) => {
                if let Some(design) = designs.list.get_mut(index) {
                    design.name = name;
                }
            }
            DesignAction::Show(index, visible) => {
                if let Some(design) = designs.list.get_mut(index) {
                    design.visible = visible;
                }
            }
            DesignAction::Compare(index) => designs.compare = index,
            DesignAction::Export(index) => {
                if let Some(design) = designs.list.get(index) {
                    files::save_text(
                        &format!("{}.json", files::file_stem(&design.name)),
                        "application/json",
                        design.session.config().to_json(),
                    )?;
                }
            }
            DesignAction::CopyLink => {
                ctx.copy_text(page::link_with_designs(
                    self.session.config(),
                    &designs.to_storage(),
                ));
                self.say("copied a link with the configuration and the pinned designs");
            }
        }
        Ok(())
    }

    /// Applies a configuration to the running simulations: live, or a restart that says why.
    /// On error nothing changes and the error is shown.
    pub fn apply_config(&mut self, config: Config) {
        if let Err(error) = self.configure(config) {
            self.report(error);
        }
    }

    fn configure(&mut self, config: Config) -> Result<(), AppError> {
        if let Applied::Restarted(reasons) = self.session.apply(config)? {
            let reasons: Vec<String> = reasons.iter().map(ToString::to_string).collect();
            self.say(format!("restarted from t = 0: {}", reasons.join(", ")));
            self.transport.forget_debt();
        }
        Ok(())
    }

    /// Replaces the configuration by an imported JSON text; invalid text changes nothing, and
    /// its problems are shown in the top bar and listed under the JSON box.
    /// A picked or dropped file: a configuration (JSON), or a robot (URDF: a new configuration
    /// with defaults argued from the arm, its text inline).
    pub fn import_file(&mut self, origin: &str, text: &str) {
        if is_lesson(text) {
            let source = LessonSource::File(origin.to_string());
            let name = crate::lesson::name_of(origin);
            let opened = OpenLesson::from_text(&name, source, text, 0)
                .map_err(|error| self.keep_rejected(error))
                .and_then(|(open, config)| self.enter_step(open, config));
            if let Err(error) = opened {
                self.report(error);
            }
            return;
        }
        let is_urdf =
            origin.to_ascii_lowercase().ends_with(".urdf") || crate::robots::is_inline(text);
        if !is_urdf {
            return self.import_json(origin, text);
        }
        let name = std::path::Path::new(origin)
            .file_stem()
            .map_or("robot".into(), |stem| stem.to_string_lossy().into_owned());
        let outcome = defaults::for_urdf_text(&name, text)
            .map_err(|error| AppError::Rejected {
                origin: origin.to_string(),
                errors: error.errors(),
            })
            .and_then(|(config, locked)| {
                self.configure(config)?;
                self.preset = String::new();
                Ok(locked)
            });
        match outcome {
            Ok(locked) => {
                self.rejected = None;
                if locked.is_empty() {
                    self.say(format!("opened the robot {origin}"));
                } else {
                    self.say(format!(
                        "opened the robot {origin}, holding {} still (arm.locked_joints)",
                        locked.keys().cloned().collect::<Vec<_>>().join(", ")
                    ));
                }
            }
            Err(error) => {
                if let AppError::Rejected { .. } = &error {
                    self.rejected = Some(error.clone());
                }
                self.report(error);
            }
        }
    }

    pub fn import_json(&mut self, origin: &str, text: &str) {
        if let Err(error) = self.load_json(origin, text) {
            self.report(error);
        }
    }

    /// Replaces the configuration by a JSON text and says so; a text that does not parse or
    /// validate changes nothing, and its problems stay listed under the JSON box.
    fn load_json(&mut self, origin: &str, text: &str) -> Result<(), AppError> {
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
                self.configure(config)?;
                self.preset = preset;
                Ok(())
            });
        match &outcome {
            Ok(()) => {
                self.say(format!("imported {origin}"));
                self.rejected = None;
            }
            Err(error @ AppError::Rejected { .. }) => self.rejected = Some(error.clone()),
            Err(_) => {}
        }
        outcome
    }

    /// Forks every run at simulated time `t` with the current configuration, and leaves
    /// scrubbing; a refused fork changes nothing and says why.
    fn fork_at(&mut self, t: f64) -> Result<(), AppError> {
        let config = self.config().clone();
        self.session.fork_at(t, config)?;
        self.scrub = None;
        self.transport.forget_debt();
        self.say(format!(
            "forked at t = {t:.3} s: the history before it is kept"
        ));
        Ok(())
    }

    /// Records `clip` from the live time: the runs pause, and a narrow screen's sheet closes so
    /// the column's views are not covered.
    pub fn record(&mut self, clip: video::Clip) -> Result<(), AppError> {
        let layout = self.layout();
        if !(layout.shows_arm_or_plots()) {
            return Err(error::VideoError::NothingShown.into());
        }
        if self.export.busy() {
            return Err(error::VideoError::PictureUnderWay.into());
        }
        if self.session.all_stopped() {
            return Err(error::VideoError::Stopped(self.session.time()).into());
        }
        self.video.clip = clip;
        self.video
            .start(clip, &self.session, &self.session.config().name)?;
        self.scrub = None;
        self.transport.playing = false;
        self.transport.restarted();
        self.sheet = None;
        Ok(())
    }

    /// Whether this frame is drawn for a picture or a clip: the plots labelled, no hints.
    fn picturing(&self) -> bool {
        self.export.labelling() || self.video.recording()
    }

    /// At the start of a frame: a recording's frame that arrived is kept (the last saves the
    /// clip), and the runs move on to the next frame's time.
    fn video_frame(&mut self, ctx: &egui::Context) {
        if self.video_moved() {
            return;
        }
        let stopped = self.session.all_stopped().then(|| self.session.time());
        match self.video.poll(ctx, stopped) {
            Some(video::Progress::Saved(message)) => self.say(message),
            Some(video::Progress::Failed(error)) => self.report(error),
            None => {}
        }
        if let Some(step) = self.video.seek() {
            let now = self.session_step();
            self.session
                .step_for(step.saturating_sub(now), f64::INFINITY);
            if !self.designs.list.is_empty() {
                self.designs.step_to(self.session.time(), f64::INFINITY);
            }
        }
    }

    /// The runs' step (they move in lockstep).
    fn session_step(&self) -> u64 {
        (self.session.time() / self.config().simulation.dt).round() as u64
    }

    /// Whether the runs moved other than by the recording, which then stops and says so.
    fn video_moved(&mut self) -> bool {
        let (now, stopped) = (self.session_step(), self.session.all_stopped());
        let Some(video::Progress::Failed(error)) = self.video.check_held(now, stopped) else {
            return false;
        };
        self.report(error);
        true
    }

    /// At the end of a frame: a settled recording frame's screenshot is asked for.
    fn video_end_of_frame(&mut self, ctx: &egui::Context) {
        hold_tooltips(ctx, self.video.recording());
        if !self.video.recording() || self.video_moved() {
            return;
        }
        let region = rects::current(ctx).get("views");
        if let Some(video::Progress::Failed(error)) =
            self.video.end_of_frame(ctx, region, self.session.time())
        {
            self.report(error);
        }
    }

    /// Back to t = 0, live.
    pub fn reset(&mut self) {
        self.scrub = None;
        self.session.reset();
        self.transport.restarted();
    }

    /// One control period forward (paused stepping).
    pub fn step_control_period(&mut self) {
        let steps = self.config().simulation.steps_per_control() as u64;
        self.session.step_for(steps, f64::INFINITY);
    }

    /// Exactly `steps` integration steps, whatever the time they take (tests, scripted runs).
    pub fn step_exact(&mut self, steps: u64) {
        self.session.step_for(steps, f64::INFINITY);
    }

    /// Plots the whole kept history instead of a scrolling window.
    pub fn show_full_history(&mut self) {
        self.views.plots.window = PlotWindow::FullHistory;
    }

    /// Opens a lesson of the menu by name at step `step` (from 0): a shipped one, or one the
    /// site lists (in the page, a name the menu does not know yet is fetched from the site's
    /// folder and opens when it arrives). On error nothing changes.
    pub fn open_lesson(&mut self, name: &str, step: usize) -> Result<(), AppError> {
        self.request_lesson(Request {
            name: name.to_string(),
            source: LessonSource::Site,
            step,
            config: None,
        })
    }

    /// Opens the lesson at `url` (relative to the page; natively, a file's path) at step
    /// `step` (from 0), as `#lesson-url=` does: it opens when its text arrives.
    pub fn open_lesson_url(&mut self, url: &str, step: usize) -> Result<(), AppError> {
        self.request_lesson(Request {
            name: crate::lesson::name_of(url),
            source: LessonSource::Url(url.to_string()),
            step,
            config: None,
        })
    }

    /// Opens what `request` names now if its text is here, else fetches it; once open, the
    /// request's configuration is restored within the step.
    fn request_lesson(&mut self, request: Request) -> Result<(), AppError> {
        let name = request.name.as_str();
        let opened = match &request.source {
            LessonSource::Shipped | LessonSource::Site
                if crate::lesson::names().any(|n| n == name) =>
            {
                OpenLesson::open(name, request.step)?
            }
            LessonSource::Shipped | LessonSource::Site => match self.library.site_lesson(name) {
                Some(Listed::Ready(lesson)) => {
                    OpenLesson::new(name, LessonSource::Site, lesson.clone(), request.step)?
                }
                Some(Listed::Broken(errors)) => {
                    return Err(self.keep_rejected(LessonOpenError::Rejected {
                        origin: library::site_url(name),
                        errors: errors.to_vec(),
                    }));
                }
                // Listed but on its way, or unknown yet in the page: fetched for itself.
                Some(Listed::Loading) | None if cfg!(target_arch = "wasm32") => {
                    crate::lesson::check_name(name).map_err(|_| {
                        LessonOpenError::Load(crate::lesson::LessonError::Unknown {
                            name: name.into(),
                        })
                    })?;
                    self.pending_link = Some(("lesson", name.to_string(), request.step));
                    self.library.fetch_lesson(&library::site_url(name), request);
                    return Ok(());
                }
                Some(Listed::Loading) | None => {
                    Err(LessonOpenError::Load(crate::lesson::LessonError::Unknown {
                        name: name.into(),
                    }))?
                }
            },
            LessonSource::Url(url) | LessonSource::File(url) => {
                let url = url.clone();
                self.pending_link = Some(("lesson-url", url.clone(), request.step));
                self.library.fetch_lesson(&url, request);
                return Ok(());
            }
        };
        self.enter_requested(opened, request.config.as_deref())
    }

    /// A fetched lesson, opened if it checks; else its problems are listed.
    fn open_arrived(&mut self, arrived: Arrived) -> Result<(), AppError> {
        let Arrived { request, text } = arrived;
        let text = text.map_err(|reason| LessonOpenError::Fetch {
            url: request.source.location(&request.name),
            reason,
        })?;
        let opened =
            OpenLesson::from_text(&request.name, request.source.clone(), &text, request.step)
                .map_err(|error| self.keep_rejected(error))?;
        self.enter_requested(opened, request.config.as_deref())
    }

    /// Enters a lesson's step, then restores a link's configuration within it.
    fn enter_requested(
        &mut self,
        (open, config): (OpenLesson, Config),
        link_config: Option<&str>,
    ) -> Result<(), AppError> {
        self.enter_step(open, config)?;
        if let Some(Ok(config)) = link_config.map(Config::from_json) {
            self.apply_config(config);
        }
        Ok(())
    }

    /// A lesson's problems are kept for the lesson panel to list; the error goes on to be
    /// reported.
    fn keep_rejected(&mut self, error: LessonOpenError) -> AppError {
        if let LessonOpenError::Rejected { .. } = &error {
            self.rejected_lesson = Some(error.clone());
            self.set_sheet(Some(Sheet::Lesson));
        }
        error.into()
    }

    /// Moves to step `step` of the open lesson (from 0), or reapplies it (reset); with
    /// `solved`, its goal's solution on top. A refused step leaves the lesson where it was.
    fn go_to_step(&mut self, step: usize, solved: bool) -> Result<(), AppError> {
        let Some(open) = &self.lesson else {
            return Ok(());
        };
        let (mut entered, config) = open.at(step, solved)?;
        // The same step again (Reset step, Show me): the student's prediction and its
        // reveal stand (both belong to the step's own settings).
        if step == open.step {
            entered.prediction = open.prediction.clone();
        }
        self.enter_step(entered, config)
    }

    /// Enters a lesson's step: its configuration, the runs restarted from t = 0, playing.
    fn enter_step(&mut self, mut open: OpenLesson, config: Config) -> Result<(), AppError> {
        let preset = open.preset(&config);
        // An embedded page without the lesson's panel cannot ask: it plays.
        if self.embed.as_ref().is_some_and(|e| !e.shows(View::Lesson)) {
            open.prediction = None;
        }
        self.configure(config)
            .map_err(|error| error::LessonOpenError::Enter {
                name: open.name.clone(),
                step: open.step + 1,
                message: error.to_string(),
            })?;
        self.preset = preset;
        self.rejected_lesson = None;
        self.pending_link = None;
        // On a narrow screen the step's text opens over the views.
        self.set_sheet(Some(Sheet::Lesson));
        // The panel says what changed; "restarted from t = 0" would only repeat it.
        self.notice = None;
        self.reset();
        // A step that asks for a prediction waits at t = 0 for the answer.
        self.transport.playing = !open.awaiting_prediction();
        // The observer's window would cover the plots on a classroom screen: the panel
        // offers to open it, and a step that shows views without it closes it.
        let shown = &open.current().show;
        if self.embed.is_none() && !shown.is_empty() && !shown.contains(&View::Observer) {
            self.views.observer.open = false;
        }
        self.lesson = Some(open);
        Ok(())
    }

    /// The simulations' wall-time budget this frame: a share of the frame interval.
    fn step_budget(&self) -> f64 {
        (STEP_SHARE_OF_FRAME * self.profile.frame_interval_seconds())
            .clamp(*STEP_BUDGET_SECONDS.start(), *STEP_BUDGET_SECONDS.end())
    }

    /// Space plays and pauses, the right arrow steps, backspace resets, `]` and `[` double and
    /// halve the speed.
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
            self.transport.faster();
        }
        if slower {
            self.transport.slower();
        }
        let actions = [
            space.then_some(Action::TogglePlay),
            right.then_some(Action::Step),
            backspace.then_some(Action::Reset),
        ];
        for action in actions.into_iter().flatten() {
            self.apply(ctx, action);
        }
    }

    /// The bar above the views: the whole app's, or an embedded page's.
    fn bar_ui(&self, ui: &mut egui::Ui, layout: &Layout) -> Vec<Action> {
        let plots: Vec<&'static str> = layout.plots.iter().map(|plot| plot.name).collect();
        let lessons = self.library.entries();
        let inputs = self.bar_inputs(layout, &plots, &lessons);
        if layout.embedded {
            top_bar::embed_bar_ui(ui, &inputs)
        } else if layout.narrow {
            top_bar::compact_bar_ui(ui, &inputs)
        } else {
            top_bar::top_bar_ui(ui, &inputs)
        }
    }

    /// What the bars and a narrow screen's menu read.
    fn bar_inputs<'a>(
        &'a self,
        layout: &Layout,
        plots: &'a [&'static str],
        lessons: &'a [library::MenuEntry<'a>],
    ) -> BarInputs<'a> {
        let summary = self.profile.summary();
        BarInputs {
            time: self.session.time(),
            playing: self.transport.playing,
            speed: self.transport.speed,
            horizon: self.config().simulation.horizon,
            horizon_reached: self.session.horizon_reached(),
            lesson: self.lesson.as_ref().map(|l| l.name.as_str()),
            lessons,
            arm_shown: layout.arm,
            plots,
            views_shown: layout.shows_arm_or_plots(),
            exporting: self.export.busy() || self.video.recording(),
            clip: self.video.clip,
            recording: self.video.progress(),
            windows: [
                self.views.sweep.open,
                self.views.tune.open,
                self.views.robustness.open,
                self.views.observer.open,
            ],
            observer_marked: layout.highlights(View::Observer),
            // Of one width while recording: a readout that grew would move the views down.
            readout: if self.video.recording() {
                "recording a clip: the live view waits".to_string()
            } else {
                format!(
                    "t = {:.3} s   {:.2}x real time   {:.1} frames/s   app {:.2} ms (max {:.1})",
                    self.session.time(),
                    self.transport.real_time_factor,
                    summary.frames_per_second,
                    self.profile.app.median(),
                    self.profile.app.max(),
                )
            },
            // Nothing moves the views down while a clip is recorded.
            notice: self.notice.as_ref().filter(|_| !self.video.recording()),
            full_app_link: layout
                .embedded
                .then(|| page::full_app_link(self.config()))
                .flatten(),
            sheet: self.sheet,
        }
    }

    /// Places the views the layout shows: the bar, the side panels, the central views and the
    /// windows, each view's actions applied once it is drawn, so a view drawn later in the
    /// frame shows them (a lesson opened from the bar, a step's plots).
    fn place_views(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        let layout = &self.layout();
        let actions = egui::Panel::top("top")
            .show(ui, |ui| self.bar_ui(ui, layout))
            .inner;
        self.apply_all(&ctx, actions);
        let layout = &self.layout();
        if layout.narrow {
            return self.place_narrow(ui, layout);
        }
        let style = ctx.global_style();
        let side = panel_frame(egui::Frame::side_top_panel(&style), self.smooth);
        let central = panel_frame(egui::Frame::central_panel(&style), self.smooth);
        if layout.whole_app {
            let actions = egui::Panel::left("controls")
                .frame(side)
                .resizable(true)
                .default_size(300.0)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical()
                        .show(ui, |ui| self.controls_ui(ui))
                        .inner
                })
                .inner;
            self.apply_all(&ctx, actions);
        }
        let lesson = match layout.lesson {
            Some(Place::Side) => {
                egui::Panel::right("lesson")
                    .frame(side)
                    .resizable(true)
                    .default_size(330.0)
                    .show(ui, |ui| self.lesson_panel_ui(ui, layout))
                    .inner
            }
            Some(Place::Centre) => {
                egui::CentralPanel::default()
                    .frame(central)
                    .show(ui, |ui| self.lesson_panel_ui(ui, layout))
                    .inner
            }
            None => Vec::new(),
        };
        self.apply_all(&ctx, lesson);
        let layout = &self.layout();
        match layout.observer {
            Some(Place::Side) => {
                egui::Panel::right("observer")
                    .frame(side)
                    .resizable(true)
                    .default_size(600.0)
                    .show(ui, |ui| self.observer_panel_ui(ui));
            }
            Some(Place::Centre) => {
                egui::CentralPanel::default()
                    .frame(central)
                    .show(ui, |ui| self.observer_panel_ui(ui));
            }
            None => {}
        }
        match layout.metrics {
            Some(Place::Side) => {
                egui::Panel::bottom("metrics")
                    .frame(side)
                    .resizable(true)
                    .default_size(220.0)
                    .show(ui, |ui| {
                        self.metrics_ui(ui, egui::ScrollArea::both());
                        if layout.highlights(View::Metrics) {
                            highlight(ui, ui.min_rect());
                        }
                    });
            }
            Some(Place::Centre) => {
                egui::CentralPanel::default()
                    .frame(central)
                    .show(ui, |ui| self.metrics_ui(ui, egui::ScrollArea::both()));
            }
            None => {}
        }
        if layout.shows_arm_or_plots() {
            let shown = egui::CentralPanel::default()
                .frame(central)
                .show(ui, |ui| self.central_ui(ui, layout));
            // What Record records, and Save PNG's "arm and plots".
            rects::record(&ctx, "views", shown.response.rect);
            self.apply_all(&ctx, shown.inner);
        }
        if layout.whole_app {
            let actions = self.windows_ui(&ctx);
            self.apply_all(&ctx, actions);
        }
    }

    /// A narrow screen: under the compact bar, the views stacked in one scrolling column; the
    /// bottom bar opens the controls or the lesson in a sheet over the lower part of them.
    fn place_narrow(&mut self, ui: &mut egui::Ui, layout: &Layout) {
        let ctx = ui.ctx().clone();
        let style = ctx.global_style();
        let side = panel_frame(egui::Frame::side_top_panel(&style), self.smooth);
        let central = panel_frame(egui::Frame::central_panel(&style), self.smooth);
        let marked = layout.lesson.is_some();
        let tabs = egui::Panel::bottom("sheet tabs")
            .frame(side)
            .show(ui, |ui| top_bar::sheet_tabs_ui(ui, self.sheet, marked))
            .inner;
        self.apply_all(&ctx, tabs.into_iter().collect());
        if let Some(sheet) = self.sheet {
            let height = (ctx.content_rect().height() * SHEET_SHARE).max(200.0);
            let actions = egui::Panel::bottom("sheet")
                .frame(side)
                .resizable(false)
                .exact_size(height)
                .show(ui, |ui| self.sheet_ui(ui, sheet, layout))
                .inner;
            self.apply_all(&ctx, actions);
        }
        let layout = &self.layout();
        let shown = egui::CentralPanel::default()
            .frame(central)
            .show(ui, |ui| self.stacked_ui(ui, layout));
        if layout.shows_arm_or_plots() {
            rects::record(&ctx, "views", shown.response.rect);
        }
        self.apply_all(&ctx, shown.inner);
        let actions = self.windows_ui(&ctx);
        self.apply_all(&ctx, actions);
    }

    /// A sheet: its title and Hide, its view scrolling under them.
    fn sheet_ui(&mut self, ui: &mut egui::Ui, sheet: Sheet, layout: &Layout) -> Vec<Action> {
        let mut actions = Vec::new();
        ui.horizontal(|ui| {
            ui.strong(sheet.label());
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                // "Hide": the lesson panel has its own Close, which closes the lesson.
                let close = ui.button("Hide").on_hover_text("back to the views");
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
                    .show(ui, |ui| self.controls_ui(ui))
                    .inner
            }
            Sheet::Lesson => self.lesson_panel_ui(ui, layout),
            Sheet::Menu => {
                let plots: Vec<&'static str> = layout.plots.iter().map(|plot| plot.name).collect();
                let lessons = self.library.entries();
                let inputs = self.bar_inputs(layout, &plots, &lessons);
                let mut chosen = egui::ScrollArea::vertical()
                    .id_salt("menu sheet")
                    .show(ui, |ui| top_bar::menu_ui(ui, &inputs))
                    .inner;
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

    /// A narrow screen's views, one under the other at the full width: the arm, the plots
    /// with the timeline, the metrics; the column scrolls under a finger.
    fn stacked_ui(&mut self, ui: &mut egui::Ui, layout: &Layout) -> Vec<Action> {
        let width = ui.available_width();
        let screen = ui.ctx().content_rect().height();
        let picturing = self.picturing();
        let designs = self.designs.shown();
        let highlighted = layout.highlighted_plots();
        let mut actions = Vec::new();
        egui::ScrollArea::vertical()
            .id_salt("stacked views")
            .auto_shrink([false, false])
            .show(ui, |ui| {
                ui.set_max_width(width);
                let side = width.min(screen * 0.45).max(160.0);
                let scene = arm_scene::arm_scene(&self.session, &designs, self.scrub, !picturing);
                let marked = layout.highlights(View::Arm);
                arm_ui(
                    ui,
                    &mut self.views.arm,
                    &scene,
                    egui::vec2(width, side),
                    marked,
                );
                let started = Instant::now();
                let inputs = PlotInputs {
                    session: &self.session,
                    designs: &designs,
                    plots: &layout.plots,
                    highlighted: &highlighted,
                    scrub: self.scrub,
                    smooth: self.smooth,
                    controls: true,
                    choose: !layout.plots_by_step,
                    labelled: picturing,
                    stacked: Some(STACKED_PLOT_HEIGHT),
                };
                actions = self.views.plots.show(ui, &inputs);
                self.profile.plots.record(profile::ms(started.elapsed()));
                ui.separator();
                let sideways = egui::ScrollArea::horizontal().id_salt("stacked metrics");
                let joints = &self.views.plots.joints;
                let table = metrics_in(
                    ui,
                    sideways,
                    &self.session,
                    &self.designs,
                    self.smooth,
                    joints,
                );
                if layout.highlights(View::Metrics) {
                    highlight(ui, table);
                }
            });
        actions
    }

    fn apply_all(&mut self, ctx: &egui::Context, actions: Vec<Action>) {
        for action in actions {
            self.apply(ctx, action);
        }
    }

    /// The left panel.
    fn controls_ui(&mut self, ui: &mut egui::Ui) -> Vec<Action> {
        let rows = self.designs.rows();
        let inputs = ControlsInputs {
            config: self.session.config(),
            preset: &self.preset,
            designs: &rows,
            rejected: self.rejected.as_ref(),
        };
        self.views.controls.show(ui, &inputs)
    }

    fn lesson_panel_ui(&self, ui: &mut egui::Ui, layout: &Layout) -> Vec<Action> {
        let inputs = LessonInputs {
            open: self.lesson.as_ref(),
            rejected: self.rejected_lesson.as_ref(),
            session: &self.session,
            embedded: layout.embedded,
            observer_open: self.views.observer.open,
        };
        egui::ScrollArea::vertical()
            .id_salt("lesson panel")
            .show(ui, |ui| lesson::lesson_ui(ui, &inputs))
            .inner
    }

    fn observer_panel_ui(&mut self, ui: &mut egui::Ui) {
        egui::ScrollArea::vertical().show(ui, |ui| {
            self.views.observer.show(ui, &self.session, self.scrub)
        });
    }

    fn metrics_ui(&self, ui: &mut egui::Ui, scroll: egui::ScrollArea) -> egui::Rect {
        let joints = &self.views.plots.joints;
        metrics_in(
            ui,
            scroll,
            &self.session,
            &self.designs,
            self.smooth,
            joints,
        )
    }

    /// The arm view beside the plot column.
    fn central_ui(&mut self, ui: &mut egui::Ui, layout: &Layout) -> Vec<Action> {
        let height = ui.available_height();
        let picturing = self.picturing();
        let designs = self.designs.shown();
        let solo: Vec<&'static crate::plots::Plot> = self
            .export
            .solo_plot()
            .and_then(crate::plots::plot)
            .into_iter()
            .collect();
        let highlighted = layout.highlighted_plots();
        let mut actions = Vec::new();
        ui.horizontal_top(|ui| {
            if layout.arm {
                let side = if layout.plot_column() {
                    (ui.available_width() * 0.38).min(height).max(120.0)
                } else {
                    ui.available_width()
                };
                let scene = arm_scene::arm_scene(&self.session, &designs, self.scrub, !picturing);
                let marked = layout.highlights(View::Arm);
                arm_ui(
                    ui,
                    &mut self.views.arm,
                    &scene,
                    egui::vec2(side, height),
                    marked,
                );
            }
            if !layout.plot_column() {
                return;
            }
            let started = Instant::now();
            let inputs = PlotInputs {
                session: &self.session,
                designs: &designs,
                plots: if solo.is_empty() {
                    &layout.plots
                } else {
                    &solo
                },
                highlighted: &highlighted,
                scrub: self.scrub,
                smooth: self.smooth,
                controls: layout.whole_app,
                choose: !layout.plots_by_step,
                labelled: picturing,
                stacked: None,
            };
            let plots = &mut self.views.plots;
            actions = ui.vertical(|ui| plots.show(ui, &inputs)).inner;
            self.profile.plots.record(profile::ms(started.elapsed()));
        });
        actions
    }

    /// The workbench's windows and the observer's.
    fn windows_ui(&mut self, ctx: &egui::Context) -> Vec<Action> {
        let config = self.session.config();
        let mut actions = self.views.sweep.window(ctx, self.smooth, config);
        actions.extend(self.views.tune.window(ctx, self.smooth, config));
        actions.extend(self.views.robustness.window(ctx, self.smooth, config));
        let inputs = record::RecordInputs {
            config,
            shown: self.layout().shown_views(),
        };
        actions.extend(self.views.record.window(ctx, self.smooth, &inputs));
        self.views
            .observer
            .window(ctx, self.smooth, &self.session, self.scrub);
        actions
    }

    /// The fragment's fields besides the configuration, which keep the page as it is on
    /// reload: `embed=...&` and `lesson=NAME&step=K&`.
    pub fn view_fields(&self) -> String {
        let mut fields = String::new();
        // A reload in the course page's frame still reports to it.
        if let Some(course) = &self.course {
            fields.push_str(&format!(
                "lms-origin={}&",
                page::uri_component(course.origin())
            ));
        }
        if let Some(embed) = &self.embed {
            fields.push_str(&format!("embed={embed}&"));
        }
        // A lesson from a file cannot be fetched again: a reload keeps only the configuration.
        if let Some(open) = &self.lesson {
            let field = match &open.source {
                LessonSource::Shipped | LessonSource::Site => Some(("lesson", open.name.as_str())),
                LessonSource::Url(url) => Some(("lesson-url", url.as_str())),
                LessonSource::File(_) => None,
            };
            if let Some((key, value)) = field {
                fields.push_str(&format!(
                    "{key}={}&step={}&",
                    page::uri_component(value),
                    open.step + 1
                ));
            }
        } else if let Some((key, value, step)) = &self.pending_link {
            fields.push_str(&format!(
                "{key}={}&step={}&",
                page::uri_component(value),
                step + 1
            ));
        }
        fields
    }

    /// The state a test needs, as the page publishes it: the time, the transport, the main
    /// gains, each run's status and L2 bound, where the views drew, the lesson, the workbench,
    /// the pictures, the designs and the frame profile.
    pub fn status_json(&self) -> String {
        let runs: Vec<serde_json::Value> = self
            .session
            .runs()
            .iter()
            .map(|run| {
                let metrics = run.simulation.metrics();
                serde_json::json!({
                    "controller": run.kind.name(),
                    "t": run.simulation.time(),
                    "max_abs_e": metrics.max_abs_e,
                    "last_e": run.simulation.recorder().last(crate::sim::Signal::Joint(crate::sim::JointSignal::Error, 0)),
                    "diverged": run.diverged().map(ToString::to_string),
                    "l2_bound": metrics.l2_bound.map(|b| serde_json::json!({
                        "sliding_energy": b.sliding_energy,
                        "bound": b.bound,
                        "held": b.held,
                    })),
                })
            })
            .collect();
        let config = self.config();
        serde_json::json!({
            "t": self.session.time(),
            "playing": self.transport.playing,
            "speed": self.transport.speed,
            "preset": self.preset,
            "c": config.control.c,
            "beta": config.control.observer.beta,
            "coulomb": config.plant.friction.coulomb,
            "smc_k": config.control.smc.k,
            "runs": runs,
            "frame_ms": self.profile.app.median(),
            "profile": self.profile.summary(),
            "real_time_factor": self.transport.real_time_factor,
            "rects": self.rects.to_json(),
            "plots": self.rects.under("plot:").map(|(name, rect)| serde_json::json!({
                "name": name,
                "title": crate::plots::plot(name).map(|plot| plot.label),
                "rect": [rect.min.x, rect.min.y, rect.width(), rect.height()],
            })).collect::<Vec<_>>(),
            "shown_plots": self.layout().plots.iter().map(|p| p.name).collect::<Vec<_>>(),
            "scrub": self.scrub,
            "notice": self.notice.as_ref().map(|notice| match notice {
                Notice::Info(text) => text.clone(),
                Notice::Error(error) => error.to_string(),
            }),
            "narrow": self.layout().narrow,
            "sheet": self.sheet.filter(|_| self.layout().narrow).map(Sheet::label),
            "embed": self.embed.as_ref().map(ToString::to_string),
            "lesson": self.lesson.as_ref().map(|open| open.status(&self.session)),
            "lessons": self.library.status(),
            "lesson_problems": self.rejected_lesson.as_ref().map(|rejected| serde_json::json!({
                "message": rejected.to_string(),
                "errors": match rejected {
                    LessonOpenError::Rejected { errors, .. } => errors
                        .iter()
                        .map(|e| serde_json::json!({"path": e.path, "message": e.message}))
                        .collect(),
                    _ => Vec::new(),
                },
            })),
            "export": self.export.status(),
            "video": self.video.status(),
            "arm_view": {
                "zoom": self.views.arm.zoom,
                "centre": self.views.arm.centre,
                "spatial": self.config().arm.urdf.is_some(),
                "orbit": {
                    "yaw": self.views.arm.orbit.yaw,
                    "pitch": self.views.arm.orbit.pitch,
                    "target": self.views.arm.orbit.target,
                    "zoom": self.views.arm.orbit.zoom,
                },
            },
            "dof": self.config().dof(),
            "sweep": self.views.sweep.status(),
            "robustness": self.views.robustness.status(),
            "tune": self.views.tune.status(),
            "designs": self.designs.list.iter().map(|d| serde_json::json!({
                "name": d.name,
                "visible": d.visible,
                "t": d.session.time(),
            })).collect::<Vec<_>>(),
        })
        .to_string()
    }

    /// At the end of a frame: a picture taken where its target was drawn this frame.
    fn export_end_of_frame(&mut self, ctx: &egui::Context) {
        if !self.export.busy() {
            return;
        }
        let drawn = rects::current(ctx);
        let region = |target| match target {
            export::Target::Window => Some(ctx.content_rect()),
            export::Target::Views => drawn.get("views"),
            export::Target::Arm => drawn.get("arm_view"),
            export::Target::Plot(name) => drawn
                .get(&format!("picture:{name}"))
                .map(|rect| rect.expand(export::PLOT_MARGIN)),
        };
        if let Err(error) = self.export.end_of_frame(ctx, region) {
            self.report(error);
        }
    }
}

impl eframe::App for FuzzyArmApp {
    fn logic(&mut self, ctx: &egui::Context, frame: &mut eframe::Frame) {
        self.frame_logic(ctx, frame.info().cpu_usage);
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.frame_ui(ui);
    }

    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        visuals.panel_fill.to_normalized_gamma_f32()
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        storage.set_string(CONFIG_KEY, self.session.config().to_json());
        storage.set_string(DESIGNS_KEY, self.designs.to_storage());
    }
}

impl FuzzyArmApp {
    /// One frame without a window (`fuzzyarm video`): what eframe calls, in its order.
    pub fn offscreen_frame(&mut self, ui: &mut egui::Ui) {
        self.frame_logic(ui.ctx(), None);
        self.frame_ui(ui);
    }

    /// The frame's work before the views: what arrived, the runs' steps, the jobs.
    fn frame_logic(&mut self, ctx: &egui::Context, cpu_usage: Option<f32>) {
        self.profile.start_frame(cpu_usage);
        match self.export.poll(ctx, &self.session.config().name) {
            Some(Ok(saved)) => self.say(saved),
            Some(Err(error)) => self.report(error),
            None => {}
        }
        self.video_frame(ctx);
        // A clip holds the runs: files and lessons that arrive wait for it, Escape cancels it,
        // and no other key is taken.
        let recording = self.video.recording();
        if recording && ctx.input(|i| i.key_pressed(egui::Key::Escape)) {
            self.apply(ctx, Action::CancelRecording);
        } else if !recording {
            self.handle_keys(ctx);
        }
        let lessons = if recording {
            Vec::new()
        } else {
            self.library.poll()
        };
        for arrived in lessons {
            let name = arrived.request.name.clone();
            let opened = self.open_arrived(arrived);
            if let Some(course) = &mut self.course {
                course.lesson_arrived(&name, opened.as_ref().map(|_| ()));
            }
            if let Err(error) = opened {
                self.report(error);
            }
        }
        for (origin, text) in self.inbox.poll(ctx, recording) {
            match text {
                Ok(text) => self.import_file(&origin, &text),
                Err(reason) => self.report(AppError::Read { origin, reason }),
            }
        }
        let real_dt = self.transport.frame_seconds(ctx.input(|i| i.time));
        let started = Instant::now();
        let budget = self.step_budget();
        if !recording {
            self.transport.advance(&mut self.session, real_dt, budget);
        }
        // The designs follow the live time in what the live runs left of the budget (at least
        // DESIGNS_LEAST_BUDGET_SECONDS, so they catch up when the live runs take it all).
        if !self.designs.list.is_empty() {
            let left = budget - started.elapsed().as_secs_f64();
            self.designs
                .step_to(self.session.time(), left.max(DESIGNS_LEAST_BUDGET_SECONDS));
        }
        self.profile.simulate.record(profile::ms(started.elapsed()));
        self.transport.observe(self.session.time());
        if let Some(open) = &mut self.lesson {
            open.update_prediction(&self.session);
        }
        self.course_frame();
        // The workbench's jobs: collected here, worked on here in the browser without workers.
        #[cfg(target_arch = "wasm32")]
        {
            pool::keep_a_core(self.transport.busy() || self.video.recording());
            pool::wake_on_replies(ctx);
        }
        self.views.sweep.poll(SWEEP_BUDGET_SECONDS);
        self.views.tune.poll(TUNE_BUDGET_SECONDS);
        self.views.robustness.poll(ROBUST_BUDGET_SECONDS);
        let views = &self.views;
        let every_frame = views.sweep.needs_every_frame()
            || views.tune.needs_every_frame()
            || views.robustness.needs_every_frame();
        let running = views.sweep.running() || views.tune.running() || views.robustness.running();
        if self.transport.busy() || every_frame {
            ctx.request_repaint();
        } else if running {
            ctx.request_repaint_after(WORKERS_POLL);
        }
    }

    /// The views, then what the frame hands on (pictures, clips, the page's status).
    fn frame_ui(&mut self, ui: &mut egui::Ui) {
        // Feathering (egui's anti-aliasing) triples the triangles of every line; a software
        // renderer pays for each (docs/performance.md, "The browser's frame").
        if ui.ctx().tessellation_options(|o| o.feathering) != self.smooth {
            ui.ctx()
                .tessellation_options_mut(|o| o.feathering = self.smooth);
        }
        // A narrow screen is touched: targets a finger can hit.
        let screen = ui.ctx().content_rect().size();
        let narrow = |size| self.embed.is_none() && layout::is_narrow(size);
        if narrow(screen) != narrow(self.screen) || self.screen.x.is_infinite() {
            style::set_touch_spacing(ui.ctx(), narrow(screen));
        }
        self.screen = screen;
        self.place_views(ui);
        self.export_end_of_frame(ui.ctx());
        self.video_end_of_frame(ui.ctx());
        self.rects = rects::take(ui.ctx());
        let fields = self.view_fields();
        let mut publisher = std::mem::take(&mut self.publisher);
        publisher.publish(&fields, self.session.config(), self.session.time(), || {
            self.status_json()
        });
        self.publisher = publisher;
        self.profile.end_frame();
    }
}

/// Tooltips wait while a clip is recorded (one would drop over the views): egui reads their
/// delay from the global style, which is put back afterwards.
fn hold_tooltips(ctx: &egui::Context, recording: bool) {
    let id = egui::Id::unique("fuzzyarm held tooltip delay");
    let held: Option<f32> = ctx.data(|d| d.get_temp(id));
    match (recording, held) {
        (true, None) => {
            let delay = ctx.global_style().interaction.tooltip_delay;
            ctx.data_mut(|d| d.insert_temp(id, delay));
            ctx.all_styles_mut(|style| style.interaction.tooltip_delay = HELD_TOOLTIP_DELAY);
        }
        (false, Some(delay)) => {
            ctx.data_mut(|d| d.remove::<f32>(id));
            ctx.all_styles_mut(|style| style.interaction.tooltip_delay = delay);
        }
        _ => {}
    }
}

/// Seconds: longer than any clip takes.
const HELD_TOOLTIP_DELAY: f32 = 1.0e6;

/// The arm view in `size`, framed when the lesson's step points at it.
fn arm_ui(
    ui: &mut egui::Ui,
    arm: &mut ArmView,
    scene: &crate::render::scene::ArmScene,
    size: egui::Vec2,
    marked: bool,
) {
    let drawn = ui.allocate_ui(size, |ui| arm.ui(ui, scene)).inner;
    rects::record(ui.ctx(), "arm_view", drawn.rect);
    if marked {
        highlight(ui, drawn.rect);
    }
}

/// The metrics table in `scroll` (both ways in its panel; sideways in a phone's column),
/// compared with the design the table compares with; where it drew.
fn metrics_in(
    ui: &mut egui::Ui,
    scroll: egui::ScrollArea,
    session: &Session,
    designs: &Designs,
    smooth: bool,
    joints: &[bool],
) -> egui::Rect {
    let compared = designs.compared().map(|d| (d.name.as_str(), &d.session));
    scroll
        .show(ui, |ui| {
            metrics::metrics_ui(ui, session, compared, smooth, joints)
        })
        .inner_rect
}

/// Whether a JSON text is a lesson (it has steps, which no configuration has) rather than a
/// configuration: a lesson with a broken base is still named as a lesson's problems.
fn is_lesson(text: &str) -> bool {
    serde_json::from_str::<serde_json::Value>(text)
        .is_ok_and(|document| document.get("steps").is_some())
}
