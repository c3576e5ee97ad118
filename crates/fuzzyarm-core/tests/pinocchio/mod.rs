//! What the comparisons against Pinocchio share: a fixture's states as
//! scripts/pinocchio_fixtures.py writes them, and reading a fixture.
#![allow(clippy::unwrap_used, reason = "a test fails by panicking")]

use serde::Deserialize;

/// One state of a fixture and Pinocchio's terms there.
#[derive(Deserialize)]
#[allow(non_snake_case)]
pub struct State {
    pub q: Vec<f64>,
    pub dq: Vec<f64>,
    pub ddq: Vec<f64>,
    pub tau: Vec<f64>,
    pub M: Vec<Vec<f64>>,
    pub C: Vec<Vec<f64>>,
    pub nle: Vec<f64>,
    pub G: Vec<f64>,
    pub rnea: Vec<f64>,
    pub aba: Vec<f64>,
}

/// The fixture `file` of tests/fixtures.
pub fn fixture<T: serde::de::DeserializeOwned>(file: &str) -> T {
    let text = std::fs::read_to_string(format!(
        "{}/tests/fixtures/{file}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    serde_json::from_str(&text).unwrap()
}
