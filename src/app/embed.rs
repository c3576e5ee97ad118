//! The embedded page, `#embed=arm,error`: only the named views, under a minimal transport bar,
//! for an iframe in slides or a course page.

use std::fmt;

/// A view an embedded page can show (a lesson's step names them too).
pub use crate::lesson::View;

/// The known views' names, for the errors.
fn known() -> String {
    View::ALL.map(View::name).join(", ")
}
/// Why an `#embed=` list was not taken.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum EmbedError {
    #[error("#embed: unknown view '{0}'; the views are {known}", known = known())]
    Unknown(String),
    #[error("#embed: no view named; the views are {known}", known = known())]
    Empty,
}

/// The views of an embedded page, in the order given, each once.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Embed {
    pub views: Vec<View>,
}

impl Embed {
    /// Parses `arm,error` (names separated by commas, spaces ignored).
    pub fn parse(text: &str) -> Result<Self, EmbedError> {
        let mut views = Vec::new();
        for name in text.split(',').map(str::trim).filter(|n| !n.is_empty()) {
            let view =
                View::from_name(name).ok_or_else(|| EmbedError::Unknown(name.to_string()))?;
            if !views.contains(&view) {
                views.push(view);
            }
        }
        if views.is_empty() {
            return Err(EmbedError::Empty);
        }
        Ok(Self { views })
    }

    pub fn shows(&self, view: View) -> bool {
        self.views.contains(&view)
    }

    /// Which of the plot column's plots are shown.
    pub fn plots(&self) -> [bool; super::plots_ui::PLOT_COUNT] {
        Self::plots_of(&self.views)
    }

    /// Which of the plot column's plots `views` name.
    pub fn plots_of(views: &[View]) -> [bool; super::plots_ui::PLOT_COUNT] {
        let mut shown = [false; super::plots_ui::PLOT_COUNT];
        for index in views.iter().filter_map(|v| v.plot()) {
            shown[index] = true;
        }
        shown
    }

    pub fn has_plots(&self) -> bool {
        self.views.iter().any(|v| v.plot().is_some())
    }
}

impl fmt::Display for Embed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let names: Vec<&str> = self.views.iter().map(|v| v.name()).collect();
        write!(f, "{}", names.join(","))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_embed_list_parses_in_order_once_each_or_names_the_unknown_view() {
        let embed = Embed::parse(" arm, error ,arm,bound").unwrap();
        assert_eq!(embed.views, [View::Arm, View::Error, View::Bound]);
        assert_eq!(embed.to_string(), "arm,error,bound");
        assert_eq!(embed.plots(), [true, false, false, false, true]);
        assert!(embed.has_plots() && embed.shows(View::Arm) && !embed.shows(View::Metrics));
        assert_eq!(
            Embed::parse("arm,velocty"),
            Err(EmbedError::Unknown("velocty".into()))
        );
        assert_eq!(Embed::parse(" , "), Err(EmbedError::Empty));
        assert!(!Embed::parse("metrics").unwrap().has_plots());
    }
}
