//! README and the pages under `docs/` against the code: every path they give exists, every
//! `module::item` they name is defined, and README's table of tunable fields is the one
//! `fuzzyarm parameters` prints.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// README.md and every Markdown page under docs/.
fn pages() -> Vec<(PathBuf, String)> {
    let mut files = vec![root().join("README.md")];
    for entry in std::fs::read_dir(root().join("docs")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "md") {
            files.push(path);
        }
    }
    files
        .into_iter()
        .map(|path| {
            let text = std::fs::read_to_string(&path).unwrap();
            (path, text)
        })
        .collect()
}

/// Words of `text` split at what cannot be in a path or a Rust path.
fn words(text: &str) -> impl Iterator<Item = &str> {
    text.split(|c: char| !(c.is_ascii_alphanumeric() || "_-./:".contains(c)))
        .map(|w| w.trim_end_matches(['.', ':']))
        .filter(|w| !w.is_empty())
}

const EXTENSIONS: [&str; 14] = [
    "rs", "md", "json", "mjs", "js", "sh", "py", "toml", "html", "wgsl", "png", "svg", "txt",
    "lock",
];

/// Whether `word` reads as a file or directory of the repository (not a URL, an absolute path,
/// a build output, a placeholder or a unit like `rad/s`).
fn is_path(word: &str) -> bool {
    let extension = word.rsplit_once('.').map(|(_, e)| e);
    let file = extension.is_some_and(|e| EXTENSIONS.contains(&e));
    let directory = word.ends_with('/') && word.chars().any(|c| c.is_ascii_alphabetic());
    let placeholder = word
        .split(['/', '.', '-'])
        .any(|part| part.len() > 1 && part.chars().all(|c| c.is_ascii_uppercase()));
    (file || directory)
        && !word.contains("://")
        && !word.starts_with('/')
        && !word.starts_with('.')
        && !placeholder
        && !["dist/", "target/", "node_modules/"]
            .iter()
            .any(|generated| word.starts_with(generated))
}

/// Every file name of the repository's sources and docs, for a name given without its folder.
fn file_names() -> BTreeSet<String> {
    let mut names = BTreeSet::new();
    let mut stack = vec![root().to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            if ["target", "node_modules", ".git", "dist"].contains(&name.as_str()) {
                continue;
            }
            if path.is_dir() {
                stack.push(path);
            } else {
                names.insert(name);
            }
        }
    }
    names
}

/// Asserts that `missing_in` finds nothing missing in any page, else lists each as `page: name`
/// under `what`.
#[track_caller]
fn assert_none_missing(what: &str, missing_in: impl for<'t> Fn(&Path, &'t str) -> Vec<&'t str>) {
    let pages = pages();
    let mut missing = Vec::new();
    for (page, text) in &pages {
        for name in missing_in(page, text) {
            missing.push(format!("{}: {name}", page.display()));
        }
    }
    assert!(missing.is_empty(), "{what}:\n{}", missing.join("\n"));
}

#[test]
fn every_path_the_pages_give_exists() {
    let names = file_names();
    assert_none_missing("paths that do not exist", |page, text| {
        words(text)
            .filter(|w| is_path(w))
            .filter(|word| {
                // From the root, as the pages name files, or from the page (a Markdown link).
                let exists = if word.contains('/') {
                    root().join(word).exists()
                        || page.parent().is_some_and(|d| d.join(word).exists())
                } else {
                    names.contains(*word)
                };
                !exists
            })
            .collect()
    });
}

/// The Rust sources' defined names: functions, types, constants, statics, modules, macros.
fn defined_names() -> BTreeSet<String> {
    let mut names: BTreeSet<String> = ["fuzzyarm", "fuzzyarm_core", "fuzzyarm_tune"]
        .map(String::from)
        .into();
    let mut stack = vec![root().join("src"), root().join("crates")];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
                continue;
            }
            if path.extension().is_none_or(|e| e != "rs") {
                continue;
            }
            let text = std::fs::read_to_string(&path).unwrap();
            names.insert(path.file_stem().unwrap().to_string_lossy().into_owned());
            let mut tokens = text.split(|c: char| !(c.is_alphanumeric() || c == '_' || c == '!'));
            let mut previous = "";
            for token in tokens.by_ref() {
                if token.is_empty() {
                    continue;
                }
                if [
                    "fn",
                    "struct",
                    "enum",
                    "trait",
                    "const",
                    "static",
                    "type",
                    "mod",
                    "macro_rules!",
                ]
                .contains(&previous)
                {
                    names.insert(token.to_string());
                }
                previous = token;
            }
        }
    }
    names
}

#[test]
fn every_rust_path_the_pages_name_is_defined() {
    let defined = defined_names();
    assert_none_missing("names that are not defined", |_, text| {
        // Inside backticks only: prose has no `a::b`.
        text.split('`')
            .skip(1)
            .step_by(2)
            .filter(|quoted| quoted.contains("::") && !quoted.contains(' '))
            .filter(|quoted| {
                let path = quoted.trim_end_matches("()").trim_end_matches('!');
                let segments: Vec<&str> = path.split("::").collect();
                let rusty = segments
                    .iter()
                    .all(|s| !s.is_empty() && s.chars().all(|c| c.is_alphanumeric() || c == '_'));
                rusty && segments.iter().any(|s| !defined.contains(*s))
            })
            .collect()
    });
}

#[test]
fn readme_s_table_of_tunable_fields_is_the_tuners() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let start = readme
        .find("<!-- tunable: fuzzyarm parameters -->\n")
        .expect("README has the tunable fields' table");
    let table = &readme[start..];
    let table = &table[table.find('\n').unwrap() + 1..table.find("<!-- /tunable -->").unwrap()];
    assert_eq!(
        table,
        fuzzyarm_tune::tunable_table(),
        "README's table differs: paste `cargo run -- parameters` into it"
    );
}

#[test]
fn readme_is_short_enough_to_read() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let lines = readme.lines().count();
    assert!(
        lines <= 350,
        "README has {lines} lines: the history of measurements belongs in docs/performance.md"
    );
}

/// The checks themselves: what counts as a path.
#[test]
fn paths_are_told_from_units_urls_and_placeholders() {
    for path in [
        "src/app/mod.rs",
        "docs/",
        "Trunk.toml",
        "tests/snapshots/main_view.png",
    ] {
        assert!(is_path(path), "{path}");
    }
    for other in [
        "rad/s",
        "N",
        "https://example.org/a.html",
        "/path/to/site/",
        "dist/index.html",
        "assets/lessons/NAME.json",
        "1/2",
        "1/",
    ] {
        assert!(!is_path(other), "{other}");
    }
}
