//! The app's sweep map natively: the 20 x 20 map of (c, beta) for the proposed law on
//! `paper-friction`, 400 runs of 10 s, through the app's own `SweepTask` (a rayon pool of all
//! cores but one), timed from the start to the last cell, three times; prints each and the
//! median. A whole map takes tens of seconds, so this is a plain timed run, not criterion's
//! sampling. `cargo bench --bench sweep_map`; the figure is in docs/performance.md ("The sweep map").

#![allow(
    clippy::unwrap_used,
    reason = "a benchmark whose setup fails must stop"
)]

use fuzzyarm::app::job::Task;
use fuzzyarm::app::sweep::{SweepForm, SweepTask, sweep_threads};
use std::time::{Duration, Instant};

fn main() {
    let base = fuzzyarm::presets::load("paper-friction").unwrap();
    // The app's default map: the proposed law, max|e| after 2 s.
    let spec = SweepForm::default().spec().unwrap();
    println!(
        "sweep_map: {} x {} cells of ({}, {}), {} threads",
        spec.x.cells,
        spec.y.cells,
        spec.x.parameter.path,
        spec.y.parameter.path,
        sweep_threads()
    );
    let mut seconds = Vec::new();
    for _ in 0..3 {
        let started = Instant::now();
        let mut task = SweepTask::start(&base, spec.clone());
        while task.running() {
            std::thread::sleep(Duration::from_millis(20));
            task.poll(0.0);
        }
        assert!(task.map.complete());
        seconds.push(started.elapsed().as_secs_f64());
        println!("  {:.2} s", seconds.last().unwrap());
    }
    seconds.sort_by(f64::total_cmp);
    println!("sweep_map: median {:.2} s", seconds[1]);
}
