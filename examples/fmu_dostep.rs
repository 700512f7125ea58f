//! Steps any Co-Simulation FMU through its own binary, for counting what one
//! `fmi2DoStep` / `fmi3DoStep` costs under
//! `valgrind --tool=callgrind --toggle-collect=fmi2DoStep` (or `fmi3DoStep`),
//! the same way for an FMU of this project and for one built by someone else
//! (the Reference FMUs beside their fmukit ports: `scripts/bench_exporter.sh`).
//!
//! `fmu_dostep FMU {2|3} STEPS [STEP_SIZE]` unzips the FMU, loads
//! `binaries/linux64/<id>.so` (FMI 2.0) or `binaries/x86_64-linux/<id>.so`
//! (FMI 3.0), instantiates it for Co-Simulation with the description's GUID or
//! instantiation token and its `resources/` folder, and runs its
//! `DefaultExperiment` (start and stop time, both given to the FMU) with
//! communication steps of its `stepSize` — or of `STEP_SIZE` where the
//! description has none — again and again, each run on a fresh instance,
//! until at least `STEPS` steps are taken. (Not `fmi2Reset` / `fmi3Reset`:
//! after the Reference FMUs' Stair v0.0.39 asked to terminate, the reset
//! instance asks again at its first step.) A run also ends
//! where the FMU asks to end the simulation (the Reference FMUs' Stair
//! does at 9 s of 10: `fmi2Discard` with `fmi2Terminated` true, or
//! `terminateSimulation` of `fmi3DoStep`), as fmpy ends it; that call is
//! counted. It prints how many `doStep` calls it made, so that the collected
//! instructions divided by it are the cost of one. Every other call must
//! return OK; no variable is set (the start values of the description).

use libloading::{Library, Symbol};
use quick_xml::events::Event;
use quick_xml::{Reader, XmlVersion};
use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::ptr::{null, null_mut};

/// The parts of `modelDescription.xml` this driver needs.
struct Description {
    token: String,
    model_identifier: String,
    start_time: f64,
    stop_time: f64,
    step_size: Option<f64>,
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 4 {
        fail("usage: fmu_dostep FMU {2|3} STEPS [STEP_SIZE]");
    }
    let fmu = Path::new(&args[1]);
    let edition = &args[2];
    let wanted: u64 = args[3].parse().unwrap_or_else(|_| fail("STEPS must be a whole number"));
    let dir = std::env::temp_dir().join(format!("fmu_dostep-{}", std::process::id()));
    unpack(fmu, &dir);
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap_or_else(|e| fail(&e.to_string()));
    let d = describe(&xml);
    let h = d.step_size.or_else(|| args.get(4).map(|s| s.parse().unwrap_or_else(|_| fail("bad STEP_SIZE"))));
    let h = h.unwrap_or_else(|| fail("the description has no DefaultExperiment stepSize: give STEP_SIZE"));
    let per_run = ((d.stop_time - d.start_time) / h).round() as u64;
    if per_run == 0 {
        fail("the default experiment is shorter than one step");
    }
    let platform = if edition == "2" { "linux64" } else { "x86_64-linux" };
    let binary = dir.join("binaries").join(platform).join(format!("{}.so", d.model_identifier));
    // SAFETY: loading runs the library's initialisers: this is the FMU we were asked to step.
    let library = unsafe { Library::new(&binary) }.unwrap_or_else(|e| fail(&format!("{}: {e}", binary.display())));
    let resources = dir.join("resources");
    let Runs { steps, runs, ended_by_fmu } = match edition.as_str() {
        "2" => run_fmi2(&library, &d, &resources, h, per_run, wanted),
        "3" => run_fmi3(&library, &d, &resources, h, per_run, wanted),
        _ => fail("the edition is 2 or 3"),
    };
    drop(library);
    let _ = std::fs::remove_dir_all(&dir);
    println!(
        "{steps} doSteps: {runs} runs of up to {per_run} steps of {h} s from {} to {} s, {ended_by_fmu} ended early by the FMU",
        d.start_time, d.stop_time
    );
}

/// What the runs of one instance came to.
struct Runs {
    steps: u64,
    runs: u64,
    /// Runs that the FMU ended before the stop time (it asked to terminate).
    ended_by_fmu: u64,
}

fn fail(message: &str) -> ! {
    eprintln!("fmu_dostep: {message}");
    std::process::exit(2)
}

fn unpack(fmu: &Path, dir: &Path) {
    let _ = std::fs::remove_dir_all(dir);
    let file = std::fs::File::open(fmu).unwrap_or_else(|e| fail(&format!("{}: {e}", fmu.display())));
    zip::ZipArchive::new(file)
        .and_then(|mut archive| archive.extract(dir))
        .unwrap_or_else(|e| fail(&format!("cannot unzip {}: {e}", fmu.display())));
}

fn describe(xml: &str) -> Description {
    let mut reader = Reader::from_str(xml);
    let mut d = Description {
        token: String::new(),
        model_identifier: String::new(),
        start_time: 0.0,
        stop_time: f64::NAN,
        step_size: None,
    };
    loop {
        match reader.read_event() {
            Ok(Event::Start(e)) | Ok(Event::Empty(e)) => {
                let mut attrs = HashMap::new();
                for a in e.attributes().flatten() {
                    if let Ok(v) = a.normalized_value(XmlVersion::Implicit1_0) {
                        attrs.insert(a.key.as_ref().to_string(), v.into_owned());
                    }
                }
                let number = |k: &str| attrs.get(k).map(|v| v.parse::<f64>().unwrap_or_else(|_| fail("bad number")));
                match e.local_name().as_ref() {
                    "fmiModelDescription" => {
                        d.token = attrs.get("guid").or(attrs.get("instantiationToken")).cloned().unwrap_or_default()
                    }
                    "CoSimulation" => d.model_identifier = attrs.get("modelIdentifier").cloned().unwrap_or_default(),
                    "DefaultExperiment" => {
                        d.start_time = number("startTime").unwrap_or(0.0);
                        d.stop_time = number("stopTime").unwrap_or(f64::NAN);
                        d.step_size = number("stepSize");
                    }
                    _ => {}
                }
            }
            Ok(Event::Eof) => break,
            Err(e) => fail(&format!("modelDescription.xml: {e}")),
            _ => {}
        }
    }
    if d.model_identifier.is_empty() {
        fail("the FMU has no Co-Simulation interface");
    }
    if !d.stop_time.is_finite() {
        fail("the description has no DefaultExperiment stopTime");
    }
    d
}

fn check(what: &str, status: c_int) {
    if status != 0 {
        fail(&format!("{what} returned status {status}"));
    }
}

fn text(p: *const c_char) -> String {
    if p.is_null() {
        return String::new();
    }
    // SAFETY: the FMU passes NUL-terminated strings.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

/// Looks up one exported function of the FMU's binary.
fn symbol<'l, T>(library: &'l Library, name: &str) -> Symbol<'l, T> {
    // SAFETY: each `T` below is the function type the standard's header gives `name`.
    unsafe { library.get(name.as_bytes()) }.unwrap_or_else(|e| fail(&format!("{name}: {e}")))
}

// ---- FMI 2.0 (FMI 2.0.5 §2.1.5 and §4.2) ---------------------------------------------------

#[repr(C)]
struct CallbackFunctions {
    logger: extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, *const c_char),
    allocate_memory: unsafe extern "C" fn(usize, usize) -> *mut c_void,
    free_memory: unsafe extern "C" fn(*mut c_void),
    step_finished: *const c_void,
    component_environment: *mut c_void,
}

extern "C" {
    // From the C library every Rust program on Linux links.
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(ptr: *mut c_void);
}

/// fmi2's logger is C-variadic, which Rust cannot define; on x86-64 a call
/// through the variadic type reaches this function with its fixed arguments
/// unchanged. The Reference FMUs pass the formatted message as the format
/// (five arguments), this project's FMUs `"%s"` and the message (six): the
/// sixth is read only in the second case.
extern "C" fn fmi2_logger(
    _: *mut c_void,
    name: *const c_char,
    status: c_int,
    _: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    if status >= 2 {
        let format = text(format);
        let message = if format == "%s" { text(message) } else { format };
        eprintln!("[{}] {message}", text(name));
    }
}

type Fmi2Instantiate = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const CallbackFunctions,
    c_int,
    c_int,
) -> *mut c_void;
type Fmi2Setup = unsafe extern "C" fn(*mut c_void, c_int, f64, f64, c_int, f64) -> c_int;
type Fmi2Call = unsafe extern "C" fn(*mut c_void) -> c_int;
type Fmi2DoStep = unsafe extern "C" fn(*mut c_void, f64, f64, c_int) -> c_int;
type Fmi2Free = unsafe extern "C" fn(*mut c_void);
type Fmi2GetBooleanStatus = unsafe extern "C" fn(*mut c_void, c_int, *mut c_int) -> c_int;
/// `fmi2Discard` and `fmi2Terminated` (fmi2FunctionTypes.h).
const FMI2_DISCARD: c_int = 2;
const FMI2_TERMINATED: c_int = 3;

fn run_fmi2(library: &Library, d: &Description, resources: &Path, h: f64, per_run: u64, wanted: u64) -> Runs {
    let instantiate: Symbol<Fmi2Instantiate> = symbol(library, "fmi2Instantiate");
    let setup: Symbol<Fmi2Setup> = symbol(library, "fmi2SetupExperiment");
    let enter: Symbol<Fmi2Call> = symbol(library, "fmi2EnterInitializationMode");
    let exit: Symbol<Fmi2Call> = symbol(library, "fmi2ExitInitializationMode");
    let do_step: Symbol<Fmi2DoStep> = symbol(library, "fmi2DoStep");
    let free_instance: Symbol<Fmi2Free> = symbol(library, "fmi2FreeInstance");
    let boolean_status: Symbol<Fmi2GetBooleanStatus> = symbol(library, "fmi2GetBooleanStatus");
    let callbacks = CallbackFunctions {
        logger: fmi2_logger,
        allocate_memory: calloc,
        free_memory: free,
        step_finished: null(),
        component_environment: null_mut(),
    };
    let name = CString::new("dostep").unwrap();
    let token = CString::new(d.token.as_str()).unwrap();
    let location = CString::new(format!("file://{}", absolute(resources).display())).unwrap();
    let mut r = Runs { steps: 0, runs: 0, ended_by_fmu: 0 };
    // SAFETY: the calls follow FMI 2.0's Co-Simulation state machine with valid arguments.
    unsafe {
        while r.steps < wanted {
            let c = instantiate(name.as_ptr(), 1, token.as_ptr(), location.as_ptr(), &callbacks, 0, 0);
            if c.is_null() {
                fail("fmi2Instantiate returned NULL");
            }
            r.runs += 1;
            check("fmi2SetupExperiment", setup(c, 0, 0.0, d.start_time, 1, d.stop_time));
            check("fmi2EnterInitializationMode", enter(c));
            check("fmi2ExitInitializationMode", exit(c));
            for n in 0..per_run {
                let t = d.start_time + n as f64 * h;
                let status = do_step(c, t, h, 1);
                r.steps += 1;
                if status == FMI2_DISCARD {
                    let mut terminated = 0;
                    check("fmi2GetBooleanStatus(fmi2Terminated)", boolean_status(c, FMI2_TERMINATED, &mut terminated));
                    if terminated == 0 {
                        fail(&format!("fmi2DoStep returned fmi2Discard at t = {t} without fmi2Terminated"));
                    }
                    r.ended_by_fmu += 1;
                    break;
                }
                check("fmi2DoStep", status);
            }
            free_instance(c);
        }
    }
    r
}

// ---- FMI 3.0 (FMI 3.0.2 §2.3.1 and §4.2) ---------------------------------------------------

extern "C" fn fmi3_logger(_: *mut c_void, status: c_int, _: *const c_char, message: *const c_char) {
    if status >= 2 {
        eprintln!("{}", text(message));
    }
}

type Fmi3Instantiate = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    bool,
    bool,
    bool,
    bool,
    *const u32,
    usize,
    *mut c_void,
    Option<extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char)>,
    *const c_void,
) -> *mut c_void;
type Fmi3Enter = unsafe extern "C" fn(*mut c_void, bool, f64, f64, bool, f64) -> c_int;
type Fmi3Call = unsafe extern "C" fn(*mut c_void) -> c_int;
type Fmi3DoStep = unsafe extern "C" fn(*mut c_void, f64, f64, bool, *mut bool, *mut bool, *mut bool, *mut f64) -> c_int;
type Fmi3Free = unsafe extern "C" fn(*mut c_void);

fn run_fmi3(library: &Library, d: &Description, resources: &Path, h: f64, per_run: u64, wanted: u64) -> Runs {
    let instantiate: Symbol<Fmi3Instantiate> = symbol(library, "fmi3InstantiateCoSimulation");
    let enter: Symbol<Fmi3Enter> = symbol(library, "fmi3EnterInitializationMode");
    let exit: Symbol<Fmi3Call> = symbol(library, "fmi3ExitInitializationMode");
    let do_step: Symbol<Fmi3DoStep> = symbol(library, "fmi3DoStep");
    let free_instance: Symbol<Fmi3Free> = symbol(library, "fmi3FreeInstance");
    let name = CString::new("dostep").unwrap();
    let token = CString::new(d.token.as_str()).unwrap();
    // FMI 3.0.2 §2.3.1: the resource path is absolute and ends with a separator.
    let path = CString::new(format!("{}/", absolute(resources).display())).unwrap();
    let mut r = Runs { steps: 0, runs: 0, ended_by_fmu: 0 };
    // SAFETY: the calls follow FMI 3.0's Co-Simulation state machine with valid arguments;
    // no event mode, no early return, no intermediate update.
    unsafe {
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        while r.steps < wanted {
            let c = instantiate(
                name.as_ptr(),
                token.as_ptr(),
                path.as_ptr(),
                false,
                false,
                false,
                false,
                null(),
                0,
                null_mut(),
                Some(fmi3_logger),
                null(),
            );
            if c.is_null() {
                fail("fmi3InstantiateCoSimulation returned NULL");
            }
            r.runs += 1;
            check("fmi3EnterInitializationMode", enter(c, false, 0.0, d.start_time, true, d.stop_time));
            check("fmi3ExitInitializationMode", exit(c));
            for n in 0..per_run {
                let t = d.start_time + n as f64 * h;
                check("fmi3DoStep", do_step(c, t, h, true, &mut event, &mut terminate, &mut early, &mut last));
                r.steps += 1;
                if terminate {
                    r.ended_by_fmu += 1;
                    break;
                }
            }
            free_instance(c);
        }
    }
    r
}

fn absolute(path: &Path) -> PathBuf {
    path.canonicalize().unwrap_or_else(|_| path.to_path_buf())
}
