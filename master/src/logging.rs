//! Where the FMUs' log messages go.
//!
//! The `fmi` crate hands every FMU logger call (already formatted from the variadic C call) to the
//! `log` facade, with the instance name as the target. This logger prints warnings and errors to
//! stderr, prefixed with the instance, and keeps each thread's last error per instance so that the
//! master's own error message can say why a call failed. Per thread, because `quadsim sweep` runs
//! simulations in parallel threads and each FMU call happens on the thread that owns the instance.

use std::cell::RefCell;
use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, Ordering};

thread_local! {
    static LAST_ERROR: RefCell<HashMap<String, String>> = RefCell::new(HashMap::new());
}

static QUIET: AtomicBool = AtomicBool::new(false);

struct FmuLogger;

impl log::Log for FmuLogger {
    fn enabled(&self, metadata: &log::Metadata<'_>) -> bool {
        metadata.level() <= log::Level::Warn
    }

    fn log(&self, record: &log::Record<'_>) {
        if !self.enabled(record.metadata()) {
            return;
        }
        let msg = record.args().to_string();
        if record.level() == log::Level::Error {
            LAST_ERROR.with(|m| m.borrow_mut().insert(record.target().to_string(), msg.clone()));
        }
        if !QUIET.load(Ordering::Relaxed) || record.level() == log::Level::Error {
            let level = if record.level() == log::Level::Error { "error" } else { "warning" };
            eprintln!("[{}] {level}: {msg}", record.target());
        }
    }

    fn flush(&self) {}
}

static LOGGER: FmuLogger = FmuLogger;

/// Install the logger (once per process; later calls only change `quiet`). With `quiet`, FMU
/// warnings are not printed; errors always are.
pub fn init(quiet: bool) {
    QUIET.store(quiet, Ordering::Relaxed);
    if log::set_logger(&LOGGER).is_ok() {
        log::set_max_level(log::LevelFilter::Warn);
    }
}

/// Install the logger if none is (without changing `quiet`), so that FMU errors reach the
/// master's messages also when the library is used without the CLI.
pub fn ensure() {
    if log::set_logger(&LOGGER).is_ok() {
        log::set_max_level(log::LevelFilter::Warn);
    }
}

pub fn clear_last_error(instance: &str) {
    LAST_ERROR.with(|m| m.borrow_mut().remove(instance));
}

/// The last error message instance `instance` logged on this thread, if any.
pub fn take_last_error(instance: &str) -> Option<String> {
    LAST_ERROR.with(|m| m.borrow_mut().remove(instance))
}
