//! The mirror in the page: one hidden element per [`AriaNode`], placed over what egui drew, in
//! a `<main id="fuzzyarm-a11y">` beside the canvas. eframe's web backend drops egui's AccessKit
//! tree; this gives it to screen readers and to the browser's accessibility tree.
//!
//! The elements drive the app: focusing one focuses its widget, a click or a screen reader's
//! activation clicks it, a slider's or a field's new value is set. Keys pressed while an
//! element has the focus go to egui, so the page has one key map (egui's Tab order included);
//! a field a screen reader typed into keeps its own keys. When egui's focus moves by keyboard,
//! the browser's focus follows it onto the element, so a screen reader says where it is.

use super::mirror::{AriaNode, Changes, Element, Mirror};
use crate::app::lang::tr;
use crate::app::profile::Span;
use eframe::egui;
use eframe::egui::accesskit;
use eframe::wasm_bindgen::JsCast as _;
use eframe::wasm_bindgen::closure::Closure;
use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;
use web_sys::{Document, HtmlElement};

/// The overlay's id in the page.
pub const ROOT_ID: &str = "fuzzyarm-a11y";
/// eframe's text agent's name until a field is focused.
fn agent_name() -> String {
    tr!("access-text-agent")
}
/// Seconds within which the same words in a region are not said again.
const REPEAT_SECONDS: f64 = 2.0;
/// How often (frames) the overlay's cost is written to its `data-stats`.
const STATS_EVERY: u32 = 30;

thread_local! {
    static PAGE: RefCell<Option<Page>> = const { RefCell::new(None) };
}

/// What the page's listeners queue for egui's next frame.
#[derive(Default)]
struct Inbox {
    events: Vec<egui::Event>,
    /// A Tab went to egui: its focus moves by keyboard, and the browser's should follow.
    tabbed: bool,
}

struct Page {
    document: Document,
    canvas: HtmlElement,
    root: HtmlElement,
    /// `aria-live` regions that stay in the page, so what is written into them is said
    /// (a region inserted with its text is often not): polite, then assertive.
    live: [HtmlElement; 2],
    /// What each region last said, and when: the same words again within `REPEAT_SECONDS`
    /// are one notice met twice (a node whose id moved), not a new one.
    said: [Option<(String, web_time::Instant)>; 2],
    elements: HashMap<u64, HtmlElement>,
    mirror: Mirror,
    inbox: Rc<RefCell<Inbox>>,
    /// CSS pixels per egui point, as last placed.
    scale: f64,
    cost: Span,
    frames: u32,
    /// Kept alive as long as the page.
    _listeners: Vec<Closure<dyn FnMut(web_sys::Event)>>,
}

/// Builds the overlay beside `canvas` and listens on it. Once per page; a page without a
/// document or canvas gets no mirror (and says so in the console).
pub fn install(ctx: &egui::Context) {
    match Page::new(ctx) {
        Ok(page) => PAGE.with(|slot| *slot.borrow_mut() = Some(page)),
        Err(error) => log::warn!("no accessibility mirror: {error}"),
    }
}

/// Before egui's frame: what the overlay's listeners collected, and whether it has the focus
/// (eframe counts only the canvas's: without this, egui would not draw its focus ring).
pub fn input(raw: &mut egui::RawInput) {
    PAGE.with(|slot| {
        if let Some(page) = slot.borrow_mut().as_mut() {
            let mut inbox = page.inbox.borrow_mut();
            raw.events.append(&mut inbox.events);
            if raw.events.iter().any(|event| {
                matches!(
                    event,
                    egui::Event::Key {
                        key: egui::Key::Tab,
                        pressed: true,
                        ..
                    }
                )
            }) {
                inbox.tabbed = true;
            }
            drop(inbox);
            if page.has_focus() {
                raw.focused = true;
            }
        }
    });
}

/// After egui's frame: its tree into the overlay.
pub fn output(update: &accesskit::TreeUpdate, pixels_per_point: f32) {
    PAGE.with(|slot| {
        if let Some(page) = slot.borrow_mut().as_mut() {
            let started = web_time::Instant::now();
            page.apply(update, pixels_per_point);
            page.cost.record(1000.0 * started.elapsed().as_secs_f32());
            page.frames += 1;
            if page.frames % STATS_EVERY == 0 {
                page.publish_stats();
            }
        }
    });
}

/// `key` of a `KeyboardEvent` as egui's key, with its modifiers.
fn key_event(event: &web_sys::KeyboardEvent, pressed: bool) -> Option<egui::Event> {
    let key = egui::Key::from_name(&event.key())?;
    Some(egui::Event::Key {
        key,
        physical_key: egui::Key::from_name(&event.code()),
        pressed,
        repeat: pressed && event.repeat(),
        modifiers: modifiers(event),
    })
}

fn modifiers(event: &web_sys::KeyboardEvent) -> egui::Modifiers {
    egui::Modifiers {
        alt: event.alt_key(),
        ctrl: event.ctrl_key(),
        shift: event.shift_key(),
        mac_cmd: event.meta_key(),
        command: event.ctrl_key() || event.meta_key(),
    }
}

/// The mirrored node an event happened on.
fn node_of(event: &web_sys::Event) -> Option<u64> {
    let target = event.target()?.dyn_into::<web_sys::Element>().ok()?;
    let element = target.closest("[data-node]").ok()??;
    element.get_attribute("data-node")?.parse().ok()
}

fn request(
    node: u64,
    action: accesskit::Action,
    data: Option<accesskit::ActionData>,
) -> egui::Event {
    egui::Event::AccessKitActionRequest(accesskit::ActionRequest {
        action,
        target_tree: accesskit::TreeId::ROOT,
        target_node: accesskit::NodeId(node),
        data,
    })
}

impl Page {
    fn new(ctx: &egui::Context) -> Result<Self, String> {
        let document = web_sys::window()
            .and_then(|w| w.document())
            .ok_or("the page has no document")?;
        let canvas = document
            .get_element_by_id("the_canvas_id")
            .and_then(|c| c.dyn_into::<HtmlElement>().ok())
            .ok_or("the page has no canvas")?;
        let root = document
            .create_element("main")
            .map_err(|_| "cannot create the overlay")?
            .dyn_into::<HtmlElement>()
            .map_err(|_| "the overlay is not an HTML element")?;
        root.set_id(ROOT_ID);
        // A landmark, not `role="application"`: a screen reader keeps its reading keys for
        // the lab's text; the controls take theirs when focused.
        let _ = root.set_attribute("aria-label", &tr!("access-landmark"));
        if let Some(parent) = canvas.parent_node() {
            let _ = parent.insert_before(&root, canvas.next_sibling().as_ref());
        }
        // eframe's text agent (the `<input>` it types through) sits right after the canvas.
        let live = [
            live_region(&document, &root, "status", "polite")?,
            live_region(&document, &root, "alert", "assertive")?,
        ];
        let inbox = Rc::new(RefCell::new(Inbox::default()));
        let listeners = listen(&root, &inbox, ctx);
        Ok(Self {
            document,
            canvas,
            root,
            live,
            said: [None, None],
            elements: HashMap::new(),
            mirror: Mirror::default(),
            inbox,
            scale: 1.0,
            cost: Span::default(),
            frames: 0,
            _listeners: listeners,
        })
    }

    /// Whether the browser's focus is on one of the overlay's elements.
    fn has_focus(&self) -> bool {
        self.document
            .active_element()
            .is_some_and(|active| self.root.contains(Some(&active)))
    }

    fn apply(&mut self, update: &accesskit::TreeUpdate, pixels_per_point: f32) {
        self.follow_language();
        let device_pixel_ratio = web_sys::window().map_or(1.0, |w| w.device_pixel_ratio());
        let scale = f64::from(pixels_per_point) / device_pixel_ratio.max(1e-3);
        let rescaled = (scale - self.scale).abs() > 1e-9;
        self.scale = scale;
        let changes = self.mirror.sync(update);
        // Taken every frame: a Tab is this frame's, not a later mouse click's.
        let tabbed = std::mem::take(&mut self.inbox.borrow_mut().tabbed);
        if changes.is_empty() && !rescaled {
            return;
        }
        let had_focus = self.has_focus();
        self.write(&changes, rescaled);
        // An element moved, replaced or removed loses the browser's focus: it goes to the
        // element of egui's focus, else to the canvas, never to the page's body.
        if had_focus && !self.has_focus() {
            let focused = (self.mirror.focus())
                .filter(|id| {
                    self.mirror
                        .node(*id)
                        .is_some_and(|n| !n.element.takes_text())
                })
                .and_then(|id| self.elements.get(&id));
            focus_element(focused.unwrap_or(&self.canvas));
        }
        // A field left after typing takes egui's value again (which may have reformatted it).
        if changes.focus.is_some() {
            for (id, element) in &self.elements {
                if let Some(node) = self.mirror.node(*id).filter(|n| n.element.takes_text()) {
                    write_value(element, node);
                }
            }
        }
        self.announce(&changes);
        self.follow_focus(&changes, tabbed);
    }

    /// Names the overlay and the text agent again when the UI's language changed (the
    /// landmark's name differs from the catalogue's).
    fn follow_language(&mut self) {
        let landmark = tr!("access-landmark");
        if self.root.get_attribute("aria-label").as_deref() == Some(landmark.as_str()) {
            return;
        }
        let _ = self.root.set_attribute("aria-label", &landmark);
        label_text_agent(&self.canvas, &agent_name(), false);
    }

    /// Writes what the live nodes say into the regions; the latest of each kind stands. The
    /// same words again (a notice repeated) differ by a trailing no-break space, so the region
    /// changes and is read again.
    fn announce(&mut self, changes: &Changes) {
        for (live, text) in &changes.announce {
            let which = usize::from(*live == accesskit::Live::Assertive);
            let now = web_time::Instant::now();
            let repeated = self.said[which].as_ref().is_some_and(|(said, at)| {
                said == text && now.duration_since(*at).as_secs_f64() < REPEAT_SECONDS
            });
            if repeated {
                continue;
            }
            self.said[which] = Some((text.clone(), now));
            let region = &self.live[which];
            let text = if region.text_content().as_deref() == Some(text.as_str()) {
                format!("{text}\u{a0}")
            } else {
                text.clone()
            };
            region.set_text_content(Some(&text));
        }
    }

    fn write(&mut self, changes: &Changes, rescaled: bool) {
        for id in &changes.removed {
            if let Some(element) = self.elements.remove(id) {
                element.remove();
            }
        }
        for id in &changes.created {
            let Some(node) = self.mirror.node(*id) else {
                continue;
            };
            if let Some(element) = create(&self.document, *id, node.element) {
                self.elements.insert(*id, element);
            }
        }
        let rewrite: Vec<u64> = if rescaled {
            self.mirror.in_order()
        } else {
            changes
                .created
                .iter()
                .chain(&changes.updated)
                .copied()
                .collect()
        };
        for id in rewrite {
            self.write_node(id, changes.updated.contains(&id));
        }
        for parent in &changes.reordered {
            let container = if Some(*parent) == self.mirror.root() {
                Some(&self.root)
            } else {
                self.elements.get(parent)
            };
            let Some(container) = container else { continue };
            // Only what is out of place moves: a moved element loses the browser's focus.
            let mut next = mirrored_from(container.first_child());
            for child in self.mirror.children(*parent) {
                let Some(element) = self.elements.get(child) else {
                    continue;
                };
                if element.is_same_node(next.as_ref()) {
                    next = mirrored_from(element.next_sibling());
                } else {
                    let _ = container.insert_before(element, next.as_ref());
                }
            }
        }
    }

    fn write_node(&mut self, id: u64, was_there: bool) {
        let Some(node) = self.mirror.node(id) else {
            return;
        };
        if Some(id) == self.mirror.root() {
            return;
        }
        let Some(element) = self.elements.get(&id) else {
            return;
        };
        // A node whose kind changed gets a new element (its tag, type and role go with it).
        let kind = format!("{:?}", node.element);
        let same_kind = element.get_attribute("data-kind").as_deref() == Some(kind.as_str());
        let element = if was_there && !same_kind {
            let Some(fresh) = create(&self.document, id, node.element) else {
                return;
            };
            while let Some(child) = element.first_child() {
                let _ = fresh.append_child(&child);
            }
            element.replace_with_with_node_1(&fresh).ok();
            self.elements.insert(id, fresh);
            &self.elements[&id]
        } else {
            element
        };
        write_attributes(element, node, self.scale, &self.mirror);
    }

    /// Moves the browser's focus with egui's when it moved by keyboard (a Tab, or keys on the
    /// overlay), never when a mouse click moved it: a pointer user keeps the canvas.
    fn follow_focus(&mut self, changes: &Changes, tabbed: bool) {
        let Some(focus) = changes.focus else { return };
        if !(tabbed || self.has_focus()) {
            return;
        }
        let target = focus.and_then(|id| Some((self.elements.get(&id)?, self.mirror.node(id)?)));
        match target {
            Some((element, node)) if !node.element.takes_text() => focus_element(element),
            // A text field types through eframe's text agent, which takes the focus from the
            // canvas; its name goes to the agent so a screen reader says which field it is.
            Some((_, node)) => {
                label_text_agent(&self.canvas, &self.name_of(node), false);
                focus_element(&self.canvas);
            }
            None if self.has_focus() => focus_element(&self.canvas),
            None => {}
        }
    }

    /// A node's name as a screen reader hears it: its own, else its labels' text.
    fn name_of(&self, node: &AriaNode) -> String {
        if !node.name.is_empty() {
            return node.name.clone();
        }
        let labels: Vec<&str> = (node.labelled_by.iter())
            .filter_map(|id| self.mirror.node(*id))
            .map(|label| label.name.as_str())
            .filter(|name| !name.is_empty())
            .collect();
        if labels.is_empty() {
            agent_name()
        } else {
            labels.join(" ")
        }
    }

    fn publish_stats(&self) {
        // eframe adds its text agent after the app starts: named here, once it is there.
        label_text_agent(&self.canvas, &agent_name(), true);
        let stats = format!(
            r#"{{"nodes":{},"elements":{},"median_ms":{:.3},"max_ms":{:.3}}}"#,
            self.mirror.in_order().len(),
            self.elements.len(),
            self.cost.median(),
            self.cost.max()
        );
        let _ = self.root.set_attribute("data-stats", &stats);
    }
}

fn live_region(
    document: &Document,
    root: &HtmlElement,
    role: &str,
    politeness: &str,
) -> Result<HtmlElement, String> {
    let region = document
        .create_element("div")
        .ok()
        .and_then(|e| e.dyn_into::<HtmlElement>().ok())
        .ok_or("cannot create a live region")?;
    region.set_id(&format!("{ROOT_ID}-{politeness}"));
    let _ = region.set_attribute("role", role);
    let _ = region.set_attribute("aria-live", politeness);
    let _ = region.set_attribute("aria-atomic", "true");
    root.append_child(&region)
        .map_err(|_| "cannot place a live region")?;
    Ok(region)
}

/// `node` or the first sibling after it that is a mirrored element (not a live region).
fn mirrored_from(mut node: Option<web_sys::Node>) -> Option<web_sys::Node> {
    while let Some(current) = node {
        let mirrored = current
            .dyn_ref::<web_sys::Element>()
            .is_some_and(|e| e.has_attribute("data-node"));
        if mirrored {
            return Some(current);
        }
        node = current.next_sibling();
    }
    None
}

fn focus_element(element: &HtmlElement) {
    let options = web_sys::FocusOptions::new();
    options.set_prevent_scroll(true);
    let _ = element.focus_with_options(&options);
}

/// Names eframe's text agent, the first `<input>` after the canvas (the overlay may sit
/// between them). Once only when `only_unnamed`: a field's name, once given, stays.
fn label_text_agent(canvas: &HtmlElement, name: &str, only_unnamed: bool) {
    let mut sibling = canvas.next_element_sibling();
    while let Some(element) = sibling {
        if element.tag_name().eq_ignore_ascii_case("input") {
            if !(only_unnamed && element.has_attribute("aria-label")) {
                let _ = element.set_attribute("aria-label", name);
            }
            return;
        }
        sibling = element.next_element_sibling();
    }
}

fn create(document: &Document, id: u64, kind: Element) -> Option<HtmlElement> {
    let element = document
        .create_element(kind.tag())
        .ok()?
        .dyn_into::<HtmlElement>()
        .ok()?;
    let _ = element.set_attribute("id", &format!("a11y-{id}"));
    let _ = element.set_attribute("data-node", &id.to_string());
    let _ = element.set_attribute("data-kind", &format!("{kind:?}"));
    if let Some(kind) = kind.input_type() {
        let _ = element.set_attribute("type", kind);
    }
    if let Some(role) = kind.role() {
        let _ = element.set_attribute("role", role);
    }
    Some(element)
}

/// Sets `name` to `value`, or removes it; writes only what differs (the DOM is slow).
fn set(element: &HtmlElement, name: &str, value: Option<&str>) {
    match value {
        Some(value) if element.get_attribute(name).as_deref() != Some(value) => {
            let _ = element.set_attribute(name, value);
        }
        None if element.has_attribute(name) => {
            let _ = element.remove_attribute(name);
        }
        _ => {}
    }
}

fn number(value: f64) -> String {
    if value.is_finite() {
        format!("{value}")
    } else {
        String::new()
    }
}

fn write_attributes(element: &HtmlElement, node: &AriaNode, scale: f64, mirror: &Mirror) {
    let kind = node.element;
    let named = !node.name.is_empty();
    // Text content names it only where it holds no elements: writing it would remove them.
    if kind.named_by_content() && !kind.holds_children() {
        if element.text_content().as_deref() != Some(node.name.as_str()) {
            element.set_text_content(Some(&node.name));
        }
        set(element, "aria-label", None);
    } else {
        set(element, "aria-label", named.then_some(node.name.as_str()));
    }
    let labels: Vec<String> = node
        .labelled_by
        .iter()
        .filter(|id| mirror.node(**id).is_some())
        .map(|id| format!("a11y-{id}"))
        .collect();
    set(
        element,
        "aria-labelledby",
        (!named && !labels.is_empty())
            .then(|| labels.join(" "))
            .as_deref(),
    );
    set(element, "aria-description", node.description.as_deref());
    set(
        element,
        "aria-disabled",
        node.states.disabled.then_some("true"),
    );
    // Reached by egui's Tab order (keys go to egui), so out of the browser's own; a native
    // control egui cannot focus (a disabled one) is kept out of it too.
    let native = matches!(kind.tag(), "button" | "input" | "textarea");
    set(
        element,
        "tabindex",
        (native || node.states.focusable).then_some("-1"),
    );
    if kind == Element::Heading {
        let level = node.level.unwrap_or(2).clamp(1, 6).to_string();
        set(element, "aria-level", Some(&level));
    }
    // An image with no name (nor a caption naming it) is decoration.
    if kind == Element::Image {
        let decoration = !named && labels.is_empty();
        set(
            element,
            "role",
            Some(if decoration { "presentation" } else { "img" }),
        );
    }
    // A named container (a collapsing section's body, a labelled row) is a group: ARIA
    // names no plain `<div>`.
    if kind == Element::Group {
        set(element, "role", named.then_some("group"));
    }
    write_state(element, node);
    write_value(element, node);
    // Fixed to the viewport, as the canvas fills it: nested elements need no offsets.
    let [x0, y0, x1, y1] = node.bounds.unwrap_or_default();
    let style = element.style();
    let px = |v: f64| format!("{:.1}px", v * scale);
    let _ = style.set_property("left", &px(x0));
    let _ = style.set_property("top", &px(y0));
    let _ = style.set_property("width", &px((x1 - x0).max(0.0)));
    let _ = style.set_property("height", &px((y1 - y0).max(0.0)));
}

fn write_state(element: &HtmlElement, node: &AriaNode) {
    let states = node.states;
    let checked = states.checked.map(|c| match c {
        Some(true) => "true",
        Some(false) => "false",
        None => "mixed",
    });
    match node.element {
        Element::CheckBox | Element::Radio => {
            set(element, "aria-checked", Some(checked.unwrap_or("false")))
        }
        // A toggle (egui's selectable label) is a pressed button.
        Element::Button => set(element, "aria-pressed", checked),
        Element::MenuItem => {
            set(
                element,
                "role",
                Some(if checked.is_some() {
                    "menuitemcheckbox"
                } else {
                    "menuitem"
                }),
            );
            set(element, "aria-checked", checked);
        }
        _ => {}
    }
    let expanded = match node.element {
        Element::ComboBox => Some(states.expanded.unwrap_or(false)),
        Element::Button | Element::MenuItem | Element::Group | Element::Dialog => states.expanded,
        _ => None,
    };
    set(
        element,
        "aria-expanded",
        expanded.map(|e| if e { "true" } else { "false" }),
    );
    let selected = matches!(node.element, Element::Tab | Element::Row)
        .then_some(states.selected)
        .flatten();
    set(
        element,
        "aria-selected",
        selected.map(|s| if s { "true" } else { "false" }),
    );
}

fn write_value(element: &HtmlElement, node: &AriaNode) {
    // A field being typed into keeps what it holds: egui's value is a frame behind it.
    let typing = node.element.takes_text()
        && web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.active_element())
            .is_some_and(|active| element.is_same_node(Some(&active)));
    if typing {
        return;
    }
    match node.element {
        Element::Slider => {
            let Some(input) = element.dyn_ref::<web_sys::HtmlInputElement>() else {
                return;
            };
            if let Some(range) = node.range {
                set(element, "min", range.min.map(number).as_deref());
                set(element, "max", range.max.map(number).as_deref());
                let step = range
                    .step
                    .filter(|s| *s > 0.0)
                    .map_or_else(|| "any".to_owned(), number);
                set(element, "step", Some(&step));
                let now = number(range.now);
                if input.value() != now {
                    input.set_value(&now);
                }
            }
            // The exact value, which a range input would clamp to its rail or its steps.
            let exact = node
                .value
                .clone()
                .or_else(|| node.range.map(|r| number(r.now)));
            set(element, "aria-valuetext", exact.as_deref());
        }
        Element::SpinButton | Element::ProgressBar => {
            let range = node.range;
            set(
                element,
                "aria-valuenow",
                range.map(|r| number(r.now)).as_deref(),
            );
            set(
                element,
                "aria-valuemin",
                range.and_then(|r| r.min).map(number).as_deref(),
            );
            set(
                element,
                "aria-valuemax",
                range.and_then(|r| r.max).map(number).as_deref(),
            );
            set(element, "aria-valuetext", node.value.as_deref());
        }
        Element::TextBox => {
            if let Some(input) = element.dyn_ref::<web_sys::HtmlInputElement>() {
                let text = node.value.as_deref().unwrap_or("");
                if input.value() != text {
                    input.set_value(text);
                }
            }
        }
        Element::TextArea => {
            if let Some(area) = element.dyn_ref::<web_sys::HtmlTextAreaElement>() {
                let text = node.value.as_deref().unwrap_or("");
                if area.value() != text {
                    area.set_value(text);
                }
            }
        }
        // A combo box shows its choice; its label names it.
        Element::ComboBox if element.text_content().as_deref() != node.value.as_deref() => {
            element.set_text_content(node.value.as_deref());
        }
        _ => {}
    }
}

/// The overlay's listeners, delegated on its root: each queues an egui event and asks for a
/// frame.
fn listen(
    root: &HtmlElement,
    inbox: &Rc<RefCell<Inbox>>,
    ctx: &egui::Context,
) -> Vec<Closure<dyn FnMut(web_sys::Event)>> {
    let mut listeners = Vec::new();
    let mut on = |name: &str, handle: fn(&web_sys::Event, &mut Inbox)| {
        let inbox = Rc::clone(inbox);
        let ctx = ctx.clone();
        let closure = Closure::<dyn FnMut(web_sys::Event)>::new(move |event: web_sys::Event| {
            handle(&event, &mut inbox.borrow_mut());
            ctx.request_repaint();
        });
        let _ = root.add_event_listener_with_callback(name, closure.as_ref().unchecked_ref());
        listeners.push(closure);
    };
    on("focusin", |event, inbox| {
        if let Some(node) = node_of(event) {
            inbox
                .events
                .push(request(node, accesskit::Action::Focus, None));
        }
    });
    on("click", |event, inbox| {
        if let Some(node) = node_of(event) {
            event.prevent_default();
            inbox
                .events
                .push(request(node, accesskit::Action::Click, None));
        }
    });
    on("input", |event, inbox| {
        let Some(node) = node_of(event) else { return };
        let Some(target) = event.target() else { return };
        if let Some(input) = target.dyn_ref::<web_sys::HtmlInputElement>() {
            let data = if input.type_() == "range" {
                input
                    .value()
                    .parse()
                    .ok()
                    .map(accesskit::ActionData::NumericValue)
            } else {
                Some(accesskit::ActionData::Value(input.value().into()))
            };
            if let Some(data) = data {
                inbox
                    .events
                    .push(request(node, accesskit::Action::SetValue, Some(data)));
            }
        } else if let Some(area) = target.dyn_ref::<web_sys::HtmlTextAreaElement>() {
            let data = accesskit::ActionData::Value(area.value().into());
            inbox
                .events
                .push(request(node, accesskit::Action::SetValue, Some(data)));
        }
    });
    on("keydown", |event, inbox| forward_key(event, inbox, true));
    on("keyup", |event, inbox| forward_key(event, inbox, false));
    listeners
}

/// A key on the overlay goes to egui, as eframe sends the canvas's: the key, and its text when
/// it types one. A field keeps the keys that edit it; the browser keeps its own shortcuts
/// (Ctrl or Cmd with a key, but Ctrl+Enter).
fn forward_key(event: &web_sys::Event, inbox: &mut Inbox, pressed: bool) {
    let Some(event) = event.dyn_ref::<web_sys::KeyboardEvent>() else {
        return;
    };
    let in_field = event
        .target()
        .and_then(|t| t.dyn_into::<web_sys::Element>().ok())
        .is_some_and(|t| {
            matches!(t.tag_name().to_ascii_lowercase().as_str(), "textarea")
                || t.get_attribute("type").as_deref() == Some("text")
        });
    let key = event.key();
    if in_field && !matches!(key.as_str(), "Tab" | "Escape") {
        return;
    }
    // A Ctrl or Cmd shortcut stays the browser's (Ctrl+Enter, the editor's Apply, excepted).
    // A key's release always goes to egui, or a key held as Ctrl went down would stay down.
    let command = event.ctrl_key() || event.meta_key();
    if pressed && command && key != "Enter" {
        return;
    }
    if pressed && !command && key.chars().count() == 1 {
        inbox.events.push(egui::Event::Text(key.clone()));
    }
    // A Tab among them marks the focus as moved by keyboard when `input` hands them over.
    inbox.events.extend(key_event(event, pressed));
    event.prevent_default();
}
