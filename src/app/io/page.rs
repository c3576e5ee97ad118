//! The web page around the app: the URL fragment (`#config=...&designs=...`, `#preset=`, `#embed=`,
//! `#lesson=NAME&step=K`, `#lesson-url=URL`, `#lms-origin=ORIGIN`), links to the page, and the state published on the canvas for tests
//! (eframe exposes no accessibility tree on the web). Natively there is no page: the fragment
//! reads as empty and publishing does nothing.

use crate::app::error::LessonOpenError;
use crate::config::Config;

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
    // Natively, what a link's fragment would say, from FUZZYARM_LINK (`#preset=ur5`): the
    // same start-up as a page's, without decoding (a shell quotes what it needs).
    #[cfg(not(target_arch = "wasm32"))]
    {
        let link = std::env::var("FUZZYARM_LINK").ok()?;
        link.strip_prefix('#')
            .unwrap_or(&link)
            .split('&')
            .find_map(|field| field.strip_prefix(name)?.strip_prefix('='))
            .map(str::to_string)
    }
}

/// What the page's link asks for.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Fragment {
    /// `#config=<json>`.
    pub config: Option<String>,
    /// `&designs=<json>`, which only a link made by "Copy link with designs" holds.
    pub designs: Option<String>,
    /// `#embed=arm,error`.
    pub embed: Option<String>,
    /// `#lesson=NAME`.
    pub lesson: Option<String>,
    /// `#lesson-url=URL`: a lesson's file, relative to the page or absolute.
    pub lesson_url: Option<String>,
    /// `#preset=NAME`: a shipped preset (`#config=` wins over it).
    pub preset: Option<String>,
    /// `&step=K`, K counting from 1.
    pub step: Option<String>,
    /// `#lms-origin=ORIGIN`: the course page's origin, which the page reports to.
    pub lms_origin: Option<String>,
    /// `#lang=es`: the language of the app's words.
    pub lang: Option<String>,
}

impl Fragment {
    /// The page's fragment (empty natively).
    pub fn read() -> Self {
        Self {
            config: fragment_field("config"),
            designs: fragment_field("designs"),
            embed: fragment_field("embed"),
            lesson: fragment_field("lesson"),
            lesson_url: fragment_field("lesson-url"),
            preset: fragment_field("preset"),
            step: fragment_field("step"),
            lms_origin: fragment_field("lms-origin"),
            lang: fragment_field("lang"),
        }
    }

    /// The step as an index from 0 (none: the first).
    pub fn step_index(&self) -> Result<usize, LessonOpenError> {
        parse_step(self.step.as_deref())
    }
}

fn parse_step(text: Option<&str>) -> Result<usize, LessonOpenError> {
    let Some(text) = text else { return Ok(0) };
    match text.trim().parse::<usize>() {
        Ok(step) if step >= 1 => Ok(step - 1),
        _ => Err(LessonOpenError::BadStep(text.to_string())),
    }
}

/// Writes `text` under `key` in the page's local storage at once, where eframe's storage
/// reads it on the next visit (eframe itself saves only every 30 s in the page, so a setting
/// changed just before a reload would be lost). Natively eframe saves on exit: nothing here.
pub fn keep(key: &str, text: &str) {
    #[cfg(target_arch = "wasm32")]
    {
        let storage = web_sys::window().and_then(|w| w.local_storage().ok().flatten());
        match storage.map(|storage| storage.set_item(key, text)) {
            Some(Ok(())) => {}
            Some(Err(error)) => log::warn!("could not keep {key}: {error:?}"),
            None => log::warn!("could not keep {key}: the page has no local storage"),
        }
    }
    #[cfg(not(target_arch = "wasm32"))]
    let _ = (key, text);
}

/// The languages the browser prefers, first first (natively, the locale's variables).
pub fn preferred_languages() -> Vec<String> {
    #[cfg(target_arch = "wasm32")]
    {
        let Some(navigator) = web_sys::window().map(|w| w.navigator()) else {
            return Vec::new();
        };
        let listed: Vec<String> = navigator
            .languages()
            .iter()
            .filter_map(|tag| tag.as_string())
            .collect();
        if listed.is_empty() {
            navigator.language().into_iter().collect()
        } else {
            listed
        }
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        // POSIX's order: LC_ALL, then LC_MESSAGES, then LANG; `es_ES.UTF-8` is `es_ES`.
        ["LC_ALL", "LC_MESSAGES", "LANG"]
            .iter()
            .filter_map(|name| std::env::var(name).ok())
            .filter(|value| !value.is_empty())
            .map(|value| {
                value
                    .split(['.', '@'])
                    .next()
                    .unwrap_or_default()
                    .to_string()
            })
            .collect()
    }
}

/// A link to this page with the configuration and the pinned designs (`designs`, as stored)
/// in its fragment (web); natively, the same fragment alone, for a page to be opened with.
pub fn link_with_designs(config: &Config, designs: &str) -> String {
    let config = serde_json::to_string(config).unwrap_or_default();
    let fragment = format!(
        "#config={}&designs={}",
        uri_component(&config),
        uri_component(designs)
    );
    format!("{}{fragment}", page_address())
}

/// A link to the whole app (no `#embed=`) on `config`; None natively, where there is no page
/// to link to.
pub fn full_app_link(config: &Config) -> Option<String> {
    let config = serde_json::to_string(config).ok()?;
    cfg!(target_arch = "wasm32")
        .then(|| format!("{}#config={}", page_address(), uri_component(&config)))
}

/// The page's address without its fragment (empty natively).
pub fn page_address() -> String {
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
pub fn uri_component(text: &str) -> String {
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

/// Keeps the page's fragment and status up to date, at most 10 times a second.
#[derive(Default)]
pub struct Publisher {
    /// The view fields and configuration last written to the fragment.
    #[cfg(target_arch = "wasm32")]
    fragment: String,
    #[cfg(target_arch = "wasm32")]
    at: f64,
}

impl Publisher {
    /// Writes `#{fields}config=...` into the address bar when it changed (so a reload
    /// reopens the page as it is), and `status()` and the time on the canvas
    /// (`data-status`, `data-sim-time`) and in the title.
    #[cfg(target_arch = "wasm32")]
    pub fn publish(
        &mut self,
        fields: &str,
        config: &Config,
        time: f64,
        status: impl FnOnce() -> String,
    ) {
        let now = js_sys::Date::now() / 1000.0;
        if now - self.at < 0.1 {
            return;
        }
        self.at = now;
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            return;
        };
        let compact = serde_json::to_string(config).unwrap_or_default();
        let published = format!("{fields}{compact}");
        if published != self.fragment {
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
            self.fragment = published;
        }
        let status = status();
        if let Some(canvas) = document.get_element_by_id("the_canvas_id") {
            let time_text = format!("{time:.4}");
            for (name, value) in [
                ("data-sim-time", time_text.as_str()),
                ("data-status", &status),
            ] {
                if let Err(error) = canvas.set_attribute(name, value) {
                    log::warn!("could not publish {name}: {error:?}");
                }
            }
        }
        document.set_title(&format!("fuzzyarm — t = {time:.1} s"));
    }

    /// Natively there is no page to publish to.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn publish(&mut self, _: &str, _: &Config, _: f64, _: impl FnOnce() -> String) {}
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

    /// decodeURIComponent for the test.
    fn decode(text: &str) -> String {
        let bytes = text.as_bytes();
        let mut out = Vec::new();
        let mut i = 0;
        while i < bytes.len() {
            if bytes[i] == b'%' {
                out.push(u8::from_str_radix(&text[i + 1..i + 3], 16).unwrap());
                i += 3;
            } else {
                out.push(bytes[i]);
                i += 1;
            }
        }
        String::from_utf8(out).unwrap()
    }

    #[test]
    fn a_link_with_designs_carries_the_configuration_and_every_design() {
        use crate::app::lab::designs::Designs;
        let config = crate::presets::load("paper-friction").unwrap();
        let changed = config.with_override("control.c=35").unwrap();
        let mut designs = Designs::default();
        designs.pin("a & b".into(), changed.clone()).unwrap();
        let link = link_with_designs(&config, &designs.to_storage());
        let fields: Vec<&str> = link.strip_prefix('#').unwrap().split('&').collect();
        assert_eq!(fields.len(), 2, "{link}");
        let read = Config::from_json(&decode(fields[0].strip_prefix("config=").unwrap()));
        assert_eq!(read.unwrap(), config);
        let (designs, dropped) =
            Designs::from_storage(&decode(fields[1].strip_prefix("designs=").unwrap()));
        assert!(dropped.is_empty());
        assert_eq!(designs.list[0].name, "a & b");
        assert_eq!(designs.list[0].session.config(), &changed);
    }
}
