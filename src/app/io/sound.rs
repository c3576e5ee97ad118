//! Sonification: the tracking error heard as pitch, for a student who cannot see the plots
//! (or looks at the arm). Off by default; in the page through WebAudio, natively through cpal
//! (the default output device: ALSA on Linux, CoreAudio, WASAPI). A larger error is a higher
//! note, on a log scale: two octaves from 220 Hz at 1e-6 rad (or less) to 880 Hz at 1 rad (or
//! more). Pitch and level glide to each new note over [`GLIDE`], so a frame's step is no click.

use crate::control::ControllerKind;
use crate::session::Session;
use crate::sim::{JointSignal, Signal};

/// The lowest and highest notes, Hz, and the errors they stand for, rad.
pub const PITCHES: (f64, f64) = (220.0, 880.0);
pub const ERRORS: (f64, f64) = (1e-6, 1.0);
/// Seconds a note takes to reach a new pitch or volume (a time constant): no clicks, and a
/// slow change is heard as a glide.
pub const GLIDE: f64 = 0.05;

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
    voice: Option<Voice>,
    /// Why this machine makes no sound (a page without WebAudio, no output device): not
    /// tried again each frame, but when the sound is next switched on.
    refused: Option<String>,
}

#[cfg(target_arch = "wasm32")]
use web::Voice;

#[cfg(not(target_arch = "wasm32"))]
use native::Voice;

impl Sound {
    /// Why the sound, switched on, makes none.
    pub fn refused(&self) -> Option<&str> {
        self.refused.as_deref()
    }

    /// Whether a voice is sounding (switched on, and the machine took it).
    pub fn playing(&self) -> bool {
        self.voice.is_some()
    }

    /// Each frame: the note for `error`, or silence when off or without an error.
    pub fn play(&mut self, error: Option<f64>) {
        if !self.settings.on {
            self.voice = None;
            self.refused = None;
            return;
        }
        if self.voice.is_none() && self.refused.is_none() {
            match Voice::new() {
                Ok(voice) => self.voice = Some(voice),
                Err(why) => {
                    log::warn!("no sound: {why}");
                    self.refused = Some(why);
                }
            }
        }
        if let Some(voice) = &self.voice {
            voice.sound(error.and_then(pitch), self.settings.volume);
            if let Some(why) = voice.failure() {
                log::warn!("the sound stopped: {why}");
                self.voice = None;
                self.refused = Some(why);
            }
        }
    }
}

/// A sine whose pitch and level glide to their targets, one sample at a time: a one-pole
/// filter with the time constant [`GLIDE`] on each (the native voice's; WebAudio's
/// `setTargetAtTime` is the same curve).
#[derive(Debug, Clone)]
pub struct Synth {
    /// Samples per second.
    rate: f32,
    /// Of the cycle, in [0, 1).
    phase: f32,
    hz: f32,
    level: f32,
    /// The share of the way to the target each sample goes: 1 - exp(-1 / (rate GLIDE)).
    pole: f32,
}

impl Synth {
    pub fn new(rate: f32) -> Self {
        Self {
            rate,
            phase: 0.0,
            hz: PITCHES.0 as f32,
            level: 0.0,
            pole: 1.0 - (-1.0 / (f64::from(rate) * GLIDE)).exp() as f32,
        }
    }

    /// The next sample, on the way to `hz` at `level`.
    pub fn next(&mut self, hz: f32, level: f32) -> f32 {
        self.hz += (hz - self.hz) * self.pole;
        self.level += (level - self.level) * self.pole;
        // A silence's tail would decay into subnormals, slow on the audio thread: cut it.
        if level == 0.0 && self.level < 1e-9 {
            self.level = 0.0;
        }
        self.phase = (self.phase + self.hz / self.rate).fract();
        self.level * (std::f32::consts::TAU * self.phase).sin()
    }
}

/// What the voice is asked to sound, shared with the audio thread: the pitch (kept through a
/// silence, so a note comes back where it was) and the level, as f32 bits.
#[derive(Debug)]
pub struct Targets {
    hz: std::sync::atomic::AtomicU32,
    level: std::sync::atomic::AtomicU32,
    /// What stopped the stream after it started (a device unplugged), from the audio thread.
    failed: std::sync::Mutex<Option<String>>,
}

impl Default for Targets {
    fn default() -> Self {
        Self {
            hz: (PITCHES.0 as f32).to_bits().into(),
            level: 0.0f32.to_bits().into(),
            failed: std::sync::Mutex::new(None),
        }
    }
}

impl Targets {
    pub fn set(&self, note: Option<f64>, volume: f32) {
        use std::sync::atomic::Ordering::Relaxed;
        if let Some(hz) = note {
            self.hz.store((hz as f32).to_bits(), Relaxed);
        }
        let level = note.map_or(0.0, |_| volume.clamp(0.0, 1.0));
        self.level.store(level.to_bits(), Relaxed);
    }

    /// The stream failed, and why: the voice is dropped and the reason shown.
    pub fn fail(&self, why: String) {
        if let Ok(mut failed) = self.failed.lock() {
            failed.get_or_insert(why);
        }
    }

    pub fn failure(&self) -> Option<String> {
        self.failed.lock().ok().and_then(|failed| failed.clone())
    }

    /// (hz, level).
    pub fn get(&self) -> (f32, f32) {
        use std::sync::atomic::Ordering::Relaxed;
        let hz = f32::from_bits(self.hz.load(Relaxed));
        (hz, f32::from_bits(self.level.load(Relaxed)))
    }
}

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use super::{Synth, Targets};
    use cpal::traits::{DeviceTrait, HostTrait, StreamTrait};
    use cpal::{FromSample, SampleFormat, SizedSample};
    use std::sync::Arc;

    /// A stream on the default output device, fed by a [`Synth`] on cpal's audio thread
    /// (stopped when dropped).
    pub struct Voice {
        _stream: cpal::Stream,
        targets: Arc<Targets>,
    }

    impl Voice {
        /// The reason where the machine has no output device or refuses a stream.
        pub fn new() -> Result<Self, String> {
            let host = cpal::default_host();
            let device = (host.default_output_device())
                .ok_or_else(|| "the machine has no audio output device".to_string())?;
            let supported = (device.default_output_config()).map_err(|e| e.to_string())?;
            let format = supported.sample_format();
            let config: cpal::StreamConfig = supported.into();
            let targets = Arc::new(Targets::default());
            let stream = match format {
                SampleFormat::F32 => stream::<f32>(&device, config, &targets),
                SampleFormat::I16 => stream::<i16>(&device, config, &targets),
                SampleFormat::U16 => stream::<u16>(&device, config, &targets),
                SampleFormat::I32 => stream::<i32>(&device, config, &targets),
                other => Err(format!(
                    "the device's sample format {other} is not supported"
                )),
            }?;
            stream.play().map_err(|e| e.to_string())?;
            Ok(Self {
                _stream: stream,
                targets,
            })
        }

        pub fn sound(&self, note: Option<f64>, volume: f32) {
            self.targets.set(note, volume);
        }

        /// Why the stream stopped after it started.
        pub fn failure(&self) -> Option<String> {
            self.targets.failure()
        }
    }

    /// Every channel of a frame the same sample.
    fn stream<T: SizedSample + FromSample<f32>>(
        device: &cpal::Device,
        config: cpal::StreamConfig,
        targets: &Arc<Targets>,
    ) -> Result<cpal::Stream, String> {
        let mut synth = Synth::new(config.sample_rate as f32);
        let channels = usize::from(config.channels).max(1);
        let (targets, failing) = (Arc::clone(targets), Arc::clone(targets));
        let fill = move |data: &mut [T], _: &cpal::OutputCallbackInfo| {
            let (hz, level) = targets.get();
            for frame in data.chunks_mut(channels) {
                frame.fill(T::from_sample(synth.next(hz, level)));
            }
        };
        let failed = move |error: cpal::Error| failing.fail(error.to_string());
        (device.build_output_stream(config, fill, failed, None)).map_err(|e| e.to_string())
    }
}

#[cfg(target_arch = "wasm32")]
mod web {
    use super::GLIDE;
    use web_sys::{AudioContext, GainNode, OscillatorNode};

    /// One sine oscillator through a gain, in its own audio context (closed when dropped).
    pub struct Voice {
        context: AudioContext,
        oscillator: OscillatorNode,
        gain: GainNode,
    }

    impl Voice {
        /// The reason where the page has no WebAudio or refuses it.
        pub fn new() -> Result<Self, String> {
            let context = AudioContext::new().map_err(|e| format!("no WebAudio: {e:?}"))?;
            let Some((oscillator, gain)) = Self::wire(&context) else {
                let _ = context.close();
                return Err("WebAudio refused an oscillator".into());
            };
            // Created after the user's click (sticky activation): a suspended context resumes.
            let _ = context.resume();
            Ok(Self {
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

        /// Why the browser stopped the sound after it started (it closed the context).
        pub fn failure(&self) -> Option<String> {
            (self.context.state() == web_sys::AudioContextState::Closed)
                .then(|| "the browser closed the audio context".to_string())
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

    /// The synth's pitch, counted by its upward zero crossings over one second once the glide
    /// has settled: the asked-for frequency, to the one crossing a count can miss.
    #[test]
    fn the_synth_sounds_the_asked_for_pitch() {
        for (rate, hz) in [(48_000.0, 440.0), (44_100.0, 880.0), (22_050.0, 220.0)] {
            let mut synth = Synth::new(rate);
            // 20 time constants: the glide is within e^-20 of the note.
            let settle = (rate as f64 * 20.0 * GLIDE) as usize;
            let mut last = 0.0;
            for _ in 0..settle {
                last = synth.next(hz, 0.5);
            }
            let mut crossings = 0;
            for _ in 0..rate as usize {
                let sample = synth.next(hz, 0.5);
                crossings += usize::from(last < 0.0 && sample >= 0.0);
                last = sample;
            }
            assert!(
                crossings.abs_diff(hz as usize) <= 1,
                "{hz} Hz at {rate}: {crossings}"
            );
        }
    }

    /// Pitch and level glide as a one-pole filter with the time constant GLIDE: 1 - 1/e of
    /// the way after GLIDE, and the level never beyond the volume asked for (no clipping).
    #[test]
    fn the_synth_glides_to_a_new_note_without_a_step() {
        let rate = 48_000.0;
        let mut synth = Synth::new(rate);
        let per_constant = (f64::from(rate) * GLIDE) as usize;
        let mut peak: f32 = 0.0;
        for _ in 0..per_constant {
            peak = peak.max(synth.next(880.0, 0.4).abs());
        }
        let share = 1.0 - (-1.0f32).exp();
        assert!(
            (synth.hz - (220.0 + share * 660.0)).abs() < 1.0,
            "{}",
            synth.hz
        );
        assert!((synth.level - share * 0.4).abs() < 1e-3, "{}", synth.level);
        for _ in 0..(20 * per_constant) {
            peak = peak.max(synth.next(880.0, 0.4).abs());
        }
        assert!(peak <= 0.4 && peak > 0.39, "{peak}");
        // Silence: the level falls away, and the pitch is kept for the next note.
        let targets = Targets::default();
        targets.set(Some(660.0), 0.4);
        targets.set(None, 0.4);
        assert_eq!(targets.get(), (660.0, 0.0));
        let (hz, level) = targets.get();
        for _ in 0..(20 * per_constant) {
            synth.next(hz, level);
        }
        assert!(synth.level < 1e-6, "{}", synth.level);
    }
}
