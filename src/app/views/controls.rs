//! The left panel: the preset, the controllers, the gains, the observer, the plant, the
//! simulation, the pinned designs, the configuration in and out, and where the simulator
//! departs from the printed paper.

use super::config_io::ConfigView;
use super::slider_keys::{self, round_dragged};
use crate::app::action::Action;
use crate::app::error::AppError;
use crate::app::io::sound::{ERRORS, PITCHES, SoundSettings};
use crate::app::lab::designs::{DesignRow, designs_ui};
use crate::app::lang::{Lang, names, tr};
use crate::app::layout::rects;
use crate::app::style::{SCALES, controller_color};
use crate::config::{Config, Evaluation};
use crate::control::{ControllerKind, Modification, ObserverInputs, SlidingWeighting};
use crate::format::short_number_to;
use crate::fuzzy::RULE_LIMIT;
use crate::presets;
use crate::tunable::{Tunable, tunable_at};
use eframe::egui;

/// What the panel reads.
pub struct ControlsInputs<'a> {
    pub config: &'a Config,
    /// The preset's name while the configuration is exactly it (empty: a custom one).
    pub preset: &'a str,
    pub designs: &'a [DesignRow<'a>],
    /// The last rejected import, listed under the JSON box until the next import.
    pub rejected: Option<&'a AppError>,
    /// The high-contrast theme is on.
    pub high_contrast: bool,
    /// The language the words are in.
    pub lang: Lang,
    pub sound: SoundSettings,
    /// Why the sound, switched on, makes none (no output device, no WebAudio).
    pub sound_refused: Option<&'a str>,
}

/// The panel's own state: the JSON box.
#[derive(Default)]
pub struct ControlsView {
    pub config_io: ConfigView,
}

impl ControlsView {
    pub fn show(&mut self, ui: &mut egui::Ui, inputs: &ControlsInputs<'_>) -> Vec<Action> {
        let mut actions = Vec::new();
        actions.extend(preset_ui(ui, inputs.config, inputs.preset));
        let mut draft = inputs.config.clone();
        let controllers = tr!("controls-section-controllers");
        section(ui, "controllers", controllers, true, |ui| {
            controllers_ui(ui, &mut draft);
        });
        section(ui, "gains", tr!("controls-section-gains"), true, |ui| {
            let c = gains_ui(ui, &mut draft);
            rects::record(ui.ctx(), "c_slider", c);
        });
        let observer = tr!("controls-section-observer");
        section(ui, "observer", observer, true, |ui| {
            observer_ui(ui, &mut draft);
        });
        section(ui, "plant", tr!("controls-section-plant"), true, |ui| {
            plant_ui(ui, &mut draft);
        });
        let simulation = tr!("controls-section-simulation");
        section(ui, "simulation", simulation, false, |ui| {
            simulation_ui(ui, &mut draft);
        });
        if draft != *inputs.config {
            actions.push(Action::Apply(Box::new(draft)));
        }
        section(ui, "designs", tr!("controls-section-designs"), true, |ui| {
            actions.extend(designs_ui(ui, inputs.designs));
        });
        let configuration = tr!("controls-section-configuration");
        section(ui, "configuration", configuration, false, |ui| {
            actions.extend(self.config_io.show(ui, inputs.config, inputs.rejected));
        });
        section(
            ui,
            "display",
            tr!("controls-section-display"),
            false,
            |ui| {
                actions.extend(language_ui(ui, inputs.lang));
                actions.extend(display_ui(ui, inputs.high_contrast));
                let heard = (inputs.sound, inputs.sound_refused);
                actions.extend(sound_ui(ui, heard, &inputs.config.controllers));
            },
        );
        let faithfulness = tr!("controls-section-faithfulness");
        section(ui, "faithfulness", faithfulness, false, faithfulness_ui);
        actions
    }
}

/// A labelled section; `salt` keeps its open state whatever the language of its title.
fn section(
    ui: &mut egui::Ui,
    salt: &str,
    title: String,
    open: bool,
    body: impl FnOnce(&mut egui::Ui),
) {
    egui::CollapsingHeader::new(title)
        .id_salt(salt)
        .default_open(open)
        .show(ui, body);
}

/// The language menu: each language named in itself, so a reader finds theirs.
fn language_ui(ui: &mut egui::Ui, lang: Lang) -> Option<Action> {
    let mut chosen = lang;
    egui::ComboBox::new("language", tr!("controls-language"))
        .selected_text(lang.endonym())
        .show_ui(ui, |ui| {
            for each in Lang::ALL {
                ui.selectable_value(&mut chosen, each, each.endonym());
            }
        })
        .response
        .on_hover_text(tr!("controls-language-hover"));
    (chosen != lang).then_some(Action::SetLang(chosen))
}

/// The UI's scale and the high-contrast theme.
fn display_ui(ui: &mut egui::Ui, high_contrast: bool) -> Vec<Action> {
    let mut actions = Vec::new();
    let mut percent = f64::from(ui.ctx().zoom_factor()) * 100.0;
    let (low, high) = (f64::from(SCALES.0) * 100.0, f64::from(SCALES.1) * 100.0);
    let scale = ui
        .add(
            egui::Slider::new(&mut percent, low..=high)
                .clamping(egui::SliderClamping::Never)
                .fixed_decimals(0)
                .suffix(" %")
                .text(tr!("controls-ui-scale")),
        )
        .on_hover_text(tr!("controls-ui-scale-hover"));
    let scale = slider_keys::jump(ui, scale, &mut percent, (low, high), false);
    // Applied once let go (a scale that changes under the pointer moves the rail away), or
    // as keys or a screen reader set it; never by itself, so egui's own zoom keys stand.
    if scale.drag_stopped() || (scale.changed() && !scale.dragged()) {
        actions.push(Action::SetScale((percent / 100.0) as f32));
    }
    let mut high = high_contrast;
    if ui
        .checkbox(&mut high, tr!("controls-high-contrast"))
        .on_hover_text(tr!("controls-high-contrast-hover"))
        .changed()
    {
        actions.push(Action::SetHighContrast(high));
    }
    actions
}

/// Hearing the tracking error: on or off, whose, how loud.
fn sound_ui(
    ui: &mut egui::Ui,
    (settings, refused): (SoundSettings, Option<&str>),
    controllers: &[ControllerKind],
) -> Option<Action> {
    let mut chosen = settings;
    ui.scope(|ui| {
        ui.checkbox(&mut chosen.on, tr!("controls-sound"))
            .on_hover_text(tr!(
                "controls-sound-hover",
                low_pitch = format!("{:.0}", PITCHES.0),
                low_error = format!("{:.0e}", ERRORS.0),
                high_pitch = format!("{:.0}", PITCHES.1),
                high_error = format!("{:.0}", ERRORS.1),
            ));
        if let Some(reason) = refused {
            let said = ui.colored_label(
                ui.visuals().warn_fg_color,
                tr!("controls-sound-refused", reason = reason),
            );
            crate::app::access::mark_live(ui.ctx(), said.id, egui::accesskit::Live::Polite);
        }
        let heard = (chosen.controller)
            .filter(|kind| controllers.contains(kind))
            .or(controllers.first().copied());
        egui::ComboBox::new("controls-heard-run", tr!("controls-heard-run"))
            .selected_text(heard.map_or_else(|| tr!("controls-heard-none"), names::controller))
            .show_ui(ui, |ui| {
                for kind in controllers {
                    ui.selectable_value(
                        &mut chosen.controller,
                        Some(*kind),
                        names::controller(*kind),
                    );
                }
            });
        let rail = egui::Slider::new(&mut chosen.volume, 0.0..=1.0).text(tr!("controls-volume"));
        let slider = ui.add(rail);
        let mut volume = f64::from(chosen.volume);
        slider_keys::jump(ui, slider, &mut volume, (0.0, 1.0), false);
        chosen.volume = volume as f32;
    });
    (chosen != settings).then_some(Action::SetSound(chosen))
}

/// Adds a slider over `range` that leaves a value outside the range as it is until the user
/// drags or types a new one (`SliderClamping::Edits`: egui's default clamps and writes back
/// every frame, which silently rewrote imported and shared configurations) and shows the exact
/// value. A drag rounds the new value to 4 significant digits.
fn value_slider(
    ui: &mut egui::Ui,
    value: &mut f64,
    range: std::ops::RangeInclusive<f64>,
    text: impl Into<egui::WidgetText>,
    suffix: &str,
    logarithmic: bool,
) -> egui::Response {
    let mut edited = *value;
    let (low, high) = (*range.start(), *range.end());
    let text = text.into();
    let shown = short_number_to(*value, BOX_DIGITS);
    fit_rail(ui, text.text(), &format!("{shown}{suffix}"));
    let response = ui.add(
        egui::Slider::new(&mut edited, range)
            .clamping(egui::SliderClamping::Edits)
            .custom_formatter(|v, _| short_number_to(v, BOX_DIGITS))
            .logarithmic(logarithmic)
            .text(text)
            .suffix(suffix),
    );
    // A box left as it was shown (clicked into and out of) keeps the exact value underneath,
    // even outside the range (egui commits the shown text clamped to it).
    let as_committed = shown.parse::<f64>().map(|v| v.clamp(low, high));
    let untouched = !response.dragged() && as_committed == Ok(edited);
    if response.changed() && !untouched {
        *value = if response.dragged() {
            round_dragged(edited)
        } else {
            edited
        };
    }
    slider_keys::jump(ui, response, value, (low, high), logarithmic)
}

/// The slider of the field at `path` as the table of tunable fields describes it (range,
/// scale, name, unit, hover text): the same table as the sweep's, the tuner's and `fuzzyarm
/// parameters`'. A value outside the range is kept.
fn field_slider(ui: &mut egui::Ui, value: &mut f64, path: &str) -> Option<egui::Response> {
    let field = field_row(ui, path)?;
    let slider = value_slider(
        ui,
        value,
        field.range(),
        names::field_name(field),
        &field.suffix(),
        field.log,
    );
    Some(slider.on_hover_text(names::field_help(field)))
}

/// The table's row of `path`; a slider without one says so in its place (a test opens every
/// section, so a missing row is seen).
fn field_row(ui: &mut egui::Ui, path: &str) -> Option<&'static Tunable> {
    let row = tunable_at(path);
    if row.is_none() {
        ui.colored_label(
            ui.visuals().error_fg_color,
            tr!("controls-no-row", path = path),
        );
    }
    row
}

/// An integer slider of the field at `path` that, likewise, keeps an existing value outside
/// its range.
fn count_slider(ui: &mut egui::Ui, value: &mut usize, path: &str) -> Option<egui::Response> {
    let field = field_row(ui, path)?;
    let range = field.low.round() as usize..=field.high.round() as usize;
    let name = names::field_name(field);
    fit_rail(ui, &name, &value.to_string());
    let slider = egui::Slider::new(value, range)
        .clamping(egui::SliderClamping::Edits)
        .text(name);
    let response = ui.add(slider);
    let mut count = *value as f64;
    let rail = (field.low, field.high);
    let response = slider_keys::jump(ui, response, &mut count, rail, false);
    *value = count.round() as usize;
    Some(response.on_hover_text(names::field_help(field)))
}

/// Narrows the next slider's rail where its row (rail, value, label) would pass the panel's
/// edge: a phone's sheet, a narrowed left panel. A slider's label never wraps.
fn fit_rail(ui: &mut egui::Ui, label: &str, value: &str) {
    let font = egui::TextStyle::Body.resolve(ui.style());
    let width = |text: &str| {
        ui.fonts_mut(|fonts| {
            fonts
                .layout_no_wrap(text.to_string(), font.clone(), egui::Color32::WHITE)
                .size()
                .x
        })
    };
    let spacing = ui.spacing();
    let value_box = (width(value) + 2.0 * spacing.button_padding.x).max(spacing.interact_size.x);
    let room = ui.available_width() - width(label) - value_box - 2.0 * spacing.item_spacing.x;
    let standard = ui.ctx().global_style().spacing.slider_width;
    ui.spacing_mut().slider_width = standard.min(room).max(MIN_RAIL);
}

/// Significant digits a slider's box shows (`707.1`, not `707.106781176`).
const BOX_DIGITS: usize = 4;

/// The shortest rail a slider keeps, points: a finger can still place it.
const MIN_RAIL: f32 = 80.0;

/// The corrections the simulator makes to the printed equations, in a student's terms.
fn faithfulness_ui(ui: &mut egui::Ui) {
    for text in [
        tr!("controls-faithfulness-sliding"),
        tr!("controls-faithfulness-square"),
        tr!("controls-faithfulness-inertia"),
        tr!("controls-faithfulness-coriolis"),
        tr!("controls-faithfulness-gains"),
        tr!("controls-faithfulness-urdf"),
    ] {
        ui.add(egui::Label::new(egui::RichText::new(text).small()).wrap());
        ui.add_space(2.0);
    }
}

fn preset_ui(ui: &mut egui::Ui, config: &Config, preset: &str) -> Option<Action> {
    let mut chosen = None;
    ui.horizontal(|ui| {
        let shown = if preset.is_empty() {
            tr!("controls-preset-custom")
        } else {
            preset.to_string()
        };
        egui::ComboBox::new("controls-preset", tr!("controls-preset"))
            .selected_text(shown)
            .show_ui(ui, |ui| {
                for name in presets::names() {
                    if ui.selectable_label(preset == name, name).clicked() {
                        chosen = Some(name);
                    }
                }
            });
    });
    let description = names::description(preset, &config.description);
    if !description.is_empty() {
        ui.label(egui::RichText::new(description).small().weak());
    }
    chosen.map(Action::LoadPreset)
}

fn controllers_ui(ui: &mut egui::Ui, draft: &mut Config) {
    // The script is listed once the configuration has one (the "Your law" window writes it).
    let scripted = draft.control.script.is_some();
    for kind in ControllerKind::EVERY {
        if kind == ControllerKind::Script && !scripted {
            continue;
        }
        let mut on = draft.controllers.contains(&kind);
        ui.horizontal(|ui| {
            let (rect, _) = ui.allocate_exact_size(egui::vec2(10.0, 10.0), egui::Sense::hover());
            ui.painter().rect_filled(rect, 2.0, controller_color(kind));
            ui.checkbox(&mut on, names::controller(kind));
        });
        let listed = draft.controllers.contains(&kind);
        if on && !listed {
            draft.controllers.push(kind);
            // Keep the canonical order so colours and tables stay put.
            draft
                .controllers
                .sort_by_key(|k| ControllerKind::EVERY.iter().position(|a| a == k));
        } else if !on && listed && draft.controllers.len() > 1 {
            draft.controllers.retain(|k| *k != kind);
        }
    }
    ui.label(
        egui::RichText::new(tr!("controls-controllers-restart"))
            .small()
            .weak(),
    );
}

/// A per-joint gain vector on one slider (the field at `path`): joint 1's value. Equal gains
/// move together; gains that differ (a URDF arm's, each on its joint's inertia) are scaled
/// together, so their ratios stay.
fn all_joints_slider(ui: &mut egui::Ui, values: &mut [f64], path: &str) {
    let Some(field) = field_row(ui, path) else {
        return;
    };
    let first = values.first().copied().unwrap_or(0.0);
    let mut value = first;
    let uniform = values.iter().all(|v| *v == first);
    let name = names::field_name(field);
    let label = if uniform {
        name
    } else {
        tr!("controls-joints-differ", name = name)
    };
    let slider = value_slider(
        ui,
        &mut value,
        field.range(),
        label,
        &field.suffix(),
        field.log,
    );
    slider.on_hover_text(names::field_help(field));
    if value != first {
        if uniform || first == 0.0 {
            values.iter_mut().for_each(|v| *v = value);
        } else {
            let factor = value / first;
            values.iter_mut().for_each(|v| *v *= factor);
            // Joint 1 exactly as the slider says, not as the product rounds.
            values[0] = value;
        }
    }
}

/// Returns the rectangle of the c slider.
fn gains_ui(ui: &mut egui::Ui, draft: &mut Config) -> egui::Rect {
    let control = &mut draft.control;
    let c = field_slider(ui, &mut control.c, "control.c");
    field_slider(ui, &mut control.l2.lambda, "control.l2.lambda");
    ui.label(
        egui::RichText::new(tr!(
            "controls-sliding-gain",
            gain = format!("{:.1}", control.l2.sliding_gain())
        ))
        .small()
        .weak(),
    );
    let mut weighted = control.l2.weighting == SlidingWeighting::Inertia;
    if ui
        .checkbox(&mut weighted, tr!("controls-inertia-weighting"))
        .on_hover_text(tr!("controls-inertia-weighting-hover"))
        .changed()
    {
        control.l2.weighting = if weighted {
            SlidingWeighting::Inertia
        } else {
            SlidingWeighting::Identity
        };
    }
    field_slider(ui, &mut control.observer.beta, "control.observer.beta");
    all_joints_slider(ui, &mut control.pd.kp, "control.pd.kp");
    all_joints_slider(ui, &mut control.pd.kd, "control.pd.kd");
    field_slider(ui, &mut control.smc.k, "control.smc.k");
    field_slider(
        ui,
        &mut control.smc.boundary_layer,
        "control.smc.boundary_layer",
    );
    c.map_or(egui::Rect::NOTHING, |c| c.rect)
}

fn observer_ui(ui: &mut egui::Ui, draft: &mut Config) {
    let joints = draft.dof();
    let observer = &mut draft.control.observer;
    let memberships = count_slider(
        ui,
        &mut observer.memberships,
        "control.observer.memberships",
    );
    let memberships_changed = memberships.is_some_and(|slider| slider.changed());
    let conventional = observer.conventional_rules(joints);
    let over = conventional.is_none_or(|r| r > RULE_LIMIT);
    ui.label(tr!(
        "controls-rules",
        proposed = observer.per_joint_rules().to_string(),
        conventional =
            conventional.map_or_else(|| tr!("controls-rules-too-many"), |r| r.to_string()),
        exponent = (2 * joints).to_string(),
    ));
    if over {
        ui.colored_label(
            ui.visuals().warn_fg_color,
            tr!("controls-rules-over", limit = RULE_LIMIT.to_string()),
        );
        // Only the user's own edit of the count drops the conventional controller.
        if memberships_changed && draft.controllers.contains(&ControllerKind::Conventional) {
            draft
                .controllers
                .retain(|k| *k != ControllerKind::Conventional);
            if draft.controllers.is_empty() {
                draft.controllers.push(ControllerKind::Proposed);
            }
        }
    }
    let observer = &mut draft.control.observer;
    ui.horizontal(|ui| {
        ui.label(tr!("controls-observer-inputs"));
        ui.radio_value(
            &mut observer.inputs,
            ObserverInputs::ErrorAndSliding,
            tr!("controls-observer-inputs-paper"),
        );
        ui.radio_value(
            &mut observer.inputs,
            ObserverInputs::PositionAndVelocity,
            "(q, q')",
        );
    });
    modification_ui(ui, &mut observer.modification);
}

/// The robust modification of Eq. 13 (beyond the paper): its kind, and its one parameter.
fn modification_ui(ui: &mut egui::Ui, modification: &mut Modification) {
    // Each kind's starting value: what holds ur5's weights for 600 s (docs/robots.md).
    let kinds = [
        (Modification::None, tr!("controls-modification-none")),
        (
            Modification::Sigma { sigma: 0.01 },
            tr!("controls-modification-sigma"),
        ),
        (
            Modification::EModification { nu: 1.0 },
            tr!("controls-modification-e"),
        ),
        (
            Modification::Projection { radius: 20.0 },
            tr!("controls-modification-projection"),
        ),
        (
            Modification::DeadZone { width: 0.01 },
            tr!("controls-modification-dead-zone"),
        ),
    ];
    let same_kind =
        |a: &Modification, b: &Modification| std::mem::discriminant(a) == std::mem::discriminant(b);
    let current = kinds
        .iter()
        .find(|(kind, _)| same_kind(kind, modification))
        .map_or_else(
            || tr!("controls-modification-none"),
            |(_, label)| label.clone(),
        );
    ui.horizontal(|ui| {
        egui::ComboBox::new("controls-modification", tr!("controls-modification"))
            .selected_text(current)
            .show_ui(ui, |ui| {
                for (kind, label) in kinds {
                    if ui
                        .selectable_label(same_kind(&kind, modification), label)
                        .clicked()
                        && !same_kind(&kind, modification)
                    {
                        *modification = kind;
                    }
                }
            })
            .response
            .on_hover_text(tr!("controls-modification-hover"));
    });
    let (value, name, range, unit) = match modification {
        Modification::None => return,
        Modification::Sigma { sigma } => (
            sigma,
            "sigma: w' = -beta (s phi + sigma w)".to_string(),
            Modification::LEAK,
            "",
        ),
        Modification::EModification { nu } => (
            nu,
            "nu: w' = -beta (s phi + nu |s| w)".to_string(),
            Modification::LEAK,
            "",
        ),
        Modification::Projection { radius } => (
            radius,
            tr!("controls-modification-radius"),
            Modification::RADIUS,
            " N m",
        ),
        Modification::DeadZone { width } => (
            width,
            tr!("controls-modification-width"),
            Modification::WIDTH,
            " rad/s",
        ),
    };
    ui.horizontal(|ui| {
        let speed = *value * 0.01;
        let drag = egui::DragValue::new(value)
            .range(range.low.max(1e-6)..=range.high)
            // A value from a file stays as written until it is dragged.
            .clamp_existing_to_range(false)
            .speed(speed)
            .suffix(unit);
        let label = ui.label(name);
        ui.add(drag).labelled_by(label.id);
    });
}

fn plant_ui(ui: &mut egui::Ui, draft: &mut Config) {
    let plant = &mut draft.plant;
    field_slider(ui, &mut plant.friction.coulomb, "plant.friction.coulomb");
    field_slider(ui, &mut plant.mass_scale, "plant.mass_scale");
    // A log's fitted friction, per joint, acts besides the shared terms the slider sets.
    let joints = &plant.friction.joints;
    if !joints.is_empty() {
        let coulomb = (joints.iter())
            .map(|j| crate::format::significant(j.coulomb, 3))
            .collect::<Vec<_>>()
            .join(", ");
        let note = tr!(
            "controls-own-friction",
            coulomb = coulomb,
            payload = crate::format::significant(plant.payload_mass, 3)
        );
        ui.small(note);
    }
}

fn simulation_ui(ui: &mut egui::Ui, draft: &mut Config) {
    let sim = &mut draft.simulation;
    let mut dt = sim.dt;
    field_slider(ui, &mut dt, "simulation.dt");
    if dt != sim.dt {
        let multiple = sim.steps_per_control();
        sim.dt = dt;
        sim.control_period = (multiple > 1).then_some(dt * multiple as f64);
    }
    // In seconds, held to a whole number of steps: from one step (whatever dt) to the table's end.
    let mut period = sim.control_period();
    let before = period;
    if let Some(field) = field_row(ui, "simulation.control_period") {
        let range = sim.dt.min(field.high)..=field.high;
        let slider = value_slider(
            ui,
            &mut period,
            range,
            names::field_name(field),
            &field.suffix(),
            field.log,
        );
        slider.on_hover_text(names::field_help(field));
    }
    if period != before {
        let steps = (period / sim.dt).round().max(1.0);
        sim.control_period = (steps > 1.0).then_some(sim.dt * steps);
    }
    ui.label(
        egui::RichText::new(tr!(
            "controls-control-steps",
            steps = sim.steps_per_control()
        ))
        .small()
        .weak(),
    );
    ui.horizontal(|ui| {
        ui.label(tr!("controls-evaluation"));
        ui.radio_value(
            &mut sim.evaluation,
            Evaluation::Sampled,
            tr!("controls-evaluation-sampled"),
        );
        ui.radio_value(
            &mut sim.evaluation,
            Evaluation::Continuous,
            tr!("controls-evaluation-continuous"),
        );
    });
    field_slider(ui, &mut sim.horizon, "simulation.horizon");
    ui.label(
        egui::RichText::new(tr!("controls-simulation-restart"))
            .small()
            .weak(),
    );
}
