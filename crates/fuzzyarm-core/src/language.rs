//! Language tags (BCP 47, `es-MX`, `zh-Hans-SG`): whether two name the same language, as a
//! reader of it reads. The app chooses its words by it, a lesson its translation.

/// A tag's language and, for Chinese, whether it is Traditional: an explicit script wins
/// (`zh-Hans-TW` is Simplified); without one, Taiwan's, Hong Kong's and Macao's Chinese is
/// Traditional. Case and `_` for `-` aside.
fn language(tag: &str) -> (String, bool) {
    let tag = tag.trim().to_ascii_lowercase().replace('_', "-");
    let mut subtags = tag.split('-');
    let primary = subtags.next().unwrap_or_default().to_string();
    let rest: Vec<&str> = subtags.collect();
    let has = |names: &[&str]| rest.iter().any(|p| names.contains(p));
    let traditional = primary == "zh" && !has(&["hans"]) && has(&["hant", "tw", "hk", "mo"]);
    (primary, traditional)
}

/// Whether `a` and `b` name the same language: `es-MX` and `es`, `zh` and `zh-CN`, but not
/// `zh-TW` and `zh-CN`. An empty tag names none.
pub fn same_language(a: &str, b: &str) -> bool {
    let (a, b) = (language(a), language(b));
    !a.0.is_empty() && a == b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regions_and_scripts_tell_the_language() {
        assert!(same_language("es-MX", "es"));
        assert!(same_language("ZH_cn", "zh-CN"));
        assert!(same_language("zh-Hans-TW", "zh-CN"));
        assert!(same_language("zh-TW", "zh-Hant"));
        assert!(!same_language("zh-TW", "zh-CN"));
        assert!(!same_language("zh-Hant-CN", "zh"));
        assert!(!same_language("fr", "es"));
        assert!(!same_language("", ""));
    }
}
