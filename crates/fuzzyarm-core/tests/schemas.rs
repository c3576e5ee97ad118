//! The shipped JSON Schemas are the ones the code writes.

use fuzzyarm_core::config::Config;
use fuzzyarm_core::lesson;

#[test]
fn shipped_schemas_are_up_to_date() {
    for (shipped, written, command) in [
        (
            include_str!("../../../assets/config.schema.json"),
            Config::json_schema(),
            "fuzzyarm schema > assets/config.schema.json",
        ),
        (
            include_str!("../../../assets/lesson.schema.json"),
            lesson::json_schema(),
            "fuzzyarm lesson schema > assets/lesson.schema.json",
        ),
    ] {
        assert_eq!(shipped, written, "regenerate with `{command}`");
    }
}
