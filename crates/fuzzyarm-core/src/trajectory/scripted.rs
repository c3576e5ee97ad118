//! A scripted reference for the whole arm, `{"kind": "script", "source": "fn reference(t) { ... }"}`
//! in the configuration's `trajectory` (beyond the paper; `docs/scripts.md`), so that a teacher
//! can pose an exercise the sines cannot ("the arm reaches for a shelf at t = 3 s").

use super::reference::JointReference;
use crate::script::{Entry, Script, ScriptError};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `fn reference(t)` in Rhai, returning `#{qd: [..], dqd: [..], ddqd: [..]}`, each an array of
/// one number per joint (rad, rad/s, rad/s^2; m for a prismatic joint).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum ReferenceScript {
    Script { source: String },
}

impl ReferenceScript {
    pub fn source(&self) -> &str {
        let ReferenceScript::Script { source } = self;
        source
    }
}

/// A compiled `fn reference(t)` for an arm of `joints` joints.
#[derive(Debug, Clone, PartialEq)]
pub struct ScriptedReference {
    script: Script,
    joints: usize,
}

impl ScriptedReference {
    pub fn compile(source: &str, joints: usize) -> Result<Self, ScriptError> {
        Ok(Self {
            script: Script::compile(source, Entry::Reference)?,
            joints,
        })
    }

    /// The reference at `t` into `out`; a fault leaves NaN there and says why.
    pub fn evaluate(&self, t: f64, out: &mut JointReference) -> Result<(), String> {
        let outcome = self.read(t, out);
        if outcome.is_err() {
            out.position = [f64::NAN; crate::linalg::MAX_JOINTS];
            out.velocity = out.position;
            out.acceleration = out.position;
        }
        outcome.map_err(|reason| {
            format!("the reference's fn reference(t) failed at t = {t:.4} s: {reason}")
        })
    }

    fn read(&self, t: f64, out: &mut JointReference) -> Result<(), String> {
        let n = self.joints;
        let value = (self.script)
            .call(rhai::Dynamic::from_float(t))
            .map_err(|error| error.to_string())?;
        let map = crate::script::read_map(&value, "the reference")?;
        if let Some(key) = map
            .keys()
            .find(|key| !["qd", "dqd", "ddqd"].contains(&key.as_str()))
        {
            return Err(format!(
                "the reference has a key '{key}': it returns #{{qd, dqd, ddqd}}"
            ));
        }
        let slots = [
            ("qd", &mut out.position),
            ("dqd", &mut out.velocity),
            ("ddqd", &mut out.acceleration),
        ];
        for (key, slot) in slots {
            let value = map.get(key).ok_or_else(|| {
                format!("the reference gives no {key}: it returns #{{qd, dqd, ddqd}}")
            })?;
            crate::script::read_numbers(value, key, &mut slot[..n])?;
        }
        Ok(())
    }
}
