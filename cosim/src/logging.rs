//! Where the FMUs' log messages go.
//!
//! Every instance has its own [`LogBook`] (the FMU's `componentEnvironment` points to it), so a
//! message is attributed to the instance that logged it whatever name the FMU passes (NULL
//! included), and parallel runs in threads do not mix. A book
//! - keeps the instance's last error (status `fmi2Error`, `fmi2Fatal` or any value outside the
//!   standard), which the master's own error message quotes;
//! - prints warnings and errors to stderr as `[instance] level: message` (warnings not with
//!   `quiet`), at most [`BURST`] in a burst and then [`PER_SECOND`] per second, counting what
//!   it leaves out and saying so;
//! - notes messages longer than the logger's buffer (4 kB) as truncated.

use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use fmi2_sys::fmi2Status;

/// The process' choice of `--quiet` (the CLI's, read by every new book).
static QUIET: AtomicBool = AtomicBool::new(false);

/// Messages printed at once before the rate limit applies.
pub const BURST: f64 = 20.0;
/// Messages printed per second after a burst.
pub const PER_SECOND: f64 = 5.0;
/// The logger's buffer (logger.c): longer messages are cut to this length minus one.
pub const MAX_MESSAGE: usize = 4096;

/// With `quiet`, FMU warnings are not printed; errors always are.
pub fn init(quiet: bool) {
    QUIET.store(quiet, Ordering::Relaxed);
}

pub fn quiet() -> bool {
    QUIET.load(Ordering::Relaxed)
}

/// One instance's log.
#[derive(Debug)]
pub struct LogBook {
    instance: String,
    quiet: bool,
    last_error: Option<String>,
    tokens: f64,
    refilled: Instant,
    suppressed: u64,
    /// Messages received in all (printed or not).
    pub received: u64,
    /// In an FMU host process: the messages are kept here for the master instead of printed.
    forward: Option<Vec<Message>>,
}

/// One logged message as the FMU passed it, for a book in another process.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Message {
    pub status: i32,
    pub category: Option<String>,
    pub text: String,
    pub full_length: usize,
}

/// Messages a forwarding book keeps between two takes (the rest are counted, not kept).
pub const FORWARD_MAX: usize = 256;

fn level(status: fmi2Status) -> Option<&'static str> {
    match status {
        fmi2Status::fmi2OK | fmi2Status::fmi2Pending => None,
        fmi2Status::fmi2Warning | fmi2Status::fmi2Discard => Some("warning"),
        fmi2Status::fmi2Error => Some("error"),
        fmi2Status::fmi2Fatal => Some("fatal"),
        _ => Some("error"),
    }
}

impl LogBook {
    pub fn new(instance: &str) -> LogBook {
        LogBook {
            instance: instance.to_string(),
            quiet: quiet(),
            last_error: None,
            tokens: BURST,
            refilled: Instant::now(),
            suppressed: 0,
            received: 0,
            forward: None,
        }
    }

    /// A book that keeps the messages for [`LogBook::take_forwarded`] (an FMU host's).
    pub fn forwarding(instance: &str) -> LogBook {
        let mut book = LogBook::new(instance);
        book.forward = Some(Vec::new());
        book
    }

    /// The messages kept since the last take, and how many were received beyond
    /// [`FORWARD_MAX`].
    pub fn take_forwarded(&mut self) -> (Vec<Message>, u64) {
        let kept = self.forward.as_mut().map(std::mem::take).unwrap_or_default();
        (kept, std::mem::take(&mut self.suppressed))
    }

    /// One message from the FMU. `full_length` is the formatted length before truncation.
    pub fn record(&mut self, _name: Option<&str>, status: fmi2Status, category: Option<&str>, message: &str, full_length: usize) {
        self.received += 1;
        if let Some(kept) = &mut self.forward {
            if kept.len() < FORWARD_MAX {
                kept.push(Message { status: status.0, category: category.map(String::from), text: message.to_string(), full_length });
            } else {
                self.suppressed += 1;
            }
            return;
        }
        let mut msg = message.trim_end().to_string();
        if full_length >= MAX_MESSAGE {
            msg.push_str(&format!(" [message truncated: {full_length} bytes]"));
        }
        if !status.is_known() {
            msg = format!("(logged with {}) {msg}", status.name());
        }
        let Some(level) = level(status) else { return };
        let is_error = level != "warning";
        if is_error {
            self.last_error = Some(msg.clone());
        }
        if self.quiet && !is_error {
            return;
        }
        let now = Instant::now();
        self.tokens = (self.tokens + now.duration_since(self.refilled).as_secs_f64() * PER_SECOND).min(BURST);
        self.refilled = now;
        if self.tokens < 1.0 {
            self.suppressed += 1;
            return;
        }
        self.tokens -= 1.0;
        let mut err = std::io::stderr().lock();
        if self.suppressed > 0 {
            let _ = writeln!(err, "[{}] ({} more messages were not printed: rate limit)", self.instance, self.suppressed);
            self.suppressed = 0;
        }
        let _ = writeln!(err, "[{}] {level}: {msg}", self.instance);
    }

    /// The last error the instance logged (taken: each is quoted once).
    pub fn take_last_error(&mut self) -> Option<String> {
        self.last_error.take()
    }
}

impl Drop for LogBook {
    fn drop(&mut self) {
        if self.suppressed > 0 && self.forward.is_none() {
            let _ = writeln!(std::io::stderr(), "[{}] ({} more messages were not printed: rate limit)", self.instance, self.suppressed);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_are_kept_and_unknown_statuses_named() {
        let mut b = LogBook::new("x");
        b.quiet = true;
        b.record(None, fmi2Status::fmi2Warning, None, "careful", 7);
        assert_eq!(b.take_last_error(), None);
        b.record(None, fmi2Status(99), None, "odd", 3);
        assert!(b.take_last_error().unwrap().contains("fmi2Status(99)"));
        b.record(None, fmi2Status::fmi2Error, Some("logStatusError"), &"y".repeat(4095), 10_000);
        assert!(b.take_last_error().unwrap().ends_with("[message truncated: 10000 bytes]"));
    }

    #[test]
    fn printing_is_rate_limited() {
        let mut b = LogBook::new("x");
        for _ in 0..1000 {
            b.record(None, fmi2Status::fmi2Error, None, "again", 5);
        }
        assert_eq!(b.received, 1000);
        // the burst and at most a few refilled tokens were printed
        assert!(b.suppressed >= 1000 - BURST as u64 - 5, "{}", b.suppressed);
        b.suppressed = 0;
    }
}
