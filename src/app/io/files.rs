//! Files in and out: a save dialog natively and a download in the browser, a file picker, and
//! files dropped on the window. A file's text arrives through an [`Inbox`], asynchronously on
//! the web.

use crate::app::error::DownloadError;
use crate::app::io::shapes::is_mesh_file;
use crate::app::lang::tr;
use eframe::egui;
use std::sync::mpsc::{Receiver, Sender, channel};

/// A file's text arriving, with where it came from.
pub type Arrival = (String, Result<String, String>);

/// A mesh file's bytes arriving, with its name (its path in a zip, natively on disk).
pub type MeshArrival = (String, Vec<u8>);

/// Where picked and dropped files arrive.
pub struct Inbox {
    sender: Sender<Arrival>,
    receiver: Receiver<Arrival>,
    meshes: (Sender<MeshArrival>, Receiver<MeshArrival>),
    /// Binary logs (MCAP), by name and bytes.
    logs: (Sender<MeshArrival>, Receiver<MeshArrival>),
}

impl Default for Inbox {
    fn default() -> Self {
        let (sender, receiver) = channel();
        Self {
            sender,
            receiver,
            meshes: channel(),
            logs: channel(),
        }
    }
}

/// Where a dropped file's contents go: texts (configurations, lessons, robots) and meshes.
#[derive(Clone)]
struct Senders {
    texts: Sender<Arrival>,
    meshes: Sender<MeshArrival>,
    logs: Sender<MeshArrival>,
}

impl Senders {
    /// A dropped file's bytes: a mesh, a zip (its robot and meshes), else a text.
    fn bytes(&self, name: String, bytes: Result<Vec<u8>, String>) {
        let lower = name.to_ascii_lowercase();
        match bytes {
            Ok(bytes) if is_mesh_file(&name) => {
                if self.meshes.send((name, bytes)).is_err() {
                    log::warn!("a mesh arrived after the app closed");
                }
            }
            Ok(bytes) if lower.ends_with(".zip") => self.unzip(name, bytes),
            Ok(bytes) if bytes.starts_with(crate::log::MCAP_MAGIC) => {
                deliver_log(&self.logs, (name, bytes));
            }
            other => deliver(&self.texts, (name, other.and_then(utf8))),
        }
    }

    /// A zip's meshes and its robots (`.urdf`), each under its path in the zip; what it
    /// holds besides is left.
    fn unzip(&self, name: String, bytes: Vec<u8>) {
        let mut archive = match zip::ZipArchive::new(std::io::Cursor::new(bytes)) {
            Ok(archive) => archive,
            Err(error) => {
                return deliver(
                    &self.texts,
                    (
                        name,
                        Err(tr!("lab-read-not-zip", error = error.to_string())),
                    ),
                );
            }
        };
        let mut robots = Vec::new();
        for index in 0..archive.len() {
            let Ok(mut entry) = archive.by_index(index) else {
                continue;
            };
            let Ok(path) = entry.name().map(|n| n.to_string()) else {
                continue;
            };
            let robot = path.to_ascii_lowercase().ends_with(".urdf");
            if !(robot || is_mesh_file(&path)) || entry.is_dir() {
                continue;
            }
            let mut contents = Vec::new();
            let read = std::io::Read::read_to_end(&mut entry, &mut contents)
                .map(|_| contents)
                .map_err(|error| {
                    let (p, z, e) = (path.as_str(), name.as_str(), error.to_string());
                    tr!("lab-read-zip-entry", path = p, zip = z, error = e)
                });
            if robot {
                robots.push((format!("{name}/{path}"), read));
            } else {
                self.bytes(path, read);
            }
        }
        if robots.is_empty() {
            deliver(&self.texts, (name, Err(tr!("lab-read-zip-no-robot"))));
        }
        // Its meshes first, so the robot finds them.
        for (origin, read) in robots {
            deliver(&self.texts, (origin, read.and_then(utf8)));
        }
    }
}

impl Inbox {
    /// Texts that arrived since the last frame: picked or dropped files. With `hold`, a file
    /// dropped now is read, and it and the others wait for a later frame.
    pub fn poll(&mut self, ctx: &egui::Context, hold: bool) -> Vec<Arrival> {
        let senders = Senders {
            texts: self.sender.clone(),
            meshes: self.meshes.0.clone(),
            logs: self.logs.0.clone(),
        };
        for file in ctx.input(|i| i.raw.dropped_files.clone()) {
            // A path natively, the file's name alone in a browser.
            let name = file.path().display().to_string();
            read_dropped(file, name, senders.clone());
        }
        if hold {
            return Vec::new();
        }
        self.receiver.try_iter().collect()
    }

    /// Mesh files that arrived since the last frame (dropped alone, or in a zip).
    pub fn take_meshes(&mut self) -> Vec<MeshArrival> {
        self.meshes.1.try_iter().collect()
    }

    /// Binary logs (MCAP) that arrived since the last frame, dropped or picked.
    pub fn take_logs(&mut self) -> Vec<MeshArrival> {
        self.logs.1.try_iter().collect()
    }

    /// Opens a file picker for `kind`; the chosen file's text arrives through
    /// [`Inbox::poll`] (a binary log's bytes through [`Inbox::take_logs`]).
    pub fn pick_file(&self, kind: Picked) {
        pick_file((self.sender.clone(), self.logs.0.clone()), kind);
    }
}

/// A file's bytes as text (on the UI's thread: its refusal is in the UI's language).
fn utf8(bytes: Vec<u8>) -> Result<String, String> {
    utf8_or(bytes, tr!("lab-read-not-utf8"))
}

/// A file's bytes as text, else `refusal`.
fn utf8_or(bytes: Vec<u8>, refusal: String) -> Result<String, String> {
    String::from_utf8(bytes).map_err(|_| refusal)
}

/// Hands a binary log's bytes to the UI (as [`deliver`] a text).
fn deliver_log(sender: &Sender<MeshArrival>, arrival: MeshArrival) {
    if let Err(lost) = sender.send(arrival) {
        log::warn!("{} arrived after the app closed", (lost.0).0);
    }
}

/// Hands a file's text to the UI; the UI is gone only when the app is closing.
fn deliver(sender: &Sender<Arrival>, arrival: Arrival) {
    if let Err(lost) = sender.send(arrival) {
        log::warn!("{} arrived after the app closed", (lost.0).0);
    }
}

/// A dropped file (natively, a folder: the robots in it, whose meshes are then looked for
/// below it).
#[cfg(not(target_arch = "wasm32"))]
fn read_dropped(file: egui::DroppedFileHandle, name: String, senders: Senders) {
    let path = file.path().to_path_buf();
    if !path.is_dir() {
        return senders.bytes(name, file.bytes());
    }
    let robots: Vec<std::path::PathBuf> = std::fs::read_dir(&path)
        .map(|entries| {
            (entries.flatten().map(|e| e.path()))
                .filter(|p| {
                    p.extension()
                        .is_some_and(|e| e.eq_ignore_ascii_case("urdf"))
                })
                .collect()
        })
        .unwrap_or_default();
    let Some(robot) = robots.into_iter().min() else {
        let why = tr!("lab-read-folder-no-robot");
        return deliver(&senders.texts, (name, Err(why)));
    };
    let text = std::fs::read(&robot).map_err(|e| e.to_string());
    senders.bytes(robot.display().to_string(), text);
}

#[cfg(target_arch = "wasm32")]
fn read_dropped(file: egui::DroppedFileHandle, name: String, senders: Senders) {
    wasm_bindgen_futures::spawn_local(async move {
        let bytes = file.bytes_async().await;
        senders.bytes(name, bytes);
    });
}

/// What a picker asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Picked {
    /// A configuration (JSON) or a robot (URDF).
    Configuration,
    /// A lesson (JSON).
    Lesson,
    /// A recorded log (CSV, or UR's RTDE recording).
    Log,
}

impl Picked {
    fn filter(self) -> (String, &'static [&'static str]) {
        match self {
            Picked::Configuration => (tr!("lab-pick-configuration"), &["json", "urdf"]),
            Picked::Lesson => (tr!("lab-pick-lesson"), &["json"]),
            Picked::Log => (tr!("lab-pick-log"), &["csv", "txt", "mcap"]),
        }
    }
}

/// Hands a picked file to the UI: a binary log's bytes to the logs, else its text.
fn deliver_picked(
    (texts, logs): &(Sender<Arrival>, Sender<MeshArrival>),
    name: String,
    bytes: Result<Vec<u8>, String>,
    refusal: &str,
) {
    match bytes {
        Ok(bytes) if bytes.starts_with(crate::log::MCAP_MAGIC) => deliver_log(logs, (name, bytes)),
        other => deliver(
            texts,
            (name, other.and_then(|b| utf8_or(b, refusal.to_string()))),
        ),
    }
}

fn pick_file(senders: (Sender<Arrival>, Sender<MeshArrival>), kind: Picked) {
    let (label, extensions) = kind.filter();
    let refusal = tr!("lab-read-not-utf8");
    #[cfg(target_arch = "wasm32")]
    wasm_bindgen_futures::spawn_local(async move {
        let dialog = rfd::AsyncFileDialog::new().add_filter(label, extensions);
        if let Some(file) = dialog.pick_file().await {
            let bytes = Ok(file.read().await);
            deliver_picked(&senders, file.file_name(), bytes, &refusal);
        }
    });
    // A dialog blocks its thread, so not the UI's (whose language its refusal is worded in).
    #[cfg(not(target_arch = "wasm32"))]
    std::thread::spawn(move || {
        let dialog = rfd::FileDialog::new().add_filter(label, extensions);
        if let Some(path) = dialog.pick_file() {
            let bytes = std::fs::read(&path).map_err(|e| e.to_string());
            deliver_picked(&senders, path.display().to_string(), bytes, &refusal);
        }
    });
}

/// Saves `contents` under a suggested name: a save dialog natively, a download on the web.
pub fn save_text(suggested_name: &str, mime: &str, contents: String) -> Result<(), DownloadError> {
    save_bytes(suggested_name, mime, contents.into_bytes())
}

/// Saves `contents` under a suggested name: a save dialog natively, a download on the web.
pub fn save_bytes(
    suggested_name: &str,
    mime: &str,
    contents: Vec<u8>,
) -> Result<(), DownloadError> {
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
fn download(name: &str, mime: &str, contents: &[u8]) -> Result<(), DownloadError> {
    use wasm_bindgen::JsCast as _;
    let fail = DownloadError;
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

/// A file name's stem from a configuration's or a design's name: letters and digits of any
/// script (a design named in Chinese or Spanish keeps its name) and `-` kept, anything else
/// (separators, punctuation, spaces) `_`; "fuzzyarm" for an empty name.
pub fn file_stem(name: &str) -> String {
    let name: String = name
        .chars()
        .map(|c| {
            if c.is_alphanumeric() || c == '-' {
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

/// What a picked or dropped file holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Holds {
    /// A lesson (it has steps, which no configuration has): a lesson with a broken base is
    /// still named as a lesson's problems.
    Lesson,
    /// A robot: by its name, or an inline URDF's text.
    Robot,
    /// A recorded log: a `.csv` or `.txt` file, or a text whose first line is a log's header
    /// (`t,` or RTDE's `timestamp `).
    Log,
    Configuration,
}

impl Holds {
    pub fn of(origin: &str, text: &str) -> Self {
        let document = serde_json::from_str::<serde_json::Value>(text).ok();
        let steps = document.as_ref().is_some_and(|d| d.get("steps").is_some());
        // A JSON document is never a log, whatever its file's name (a configuration kept as .txt).
        let json = document.as_ref().is_some_and(serde_json::Value::is_object);
        let lower = origin.to_ascii_lowercase();
        let header = text
            .trim_start_matches('\u{feff}')
            .lines()
            .next()
            .unwrap_or("");
        if steps {
            Holds::Lesson
        } else if lower.ends_with(".urdf") || crate::robots::is_inline(text) {
            Holds::Robot
        } else if json {
            Holds::Configuration
        } else if lower.ends_with(".csv")
            || lower.ends_with(".txt")
            || header.starts_with("t,")
            || header.starts_with("timestamp ")
        {
            Holds::Log
        } else {
            Holds::Configuration
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_stem_keeps_the_letters_of_any_script() {
        assert_eq!(file_stem("设计 1"), "设计_1");
        assert_eq!(file_stem("diseño/2"), "diseño_2");
        assert_eq!(file_stem("../x y"), "___x_y");
        assert_eq!(file_stem(""), "fuzzyarm");
    }
    use std::io::Write as _;

    /// A zip of `entries` (path and contents), deflated.
    fn zipped(entries: &[(&str, &[u8])]) -> Vec<u8> {
        let mut writer = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
        let options = zip::write::SimpleFileOptions::default();
        for (path, contents) in entries {
            writer.start_file(*path, options).unwrap();
            writer.write_all(contents).unwrap();
        }
        writer.finish().unwrap().into_inner()
    }

    #[test]
    fn a_zip_gives_its_meshes_then_its_robot_and_a_broken_one_says_why() {
        let (texts, text_arrivals) = channel();
        let (meshes, mesh_arrivals) = channel();
        let senders = Senders {
            texts,
            meshes,
            logs: channel().0,
        };
        let zip = zipped(&[
            ("robot/robot.urdf", b"<robot name=\"r\"/>"),
            ("robot/meshes/base.STL", b"solid base"),
            ("robot/readme.txt", b"left"),
        ]);
        senders.bytes("robot.zip".into(), Ok(zip));
        let got: Vec<MeshArrival> = mesh_arrivals.try_iter().collect();
        assert_eq!(
            got,
            [("robot/meshes/base.STL".to_string(), b"solid base".to_vec())]
        );
        let texts: Vec<Arrival> = text_arrivals.try_iter().collect();
        assert_eq!(
            texts,
            [(
                "robot.zip/robot/robot.urdf".to_string(),
                Ok("<robot name=\"r\"/>".to_string())
            )]
        );
        senders.bytes("broken.zip".into(), Ok(b"PK not really".to_vec()));
        senders.bytes("empty.zip".into(), Ok(zipped(&[("a.txt", b"")])));
        let texts: Vec<Arrival> = text_arrivals.try_iter().collect();
        assert!(
            matches!(&texts[0], (name, Err(why)) if name == "broken.zip" && why.starts_with("not a readable zip"))
        );
        assert!(
            matches!(&texts[1], (name, Err(why)) if name == "empty.zip" && why.contains("no robot"))
        );
        // A mesh alone goes to the meshes; a text to the texts.
        senders.bytes("m.obj".into(), Ok(b"v 0 0 0".to_vec()));
        senders.bytes("c.json".into(), Ok(b"{}".to_vec()));
        assert_eq!(mesh_arrivals.try_iter().count(), 1);
        assert_eq!(
            text_arrivals.try_iter().next().map(|a| a.1),
            Some(Ok("{}".into()))
        );
    }
}
