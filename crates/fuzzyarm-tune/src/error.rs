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
    #[error("the starting configuration: {0}")]
    Start(String),
}
