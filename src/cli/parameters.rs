//! `fuzzyarm parameters`: the fields `tune` and `sweep` know a default range of (README's
//! table is this output).

use anyhow::Result;

pub fn run() -> Result<()> {
    print!("{}", fuzzyarm_tune::tunable_table());
    Ok(())
}
