//! Why a tuning could not start, naming the argument.

/// Why a tuning could not start.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TuneError {
    #[error("--range {path}: {message}")]
    Range { path: String, message: String },
    #[error("--limit {limit}: {message}")]
    Limit { limit: String, message: String },
    #[error("--cost {cost}: {message}")]
    Cost { cost: String, message: String },
    #[error("--params {path}: {message}")]
    Parameter { path: String, message: String },
    /// The corners of the uncertainty's box come first among the plants, and there are more
    /// of them than plants.
    #[error(
        "--samples {samples}: the box has {corners} corners (each uniform field at either end), \
         and they come first among the plants: give --samples {corners} or more, or leave the \
         corners out with --no-corners"
    )]
    Corners { corners: usize, samples: usize },
    #[error("the starting configuration: {0}")]
    Start(String),
}
