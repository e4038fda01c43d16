//! `quadsim`: pack the FMUs, write their modelDescriptions and variable tables.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use quadsim::{catalog, pack};

#[derive(Parser)]
#[command(name = "quadsim", version, about = "Quadrotor FMU bundle: co-simulation master and packer")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Zip the built FMU libraries into DIR/<modelIdentifier>.fmu (run `cargo build --release` first).
    Pack {
        /// Output directory for the .fmu files.
        #[arg(long)]
        out: PathBuf,
        /// Directory holding lib<modelIdentifier>.so (default: the directory of this executable).
        #[arg(long)]
        lib_dir: Option<PathBuf>,
    },
    /// Write every FMU's modelDescription.xml into DIR (the committed copies live in modelDescriptions/).
    ModelDescriptions {
        #[arg(long, default_value = "modelDescriptions")]
        out: PathBuf,
    },
    /// Print the Markdown tables of every FMU's variables (docs/VARIABLES.md).
    Variables,
}

fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Command::Pack { out, lib_dir } => {
            let lib_dir = match lib_dir {
                Some(d) => d,
                None => std::env::current_exe()
                    .map_err(|e| format!("cannot locate the quadsim executable: {e}"))?
                    .parent()
                    .map(PathBuf::from)
                    .ok_or("the quadsim executable has no parent directory")?,
            };
            for entry in catalog::all() {
                let path = pack::pack_one(&entry, &lib_dir, &out)?;
                println!("packed {}", path.display());
            }
            Ok(())
        }
        Command::ModelDescriptions { out } => {
            std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
            for entry in catalog::all() {
                let path = out.join(format!("{}.xml", entry.identifier));
                std::fs::write(&path, (entry.model_description)()).map_err(|e| format!("{}: {e}", path.display()))?;
                println!("wrote {}", path.display());
            }
            Ok(())
        }
        Command::Variables => {
            print!("{}", catalog::variables_markdown());
            Ok(())
        }
    }
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("quadsim: error: {e}");
            ExitCode::FAILURE
        }
    }
}
