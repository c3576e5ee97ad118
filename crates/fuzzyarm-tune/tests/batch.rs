//! The batch workers' protocol: what a worker replies is, to the bit, what the page's own
//! thread computes, through the encoding both ways; and a task it cannot do is a reply that
//! says why, not a silent worker.
#![allow(
    clippy::unwrap_used,
    reason = "test helpers: a failure is the test's failure"
)]

mod common;

use common::{c_beta_map, hold_limit_map, pd_gains_map, short};
use fuzzyarm_core::config::Config;
use fuzzyarm_core::control::ControllerKind;
use fuzzyarm_core::metrics::Metrics;
use fuzzyarm_core::presets;
use fuzzyarm_tune::batch::{self, CellReply, EvaluationReply, Reply, Task};
use fuzzyarm_tune::sweep::{Cell, CellOutcome, evaluate_cell};
use fuzzyarm_tune::{Parameter, TuneSpec, Tuner, cost_metric};

/// Everything a worker replies to `task`, decoded.
fn served(task: &Task) -> Vec<Reply> {
    let mut replies = Vec::new();
    batch::serve(&batch::encode(task), &mut |bytes| {
        replies.push(batch::decode_reply(&bytes).unwrap())
    });
    replies
}

/// A cell's bits without the wall-clock rate, which no two runs share: the encoding carries a
/// float as its eight bytes, so equal bytes are equal bits (NaN and infinities included).
fn cell_bits(cell: &Cell) -> Vec<u8> {
    let mut cell = cell.clone();
    if let Some(metrics) = &mut cell.metrics {
        metrics.sim_seconds_per_wall_second = 0.0;
    }
    batch::encode(&CellReply::from(&cell))
}

fn evaluation_bits(reply: &EvaluationReply, base: &Config, spec: &TuneSpec) -> Vec<u8> {
    let mut evaluation = reply.clone().evaluation(base, spec).unwrap();
    evaluation.metrics = Metrics {
        sim_seconds_per_wall_second: 0.0,
        ..evaluation.metrics
    };
    batch::encode(&EvaluationReply::from(&evaluation))
}

/// A tuning served by a worker: its replies after the start, and the page's own tuner on the
/// same task, whose start the worker's is to the bit.
fn served_tuning(base: &Config, spec: &TuneSpec) -> (Vec<Reply>, Tuner) {
    let replies = served(&Task::tune(base, spec).unwrap());
    let Some((Reply::TuneStarted(start), steps)) = replies.split_first() else {
        panic!("{replies:?}")
    };
    let tuner = Tuner::new(base, spec.clone()).unwrap();
    assert_eq!(
        evaluation_bits(start, base, spec),
        evaluation_bits(&EvaluationReply::from(tuner.start()), base, spec)
    );
    (steps.to_vec(), tuner)
}

#[test]
fn every_preset_crosses_to_a_worker_unchanged() {
    let spec = c_beta_map(2, "max_abs_e");
    for name in presets::names() {
        let mut base = presets::load(name).unwrap();
        // Values with no short decimal form, which a lossy float parser would move by an ulp.
        base.control.c = 1.0 / 3.0;
        base.control.l2.lambda = std::f64::consts::PI * 1e-3;
        let Task::Cell { base: document, .. } =
            batch::decode_task(&batch::encode(&Task::cell(&base, &spec, 3).unwrap())).unwrap()
        else {
            panic!("not a cell task")
        };
        let back: Config = serde_json::from_str(&document).unwrap();
        assert_eq!(back, base, "{name}");
        assert_eq!(back.control.c.to_bits(), base.control.c.to_bits());
    }
}

#[test]
fn a_worker_s_cell_is_the_page_s_cell_to_the_bit_for_every_outcome() {
    // Measured, diverged (a held controller past its step limit) and invalid (c < 0).
    let base = short("paper-nominal", 0.3);
    let spec = hold_limit_map("-10..20");
    let mut outcomes = Vec::new();
    for index in 0..spec.cell_count() {
        let replies = served(&Task::cell(&base, &spec, index).unwrap());
        let [
            Reply::Cell {
                index: replied,
                cell,
            },
        ] = replies.as_slice()
        else {
            panic!("cell {index}: {replies:?}")
        };
        assert_eq!(*replied, index);
        let cell = Cell::from(cell.clone());
        let here = evaluate_cell(&base, &spec, index);
        assert_eq!(cell_bits(&cell), cell_bits(&here), "cell {index}");
        outcomes.push(match cell.outcome {
            CellOutcome::Measured(_) => "measured",
            CellOutcome::Diverged(_) => "diverged",
            CellOutcome::Invalid(_) => "invalid",
            CellOutcome::Unmeasured => "unmeasured",
        });
    }
    outcomes.sort();
    outcomes.dedup();
    assert_eq!(outcomes, ["diverged", "invalid", "measured"]);
}

#[test]
fn a_worker_s_tuning_reports_every_iteration_and_ends_where_the_page_s_does() {
    let base = short("paper-friction", 0.5);
    let spec = TuneSpec {
        controller: ControllerKind::L2,
        parameters: vec![
            Parameter::new("control.c", None).unwrap(),
            Parameter::new("control.l2.lambda", None).unwrap(),
        ],
        cost: cost_metric("rms_e").unwrap(),
        limits: vec!["peak_abs_tau<=850".parse().unwrap()],
        max_evaluations: 24,
        robust: None,
    };
    let (steps, mut tuner) = served_tuning(&base, &spec);
    for (k, reply) in steps.iter().enumerate() {
        let Reply::TuneStepped { progress, best } = reply else {
            panic!("step {k}: {reply:?}")
        };
        let here = tuner.step();
        assert_eq!(progress.evaluations, here.evaluations, "step {k}");
        assert_eq!(progress.best_cost.to_bits(), here.best_cost.to_bits());
        assert_eq!(
            reply.ends_task(),
            k == steps.len() - 1,
            "only the last ends it"
        );
        let best_here = tuner.best().map(|b| EvaluationReply::from(&b));
        assert_eq!(
            best.as_ref().map(|b| evaluation_bits(b, &base, &spec)),
            best_here.map(|b| evaluation_bits(&b, &base, &spec)),
            "step {k}"
        );
    }
    assert!(tuner.progress().finished);
    // The best's configuration, made again on the page, is the one the worker ran.
    let Some(Reply::TuneStepped {
        best: Some(best), ..
    }) = steps.last()
    else {
        panic!("no best")
    };
    let made = best.clone().evaluation(&base, &spec).unwrap();
    assert_eq!(made.config, tuner.best().unwrap().config);
}

#[test]
fn a_task_a_worker_cannot_do_is_a_reply_that_says_why() {
    let mut replies = Vec::new();
    batch::serve(&[0xff, 0x00, 0x13], &mut |bytes| {
        replies.push(batch::decode_reply(&bytes).unwrap())
    });
    assert!(
        matches!(replies.as_slice(), [Reply::Failed(m)] if m.contains("does not decode")),
        "{replies:?}"
    );
    let spec = pd_gains_map("rms_e");
    let broken = Task::Cell {
        base: "{\"control\": 3}".into(),
        spec,
        index: 0,
    };
    let replies = served(&broken);
    assert!(
        matches!(replies.as_slice(), [Reply::Failed(m)] if m.starts_with("the configuration")),
        "{replies:?}"
    );
    assert!(replies[0].ends_task());
    assert!(!Reply::Ready { protocol: 1 }.ends_task());
}

#[test]
fn a_worker_s_traces_are_the_page_s_to_the_bit() {
    use fuzzyarm_core::uncertainty::Uncertainty;
    use fuzzyarm_tune::batch::TraceReply;
    use fuzzyarm_tune::robust::{self, TRACE_POINTS, TracedRun};
    let base = short("paper-friction", 0.5);
    let uncertainty = Uncertainty::parse(&["plant.mass_scale=0.7..1.5"], 2, 1).unwrap();
    let controllers = [ControllerKind::L2, ControllerKind::Proposed];
    let tasks = Task::traces(&base, &uncertainty, &controllers).unwrap();
    // Each controller's nominal plant and its two samples.
    assert_eq!(tasks.len(), 6);
    // The wall-clock rate is the one figure no two runs share.
    let bits = |run: TracedRun| {
        let mut run = run;
        run.metrics.sim_seconds_per_wall_second = 0.0;
        batch::encode(&TraceReply::from(run))
    };
    for (task, (controller, index)) in tasks.iter().zip(
        controllers
            .iter()
            .flat_map(|&c| [(c, None), (c, Some(0)), (c, Some(1))]),
    ) {
        let [Reply::Trace(reply)] = &served(task)[..] else {
            panic!("{task:?}")
        };
        let served = TracedRun::from(reply.clone());
        assert_eq!((served.controller, served.index), (controller, index));
        assert_eq!(served.trace.error.len(), 2);
        assert_eq!(served.trace.error[0].len(), TRACE_POINTS);
        // A run to the horizon has every point, the last one at the horizon's recorded end.
        assert!(served.divergence.is_none());
        assert!(
            served
                .trace
                .error
                .iter()
                .chain(&served.trace.torque)
                .flatten()
                .all(|v| v.is_finite())
        );
        let own = robust::run_traced(&base, &uncertainty, controller, index).unwrap();
        assert_eq!(bits(served), bits(own));
    }
}

#[test]
fn a_robust_tuning_crosses_to_a_worker_and_ends_where_the_page_s_does() {
    use fuzzyarm_core::uncertainty::Uncertainty;
    use fuzzyarm_tune::{RobustObjective, Statistic};
    let base = short("paper-friction", 0.5);
    let uncertainty = Uncertainty::parse(
        &["plant.mass_scale=0.7..1.5", "plant.friction.coulomb=20~10"],
        3,
        4,
    )
    .unwrap();
    let spec = TuneSpec {
        controller: ControllerKind::L2,
        parameters: vec![Parameter::new("control.c", None).unwrap()],
        cost: cost_metric("rms_e").unwrap(),
        limits: vec!["peak_abs_tau<=850".parse().unwrap()],
        max_evaluations: 8,
        robust: Some(RobustObjective {
            uncertainty,
            statistic: Statistic::P95,
            corners: true,
        }),
    };
    let (steps, mut tuner) = served_tuning(&base, &spec);
    tuner.run(|_| true);
    let Some(Reply::TuneStepped { best, .. }) = steps.last() else {
        panic!("no step")
    };
    assert_eq!(
        best.as_ref().map(|b| evaluation_bits(b, &base, &spec)),
        tuner
            .best()
            .map(|b| evaluation_bits(&EvaluationReply::from(&b), &base, &spec))
    );
    // Two corners (one uniform parameter) and one random plant: three plants a point.
    assert_eq!(tuner.start().robust.as_ref().map(|r| r.samples), Some(3));

    // The fresh check of the start and the best: the next seed's random plants, four times
    // as many, each point evaluated by a worker as by the page's own thread.
    let fresh = spec.fresh().unwrap();
    let points = [tuner.start().values.clone(), tuner.best().unwrap().values];
    let tasks = Task::evaluations(&base, &fresh, &points).unwrap();
    assert_eq!(tasks.len(), 2);
    for (task, values) in tasks.iter().zip(&points) {
        let replies = served(task);
        let [Reply::Evaluated(served)] = replies.as_slice() else {
            panic!("one reply, an evaluation")
        };
        let own = fuzzyarm_tune::evaluate(&base, &fresh, values).unwrap();
        assert_eq!(own.robust.as_ref().map(|r| r.samples), Some(12));
        assert_eq!(
            evaluation_bits(served, &base, &fresh),
            evaluation_bits(&EvaluationReply::from(&own), &base, &fresh)
        );
    }
    // A point the document refuses is a reply that says why.
    let refused = Task::evaluations(&base, &fresh, &[vec![-1.0]]).unwrap();
    let replies = served(&refused[0]);
    let [Reply::Failed(why)] = replies.as_slice() else {
        panic!("a refusal")
    };
    assert!(why.contains("control.c"), "{why}");
}
