//! A lesson checked as a whole: its fields, its base, every step's configuration, goal and
//! prediction, each problem named with its field path.

use super::changes::apply;
use super::document::{
    Goal, Lesson, LessonError, Predict, SCHEMA_VERSION, document_error, invalid,
};
use super::goals::Condition;
use crate::check::FieldError;
use crate::config::Config;

impl Lesson {
    /// Parses and checks a lesson: its fields (with paths), the base, every step's
    /// configuration, every goal's conditions and solution. Every problem is listed.
    pub fn from_json(text: &str) -> Result<Lesson, LessonError> {
        let deserializer = &mut serde_json::Deserializer::from_str(text);
        let lesson: Lesson = serde_path_to_error::deserialize(deserializer)
            .map_err(|error| LessonError::Invalid(vec![document_error(error)]))?;
        lesson.check()?;
        Ok(lesson)
    }

    /// Checks a lesson built in memory (a recording) as a file's would be checked.
    pub fn check(&self) -> Result<(), LessonError> {
        let mut errors = Vec::new();
        if self.schema_version != SCHEMA_VERSION {
            errors.push(invalid(
                "schema_version",
                format!("must be {SCHEMA_VERSION}, got {}", self.schema_version),
            ));
        }
        if self.title.trim().is_empty() {
            errors.push(invalid("title", "must not be empty"));
        }
        if self.steps.is_empty() {
            errors.push(invalid("steps", "a lesson needs at least one step"));
        }
        // Past a configuration that cannot be built, the later steps' cannot either: that
        // problem is named once, at the step that has it.
        let mut buildable = match self.base_config() {
            Err(error) => {
                errors.push(error);
                false
            }
            Ok(_) => true,
        };
        for (k, step) in self.steps.iter().enumerate() {
            let at = |field: &str| format!("steps[{k}].{field}");
            if step.title.trim().is_empty() {
                errors.push(invalid(at("title"), "must not be empty"));
            }
            if step.text.trim().is_empty() {
                errors.push(invalid(at("text"), "must not be empty"));
            }
            if !buildable {
                continue;
            }
            match self.config_at(k) {
                Ok(config) => {
                    if let Some(goal) = &step.goal {
                        errors.extend(goal_problems(goal, &config, &at("goal")));
                    }
                    if let Some(predict) = &step.predict {
                        let previous = k.checked_sub(1).and_then(|j| self.config_at(j).ok());
                        errors.extend(predict_problems(
                            predict,
                            &config,
                            previous.as_ref(),
                            &at("predict"),
                        ));
                    }
                }
                Err(error) => {
                    errors.push(error);
                    buildable = false;
                }
            }
        }
        errors.extend(self.translation_problems());
        if errors.is_empty() {
            Ok(())
        } else {
            Err(LessonError::Invalid(errors))
        }
    }
}

/// A judging time `at` past the horizon of `config`, named at `path.at`.
fn time_problem(at: Option<f64>, config: &Config, path: &str) -> Option<FieldError> {
    let horizon = config.simulation.horizon;
    at.filter(|&at| !(at > 0.0 && at <= horizon)).map(|at| {
        invalid(
            format!("{path}.at"),
            format!("must be in (0, {horizon}] s (the horizon), got {at}"),
        )
    })
}

fn goal_problems(goal: &Goal, config: &Config, path: &str) -> Vec<FieldError> {
    let mut errors = Vec::new();
    if goal.all.is_empty() {
        errors.push(invalid(
            format!("{path}.all"),
            "a goal needs at least one condition",
        ));
    }
    errors.extend(time_problem(goal.at, config, path));
    match apply(config, &goal.solution) {
        Err(error) => errors.push(invalid(format!("{path}.solution"), error)),
        Ok(solved) => {
            for (i, text) in goal.all.iter().enumerate() {
                if let Err(error) = Condition::parse(text, &solved) {
                    errors.push(invalid(format!("{path}.all[{i}]"), error));
                }
            }
        }
    }
    errors
}

fn predict_problems(
    predict: &Predict,
    config: &Config,
    previous: Option<&Config>,
    path: &str,
) -> Vec<FieldError> {
    let mut errors = Vec::new();
    if predict.question.trim().is_empty() {
        errors.push(invalid(format!("{path}.question"), "must not be empty"));
    }
    if predict.reveal.trim().is_empty() {
        errors.push(invalid(format!("{path}.reveal"), "must not be empty"));
    }
    errors.extend(time_problem(predict.at, config, path));
    if let Err(problem) = predict.measure(config, previous) {
        errors.push(invalid(
            format!("{path}.answer"),
            format!("cannot be measured on the step's runs: {problem}"),
        ));
    }
    errors
}
