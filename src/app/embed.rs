//! The embedded page, `#embed=arm,error`: only the named views, under a minimal transport bar,
//! for an iframe in slides or a course page.

use std::fmt;

/// A view an embedded page can show.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum View {
    Arm,
    Error,
    Velocity,
    Torque,
    Disturbance,
    Bound,
    Metrics,
    Observer,
}

impl View {
    pub const ALL: [View; 8] = [
        View::Arm,
        View::Error,
        View::Velocity,
        View::Torque,
        View::Disturbance,
        View::Bound,
        View::Metrics,
        View::Observer,
    ];

    /// The name in `#embed=`.
    pub fn name(self) -> &'static str {
        match self {
            View::Arm => "arm",
            View::Error => "error",
            View::Velocity => "velocity",
            View::Torque => "torque",
            View::Disturbance => "disturbance",
            View::Bound => "bound",
            View::Metrics => "metrics",
            View::Observer => "observer",
        }
    }

    /// The plot it is, in the plot column's order (None: not a plot).
    pub fn plot(self) -> Option<usize> {
        match self {
            View::Error => Some(0),
            View::Velocity => Some(1),
            View::Torque => Some(2),
            View::Disturbance => Some(3),
            View::Bound => Some(4),
            View::Arm | View::Metrics | View::Observer => None,
        }
    }
}

/// Why an `#embed=` list was not taken.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum EmbedError {
    #[error(
        "#embed: unknown view '{0}'; the views are arm, error, velocity, torque, disturbance, bound, metrics"
    )]
    Unknown(String),
    #[error(
        "#embed: no view named; the views are arm, error, velocity, torque, disturbance, bound, metrics"
    )]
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
            let view = View::ALL
                .into_iter()
                .find(|v| v.name() == name)
                .ok_or_else(|| EmbedError::Unknown(name.to_string()))?;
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
        let mut shown = [false; super::plots_ui::PLOT_COUNT];
        for index in self.views.iter().filter_map(|v| v.plot()) {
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
