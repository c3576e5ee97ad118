//! Sonification: the tracking error heard as pitch, for a student who cannot see the plots
//! (or looks at the arm). Off by default; in the page through WebAudio, natively not yet (no
//! audio crate is built in). A larger error is a higher note, on a log scale: two octaves from
//! 220 Hz at 1e-6 rad (or less) to 880 Hz at 1 rad (or more).

use crate::control::ControllerKind;
use crate::session::Session;
use crate::sim::{JointSignal, Signal};

/// The lowest and highest notes, Hz, and the errors they stand for, rad.
pub const PITCHES: (f64, f64) = (220.0, 880.0);
pub const ERRORS: (f64, f64) = (1e-6, 1.0);

/// What the user chose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SoundSettings {
    pub on: bool,
    /// 0 to 1.
    pub volume: f32,
    /// The run heard; None: the first.
    pub controller: Option<ControllerKind>,
}

impl Default for SoundSettings {
    fn default() -> Self {
        Self {
            on: false,
            volume: 0.3,
            controller: None,
        }
    }
}

/// The note for an error of `magnitude` rad; a NaN (a run that stopped) is silent.
pub fn pitch(magnitude: f64) -> Option<f64> {
    if magnitude.is_nan() {
        return None;
    }
    let (low, high) = (ERRORS.0.log10(), ERRORS.1.log10());
    let share = ((magnitude.abs().max(ERRORS.0).log10() - low) / (high - low)).clamp(0.0, 1.0);
    Some(PITCHES.0 * (PITCHES.1 / PITCHES.0).powf(share))
}

/// The heard run's largest joint error at the shown time (the live one, or the scrubbed).
pub fn heard_error(session: &Session, settings: &SoundSettings, at: Option<f64>) -> Option<f64> {
    // The chosen run, or the first if it is not among them (no longer configured).
    let chosen =
        (settings.controller).and_then(|kind| session.runs().iter().find(|r| r.kind == kind));
    let run = chosen.or(session.runs().first())?;
    // A stopped run is silent from its stop on.
    if run.stopped_by(at).is_some() {
        return None;
    }
    let recorder = run.simulation.recorder();
    let i = recorder.shown_at(at)?;
    (0..recorder.joints())
        .map(|j| {
            recorder
                .value(Signal::Joint(JointSignal::Error, j), i)
                .abs()
        })
        .reduce(f64::max)
}

/// The sound as it plays.
#[derive(Default)]
pub struct Sound {
    pub settings: SoundSettings,
    #[cfg(target_arch = "wasm32")]
    voice: Option<web::Voice>,
    /// The page has no WebAudio, or refused it: not tried again each frame.
    #[cfg(target_arch = "wasm32")]
    refused: bool,
}

impl Sound {
    /// Whether this build can make a sound.
    pub const AVAILABLE: bool = cfg!(target_arch = "wasm32");

    /// Each frame: the note for `error`, or silence when off or without an error.
    pub fn play(&mut self, error: Option<f64>) {
        let note = error.and_then(pitch).filter(|_| self.settings.on);
        #[cfg(target_arch = "wasm32")]
        {
            if self.settings.on && self.voice.is_none() && !self.refused {
                self.voice = web::Voice::new();
                self.refused = self.voice.is_none();
            }
            if !self.settings.on {
                self.voice = None;
            }
            if let Some(voice) = &self.voice {
                voice.sound(note, self.settings.volume);
            }
        }
        #[cfg(not(target_arch = "wasm32"))]
        let _ = note;
    }
}

#[cfg(target_arch = "wasm32")]
mod web {
    use web_sys::{AudioContext, GainNode, OscillatorNode};

    /// Seconds a note takes to reach a new pitch or volume: no clicks, and a slow change is
    /// heard as a glide.
    const GLIDE: f64 = 0.05;

    /// One sine oscillator through a gain, in its own audio context (closed when dropped).
    pub struct Voice {
        context: AudioContext,
        oscillator: OscillatorNode,
        gain: GainNode,
    }

    impl Voice {
        /// None where the page has no WebAudio (the toggle then does nothing).
        pub fn new() -> Option<Self> {
            let context = AudioContext::new().ok()?;
            let Some((oscillator, gain)) = Self::wire(&context) else {
                let _ = context.close();
                return None;
            };
            // Created after the user's click (sticky activation): a suspended context resumes.
            let _ = context.resume();
            Some(Self {
                context,
                oscillator,
                gain,
            })
        }

        /// The oscillator through a silent gain to the speakers, started.
        fn wire(context: &AudioContext) -> Option<(OscillatorNode, GainNode)> {
            let oscillator = context.create_oscillator().ok()?;
            let gain = context.create_gain().ok()?;
            gain.gain().set_value(0.0);
            oscillator.connect_with_audio_node(&gain).ok()?;
            gain.connect_with_audio_node(&context.destination()).ok()?;
            oscillator.start().ok()?;
            Some((oscillator, gain))
        }

        pub fn sound(&self, note: Option<f64>, volume: f32) {
            let now = self.context.current_time();
            let level = note.map_or(0.0, |_| volume.clamp(0.0, 1.0));
            let _ = self.gain.gain().set_target_at_time(level, now, GLIDE);
            if let Some(hz) = note {
                let _ = self
                    .oscillator
                    .frequency()
                    .set_target_at_time(hz as f32, now, GLIDE);
            }
        }
    }

    impl Drop for Voice {
        fn drop(&mut self) {
            let _ = self.oscillator.stop();
            let _ = self.context.close();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_larger_error_is_a_higher_note_within_two_octaves() {
        assert_eq!(pitch(0.0), Some(PITCHES.0));
        assert_eq!(pitch(1e-9), Some(PITCHES.0));
        assert!((pitch(1.0).unwrap_or(0.0) - PITCHES.1).abs() < 1e-9);
        assert_eq!(pitch(5.0), Some(PITCHES.1));
        // A decade of error is a sixth of the range's octaves, the same anywhere on it.
        let octaves = |a: f64, b: f64| (pitch(b).unwrap_or(0.0) / pitch(a).unwrap_or(1.0)).log2();
        assert!((octaves(1e-4, 1e-3) - 2.0 / 6.0).abs() < 1e-9);
        assert!((octaves(1e-2, 1e-1) - 2.0 / 6.0).abs() < 1e-9);
        assert_eq!(pitch(-0.1), pitch(0.1));
        assert_eq!(pitch(f64::NAN), None);
    }
}
