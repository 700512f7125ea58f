//! Complete `fmi2CallbackFunctions` for code that calls the FMU's exports in
//! process and has no use for its messages (the examples, the benchmarks and
//! tests that only check statuses). `fmi2Instantiate` refuses callbacks
//! without a logger only; `allocateMemory` and `freeMemory` are given all the
//! same, as an importer that follows FMI 2.0 §2.1.5 to the letter does (the
//! FMUs never call them: `canNotUseMemoryManagementFunctions = true`).
//!
//! Shared by `#[path]` from `tests/common/mod.rs`, `examples/` and `benches/`.
#![allow(dead_code)]

use heli_fmu::fmi2::types::{CallbackFunctions, LoggerCallback};
use std::ffi::{c_char, c_int, c_void, CStr};

extern "C" {
    // From the C library every Rust program on Linux links anyway.
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(ptr: *mut c_void);
}

/// `allocateMemory`: calloc.
pub unsafe extern "C" fn allocate(n: usize, size: usize) -> *mut c_void {
    // SAFETY: calloc accepts any sizes and returns NULL on failure.
    unsafe { calloc(n, size) }
}

/// `freeMemory`: free.
pub unsafe extern "C" fn release(ptr: *mut c_void) {
    // SAFETY: only what `allocate` returned (or NULL) is freed.
    unsafe { free(ptr) }
}

/// Prints errors and fatal messages to stderr, drops the rest. Rust cannot
/// define a C-variadic function; on x86-64 and AArch64 a call through the
/// variadic type with these six arguments reaches this one unchanged, and the
/// FMU always calls it as `(…, "%s", message)`.
extern "C" fn print_errors(
    _env: *mut c_void,
    name: *const c_char,
    status: c_int,
    _category: *const c_char,
    _format: *const c_char,
    message: *const c_char,
) {
    if status >= 3 {
        let text = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
        eprintln!("[{}] {}", text(name), text(message));
    }
}

struct Shared(CallbackFunctions);
// SAFETY: the component environment is NULL and the functions are stateless.
unsafe impl Sync for Shared {}

static QUIET: Shared = Shared(CallbackFunctions {
    // SAFETY: see `print_errors`.
    logger: Some(unsafe {
        std::mem::transmute::<extern "C" fn(_, _, _, _, _, _), LoggerCallback>(
            print_errors as extern "C" fn(_, _, _, _, _, _),
        )
    }),
    allocate_memory: Some(allocate),
    free_memory: Some(release),
    step_finished: None,
    component_environment: std::ptr::null_mut(),
});

/// Callbacks that print only errors; valid for the whole program.
pub fn quiet() -> *const CallbackFunctions {
    &QUIET.0
}
