//! The shipped catalogue: one Fluent file per area of the app and language, built into the
//! binary (about 100 KiB for all three), and checks that every language has every message.

use super::language::Lang;
use fluent_bundle::{FluentArgs, FluentBundle, FluentResource, FluentValue};
use fluent_syntax::ast;
use std::collections::{BTreeMap, BTreeSet};

/// One area's file in each language, in [`Lang::ALL`]'s order.
pub struct Area {
    pub name: &'static str,
    pub sources: [&'static str; 3],
}

macro_rules! area {
    ($name:literal) => {
        Area {
            name: $name,
            sources: [
                include_str!(concat!("../../../assets/lang/en/", $name, ".ftl")),
                include_str!(concat!("../../../assets/lang/es/", $name, ".ftl")),
                include_str!(concat!("../../../assets/lang/zh-CN/", $name, ".ftl")),
            ],
        }
    };
}

/// Every area's files: `assets/lang/<language>/<area>.ftl`.
pub const AREAS: &[Area] = &[
    area!("common"),
    area!("controls"),
    area!("views"),
    area!("workbench"),
    area!("teaching"),
    area!("lab"),
    area!("access"),
];

/// Each language's messages, read.
pub struct Catalogue {
    bundles: Vec<FluentBundle<FluentResource>>,
    /// What did not read: a file's syntax, a key given twice.
    pub problems: Vec<String>,
}

impl Catalogue {
    /// The shipped files.
    pub fn shipped() -> Self {
        let mut problems = Vec::new();
        let bundles = Lang::ALL
            .iter()
            .enumerate()
            .map(|(index, lang)| {
                let mut bundle = FluentBundle::new(vec![lang.code().parse().unwrap_or_default()]);
                // Fluent wraps each variable in Unicode isolation marks for mixed scripts;
                // egui's fonts draw them as boxes, and no message here mixes directions.
                bundle.set_use_isolating(false);
                for area in AREAS {
                    let file = format!("assets/lang/{}/{}.ftl", lang.code(), area.name);
                    let resource = FluentResource::try_new(area.sources[index].to_string())
                        .unwrap_or_else(|(resource, errors)| {
                            problems.extend(errors.iter().map(|e| format!("{file}: {e:?}")));
                            resource
                        });
                    if let Err(errors) = bundle.add_resource(resource) {
                        problems.extend(errors.iter().map(|e| format!("{file}: {e}")));
                    }
                }
                bundle
            })
            .collect();
        if !problems.is_empty() {
            log::warn!("the catalogue: {}", problems.join("; "));
        }
        Self { bundles, problems }
    }

    fn bundle(&self, lang: Lang) -> Option<&FluentBundle<FluentResource>> {
        let index = Lang::ALL.iter().position(|l| *l == lang)?;
        self.bundles.get(index)
    }

    /// The message `key` in `lang`, else in English, else the key itself.
    pub fn format(&self, lang: Lang, key: &str, args: &[(&str, FluentValue<'_>)]) -> String {
        let fluent_args = (!args.is_empty()).then(|| {
            let mut fluent_args = FluentArgs::with_capacity(args.len());
            for (name, value) in args {
                fluent_args.set(*name, value.clone());
            }
            fluent_args
        });
        for bundle in [self.bundle(lang), self.bundle(Lang::En)]
            .into_iter()
            .flatten()
        {
            if let Some(pattern) = bundle.get_message(key).and_then(|m| m.value()) {
                let mut errors = Vec::new();
                let text = bundle.format_pattern(pattern, fluent_args.as_ref(), &mut errors);
                if !errors.is_empty() {
                    log::warn!("{key} in {}: {errors:?}", lang.code());
                }
                return text.into_owned();
            }
        }
        key.to_string()
    }
}

/// Each message of a language and the variables it reads, by key.
pub fn messages(lang: Lang) -> BTreeMap<String, BTreeSet<String>> {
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
pub fn differences(lang: Lang) -> Vec<String> {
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
