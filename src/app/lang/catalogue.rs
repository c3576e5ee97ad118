//! The shipped catalogue: one Fluent file per area of the app and language, built into the
//! binary (about 150 KiB for all three).

use super::language::Lang;
use fluent_bundle::{FluentArgs, FluentBundle, FluentResource, FluentValue};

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
