//! FMU states: get, set, free, serialize, deserialize (each state a registered pointer), and
//! directional derivatives (not provided). Each function serves both editions: `edition` names
//! the call in messages and ties a serialized state to the edition's GUID or token.

use super::*;

pub(crate) fn register_state<M: Model>(snap: Snapshot<M>, edition: Edition) -> fmi2FMUstate {
    let p = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
    registry()
        .states
        .lock()
        .expect("registry")
        .insert(p as usize, edition);
    p
}

/// The edition whose functions made the live FMU state `s`; `None` if `s` is NULL, freed or
/// not an FMU state.
fn state_edition(s: fmi2FMUstate) -> Option<Edition> {
    if s.is_null() {
        return None;
    }
    registry()
        .states
        .lock()
        .ok()
        .and_then(|r| r.get(&(s as usize)).copied())
}

pub(crate) fn state_is_live(s: fmi2FMUstate) -> bool {
    state_edition(s).is_some()
}

/// Refuses a live FMU state made by the other edition's functions (an FMI 2.0 state given to
/// `fmi3SetFMUState`, ...): its state machine and serialized form are that edition's.
fn foreign_edition<M: Model>(
    inst: &Instance<M>,
    call: &str,
    s: fmi2FMUstate,
) -> crate::instance::CallResult {
    match state_edition(s) {
        Some(e) if e != inst.edition() => Err(inst.error(&format!(
            "{call}: FMUstate was made by {}; FMU states stay in the edition that made them",
            e.pick(
                "the FMI 2.0 functions (fmi2GetFMUstate, fmi2DeSerializeFMUstate)",
                "the FMI 3.0 functions (fmi3GetFMUState, fmi3DeserializeFMUState)"
            )
        ))),
        _ => Ok(()),
    }
}

/// # Safety
/// `state` must be NULL or point to writable storage for one pointer.
pub unsafe fn get_fmu_state<M: Model>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
    edition: Edition,
) -> fmi2Status {
    let call = edition.pick("fmi2GetFMUstate", "fmi3GetFMUState");
    with_instance_in::<M>(c, edition, call, |inst| {
        if state.is_null() {
            return inst.error(&format!("{call}: FMUstate pointer is NULL"));
        }
        let snap = match inst.get_fmu_state() {
            Ok(s) => s,
            Err(e) => return e,
        };
        let existing = *state;
        if !existing.is_null() {
            if !state_is_live(existing) {
                return inst.error(&format!(
                    "{call}: *FMUstate is neither NULL nor a live FMU state of this FMU"
                ));
            }
            if let Err(e) = foreign_edition(inst, call, existing) {
                return e;
            }
            // Overwrite the state in place, as the standard allows.
            *(existing as *mut Snapshot<M>) = snap;
        } else {
            *state = register_state(snap, edition);
        }
        fmi2Status::fmi2OK
    })
}

pub fn set_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    edition: Edition,
) -> fmi2Status {
    let call = edition.pick("fmi2SetFMUstate", "fmi3SetFMUState");
    with_instance_in::<M>(c, edition, call, |inst| {
        if !state_is_live(state) {
            return inst.error(&format!(
                "{call}: FMUstate is NULL, freed, or not an FMU state of this FMU"
            ));
        }
        if let Err(e) = foreign_edition(inst, call, state) {
            return e;
        }
        // SAFETY: registered, so it is a live Box<Snapshot<M>>.
        let snap = unsafe { &*(state as *const Snapshot<M>) };
        status(inst.set_fmu_state(snap))
    })
}

/// # Safety
/// `state` must be NULL or point to a pointer.
pub unsafe fn free_fmu_state<M: Model>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
    edition: Edition,
) -> fmi2Status {
    let call = edition.pick("fmi2FreeFMUstate", "fmi3FreeFMUState");
    with_instance_in::<M>(c, edition, call, |inst| {
        if let Err(e) = inst.check_state(call, allowed::FREE_FMU_STATE) {
            return e;
        }
        if state.is_null() || (*state).is_null() {
            return fmi2Status::fmi2OK; // nothing to free
        }
        let p = *state;
        if let Err(e) = foreign_edition(inst, call, p) {
            return e;
        }
        let removed = registry()
            .states
            .lock()
            .map(|mut r| {
                let removed = r.remove(&(p as usize)).is_some();
                if r.is_empty() {
                    r.shrink_to_fit(); // as in free_instance
                }
                removed
            })
            .unwrap_or(false);
        if !removed {
            return inst.error(&format!(
                "{call}: FMUstate is not a live FMU state (already freed?)"
            ));
        }
        drop(Box::from_raw(p as *mut Snapshot<M>));
        *state = std::ptr::null_mut();
        fmi2Status::fmi2OK
    })
}

fn state_bytes<M: Model>(
    inst: &Instance<M>,
    call: &str,
    state: fmi2FMUstate,
) -> Result<Vec<u8>, fmi2Status> {
    inst.check_state(call, allowed::SERIALIZE)?;
    if !state_is_live(state) {
        return Err(inst.error(&format!(
            "{call}: FMUstate is NULL, freed, or not an FMU state of this FMU"
        )));
    }
    foreign_edition(inst, call, state)?;
    // SAFETY: registered, so it is a live Box<Snapshot<M>>.
    let edition = inst.edition();
    let bytes = serialize_state(unsafe { &*(state as *const Snapshot<M>) }, edition);
    // JSON has no NaN or infinity (serde_json writes them as `null`), so a state holding one
    // (e.g. taken in Error after the model diverged) would serialize into a buffer that
    // fmi2DeSerializeFMUstate cannot read. Refuse it here instead of handing out such a buffer.
    if let Err(e) = deserialize_state::<M>(&bytes, edition) {
        return Err(inst.error(&format!(
            "{call}: this FMU state cannot be serialized: it holds a value that is not a finite number (NaN or infinite, e.g. after a failed step) ({e}); {} work for it",
            edition.pick("fmi2GetFMUstate/fmi2SetFMUstate", "fmi3GetFMUState/fmi3SetFMUState")
        )));
    }
    Ok(bytes)
}

/// # Safety
/// `size` must be NULL or writable.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
    edition: Edition,
) -> fmi2Status {
    let call = edition.pick("fmi2SerializedFMUstateSize", "fmi3SerializedFMUStateSize");
    with_instance_in::<M>(c, edition, call, |inst| {
        if size.is_null() {
            return inst.error(&format!("{call}: size pointer is NULL"));
        }
        match state_bytes(inst, call, state) {
            Ok(b) => {
                *size = b.len();
                fmi2Status::fmi2OK
            }
            Err(e) => e,
        }
    })
}

/// # Safety
/// `bytes` must point to `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut u8,
    size: usize,
    edition: Edition,
) -> fmi2Status {
    let call = edition.pick("fmi2SerializeFMUstate", "fmi3SerializeFMUState");
    with_instance_in::<M>(c, edition, call, |inst| {
        let b = match state_bytes(inst, call, state) {
            Ok(b) => b,
            Err(e) => return e,
        };
        if size < b.len() {
            return inst.error(&format!(
                "{call}: buffer of {size} bytes is smaller than the {} needed",
                b.len()
            ));
        }
        let out = match slice_mut(inst, call, "serializedState", bytes, b.len()) {
            Ok(s) => s,
            Err(e) => return e,
        };
        out.copy_from_slice(&b);
        fmi2Status::fmi2OK
    })
}

/// # Safety
/// `bytes` must point to `size` readable bytes; `state` must be writable.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const u8,
    size: usize,
    state: *mut fmi2FMUstate,
    edition: Edition,
) -> fmi2Status {
    let call = edition.pick("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState");
    with_instance_in::<M>(c, edition, call, |inst| {
        if let Err(e) = inst.check_state(call, allowed::SERIALIZE) {
            return e;
        }
        if state.is_null() {
            return inst.error(&format!("{call}: FMUstate pointer is NULL"));
        }
        let data = match slice(inst, call, "serializedState", bytes, size) {
            Ok(s) => s,
            Err(e) => return e,
        };
        match deserialize_state::<M>(data, edition) {
            Ok(snap) => {
                *state = register_state(snap, edition);
                fmi2Status::fmi2OK
            }
            Err(e) => inst.error(&format!("{call}: {e}")),
        }
    })
}

/// Directional derivatives are not provided (`providesDirectionalDerivative="false"`).
pub fn get_directional_derivative<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetDirectionalDerivative", |inst| {
        let call = "fmi2GetDirectionalDerivative";
        if let Err(e) = inst.check_state(call, allowed::DIRECTIONAL) {
            return e;
        }
        inst.error(&format!(
            "{call}: not provided by this FMU (providesDirectionalDerivative=\"false\")"
        ))
    })
}
