//! `fuzzyarm scorm`: a lesson as a SCORM 1.2 package, one SCO: `imsmanifest.xml` at the zip's
//! root, the built page, and a launcher (`assets/scorm/launcher.html`) that finds the LMS's API,
//! marks the lesson incomplete, and records the score and `passed` as the app reports each goal
//! met to it (docs/course.md).

use anyhow::{Context, Result, anyhow, bail};
use fuzzyarm::lesson::{self, Lesson};
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct Args {
    /// A shipped lesson's name (`fuzzyarm lesson list`), or a lesson's JSON file, which the
    /// package carries.
    #[arg(long)]
    lesson: String,
    /// The zip to write.
    #[arg(long)]
    out: PathBuf,
    /// The web build to package; the default `dist` is built with Trunk if it is not there.
    #[arg(long, default_value = "dist")]
    web: PathBuf,
}

const LAUNCHER: &str = include_str!("../../assets/scorm/launcher.html");

/// Where a teacher's lesson travels in the package: a path of the package's own, which no web
/// build has (`lessons/` holds the shipped ones).
const OWN_LESSON: &str = "scorm/lesson.json";

/// A lesson to package: its name (the app's, in its messages), its title, and its own file when
/// it is not shipped.
struct Packaged {
    name: String,
    lesson: Lesson,
    file: Option<String>,
}

impl Packaged {
    fn read(text: &str) -> Result<Self> {
        if let Ok(lesson) = lesson::load(text) {
            return Ok(Self {
                name: text.to_string(),
                lesson,
                file: None,
            });
        }
        let path = Path::new(text);
        if !path.is_file() {
            bail!(
                "--lesson {text}: no shipped lesson of that name ({}) and no such file",
                lesson::names().collect::<Vec<_>>().join(", ")
            );
        }
        let json = std::fs::read_to_string(path)
            .with_context(|| format!("--lesson {text}: cannot read it"))?;
        let lesson = Lesson::from_json(&json).map_err(|error| {
            let problems: Vec<String> = error.errors().iter().map(ToString::to_string).collect();
            anyhow!("--lesson {text}: {}", problems.join("; "))
        })?;
        Ok(Self {
            file: Some(json),
            name: lesson::name_of(OWN_LESSON),
            lesson,
        })
    }

    /// The app's link to the lesson's first step, relative to the package's root.
    fn fragment(&self) -> String {
        match &self.file {
            None => format!("index.html#lesson={}&step=1", self.name),
            Some(_) => format!("index.html#lesson-url={OWN_LESSON}&step=1"),
        }
    }

    /// The steps (from 1) that have a goal.
    fn goal_steps(&self) -> Vec<usize> {
        let steps = self.lesson.steps.iter().enumerate();
        steps
            .filter(|(_, step)| step.goal.is_some())
            .map(|(k, _)| k + 1)
            .collect()
    }
}

pub fn run(args: &Args) -> Result<()> {
    let packaged = Packaged::read(&args.lesson)?;
    if packaged.goal_steps().is_empty() {
        bail!(
            "--lesson {}: no step has a goal, so the package could never pass",
            args.lesson
        );
    }
    ensure_web_build(&args.web)?;
    let mut files = web_files(&args.web, &args.out)?;
    let launcher = launcher(&packaged);
    files.push(("launcher.html".into(), launcher.into_bytes()));
    if let Some(json) = &packaged.file {
        files.push((OWN_LESSON.into(), json.clone().into_bytes()));
    }
    files.sort_by(|a, b| a.0.cmp(&b.0));
    let manifest = manifest(&packaged, &files);
    write_zip(&args.out, &manifest, &files)?;
    let bytes: usize = files.iter().map(|(_, data)| data.len()).sum();
    println!(
        "wrote {}: a SCORM 1.2 package of '{}' ({} files, {:.1} MB); upload it to an LMS as a \
         SCORM package",
        args.out.display(),
        packaged.lesson.title,
        files.len() + 1,
        bytes as f64 / 1e6
    );
    Ok(())
}

/// The web build at `web`; the default `dist` is built when it is missing.
fn ensure_web_build(web: &Path) -> Result<()> {
    if web.join("index.html").is_file() {
        return Ok(());
    }
    // Trunk builds dist/ from a checkout's root only.
    let default = web.strip_prefix(".").unwrap_or(web) == Path::new("dist");
    if !default || !Path::new("Trunk.toml").is_file() {
        bail!(
            "--web {}: no index.html there; build the page (`trunk build --release` in a \
             checkout) and give its folder",
            web.display()
        );
    }
    println!("no web build in dist/: building it with `trunk build --release`");
    let status = std::process::Command::new("trunk")
        .args(["build", "--release"])
        .status()
        .context("trunk did not start: `bash scripts/ensure-tools.sh web` installs it")?;
    if !status.success() || !web.join("index.html").is_file() {
        bail!("trunk build --release failed ({status}): dist/ has no index.html");
    }
    Ok(())
}

/// Every file of the web build, by its path in the package ('/'-separated); not `out` (a zip
/// written into the build), and no link is followed into a folder.
fn web_files(web: &Path, out: &Path) -> Result<Vec<(String, Vec<u8>)>> {
    let out = out.canonicalize().ok();
    let mut files = Vec::new();
    let mut folders = vec![web.to_path_buf()];
    while let Some(folder) = folders.pop() {
        let entries = std::fs::read_dir(&folder)
            .with_context(|| format!("cannot read {}", folder.display()))?;
        for entry in entries {
            let entry = entry?;
            let path = entry.path();
            if entry.file_type()?.is_dir() {
                folders.push(path);
                continue;
            }
            if !path.is_file() || path.canonicalize().ok() == out {
                continue;
            }
            let relative = path.strip_prefix(web)?;
            let name = relative
                .components()
                .map(|part| part.as_os_str().to_string_lossy())
                .collect::<Vec<_>>()
                .join("/");
            // The package's own files come from here, not from a build that has them.
            if ["imsmanifest.xml", "launcher.html"].contains(&name.as_str()) {
                continue;
            }
            let data =
                std::fs::read(&path).with_context(|| format!("cannot read {}", path.display()))?;
            files.push((name, data));
        }
    }
    Ok(files)
}

/// The launcher with the lesson's link, title and goal steps, as a script's JSON (`<` escaped,
/// so no text closes the script).
fn launcher(packaged: &Packaged) -> String {
    let lesson = serde_json::json!({
        "name": packaged.name,
        "title": packaged.lesson.title,
        "fragment": packaged.fragment(),
        "goals": packaged.goal_steps(),
    });
    let script_safe = lesson.to_string().replace('<', "\\u003c");
    LAUNCHER.replace("/*LESSON*/null", &script_safe)
}

/// A path as a URI reference: bytes outside the unreserved set and `/` percent-encoded.
fn href(path: &str) -> String {
    path.bytes()
        .map(|b| match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'.' | b'_' | b'~' | b'/' => {
                char::from(b).to_string()
            }
            _ => format!("%{b:02X}"),
        })
        .collect()
}

fn xml_escaped(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// SCORM 1.2's manifest: one organisation, one item, one SCO listing every file. No mastery
/// score: with one, an LMS turns a partial score into `failed` when the learner leaves, where the
/// launcher means `incomplete` (it sets `passed` itself). No schema locations: the package does
/// not ship the XSD files they would name.
fn manifest(packaged: &Packaged, files: &[(String, Vec<u8>)]) -> String {
    let title = xml_escaped(&packaged.lesson.title);
    let identifier: String = packaged
        .name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
        .collect();
    let listed: String = files
        .iter()
        .map(|(path, _)| format!("      <file href=\"{}\"/>\n", xml_escaped(&href(path))))
        .collect();
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="fuzzyarm-{identifier}" version="1.0"
  xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="fuzzyarm-organization">
    <organization identifier="fuzzyarm-organization">
      <title>{title}</title>
      <item identifier="item-{identifier}" identifierref="sco-{identifier}" isvisible="true">
        <title>{title}</title>
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="sco-{identifier}" type="webcontent" adlcp:scormtype="sco" href="launcher.html">
{listed}    </resource>
  </resources>
</manifest>
"#
    )
}

/// The zip: the manifest first, then the files in order, deflated, with the format's earliest
/// time on every entry, so a package of the same build is the same bytes.
fn write_zip(out: &Path, manifest: &str, files: &[(String, Vec<u8>)]) -> Result<()> {
    if let Some(folder) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(folder)
            .with_context(|| format!("cannot create {}", folder.display()))?;
    }
    // Written beside it, then moved: a failure leaves no half a package at `out`.
    let partial = out.with_extension("zip.partial");
    let file = std::fs::File::create(&partial)
        .with_context(|| format!("--out {}: cannot write it", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    let entries = std::iter::once(("imsmanifest.xml", manifest.as_bytes())).chain(
        files
            .iter()
            .map(|(path, data)| (path.as_str(), data.as_slice())),
    );
    for (path, data) in entries {
        zip.start_file(path, options)?;
        zip.write_all(data)?;
    }
    zip.finish()
        .with_context(|| format!("--out {}: cannot finish it", out.display()))?;
    std::fs::rename(&partial, out)
        .with_context(|| format!("--out {}: cannot write it", out.display()))?;
    Ok(())
}
