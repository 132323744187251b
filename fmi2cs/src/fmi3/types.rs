//! FMI 3.0 C types, declared by hand from the standard's `fmi3PlatformTypes.h` and
//! `fmi3FunctionTypes.h` (no build-time dependency on libclang).
//!
//! `fmi3Boolean` and `fmi3Clock` are C `bool`s: one byte. Arrays of them coming from a master
//! are read as bytes ([`fmi3Boolean`] is `u8` here), so that a byte other than 0 or 1 is a
//! value (true) and never undefined behaviour.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use crate::types::fmi2Status;
use std::os::raw::{c_char, c_void};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
/// C `bool` (one byte), read as a byte: 0 is false, anything else true.
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
/// C `bool` (one byte).
pub type fmi3Clock = u8;

pub const fmi3True: fmi3Boolean = 1;
pub const fmi3False: fmi3Boolean = 0;

/// `fmi3Status`: the same numbers as `fmi2Status` (without `fmi2Pending`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum fmi3Status {
    fmi3OK = 0,
    fmi3Warning = 1,
    fmi3Discard = 2,
    fmi3Error = 3,
    fmi3Fatal = 4,
}

impl From<fmi2Status> for fmi3Status {
    /// The layer decides in `fmi2Status`; an FMI 3.0 call answers with the same meaning.
    fn from(s: fmi2Status) -> Self {
        match s {
            fmi2Status::fmi2OK => fmi3Status::fmi3OK,
            fmi2Status::fmi2Warning => fmi3Status::fmi3Warning,
            fmi2Status::fmi2Discard => fmi3Status::fmi3Discard,
            // fmi2Pending is never returned by this layer (it runs synchronously).
            fmi2Status::fmi2Error | fmi2Status::fmi2Pending => fmi3Status::fmi3Error,
            fmi2Status::fmi2Fatal => fmi3Status::fmi3Fatal,
        }
    }
}

/// `fmi3DependencyKind`.
pub type fmi3DependencyKind = i32;
/// `fmi3IntervalQualifier`.
pub type fmi3IntervalQualifier = i32;

/// `void logMessage(instanceEnvironment, status, category, message)`.
pub type fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String)>;
/// `fmi3IntermediateUpdateCallback` (never called: `providesIntermediateUpdate="false"`).
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        fmi3Float64,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ),
>;
/// `fmi3ClockUpdateCallback` (Scheduled Execution, not supported).
pub type fmi3ClockUpdateCallback = Option<unsafe extern "C" fn(fmi3InstanceEnvironment)>;
/// `fmi3LockPreemptionCallback` / `fmi3UnlockPreemptionCallback` (Scheduled Execution).
pub type fmi3PreemptionCallback = Option<unsafe extern "C" fn()>;

/// `fmi3Version` string.
pub const VERSION: &[u8] = b"3.0\0";
