//! The lessons: the shipped schema, every shipped lesson's steps, and each goal judged on real
//! runs: not met on entering its step, met once its solution is applied.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::config::Config;
use fuzzyarm_core::lesson::{self, Condition, Lesson, LessonError, Verdict};
use fuzzyarm_core::session::Session;

fn shipped(name: &str) -> Lesson {
    lesson::load(name).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// `config`'s runs to the goal's judging time (or until every run stopped).
fn judged(goal: &lesson::Goal, config: Config) -> lesson::GoalState {
    let conditions = goal.conditions(&config).unwrap();
    let steps = (goal.judging_time(&config) / config.simulation.dt).round() as u64;
    let mut session = Session::new(config).unwrap();
    session.step_for(steps, f64::INFINITY);
    goal.judge(&conditions, &session)
}

/// The shipped schema (tests/schemas.rs checks that it is up to date) requires a lesson's
/// fields and names the app's views.
#[test]
fn shipped_schema_requires_the_fields_and_names_the_views() {
    let schema: serde_json::Value =
        serde_json::from_str(include_str!("../../../assets/lesson.schema.json")).unwrap();
    for field in ["schema_version", "title", "summary", "base", "steps"] {
        assert!(
            schema["required"]
                .as_array()
                .unwrap()
                .contains(&field.into()),
            "{field} is not required by the schema"
        );
    }
    // A view list names exactly the app's views.
    let mut names: Vec<String> = Vec::new();
    for alternative in schema["$defs"]["View"]["oneOf"].as_array().unwrap() {
        names.extend(alternative["const"].as_str().map(String::from));
        for name in alternative["enum"].as_array().into_iter().flatten() {
            names.extend(name.as_str().map(String::from));
        }
    }
    names.sort();
    let mut expected: Vec<String> = fuzzyarm_core::view::View::all()
        .map(|v| v.name().into())
        .collect();
    expected.sort();
    assert_eq!(names, expected);
}

/// The web build's `lessons/index.json` is `assets/lessons/index.json`: the shipped lessons in
/// teaching order, one per line, as `LessonIndex::to_json` writes it.
#[test]
fn the_lesson_index_lists_the_shipped_lessons_in_order() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../assets/lessons/index.json"
    );
    let text = std::fs::read_to_string(path).unwrap();
    let index = lesson::LessonIndex::from_json(&text).unwrap();
    assert_eq!(index, lesson::LessonIndex::shipped());
    assert_eq!(
        text,
        index.to_json(),
        "regenerate with LessonIndex::to_json"
    );
    // A teacher's line with a bad name, or twice the same, is named by its place.
    let bad = r#"{"lessons": ["three-laws", "my lesson", "three-laws", "../x"]}"#;
    let errors = lesson::LessonIndex::from_json(bad).unwrap_err().errors();
    let paths: Vec<&str> = errors.iter().map(|e| e.path.as_str()).collect();
    assert_eq!(
        paths,
        ["lessons[1]", "lessons[2]", "lessons[3]"],
        "{errors:?}"
    );
    assert!(lesson::LessonIndex::from_json(r#"{"lesson": []}"#).is_err());
    assert_eq!(lesson::name_of("lessons/my-lesson.json?v=2"), "my-lesson");
    assert_eq!(lesson::name_of("C:\\courses\\arm.json"), "arm");
    assert_eq!(lesson::name_of("https://host/x/"), "lesson");
}

#[test]
fn every_lesson_file_is_shipped_and_loads() {
    let directory = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/lessons");
    let mut files: Vec<String> = std::fs::read_dir(directory)
        .unwrap()
        .map(|entry| {
            let path = entry.unwrap().path();
            path.file_stem().unwrap().to_string_lossy().into_owned()
        })
        .filter(|stem| stem != "index")
        .collect();
    files.sort();
    let mut names: Vec<String> = lesson::names().map(String::from).collect();
    names.sort();
    assert_eq!(files, names, "assets/lessons and lesson::SHIPPED differ");
    assert!(names.len() >= 5);
    for name in lesson::names() {
        let lesson = shipped(name);
        assert!(lesson.steps.len() >= 2, "{name}: a lesson of one step");
        assert!(
            lesson.steps.iter().any(|s| s.goal.is_some()),
            "{name} has no goal"
        );
        // Canonical text round trip: what an editor writes back reads as the same lesson.
        let text = serde_json::to_string_pretty(&lesson).unwrap();
        assert_eq!(Lesson::from_json(&text).unwrap(), lesson);
    }
}

#[test]
fn a_step_starts_from_the_base_with_every_earlier_steps_changes() {
    let lesson = shipped("chattering");
    let first = lesson.config_at(0).unwrap();
    let second = lesson.config_at(1).unwrap();
    let third = lesson.config_at(2).unwrap();
    assert_eq!(first.plant.friction.coulomb, 30.0);
    assert_eq!(second.plant.friction.coulomb, 0.0);
    // Step 3 turns the friction back on; step 2's change would otherwise carry over.
    assert_eq!(third.plant.friction.coulomb, 30.0);
    // The lesson's own changes hold in every step, and entering a step twice gives the same.
    for config in [&first, &second, &third] {
        assert_eq!(config.controllers.len(), 2);
    }
    assert_eq!(lesson.config_at(1).unwrap(), second);
    let beyond = lesson.config_at(3).unwrap_err();
    assert_eq!(beyond.path, "steps");
    assert!(beyond.message.contains("no step 4"), "{beyond}");
}

/// Every goal of every shipped lesson is what the step asks for: not met when the step
/// opens, met with its solution, each judged on full runs at the goal's time.
#[test]
fn every_goal_is_unmet_on_entering_its_step_and_met_by_its_solution() {
    for name in lesson::names() {
        let lesson = shipped(name);
        for (k, step) in lesson.steps.iter().enumerate() {
            let Some(goal) = &step.goal else { continue };
            let entry = lesson.config_at(k).unwrap();
            let before = judged(goal, entry.clone());
            assert_eq!(
                before.verdict,
                Verdict::NotMet,
                "{name} step {}: met on entry: {:?}",
                k + 1,
                before.conditions
            );
            let solved = lesson::apply(&entry, &goal.solution).unwrap();
            let after = judged(goal, solved);
            assert_eq!(
                after.verdict,
                Verdict::Met,
                "{name} step {}: the solution does not meet it: {:?}",
                k + 1,
                after.conditions
            );
            assert!(after.conditions.iter().all(|c| c.holds == Some(true)));
        }
    }
}

#[test]
fn a_goal_waits_for_its_judging_time_but_not_for_a_parameter() {
    let lesson = shipped("rule-count");
    let goal = lesson.steps[2].goal.as_ref().unwrap();
    let solved = lesson::apply(&lesson.config_at(2).unwrap(), &goal.solution).unwrap();
    let conditions = goal.conditions(&solved).unwrap();
    let mut session = Session::new(solved).unwrap();
    session.step_for(1000, f64::INFINITY);
    let early = goal.judge(&conditions, &session);
    assert_eq!(early.verdict, Verdict::Waiting);
    assert_eq!(early.at, 10.0);
    // The parameter condition is judged at once; the metric's value so far is shown.
    assert_eq!(early.conditions[0].holds, Some(true));
    // The observer's error counts from 1 s: before, there is none; after, the value so far.
    assert_eq!(early.conditions[1].holds, None);
    assert_eq!(
        early.conditions[1].value.as_deref(),
        Some("rms_dhat_error_after_1s not measured yet")
    );
    session.step_for(11_000, f64::INFINITY);
    let later = goal.judge(&conditions, &session);
    assert_eq!(later.verdict, Verdict::Waiting);
    let so_far = later.conditions[1].value.as_deref().unwrap();
    assert!(so_far.ends_with(" vs 5"), "{so_far}");
}

fn paper_friction() -> Config {
    fuzzyarm_core::presets::load("paper-friction").unwrap()
}

#[test]
fn conditions_parse_metrics_paths_and_words_and_hold_for_every_joint() {
    let config = paper_friction();
    let parse = |text: &str| Condition::parse(text, &config);
    let c = parse("proposed.max_abs_e_after_2s<1e-3").unwrap();
    assert!(c.reads_metrics());
    assert_eq!(c.to_string(), "proposed.max_abs_e_after_2s < 0.001");
    assert!(!parse("control.pd.kp >= 100").unwrap().reads_metrics());
    assert!(parse("simulation.evaluation = sampled").is_ok());
    assert!(parse("conventional.l2_margin >= proposed.l2_margin").is_ok());
    // A per-joint list holds for every joint: kp = [100, 100] is >= 100 but not > 99 on one.
    let mut session =
        Session::new(config.with_override("control.pd.kp=[100,99]").unwrap()).unwrap();
    let judge = |text: &str, session: &Session| {
        Condition::parse(text, session.config())
            .unwrap()
            .judge(session)
            .holds
    };
    assert_eq!(judge("control.pd.kp >= 99", &session), Some(true));
    assert_eq!(judge("control.pd.kp > 99", &session), Some(false));
    assert_eq!(
        judge("simulation.evaluation = sampled", &session),
        Some(true)
    );
    assert_eq!(
        judge("simulation.evaluation = continuous", &session),
        Some(false)
    );
    // The null control period reads as dt.
    assert_eq!(
        judge("simulation.control_period = 1e-4", &session),
        Some(true)
    );
    session.step_for(100, f64::INFINITY);
    assert_eq!(judge("pd.peak_abs_tau > 0", &session), Some(true));
}

#[test]
fn a_goal_reads_the_pushes_on_the_arm() {
    let mut config = paper_friction();
    let session = |config: &Config| Session::new(config.clone()).unwrap();
    let judge = |text: &str, session: &Session| {
        let condition = Condition::parse(text, session.config()).unwrap();
        (condition.judge(session).holds, condition.reads_metrics())
    };
    let none = session(&config);
    assert_eq!(judge("plant.pushes.count = 0", &none), (Some(true), false));
    assert_eq!(judge("plant.pushes.peak > 0", &none), (Some(false), false));
    // Two samples of a pointer's push: 3-4-0 N (5 N) for 0.1 s, then 12 N for 0.25 s.
    let push = |force: [f64; 3], from: f64, to: f64| fuzzyarm_core::model::Push {
        link: "link2".into(),
        point: [0.5, 0.0, 0.0],
        force,
        from,
        to,
    };
    config.plant.pushes = vec![
        push([3.0, 4.0, 0.0], 1.0, 1.1),
        push([0.0, -12.0, 0.0], 1.1, 1.35),
    ];
    let pushed = session(&config);
    assert_eq!(judge("plant.pushes.count = 2", &pushed).0, Some(true));
    assert_eq!(judge("plant.pushes.peak >= 12", &pushed).0, Some(true));
    assert_eq!(judge("plant.pushes.peak > 12", &pushed).0, Some(false));
    let seconds = Condition::parse("plant.pushes.seconds = 0.35", &config).unwrap();
    assert!(seconds.judge(&pushed).value.unwrap().contains("0.35"));
}

#[test]
fn a_bad_condition_names_what_is_wrong() {
    let config = paper_friction();
    let problem = |text: &str| Condition::parse(text, &config).unwrap_err();
    assert!(problem("proposed.max_e < 1").contains("unknown metric 'max_e'"));
    assert!(problem("pd.rms_dhat_error_after_1s < 1").contains("pd does not measure"));
    assert!(problem("smc.l2_margin > 1").contains("smc does not measure"));
    assert!(problem("control.cc > 1").contains("'control.cc' is no field"));
    assert!(problem("simulation.evaluation < sampled").contains("only be compared with ="));
    assert!(problem("1 < 2").contains("one side must be"));
    assert!(problem("proposed.rms_e").contains("expected left op right"));
    assert!(problem("proposed.rms_e < inf").contains("not a finite number"));
    let only_pd = config.with_override(r#"controllers=["pd"]"#).unwrap();
    assert!(
        Condition::parse("smc.rms_e < 1", &only_pd)
            .unwrap_err()
            .contains("smc is not among the step's controllers (pd)")
    );
}

/// A lesson's text with one replacement, and its problems as `path: message` lines.
fn problems_after(replace: &str, with: &str) -> Vec<String> {
    let text = lesson::SHIPPED
        .iter()
        .find(|(name, _)| *name == "three-laws")
        .unwrap()
        .1;
    assert!(text.contains(replace), "{replace}");
    match Lesson::from_json(&text.replacen(replace, with, 1)) {
        Ok(_) => Vec::new(),
        Err(LessonError::Invalid(errors)) => errors.iter().map(ToString::to_string).collect(),
        Err(other) => vec![other.to_string()],
    }
}

#[test]
fn a_bad_lesson_is_rejected_with_every_problem_at_its_path() {
    let one = |replace: &str, with: &str, expected: &str| {
        let problems = problems_after(replace, with);
        assert!(
            problems.iter().any(|p| p.starts_with(expected)),
            "{expected} not among {problems:?}"
        );
    };
    one(
        "\"schema_version\": 1",
        "\"schema_version\": 2",
        "schema_version: must be 1, got 2",
    );
    one(
        "\"title\": \"Stiffer PD\",",
        "\"titel\": \"Stiffer PD\",",
        "steps[1].titel: unknown field `titel`",
    );
    one(
        "\"preset\": \"paper-nominal\"",
        "\"preset\": \"paper\"",
        "base.preset: no preset named 'paper'",
    );
    one(
        "\"show\": [\"arm\",",
        "\"show\": [\"hand\",",
        "steps[0].show[0]: unknown variant `hand`",
    );
    one(
        "pd.max_abs_e_after_2s < 1e-2",
        "pd.max_abs_e_after < 1e-2",
        "steps[1].goal.all[0]: 'pd.max_abs_e_after < 1e-2': unknown metric",
    );
    one(
        "l2.peak_abs_tau <= 300",
        "proposed.peak_abs_tau <= 300",
        "steps[2].goal.all[0]: 'proposed.peak_abs_tau <= 300': proposed is not among the step's controllers",
    );
    one(
        "\"control.l2.lambda\": 0.1",
        "\"control.l2.lamda\": 0.1",
        "steps[2].goal.solution: control.l2.lamda: no field 'lamda' here",
    );
    one(
        "\"control.l2.lambda\": 0.1",
        "\"control.l2.lambda\": -1",
        "steps[2].goal.solution: control.l2.lambda",
    );
    one(
        "\"all\": [\"pd.max_abs_e_after_2s < 1e-2\"",
        "\"at\": 11, \"all\": [\"pd.max_abs_e_after_2s < 1e-2\"",
        "steps[1].goal.at: must be in (0, 10] s (the horizon), got 11",
    );
    one(
        "\"set\": { \"controllers\": [\"pd\", \"smc\", \"l2\"] }",
        "\"set\": { \"controllers\": [\"pid\"] }",
        "set: controllers[0]: unknown variant `pid`",
    );
    // Every problem at once, not only the first.
    let both = problems_after(
        "\"schema_version\": 1,\n  \"title\": \"Three laws on one arm\"",
        "\"schema_version\": 3,\n  \"title\": \" \"",
    );
    assert_eq!(both.len(), 2, "{both:?}");
    assert!(matches!(
        lesson::load("nonesuch"),
        Err(LessonError::Unknown { .. })
    ));
}

#[test]
fn every_metric_of_the_table_reads_in_a_goal_for_the_laws_that_measure_it() {
    let config = fuzzyarm_core::presets::load("paper-friction").unwrap();
    for metric in fuzzyarm_core::metrics::METRICS {
        for kind in fuzzyarm_core::ControllerKind::ALL {
            let text = format!("{}.{} < 1", kind.name(), metric.key);
            let parsed = Condition::parse(&text, &config);
            if (metric.measured_by)(kind) {
                assert!(parsed.is_ok(), "{text}: {parsed:?}");
            } else {
                assert!(
                    parsed.unwrap_err().contains("does not measure"),
                    "{text} is taken"
                );
            }
        }
    }
}

/// Every prediction of the shipped lessons is measured on full runs of its step as it opens,
/// and decided by a margin the machine's rounding cannot cross: the chosen controller's value
/// at least 1.5 times the runner-up's, a change outside twice its tolerance band. At least two
/// lessons ask for one.
#[test]
fn every_prediction_is_measured_on_its_step_s_runs_and_decided_by_a_margin() {
    let mut asking = Vec::new();
    for name in lesson::names() {
        let lesson = shipped(name);
        for (k, step) in lesson.steps.iter().enumerate() {
            let Some(predict) = &step.predict else {
                continue;
            };
            asking.push(name);
            let config = lesson.config_at(k).unwrap();
            let previous = k.checked_sub(1).map(|j| lesson.config_at(j).unwrap());
            let measure = predict.measure(&config, previous.as_ref()).unwrap();
            let at = predict.judging_time(&config);
            let session = lesson::run_to(config, at).unwrap();
            let before = lesson.previous_value(k, &measure, at).ok();
            let measured = measure.answer(&session, before).unwrap();
            assert!(measure.is_right(measured.answer, &measured), "{name}");
            let worst = |kind| {
                let run = session.runs().iter().find(|r| r.kind == kind).unwrap();
                (measure.metric().values)(&run.simulation.metrics())
                    .unwrap()
                    .iter()
                    .copied()
                    .fold(f64::NEG_INFINITY, f64::max)
            };
            match &measure {
                lesson::Measure::Extreme { largest, among, .. } => {
                    let mut values: Vec<f64> = among.iter().map(|&k| worst(k)).collect();
                    values.sort_by(f64::total_cmp);
                    let (top, next) = if *largest {
                        (values[values.len() - 1], values[values.len() - 2])
                    } else {
                        (1.0 / values[0], 1.0 / values[1])
                    };
                    assert!(
                        top >= 1.5 * next,
                        "{name} step {}: {}",
                        k + 1,
                        measured.values
                    );
                }
                lesson::Measure::Change {
                    controller,
                    tolerance,
                    ..
                } => {
                    let (was, now) = (before.unwrap(), worst(*controller));
                    let ratio = now / was;
                    assert!(
                        (ratio - 1.0).abs() > 2.0 * tolerance
                            || (ratio - 1.0).abs() < tolerance / 2.0,
                        "{name} step {}: {}",
                        k + 1,
                        measured.values
                    );
                }
                lesson::Measure::Number { .. } => {}
            }
        }
    }
    assert!(asking.len() >= 2, "lessons with a prediction: {asking:?}");
}

#[test]
fn a_prediction_that_the_step_s_runs_cannot_answer_is_an_error() {
    let three: serde_json::Value = serde_json::from_str(
        lesson::SHIPPED
            .iter()
            .find(|(n, _)| *n == "three-laws")
            .unwrap()
            .1,
    )
    .unwrap();
    let with = |step: usize, predict: serde_json::Value| {
        let mut three = three.clone();
        three["steps"][step]["predict"] = predict;
        match Lesson::from_json(&three.to_string()) {
            Ok(_) => Vec::new(),
            Err(error) => error
                .errors()
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>(),
        }
    };
    let ask = |answer: serde_json::Value| serde_json::json!({ "question": "?", "answer": answer, "reveal": "so." });
    // Measured by one of pd, smc and l2 only: nothing to choose between.
    let errors = with(1, ask(serde_json::json!({ "largest": "l2_margin" })));
    assert!(
        errors.len() == 1
            && errors[0].starts_with("steps[1].predict.answer: cannot be measured")
            && errors[0].contains("fewer than two"),
        "{errors:?}"
    );
    // A change on the first step has nothing to compare with.
    let errors = with(
        0,
        ask(serde_json::json!({ "change": { "of": "pd.peak_abs_tau" } })),
    );
    assert!(
        errors.len() == 1 && errors[0].contains("no previous step"),
        "{errors:?}"
    );
    // A controller the step does not run, a tolerance of 0, a time past the horizon.
    let errors = with(
        1,
        ask(serde_json::json!({ "number": { "of": "proposed.peak_abs_tau" } })),
    );
    assert!(
        errors.len() == 1 && errors[0].contains("not among the step's controllers"),
        "{errors:?}"
    );
    let errors = with(
        1,
        ask(serde_json::json!({ "number": { "of": "pd.peak_abs_tau", "tolerance": 0 } })),
    );
    assert!(
        errors.len() == 1 && errors[0].contains("tolerance must be in (0, 1]"),
        "{errors:?}"
    );
    let mut late = ask(serde_json::json!({ "smallest": "peak_abs_tau" }));
    late["at"] = 11.0.into();
    let errors = with(1, late);
    assert!(
        errors.len() == 1 && errors[0].starts_with("steps[1].predict.at"),
        "{errors:?}"
    );
    // And a good one passes.
    assert!(
        with(
            1,
            ask(serde_json::json!({ "change": { "of": "pd.peak_abs_tau" } }))
        )
        .is_empty()
    );
}

#[test]
fn a_number_is_right_within_its_tolerance_and_a_change_within_its_band_is_the_same() {
    use lesson::{Direction, direction};
    // The band is relative to the previous value, the same width either way.
    assert_eq!(direction(100.0, 115.0, 0.2), Direction::Same);
    assert_eq!(direction(100.0, 81.0, 0.2), Direction::Same);
    assert_eq!(direction(100.0, 121.0, 0.2), Direction::Larger);
    assert_eq!(direction(100.0, 79.0, 0.2), Direction::Smaller);
    let config = paper_friction();
    let predict: lesson::Predict = serde_json::from_value(serde_json::json!({
        "question": "peak torque of the L2 law?",
        "answer": { "number": { "of": "l2.peak_abs_tau", "tolerance": 0.1 } },
        "reveal": "so.", "at": 0.5
    }))
    .unwrap();
    let measure = predict.measure(&config, None).unwrap();
    assert!(measure.choices().is_empty());
    let session = lesson::run_to(config, 0.5).unwrap();
    let measured = measure.answer(&session, None).unwrap();
    let lesson::Choice::Number(value) = measured.answer else {
        panic!()
    };
    assert!(value > 100.0, "{value}");
    assert!(measure.is_right(lesson::Choice::Number(value * 1.09), &measured));
    assert!(!measure.is_right(lesson::Choice::Number(value * 1.11), &measured));
    assert!(!measure.is_right(lesson::Choice::Number(-value), &measured));
}

/// What a recorded step keeps: the changes between two configurations as `set` paths, which
/// applied give the second exactly, for gains, lists, words and a whole other arm.
#[test]
fn the_changes_between_two_configurations_rebuild_the_second_exactly() {
    let from = paper_friction();
    let cases = [
        from.with_override("control.c=33").unwrap(),
        from.with_override("control.pd.kp=[500,400]")
            .unwrap()
            .with_override("controllers=[\"smc\",\"proposed\"]")
            .unwrap(),
        from.with_override("simulation.evaluation=\"continuous\"")
            .unwrap(),
        from.with_override("simulation.control_period=5e-4")
            .unwrap(),
        fuzzyarm_core::presets::load("paper-nominal").unwrap(),
        fuzzyarm_core::presets::load("ur5").unwrap(),
    ];
    assert!(lesson::changes_between(&from, &from).unwrap().is_empty());
    for to in cases {
        let changes = lesson::changes_between(&from, &to).unwrap();
        assert!(!changes.is_empty());
        assert_eq!(lesson::apply(&from, &changes).unwrap(), to, "{changes:?}");
    }
    let one = lesson::changes_between(&from, &from.with_override("control.c=33").unwrap()).unwrap();
    assert_eq!(one.keys().collect::<Vec<_>>(), ["control.c"]);
}

#[test]
fn a_step_s_law_is_its_template_run_as_script_and_an_unknown_one_is_named() {
    let lesson = shipped("your-law");
    let config = lesson.config_at(0).unwrap();
    let script = config.control.script.as_ref().expect("the step's law");
    let pd = fuzzyarm_core::control::templates::template("pd").unwrap();
    assert_eq!(script.source, pd.source);
    assert_eq!(
        config.controllers,
        [
            fuzzyarm_core::control::ControllerKind::Pd,
            fuzzyarm_core::control::ControllerKind::Script
        ]
    );
    // The next step keeps it; its goal's solution replaces it.
    assert_eq!(
        lesson.config_at(1).unwrap().control.script,
        config.control.script
    );

    let text = lesson::SHIPPED
        .iter()
        .find(|(name, _)| *name == "your-law")
        .unwrap()
        .1;
    let errors =
        match Lesson::from_json(&text.replacen("\"template\": \"pd\"", "\"template\": \"pid\"", 1))
        {
            Err(LessonError::Invalid(errors)) => errors,
            other => panic!("{other:?}"),
        };
    let problem = errors[0].to_string();
    assert!(
        problem.starts_with(
            "steps[0].law.template: no template named 'pid'; the templates are pd, computed_torque"
        ),
        "{problem}"
    );
}
