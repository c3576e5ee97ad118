//! The "Your law" window: a student's control law in Rhai, written beside the plots and run as
//! the sixth controller, `script`, on the same plant and trajectory as the others.
//!
//! The draft is checked as it is typed; a fault is marked at its line (the gutter's number and
//! the line's background) and said with its line, column and message. Apply (or Ctrl+Enter in
//! the editor) puts the draft into the configuration, adding `script` to its controllers; the
//! runs restart from t = 0 and the top bar says why. A draft that does not compile is never
//! applied, and nothing else of the configuration changes.

use crate::app::action::Action;
use crate::app::lang::{names, text, tr};
use crate::app::layout::rects;
use crate::config::Config;
use crate::control::ScriptedLawParameters;
use crate::control::templates::TEMPLATES;
use crate::script::{Entry, Script, ScriptError};
use eframe::egui::{self, Color32, text::LayoutJob};
use serde::Serialize;

/// Lines the editor shows before it scrolls.
const EDITOR_ROWS: usize = 18;
const FAULT: Color32 = Color32::from_rgb(230, 80, 70);

/// The window's own state: the draft and what the last check found.
pub struct LawView {
    pub open: bool,
    draft: String,
    observer: bool,
    /// The draft's fault, checked whenever it changes (None: it compiles).
    fault: Option<ScriptError>,
    /// The draft a template replaced, to go back to.
    replaced: Option<String>,
    /// The configuration's law the draft was last read from or applied as (None: the
    /// configuration had none); the draft follows the configuration's law while unedited.
    synced: Option<Option<ScriptedLawParameters>>,
    /// Whether the draft or the observer box changed since then.
    edited: bool,
}

impl Default for LawView {
    fn default() -> Self {
        let mut view = Self {
            open: false,
            draft: String::new(),
            observer: false,
            fault: None,
            replaced: None,
            synced: None,
            edited: false,
        };
        view.set_draft(TEMPLATES[3].source.to_string());
        view
    }
}

/// The window in the page status: `law.fault` names the marked line.
#[derive(Serialize)]
pub struct LawStatus<'a> {
    pub open: bool,
    pub chars: usize,
    pub fault: Option<FaultStatus<'a>>,
    /// Whether the configuration's script is the draft.
    pub applied: bool,
}

#[derive(Serialize)]
pub struct FaultStatus<'a> {
    pub line: Option<usize>,
    pub column: Option<usize>,
    pub message: &'a str,
}

impl LawView {
    /// The law being typed.
    pub fn draft(&self) -> &str {
        &self.draft
    }

    fn set_draft(&mut self, source: String) {
        self.fault = Script::compile(&source, Entry::Control).err();
        self.draft = source;
    }

    /// The configuration's law into the draft, unless the draft has edits of its own: a link,
    /// a file or a lesson that brings another law shows it; your text is never replaced.
    fn follow(&mut self, config: &Config) {
        let current = &config.control.script;
        if self.synced.as_ref() == Some(current) || self.edited {
            return;
        }
        if let Some(script) = current {
            self.observer = script.observer;
            self.set_draft(script.source.clone());
        }
        self.synced = Some(current.clone());
    }

    /// Opens the window on the configuration's law (a lesson's step brings one, or its
    /// solution): the text it replaces, applied or not, is kept for "back to your text".
    pub fn open_on(&mut self, config: &Config) {
        self.open = true;
        if let Some(script) = &config.control.script
            && (self.draft != script.source || self.observer != script.observer)
        {
            if self.draft != script.source {
                self.replaced = Some(std::mem::take(&mut self.draft));
            }
            self.observer = script.observer;
            self.set_draft(script.source.clone());
            self.synced = Some(config.control.script.clone());
            self.edited = false;
        }
    }

    pub fn status(&self, config: &Config) -> LawStatus<'_> {
        LawStatus {
            open: self.open,
            chars: self.draft.chars().count(),
            fault: self.fault.as_ref().map(|fault| FaultStatus {
                line: fault.line,
                column: fault.column,
                message: &fault.message,
            }),
            applied: config.control.script.as_ref().is_some_and(|script| {
                script.source == self.draft && script.observer == self.observer
            }),
        }
    }

    /// The configuration with the draft as its law, run as `script`.
    fn applied(&self, config: &Config) -> Config {
        let mut config = config.clone();
        config.set_scripted_law(ScriptedLawParameters {
            source: self.draft.clone(),
            observer: self.observer,
        });
        config
    }

    pub fn show(&mut self, ui: &mut egui::Ui, config: &Config) -> Vec<Action> {
        self.follow(config);
        let mut actions = Vec::new();
        self.templates_ui(ui);
        let editor_id = ui.make_persistent_id("law editor");
        // Ctrl+Enter applies from the editor: taken before the editor reads it as a new line.
        let focused = ui.memory(|memory| memory.has_focus(editor_id));
        let apply_key = focused
            && ui.input_mut(|input| input.consume_key(egui::Modifiers::COMMAND, egui::Key::Enter));
        self.editor_ui(ui, editor_id);
        ui.horizontal_wrapped(|ui| {
            let apply = ui
                .add_enabled(
                    self.fault.is_none(),
                    egui::Button::new(tr!("workbench-law-apply")),
                )
                .on_hover_text(tr!("workbench-law-apply-hover", script = script_name()))
                .on_disabled_hover_text(tr!("workbench-law-apply-disabled"));
            rects::record(ui.ctx(), "law.apply", apply.rect);
            if (apply.clicked() || apply_key) && self.fault.is_none() {
                let applied = self.applied(config);
                self.synced = Some(applied.control.script.clone());
                self.edited = false;
                actions.push(Action::Apply(Box::new(applied)));
            }
            let observer = ui
                .checkbox(&mut self.observer, tr!("workbench-law-observer"))
                .on_hover_text(tr!("workbench-law-observer-hover"));
            self.edited |= observer.changed();
        });
        self.verdict_ui(ui, config);
        help_ui(ui);
        actions
    }

    fn templates_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label(tr!("workbench-law-start-from"));
            for template in &TEMPLATES {
                let button = ui
                    .button(names::template_label(template))
                    .on_hover_text(tr!(
                        "workbench-law-template-hover",
                        template = template.name
                    ));
                rects::record(
                    ui.ctx(),
                    format!("law.template.{}", template.name),
                    button.rect,
                );
                if button.clicked() && self.draft != template.source {
                    self.replaced = Some(std::mem::take(&mut self.draft));
                    self.set_draft(template.source.to_string());
                    self.edited = true;
                }
            }
            if let Some(previous) = &self.replaced
                && ui
                    .button(tr!("workbench-law-back"))
                    .on_hover_text(tr!("workbench-law-back-hover"))
                    .clicked()
            {
                let previous = previous.clone();
                self.replaced = Some(std::mem::take(&mut self.draft));
                self.set_draft(previous);
                self.edited = true;
            }
        });
    }

    fn editor_ui(&mut self, ui: &mut egui::Ui, editor_id: egui::Id) {
        let fault_line = self.fault.as_ref().and_then(|fault| fault.line);
        let font = egui::TextStyle::Monospace.resolve(ui.style());
        let row_height = ui.fonts_mut(|fonts| fonts.row_height(&font));
        let dark = ui.visuals().dark_mode;
        // Lines are not wrapped, so the gutter's numbers stay beside their lines: a long line
        // scrolls sideways.
        let mut layouter = |ui: &egui::Ui, text: &dyn egui::TextBuffer, _wrap_width: f32| {
            let mut job = highlighted(text.as_str(), &font, dark, fault_line);
            job.wrap.max_width = f32::INFINITY;
            ui.fonts_mut(|fonts| fonts.layout_job(job))
        };
        let mut changed = false;
        let heading = ui.label(
            egui::RichText::new(tr!("workbench-law-heading"))
                .small()
                .weak(),
        );
        let scrolled = egui::ScrollArea::both()
            .max_height(row_height * EDITOR_ROWS as f32 + 8.0)
            .show(ui, |ui| {
                ui.horizontal_top(|ui| {
                    let lines =
                        self.draft.lines().count().max(1) + usize::from(self.draft.ends_with('\n'));
                    let mut gutter = LayoutJob::default();
                    for line in 1..=lines {
                        let colour = if Some(line) == fault_line {
                            FAULT
                        } else {
                            ui.visuals().weak_text_color()
                        };
                        let text = format!("{line:>3}\n");
                        gutter.append(&text, 0.0, egui::TextFormat::simple(font.clone(), colour));
                    }
                    ui.add_space(2.0);
                    ui.vertical(|ui| {
                        // The editor's own margin above its first line.
                        ui.add_space(4.0);
                        ui.label(gutter);
                    });
                    let editor = egui::TextEdit::multiline(&mut self.draft)
                        .id(editor_id)
                        .code_editor()
                        .desired_rows(EDITOR_ROWS)
                        .desired_width(f32::INFINITY)
                        .lock_focus(true)
                        .layouter(&mut layouter);
                    changed = ui.add(editor).labelled_by(heading.id).changed();
                });
            });
        // What shows of the editor: a click in its middle lands in the text.
        rects::record(ui.ctx(), "law.editor", scrolled.inner_rect);
        if changed {
            let draft = std::mem::take(&mut self.draft);
            self.set_draft(draft);
            self.edited = true;
        }
    }

    fn verdict_ui(&self, ui: &mut egui::Ui, config: &Config) {
        let text = match &self.fault {
            Some(fault) => egui::RichText::new(fault.to_string()).color(FAULT),
            None if self.status(config).applied => egui::RichText::new(tr!(
                "workbench-law-compiles-applied",
                script = script_name()
            )),
            None if config.control.script.is_some() => {
                egui::RichText::new(tr!("workbench-law-compiles-edited"))
            }
            None => egui::RichText::new(tr!("workbench-law-compiles")),
        };
        let label = ui.label(text);
        rects::record(ui.ctx(), "law.verdict", label.rect);
    }
}

/// The scripted law's name as the tables show it ('your script').
fn script_name() -> String {
    names::controller(crate::control::ControllerKind::Script)
}

fn help_ui(ui: &mut egui::Ui) {
    egui::CollapsingHeader::new(tr!("workbench-law-help"))
        .id_salt("workbench-law-help")
        .default_open(false)
        .show(ui, |ui| {
            for line in [
                tr!("workbench-law-help-called"),
                tr!("workbench-law-help-state"),
                tr!("workbench-law-help-model"),
                tr!("workbench-law-help-dhat"),
                tr!(
                    "workbench-law-help-return",
                    map = "#{ tau: ..., signals: #{ name: value }, state: #{ ... } }"
                ),
                tr!(
                    "workbench-law-help-signals",
                    plot = text("plot-script-label")
                ),
                tr!("workbench-law-help-helpers"),
                tr!("workbench-law-help-limit"),
            ] {
                ui.label(egui::RichText::new(line).small());
            }
        });
}

/// The words the highlighter knows: Rhai's keywords.
const KEYWORDS: [&str; 18] = [
    "fn", "let", "const", "if", "else", "for", "in", "while", "loop", "do", "until", "break",
    "continue", "return", "true", "false", "switch", "throw",
];

/// `text` coloured: comments, strings, numbers, keywords and the fault's line's background.
fn highlighted(
    text: &str,
    font: &egui::FontId,
    dark: bool,
    fault_line: Option<usize>,
) -> LayoutJob {
    let palette = if dark {
        [
            Color32::from_gray(210),          // plain
            Color32::from_rgb(110, 160, 110), // comment
            Color32::from_rgb(220, 170, 110), // string
            Color32::from_rgb(150, 190, 250), // number
            Color32::from_rgb(200, 140, 230), // keyword
        ]
    } else {
        [
            Color32::from_gray(30),
            Color32::from_rgb(40, 110, 40),
            Color32::from_rgb(150, 80, 20),
            Color32::from_rgb(20, 80, 170),
            Color32::from_rgb(130, 40, 160),
        ]
    };
    let mut job = LayoutJob::default();
    for (index, line) in text.split_inclusive('\n').enumerate() {
        let background = if Some(index + 1) == fault_line {
            FAULT.gamma_multiply(0.25)
        } else {
            Color32::TRANSPARENT
        };
        for (token, kind) in tokens(line) {
            let mut format = egui::TextFormat::simple(font.clone(), palette[kind as usize]);
            format.background = background;
            job.append(token, 0.0, format);
        }
    }
    job
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Token {
    Plain,
    Comment,
    Text,
    Number,
    Keyword,
}

/// One line cut into tokens that keep every character.
fn tokens(line: &str) -> Vec<(&str, Token)> {
    let mut out = Vec::new();
    let mut rest = line;
    while !rest.is_empty() {
        let first = rest.chars().next().unwrap_or(' ');
        let (length, kind) = if rest.starts_with("//") {
            (rest.len(), Token::Comment)
        } else if first == '"' {
            let end = rest[1..].find('"').map_or(rest.len(), |i| i + 2);
            (end, Token::Text)
        } else if first.is_ascii_digit() {
            let end = rest
                .find(|c: char| !(c.is_ascii_alphanumeric() || c == '.' || c == '_'))
                .unwrap_or(rest.len());
            (end, Token::Number)
        } else if first.is_alphabetic() || first == '_' {
            let end = rest
                .find(|c: char| !(c.is_alphanumeric() || c == '_'))
                .unwrap_or(rest.len());
            let word = &rest[..end];
            let kind = if KEYWORDS.contains(&word) {
                Token::Keyword
            } else {
                Token::Plain
            };
            (end, kind)
        } else {
            (first.len_utf8(), Token::Plain)
        };
        out.push((&rest[..length], kind));
        rest = &rest[length..];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::ControllerKind;

    #[test]
    fn every_template_has_its_label_in_the_catalogue() {
        crate::app::lang::set(crate::app::lang::Lang::En);
        for template in &TEMPLATES {
            assert_eq!(
                names::template_label(template),
                template.label,
                "{}",
                template.name
            );
        }
    }

    #[test]
    fn the_highlighter_keeps_every_character_and_names_each_token() {
        let line = "let k = 1.5e3; // gain \"x\"\n";
        let kinds: Vec<(&str, Token)> = tokens(line)
            .into_iter()
            .filter(|(text, _)| !text.trim().is_empty())
            .collect();
        assert_eq!(tokens(line).iter().map(|t| t.0).collect::<String>(), line);
        assert_eq!(kinds[0], ("let", Token::Keyword));
        assert_eq!(kinds[1], ("k", Token::Plain));
        assert_eq!(kinds[3], ("1.5e3", Token::Number));
        assert_eq!(kinds.last().unwrap().1, Token::Comment);
        for text in ["\"open", "ü ∑ 日本", "", "\n"] {
            assert_eq!(tokens(text).iter().map(|t| t.0).collect::<String>(), text);
        }
    }

    #[test]
    fn a_draft_that_does_not_compile_is_marked_and_never_applied() {
        let mut view = LawView::default();
        let config = crate::presets::load("paper-friction").unwrap();
        assert!(view.fault.is_none(), "the default draft is the L2 template");
        view.set_draft("fn control(x) {\n  let = 1;\n}".into());
        let status = view.status(&config);
        assert_eq!(status.fault.as_ref().and_then(|f| f.line), Some(2));
        assert!(!status.applied);
        let applied = view.applied(&config);
        assert_eq!(applied.controllers.last(), Some(&ControllerKind::Script));
        assert_eq!(applied.controllers.len(), config.controllers.len() + 1);
    }

    #[test]
    fn the_draft_follows_the_configuration_s_law_until_it_is_edited() {
        let mut view = LawView::default();
        let mut config = crate::presets::load("paper-friction").unwrap();
        config.control.script = Some(ScriptedLawParameters {
            source: TEMPLATES[0].source.into(),
            observer: true,
        });
        view.follow(&config);
        assert_eq!(
            (view.draft.as_str(), view.observer),
            (TEMPLATES[0].source, true)
        );
        // Another law arrives (a link, a file): the unedited draft shows it.
        config.control.script = Some(ScriptedLawParameters {
            source: TEMPLATES[2].source.into(),
            observer: false,
        });
        view.follow(&config);
        assert_eq!(
            (view.draft.as_str(), view.observer),
            (TEMPLATES[2].source, false)
        );
        // Edited, the draft is the user's: a law arriving later does not replace it.
        view.set_draft("fn control(x) { [0, 0] }".into());
        view.edited = true;
        config.control.script = None;
        view.follow(&config);
        assert_eq!(view.draft, "fn control(x) { [0, 0] }");
    }
}
