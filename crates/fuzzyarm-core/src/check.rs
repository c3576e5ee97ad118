//! Parameters that check themselves. Each parameter struct has a `check` next to its fields
//! that reports problems with the field's path and its allowed range; [`Range`] constants are
//! both what is checked and what the JSON Schema shows (`#[schemars(transform = RANGE.schema())]`), so
//! the two cannot disagree.

use crate::format::short_number;

/// Joint angles a document may give (reference positions, offsets, phases, spans), rad: 16
/// turns, far beyond any arm's motion; larger values are typing errors, and near 1e16 the
/// trigonometry of the model loses every digit.
pub const ANGLE: Range = Range::symmetric(100.0);
/// Joint speeds a document may give (initial velocity, spans), rad/s.
pub const SPEED: Range = Range::symmetric(1e4);
/// Times a document may give (starts, durations), s.
pub const TIME: Range = Range::non_negative(1e6);

/// One problem with a configuration: the field's path and what is wrong.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FieldError {
    pub path: String,
    /// What is wrong, in English (the command line, logs, the page's status).
    pub message: String,
    /// The same as data, for the common kinds of problem, so the app can say it in the
    /// reader's language; `None` for the rest, which are shown as `message`. Boxed: errors
    /// travel in `Result`s, which stay small.
    pub problem: Option<Box<Problem>>,
}

impl FieldError {
    /// A problem told in words only.
    pub fn new(path: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            path: path.into(),
            message: message.into(),
            problem: None,
        }
    }
}

/// The kinds of problem the checks find most, with their numbers as written
/// ([`short_number`]); `Display` is the English of [`FieldError::message`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Problem {
    /// A number that is NaN or infinite.
    NotFinite { got: String },
    /// A number outside its range, written as `[low, high]` or `(low, high]`.
    OutOfRange { range: String, got: String },
    /// A list with the wrong number of entries, one per joint.
    PerJoint { joints: usize, got: usize },
    /// A span whose low end is not below its high end.
    Span { low: String, high: String },
}

impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Problem::NotFinite { got } => write!(f, "must be a finite number, got {got}"),
            Problem::OutOfRange { range, got } => write!(f, "must be in {range}, got {got}"),
            Problem::PerJoint { joints, got } => {
                write!(f, "must have {joints} entries (one per joint), got {got}")
            }
            Problem::Span { low, high } => {
                write!(
                    f,
                    "must be [low, high] with low < high, got [{low}, {high}]"
                )
            }
        }
    }
}

impl std::fmt::Display for FieldError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.path, self.message)
    }
}

/// The interval a number must lie in: `[low, high]`, or `(low, high]` when `low_open`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub low: f64,
    pub high: f64,
    pub low_open: bool,
}

impl Range {
    /// `[low, high]`.
    pub const fn closed(low: f64, high: f64) -> Self {
        Self {
            low,
            high,
            low_open: false,
        }
    }

    /// `(low, high]`.
    pub const fn above(low: f64, high: f64) -> Self {
        Self {
            low,
            high,
            low_open: true,
        }
    }

    /// `(0, high]`.
    pub const fn positive(high: f64) -> Self {
        Self::above(0.0, high)
    }

    /// `[0, high]`.
    pub const fn non_negative(high: f64) -> Self {
        Self::closed(0.0, high)
    }

    /// `[-limit, limit]`.
    pub const fn symmetric(limit: f64) -> Self {
        Self::closed(-limit, limit)
    }

    pub fn contains(&self, value: f64) -> bool {
        let above_low = if self.low_open {
            value > self.low
        } else {
            value >= self.low
        };
        above_low && value <= self.high
    }
}

impl std::fmt::Display for Range {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let open = if self.low_open { "(" } else { "[" };
        let (low, high) = (short_number(self.low), short_number(self.high));
        write!(f, "{open}{low}, {high}]")
    }
}

impl Range {
    /// A schemars transform writing the range into a number's schema, or into the items'
    /// schema of an array of numbers: `#[schemars(transform = RANGE.schema())]`.
    pub fn schema(self) -> impl FnMut(&mut schemars::Schema) {
        move |schema| {
            let target = match schema.get_mut("items") {
                Some(serde_json::Value::Object(items)) => items,
                _ => match schema.as_object_mut() {
                    Some(object) => object,
                    None => return,
                },
            };
            let low_key = if self.low_open {
                "exclusiveMinimum"
            } else {
                "minimum"
            };
            target.insert(low_key.into(), self.low.into());
            target.insert("maximum".into(), self.high.into());
        }
    }
}

/// Collects field errors under a path (`arm.links[1].mass`).
#[derive(Debug, Default)]
pub struct Checker {
    path: String,
    errors: Vec<FieldError>,
}

impl Checker {
    /// A checker whose paths start at `path` ("" for the document).
    pub fn at(path: &str) -> Self {
        Self {
            path: path.to_string(),
            errors: Vec::new(),
        }
    }

    fn path_of(&self, field: &str) -> String {
        match (
            self.path.is_empty(),
            field.is_empty() || field.starts_with('['),
        ) {
            (true, _) => field.to_string(),
            (false, true) => format!("{}{field}", self.path),
            (false, false) => format!("{}.{field}", self.path),
        }
    }

    /// Checks inside `field` (a name, or `[i]`), whose paths then start there.
    pub fn field<R>(&mut self, field: &str, check: impl FnOnce(&mut Self) -> R) -> R {
        let inner = self.path_of(field);
        let outer = std::mem::replace(&mut self.path, inner);
        let result = check(self);
        self.path = outer;
        result
    }

    /// Checks inside element `index` of the current field.
    pub fn index<R>(&mut self, index: usize, check: impl FnOnce(&mut Self) -> R) -> R {
        self.field(&format!("[{index}]"), check)
    }

    pub fn fail(&mut self, field: &str, message: impl Into<String>) {
        self.push(field, message.into(), None);
    }

    /// A problem of a common kind, kept as data too.
    fn fail_with(&mut self, field: &str, problem: Problem) {
        self.push(field, problem.to_string(), Some(Box::new(problem)));
    }

    fn push(&mut self, field: &str, message: String, problem: Option<Box<Problem>>) {
        let path = self.path_of(field);
        self.errors.push(FieldError {
            path: if path.is_empty() {
                "(document)".into()
            } else {
                path
            },
            message,
            problem,
        });
    }

    /// Whether nothing failed so far.
    pub fn is_clean(&self) -> bool {
        self.errors.is_empty()
    }

    pub fn error_count(&self) -> usize {
        self.errors.len()
    }

    /// `value` is a finite number in `range`.
    pub fn range(&mut self, field: &str, value: f64, range: Range) -> bool {
        let got = short_number(value);
        let problem = if !value.is_finite() {
            Problem::NotFinite { got }
        } else if !range.contains(value) {
            let range = range.to_string();
            Problem::OutOfRange { range, got }
        } else {
            return true;
        };
        self.fail_with(field, problem);
        false
    }

    /// Every entry of `values` in `range`.
    pub fn all(&mut self, field: &str, values: &[f64], range: Range) {
        self.field(field, |check| {
            for (i, &value) in values.iter().enumerate() {
                check.range(&format!("[{i}]"), value, range);
            }
        });
    }

    /// `len` entries, one per joint.
    pub fn per_joint(&mut self, field: &str, len: usize, joints: usize) -> bool {
        if len == joints {
            return true;
        }
        let problem = Problem::PerJoint { joints, got: len };
        self.fail_with(field, problem);
        false
    }

    /// One value per joint, each in `range`.
    pub fn joint_values(&mut self, field: &str, values: &[f64], joints: usize, range: Range) {
        if self.per_joint(field, values.len(), joints) {
            self.all(field, values, range);
        }
    }

    /// `[low, high]`, both in `range`, `low < high`.
    pub fn span(&mut self, field: &str, span: [f64; 2], range: Range) {
        let before = self.errors.len();
        self.all(field, &span, range);
        if self.errors.len() == before && span[0] >= span[1] {
            let (low, high) = (short_number(span[0]), short_number(span[1]));
            self.fail_with(field, Problem::Span { low, high });
        }
    }

    /// `Ok` when nothing failed, otherwise every problem found.
    pub fn finish(self) -> Result<(), Vec<FieldError>> {
        if self.errors.is_empty() {
            Ok(())
        } else {
            Err(self.errors)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_nest_by_field_and_index() {
        let mut check = Checker::default();
        check.field("arm", |check| {
            check.field("links", |check| {
                check.index(1, |check| check.range("mass", -1.0, Range::positive(10.0)))
            })
        });
        check.all("gains", &[1.0, f64::NAN], Range::non_negative(5.0));
        let errors = check.finish().unwrap_err();
        assert_eq!(errors[0].path, "arm.links[1].mass");
        assert_eq!(errors[0].message, "must be in (0, 10], got -1");
        assert_eq!(errors[1].path, "gains[1]");
        assert_eq!(errors[1].message, "must be a finite number, got NaN");
    }

    #[test]
    fn ranges_include_their_ends_as_written() {
        assert!(Range::closed(0.0, 1.0).contains(0.0));
        assert!(!Range::above(0.0, 1.0).contains(0.0));
        assert!(Range::above(0.0, 1.0).contains(1.0));
        assert!(!Range::symmetric(2.0).contains(2.5));
    }
}
