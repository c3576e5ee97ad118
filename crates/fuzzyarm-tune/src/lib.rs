//! Gain tuning: minimise one metric of a run, the largest over the joints, subject to limits
//! on other metrics that hold for every joint, over chosen parameters within ranges.
//!
//! The optimiser is argmin's Nelder-Mead, driven one iteration at a time ([`Tuner::step`]) so a
//! caller can show progress, cancel, or spread the work over frames. It works in coordinates
//! scaled to [0, 1] per parameter (logarithmic where a range spans decades), so one simplex
//! size suits every parameter. A run that diverges, or breaks a limit, is infeasible: its
//! objective is a penalty above every feasible cost, graded by how far it is from feasible, so
//! the search is pushed back rather than stopped. When the simplex has collapsed the search
//! restarts around the best point with a smaller simplex, until the evaluation budget is spent.
//!
//! The parts: a tuned parameter and its scaled coordinate (`parameter`), limits and the cost's
//! metric (`limit`), what to tune and over which plants (`spec`), one point run and judged
//! (`evaluate`), and the search itself (`tuner`); beside them the sweep maps ([`sweep`]), the
//! Monte-Carlo runs ([`robust`]), the page's worker protocol ([`batch`]) and shards of a run
//! ([`shard`]). The fields on offer and their default ranges are the core's
//! [`fuzzyarm_core::tunable`] (the app's sliders read them too). Every item is re-exported
//! here, so `fuzzyarm_tune::X` names it whichever file holds it.

mod error;
mod evaluate;
mod limit;
mod parameter;
mod spec;
mod tuner;

pub mod batch;
pub mod robust;
pub mod shard;
pub mod sweep;

pub use error::TuneError;
pub use evaluate::{Evaluation, RobustEvaluation, at_edge, configure, current_values, evaluate};
pub use fuzzyarm_core::metrics::Comparison;
pub use fuzzyarm_core::tunable::{TUNABLE, Tunable, Values, tunable_at, tunable_table};
pub use limit::{Limit, cost_metric};
pub use parameter::Parameter;
pub use spec::{RobustObjective, Statistic, TuneSpec};
pub use tuner::{Progress, Tuner};
