//! The interactive app: eframe's `App`. The root holds the parts and routes actions:
//! - [`lab`]: the live runs, the pinned designs, the clock, the top bar's message;
//! - [`teaching`]: the lesson flow, predictions, writing lessons, the course page;
//! - [`views`]: the bar, the panels, the arm and the plots;
//! - [`workbench`]: ONE list of windows, their jobs included;
//! - [`io`]: files, the page, pictures and clips;
//! - [`layout`]: which views where, and what surrounds them;
//! - [`keys`]: the keyboard map;
//! - [`access`]: the accessibility tree in the page.
//!
//! Each frame: the logic (what arrived, the runs' steps, the jobs), the views phase by phase,
//! each phase's actions applied in one place ([`FuzzyArmApp::apply`], behind one guard), then
//! the end of the frame (pictures, clips, the page's status). No part imports this file.

pub mod access;
mod action;
pub mod error;
mod handles;
pub mod io;
pub mod keys;
pub mod lab;
pub mod lang;
pub mod layout;
pub mod profile;
pub mod status;
mod style;
pub mod teaching;
pub mod views;
pub mod workbench;

pub use action::{Action, DesignAction, FollowAction, Part, Window};
pub use error::{AppError, Notice};
pub use io::{export, video};
pub use lab::designs;
pub use layout::embed;
pub use teaching::{course, lesson, library, predict, record};
pub use workbench::{job, robustness, sweep, tune, tuning};

use crate::config::Config;
use crate::render::arm_view;
use crate::sim::BuildError;
use eframe::egui;
use error::VideoError;
use io::files::{self, Inbox};
use io::page::{Fragment, Publisher};
use io::pictures::Pictures;
use io::shapes::Shapes;
use lab::Lab;
use lang::Lang;
use layout::shell::{KeptDisplay, Shell};
use layout::{Layout, Sheet, rects};
use profile::FrameProfile;
use teaching::course::{Command, Outcome, Received};
use teaching::{Stage, Teaching};
use views::{Frame, Phase, Views};
use workbench::{EntryInputs, Repaint, Workbench};

/// How often a paused page looks at its batch workers when none replies (a frame comes after
/// each reply: `pool::wake_on_replies`): a worker that never starts is found.
const WORKERS_POLL: std::time::Duration = std::time::Duration::from_secs(2);
/// Storage key of the last configuration.
const CONFIG_KEY: &str = "fuzzyarm-config";
/// Storage key of the language chosen in the menu or a link.
const LANG_KEY: &str = "fuzzyarm-lang";
/// Storage key of the pinned designs.
const DESIGNS_KEY: &str = "fuzzyarm-designs";
/// Display's scale, theme and sound (`layout::shell::KeptDisplay`, JSON).
const DISPLAY_KEY: &str = "fuzzyarm-display";

pub struct FuzzyArmApp {
    lab: Lab,
    teaching: Teaching,
    views: Views,
    workbench: Workbench,
    pictures: Pictures,
    shell: Shell,
    /// Picked and dropped files.
    inbox: Inbox,
    /// The robot's own shape, read from its meshes.
    shapes: Shapes,
    /// Gamepads, which lead a followed target.
    gamepads: io::gamepad::Gamepads,
    publisher: Publisher,
    /// Where the frames go.
    profile: FrameProfile,
}

impl FuzzyArmApp {
    fn with_lab(lab: Lab) -> Self {
        Self {
            lab,
            teaching: Teaching::default(),
            views: Views::default(),
            workbench: Workbench::default(),
            pictures: Pictures::default(),
            shell: Shell::default(),
            inbox: Inbox::default(),
            shapes: Shapes::default(),
            gamepads: io::gamepad::Gamepads::default(),
            publisher: Publisher::default(),
            profile: FrameProfile::default(),
        }
    }

    /// The app on `config` (already validated), playing.
    pub fn with_config(config: Config, preset: &str) -> Result<Self, BuildError> {
        Ok(Self::with_lab(Lab::new(config, preset)?))
    }

    /// The app on the default preset.
    pub fn with_default_preset() -> Self {
        Self::with_lab(Lab::with_default_preset())
    }

    /// Built by eframe: registers the wgpu arm renderer, then restores the configuration from
    /// the URL (web), else the last session, else the default preset; then the designs, the
    /// embedded page, the course page and the lesson the link names.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        if let Some(render_state) = cc.wgpu_render_state.as_ref() {
            arm_view::register(render_state);
        }
        access::install(&cc.egui_ctx);
        lang::font::install_endonyms(&cc.egui_ctx);
        style::set_themes(&cc.egui_ctx, false);
        let fragment = Fragment::read();
        let stored = |key| cc.storage.and_then(|s| s.get_string(key));
        let (lab, problem) = Lab::restored(&fragment, stored(CONFIG_KEY));
        let mut app = Self::with_lab(lab);
        // Reported once the app is built, in the order met: the last one shows.
        let mut problems: Vec<AppError> = problem.into_iter().collect();
        problems.extend(app.choose_lang(&cc.egui_ctx, &fragment, stored(LANG_KEY)));
        app.restore_display(&cc.egui_ctx, stored(DISPLAY_KEY));
        // A shared link's designs, else the ones kept from the last session.
        let designs = fragment.designs.clone().or_else(|| stored(DESIGNS_KEY));
        let left_out = designs.and_then(|text| app.lab.designs.restore(&text));
        problems.extend(app.shell.embed_from(&fragment));
        let mut stage = Stage {
            lab: &mut app.lab,
            embed: app.shell.embed.as_ref(),
        };
        problems.extend((app.teaching).from_link(&fragment, &cc.egui_ctx, &mut stage));
        app.settle();
        // What the start-up said on its way (a restart to the link's configuration) is no
        // news; the designs left out are, unless a problem comes before them.
        app.lab.notice = None;
        if let Some(text) = left_out.filter(|_| problems.is_empty()) {
            app.lab.say(text);
        }
        for problem in problems {
            app.lab.report(problem);
        }
        app.views.arm.gpu = cc.wgpu_render_state.is_some();
        app.shell.smooth = style::smooth_by_default(cc.wgpu_render_state.as_ref());
        app
    }

    /// Display's settings into the page's storage as they change.
    fn keep_display(&self) {
        io::page::keep(DISPLAY_KEY, &self.shell.kept_display().to_json());
    }

    /// Display as it was left: each value through the action its control sends (so a scale
    /// out of range is clamped as a typed one is). A kept value that does not read leaves its
    /// default, and the others stand.
    fn restore_display(&mut self, ctx: &egui::Context, stored: Option<String>) {
        let Some(text) = stored else { return };
        let kept = KeptDisplay::read(&text);
        let sound = io::sound::SoundSettings {
            on: false,
            volume: kept.volume,
            controller: kept.heard,
        };
        for action in [
            Action::SetScale(kept.scale),
            Action::SetHighContrast(kept.high_contrast),
            Action::SetSound(sound),
        ] {
            self.apply(ctx, action);
        }
    }

    /// The language: the link's `#lang=`, else the one chosen on an earlier visit, else the
    /// browser's first shipped one. A `#lang=` the app does not ship is reported.
    fn choose_lang(
        &mut self,
        ctx: &egui::Context,
        fragment: &Fragment,
        stored: Option<String>,
    ) -> Option<AppError> {
        let preferred = io::page::preferred_languages();
        let browser = Lang::preferred(preferred.iter().map(String::as_str));
        let from_storage = stored.as_deref().and_then(Lang::from_tag);
        // Without the link's, the one chosen before, else the browser's.
        let fallback = from_storage.map_or((browser, false), |lang| (lang, true));
        let (lang, chosen, problem) = match fragment.lang.as_deref() {
            Some(tag) => match Lang::from_tag(tag) {
                Some(lang) => (lang, true, None),
                None => {
                    let unknown = lang::UnknownLang(tag.to_string(), fallback.0.code());
                    (fallback.0, fallback.1, Some(unknown.into()))
                }
            },
            None => (fallback.0, fallback.1, None),
        };
        self.shell.set_lang(ctx, lang, chosen);
        problem
    }

    /// The views this frame shows.
    pub fn layout(&self) -> Layout {
        let step = self.teaching.lesson.as_ref().map(|open| open.current());
        let rejected = self.teaching.rejected.is_some();
        self.shell.layout(step, &self.views.plots.chosen, rejected)
    }

    /// Carries out what a view, a key or the course page asked for; what fails is reported,
    /// and what a recording holds waits silently (the bar shows the recording).
    pub fn apply(&mut self, ctx: &egui::Context, action: Action) {
        match self.try_apply(ctx, action) {
            Ok(()) | Err(AppError::Video(VideoError::Recording)) => {}
            Err(error) => self.lab.report(error),
        }
        self.settle();
    }

    fn apply_all(&mut self, ctx: &egui::Context, actions: Vec<Action>) {
        for action in actions {
            self.apply(ctx, action);
        }
    }

    /// The one place an action is carried out, behind the one guard: a recording holds every
    /// action but Cancel, and a step waiting for its prediction holds what would run.
    fn try_apply(&mut self, ctx: &egui::Context, action: Action) -> Result<(), AppError> {
        if self.pictures.holds(&action) {
            return Err(VideoError::Recording.into());
        }
        if action.runs() && self.teaching.awaiting_prediction() {
            return Err(AppError::AwaitingPrediction);
        }
        let embed = self.shell.embed.as_ref();
        match action.part() {
            Part::Lab => self.lab.apply(ctx, action)?,
            Part::Teaching => {
                let lab = &mut self.lab;
                self.teaching.apply(action, &mut Stage { lab, embed })?;
            }
            Part::Workbench => self.workbench.apply(action, self.lab.config())?,
            Part::App => self.apply_own(ctx, action)?,
        }
        Ok(())
    }

    /// The root's own actions: files, the look, pictures and clips.
    fn apply_own(&mut self, ctx: &egui::Context, action: Action) -> Result<(), AppError> {
        match action {
            Action::Import { origin, text } => self.import_file(&origin, &text),
            Action::PickFile => self.inbox.pick_file(files::Picked::Configuration),
            Action::PickLesson => self.inbox.pick_file(files::Picked::Lesson),
            Action::PickLog => self.inbox.pick_file(files::Picked::Log),
            Action::SetSheet(sheet) => self.set_sheet(sheet),
            Action::SetSmooth(smooth) => self.shell.smooth = smooth,
            Action::SetHighContrast(high) => {
                self.shell.high_contrast = high;
                style::set_themes(ctx, high);
                self.keep_display();
            }
            Action::SetSound(settings) => {
                self.shell.sound.settings = settings;
                self.keep_display();
            }
            Action::SetLang(lang) => {
                self.shell.set_lang(ctx, lang, true);
                io::page::keep(LANG_KEY, lang.code());
            }
            Action::SetScale(scale) => {
                let scale = scale.clamp(style::SCALES.0, style::SCALES.1);
                ctx.set_zoom_factor(scale);
                self.shell.zoom = scale;
                self.keep_display();
            }
            Action::ShowShape(shown) => self.shapes.shown = shown,
            Action::ArmView(key) => {
                self.views.arm.key(key);
                ctx.request_repaint();
            }
            Action::SavePicture(target) => {
                self.pictures.export.request(target);
                ctx.request_repaint();
            }
            Action::SetClip(clip) => self.pictures.video.clip = clip,
            Action::Record(clip) => self.record(clip)?,
            Action::CancelRecording | Action::Escape if self.pictures.video.cancel() => {
                self.lab.say(lang::tr!("lab-recording-cancelled"));
            }
            Action::Escape => self.workbench.close_last(),
            _ => {}
        }
        Ok(())
    }

    /// What a lesson asked of the views around it.
    fn settle(&mut self) {
        let follow = self.teaching.take_follow();
        if follow.lesson_sheet {
            self.set_sheet(Some(Sheet::Lesson));
        }
        if follow.close_observer {
            self.workbench.observer.open = false;
        }
        // On a phone the lesson's sheet stays; the Menu opens the editor.
        if follow.open_law && !self.layout().narrow {
            self.workbench.law.open_on(self.lab.config());
        }
    }

    /// Opens a narrow screen's sheet, or closes it. On a phone a window would cover the
    /// sheet: the sheet takes its place (a sweep or a tune goes on behind it).
    fn set_sheet(&mut self, sheet: Option<Sheet>) {
        if sheet.is_some() && self.layout().narrow {
            self.workbench.close_all();
        }
        self.shell.sheet = sheet;
    }

    /// The course page's commands, each carried out as the app's own control would (through
    /// [`FuzzyArmApp::apply`]'s guard) and answered; then what changed is told to it.
    fn course_frame(&mut self, ctx: &egui::Context) {
        for message in self.teaching.course_commands() {
            let outcome = self.course_outcome(ctx, &message);
            self.teaching.answer(&message, outcome);
        }
        self.teaching.tell_course(&self.lab);
    }

    fn course_outcome(&mut self, ctx: &egui::Context, message: &Received) -> Outcome {
        let command = match &message.command {
            Ok(command) => command,
            Err(problem) => return Outcome::Failed(vec![(String::new(), problem.clone())]),
        };
        let Some(action) = command.action() else {
            return Outcome::State(self.course_state());
        };
        let carried = self.try_apply(ctx, action);
        self.settle();
        match carried {
            // A lesson of the site's that is not here yet opens when it arrives.
            Ok(()) => match command {
                Command::OpenLesson { lesson, .. } if !self.teaching.is_open(lesson) => {
                    Outcome::Opening(lesson.clone())
                }
                _ => Outcome::Done,
            },
            // A clip holds the runs: the course page hears why (the bar shows the recording).
            Err(error @ AppError::Video(VideoError::Recording)) => Outcome::failed(&error),
            Err(error) => {
                let outcome = Outcome::failed(&error);
                self.lab.report(error);
                outcome
            }
        }
    }

    /// The frame's work before the views: pictures and clips, the keys, what arrived (lessons,
    /// files), the runs' steps, the course page, the jobs.
    fn frame_logic(&mut self, ctx: &egui::Context, cpu_usage: Option<f32>) {
        self.profile.start_frame(cpu_usage);
        self.pictures.start_of_frame(ctx, &mut self.lab);
        let mut actions = keys::actions(ctx, keys::focus(ctx));
        // A pad's sticks lead a followed target as the keys do (read only while following).
        if self.lab.follow.is_some()
            && let Some(direction) = self.gamepads.axes().and_then(io::gamepad::direction)
        {
            let seconds = 0.0;
            actions.push(Action::Follow(FollowAction::Nudge { direction, seconds }));
            ctx.request_repaint();
        }
        let actions = (actions.into_iter())
            .map(|a| self.in_the_world(ctx, a))
            .collect();
        self.apply_all(ctx, actions);
        // A clip holds the runs: files and lessons that arrive wait for it.
        let held = self.pictures.recording();
        self.take_arrivals(ctx, held);
        let real_dt = self.lab.transport.frame_seconds(ctx.input(|i| i.time));
        let interval = self.profile.frame_interval_seconds();
        let simulated = self.lab.advance(real_dt, interval, held);
        self.profile.simulate.record(simulated);
        if let Some(open) = &mut self.teaching.lesson {
            open.update_prediction(&self.lab.session);
        }
        self.course_frame(ctx);
        if let Some(notice) = self.shapes.update(ctx, self.lab.config()) {
            self.lab.say(notice);
        }
        // The workbench's jobs: collected here, worked on here in the browser without workers.
        #[cfg(target_arch = "wasm32")]
        {
            workbench::pool::keep_a_core(self.lab.transport.busy() || held);
            workbench::pool::wake_on_replies(ctx);
        }
        match (self.lab.transport.busy(), self.workbench.poll()) {
            (true, _) | (_, Repaint::EveryFrame) => ctx.request_repaint(),
            (false, Repaint::Poll) => ctx.request_repaint_after(WORKERS_POLL),
            (false, Repaint::Idle) => {}
        }
    }

    /// A key's nudge of the followed target, from the arm view's axes (right, up, away) to
    /// the world's, for this frame's time.
    fn in_the_world(&self, ctx: &egui::Context, action: Action) -> Action {
        let Action::Follow(FollowAction::Nudge { direction, .. }) = action else {
            return action;
        };
        let Some(map) = &self.views.arm.map else {
            return action;
        };
        let world = std::array::from_fn(|k| (0..3).map(|a| direction[a] * map.axes[a][k]).sum());
        // A frame's time, at most a quarter second (a software renderer's frame is under it;
        // a stalled one does not jump).
        let seconds = f64::from(ctx.input(|i| i.stable_dt)).min(0.25);
        Action::Follow(FollowAction::Nudge {
            direction: world,
            seconds,
        })
    }

    /// The lessons and the files that arrived since the last frame (unless `held`: they wait).
    fn take_arrivals(&mut self, ctx: &egui::Context, held: bool) {
        if !held {
            let (lab, embed) = (&mut self.lab, self.shell.embed.as_ref());
            self.teaching.poll_arrivals(&mut Stage { lab, embed });
            self.settle();
        }
        let arrivals = self.inbox.poll(ctx, held);
        // A zip's meshes come with its robot: taken first, so the robot finds them.
        for (name, bytes) in self.inbox.take_meshes() {
            self.shapes.add_dropped(name, bytes);
        }
        for (name, bytes) in self.inbox.take_logs() {
            self.import_log(&name, &bytes);
        }
        for (origin, text) in arrivals {
            if cfg!(not(target_arch = "wasm32"))
                && files::Holds::of(&origin, text.as_deref().unwrap_or("")) == files::Holds::Robot
            {
                self.shapes.add_root(std::path::Path::new(&origin));
            }
            match text {
                Ok(text) => self.import_file(&origin, &text),
                Err(reason) => self.lab.report(AppError::Read { origin, reason }),
            }
        }
    }

    /// The views phase by phase, each phase's actions applied before the next is drawn; then
    /// the workbench's windows, and what the frame hands on (pictures, clips, the page).
    fn frame_ui(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        self.shell.start_frame(&ctx);
        for phase in Phase::ALL {
            let actions = self.phase_ui(phase, ui);
            self.apply_all(&ctx, actions);
        }
        let actions = self.windows_ui(&ctx);
        self.apply_all(&ctx, actions);
        let heard = &self.shell.sound.settings;
        let error = heard
            .on
            .then(|| io::sound::heard_error(&self.lab.session, heard, self.lab.scrub))
            .flatten();
        self.shell.sound.play(error);
        self.end_of_frame(&ctx);
    }

    /// One phase of the views, on what the parts hold now.
    fn phase_ui(&mut self, phase: Phase, ui: &mut egui::Ui) -> Vec<Action> {
        let layout = self.layout();
        let windows = self.workbench.toggles();
        let frame = Frame {
            lab: &self.lab,
            teaching: &self.teaching,
            pictures: &self.pictures,
            shell: &self.shell,
            layout: &layout,
            windows: &windows,
            observer_open: self.workbench.observer.open,
            shapes: &self.shapes,
        };
        let observer = &mut self.workbench.observer;
        (self.views).show(phase, ui, &frame, observer, &mut self.profile)
    }

    /// The workbench's windows, over the whole app (an embedded page has none).
    fn windows_ui(&mut self, ctx: &egui::Context) -> Vec<Action> {
        let layout = self.layout();
        if !(layout.whole_app || layout.narrow) {
            return Vec::new();
        }
        let inputs = EntryInputs {
            session: &self.lab.session,
            scrub: self.lab.scrub,
            shown: layout.shown_views(),
        };
        self.workbench.windows_ui(ctx, self.shell.smooth, &inputs)
    }

    /// What the frame hands on: pictures and clips, where the views drew, the page's link and
    /// status.
    fn end_of_frame(&mut self, ctx: &egui::Context) {
        self.pictures.end_of_frame(ctx, &mut self.lab);
        self.shell.rects = rects::take(ctx);
        let (lab, teaching, law) = (&self.lab, &self.teaching, &self.workbench.law);
        self.shell
            .font
            .cover(ctx, || users_texts(lab, teaching, law));
        let fields = self.view_fields();
        let mut publisher = std::mem::take(&mut self.publisher);
        let (config, time) = (self.lab.config(), self.lab.session.time());
        publisher.publish(&fields, config, time, || self.status_json());
        self.publisher = publisher;
        self.profile.end_frame();
    }
}

/// The texts a user brought that the app draws: the configuration (its name, its scripts),
/// its robot's file, the open lesson, the law being typed.
fn users_texts(lab: &Lab, teaching: &Teaching, law: &workbench::law::LawView) -> Vec<String> {
    let config = lab.config();
    let robot = (config.arm.urdf.as_deref()).and_then(crate::robots::text);
    let lesson =
        (teaching.lesson.as_ref()).and_then(|open| serde_json::to_string(&open.lesson).ok());
    let texts = [serde_json::to_string(config).ok(), robot, lesson];
    (texts.into_iter().flatten())
        .chain([law.draft().to_string()])
        .collect()
}

impl eframe::App for FuzzyArmApp {
    fn logic(&mut self, ctx: &egui::Context, frame: &mut eframe::Frame) {
        self.frame_logic(ctx, frame.info().cpu_usage);
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.frame_ui(ui);
        keys::remember(ui.ctx());
    }

    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        visuals.panel_fill.to_normalized_gamma_f32()
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        storage.set_string(CONFIG_KEY, self.lab.config().to_json());
        storage.set_string(DESIGNS_KEY, self.lab.designs.to_storage());
        storage.set_string(DISPLAY_KEY, self.shell.kept_display().to_json());
        if self.shell.lang_chosen {
            storage.set_string(LANG_KEY, lang::current().code().to_string());
        }
    }
}
