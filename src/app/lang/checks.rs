//! The catalogue against the code and the font: every key the app asks for is in English,
//! every English message is in every language with the same variables, nothing in English
//! goes unused, and the Chinese font draws every character the catalogue and lessons use.

use super::names::{self, controller_key, field_key, metric_key, plot_key, template_key};
use super::{AREAS, Catalogue, Lang};
use fluent_bundle::FluentResource;
use fluent_syntax::ast;
use std::collections::BTreeMap;
use std::collections::BTreeSet;
use std::path::Path;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Every Rust file under `dir`.
fn sources(dir: &Path, into: &mut Vec<(String, String)>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            sources(&path, into);
        } else if path.extension().is_some_and(|e| e == "rs") {
            let text = std::fs::read_to_string(&path).unwrap();
            into.push((path.display().to_string(), text));
        }
    }
}

/// The keys `tr!("...")` asks for, with where.
fn asked_keys() -> Vec<(String, String)> {
    let mut files = Vec::new();
    sources(&Path::new(ROOT).join("src/app"), &mut files);
    let mut keys = Vec::new();
    // This file's own `tr!(` are in its code and comments, asking for nothing.
    for (path, text) in files
        .into_iter()
        .filter(|(path, _)| !path.ends_with("lang/checks.rs"))
    {
        // `tr!(` then the key's literal, maybe on the next line (rustfmt breaks long calls).
        for (at, _) in text.match_indices("tr!(") {
            let Some(rest) = text[at + 4..].trim_start().strip_prefix('"') else {
                continue;
            };
            let key = rest.split('"').next().unwrap_or_default();
            let line = text[..at].lines().count();
            keys.push((key.to_string(), format!("{path}:{line}")));
        }
    }
    keys
}

/// The keys the code builds from the core's tables.
fn table_keys() -> BTreeSet<String> {
    let mut keys = BTreeSet::new();
    keys.extend(crate::control::ControllerKind::EVERY.map(controller_key));
    for field in crate::tunable::TUNABLE {
        keys.extend(["name", "label", "help"].map(|part| field_key(field.path, part)));
    }
    for template in crate::control::templates::TEMPLATES {
        keys.insert(template_key(template.name));
    }
    let views = crate::view::View::all().filter(|view| view.plot().is_none());
    keys.extend(views.map(names::view_key));
    keys.extend(crate::presets::names().map(names::preset_key));
    for plot in crate::plots::PLOTS {
        keys.extend(["label", "title"].map(|part| plot_key(plot.name, part)));
    }
    for metric in crate::metrics::METRICS {
        keys.extend(["label", "column", "about"].map(|part| metric_key(metric.key, part)));
    }
    keys.extend(super::messages::claim_keys());
    keys
}

#[test]
fn every_file_reads_and_no_key_is_given_twice() {
    assert_eq!(Catalogue::shipped().problems, Vec::<String>::new());
}

#[test]
fn every_language_has_every_english_message_with_its_variables() {
    let found: Vec<String> = [Lang::Es, Lang::ZhCn]
        .into_iter()
        .flat_map(differences)
        .collect();
    assert!(
        found.is_empty(),
        "{} differences:\n{}",
        found.len(),
        found.join("\n")
    );
}

#[test]
fn every_key_the_app_asks_for_is_in_english() {
    let english = messages(Lang::En);
    let missing: Vec<String> = (asked_keys().into_iter())
        .filter(|(key, _)| !english.contains_key(key))
        .map(|(key, at)| format!("{at}: {key}"))
        .chain(
            table_keys()
                .into_iter()
                .filter(|key| !english.contains_key(key)),
        )
        .collect();
    assert!(
        missing.is_empty(),
        "not in assets/lang/en:\n{}",
        missing.join("\n")
    );
}

#[test]
fn every_english_message_is_asked_for() {
    let asked: BTreeSet<String> = asked_keys().into_iter().map(|(key, _)| key).collect();
    let tables = table_keys();
    let unused: Vec<String> = (messages(Lang::En).into_keys())
        .filter(|key| !asked.contains(key) && !tables.contains(key))
        .collect();
    assert!(
        unused.is_empty(),
        "in the catalogue, asked for nowhere:\n{}",
        unused.join("\n")
    );
}

/// The catalogue's English of the core's tables is the core's own, word for word: the CLI,
/// README and the app say the same.
#[test]
fn the_tables_english_is_the_cores() {
    super::set(Lang::En);
    let mut differ = Vec::new();
    let mut compare = |what: String, ours: String, core: &str| {
        if ours != core {
            differ.push(format!("{what}: {ours:?} against the core's {core:?}"));
        }
    };
    for kind in crate::control::ControllerKind::EVERY {
        compare(controller_key(kind), names::controller(kind), kind.label());
    }
    for field in crate::tunable::TUNABLE {
        compare(field.path.into(), names::field_name(field), field.name);
        compare(field.path.into(), names::field_label(field), field.label);
        compare(field.path.into(), names::field_help(field), field.help);
    }
    for plot in crate::plots::PLOTS {
        compare(plot.name.into(), names::plot_label(plot), plot.label);
        compare(plot.name.into(), names::plot_title(plot), plot.title);
    }
    for metric in crate::metrics::METRICS {
        compare(metric.key.into(), names::metric_label(metric), metric.label);
        compare(
            metric.key.into(),
            names::metric_column(metric),
            metric.column,
        );
        compare(metric.key.into(), names::metric_about(metric), metric.about);
    }
    for template in crate::control::templates::TEMPLATES {
        compare(
            template.name.into(),
            names::template_label(&template),
            template.label,
        );
    }
    assert!(differ.is_empty(), "{}", differ.join("\n"));
}

#[test]
fn a_message_is_in_the_threads_language_and_falls_back_to_english() {
    super::set(Lang::Es);
    let spanish = super::text("controls-language");
    super::set(Lang::ZhCn);
    let chinese = super::text("controls-language");
    super::set(Lang::En);
    let english = super::text("controls-language");
    assert_eq!(english, "Language");
    assert!(spanish != english && chinese != english && spanish != chinese);
    let catalogue = Catalogue::shipped();
    assert_eq!(
        catalogue.format(Lang::Es, "no-such-key", &[]),
        "no-such-key"
    );
}

/// Every character of a Chinese text outside what egui's own fonts draw (CJK and full-width).
fn chinese_characters() -> BTreeSet<char> {
    let mut text = String::new();
    for area in super::AREAS {
        text.push_str(area.sources[2]);
    }
    for (_, json) in crate::lesson::SHIPPED {
        let lesson = crate::lesson::Lesson::from_json(json).unwrap();
        let chinese = lesson.in_language("zh-CN");
        text.push_str(&serde_json::to_string(&chinese).unwrap());
    }
    text.chars().filter(|c| u32::from(*c) > 0x2E7F).collect()
}

#[test]
fn the_chinese_font_draws_every_character_the_catalogue_and_the_lessons_use() {
    let bytes =
        std::fs::read(Path::new(ROOT).join("assets/fonts/NotoSansSC-fuzzyarm.otf")).unwrap();
    let face = ttf_parser::Face::parse(&bytes, 0).unwrap();
    let wanted = chinese_characters();
    // The catalogue is in Chinese: there is something to draw.
    assert!(wanted.len() > 100, "{} characters", wanted.len());
    let lacking: String = wanted
        .iter()
        .filter(|c| face.glyph_index(**c).is_none())
        .collect();
    assert!(
        lacking.is_empty(),
        "run scripts/font-subset.py; the font lacks {lacking}"
    );
}

#[test]
fn the_language_menu_draws_every_languages_own_name() {
    let bytes = std::fs::read(Path::new(ROOT).join("assets/fonts/NotoSansSC-endonym.otf")).unwrap();
    let face = ttf_parser::Face::parse(&bytes, 0).unwrap();
    let names: String = Lang::ALL.iter().map(|lang| lang.endonym()).collect();
    let lacking: String = (names.chars())
        .filter(|c| u32::from(*c) > 0x2E7F && face.glyph_index(*c).is_none())
        .collect();
    assert!(
        lacking.is_empty(),
        "run scripts/font-subset.py; the menu's font lacks {lacking}"
    );
}

/// Each message of a language and the variables it reads, by key.
fn messages(lang: Lang) -> BTreeMap<String, BTreeSet<String>> {
    let index = Lang::ALL.iter().position(|l| *l == lang).unwrap_or(0);
    let mut found = BTreeMap::new();
    for area in AREAS {
        let resource = match FluentResource::try_new(area.sources[index].to_string()) {
            Ok(resource) | Err((resource, _)) => resource,
        };
        for entry in resource.entries() {
            if let ast::Entry::Message(message) = entry {
                let mut variables = BTreeSet::new();
                if let Some(pattern) = &message.value {
                    pattern_variables(pattern, &mut variables);
                }
                found.insert(message.id.name.to_string(), variables);
            }
        }
    }
    found
}

fn pattern_variables(pattern: &ast::Pattern<&str>, into: &mut BTreeSet<String>) {
    for element in &pattern.elements {
        if let ast::PatternElement::Placeable { expression } = element {
            expression_variables(expression, into);
        }
    }
}

fn expression_variables(expression: &ast::Expression<&str>, into: &mut BTreeSet<String>) {
    match expression {
        ast::Expression::Inline(inline) => inline_variables(inline, into),
        ast::Expression::Select { selector, variants } => {
            inline_variables(selector, into);
            for variant in variants {
                pattern_variables(&variant.value, into);
            }
        }
    }
}

fn inline_variables(inline: &ast::InlineExpression<&str>, into: &mut BTreeSet<String>) {
    match inline {
        ast::InlineExpression::VariableReference { id } => {
            into.insert(id.name.to_string());
        }
        ast::InlineExpression::Placeable { expression } => expression_variables(expression, into),
        ast::InlineExpression::FunctionReference { arguments, .. } => {
            for argument in &arguments.positional {
                inline_variables(argument, into);
            }
        }
        _ => {}
    }
}

/// What differs between English and `lang`: keys missing or extra, variables not the same.
fn differences(lang: Lang) -> Vec<String> {
    let english = messages(Lang::En);
    let other = messages(lang);
    let code = lang.code();
    let mut found = Vec::new();
    for (key, variables) in &english {
        match other.get(key) {
            None => found.push(format!("{code}: `{key}` is missing")),
            Some(theirs) if theirs != variables => found.push(format!(
                "{code}: `{key}` reads {theirs:?}, English reads {variables:?}"
            )),
            Some(_) => {}
        }
    }
    for key in other.keys().filter(|key| !english.contains_key(*key)) {
        found.push(format!("{code}: `{key}` is not in English"));
    }
    found
}
