//! The keyboard map: one table of keys, each bound in a [`Scope`] (where the keyboard focus is),
//! each turned into an [`Action`] the app applies like a button's. A text field in focus keeps
//! its own keys; no key does two things in one scope (a test checks the table).

use crate::app::action::{Action, FollowAction};
use crate::app::lang::tr;
use crate::render::arm_view::ArmKey;
use eframe::egui::{self, Key};

/// Where the keyboard focus is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scope {
    /// Nothing in focus: the app's keys.
    App,
    /// The arm view in focus: the app's keys, and those that move a followed target.
    ArmView,
    /// A control (a button, a slider, a check box) in focus, reached by Tab or a screen
    /// reader: it keeps the keys it takes (Space, Enter, the arrows).
    Control,
    /// A text field (or another widget that takes typing) is in focus: it keeps its keys.
    Text,
}

/// Which scopes a binding acts in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scopes {
    /// Anywhere outside a text field.
    App,
    /// With nothing in focus, or the arm view: keys a focused control takes for itself.
    Free,
    /// Only while the arm view has the focus.
    ArmView,
    /// Only in a text field (which keeps every other key).
    Text,
}

impl Scopes {
    fn covers(self, scope: Scope) -> bool {
        match self {
            Scopes::App => scope != Scope::Text,
            Scopes::Free => matches!(scope, Scope::App | Scope::ArmView),
            Scopes::ArmView => scope == Scope::ArmView,
            Scopes::Text => scope == Scope::Text,
        }
    }
}

/// The keys a focused control takes itself (egui's, and a slider's added in
/// `views/controls.rs`): no binding outside `Free` may use them.
pub const CONTROL_KEYS: [Key; 11] = [
    Key::Space,
    Key::Enter,
    Key::Tab,
    Key::ArrowLeft,
    Key::ArrowRight,
    Key::ArrowUp,
    Key::ArrowDown,
    Key::PageUp,
    Key::PageDown,
    Key::Home,
    Key::End,
];

/// One key: where it acts, what it does, and what the keys sheet says of it.
pub struct Binding {
    pub key: Key,
    pub scopes: Scopes,
    pub action: fn() -> Action,
    /// What it does, in English (the catalogue's English of `says`).
    pub does: &'static str,
    /// What the keys sheet says it does, in the UI's language.
    pub says: fn() -> String,
    /// It acts every frame the key is held, not once a press.
    pub held: bool,
}

impl Binding {
    const fn new(
        key: Key,
        scopes: Scopes,
        action: fn() -> Action,
        does: &'static str,
        says: fn() -> String,
    ) -> Self {
        Self {
            key,
            scopes,
            action,
            does,
            says,
            held: false,
        }
    }

    /// A key of the arm view that acts every frame it is held: it moves the followed target,
    /// turns the view or pushes the tool.
    const fn moving(
        key: Key,
        action: fn() -> Action,
        does: &'static str,
        says: fn() -> String,
    ) -> Self {
        Self {
            key,
            scopes: Scopes::ArmView,
            action,
            does,
            says,
            held: true,
        }
    }
}

const fn turn(right: f64, up: f64) -> Action {
    Action::ArmView(ArmKey::Turn { right, up })
}

const fn push(right: f64, up: f64) -> Action {
    Action::ArmView(ArmKey::Push { right, up })
}

/// One press zooms the arm view in or out by this factor.
const ZOOM_STEP: f64 = 1.25;

const fn nudge(direction: [f64; 3]) -> Action {
    Action::Follow(FollowAction::Nudge {
        direction,
        seconds: 0.0,
    })
}

/// Every key the app takes.
pub const KEYS: [Binding; 25] = [
    Binding::new(
        Key::Space,
        Scopes::Free,
        || Action::TogglePlay,
        "play or pause",
        || tr!("access-key-play"),
    ),
    Binding::new(
        Key::ArrowRight,
        Scopes::Free,
        || Action::Step,
        "one control period on",
        || tr!("access-key-step"),
    ),
    Binding::new(
        Key::Backspace,
        Scopes::App,
        || Action::Reset,
        "back to t = 0",
        || tr!("access-key-reset"),
    ),
    Binding::new(
        Key::CloseBracket,
        Scopes::App,
        || Action::Faster,
        "twice the speed",
        || tr!("access-key-faster"),
    ),
    Binding::new(
        Key::OpenBracket,
        Scopes::App,
        || Action::Slower,
        "half the speed",
        || tr!("access-key-slower"),
    ),
    Binding::new(
        Key::Escape,
        Scopes::App,
        || Action::Escape,
        "cancel a clip being recorded, else close the window opened last",
        || tr!("access-key-escape-app"),
    ),
    Binding::new(
        Key::Escape,
        Scopes::Text,
        || Action::CancelRecording,
        "cancel a clip being recorded (and leave the field)",
        || tr!("access-key-escape-text"),
    ),
    Binding::new(
        Key::Questionmark,
        Scopes::App,
        || Action::SetWindow(crate::app::action::Window::Keys, true),
        "this sheet of keys",
        || tr!("access-key-sheet"),
    ),
    Binding::moving(
        Key::W,
        || nudge([0.0, 1.0, 0.0]),
        "the followed target up",
        || tr!("access-key-target-up"),
    ),
    Binding::moving(
        Key::S,
        || nudge([0.0, -1.0, 0.0]),
        "the followed target down",
        || tr!("access-key-target-down"),
    ),
    Binding::moving(
        Key::A,
        || nudge([-1.0, 0.0, 0.0]),
        "the followed target left",
        || tr!("access-key-target-left"),
    ),
    Binding::moving(
        Key::D,
        || nudge([1.0, 0.0, 0.0]),
        "the followed target right",
        || tr!("access-key-target-right"),
    ),
    Binding::moving(
        Key::Q,
        || nudge([0.0, 0.0, -1.0]),
        "the followed target nearer (3-D)",
        || tr!("access-key-target-nearer"),
    ),
    Binding::moving(
        Key::E,
        || nudge([0.0, 0.0, 1.0]),
        "the followed target farther (3-D)",
        || tr!("access-key-target-farther"),
    ),
    Binding::moving(
        Key::J,
        || turn(-1.0, 0.0),
        "turn the view left (a planar arm's moves)",
        || tr!("access-key-turn-left"),
    ),
    Binding::moving(
        Key::L,
        || turn(1.0, 0.0),
        "turn the view right (a planar arm's moves)",
        || tr!("access-key-turn-right"),
    ),
    Binding::moving(
        Key::I,
        || turn(0.0, 1.0),
        "turn the view up (a planar arm's moves)",
        || tr!("access-key-turn-up"),
    ),
    Binding::moving(
        Key::K,
        || turn(0.0, -1.0),
        "turn the view down (a planar arm's moves)",
        || tr!("access-key-turn-down"),
    ),
    Binding::new(
        Key::Plus,
        Scopes::ArmView,
        || Action::ArmView(ArmKey::Zoom(ZOOM_STEP)),
        "zoom in",
        || tr!("access-key-zoom-in"),
    ),
    Binding::new(
        Key::Equals,
        Scopes::ArmView,
        || Action::ArmView(ArmKey::Zoom(ZOOM_STEP)),
        "zoom in",
        || tr!("access-key-zoom-in"),
    ),
    Binding::new(
        Key::Minus,
        Scopes::ArmView,
        || Action::ArmView(ArmKey::Zoom(1.0 / ZOOM_STEP)),
        "zoom out",
        || tr!("access-key-zoom-out"),
    ),
    Binding::moving(
        Key::T,
        || push(0.0, 1.0),
        "push the first run's tool up while held",
        || tr!("access-key-push-up"),
    ),
    Binding::moving(
        Key::G,
        || push(0.0, -1.0),
        "push the first run's tool down while held",
        || tr!("access-key-push-down"),
    ),
    Binding::moving(
        Key::F,
        || push(-1.0, 0.0),
        "push the first run's tool left while held",
        || tr!("access-key-push-left"),
    ),
    Binding::moving(
        Key::H,
        || push(1.0, 0.0),
        "push the first run's tool right while held",
        || tr!("access-key-push-right"),
    ),
];

/// Where the focus was as the last frame ended, and whether a popup (a menu, a combo box's
/// list) was open: this frame's keys were pressed there. egui drops the focus on Escape
/// before the app sees the frame, so the focus now would put an Escape pressed in a text
/// field outside it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Focus {
    pub scope: Scope,
    pub popup: bool,
}

fn remembered() -> egui::Id {
    egui::Id::unique("fuzzyarm key focus")
}

/// Keeps where the focus is at the end of a frame, for the next frame's keys.
pub fn remember(ctx: &egui::Context) {
    let focus = Focus {
        scope: scope_now(ctx),
        popup: egui::Popup::is_any_open(ctx),
    };
    ctx.data_mut(|d| d.insert_temp(remembered(), focus));
}

/// Where this frame's keys were pressed: where the focus is, but for an Escape that egui has
/// just taken the focus away for, where it was as the last frame ended.
pub fn focus(ctx: &egui::Context) -> Focus {
    let last: Option<Focus> = ctx.data(|d| d.get_temp(remembered()));
    let now = scope_now(ctx);
    let dropped = now == Scope::App && ctx.input(|i| i.key_pressed(Key::Escape));
    Focus {
        scope: last.filter(|_| dropped).map_or(now, |last| last.scope),
        popup: last.is_some_and(|last| last.popup),
    }
}

/// Where the focus is now.
fn scope_now(ctx: &egui::Context) -> Scope {
    match ctx.memory(|m| m.focused()) {
        None => Scope::App,
        Some(id) if id == crate::render::arm_view::ArmView::id() => Scope::ArmView,
        // A text field keeps its state under its id (a number box being typed into too).
        Some(id) if egui::TextEdit::load_state(ctx, id).is_some() => Scope::Text,
        Some(_) => Scope::Control,
    }
}

/// The actions of the keys pressed this frame where `focus` says, in the table's order. A
/// key with Ctrl or Cmd is a shortcut, not the key; Escape with a popup open only closes it.
pub fn actions(ctx: &egui::Context, focus: Focus) -> Vec<Action> {
    let scope = focus.scope;
    ctx.input(|input| {
        if input.modifiers.command || input.modifiers.ctrl {
            return Vec::new();
        }
        KEYS.iter()
            .filter(|binding| !(focus.popup && binding.key == Key::Escape))
            .filter(|binding| {
                let on = match binding.held {
                    true => input.key_down(binding.key),
                    false => input.key_pressed(binding.key),
                };
                binding.scopes.covers(scope) && on
            })
            .map(|binding| (binding.action)())
            .collect()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_key_does_two_things_in_one_scope() {
        for scope in [Scope::App, Scope::ArmView, Scope::Control, Scope::Text] {
            let mut seen = Vec::new();
            for binding in KEYS.iter().filter(|b| b.scopes.covers(scope)) {
                assert!(
                    !seen.contains(&binding.key),
                    "{:?} is bound twice in {scope:?}",
                    binding.key
                );
                seen.push(binding.key);
            }
        }
    }

    #[test]
    fn a_focused_control_keeps_the_keys_it_takes() {
        for binding in KEYS.iter().filter(|b| b.scopes.covers(Scope::Control)) {
            assert!(
                !CONTROL_KEYS.contains(&binding.key),
                "{:?} ({}) would act while a control takes it",
                binding.key,
                binding.does
            );
        }
    }

    #[test]
    fn the_sheet_says_each_key_in_the_catalogues_english() {
        crate::app::lang::set(crate::app::lang::Lang::En);
        for binding in &KEYS {
            assert_eq!((binding.says)(), binding.does, "{:?}", binding.key);
        }
    }

    #[test]
    fn a_text_field_keeps_its_keys() {
        let taken: Vec<Key> = KEYS
            .iter()
            .filter(|b| b.scopes.covers(Scope::Text))
            .map(|b| b.key)
            .collect();
        assert_eq!(taken, [Key::Escape]);
    }
}
