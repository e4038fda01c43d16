//! The master's end of an FMU in a host process: the FMI calls of an in-process instance, made
//! over the channel, with a watchdog on every round trip.
//!
//! One round trip per instance and step where the master's calls allow it:
//! - `fmi2Set*` calls are kept and sent with the next call that needs an answer (a set the FMU
//!   refuses is reported there, under its own name);
//! - the master's calls repeat from step to step (its schedule is fixed), so the proxy keeps
//!   the sequence of the last step ([`Prefetch`]): a call that needs an answer takes along the
//!   gets that followed it last time, up to the next set or step, and the host makes them right
//!   after it; they are served from that reply while the master asks for exactly them (any
//!   other call drops them). The FMU sees the calls in the same order as in process, so the
//!   results are bit for bit the same;
//! - `fmi2DoStep` can be posted to every isolated instance before waiting for any
//!   ([`Proxy::post_step`], [`Proxy::finish_step`]): the hosts step in parallel.
//!
//! A host that dies (a signal, an exit) or does not answer within the call timeout (then it is
//! killed) makes the instance lost: every later call fails at once with the reason.

use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use fmi2_sys::fmi2Status;

use super::channel::Channel;
use super::protocol::{goes_on, Answer, Call, Reply};
use super::Host;
use crate::logging::LogBook;

/// How long the master spins for an answer before it sleeps (most calls answer within it).
const SPIN: Duration = Duration::from_micros(50);
/// How often a sleeping master looks whether the host is still alive.
const SLICE: Duration = Duration::from_millis(10);
/// Calls of one step the prefetch remembers.
const MAX_REMEMBERED: usize = 64;

/// The calls of the last step, to make the gets that will follow a call together with it.
#[derive(Default)]
struct Prefetch {
    /// The last complete step's calls from after its `fmi2DoStep` (`None`: a set).
    last: Vec<Option<Call>>,
    /// This step's so far (`None` before the first step: initialisation is not a pattern).
    now: Option<Vec<Option<Call>>>,
    /// Answers made ahead, in the order they were asked for.
    ready: VecDeque<(Call, Answer)>,
}

impl Prefetch {
    fn note(&mut self, call: Option<Call>) {
        if let Some(n) = self.now.as_mut().filter(|n| n.len() < MAX_REMEMBERED) {
            n.push(call);
        }
    }

    /// A set: what was made ahead may no longer hold.
    fn set(&mut self) {
        self.note(None);
        self.ready.clear();
    }

    /// A get: its answer if it was made ahead.
    fn get(&mut self, call: &Call) -> Option<Answer> {
        self.note(Some(call.clone()));
        match self.ready.pop_front() {
            Some((c, a)) if &c == call => Some(a),
            _ => {
                self.ready.clear();
                None
            }
        }
    }

    /// The gets that followed the call at `position` last step (when it was the same call).
    fn following(&self, position: usize, call: Option<&Call>) -> Vec<Call> {
        if position > 0 && self.last.get(position - 1).map(Option::as_ref) != Some(call) {
            return Vec::new();
        }
        self.last.iter().skip(position).map_while(|c| c.clone()).collect()
    }

    /// A step starts: this step's calls become the pattern; the gets that opened it follow.
    fn step(&mut self) -> Vec<Call> {
        if let Some(n) = self.now.replace(Vec::new()) {
            self.last = n;
        }
        self.ready.clear();
        self.following(0, None)
    }
}

pub struct Proxy {
    child: Child,
    channel: Channel,
    /// The channel's file (removed on drop).
    _file: tempfile::NamedTempFile,
    timeout: Duration,
    buf: Vec<u8>,
    pending: Vec<Call>,
    prefetch: Prefetch,
    /// A posted `fmi2DoStep`: its request number and the gets made after it; the kept sets
    /// sent before it.
    in_flight: Option<(u32, Vec<Call>)>,
    posted_sets: Vec<&'static str>,
    terminated: Option<(i32, bool)>,
    /// The instance's log, where the host's messages are replayed.
    pub log: LogBook,
    /// Why the host is gone (then every call fails).
    lost: Option<String>,
    /// A kept call that the FMU refused when it was finally made.
    failed_call: Option<&'static str>,
}

/// Where channel files go: memory (`/dev/shm`) when there is one.
fn channel_dir() -> PathBuf {
    let shm = Path::new("/dev/shm");
    if shm.is_dir() {
        shm.to_path_buf()
    } else {
        std::env::temp_dir()
    }
}

/// The prefix of this process' channel files (see [`super::remove_stale`]).
pub fn channel_prefix(pid: u32) -> String {
    format!("cosim-channel-{pid}-")
}

/// What an ended host process' status says.
fn ended(status: std::process::ExitStatus) -> String {
    use std::os::unix::process::ExitStatusExt;
    match (status.code(), status.signal()) {
        (Some(c), _) => format!("the FMU's process exited with code {c}"),
        (None, Some(s)) => format!("the FMU's process was killed by signal {s} ({})", signal_name(s)),
        _ => format!("the FMU's process ended ({status})"),
    }
}

fn signal_name(s: i32) -> &'static str {
    match s {
        4 => "SIGILL: illegal instruction",
        6 => "SIGABRT: abort",
        7 => "SIGBUS: bus error",
        8 => "SIGFPE: arithmetic exception",
        9 => "SIGKILL",
        11 => "SIGSEGV: segmentation fault",
        13 => "SIGPIPE",
        15 => "SIGTERM",
        _ => "a signal",
    }
}

impl Proxy {
    /// Start a host for `binary` and instantiate it there as `instance`. `Err` is the reason
    /// and the error the FMU logged, if it did.
    pub fn spawn(host: &Host, binary: &Path, instance: &str, guid: &str, resources: &str, timeout: Duration) -> Result<Proxy, (String, Option<String>)> {
        let file = tempfile::Builder::new()
            .prefix(&channel_prefix(std::process::id()))
            .tempfile_in(channel_dir())
            .map_err(|e| (format!("cannot create the FMU host's channel: {e}"), None))?;
        let channel = Channel::create(file.as_file()).map_err(|e| (format!("cannot map the FMU host's channel: {e}"), None))?;
        let child = Command::new(&host.program)
            .args(&host.args)
            .arg(file.path())
            .stdin(Stdio::null())
            .spawn()
            .map_err(|e| (format!("cannot start the FMU host '{}': {e}", host.program.display()), None))?;
        let mut p = Proxy {
            child,
            channel,
            _file: file,
            timeout,
            buf: Vec::new(),
            pending: Vec::new(),
            prefetch: Prefetch::default(),
            in_flight: None,
            posted_sets: Vec::new(),
            terminated: None,
            log: LogBook::new(instance),
            lost: None,
            failed_call: None,
        };
        let open = Call::Open { binary: binary.to_path_buf(), instance: instance.into(), guid: guid.into(), resources: resources.into() };
        let why = match p.exchange(vec![open]).as_deref() {
            Ok([Answer::Opened(Ok(()))]) => return Ok(p),
            Ok([Answer::Opened(Err(e))]) => e.clone(),
            Ok(_) => "the FMU host answered the instantiation with something else".into(),
            Err(_) => p.lost.clone().unwrap_or_default(),
        };
        Err((why, p.log.take_last_error()))
    }

    /// Why the host is gone, if it is.
    pub fn lost(&self) -> Option<&str> {
        self.lost.as_deref()
    }

    /// The kept call the FMU refused, if the last failure was one (taken).
    pub fn take_failed_call(&mut self) -> Option<&'static str> {
        self.failed_call.take()
    }

    /// Send `calls` (the first half of a round trip); its number.
    fn post(&mut self, calls: &[Call]) -> Result<u32, fmi2Status> {
        if self.lost.is_some() {
            return Err(fmi2Status::fmi2Fatal);
        }
        let bytes = bincode::serialize(calls).map_err(|_| fmi2Status::fmi2Error)?;
        if let Err(e) = self.channel.put(&bytes) {
            self.lost = Some(e);
            return Err(fmi2Status::fmi2Fatal);
        }
        Ok(self.channel.post())
    }

    /// Wait for the answer to request `seq` under the watchdog; the host's messages are
    /// replayed into `log`.
    fn answers(&mut self, seq: u32) -> Result<Vec<Answer>, fmi2Status> {
        let deadline = Instant::now() + self.timeout;
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            if self.channel.wait_reply(seq, SPIN, SLICE.min(left)) {
                break;
            }
            if let Ok(Some(status)) = self.child.try_wait() {
                self.lost = Some(ended(status));
                return Err(fmi2Status::fmi2Fatal);
            }
            if Instant::now() >= deadline {
                let _ = self.child.kill();
                let _ = self.child.wait();
                self.lost = Some(format!("no answer within {} s (call_timeout): the FMU's process was stopped", self.timeout.as_secs_f64()));
                return Err(fmi2Status::fmi2Fatal);
            }
        }
        let reply: Result<Reply, String> =
            self.channel.take(&mut self.buf).and_then(|_| bincode::deserialize(&self.buf).map_err(|e| format!("an answer the master cannot read: {e}")));
        match reply {
            Ok(r) => {
                self.replay(&r);
                Ok(r.answers)
            }
            Err(e) => {
                self.lost = Some(e);
                Err(fmi2Status::fmi2Fatal)
            }
        }
    }

    /// One whole round trip.
    fn exchange(&mut self, calls: Vec<Call>) -> Result<Vec<Answer>, fmi2Status> {
        let seq = self.post(&calls)?;
        self.answers(seq)
    }

    fn replay(&mut self, r: &Reply) {
        for m in &r.logs {
            self.log.record(None, fmi2Status(m.status), m.category.as_deref(), &m.text, m.full_length);
        }
        if r.dropped_logs > 0 {
            let note = format!("{} more messages of one call were not passed on from the FMU's process", r.dropped_logs);
            self.log.record(None, fmi2Status::fmi2Warning, None, &note, note.len());
        }
    }

    /// The kept sets and then `tail`, as one request; the number of sets sent before it.
    fn with_pending(&mut self, tail: Vec<Call>) -> Vec<Call> {
        let mut calls = std::mem::take(&mut self.pending);
        calls.extend(tail);
        calls
    }

    /// The answers after the `sets` kept sets, checking those (a refused set is reported
    /// under its own name).
    fn after_sets(&mut self, mut answers: Vec<Answer>, sets: &[&'static str]) -> Result<Vec<Answer>, fmi2Status> {
        for (k, name) in sets.iter().enumerate() {
            match answers.get(k).map(Answer::status) {
                Some(s) if goes_on(s) => {}
                Some(s) => {
                    self.failed_call = Some(name);
                    return Err(fmi2Status(s));
                }
                None => {
                    self.lost = Some("the FMU's process answered fewer calls than it was sent".into());
                    return Err(fmi2Status::fmi2Fatal);
                }
            }
        }
        Ok(answers.split_off(sets.len()))
    }

    /// The kept sets and then `tail`, in one round trip; the answers to `tail`.
    fn send(&mut self, tail: Vec<Call>) -> Result<Vec<Answer>, fmi2Status> {
        let sets: Vec<&'static str> = self.pending.iter().map(Call::name).collect();
        let calls = self.with_pending(tail);
        let answers = self.exchange(calls)?;
        self.after_sets(answers, &sets)
    }

    /// A call whose answer is its status.
    fn plain(&mut self, call: Call) -> fmi2Status {
        self.prefetch.set();
        match self.send(vec![call]) {
            Ok(a) => a.first().map_or(fmi2Status::fmi2Fatal, |a| fmi2Status(a.status())),
            Err(s) => s,
        }
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> fmi2Status {
        self.plain(Call::SetupExperiment { start, stop })
    }

    pub fn enter_initialization_mode(&mut self) -> fmi2Status {
        self.plain(Call::EnterInitializationMode)
    }

    pub fn exit_initialization_mode(&mut self) -> fmi2Status {
        self.plain(Call::ExitInitializationMode)
    }

    pub fn terminate(&mut self) -> fmi2Status {
        self.plain(Call::Terminate)
    }

    pub fn reset(&mut self) -> fmi2Status {
        self.plain(Call::Reset)
    }

    fn keep(&mut self, call: Call) -> fmi2Status {
        if self.lost.is_some() {
            return fmi2Status::fmi2Fatal;
        }
        self.prefetch.set();
        self.pending.push(call);
        fmi2Status::fmi2OK
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        self.keep(Call::SetReal(vrs.to_vec(), values.to_vec()))
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        self.keep(Call::SetInteger(vrs.to_vec(), values.to_vec()))
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        self.keep(Call::SetBoolean(vrs.to_vec(), values.to_vec()))
    }

    /// The answer to a get: made ahead, or asked with the gets that followed it last step.
    fn get(&mut self, call: Call) -> Result<Answer, fmi2Status> {
        let position = self.prefetch.now.as_ref().map_or(usize::MAX, Vec::len);
        if let Some(a) = self.prefetch.get(&call) {
            return Ok(a);
        }
        let ahead = if position == usize::MAX { Vec::new() } else { self.prefetch.following(position + 1, Some(&call)) };
        let mut tail = vec![call];
        tail.extend(ahead.iter().cloned());
        let mut answers = self.send(tail)?.into_iter();
        let first = answers.next().ok_or(fmi2Status::fmi2Fatal)?;
        self.prefetch.ready = ahead.into_iter().zip(answers).collect();
        Ok(first)
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        match self.get(Call::GetReal(vrs.to_vec())) {
            Ok(Answer::Reals(s, v)) if v.len() == out.len() => {
                out.copy_from_slice(&v);
                fmi2Status(s)
            }
            Ok(a) => fmi2Status(a.status()).max(fmi2Status::fmi2Error),
            Err(s) => s,
        }
    }

    fn get_ints(&mut self, call: Call, out: &mut [i32]) -> fmi2Status {
        match self.get(call) {
            Ok(Answer::Ints(s, v)) if v.len() == out.len() => {
                out.copy_from_slice(&v);
                fmi2Status(s)
            }
            Ok(a) => fmi2Status(a.status()).max(fmi2Status::fmi2Error),
            Err(s) => s,
        }
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        self.get_ints(Call::GetInteger(vrs.to_vec()), out)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        self.get_ints(Call::GetBoolean(vrs.to_vec()), out)
    }

    /// Post `fmi2DoStep` (with the kept sets before it and the gets that followed the last
    /// step after it) without waiting: [`Proxy::finish_step`] collects it.
    pub fn post_step(&mut self, t: f64, h: f64) {
        self.terminated = None;
        let ahead = self.prefetch.step();
        let sets: Vec<&'static str> = self.pending.iter().map(Call::name).collect();
        let mut tail = vec![Call::DoStep { t, h }];
        tail.extend(ahead.iter().cloned());
        let calls = self.with_pending(tail);
        match self.post(&calls) {
            Ok(seq) => self.in_flight = Some((seq, ahead)),
            Err(_) => self.in_flight = None,
        }
        self.posted_sets = sets;
    }

    /// The status of the posted `fmi2DoStep`.
    pub fn finish_step(&mut self) -> fmi2Status {
        let Some((seq, ahead)) = self.in_flight.take() else { return fmi2Status::fmi2Fatal };
        let sets = std::mem::take(&mut self.posted_sets);
        let answers = match self.answers(seq).and_then(|a| self.after_sets(a, &sets)) {
            Ok(a) => a,
            Err(s) => return s,
        };
        let mut it = answers.into_iter();
        let status = it.next().map_or(fmi2Status::fmi2Fatal, |a| fmi2Status(a.status()));
        if status == fmi2Status::fmi2Discard {
            if let Some(Answer::Flag(q, v)) = it.next() {
                self.terminated = Some((q, v));
            }
        } else {
            self.prefetch.ready = ahead.into_iter().zip(it).collect();
        }
        status
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`: (status of the call, the value).
    pub fn terminated(&mut self) -> (fmi2Status, bool) {
        if let Some((q, v)) = self.terminated.take() {
            return (fmi2Status(q), v);
        }
        match self.send(vec![Call::Terminated]) {
            Ok(a) => match a.first() {
                Some(Answer::Flag(q, v)) => (fmi2Status(*q), *v),
                _ => (fmi2Status::fmi2Fatal, false),
            },
            Err(s) => (s, false),
        }
    }
}

impl Drop for Proxy {
    fn drop(&mut self) {
        self.timeout = Duration::from_secs(2);
        if let Some((seq, _)) = self.in_flight.take() {
            let _ = self.answers(seq);
        }
        if self.lost.is_none() {
            self.pending.clear();
            let _ = self.exchange(vec![Call::Quit]);
        }
        let end = Instant::now() + Duration::from_secs(2);
        loop {
            match self.child.try_wait() {
                Ok(Some(_)) | Err(_) => return,
                Ok(None) if Instant::now() >= end => {
                    let _ = self.child.kill();
                    let _ = self.child.wait();
                    return;
                }
                Ok(None) => std::thread::sleep(Duration::from_millis(1)),
            }
        }
    }
}
