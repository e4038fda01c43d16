//! The shared memory between the master and one FMU host process, and the only unsafe code of
//! the out-of-process hosting.
//!
//! One file mapped by both processes: a header of futex words, then a message area that belongs
//! to one side at a time. The master writes a request into the area and bumps `request`; the
//! host runs it, writes the reply into the area and sets `reply` to the request's number.
//! Whoever waits polls the word for a short while, yielding the core between looks (with more
//! busy processes than cores a waiter that burns its core starves the one it waits for: pure
//! spinning measured 350 times slower than yielding on two cores), and then sleeps on the word
//! with a futex
//! (process-shared: the mapping is a shared file mapping), announcing it in its `*_sleeps` word
//! so that the other side only pays for the wake-up syscall when someone sleeps.
//!
//! Ownership of the area follows the sequence numbers: the master touches it only between a
//! reply and its next request, the host only between a request and its reply; every copy goes
//! through raw pointers bracketed by SeqCst operations on the words.

use std::fs::File;
use std::sync::atomic::{AtomicU32, Ordering::SeqCst};
use std::time::{Duration, Instant};

use memmap2::MmapRaw;

/// Bytes of the message area (the file is sparse: only the pages a message touches are used).
pub const CAPACITY: usize = 8 << 20;
const HEADER: usize = 64;

#[repr(C)]
struct Header {
    /// Number of the last request the master posted.
    request: AtomicU32,
    /// Number of the last request the host answered.
    reply: AtomicU32,
    master_sleeps: AtomicU32,
    host_sleeps: AtomicU32,
    /// Bytes of the message in the area.
    len: AtomicU32,
}

/// One side's view of the mapping.
pub struct Channel {
    map: MmapRaw,
}

impl Channel {
    /// Size `file` for the channel and map it (the master's side, on a fresh file).
    pub fn create(file: &File) -> std::io::Result<Channel> {
        file.set_len((HEADER + CAPACITY) as u64)?;
        Channel::open(file)
    }

    /// Map a file the master created (the host's side).
    pub fn open(file: &File) -> std::io::Result<Channel> {
        let map = MmapRaw::map_raw(file)?;
        if map.len() < HEADER + CAPACITY {
            return Err(std::io::Error::other(format!("the channel file has {} bytes, expected {}", map.len(), HEADER + CAPACITY)));
        }
        Ok(Channel { map })
    }

    fn header(&self) -> &Header {
        // SAFETY: the mapping is page-aligned and longer than the header, whose fields are
        // atomics (any bit pattern is valid; both processes only use atomic operations on them).
        unsafe { &*(self.map.as_ptr() as *const Header) }
    }

    /// Copy `bytes` into the message area (the caller owns it: see the module docs).
    pub fn put(&self, bytes: &[u8]) -> Result<(), String> {
        if bytes.len() > CAPACITY {
            return Err(format!("a message of {} bytes does not fit the channel's {CAPACITY}", bytes.len()));
        }
        // SAFETY: the area starts HEADER bytes into the mapping and holds CAPACITY bytes; the
        // other process does not touch it until the next sequence number is published.
        unsafe { std::ptr::copy_nonoverlapping(bytes.as_ptr(), self.map.as_mut_ptr().add(HEADER), bytes.len()) };
        self.header().len.store(bytes.len() as u32, SeqCst);
        Ok(())
    }

    /// Copy the message in the area into `out`.
    pub fn take(&self, out: &mut Vec<u8>) -> Result<(), String> {
        let n = self.header().len.load(SeqCst) as usize;
        if n > CAPACITY {
            return Err(format!("the channel holds a message of {n} bytes, more than its {CAPACITY}"));
        }
        out.clear();
        out.reserve(n);
        // SAFETY: as in `put`; `out` has room for `n` bytes, which are initialised by the copy.
        unsafe {
            std::ptr::copy_nonoverlapping(self.map.as_ptr().add(HEADER), out.as_mut_ptr(), n);
            out.set_len(n);
        }
        Ok(())
    }

    /// The master: publish the request in the area; returns its number.
    pub fn post(&self) -> u32 {
        let h = self.header();
        let seq = h.request.load(SeqCst).wrapping_add(1);
        h.request.store(seq, SeqCst);
        if h.host_sleeps.load(SeqCst) != 0 {
            futex_wake(&h.request);
        }
        seq
    }

    /// The master: wait up to `slice` (spinning for `spin` first) for the reply to `seq`.
    pub fn wait_reply(&self, seq: u32, spin: Duration, slice: Duration) -> bool {
        let h = self.header();
        wait_for(&h.reply, |v| v == seq, &h.master_sleeps, spin, slice)
    }

    /// The host: wait up to `slice` (spinning for `spin` first) for a request after `last`.
    pub fn wait_request(&self, last: u32, spin: Duration, slice: Duration) -> Option<u32> {
        let h = self.header();
        wait_for(&h.request, |v| v != last, &h.host_sleeps, spin, slice).then(|| h.request.load(SeqCst))
    }

    /// The host: publish the reply in the area to request `seq`.
    pub fn answer(&self, seq: u32) {
        let h = self.header();
        h.reply.store(seq, SeqCst);
        if h.master_sleeps.load(SeqCst) != 0 {
            futex_wake(&h.reply);
        }
    }
}

/// Wait until `done(word)`: spin for `spin`, then sleep on the word in slices until `slice` is
/// over. Returns whether it is done.
fn wait_for(word: &AtomicU32, done: impl Fn(u32) -> bool, sleeps: &AtomicU32, spin: Duration, slice: Duration) -> bool {
    let start = Instant::now();
    let mut k = 0u32;
    loop {
        let v = word.load(SeqCst);
        if done(v) {
            return true;
        }
        k = k.wrapping_add(1);
        if k % 16 == 0 && start.elapsed() >= spin {
            break;
        }
        // on a machine with fewer cores than busy processes a spinning waiter must let the
        // others run: yield rather than burn the core
        std::thread::yield_now();
    }
    loop {
        let v = word.load(SeqCst);
        if done(v) {
            return true;
        }
        let left = slice.saturating_sub(start.elapsed());
        if left.is_zero() {
            return false;
        }
        sleeps.store(1, SeqCst);
        if word.load(SeqCst) == v {
            futex_wait(word, v, left);
        }
        sleeps.store(0, SeqCst);
    }
}

fn futex_wait(word: &AtomicU32, expected: u32, timeout: Duration) {
    let ts = libc::timespec { tv_sec: timeout.as_secs() as libc::time_t, tv_nsec: timeout.subsec_nanos() as libc::c_long };
    // SAFETY: FUTEX_WAIT on a word of a shared mapping (not FUTEX_PRIVATE: the other process
    // wakes it) with a relative timeout; the kernel only reads the word and the timespec.
    unsafe { libc::syscall(libc::SYS_futex, word.as_ptr(), libc::FUTEX_WAIT, expected, &ts as *const libc::timespec, 0usize, 0u32) };
}

fn futex_wake(word: &AtomicU32) {
    // SAFETY: FUTEX_WAKE on a word of the shared mapping; no memory is written.
    unsafe { libc::syscall(libc::SYS_futex, word.as_ptr(), libc::FUTEX_WAKE, i32::MAX, 0usize, 0usize, 0u32) };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_request_and_its_reply_cross_between_two_mappings_of_one_file() {
        let file = tempfile::tempfile().unwrap();
        let master = Channel::create(&file).unwrap();
        let host = Channel::open(&file).unwrap();
        let t = std::thread::spawn(move || {
            let mut buf = Vec::new();
            let mut last = 0;
            for _ in 0..1000 {
                let seq = loop {
                    if let Some(s) = host.wait_request(last, Duration::from_micros(20), Duration::from_millis(50)) {
                        break s;
                    }
                };
                host.take(&mut buf).unwrap();
                buf.reverse();
                host.put(&buf).unwrap();
                host.answer(seq);
                last = seq;
            }
        });
        let mut buf = Vec::new();
        for k in 0..1000u32 {
            master.put(&k.to_le_bytes()).unwrap();
            let seq = master.post();
            // alternate spinning and sleeping waits so both paths run
            let spin = if k % 2 == 0 { Duration::from_micros(50) } else { Duration::ZERO };
            while !master.wait_reply(seq, spin, Duration::from_millis(50)) {}
            master.take(&mut buf).unwrap();
            let mut want = k.to_le_bytes().to_vec();
            want.reverse();
            assert_eq!(buf, want);
        }
        t.join().unwrap();
        assert!(master.put(&vec![0; CAPACITY + 1]).is_err());
    }

    #[test]
    fn a_wait_without_an_answer_ends_after_its_slice() {
        let file = tempfile::tempfile().unwrap();
        let master = Channel::create(&file).unwrap();
        let t0 = Instant::now();
        assert!(!master.wait_reply(1, Duration::from_micros(10), Duration::from_millis(30)));
        let waited = t0.elapsed();
        assert!(waited >= Duration::from_millis(30) && waited < Duration::from_secs(2), "{waited:?}");
    }
}
