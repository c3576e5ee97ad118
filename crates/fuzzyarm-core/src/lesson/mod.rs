//! Lessons: the paper's argument walked through in steps. A lesson starts from a preset or a
//! whole configuration; each step has a short text, the changes applied on entering it, the
//! views it shows and highlights, and optionally a goal: conditions on the live runs' metrics
//! and on the configuration, which an app checks and reports. The shipped lessons are
//! `assets/lessons/*.json` (embedded at build time), their schema `assets/lesson.schema.json`.
//!
//! By concern: `document.rs` the types a lesson file holds, `check.rs` their validation,
//! `changes.rs` the configuration each step runs, `goals.rs` a goal's conditions judged on the
//! live runs, `predict.rs` a prediction measured, `index.rs` the lessons there are, `translate.rs` a
//! lesson's own translations.

mod changes;
mod check;
mod document;
mod goals;
mod index;
mod predict;
mod translate;

pub use changes::{apply, changes_between};
pub use document::{
    Answer, Base, Changes, Goal, Lesson, LessonError, LessonText, Predict, SCHEMA_VERSION, SHIPPED,
    Step, StepText, Translations, json_schema, names,
};
pub use goals::{Condition, ConditionState, GoalState, Operand, Relation, Verdict, reached};
pub use index::{LessonIndex, check_name, load, name_of};
pub use predict::{Choice, Direction, Measure, Measured, direction, run_to};
pub use translate::{LANGUAGES, StepWords};
