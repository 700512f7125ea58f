//! A minimal FMI 2.0 Co-Simulation importer: unzip a `.fmu`, read its
//! `modelDescription.xml`, load the library of the platform it runs on
//! (`binaries/linux64/<modelIdentifier>.so`, `binaries/win64/….dll`) and drive
//! it through the C API exactly as an external tool (fmpy, fmusim) would.
//!
//! This is the only file of the main job with `unsafe`: every raw call into the
//! shared library is wrapped here in a safe [`Instance`] method that turns the
//! returned `fmi2Status` into a `Result`.

use std::cell::RefCell;
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::fs::File;
use std::path::{Path, PathBuf};

use libloading::Library;

pub use super::model_description::{ModelDescription, VarType};

// ---------------------------------------------------------------------------
// fmi2TypesPlatform.h / fmi2FunctionTypes.h
// ---------------------------------------------------------------------------

type Fmi2Component = *mut c_void;
type Fmi2Status = c_int;
type Fmi2Boolean = c_int;
type Fmi2ValueReference = c_uint;

const FMI2_TRUE: Fmi2Boolean = 1;
const FMI2_FALSE: Fmi2Boolean = 0;
/// `fmi2Type`: 0 = fmi2ModelExchange, 1 = fmi2CoSimulation.
const FMI2_COSIMULATION: c_int = 1;

/// The C header declares the logger variadic:
/// `void logger(fmi2ComponentEnvironment, fmi2String instanceName, fmi2Status,
/// fmi2String category, fmi2String message, ...)`.
/// Stable Rust cannot define a variadic function, so we declare it with exactly
/// one `const char*` after the format. On x86_64 System V the variadic arguments
/// travel in the same registers as ordinary ones (the 6th integer argument in
/// r9), so the callee reads the first vararg correctly. This relies on the FMU
/// calling `logger(env, name, status, category, "%s", message)`, as ours does
/// (issue 3 requires it); any other format is printed verbatim, unexpanded.
type Logger = extern "C" fn(*mut c_void, *const c_char, Fmi2Status, *const c_char, *const c_char, *const c_char);

/// `fmi2CallbackFunctions`.
#[repr(C)]
struct CallbackFunctions {
    logger: Logger,
    allocate_memory: extern "C" fn(usize, usize) -> *mut c_void,
    free_memory: extern "C" fn(*mut c_void),
    step_finished: Option<extern "C" fn(*mut c_void, Fmi2Status)>,
    component_environment: *mut c_void,
}

type GetStringFn = unsafe extern "C" fn() -> *const c_char;
type InstantiateFn = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const CallbackFunctions,
    Fmi2Boolean,
    Fmi2Boolean,
) -> Fmi2Component;
type FreeInstanceFn = unsafe extern "C" fn(Fmi2Component);
type SetupExperimentFn = unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, f64, f64, Fmi2Boolean, f64) -> Fmi2Status;
type ComponentFn = unsafe extern "C" fn(Fmi2Component) -> Fmi2Status;
type DoStepFn = unsafe extern "C" fn(Fmi2Component, f64, f64, Fmi2Boolean) -> Fmi2Status;
type GetRealFn = unsafe extern "C" fn(Fmi2Component, *const Fmi2ValueReference, usize, *mut f64) -> Fmi2Status;
type SetRealFn = unsafe extern "C" fn(Fmi2Component, *const Fmi2ValueReference, usize, *const f64) -> Fmi2Status;
type GetIntFn = unsafe extern "C" fn(Fmi2Component, *const Fmi2ValueReference, usize, *mut c_int) -> Fmi2Status;
type SetIntFn = unsafe extern "C" fn(Fmi2Component, *const Fmi2ValueReference, usize, *const c_int) -> Fmi2Status;
type Fmi2FmuState = *mut c_void;
type StateFn = unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> Fmi2Status;
type SetStateFn = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState) -> Fmi2Status;
type StateSizeFn = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut usize) -> Fmi2Status;
type SerializeFn = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut u8, usize) -> Fmi2Status;
type DeserializeFn = unsafe extern "C" fn(Fmi2Component, *const u8, usize, *mut Fmi2FmuState) -> Fmi2Status;

extern "C" {
    // From the C library that every Rust program on Linux links anyway.
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(ptr: *mut c_void);
}

extern "C" fn allocate_memory(n: usize, size: usize) -> *mut c_void {
    // SAFETY: calloc accepts any sizes and returns NULL on failure.
    unsafe { calloc(n, size) }
}

extern "C" fn free_memory(ptr: *mut c_void) {
    // SAFETY: the FMU only frees what allocate_memory returned (or NULL).
    unsafe { free(ptr) }
}

/// Where the logger puts what the FMU says, so errors can carry the FMU's reason.
#[derive(Default)]
struct LogSink {
    messages: RefCell<Vec<(Fmi2Status, String)>>,
    /// The instance's name as this importer calls it ([`Instance::rename`]).
    name: RefCell<String>,
}

/// Text of a C string pointer, or `fallback` for NULL.
fn c_text(ptr: *const c_char, fallback: &str) -> String {
    if ptr.is_null() {
        fallback.to_string()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings valid for the call.
        unsafe { CStr::from_ptr(ptr) }.to_string_lossy().into_owned()
    }
}

extern "C" fn logger(
    env: *mut c_void,
    instance: *const c_char,
    status: Fmi2Status,
    category: *const c_char,
    format: *const c_char,
    arg: *const c_char,
) {
    // A panic must not unwind into the FMU's C frames.
    let _ = std::panic::catch_unwind(|| {
        let format = c_text(format, "");
        let message = if format == "%s" { c_text(arg, "") } else { format };
        // SAFETY: env is NULL or the LogSink boxed by Instance::new, alive
        // until after fmi2FreeInstance, and only touched from this thread.
        let sink = (!env.is_null()).then(|| unsafe { &*(env as *const LogSink) });
        if status >= 1 {
            // The name the importer knows the instance by (the FMU's unless renamed).
            let name = sink.map_or_else(|| c_text(instance, "?"), |s| s.name.borrow().clone());
            eprintln!("  [FMU {name} {}] {}: {}", status_name(status), c_text(category, "-"), message);
        }
        if let Some(sink) = sink {
            let mut messages = sink.messages.borrow_mut();
            messages.push((status, message));
            // Keep only the recent past: a long run must not grow without bound.
            if messages.len() > 64 {
                messages.drain(..32);
            }
        }
    });
}

fn status_name(status: Fmi2Status) -> &'static str {
    match status {
        0 => "OK",
        1 => "Warning",
        2 => "Discard",
        3 => "Error",
        4 => "Fatal",
        5 => "Pending",
        _ => "unknown status",
    }
}

// ---------------------------------------------------------------------------
// The loaded FMU
// ---------------------------------------------------------------------------

/// The fmi2 entry points the main job uses, resolved once at load time.
struct Api {
    get_types_platform: GetStringFn,
    get_version: GetStringFn,
    instantiate: InstantiateFn,
    free_instance: FreeInstanceFn,
    setup_experiment: SetupExperimentFn,
    enter_initialization_mode: ComponentFn,
    exit_initialization_mode: ComponentFn,
    terminate: ComponentFn,
    reset: ComponentFn,
    do_step: DoStepFn,
    get_real: GetRealFn,
    set_real: SetRealFn,
    get_integer: GetIntFn,
    set_integer: SetIntFn,
    get_boolean: GetIntFn,
    set_boolean: SetIntFn,
    get_fmu_state: StateFn,
    set_fmu_state: SetStateFn,
    free_fmu_state: StateFn,
    serialized_size: StateSizeFn,
    serialize: SerializeFn,
    deserialize: DeserializeFn,
}

/// An unpacked, loaded FMU. Instances borrow it, so the library stays loaded
/// for as long as any instance lives.
pub struct Fmu {
    pub description: ModelDescription,
    /// Where the archive was unpacked.
    pub unpacked: PathBuf,
    api: Api,
    _library: Library,
}

impl Fmu {
    /// Unpacks `fmu_path` into `work_dir` (emptied first) and loads its binary.
    pub fn load(fmu_path: &Path, work_dir: &Path) -> Result<Fmu, String> {
        if work_dir.exists() {
            std::fs::remove_dir_all(work_dir).map_err(|e| format!("cannot empty {}: {e}", work_dir.display()))?;
        }
        std::fs::create_dir_all(work_dir).map_err(|e| format!("cannot create {}: {e}", work_dir.display()))?;
        let file = File::open(fmu_path).map_err(|e| format!("{}: {e}", fmu_path.display()))?;
        zip::ZipArchive::new(file)
            .and_then(|mut archive| archive.extract(work_dir))
            .map_err(|e| format!("cannot unzip {}: {e}", fmu_path.display()))?;
        let unpacked = work_dir.canonicalize().map_err(|e| format!("{}: {e}", work_dir.display()))?;

        let md_path = unpacked.join("modelDescription.xml");
        let xml = std::fs::read_to_string(&md_path).map_err(|e| format!("{}: {e}", md_path.display()))?;
        let description = ModelDescription::parse(&xml)?;

        let platform = heli_fmu::package::Platform::host().ok_or("this importer runs on linux64, win64 or darwin64")?;
        let so = unpacked.join(heli_fmu::package::binary_entry_name_for(platform, &description.model_identifier));
        // SAFETY: loading runs the library's initialisers; this is the FMU we
        // were asked to import, which is exactly what an importer trusts.
        let library = unsafe { Library::new(&so) }.map_err(|e| format!("cannot load {}: {e}", so.display()))?;
        let api = Api::resolve(&library)?;
        Ok(Fmu { description, unpacked, api, _library: library })
    }

    pub fn types_platform(&self) -> String {
        // SAFETY: returns a static NUL-terminated string per the standard.
        c_text(unsafe { (self.api.get_types_platform)() }, "")
    }

    pub fn version(&self) -> String {
        // SAFETY: as above.
        c_text(unsafe { (self.api.get_version)() }, "")
    }

    /// Value reference of `name`, checking that its base type is `expected`.
    pub fn vr(&self, name: &str, expected: VarType) -> Result<u32, String> {
        let v = self.description.variable(name)?;
        if v.var_type != expected {
            return Err(format!("{name} is {:?}, not {expected:?}", v.var_type));
        }
        Ok(v.value_reference)
    }

    /// `fmi2Instantiate` as Co-Simulation, with the resources folder as URI.
    pub fn instantiate(&self, instance_name: &str, logging_on: bool) -> Result<Instance<'_>, String> {
        Instance::new(self, instance_name, logging_on)
    }
}

impl Api {
    fn resolve(lib: &Library) -> Result<Api, String> {
        /// Copies a symbol out as a plain fn pointer; valid while `lib` is loaded,
        /// which `Fmu` guarantees by owning both.
        fn sym<T: Copy>(lib: &Library, name: &str) -> Result<T, String> {
            // SAFETY: T is the fn pointer type of the fmi2 header for `name`.
            unsafe { lib.get::<T>(name.as_bytes()) }
                .map(|s| *s)
                .map_err(|e| format!("the FMU does not export {name}: {e}"))
        }
        Ok(Api {
            get_types_platform: sym(lib, "fmi2GetTypesPlatform")?,
            get_version: sym(lib, "fmi2GetVersion")?,
            instantiate: sym(lib, "fmi2Instantiate")?,
            free_instance: sym(lib, "fmi2FreeInstance")?,
            setup_experiment: sym(lib, "fmi2SetupExperiment")?,
            enter_initialization_mode: sym(lib, "fmi2EnterInitializationMode")?,
            exit_initialization_mode: sym(lib, "fmi2ExitInitializationMode")?,
            terminate: sym(lib, "fmi2Terminate")?,
            reset: sym(lib, "fmi2Reset")?,
            do_step: sym(lib, "fmi2DoStep")?,
            get_real: sym(lib, "fmi2GetReal")?,
            set_real: sym(lib, "fmi2SetReal")?,
            get_integer: sym(lib, "fmi2GetInteger")?,
            set_integer: sym(lib, "fmi2SetInteger")?,
            get_boolean: sym(lib, "fmi2GetBoolean")?,
            set_boolean: sym(lib, "fmi2SetBoolean")?,
            get_fmu_state: sym(lib, "fmi2GetFMUstate")?,
            set_fmu_state: sym(lib, "fmi2SetFMUstate")?,
            free_fmu_state: sym(lib, "fmi2FreeFMUstate")?,
            serialized_size: sym(lib, "fmi2SerializedFMUstateSize")?,
            serialize: sym(lib, "fmi2SerializeFMUstate")?,
            deserialize: sym(lib, "fmi2DeSerializeFMUstate")?,
        })
    }
}

/// `file://` URI of a directory, percent-encoding what a URI cannot hold.
fn file_uri(dir: &Path) -> String {
    let mut uri = String::from("file://");
    for byte in dir.to_string_lossy().bytes() {
        match byte {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'/' | b'-' | b'_' | b'.' | b'~' => uri.push(byte as char),
            _ => uri.push_str(&format!("%{byte:02X}")),
        }
    }
    uri.push('/');
    uri
}

/// A value of an FMI 2.0 scalar variable other than a String (an Enumeration
/// travels as an Integer), e.g. from an SSP parameter set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scalar {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// One instantiated FMU (`fmi2Component`), freed on drop.
pub struct Instance<'f> {
    fmu: &'f Fmu,
    component: Fmi2Component,
    name: String,
    // Both must outlive the component: the FMU keeps the pointers.
    _callbacks: Box<CallbackFunctions>,
    sink: Box<LogSink>,
}

impl<'f> Instance<'f> {
    fn new(fmu: &'f Fmu, name: &str, logging_on: bool) -> Result<Instance<'f>, String> {
        let sink = Box::new(LogSink { name: RefCell::new(name.to_string()), ..LogSink::default() });
        let callbacks = Box::new(CallbackFunctions {
            logger,
            allocate_memory,
            free_memory,
            step_finished: None,
            component_environment: &*sink as *const LogSink as *mut c_void,
        });
        let c_name = CString::new(name).map_err(|_| "instance name contains NUL")?;
        let guid = CString::new(fmu.description.guid.as_str()).map_err(|_| "GUID contains NUL")?;
        let resources =
            CString::new(file_uri(&fmu.unpacked.join("resources"))).map_err(|_| "resource path contains NUL")?;
        // SAFETY: all pointers are valid NUL-terminated strings / a live struct;
        // callbacks and sink are boxed and owned by the returned Instance.
        let component = unsafe {
            (fmu.api.instantiate)(
                c_name.as_ptr(),
                FMI2_COSIMULATION,
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                FMI2_FALSE,
                if logging_on { FMI2_TRUE } else { FMI2_FALSE },
            )
        };
        let instance = Instance { fmu, component, name: name.to_string(), _callbacks: callbacks, sink };
        if component.is_null() {
            return Err(format!("fmi2Instantiate({name}) returned NULL{}", instance.last_message()));
        }
        Ok(instance)
    }

    /// The last thing the FMU logged, formatted as an error-message suffix.
    fn last_message(&self) -> String {
        match self.sink.messages.borrow().last() {
            Some((_, m)) => format!(": {m}"),
            None => String::new(),
        }
    }

    /// Warnings pass (they are printed by the logger); Discard and worse fail.
    fn check(&self, call: &str, status: Fmi2Status) -> Result<(), String> {
        if status == 0 || status == 1 {
            Ok(())
        } else {
            Err(format!("{call} on instance {} returned fmi2{}{}", self.name, status_name(status), self.last_message()))
        }
    }

    /// Value reference of `name`, checking that its base type is `expected`.
    pub fn vr(&self, name: &str, expected: VarType) -> Result<u32, String> {
        self.fmu.vr(name, expected)
    }

    pub fn setup_experiment(&self, start: f64, stop: Option<f64>) -> Result<(), String> {
        // SAFETY: component is live; plain values.
        let status = unsafe {
            (self.fmu.api.setup_experiment)(
                self.component,
                FMI2_FALSE,
                0.0,
                start,
                stop.is_some() as Fmi2Boolean,
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", status)
    }

    pub fn enter_initialization_mode(&self) -> Result<(), String> {
        // SAFETY: component is live.
        let status = unsafe { (self.fmu.api.enter_initialization_mode)(self.component) };
        self.check("fmi2EnterInitializationMode", status)
    }

    pub fn exit_initialization_mode(&self) -> Result<(), String> {
        // SAFETY: component is live.
        let status = unsafe { (self.fmu.api.exit_initialization_mode)(self.component) };
        self.check("fmi2ExitInitializationMode", status)
    }

    pub fn do_step(&self, t: f64, h: f64) -> Result<(), String> {
        // SAFETY: component is live.
        let status = unsafe { (self.fmu.api.do_step)(self.component, t, h, FMI2_TRUE) };
        self.check("fmi2DoStep", status)
    }

    pub fn terminate(&self) -> Result<(), String> {
        // SAFETY: component is live.
        let status = unsafe { (self.fmu.api.terminate)(self.component) };
        self.check("fmi2Terminate", status)
    }

    /// `fmi2Reset`: back to the state right after `fmi2Instantiate`, every
    /// variable at its start value (FMI 2.0.5 §2.1.6), so the instance can run
    /// again without being freed and instantiated anew.
    pub fn reset(&self) -> Result<(), String> {
        // SAFETY: component is live.
        let status = unsafe { (self.fmu.api.reset)(self.component) };
        self.check("fmi2Reset", status)
    }

    /// Gives the instance another name in this importer's messages (an
    /// instance reused for another run); the FMU keeps the one it was
    /// instantiated with.
    pub fn rename(&mut self, name: &str) {
        name.clone_into(&mut self.name);
        name.clone_into(&mut self.sink.name.borrow_mut());
    }

    pub fn get_reals(&self, vrs: &[u32]) -> Result<Vec<f64>, String> {
        let mut values = vec![0.0; vrs.len()];
        self.get_reals_into(vrs, &mut values)?;
        Ok(values)
    }

    /// `fmi2GetReal` into `values` (one per value reference): no allocation.
    pub fn get_reals_into(&self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: both arrays hold vrs.len() elements.
        let status = unsafe { (self.fmu.api.get_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        self.check("fmi2GetReal", status)
    }

    pub fn get_integers(&self, vrs: &[u32]) -> Result<Vec<i32>, String> {
        let mut values = vec![0; vrs.len()];
        self.get_integers_into(vrs, &mut values)?;
        Ok(values)
    }

    /// `fmi2GetInteger` into `values` (one per value reference): no allocation.
    pub fn get_integers_into(&self, vrs: &[u32], values: &mut [i32]) -> Result<(), String> {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: both arrays hold vrs.len() elements.
        let status =
            unsafe { (self.fmu.api.get_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        self.check("fmi2GetInteger", status)
    }

    /// `fmi2SetInteger` of several value references at once (Integers and Enumerations).
    pub fn set_integers(&self, vrs: &[u32], values: &[i32]) -> Result<(), String> {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: both arrays hold vrs.len() elements.
        let status = unsafe { (self.fmu.api.set_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetInteger", status)
    }

    pub fn set_reals(&self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: both arrays hold vrs.len() elements.
        let status = unsafe { (self.fmu.api.set_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetReal", status)
    }

    pub fn get_real(&self, name: &str) -> Result<f64, String> {
        Ok(self.get_reals(&[self.vr(name, VarType::Real)?])?[0])
    }

    pub fn set_real(&self, name: &str, value: f64) -> Result<(), String> {
        self.set_reals(&[self.vr(name, VarType::Real)?], &[value])
    }

    fn get_int_like(&self, name: &str, ty: VarType) -> Result<i32, String> {
        let vr = [self.vr(name, ty)?];
        let mut value: c_int = 0;
        let (call, f) = match ty {
            VarType::Boolean => ("fmi2GetBoolean", self.fmu.api.get_boolean),
            _ => ("fmi2GetInteger", self.fmu.api.get_integer),
        };
        // SAFETY: one value reference, one output slot.
        let status = unsafe { f(self.component, vr.as_ptr(), 1, &mut value) };
        self.check(call, status)?;
        Ok(value)
    }

    fn set_int_like(&self, name: &str, ty: VarType, value: i32) -> Result<(), String> {
        let vr = [self.vr(name, ty)?];
        let (call, f) = match ty {
            VarType::Boolean => ("fmi2SetBoolean", self.fmu.api.set_boolean),
            _ => ("fmi2SetInteger", self.fmu.api.set_integer),
        };
        // SAFETY: one value reference, one value.
        let status = unsafe { f(self.component, vr.as_ptr(), 1, &value) };
        self.check(call, status)
    }

    pub fn get_integer(&self, name: &str) -> Result<i32, String> {
        self.get_int_like(name, VarType::Integer)
    }

    pub fn set_integer(&self, name: &str, value: i32) -> Result<(), String> {
        self.set_int_like(name, VarType::Integer, value)
    }

    pub fn get_boolean(&self, name: &str) -> Result<bool, String> {
        Ok(self.get_int_like(name, VarType::Boolean)? != FMI2_FALSE)
    }

    pub fn set_boolean(&self, name: &str, value: bool) -> Result<(), String> {
        self.set_int_like(name, VarType::Boolean, value as i32)
    }

    /// The integer of an enumeration item of `name`'s type.
    pub fn enum_value(&self, name: &str, item: &str) -> Result<i32, String> {
        self.fmu.description.enum_value(name, item)
    }

    /// Enumerations travel as fmi2Integer; the item is looked up by name.
    pub fn set_enum(&self, name: &str, item: &str) -> Result<(), String> {
        let value = self.fmu.description.enum_value(name, item)?;
        self.set_int_like(name, VarType::Enumeration, value)
    }

    pub fn get_enum(&self, name: &str) -> Result<i32, String> {
        self.get_int_like(name, VarType::Enumeration)
    }

    /// The modelDescription of this instance's FMU.
    pub fn description(&self) -> &ModelDescription {
        &self.fmu.description
    }

    /// Sets `name` with the fmi2Set function of its declared type; an
    /// Enumeration takes an Integer. A value of another type is refused.
    pub fn set_scalar(&self, name: &str, value: Scalar) -> Result<(), String> {
        let ty = self.fmu.description.variable(name)?.var_type;
        match (ty, value) {
            (VarType::Real, Scalar::Real(v)) => self.set_real(name, v),
            (VarType::Integer | VarType::Enumeration, Scalar::Integer(v)) => self.set_int_like(name, ty, v),
            (VarType::Boolean, Scalar::Boolean(v)) => self.set_boolean(name, v),
            _ => Err(format!("{name} is {ty:?}: cannot set it to {value:?}")),
        }
    }

    /// Reads `name` with the fmi2Get function of its declared type.
    pub fn get_scalar(&self, name: &str) -> Result<Scalar, String> {
        let ty = self.fmu.description.variable(name)?.var_type;
        match ty {
            VarType::Real => self.get_real(name).map(Scalar::Real),
            VarType::Integer | VarType::Enumeration => self.get_int_like(name, ty).map(Scalar::Integer),
            VarType::Boolean => self.get_boolean(name).map(Scalar::Boolean),
            VarType::String => Err(format!("{name} is a String")),
        }
    }
}

impl Instance<'_> {
    /// The instance's whole state as the FMU serialises it (`fmi2GetFMUstate`,
    /// `fmi2SerializedFMUstateSize`, `fmi2SerializeFMUstate`, `fmi2FreeFMUstate`).
    pub fn serialize_state(&self) -> Result<Vec<u8>, String> {
        let api = &self.fmu.api;
        let mut state: Fmi2FmuState = std::ptr::null_mut();
        // SAFETY: component is live; state is an out-pointer the FMU fills.
        self.check("fmi2GetFMUstate", unsafe { (api.get_fmu_state)(self.component, &mut state) })?;
        let mut size = 0usize;
        // SAFETY: state came from fmi2GetFMUstate of this component.
        let mut result = self
            .check("fmi2SerializedFMUstateSize", unsafe { (api.serialized_size)(self.component, state, &mut size) })
            .map(|()| vec![0u8; size]);
        if let Ok(bytes) = &mut result {
            // SAFETY: bytes holds `size` bytes, the size the FMU asked for.
            let status = unsafe { (api.serialize)(self.component, state, bytes.as_mut_ptr(), size) };
            if let Err(e) = self.check("fmi2SerializeFMUstate", status) {
                result = Err(e);
            }
        }
        // SAFETY: frees the state taken above, once.
        self.check("fmi2FreeFMUstate", unsafe { (api.free_fmu_state)(self.component, &mut state) })?;
        result
    }

    /// Restores a serialised state into this instance (`fmi2DeSerializeFMUstate`,
    /// `fmi2SetFMUstate`); the FMU's refusal comes back with its message.
    pub fn restore_state(&self, bytes: &[u8]) -> Result<(), String> {
        let api = &self.fmu.api;
        let mut state: Fmi2FmuState = std::ptr::null_mut();
        // SAFETY: bytes is valid for bytes.len(); state is an out-pointer.
        let status = unsafe { (api.deserialize)(self.component, bytes.as_ptr(), bytes.len(), &mut state) };
        self.check("fmi2DeSerializeFMUstate", status)?;
        // SAFETY: state came from fmi2DeSerializeFMUstate of this component.
        let set = self.check("fmi2SetFMUstate", unsafe { (api.set_fmu_state)(self.component, state) });
        // SAFETY: frees that state, once.
        self.check("fmi2FreeFMUstate", unsafe { (api.free_fmu_state)(self.component, &mut state) })?;
        set
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        if self.component.is_null() {
            return; // fmi2Instantiate failed: nothing to free.
        }
        // SAFETY: component came from fmi2Instantiate and is freed exactly once;
        // callbacks and sink are dropped only after this returns.
        unsafe { (self.fmu.api.free_instance)(self.component) };
    }
}
