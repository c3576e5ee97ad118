//! `fuzzyarm law`: a control law in Rhai checked as a compiler would, and the templates.

use super::common::{print_listed, script_error_line};
use anyhow::{Context, Result, anyhow};
use fuzzyarm::control::templates::{TEMPLATES, template};
use fuzzyarm::script::{Entry, Script};
use std::path::PathBuf;

#[derive(clap::Subcommand)]
pub enum Action {
    /// Compile a law (`fn control(x)`): prints `ok`, or each error as `FILE:LINE:COLUMN: message`
    /// and exits 2.
    Check { file: PathBuf },
    /// Print a template's source (pd, computed_torque, sliding_mode, l2); without a name, list
    /// them.
    Template { name: Option<String> },
}

pub fn run(action: Action) -> Result<()> {
    match action {
        Action::Check { file } => {
            let source = std::fs::read_to_string(&file)
                .with_context(|| format!("cannot read {}", file.display()))?;
            match Script::compile(&source, Entry::Control) {
                Ok(_) => {
                    println!("ok");
                    Ok(())
                }
                Err(error) => {
                    // As a compiler prints it, with nothing before: editors jump to the place.
                    eprintln!("{}", script_error_line(&file, &error));
                    std::process::exit(2)
                }
            }
        }
        Action::Template { name: None } => {
            for template in TEMPLATES {
                print_listed(template.name, template.label);
            }
            Ok(())
        }
        Action::Template { name: Some(name) } => {
            let template = template(&name).ok_or_else(|| {
                let names: Vec<&str> = TEMPLATES.iter().map(|t| t.name).collect();
                anyhow!("no template '{name}'; use one of {}", names.join(", "))
            })?;
            print!("{}", template.source);
            Ok(())
        }
    }
}
