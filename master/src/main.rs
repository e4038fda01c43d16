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
    /// Write the wind library's gust series as CSV (what the dryden_wind FMU outputs for the same settings).
    WindSeries {
        #[command(flatten)]
        wind: WindArgs,
        #[arg(long, default_value_t = 600.0)]
        seconds: f64,
        #[arg(long)]
        out: PathBuf,
    },
    /// Plot the ensemble Welch PSD of u, v, w against the analytic Dryden spectra (SVG) and print the band errors.
    WindPsd {
        #[command(flatten)]
        wind: WindArgs,
        /// Number of runs (seeds 0..runs) in the ensemble.
        #[arg(long, default_value_t = 32)]
        runs: u64,
        #[arg(long, default_value_t = 600.0)]
        seconds: f64,
        /// Output directory; the plot is DIR/wind_psd_<mode>.svg.
        #[arg(long)]
        out: PathBuf,
    },
}

#[derive(clap::Args)]
struct WindArgs {
    /// exact or matlab
    #[arg(long, default_value = "exact")]
    mode: String,
    /// W20, mean wind at 20 ft (m/s)
    #[arg(long, default_value_t = 5.0)]
    w20: f64,
    /// Convection speed V (m/s)
    #[arg(long, default_value_t = 10.0)]
    airspeed: f64,
    /// Altitude (m)
    #[arg(long, default_value_t = 20.0)]
    altitude: f64,
    /// Span b (m)
    #[arg(long, default_value_t = 0.72)]
    span: f64,
    /// Sample time T (s)
    #[arg(long, default_value_t = 0.01)]
    sample_time: f64,
    #[arg(long, default_value_t = 0)]
    seed: u64,
}

impl WindArgs {
    fn case(&self) -> Result<quadsim::wind_tools::WindCase, String> {
        let settings = wind::Settings {
            mode: quadsim::wind_tools::mode_from_name(&self.mode)?,
            w20: self.w20,
            span: self.span,
            sample_time: self.sample_time,
            seed: self.seed,
            ..wind::Settings::default()
        };
        Ok(quadsim::wind_tools::WindCase { settings, airspeed: self.airspeed, altitude: self.altitude })
    }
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
        Command::WindSeries { wind, seconds, out } => quadsim::wind_tools::write_series(&wind.case()?, seconds, &out),
        Command::WindPsd { wind, runs, seconds, out } => {
            std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
            let path = out.join(format!("wind_psd_{}.svg", wind.mode));
            let errors = quadsim::wind_tools::plot_psd(&wind.case()?, runs, seconds, &path)?;
            for (i, lo, db, tol) in errors {
                println!("{} band from {lo:.4} Hz: {db:+.3} dB (tolerance {tol} dB)", ["u", "v", "w"][i]);
            }
            println!("wrote {}", path.display());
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
