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

/// A lesson to package: its name, its title, where the app opens it, and its own file when it
/// is not shipped.
struct Packaged {
    name: String,
    lesson: Lesson,
    file: Option<(String, String)>,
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
        if !path.exists() {
            bail!(
                "--lesson {text}: no shipped lesson of that name ({}) and no such file",
                lesson::names().collect::<Vec<_>>().join(", ")
            );
        }
        let json = std::fs::read_to_string(path).with_context(|| format!("cannot read {text}"))?;
        let lesson = Lesson::from_json(&json).map_err(|error| {
            let problems: Vec<String> = error.errors().iter().map(ToString::to_string).collect();
            anyhow!("--lesson {text}: {}", problems.join("; "))
        })?;
        let name = lesson::name_of(text);
        Ok(Self {
            file: Some((format!("lessons/{name}.json"), json)),
            name,
            lesson,
        })
    }

    /// The app's link to the lesson's first step, relative to the package's root.
    fn fragment(&self) -> String {
        match &self.file {
            None => format!("index.html#lesson={}&step=1", self.name),
            Some((path, _)) => format!("index.html#lesson-url={path}&step=1"),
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
    let mut files = web_files(&args.web)?;
    let launcher = launcher(&packaged);
    files.push(("launcher.html".into(), launcher.into_bytes()));
    if let Some((path, json)) = &packaged.file {
        files.push((path.clone(), json.clone().into_bytes()));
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
    if web != Path::new("dist") {
        bail!(
            "--web {}: no index.html there; build the page with `trunk build --release`",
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

/// Every file of the web build, by its path in the package ('/'-separated).
fn web_files(web: &Path) -> Result<Vec<(String, Vec<u8>)>> {
    let mut files = Vec::new();
    let mut folders = vec![web.to_path_buf()];
    while let Some(folder) = folders.pop() {
        let entries = std::fs::read_dir(&folder)
            .with_context(|| format!("cannot read {}", folder.display()))?;
        for entry in entries {
            let path = entry?.path();
            if path.is_dir() {
                folders.push(path);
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
        "title": packaged.lesson.title,
        "fragment": packaged.fragment(),
        "goals": packaged.goal_steps(),
    });
    let script_safe = lesson.to_string().replace('<', "\\u003c");
    LAUNCHER.replace("/*LESSON*/null", &script_safe)
}

fn xml_escaped(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// SCORM 1.2's manifest: one organisation, one item, one SCO listing every file.
fn manifest(packaged: &Packaged, files: &[(String, Vec<u8>)]) -> String {
    let title = xml_escaped(&packaged.lesson.title);
    let identifier: String = packaged
        .name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
        .collect();
    let listed: String = files
        .iter()
        .map(|(path, _)| format!("      <file href=\"{}\"/>\n", xml_escaped(path)))
        .collect();
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="fuzzyarm-{identifier}" version="1.0"
  xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.imsglobal.org/xsd/imsmd_rootv1p2p1 imsmd_rootv1p2p1.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="fuzzyarm-organization">
    <organization identifier="fuzzyarm-organization">
      <title>{title}</title>
      <item identifier="item-{identifier}" identifierref="sco-{identifier}" isvisible="true">
        <title>{title}</title>
        <adlcp:masteryscore>100</adlcp:masteryscore>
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
    let file =
        std::fs::File::create(out).with_context(|| format!("cannot write {}", out.display()))?;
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
        .with_context(|| format!("cannot finish {}", out.display()))?;
    Ok(())
}
