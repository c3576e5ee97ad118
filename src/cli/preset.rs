//! `fuzzyarm preset list | show NAME | urdf FILE`.

use super::common::{UrdfSource, print_listed};
use anyhow::Result;
use clap::Subcommand;
use fuzzyarm::presets;

#[derive(Subcommand)]
pub enum Action {
    List,
    Show {
        name: String,
    },
    /// Print a new configuration for a URDF arm, with defaults argued from it.
    Urdf(UrdfSource),
}

pub fn run(action: Action) -> Result<()> {
    match action {
        Action::List => {
            for name in presets::names() {
                print_listed(name, &presets::load(name)?.description);
            }
        }
        Action::Show { name } => print!("{}", presets::load(&name)?.to_json()),
        Action::Urdf(source) => match source.load()? {
            Some(config) => print!("{}", config.to_json()),
            None => anyhow::bail!("give --urdf FILE"),
        },
    }
    Ok(())
}
