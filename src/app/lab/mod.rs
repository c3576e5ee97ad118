//! The lab: the live runs and the preset they are, the pinned designs beside them, the clock,
//! the scrubbed time, and the top bar's message. Every other part acts on the runs through it,
//! and every error is reported here, once.

pub mod designs;
pub mod follow;
pub mod push;
pub mod transport;

use crate::app::action::{Action, DesignAction};
use crate::app::error::{AppError, Notice};
use crate::app::io::{files, page};
use crate::app::lang::tr;
use crate::config::Config;
use crate::render::gesture::PushGesture;
use crate::render::scene::PushArrow;
use crate::session::{Applied, Session};
use crate::sim::BuildError;
use crate::{defaults, presets};
use designs::Designs;
use eframe::egui;
use push::{PointerPush, PushStatus};
use transport::Transport;
use web_time::Instant;

/// Share of the frame interval the simulations may take: when frames are slow (a browser
/// rasterising without a GPU), the simulation still keeps real time and the rest of the
/// interval stays for drawing. Beyond it the real-time factor drops.
pub const STEP_SHARE_OF_FRAME: f64 = 0.4;
/// The share after a frame whose budget ran out, and while running to the end: real time comes
/// first, so runs that need more than STEP_SHARE_OF_FRAME (a scripted law beside the five, in a
/// page without a GPU) take it from the frame rate, only while they need it.
pub const STEP_SHARE_WHEN_BEHIND: f64 = 0.6;
/// The simulations' wall-time budget per frame lies within these, s.
pub const STEP_BUDGET_SECONDS: std::ops::RangeInclusive<f64> = 0.008..=0.1;
/// The pinned designs' least budget per frame, s.
const DESIGNS_LEAST_BUDGET_SECONDS: f64 = 0.002;

pub struct Lab {
    pub session: Session,
    /// A push the pointer holds on the runs.
    pub push: Option<PointerPush>,
    /// Follow mode: the hand's goal for the tool.
    pub follow: Option<follow::Follower>,
    /// The preset's name while the configuration is exactly it (empty: a custom one).
    pub preset: String,
    /// Pinned designs, simulated beside the live runs.
    pub designs: Designs,
    pub transport: Transport,
    /// The scrubbed time, s (None: the live time).
    pub scrub: Option<f64>,
    pub notice: Option<Notice>,
    /// The last rejected import, listed under the JSON box until the next import.
    pub rejected: Option<AppError>,
}

impl Lab {
    /// The runs on `config` (already validated), playing.
    pub fn new(config: Config, preset: &str) -> Result<Self, BuildError> {
        Ok(Self {
            session: Session::new(config)?,
            preset: preset.to_string(),
            designs: Designs::default(),
            transport: Transport::default(),
            scrub: None,
            notice: None,
            rejected: None,
            push: None,
            follow: None,
        })
    }

    /// The runs on the default preset.
    pub fn with_default_preset() -> Self {
        #[expect(
            clippy::expect_used,
            reason = "the shipped presets are validated by tests/config.rs, and the app tests open this one"
        )]
        let config = presets::load(presets::DEFAULT_PRESET).expect("the default preset is valid");
        #[expect(clippy::expect_used, reason = "as above")]
        Self::new(config, presets::DEFAULT_PRESET).expect("the default preset builds")
    }

    /// The runs on the link's configuration, else the link's preset, else the stored one, else
    /// the default preset; with what could not be restored.
    pub fn restored(fragment: &page::Fragment, stored: Option<String>) -> (Self, Option<AppError>) {
        let mut problem = None;
        let from_url = fragment
            .config
            .as_deref()
            .and_then(|text| match Config::from_json(text) {
                Ok(config) => Some(config),
                Err(error) => {
                    problem = Some(AppError::Restore {
                        origin: crate::app::error::URL_ORIGIN.into(),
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
                Self::new(config, &preset)
            });
        match restored {
            Some(Ok(lab)) => (lab, problem),
            Some(Err(error)) => (Self::with_default_preset(), Some(error.into())),
            None => (Self::with_default_preset(), problem),
        }
    }

    pub fn config(&self) -> &Config {
        self.session.config()
    }

    /// Shows `error` in the top bar (an embedded page's bar too; its words are
    /// [`AppError::message`], the log's its English `Display`): every error goes through here,
    /// once.
    pub fn report(&mut self, error: impl Into<AppError>) {
        let error = error.into();
        log::warn!("{error}");
        self.notice = Some(Notice::Error(error));
    }

    /// Says `text` in the top bar.
    pub fn say(&mut self, text: impl Into<String>) {
        self.notice = Some(Notice::Info(text.into()));
    }

    /// Carries out one of the lab's actions (the root routes only these here): the transport,
    /// the configuration, the designs, the scrubbed time and the top bar's message.
    pub fn apply(&mut self, ctx: &egui::Context, action: Action) -> Result<(), AppError> {
        match action {
            Action::TogglePlay => self.transport.playing = !self.transport.playing,
            Action::SetPlaying(playing) => self.transport.playing = playing,
            Action::Step => {
                self.transport.playing = false;
                self.step_control_period();
            }
            Action::Reset => self.reset(),
            Action::SetSpeed(speed) => self.transport.speed = speed,
            Action::Faster => self.transport.faster(),
            Action::Slower => self.transport.slower(),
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
            Action::LoadConfig { origin, text } => self.load_json(&origin, &text)?,
            Action::ExportConfig => save_config(&self.config().name, self.config())?,
            Action::ExportCsv => self.export_csv()?,
            Action::Design(action) => self.apply_to_designs(ctx, action)?,
            Action::Scrub(t) => {
                if t.is_some() && t != self.scrub {
                    self.transport.playing = false;
                }
                self.scrub = t;
            }
            Action::Fork(t) => self.fork_at(t)?,
            Action::Dismiss => self.notice = None,
            Action::Push(gesture) => self.push(gesture),
            Action::Follow(action) => self.follow(action)?,
            Action::Fail(error) => return Err(error),
            _ => {}
        }
        Ok(())
    }

    /// Applies a configuration to the running simulations: live, or a restart that says why.
    /// On error nothing changes.
    pub fn configure(&mut self, config: Config) -> Result<(), AppError> {
        if let Applied::Restarted(reasons) = self.session.apply(config)? {
            let reasons = crate::app::error::restart_reasons(&reasons);
            self.say(tr!("lab-restarted", reasons = reasons));
            self.transport.forget_debt();
        }
        Ok(())
    }

    /// Replaces the configuration by a JSON text and says so; a text that does not parse or
    /// validate changes nothing, and its problems stay listed under the JSON box.
    pub fn load_json(&mut self, origin: &str, text: &str) -> Result<(), AppError> {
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
                let origin = crate::app::error::origin_text(origin);
                self.say(tr!("lab-imported", origin = origin));
                self.rejected = None;
            }
            Err(error @ AppError::Rejected { .. }) => self.rejected = Some(error.clone()),
            Err(_) => {}
        }
        outcome
    }

    /// A robot (URDF): a new configuration with defaults argued from the arm, its text inline.
    pub fn load_urdf(&mut self, origin: &str, text: &str) -> Result<(), AppError> {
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
        let locked = outcome.inspect_err(|error| {
            if let AppError::Rejected { .. } = error {
                self.rejected = Some(error.clone());
            }
        })?;
        self.rejected = None;
        if locked.is_empty() {
            self.say(tr!("lab-opened-robot", origin = origin));
        } else {
            let joints = locked.keys().cloned().collect::<Vec<_>>().join(", ");
            let said = tr!("lab-opened-robot-locked", origin = origin, joints = joints);
            self.say(said);
        }
        Ok(())
    }

    /// Forks every run at simulated time `t` with the current configuration, and leaves
    /// scrubbing; a refused fork changes nothing and says why.
    pub fn fork_at(&mut self, t: f64) -> Result<(), AppError> {
        let config = self.config().clone();
        self.session.fork_at(t, config)?;
        self.scrub = None;
        self.transport.forget_debt();
        self.say(tr!("lab-forked", time = format!("{t:.3}")));
        Ok(())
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

    /// The runs' step (they move in lockstep).
    pub fn step(&self) -> u64 {
        (self.session.time() / self.config().simulation.dt).round() as u64
    }

    /// The runs, and the designs after them, to integration step `step`, whatever it takes.
    pub fn step_to(&mut self, step: u64) {
        self.session
            .step_for(step.saturating_sub(self.step()), f64::INFINITY);
        if !self.designs.list.is_empty() {
            self.designs.step_to(self.session.time(), f64::INFINITY);
        }
    }

    /// The frame's simulation within a share of the frame `interval` (s) of wall time: the live
    /// runs as the clock says (unless `held`), then the designs in what is left (at least
    /// DESIGNS_LEAST_BUDGET_SECONDS, so they catch up when the live runs take it all). Returns
    /// the time it took, ms.
    pub fn advance(&mut self, real_dt: f64, interval: f64, held: bool) -> f32 {
        let share = if self.transport.wants_more() {
            STEP_SHARE_WHEN_BEHIND
        } else {
            STEP_SHARE_OF_FRAME
        };
        let budget =
            (share * interval).clamp(*STEP_BUDGET_SECONDS.start(), *STEP_BUDGET_SECONDS.end());
        let started = Instant::now();
        if !held {
            self.pull();
            if self.scrub.is_none() {
                self.sample_follow();
            }
            self.transport.advance(&mut self.session, real_dt, budget);
        }
        if !self.designs.list.is_empty() {
            let left = budget - started.elapsed().as_secs_f64();
            self.designs
                .step_to(self.session.time(), left.max(DESIGNS_LEAST_BUDGET_SECONDS));
        }
        self.transport.observe(self.session.time());
        crate::app::profile::ms(started.elapsed())
    }

    /// Carries out what the pointer asks of the arm. A push grabs the live runs (not while
    /// scrubbing); a grab off the arm's moving links does nothing.
    pub fn push(&mut self, gesture: PushGesture) {
        match gesture {
            PushGesture::Grab { arm, segment, at } if self.scrub.is_none() => {
                self.push = PointerPush::grab(&self.session, arm, segment, at);
                self.pull();
            }
            PushGesture::Grab { .. } => {}
            PushGesture::Pull { target } => {
                if let Some(push) = &mut self.push {
                    push.target = target;
                }
            }
            PushGesture::Release => {
                let released = self.push.take().and_then(|p| p.release(&self.session));
                if let Some(config) = released
                    && let Err(error) = self.configure(config)
                {
                    self.report(error);
                }
            }
        }
    }

    /// What a hand does in follow mode.
    fn follow(&mut self, action: crate::app::action::FollowAction) -> Result<(), AppError> {
        use crate::app::action::FollowAction;
        match action {
            FollowAction::Set(true) if self.follow.is_none() => {
                let Some((follower, config)) = follow::Follower::start(self.config()) else {
                    self.say(tr!("lab-follow-no-link"));
                    return Ok(());
                };
                self.configure(config)?;
                self.follow = Some(follower);
                self.say(tr!("lab-follow-on"));
            }
            FollowAction::Set(false) => {
                if let Some(follower) = self.follow.take() {
                    let config = follower.stop(self.config());
                    self.configure(config)?;
                }
            }
            FollowAction::Set(true) => {}
            FollowAction::Drag { offset, released } => {
                if let Some(follower) = &mut self.follow {
                    follower.drag(offset, released);
                }
            }
            FollowAction::Nudge { direction, seconds } => {
                let config = self.session.config().clone();
                if let Some(follower) = &mut self.follow {
                    follower.nudge(&config, direction, seconds);
                }
            }
        }
        Ok(())
    }

    /// The frame's sample of a followed target, recorded into the configuration; follow mode
    /// ends where the configuration follows no target any more (another was loaded).
    fn sample_follow(&mut self) {
        // Another configuration loaded (a link, a lesson, a file): follow mode ends.
        if self
            .follow
            .as_ref()
            .is_some_and(|f| f.written != self.config().path)
        {
            self.follow = None;
        }
        let Some(config) = self.follow.as_mut().and_then(|f| f.sample(&self.session)) else {
            return;
        };
        if let Err(error) = self.configure(config) {
            self.follow = None;
            self.report(error);
        }
    }

    /// The frame's pull of a push the pointer holds, recorded into the configuration.
    fn pull(&mut self) {
        let Some(mut push) = self.push.take() else {
            return;
        };
        if let Some(config) = push.pull(&self.session) {
            self.push = Some(push);
            if let Err(error) = self.configure(config) {
                self.push = None;
                self.report(error);
            }
        }
    }

    /// The push drawn as an arrow, while the pointer holds one.
    pub fn push_arrow(&self) -> Option<PushArrow> {
        self.push.as_ref().map(PointerPush::arrow)
    }

    pub fn push_status(&self) -> Option<PushStatus> {
        self.push.as_ref()?.status(&self.session)
    }

    /// The pinned designs' actions.
    pub fn apply_to_designs(
        &mut self,
        ctx: &egui::Context,
        action: DesignAction,
    ) -> Result<(), AppError> {
        let designs = &mut self.designs;
        match action {
            DesignAction::Pin => designs.pin(designs.next_name(), self.session.config().clone())?,
            DesignAction::PinTuned { start, best, note } => {
                let tuned = |number: usize| tr!("lab-design-tuned", number = number);
                let taken = |k: &usize| designs.list.iter().any(|d| d.name == tuned(*k));
                let number = (1..).find(|k| !taken(k)).unwrap_or(1);
                designs.pin(tr!("lab-design-before-tune", number = number), *start)?;
                designs.pin(tuned(number), (*best).clone())?;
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
                    save_config(&design.name, design.session.config())?;
                }
            }
            DesignAction::CopyLink => {
                ctx.copy_text(page::link_with_designs(
                    self.session.config(),
                    &designs.to_storage(),
                ));
                self.say(tr!("lab-copied-link"));
            }
        }
        Ok(())
    }

    /// Saves the live runs' recorded signals as CSV.
    fn export_csv(&self) -> Result<(), AppError> {
        files::save_text(
            &format!("{}-signals.csv", files::file_stem(&self.config().name)),
            "text/csv",
            self.session.signals_csv(),
        )?;
        Ok(())
    }
}

/// A configuration saved as `NAME.json`.
fn save_config(name: &str, config: &Config) -> Result<(), AppError> {
    files::save_text(
        &format!("{}.json", files::file_stem(name)),
        "application/json",
        config.to_json(),
    )?;
    Ok(())
}
