//! [`export_fmu!`](crate::export_fmu): the `#[no_mangle]` `fmi2*` and `fmi3*` symbols of one
//! model.
//!
//! Each exported function forwards to its generic counterpart in [`crate::ffi`] with the model
//! type filled in (and, for the typed get/set/status calls, the call's name, type and value
//! conversion); the checks and the work are all there.

/// Exports every FMI 2.0 Co-Simulation function for `$model` with `#[no_mangle]`, and every
/// function of FMI 3.0 (`fmi3Functions.h`, see [`crate::fmi3`]): one library serves both
/// editions.
///
/// Invoke it once, in the cdylib crate of the model, behind a cargo feature, so that crates
/// linking several models as rlibs do not get duplicate symbols.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        const _: () = {
            use $crate::ffi;
            use $crate::types::*;
            use $crate::vars::VarType;
            type M = $model;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const fmi2Char {
                ffi::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const fmi2Char {
                ffi::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cats: *const fmi2String,
            ) -> fmi2Status {
                ffi::set_debug_logging::<M>(c, on, n, cats)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                ty: fmi2Type,
                guid: fmi2String,
                res: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                ffi::instantiate::<M>(name, ty, guid, res, functions, visible, logging_on)
            }
            #[no_mangle]
            pub extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                ffi::free_instance::<M>(c)
            }
            #[no_mangle]
            pub extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tol_def: fmi2Boolean,
                tol: fmi2Real,
                start: fmi2Real,
                stop_def: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                ffi::setup_experiment::<M>(c, tol_def, tol, start, stop_def, stop)
            }
            #[no_mangle]
            pub extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                ffi::enter_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                ffi::exit_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                ffi::terminate::<M>(c)
            }
            #[no_mangle]
            pub extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                ffi::reset::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                ffi::get_values::<M, fmi2Real>(c, "fmi2GetReal", VarType::Real, vr, n, v, |x| x)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                ffi::get_values::<M, fmi2Integer>(
                    c,
                    "fmi2GetInteger",
                    VarType::Integer,
                    vr,
                    n,
                    v,
                    |x| x as fmi2Integer,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                ffi::get_values::<M, fmi2Boolean>(
                    c,
                    "fmi2GetBoolean",
                    VarType::Boolean,
                    vr,
                    n,
                    v,
                    |x| if x != 0.0 { fmi2True } else { fmi2False },
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                _v: *mut fmi2String,
            ) -> fmi2Status {
                ffi::get_string::<M>(c, vr, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Real,
            ) -> fmi2Status {
                ffi::set_values::<M, fmi2Real>(c, "fmi2SetReal", VarType::Real, vr, n, v, |x| x)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> fmi2Status {
                ffi::set_values::<M, fmi2Integer>(
                    c,
                    "fmi2SetInteger",
                    VarType::Integer,
                    vr,
                    n,
                    v,
                    |x| x as f64,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> fmi2Status {
                ffi::set_values::<M, fmi2Boolean>(
                    c,
                    "fmi2SetBoolean",
                    VarType::Boolean,
                    vr,
                    n,
                    v,
                    |x| if x != fmi2False { 1.0 } else { 0.0 },
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                _v: *const fmi2String,
            ) -> fmi2Status {
                ffi::set_string::<M>(c, vr, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                ffi::get_fmu_state::<M>(c, s, $crate::instance::Edition::Fmi2)
            }
            #[no_mangle]
            pub extern "C" fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
                ffi::set_fmu_state::<M>(c, s, $crate::instance::Edition::Fmi2)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                ffi::free_fmu_state::<M>(c, s, $crate::instance::Edition::Fmi2)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                ffi::serialized_fmu_state_size::<M>(c, s, size, $crate::instance::Edition::Fmi2)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                b: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                ffi::serialize_fmu_state::<M>(
                    c,
                    s,
                    b as *mut u8,
                    size,
                    $crate::instance::Edition::Fmi2,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                b: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                ffi::deserialize_fmu_state::<M>(
                    c,
                    b as *const u8,
                    size,
                    s,
                    $crate::instance::Edition::Fmi2,
                )
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _u: *const fmi2ValueReference,
                _nu: usize,
                _z: *const fmi2ValueReference,
                _nz: usize,
                _dv: *const fmi2Real,
                _dz: *mut fmi2Real,
            ) -> fmi2Status {
                ffi::get_directional_derivative::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                order: *const fmi2Integer,
                v: *const fmi2Real,
            ) -> fmi2Status {
                ffi::set_real_input_derivatives::<M>(c, vr, n, order, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                _order: *const fmi2Integer,
                _v: *mut fmi2Real,
            ) -> fmi2Status {
                ffi::get_real_output_derivatives::<M>(c, vr, n)
            }
            #[no_mangle]
            pub extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                no_prior: fmi2Boolean,
            ) -> fmi2Status {
                ffi::do_step::<M>(c, t, h, no_prior)
            }
            #[no_mangle]
            pub extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                ffi::cancel_step::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Status,
            ) -> fmi2Status {
                ffi::get_status::<M, fmi2Status>(
                    c,
                    "fmi2GetStatus",
                    k,
                    v,
                    ffi::answers::status::<M>,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                ffi::get_status::<M, fmi2Real>(
                    c,
                    "fmi2GetRealStatus",
                    k,
                    v,
                    ffi::answers::real::<M>,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                ffi::get_status::<M, fmi2Integer>(
                    c,
                    "fmi2GetIntegerStatus",
                    k,
                    v,
                    ffi::answers::integer::<M>,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                ffi::get_status::<M, fmi2Boolean>(
                    c,
                    "fmi2GetBooleanStatus",
                    k,
                    v,
                    ffi::answers::boolean::<M>,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2String,
            ) -> fmi2Status {
                ffi::get_status::<M, fmi2String>(
                    c,
                    "fmi2GetStringStatus",
                    k,
                    v,
                    ffi::answers::string::<M>,
                )
            }
        };
        $crate::__export_fmi3!($model);
    };
}
