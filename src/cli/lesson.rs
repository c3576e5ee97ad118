//! `fuzzyarm lesson list | show NAME | check FILE | schema`.

use super::common::print_listed;
use anyhow::{Context, Result, anyhow};
use clap::Subcommand;
use fuzzyarm::lesson::{self, Lesson};
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum Action {
    /// The shipped lessons, each with its steps and goals.
    List,
    /// A shipped lesson's JSON.
    Show { name: String },
    /// Check a lesson file: every problem with its field path; on success, each step's
    /// title and goal, and the texts it lacks in each of the app's other languages.
    Check { file: PathBuf },
    /// The lesson document's JSON Schema (assets/lesson.schema.json).
    Schema,
}

/// Each step's title, and its goal's conditions.
fn outline(lesson: &Lesson) {
    for (k, step) in lesson.steps.iter().enumerate() {
        println!("  {}. {}", k + 1, step.title);
        if let Some(predict) = &step.predict {
            println!("     predict: {}", predict.question);
        }
        if let Some(goal) = &step.goal {
            println!("     goal: {}", goal.all.join(" and "));
        }
    }
}

/// Each shipped language's missing texts, by path; a lesson read in a language it lacks shows
/// those in English. Not an error: a teacher's lesson may be in English alone.
fn report_translations(lesson: &Lesson) {
    for lang in lesson::LANGUAGES {
        let missing = lesson.missing_translations(lang);
        if missing.is_empty() {
            println!("  translated: {lang}, complete");
        } else {
            println!(
                "  missing in {lang} ({} texts, shown in English): {}",
                missing.len(),
                missing.join(", ")
            );
        }
    }
}

pub fn run(action: Action) -> Result<()> {
    match action {
        Action::List => {
            for name in lesson::names() {
                let shipped = lesson::load(name)?;
                print_listed(name, &shipped.title);
                outline(&shipped);
            }
        }
        Action::Show { name } => {
            lesson::load(&name)?;
            let (_, text) = lesson::SHIPPED
                .iter()
                .find(|(n, _)| *n == name)
                .ok_or_else(|| anyhow!("no lesson named '{name}'"))?;
            print!("{text}");
        }
        Action::Check { file } => {
            let text = std::fs::read_to_string(&file)
                .with_context(|| format!("cannot read {}", file.display()))?;
            let checked =
                Lesson::from_json(&text).map_err(|e| anyhow!("{}:\n{e}", file.display()))?;
            println!(
                "{}: valid, \"{}\", {} steps",
                file.display(),
                checked.title,
                checked.steps.len()
            );
            outline(&checked);
            report_translations(&checked);
        }
        Action::Schema => print!("{}", lesson::json_schema()),
    }
    Ok(())
}
