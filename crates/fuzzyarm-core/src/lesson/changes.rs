//! The configuration each step of a lesson runs (the base with the changes up to it), and the
//! changes between two configurations.

use super::document::{Base, Changes, Lesson, invalid};
use crate::check::FieldError;
use crate::config::Config;
use crate::presets;

impl Lesson {
    /// The base with the lesson's own changes.
    pub(super) fn base_config(&self) -> Result<Config, FieldError> {
        let base = match &self.base {
            Base::Preset(name) => {
                presets::load(name).map_err(|e| invalid("base.preset", e.to_string()))?
            }
            Base::Config(config) => {
                config
                    .validate()
                    .map_err(|e| invalid("base.config", e.to_string()))?;
                (**config).clone()
            }
        };
        apply(&base, &self.set).map_err(|e| invalid("set", e))
    }

    /// The configuration on entering step `k` (from 0): the base, with the lesson's changes
    /// and those of steps 0 to k in order.
    pub fn config_at(&self, k: usize) -> Result<Config, FieldError> {
        if k >= self.steps.len() {
            return Err(invalid(
                "steps",
                format!("no step {}; the lesson has {}", k + 1, self.steps.len()),
            ));
        }
        let mut config = self.base_config()?;
        for (j, step) in self.steps[..=k].iter().enumerate() {
            config =
                apply(&config, &step.set).map_err(|e| invalid(format!("steps[{j}].set"), e))?;
            if let Some(law) = &step.law {
                law.apply(&mut config)
                    .map_err(|e| invalid(format!("steps[{j}].law.template"), e))?;
            }
        }
        Ok(config)
    }
}

/// The changes that turn `from` into `to`, as `set` paths: each field that differs, by its
/// dotted path (a list, or an object whose fields come and go, whole). Applying them to `from`
/// gives `to` exactly.
pub fn changes_between(from: &Config, to: &Config) -> Result<Changes, String> {
    let (from, to) = (
        serde_json::to_value(from).map_err(|e| e.to_string())?,
        serde_json::to_value(to).map_err(|e| e.to_string())?,
    );
    let mut changes = Changes::new();
    differences("", &from, &to, &mut changes)?;
    Ok(changes)
}

fn differences(
    path: &str,
    from: &serde_json::Value,
    to: &serde_json::Value,
    changes: &mut Changes,
) -> Result<(), String> {
    use serde_json::Value;
    match (from, to) {
        (Value::Object(a), Value::Object(b)) => {
            let same_fields = a.len() == b.len() && a.keys().all(|key| b.contains_key(key));
            if !same_fields && !path.is_empty() {
                changes.insert(path.to_string(), to.clone());
                return Ok(());
            }
            for (key, value) in b {
                let inner = if path.is_empty() {
                    key.clone()
                } else {
                    format!("{path}.{key}")
                };
                match a.get(key) {
                    Some(old) => differences(&inner, old, value, changes)?,
                    None => return Err(format!("'{inner}' is not a field of the configuration")),
                }
            }
            Ok(())
        }
        _ => {
            if from != to {
                changes.insert(path.to_string(), to.clone());
            }
            Ok(())
        }
    }
}

/// `config` with `changes` applied, or what is wrong.
pub fn apply(config: &Config, changes: &Changes) -> Result<Config, String> {
    config
        .with_changes(changes.iter().map(|(path, value)| (path.as_str(), value)))
        .map_err(|e| e.to_string().replace('\n', "; "))
}
