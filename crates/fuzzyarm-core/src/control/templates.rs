//! The scripted law's starting points: a law a student knows, written as a script to change.

/// A script to start from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Template {
    /// Its name in links, lessons and on the command line.
    pub name: &'static str,
    pub label: &'static str,
    pub source: &'static str,
}

pub const TEMPLATES: [Template; 4] = [
    Template {
        name: "pd",
        label: "PD + gravity",
        source: include_str!("templates/pd.rhai"),
    },
    Template {
        name: "computed_torque",
        label: "computed torque with PID",
        source: include_str!("templates/computed_torque.rhai"),
    },
    Template {
        name: "sliding_mode",
        label: "sliding mode",
        source: include_str!("templates/sliding_mode.rhai"),
    },
    Template {
        name: "l2",
        label: "the paper's L2 law",
        source: include_str!("templates/l2.rhai"),
    },
];

/// The template called `name`.
pub fn template(name: &str) -> Option<&'static Template> {
    TEMPLATES.iter().find(|template| template.name == name)
}
