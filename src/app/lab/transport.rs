//! The simulations' clock: playing or paused, the speed, running to the end of the horizon,
//! the simulated time owed to the runs from real time passed, and the measured real-time
//! factor.

use crate::session::Session;
use web_time::Instant;

/// The speeds the transport bar offers, simulated seconds per real second.
pub const SPEEDS: std::ops::RangeInclusive<f64> = 0.1..=10.0;
/// Longest frame the simulations catch up on, s: a longer gap (a hidden tab) is not replayed.
/// A software-rendered page on a slow machine draws at 2-3 frames/s with some frames past
/// half a second, so a shorter limit would lose real time on them.
const LONGEST_FRAME_SECONDS: f64 = 1.0;
/// Least budget per frame while running to the end of the horizon, s.
const RUN_TO_END_BUDGET_SECONDS: f64 = 0.030;

pub struct Transport {
    pub playing: bool,
    /// Simulated seconds per real second.
    pub speed: f64,
    running_to_end: bool,
    /// Simulated time owed to the simulations from real time passed, at most
    /// LONGEST_FRAME_SECONDS of real time's worth at the current speed: a frame whose budget
    /// ran out leaves its remainder to the next frames, and a page too slow for the speed does
    /// not owe ever more.
    time_debt: f64,
    /// The last frame's simulations ran out of their budget before the time owed.
    behind: bool,
    /// egui's input time at the last frame.
    last_input_time: Option<f64>,
    /// The real-time factor over about a second.
    pub real_time_factor: f64,
    window_started: Instant,
    window_sim_start: f64,
}

impl Default for Transport {
    fn default() -> Self {
        Self {
            playing: true,
            speed: 1.0,
            running_to_end: false,
            time_debt: 0.0,
            behind: false,
            last_input_time: None,
            real_time_factor: 0.0,
            window_started: Instant::now(),
            window_sim_start: 0.0,
        }
    }
}

impl Transport {
    /// The real time since the last frame, from egui's input time `now`: by input time, not
    /// unstable_dt, so a frame that egui lays out twice (two passes, two calls of `logic`)
    /// does not advance the simulation twice.
    pub fn frame_seconds(&mut self, now: f64) -> f64 {
        let real_dt = self
            .last_input_time
            .map_or(0.0, |last| (now - last).clamp(0.0, LONGEST_FRAME_SECONDS));
        self.last_input_time = Some(now);
        real_dt
    }

    pub fn run_to_end(&mut self) {
        self.running_to_end = true;
        // Real time owed before is not paid after the run to the end.
        self.time_debt = 0.0;
    }

    /// The runs went back to t = 0 or restarted: nothing is owed, no run to the end goes on.
    pub fn restarted(&mut self) {
        self.time_debt = 0.0;
        self.running_to_end = false;
        self.behind = false;
    }

    /// A fork or a restart: what real time owed is dropped.
    pub fn forget_debt(&mut self) {
        self.time_debt = 0.0;
        self.behind = false;
    }

    pub fn faster(&mut self) {
        self.speed = (self.speed * 2.0).min(*SPEEDS.end());
    }

    pub fn slower(&mut self) {
        self.speed = (self.speed / 2.0).max(*SPEEDS.start());
    }

    /// Advances `session` for `real_dt` seconds of real time at the current speed within
    /// `budget` seconds of wall time (or towards the horizon, when running to the end).
    pub fn advance(&mut self, session: &mut Session, real_dt: f64, budget: f64) {
        self.behind = false;
        let dt = session.config().simulation.dt;
        if self.running_to_end {
            let remaining =
                session.config().simulation.horizon_steps() as f64 - (session.time() / dt).round();
            if remaining <= 0.0 || session.all_stopped() {
                self.running_to_end = false;
            } else {
                // The frame's budget when frames are slow: a slideshow of a page finishes
                // sooner giving the run its share of a long frame than 30 ms of each.
                session.step_for(remaining as u64, budget.max(RUN_TO_END_BUDGET_SECONDS));
            }
            return;
        }
        if !self.playing || session.all_stopped() {
            self.time_debt = 0.0;
            return;
        }
        // At most a second of real time's worth is owed, at the speed in force.
        self.time_debt =
            (self.time_debt + real_dt * self.speed).min(LONGEST_FRAME_SECONDS * self.speed);
        let steps = (self.time_debt / dt).floor();
        if steps >= 1.0 {
            let taken = session.step_for(steps as u64, budget);
            self.time_debt = (self.time_debt - taken as f64 * dt).max(0.0);
            self.behind = taken < steps as u64 && !session.all_stopped();
        }
    }

    /// Whether the runs want more of the next frame than its usual share: the last frame's
    /// budget ran out before they caught up with real time, or they run to the end.
    pub fn wants_more(&self) -> bool {
        self.behind || self.running_to_end
    }

    /// Measures the real-time factor over about a second of wall time.
    pub fn observe(&mut self, sim_time: f64) {
        let elapsed = self.window_started.elapsed().as_secs_f64();
        if elapsed >= 1.0 || sim_time < self.window_sim_start {
            self.real_time_factor = ((sim_time - self.window_sim_start) / elapsed).max(0.0);
            self.window_started = Instant::now();
            self.window_sim_start = sim_time;
        }
    }

    /// Whether frames must keep coming (the runs advance).
    pub fn busy(&self) -> bool {
        self.playing || self.running_to_end
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn session() -> Session {
        Session::new(crate::presets::load("paper-friction").unwrap()).unwrap()
    }

    /// Within the owed remainder of a step, plus the sums' rounding.
    fn close(a: f64, b: f64, dt: f64) -> bool {
        (a - b).abs() < 1.5 * dt
    }

    #[test]
    fn uneven_frames_keep_real_time_when_the_budget_allows() {
        // A software-rendered page: frames of 0.2 to 0.9 s, none of them a hidden tab's gap.
        let (mut transport, mut session) = (Transport::default(), session());
        let dt = session.config().simulation.dt;
        let mut now = 0.0;
        transport.frame_seconds(now);
        let frames = [0.2, 0.7, 0.3, 0.9, 0.25, 0.6];
        for frame in frames {
            now += frame;
            let real_dt = transport.frame_seconds(now);
            transport.advance(&mut session, real_dt, f64::INFINITY);
        }
        assert!(
            close(session.time(), now, dt),
            "{} after {now} s",
            session.time()
        );
    }

    #[test]
    fn a_frame_out_of_budget_is_made_up_later_but_a_slow_page_owes_at_most_a_second() {
        let (mut transport, mut session) = (Transport::default(), session());
        let dt = session.config().simulation.dt;
        // No budget: each frame does one chunk of steps, far behind real time.
        for _ in 0..20 {
            transport.advance(&mut session, 0.5, 0.0);
        }
        let behind = session.time();
        assert!(behind < 5.0, "{behind}");
        // Time again: what is owed is made up, but at most LONGEST_FRAME_SECONDS of it.
        transport.advance(&mut session, 0.1, f64::INFINITY);
        let caught_up = session.time() - behind;
        assert!(close(caught_up, LONGEST_FRAME_SECONDS, dt), "{caught_up}");
    }

    #[test]
    fn a_hidden_tab_is_not_replayed_nor_a_debt_paid_after_a_run_to_the_end() {
        let (mut transport, mut session) = (Transport::default(), session());
        let dt = session.config().simulation.dt;
        transport.frame_seconds(0.0);
        let gap = transport.frame_seconds(30.0);
        transport.advance(&mut session, gap, f64::INFINITY);
        assert!(
            close(session.time(), LONGEST_FRAME_SECONDS, dt),
            "{}",
            session.time()
        );

        // Owed, then a run to the end: afterwards only new real time counts. A frame whose
        // budget ran out asks the next for more; one that caught up, not.
        transport.advance(&mut session, 0.5, 0.0);
        assert!(transport.wants_more());
        transport.advance(&mut session, 0.0, f64::INFINITY);
        assert!(!transport.wants_more());
        transport.advance(&mut session, 0.5, 0.0);
        transport.run_to_end();
        assert!(transport.wants_more());
        while transport.running_to_end {
            transport.advance(&mut session, 0.0, f64::INFINITY);
        }
        let end = session.time();
        transport.advance(&mut session, 0.1, f64::INFINITY);
        assert!(
            close(session.time() - end, 0.1, dt),
            "{}",
            session.time() - end
        );
    }
}
