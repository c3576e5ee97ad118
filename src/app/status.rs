//! The app's state as data: one serde struct, serialised once, for the page's `data-status`,
//! the browser test and the kittests. The course page's `get-state` answer is
//! [`CourseState`], with the fields `docs/course.md` documents.

use crate::app::error::{LessonOpenError, Notice};
use crate::app::layout::Sheet;
use crate::config::Config;
use crate::session::Session;
use crate::sim::{JointSignal, Signal};
use serde::Serialize;
use serde_json::Value;

/// What the page publishes, every field a test reads.
#[derive(Serialize)]
pub struct Status<'a> {
    pub t: f64,
    pub playing: bool,
    pub speed: f64,
    pub preset: &'a str,
    /// The main gains and the friction, at a glance.
    pub c: f64,
    pub beta: f64,
    pub coulomb: f64,
    pub smc_k: f64,
    pub runs: Vec<RunStatus>,
    pub frame_ms: f32,
    pub profile: crate::app::profile::ProfileSummary,
    pub real_time_factor: f64,
    /// Where the views drew, by name.
    pub rects: Value,
    pub plots: Vec<PlotStatus<'a>>,
    pub shown_plots: Vec<&'static str>,
    pub scrub: Option<f64>,
    pub notice: Option<String>,
    pub narrow: bool,
    pub sheet: Option<&'static str>,
    pub embed: Option<String>,
    pub lesson: Option<Value>,
    pub lessons: Value,
    pub lesson_problems: Option<LessonProblems>,
    pub export: Value,
    pub video: Value,
    pub arm_view: ArmViewStatus,
    pub dof: usize,
    pub sweep: Value,
    pub robustness: Value,
    pub tune: Value,
    pub designs: Vec<DesignStatus<'a>>,
}

/// One live run.
#[derive(Serialize)]
pub struct RunStatus {
    pub controller: &'static str,
    pub t: f64,
    pub max_abs_e: Vec<f64>,
    /// The first joint's latest tracking error.
    pub last_e: Option<f64>,
    /// When and why it diverged.
    pub diverged: Option<String>,
    pub l2_bound: Option<L2Status>,
}

/// The L2-gain bound's account (Eq. 12's claim) so far.
#[derive(Serialize)]
pub struct L2Status {
    pub sliding_energy: f64,
    pub bound: f64,
    pub held: bool,
}

/// A plot drawn: its name, title and rectangle `[x, y, width, height]` in points.
#[derive(Serialize)]
pub struct PlotStatus<'a> {
    pub name: &'a str,
    pub title: Option<&'static str>,
    pub rect: [f32; 4],
}

/// A lesson from outside that did not check.
#[derive(Serialize)]
pub struct LessonProblems {
    pub message: String,
    pub errors: Vec<FieldProblem>,
}

#[derive(Serialize)]
pub struct FieldProblem {
    pub path: String,
    pub message: String,
}

/// The arm view's camera: the planar view's zoom and centre, the 3-D view's orbit.
#[derive(Serialize)]
pub struct ArmViewStatus {
    pub zoom: f64,
    pub centre: [f64; 2],
    pub spatial: bool,
    pub orbit: OrbitStatus,
}

#[derive(Serialize)]
pub struct OrbitStatus {
    pub yaw: f64,
    pub pitch: f64,
    pub target: [f64; 3],
    pub zoom: f64,
}

/// A pinned design.
#[derive(Serialize)]
pub struct DesignStatus<'a> {
    pub name: &'a str,
    pub visible: bool,
    pub t: f64,
}

/// The course page's `get-state` answer.
#[derive(Serialize)]
pub struct CourseState<'a> {
    pub t: f64,
    pub playing: bool,
    pub lesson: Option<Value>,
    pub config: &'a Config,
}

impl RunStatus {
    pub fn of(run: &crate::session::Run) -> Self {
        let metrics = run.simulation.metrics();
        let first_error = Signal::Joint(JointSignal::Error, 0);
        Self {
            controller: run.kind.name(),
            t: run.simulation.time(),
            max_abs_e: metrics.max_abs_e.clone(),
            last_e: run.simulation.recorder().last(first_error),
            diverged: run.diverged().map(ToString::to_string),
            l2_bound: metrics.l2_bound.map(|b| L2Status {
                sliding_energy: b.sliding_energy,
                bound: b.bound,
                held: b.held,
            }),
        }
    }
}

impl LessonProblems {
    pub fn of(rejected: &LessonOpenError) -> Self {
        Self {
            message: rejected.to_string(),
            errors: match rejected {
                LessonOpenError::Rejected { errors, .. } => errors
                    .iter()
                    .map(|e| FieldProblem {
                        path: e.path.clone(),
                        message: e.message.clone(),
                    })
                    .collect(),
                _ => Vec::new(),
            },
        }
    }
}

/// The top bar's message as text.
pub fn notice_text(notice: &Notice) -> String {
    match notice {
        Notice::Info(text) => text.clone(),
        Notice::Error(error) => error.to_string(),
    }
}

/// Every run's status.
pub fn runs(session: &Session) -> Vec<RunStatus> {
    session.runs().iter().map(RunStatus::of).collect()
}

/// A sheet's name where one is open.
pub fn sheet_name(sheet: Option<Sheet>) -> Option<&'static str> {
    sheet.map(Sheet::label)
}
