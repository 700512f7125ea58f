//! The C types of the FMI 3.0 headers (`fmi3PlatformTypes.h`,
//! `fmi3FunctionTypes.h`), spelled with `std::ffi` types.

use std::ffi::{c_char, c_void};

pub type Fmi3Instance = *mut c_void;
pub type Fmi3InstanceEnvironment = *mut c_void;
pub type Fmi3FmuState = crate::instance::StateHandle;
pub type Fmi3ValueReference = u32;
pub type Fmi3Float64 = f64;
pub type Fmi3Float32 = f32;
pub type Fmi3Int8 = i8;
pub type Fmi3UInt8 = u8;
pub type Fmi3Int16 = i16;
pub type Fmi3UInt16 = u16;
pub type Fmi3Int32 = i32;
pub type Fmi3UInt32 = u32;
pub type Fmi3Int64 = i64;
pub type Fmi3UInt64 = u64;
pub type Fmi3Clock = Fmi3Boolean;
/// C `bool`. Read as a byte (any non-zero is true) so that an importer's
/// stray value is never undefined behaviour; written as 0 or 1.
pub type Fmi3Boolean = u8;
pub type Fmi3String = *const c_char;
pub type Fmi3Byte = u8;

pub const FMI3_TRUE: Fmi3Boolean = 1;
pub const FMI3_FALSE: Fmi3Boolean = 0;

/// `fmi3Status`: the core's status (FMI 3.0 has no `Pending`, which the core
/// never returns).
pub use crate::Status;

/// `fmi3DependencyKind`.
pub const FMI3_DEPENDENT: i32 = 5;

/// `fmi3LogMessageCallback`.
pub type LogMessageCallback = unsafe extern "C" fn(Fmi3InstanceEnvironment, Status, Fmi3String, Fmi3String);

/// `fmi3IntermediateUpdateCallback`, `fmi3ClockUpdateCallback`,
/// `fmi3LockPreemptionCallback`, `fmi3UnlockPreemptionCallback`: never
/// called (no intermediate update, no Scheduled Execution), so their
/// signatures do not matter here; they may be NULL.
pub type UnusedCallback = Option<unsafe extern "C" fn()>;

pub fn boolean(b: Fmi3Boolean) -> bool {
    b != FMI3_FALSE
}

pub fn fmi3_boolean(b: bool) -> Fmi3Boolean {
    if b {
        FMI3_TRUE
    } else {
        FMI3_FALSE
    }
}
