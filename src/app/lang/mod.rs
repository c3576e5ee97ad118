//! The one catalogue of the app's user-facing words, in English, Spanish and Simplified
//! Chinese (Project Fluent: `assets/lang/<language>/<area>.ftl`). A view asks for a message by
//! its key with [`tr!`]; the language is the thread's (the UI's), chosen by `#lang=`, the
//! browser's languages, or the Display menu. The command line and the course protocol stay
//! English: they are interfaces, not words for a reader.
//!
//! A key missing in Spanish or Chinese falls back to English, and one missing everywhere shows
//! as the key itself; the checks in `src/app/lang/checks.rs` fail on either.

mod catalogue;
#[cfg(test)]
mod checks;
pub mod font;
mod language;
pub mod messages;
pub mod names;

use std::cell::{Cell, RefCell};

pub use catalogue::{AREAS, Area, Catalogue};
pub use language::{Lang, UnknownLang};

thread_local! {
    static CURRENT: Cell<Lang> = const { Cell::new(Lang::En) };
    static CATALOGUE: RefCell<Option<Catalogue>> = const { RefCell::new(None) };
}

/// The language this thread's words are in.
pub fn current() -> Lang {
    CURRENT.with(Cell::get)
}

/// Puts this thread's words in `lang` (the UI's thread; a test's own thread).
pub fn set(lang: Lang) {
    CURRENT.with(|current| current.set(lang));
}

/// The message `key` in the current language, with `args` (Fluent's variables: numbers choose
/// plurals; text is shown as given).
pub fn text_with(key: &str, args: &[(&str, fluent_bundle::FluentValue<'_>)]) -> String {
    let lang = current();
    CATALOGUE.with(|catalogue| {
        catalogue
            .borrow_mut()
            .get_or_insert_with(Catalogue::shipped)
            .format(lang, key, args)
    })
}

/// The message `key` in the current language.
pub fn text(key: &str) -> String {
    text_with(key, &[])
}

/// A message of the catalogue by its key: `tr!("controls-language")`, or with Fluent variables,
/// `tr!("lab-shape-missing", count = n, files = names)`.
macro_rules! tr {
    ($key:literal) => {
        $crate::app::lang::text($key)
    };
    ($key:literal, $($name:ident = $value:expr),+ $(,)?) => {
        $crate::app::lang::text_with(
            $key,
            &[$((stringify!($name), ::fluent_bundle::FluentValue::from($value))),+],
        )
    };
}
pub(crate) use tr;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tags_choose_the_shipped_languages() {
        assert_eq!(Lang::from_tag("es-MX"), Some(Lang::Es));
        assert_eq!(Lang::from_tag("ZH_cn"), Some(Lang::ZhCn));
        assert_eq!(Lang::from_tag("zh-Hans-SG"), Some(Lang::ZhCn));
        assert_eq!(Lang::from_tag("zh"), Some(Lang::ZhCn));
        assert_eq!(Lang::from_tag("zh-TW"), None);
        assert_eq!(Lang::from_tag("zh-Hant"), None);
        assert_eq!(Lang::from_tag("zh-Hans-TW"), Some(Lang::ZhCn));
        assert_eq!(Lang::from_tag("zh-Hant-CN"), None);
        assert_eq!(Lang::from_tag("fr-FR"), None);
        assert_eq!(Lang::from_tag(""), None);
        assert_eq!(Lang::preferred(["fr", "zh-TW", "es-AR", "en"]), Lang::Es);
        assert_eq!(Lang::preferred(["fr"]), Lang::En);
        for lang in Lang::ALL {
            assert_eq!(Lang::from_tag(lang.code()), Some(lang));
        }
    }

    #[test]
    fn a_thread_keeps_its_own_language() {
        set(Lang::Es);
        let other = std::thread::spawn(current).join().unwrap();
        assert_eq!((current(), other), (Lang::Es, Lang::En));
        set(Lang::En);
    }
}
