//! Part 1: The state-machine matrix: every FMI 2.0 Co-Simulation function called in every reachable
//! state of every FMU, against the table of the standard (FMI 2.0.x, section 4.2.4, "State
//! Machine of Calling Sequence from Master to Slave"), written out below by hand. It is NOT
//! derived from fmi2cs's own `allowed` module, so a wrong entry there shows up here.

use conformance::*;
use std::ffi::CStr;
use std::os::raw::c_char;

/// Declares the columns of the standard's table as `enum S` and lists them all in `EVERY`.
macro_rules! columns {
    ($($col:ident),* $(,)?) => {
        /// The columns of the standard's table (start/end is the column of fmi2Instantiate only).
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        enum S {
            $($col),*
        }
        const EVERY: &[S] = &[$(S::$col),*];
    };
}
columns!(
    StartEnd,
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
);
use S::*;

/// fmi2FreeInstance, fmi2Reset and the FMU-state functions.
const FREE: &[S] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
];
/// fmi2Get{Real,Integer,Boolean,String}, fmi2GetDirectionalDerivative ("always, but values for
/// debugging only" in Error).
const GET: &[S] = &[
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
];
/// fmi2Set{Real,Integer,Boolean,String} (which variables: see the footnotes of the table) and
/// fmi2SetRealInputDerivatives.
const SET: &[S] = &[Instantiated, InitializationMode, StepComplete];
const STATUS: &[S] = &[StepComplete, StepInProgress, StepFailed, Terminated];

/// FMI 2.0.x section 4.2.4: where each function may be called.
const TABLE: &[(&str, &[S])] = &[
    ("fmi2GetTypesPlatform", EVERY),
    ("fmi2GetVersion", EVERY),
    (
        "fmi2SetDebugLogging",
        &[
            Instantiated,
            InitializationMode,
            StepComplete,
            StepInProgress,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
        ],
    ),
    ("fmi2Instantiate", &[StartEnd]),
    ("fmi2FreeInstance", FREE),
    ("fmi2SetupExperiment", &[Instantiated]),
    ("fmi2EnterInitializationMode", &[Instantiated]),
    ("fmi2ExitInitializationMode", &[InitializationMode]),
    ("fmi2Terminate", &[StepComplete, StepFailed]),
    ("fmi2Reset", FREE),
    ("fmi2GetReal", GET),
    ("fmi2GetInteger", GET),
    ("fmi2GetBoolean", GET),
    ("fmi2GetString", GET),
    ("fmi2SetReal", SET),
    ("fmi2SetInteger", SET),
    ("fmi2SetBoolean", SET),
    ("fmi2SetString", SET),
    ("fmi2GetFMUstate", FREE),
    ("fmi2SetFMUstate", FREE),
    ("fmi2FreeFMUstate", FREE),
    ("fmi2SerializedFMUstateSize", FREE),
    ("fmi2SerializeFMUstate", FREE),
    ("fmi2DeSerializeFMUstate", FREE),
    ("fmi2GetDirectionalDerivative", GET),
    ("fmi2SetRealInputDerivatives", SET),
    (
        "fmi2GetRealOutputDerivatives",
        &[StepComplete, StepFailed, StepCanceled, Terminated, Error],
    ),
    ("fmi2DoStep", &[StepComplete]),
    ("fmi2CancelStep", &[StepInProgress]),
    ("fmi2GetStatus", STATUS),
    ("fmi2GetRealStatus", STATUS),
    ("fmi2GetIntegerStatus", STATUS),
    ("fmi2GetBooleanStatus", STATUS),
    ("fmi2GetStringStatus", STATUS),
];

fn column(r: Reach) -> S {
    match r {
        Reach::Instantiated => Instantiated,
        Reach::InitializationMode => InitializationMode,
        Reach::StepComplete => StepComplete,
        Reach::Terminated => Terminated,
        Reach::Error => Error,
        Reach::Fatal => Fatal,
    }
}

fn allowed(func: &str, s: S) -> bool {
    TABLE
        .iter()
        .find(|(f, _)| *f == func)
        .unwrap_or_else(|| panic!("{func} missing from the table"))
        .1
        .contains(&s)
}

/// What an allowed call with valid arguments returns, as documented in README ("The FMI layer")
/// and the modelDescription capability flags: everything fmi2OK except
/// - fmi2GetDirectionalDerivative: providesDirectionalDerivative="false" -> fmi2Error, reason logged;
/// - fmi2GetStatus / fmi2GetIntegerStatus / fmi2GetStringStatus: no such status in a synchronous
///   FMU -> fmi2Discard, as the standard prescribes for unavailable status information.
/// - fmi2SerializedFMUstateSize / fmi2SerializeFMUstate of a state holding NaN (vehicle in Error
///   after its state diverged): fmi2Error, "cannot be serialized" (JSON has no NaN).
fn documented(func: &str, fmu: &Fmu, state: Reach) -> (i32, Option<&'static str>) {
    let nan_state = fmu.id == "vehicle" && state == Reach::Error;
    match func {
        "fmi2SerializedFMUstateSize" | "fmi2SerializeFMUstate" if nan_state => (
            ERROR,
            Some("this FMU state cannot be serialized: it holds a value that is not a finite number"),
        ),
        "fmi2GetDirectionalDerivative" => (
            ERROR,
            Some("fmi2GetDirectionalDerivative: not provided by this FMU (providesDirectionalDerivative=\"false\")"),
        ),
        "fmi2GetStatus" => (DISCARD, Some("fmi2GetStatus: status kind 0 is not available")),
        "fmi2GetIntegerStatus" => (
            DISCARD,
            Some("fmi2GetIntegerStatus: status kind 0 is not available"),
        ),
        "fmi2GetStringStatus" => (
            DISCARD,
            Some("fmi2GetStringStatus: status kind 0 is not available"),
        ),
        _ => (OK, None),
    }
}

/// The state after an accepted call (FMI 2.0 state machine transitions).
fn next_state(func: &str, before: Reach) -> Reach {
    match func {
        "fmi2EnterInitializationMode" => Reach::InitializationMode,
        "fmi2ExitInitializationMode" => Reach::StepComplete,
        "fmi2Terminate" => Reach::Terminated,
        "fmi2Reset" => Reach::Instantiated,
        _ => before,
    }
}

fn vr_of(md: &ModelDescription, ty: VarType, input_only: bool) -> Vec<Vr> {
    md.first(|v| v.ty == ty && (!input_only || v.is_input()))
        .map(|v| vec![v.vr])
        .unwrap_or_default()
}

/// Calls `func` on `inst` with valid arguments. `None`: the function returns no status.
fn call(inst: &mut Inst, func: &str, ctx: &mut Ctx) -> Option<i32> {
    let f = inst.f();
    let md = inst.md();
    let c = inst.c;
    let h = md.step_size;
    unsafe {
        Some(match func {
            "fmi2GetTypesPlatform" => {
                assert_eq!(
                    CStr::from_ptr((f.get_types_platform)()).to_str(),
                    Ok("default")
                );
                return None;
            }
            "fmi2GetVersion" => {
                assert_eq!(CStr::from_ptr((f.get_version)()).to_str(), Ok("2.0"));
                return None;
            }
            "fmi2SetDebugLogging" => (f.set_debug_logging)(c, 1, 0, std::ptr::null()),
            "fmi2FreeInstance" => {
                inst.free();
                return None;
            }
            "fmi2SetupExperiment" => inst.setup(None),
            "fmi2EnterInitializationMode" => inst.enter_init(),
            "fmi2ExitInitializationMode" => inst.exit_init(),
            "fmi2Terminate" => inst.terminate(),
            "fmi2Reset" => inst.reset(),
            "fmi2GetReal" => inst.get_real(&vr_of(md, VarType::Real, false)).0,
            "fmi2GetInteger" => inst.get_integer(&vr_of(md, VarType::Integer, false)).0,
            "fmi2GetBoolean" => inst.get_boolean(&vr_of(md, VarType::Boolean, false)).0,
            "fmi2GetString" => {
                let mut v: [*const c_char; 0] = [];
                (f.get_string)(c, std::ptr::null(), 0, v.as_mut_ptr())
            }
            "fmi2SetReal" => match md.inputs(VarType::Real).next() {
                Some(u) => inst.set_real(&[u.vr], &[u.start.unwrap_or(0.0)]),
                // A closed system (crash.fmu) has no input: an empty call.
                None => inst.set_real(&[], &[]),
            },
            // Only inputs are settable in every Set state (footnotes of the table); these FMUs
            // have no Integer, Boolean or String inputs, so the call is an empty one.
            "fmi2SetInteger" => {
                let vr = vr_of(md, VarType::Integer, true);
                inst.set_integer(&vr, &vec![0; vr.len()])
            }
            "fmi2SetBoolean" => {
                let vr = vr_of(md, VarType::Boolean, true);
                inst.set_boolean(&vr, &vec![0; vr.len()])
            }
            "fmi2SetString" => (f.set_string)(c, std::ptr::null(), 0, std::ptr::null()),
            "fmi2GetFMUstate" => {
                let (st, mut s) = inst.get_state();
                if st == OK {
                    assert_eq!(inst.free_state(&mut s), OK);
                }
                st
            }
            "fmi2SetFMUstate" => inst.set_state(ctx.state),
            "fmi2FreeFMUstate" => {
                let st = inst.free_state(&mut ctx.state);
                if st == OK {
                    assert!(
                        ctx.state.is_null(),
                        "fmi2FreeFMUstate did not set *FMUstate = NULL"
                    );
                }
                st
            }
            "fmi2SerializedFMUstateSize" => {
                let mut n = 0usize;
                let st = (f.serialized_fmu_state_size)(c, ctx.state, &mut n);
                if st == OK {
                    assert!(n > 0);
                }
                st
            }
            "fmi2SerializeFMUstate" => {
                let mut buf = vec![0u8; ctx.bytes.len()];
                let st = (f.serialize_fmu_state)(c, ctx.state, buf.as_mut_ptr().cast(), buf.len());
                if st == OK {
                    assert_eq!(buf, ctx.bytes, "serializing the same state twice differs");
                }
                st
            }
            "fmi2DeSerializeFMUstate" => {
                let (st, mut s) = inst.deserialize(&ctx.bytes);
                if st == OK {
                    assert!(!s.is_null());
                    assert_eq!(inst.free_state(&mut s), OK);
                }
                st
            }
            "fmi2GetDirectionalDerivative" => (f.get_directional_derivative)(
                c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null_mut(),
            ),
            "fmi2SetRealInputDerivatives" => (f.set_real_input_derivatives)(
                c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null(),
            ),
            "fmi2GetRealOutputDerivatives" => (f.get_real_output_derivatives)(
                c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null_mut(),
            ),
            "fmi2DoStep" => {
                let t = inst.t;
                inst.do_step(t, h)
            }
            "fmi2CancelStep" => (f.cancel_step)(c),
            "fmi2GetStatus" => {
                let mut v = -1;
                (f.get_status)(c, DO_STEP_STATUS, &mut v)
            }
            "fmi2GetRealStatus" => {
                let mut v = -1.0;
                let st = (f.get_real_status)(c, LAST_SUCCESSFUL_TIME, &mut v);
                if st == OK {
                    assert_eq!(v, inst.t, "fmi2LastSuccessfulTime");
                }
                st
            }
            "fmi2GetIntegerStatus" => {
                let mut v = -1;
                (f.get_integer_status)(c, DO_STEP_STATUS, &mut v)
            }
            "fmi2GetBooleanStatus" => {
                let mut v = -1;
                let st = (f.get_boolean_status)(c, TERMINATED, &mut v);
                if st == OK {
                    assert!(v == 0 || v == 1);
                }
                st
            }
            "fmi2GetStringStatus" => {
                let mut v: *const c_char = std::ptr::null();
                (f.get_string_status)(c, DO_STEP_STATUS, &mut v)
            }
            other => panic!("no call for {other}"),
        })
    }
}

/// One cell of the matrix: a fresh instance in `state`, one call, the checks. Returns the
/// message logged for a refusal (for the report).
fn cell(fmu: &'static Fmu, state: Reach, func: &str) -> String {
    let name = format!("{}-{}-{func}", fmu.id, state.name());
    let mut cell = Cell::new(fmu, &name, state);
    let st = call(&mut cell.inst, func, &mut cell.ctx);
    let inst = &cell.inst;
    let ctxt = || {
        format!(
            "{}: {func} in {}: log:\n{}",
            fmu.id,
            state.name(),
            inst.log.text()
        )
    };
    let reported = match st {
        None => {
            assert!(inst.log.records().is_empty(), "{}", ctxt());
            if func == "fmi2FreeInstance" {
                // Accepted (void). Afterwards the pointer is unknown to the FMU: refused, no
                // crash. In Fatal the standard allows no call at all; fmi2cs still accepts
                // fmi2FreeInstance so that the memory is released (documented in README) --
                // checked the same way.
                let stale = exclusive(|| unsafe { (fmu.f.do_step)(inst.c, 0.0, 1e-3, 1) });
                assert_eq!(stale, ERROR, "{}", ctxt());
            }
            String::new()
        }
        Some(st) => {
            let expect = if state == Reach::Fatal {
                Expect::Fatal(format!("{func}: refused, the instance is in state Fatal"))
            } else if allowed(func, column(state)) {
                let (status, reason) = documented(func, fmu, state);
                Expect::Allowed {
                    status,
                    reason,
                    next: next_state(func, state).name(),
                }
            } else {
                Expect::Refused(format!(
                    "illegal call sequence: {func} in state {}",
                    state.name()
                ))
            };
            judge(inst, st, expect, &cell.before, &ctxt)
        }
    };
    cell.finish();
    reported
}

/// Every function in every reachable state of FMU `id`.
fn state_matrix(id: &str) {
    let fmu = fmu(id);
    let mut cells = 0;
    let mut refused = 0;
    for state in Reach::ALL {
        for func in FUNCTIONS.iter().filter(|f| **f != "fmi2Instantiate") {
            let msg = cell(fmu, state, func);
            cells += 1;
            if msg.contains("illegal call sequence") {
                refused += 1;
            }
            if std::env::var_os("CONFORMANCE_PRINT_MATRIX").is_some() {
                println!("{id}\t{}\t{func}\t{msg}", state.name());
            }
        }
    }
    // 33 functions (all but fmi2Instantiate) x 6 states.
    assert_eq!(cells, 33 * 6);
    // Count of (function, state) pairs the table forbids among the 5 non-Fatal states.
    let expected_refused = FUNCTIONS
        .iter()
        .filter(|f| **f != "fmi2Instantiate")
        .map(|f| {
            Reach::ALL[..5]
                .iter()
                .filter(|s| !allowed(f, column(**s)))
                .count()
        })
        .sum::<usize>();
    assert_eq!(refused, expected_refused, "{id}");
}

per_fmu!(state_matrix);

/// fmi2Instantiate is the only call of the start/end column; each FMU instantiates there.
#[test]
fn instantiate_in_the_start_state() {
    for id in FMU_IDS {
        assert!(allowed("fmi2Instantiate", StartEnd));
        assert!(!allowed("fmi2Instantiate", Instantiated));
        let mut inst = Inst::new(fmu(id), "start");
        assert_eq!(inst.machine_state().as_deref(), Some("Instantiated"));
        assert!(inst.log.records().is_empty(), "{}", inst.log.text());
        inst.free();
    }
}

/// Unreachable columns, stated so that the matrix cannot silently claim them.
#[test]
fn asynchronous_states_are_never_entered() {
    for id in FMU_IDS {
        let mut inst = reach(fmu(id), "sync", Reach::StepComplete);
        // fmi2DoStep never returns fmi2Pending (canRunAsynchronuously="false") ...
        let t = inst.t;
        assert_eq!(inst.do_step(t, inst.md().step_size), OK);
        // ... so there is never a step in progress to cancel, and no pending status to ask for.
        let st = unsafe { (inst.f().cancel_step)(inst.c) };
        expect_refused(
            &inst,
            st,
            ERROR,
            &["illegal call sequence: fmi2CancelStep in state StepComplete"],
        );
        let mut v = -1;
        let st = unsafe { (inst.f().get_status)(inst.c, PENDING_STATUS, &mut v) };
        assert_eq!(st, DISCARD);
        assert!(
            !allowed("fmi2CancelStep", StepComplete) && allowed("fmi2CancelStep", StepInProgress)
        );
        assert!(EVERY.contains(&StepFailed) && EVERY.contains(&StepCanceled));
    }
}
