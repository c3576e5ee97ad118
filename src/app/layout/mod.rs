//! Which views a page shows and where: one plain value computed from the `#embed=` list, the
//! lesson's step and the screen, then placed by `Views::show`; what surrounds the views
//! ([`shell::Shell`]); where they drew ([`rects`]).

pub mod embed;
pub mod rects;
pub mod shell;

use self::embed::Embed;
use crate::app::lang::tr;
use crate::lesson::Step;
use crate::plots::{PLOTS, Plot};
use crate::view::View;
use eframe::egui;

/// Below this width (points) the whole app is one column: a phone.
pub const NARROW_WIDTH: f32 = 700.0;
/// A screen taller than wide and below this width is one column too: a tablet in portrait
/// (768 to 834 points), where the side panels would leave the views a strip.
pub const PORTRAIT_WIDTH: f32 = 1000.0;

/// Whether a screen of `size` points gets the one-column layout.
pub fn is_narrow(size: egui::Vec2) -> bool {
    size.x < NARROW_WIDTH || (size.y > size.x && size.x < PORTRAIT_WIDTH)
}

/// What opens over a narrow screen's views from its bottom bar.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sheet {
    Controls,
    Lesson,
    /// The rest of the whole app's bar.
    Menu,
}

impl Sheet {
    /// Its name in the page status and the browser test's rects (English).
    pub fn label(self) -> &'static str {
        match self {
            Sheet::Controls => "Controls",
            Sheet::Lesson => "Lesson",
            Sheet::Menu => "Menu",
        }
    }

    /// Its name as its tab and its title show it.
    pub fn title(self) -> String {
        match self {
            Sheet::Controls => tr!("views-sheet-controls"),
            Sheet::Lesson => tr!("views-sheet-lesson"),
            Sheet::Menu => tr!("views-sheet-menu"),
        }
    }
}

/// Where a view goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Place {
    /// A panel beside the central views (at the right; the metrics at the bottom).
    Side,
    /// The central panel, the view alone.
    Centre,
}

/// The views of one frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// The embedded page's bar (play, reset, the time, a link) instead of the top bar.
    pub embedded: bool,
    /// The controls at the left, and the workbench's windows.
    pub whole_app: bool,
    pub arm: bool,
    /// The plots shown, in the column's order.
    pub plots: Vec<&'static Plot>,
    /// A lesson's step chose the plots (the user's choice waits until it is closed).
    pub plots_by_step: bool,
    pub lesson: Option<Place>,
    /// The observer's view as a panel (an embedded page; the whole app has a window).
    pub observer: Option<Place>,
    pub metrics: Option<Place>,
    /// The views the lesson's step points at.
    pub highlighted: Vec<View>,
    /// One column (the whole app on a narrow screen): a compact bar, the views stacked and
    /// scrolling, the controls and the lesson in sheets.
    pub narrow: bool,
}

impl Layout {
    /// The whole app (with the lesson's step, if one is open, and the plots the user chose
    /// by name), or an embedded page's views.
    pub fn new(embed: Option<&Embed>, step: Option<&Step>, chosen: &[&'static str]) -> Self {
        let highlighted = step.map_or_else(Vec::new, |s| s.highlight.clone());
        let Some(embed) = embed else {
            // The whole app: a step's `show` chooses the plots, else the user; the rest is
            // always there.
            let shown = step.map(|s| s.show.as_slice()).unwrap_or_default();
            let plots = if shown.is_empty() {
                PLOTS.iter().filter(|p| chosen.contains(&p.name)).collect()
            } else {
                plots_of(shown)
            };
            return Self {
                embedded: false,
                whole_app: true,
                arm: true,
                plots,
                plots_by_step: !shown.is_empty(),
                lesson: step.map(|_| Place::Side),
                observer: None,
                metrics: Some(Place::Side),
                highlighted,
                narrow: false,
            };
        };
        let (arm, plots) = (embed.shows(View::Arm), plots_of(&embed.views));
        let observer = embed.shows(View::Observer);
        let metrics = embed.shows(View::Metrics);
        let central = arm || !plots.is_empty();
        let others = central || observer || metrics;
        Self {
            embedded: true,
            whole_app: false,
            arm,
            lesson: embed.shows(View::Lesson).then_some(if others {
                Place::Side
            } else {
                Place::Centre
            }),
            observer: observer.then_some(if central { Place::Side } else { Place::Centre }),
            metrics: metrics.then_some(if central || observer {
                Place::Side
            } else {
                Place::Centre
            }),
            plots,
            plots_by_step: false,
            highlighted,
            narrow: false,
        }
    }

    /// The whole app in one column on a narrow screen of `size` points ([`is_narrow`]); an
    /// embedded page keeps its own layout (an iframe names the few views it has room for).
    pub fn for_screen(mut self, size: egui::Vec2) -> Self {
        self.narrow = self.whole_app && is_narrow(size);
        self
    }

    /// The whole app with its lesson panel, to list a lesson's problems while none is open.
    pub fn with_lesson_panel(mut self) -> Self {
        if self.whole_app && self.lesson.is_none() {
            self.lesson = Some(Place::Side);
        }
        self
    }

    /// Whether the plot column is drawn: always in the whole app (its choices and the
    /// timeline stay when every plot is hidden), in an embedded page when it names a plot.
    pub fn plot_column(&self) -> bool {
        self.whole_app || !self.plots.is_empty()
    }

    /// Whether the arm view or the plot column is shown: what Record records, and Save PNG's
    /// "arm and plots".
    pub fn shows_arm_or_plots(&self) -> bool {
        self.arm || self.plot_column()
    }

    /// The views shown, as a lesson's `show` names them: what a recorded step keeps.
    pub fn shown_views(&self) -> Vec<View> {
        let mut views = Vec::new();
        if self.arm {
            views.push(View::Arm);
        }
        views.extend(self.plots.iter().map(|plot| View::Plot(plot.name)));
        if self.metrics.is_some() {
            views.push(View::Metrics);
        }
        views.push(View::Lesson);
        views
    }

    pub fn highlights(&self, view: View) -> bool {
        self.highlighted.contains(&view)
    }

    /// The names of the plots the step points at.
    pub fn highlighted_plots(&self) -> Vec<&'static str> {
        self.highlighted
            .iter()
            .filter_map(|v| v.plot().map(|plot| plot.name))
            .collect()
    }
}

/// The plots `views` name, in the column's order.
fn plots_of(views: &[View]) -> Vec<&'static Plot> {
    PLOTS
        .iter()
        .filter(|plot| views.contains(&View::Plot(plot.name)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn embed(views: &str) -> Layout {
        Layout::new(Some(&Embed::parse(views).unwrap()), None, &[])
    }

    /// The plots the whole app shows from the start.
    fn shown() -> Vec<&'static str> {
        PLOTS.iter().filter(|p| p.shown).map(|p| p.name).collect()
    }

    fn names(layout: &Layout) -> Vec<&str> {
        layout.plots.iter().map(|p| p.name).collect()
    }

    #[test]
    fn an_embedded_page_places_its_views_and_the_whole_app_all_of_them() {
        let whole = Layout::new(None, None, &shown());
        assert_eq!(names(&whole), shown());
        // The user's choice, in the column's order.
        let chosen = Layout::new(None, None, &["torque", "error"]);
        assert_eq!(names(&chosen), ["error", "torque"]);
        // Every plot embeds alone.
        for plot in PLOTS {
            assert_eq!(names(&embed(plot.name)), [plot.name]);
        }
        assert!(whole.whole_app && whole.arm && whole.lesson.is_none());
        assert_eq!(whole.metrics, Some(Place::Side));

        let arm_error = embed("arm,error");
        assert_eq!(names(&arm_error), ["error"]);
        assert!(arm_error.embedded && !arm_error.whole_app && arm_error.metrics.is_none());

        // Alone, a view takes the page; beside the central views, a panel.
        assert_eq!(embed("metrics").metrics, Some(Place::Centre));
        assert_eq!(embed("observer").observer, Some(Place::Centre));
        assert_eq!(embed("arm,observer").observer, Some(Place::Side));
        assert_eq!(embed("observer,metrics").metrics, Some(Place::Side));
        assert_eq!(embed("lesson").lesson, Some(Place::Centre));
        assert_eq!(embed("lesson,torque").lesson, Some(Place::Side));
        // The column's order, whatever the list's.
        assert_eq!(names(&embed("bound,error")), ["error", "bound"]);
    }

    #[test]
    fn phones_and_portrait_tablets_get_one_column_and_an_embedded_page_keeps_its_own() {
        let narrow = |w, h| is_narrow(egui::vec2(w, h));
        assert!(narrow(390.0, 844.0) && narrow(768.0, 1024.0) && narrow(834.0, 1112.0));
        assert!(narrow(650.0, 400.0), "a phone in landscape is narrow too");
        assert!(!narrow(1024.0, 768.0) && !narrow(1280.0, 720.0) && !narrow(1000.0, 1400.0));
        let phone = egui::vec2(390.0, 844.0);
        assert!(Layout::new(None, None, &[]).for_screen(phone).narrow);
        assert!(!embed("arm,error").for_screen(phone).narrow);
    }

    #[test]
    fn a_step_shows_its_plots_and_marks_its_views() {
        let lesson = crate::lesson::load("chattering").unwrap();
        let step = &lesson.steps[0];
        let layout = Layout::new(None, Some(step), &shown());
        if !step.show.is_empty() {
            for plot in &layout.plots {
                assert!(step.show.contains(&View::Plot(plot.name)), "{}", plot.name);
            }
        }
        for view in &step.highlight {
            assert!(layout.highlights(*view));
        }
        assert_eq!(layout.lesson, Some(Place::Side));
    }
}
