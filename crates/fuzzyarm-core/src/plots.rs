//! The plots: each one's view name, title, unit, the recorded signals it draws and its scale.
//! The app's plot column and `fuzzyarm figures` both draw [`PLOTS`]; lessons, embedded pages
//! and pictures name a plot by its name. A new plot is one entry here.

use crate::control::ControllerKind;
use crate::sim::recorder::{JointSignal, Recorder, ScalarSignal, Signal};

/// How a plot's values axis is scaled.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    Linear,
    /// Base-10 logarithmic (the values drawn are positive).
    Log,
}

/// A recorded signal a plot draws: one line per joint, or one for the run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Series {
    Joint(JointSignal),
    Scalar(ScalarSignal),
}

impl Series {
    /// The recorder's signal of `joint` (ignored for a scalar).
    pub fn signal(self, joint: usize) -> Signal {
        match self {
            Series::Joint(signal) => Signal::Joint(signal, joint),
            Series::Scalar(signal) => Signal::Scalar(signal),
        }
    }

    pub fn per_joint(self) -> bool {
        matches!(self, Series::Joint(_))
    }
}

/// How a line stands against the plot's others.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// The quantity itself, in its run's colour.
    Main,
    /// The truth an estimate is drawn against: faint and wide in the app, once and dashed in a
    /// figure.
    Truth,
    /// A bound the main line should stay under: dashed.
    Bound,
}

/// One line of a plot (per joint for a joint signal), for every run it draws.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Line {
    pub series: Series,
    /// Its name in a legend; empty for the plot's own quantity.
    pub name: &'static str,
    pub role: Role,
}

impl Line {
    /// What this line is called in a run recorded in `recorder`: a script's signal goes by the
    /// name the script gave it, and a slot it has not named is not drawn (None).
    pub fn name_in<'a>(&self, recorder: &'a Recorder) -> Option<&'a str> {
        match self.series {
            Series::Scalar(signal) if signal.script_slot().is_some() => {
                recorder.script_name(signal)
            }
            _ => Some(self.name),
        }
    }

    /// A script signal's slot, which sets its line style.
    pub fn script_slot(&self) -> Option<usize> {
        match self.series {
            Series::Scalar(signal) => signal.script_slot(),
            Series::Joint(_) => None,
        }
    }
}

/// Which runs a plot draws.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Runs {
    All,
    /// The laws with an observer.
    WithObserver,
    /// The runs that keep the L2 bound's account (Eq. 12's laws and a script).
    L2Family,
    /// The scripted law's run.
    Script,
}

impl Runs {
    /// Whether a run of `kind` under `control` is drawn.
    pub fn include(
        self,
        kind: ControllerKind,
        control: &crate::control::ControlParameters,
    ) -> bool {
        match self {
            Runs::All => true,
            Runs::WithObserver => control.observes(kind),
            Runs::L2Family => kind.has_l2_account(),
            Runs::Script => kind == ControllerKind::Script,
        }
    }
}

/// A plot of recorded signals over time.
#[derive(Debug, PartialEq, Eq)]
pub struct Plot {
    /// Its view's name: `#embed=error`, a lesson's `show`.
    pub name: &'static str,
    /// A short name: menus, a picture's file name, the page status.
    pub label: &'static str,
    /// What it shows; a caption, and a figure's title, reads `title (unit)`.
    pub title: &'static str,
    pub unit: &'static str,
    /// The values axis's symbol: its label reads `symbol (unit)`.
    pub symbol: &'static str,
    pub scale: Scale,
    pub runs: Runs,
    /// Drawn in this order, the last on top.
    pub lines: &'static [Line],
    /// The file name of its figure in `fuzzyarm figures`.
    pub figure: &'static str,
    /// Drawn in the whole app from the start (the user may hide it, or show one that is not).
    pub shown: bool,
}

impl Plot {
    /// `title (unit)`.
    pub fn caption(&self) -> String {
        format!("{} ({})", self.title, self.unit)
    }

    /// `symbol (unit)`: a values axis's label.
    pub fn axis_label(&self) -> String {
        format!("{} ({})", self.symbol, self.unit)
    }

    /// Whether its lines are per joint.
    pub fn per_joint(&self) -> bool {
        self.lines.iter().any(|line| line.series.per_joint())
    }
}

const fn main(series: Series) -> Line {
    Line {
        series,
        name: "",
        role: Role::Main,
    }
}

/// Every plot, in the plot column's order.
pub const PLOTS: &[Plot] = &[
    Plot {
        name: "error",
        label: "position error e",
        title: "position error e",
        unit: "rad",
        symbol: "e",
        scale: Scale::Linear,
        runs: Runs::All,
        lines: &[main(Series::Joint(JointSignal::Error))],
        figure: "position_error",
        shown: true,
    },
    Plot {
        name: "velocity",
        label: "velocity error e'",
        title: "velocity error e'",
        unit: "rad/s",
        symbol: "e'",
        scale: Scale::Linear,
        runs: Runs::All,
        lines: &[main(Series::Joint(JointSignal::VelocityError))],
        figure: "velocity_error",
        shown: true,
    },
    Plot {
        name: "torque",
        label: "torque tau",
        title: "torque tau",
        unit: "N m",
        symbol: "tau",
        scale: Scale::Linear,
        runs: Runs::All,
        lines: &[main(Series::Joint(JointSignal::Torque))],
        figure: "torque",
        shown: true,
    },
    Plot {
        name: "disturbance",
        label: "disturbance",
        title: "disturbance: estimate d_hat against true d",
        unit: "N m",
        symbol: "d_hat, d",
        scale: Scale::Linear,
        runs: Runs::WithObserver,
        lines: &[
            Line {
                series: Series::Joint(JointSignal::Disturbance),
                name: "d",
                role: Role::Truth,
            },
            Line {
                series: Series::Joint(JointSignal::Estimate),
                name: "d_hat",
                role: Role::Main,
            },
        ],
        figure: "disturbance",
        shown: true,
    },
    Plot {
        name: "bound",
        label: "L2 bound",
        title: "L2 bound of Eq. 12: J_s(t) = int |s|^2 dt, solid, <= B(t) = lambda^2 int |d|^2 \
                dt + s(0)'M0 s(0), dashed; log scale",
        unit: "rad^2/s",
        symbol: "J_s, B",
        scale: Scale::Log,
        runs: Runs::L2Family,
        lines: &[
            Line {
                series: Series::Scalar(ScalarSignal::SlidingEnergy),
                name: "J_s",
                role: Role::Main,
            },
            Line {
                series: Series::Scalar(ScalarSignal::L2Bound),
                name: "B",
                role: Role::Bound,
            },
        ],
        figure: "l2_bound",
        shown: true,
    },
    Plot {
        name: "sliding",
        label: "sliding variable s",
        title: "sliding variable s = e' + c e",
        unit: "rad/s",
        symbol: "s",
        scale: Scale::Linear,
        runs: Runs::All,
        lines: &[main(Series::Joint(JointSignal::Sliding))],
        figure: "sliding_variable",
        shown: false,
    },
    Plot {
        name: "script",
        label: "script signals",
        title: "the scripted law's signals (signals in what fn control returns)",
        unit: "the script's units",
        symbol: "signals",
        scale: Scale::Linear,
        runs: Runs::Script,
        lines: &[
            main(Series::Scalar(ScalarSignal::Script1)),
            main(Series::Scalar(ScalarSignal::Script2)),
            main(Series::Scalar(ScalarSignal::Script3)),
            main(Series::Scalar(ScalarSignal::Script4)),
        ],
        figure: "script_signals",
        shown: false,
    },
];

/// The plot named `name`.
pub fn plot(name: &str) -> Option<&'static Plot> {
    PLOTS.iter().find(|plot| plot.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plot_names_and_figure_names_are_unique() {
        for (i, a) in PLOTS.iter().enumerate() {
            for b in &PLOTS[i + 1..] {
                assert_ne!(a.name, b.name);
                assert_ne!(a.label, b.label);
                assert_ne!(a.figure, b.figure);
            }
            assert!(!a.lines.is_empty(), "{} draws nothing", a.name);
        }
    }
}
