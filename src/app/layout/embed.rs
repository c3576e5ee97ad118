//! The embedded page, `#embed=arm,error`: only the named views, under a minimal transport bar,
//! for an iframe in slides or a course page.

use crate::app::error::EmbedError;
use crate::view::View;
use std::fmt;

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
        assert_eq!(
            embed.views,
            [View::Arm, View::Plot("error"), View::Plot("bound")]
        );
        assert_eq!(embed.to_string(), "arm,error,bound");
        assert!(embed.shows(View::Arm) && !embed.shows(View::Metrics));
        assert_eq!(
            Embed::parse("arm,velocty"),
            Err(EmbedError::Unknown("velocty".into()))
        );
        assert_eq!(Embed::parse(" , "), Err(EmbedError::Empty));
    }
}
