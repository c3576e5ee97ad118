//! Teaching: the lesson under way and how one opens (asked for, fetched, arrived, a step
//! entered), the student's predictions, the lessons of the menu, writing a lesson, and the
//! course page the app reports to. What a lesson asks of the rest of the app (its sheet open on
//! a phone, the observer's window closed) it leaves in [`Teaching::take_follow`].

pub mod course;
pub mod lesson;
pub mod library;
pub mod predict;
pub mod record;

use crate::app::action::Action;
use crate::app::error::{AppError, LessonOpenError, Notice};
use crate::app::io::page::{self, Fragment};
use crate::app::lab::Lab;
use crate::app::layout::embed::Embed;
use crate::config::Config;
use crate::view::View;
use course::{Course, Outcome, Received};
use lesson::OpenLesson;
use library::{Arrived, LessonSource, Library, Listed, Request};

/// Where a lesson plays: the lab it drives, and the embedded page's views (None: the whole
/// app's).
pub struct Stage<'a> {
    pub lab: &'a mut Lab,
    pub embed: Option<&'a Embed>,
}

/// What entering a lesson's step asks of the views around it.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Follow {
    /// The lesson's sheet opens over a narrow screen's views.
    pub lesson_sheet: bool,
    /// The step shows views without the observer: its window would cover them.
    pub close_observer: bool,
    /// The step brings a law for the student to change: its editor opens.
    pub open_law: bool,
}

#[derive(Default)]
pub struct Teaching {
    pub lesson: Option<OpenLesson>,
    /// The lessons of the menu beyond the shipped ones, and the lessons being fetched.
    pub library: Library,
    /// The last lesson from outside that did not check, listed in the lesson panel.
    pub rejected: Option<LessonOpenError>,
    /// A lesson asked for by its link that is on its way or was refused: its fragment field
    /// (`lesson` or `lesson-url`), value and step stay in the page's link, so a reload asks
    /// again (a teacher fixing the file reloads).
    pub pending_link: Option<(&'static str, String, usize)>,
    /// The course page the app reports to (`#lms-origin=`).
    pub course: Option<Course>,
    follow: Follow,
}

impl Teaching {
    /// What the views are asked since the last call.
    pub fn take_follow(&mut self) -> Follow {
        std::mem::take(&mut self.follow)
    }

    /// Carries out one of the lesson flow's actions (the root routes only these here).
    pub fn apply(&mut self, action: Action, stage: &mut Stage<'_>) -> Result<(), AppError> {
        match action {
            Action::OpenLesson { name, step } => {
                self.request(Request::site(&name, step), stage)?;
            }
            Action::DismissLessonProblems => {
                self.rejected = None;
                self.pending_link = None;
            }
            Action::Predict(choice) => self.predict(choice, stage.lab),
            Action::GoToStep { step, solved } => self.go_to_step(step, solved, stage)?,
            Action::CloseLesson => self.lesson = None,
            _ => {}
        }
        Ok(())
    }

    /// The link's course page, and the lesson it names at its step (opened, or fetched); what
    /// could not be done.
    pub fn from_link(
        &mut self,
        fragment: &Fragment,
        ctx: &eframe::egui::Context,
        stage: &mut Stage<'_>,
    ) -> Vec<AppError> {
        let mut problems = Vec::new();
        if let Some(origin) = &fragment.lms_origin {
            match Course::new(origin, page::page_address(), ctx) {
                Ok(course) => self.course = Some(course),
                Err(why) => problems.push(AppError::Course(why)),
            }
        }
        // The site's lessons join the menu when they arrive.
        self.library.fetch_index();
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
                    let config = fragment.config.clone();
                    let request = Request {
                        name,
                        source,
                        step,
                        config,
                    };
                    self.request(request, stage)
                });
            if let Err(error) = opened {
                problems.push(error);
            }
        }
        problems
    }

    /// Opens what `request` names now if its text is here, else fetches it; once open, the
    /// request's configuration is restored within the step.
    pub fn request(&mut self, request: Request, stage: &mut Stage<'_>) -> Result<(), AppError> {
        let name = request.name.as_str();
        let unknown =
            || LessonOpenError::Load(crate::lesson::LessonError::Unknown { name: name.into() });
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
                    crate::lesson::check_name(name).map_err(|_| unknown())?;
                    self.pending_link = Some(("lesson", name.to_string(), request.step));
                    self.library.fetch_lesson(&library::site_url(name), request);
                    return Ok(());
                }
                Some(Listed::Loading) | None => Err(unknown())?,
            },
            LessonSource::Url(url) | LessonSource::File(url) => {
                let url = url.clone();
                self.pending_link = Some(("lesson-url", url.clone(), request.step));
                self.library.fetch_lesson(&url, request);
                return Ok(());
            }
        };
        self.enter_requested(opened, request.config.as_deref(), stage)
    }

    /// A lesson's text from a file: opened at its first step if it checks.
    pub fn open_text(
        &mut self,
        origin: &str,
        text: &str,
        stage: &mut Stage<'_>,
    ) -> Result<(), AppError> {
        let source = LessonSource::File(origin.to_string());
        let name = crate::lesson::name_of(origin);
        let (open, config) = OpenLesson::from_text(&name, source, text, 0)
            .map_err(|error| self.keep_rejected(error))?;
        self.enter_step(open, config, stage)
    }

    /// The lessons that arrived since the last frame, each opened if it checks (the course page
    /// waiting for one is answered), or its error reported as it arrives.
    pub fn poll_arrivals(&mut self, stage: &mut Stage<'_>) {
        for arrived in self.library.poll() {
            let name = arrived.request.name.clone();
            let opened = self.open_arrived(arrived, stage);
            if let Some(course) = &mut self.course {
                course.lesson_arrived(&name, opened.as_ref().map(|_| ()));
            }
            if let Err(error) = opened {
                stage.lab.report(error);
            }
        }
    }

    /// A fetched lesson, opened if it checks; else its problems are listed.
    fn open_arrived(&mut self, arrived: Arrived, stage: &mut Stage<'_>) -> Result<(), AppError> {
        let Arrived { request, text } = arrived;
        let text = text.map_err(|reason| LessonOpenError::Fetch {
            url: request.source.location(&request.name),
            reason,
        })?;
        let opened =
            OpenLesson::from_text(&request.name, request.source.clone(), &text, request.step)
                .map_err(|error| self.keep_rejected(error))?;
        self.enter_requested(opened, request.config.as_deref(), stage)
    }

    /// Enters a lesson's step, then restores a link's configuration within it.
    fn enter_requested(
        &mut self,
        (open, config): (OpenLesson, Config),
        link_config: Option<&str>,
        stage: &mut Stage<'_>,
    ) -> Result<(), AppError> {
        self.enter_step(open, config, stage)?;
        if let Some(Ok(config)) = link_config.map(Config::from_json)
            && let Err(error) = stage.lab.configure(config)
        {
            stage.lab.report(error);
        }
        Ok(())
    }

    /// A lesson's problems are kept for the lesson panel to list; the error goes on to be
    /// reported.
    fn keep_rejected(&mut self, error: LessonOpenError) -> AppError {
        if let LessonOpenError::Rejected { .. } = &error {
            self.rejected = Some(error.clone());
            self.follow.lesson_sheet = true;
        }
        error.into()
    }

    /// Moves to step `step` of the open lesson (from 0), or reapplies it (reset); with
    /// `solved`, its goal's solution on top. A refused step leaves the lesson where it was.
    fn go_to_step(
        &mut self,
        step: usize,
        solved: bool,
        stage: &mut Stage<'_>,
    ) -> Result<(), AppError> {
        let Some(open) = &self.lesson else {
            return Ok(());
        };
        let (mut entered, config) = open.at(step, solved)?;
        // The same step again (Reset step, Show me): the student's prediction and its
        // reveal stand (both belong to the step's own settings).
        if step == open.step {
            entered.prediction = open.prediction.clone();
        }
        self.enter_step(entered, config, stage)
    }

    /// Enters a lesson's step: its configuration, the runs restarted from t = 0, playing.
    fn enter_step(
        &mut self,
        mut open: OpenLesson,
        config: Config,
        stage: &mut Stage<'_>,
    ) -> Result<(), AppError> {
        let preset = open.preset(&config);
        // An embedded page without the lesson's panel cannot ask: it plays.
        if stage.embed.is_some_and(|e| !e.shows(View::Lesson)) {
            open.prediction = None;
        }
        let lab = &mut *stage.lab;
        lab.configure(config)
            .map_err(|error| LessonOpenError::Enter {
                name: open.name.clone(),
                step: open.step + 1,
                message: error.to_string(),
            })?;
        lab.preset = preset;
        self.rejected = None;
        self.pending_link = None;
        // On a narrow screen the step's text opens over the views.
        self.follow.lesson_sheet = true;
        // The panel says what changed; "restarted from t = 0" would only repeat it.
        lab.notice = None;
        lab.reset();
        // A step that asks for a prediction waits at t = 0 for the answer.
        lab.transport.playing = !open.awaiting_prediction();
        // The observer's window would cover the plots on a classroom screen: the panel
        // offers to open it, and a step that shows views without it closes it.
        let shown = &open.current().show;
        if stage.embed.is_none() && !shown.is_empty() && !shown.contains(&View::Observer) {
            self.follow.close_observer = true;
        }
        // A step of a lesson that brings a law (this step or an earlier one) opens the editor
        // on the configuration's: the step's template, or the solution "Show me" applied.
        let brings_law = open.lesson.steps[..=open.step]
            .iter()
            .any(|s| s.law.is_some());
        self.follow.open_law =
            stage.embed.is_none() && brings_law && lab.config().control.script.is_some();
        self.lesson = Some(open);
        Ok(())
    }

    /// The student's answer to the step's prediction: the runs start.
    fn predict(&mut self, choice: crate::lesson::Choice, lab: &mut Lab) {
        let prediction = self.lesson.as_mut().and_then(|l| l.prediction.as_mut());
        if let Some(prediction) = prediction.filter(|p| p.waiting()) {
            prediction.chosen = Some(choice);
            lab.transport.playing = true;
            if let Some(Notice::Error(AppError::AwaitingPrediction)) = &lab.notice {
                lab.notice = None;
            }
        }
    }

    /// Whether the open step waits for the student's prediction.
    pub fn awaiting_prediction(&self) -> bool {
        self.lesson
            .as_ref()
            .is_some_and(OpenLesson::awaiting_prediction)
    }

    /// Whether the lesson `name` is the open one.
    pub fn is_open(&self, name: &str) -> bool {
        self.lesson.as_ref().is_some_and(|open| open.name == name)
    }

    /// The course page's commands since the last frame.
    pub fn course_commands(&mut self) -> Vec<Received> {
        self.course
            .as_mut()
            .map(Course::take_commands)
            .unwrap_or_default()
    }

    pub fn answer(&mut self, received: &Received, outcome: Outcome) {
        if let Some(course) = &mut self.course {
            course.answer(received, outcome);
        }
    }

    /// Tells the course page what changed: the frame's step, goal and prediction.
    pub fn tell_course(&mut self, lab: &Lab) {
        if let Some(course) = &mut self.course {
            course.observe(self.lesson.as_ref(), &lab.session);
        }
    }

    /// The fragment's field of the course page, which a reload in its frame keeps reporting
    /// to: `lms-origin=...&`.
    pub fn course_field(&self) -> String {
        self.course.as_ref().map_or_else(String::new, |course| {
            format!("lms-origin={}&", page::uri_component(course.origin()))
        })
    }

    /// The fragment's fields of the lesson, which a reload opens again at its step:
    /// `lesson=NAME&step=K&` (or `lesson-url=`).
    pub fn lesson_fields(&self) -> String {
        // A lesson from a file cannot be fetched again: a reload keeps only the configuration.
        let field = match &self.lesson {
            Some(open) => match &open.source {
                LessonSource::Shipped | LessonSource::Site => {
                    Some(("lesson", open.name.as_str(), open.step))
                }
                LessonSource::Url(url) => Some(("lesson-url", url.as_str(), open.step)),
                LessonSource::File(_) => None,
            },
            None => self
                .pending_link
                .as_ref()
                .map(|(key, value, step)| (*key, value.as_str(), *step)),
        };
        field.map_or_else(String::new, |(key, value, step)| {
            format!("{key}={}&step={}&", page::uri_component(value), step + 1)
        })
    }
}
