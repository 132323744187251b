//! One model instance driven through the FMI layer's C functions called in-process
//! (`fmi2cs::ffi::*::<Model>`, the functions that `export_fmu!` exports), without a shared
//! library in between: what the bench's allocation count (section 6) and `tests/no_alloc.rs`
//! use to see every heap allocation of the `fmi2DoStep` path.

use fmi2cs::ffi;
use fmi2cs::types::*;
use fmi2cs::vars::VarType;
use fmi2cs::{Causality, Model, ValueRef};
use std::ffi::CString;
use std::marker::PhantomData;

/// The value reference of `M`'s variable `name` (panics if `M` has none of that name).
pub fn vr<M: Model>(name: &str) -> ValueRef {
    M::variables()
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}")) as ValueRef
}

/// The value references of `M`'s Real variables of `causality`, in order.
pub fn real_vrs<M: Model>(causality: Causality) -> Vec<ValueRef> {
    M::variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == causality && v.ty == VarType::Real)
        .map(|(i, _)| i as ValueRef)
        .collect()
}

/// An instance made by `ffi::instantiate::<M>`, freed when dropped. Every call panics, naming
/// the call, on a status other than `fmi2OK` (without allocating when it is `fmi2OK`).
pub struct FfiInstance<M: Model> {
    c: fmi2Component,
    _m: PhantomData<M>,
}

fn assert_ok(call: &str, status: fmi2Status) {
    assert_eq!(status, fmi2Status::fmi2OK, "{call}");
}

impl<M: Model> FfiInstance<M> {
    /// Instantiated with NULL callbacks (no logger) and loggingOn = false, `params` set (as
    /// Integer or Real, by the variable's type), initialized at t = 0.
    pub fn new(params: &[(&str, f64)]) -> Self {
        let name = CString::new("bench").expect("name");
        let guid = CString::new(fmi2cs::guid::<M>()).expect("guid");
        // SAFETY: valid C strings, NULL callbacks (allowed: no logger), loggingOn = false.
        let c = unsafe {
            ffi::instantiate::<M>(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                fmi2False,
                fmi2False,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate");
        let inst = FfiInstance { c, _m: PhantomData };
        assert_ok(
            "fmi2SetupExperiment",
            ffi::setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0),
        );
        for (n, v) in params {
            if M::variables()[vr::<M>(n) as usize].ty == VarType::Integer {
                inst.set_integer(n, *v as i32);
            } else {
                inst.set_reals(&[vr::<M>(n)], &[*v]);
            }
        }
        assert_ok(
            "fmi2EnterInitializationMode",
            ffi::enter_initialization_mode::<M>(c),
        );
        assert_ok(
            "fmi2ExitInitializationMode",
            ffi::exit_initialization_mode::<M>(c),
        );
        inst
    }

    /// The `fmi2Component`, for calling `fmi2cs::ffi` directly.
    pub fn component(&self) -> fmi2Component {
        self.c
    }

    /// `fmi2SetInteger` of one variable.
    pub fn set_integer(&self, name: &str, value: i32) {
        self.set(
            "fmi2SetInteger",
            VarType::Integer,
            &[vr::<M>(name)],
            &[value],
            |x| x as f64,
        );
    }

    /// `fmi2SetReal`.
    pub fn set_reals(&self, vrs: &[ValueRef], values: &[f64]) {
        self.set("fmi2SetReal", VarType::Real, vrs, values, |x| x);
    }

    fn set<T: Copy>(
        &self,
        call: &'static str,
        ty: VarType,
        vrs: &[ValueRef],
        values: &[T],
        convert: fn(T) -> f64,
    ) {
        assert_eq!(vrs.len(), values.len(), "{call}");
        // SAFETY: both arrays hold vrs.len() elements.
        let s = unsafe {
            ffi::set_values::<M, T>(
                self.c,
                call,
                ty,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                convert,
            )
        };
        assert_ok(call, s);
    }

    /// `fmi2GetReal` into `out` (as long as `vrs`).
    pub fn get_reals(&self, vrs: &[ValueRef], out: &mut [f64]) {
        let call = "fmi2GetReal";
        assert_eq!(vrs.len(), out.len(), "{call}");
        // SAFETY: both arrays hold vrs.len() elements.
        let s = unsafe {
            ffi::get_values::<M, f64>(
                self.c,
                call,
                VarType::Real,
                vrs.as_ptr(),
                vrs.len(),
                out.as_mut_ptr(),
                |x| x,
            )
        };
        assert_ok(call, s);
    }

    /// `fmi2SetRealInputDerivatives` of order 1 (at most 64 values).
    pub fn set_input_derivatives(&self, vrs: &[ValueRef], derivatives: &[f64]) {
        let call = "fmi2SetRealInputDerivatives";
        let orders = [1; 64];
        assert!(
            vrs.len() == derivatives.len() && vrs.len() <= orders.len(),
            "{call}"
        );
        // SAFETY: the three arrays hold at least vrs.len() elements.
        let s = unsafe {
            ffi::set_real_input_derivatives::<M>(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                derivatives.as_ptr(),
            )
        };
        assert_ok(call, s);
    }

    /// `fmi2DoStep(t, h)`.
    pub fn do_step(&self, t: f64, h: f64) {
        assert_ok("fmi2DoStep", ffi::do_step::<M>(self.c, t, h, fmi2True));
    }

    /// The heap allocations (see [`crate::alloc`]) of `steps` doSteps of `h` from `*t`, which
    /// is advanced.
    pub fn count_do_steps(&self, t: &mut f64, steps: u32, h: f64) -> u64 {
        let (n, ()) = crate::alloc::counting(|| {
            for _ in 0..steps {
                self.do_step(*t, h);
                *t += h;
            }
        });
        n
    }
}

impl<M: Model> Drop for FfiInstance<M> {
    fn drop(&mut self) {
        ffi::free_instance::<M>(self.c);
    }
}
