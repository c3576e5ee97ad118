//! The app's state as data: one serde struct, serialised once, for the page's `data-status`,
//! the browser test and the kittests. The course page's `get-state` answer is
//! [`CourseState`], with the fields `docs/course.md` documents.

use crate::app::error::{LessonOpenError, Notice};
use crate::app::io::export::ExportStatus;
use crate::app::io::video::VideoStatus;
use crate::app::lab::Lab;
use crate::app::layout::rects::Rects;
use crate::app::layout::shell::Shell;
use crate::app::layout::{Layout, Sheet};
use crate::app::profile::ProfileSummary;
use crate::app::teaching::Teaching;
use crate::app::teaching::lesson::LessonStatus;
use crate::app::teaching::library::LibraryStatus;
use crate::app::workbench::Workbench;
use crate::app::workbench::law::LawStatus;
use crate::app::workbench::robustness::RobustStatus;
use crate::app::workbench::sweep::SweepStatus;
use crate::app::workbench::tune::TuneStatus;
use crate::config::Config;
use crate::render::arm_view::ArmView;
use crate::session::Session;
use crate::sim::{JointSignal, Signal};
use serde::Serialize;

/// What the page publishes, every field a test reads: each part's own group, flattened into one
/// object.
#[derive(Serialize)]
pub struct Status<'a> {
    #[serde(flatten)]
    pub clock: ClockStatus,
    #[serde(flatten)]
    pub gains: GainStatus<'a>,
    pub runs: Vec<RunStatus>,
    pub notice: Option<String>,
    #[serde(flatten)]
    pub frame: FrameStatus,
    #[serde(flatten)]
    pub page: PageStatus<'a>,
    #[serde(flatten)]
    pub teaching: TeachingStatus<'a>,
    #[serde(flatten)]
    pub pictures: PicturesStatus<'a>,
    pub arm_view: ArmViewStatus,
    #[serde(flatten)]
    pub workbench: WorkbenchStatus<'a>,
    pub designs: Vec<DesignStatus<'a>>,
}

/// The clock: the time, the transport, the scrubbed time.
#[derive(Serialize)]
pub struct ClockStatus {
    pub t: f64,
    pub playing: bool,
    pub speed: f64,
    pub real_time_factor: f64,
    pub scrub: Option<f64>,
}

/// The preset, the main gains and the friction at a glance, and the joints.
#[derive(Serialize)]
pub struct GainStatus<'a> {
    pub preset: &'a str,
    pub c: f64,
    pub beta: f64,
    pub coulomb: f64,
    pub smc_k: f64,
    pub dof: usize,
    /// Joints with their own friction in the plant (a log's, used as the plant).
    pub friction_joints: usize,
}

/// Where a frame goes.
#[derive(Serialize)]
pub struct FrameStatus {
    pub frame_ms: f32,
    pub profile: ProfileSummary,
}

/// The page: where the views drew, the plots shown, the layout.
#[derive(Serialize)]
pub struct PageStatus<'a> {
    pub rects: &'a Rects,
    pub plots: Vec<PlotStatus<'a>>,
    pub shown_plots: Vec<&'static str>,
    pub narrow: bool,
    pub sheet: Option<&'static str>,
    pub embed: Option<String>,
    /// The language of the words (`zh-CN`), and the state of the font Chinese needs.
    pub lang: &'static str,
    pub font: crate::app::lang::font::FontState,
    /// The common cut's, which a text with a CJK character the fonts lack brings.
    pub font_common: crate::app::lang::font::FontState,
    pub sound: SoundStatus<'a>,
}

/// The tracking error as a note: switched on, sounding, or why not.
#[derive(Serialize)]
pub struct SoundStatus<'a> {
    pub on: bool,
    pub playing: bool,
    pub refused: Option<&'a str>,
}

/// The lesson under way, the menu's lessons, a rejected lesson's problems.
#[derive(Serialize)]
pub struct TeachingStatus<'a> {
    pub lesson: Option<LessonStatus<'a>>,
    pub lessons: LibraryStatus<'a>,
    pub lesson_problems: Option<LessonProblems>,
}

/// Save PNG and Record.
#[derive(Serialize)]
pub struct PicturesStatus<'a> {
    pub export: ExportStatus<'a>,
    pub video: VideoStatus<'a>,
}

/// The workbench's jobs (null where none ran).
#[derive(Serialize)]
pub struct WorkbenchStatus<'a> {
    pub sweep: Option<SweepStatus<'a>>,
    pub robustness: Option<RobustStatus<'a>>,
    pub tune: Option<TuneStatus<'a>>,
    pub law: LawStatus<'a>,
    /// The recorded log's fit (null until a log is open and fitted).
    pub log: Option<&'a crate::log::FrictionFit>,
}

impl ClockStatus {
    pub fn of(lab: &Lab) -> Self {
        Self {
            t: lab.session.time(),
            playing: lab.transport.playing,
            speed: lab.transport.speed,
            real_time_factor: lab.transport.real_time_factor,
            scrub: lab.scrub,
        }
    }
}

impl<'a> GainStatus<'a> {
    pub fn of(lab: &'a Lab) -> Self {
        let config = lab.config();
        Self {
            preset: &lab.preset,
            c: config.control.c,
            beta: config.control.observer.beta,
            coulomb: config.plant.friction.coulomb,
            smc_k: config.control.smc.k,
            dof: config.dof(),
            friction_joints: config.plant.friction.joints.len(),
        }
    }
}

impl<'a> PageStatus<'a> {
    pub fn of(shell: &'a Shell, layout: &Layout) -> Self {
        let plots = (shell.rects.under("plot:"))
            .map(|(name, rect)| PlotStatus {
                name,
                title: crate::plots::plot(name).map(|plot| plot.label),
                rect: [rect.min.x, rect.min.y, rect.width(), rect.height()],
            })
            .collect();
        Self {
            rects: &shell.rects,
            plots,
            shown_plots: layout.plots.iter().map(|p| p.name).collect(),
            narrow: layout.narrow,
            sheet: shell.sheet.filter(|_| layout.narrow).map(Sheet::label),
            embed: shell.embed.as_ref().map(ToString::to_string),
            lang: crate::app::lang::current().code(),
            font: shell.font.state(),
            font_common: shell.font.common_state(),
            sound: SoundStatus {
                on: shell.sound.settings.on,
                playing: shell.sound.playing(),
                refused: shell.sound.refused(),
            },
        }
    }
}

impl<'a> TeachingStatus<'a> {
    pub fn of(teaching: &'a Teaching, session: &Session) -> Self {
        Self {
            lesson: teaching.lesson.as_ref().map(|open| open.status(session)),
            lessons: teaching.library.status(),
            lesson_problems: teaching.rejected.as_ref().map(LessonProblems::of),
        }
    }
}

impl<'a> WorkbenchStatus<'a> {
    pub fn of(workbench: &'a Workbench, config: &Config) -> Self {
        Self {
            sweep: workbench.sweep.status(),
            robustness: workbench.robustness.status(),
            tune: workbench.tune.status(),
            law: workbench.law.status(config),
            log: workbench.log.fitted(),
        }
    }
}

impl<'a> DesignStatus<'a> {
    pub fn all(lab: &'a Lab) -> Vec<Self> {
        (lab.designs.list.iter())
            .map(|d| DesignStatus {
                name: &d.name,
                visible: d.visible,
                t: d.session.time(),
            })
            .collect()
    }
}

impl ArmViewStatus {
    pub fn of(
        arm: &ArmView,
        spatial: bool,
        push: Option<crate::app::lab::push::PushStatus>,
        (shape, follow_goal): (
            Option<crate::app::io::shapes::ShapeStatus>,
            Option<[f64; 3]>,
        ),
    ) -> Self {
        Self {
            push,
            shape,
            follow_goal,
            follow_samples: None,
            zoom: arm.zoom,
            centre: arm.centre,
            spatial,
            orbit: OrbitStatus {
                yaw: arm.orbit.yaw,
                pitch: arm.orbit.pitch,
                target: arm.orbit.target,
                zoom: arm.orbit.zoom,
            },
        }
    }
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
    /// A push the pointer holds.
    pub push: Option<crate::app::lab::push::PushStatus>,
    /// The robot's own shape, where the arm has visuals.
    pub shape: Option<crate::app::io::shapes::ShapeStatus>,
    /// In follow mode, where the hand puts the target (world frame, m).
    pub follow_goal: Option<[f64; 3]>,
    /// A followed target's samples in the configuration.
    pub follow_samples: Option<usize>,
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
    pub lesson: Option<LessonStatus<'a>>,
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
