//! `fuzzyarm schema`: the configuration's JSON Schema (assets/config.schema.json).

use anyhow::Result;
use fuzzyarm::config::Config;

pub fn run() -> Result<()> {
    print!("{}", Config::json_schema());
    Ok(())
}
