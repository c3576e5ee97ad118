//! Configuration in and out: JSON export (save dialog natively, a download in the browser),
//! import by file picker, drag and drop, or pasted text (an invalid document changes nothing and
//! shows every error), CSV export of the recorded signals, and on the web the URL fragment and
//! the state published on the canvas for tests.

use super::FuzzyArmApp;
use super::error::AppError;
use crate::session::Session;
use eframe::egui;
use std::sync::mpsc::{Receiver, Sender, channel};

/// A file's text arriving (asynchronously on the web), with where it came from.
type Arrival = (String, Result<String, String>);

pub struct Io {
    sender: Sender<Arrival>,
    receiver: Receiver<Arrival>,
    /// The last rejected import ([`AppError::Rejected`]), listed until the next import.
    pub rejected: Option<AppError>,
    /// The JSON text box (copy / paste).
    text: String,
    /// Last view fields and configuration written to the URL fragment.
    #[cfg(target_arch = "wasm32")]
    published_config: String,
    #[cfg(target_arch = "wasm32")]
    published_at: f64,
}

impl Default for Io {
    fn default() -> Self {
        let (sender, receiver) = channel();
        Self {
            sender,
            receiver,
            rejected: None,
            text: String::new(),
            #[cfg(target_arch = "wasm32")]
            published_config: String::new(),
            #[cfg(target_arch = "wasm32")]
            published_at: f64::NEG_INFINITY,
        }
    }
}

impl Io {
    /// Texts that arrived since the last frame: picked or dropped files.
    pub fn poll(&mut self, ctx: &egui::Context) -> Vec<Arrival> {
        for file in ctx.input(|i| i.raw.dropped_files.clone()) {
            let name = file.path().display().to_string();
            read_dropped(file, name, self.sender.clone());
        }
        self.receiver.try_iter().collect()
    }
}

fn utf8(bytes: Vec<u8>) -> Result<String, String> {
    String::from_utf8(bytes).map_err(|_| "the file is not UTF-8 text".to_string())
}

/// Hands a file's text to the UI; the UI is gone only when the app is closing.
fn deliver(sender: &Sender<Arrival>, arrival: Arrival) {
    if let Err(lost) = sender.send(arrival) {
        log::warn!("{} arrived after the app closed", (lost.0).0);
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn read_dropped(file: egui::DroppedFileHandle, name: String, sender: Sender<Arrival>) {
    deliver(&sender, (name, file.bytes().and_then(utf8)));
}

#[cfg(target_arch = "wasm32")]
fn read_dropped(file: egui::DroppedFileHandle, name: String, sender: Sender<Arrival>) {
    wasm_bindgen_futures::spawn_local(async move {
        let text = file.bytes_async().await.and_then(utf8);
        deliver(&sender, (name, text));
    });
}

/// Opens a file picker; the chosen file's text arrives through [`Io::poll`].
fn pick_file(sender: Sender<Arrival>) {
    #[cfg(target_arch = "wasm32")]
    wasm_bindgen_futures::spawn_local(async move {
        let dialog = rfd::AsyncFileDialog::new().add_filter("fuzzyarm configuration", &["json"]);
        if let Some(file) = dialog.pick_file().await {
            deliver(&sender, (file.file_name(), utf8(file.read().await)));
        }
    });
    // A dialog blocks its thread, so not the UI's.
    #[cfg(not(target_arch = "wasm32"))]
    std::thread::spawn(move || {
        let dialog = rfd::FileDialog::new().add_filter("fuzzyarm configuration", &["json"]);
        if let Some(path) = dialog.pick_file() {
            let text = std::fs::read(&path)
                .map_err(|e| e.to_string())
                .and_then(utf8);
            deliver(&sender, (path.display().to_string(), text));
        }
    });
}

/// Saves `contents` under a suggested name: a save dialog natively, a download on the web.
pub fn save_text(suggested_name: &str, mime: &str, contents: String) -> Result<(), AppError> {
    save_bytes(suggested_name, mime, contents.into_bytes())
}

/// Saves `contents` under a suggested name: a save dialog natively, a download on the web.
pub fn save_bytes(suggested_name: &str, mime: &str, contents: Vec<u8>) -> Result<(), AppError> {
    #[cfg(target_arch = "wasm32")]
    {
        download(suggested_name, mime, &contents)
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let name = suggested_name.to_string();
        let extension = name.rsplit('.').next().unwrap_or_default().to_string();
        let filter = mime.to_string();
        std::thread::spawn(move || {
            let dialog = rfd::FileDialog::new()
                .set_file_name(&name)
                .add_filter(filter, &[extension]);
            if let Some(path) = dialog.save_file()
                && let Err(error) = std::fs::write(&path, contents)
            {
                log::error!("could not write {}: {error}", path.display());
            }
        });
        Ok(())
    }
}

#[cfg(target_arch = "wasm32")]
fn download(name: &str, mime: &str, contents: &[u8]) -> Result<(), AppError> {
    use wasm_bindgen::JsCast as _;
    let fail = AppError::Download;
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(contents));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)
        .map_err(|_| fail("blob"))?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(|_| fail("object URL"))?;
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or_else(|| fail("no document"))?;
    let anchor: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .map_err(|_| fail("anchor"))?
        .dyn_into()
        .map_err(|_| fail("anchor"))?;
    anchor.set_href(&url);
    anchor.set_download(name);
    anchor.click();
    // The click has started the download; the object URL only holds the blob's memory, so a
    // failure to release it is no failure of the download.
    if web_sys::Url::revoke_object_url(&url).is_err() {
        log::warn!("could not release the object URL of {name}");
    }
    Ok(())
}

/// The recorded signals of every run side by side: `t`, then each controller's columns
/// prefixed with its name, rows matched by time. A run that stopped early leaves its cells empty.
pub fn signals_csv(session: &Session) -> String {
    let runs = session.runs();
    let Some(longest) = runs
        .iter()
        .map(|r| r.simulation.recorder())
        .max_by_key(|r| r.len())
    else {
        return String::new();
    };
    let mut header = vec!["t".to_string()];
    for run in runs {
        let names = run.simulation.recorder().header();
        header.extend(
            names
                .iter()
                .skip(1)
                .map(|n| format!("{}.{n}", run.kind.name())),
        );
    }
    let mut out = header.join(",");
    out.push('\n');
    let tolerance = 0.5 * session.config().simulation.dt;
    let mut cursors = vec![0usize; runs.len()];
    for i in 0..longest.len() {
        let t = longest.value(crate::sim::Signal::Time, i);
        out.push_str(&t.to_string());
        for (run, cursor) in runs.iter().zip(&mut cursors) {
            let recorder = run.simulation.recorder();
            let time = |i: usize| recorder.value(crate::sim::Signal::Time, i);
            while *cursor < recorder.len() && time(*cursor) < t - tolerance {
                *cursor += 1;
            }
            let row = (*cursor < recorder.len() && (time(*cursor) - t).abs() <= tolerance)
                .then(|| recorder.row(*cursor));
            for k in 1..recorder.header().len() {
                out.push(',');
                if let Some(row) = &row {
                    out.push_str(&row[k].to_string());
                }
            }
        }
        out.push('\n');
    }
    out
}

pub fn io_ui(ui: &mut egui::Ui, app: &mut FuzzyArmApp) {
    ui.horizontal_wrapped(|ui| {
        if ui
            .button("Export JSON")
            .on_hover_text("the current configuration, in the schema of assets/config.schema.json")
            .clicked()
        {
            let name = file_stem(&app.config().name);
            if let Err(error) = save_text(
                &format!("{name}.json"),
                "application/json",
                app.config().to_json(),
            ) {
                app.notice = Some(super::Notice::Error(error));
            }
        }
        if ui
            .button("Import JSON…")
            .on_hover_text("or drop a .json file on the window")
            .clicked()
        {
            pick_file(app.io.sender.clone());
        }
        if ui
            .button("Export CSV")
            .on_hover_text("the recorded signals of every run")
            .clicked()
        {
            let name = file_stem(&app.config().name);
            if let Err(error) = save_text(
                &format!("{name}-signals.csv"),
                "text/csv",
                signals_csv(app.session()),
            ) {
                app.notice = Some(super::Notice::Error(error));
            }
        }
    });
    ui.horizontal(|ui| {
        if ui.button("Copy JSON").clicked() {
            ui.ctx().copy_text(app.config().to_json());
        }
        if ui.button("Show current").clicked() {
            app.io.text = app.config().to_json();
        }
        if ui
            .button("Apply text")
            .on_hover_text("import the JSON in the box below")
            .clicked()
        {
            let text = app.io.text.clone();
            app.import_json("the pasted text", &text);
        }
    });
    ui.add(
        egui::TextEdit::multiline(&mut app.io.text)
            .code_editor()
            .desired_rows(6)
            .hint_text("paste a configuration here, then Apply text"),
    );
    if let Some(AppError::Rejected { origin, errors }) = &app.io.rejected {
        ui.colored_label(
            ui.visuals().error_fg_color,
            format!("{origin} was rejected; nothing changed:"),
        );
        for error in errors {
            ui.colored_label(ui.visuals().error_fg_color, format!("• {error}"));
        }
    }
}

/// A file name's stem from a configuration's or a design's name: letters, digits and `-`
/// kept, anything else `_`; "fuzzyarm" for an empty name.
pub fn file_stem(name: &str) -> String {
    let name: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if name.is_empty() {
        "fuzzyarm".into()
    } else {
        name
    }
}

/// `#config=<json>` from the page URL (web only).
pub fn config_from_url() -> Option<String> {
    fragment_field("config")
}

/// `&designs=<json>` from the page URL, which only a link made by "Copy link with designs"
/// holds (web only).
pub fn designs_from_url() -> Option<String> {
    fragment_field("designs")
}

/// One `name=<URI-encoded text>` field of the URL fragment `#a=..&b=..` (encoding turns any
/// `&` of the text into `%26`, so the fields split on `&`).
fn fragment_field(name: &str) -> Option<String> {
    #[cfg(target_arch = "wasm32")]
    {
        let hash = web_sys::window()?.location().hash().ok()?;
        let encoded = hash
            .strip_prefix('#')?
            .split('&')
            .find_map(|field| field.strip_prefix(name)?.strip_prefix('='))?;
        js_sys::decode_uri_component(encoded).ok().map(String::from)
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let _ = name;
        None
    }
}

/// A link to this page with the configuration and the pinned designs in its fragment (web);
/// natively, the same fragment alone, for a page to be opened with.
pub fn link_with_designs(app: &FuzzyArmApp) -> String {
    let config = serde_json::to_string(app.config()).unwrap_or_default();
    let fragment = format!(
        "#config={}&designs={}",
        uri_component(&config),
        uri_component(&app.designs.to_storage())
    );
    format!("{}{fragment}", page_address())
}

/// A link to the whole app (no `#embed=`) on the current configuration; None natively, where
/// there is no page to link to.
pub fn full_app_link(app: &FuzzyArmApp) -> Option<String> {
    let config = serde_json::to_string(app.config()).ok()?;
    cfg!(target_arch = "wasm32")
        .then(|| format!("{}#config={}", page_address(), uri_component(&config)))
}

/// `#lesson=NAME` from the page URL (web only).
pub fn lesson_from_url() -> Option<String> {
    fragment_field("lesson")
}

/// `&step=K` from the page URL, as a step index from 0 (K counts from 1; none: the first).
pub fn step_from_url() -> Result<usize, AppError> {
    parse_step(fragment_field("step").as_deref())
}

fn parse_step(text: Option<&str>) -> Result<usize, AppError> {
    let Some(text) = text else { return Ok(0) };
    match text.trim().parse::<usize>() {
        Ok(step) if step >= 1 => Ok(step - 1),
        _ => Err(AppError::Lesson(
            super::lesson_ui::LessonOpenError::BadStep(text.to_string()),
        )),
    }
}

/// The fragment's fields besides the configuration, which keep the page as it is on reload:
/// `embed=...&` and `lesson=NAME&step=K&`.
pub fn view_fields(app: &FuzzyArmApp) -> String {
    let mut fields = String::new();
    if let Some(embed) = app.embed() {
        fields.push_str(&format!("embed={embed}&"));
    }
    if let Some(open) = app.lesson.open.as_ref() {
        fields.push_str(&format!(
            "lesson={}&step={}&",
            uri_component(&open.name),
            open.step + 1
        ));
    }
    fields
}

/// `&embed=arm,error` (or `#embed=...`) from the page URL (web only).
pub fn embed_from_url() -> Option<String> {
    fragment_field("embed")
}

/// The page's address without its fragment (empty natively).
fn page_address() -> String {
    #[cfg(target_arch = "wasm32")]
    {
        web_sys::window()
            .and_then(|w| w.location().href().ok())
            .map(|href| href.split('#').next().unwrap_or_default().to_string())
            .unwrap_or_default()
    }
    #[cfg(not(target_arch = "wasm32"))]
    String::new()
}

/// `text` encoded as a URI component (encodeURIComponent).
fn uri_component(text: &str) -> String {
    #[cfg(target_arch = "wasm32")]
    {
        String::from(js_sys::encode_uri_component(text))
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        // The characters encodeURIComponent leaves as they are.
        text.bytes()
            .map(|b| match b {
                b'A'..=b'Z'
                | b'a'..=b'z'
                | b'0'..=b'9'
                | b'-'
                | b'_'
                | b'.'
                | b'!'
                | b'~'
                | b'*'
                | b'\''
                | b'('
                | b')' => (b as char).to_string(),
                _ => format!("%{b:02X}"),
            })
            .collect()
    }
}

/// On the web: keeps the configuration in the URL fragment, and publishes the state on the
/// canvas (`data-sim-time`, `data-status`) and in the title, at most 10 times a second.
/// eframe exposes no accessibility tree on the web, so this is how a test reads the app.
#[cfg(target_arch = "wasm32")]
pub fn publish_to_page(app: &mut FuzzyArmApp) {
    {
        let now = js_sys::Date::now() / 1000.0;
        if now - app.io.published_at < 0.1 {
            return;
        }
        app.io.published_at = now;
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            return;
        };
        let compact = serde_json::to_string(app.config()).unwrap_or_default();
        // An embedded page stays embedded on reload, and a lesson at its step.
        let fields = view_fields(app);
        let published = format!("{fields}{compact}");
        if published != app.io.published_config {
            let fragment = format!("#{fields}config={}", uri_component(&compact));
            let replaced = web_sys::window()
                .and_then(|w| w.history().ok())
                .map(|history| {
                    history.replace_state_with_url(
                        &wasm_bindgen::JsValue::NULL,
                        "",
                        Some(&fragment),
                    )
                });
            if let Some(Err(error)) = replaced {
                log::warn!("could not keep the configuration in the URL: {error:?}");
            }
            app.io.published_config = published;
        }
        let status = status_json(app);
        if let Some(canvas) = document.get_element_by_id("the_canvas_id") {
            let time = format!("{:.4}", app.session().time());
            for (name, value) in [("data-sim-time", time.as_str()), ("data-status", &status)] {
                if let Err(error) = canvas.set_attribute(name, value) {
                    log::warn!("could not publish {name}: {error:?}");
                }
            }
        }
        document.set_title(&format!("fuzzyarm — t = {:.1} s", app.session().time()));
    }
}

/// Natively there is no page to publish to.
#[cfg(not(target_arch = "wasm32"))]
pub fn publish_to_page(_: &mut FuzzyArmApp) {}

/// The state a test needs: time, whether playing, the c gain, each run's status and error, and
/// where the c slider is (in points, which are CSS pixels at zoom 1).
pub fn status_json(app: &FuzzyArmApp) -> String {
    let runs: Vec<serde_json::Value> = app
        .session()
        .runs()
        .iter()
        .map(|run| {
            let metrics = run.simulation.metrics();
            serde_json::json!({
                "controller": run.kind.name(),
                "t": run.simulation.time(),
                "max_abs_e": metrics.max_abs_e,
                "last_e": run.simulation.recorder().last(crate::sim::Signal::Joint(crate::sim::JointSignal::Error, 0)),
                "diverged": run.diverged().map(ToString::to_string),
                "l2_bound": metrics.l2_bound.map(|b| serde_json::json!({
                    "sliding_energy": b.sliding_energy,
                    "bound": b.bound,
                    "held": b.held,
                })),
            })
        })
        .collect();
    let rect = |r: eframe::egui::Rect| [r.min.x, r.min.y, r.width(), r.height()];
    let slider = app.c_slider_rect.map(rect);
    let plots: Vec<serde_json::Value> = app
        .plots
        .drawn
        .iter()
        .map(|(title, r)| serde_json::json!({ "title": title, "rect": rect(*r) }))
        .collect();
    serde_json::json!({
        "t": app.session().time(),
        "playing": app.playing,
        "speed": app.speed,
        "preset": app.preset(),
        "c": app.config().control.c,
        "beta": app.config().control.observer.beta,
        "coulomb": app.config().plant.friction.coulomb,
        "smc_k": app.config().control.smc.k,
        "runs": runs,
        "frame_ms": app.profile.app.median(),
        "profile": app.profile.summary(),
        "real_time_factor": app.clock.real_time_factor,
        "c_slider": slider,
        "plots": plots,
        "embed": app.embed().map(ToString::to_string),
        "lesson": super::lesson_ui::status(app),
        "export": {
            "busy": app.export.busy(),
            "last": app.export.last.as_ref().map(|e| serde_json::json!({
                "file_name": e.file_name,
                "bytes": e.png.len(),
                "size": e.size,
            })),
            "rects": app.export.rects.iter().map(|(label, r)| serde_json::json!({
                "label": label,
                "rect": rect(*r),
            })).collect::<Vec<_>>(),
        },
        "lessons_menu": app.lesson.rects.menu.map(rect),
        "play_button": app.play_rect.map(rect),
        "arm_view": {
            "rect": app.arm_view().rect.map(rect),
            "zoom": app.arm_view().zoom,
            "centre": app.arm_view().centre,
        },
        "sweep": app.sweep.task.as_ref().map(|task| serde_json::json!({
            "running": task.running(),
            "cancelled": task.cancelled,
            "done": task.map.done(),
            "cells": task.map.cells.len(),
            "seconds": task.elapsed(),
            "controller": task.map.spec.controller.name(),
            "x": task.map.spec.x.parameter.path,
            "y": task.map.spec.y.parameter.path,
            "lowest": task.map.lowest().and_then(|(_, cell)| cell.value()),
        })),
        "sweep_rects": {
            "open": app.sweep.toggle_rect.map(rect),
            "start": app.sweep.start_rect.map(rect),
            "map": app.sweep.map_rect.map(rect),
        },
        "tune": app.tune.task.as_ref().map(|task| serde_json::json!({
            "running": task.running(),
            "evaluations": task.progress.map(|p| p.evaluations),
            "start_cost": task.start.as_ref().map(|e| e.cost),
            "best_cost": task.best.as_ref().map(|e| e.cost),
            "seconds": task.elapsed(),
            "error": task.error,
        })),
        "tune_rects": {
            "open": app.tune.toggle_rect.map(rect),
            "start": app.tune.start_rect.map(rect),
        },
        "designs": app.designs.list.iter().map(|d| serde_json::json!({
            "name": d.name,
            "visible": d.visible,
            "t": d.session.time(),
        })).collect::<Vec<_>>(),
    })
    .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_link_s_step_counts_from_one_and_a_bad_one_is_named() {
        assert_eq!(parse_step(None), Ok(0));
        assert_eq!(parse_step(Some("1")), Ok(0));
        assert_eq!(parse_step(Some(" 3 ")), Ok(2));
        for bad in ["0", "two", "-1", ""] {
            let error = parse_step(Some(bad)).unwrap_err();
            assert_eq!(
                error.to_string(),
                format!("#lesson: step '{bad}' is not a step number (1, 2, ...)")
            );
        }
    }
}
