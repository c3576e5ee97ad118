//! Stepping a simulation within a frame's wall-time budget.

use crate::control::Law;
use crate::sim::simulation::{Divergence, Simulation};
use web_time::Instant;

impl Simulation {
    /// Whether a script runs in its steps (its law, the plant's disturbance).
    pub fn is_scripted(&self) -> bool {
        matches!(self.controller, Law::Script(_)) || self.plant.has_script()
    }

    /// Steps for at most `budget` seconds of wall time or `max_steps` steps (an app's frame),
    /// whichever is first. Checks the clock every 64 steps, every step for a script.
    pub fn step_for(&mut self, max_steps: u64, budget: f64) -> Result<u64, Divergence> {
        let started = Instant::now();
        let mut taken = 0;
        let scripted = self.is_scripted();
        let check_every = if scripted { 1 } else { 64 };
        while taken < max_steps {
            let chunk = (max_steps - taken).min(check_every);
            taken += self.step(chunk)?;
            if started.elapsed().as_secs_f64() >= budget {
                break;
            }
        }
        Ok(taken)
    }
}
