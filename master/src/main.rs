//! `quadsim`: run scenarios, sweeps and the report; pack the FMUs, write their model
//! descriptions and variable tables.
//!
//! Exit codes: 0 ok; 1 an error (bad input, an FMU failure; the message names file, instance,
//! variable and time); 2 a usage error; 3 a lost vehicle ([`runner::EXIT_LOST`]); 4 a run
//! that completed with failed controller solves ([`runner::EXIT_SOLVER`]). `--allow-loss`
//! turns 3 and 4 into 0 (the metrics still say so).

use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};

use clap::{Parser, Subcommand};

use bundle::{catalog, pack};
use quadsim::metrics::Status;
use quadsim::scenario::{self, Order, Scenario, Value};
use quadsim::{logging, plots, runner, sim};

/// Set when stdout is a closed pipe (`quadsim variables | head`): further output is dropped
/// quietly instead of panicking.
static STDOUT_GONE: AtomicBool = AtomicBool::new(false);

/// Print to stdout; a broken pipe ends the output quietly.
fn emit(text: &str) {
    if STDOUT_GONE.load(Ordering::Relaxed) {
        return;
    }
    let mut out = std::io::stdout().lock();
    if out.write_all(text.as_bytes()).and_then(|_| out.flush()).is_err() {
        STDOUT_GONE.store(true, Ordering::Relaxed);
    }
}

macro_rules! say {
    ($($arg:tt)*) => { emit(&format!("{}\n", format!($($arg)*))) };
}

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
        /// Put this controller (`<name>.fmu`, e.g. smc) in the instance `ctrl` (results go to results/<scenario>-<controller>).
        #[arg(long)]
        controller: Option<String>,
        /// Exit 0 for a lost vehicle or failed solves (studies that expect them); metrics.json still says so.
        #[arg(long)]
        allow_loss: bool,
    },
    /// Write a scenario's closed loop as an SSP 1.0 archive (SSD, the FMUs, SSV parameter values;
    /// time-varying inputs become signal-FMU instances) for other FMI/SSP tools; `quadsim run X.ssp` runs it back.
    ExportSsp {
        scenario: String,
        /// The archive to write.
        #[arg(long)]
        out: PathBuf,
        #[command(flatten)]
        run: RunArgs,
        /// Put this controller (`<name>.fmu`) in the instance `ctrl` first.
        #[arg(long)]
        controller: Option<String>,
    },
    /// List the built-in scenarios, or print one's TOML (merged with its bases) with --show NAME.
    Scenarios {
        /// Print this scenario with its bases merged in: a file that runs as it is (`quadsim scenarios --show hover > my.toml`).
        #[arg(long, value_name = "NAME")]
        show: Option<String>,
    },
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
        /// A parameter grid axis `name=v1,v2,...` (`instance.variable` or a scenario-wide name; repeatable, the runs are every combination).
        #[arg(long = "grid", value_name = "NAME=V1,V2,...")]
        grid: Vec<String>,
        /// Parallel runs (default: the number of cores).
        #[arg(long)]
        jobs: Option<usize>,
        /// The table to write.
        #[arg(long, default_value = "results/sweep.csv")]
        out: PathBuf,
    },
    /// Run the thesis' experiments with the controllers and write DIR/RESULTS.md with plots (docs/results is the committed copy).
    Report {
        /// Folder of the .fmu files (default: the search of `quadsim run --help`).
        #[arg(long)]
        fmu_dir: Option<PathBuf>,
        /// Writes OUT/RESULTS.md, and per run OUT/results/<run>/ with its metrics.json and the plots the document links.
        #[arg(long, default_value = "docs")]
        out: PathBuf,
        /// Every plot of every run (PLOTS/<run>/) and the Monte-Carlo tables (PLOTS/monte-carlo/).
        #[arg(long, default_value = "results/report")]
        plots: PathBuf,
        /// Monte-Carlo seeds of ch4-wind and ch4-mismatch: `0..50` or `1,2,7`; `none` skips them and the sensing study.
        #[arg(long, default_value = "0..50")]
        seeds: String,
        /// Threads of the Monte-Carlo sweeps (default: all cores).
        #[arg(long)]
        jobs: Option<usize>,
    },
    /// Benchmark the predictive controllers (NMPC, PSMC, the quaternion NMPC): per-step solve time, iterations, tracking, both QP solvers and both modes; with --python, against CasADi + IPOPT.
    BenchMpc {
        /// Folder of the .fmu files (default: the search of `quadsim run --help`).
        #[arg(long)]
        fmu_dir: Option<PathBuf>,
        /// A Python with casadi (tools/requirements-reference.txt): also run the IPOPT reference.
        #[arg(long)]
        python: Option<PathBuf>,
        /// Length of the IPOPT comparison run (s).
        #[arg(long, default_value_t = 10.0)]
        seconds: f64,
        /// Also write the rows as JSON (scenario, controller, mode, qp_solver, median_ms, p95_ms, p99_ms, max_ms, qp_iterations, prmse_cm, armse_deg, failed_solves, ...).
        #[arg(long)]
        json: Option<PathBuf>,
        /// Run every row this many times, in rounds (every row once per round); each control step's time is the fastest of its runs (the runs are deterministic and checked to be the same), and each run's own p99 is shown beside.
        #[arg(long, default_value_t = 3)]
        repeat: usize,
    },
    /// Benchmark the master: per-step overhead on the `bench` scenario, and the ratio to an fmpy loop.
    Bench {
        /// Folder of the .fmu files (default: the search of `quadsim run --help`).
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
    Validate {
        #[arg(required = true)]
        fmu: Vec<PathBuf>,
    },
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
    /// Animate a run (its folder with results.csv and metrics.json) as a GIF: the vehicle's arms and rotors flying the recorded path in 3D, the reference and the obstacles, a time stamp per frame.
    Animate {
        /// The run's output folder (what `quadsim run --out` wrote).
        run_dir: PathBuf,
        /// The GIF to write (e.g. results/q/q.gif).
        #[arg(long)]
        out: PathBuf,
        /// Frames per second of the GIF.
        #[arg(long, default_value_t = 20.0)]
        fps: f64,
        /// Simulated seconds per second of the GIF (1 = real time).
        #[arg(long, default_value_t = 1.0)]
        speed: f64,
        /// Frame size, WIDTHxHEIGHT pixels.
        #[arg(long, default_value = "640x480")]
        size: String,
        /// The plant instance.
        #[arg(long, default_value = "plant")]
        vehicle: String,
        /// The controller instance (its reference x_ref, y_ref, z_ref is drawn).
        #[arg(long, default_value = "ctrl")]
        controller: String,
    },
    /// Write the wind library's gust series as CSV (what the dryden_wind FMU outputs for the same settings).
    WindSeries {
        #[command(flatten)]
        wind: WindArgs,
        #[arg(long, default_value_t = 600.0)]
        seconds: f64,
        #[arg(long)]
        out: PathBuf,
    },
    /// Serve one FMU over CHANNEL for a master that isolates it (started by the master itself).
    #[command(name = "fmu-host", hide = true)]
    FmuHost { channel: PathBuf },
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
    /// Folder of the .fmu files. Without it the first folder that holds every FMU the scenario needs: QUADSIM_FMU_DIR, the scenario's `fmu_dir` (or a scenario file's folder), fmus/ here, then the repository the binary was built in (fmus/, target/fmus).
    #[arg(long)]
    fmu_dir: Option<PathBuf>,
    /// Jacobi stepping (every FMU steps on the previous outputs) instead of Gauss-Seidel.
    #[arg(long)]
    jacobi: bool,
    /// Seed of the scenario's random signals (overrides the scenario's `seed`).
    #[arg(long)]
    seed: Option<u64>,
    /// Set a parameter: --set instance.variable=value, or variable=value for every instance that has it (repeatable).
    #[arg(long = "set", value_name = "INSTANCE.VAR=VALUE", value_parser = setting)]
    set: Vec<String>,
    /// Print nothing but errors (no summary, no progress bar, no FMU warnings).
    #[arg(long, short)]
    quiet: bool,
    /// Stop time (s), overriding the scenario's.
    #[arg(long)]
    stop: Option<f64>,
    /// Run every FMU in a process of its own (by default only FMUs this project did not build are isolated; an instance's `isolate` decides for it).
    #[arg(long)]
    isolate: bool,
    /// Longest an FMI call to an isolated FMU may take before its process is stopped and the run fails (s; default: the scenario's `call_timeout`, else 30).
    #[arg(long, value_name = "SECONDS", value_parser = seconds)]
    call_timeout: Option<f64>,
}

/// A `--call-timeout` argument: seconds in (0, 86400].
fn seconds(s: &str) -> Result<f64, String> {
    let t: f64 = s.trim().parse().map_err(|_| format!("'{s}' is not a number of seconds"))?;
    cosim::import::remote::timeout(t)?;
    Ok(t)
}

/// A `--set` argument: `name=value` with a number or boolean value (a usage error otherwise).
fn setting(s: &str) -> Result<String, String> {
    let (k, v) = s.split_once('=').ok_or_else(|| format!("'{s}': expected instance.variable=value (or variable=value for every instance that has it)"))?;
    if k.trim().is_empty() {
        return Err(format!("'{s}': the variable name is empty"));
    }
    Value::parse(v).ok_or_else(|| format!("'{s}': '{}' is not a number or boolean (true, false)", v.trim()))?;
    Ok(s.to_string())
}

impl RunArgs {
    fn options(&self) -> Result<sim::RunOptions, String> {
        let mut set = Vec::new();
        for s in &self.set {
            let (k, v) =
                s.split_once('=').ok_or_else(|| format!("--set {s}: expected instance.variable=value (or variable=value for every instance that has it)"))?;
            let value = Value::parse(v).ok_or_else(|| format!("--set {s}: '{}' is not a number or boolean", v.trim()))?;
            set.push((k.trim().to_string(), value));
        }
        Ok(sim::RunOptions {
            fmu_dir: self.fmu_dir.clone(),
            order: self.jacobi.then_some(Order::Jacobi),
            seed: self.seed,
            set,
            progress: !self.quiet && std::io::stderr().is_terminal(),
            stop: self.stop,
            hosting: cosim::import::remote::Hosting {
                isolation: if self.isolate { cosim::import::remote::Isolation::All } else { cosim::import::remote::Isolation::Auto },
                host: Some(cosim::import::remote::Host::this_executable()?),
                call_timeout: self.call_timeout.map(std::time::Duration::from_secs_f64),
            },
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
    fn case(&self) -> Result<bundle::wind_tools::WindCase, String> {
        let settings = bundle::wind_tools::Settings {
            mode: bundle::wind_tools::mode_from_name(&self.mode)?,
            w20: self.w20,
            span: self.span,
            sample_time: self.sample_time,
            seed: self.seed,
            ..bundle::wind_tools::Settings::default()
        };
        Ok(bundle::wind_tools::WindCase { settings, airspeed: self.airspeed, altitude: self.altitude })
    }
}

/// Load a scenario by name or path; an unknown controller name gets a "did you mean".
fn load(scenario: &str, controller: Option<&str>) -> Result<Scenario, String> {
    let mut scn = Scenario::load(scenario)?;
    if let Some(c) = controller {
        if !scn.controllers.is_empty() && !scn.controllers.iter().any(|k| k == c) {
            let known = ["ibc", "smc", "dsmc", "pid", "nmpc", "psmc", "qnmpc"];
            if !known.contains(&c) {
                return Err(format!("unknown controller '{c}'{}", quadsim::suggest::hint(c, known)));
            }
        }
        scn = scn.with_controller("ctrl", c)?;
    }
    Ok(scn)
}

fn run(cli: Cli) -> Result<ExitCode, String> {
    match cli.command {
        Command::Run { scenario, run, out, no_plots, controller, allow_loss } => {
            run_scenario(&scenario, &run, out, no_plots, controller.as_deref(), allow_loss)
        }
        Command::Sweep { scenario, run, seeds, controllers, controller_instance, grid, jobs, out } => {
            let what = SweepCases { seeds: &seeds, controllers: &controllers, controller_instance: &controller_instance, grid: &grid };
            run_sweep(&scenario, &run, what, jobs, &out)
        }
        Command::Report { fmu_dir, out, plots, seeds, jobs } => {
            logging::init(true);
            let t0 = std::time::Instant::now();
            let seeds = if seeds == "none" { Vec::new() } else { quadsim::sweep::parse_seeds(&seeds)? };
            let jobs = jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
            let path = quadsim::report::report(fmu_dir.as_deref(), quadsim::report::Folders { document: &out, plots: &plots }, &seeds, jobs)?;
            say!("wrote {} in {:.1} s", path.display(), t0.elapsed().as_secs_f64());
            Ok(ExitCode::SUCCESS)
        }
        Command::ExportSsp { scenario, out, run, controller } => export_ssp(&scenario, &out, &run, controller.as_deref()),
        Command::BenchMpc { fmu_dir, python, seconds, json, repeat } => {
            logging::init(true);
            emit(&quadsim::bench_mpc::bench_mpc(fmu_dir.as_deref(), python.as_deref(), seconds, json.as_deref(), repeat)?);
            Ok(ExitCode::SUCCESS)
        }
        Command::Bench { fmu_dir, repeat, python } => {
            logging::init(true);
            let report = quadsim::bench::bench(fmu_dir.as_deref(), repeat, python.as_deref(), Some(cosim::import::remote::Host::this_executable()?))?;
            emit(&report.text());
            Ok(ExitCode::SUCCESS)
        }
        Command::Scenarios { show } => {
            match show {
                Some(name) => {
                    let s = Scenario::load(&name)?;
                    emit(&standalone(&name, &s.source)?);
                }
                None => {
                    for (name, _) in scenario::BUILTIN {
                        let s = Scenario::load(name)?;
                        say!("{name:<30} {:>6.1} s  {}", s.stop - s.start, s.description);
                    }
                }
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Validate { fmu } => validate(&fmu),
        Command::Info { fmu } => {
            logging::init(false);
            let f = quadsim::import::FmuFile::open(&fmu)?;
            emit(&quadsim::inspect::info_text(&f.info));
            Ok(ExitCode::SUCCESS)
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
                say!("packed {}", path.display());
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::ModelDescriptions { out } => {
            std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
            for entry in catalog::all() {
                let path = out.join(format!("{}.xml", entry.identifier));
                std::fs::write(&path, (entry.model_description)()).map_err(|e| format!("{}: {e}", path.display()))?;
                say!("wrote {}", path.display());
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Animate { run_dir, out, fps, speed, size, vehicle, controller } => {
            let (w, h) = size
                .split_once('x')
                .and_then(|(w, h)| Some((w.trim().parse().ok()?, h.trim().parse().ok()?)))
                .ok_or_else(|| format!("--size {size}: expected WIDTHxHEIGHT, e.g. 640x480"))?;
            let o = quadsim::animate::Options { fps, speed, size: (w, h), vehicle, controller };
            let a = quadsim::animate::animate(&run_dir, &out, &o)?;
            say!("wrote {}: {} frames over {:.2} s simulated", out.display(), a.frames, a.seconds);
            Ok(ExitCode::SUCCESS)
        }
        Command::Variables => {
            emit(&catalog::variables_markdown());
            Ok(ExitCode::SUCCESS)
        }
        Command::FmuHost { channel } => cosim::import::remote::serve(&channel).map(|_| ExitCode::SUCCESS),
        Command::WindSeries { wind, seconds, out } => bundle::wind_tools::write_series(&wind.case()?, seconds, &out).map(|_| ExitCode::SUCCESS),
        Command::WindPsd { wind, runs, seconds, out } => wind_psd(&wind, runs, seconds, &out),
    }
}

/// `quadsim run`: one run, its summary, plots and exit code.
fn run_scenario(scenario: &str, run: &RunArgs, out: Option<PathBuf>, no_plots: bool, controller: Option<&str>, allow_loss: bool) -> Result<ExitCode, String> {
    logging::init(run.quiet);
    let started = std::time::SystemTime::now();
    let scn = load(scenario, controller)?;
    let out = out.unwrap_or_else(|| {
        let name = match controller {
            Some(c) => format!("{}-{c}", scn.name),
            None => scn.name.clone(),
        };
        PathBuf::from("results").join(name)
    });
    let mut opts = run.options()?;
    opts.fmu_dir = runner::locate_fmus(&scn, run.fmu_dir.as_deref())?;
    opts.out = Some(out.clone());
    let prov = runner::Provenance {
        scenario,
        controller,
        seed: run.seed,
        set: &run.set,
        stop: run.stop,
        jacobi: run.jacobi,
        fmu_dir: opts.fmu_dir.as_deref(),
        started,
    };
    let (r, m) = runner::run_and_record(&scn, &opts, &prov)?;
    if !run.quiet {
        emit(&m.summary());
        for w in &r.outcome.warnings {
            eprintln!("quadsim: warning: {w}");
        }
    }
    if !no_plots {
        let title = runner::run_title(&scn, controller);
        for p in plots::study_plots(&r, &scn.metrics, &title, &out)? {
            if !run.quiet {
                say!("  plot {}", p.display());
            }
        }
    }
    if !run.quiet {
        say!("wrote {} and {}", out.join("results.csv").display(), out.join("metrics.json").display());
    }
    if let Some(e) = &r.outcome.error {
        return Err(e.to_string());
    }
    Ok(match m.status {
        Status::Ok => ExitCode::SUCCESS,
        _ if allow_loss => ExitCode::SUCCESS,
        Status::Lost => {
            eprintln!("quadsim: the vehicle was lost: {}", m.status_reason.unwrap_or_default());
            ExitCode::from(runner::EXIT_LOST)
        }
        Status::Failed => {
            eprintln!("quadsim: {}", m.status_reason.unwrap_or_default());
            ExitCode::from(runner::EXIT_SOLVER)
        }
    })
}

/// What a sweep runs: the seeds, the controllers on which instance, the grid.
struct SweepCases<'a> {
    seeds: &'a str,
    controllers: &'a [String],
    controller_instance: &'a str,
    grid: &'a [String],
}

/// `quadsim sweep`: the cases on a pool, the table, a count, and an error when a run did not end ok.
fn run_sweep(scenario: &str, run: &RunArgs, what: SweepCases<'_>, jobs: Option<usize>, out: &std::path::Path) -> Result<ExitCode, String> {
    logging::init(true);
    let scn = Scenario::load(scenario)?;
    let seeds = quadsim::sweep::parse_seeds(what.seeds)?;
    let jobs = jobs.unwrap_or_else(|| std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1));
    let t0 = std::time::Instant::now();
    let mut opts = run.options()?;
    let probe = match what.controllers.first() {
        Some(c) => scn.with_controller(what.controller_instance, c)?,
        None => scn.clone(),
    };
    opts.fmu_dir = runner::locate_fmus(&probe, run.fmu_dir.as_deref())?;
    let grid = what.grid.iter().map(|g| quadsim::sweep::parse_grid(g)).collect::<Result<Vec<_>, _>>()?;
    let cases = quadsim::sweep::cases(what.controllers, &grid, &seeds)?;
    let runs = quadsim::sweep::sweep(&scn, &opts, &cases, what.controller_instance, jobs)?;
    quadsim::sweep::write_table(out, &scn.name, &runs)?;
    let count = |st: Status| runs.iter().filter(|r| r.status() == st).count();
    let (lost, failed) = (count(Status::Lost), count(Status::Failed));
    let degraded = runs.iter().filter(|r| r.result.as_ref().is_ok_and(|m| m.verdict == Some(quadsim::metrics::Verdict::Degraded))).count();
    if !run.quiet {
        say!(
            "{} runs: {} ok ({degraded} of them degraded: outside the scenario's tracking bounds), {lost} lost, {failed} failed, in {:.2} s on {jobs} threads; wrote {}",
            runs.len(),
            count(Status::Ok),
            t0.elapsed().as_secs_f64(),
            out.display()
        );
    }
    for r in runs.iter().filter(|r| r.status() != Status::Ok) {
        let set: Vec<String> = r.case.set.iter().map(|(k, v)| format!(" {k}={v}")).collect();
        eprintln!("  seed {} {}{}: {}: {}", r.seed(), r.controller().unwrap_or_default(), set.concat(), r.status().name(), r.reason().unwrap_or_default());
    }
    if lost + failed > 0 {
        return Err(format!("{} of {} runs did not end ok ({lost} lost, {failed} failed); the table has every row", lost + failed, runs.len()));
    }
    Ok(ExitCode::SUCCESS)
}

/// `quadsim export-ssp`: the compiled scenario as an SSP archive.
fn export_ssp(scenario: &str, out: &std::path::Path, run: &RunArgs, controller: Option<&str>) -> Result<ExitCode, String> {
    logging::init(run.quiet);
    let scn = load(scenario, controller)?;
    let mut opts = run.options()?;
    opts.fmu_dir = runner::locate_fmus(&scn, run.fmu_dir.as_deref())?;
    let plan = sim::Plan::compile(&scn, &opts, &[])?;
    // the signal FMU sits next to the scenario's FMUs
    let signal = scn.fmu.first().and_then(|f| scn.fmu_path(f, opts.fmu_dir.as_deref()).parent().map(|d| d.join("signal.fmu"))).filter(|p| p.is_file());
    let application: toml::Table = toml::from_str(&scn.source).unwrap_or_default();
    let e = cosim::ssp::export(
        &plan,
        &cosim::ssp::ExportOptions {
            scenario: &scn.system,
            order: opts.order.unwrap_or(scn.order),
            seed: opts.seed.unwrap_or(scn.seed),
            signal_fmu: signal.as_deref(),
            application,
            tool: concat!("quadsim ", env!("CARGO_PKG_VERSION")),
        },
        out,
    )?;
    if !run.quiet {
        say!(
            "wrote {}: {} components, {} connections, {} parameter values{}{}",
            out.display(),
            e.components,
            e.connections,
            e.parameters,
            if e.constant_inputs.is_empty() { String::new() } else { format!("; constant inputs as start values: {}", e.constant_inputs.join(", ")) },
            if e.signal_inputs.is_empty() { String::new() } else { format!("; inputs driven by signal FMUs: {}", e.signal_inputs.join(", ")) }
        );
    }
    Ok(ExitCode::SUCCESS)
}

/// `quadsim validate`: our structural checks and fmpy's on each FMU.
fn validate(fmu: &[PathBuf]) -> Result<ExitCode, String> {
    let mut bad = 0;
    let hosting = cosim::import::remote::Hosting { host: Some(cosim::import::remote::Host::this_executable()?), ..Default::default() };
    for f in fmu {
        let mut problems = quadsim::inspect::structural_problems(f, &hosting);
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
            say!("{}: ok ({fmpy_note})", f.display());
        } else {
            bad += 1;
            say!("{}: {} problem(s) ({fmpy_note})", f.display(), problems.len());
            for p in problems {
                say!("  - {p}");
            }
        }
    }
    if bad > 0 {
        Err(format!("{bad} of {} FMU(s) have problems", fmu.len()))
    } else {
        Ok(ExitCode::SUCCESS)
    }
}

/// `quadsim wind-psd`: the wind's measured PSD against the analytic one, a figure and the band errors.
fn wind_psd(wind: &WindArgs, runs: u64, seconds: f64, out: &std::path::Path) -> Result<ExitCode, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let path = out.join(format!("wind_psd_{}.svg", wind.mode));
    let psd = bundle::wind_tools::psd(&wind.case()?, runs, seconds)?;
    let title = format!("{:?} mode", psd.mode);
    let [mu, mv, mw] = &psd.measured;
    let [au, av, aw] = &psd.analytic;
    let figure = plots::PsdFigure { title: &title, f: &psd.f, f_max: psd.f_max, measured: [mu, mv, mw], analytic: [au, av, aw] };
    plots::wind_psd(&figure, &path)?;
    for (i, lo, db, tol) in psd.errors {
        say!("{} band from {lo:.4} Hz: {db:+.3} dB (tolerance {tol} dB)", ["u", "v", "w"][i]);
    }
    say!("wrote {}", path.display());
    Ok(ExitCode::SUCCESS)
}

/// A merged scenario as a file that runs on its own: its bases are merged in, so the `extends`
/// list is a comment (applying them again would drive every input twice).
fn standalone(name: &str, merged: &str) -> Result<String, String> {
    let mut table: toml::Table = toml::from_str(merged).map_err(|e| format!("{name}: {e}"))?;
    let bases = match table.remove("extends") {
        Some(toml::Value::Array(a)) => a.iter().filter_map(|v| v.as_str().map(String::from)).collect::<Vec<_>>().join(", "),
        _ => "none".into(),
    };
    let body = toml::to_string(&table).map_err(|e| format!("{name}: {e}"))?;
    Ok(format!("# {name}: the built-in with its bases ({bases}) merged in; it runs as it is: copy and edit it\n{body}"))
}

/// A `QUADSIM_FMU_DIR` that is not a folder is ignored by the search: say so.
fn check_fmu_dir_variable() {
    if let Some(d) = std::env::var_os("QUADSIM_FMU_DIR") {
        if !std::path::Path::new(&d).is_dir() {
            eprintln!("quadsim: warning: QUADSIM_FMU_DIR={} is not a folder; the FMUs are looked for elsewhere", d.to_string_lossy());
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    if !matches!(cli.command, Command::FmuHost { .. }) {
        check_fmu_dir_variable();
        // what a killed run left in the temporary folders (unpacked FMUs, channel files)
        cosim::import::remote::remove_stale_everywhere();
    }
    match run(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("quadsim: error: {e}");
            ExitCode::FAILURE
        }
    }
}
