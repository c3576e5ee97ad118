//! Pinned designs: a configuration kept with its own runs, simulated in lockstep with the live
//! runs, so its traces, arms and metrics are compared at the same simulated time. Pinning
//! copies the configuration, not the live history: a design is what its configuration does
//! from t = 0, whatever was changed live before the pin.

use crate::app::action::{Action, DesignAction};
use crate::app::lang::tr;
use crate::config::Config;
use crate::session::Session;
use crate::sim::BuildError;
use eframe::egui;
use serde::{Deserialize, Serialize};

/// One pinned design.
pub struct Design {
    pub name: String,
    /// Drawn as ghost traces and ghost arms.
    pub visible: bool,
    pub session: Session,
}

/// What persistence keeps of a design: its runs are simulated again.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct StoredDesign {
    name: String,
    visible: bool,
    config: Config,
}

#[derive(Default)]
pub struct Designs {
    pub list: Vec<Design>,
    /// The design the metrics table compares the live runs with.
    pub compare: Option<usize>,
}

impl Designs {
    /// Pins `config` as a new design named `name`, compared from now on.
    pub fn pin(&mut self, name: String, config: Config) -> Result<(), BuildError> {
        self.list.push(Design {
            name,
            visible: true,
            session: Session::new(config)?,
        });
        self.compare = Some(self.list.len() - 1);
        Ok(())
    }

    pub fn remove(&mut self, index: usize) {
        if index >= self.list.len() {
            return;
        }
        self.list.remove(index);
        self.compare = match self.compare {
            Some(c) if c == index => None,
            Some(c) if c > index => Some(c - 1),
            other => other,
        };
    }

    /// The design compared with, if any.
    pub fn compared(&self) -> Option<&Design> {
        self.compare.and_then(|i| self.list.get(i))
    }

    /// A name not yet taken: "design 1", "design 2", ... in the reader's language (the name
    /// is then the user's own, kept as written).
    pub fn next_name(&self) -> String {
        (1..)
            .map(|k| tr!("controls-design-name", number = k.to_string()))
            .find(|name| self.list.iter().all(|d| &d.name != name))
            .unwrap_or_default()
    }

    /// Brings every design to simulated time `time` (the live runs'), within `budget`
    /// seconds of wall time in all; a design ahead of it (the live runs restarted) starts over.
    pub fn step_to(&mut self, time: f64, budget: f64) {
        let started = web_time::Instant::now();
        for design in &mut self.list {
            let spent = started.elapsed().as_secs_f64();
            if spent >= budget {
                break;
            }
            let dt = design.session.config().simulation.dt;
            if design.session.time() > time + 0.5 * dt {
                design.session.reset();
            }
            let steps = ((time - design.session.time()) / dt).round();
            if steps >= 1.0 {
                design.session.step_for(steps as u64, budget - spent);
            }
        }
    }

    /// Every design as JSON, for eframe's storage.
    pub fn to_storage(&self) -> String {
        let stored: Vec<StoredDesign> = self
            .list
            .iter()
            .map(|d| StoredDesign {
                name: d.name.clone(),
                visible: d.visible,
                config: d.session.config().clone(),
            })
            .collect();
        serde_json::to_string(&stored).unwrap_or_default()
    }

    /// Replaces the designs by those kept in `text` (storage, or a link); what was left out,
    /// to say.
    pub fn restore(&mut self, text: &str) -> Option<String> {
        let (designs, dropped) = Designs::from_storage(text);
        *self = designs;
        (!dropped.is_empty())
            .then(|| tr!("controls-designs-left-out", designs = dropped.join("; ")))
    }

    /// The designs kept by [`Designs::to_storage`]; a design whose configuration no longer
    /// validates is left out and named in the error.
    pub fn from_storage(text: &str) -> (Self, Vec<String>) {
        let stored: Vec<serde_json::Value> = serde_json::from_str(text).unwrap_or_default();
        let mut designs = Self::default();
        let mut dropped = Vec::new();
        for value in stored {
            let name = value["name"]
                .as_str()
                .map_or_else(|| tr!("controls-design-unnamed"), str::to_string);
            let restored = serde_json::from_value::<StoredDesign>(value)
                .map_err(|e| e.to_string())
                .and_then(|stored| {
                    // The document's own checks, exactly as an import would run them.
                    let config =
                        Config::from_json(&stored.config.to_json()).map_err(|e| e.to_string())?;
                    let session = Session::new(config).map_err(|e| e.to_string())?;
                    Ok(Design {
                        name: stored.name,
                        visible: stored.visible,
                        session,
                    })
                });
            match restored {
                Ok(design) => designs.list.push(design),
                Err(reason) => dropped.push(format!("{name}: {reason}")),
            }
        }
        (designs, dropped)
    }
}

/// A design as the panel shows it.
pub struct DesignRow<'a> {
    pub name: &'a str,
    pub visible: bool,
    pub compared: bool,
}

impl Designs {
    /// The rows of the designs panel.
    pub fn rows(&self) -> Vec<DesignRow<'_>> {
        self.list
            .iter()
            .enumerate()
            .map(|(index, design)| DesignRow {
                name: &design.name,
                visible: design.visible,
                compared: self.compare == Some(index),
            })
            .collect()
    }

    /// The shown designs' names and runs, drawn as ghosts.
    pub fn shown(&self) -> Vec<(&str, &Session)> {
        self.list
            .iter()
            .filter(|d| d.visible)
            .map(|d| (d.name.as_str(), &d.session))
            .collect()
    }
}

/// The designs panel: pin, and per design show, compare, rename, export and remove.
pub fn designs_ui(ui: &mut egui::Ui, designs: &[DesignRow<'_>]) -> Vec<Action> {
    let mut actions = Vec::new();
    ui.horizontal_wrapped(|ui| {
        if ui
            .button(tr!("controls-pin"))
            .on_hover_text(tr!("controls-pin-hover"))
            .clicked()
        {
            actions.push(Action::Design(DesignAction::Pin));
        }
        if designs.is_empty() {
            ui.weak(tr!("controls-no-design"));
        } else if ui
            .button(tr!("controls-copy-link"))
            .on_hover_text(tr!("controls-copy-link-hover"))
            .clicked()
        {
            actions.push(Action::Design(DesignAction::CopyLink));
        }
    });
    for (index, design) in designs.iter().enumerate() {
        ui.horizontal(|ui| {
            let mut visible = design.visible;
            if ui
                .checkbox(&mut visible, tr!("controls-design-show"))
                .on_hover_text(tr!("controls-design-show-hover"))
                .changed()
            {
                actions.push(Action::Design(DesignAction::Show(index, visible)));
            }
            // The number names the text box for screen readers (and the tests).
            let number = ui.weak(format!("#{}", index + 1));
            let mut name = design.name.to_string();
            if ui
                .add(egui::TextEdit::singleline(&mut name).desired_width(90.0))
                .on_hover_text(tr!("controls-design-name-hover"))
                .labelled_by(number.id)
                .changed()
            {
                actions.push(Action::Design(DesignAction::Rename(index, name)));
            }
            if ui
                .selectable_label(design.compared, tr!("controls-design-compare"))
                .on_hover_text(tr!("controls-design-compare-hover"))
                .clicked()
            {
                actions.push(Action::Design(DesignAction::Compare(
                    (!design.compared).then_some(index),
                )));
            }
            if ui
                .small_button("JSON")
                .on_hover_text(tr!("controls-design-export-hover"))
                .clicked()
            {
                actions.push(Action::Design(DesignAction::Export(index)));
            }
            if ui.small_button(tr!("controls-design-remove")).clicked() {
                actions.push(Action::Design(DesignAction::Remove(index)));
            }
        });
    }
    actions
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn designs_round_trip_through_storage_and_removal_keeps_the_comparison_right() {
        let config = crate::presets::load("paper-friction").unwrap();
        let mut designs = Designs::default();
        designs.pin("a".into(), config.clone()).unwrap();
        let other = config.with_override("control.c=35").unwrap();
        designs.pin(designs.next_name(), other.clone()).unwrap();
        designs.list[0].visible = false;
        assert_eq!(designs.list[1].name, "design 1");
        assert_eq!(designs.compare, Some(1));

        let (restored, dropped) = Designs::from_storage(&designs.to_storage());
        assert!(dropped.is_empty(), "{dropped:?}");
        assert_eq!(restored.list.len(), 2);
        assert_eq!(restored.list[0].name, "a");
        assert!(!restored.list[0].visible);
        assert_eq!(restored.list[1].session.config(), &other);

        // A stored design that no longer validates is named, the others kept.
        let mut text: serde_json::Value = serde_json::from_str(&designs.to_storage()).unwrap();
        text[0]["config"]["control"]["c"] = serde_json::json!(-1.0);
        let (restored, dropped) = Designs::from_storage(&text.to_string());
        assert_eq!(restored.list.len(), 1);
        assert!(
            dropped[0].starts_with("a: ") && dropped[0].contains("control.c"),
            "{dropped:?}"
        );

        designs.remove(0);
        assert_eq!(designs.compare, Some(0));
        designs.remove(0);
        assert_eq!(designs.compare, None);
    }

    #[test]
    fn designs_follow_the_live_time_and_start_over_when_it_goes_back() {
        let config = crate::presets::load("paper-friction").unwrap();
        let mut designs = Designs::default();
        designs.pin("a".into(), config).unwrap();
        designs.step_to(0.05, f64::INFINITY);
        assert!((designs.list[0].session.time() - 0.05).abs() < 1e-12);
        designs.step_to(0.02, f64::INFINITY);
        assert!((designs.list[0].session.time() - 0.02).abs() < 1e-12);
    }
}
