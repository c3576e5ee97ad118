//! Where a frame goes, measured in the app with wall-clock spans (`performance.now()` on the
//! web) and published in the page status: the simulation, the app's UI layout, the plots (their
//! decimation and layout), and what eframe does after the app returns (tessellation, painting and
//! GPU submission, from eframe's own `cpu_usage`). The rest of the frame interval is the
//! browser's: rasterising (SwiftShader without a GPU) and compositing.

use web_time::Instant;

/// Frames kept for the medians.
const FRAMES: usize = 60;

/// A rolling window of one span's durations, ms.
#[derive(Debug, Clone, Default)]
pub struct Span {
    samples: Vec<f32>,
    next: usize,
}

impl Span {
    pub fn record(&mut self, milliseconds: f32) {
        if self.samples.len() < FRAMES {
            self.samples.push(milliseconds);
        } else {
            self.samples[self.next] = milliseconds;
            self.next = (self.next + 1) % FRAMES;
        }
    }

    pub fn median(&self) -> f32 {
        if self.samples.is_empty() {
            return 0.0;
        }
        let mut sorted = self.samples.clone();
        sorted.sort_by(f32::total_cmp);
        sorted[sorted.len() / 2]
    }

    pub fn max(&self) -> f32 {
        self.samples.iter().copied().fold(0.0, f32::max)
    }
}

/// The spans of the last [`FRAMES`] frames.
#[derive(Debug, Clone, Default)]
pub struct FrameProfile {
    /// From one frame's start to the next one's: what the user sees as the frame rate.
    pub interval: Span,
    /// Stepping the simulations.
    pub simulate: Span,
    /// The plots: decimation and layout.
    pub plots: Span,
    /// The app's own work: from `logic` to the end of `ui`, the simulation included.
    pub app: Span,
    /// eframe's CPU time for the previous frame: the app's work, then tessellation, painting
    /// and GPU submission.
    pub eframe_cpu: Span,
    last_start: Option<Instant>,
    /// The start of the frame under way, until its app span is recorded.
    frame_started: Option<Instant>,
}

impl FrameProfile {
    /// Marks a frame's start.
    pub fn start_frame(&mut self, eframe_cpu_seconds: Option<f32>) {
        let now = Instant::now();
        if let Some(last) = self.last_start {
            self.interval.record(ms(now - last));
        }
        if let Some(seconds) = eframe_cpu_seconds {
            self.eframe_cpu.record(1000.0 * seconds);
        }
        self.last_start = Some(now);
        self.frame_started = Some(now);
    }

    /// Marks the end of the app's work in a frame (once, however many passes it lays out).
    pub fn end_frame(&mut self) {
        if let Some(started) = self.frame_started.take() {
            self.app.record(ms(started.elapsed()));
        }
    }

    /// The median interval between frames, s (0 before two frames).
    pub fn frame_interval_seconds(&self) -> f64 {
        f64::from(self.interval.median()) / 1000.0
    }

    /// The medians, ms, for the page status; the derived parts are differences of medians.
    pub fn summary(&self) -> ProfileSummary {
        let (interval, app, cpu) = (
            self.interval.median(),
            self.app.median(),
            self.eframe_cpu.median(),
        );
        ProfileSummary {
            frames_per_second: if interval > 0.0 {
                1000.0 / interval
            } else {
                0.0
            },
            interval_ms: interval,
            simulate_ms: self.simulate.median(),
            plots_ms: self.plots.median(),
            ui_ms: (app - self.simulate.median() - self.plots.median()).max(0.0),
            tessellate_and_paint_ms: (cpu - app).max(0.0),
            browser_ms: (interval - cpu).max(0.0),
        }
    }
}

/// One frame's parts, medians in ms.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ProfileSummary {
    pub frames_per_second: f32,
    pub interval_ms: f32,
    pub simulate_ms: f32,
    pub plots_ms: f32,
    /// The rest of the app's work: panels, metrics, the arm scene.
    pub ui_ms: f32,
    /// eframe after the app: tessellation, painting, GPU submission.
    pub tessellate_and_paint_ms: f32,
    /// The rest of the interval: the browser's rasterising and compositing, and waiting for it.
    pub browser_ms: f32,
}

pub fn ms(duration: std::time::Duration) -> f32 {
    duration.as_secs_f32() * 1000.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn medians_over_a_rolling_window() {
        let mut span = Span::default();
        for k in 0..100 {
            span.record(k as f32);
        }
        // The last 60: 40..=99.
        assert_eq!(span.median(), 70.0);
        assert_eq!(span.max(), 99.0);
    }
}
