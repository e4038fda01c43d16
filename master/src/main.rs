//! `quadsim`: pack the FMUs, write their modelDescriptions and variable tables.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use std::io::IsTerminal;

use quadsim::scenario::{self, Order, Scenario, Value};
use quadsim::{catalog, logging, metrics, pack, plots, sim};

#[derive(Parser)]
#[command(name = "quadsim", version, about = "Quadrotor FMU bundle: co-simulation master and packer")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scenario (a built-in name or a TOML file; default: the built-in `default`).
    Run {
        #[arg(default_value = "default")]
        scenario: String,
        #[command(flatten)]
        run: RunArgs,
        /// Output folder for results.csv, metrics.json and the plots (default: results/<scenario name>).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Do not draw plots.
        #[arg(long)]
        no_plots: bool,
        /// Put this controller (`<name>.fmu`, e.g. smc) in the instance `ctrl`.
        #[arg(long)]
        controller: Option<String>,
    },
    /// List the built-in scenarios.
    Scenarios,
    /// Run a scenario over seeds and/or controllers in parallel threads; writes one metrics table (CSV).
    Sweep {
        scenario: String,
        #[command(flatten)]
        run: RunArgs,
        /// Seeds: a range `0..50` (end excluded) or a list `1,2,7`.
        #[arg(long, default_value = "0..1")]
        seeds: String,
        /// Controllers to swap into the controller instance, e.g. `pid,ibc` (their `<name>.fmu` in the FMU folder).
        #[arg(long, value_delimiter = ',')]
        controllers: Vec<String>,
        /// The instance whose FMU the controllers replace.
        #[arg(long, default_value = "ctrl")]
        controller_instance: String,
        /// Parallel runs (default: the number of cores).
        #[arg(long)]
        jobs: Option<usize>,
        /// The table to write.
        #[arg(long, default_value = "results/sweep.csv")]
        out: PathBuf,
    },
    /// Run the thesis' experiments with the controllers and write DIR/RESULTS.md with plots (docs/results is the committed copy).
    Report {
        #[arg(long)]
        fmu_dir: Option<PathBuf>,
        /// Writes OUT/RESULTS.md and the runs' folders in OUT/results/.
        #[arg(long, default_value = "docs")]
        out: PathBuf,
        /// Monte-Carlo seeds of ch4-wind and ch4-mismatch: `0..50` or `1,2,7`; `none` skips them.
        #[arg(long, default_value = "0..50")]
        seeds: String,
        /// Threads of the Monte-Carlo sweeps (default: all cores).
        #[arg(long)]
        jobs: Option<usize>,
    },
    /// Benchmark NMPC and PSMC: per-step solve time, iterations, tracking, both modes; with --python, against CasADi + IPOPT.
    BenchMpc {
        #[arg(long)]
        fmu_dir: Option<PathBuf>,
        /// A Python with casadi (tools/requirements-reference.txt): also run the IPOPT reference.
        #[arg(long)]
        python: Option<PathBuf>,
        /// Length of the IPOPT comparison run (s).
        #[arg(long, default_value_t = 10.0)]
        seconds: f64,
    },
    /// Benchmark the master: per-step overhead on the `bench` scenario, and the ratio to an fmpy loop.
    Bench {
        #[arg(long)]
        fmu_dir: Option<PathBuf>,
        /// Runs of each loop; the best counts.
        #[arg(long, default_value_t = 5)]
        repeat: usize,
        /// A Python with fmpy installed: also time the same loop driven by fmpy's FMU2Slave.
        #[arg(long)]
        python: Option<PathBuf>,
    },
    /// Check an FMU: our structural checks, then fmpy's validate_fmu if fmpy is installed.
    Validate { fmu: Vec<PathBuf> },
    /// Print an FMU's model information and variables (causality, type, unit, start).
    Info { fmu: PathBuf },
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

#[derive(clap::Args, Clone)]
struct RunArgs {
    /// Folder of the .fmu files (default: the scenario's `fmu_dir`, or `fmus` for built-ins).
    #[arg(long)]
    fmu_dir: Option<PathBuf>,
    /// Jacobi stepping (every FMU steps on the previous outputs) instead of Gauss-Seidel.
    #[arg(long)]
    jacobi: bool,
    /// Seed of the scenario's random signals (overrides the scenario's `seed`).
    #[arg(long)]
    seed: Option<u64>,
    /// Set a parameter: --set instance.variable=value (repeatable).
    #[arg(long = "set", value_name = "INSTANCE.VAR=VALUE")]
    set: Vec<String>,
    /// No progress bar and no FMU warnings.
    #[arg(long, short)]
    quiet: bool,
}

impl RunArgs {
    fn options(&self) -> Result<sim::RunOptions, String> {
        let mut set = Vec::new();
        for s in &self.set {
            let (k, v) = s.split_once('=').ok_or_else(|| format!("--set {s}: expected instance.variable=value"))?;
            let v = v.trim();
            let value = if v == "true" || v == "false" {
                Value::Bool(v == "true")
            } else if let Ok(i) = v.parse::<i64>() {
                Value::Int(i)
            } else {
                Value::Float(v.parse::<f64>().map_err(|_| format!("--set {s}: '{v}' is not a number or boolean"))?)
            };
            set.push((k.trim().to_string(), value));
        }
        Ok(sim::RunOptions {
            fmu_dir: self.fmu_dir.clone(),
            order: self.jacobi.then_some(Order::Jacobi),
            seed: self.seed,
            set,
            progress: !self.quiet && std::io::stderr().is_terminal(),
            ..Default::default()
        })
    }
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
        Command::Run { scenario, run, out, no_plots, controller } => {
            logging::init(run.quiet);
            let mut scn = Scenario::load(&scenario)?;
            if let Some(c) = &controller {
                scn = scn.with_controller("ctrl", c)?;
            }
            let out = out.unwrap_or_else(|| PathBuf::from("results").join(&scn.name));
            let mut opts = run.options()?;
            opts.out = Some(out.clone());
            let outcome = sim::run(&scn, &opts)?;
            let m = metrics::compute(&outcome, &scn.metrics);
            let json = serde_json::to_string_pretty(&m).map_err(|e| e.to_string())?;
            std::fs::write(out.join("metrics.json"), json + "\n").map_err(|e| format!("{}: {e}", out.display()))?;
            print!("{}", m.summary());
            for w in &outcome.warnings {
                eprintln!("quadsim: warning: {w}");
            }
            if !no_plots {
                for p in plots::run_plots(&outcome, &scn.metrics, &out)? {
                    println!("  plot {}", p.display());
                }
            }
            println!("wrote {} and {}", out.join("results.csv").display(), out.join("metrics.json").display());
            Ok(())
        }
        Command::Sweep { scenario, run, seeds, controllers, controller_instance, jobs, out } => {
            logging::init(true);
            let scn = Scenario::load(&scenario)?;
            let seeds = quadsim::sweep::parse_seeds(&seeds)?;
            let jobs = jobs.unwrap_or_else(|| std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1));
            let t0 = std::time::Instant::now();
            let runs = quadsim::sweep::sweep(&scn, &run.options()?, &seeds, &controllers, &controller_instance, jobs)?;
            quadsim::sweep::write_table(&out, &scn.name, &runs)?;
            let failed = runs.iter().filter(|r| r.result.is_err()).count();
            println!("{} runs ({failed} failed) in {:.2} s on {jobs} threads; wrote {}", runs.len(), t0.elapsed().as_secs_f64(), out.display());
            for r in runs.iter().filter(|r| r.result.is_err()) {
                if let Err(e) = &r.result {
                    eprintln!("  seed {} {}: {e}", r.seed, r.controller.clone().unwrap_or_default());
                }
            }
            Ok(())
        }
        Command::Report { fmu_dir, out, seeds, jobs } => {
            logging::init(true);
            let t0 = std::time::Instant::now();
            let seeds = if seeds == "none" { Vec::new() } else { quadsim::sweep::parse_seeds(&seeds)? };
            let jobs = jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
            let path = quadsim::report::report(fmu_dir.as_deref(), &out, &seeds, jobs)?;
            println!("wrote {} in {:.1} s", path.display(), t0.elapsed().as_secs_f64());
            Ok(())
        }
        Command::BenchMpc { fmu_dir, python, seconds } => {
            logging::init(true);
            print!("{}", quadsim::bench_mpc::bench_mpc(fmu_dir.as_deref(), python.as_deref(), seconds)?);
            Ok(())
        }
        Command::Bench { fmu_dir, repeat, python } => {
            logging::init(true);
            let report = quadsim::bench::bench(fmu_dir.as_deref(), repeat, python.as_deref())?;
            print!("{}", report.text());
            Ok(())
        }
        Command::Scenarios => {
            for (name, _) in scenario::BUILTIN {
                let s = Scenario::load(name)?;
                println!("{name:<16} {:>6.1} s  {}", s.stop - s.start, s.description);
            }
            Ok(())
        }
        Command::Validate { fmu } => {
            let mut bad = 0;
            for f in &fmu {
                let mut problems = quadsim::inspect::structural_problems(f);
                let fmpy = quadsim::inspect::fmpy_problems(f);
                let fmpy_note = match fmpy {
                    None => "fmpy not installed: its checks were skipped".to_string(),
                    Some(Ok(p)) => {
                        let n = p.len();
                        problems.extend(p.into_iter().map(|x| format!("fmpy: {x}")));
                        format!("fmpy validate_fmu: {n} problem(s)")
                    }
                    Some(Err(e)) => {
                        problems.push(e);
                        "fmpy validate_fmu did not run".to_string()
                    }
                };
                if problems.is_empty() {
                    println!("{}: ok ({fmpy_note})", f.display());
                } else {
                    bad += 1;
                    println!("{}: {} problem(s) ({fmpy_note})", f.display(), problems.len());
                    for p in problems {
                        println!("  - {p}");
                    }
                }
            }
            if bad > 0 {
                Err(format!("{bad} of {} FMU(s) have problems", fmu.len()))
            } else {
                Ok(())
            }
        }
        Command::Info { fmu } => {
            logging::init(false);
            let f = quadsim::import::FmuFile::open(&fmu)?;
            print!("{}", quadsim::inspect::info_text(&f.info));
            Ok(())
        }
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
