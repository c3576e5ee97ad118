//! `fuzzyarm validate FILE`: every problem of a configuration file with its field path.

use super::common::read_config;
use anyhow::Result;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    file: PathBuf,
}

pub fn run(args: &Args) -> Result<()> {
    let config = read_config(&args.file)?;
    println!(
        "{}: valid ({} joints, controllers: {})",
        args.file.display(),
        config.dof(),
        config.controller_names()
    );
    Ok(())
}
