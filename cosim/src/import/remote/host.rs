//! The FMU host: the process that loads one FMU and makes the FMI calls the master sends over
//! the channel (`quadsim fmu-host CHANNEL`, or `python -m quadsim._fmu_host CHANNEL`). It ends on
//! `Quit`, when the master's process is gone (checked once a second while idle), or by dying
//! with the FMU — which is what it is for.

use std::path::Path;
use std::time::Duration;

use fmi2_sys::fmi2Status;

use super::channel::Channel;
use super::protocol::{goes_on, Answer, Call, Reply};
use crate::import::ffi::{Binary, Component, LogEnv};
use crate::logging::LogBook;

/// How long the host spins for the next request before it sleeps.
const SPIN: Duration = Duration::from_micros(20);

struct Served {
    channel: Channel,
    parent: u32,
    last: u32,
    inbox: Vec<u8>,
}

impl Served {
    /// The next request, or None when the master's process is gone.
    fn next(&mut self) -> Result<Option<Vec<Call>>, String> {
        loop {
            if let Some(seq) = self.channel.wait_request(self.last, SPIN, Duration::from_secs(1)) {
                self.last = seq;
                self.channel.take(&mut self.inbox)?;
                return bincode::deserialize(&self.inbox).map(Some).map_err(|e| format!("a request the host cannot read: {e}"));
            }
            if std::os::unix::process::parent_id() != self.parent {
                return Ok(None);
            }
        }
    }

    fn answer(&mut self, reply: &Reply) -> Result<(), String> {
        let bytes = bincode::serialize(reply).map_err(|e| e.to_string())?;
        self.channel.put(&bytes)?;
        self.channel.answer(self.last);
        Ok(())
    }
}

/// Serve the FMU the master names in its first request, on the channel file `path`.
pub fn serve(path: &Path) -> Result<(), String> {
    let file = std::fs::OpenOptions::new().read(true).write(true).open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let channel = Channel::open(&file).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut s = Served { channel, parent: std::os::unix::process::parent_id(), last: 0, inbox: Vec::new() };
    let Some(first) = s.next()? else { return Ok(()) };
    let Some(Call::Open { binary, instance, guid, resources }) = first.into_iter().next() else {
        return s.answer(&Reply { answers: vec![Answer::Opened(Err("the first request must open the FMU".into()))], ..Reply::default() });
    };
    let lib = match Binary::load_checked(&binary) {
        Ok(b) => b,
        Err(e) => return s.answer(&Reply { answers: vec![Answer::Opened(Err(e))], ..Reply::default() }),
    };
    let mut comp = match lib.instantiate(&instance, &guid, &resources, LogEnv::new(LogBook::forwarding(&instance))) {
        Ok(c) => c,
        Err((e, log)) => {
            let (logs, dropped_logs) = log.with(|b| b.take_forwarded());
            return s.answer(&Reply { answers: vec![Answer::Opened(Err(e))], logs, dropped_logs });
        }
    };
    s.answer(&Reply { answers: vec![Answer::Opened(Ok(()))], ..Reply::default() })?;
    while let Some(calls) = s.next()? {
        let (answers, quit) = run(&mut comp, calls);
        let (logs, dropped_logs) = comp.log.with(|b| b.take_forwarded());
        if quit {
            drop(comp);
            return s.answer(&Reply { answers, logs, dropped_logs });
        }
        s.answer(&Reply { answers, logs, dropped_logs })?;
    }
    Ok(())
}

/// Make the calls in order, up to the first that fails; `true` when the master said quit.
fn run(comp: &mut Component<'_>, calls: Vec<Call>) -> (Vec<Answer>, bool) {
    let mut answers = Vec::with_capacity(calls.len());
    for call in calls {
        let a = match call {
            Call::Open { .. } => Answer::Opened(Err("the FMU is open already".into())),
            Call::SetupExperiment { start, stop } => Answer::Status(comp.setup_experiment(start, stop).0),
            Call::EnterInitializationMode => Answer::Status(comp.enter_initialization_mode().0),
            Call::ExitInitializationMode => Answer::Status(comp.exit_initialization_mode().0),
            Call::Terminate => Answer::Status(comp.terminate().0),
            Call::Reset => Answer::Status(comp.reset().0),
            Call::SetReal(vrs, v) if vrs.len() == v.len() => Answer::Status(comp.set_real(&vrs, &v).0),
            Call::SetInteger(vrs, v) if vrs.len() == v.len() => Answer::Status(comp.set_integer(&vrs, &v).0),
            Call::SetBoolean(vrs, v) if vrs.len() == v.len() => Answer::Status(comp.set_boolean(&vrs, &v).0),
            Call::SetReal(..) | Call::SetInteger(..) | Call::SetBoolean(..) => Answer::Status(fmi2Status::fmi2Error.0),
            Call::GetReal(vrs) => {
                let mut out = vec![0.0; vrs.len()];
                let st = comp.get_real(&vrs, &mut out);
                Answer::Reals(st.0, out)
            }
            Call::GetInteger(vrs) => {
                let mut out = vec![0; vrs.len()];
                let st = comp.get_integer(&vrs, &mut out);
                Answer::Ints(st.0, out)
            }
            Call::GetBoolean(vrs) => {
                let mut out = vec![0; vrs.len()];
                let st = comp.get_boolean(&vrs, &mut out);
                Answer::Ints(st.0, out)
            }
            Call::DoStep { t, h } => {
                let st = comp.do_step(t, h);
                answers.push(Answer::Status(st.0));
                if st == fmi2Status::fmi2Discard {
                    let (q, v) = comp.terminated();
                    answers.push(Answer::Flag(q.0, v));
                }
                if goes_on(st.0) {
                    continue;
                }
                break;
            }
            Call::Terminated => {
                let (q, v) = comp.terminated();
                Answer::Flag(q.0, v)
            }
            Call::Quit => {
                answers.push(Answer::Status(0));
                return (answers, true);
            }
        };
        let go = goes_on(a.status());
        answers.push(a);
        if !go {
            break;
        }
    }
    (answers, false)
}
