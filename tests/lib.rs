//! Helpers for the cross-crate tests: load a built FMU library with the master's own loader
//! (`cosim::import::Binary`, every function resolved at load) and call its FMI 2.0 functions
//! as a master would.
//!
//! The libraries come from `cargo build --release` (the README's test command builds them
//! first); `QUADSIM_LIB_DIR` overrides where they are looked for.
#![allow(clippy::missing_safety_doc)]
// The FMU-state handles the helpers pass on are the FMU's own opaque tokens: the FMU, not the
// helper, dereferences them (and checks them, which is what some tests exercise).
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use std::ffi::{c_void, CStr, CString};
use std::os::raw::{c_char, c_int};
use std::path::PathBuf;
use std::sync::Mutex;

use cosim::import::{Api, Binary};
use fmi2_export::types::*;

/// A logger with its arguments declared: what our FMUs pass after the format (always `"%s"`,
/// then the message).
pub type Logger = unsafe extern "C" fn(*mut c_void, fmi2String, c_int, fmi2String, fmi2String, fmi2String);

/// The callbacks of an instance: `logger` with `env` as its environment, no allocator.
pub fn callbacks(logger: Logger, env: *mut c_void) -> Box<fmi2CallbackFunctions> {
    Box::new(fmi2CallbackFunctions {
        // SAFETY: a variadic logger called with `"%s"` and one string receives exactly the
        // arguments `Logger` declares, in the registers the C calling convention gives them.
        logger: Some(unsafe {
            std::mem::transmute::<Logger, unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...)>(logger)
        }),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: env,
    })
}

pub fn lib_dir() -> PathBuf {
    std::env::var_os("QUADSIM_LIB_DIR").map(PathBuf::from).unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/release"))
}

/// Messages the FMU logged: (status, category, format, message).
pub type LogBook = Mutex<Vec<(i32, String, String, String)>>;

/// The logger is C-variadic; Rust cannot define variadic functions on stable. On x86-64
/// System V (and AArch64 Linux) a call through a variadic pointer passes these pointer and
/// integer arguments exactly like a non-variadic call, so a six-argument function receives
/// the `"%s"` format and the message. The tests assert that the format is `"%s"`.
unsafe extern "C" fn record(env: *mut c_void, _name: fmi2String, status: c_int, category: fmi2String, fmt: fmi2String, msg: fmi2String) {
    let s = |p: *const c_char| if p.is_null() { String::new() } else { unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned() };
    let book = unsafe { &*(env as *const LogBook) };
    book.lock().unwrap().push((status, s(category), s(fmt), s(msg)));
}

pub struct Fmu {
    binary: Binary,
    pub identifier: String,
    pub guid: String,
}

pub struct Instance<'a> {
    fmu: &'a Fmu,
    pub c: fmi2Component,
    pub log: Box<LogBook>,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl Fmu {
    /// Load `lib<identifier>.so`; a binary that lacks one of the 34 functions is refused here.
    pub fn load(identifier: &str, guid: String) -> Fmu {
        let path = lib_dir().join(format!("lib{identifier}.so"));
        assert!(path.exists(), "{} is missing: run `cargo build --release` first (the README's test command does)", path.display());
        let binary = Binary::load(&path).unwrap_or_else(|e| panic!("{e}"));
        Fmu { binary, identifier: identifier.into(), guid }
    }

    /// The 34 functions, to call with arguments of the test's choosing.
    pub fn api(&self) -> &Api {
        self.binary.api()
    }

    pub fn instantiate(&self, name: &str, guid: &str) -> Instance<'_> {
        self.instantiate_bytes(name.as_bytes(), guid)
    }

    /// [`Fmu::instantiate`] with an instance name of any bytes (not UTF-8 included).
    pub fn instantiate_bytes(&self, name: &[u8], guid: &str) -> Instance<'_> {
        let log: Box<LogBook> = Box::default();
        let callbacks = callbacks(record, &*log as *const LogBook as *mut c_void);
        let n = CString::new(name.to_vec()).unwrap();
        let g = CString::new(guid).unwrap();
        let res = CString::new("file:///tmp/resources").unwrap();
        let c = unsafe { (self.api().instantiate)(n.as_ptr(), FMI2_COSIMULATION, g.as_ptr(), res.as_ptr(), &*callbacks, 0, 0) };
        Instance { fmu: self, c, log, _callbacks: callbacks }
    }
}

impl Instance<'_> {
    pub fn messages(&self) -> Vec<String> {
        self.log.lock().unwrap().iter().map(|m| m.3.clone()).collect()
    }
    pub fn formats_are_percent_s(&self) -> bool {
        self.log.lock().unwrap().iter().all(|m| m.2 == "%s")
    }
    fn call0(&self, f: unsafe extern "C" fn(fmi2Component) -> fmi2Status) -> fmi2Status {
        unsafe { f(self.c) }
    }
    pub fn setup(&self, t0: f64) -> fmi2Status {
        let f = self.fmu.api().setup_experiment;
        unsafe { f(self.c, 0, 0.0, t0, 0, 0.0) }
    }
    pub fn enter_init(&self) -> fmi2Status {
        self.call0(self.fmu.api().enter_initialization_mode)
    }
    pub fn exit_init(&self) -> fmi2Status {
        self.call0(self.fmu.api().exit_initialization_mode)
    }
    pub fn terminate(&self) -> fmi2Status {
        self.call0(self.fmu.api().terminate)
    }
    pub fn reset(&self) -> fmi2Status {
        self.call0(self.fmu.api().reset)
    }
    pub fn initialize(&self, reals: &[(u32, f64)]) {
        assert_eq!(self.setup(0.0), fmi2Status::fmi2OK);
        assert_eq!(self.set_reals(reals), fmi2Status::fmi2OK);
        assert_eq!(self.enter_init(), fmi2Status::fmi2OK);
        assert_eq!(self.exit_init(), fmi2Status::fmi2OK, "{:?}", self.messages());
    }
    pub fn set_reals(&self, reals: &[(u32, f64)]) -> fmi2Status {
        let f = self.fmu.api().set_real;
        let vr: Vec<u32> = reals.iter().map(|r| r.0).collect();
        let v: Vec<f64> = reals.iter().map(|r| r.1).collect();
        unsafe { f(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn get_reals(&self, vr: &[u32]) -> Result<Vec<f64>, fmi2Status> {
        let f = self.fmu.api().get_real;
        let mut v = vec![0.0; vr.len()];
        match unsafe { f(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) } {
            fmi2Status::fmi2OK => Ok(v),
            s => Err(s),
        }
    }
    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        let f = self.fmu.api().do_step;
        unsafe { f(self.c, t, h, 1) }
    }
    pub fn get_state(&self) -> fmi2FMUstate {
        let f = self.fmu.api().get_fmu_state;
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { f(self.c, &mut s) }, fmi2Status::fmi2OK);
        s
    }
    pub fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        let f = self.fmu.api().set_fmu_state;
        unsafe { f(self.c, s) }
    }
    pub fn free_state(&self, mut s: fmi2FMUstate) {
        let f = self.fmu.api().free_fmu_state;
        assert_eq!(unsafe { f(self.c, &mut s) }, fmi2Status::fmi2OK);
        assert!(s.is_null());
    }
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let size_f = self.fmu.api().serialized_fmu_state_size;
        let ser = self.fmu.api().serialize_fmu_state;
        let mut n = 0;
        assert_eq!(unsafe { size_f(self.c, s, &mut n) }, fmi2Status::fmi2OK);
        let mut buf = vec![0u8; n];
        assert_eq!(unsafe { ser(self.c, s, buf.as_mut_ptr() as *mut c_char, n) }, fmi2Status::fmi2OK);
        buf
    }
    pub fn setup_with_stop(&self, t0: f64, stop: f64) -> fmi2Status {
        let f = self.fmu.api().setup_experiment;
        unsafe { f(self.c, 0, 0.0, t0, 1, stop) }
    }
    /// `fmi2GetBooleanStatus(fmi2Terminated)`.
    pub fn terminated_status(&self) -> fmi2Status {
        let f = self.fmu.api().get_boolean_status;
        let mut v = 0;
        unsafe { f(self.c, FMI2_TERMINATED, &mut v) }
    }
    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_time_status(&self) -> fmi2Status {
        let f = self.fmu.api().get_real_status;
        let mut v = 0.0;
        unsafe { f(self.c, FMI2_LAST_SUCCESSFUL_TIME, &mut v) }
    }
    /// `fmi2GetString` with no variables.
    pub fn get_no_strings(&self) -> fmi2Status {
        let f = self.fmu.api().get_string;
        unsafe { f(self.c, std::ptr::null(), 0, std::ptr::null_mut()) }
    }
    pub fn deserialize(&self, bytes: &[u8]) -> Result<fmi2FMUstate, fmi2Status> {
        let f = self.fmu.api().deserialize_fmu_state;
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        match unsafe { f(self.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut s) } {
            fmi2Status::fmi2OK => Ok(s),
            e => Err(e),
        }
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        if !self.c.is_null() {
            let f = self.fmu.api().free_instance;
            unsafe { f(self.c) };
        }
    }
}

/// Every FMU of the catalog packed from the built libraries into `target/test-fmus` (once per
/// test process).
pub fn packed_fmus() -> PathBuf {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/test-fmus").join(format!("{}", std::process::id()));
        for e in bundle::catalog::all() {
            bundle::pack::pack_one(&e, &lib_dir(), &dir).unwrap_or_else(|e| panic!("{e}"));
        }
        dir
    })
    .clone()
}

/// Copy the zip `src` to `dst`, passing each entry through `edit` (return None to drop it), then
/// append `extra` entries.
pub fn rewrite_fmu(src: &std::path::Path, dst: &std::path::Path, mut edit: impl FnMut(&str, Vec<u8>) -> Option<(String, Vec<u8>)>, extra: &[(&str, &[u8])]) {
    use std::io::{Read, Write};
    let mut a = zip::ZipArchive::new(std::fs::File::open(src).unwrap()).unwrap();
    let mut w = zip::ZipWriter::new(std::fs::File::create(dst).unwrap());
    let opts = zip::write::SimpleFileOptions::default();
    for i in 0..a.len() {
        let mut f = a.by_index(i).unwrap();
        let name = f.name().to_string();
        let mut bytes = Vec::new();
        f.read_to_end(&mut bytes).unwrap();
        if let Some((n, b)) = edit(&name, bytes) {
            w.start_file(n, opts).unwrap();
            w.write_all(&b).unwrap();
        }
    }
    for (n, b) in extra {
        w.start_file(*n, opts).unwrap();
        w.write_all(b).unwrap();
    }
    w.finish().unwrap();
}

/// Isolated FMUs hosted by the built `quadsim` executable (`quadsim fmu-host`), as the CLI does.
pub fn hosting() -> cosim::import::remote::Hosting {
    let host = cosim::import::remote::Host { program: lib_dir().join("quadsim"), args: vec![cosim::import::remote::SUBCOMMAND.into()] };
    cosim::import::remote::Hosting { host: Some(host), ..Default::default() }
}

/// The hand-written C FMU `tests/fixtures/faulty.c`, compiled with the system C compiler and
/// packed into `dir/faulty.fmu`.
pub fn faulty_fmu(dir: &std::path::Path) -> PathBuf {
    faulty_fmu_with(dir, "faulty.fmu", &[])
}

/// [`faulty_fmu`] compiled with extra C defines (e.g. `-DOMIT_DOSTEP`) into `dir/file`.
pub fn faulty_fmu_with(dir: &std::path::Path, file: &str, defines: &[&str]) -> PathBuf {
    let fixtures = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fixtures");
    let so = dir.join(format!("{file}.so"));
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let status = std::process::Command::new(&cc)
        .args(["-shared", "-fPIC", "-O1"])
        .args(defines)
        .arg("-o")
        .arg(&so)
        .arg(fixtures.join("faulty.c"))
        .status()
        .unwrap_or_else(|e| panic!("cannot run the C compiler '{cc}' (needed for the faulty test FMU): {e}"));
    assert!(status.success(), "compiling faulty.c failed");
    let fmu = dir.join(file);
    let xml = std::fs::read(fixtures.join("faulty.xml")).unwrap();
    let bin = std::fs::read(&so).unwrap();
    let empty = dir.join("empty.zip");
    zip::ZipWriter::new(std::fs::File::create(&empty).unwrap()).finish().unwrap();
    rewrite_fmu(&empty, &fmu, |_, _| None, &[("modelDescription.xml", &xml), ("binaries/linux64/faulty.so", &bin)]);
    fmu
}

/// The open-loop bench of the master tests as scenario TOML: `head` (name, stop, ...), then the
/// plant (from z0 = 1 m) and the motors, their rotor speeds connected, then `tail` (inputs,
/// more instances).
pub fn open_loop_toml(head: &str, tail: &str) -> String {
    format!(
        r#"{head}
[[fmu]]
name = "plant"
path = "quadrotor.fmu"
parameters = {{ z0 = 1.0 }}
[[fmu]]
name = "motors"
path = "motors.fmu"
[[connection]]
from = "motors"
to = "plant"
variables = ["omega[1]", "omega[2]", "omega[3]", "omega[4]"]
{tail}
"#
    )
}
