//! The URDF files an arm may name: the shipped robots (`assets/robots/`, embedded at build
//! time), and files a front end has read and registered under their names (the CLI's
//! `--urdf FILE`, a configuration naming a file beside it).

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

/// File name and text of every shipped robot.
pub const ROBOTS: &[(&str, &str)] = &[
    (
        "ur5_robot.urdf",
        include_str!("../../../assets/robots/ur5_robot.urdf"),
    ),
    (
        "panda.urdf",
        include_str!("../../../assets/robots/panda.urdf"),
    ),
];

fn registered() -> &'static Mutex<HashMap<String, String>> {
    static FILES: OnceLock<Mutex<HashMap<String, String>>> = OnceLock::new();
    FILES.get_or_init(Default::default)
}

/// Makes `text` the URDF that the name `name` stands for in this process.
pub fn register(name: &str, text: String) {
    if let Ok(mut files) = registered().lock() {
        files.insert(name.to_string(), text);
    }
}

/// Whether `source` is a URDF document itself rather than the name of one.
pub fn is_inline(source: &str) -> bool {
    source.trim_start().starts_with('<')
}

/// The URDF text `source` stands for: itself when inline, a registered file, or a shipped robot.
pub fn text(source: &str) -> Option<String> {
    if is_inline(source) {
        return Some(source.to_string());
    }
    if let Some(text) = registered()
        .lock()
        .ok()
        .and_then(|files| files.get(source).cloned())
    {
        return Some(text);
    }
    ROBOTS
        .iter()
        .find(|(name, _)| *name == source)
        .map(|(_, text)| (*text).to_string())
}

/// The shipped robots' file names, for messages.
pub fn shipped_names() -> String {
    ROBOTS
        .iter()
        .map(|(name, _)| *name)
        .collect::<Vec<_>>()
        .join(", ")
}
