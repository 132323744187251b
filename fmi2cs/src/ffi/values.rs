//! `fmi2Get*` and `fmi2Set*`.

use super::*;

/// # Safety
/// `vr` and `value` must point to `n` elements when `n > 0`.
pub unsafe fn get_values<M: Model, T>(
    c: fmi2Component,
    call: &'static str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut T,
    convert: fn(f64) -> T,
) -> fmi2Status {
    with_instance::<M>(c, call, |inst| {
        let vrs = match slice(inst, call, "vr", vr, n) {
            Ok(s) => s,
            Err(e) => return e,
        };
        let out = match slice_mut(inst, call, "value", value, n) {
            Ok(s) => s,
            Err(e) => return e,
        };
        status(inst.get(call, ty, vrs, |i, v| out[i] = convert(v)))
    })
}

/// # Safety
/// `vr` and `value` must point to `n` elements when `n > 0`.
pub unsafe fn set_values<M: Model, T: Copy>(
    c: fmi2Component,
    call: &'static str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const T,
    convert: fn(T) -> f64,
) -> fmi2Status {
    with_instance::<M>(c, call, |inst| {
        let vrs = match slice(inst, call, "vr", vr, n) {
            Ok(s) => s,
            Err(e) => return e,
        };
        let vals = match slice(inst, call, "value", value, n) {
            Ok(s) => s,
            Err(e) => return e,
        };
        // Up to 64 values are converted on the stack; more go to the heap (never in our masters).
        let mut small = [0.0f64; 64];
        let mut large = Vec::new();
        let buf: &mut [f64] = if n <= small.len() {
            &mut small[..n]
        } else {
            large.resize(n, 0.0);
            &mut large
        };
        for (b, &v) in buf.iter_mut().zip(vals) {
            *b = convert(v);
        }
        status(inst.set(call, ty, vrs, buf))
    })
}

/// `fmi2GetString`: this layer's models have no String variables, so only an empty call
/// succeeds.
///
/// # Safety
/// `vr` must point to `n` elements when `n > 0`.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
) -> fmi2Status {
    refuse_strings::<M>(c, "fmi2GetString", allowed::GET, vr, n)
}

/// `fmi2SetString`: as [`get_string`], only an empty call succeeds.
///
/// # Safety
/// `vr` must point to `n` elements when `n > 0`.
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
) -> fmi2Status {
    refuse_strings::<M>(c, "fmi2SetString", allowed::SET, vr, n)
}

/// `call` (allowed in the states `allowed`) on String variables: OK for none, else the first
/// value reference is named as unknown.
unsafe fn refuse_strings<M: Model>(
    c: fmi2Component,
    call: &'static str,
    allowed: u32,
    vr: *const fmi2ValueReference,
    n: usize,
) -> fmi2Status {
    with_instance::<M>(c, call, |inst| {
        if let Err(e) = inst.check_state(call, allowed) {
            return e;
        }
        let vrs = match slice(inst, call, "vr", vr, n) {
            Ok(s) => s,
            Err(e) => return e,
        };
        match vrs.first() {
            None => fmi2Status::fmi2OK,
            Some(v) => inst.error(&format!(
                "{call}: unknown value reference {v} (this FMU has no String variables)"
            )),
        }
    })
}
