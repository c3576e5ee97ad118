//! Record: a clip of the arm and the plots as an animated GIF, frame-exact. Frame k shows the
//! runs at the integration step nearest t0 + k / fps (exactly that time when the step divides
//! 1 / fps, as in every preset), however long a frame takes to draw: the runs are paused, moved
//! on to each frame's time, drawn labelled as Save PNG draws them, and the screenshot is cut to
//! the views before the next step is taken. The window, the page and `fuzzyarm video` record
//! through this one machine.

use super::clip_gif::ClipGif;
use super::export::{self, PICTURE_WAIT_FRAMES};
use super::files;
use crate::app::error::{AppError, ClipLimit, VideoError};
use crate::app::lang::tr;
use crate::session::Session;
use eframe::egui;
use std::sync::Arc;
use std::sync::mpsc::{Receiver, TryRecvError, channel};
use web_time::Instant;

/// What to record: how long and how often.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clip {
    /// Simulated seconds from the current time.
    pub seconds: f64,
    /// Frames per simulated second.
    pub fps: u32,
}

impl Default for Clip {
    fn default() -> Self {
        Self {
            seconds: 5.0,
            fps: 25,
        }
    }
}

/// The longest clip, s: at 50 frames per second, 3000 frames.
pub const LONGEST_SECONDS: f64 = 60.0;
/// Rates whose frame time GIF keeps exactly (it counts in hundredths of a second).
pub const RATES: [u32; 5] = [5, 10, 20, 25, 50];

impl Clip {
    /// Checks the fields, naming the one that is out of range.
    pub fn check(&self) -> Result<(), VideoError> {
        if !(self.seconds > 0.0 && self.seconds <= LONGEST_SECONDS) {
            return Err(VideoError::Field {
                field: "seconds",
                range: ClipLimit::Seconds(LONGEST_SECONDS),
                got: self.seconds.to_string(),
            });
        }
        if !RATES.contains(&self.fps) {
            return Err(VideoError::Field {
                field: "fps",
                range: ClipLimit::Rates,
                got: self.fps.to_string(),
            });
        }
        if self.seconds * f64::from(self.fps) < 1.0 - 1e-9 {
            return Err(VideoError::Field {
                field: "seconds",
                range: ClipLimit::OneFrame(1.0 / f64::from(self.fps.max(1))),
                got: self.seconds.to_string(),
            });
        }
        Ok(())
    }

    /// The frames a clip holds: seconds x fps.
    pub fn frames(&self) -> usize {
        (self.seconds * f64::from(self.fps)).round() as usize
    }

    /// A frame's time on screen, hundredths of a second.
    fn delay(&self) -> u16 {
        (100 / self.fps.max(1)) as u16
    }
}

/// Record in the page status: the frames taken and to take, and the last clip.
#[derive(serde::Serialize)]
pub struct VideoStatus<'a> {
    pub recording: Option<FramesStatus>,
    pub last: Option<ClipStatus<'a>>,
}

#[derive(serde::Serialize)]
pub struct FramesStatus {
    pub frame: usize,
    pub frames: usize,
}

#[derive(serde::Serialize)]
pub struct ClipStatus<'a> {
    pub file_name: &'a str,
    pub bytes: usize,
    pub frames: usize,
    pub size: [usize; 2],
    pub times: [f64; 2],
    pub wall_seconds: f64,
}

/// A recorded clip.
#[derive(Debug, Clone, PartialEq)]
pub struct Recorded {
    pub file_name: String,
    /// The GIF, when it was not saved (`Recorder::save`).
    pub gif: Vec<u8>,
    /// Its size, bytes.
    pub bytes: usize,
    pub frames: usize,
    /// Pixels.
    pub size: [usize; 2],
    /// The simulated time of the first and the last frame, s.
    pub times: [f64; 2],
    /// Wall time the recording took, s.
    pub wall_seconds: f64,
}

enum Stage {
    /// The runs are to be moved on to the next frame's time at the start of this frame.
    Seek,
    /// Drawn at the frame's time; counted down at the end of each frame, and the frame that
    /// finds 0 asks for the screenshot (the plots' axes settle over a frame, as for Save PNG).
    Settle(u8),
    /// The screenshot is on its way (its own channel, so no other request's picture is
    /// taken for it); the region to keep, points; how long it has been waited for.
    Taken {
        region: egui::Rect,
        picture: Receiver<Arc<egui::ColorImage>>,
        /// Frames polled since it was asked for (frames, not seconds: a hidden page draws
        /// none, and its picture comes when it is shown again).
        waited: u32,
    },
}

struct Active {
    clip: Clip,
    /// The step of frame 0.
    start_step: u64,
    /// The integration step, s.
    dt: f64,
    /// The next frame to take.
    frame: usize,
    /// The step the runs were moved to for the frame being taken (the start's before any).
    step: u64,
    /// Screenshots asked for again after one was dropped or never came.
    retries: u32,
    stage: Stage,
    gif: ClipGif,
    stem: String,
    times: [f64; 2],
    started: Instant,
}

pub struct Recorder {
    active: Option<Active>,
    /// The Record menu's choice.
    pub clip: Clip,
    /// Whether a clip is saved (a dialog or a download); otherwise (`fuzzyarm video`, the
    /// tests) its bytes are kept in `last`.
    pub save: bool,
    pub last: Option<Recorded>,
}

impl Default for Recorder {
    fn default() -> Self {
        Self {
            active: None,
            clip: Clip::default(),
            save: true,
            last: None,
        }
    }
}

/// Screenshots asked for again in one clip before it stops (a renderer that cannot read its
/// picture back at all).
const PICTURE_RETRIES: u32 = 5;

/// What a frame of the recording did, for the app to say.
#[derive(Debug, Clone, PartialEq)]
pub enum Progress {
    Saved(String),
    Failed(AppError),
}

impl Recorder {
    /// Starts a clip from the session's current step, named after `stem`.
    pub fn start(&mut self, clip: Clip, session: &Session, stem: &str) -> Result<(), VideoError> {
        clip.check()?;
        let dt = session.config().simulation.dt;
        let start_step = (session.time() / dt).round() as u64;
        self.active = Some(Active {
            clip,
            start_step,
            dt,
            frame: 0,
            step: start_step,
            retries: 0,
            stage: Stage::Seek,
            gif: ClipGif::new(clip.delay()),
            stem: stem.to_string(),
            times: [session.time(), session.time()],
            started: Instant::now(),
        });
        Ok(())
    }

    pub fn cancel(&mut self) -> bool {
        self.active.take().is_some()
    }

    pub fn recording(&self) -> bool {
        self.active.is_some()
    }

    /// Frames taken and to take.
    pub fn progress(&self) -> Option<(usize, usize)> {
        self.active.as_ref().map(|a| (a.frame, a.clip.frames()))
    }

    /// The step the runs must be at: the one the recording last moved them to.
    pub fn held_step(&self) -> Option<u64> {
        self.active.as_ref().map(|a| a.step)
    }

    /// Stops a clip whose runs moved (`now`, their step) other than by the recording: every
    /// frame of a clip shows one set of runs at its own time. Says so; None: they did not.
    pub fn check_held(&mut self, now: u64, stopped: bool) -> Option<Progress> {
        let held = self.held_step()?;
        if now == held || stopped {
            return None;
        }
        self.stop(VideoError::Moved)
    }

    /// Ends the clip unsaved, saying why.
    fn stop(&mut self, error: impl Into<AppError>) -> Option<Progress> {
        self.active = None;
        Some(Progress::Failed(error.into()))
    }

    /// At the start of a frame: the step the runs are to be moved to before this frame is
    /// drawn (None: they stay where they are).
    pub fn seek(&mut self) -> Option<u64> {
        let active = self.active.as_mut()?;
        if !matches!(active.stage, Stage::Seek) {
            return None;
        }
        // The first frame also waits for the plots' labels, drawn from then on.
        let first = u8::from(active.frame == 0);
        active.stage = Stage::Settle(SETTLING_FRAMES + first);
        let steps_per_frame = 1.0 / (f64::from(active.clip.fps) * active.dt);
        active.step = active.start_step + (active.frame as f64 * steps_per_frame).round() as u64;
        Some(active.step)
    }

    /// At the end of a frame: asks for the screenshot of a settled frame; `region` is where the
    /// views were drawn this frame (None: none is shown, and the recording stops).
    pub fn end_of_frame(
        &mut self,
        ctx: &egui::Context,
        region: Option<egui::Rect>,
        time: f64,
    ) -> Option<Progress> {
        let active = self.active.as_mut()?;
        match active.stage {
            Stage::Settle(frames) if frames > 0 => {
                active.stage = Stage::Settle(frames - 1);
                ctx.request_repaint();
            }
            Stage::Settle(_) => {
                let Some(region) = region else {
                    return self.stop(VideoError::NothingShown);
                };
                if active.frame == 0 {
                    active.times[0] = time;
                }
                active.times[1] = time;
                let (sender, picture) = channel();
                ctx.send_viewport_cmd(egui::ViewportCommand::Screenshot(
                    egui::ScreenshotCallback::new(move |image| {
                        // A cancelled recording dropped the receiver: nothing waits.
                        let _ = sender.send(image);
                    }),
                ));
                active.stage = Stage::Taken {
                    region,
                    picture,
                    waited: 0,
                };
                ctx.request_repaint();
            }
            Stage::Seek | Stage::Taken { .. } => ctx.request_repaint(),
        }
        None
    }

    /// At the start of a frame: a screenshot that arrived becomes the clip's next frame; the
    /// last one saves the clip. `stopped` says when the runs all diverged: the clip ends at
    /// the last frame they reached.
    pub fn poll(&mut self, ctx: &egui::Context, stopped: Option<f64>) -> Option<Progress> {
        let active = self.active.as_mut()?;
        let Stage::Taken {
            region,
            picture,
            waited,
        } = &mut active.stage
        else {
            return None;
        };
        let region = *region;
        *waited += 1;
        let image = match picture.try_recv() {
            Ok(image) => image,
            Err(TryRecvError::Empty) if *waited < PICTURE_WAIT_FRAMES => return None,
            // The renderer dropped the request (a surface it could not read, a minimised
            // window), or never answered: the runs have not moved, so it is asked for again.
            Err(_) if active.retries < PICTURE_RETRIES => {
                active.retries += 1;
                active.stage = Stage::Settle(0);
                ctx.request_repaint();
                return None;
            }
            Err(_) => {
                let frame = active.frame;
                return self.stop(VideoError::NoPicture(frame));
            }
        };
        let pixels_per_point = ctx.pixels_per_point();
        let Some(picture) = export::crop(&image, region, pixels_per_point) else {
            return self.stop(VideoError::NothingShown);
        };
        if let Err(error) = active.gif.add(&picture) {
            return self.stop(error);
        }
        active.frame += 1;
        active.stage = Stage::Seek;
        ctx.request_repaint();
        if active.frame < active.clip.frames() && stopped.is_none() {
            return None;
        }
        let active = self.active.take()?;
        Some(self.finish(active, stopped))
    }

    fn finish(&mut self, active: Active, stopped: Option<f64>) -> Progress {
        let size = active.gif.size();
        let frames = active.gif.frames;
        let gif = match active.gif.finish() {
            Ok(Some(gif)) => gif,
            Ok(None) => return Progress::Failed(VideoError::NothingShown.into()),
            Err(error) => return Progress::Failed(error.into()),
        };
        let file_name = format!("{}-clip.gif", files::file_stem(&active.stem));
        let bytes = gif.len();
        // A saved clip is handed over, not copied (a long one is large in a page's memory).
        let gif = if self.save {
            if let Err(error) = files::save_bytes(&file_name, "image/gif", gif) {
                return Progress::Failed(error.into());
            }
            Vec::new()
        } else {
            gif
        };
        let wall_seconds = active.started.elapsed().as_secs_f64();
        // What the top bar says of the clip.
        let [a, b] = active.times.map(|t| format!("{t:.2}"));
        let (s, w) = (
            format!("{} x {}", size[0], size[1]),
            format!("{wall_seconds:.1}"),
        );
        let details = tr!("lab-clip-details", first = a, last = b, size = s, wall = w);
        let (f, n) = (file_name.as_str(), frames);
        let mut message = tr!("lab-clip-saved", file = f, frames = n, details = details);
        if let Some(time) = stopped {
            let t = format!("{time:.3}");
            message = tr!("lab-clip-saved-stopped", saved = message, time = t);
        }
        self.last = Some(Recorded {
            file_name,
            gif,
            bytes,
            frames,
            size,
            times: active.times,
            wall_seconds,
        });
        Progress::Saved(message)
    }

    /// The recording's state for the page status.
    pub fn status(&self) -> VideoStatus<'_> {
        VideoStatus {
            recording: self
                .progress()
                .map(|(frame, frames)| FramesStatus { frame, frames }),
            last: self.last.as_ref().map(|r| ClipStatus {
                file_name: &r.file_name,
                bytes: r.bytes,
                frames: r.frames,
                size: r.size,
                times: r.times,
                wall_seconds: r.wall_seconds,
            }),
        }
    }
}

/// Frames drawn at a frame's time before its screenshot.
const SETTLING_FRAMES: u8 = 1;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_clip_is_checked_by_field_and_holds_seconds_times_fps_frames() {
        assert_eq!(Clip::default().frames(), 125);
        assert_eq!(Clip::default().check(), Ok(()));
        for (seconds, fps, refusal) in [
            (0.0, 25, "seconds must be (0, 60]"),
            (61.0, 25, "seconds must be (0, 60]"),
            (f64::NAN, 25, "seconds must be (0, 60]"),
            // Shorter than one frame: no clip.
            (0.05, 5, "at least one frame long"),
            (2.0, 30, "fps must be one of 5, 10, 20, 25, 50"),
            (2.0, 0, "fps must be one of"),
        ] {
            let message = Clip { seconds, fps }.check().unwrap_err().to_string();
            assert!(message.contains(refusal), "{message}");
        }
        // Each rate's frame lasts whole hundredths of a second.
        for fps in RATES {
            let clip = Clip { seconds: 1.0, fps };
            assert_eq!(u32::from(clip.delay()) * fps, 100);
        }
    }
}
