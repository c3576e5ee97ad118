//! Sweep maps: a map computed a slice at a time is the map computed cell by cell, each cell is
//! the run `simulate` makes, and the marks say what the predictor and the run found.
#![allow(
    clippy::unwrap_used,
    reason = "test helpers: a failure is the test's failure"
)]

mod common;

use common::{c_beta_map, hold_limit_map, pd_gains_map, short, sweep_spec};
use fuzzyarm_core::control::ControllerKind;
use fuzzyarm_core::metrics::Metrics;
use fuzzyarm_core::sim;
use fuzzyarm_tune::Parameter;
use fuzzyarm_tune::sweep::{Axis, CellOutcome, SweepJob, SweepMap, colour, evaluate_cell};

// Each test (here and in batch.rs) builds its own base and map: alike in shape, not in what
// they check.

/// The metrics without the wall-clock figure, which no two runs share.
fn timeless(metrics: &Metrics) -> Metrics {
    Metrics {
        sim_seconds_per_wall_second: 0.0,
        ..metrics.clone()
    }
}

#[test]
fn a_map_in_slices_is_the_map_cell_by_cell_and_each_cell_is_simulate_s_run() {
    let base = short("paper-friction", 0.4);
    let spec = c_beta_map(3, "max_abs_e");
    let mut job = SweepJob::new(&base, spec.clone());
    let mut map = SweepMap::new(spec.clone());
    let mut slices = 0;
    // Slices far shorter than a cell's run: every run is resumed many times.
    while !job.advance(2e-4, |index, cell| map.cells[index] = Some(cell)) {
        slices += 1;
        assert!(slices < 1_000_000, "the job never completes");
    }
    assert!(slices > 2 * spec.cell_count(), "{slices} slices");
    for (index, cell) in map.cells.iter().enumerate() {
        let cell = cell.as_ref().unwrap();
        let whole = evaluate_cell(&base, &spec, index);
        assert_eq!(cell.outcome, whole.outcome, "cell {index}");
        assert_eq!(cell.rejected, whole.rejected);
        assert_eq!(
            timeless(cell.metrics.as_ref().unwrap()),
            timeless(whole.metrics.as_ref().unwrap())
        );
        let config = spec.config(&base, index).unwrap();
        let run = sim::run(&config, spec.controller).unwrap();
        assert!(run.divergence.is_none());
        let expected = run.metrics.max_abs_e.iter().copied().fold(0.0, f64::max);
        assert_eq!(cell.value(), Some(expected), "cell {index}");
        assert_eq!((cell.x, cell.y), spec.values(&base, index));
    }
    // The corners are the ranges' ends, the axes on a log scale.
    assert_eq!(spec.values(&base, 0), (5.0, 10.0));
    assert_eq!(spec.values(&base, spec.cell_count() - 1), (80.0, 1e4));
    assert!(
        (spec.values(&base, 1).0 - 20.0).abs() < 1e-9,
        "sqrt(5 * 80)"
    );
}

#[test]
fn a_control_period_beyond_the_hold_limit_is_marked_rejected_and_the_run_diverges() {
    // Paper gains: the fastest closed-loop rate is about 3.7e3 1/s, so a held controller is
    // stable for a period below about 2 / 3.7e3 = 5.4e-4 s (sim/stability.rs).
    let base = short("paper-nominal", 1.0);
    let spec = hold_limit_map("20..20.5");
    let fine = evaluate_cell(&base, &spec, 0);
    assert!(!fine.rejected);
    let margin = fine.value().unwrap();
    assert!(
        margin >= 1.0,
        "the bound holds at the paper's step: {margin}"
    );
    let coarse = evaluate_cell(&base, &spec, 1);
    assert_eq!(coarse.x, 4e-3);
    assert!(coarse.rejected);
    assert!(
        matches!(coarse.outcome, CellOutcome::Diverged(_)),
        "{:?}",
        coarse.outcome
    );
}

#[test]
fn unmeasured_and_invalid_cells_say_so() {
    let base = short("paper-friction", 0.05);
    let pd = pd_gains_map("l2_margin");
    assert_eq!(
        evaluate_cell(&base, &pd, 0).outcome,
        CellOutcome::Unmeasured
    );
    let conventional = sweep_spec(
        ControllerKind::Conventional,
        ("control.observer.memberships", "2..9", 8),
        ("control.c", "-10..10", 2),
        "rms_e",
    );
    let values: Vec<f64> = (0..8).map(|i| conventional.values(&base, i).0).collect();
    assert_eq!(
        values,
        [2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0],
        "whole counts"
    );
    // c = -10 is outside the document's range: the cell says where and why.
    match evaluate_cell(&base, &conventional, 0).outcome {
        CellOutcome::Invalid(message) => assert!(message.contains("control.c"), "{message}"),
        other => panic!("expected an invalid cell, got {other:?}"),
    }
    assert!(matches!(
        evaluate_cell(&base, &conventional, 8).outcome,
        CellOutcome::Measured(_)
    ));
    assert!(Axis::new(Parameter::new("control.c", None).unwrap(), 1).is_err());
}

#[test]
fn the_colour_map_runs_dark_to_light() {
    let luminance = |t: f64| {
        let [r, g, b] = colour(t);
        0.2126 * f64::from(r) + 0.7152 * f64::from(g) + 0.0722 * f64::from(b)
    };
    let steps: Vec<f64> = (0..=20).map(|i| luminance(f64::from(i) / 20.0)).collect();
    assert!(steps.windows(2).all(|w| w[1] > w[0]), "{steps:?}");
    assert_eq!(colour(0.0), [68, 1, 84]);
    assert_eq!(colour(1.0), [253, 231, 37]);
    assert_eq!(colour(f64::NAN), colour(0.5));
}
