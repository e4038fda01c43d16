//! FMUs in a process of their own (as the Open Simulation Platform's proxy-fmu does for
//! libcosim): a host process loads one FMU and makes its FMI calls; the master talks to it
//! through the same [`super::Slave`] it uses for an FMU in its own process. A segfault, an
//! `abort()`, an `exit()` or a call that never returns then ends that host, and the run ends
//! with an error that names the instance, the file, the call, the time and the cause.
//!
//! Which FMUs are isolated ([`Isolation`]): by default the ones not built by this workspace's
//! export layer (their `generationTool` does not start with `fmi2-export`); `isolate = true` or
//! `false` on an instance decides for it; `--isolate` isolates every FMU.
//!
//! Parts: [`channel`] (shared memory and futexes, the only unsafe code here), [`protocol`]
//! (the messages), [`proxy`] (the master's end, with the watchdog), [`host`] (the host's loop).

#[allow(unsafe_code)]
mod channel;
mod host;
mod protocol;
mod proxy;

use std::path::{Path, PathBuf};
use std::time::Duration;

pub use host::serve;
pub use proxy::Proxy;

/// How the master starts a host: `program args... CHANNEL`.
#[derive(Clone, Debug, PartialEq)]
pub struct Host {
    pub program: PathBuf,
    pub args: Vec<String>,
}

/// The subcommand of the `quadsim` executable that serves one FMU.
pub const SUBCOMMAND: &str = "fmu-host";

impl Host {
    /// The running executable with [`SUBCOMMAND`] (what the `quadsim` CLI uses).
    pub fn this_executable() -> Result<Host, String> {
        let program = std::env::current_exe().map_err(|e| format!("cannot find this program to start an FMU host: {e}"))?;
        Ok(Host { program, args: vec![SUBCOMMAND.into()] })
    }
}

/// Which FMUs run in a host process.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Isolation {
    /// FMUs this workspace did not build, unless their instance says otherwise.
    #[default]
    Auto,
    /// Every FMU.
    All,
}

/// The default watchdog of a call to an isolated FMU.
pub const DEFAULT_CALL_TIMEOUT: Duration = Duration::from_secs(30);

/// A call timeout from seconds: finite, positive, at most a day.
pub fn timeout(seconds: f64) -> Result<Duration, String> {
    if seconds.is_finite() && seconds > 0.0 && seconds <= 86_400.0 {
        Ok(Duration::from_secs_f64(seconds))
    } else {
        Err(format!("{seconds} s must be a number of seconds in (0, 86400]"))
    }
}

/// Where and how isolated FMUs run.
#[derive(Clone, Debug, PartialEq)]
pub struct Hosting {
    pub isolation: Isolation,
    /// The host program (the application's: see [`Hosting::host`]).
    pub host: Option<Host>,
    /// Longest a call to an isolated FMU may take before its process is stopped (None: the
    /// scenario's `call_timeout`, else [`DEFAULT_CALL_TIMEOUT`]).
    pub call_timeout: Option<Duration>,
}

impl Default for Hosting {
    fn default() -> Self {
        Hosting { isolation: Isolation::Auto, host: None, call_timeout: None }
    }
}

impl Hosting {
    /// Does an FMU run isolated? `instance`: the instance's own choice; `ours`: built by this
    /// workspace's export layer.
    pub fn isolates(&self, instance: Option<bool>, ours: bool) -> bool {
        match (self.isolation, instance) {
            (Isolation::All, _) => true,
            (Isolation::Auto, Some(choice)) => choice,
            (Isolation::Auto, None) => !ours,
        }
    }

    /// Where an FMU runs, from its instance's choice and its description; `scenario_timeout`
    /// is the scenario's `call_timeout` (s).
    pub fn hosted(&self, instance: Option<bool>, info: &super::ModelInfo, scenario_timeout: Option<f64>) -> Result<super::Hosted, String> {
        if !self.isolates(instance, info.is_from_this_workspace()) {
            return Ok(super::Hosted::InProcess);
        }
        let timeout = match (self.call_timeout, scenario_timeout) {
            (Some(t), _) => t,
            (None, Some(s)) => timeout(s).map_err(|e| format!("call_timeout = {e}"))?,
            (None, None) => DEFAULT_CALL_TIMEOUT,
        };
        Ok(super::Hosted::Isolated { host: self.host()?, timeout })
    }

    /// The host program; there is no default, because only the application knows which
    /// program serves (a program started as a host that does not serve would run itself).
    pub fn host(&self) -> Result<Host, String> {
        self.host.clone().ok_or_else(|| "this FMU runs in a process of its own, and the program embedding the master named no FMU host (Hosting::host: the quadsim CLI and the Python package name theirs)".into())
    }
}

/// Remove what processes that are gone left in `dir`: unpacked FMUs and archives
/// (`cosim-fmu-PID-*`, `cosim-ssp-PID-*`) and channel files (`cosim-channel-PID-*`) of a PID with no `/proc/PID` (a master that was
/// killed, or crashed with an FMU in its own process). Returns how many were removed.
pub fn remove_stale(dir: &Path) -> usize {
    let Ok(entries) = std::fs::read_dir(dir) else { return 0 };
    let mut removed = 0;
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        let Some(pid) = ["cosim-fmu-", "cosim-ssp-", "cosim-channel-"]
            .iter()
            .find_map(|p| name.strip_prefix(p))
            .and_then(|rest| rest.split('-').next()?.parse::<u32>().ok())
        else {
            continue;
        };
        if pid == std::process::id() || Path::new(&format!("/proc/{pid}")).exists() {
            continue;
        }
        let p = e.path();
        let gone = if p.is_dir() { std::fs::remove_dir_all(&p) } else { std::fs::remove_file(&p) };
        removed += gone.is_ok() as usize;
    }
    removed
}

/// [`remove_stale`] in the folders the master writes temporary files to.
pub fn remove_stale_everywhere() -> usize {
    let mut n = remove_stale(&std::env::temp_dir());
    if Path::new("/dev/shm").is_dir() {
        n += remove_stale(Path::new("/dev/shm"));
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn isolation_is_ours_in_process_theirs_isolated_and_the_instance_decides_first() {
        let auto = Hosting::default();
        assert!(!auto.isolates(None, true) && auto.isolates(None, false));
        assert!(auto.isolates(Some(true), true) && !auto.isolates(Some(false), false));
        let all = Hosting { isolation: Isolation::All, ..Hosting::default() };
        assert!(all.isolates(Some(false), true));
    }

    #[test]
    fn what_dead_processes_left_is_removed_and_the_living_ones_kept() {
        let dir = tempfile::tempdir().unwrap();
        let dead = 999_999_999u32;
        std::fs::create_dir(dir.path().join(format!("cosim-fmu-{dead}-abc"))).unwrap();
        std::fs::write(dir.path().join(format!("cosim-channel-{dead}-x")), b"").unwrap();
        let mine = dir.path().join(format!("cosim-fmu-{}-abc", std::process::id()));
        std::fs::create_dir(&mine).unwrap();
        std::fs::write(dir.path().join("cosim-fmu-notapid"), b"").unwrap();
        assert_eq!(remove_stale(dir.path()), 2);
        assert!(mine.is_dir() && dir.path().join("cosim-fmu-notapid").exists());
    }
}
