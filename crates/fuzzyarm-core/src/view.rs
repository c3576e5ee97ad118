//! The views an app shows, by name: the arm, each plot of [`PLOTS`], the metrics table, the
//! observer's inside and the lesson's panel. `#embed=` and a lesson's steps name them.

use crate::plots::{PLOTS, Plot};
use schemars::{JsonSchema, Schema, SchemaGenerator, json_schema};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::borrow::Cow;

/// A view an app shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum View {
    Arm,
    /// A plot of [`PLOTS`], by name.
    Plot(&'static str),
    Metrics,
    Observer,
    Lesson,
}

impl View {
    /// Every view, in this order: the arm, the plots, the metrics, the observer, the lesson.
    pub fn all() -> impl Iterator<Item = View> {
        std::iter::once(View::Arm)
            .chain(PLOTS.iter().map(|plot| View::Plot(plot.name)))
            .chain([View::Metrics, View::Observer, View::Lesson])
    }

    pub fn name(self) -> &'static str {
        match self {
            View::Arm => "arm",
            View::Plot(name) => name,
            View::Metrics => "metrics",
            View::Observer => "observer",
            View::Lesson => "lesson",
        }
    }

    pub fn from_name(name: &str) -> Option<View> {
        Self::all().find(|v| v.name() == name)
    }

    /// The plot it is (None: not a plot).
    pub fn plot(self) -> Option<&'static Plot> {
        match self {
            View::Plot(name) => crate::plots::plot(name),
            _ => None,
        }
    }

    /// What it shows, in a few words (the schema's descriptions).
    fn about(self) -> Cow<'static, str> {
        match self {
            View::Arm => "the arm, its desired pose and the end-effector trails".into(),
            View::Plot(_) => self.plot().map_or("".into(), |plot| plot.caption().into()),
            View::Metrics => "the metrics table".into(),
            View::Observer => "inside the fuzzy observer".into(),
            View::Lesson => "the lesson's panel".into(),
        }
    }

    /// Every view's name, for an error.
    pub fn names() -> String {
        Self::all().map(View::name).collect::<Vec<_>>().join(", ")
    }
}

impl Serialize for View {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.name())
    }
}

/// Every view's name, for serde's error about an unknown one.
fn all_names() -> &'static [&'static str] {
    static NAMES: std::sync::OnceLock<Vec<&'static str>> = std::sync::OnceLock::new();
    NAMES.get_or_init(|| View::all().map(View::name).collect())
}

impl<'de> Deserialize<'de> for View {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let name = String::deserialize(deserializer)?;
        View::from_name(&name).ok_or_else(|| serde::de::Error::unknown_variant(&name, all_names()))
    }
}

impl JsonSchema for View {
    fn schema_name() -> Cow<'static, str> {
        "View".into()
    }

    fn json_schema(_: &mut SchemaGenerator) -> Schema {
        let alternatives: Vec<serde_json::Value> = View::all()
            .map(|view| {
                serde_json::json!({
                    "description": view.about(),
                    "type": "string",
                    "const": view.name(),
                })
            })
            .collect();
        json_schema!({
            "description": "A view an app shows: the arm, one of the plots, the metrics table, \
                            the observer's inside, the lesson's own panel. The names are those \
                            of `#embed=`.",
            "oneOf": alternatives,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn views_go_by_name_both_ways_and_every_plot_is_one() {
        for view in View::all() {
            assert_eq!(View::from_name(view.name()), Some(view));
            let json = serde_json::to_string(&view).unwrap();
            assert_eq!(serde_json::from_str::<View>(&json).unwrap(), view);
        }
        assert_eq!(View::all().filter_map(View::plot).count(), PLOTS.len());
        let error = serde_json::from_str::<View>("\"velocty\"").unwrap_err();
        assert!(
            error
                .to_string()
                .starts_with("unknown variant `velocty`, expected one of `arm`, `error`"),
            "{error}"
        );
    }
}
