//! FMU states: the shared functions ([`crate::ffi`]), in this edition.

use super::*;

/// # Safety
/// `state` must be NULL or point to writable storage for one pointer.
pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    crate::ffi::get_fmu_state::<M>(c, state, Edition::Fmi3).into()
}

pub fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    crate::ffi::set_fmu_state::<M>(c, state, Edition::Fmi3).into()
}

/// # Safety
/// `state` must be NULL or point to a pointer.
pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    crate::ffi::free_fmu_state::<M>(c, state, Edition::Fmi3).into()
}

/// # Safety
/// `size` must be NULL or writable.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    crate::ffi::serialized_fmu_state_size::<M>(c, state, size, Edition::Fmi3).into()
}

/// # Safety
/// `bytes` must point to `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    crate::ffi::serialize_fmu_state::<M>(c, state, bytes, size, Edition::Fmi3).into()
}

/// # Safety
/// `bytes` must point to `size` readable bytes; `state` must be writable.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    crate::ffi::deserialize_fmu_state::<M>(c, bytes, size, state, Edition::Fmi3).into()
}
