//! Pictures and clips: Save PNG's picture of the window, the views, the arm or a plot, and
//! Record's clip, frame by frame. A clip holds the runs: while it records, [`Pictures::holds`]
//! is the app's one guard on every action but Cancel.

use super::export::{self, Export};
use super::video::{self, Recorder};
use crate::app::action::Action;
use crate::app::error::{AppError, VideoError};
use crate::app::lab::Lab;
use crate::app::layout::{Layout, rects};
use eframe::egui;

#[derive(Default)]
pub struct Pictures {
    pub export: Export,
    pub video: Recorder,
}

impl Pictures {
    pub fn recording(&self) -> bool {
        self.video.recording()
    }

    /// Whether this frame is drawn for a picture or a clip: the plots labelled, no hints.
    pub fn picturing(&self) -> bool {
        self.export.labelling() || self.video.recording()
    }

    /// Whether `action` waits: a recording holds the runs and what would move the views, and
    /// takes only its own Cancel, a job's Cancel and a window closed (the views' own pan and
    /// zoom, which are no actions, still act).
    pub fn holds(&self, action: &Action) -> bool {
        let passes = matches!(
            action,
            Action::CancelRecording
                | Action::Escape
                | Action::CancelJob(_)
                | Action::SetWindow(_, false)
        );
        self.recording() && !passes
    }

    /// Records `clip` from the live time: the runs pause (the caller closes a narrow screen's
    /// sheet so the column's views are not covered).
    pub fn record(
        &mut self,
        clip: video::Clip,
        layout: &Layout,
        lab: &mut Lab,
    ) -> Result<(), AppError> {
        if !(layout.shows_arm_or_plots()) {
            return Err(VideoError::NothingShown.into());
        }
        if self.export.busy() {
            return Err(VideoError::PictureUnderWay.into());
        }
        if lab.session.all_stopped() {
            return Err(VideoError::Stopped(lab.session.time()).into());
        }
        self.video.clip = clip;
        self.video
            .start(clip, &lab.session, &lab.session.config().name)?;
        lab.scrub = None;
        lab.transport.playing = false;
        lab.transport.restarted();
        Ok(())
    }

    /// At the start of a frame: a picture that was encoded is saved; a recording's frame that
    /// arrived is kept (the last saves the clip), and the runs move on to the next frame's time.
    pub fn start_of_frame(&mut self, ctx: &egui::Context, lab: &mut Lab) {
        match self.export.poll(ctx, &lab.session.config().name) {
            Some(Ok(saved)) => lab.say(saved),
            Some(Err(error)) => lab.report(error),
            None => {}
        }
        if self.moved(lab) {
            return;
        }
        let stopped = lab.session.all_stopped().then(|| lab.session.time());
        match self.video.poll(ctx, stopped) {
            Some(video::Progress::Saved(message)) => lab.say(message),
            Some(video::Progress::Failed(error)) => lab.report(error),
            None => {}
        }
        if let Some(step) = self.video.seek() {
            lab.step_to(step);
        }
    }

    /// Whether the runs moved other than by the recording, which then stops and says so.
    fn moved(&mut self, lab: &mut Lab) -> bool {
        let (now, stopped) = (lab.step(), lab.session.all_stopped());
        let Some(video::Progress::Failed(error)) = self.video.check_held(now, stopped) else {
            return false;
        };
        lab.report(error);
        true
    }

    /// At the end of a frame: a picture taken where its target was drawn this frame, and a
    /// settled recording frame's screenshot asked for.
    pub fn end_of_frame(&mut self, ctx: &egui::Context, lab: &mut Lab) {
        if self.export.busy() {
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
                lab.report(error);
            }
        }
        hold_tooltips(ctx, self.video.recording());
        if !self.video.recording() || self.moved(lab) {
            return;
        }
        let region = rects::current(ctx).get("views");
        if let Some(video::Progress::Failed(error)) =
            self.video.end_of_frame(ctx, region, lab.session.time())
        {
            lab.report(error);
        }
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
