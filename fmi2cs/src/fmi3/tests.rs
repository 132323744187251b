//! The FMI 3.0 edition through its C functions ([`super::ffi`]) on the state-machine tests'
//! model: every call in every state against the FMI 3.0 Co-Simulation state machine, the
//! features the FMU does not have, hostile calls (NULL instance, NULL arrays, unknown value
//! references, NaN, wrong `nValues`, calls after `fmi3Terminate`, an instance of the other
//! edition), the independent variable `time`, FMU states, a panic becoming `fmi3Fatal`, and the
//! modelDescription.

use super::ffi;
use super::instance::allowed;
use super::types::*;
use crate::instance::tests::TestModel;
use crate::instance::{Instance, State};
use crate::{Model, ValueRef};
use std::cell::RefCell;
use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

type M = TestModel;

// ---- a logMessage callback that keeps the messages ----------------------------------------

thread_local! {
    static LOG: RefCell<Vec<(fmi3Status, String, String)>> = const { RefCell::new(Vec::new()) };
}

/// Keeps status, category and message (`##` turned back into `#`). Never panics.
unsafe extern "C" fn capture(
    _env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let cat = CStr::from_ptr(category).to_string_lossy().into_owned();
    let text = CStr::from_ptr(message).to_string_lossy().replace("##", "#");
    let _ = LOG.try_with(|l| l.try_borrow_mut().map(|mut l| l.push((status, cat, text))));
}

/// The messages logged since the last call.
fn take_log() -> Vec<String> {
    LOG.with(|l| std::mem::take(&mut *l.borrow_mut()))
        .into_iter()
        .map(|(_, _, m)| m)
        .collect()
}

// ---- calls ----------------------------------------------------------------------------------

fn vr(name: &str) -> ValueRef {
    crate::declare::value_reference(M::variables(), name).expect("a variable of the test model")
}

/// `fmi3InstantiateCoSimulation` with the given instantiation token and event mode.
fn instantiate_with(
    name: &str,
    token: &str,
    event_mode: bool,
    required: &[ValueRef],
) -> fmi3Instance {
    let name = CString::new(name).unwrap();
    let token = CString::new(token).unwrap();
    let res = CString::new("/tmp/resources/").unwrap();
    unsafe {
        ffi::instantiate_co_simulation::<M>(
            name.as_ptr(),
            token.as_ptr(),
            res.as_ptr(),
            fmi3False,
            fmi3False,
            event_mode as fmi3Boolean,
            fmi3True,
            if required.is_empty() {
                null()
            } else {
                required.as_ptr()
            },
            required.len(),
            null_mut(),
            Some(capture),
            None,
        )
    }
}

fn instantiate() -> fmi3Instance {
    let c = instantiate_with("test", super::instantiation_token::<M>(), false, &[]);
    assert!(!c.is_null(), "{:?}", take_log());
    c
}

/// The instance behind a live pointer, to look at its state.
fn inst(c: fmi3Instance) -> &'static mut Instance<M> {
    // SAFETY: only called on live pointers this file instantiated.
    unsafe { &mut *(c as *mut Instance<M>) }
}

fn set_f64(c: fmi3Instance, name: &str, v: f64) -> fmi3Status {
    let r = [vr(name)];
    unsafe { super_set_f64(c, &r, &[v], 1) }
}

unsafe fn super_set_f64(c: fmi3Instance, vrs: &[ValueRef], vs: &[f64], nv: usize) -> fmi3Status {
    ffi::set_values::<M, f64>(
        c,
        "fmi3SetFloat64",
        crate::VarType::Real,
        vrs.as_ptr(),
        vrs.len(),
        vs.as_ptr(),
        nv,
        |x| x,
    )
}

fn get_f64_vr(c: fmi3Instance, r: ValueRef) -> (fmi3Status, f64) {
    let mut out = [f64::NAN];
    let s = unsafe {
        ffi::get_values::<M, f64>(
            c,
            "fmi3GetFloat64",
            crate::VarType::Real,
            [r].as_ptr(),
            1,
            out.as_mut_ptr(),
            1,
            |x| x,
        )
    };
    (s, out[0])
}

fn get_f64(c: fmi3Instance, name: &str) -> (fmi3Status, f64) {
    get_f64_vr(c, vr(name))
}

fn get_i32(c: fmi3Instance, name: &str) -> (fmi3Status, i32) {
    let mut out = [-7];
    let s = unsafe {
        ffi::get_values::<M, i32>(
            c,
            "fmi3GetInt32",
            crate::VarType::Integer,
            [vr(name)].as_ptr(),
            1,
            out.as_mut_ptr(),
            1,
            |x| x as i32,
        )
    };
    (s, out[0])
}

/// `fmi3GetBoolean` into bytes around which sentinels show that one byte per value is written.
fn get_bool(c: fmi3Instance, name: &str) -> (fmi3Status, [u8; 3]) {
    let mut out = [0xAA, 0xAA, 0xAA];
    let s = unsafe {
        ffi::get_values::<M, u8>(
            c,
            "fmi3GetBoolean",
            crate::VarType::Boolean,
            [vr(name)].as_ptr(),
            1,
            out[1..].as_mut_ptr(),
            1,
            |x| (x != 0.0) as u8,
        )
    };
    (s, out)
}

struct Step {
    status: fmi3Status,
    flags: [u8; 3],
    last_successful_time: f64,
}

fn do_step(c: fmi3Instance, t: f64, h: f64) -> Step {
    let (mut e, mut term, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
    let status =
        unsafe { ffi::do_step::<M>(c, t, h, fmi3False, &mut e, &mut term, &mut early, &mut last) };
    Step {
        status,
        flags: [e, term, early],
        last_successful_time: last,
    }
}

fn enter_init(c: fmi3Instance, start: f64, stop: Option<f64>) -> fmi3Status {
    ffi::enter_initialization_mode::<M>(
        c,
        fmi3False,
        0.0,
        start,
        stop.is_some() as u8,
        stop.unwrap_or(0.0),
    )
}

fn initialized() -> fmi3Instance {
    let c = instantiate();
    assert_eq!(enter_init(c, 0.0, Some(10.0)), fmi3Status::fmi3OK);
    assert_eq!(ffi::exit_initialization_mode::<M>(c), fmi3Status::fmi3OK);
    c
}

/// The FMI 3.0 states by letter: I Instantiated, N InitializationMode, S StepMode, T
/// Terminated, E Terminated after a model failure, X Fatal.
const STATES: [char; 6] = ['I', 'N', 'S', 'T', 'E', 'X'];

/// A new instance brought into a state by the calls a master would make, the log emptied.
fn in_state(state: char) -> fmi3Instance {
    let c = match state {
        'I' => instantiate(),
        'N' => {
            let c = instantiate();
            assert_eq!(enter_init(c, 0.0, Some(10.0)), fmi3Status::fmi3OK);
            c
        }
        'S' => initialized(),
        'T' => {
            let c = initialized();
            assert_eq!(ffi::terminate::<M>(c), fmi3Status::fmi3OK);
            c
        }
        'E' => {
            let c = initialized();
            assert_eq!(set_f64(c, "u", 100.0), fmi3Status::fmi3OK);
            assert_eq!(do_step(c, 0.0, 10.0).status, fmi3Status::fmi3Error);
            c
        }
        'X' => {
            let c = initialized();
            inst(c).panic_in = Some("fmi3DoStep".into());
            assert_eq!(do_step(c, 0.0, 0.1).status, fmi3Status::fmi3Fatal);
            c
        }
        _ => unreachable!(),
    };
    take_log();
    c
}

fn state_name(state: char) -> &'static str {
    match state {
        'I' => "Instantiated",
        'N' => "InitializationMode",
        'S' => "StepMode",
        'T' => "Terminated",
        'E' => "Terminated (after an error)",
        _ => "Fatal",
    }
}

fn core_state(state: char) -> State {
    match state {
        'I' => State::Instantiated,
        'N' => State::InitializationMode,
        'S' => State::StepComplete,
        'T' => State::Terminated,
        'E' => State::Error,
        _ => State::Fatal,
    }
}

/// The FMI 3.0 Co-Simulation state machine without Event Mode, for the calls that have a
/// state in which they are allowed (written down from the standard's common and
/// Co-Simulation states).
const STATE_TABLE: &[(&str, &str)] = &[
    ("fmi3SetDebugLogging", "INSTE"),
    ("fmi3EnterInitializationMode", "I"),
    ("fmi3ExitInitializationMode", "N"),
    ("fmi3Terminate", "S"),
    ("fmi3Reset", "INSTE"),
    ("fmi3GetFloat64", "NSTE"),
    ("fmi3GetInt32", "NSTE"),
    ("fmi3GetBoolean", "NSTE"),
    ("fmi3SetFloat64", "INS"),
    ("fmi3GetFloat32", "NSTE"),
    ("fmi3SetUInt64", "INS"),
    ("fmi3GetString", "NSTE"),
    ("fmi3SetBinary", "INS"),
    ("fmi3GetClock", ""),
    ("fmi3SetIntervalDecimal", "N"),
    ("fmi3GetFMUState", "INSTE"),
    ("fmi3FreeFMUState", "INSTE"),
    ("fmi3GetOutputDerivatives", "STE"),
    ("fmi3DoStep", "S"),
];

/// Makes `call` with arguments that are valid wherever the call is allowed.
fn perform(c: fmi3Instance, call: &str) -> fmi3Status {
    let none: [ValueRef; 0] = [];
    unsafe {
        match call {
            "fmi3SetDebugLogging" => {
                let cat = CString::new("logStatusError").unwrap();
                ffi::set_debug_logging::<M>(c, fmi3True, 1, [cat.as_ptr()].as_ptr())
            }
            "fmi3EnterInitializationMode" => enter_init(c, 0.0, Some(10.0)),
            "fmi3ExitInitializationMode" => ffi::exit_initialization_mode::<M>(c),
            "fmi3Terminate" => ffi::terminate::<M>(c),
            "fmi3Reset" => ffi::reset::<M>(c),
            "fmi3GetFloat64" => get_f64(c, "y").0,
            "fmi3GetInt32" => get_i32(c, "count").0,
            "fmi3GetBoolean" => get_bool(c, "big").0,
            "fmi3SetFloat64" => set_f64(c, "u", 1.0),
            "fmi3GetFloat32" | "fmi3GetString" => {
                ffi::refuse_type::<M>(c, leak(call), "X", ffi::get_or_set(true), none.as_ptr(), 0)
            }
            // As export.rs calls them: clocks only in Event Mode, intervals in initialization.
            "fmi3GetClock" => {
                ffi::refuse_type::<M>(c, leak(call), "X", allowed::CLOCK, none.as_ptr(), 0)
            }
            "fmi3SetIntervalDecimal" => ffi::refuse_type::<M>(
                c,
                leak(call),
                "X",
                allowed::CLOCK_INTERVAL,
                none.as_ptr(),
                0,
            ),
            "fmi3SetUInt64" | "fmi3SetBinary" => {
                ffi::refuse_type::<M>(c, leak(call), "X", ffi::get_or_set(false), none.as_ptr(), 0)
            }
            "fmi3GetFMUState" => {
                let mut s = null_mut();
                let r = ffi::get_fmu_state::<M>(c, &mut s);
                if !s.is_null() {
                    assert_eq!(ffi::free_fmu_state::<M>(c, &mut s), fmi3Status::fmi3OK);
                }
                r
            }
            "fmi3FreeFMUState" => {
                let mut s = null_mut();
                ffi::free_fmu_state::<M>(c, &mut s)
            }
            "fmi3GetOutputDerivatives" => ffi::get_output_derivatives::<M>(c, none.as_ptr(), 0, 0),
            "fmi3DoStep" => {
                let t = inst(c).time();
                do_step(c, t, 0.1).status
            }
            other => panic!("no test call for {other}"),
        }
    }
}

fn leak(s: &str) -> &'static str {
    Box::leak(s.to_string().into_boxed_str())
}

/// The state after an accepted `call` made in `state`.
fn state_after(call: &str, state: char) -> char {
    match call {
        "fmi3EnterInitializationMode" => 'N',
        "fmi3ExitInitializationMode" => 'S',
        "fmi3Terminate" => 'T',
        "fmi3Reset" => 'I',
        _ => state,
    }
}

#[test]
fn every_call_in_every_state_follows_the_fmi3_state_machine() {
    for &(call, allowed_in) in STATE_TABLE {
        for state in STATES {
            let c = in_state(state);
            let r = perform(c, call);
            if state == 'X' {
                assert_eq!(r, fmi3Status::fmi3Fatal, "{call} in Fatal");
                assert_eq!(
                    take_log(),
                    [format!("{call}: refused, the instance is in state Fatal (only fmi3FreeInstance is possible)")]
                );
            } else if allowed_in.contains(state) {
                assert_eq!(r, fmi3Status::fmi3OK, "{call} in {state}: {:?}", take_log());
                assert_eq!(
                    inst(c).state(),
                    core_state(state_after(call, state)),
                    "{call}"
                );
            } else {
                assert_eq!(r, fmi3Status::fmi3Error, "{call} in {state}");
                assert_eq!(inst(c).state(), core_state(state), "{call} in {state}");
                assert_eq!(
                    take_log(),
                    [format!(
                        "illegal call sequence: {call} in state {}",
                        state_name(state)
                    )]
                );
            }
            ffi::free_instance::<M>(c);
        }
    }
}

/// The calls of features the FMU does not have, each with the reason it logs.
fn feature_calls() -> Vec<(&'static str, &'static str)> {
    use ffi::reasons::*;
    vec![
        ("fmi3EnterEventMode", EVENT_MODE),
        ("fmi3EnterStepMode", EVENT_MODE),
        ("fmi3UpdateDiscreteStates", EVENT_MODE),
        ("fmi3EvaluateDiscreteStates", EVENT_MODE),
        ("fmi3EnterConfigurationMode", CONFIGURATION),
        ("fmi3ExitConfigurationMode", CONFIGURATION),
        ("fmi3SetTime", MODEL_EXCHANGE),
        ("fmi3GetNumberOfContinuousStates", MODEL_EXCHANGE),
        ("fmi3ActivateModelPartition", SCHEDULED_EXECUTION),
        ("fmi3GetVariableDependencies", DEPENDENCIES),
    ]
}

#[test]
fn features_the_fmu_has_not_are_refused_in_every_state_with_the_reason() {
    for (call, reason) in feature_calls() {
        for state in ['I', 'N', 'S', 'T', 'E'] {
            let c = in_state(state);
            let before = serde_json::to_string(&inst(c).snap).unwrap();
            assert_eq!(
                ffi::refuse_feature::<M>(c, call, reason),
                fmi3Status::fmi3Error
            );
            assert_eq!(
                take_log(),
                [format!(
                    "{call}: refused in state {}: {reason}",
                    state_name(state)
                )]
            );
            assert_eq!(
                serde_json::to_string(&inst(c).snap).unwrap(),
                before,
                "{call}"
            );
            ffi::free_instance::<M>(c);
        }
    }
    // Directional and adjoint derivatives: the state is checked first, then the reason given.
    let c = in_state('S');
    for (call, reason) in [
        ("fmi3GetDirectionalDerivative", ffi::reasons::DIRECTIONAL),
        ("fmi3GetAdjointDerivative", ffi::reasons::ADJOINT),
    ] {
        assert_eq!(ffi::derivative::<M>(c, call, reason), fmi3Status::fmi3Error);
        assert_eq!(take_log(), [format!("{call}: {reason}")]);
    }
    ffi::free_instance::<M>(c);
    let c = in_state('I');
    assert_eq!(
        ffi::derivative::<M>(c, "fmi3GetDirectionalDerivative", ffi::reasons::DIRECTIONAL),
        fmi3Status::fmi3Error
    );
    assert_eq!(
        take_log(),
        ["illegal call sequence: fmi3GetDirectionalDerivative in state Instantiated"]
    );
    ffi::free_instance::<M>(c);
}

#[test]
fn a_run_reports_the_fmi3_step_outputs() {
    let c = instantiate();
    assert_eq!(set_f64(c, "gain", 3.0), fmi3Status::fmi3OK);
    assert_eq!(enter_init(c, 0.5, Some(1.5)), fmi3Status::fmi3OK);
    assert_eq!(set_f64(c, "u", 2.0), fmi3Status::fmi3OK);
    // Outputs in initialization mode follow what was set (y = gain u).
    assert_eq!(get_f64(c, "y"), (fmi3Status::fmi3OK, 6.0));
    assert_eq!(ffi::exit_initialization_mode::<M>(c), fmi3Status::fmi3OK);
    let mut t = 0.5;
    for _ in 0..4 {
        let s = do_step(c, t, 0.25);
        assert_eq!(s.status, fmi3Status::fmi3OK, "{:?}", take_log());
        assert_eq!(
            s.flags,
            [0, 0, 0],
            "no event, no termination, no early return"
        );
        assert_eq!(s.last_successful_time, t + 0.25);
        t += 0.25;
    }
    // y' = gain u: 6 + 3 * 2 * 1.
    assert_eq!(get_f64(c, "y"), (fmi3Status::fmi3OK, 12.0));
    // One step past stopTime is refused, naming where the stop time came from.
    let s = do_step(c, t, 0.25);
    assert_eq!(s.status, fmi3Status::fmi3Error);
    assert_eq!(s.last_successful_time, t, "a refused step does not advance");
    assert_eq!(
        take_log(),
        ["fmi3DoStep: step to 1.75 would pass stopTime = 1.5 set in fmi3EnterInitializationMode"]
    );
    assert_eq!(ffi::terminate::<M>(c), fmi3Status::fmi3OK);
    assert_eq!(get_f64(c, "y"), (fmi3Status::fmi3OK, 12.0));
    ffi::free_instance::<M>(c);
}

#[test]
fn inputs_are_held_unless_their_derivative_input_is_set() {
    // The test model uses its input's derivative (canInterpolateInputs). FMI 3.0 has no
    // fmi2SetRealInputDerivatives: left at its start 0, der(u) holds u, y(h) = gain u h
    // exactly; set, it is fmi2SetRealInputDerivatives of order 1: y(h) = gain (u + du h/2) h.
    let d = super::input_derivatives::<M>();
    assert_eq!(d.len(), 1);
    assert_eq!(
        (d[0].of, d[0].var.name, d[0].var.unit),
        (vr("u"), "der(u)", Some("m/s"))
    );
    let der_u = super::time_vr::<M>() + 1;
    let c = instantiate();
    assert_eq!(enter_init(c, 0.0, None), fmi3Status::fmi3OK);
    assert_eq!(set_f64(c, "u", 1.5), fmi3Status::fmi3OK);
    assert_eq!(get_f64_vr(c, der_u), (fmi3Status::fmi3OK, 0.0));
    assert_eq!(ffi::exit_initialization_mode::<M>(c), fmi3Status::fmi3OK);
    let y0 = get_f64(c, "y").1;
    assert_eq!(do_step(c, 0.0, 0.5).status, fmi3Status::fmi3OK);
    let y1 = get_f64(c, "y").1;
    assert_eq!(y1, y0 + 2.0 * 1.5 * 0.5);
    assert_eq!(
        unsafe { super_set_f64(c, &[der_u], &[0.5], 1) },
        fmi3Status::fmi3OK
    );
    assert_eq!(get_f64_vr(c, der_u), (fmi3Status::fmi3OK, 0.5));
    assert_eq!(inst(c).io().derivative(vr("u")), 0.5);
    assert_eq!(do_step(c, 0.5, 0.5).status, fmi3Status::fmi3OK);
    assert_eq!(get_f64(c, "y").1, y1 + 2.0 * (1.5 + 0.5 * 0.5 * 0.5) * 0.5);
    // Refused as any input's value: NaN, and the value after the last der(u) is unknown.
    take_log();
    assert_eq!(
        unsafe { super_set_f64(c, &[der_u], &[f64::NAN], 1) },
        fmi3Status::fmi3Error
    );
    assert_eq!(
        take_log(),
        ["fmi3SetFloat64: der(u) = NaN is not a finite number"]
    );
    assert_eq!(inst(c).io().derivative(vr("u")), 0.5);
    assert_eq!(get_f64_vr(c, der_u + 1).0, fmi3Status::fmi3Error);
    ffi::free_instance::<M>(c);
}

#[test]
fn time_is_the_independent_variable_after_the_table() {
    let time = super::time_vr::<M>();
    assert_eq!(time as usize, M::variables().len());
    let c = initialized();
    assert_eq!(get_f64_vr(c, time), (fmi3Status::fmi3OK, 0.0));
    assert_eq!(do_step(c, 0.0, 0.25).status, fmi3Status::fmi3OK);
    assert_eq!(get_f64_vr(c, time), (fmi3Status::fmi3OK, 0.25));
    take_log();
    let s = unsafe { super_set_f64(c, &[time], &[1.0], 1) };
    assert_eq!(s, fmi3Status::fmi3Error);
    assert_eq!(
        take_log(),
        [format!(
            "fmi3SetFloat64: cannot set time (vr {time}): its causality is independent"
        )]
    );
    assert_eq!(get_f64_vr(c, time).1, 0.25);
    // Read as another type, and the value reference after it.
    let mut i = [0i32];
    let s = unsafe {
        ffi::get_values::<M, i32>(
            c,
            "fmi3GetInt32",
            crate::VarType::Integer,
            [time].as_ptr(),
            1,
            i.as_mut_ptr(),
            1,
            |x| x as i32,
        )
    };
    assert_eq!(s, fmi3Status::fmi3Error);
    assert_eq!(
        take_log(),
        [format!(
            "fmi3GetInt32: value reference {time} is time of type Float64, not Int32"
        )]
    );
    assert_eq!(get_f64_vr(c, time + 2).0, fmi3Status::fmi3Error);
    assert_eq!(
        take_log(),
        [format!(
            "fmi3GetFloat64: unknown value reference {} (this FMU has 0..{}, {time} for time and {}..{} for the input derivatives)",
            time + 2,
            time - 1,
            time + 1,
            time + 1
        )]
    );
    ffi::free_instance::<M>(c);
}

#[test]
fn booleans_are_one_byte() {
    let c = initialized();
    assert_eq!(get_bool(c, "big"), (fmi3Status::fmi3OK, [0xAA, 0, 0xAA]));
    assert_eq!(set_f64(c, "u", 100.0), fmi3Status::fmi3OK);
    assert_eq!(do_step(c, 0.0, 1.0).status, fmi3Status::fmi3OK); // y = 200 m > 100 m
    assert_eq!(get_bool(c, "big"), (fmi3Status::fmi3OK, [0xAA, 1, 0xAA]));
    ffi::free_instance::<M>(c);
}

#[test]
fn hostile_calls_are_refused_and_change_nothing() {
    // No instance: nothing to log to, fmi3Error, no crash; freeing NULL is ignored.
    assert_eq!(
        ffi::exit_initialization_mode::<M>(null_mut()),
        fmi3Status::fmi3Error
    );
    assert_eq!(do_step(null_mut(), 0.0, 0.1).status, fmi3Status::fmi3Error);
    let mut bogus = 0u64;
    let bogus = &mut bogus as *mut u64 as fmi3Instance;
    assert_eq!(ffi::reset::<M>(bogus), fmi3Status::fmi3Error);
    ffi::free_instance::<M>(null_mut());
    ffi::free_instance::<M>(bogus);
    assert!(take_log().is_empty());

    let c = initialized();
    let before = serde_json::to_string(&inst(c).snap).unwrap();
    let refused = |s: fmi3Status, message: &str| {
        assert_eq!(s, fmi3Status::fmi3Error, "{message}");
        assert_eq!(take_log(), [message]);
        assert_eq!(
            serde_json::to_string(&inst(c).snap).unwrap(),
            before,
            "{message}"
        );
    };
    let u = vr("u");
    // NULL arrays with a nonzero length.
    refused(
        unsafe {
            ffi::set_values::<M, f64>(
                c,
                "fmi3SetFloat64",
                crate::VarType::Real,
                null(),
                1,
                [1.0].as_ptr(),
                1,
                |x| x,
            )
        },
        "fmi3SetFloat64: valueReferences is NULL but its length is 1",
    );
    refused(
        unsafe {
            ffi::get_values::<M, f64>(
                c,
                "fmi3GetFloat64",
                crate::VarType::Real,
                [u].as_ptr(),
                1,
                null_mut(),
                1,
                |x| x,
            )
        },
        "fmi3GetFloat64: values is NULL but its length is 1",
    );
    // nValues that does not match.
    refused(
        unsafe { super_set_f64(c, &[u], &[1.0], 2) },
        "fmi3SetFloat64: nValues = 2 but nValueReferences = 1 (every variable of this FMU is a scalar: one value per value reference)",
    );
    // Unknown value reference, wrong type, NaN, out of range, a fixed parameter after init.
    refused(
        unsafe { super_set_f64(c, &[99], &[1.0], 1) },
        "fmi3SetFloat64: unknown value reference 99 (this FMU has 0..5, 6 for time and 7..7 for the input derivatives)",
    );
    refused(
        unsafe { super_set_f64(c, &[vr("count")], &[1.0], 1) },
        "fmi3SetFloat64: value reference 1 is count of type Int32, not Float64",
    );
    refused(
        set_f64(c, "u", f64::NAN),
        "fmi3SetFloat64: u = NaN is not a finite number",
    );
    refused(
        set_f64(c, "u", 250.0),
        "fmi3SetFloat64: u = 250 is outside its allowed range [-100, 100] m",
    );
    refused(
        set_f64(c, "gain", 1.0),
        "fmi3SetFloat64: cannot set gain (vr 0): it is a fixed parameter and the instance is in state StepMode (set parameters before fmi3ExitInitializationMode)",
    );
    // A type the FMU has none of, a value reference of another type.
    refused(
        unsafe { ffi::refuse_type::<M>(c, "fmi3GetFloat32", "Float32", ffi::get_or_set(true), [u].as_ptr(), 1) },
        "fmi3GetFloat32: value reference 2 is u of type Float64, not Float32 (this FMU has no Float32 variables)",
    );
    // Bad steps and NULL step outputs.
    refused(
        do_step(c, 0.0, 0.0).status,
        "fmi3DoStep: communicationStepSize = 0 must be > 0 and finite",
    );
    refused(
        do_step(c, 0.5, 0.1).status,
        "fmi3DoStep: currentCommunicationPoint = 0.5 does not match the FMU's time 0",
    );
    let mut b = 0u8;
    refused(
        unsafe { ffi::do_step::<M>(c, 0.0, 0.1, fmi3False, &mut b, &mut b, null_mut(), &mut 0.0) },
        "fmi3DoStep: earlyReturn is NULL",
    );
    // An instance of the other edition.
    let two = unsafe {
        let name = CString::new("two").unwrap();
        let guid = CString::new(crate::guid::<M>()).unwrap();
        crate::ffi::instantiate::<M>(
            name.as_ptr(),
            crate::types::fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            null(),
            0,
            0,
        )
    };
    assert!(!two.is_null());
    assert_eq!(enter_init(two, 0.0, None), fmi3Status::fmi3Error);
    assert_eq!(inst(two).state(), State::Instantiated);
    // fmi3FreeInstance does not free it (it would be gone for its fmi2* caller), and an FMI 3.0
    // instance is not freed by fmi2FreeInstance.
    ffi::free_instance::<M>(two);
    assert_eq!(inst(two).state(), State::Instantiated);
    take_log();
    crate::ffi::free_instance::<M>(c);
    assert!(crate::ffi::is_live_instance(c));
    assert_eq!(
        take_log(),
        ["fmi2FreeInstance: refused, the instance was made by fmi3InstantiateCoSimulation; call the functions of that edition"]
    );
    crate::ffi::free_instance::<M>(two);
    assert!(!crate::ffi::is_live_instance(two));
    // After fmi3Terminate: no step, no set.
    assert_eq!(ffi::terminate::<M>(c), fmi3Status::fmi3OK);
    take_log();
    assert_eq!(do_step(c, 0.0, 0.1).status, fmi3Status::fmi3Error);
    assert_eq!(set_f64(c, "u", 1.0), fmi3Status::fmi3Error);
    assert_eq!(
        take_log(),
        [
            "illegal call sequence: fmi3DoStep in state Terminated",
            "illegal call sequence: fmi3SetFloat64 in state Terminated"
        ]
    );
    ffi::free_instance::<M>(c);
}

#[test]
fn instantiation_refuses_what_the_fmu_cannot_do() {
    let token = super::instantiation_token::<M>();
    assert!(instantiate_with("t", token, true, &[]).is_null());
    assert_eq!(
        take_log(),
        ["fmi3InstantiateCoSimulation: eventModeUsed = true requested, but fmi2cs_state_machine_test has no Event Mode (hasEventMode=\"false\"): instantiate with eventModeUsed = false"]
    );
    assert!(instantiate_with("t", token, false, &[vr("u")]).is_null());
    assert_eq!(
        take_log(),
        ["fmi3InstantiateCoSimulation: 1 requiredIntermediateVariables given, but this FMU provides no intermediate update (providesIntermediateUpdate=\"false\", no variable has intermediateUpdate=\"true\")"]
    );
    // The FMI 2.0 GUID is not the instantiation token.
    let guid = crate::guid::<M>();
    assert_ne!(guid, token);
    assert!(instantiate_with("t", guid, false, &[]).is_null());
    assert_eq!(
        take_log(),
        [format!("fmi3InstantiateCoSimulation: instantiationToken \"{guid}\" does not match this FMU's {token} (modelDescription.xml and binary differ, or it is the FMI 2.0 GUID)")]
    );
    assert!(instantiate_with(" ", token, false, &[]).is_null());
    assert_eq!(
        take_log(),
        ["fmi3InstantiateCoSimulation: instanceName must be a non-empty string"]
    );
    let name = CString::new("me").unwrap();
    let me = unsafe {
        ffi::instantiate_other::<M>(
            "fmi3InstantiateModelExchange",
            "ModelExchange",
            name.as_ptr(),
            null_mut(),
            Some(capture),
        )
    };
    assert!(me.is_null());
    assert_eq!(
        take_log(),
        ["fmi3InstantiateModelExchange: fmi2cs_state_machine_test supports only Co-Simulation (its modelDescription has no <ModelExchange>): use fmi3InstantiateCoSimulation"]
    );
    // A NULL logger is fine.
    let c = unsafe {
        let name = CString::new("quiet").unwrap();
        let token = CString::new(token).unwrap();
        ffi::instantiate_co_simulation::<M>(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            0,
            0,
            null(),
            0,
            null_mut(),
            None,
            None,
        )
    };
    assert!(!c.is_null());
    assert_eq!(ffi::exit_initialization_mode::<M>(c), fmi3Status::fmi3Error);
    ffi::free_instance::<M>(c);
}

#[test]
fn a_panic_becomes_fmi3_fatal_and_only_free_is_left() {
    let c = initialized();
    inst(c).panic_in = Some("fmi3DoStep".into());
    let s = do_step(c, 0.0, 0.1);
    assert_eq!(s.status, fmi3Status::fmi3Fatal);
    let log = LOG.with(|l| std::mem::take(&mut *l.borrow_mut()));
    assert_eq!(log.len(), 1);
    assert_eq!(log[0].0, fmi3Status::fmi3Fatal);
    assert_eq!(log[0].1, "logStatusFatal");
    assert!(
        log[0].2.starts_with(
            "fmi3DoStep: internal error (panic: test hook: panic on purpose in fmi3DoStep)"
        ),
        "{}",
        log[0].2
    );
    assert_eq!(ffi::reset::<M>(c), fmi3Status::fmi3Fatal);
    assert_eq!(get_f64(c, "y").0, fmi3Status::fmi3Fatal);
    ffi::free_instance::<M>(c);
    // Other instances carry on.
    let d = initialized();
    assert_eq!(do_step(d, 0.0, 0.1).status, fmi3Status::fmi3OK);
    ffi::free_instance::<M>(d);
}

#[test]
fn fmu_states_round_trip_and_stay_in_their_edition() {
    let c = initialized();
    assert_eq!(set_f64(c, "u", 1.0), fmi3Status::fmi3OK);
    assert_eq!(do_step(c, 0.0, 0.5).status, fmi3Status::fmi3OK);
    let mut s = null_mut();
    assert_eq!(
        unsafe { ffi::get_fmu_state::<M>(c, &mut s) },
        fmi3Status::fmi3OK
    );
    let mut size = 0usize;
    assert_eq!(
        unsafe { ffi::serialized_fmu_state_size::<M>(c, s, &mut size) },
        fmi3Status::fmi3OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe { ffi::serialize_fmu_state::<M>(c, s, bytes.as_mut_ptr(), size) },
        fmi3Status::fmi3OK
    );
    assert_eq!(do_step(c, 0.5, 0.5).status, fmi3Status::fmi3OK);
    let ahead = get_f64(c, "y").1;
    // Back to the state, and from its bytes into a new instance.
    assert_eq!(ffi::set_fmu_state::<M>(c, s), fmi3Status::fmi3OK);
    assert_eq!(inst(c).time(), 0.5);
    let d = instantiate();
    let mut restored = null_mut();
    assert_eq!(
        unsafe { ffi::deserialize_fmu_state::<M>(d, bytes.as_ptr(), size, &mut restored) },
        fmi3Status::fmi3OK
    );
    assert_eq!(ffi::set_fmu_state::<M>(d, restored), fmi3Status::fmi3OK);
    for x in [c, d] {
        assert_eq!(do_step(x, 0.5, 0.5).status, fmi3Status::fmi3OK);
        assert_eq!(get_f64(x, "y").1.to_bits(), ahead.to_bits());
    }
    // A state serialized by the FMI 2.0 edition is refused.
    let snap = inst(c).get_fmu_state().unwrap();
    let two = crate::instance::serialize_state(&snap, crate::instance::Edition::Fmi2);
    let mut other = null_mut();
    take_log();
    assert_eq!(
        unsafe { ffi::deserialize_fmu_state::<M>(d, two.as_ptr(), two.len(), &mut other) },
        fmi3Status::fmi3Error
    );
    let log = take_log();
    assert!(
        log[0].starts_with(
            "fmi3DeserializeFMUState: the FMU state belongs to fmi2cs_state_machine_test {"
        ),
        "{log:?}"
    );
    assert!(log[0].ends_with(" (FMI 3.0)"), "{log:?}");
    // An FMU state made by the FMI 2.0 functions is refused by the FMI 3.0 ones (set, free,
    // serialize, overwrite in place), and stays live for its own edition.
    let snap = inst(c).get_fmu_state().unwrap();
    let mut two = crate::ffi::register_state(snap, crate::instance::Edition::Fmi2);
    assert_eq!(ffi::set_fmu_state::<M>(c, two), fmi3Status::fmi3Error);
    assert_eq!(
        unsafe { ffi::free_fmu_state::<M>(c, &mut two) },
        fmi3Status::fmi3Error
    );
    assert!(!two.is_null());
    assert_eq!(
        unsafe { ffi::serialized_fmu_state_size::<M>(c, two, &mut size) },
        fmi3Status::fmi3Error
    );
    assert_eq!(
        unsafe { ffi::get_fmu_state::<M>(c, &mut two) },
        fmi3Status::fmi3Error
    );
    let log = take_log();
    assert_eq!(log.len(), 4, "{log:?}");
    assert!(
        log.iter().all(|m| m.ends_with("FMUstate was made by the FMI 2.0 functions (fmi2GetFMUstate, fmi2DeSerializeFMUstate); FMU states stay in the edition that made them")),
        "{log:?}"
    );
    assert!(crate::ffi::state_is_live(two));
    drop(unsafe { Box::from_raw(two as *mut crate::instance::Snapshot<M>) });
    crate::ffi::registry()
        .states
        .lock()
        .unwrap()
        .remove(&(two as usize));
    take_log();
    for (x, mut st) in [(c, s), (d, restored)] {
        assert_eq!(
            unsafe { ffi::free_fmu_state::<M>(x, &mut st) },
            fmi3Status::fmi3OK
        );
        assert!(st.is_null());
        ffi::free_instance::<M>(x);
    }
}

#[test]
fn log_messages_escape_the_value_reference_marker() {
    let c = initialized();
    let cat = CString::new("log#1").unwrap();
    let s = unsafe { ffi::set_debug_logging::<M>(c, fmi3True, 1, [cat.as_ptr()].as_ptr()) };
    assert_eq!(s, fmi3Status::fmi3Error);
    let raw = LOG.with(|l| std::mem::take(&mut *l.borrow_mut()));
    // `capture` turned `##` back into `#`: the FMU sent `log##1`.
    assert_eq!(
        raw[0].2,
        "fmi3SetDebugLogging: unknown log category \"log#1\" (known: logStatusWarning, logStatusError, logStatusFatal, logCalls)"
    );
    assert_eq!(
        (raw[0].0, raw[0].1.as_str()),
        (fmi3Status::fmi3Error, "logStatusError")
    );
    ffi::free_instance::<M>(c);
}

#[test]
fn the_fmi3_model_description_declares_the_same_variables() {
    let x = super::xml::model_description::<M>();
    let token = super::instantiation_token::<M>();
    assert!(x.contains(&format!(
        r#"fmiVersion="3.0" modelName="fmi2cs_state_machine_test" instantiationToken="{token}""#
    )));
    for (i, v) in M::variables().iter().enumerate() {
        assert!(
            x.contains(&format!(r#"name="{}" valueReference="{i}""#, v.name)),
            "{} at {i}",
            v.name
        );
    }
    assert!(x.contains(r#"<Float64 name="time" valueReference="6" description="Simulation time (the independent variable)" causality="independent" variability="continuous" declaredType="s"/>"#));
    let der = x.lines().find(|l| l.contains("der(u)")).unwrap_or_default();
    assert!(x.contains(r#"<Float64 name="der(u)" valueReference="7" description="First time derivative of u over the coming communication step (0: u is held); fmi2SetRealInputDerivatives of order 1 in the FMI 2.0 edition" causality="input" variability="continuous" declaredType="m/s" start="0" derivative="2"/>"#), "{der}");
    assert!(x.contains(r#"<Float64Type name="m/s" unit="m/s"/>"#));
    assert!(x.contains(r#"<Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>"#));
    assert!(x.contains(r#"<Int32 name="count" valueReference="1""#));
    assert!(x.contains(r#"<Boolean name="big" valueReference="4""#));
    assert!(x.contains(r#"<Output valueReference="3"/>"#));
    assert!(x.contains(r#"<InitialUnknown valueReference="4"/>"#));
    assert!(x.contains(r#"hasEventMode="false""#));
    // The token is the hash of the document without it.
    let without = x.replace(token, "");
    assert_eq!(crate::xml::hash_guid(&without), token);
    super::xml::check_table(M::variables()).unwrap();
}
