//! The Co-Simulation functions: input and output derivatives, stepping, status.

use super::*;

/// # Safety
/// Arrays must hold `n` elements when `n > 0`.
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetRealInputDerivatives", |inst| {
        let call = "fmi2SetRealInputDerivatives";
        let r = (|| {
            let vrs: &[ValueRef] = slice(inst, call, "vr", vr, n)?;
            let orders = slice(inst, call, "order", order, n)?;
            let values = slice(inst, call, "value", value, n)?;
            inst.set_input_derivatives(vrs, orders, values)
        })();
        status(r)
    })
}

/// `maxOutputDerivativeOrder="0"`: only empty calls succeed.
///
/// # Safety
/// `vr` must hold `n` elements when `n > 0`.
pub unsafe fn get_real_output_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetRealOutputDerivatives", |inst| {
        let call = "fmi2GetRealOutputDerivatives";
        if let Err(e) = inst.check_state(call, allowed::GET_OUTPUT_DERIVATIVES) {
            return e;
        }
        match slice(inst, call, "vr", vr, n) {
            Ok([]) => fmi2Status::fmi2OK,
            Ok(_) => inst.error(&format!(
                "{call}: output derivatives are not provided (maxOutputDerivativeOrder=\"0\")"
            )),
            Err(e) => e,
        }
    })
}

pub fn do_step<M: Model>(
    c: fmi2Component,
    t: f64,
    h: f64,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2DoStep", |inst| status(inst.do_step(t, h)))
}

pub fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2CancelStep", |inst| {
        status(inst.check_state("fmi2CancelStep", allowed::CANCEL_STEP))
    })
}

/// `fmi2GetStatus` / `fmi2Get*Status`: the FMU runs synchronously, so only
/// `fmi2LastSuccessfulTime` (Real) and `fmi2Terminated` (Boolean) have an answer; other kinds
/// return `fmi2Discard` as the standard prescribes for information that is not available.
///
/// # Safety
/// `out` must be NULL or writable.
pub unsafe fn get_status<M: Model, T>(
    c: fmi2Component,
    call: &'static str,
    kind: fmi2StatusKind,
    out: *mut T,
    answer: fn(&Instance<M>, fmi2StatusKind) -> Option<T>,
) -> fmi2Status {
    with_instance::<M>(c, call, |inst| {
        if let Err(e) = inst.check_state(call, allowed::GET_STATUS) {
            return e;
        }
        if out.is_null() {
            return inst.error(&format!("{call}: value pointer is NULL"));
        }
        match answer(inst, kind) {
            Some(v) => {
                *out = v;
                fmi2Status::fmi2OK
            }
            None => {
                inst.warning(&format!(
                    "{call}: status kind {kind} is not available (the FMU runs synchronously)"
                ));
                fmi2Status::fmi2Discard
            }
        }
    })
}

/// Answers of the status functions.
pub mod answers {
    use super::*;
    pub fn status<M: Model>(_: &Instance<M>, _: fmi2StatusKind) -> Option<fmi2Status> {
        None
    }
    pub fn real<M: Model>(inst: &Instance<M>, kind: fmi2StatusKind) -> Option<f64> {
        (kind == fmi2LastSuccessfulTime).then(|| inst.time())
    }
    pub fn integer<M: Model>(_: &Instance<M>, _: fmi2StatusKind) -> Option<fmi2Integer> {
        None
    }
    pub fn boolean<M: Model>(inst: &Instance<M>, kind: fmi2StatusKind) -> Option<fmi2Boolean> {
        (kind == fmi2Terminated).then_some(if inst.state() == State::Terminated {
            fmi2True
        } else {
            fmi2False
        })
    }
    pub fn string<M: Model>(_: &Instance<M>, _: fmi2StatusKind) -> Option<fmi2String> {
        None
    }
}
