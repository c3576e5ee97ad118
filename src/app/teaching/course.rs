//! The course page around an embedded app. Opened with `#lms-origin=ORIGIN`, the app posts
//! versioned messages to `window.parent` at that origin only (never `*`): `fuzzyarm:ready`,
//! `fuzzyarm:step`, `fuzzyarm:goal` and `fuzzyarm:predict`, each with an xAPI-shaped
//! `statement`. It takes commands from that origin alone, and ignores every other message:
//! `fuzzyarm:open-lesson`, `fuzzyarm:load-config`, `fuzzyarm:play`, `fuzzyarm:pause`,
//! `fuzzyarm:reset` and `fuzzyarm:get-state`, each answered once (`fuzzyarm:done`,
//! `fuzzyarm:state` or `fuzzyarm:error`). `docs/course.md` gives the protocol.
//!
//! Natively there is no page: the course holds what it would post, and takes messages handed
//! to it ([`Course::receive`]), so the protocol is tested through egui_kittest.

use super::lesson::OpenLesson;
use super::predict::choice_name;
use crate::app::action::Action;
use crate::app::error::AppError;
use crate::app::lang::tr;
use crate::lesson::{GoalState, Verdict};
use crate::session::Session;
use serde_json::{Value, json};
use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::Rc;

/// The protocol's version, in every message; a command that gives another is refused.
pub const COURSE_PROTOCOL: u32 = 1;

/// What the course page asks.
#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    /// A lesson of the menu at `step` (from 0).
    OpenLesson {
        lesson: String,
        step: usize,
    },
    /// A configuration's JSON text, checked like an import.
    LoadConfig(String),
    Play,
    Pause,
    Reset,
    GetState,
}

impl Command {
    /// The action the app's own controls would take for it; None for `get-state`, which only
    /// reads.
    pub fn action(&self) -> Option<Action> {
        Some(match self {
            Command::OpenLesson { lesson, step } => Action::OpenLesson {
                name: lesson.clone(),
                step: *step,
            },
            Command::LoadConfig(text) => Action::LoadConfig {
                origin: crate::app::error::COURSE_ORIGIN.into(),
                text: text.clone(),
            },
            Command::Play => Action::SetPlaying(true),
            Command::Pause => Action::SetPlaying(false),
            Command::Reset => Action::Reset,
            Command::GetState => return None,
        })
    }
}

/// A command as it came: its name and the id to answer with, and the command or why it is
/// none.
#[derive(Debug, Clone, PartialEq)]
pub struct Received {
    pub name: String,
    pub id: Value,
    pub command: Result<Command, String>,
}

/// How the app carried a command out.
pub enum Outcome {
    Done,
    State(Value),
    /// Each problem as a field's path (empty when it concerns none) and a message.
    Failed(Vec<(String, String)>),
    /// The lesson of this name is on its way: answered once it opens, or fails to.
    Opening(String),
}

impl Outcome {
    /// An error's problems: an import's, field by field; any other's, as its message.
    pub fn failed(error: &AppError) -> Self {
        Outcome::Failed(match error {
            AppError::Rejected { errors, .. } => errors
                .iter()
                .map(|e| (e.path.clone(), e.message.clone()))
                .collect(),
            other => vec![(String::new(), other.to_string())],
        })
    }
}

/// The types the app posts: a message of one of them is never a command (a page that is its
/// own parent hears what it posts).
const TOLD: [&str; 7] = ["ready", "step", "goal", "predict", "done", "state", "error"];

impl Received {
    /// A message's data: None when it is no command of ours (ignored).
    pub fn parse(data: &Value) -> Option<Self> {
        let name = data
            .get("type")?
            .as_str()?
            .strip_prefix("fuzzyarm:")?
            .to_string();
        if TOLD.contains(&name.as_str()) {
            return None;
        }
        let id = data.get("id").cloned().unwrap_or(Value::Null);
        let command = Self::command(&name, data);
        Some(Self { name, id, command })
    }

    fn command(name: &str, data: &Value) -> Result<Command, String> {
        match data.get("version") {
            None => {}
            Some(version) if version.as_u64() == Some(COURSE_PROTOCOL.into()) => {}
            Some(version) => {
                return Err(format!(
                    "version {version}: this page speaks version {COURSE_PROTOCOL}"
                ));
            }
        }
        Ok(match name {
            "open-lesson" => {
                let lesson = data
                    .get("lesson")
                    .and_then(Value::as_str)
                    .ok_or("lesson: a lesson's name is needed")?;
                // The step counts from 1, as in `#lesson=NAME&step=K`.
                let step = match data.get("step") {
                    None | Some(Value::Null) => 1,
                    Some(step) => step
                        .as_u64()
                        .filter(|&k| k >= 1)
                        .ok_or_else(|| format!("step: a step from 1, got {step}"))?,
                };
                Command::OpenLesson {
                    lesson: lesson.to_string(),
                    step: usize::try_from(step - 1).unwrap_or(usize::MAX),
                }
            }
            "load-config" => match data.get("config") {
                Some(Value::String(text)) => Command::LoadConfig(text.clone()),
                Some(config @ Value::Object(_)) => Command::LoadConfig(config.to_string()),
                _ => return Err("config: a configuration, as an object or its JSON text".into()),
            },
            "play" => Command::Play,
            "pause" => Command::Pause,
            "reset" => Command::Reset,
            "get-state" => Command::GetState,
            other => {
                return Err(format!(
                    "no command '{other}': open-lesson, load-config, play, pause, reset or \
                     get-state"
                ));
            }
        })
    }
}

/// What was last told, so each message goes once.
#[derive(Default)]
struct Told {
    ready: bool,
    /// The lesson's name and step (from 0).
    step: Option<(String, usize)>,
    verdict: Option<Verdict>,
    predicted: bool,
}

/// The course page: where messages go, what came from it, what it was told.
pub struct Course {
    origin: String,
    /// The page's address without its fragment: the xAPI objects' ids start with it.
    page: String,
    told: Told,
    /// An `open-lesson` whose lesson is on its way, with the lesson's name.
    opening: Option<(Received, String)>,
    inbox: Rc<RefCell<VecDeque<Value>>>,
    #[cfg(target_arch = "wasm32")]
    listener: wasm_bindgen::closure::Closure<dyn FnMut(web_sys::MessageEvent)>,
    /// Natively, what the page would have posted.
    #[cfg(not(target_arch = "wasm32"))]
    pub posted: Vec<Value>,
}

/// `scheme://host[:port]`, as a browser writes an origin; an error names the field.
fn checked_origin(origin: &str) -> Result<String, String> {
    let rest = origin
        .strip_prefix("https://")
        .or_else(|| origin.strip_prefix("http://"));
    let host_ok = rest.is_some_and(|host| {
        !host.is_empty()
            && host
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || "-.:[]".contains(c))
    });
    if host_ok {
        Ok(origin.to_string())
    } else {
        Err(tr!("teaching-course-bad-origin", origin = origin))
    }
}

impl Course {
    /// The course page at `origin`; in the browser, listening to its messages (each wakes a
    /// frame of `ctx`).
    pub fn new(origin: &str, page: String, ctx: &eframe::egui::Context) -> Result<Self, String> {
        let origin = checked_origin(origin)?;
        // As the browser writes an origin (`event.origin`): lower case, no default port.
        #[cfg(target_arch = "wasm32")]
        let origin = web_sys::Url::new(&origin)
            .map(|url| url.origin())
            .map_err(|_| tr!("teaching-course-unread-origin", origin = origin.as_str()))?;
        let inbox = Rc::new(RefCell::new(VecDeque::new()));
        #[cfg(target_arch = "wasm32")]
        let listener = listen(&origin, &inbox, ctx)?;
        #[cfg(not(target_arch = "wasm32"))]
        let _ = ctx;
        Ok(Self {
            origin,
            page,
            told: Told::default(),
            opening: None,
            inbox,
            #[cfg(target_arch = "wasm32")]
            listener,
            #[cfg(not(target_arch = "wasm32"))]
            posted: Vec::new(),
        })
    }

    pub fn origin(&self) -> &str {
        &self.origin
    }

    /// A message from the course page's origin, as the browser's listener hands it on.
    pub fn receive(&mut self, data: Value) {
        self.inbox.borrow_mut().push_back(data);
    }

    /// The commands that came since the last frame; what is no command of ours is dropped.
    pub fn take_commands(&mut self) -> Vec<Received> {
        let messages: Vec<Value> = self.inbox.borrow_mut().drain(..).collect();
        messages.iter().filter_map(Received::parse).collect()
    }

    /// Answers a command once (an `open-lesson` under way: once its lesson opens or fails).
    pub fn answer(&mut self, received: &Received, outcome: Outcome) {
        let message = match outcome {
            Outcome::Opening(name) => {
                // A newer one replaces it: that is the lesson the page will open.
                if let Some((earlier, _)) = self.opening.replace((received.clone(), name)) {
                    let superseded =
                        vec![(String::new(), "another open-lesson came after it".into())];
                    self.answer(&earlier, Outcome::Failed(superseded));
                }
                return;
            }
            Outcome::Done => json!({ "type": "fuzzyarm:done" }),
            Outcome::State(state) => json!({ "type": "fuzzyarm:state", "state": state }),
            Outcome::Failed(problems) => json!({
                "type": "fuzzyarm:error",
                "errors": problems
                    .into_iter()
                    .map(|(path, message)| json!({ "path": path, "message": message }))
                    .collect::<Vec<_>>(),
            }),
        };
        self.post(with_fields(
            message,
            json!({ "command": received.name, "id": received.id }),
        ));
    }

    /// The lesson `name` asked for arrived, and opened or not: the `open-lesson` waiting for
    /// it is answered.
    pub fn lesson_arrived(&mut self, name: &str, opened: Result<(), &AppError>) {
        if let Some((received, _)) = self.opening.take_if(|(_, waiting)| waiting == name) {
            let outcome = opened.map_or_else(Outcome::failed, |()| Outcome::Done);
            self.answer(&received, outcome);
        }
    }

    /// Tells the course page what changed since the last frame: the page's start, a step
    /// entered, a goal judged, a prediction revealed.
    pub fn observe(&mut self, lesson: Option<&OpenLesson>, session: &Session) {
        if !self.told.ready {
            self.told.ready = true;
            let statement = statement("initialized", &self.page, "fuzzyarm", None);
            self.post(json!({ "type": "fuzzyarm:ready", "statement": statement }));
        }
        let Some(open) = lesson else {
            self.told.step = None;
            return;
        };
        let at = (open.name.clone(), open.step);
        if self.told.step.as_ref() != Some(&at) {
            self.told = Told {
                ready: true,
                step: Some(at),
                ..Told::default()
            };
            self.step_entered(open);
        }
        if let Some(state) = open.goal_state(session) {
            let judged = state.verdict != Verdict::Waiting;
            if judged && self.told.verdict != Some(state.verdict) {
                self.goal_judged(open, &state);
            }
            self.told.verdict = Some(state.verdict);
        }
        // The step entered again: its prediction asked anew.
        if open.awaiting_prediction() {
            self.told.predicted = false;
        }
        if let Some(prediction) = &open.prediction
            && let (Some(chosen), Some(right)) = (prediction.chosen, prediction.right())
            && !self.told.predicted
        {
            self.told.predicted = true;
            let measured = match &prediction.measured {
                Some(Ok(measured)) => json!(choice_name(measured.answer)),
                _ => Value::Null,
            };
            let result = json!({
                "success": right,
                "score": { "scaled": if right { 1.0 } else { 0.0 } },
                "response": choice_name(chosen),
            });
            let statement = statement(
                "answered",
                &self.step_id(open),
                &step_name(open),
                Some(result),
            );
            self.post(with_fields(
                json!({ "type": "fuzzyarm:predict", "choice": choice_name(chosen), "answer": measured,
                        "right": right, "statement": statement }),
                lesson_fields(open),
            ));
        }
    }

    fn step_entered(&mut self, open: &OpenLesson) {
        let statement = statement("experienced", &self.step_id(open), &step_name(open), None);
        self.post(with_fields(
            json!({ "type": "fuzzyarm:step", "title": open.current().title, "statement": statement }),
            lesson_fields(open),
        ));
    }

    fn goal_judged(&mut self, open: &OpenLesson, state: &GoalState) {
        let met = state.verdict == Verdict::Met;
        let holding = state
            .conditions
            .iter()
            .filter(|c| c.holds == Some(true))
            .count();
        let scaled = holding as f64 / state.conditions.len().max(1) as f64;
        let conditions: Vec<Value> = state
            .conditions
            .iter()
            .map(|c| json!({ "condition": c.condition, "value": c.value, "holds": c.holds }))
            .collect();
        let result = json!({ "success": met, "score": { "scaled": scaled } });
        let verb = if met { "passed" } else { "failed" };
        let statement = statement(verb, &self.step_id(open), &step_name(open), Some(result));
        self.post(with_fields(
            json!({ "type": "fuzzyarm:goal", "met": met, "at": state.at, "conditions": conditions,
                    "statement": statement }),
            lesson_fields(open),
        ));
    }

    /// The step's xAPI object id: the page's link to it.
    fn step_id(&self, open: &OpenLesson) -> String {
        let page = if self.page.is_empty() {
            "fuzzyarm:"
        } else {
            &self.page
        };
        format!(
            "{page}#lesson={}&step={}",
            crate::app::io::page::uri_component(&open.name),
            open.step + 1
        )
    }

    /// Posts `message`, with the protocol's version, to the course page.
    fn post(&mut self, message: Value) {
        let message = with_fields(message, json!({ "version": COURSE_PROTOCOL }));
        #[cfg(target_arch = "wasm32")]
        {
            let posted = web_sys::window()
                .and_then(|window| window.parent().ok().flatten())
                .zip(js_sys::JSON::parse(&message.to_string()).ok())
                .map(|(parent, data)| parent.post_message(&data, &self.origin));
            if let Some(Err(error)) = posted {
                log::warn!("a message to the course page was not sent: {error:?}");
            }
        }
        #[cfg(not(target_arch = "wasm32"))]
        self.posted.push(message);
    }
}

/// The lesson and the step (from 1) a message is about.
fn lesson_fields(open: &OpenLesson) -> Value {
    json!({ "lesson": open.name, "step": open.step + 1 })
}

fn step_name(open: &OpenLesson) -> String {
    format!("{}: {}", open.lesson.title, open.current().title)
}

#[cfg(target_arch = "wasm32")]
impl Drop for Course {
    fn drop(&mut self) {
        use wasm_bindgen::JsCast;
        if let Some(window) = web_sys::window() {
            // Nothing is left to hear for, whatever the browser says.
            let _ = window.remove_event_listener_with_callback(
                "message",
                self.listener.as_ref().unchecked_ref(),
            );
        }
    }
}

/// `message` with the fields of `more` added.
fn with_fields(mut message: Value, more: Value) -> Value {
    if let (Value::Object(message), Value::Object(more)) = (&mut message, more) {
        message.extend(more);
    }
    message
}

/// An xAPI statement without an actor (the course page knows the student): an ADL verb, the
/// activity, and the result when there is one.
fn statement(verb: &str, object: &str, name: &str, result: Option<Value>) -> Value {
    let mut statement = json!({
        "verb": {
            "id": format!("http://adlnet.gov/expapi/verbs/{verb}"),
            "display": { "en-US": verb },
        },
        "object": {
            "objectType": "Activity",
            "id": object,
            "definition": { "name": { "en-US": name } },
        },
    });
    if let (Some(result), Value::Object(fields)) = (result, &mut statement) {
        fields.insert("result".into(), result);
    }
    statement
}

/// Listens to the window's messages and keeps those from `origin` (as JSON values).
#[cfg(target_arch = "wasm32")]
fn listen(
    origin: &str,
    inbox: &Rc<RefCell<VecDeque<Value>>>,
    ctx: &eframe::egui::Context,
) -> Result<wasm_bindgen::closure::Closure<dyn FnMut(web_sys::MessageEvent)>, String> {
    use wasm_bindgen::JsCast;
    let window = web_sys::window().ok_or_else(|| tr!("teaching-course-no-window"))?;
    let parent = window
        .parent()
        .ok()
        .flatten()
        .ok_or_else(|| tr!("teaching-course-no-parent"))?;
    // A page that is its own parent is in no course page's frame: it would only hear itself.
    if js_sys::Object::is(parent.as_ref(), window.as_ref()) {
        return Err(tr!("teaching-course-no-frame", origin = origin));
    }
    let (origin, inbox, ctx) = (origin.to_string(), inbox.clone(), ctx.clone());
    let listener = wasm_bindgen::closure::Closure::<dyn FnMut(web_sys::MessageEvent)>::new(
        move |event: web_sys::MessageEvent| {
            // The course page itself: its origin, and the window around the page's frame.
            let from_parent = event
                .source()
                .is_some_and(|source| js_sys::Object::is(source.as_ref(), parent.as_ref()));
            if event.origin() != origin || !from_parent {
                return;
            }
            let data = js_sys::JSON::stringify(&event.data())
                .ok()
                .and_then(|text| text.as_string())
                .and_then(|text| serde_json::from_str::<Value>(&text).ok());
            if let Some(data) = data {
                inbox.borrow_mut().push_back(data);
                ctx.request_repaint();
            }
        },
    );
    window
        .add_event_listener_with_callback("message", listener.as_ref().unchecked_ref())
        .map_err(|error| tr!("teaching-course-unheard", error = format!("{error:?}")))?;
    Ok(listener)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commands_read_as_named_and_others_are_ignored_or_refused_by_name() {
        let read = |data: Value| Received::parse(&data).map(|r| r.command);
        assert_eq!(
            read(json!({ "type": "fuzzyarm:open-lesson", "lesson": "friction", "step": 2 })),
            Some(Ok(Command::OpenLesson {
                lesson: "friction".into(),
                step: 1
            }))
        );
        assert_eq!(
            read(json!({ "type": "fuzzyarm:load-config", "config": { "name": "x" } })),
            Some(Ok(Command::LoadConfig(r#"{"name":"x"}"#.into())))
        );
        assert_eq!(
            read(json!({ "type": "fuzzyarm:pause", "version": 1 })),
            Some(Ok(Command::Pause))
        );
        // Not ours: ignored.
        assert_eq!(read(json!({ "type": "lti:ping" })), None);
        assert_eq!(read(json!("fuzzyarm:play")), None);
        // Ours, but wrong: refused, naming what is wrong.
        for (data, problem) in [
            (json!({ "type": "fuzzyarm:fly" }), "no command 'fly'"),
            (
                json!({ "type": "fuzzyarm:play", "version": 2 }),
                "speaks version 1",
            ),
            (
                json!({ "type": "fuzzyarm:open-lesson", "step": 1 }),
                "lesson:",
            ),
            (
                json!({ "type": "fuzzyarm:open-lesson", "lesson": "a", "step": 0 }),
                "step:",
            ),
            (json!({ "type": "fuzzyarm:load-config" }), "config:"),
        ] {
            let refused = read(data.clone()).and_then(Result::err).unwrap_or_default();
            assert!(refused.contains(problem), "{data}: {refused}");
        }
    }

    #[test]
    fn only_an_origin_is_an_origin() {
        for good in [
            "https://lms.example.edu",
            "http://127.0.0.1:8081",
            "http://[::1]:8080",
        ] {
            assert_eq!(checked_origin(good).as_deref(), Ok(good));
        }
        for bad in [
            "*",
            "lms.example.edu",
            "https://",
            "https://a.edu/path",
            "javascript:x",
        ] {
            assert!(checked_origin(bad).is_err(), "{bad}");
        }
    }
}
