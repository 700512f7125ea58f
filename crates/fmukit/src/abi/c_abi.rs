//! The C boundary both ABIs share: what an instance pointer points to, the
//! call wrapper that checks it, catches panics and logs errors, and the
//! checked conversions of C arrays, strings and out-pointers to safe Rust.
//! With `fmi2/` and `fmi3/` the only `unsafe` of an FMU.
//!
//! The panic barrier: a panic inside a model (or fmukit) never unwinds into
//! the importer. The call returns Error with the panic's message logged, and
//! the instance is *poisoned*: every later call on it returns Error with a
//! message, except `fmi*FreeInstance`, which frees it (its state may be
//! inconsistent, so it is not used again).
#![allow(clippy::missing_safety_doc)]

use crate::component::AnyInstance;
use crate::instance::{CallError, CallResult};
use crate::{Edition, Status};
use std::ffi::{c_char, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

/// Marks a live [`Component`]; cleared on free so that a stale pointer is refused.
const COMPONENT_MAGIC: u64 = 0x464d_554b_4954_494e; // "FMUKITIN"
/// What an `fmi2Component` / `fmi3Instance` points to.
struct Component {
    magic: u64,
    /// The edition whose functions made it and may call it.
    edition: Edition,
    /// Set while a call runs: a call from inside the logger callback back into
    /// the same instance is refused instead of aliasing the running one.
    busy: bool,
    /// Set by a panic: every later call but free is refused.
    poisoned: bool,
    instance: Box<dyn AnyInstance>,
}

/// The component behind `c` if it is one this library handed out and no call
/// on it is running. Reads only through the raw pointer, so that a re-entrant
/// call never forms a second reference to a component in use.
unsafe fn live_component(c: *mut c_void) -> Option<*mut Component> {
    let component = c.cast::<Component>();
    if component.is_null() || !component.is_aligned() {
        return None;
    }
    // SAFETY: non-NULL and aligned; the importer passes what fmi2Instantiate /
    // fmi3Instantiate* returned. A freed component had its magic cleared before being freed.
    let (magic, busy) = unsafe { (ptr::addr_of!((*component).magic).read(), ptr::addr_of!((*component).busy).read()) };
    (magic == COMPONENT_MAGIC && !busy).then_some(component)
}

/// Runs `body` on the instance behind `c` with panics caught and errors
/// logged. An instance of the other edition is refused (`fmi3DoStep` on what
/// `fmi2Instantiate` returned).
pub unsafe fn call(
    c: *mut c_void,
    edition: Edition,
    function: &str,
    body: impl FnOnce(&mut dyn AnyInstance) -> CallResult,
) -> Status {
    let Some(component) = (unsafe { live_component(c) }) else {
        return Status::Error;
    };
    // SAFETY: a live component, read through the raw pointer as above.
    if unsafe { ptr::addr_of!((*component).edition).read() } != edition {
        let instance = unsafe { &**ptr::addr_of!((*component).instance) };
        let made_by = instance.options().edition;
        instance.logger().log(Status::Error, || {
            format!(
                "{function}: this instance was made by an {} function, not an {} one",
                made_by.prefix(),
                edition.prefix()
            )
        });
        return Status::Error;
    }
    // SAFETY: a live component, read through the raw pointer as above.
    if unsafe { ptr::addr_of!((*component).poisoned).read() } {
        let instance = unsafe { &**ptr::addr_of!((*component).instance) };
        instance.logger().log(Status::Error, || {
            format!(
                "{function}: an earlier call on this instance failed with an internal error (a panic); \
                 only {}FreeInstance is allowed now",
                edition.prefix()
            )
        });
        return Status::Error;
    }
    // SAFETY: a live component; `busy` keeps re-entrant calls out while the
    // instance is borrowed, and they touch only `magic` and `busy`.
    unsafe { ptr::addr_of_mut!((*component).busy).write(true) };
    let instance = unsafe { &mut **ptr::addr_of_mut!((*component).instance) };
    let (status, panicked) = run_logged(instance, function, body);
    if panicked {
        unsafe { ptr::addr_of_mut!((*component).poisoned).write(true) };
    }
    unsafe { ptr::addr_of_mut!((*component).busy).write(false) };
    status
}

fn run_logged(
    instance: &mut dyn AnyInstance,
    function: &str,
    body: impl FnOnce(&mut dyn AnyInstance) -> CallResult,
) -> (Status, bool) {
    match catch_unwind(AssertUnwindSafe(|| body(&mut *instance))) {
        Ok(Ok(())) => (Status::Ok, false),
        Ok(Err(error)) => {
            instance.logger().log(error.status, || format!("{function}: {}", error.message));
            (error.status, false)
        }
        Err(panic) => {
            let reason = panic_message(&*panic);
            // The logger itself may panic (a broken sink): never let that unwind.
            let _ = catch_unwind(AssertUnwindSafe(|| {
                instance.logger().log(Status::Error, || {
                    format!("{function}: internal error (the instance can only be freed now): {reason}")
                })
            }));
            (Status::Error, true)
        }
    }
}

/// The text of a panic's payload.
pub fn panic_message(panic: &(dyn std::any::Any + Send)) -> String {
    panic
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic without a message".to_string())
}

/// A read-only slice from a C array; NULL is legal only for `n == 0`.
pub unsafe fn input_slice<'a, T>(data: *const T, n: usize, what: &str) -> CallResult<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    check_array(data, n, what)?;
    // SAFETY: checked non-NULL, aligned and of a representable size; the
    // importer promises `n` elements.
    Ok(unsafe { std::slice::from_raw_parts(data, n) })
}

/// A writable slice from a C array; NULL is legal only for `n == 0`.
pub unsafe fn output_slice<'a, T>(data: *mut T, n: usize, what: &str) -> CallResult<&'a mut [T]> {
    if n == 0 {
        return Ok(&mut []);
    }
    check_array(data.cast_const(), n, what)?;
    // SAFETY: as in `input_slice`.
    Ok(unsafe { std::slice::from_raw_parts_mut(data, n) })
}

fn check_array<T>(data: *const T, n: usize, what: &str) -> CallResult {
    if data.is_null() {
        return Err(CallError::error(format!("{what} is NULL but {n} elements were announced")));
    }
    if !data.is_aligned() {
        return Err(CallError::error(format!("{what} is not aligned for its element type")));
    }
    if n.checked_mul(std::mem::size_of::<T>()).is_none_or(|bytes| bytes > isize::MAX as usize) {
        return Err(CallError::error(format!("{what}: {n} elements cannot exist in memory")));
    }
    Ok(())
}

/// A C string argument, or an error naming it.
pub unsafe fn text<'a>(s: *const c_char, what: &str) -> CallResult<&'a str> {
    if s.is_null() {
        return Err(CallError::error(format!("{what} is NULL")));
    }
    // SAFETY: non-NULL; the importer passes a NUL-terminated string.
    unsafe { CStr::from_ptr(s) }.to_str().map_err(|_| CallError::error(format!("{what} is not UTF-8")))
}

/// A mutable reference from an out-pointer.
pub unsafe fn out<'a, T>(p: *mut T, what: &str) -> CallResult<&'a mut T> {
    if p.is_null() || !p.is_aligned() {
        return Err(CallError::error(format!("{what} is NULL or misaligned")));
    }
    // SAFETY: non-NULL and aligned; the importer passes a writable location.
    Ok(unsafe { &mut *p })
}

/// The pointer an `fmi*Instantiate*` function returns for `instance`.
pub fn into_handle(instance: Box<dyn AnyInstance>) -> *mut c_void {
    let edition = instance.options().edition;
    Box::into_raw(Box::new(Component { magic: COMPONENT_MAGIC, edition, busy: false, poisoned: false, instance }))
        .cast()
}

/// `fmi2FreeInstance` / `fmi3FreeInstance`: frees the instance behind `c`
/// with its FMU states; anything else (NULL, freed, foreign, the other
/// edition's, or one whose call is running) is left alone.
pub unsafe fn free_handle(c: *mut c_void, edition: Edition) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `live_component` accepts only a live pointer from an
        // instantiate function (not one freed, nor one whose call is running:
        // freeing from inside the logger callback is refused).
        if let Some(component) = unsafe { live_component(c) } {
            if unsafe { ptr::addr_of!((*component).edition).read() } != edition {
                return;
            }
            unsafe { ptr::addr_of_mut!((*component).magic).write(0) };
            // SAFETY: created by Box::into_raw in `into_handle`, freed once (magic
            // cleared). Its FMU states are owned by the instance and go with it.
            drop(unsafe { Box::from_raw(component) });
        }
    }));
}

/// The folder a resource location names: FMI 2.0 passes a URI
/// (`file:///C:/fmu/resources`, `file:/tmp/fmu/resources`, percent-encoded),
/// FMI 3.0 a path. `None` for NULL, empty, or a URI of another scheme.
pub fn resource_folder(location: &str, uri: bool) -> Option<std::path::PathBuf> {
    if location.is_empty() {
        return None;
    }
    if !uri {
        return Some(std::path::PathBuf::from(location));
    }
    let rest = location.strip_prefix("file:")?;
    // `file://host/path`: only an empty host or localhost is this machine.
    let path = match rest.strip_prefix("//") {
        Some(authority_and_path) => {
            let slash = authority_and_path.find('/').unwrap_or(authority_and_path.len());
            let (host, path) = authority_and_path.split_at(slash);
            if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
                return None;
            }
            path
        }
        None => rest,
    };
    let decoded = percent_decode(path)?;
    // `/C:/…` on Windows: the drive letter starts the path.
    let bytes = decoded.as_bytes();
    let windows_drive = bytes.len() >= 3 && bytes[0] == b'/' && bytes[2] == b':' && bytes[1].is_ascii_alphabetic();
    Some(std::path::PathBuf::from(if cfg!(windows) && windows_drive { &decoded[1..] } else { &decoded[..] }))
}

fn percent_decode(text: &str) -> Option<String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = text.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}
