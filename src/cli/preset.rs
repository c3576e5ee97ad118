//! `fuzzyarm preset list | show NAME`.

use anyhow::Result;
use clap::Subcommand;
use fuzzyarm::presets;

#[derive(Subcommand)]
pub enum Action {
    List,
    Show { name: String },
}

pub fn run(action: Action) -> Result<()> {
    match action {
        Action::List => {
            for name in presets::names() {
                let config = presets::load(name)?;
                println!("{name:16} {}", config.description);
            }
        }
        Action::Show { name } => print!("{}", presets::load(&name)?.to_json()),
    }
    Ok(())
}
