//! `fmi3Get<T>` and `fmi3Set<T>`: the types the FMUs have, and the refusal of the others.

use super::*;

/// The common checks of get and set: the value references as a slice, and `nValues` equal to
/// `nValueReferences` (every variable is a scalar).
pub(super) unsafe fn value_refs<'a, M: Model>(
    inst: &Instance<M>,
    call: &str,
    vr: *const fmi3ValueReference,
    n: usize,
    n_values: usize,
) -> Result<&'a [ValueRef], fmi2Status> {
    let vrs = slice(inst, call, "valueReferences", vr, n)?;
    if n_values != n {
        return Err(inst.error(&format!(
            "{call}: nValues = {n_values} but nValueReferences = {n} (every variable of this FMU is a scalar: one value per value reference)"
        )));
    }
    Ok(vrs)
}

/// `fmi3GetFloat64` / `fmi3GetInt32` / `fmi3GetBoolean`.
///
/// # Safety
/// `vr` must point to `n` and `value` to `n_values` elements when they are nonzero.
#[allow(clippy::too_many_arguments)]
pub unsafe fn get_values<M: Model, T>(
    c: fmi3Instance,
    call: &'static str,
    ty: VarType,
    vr: *const fmi3ValueReference,
    n: usize,
    value: *mut T,
    n_values: usize,
    convert: fn(f64) -> T,
) -> fmi3Status {
    with3::<M>(c, call, |inst| {
        let vrs = match value_refs(inst, call, vr, n, n_values) {
            Ok(s) => s,
            Err(e) => return e,
        };
        let out = match slice_mut(inst, call, "values", value, n) {
            Ok(s) => s,
            Err(e) => return e,
        };
        done(inst.get(call, ty, vrs, |i, v| out[i] = convert(v)))
    })
}

/// `fmi3SetFloat64` / `fmi3SetInt32` / `fmi3SetBoolean`: all values are checked before any is
/// written.
///
/// # Safety
/// `vr` must point to `n` and `value` to `n_values` elements when they are nonzero.
#[allow(clippy::too_many_arguments)]
pub unsafe fn set_values<M: Model, T: Copy>(
    c: fmi3Instance,
    call: &'static str,
    ty: VarType,
    vr: *const fmi3ValueReference,
    n: usize,
    value: *const T,
    n_values: usize,
    convert: fn(T) -> f64,
) -> fmi3Status {
    with3::<M>(c, call, |inst| {
        let vrs = match value_refs(inst, call, vr, n, n_values) {
            Ok(s) => s,
            Err(e) => return e,
        };
        let vals = match slice(inst, call, "values", value, n) {
            Ok(s) => s,
            Err(e) => return e,
        };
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
        done(inst.set(call, ty, vrs, buf))
    })
}

/// A get or set of a type this FMU has no variables of (`ty_name`: Float32, Int8, ...,
/// String, Binary, Clock), in the states `allowed`: only an empty call succeeds.
///
/// # Safety
/// `vr` must point to `n` elements when `n > 0`.
pub unsafe fn refuse_type<M: Model>(
    c: fmi3Instance,
    call: &'static str,
    ty_name: &str,
    allowed: u32,
    vr: *const fmi3ValueReference,
    n: usize,
) -> fmi3Status {
    with3::<M>(c, call, |inst| {
        let vrs = match slice(inst, call, "valueReferences", vr, n) {
            Ok(s) => s,
            Err(e) => return e,
        };
        done(inst.refuse_type(call, ty_name, allowed, vrs))
    })
}

/// The states in which gets (`true`) and sets (`false`) are allowed.
pub const fn get_or_set(get: bool) -> u32 {
    if get {
        allowed::GET
    } else {
        allowed::SET
    }
}
