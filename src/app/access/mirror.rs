//! egui's AccessKit tree as the page's ARIA elements, without the DOM: each frame's
//! [`accesskit::TreeUpdate`] becomes a list of [`AriaNode`]s and the [`Changes`] since the last
//! frame, which `dom` applies. Kept apart from the browser so that it is tested natively.
//!
//! egui sends the whole tree every frame; only what differs from the last frame reaches the
//! DOM, so a frame where nothing moved writes nothing.

use crate::app::lang::tr;
use eframe::egui::accesskit::{self, Live, Node, NodeId, Role, Toggled, TreeUpdate};
use std::collections::HashMap;

/// What a node becomes in the page: the element and its ARIA role.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Element {
    Button,
    /// `<input type="range">`: arrow keys, Page Up/Down and Home/End, and `aria-valuenow`.
    Slider,
    /// A number one drags or types (egui's `DragValue`).
    SpinButton,
    TextBox,
    TextArea,
    CheckBox,
    Radio,
    ComboBox,
    Link,
    Tab,
    TabList,
    MenuItem,
    Menu,
    ProgressBar,
    Image,
    Heading,
    /// A window of the app: a non-modal dialog named by its title.
    Dialog,
    List,
    ListItem,
    Table,
    Row,
    Cell,
    ColumnHeader,
    RowHeader,
    Tooltip,
    /// Static text.
    Text,
    /// A container without a meaning of its own.
    Group,
}

impl Element {
    fn of(role: Role) -> Self {
        match role {
            Role::Button | Role::DefaultButton | Role::DisclosureTriangle => Self::Button,
            Role::Slider => Self::Slider,
            Role::SpinButton => Self::SpinButton,
            Role::TextInput
            | Role::SearchInput
            | Role::EmailInput
            | Role::NumberInput
            | Role::PasswordInput
            | Role::PhoneNumberInput
            | Role::UrlInput
            | Role::DateInput => Self::TextBox,
            Role::MultilineTextInput => Self::TextArea,
            Role::CheckBox | Role::Switch => Self::CheckBox,
            Role::RadioButton => Self::Radio,
            Role::ComboBox | Role::EditableComboBox => Self::ComboBox,
            Role::Link => Self::Link,
            Role::Tab => Self::Tab,
            Role::TabList => Self::TabList,
            Role::MenuItem | Role::MenuItemCheckBox | Role::MenuItemRadio | Role::ListBoxOption => {
                Self::MenuItem
            }
            Role::Menu | Role::MenuBar | Role::MenuListPopup | Role::ListBox => Self::Menu,
            Role::ProgressIndicator | Role::Meter => Self::ProgressBar,
            Role::Image => Self::Image,
            Role::Heading => Self::Heading,
            Role::Window | Role::Dialog | Role::AlertDialog => Self::Dialog,
            Role::List => Self::List,
            Role::ListItem => Self::ListItem,
            Role::Table | Role::Grid => Self::Table,
            Role::Row => Self::Row,
            Role::Cell | Role::GridCell => Self::Cell,
            Role::ColumnHeader => Self::ColumnHeader,
            Role::RowHeader => Self::RowHeader,
            Role::Tooltip => Self::Tooltip,
            Role::Label => Self::Text,
            _ => Self::Group,
        }
    }

    /// The HTML tag. Sliders and text are real form elements, so the browser's own semantics
    /// (and a screen reader's slider gestures) apply.
    pub fn tag(self) -> &'static str {
        match self {
            Self::Button => "button",
            Self::Slider | Self::TextBox => "input",
            Self::TextArea => "textarea",
            Self::Heading => "h2",
            _ => "div",
        }
    }

    /// The `type` of an `<input>`.
    pub fn input_type(self) -> Option<&'static str> {
        match self {
            Self::Slider => Some("range"),
            Self::TextBox => Some("text"),
            _ => None,
        }
    }

    /// The explicit `role`, where the tag does not carry it.
    pub fn role(self) -> Option<&'static str> {
        Some(match self {
            Self::Button | Self::Slider | Self::TextBox | Self::TextArea | Self::Heading => {
                return None;
            }
            Self::SpinButton => "spinbutton",
            Self::CheckBox => "checkbox",
            Self::Radio => "radio",
            Self::ComboBox => "combobox",
            Self::Link => "link",
            Self::Tab => "tab",
            Self::TabList => "tablist",
            Self::MenuItem => "menuitem",
            Self::Menu => "menu",
            Self::ProgressBar => "progressbar",
            Self::Image => "img",
            Self::Dialog => "dialog",
            Self::List => "list",
            Self::ListItem => "listitem",
            Self::Table => "table",
            Self::Row => "row",
            Self::Cell => "cell",
            Self::ColumnHeader => "columnheader",
            Self::RowHeader => "rowheader",
            Self::Tooltip => "tooltip",
            Self::Text | Self::Group => return None,
        })
    }

    /// Whether other elements may sit inside it. A button's or a field's content is its name,
    /// so egui's children of such a node are placed beside it instead (ARIA forbids nesting
    /// controls).
    pub fn holds_children(self) -> bool {
        !matches!(
            self,
            Self::Button
                | Self::Slider
                | Self::SpinButton
                | Self::TextBox
                | Self::TextArea
                | Self::CheckBox
                | Self::Radio
                | Self::ComboBox
                | Self::Link
                | Self::Tab
                | Self::MenuItem
                | Self::ProgressBar
                | Self::Image
                | Self::Text
        )
    }

    /// Whether its name is its text content (a button's, a heading's), not `aria-label`.
    pub fn named_by_content(self) -> bool {
        matches!(
            self,
            Self::Button
                | Self::Heading
                | Self::Text
                | Self::Link
                | Self::Tab
                | Self::MenuItem
                | Self::Cell
                | Self::ColumnHeader
                | Self::RowHeader
                | Self::ListItem
                | Self::Tooltip
        )
    }

    /// Whether it is a field that takes typing (the browser keeps its keys).
    pub fn takes_text(self) -> bool {
        matches!(self, Self::TextBox | Self::TextArea)
    }
}

/// A number a slider or a progress bar holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    pub now: f64,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub step: Option<f64>,
}

/// The states ARIA carries as attributes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct States {
    /// `aria-checked` (`None`: not a checkable thing; `Some(None)`: mixed).
    pub checked: Option<Option<bool>>,
    pub expanded: Option<bool>,
    pub selected: Option<bool>,
    pub disabled: bool,
    /// egui can focus it (it takes the Focus action).
    pub focusable: bool,
}

/// One element of the mirror.
#[derive(Clone, Debug, PartialEq)]
pub struct AriaNode {
    pub element: Element,
    /// The element it sits in (the nearest ancestor that holds children); `None` for the root.
    pub parent: Option<u64>,
    /// Its accessible name: a label of its own, else a label's text, else a value's.
    pub name: String,
    /// The nodes whose text names it, where it has no name of its own (`aria-labelledby`).
    pub labelled_by: Vec<u64>,
    /// A text field's content, or a value shown beside the name (a combo box's choice).
    pub value: Option<String>,
    pub range: Option<Range>,
    pub states: States,
    /// A heading's level.
    pub level: Option<usize>,
    pub description: Option<String>,
    /// Where egui drew it, in points: `[x0, y0, x1, y1]`.
    pub bounds: Option<[f64; 4]>,
    /// Whether a change of its text is announced (a notice politely, a divergence at once).
    pub live: Option<Live>,
}

impl AriaNode {
    fn from_node(node: &Node, parent: Option<u64>) -> Self {
        let element = Element::of(node.role());
        let label = node.label().map(str::to_owned);
        // egui puts a label's text in its value (`Response::fill_accesskit_node_from_widget_info`).
        let value = node.value().map(str::to_owned);
        let (name, value) = match (element, label, value) {
            (Element::Text | Element::Heading, None, Some(text)) => (text, None),
            (_, Some(label), value) => (label, value),
            (_, None, value) => (String::new(), value),
        };
        let range = node.numeric_value().map(|now| Range {
            now,
            min: node.min_numeric_value(),
            max: node.max_numeric_value(),
            step: node.numeric_value_step(),
        });
        let checked = node.toggled().map(|toggled| match toggled {
            Toggled::True => Some(true),
            Toggled::False => Some(false),
            Toggled::Mixed => None,
        });
        let bounds = node
            .bounds()
            .map(|rect| [rect.x0, rect.y0, rect.x1, rect.y1]);
        Self {
            element,
            parent,
            name,
            labelled_by: node.labelled_by().iter().map(|id| id.0).collect(),
            value,
            range,
            states: States {
                checked,
                expanded: node.is_expanded(),
                selected: node.is_selected(),
                disabled: node.is_disabled(),
                focusable: node.supports_action(accesskit::Action::Focus),
            },
            level: node.level(),
            description: node.description().map(str::to_owned),
            bounds,
            live: node.live().filter(|live| *live != Live::Off),
        }
    }

    /// A node with nothing to say and nothing to do: an unnamed container or empty text is
    /// left out, its children kept.
    fn is_empty(&self) -> bool {
        matches!(self.element, Element::Group | Element::Text)
            && self.name.is_empty()
            && self.labelled_by.is_empty()
            && self.description.is_none()
            && !self.states.focusable
    }

    /// What a live region says of it: its name, and its value after a colon.
    fn said(&self) -> String {
        match &self.value {
            Some(value) if !self.name.is_empty() => tr!(
                "access-live-named-value",
                name = self.name.as_str(),
                value = value.as_str(),
            ),
            Some(value) => value.clone(),
            None => self.name.clone(),
        }
    }
}

/// What changed since the last frame, for the DOM to apply in this order: remove, create,
/// update, then put the children of `reordered` in their order (parents before children).
#[derive(Debug, Default, PartialEq)]
pub struct Changes {
    pub removed: Vec<u64>,
    pub created: Vec<u64>,
    pub updated: Vec<u64>,
    pub reordered: Vec<u64>,
    /// The node egui's focus moved to (`Some(None)`: to none of the mirrored nodes).
    pub focus: Option<Option<u64>>,
    /// What live nodes say, new or changed this frame, and how urgently.
    pub announce: Vec<(Live, String)>,
}

impl Changes {
    pub fn is_empty(&self) -> bool {
        *self == Self::default()
    }
}

/// The tree as the page last showed it.
#[derive(Default)]
pub struct Mirror {
    nodes: HashMap<u64, AriaNode>,
    children: HashMap<u64, Vec<u64>>,
    root: Option<u64>,
    focus: Option<u64>,
}

impl Mirror {
    pub fn node(&self, id: u64) -> Option<&AriaNode> {
        self.nodes.get(&id)
    }

    /// The mirrored children of `id`, in the order egui laid them out.
    pub fn children(&self, id: u64) -> &[u64] {
        self.children.get(&id).map_or(&[], Vec::as_slice)
    }

    pub fn root(&self) -> Option<u64> {
        self.root
    }

    /// The node egui's focus is on, if it is mirrored.
    pub fn focus(&self) -> Option<u64> {
        self.focus
    }

    /// Every mirrored node in document order (depth first from the root).
    pub fn in_order(&self) -> Vec<u64> {
        let mut order = Vec::with_capacity(self.nodes.len());
        let mut stack: Vec<u64> = self.root.into_iter().collect();
        while let Some(id) = stack.pop() {
            order.push(id);
            stack.extend(self.children(id).iter().rev());
        }
        order
    }

    /// Takes egui's whole tree of this frame and says what differs from the last.
    pub fn sync(&mut self, update: &TreeUpdate) -> Changes {
        let Some(root) = update.tree.as_ref().map(|tree| tree.root) else {
            // egui always sends the whole tree; a partial update would need the last one.
            return Changes::default();
        };
        let by_id: HashMap<NodeId, &Node> = update.nodes.iter().map(|(id, n)| (*id, n)).collect();
        let mut nodes = HashMap::with_capacity(by_id.len());
        let mut children: HashMap<u64, Vec<u64>> = HashMap::new();
        // Depth first, each entry with the mirrored element it falls in.
        let mut stack = vec![(root, None::<u64>)];
        let mut visited = std::collections::HashSet::new();
        while let Some((id, container)) = stack.pop() {
            let Some(node) = by_id.get(&id) else { continue };
            if !visited.insert(id) || node.is_hidden() {
                continue;
            }
            let mut aria = AriaNode::from_node(node, container);
            // egui's menu entries are buttons and check boxes: in a menu, ARIA wants items.
            let in_menu = container
                .and_then(|c| nodes.get(&c))
                .is_some_and(|parent: &AriaNode| parent.element == Element::Menu);
            if in_menu && matches!(aria.element, Element::Button | Element::CheckBox) {
                aria.element = Element::MenuItem;
            }
            let is_root = container.is_none();
            let kept = is_root || !aria.is_empty();
            let inner = if kept {
                if let Some(parent) = container {
                    children.entry(parent).or_default().push(id.0);
                }
                if is_root {
                    aria.element = Element::Group;
                }
                let holds = aria.element.holds_children();
                nodes.insert(id.0, aria);
                if holds { Some(id.0) } else { container }
            } else {
                container
            };
            for child in node.children().iter().rev() {
                stack.push((*child, inner));
            }
        }
        let mut changes = Changes::default();
        for id in self.nodes.keys() {
            if !nodes.contains_key(id) {
                changes.removed.push(*id);
            }
        }
        changes.removed.sort_unstable();
        let order = {
            let previous = std::mem::replace(&mut self.nodes, nodes);
            let previous_children = std::mem::replace(&mut self.children, children);
            // A hidden root leaves nothing to mirror.
            self.root = self.nodes.contains_key(&root.0).then_some(root.0);
            let order = self.in_order();
            for id in &order {
                let (old, new) = (previous.get(id), self.nodes.get(id));
                match old {
                    None => changes.created.push(*id),
                    Some(old) if Some(old) != new => changes.updated.push(*id),
                    Some(_) => {}
                }
                // A live node is said when its text appears or changes, not when it moves.
                if let Some((live, text)) = new.and_then(|n| Some((n.live?, n.said())))
                    && !text.is_empty()
                    && old.map(AriaNode::said) != Some(text.clone())
                {
                    changes.announce.push((live, text));
                }
                if previous_children.get(id).map_or(&[][..], Vec::as_slice) != self.children(*id) {
                    changes.reordered.push(*id);
                }
            }
            order
        };
        let focus = Some(update.focus.0).filter(|id| self.nodes.contains_key(id) && *id != root.0);
        if focus != self.focus {
            changes.focus = Some(focus);
            self.focus = focus;
        }
        debug_assert_eq!(order.len(), self.nodes.len());
        changes
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used, reason = "tests")]

    use super::*;
    use eframe::egui;

    /// One frame of `ui` in a context that builds AccessKit trees; returns its tree.
    fn frame(ctx: &egui::Context, mut ui: impl FnMut(&mut egui::Ui)) -> TreeUpdate {
        let mut output = ctx.run_ui(egui::RawInput::default(), |root| ui(root));
        // No painter takes the font atlas here.
        output.textures_delta.clear();
        output
            .platform_output
            .accesskit_update
            .expect("accesskit is enabled")
    }

    fn context() -> egui::Context {
        let ctx = egui::Context::default();
        ctx.enable_accesskit();
        ctx
    }

    fn find<'a>(mirror: &'a Mirror, element: Element, name: &str) -> (u64, &'a AriaNode) {
        mirror
            .in_order()
            .into_iter()
            .map(|id| (id, mirror.node(id).unwrap()))
            .find(|(_, node)| node.element == element && node.name == name)
            .unwrap_or_else(|| panic!("no {element:?} named {name:?}"))
    }

    #[test]
    fn widgets_become_elements_with_names_values_and_states() {
        let ctx = context();
        let mut mirror = Mirror::default();
        let mut gain = 4.0_f64;
        let mut on = true;
        let update = frame(&ctx, |ui| {
            ui.heading("Gains");
            ui.label("The robust law's gain");
            ui.add(egui::Slider::new(&mut gain, 0.0..=10.0).text("gamma"));
            ui.checkbox(&mut on, "observer");
            let _ = ui.button("Play");
        });
        let changes = mirror.sync(&update);
        assert_eq!(changes.created.len(), mirror.in_order().len());
        assert!(changes.updated.is_empty() && changes.removed.is_empty());

        // egui's heading is a label in a larger font.
        find(&mirror, Element::Text, "Gains");
        find(&mirror, Element::Text, "The robust law's gain");
        let (_, button) = find(&mirror, Element::Button, "Play");
        assert!(button.states.focusable && !button.states.disabled);
        let (_, check) = find(&mirror, Element::CheckBox, "observer");
        assert_eq!(check.states.checked, Some(Some(true)));
        let (slider_id, slider) = mirror
            .in_order()
            .into_iter()
            .map(|id| (id, mirror.node(id).unwrap()))
            .find(|(_, n)| n.element == Element::Slider)
            .unwrap();
        let range = slider.range.unwrap();
        assert_eq!(
            (range.now, range.min, range.max),
            (4.0, Some(0.0), Some(10.0))
        );
        // The slider's "gamma" names it, through its label or aria-labelledby.
        assert!(
            slider.name == "gamma"
                || slider
                    .labelled_by
                    .iter()
                    .any(|id| mirror.node(*id).is_some_and(|l| l.name == "gamma")),
            "{slider:?}"
        );
        assert_eq!(slider.element.input_type(), Some("range"));
        assert!(mirror.node(slider_id).unwrap().bounds.is_some());
    }

    #[test]
    fn only_what_changed_is_reported() {
        let ctx = context();
        let mut mirror = Mirror::default();
        let mut gain = 4.0_f64;
        let mut show_reset = true;
        let draw = |ctx: &egui::Context, gain: &mut f64, show_reset: bool| {
            frame(ctx, |ui| {
                ui.add(egui::Slider::new(gain, 0.0..=10.0).text("gamma"));
                let _ = ui.button("Play");
                if show_reset {
                    let _ = ui.button("Reset");
                }
            })
        };
        mirror.sync(&draw(&ctx, &mut gain, show_reset));
        // The same frame again: nothing for the DOM to do.
        assert!(mirror.sync(&draw(&ctx, &mut gain, show_reset)).is_empty());

        gain = 6.5;
        let changes = mirror.sync(&draw(&ctx, &mut gain, show_reset));
        // The slider and its number box, nothing else.
        let moved: Vec<_> = changes
            .updated
            .iter()
            .map(|id| mirror.node(*id).unwrap())
            .collect();
        assert!(!moved.is_empty() && moved.len() <= 2, "{changes:?}");
        for node in &moved {
            assert_eq!(node.range.unwrap().now, 6.5, "{node:?}");
        }
        assert!(changes.created.is_empty() && changes.removed.is_empty());

        show_reset = false;
        let (reset, _) = find(&mirror, Element::Button, "Reset");
        let changes = mirror.sync(&draw(&ctx, &mut gain, show_reset));
        assert_eq!(changes.removed, vec![reset]);
        assert!(mirror.node(reset).is_none());
        assert!(
            !changes.reordered.is_empty(),
            "the parent's children changed"
        );
    }

    #[test]
    fn children_of_a_control_sit_beside_it_and_unnamed_groups_vanish() {
        let ctx = context();
        let mut mirror = Mirror::default();
        mirror.sync(&frame(&ctx, |ui| {
            ui.horizontal(|ui| {
                ui.vertical(|ui| {
                    let _ = ui.button("Deep");
                });
            });
        }));
        for id in mirror.in_order() {
            let node = mirror.node(id).unwrap();
            if let Some(parent) = node.parent {
                assert!(mirror.node(parent).unwrap().element.holds_children());
            }
            assert!(!node.is_empty() || Some(id) == mirror.root(), "{node:?}");
        }
        let (deep, button) = find(&mirror, Element::Button, "Deep");
        assert!(mirror.children(deep).is_empty());
        assert!(button.parent.is_some());
    }

    #[test]
    fn a_live_node_is_announced_when_it_appears_or_changes() {
        let ctx = context();
        let mut mirror = Mirror::default();
        let draw = |ctx: &egui::Context, text: &str, moved: bool| {
            frame(ctx, |ui| {
                let _ = ui.button("Play");
                if moved {
                    ui.add_space(40.0);
                }
                let notice = ui.label(text);
                // As `access::mark_live` marks it.
                ui.ctx()
                    .accesskit_node_builder(notice.id, |node| node.set_live(Live::Polite));
            })
        };
        let changes = mirror.sync(&draw(&ctx, "the runs are reset", false));
        assert_eq!(
            changes.announce,
            vec![(Live::Polite, "the runs are reset".to_owned())]
        );
        let again = mirror.sync(&draw(&ctx, "the runs are reset", false));
        assert!(again.announce.is_empty(), "said once");
        let moved = mirror.sync(&draw(&ctx, "the runs are reset", true));
        assert!(!moved.updated.is_empty(), "the notice moved: {moved:?}");
        assert!(moved.announce.is_empty(), "said again when it only moved");
        let changed = mirror.sync(&draw(&ctx, "could not read x.json", true));
        assert_eq!(
            changed.announce,
            vec![(Live::Polite, "could not read x.json".to_owned())]
        );
    }

    #[test]
    fn focus_is_reported_when_it_moves() {
        let ctx = context();
        let mut mirror = Mirror::default();
        let mut ids = Vec::new();
        let draw = |ctx: &egui::Context, ids: &mut Vec<egui::Id>| {
            frame(ctx, |ui| {
                ids.clear();
                ids.push(ui.button("One").id);
                ids.push(ui.button("Two").id);
            })
        };
        assert_eq!(mirror.sync(&draw(&ctx, &mut ids)).focus, None);
        ctx.memory_mut(|m| m.request_focus(ids[1]));
        let changes = mirror.sync(&draw(&ctx, &mut ids));
        let (two, _) = find(&mirror, Element::Button, "Two");
        assert_eq!(changes.focus, Some(Some(two)));
        assert_eq!(mirror.focus(), Some(two));
        assert_eq!(
            mirror.sync(&draw(&ctx, &mut ids)).focus,
            None,
            "no move, no report"
        );
    }
}
