//! The app from outside its frame: what the tests, the benches and `fuzzyarm video` read and
//! set, the files that arrive, the page's link fields and its status. Each entry point goes to
//! the part that owns the state.

use super::status::{
    ArmViewStatus, ClockStatus, CourseState, DesignStatus, FrameStatus, GainStatus, PageStatus,
    PicturesStatus, Status, TeachingStatus, WorkbenchStatus,
};
use super::*;
use crate::session::Session;
use layout::embed::Embed;

impl FuzzyArmApp {
    /// Shows only `embed`'s views under a minimal bar, or the whole app (None).
    pub fn set_embed(&mut self, embed: Option<Embed>) {
        self.shell.embed = embed;
    }

    pub fn embed(&self) -> Option<&Embed> {
        self.shell.embed.as_ref()
    }

    pub fn session(&self) -> &Session {
        &self.lab.session
    }

    pub fn config(&self) -> &Config {
        self.lab.config()
    }

    pub fn notice(&self) -> Option<&Notice> {
        self.lab.notice.as_ref()
    }

    pub fn preset(&self) -> &str {
        &self.lab.preset
    }

    pub fn designs(&self) -> &lab::designs::Designs {
        &self.lab.designs
    }

    pub fn designs_mut(&mut self) -> &mut lab::designs::Designs {
        &mut self.lab.designs
    }

    /// The course page the app reports to, for a test to play it (natively there is none
    /// unless set).
    pub fn course_mut(&mut self) -> &mut Option<teaching::course::Course> {
        &mut self.teaching.course
    }

    pub fn lesson(&self) -> Option<&teaching::lesson::OpenLesson> {
        self.teaching.lesson.as_ref()
    }

    /// The last lesson from outside that did not check.
    pub fn rejected_lesson(&self) -> Option<&error::LessonOpenError> {
        self.teaching.rejected.as_ref()
    }

    pub fn views(&self) -> &Views {
        &self.views
    }

    pub fn views_mut(&mut self) -> &mut Views {
        &mut self.views
    }

    pub fn workbench(&self) -> &Workbench {
        &self.workbench
    }

    pub fn workbench_mut(&mut self) -> &mut Workbench {
        &mut self.workbench
    }

    pub fn export(&self) -> &export::Export {
        &self.pictures.export
    }

    pub fn export_mut(&mut self) -> &mut export::Export {
        &mut self.pictures.export
    }

    pub fn video(&self) -> &video::Recorder {
        &self.pictures.video
    }

    pub fn video_mut(&mut self) -> &mut video::Recorder {
        &mut self.pictures.video
    }

    pub fn profile(&self) -> &FrameProfile {
        &self.profile
    }

    /// Where the views drew last frame, by name.
    pub fn rects(&self) -> &rects::Rects {
        &self.shell.rects
    }

    pub fn playing(&self) -> bool {
        self.lab.transport.playing
    }

    pub fn set_playing(&mut self, playing: bool) {
        self.lab.transport.playing = playing;
    }

    pub fn speed(&self) -> f64 {
        self.lab.transport.speed
    }

    pub fn set_speed(&mut self, speed: f64) {
        self.lab.transport.speed = speed;
    }

    pub fn smooth(&self) -> bool {
        self.shell.smooth
    }

    pub fn set_smooth(&mut self, smooth: bool) {
        self.shell.smooth = smooth;
    }

    /// The scrubbed time (None: the live time).
    pub fn scrub(&self) -> Option<f64> {
        self.lab.scrub
    }

    pub fn set_scrub(&mut self, scrub: Option<f64>) {
        self.lab.scrub = scrub;
    }

    /// The sheet open over a narrow screen's views.
    pub fn sheet(&self) -> Option<Sheet> {
        self.shell.sheet
    }

    /// Applies a configuration to the running simulations: live, or a restart that says why.
    /// On error nothing changes and the error is shown.
    pub fn apply_config(&mut self, config: Config) {
        if let Err(error) = self.lab.configure(config) {
            self.lab.report(error);
        }
    }

    /// Back to t = 0, live.
    pub fn reset(&mut self) {
        self.lab.reset();
    }

    /// One control period forward (paused stepping).
    pub fn step_control_period(&mut self) {
        self.lab.step_control_period();
    }

    /// Exactly `steps` integration steps, whatever the time they take (tests, scripted runs).
    pub fn step_exact(&mut self, steps: u64) {
        self.lab.session.step_for(steps, f64::INFINITY);
    }

    /// Plots the whole kept history instead of a scrolling window.
    pub fn show_full_history(&mut self) {
        self.views.plots.window = views::plots::PlotWindow::FullHistory;
    }

    /// Records `clip` from the live time, as Record does.
    pub fn record(&mut self, clip: video::Clip) -> Result<(), AppError> {
        let layout = self.layout();
        self.pictures.record(clip, &layout, &mut self.lab)?;
        self.shell.sheet = None;
        Ok(())
    }

    /// One frame without a window (`fuzzyarm video`): what eframe calls, in its order.
    pub fn offscreen_frame(&mut self, ui: &mut egui::Ui) {
        self.frame_logic(ui.ctx(), None);
        self.frame_ui(ui);
    }

    /// Opens a lesson of the menu by name at step `step` (from 0): a shipped one, or one the
    /// site lists (in the page, a name the menu does not know yet is fetched from the site's
    /// folder and opens when it arrives). On error nothing changes.
    pub fn open_lesson(&mut self, name: &str, step: usize) -> Result<(), AppError> {
        self.request_lesson(library::Request::site(name, step))
    }

    /// Opens the lesson at `url` (relative to the page; natively, a file's path) at step
    /// `step` (from 0), as `#lesson-url=` does: it opens when its text arrives.
    pub fn open_lesson_url(&mut self, url: &str, step: usize) -> Result<(), AppError> {
        self.request_lesson(library::Request::at_url(url, step))
    }

    /// A lesson asked for from outside the frame, and what it asks of the views around it.
    fn request_lesson(&mut self, request: library::Request) -> Result<(), AppError> {
        let (lab, embed) = (&mut self.lab, self.shell.embed.as_ref());
        let opened = self.teaching.request(request, &mut Stage { lab, embed });
        self.settle();
        opened
    }

    /// A picked or dropped file: a lesson, a configuration (JSON), or a robot (URDF: a new
    /// configuration with defaults argued from the arm, its text inline). Invalid text changes
    /// nothing; its problems are shown in the top bar and listed under the JSON box (or in the
    /// lesson panel).
    pub fn import_file(&mut self, origin: &str, text: &str) {
        let (lab, embed) = (&mut self.lab, self.shell.embed.as_ref());
        let imported = match files::Holds::of(origin, text) {
            files::Holds::Lesson => {
                self.teaching
                    .open_text(origin, text, &mut Stage { lab, embed })
            }
            files::Holds::Robot => self.lab.load_urdf(origin, text),
            files::Holds::Log => {
                self.import_log(origin, text.as_bytes());
                Ok(())
            }
            files::Holds::Configuration => self.lab.load_json(origin, text),
        };
        if let Err(error) = imported {
            self.lab.report(error);
        }
        self.settle();
    }

    /// A recorded log's bytes (a text format or MCAP): read against the live arm, in its
    /// window.
    pub fn import_log(&mut self, origin: &str, bytes: &[u8]) {
        self.workbench.log.load(origin, bytes, self.lab.config());
        let open = Action::SetWindow(Window::Log, true);
        if let Err(error) = self.workbench.apply(open, self.lab.config()) {
            self.lab.report(error);
        }
    }

    /// The fragment's fields besides the configuration, which keep the page as it is on
    /// reload: `lms-origin=...&`, `embed=...&` and `lesson=NAME&step=K&`.
    pub fn view_fields(&self) -> String {
        let course = self.teaching.course_field();
        let embed = self.shell.embed_field();
        let lesson = self.teaching.lesson_fields();
        let lang = self.shell.lang_field();
        format!("{course}{embed}{lang}{lesson}")
    }

    /// What the course page's `get-state` answers.
    pub(super) fn course_state(&self) -> serde_json::Value {
        let state = CourseState {
            t: self.lab.session.time(),
            playing: self.lab.transport.playing,
            lesson: (self.teaching.lesson.as_ref()).map(|open| open.status(&self.lab.session)),
            config: self.lab.config(),
        };
        serde_json::to_value(state).unwrap_or_default()
    }

    /// The state a test needs, as the page publishes it: each part's own group (the clock, the
    /// gains, the runs, the frame, the page, the lesson, the pictures, the arm view, the
    /// workbench, the designs).
    pub fn status(&self) -> Status<'_> {
        let (lab, layout) = (&self.lab, self.layout());
        Status {
            clock: ClockStatus::of(lab),
            gains: GainStatus::of(lab),
            runs: status::runs(&lab.session),
            notice: lab.notice.as_ref().map(status::notice_text),
            frame: FrameStatus {
                frame_ms: self.profile.app.median(),
                profile: self.profile.summary(),
            },
            page: PageStatus::of(&self.shell, &layout),
            teaching: TeachingStatus::of(&self.teaching, &lab.session),
            pictures: PicturesStatus {
                export: self.pictures.export.status(),
                video: self.pictures.video.status(),
            },
            arm_view: ArmViewStatus {
                follow_samples: match lab.config().path.as_ref().map(|p| &p.shape) {
                    Some(crate::trajectory::PathShape::Follow { samples, .. }) => {
                        Some(samples.len())
                    }
                    _ => None,
                },
                ..ArmViewStatus::of(
                    &self.views.arm,
                    lab.config().arm.urdf.is_some(),
                    lab.push_status(),
                    (self.shapes.status(), lab.follow.as_ref().map(|f| f.goal)),
                )
            },
            workbench: WorkbenchStatus::of(&self.workbench, lab.config()),
            designs: DesignStatus::all(lab),
        }
    }

    /// [`FuzzyArmApp::status`] serialised: the page's `data-status`.
    pub fn status_json(&self) -> String {
        serde_json::to_string(&self.status()).unwrap_or_default()
    }
}
