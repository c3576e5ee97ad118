//! The lessons the app can open, and where each comes from: the shipped ones (compiled in, so
//! the page works offline and from `file://`); in the page, those a site lists in
//! `lessons/index.json` beside it (a teacher adds one by adding its file and a line, without a
//! rebuild), and a lesson at a URL (`#lesson-url=`); anywhere, a file picked or dropped. The
//! page fetches asynchronously: the texts arrive through the library's channel, polled once a
//! frame. Natively a "URL" is a file's path.

use crate::app::lang::{self, tr};
use crate::check::FieldError;
use crate::lesson::{self, Lesson, LessonIndex};
use std::sync::mpsc::{Receiver, Sender, channel};

/// The site's index, relative to the page.
pub const INDEX_URL: &str = "lessons/index.json";

/// Where a lesson's text came from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum LessonSource {
    /// Compiled in (`lesson::SHIPPED`).
    Shipped,
    /// Listed in the site's `lessons/index.json`, fetched from `lessons/NAME.json`.
    Site,
    /// `#lesson-url=URL`, relative to the page or absolute.
    Url(String),
    /// A file picked or dropped, by its name.
    File(String),
}

impl LessonSource {
    /// The kind, as the status publishes it.
    pub fn kind(&self) -> &'static str {
        match self {
            LessonSource::Shipped => "shipped",
            LessonSource::Site => "site",
            LessonSource::Url(_) => "url",
            LessonSource::File(_) => "file",
        }
    }

    /// Where lesson `name`'s text is, as messages name it.
    pub fn location(&self, name: &str) -> String {
        match self {
            LessonSource::Shipped => format!("the shipped lesson '{name}'"),
            LessonSource::Site => site_url(name),
            LessonSource::Url(url) | LessonSource::File(url) => url.clone(),
        }
    }
}

/// Where the site keeps lesson `name`.
pub fn site_url(name: &str) -> String {
    format!("lessons/{name}.json")
}

/// A lesson the site lists: checked when it arrived (None: still on its way).
#[derive(Debug, Clone)]
struct SiteLesson {
    name: String,
    lesson: Option<Result<Lesson, Vec<FieldError>>>,
}

/// A lesson the site lists, as far as it has arrived.
#[derive(Debug, Clone, Copy)]
pub enum Listed<'a> {
    Loading,
    Ready(&'a Lesson),
    Broken(&'a [FieldError]),
}

/// One line of the Lessons menu.
#[derive(Debug, Clone, serde::Serialize)]
pub struct MenuEntry<'a> {
    pub name: &'a str,
    pub title: &'a str,
    #[serde(skip)]
    pub summary: std::borrow::Cow<'a, str>,
    pub source: &'static str,
    /// The problems of a lesson that does not check (0: it opens).
    pub problems: usize,
    /// Its text has not arrived yet.
    pub loading: bool,
}

/// The menu's lessons and the site index's problem, in the page status.
#[derive(serde::Serialize)]
pub struct LibraryStatus<'a> {
    pub menu: Vec<MenuEntry<'a>>,
    pub index_problem: Option<&'a str>,
}

/// A lesson to open once its text is here.
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    pub name: String,
    pub source: LessonSource,
    /// From 0.
    pub step: usize,
    /// The link's configuration, restored within the step once it opens.
    pub config: Option<String>,
}

impl Request {
    /// A lesson of the menu by name (shipped, or the site's) at `step` (from 0).
    pub fn site(name: &str, step: usize) -> Self {
        Self {
            name: name.to_string(),
            source: LessonSource::Site,
            step,
            config: None,
        }
    }

    /// The lesson at `url` (relative to the page; natively, a file's path) at `step`.
    pub fn at_url(url: &str, step: usize) -> Self {
        Self {
            name: crate::lesson::name_of(url),
            source: LessonSource::Url(url.to_string()),
            step,
            config: None,
        }
    }
}

/// A lesson's text that arrived for a [`Request`], or why it did not.
#[derive(Debug, Clone, PartialEq)]
pub struct Arrived {
    pub request: Request,
    pub text: Result<String, String>,
}

/// What a fetched text is for.
enum Purpose {
    Index,
    Listed(String),
    Open(Request),
}

struct Fetched {
    purpose: Purpose,
    text: Result<String, String>,
}

pub struct Library {
    site: Vec<SiteLesson>,
    /// Why the site's index was not read (none yet, or none asked for).
    index_problem: Option<String>,
    sender: Sender<Fetched>,
    receiver: Receiver<Fetched>,
}

impl Default for Library {
    fn default() -> Self {
        let (sender, receiver) = channel();
        Self {
            site: Vec::new(),
            index_problem: None,
            sender,
            receiver,
        }
    }
}

impl Library {
    /// Asks the site for its index (the page only: natively there is no site).
    pub fn fetch_index(&self) {
        if cfg!(target_arch = "wasm32") {
            fetch(INDEX_URL.into(), Purpose::Index, self.sender.clone());
        }
    }

    /// Fetches `url` for `request`; the text arrives through [`Library::poll`].
    pub fn fetch_lesson(&self, url: &str, request: Request) {
        fetch(url.into(), Purpose::Open(request), self.sender.clone());
    }

    /// Lessons to open that arrived since the last frame; the index and the lessons it lists
    /// are taken in on the way.
    pub fn poll(&mut self) -> Vec<Arrived> {
        let mut arrived = Vec::new();
        while let Ok(fetched) = self.receiver.try_recv() {
            match fetched.purpose {
                Purpose::Index => self.take_index(fetched.text),
                Purpose::Listed(name) => {
                    let lesson = fetched
                        .text
                        .map_err(|reason| {
                            let message = format!("could not be fetched: {reason}");
                            vec![FieldError::new("(document)", message)]
                        })
                        .and_then(|text| Lesson::from_json(&text).map_err(|e| e.errors()));
                    if let Some(listed) = self.site.iter_mut().find(|l| l.name == name) {
                        listed.lesson = Some(lesson);
                    }
                }
                Purpose::Open(request) => arrived.push(Arrived {
                    request,
                    text: fetched.text,
                }),
            }
        }
        arrived
    }

    /// The index: each lesson it lists that is not shipped is fetched for the menu.
    fn take_index(&mut self, text: Result<String, String>) {
        let index = text.and_then(|text| {
            LessonIndex::from_json(&text).map_err(|error| {
                let problems: Vec<String> =
                    error.errors().iter().map(ToString::to_string).collect();
                problems.join("; ")
            })
        });
        match index {
            Ok(index) => {
                self.index_problem = None;
                let shipped: Vec<&str> = lesson::names().collect();
                for name in index.lessons {
                    if shipped.contains(&name.as_str()) || self.site.iter().any(|l| l.name == name)
                    {
                        continue;
                    }
                    fetch(
                        site_url(&name),
                        Purpose::Listed(name.clone()),
                        self.sender.clone(),
                    );
                    self.site.push(SiteLesson { lesson: None, name });
                }
            }
            Err(problem) => {
                // From file:// or on a host without the folder the shipped lessons remain.
                log::info!("{INDEX_URL} not read ({problem}); the shipped lessons remain");
                self.index_problem = Some(problem);
            }
        }
    }

    /// The site's lesson `name` (None: the site lists no such lesson).
    pub fn site_lesson(&self, name: &str) -> Option<Listed<'_>> {
        let listed = self.site.iter().find(|l| l.name == name)?;
        Some(match &listed.lesson {
            None => Listed::Loading,
            Some(Ok(lesson)) => Listed::Ready(lesson),
            Some(Err(errors)) => Listed::Broken(errors),
        })
    }

    /// The Lessons menu: the shipped lessons in teaching order, then the site's in its order.
    pub fn entries(&self) -> Vec<MenuEntry<'_>> {
        // Each lesson's own translation of its title and summary, where it has one.
        let code = lang::current().code();
        let shipped = shipped_entries().iter().map(|(name, lesson)| MenuEntry {
            name,
            title: lesson.title_in(code),
            summary: lesson.summary_in(code).into(),
            source: LessonSource::Shipped.kind(),
            problems: 0,
            loading: false,
        });
        let site = self.site.iter().map(|listed| {
            let (title, summary, problems) = match &listed.lesson {
                None => (listed.name.as_str(), tr!("teaching-menu-loading").into(), 0),
                Some(Ok(lesson)) => (lesson.title_in(code), lesson.summary_in(code).into(), 0),
                Some(Err(errors)) => (
                    listed.name.as_str(),
                    tr!("teaching-menu-broken").into(),
                    errors.len(),
                ),
            };
            MenuEntry {
                name: &listed.name,
                title,
                summary,
                source: LessonSource::Site.kind(),
                problems,
                loading: listed.lesson.is_none(),
            }
        });
        shipped.chain(site).collect()
    }

    /// The menu as the page status publishes it, and why the index was not read.
    pub fn status(&self) -> LibraryStatus<'_> {
        LibraryStatus {
            menu: self.entries(),
            index_problem: self.index_problem.as_deref(),
        }
    }
}

/// Each shipped lesson by name, loaded once: loading checks every step's configuration, too
/// much to redo in each frame the menu is open.
fn shipped_entries() -> &'static [(&'static str, Lesson)] {
    static ENTRIES: std::sync::OnceLock<Vec<(&'static str, Lesson)>> = std::sync::OnceLock::new();
    ENTRIES.get_or_init(|| {
        lesson::names()
            .filter_map(|name| Some((name, lesson::load(name).ok()?)))
            .collect()
    })
}

/// Fetches `url` (the page) or reads it as a path (natively), and sends the text.
fn fetch(url: String, purpose: Purpose, sender: Sender<Fetched>) {
    #[cfg(target_arch = "wasm32")]
    wasm_bindgen_futures::spawn_local(async move {
        let text = crate::app::io::fetch::text(&url).await;
        deliver(&sender, Fetched { purpose, text });
    });
    #[cfg(not(target_arch = "wasm32"))]
    {
        let text = std::fs::read_to_string(&url).map_err(|e| e.to_string());
        deliver(&sender, Fetched { purpose, text });
    }
}

fn deliver(sender: &Sender<Fetched>, fetched: Fetched) {
    if sender.send(fetched).is_err() {
        log::warn!("a lesson arrived after the app closed");
    }
}
