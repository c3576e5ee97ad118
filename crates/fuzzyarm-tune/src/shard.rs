//! Batches split over machines (a Slurm array, a Kubernetes indexed Job): shard `K` of `N`
//! runs the items `i` with `i % N == K` and writes a [`Partial`]; [`merge`] joins a batch's
//! partials into the results of the unsharded run, in its order, to the bit.
//!
//! A partial is postcard (floats as their bits: NaN and infinities survive, which JSON's do
//! not) behind a line that names the format, so a stray file is refused by name.

use crate::batch::MetricsReply;
use fuzzyarm_core::control::ControllerKind;
use fuzzyarm_core::metrics::Metrics;
use fuzzyarm_core::sim::Divergence;
use serde::{Deserialize, Serialize};
use std::str::FromStr;

/// The first bytes of a partial file, and its format's version.
const MAGIC: &[u8] = b"fuzzyarm partial results, format 1\n";

/// Shard `index` of `count` (`index` from 0, as `JOB_COMPLETION_INDEX` and Slurm's
/// `--array=0-(N-1)` count).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// The whole batch as one shard.
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// Whether item `item` is this shard's.
    pub fn takes(self, item: usize) -> bool {
        item % self.count == self.index
    }

    /// This shard's items of `total`.
    pub fn items(self, total: usize) -> impl Iterator<Item = usize> {
        (self.index..total).step_by(self.count)
    }
}

impl FromStr for Shard {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        let bad = || format!("'{text}': expected K/N with 0 <= K < N, e.g. 0/4");
        let (index, count) = text.split_once('/').ok_or_else(bad)?;
        let (index, count): (usize, usize) = (
            index.trim().parse().map_err(|_| bad())?,
            count.trim().parse().map_err(|_| bad())?,
        );
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Self { index, count })
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// What a batch is, so that partials of different batches are not joined. The configuration
/// travels as its JSON document, as a worker's task does.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Job {
    /// `fuzzyarm sweep`: every point of the axes (each a path and its values' labels), first
    /// axis outermost.
    Sweep {
        base: String,
        controller: ControllerKind,
        axes: Vec<(String, Vec<String>)>,
    },
    /// `fuzzyarm robust`: every sample of the uncertainty (its JSON document too: postcard
    /// cannot read a tagged enum back).
    Robust {
        base: String,
        controller: ControllerKind,
        uncertainty: String,
    },
}

/// One item's run: what the outputs read of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ItemResult {
    pub metrics: MetricsReply,
    pub divergence: Option<Divergence>,
    /// The stability predictor put the step beyond its limit (a sweep map marks the cell).
    pub rejected: bool,
}

impl ItemResult {
    pub fn new(metrics: Metrics, divergence: Option<Divergence>, rejected: bool) -> Self {
        Self {
            metrics: MetricsReply::new(metrics),
            divergence,
            rejected,
        }
    }
}

/// A shard's results.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Partial {
    pub job: Job,
    pub shard: Shard,
    /// The batch's item count.
    pub total: usize,
    /// `(item, result)` for each of the shard's items, in order.
    pub results: Vec<(usize, ItemResult)>,
    /// The URDF file the configuration names, `(name, text)`, so the merge reads it as the
    /// shard did (a configuration holds a file's name, not its text).
    pub urdf: Option<(String, String)>,
}

/// Why partials do not join.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MergeError {
    #[error("{file}: not a fuzzyarm partial result (format 1)")]
    NotPartial { file: String },
    #[error("{file}: {message}")]
    Unreadable { file: String, message: String },
    #[error("no partial results given")]
    Empty,
    #[error("{file} is of another batch than {first}")]
    OtherJob { file: String, first: String },
    #[error("{file} is shard {shard}, but {first} is of {count} shards")]
    OtherCount {
        file: String,
        shard: Shard,
        first: String,
        count: usize,
    },
    #[error("shard {shard} is given twice: {file} and {other}")]
    Twice {
        shard: Shard,
        file: String,
        other: String,
    },
    #[error("missing shards: {0}")]
    Missing(String),
    #[error("{file}: shard {shard} holds items that are not its own")]
    WrongItems { file: String, shard: Shard },
}

impl Partial {
    pub fn encode(&self) -> Vec<u8> {
        let mut bytes = MAGIC.to_vec();
        bytes.extend(crate::batch::encode(self));
        bytes
    }

    /// Reads a partial; `file` names it in errors.
    pub fn decode(bytes: &[u8], file: &str) -> Result<Self, MergeError> {
        let body = bytes
            .strip_prefix(MAGIC)
            .ok_or_else(|| MergeError::NotPartial { file: file.into() })?;
        let partial: Self = postcard::from_bytes(body).map_err(|error| MergeError::Unreadable {
            file: file.into(),
            message: error.to_string(),
        })?;
        let Shard { index, count } = partial.shard;
        if count == 0 || index >= count {
            return Err(MergeError::Unreadable {
                file: file.into(),
                message: format!("shard {index}/{count}: K must be below N"),
            });
        }
        Ok(partial)
    }
}

/// Joins every shard of one batch (`(file name, partial)` in any order): the job and every
/// item's result in item order, as the unsharded run has them.
pub fn merge(partials: Vec<(String, Partial)>) -> Result<(Job, Vec<ItemResult>), MergeError> {
    let Some((first_file, first)) = partials.first().cloned() else {
        return Err(MergeError::Empty);
    };
    let count = first.shard.count;
    let mut seen: Vec<Option<String>> = vec![None; count];
    for (file, partial) in &partials {
        if partial.job != first.job || partial.total != first.total {
            return Err(MergeError::OtherJob {
                file: file.clone(),
                first: first_file,
            });
        }
        if partial.shard.count != count {
            return Err(MergeError::OtherCount {
                file: file.clone(),
                shard: partial.shard,
                first: first_file,
                count,
            });
        }
        if let Some(other) = &seen[partial.shard.index] {
            return Err(MergeError::Twice {
                shard: partial.shard,
                file: file.clone(),
                other: other.clone(),
            });
        }
        let items: Vec<usize> = partial.results.iter().map(|(item, _)| *item).collect();
        if !items.iter().copied().eq(partial.shard.items(partial.total)) {
            return Err(MergeError::WrongItems {
                file: file.clone(),
                shard: partial.shard,
            });
        }
        seen[partial.shard.index] = Some(file.clone());
    }
    let missing: Vec<String> = (0..count)
        .filter(|&index| seen[index].is_none())
        .map(|index| Shard { index, count }.to_string())
        .collect();
    if !missing.is_empty() {
        return Err(MergeError::Missing(missing.join(", ")));
    }
    let mut results: Vec<Option<ItemResult>> = vec![None; first.total];
    for (_, partial) in partials {
        for (item, result) in partial.results {
            results[item] = Some(result);
        }
    }
    // Every item is some shard's (checked above), so none is left empty.
    Ok((first.job, results.into_iter().flatten().collect()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_partial_with_an_impossible_shard_is_refused_not_panicked_on() {
        let partial = Partial {
            job: Job::Sweep {
                base: String::new(),
                controller: ControllerKind::L2,
                axes: Vec::new(),
            },
            shard: Shard { index: 3, count: 3 },
            total: 0,
            results: Vec::new(),
            urdf: None,
        };
        let error = Partial::decode(&partial.encode(), "p")
            .unwrap_err()
            .to_string();
        assert!(error.contains("K must be below N"), "{error}");
        let zero = Partial {
            shard: Shard { index: 0, count: 0 },
            ..partial
        };
        assert!(Partial::decode(&zero.encode(), "p").is_err());
    }

    #[test]
    fn shards_split_the_items_between_them_once_each() {
        let shards: Vec<Shard> = (0..3).map(|index| Shard { index, count: 3 }).collect();
        let mut items: Vec<usize> = shards.iter().flat_map(|s| s.items(10)).collect();
        items.sort_unstable();
        assert_eq!(items, (0..10).collect::<Vec<_>>());
        assert!(shards[1].takes(4) && !shards[1].takes(5));
        assert_eq!("2/3".parse::<Shard>(), Ok(shards[2]));
        for bad in ["3/3", "1/0", "1", "a/2", "-1/2"] {
            assert!(bad.parse::<Shard>().is_err(), "{bad}");
        }
        assert_eq!(Shard::WHOLE.items(3).collect::<Vec<_>>(), [0, 1, 2]);
    }
}
