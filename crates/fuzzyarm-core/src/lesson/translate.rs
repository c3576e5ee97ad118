//! A lesson's own translations: per language, the lesson's title and summary, and per step
//! the texts a student reads (title, text, a prediction's question and reveal, a goal's
//! words). What a translation leaves out is read in English; `lesson check` lists it.

use super::document::{Lesson, Step, Translations, invalid};
use crate::check::FieldError;
use crate::language::same_language;

/// The languages besides English that the app ships, and so that a shipped lesson carries.
pub const LANGUAGES: &[&str] = &["es", "zh-CN"];

/// Puts `translated` in `into` where it says something.
fn replace(into: &mut String, translated: Option<&String>) {
    if let Some(text) = translated.filter(|t| !t.trim().is_empty()) {
        into.clone_from(text);
    }
}

/// A step's texts as a reader of one language reads them, borrowed: each its translation
/// gives, the rest in English.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepWords<'a> {
    pub title: &'a str,
    pub text: &'a str,
    pub question: Option<&'a str>,
    pub reveal: Option<&'a str>,
    pub goal: Option<&'a str>,
}

/// A translation for `lang`: under its own tag, else under a tag of the same language
/// (`es-MX` or `es-419` for `es`; `zh`, `zh-Hans` or `zh-SG` for `zh-CN`, but not
/// Traditional Chinese's `zh-TW`, `zh-HK` or `zh-Hant`).
fn translation<'a, T>(translations: &'a Translations<T>, lang: &str) -> Option<&'a T> {
    translations.get(lang).or_else(|| {
        (translations.iter())
            .find(|(tag, _)| same_language(tag, lang))
            .map(|(_, text)| text)
    })
}

/// `translated` where it says something, else `english`.
fn either<'a>(translated: Option<&'a String>, english: &'a str) -> &'a str {
    translated
        .map(String::as_str)
        .filter(|t| !t.trim().is_empty())
        .unwrap_or(english)
}

impl Step {
    /// The step's texts in `lang`.
    pub fn words(&self, lang: &str) -> StepWords<'_> {
        let own = translation(&self.translations, lang);
        let predict = self.predict.as_ref();
        StepWords {
            title: either(own.map(|o| &o.title), &self.title),
            text: either(own.map(|o| &o.text), &self.text),
            question: predict.map(|p| either(own.and_then(|o| o.question.as_ref()), &p.question)),
            reveal: predict.map(|p| either(own.and_then(|o| o.reveal.as_ref()), &p.reveal)),
            goal: (self.goal.as_ref()).map(|g| either(own.and_then(|o| o.goal.as_ref()), &g.text)),
        }
    }
}

impl Lesson {
    /// The lesson's title in `lang`.
    pub fn title_in(&self, lang: &str) -> &str {
        either(
            translation(&self.translations, lang).map(|o| &o.title),
            &self.title,
        )
    }

    /// The lesson's summary in `lang`.
    pub fn summary_in(&self, lang: &str) -> &str {
        either(
            translation(&self.translations, lang).map(|o| &o.summary),
            &self.summary,
        )
    }

    /// The lesson as a student reading `lang` sees it: each text its translation gives, the
    /// rest in English. English, or a language it has no word of, is the lesson itself.
    pub fn in_language(&self, lang: &str) -> Lesson {
        let mut lesson = self.clone();
        if let Some(own) = translation(&self.translations, lang) {
            replace(&mut lesson.title, Some(&own.title));
            replace(&mut lesson.summary, Some(&own.summary));
        }
        for step in &mut lesson.steps {
            let Some(own) = translation(&step.translations, lang).cloned() else {
                continue;
            };
            replace(&mut step.title, Some(&own.title));
            replace(&mut step.text, Some(&own.text));
            if let Some(predict) = &mut step.predict {
                replace(&mut predict.question, own.question.as_ref());
                replace(&mut predict.reveal, own.reveal.as_ref());
            }
            if let Some(goal) = &mut step.goal {
                replace(&mut goal.text, own.goal.as_ref());
            }
        }
        lesson
    }

    /// What the lesson does not say in `lang`: each text's path (`steps[2].goal`).
    pub fn missing_translations(&self, lang: &str) -> Vec<String> {
        let blank = |text: Option<&String>| text.is_none_or(|t| t.trim().is_empty());
        let mut missing = Vec::new();
        match translation(&self.translations, lang) {
            None => missing.extend(["title".to_string(), "summary".to_string()]),
            Some(own) => {
                for (field, text) in [("title", &own.title), ("summary", &own.summary)] {
                    if blank(Some(text)) {
                        missing.push(field.to_string());
                    }
                }
            }
        }
        for (k, step) in self.steps.iter().enumerate() {
            let own = translation(&step.translations, lang);
            let mut wanted = vec![
                ("title", own.map(|o| &o.title)),
                ("text", own.map(|o| &o.text)),
            ];
            if step.predict.is_some() {
                wanted.push(("predict.question", own.and_then(|o| o.question.as_ref())));
                wanted.push(("predict.reveal", own.and_then(|o| o.reveal.as_ref())));
            }
            if step.goal.is_some() {
                wanted.push(("goal.text", own.and_then(|o| o.goal.as_ref())));
            }
            missing.extend(
                (wanted.into_iter())
                    .filter(|(_, text)| blank(*text))
                    .map(|(field, _)| format!("steps[{k}].{field}")),
            );
        }
        missing
    }

    /// A translation's texts that have no English to translate (a question on a step
    /// without a prediction) or a tag that is no language tag.
    pub(super) fn translation_problems(&self) -> Vec<FieldError> {
        let mut errors = Vec::new();
        let tag_problem = |tag: &str, path: String| {
            let plausible = !tag.is_empty()
                && tag.len() <= 35
                && tag
                    .split('-')
                    .all(|p| !p.is_empty() && p.chars().all(|c| c.is_ascii_alphanumeric()));
            (!plausible).then(|| invalid(path, "must be a language tag such as es or zh-CN"))
        };
        for tag in self.translations.keys() {
            errors.extend(tag_problem(tag, format!("translations.{tag}")));
        }
        for (k, step) in self.steps.iter().enumerate() {
            for (tag, own) in &step.translations {
                let at = |field: &str| format!("steps[{k}].translations.{tag}.{field}");
                errors.extend(tag_problem(tag, format!("steps[{k}].translations.{tag}")));
                let orphan = [
                    ("question", own.question.is_some() && step.predict.is_none()),
                    ("reveal", own.reveal.is_some() && step.predict.is_none()),
                    ("goal", own.goal.is_some() && step.goal.is_none()),
                ];
                for (field, _) in orphan.iter().filter(|(_, orphan)| *orphan) {
                    let whose = if *field == "goal" {
                        "goal"
                    } else {
                        "prediction"
                    };
                    errors.push(invalid(
                        at(field),
                        format!("the step has no {whose} to translate"),
                    ));
                }
            }
        }
        errors
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::document::{LessonText, SHIPPED, StepText};

    fn lesson() -> Lesson {
        Lesson::from_json(SHIPPED[1].1).unwrap()
    }

    #[test]
    fn a_language_replaces_only_what_it_says() {
        let mut english = lesson();
        english.translations.clear();
        english.steps[0].translations.clear();
        english.steps[0].translations.insert(
            "es".into(),
            StepText {
                title: "Una ley conmutada".into(),
                text: "  ".into(),
                ..Default::default()
            },
        );
        let spanish = english.in_language("es");
        assert_eq!(spanish.steps[0].title, "Una ley conmutada");
        let words = english.steps[0].words("es");
        assert_eq!(
            (words.title, words.text),
            ("Una ley conmutada", english.steps[0].text.as_str())
        );
        assert_eq!(
            english.steps[0].words("zh-CN").title,
            english.steps[0].title
        );
        assert_eq!(spanish.steps[0].text, english.steps[0].text);
        assert_eq!(spanish.title, english.title);
        assert_eq!(english.in_language("en"), english);
        let missing = english.missing_translations("es");
        assert!(missing.contains(&"title".to_string()));
        assert!(missing.contains(&"steps[0].text".to_string()));
        assert!(!missing.contains(&"steps[0].title".to_string()));
    }

    #[test]
    fn a_question_without_a_prediction_is_refused_with_its_path() {
        let mut checked = lesson();
        let step = checked
            .steps
            .iter()
            .position(|s| s.predict.is_none())
            .unwrap();
        checked.steps[step].translations.insert(
            "es".into(),
            StepText {
                title: "t".into(),
                text: "t".into(),
                question: Some("¿?".into()),
                ..Default::default()
            },
        );
        checked.translations.insert(
            "not a tag".into(),
            LessonText {
                title: "t".into(),
                summary: "s".into(),
            },
        );
        let problems = checked.translation_problems();
        let paths: Vec<&str> = problems.iter().map(|p| p.path.as_str()).collect();
        assert!(
            paths.contains(&format!("steps[{step}].translations.es.question").as_str()),
            "{paths:?}"
        );
        assert!(paths.contains(&"translations.not a tag"), "{paths:?}");
    }
}
