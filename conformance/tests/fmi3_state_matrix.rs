//! FMI 3.0, part 1: the state-machine matrix: every function of `fmi3Functions.h` called in every
//! reachable state of every FMU's FMI 3.0 edition, against the standard's state machine (FMI
//! 3.0.2, sections 3.3 "State Machine and Semantics" (common states, super states FMU State
//! Setable and Initialized) and 4.2 "State Machine for Co-Simulation"), whose "Allowed Function
//! Calls" of each state are written out below by hand. Not derived from fmi2cs's own `allowed`
//! sets, so a wrong entry there shows up here.
//!
//! The FMUs have no Event Mode, no clocks, no structural parameters, no intermediate update and
//! are Co-Simulation only, so the states reachable from outside are Instantiated,
//! InitializationMode, StepMode and Terminated (also entered by a model failure, which the layer
//! names "Terminated (after an error)"), plus Fatal after a panic. The functions of the
//! features the FMU lacks ([`FEATURE`]) are refused in every state with the reason logged.

use conformance::*;
use std::ffi::CStr;
use std::ptr::{null, null_mut};

/// The states of FMI 3.0 Co-Simulation (StartAndEnd is the column of the instantiate
/// functions only).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum S {
    StartAndEnd,
    ConfigurationMode,
    Instantiated,
    InitializationMode,
    EventMode,
    StepMode,
    IntermediateUpdateMode,
    ReconfigurationMode,
    StepDiscarded,
    Terminated,
}
use S::*;

/// Super state FMU State Setable: every state from instantiation on.
const SETABLE: &[S] = &[
    ConfigurationMode,
    Instantiated,
    InitializationMode,
    EventMode,
    StepMode,
    IntermediateUpdateMode,
    ReconfigurationMode,
    StepDiscarded,
    Terminated,
];
/// `fmi3Get{VariableType}`: Initialization Mode, Event Mode, Step Mode, Intermediate Update
/// Mode (the intermediate variables), Terminated.
const GET: &[S] = &[
    InitializationMode,
    EventMode,
    StepMode,
    IntermediateUpdateMode,
    Terminated,
];
/// `fmi3Set{VariableType}`: Instantiated, Initialization Mode, Event Mode, Step Mode,
/// Intermediate Update Mode, (Re)Configuration Mode (structural parameters).
const SET: &[S] = &[
    ConfigurationMode,
    Instantiated,
    InitializationMode,
    EventMode,
    StepMode,
    IntermediateUpdateMode,
    ReconfigurationMode,
];
/// Directional and adjoint derivatives.
const DERIVATIVES: &[S] = &[InitializationMode, EventMode, StepMode, Terminated];
/// The clock functions: `fmi3GetClock`/`fmi3SetClock` in Event Mode only; the interval and
/// shift functions in Initialization Mode and Event Mode.
const CLOCK: &[S] = &[EventMode];
const INTERVAL: &[S] = &[InitializationMode, EventMode];

/// Where each function may be called (the instance functions; the instantiate functions and
/// `fmi3GetVersion` are checked in their own tests).
const TABLE: &[(&str, &[S])] = &[
    ("fmi3SetDebugLogging", SETABLE),
    ("fmi3FreeInstance", SETABLE),
    ("fmi3EnterInitializationMode", &[Instantiated]),
    ("fmi3ExitInitializationMode", &[InitializationMode]),
    (
        "fmi3Terminate",
        &[EventMode, StepMode, StepDiscarded, ReconfigurationMode],
    ),
    ("fmi3Reset", SETABLE),
    ("fmi3GetFloat32", GET),
    ("fmi3GetFloat64", GET),
    ("fmi3GetInt8", GET),
    ("fmi3GetUInt8", GET),
    ("fmi3GetInt16", GET),
    ("fmi3GetUInt16", GET),
    ("fmi3GetInt32", GET),
    ("fmi3GetUInt32", GET),
    ("fmi3GetInt64", GET),
    ("fmi3GetUInt64", GET),
    ("fmi3GetBoolean", GET),
    ("fmi3GetString", GET),
    ("fmi3GetBinary", GET),
    ("fmi3SetFloat32", SET),
    ("fmi3SetFloat64", SET),
    ("fmi3SetInt8", SET),
    ("fmi3SetUInt8", SET),
    ("fmi3SetInt16", SET),
    ("fmi3SetUInt16", SET),
    ("fmi3SetInt32", SET),
    ("fmi3SetUInt32", SET),
    ("fmi3SetInt64", SET),
    ("fmi3SetUInt64", SET),
    ("fmi3SetBoolean", SET),
    ("fmi3SetString", SET),
    ("fmi3SetBinary", SET),
    ("fmi3GetFMUState", SETABLE),
    ("fmi3SetFMUState", SETABLE),
    ("fmi3FreeFMUState", SETABLE),
    ("fmi3SerializedFMUStateSize", SETABLE),
    ("fmi3SerializeFMUState", SETABLE),
    ("fmi3DeserializeFMUState", SETABLE),
    ("fmi3GetDirectionalDerivative", DERIVATIVES),
    ("fmi3GetAdjointDerivative", DERIVATIVES),
    ("fmi3GetClock", CLOCK),
    ("fmi3SetClock", CLOCK),
    ("fmi3GetIntervalDecimal", INTERVAL),
    ("fmi3GetIntervalFraction", INTERVAL),
    ("fmi3GetShiftDecimal", INTERVAL),
    ("fmi3GetShiftFraction", INTERVAL),
    ("fmi3SetIntervalDecimal", INTERVAL),
    ("fmi3SetIntervalFraction", INTERVAL),
    ("fmi3SetShiftDecimal", INTERVAL),
    ("fmi3SetShiftFraction", INTERVAL),
    (
        "fmi3GetOutputDerivatives",
        &[StepMode, IntermediateUpdateMode, StepDiscarded, Terminated],
    ),
    ("fmi3DoStep", &[StepMode]),
];

/// The functions of features these FMUs do not have (`hasEventMode="false"` and instantiated
/// with `eventModeUsed = false`, no structural parameters, no per-element dependencies, no
/// Model Exchange, no Scheduled Execution): refused in every state, with the reason.
const FEATURE: &[&str] = &[
    "fmi3EnterEventMode",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3ActivateModelPartition",
];

fn column(r: Reach) -> S {
    match r {
        Reach::Instantiated => Instantiated,
        Reach::InitializationMode => InitializationMode,
        Reach::StepComplete => StepMode,
        Reach::Terminated | Reach::Error => Terminated,
        Reach::Fatal => unreachable!("Fatal is no column: every call is refused"),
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

/// What an allowed call with valid arguments returns (README "FMI 3.0 editions" and the
/// capability flags): OK, except the derivatives (not provided: fmi3Error, reason logged) and
/// serializing a state that holds NaN (the vehicle in Error).
fn documented(func: &str, fmu: &Fmu3, state: Reach) -> (i32, Option<&'static str>) {
    match func {
        "fmi3SerializedFMUStateSize" | "fmi3SerializeFMUState"
            if fmu.id == "vehicle" && state == Reach::Error =>
        {
            (ERROR, Some("this FMU state cannot be serialized"))
        }
        "fmi3GetDirectionalDerivative" => (
            ERROR,
            Some("directional derivatives are not provided by this FMU"),
        ),
        "fmi3GetAdjointDerivative" => (
            ERROR,
            Some("adjoint derivatives are not provided by this FMU"),
        ),
        _ => (OK, None),
    }
}

/// The state after an accepted call.
fn next_state(func: &str, before: Reach) -> Reach {
    match func {
        "fmi3EnterInitializationMode" => Reach::InitializationMode,
        "fmi3ExitInitializationMode" => Reach::StepComplete,
        "fmi3Terminate" => Reach::Terminated,
        "fmi3Reset" => Reach::Instantiated,
        _ => before,
    }
}

/// Calls `func` on `inst` with valid arguments (empty arrays for the types and clocks the FMU
/// has none of, and for the functions of missing features). `None`: the function returns no status.
fn call(inst: &mut Inst3, func: &str, ctx: &mut Ctx) -> Option<i32> {
    let f = inst.f();
    let md = inst.md();
    let c = inst.c;
    let h = md.step_size;
    let vr_of = |ty: VarType, input: bool| -> Vec<Vr> {
        md.first(|v| v.ty == ty && (!input || v.is_input()))
            .map(|v| vec![v.vr])
            .unwrap_or_default()
    };
    unsafe {
        Some(match func {
            "fmi3SetDebugLogging" => (f.set_debug_logging)(c, 1, 0, null()),
            "fmi3FreeInstance" => {
                inst.free();
                return None;
            }
            "fmi3EnterInitializationMode" => inst.begin_init(),
            "fmi3ExitInitializationMode" => inst.exit_init(),
            "fmi3Terminate" => inst.terminate(),
            "fmi3Reset" => inst.reset(),
            "fmi3GetFloat64" => inst.get_real(&vr_of(VarType::Real, false)).0,
            "fmi3GetInt32" => inst.get_integer(&vr_of(VarType::Integer, false)).0,
            "fmi3GetBoolean" => inst.get_boolean(&vr_of(VarType::Boolean, false)).0,
            "fmi3SetFloat64" => match md.inputs(VarType::Real).next() {
                Some(u) => inst.set_real(&[u.vr], &[u.start.unwrap_or(0.0)]),
                None => inst.set_real(&[], &[]),
            },
            "fmi3SetInt32" => {
                let vr = vr_of(VarType::Integer, true);
                inst.set_integer(&vr, &vec![0; vr.len()])
            }
            "fmi3SetBoolean" => {
                let vr = vr_of(VarType::Boolean, true);
                inst.set_boolean(&vr, &vec![0; vr.len()])
            }
            "fmi3GetFMUState" => {
                let (st, mut s) = inst.get_state();
                if st == OK {
                    assert_eq!(inst.free_state(&mut s), OK);
                }
                st
            }
            "fmi3SetFMUState" => inst.set_state(ctx.state),
            "fmi3FreeFMUState" => {
                let st = inst.free_state(&mut ctx.state);
                if st == OK {
                    assert!(ctx.state.is_null(), "fmi3FreeFMUState left *FMUState set");
                }
                st
            }
            "fmi3SerializedFMUStateSize" => {
                let mut size = 0usize;
                let st = (f.serialized_fmu_state_size)(c, ctx.state, &mut size);
                if st == OK {
                    assert!(size > 0);
                }
                st
            }
            "fmi3SerializeFMUState" => {
                let mut buf = vec![0u8; ctx.bytes.len()];
                let st = (f.serialize_fmu_state)(c, ctx.state, buf.as_mut_ptr(), buf.len());
                if st == OK {
                    assert_eq!(buf, ctx.bytes, "serializing the same state twice differs");
                }
                st
            }
            "fmi3DeserializeFMUState" => {
                let (st, mut s) = inst.deserialize(&ctx.bytes);
                if st == OK {
                    assert!(!s.is_null());
                    assert_eq!(inst.free_state(&mut s), OK);
                }
                st
            }
            "fmi3DoStep" => {
                let t = inst.t;
                let (st, o) = inst.step3(t, h);
                if st == OK {
                    assert_eq!(
                        (
                            o.event_handling_needed,
                            o.terminate_simulation,
                            o.early_return
                        ),
                        (0, 0, 0)
                    );
                    assert_eq!(o.last_successful_time, t + h, "lastSuccessfulTime");
                }
                st
            }
            // Everything else with empty arrays (see call_harmless3).
            other => return call_harmless3(f, c, other, inst.t, h, ctx.state),
        })
    }
}

/// One cell: a fresh instance in `state`, one call, the checks. Returns what was logged for a
/// refusal (for the report).
fn cell(fmu: &'static Fmu3, state: Reach, func: &str) -> String {
    let name = format!("{}-{}-{func}", fmu.id, state.name());
    let mut cell = Cell::new(fmu, &name, state);
    let st = call(&mut cell.inst, func, &mut cell.ctx);
    let inst = &cell.inst;
    let ctxt = || {
        format!(
            "{}: {func} in {}: log:\n{}",
            fmu.id,
            state.name3(),
            inst.log.text()
        )
    };
    let reported = match st {
        None => {
            // fmi3FreeInstance: accepted in every state (in Fatal too, so that the memory is
            // released). Afterwards the pointer is unknown to the FMU: refused, no crash.
            let stale = exclusive(|| unsafe { (fmu.f.terminate)(inst.c) });
            assert_eq!(stale, ERROR, "{}", ctxt());
            assert!(inst.log.records().is_empty(), "{}", ctxt());
            String::new()
        }
        Some(st) => {
            let expect = if state == Reach::Fatal {
                Expect::Fatal(format!("{func}: refused, the instance is in state Fatal"))
            } else if FEATURE.contains(&func) {
                Expect::Refused(format!("{func}: refused in state {}: ", state.name3()))
            } else if allowed(func, column(state)) {
                let (status, reason) = documented(func, fmu, state);
                Expect::Allowed {
                    status,
                    reason,
                    next: next_state(func, state).name3(),
                }
            } else {
                Expect::Refused(format!(
                    "illegal call sequence: {func} in state {}",
                    state.name3()
                ))
            };
            judge(inst, st, expect, &cell.before, &ctxt)
        }
    };
    cell.finish();
    reported
}

/// Every instance function in every reachable state of FMU `id`'s FMI 3.0 edition.
fn fmi3_state_matrix(id: &str) {
    let fmu = fmu3(id);
    let funcs: Vec<&str> = instance_functions3().collect();
    assert_eq!(
        funcs.len(),
        TABLE.len() + FEATURE.len(),
        "every function is in a table"
    );
    let (mut cells, mut refused) = (0, 0);
    for state in Reach::ALL {
        for func in &funcs {
            let msg = cell(fmu, state, func);
            cells += 1;
            if msg.contains("illegal call sequence") {
                refused += 1;
            }
            if std::env::var_os("CONFORMANCE_PRINT_MATRIX").is_some() {
                println!("{id}\t{}\t{func}\t{msg}", state.name3());
            }
        }
    }
    assert_eq!(cells, 71 * 6);
    let expected_refused: usize = TABLE
        .iter()
        .map(|(f, _)| {
            Reach::ALL[..5]
                .iter()
                .filter(|s| !allowed(f, column(**s)))
                .count()
        })
        .sum();
    assert_eq!(refused, expected_refused, "{id}");
}

per_fmu!(fmi3_state_matrix);

/// The table covers exactly the 75 functions of `fmi3Functions.h`, each once.
#[test]
fn the_table_names_every_fmi3_function_once() {
    assert_eq!(FUNCTIONS3.len(), 75);
    let mut all: Vec<&str> = TABLE.iter().map(|(f, _)| *f).collect();
    all.extend(FEATURE);
    all.extend(NO_INSTANCE3);
    all.sort();
    let mut want = FUNCTIONS3.to_vec();
    want.sort();
    assert_eq!(all, want);
}

/// `fmi3GetVersion` needs no instance; the instantiate functions are the only calls of the
/// StartAndEnd column: Co-Simulation instantiates there, Model Exchange and Scheduled Execution
/// return NULL with a logged reason.
#[test]
fn version_and_instantiation_in_the_start_state() {
    for id in FMU_IDS {
        let fmu = fmu3(id);
        let v = unsafe { CStr::from_ptr((fmu.f.get_version)()) };
        assert_eq!(v.to_str(), Ok("3.0"));
        let mut inst = Inst3::new(fmu, "start");
        assert_eq!(inst.machine_state().as_deref(), Some("Instantiated"));
        assert!(inst.log.records().is_empty(), "{}", inst.log.text());
        inst.free();
        let log = LogSink::owned_by(b"other");
        let env = &log as *const LogSink as *mut std::ffi::c_void;
        let (name, token) = (
            c"other",
            std::ffi::CString::new(fmu.md.guid.clone()).unwrap(),
        );
        let me = unsafe {
            (fmu.f.instantiate_model_exchange)(
                name.as_ptr(),
                token.as_ptr(),
                null(),
                0,
                0,
                env,
                Some(capture_log_message),
            )
        };
        let se = unsafe {
            (fmu.f.instantiate_scheduled_execution)(
                name.as_ptr(),
                token.as_ptr(),
                null(),
                0,
                0,
                env,
                Some(capture_log_message),
                None,
                None,
                None,
            )
        };
        assert!(me.is_null() && se.is_null());
        for (call, iface) in [
            ("fmi3InstantiateModelExchange", "ModelExchange"),
            ("fmi3InstantiateScheduledExecution", "ScheduledExecution"),
        ] {
            let r = log
                .find(&[call, "supports only Co-Simulation", iface])
                .unwrap_or_else(|| panic!("{id}: {call}: {}", log.text()));
            assert_eq!(r.status, ERROR);
        }
        assert!(!allowed("fmi3DoStep", StartAndEnd));
    }
}

/// The columns no instance of these FMUs can enter, stated so that the matrix cannot silently
/// claim them: Event Mode needs `eventModeUsed` (refused at instantiation), the
/// (Re)Configuration Modes need structural parameters, Intermediate Update Mode needs
/// `providesIntermediateUpdate`, Step Discarded a `fmi3Discard` from fmi3DoStep.
#[test]
fn states_of_missing_features_are_never_entered() {
    for id in fmi3_ids() {
        let fmu = fmu3(id);
        let mut a = InstantiateArgs3::new(fmu, "events");
        a.event_mode_used = true;
        let log = Inst3::try_new(fmu, &a)
            .err()
            .expect("eventModeUsed accepted");
        assert!(
            log.iter()
                .any(|r| r.message.contains("eventModeUsed = true")),
            "{log:?}"
        );
        let mut inst = reach(fmu, "cs", Reach::StepComplete);
        for f in ["fmi3EnterEventMode", "fmi3EnterConfigurationMode"] {
            let mut ctx = Ctx {
                state: null_mut(),
                bytes: Vec::new(),
            };
            assert_eq!(call(&mut inst, f, &mut ctx), Some(ERROR));
        }
        assert_eq!(inst.machine_state().as_deref(), Some("StepMode"));
        // With an intermediateUpdate callback given, a step never calls it.
        let mut a = InstantiateArgs3::new(fmu, "intermediate");
        a.with_intermediate_update = true;
        a.early_return_allowed = true;
        let mut inst = Inst3::try_new(fmu, &a).unwrap();
        inst.init();
        let before = INTERMEDIATE_UPDATES.load(std::sync::atomic::Ordering::Relaxed);
        inst.step_ok(fmu.md.step_size);
        assert_eq!(inst.last.early_return, 0);
        assert_eq!(
            INTERMEDIATE_UPDATES.load(std::sync::atomic::Ordering::Relaxed),
            before
        );
        for s in [
            ConfigurationMode,
            EventMode,
            IntermediateUpdateMode,
            ReconfigurationMode,
            StepDiscarded,
        ] {
            assert!(SETABLE.contains(&s));
        }
    }
}
