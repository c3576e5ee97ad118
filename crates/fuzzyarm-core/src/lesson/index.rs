//! The lessons there are: the shipped ones by name, a web site's index of its own, and the
//! name a lesson's file gives.

use super::document::{Lesson, LessonError, SHIPPED, document_error, invalid, names};
use serde::{Deserialize, Serialize};

/// A web build's list of its lessons, `lessons/index.json` beside the page: each name is a
/// file `lessons/NAME.json` there. A teacher adds a lesson to a deployed site by adding its
/// file and its name, without a rebuild. A name of a shipped lesson is the shipped lesson.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LessonIndex {
    pub lessons: Vec<String>,
}

impl LessonIndex {
    /// The shipped lessons' index, as the web build ships it.
    pub fn shipped() -> Self {
        Self {
            lessons: names().map(String::from).collect(),
        }
    }

    /// Parses an index; every bad name is listed with its path.
    pub fn from_json(text: &str) -> Result<Self, LessonError> {
        let deserializer = &mut serde_json::Deserializer::from_str(text);
        let index: LessonIndex = serde_path_to_error::deserialize(deserializer)
            .map_err(|error| LessonError::Invalid(vec![document_error(error)]))?;
        let mut errors = Vec::new();
        for (k, name) in index.lessons.iter().enumerate() {
            if let Err(problem) = check_name(name) {
                errors.push(invalid(format!("lessons[{k}]"), problem));
            } else if index.lessons[..k].contains(name) {
                errors.push(invalid(
                    format!("lessons[{k}]"),
                    format!("'{name}' is listed twice"),
                ));
            }
        }
        if errors.is_empty() {
            Ok(index)
        } else {
            Err(LessonError::Invalid(errors))
        }
    }

    /// One name per line, as a teacher edits it.
    pub fn to_json(&self) -> String {
        let lines: Vec<String> = self
            .lessons
            .iter()
            .map(|name| format!("    {}", serde_json::Value::from(name.as_str())))
            .collect();
        format!("{{\n  \"lessons\": [\n{}\n  ]\n}}\n", lines.join(",\n"))
    }
}

/// A lesson's name is its file's stem: letters, digits, `-` and `_`, at most 64.
pub fn check_name(name: &str) -> Result<(), String> {
    let allowed = |c: char| c.is_ascii_alphanumeric() || c == '-' || c == '_';
    if name.is_empty() || name.len() > 64 || !name.chars().all(allowed) {
        Err(format!(
            "'{name}' is no lesson name: 1 to 64 letters, digits, '-' or '_' (the file NAME.json)"
        ))
    } else {
        Ok(())
    }
}

/// The lesson name a file or URL gives: its last segment without `.json` and without a query
/// or fragment (`lessons/my-lesson.json?v=2` is `my-lesson`).
pub fn name_of(location: &str) -> String {
    let path = location.split(['?', '#']).next().unwrap_or_default();
    let file = path.rsplit(['/', '\\']).next().unwrap_or_default();
    let stem = file.strip_suffix(".json").unwrap_or(file);
    if stem.is_empty() {
        "lesson".into()
    } else {
        stem.into()
    }
}

/// A shipped lesson, parsed and checked.
pub fn load(name: &str) -> Result<Lesson, LessonError> {
    let (_, text) = SHIPPED
        .iter()
        .find(|(n, _)| *n == name)
        .ok_or_else(|| LessonError::Unknown { name: name.into() })?;
    Lesson::from_json(text)
}
