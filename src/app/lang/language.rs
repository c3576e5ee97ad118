//! The languages the app ships, by their BCP 47 tags, and how a tag chooses one.

/// A language the app ships complete.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, Default, serde::Serialize, serde::Deserialize,
)]
pub enum Lang {
    #[default]
    #[serde(rename = "en")]
    En,
    #[serde(rename = "es")]
    Es,
    #[serde(rename = "zh-CN")]
    ZhCn,
}

impl Lang {
    pub const ALL: [Lang; 3] = [Lang::En, Lang::Es, Lang::ZhCn];

    /// The BCP 47 tag: the folder of its catalogue, `#lang=` and the page's `lang` attribute.
    pub fn code(self) -> &'static str {
        match self {
            Lang::En => "en",
            Lang::Es => "es",
            Lang::ZhCn => "zh-CN",
        }
    }

    /// Its own name for itself, as a language menu lists it.
    pub fn endonym(self) -> &'static str {
        match self {
            Lang::En => "English",
            Lang::Es => "Español",
            Lang::ZhCn => "简体中文",
        }
    }

    /// The language a tag asks for (`es-MX`, `zh`, `zh-Hans-CN`, case aside), if shipped.
    /// Traditional Chinese (`zh-TW`, `zh-Hant`) is not Simplified: none.
    pub fn from_tag(tag: &str) -> Option<Lang> {
        Lang::ALL
            .into_iter()
            .find(|lang| crate::language::same_language(tag, lang.code()))
    }

    /// The first shipped language of a list of preferred tags (the browser's), else English.
    pub fn preferred<'a>(tags: impl IntoIterator<Item = &'a str>) -> Lang {
        tags.into_iter()
            .find_map(Lang::from_tag)
            .unwrap_or_default()
    }

    /// Whether its script needs a font egui does not ship ([`font`]).
    pub fn needs_cjk_font(self) -> bool {
        self == Lang::ZhCn
    }
}

/// `#lang=` named a language the app does not ship.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("#lang={0}: the languages are en, es and zh-CN; the page stays in {1}")]
pub struct UnknownLang(pub String, pub &'static str);
