//! FMI 3.0, part 6: random call sequences (proptest, a fixed seed): per FMU, random sequences of
//! any FMI 3.0 call — the life cycle with random experiments and steps, gets and sets with
//! valid and invalid value references and random values (NaN, infinities, huge, subnormal,
//! Boolean bytes other than 0 and 1), wrong `nValues`, NULL arrays, FMU states from a pool
//! (live, freed, the FMI 2.0 edition's, deserialized from truncated or bit-flipped buffers), every
//! other `fmi3*` function by name, frees and renewals, instances that go Fatal (the panic hook).
//! The property:
//!
//! - the process survives; every status is one of fmi3OK .. fmi3Fatal;
//! - every status other than fmi3OK comes with at least one log record of that status, unless
//!   the sequence switched that status's category off (fmi3SetDebugLogging, which the test
//!   models);
//! - once a call returned fmi3Fatal, every later call on that instance returns fmi3Fatal;
//! - a witness instance of the same FMU, stepped after every call, stays bit-identical to an
//!   undisturbed run and logs nothing.
//!
//! 200 cases per FMU by default (20 for a system FMU, crash.fmu); `CONFORMANCE_FUZZ_SECONDS=60` keeps generating cases with
//! fresh seeds for that long per FMU.

use conformance::*;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use std::ptr::{null, null_mut};

const MAX_OPS: usize = 40;

#[derive(Debug, Clone)]
enum Op {
    Enter {
        tol: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    Exit,
    Terminate,
    Reset,
    Step {
        at_now: bool,
        t: f64,
        h: f64,
    },
    SetFloat64(Vec<u32>, Vec<f64>),
    SetInt32(Vec<u32>, Vec<i32>),
    SetBoolean(Vec<u32>, Vec<u8>),
    GetFloat64(Vec<u32>),
    GetInt32(Vec<u32>),
    GetBoolean(Vec<u32>),
    /// fmi3GetFloat64 / fmi3SetFloat64 with `nValues` other than the count.
    WrongNValues(bool, Vec<u32>, usize),
    /// A NULL array with a nonzero count, in call number `which`.
    NullArray(u8),
    GetState,
    GetStateInto(usize),
    SetState(usize),
    FreeState(usize),
    Serialize(usize),
    /// Deserialize buffer `src` after `mutation` (0 none, 1 truncate, 2 flip a bit, 3 junk).
    Deserialize {
        src: usize,
        mutation: u8,
        pos: usize,
    },
    /// An FMU state of the FMI 2.0 edition into the pool.
    Fmi2State,
    /// Any other instance function by name (index into [`instance_functions3`]).
    Other(usize),
    DebugLogging {
        on: bool,
        cat: u8,
    },
    FreeAndRenew,
}

fn op(end: u32) -> impl Strategy<Value = Op> {
    let h = prop_oneof![
        4 => Just(1e-3),
        2 => 1e-6..1e-2f64,
        1 => Just(0.0),
        1 => Just(-1e-3),
        1 => Just(f64::NAN),
    ];
    let pairs_f = vrs(end).prop_flat_map(|v| {
        let n = v.len();
        (Just(v), prop::collection::vec(value(), n))
    });
    let pairs_i = vrs(end).prop_flat_map(|v| {
        let n = v.len();
        (
            Just(v),
            prop::collection::vec(prop_oneof![3 => -3..8i32, 1 => any::<i32>()], n),
        )
    });
    let pairs_b = vrs(end).prop_flat_map(|v| {
        let n = v.len();
        (
            Just(v),
            prop::collection::vec(prop_oneof![2 => 0..2u8, 1 => any::<u8>()], n),
        )
    });
    let n_other = instance_functions3().count();
    prop_oneof![
        2 => (prop::option::of(value()), value(), prop::option::of(value()))
            .prop_map(|(tol, start, stop)| Op::Enter { tol, start: if start.is_finite() && start.abs() < 1.0 { 0.0 } else { start }, stop }),
        3 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        8 => (prop::bool::weighted(0.85), value(), h).prop_map(|(at_now, t, h)| Op::Step { at_now, t, h }),
        4 => pairs_f.prop_map(|(v, x)| Op::SetFloat64(v, x)),
        1 => pairs_i.prop_map(|(v, x)| Op::SetInt32(v, x)),
        1 => pairs_b.prop_map(|(v, x)| Op::SetBoolean(v, x)),
        2 => vrs(end).prop_map(Op::GetFloat64),
        1 => vrs(end).prop_map(Op::GetInt32),
        1 => vrs(end).prop_map(Op::GetBoolean),
        1 => (any::<bool>(), vrs(end), 0..6usize).prop_map(|(g, v, n)| Op::WrongNValues(g, v, n)),
        2 => any::<u8>().prop_map(Op::NullArray),
        2 => Just(Op::GetState),
        1 => (0..8usize).prop_map(Op::GetStateInto),
        2 => (0..8usize).prop_map(Op::SetState),
        2 => (0..8usize).prop_map(Op::FreeState),
        2 => (0..8usize).prop_map(Op::Serialize),
        2 => (0..8usize, 0..4u8, any::<usize>()).prop_map(|(src, mutation, pos)| Op::Deserialize { src, mutation, pos }),
        1 => Just(Op::Fmi2State),
        4 => (0..n_other).prop_map(Op::Other),
        1 => (any::<bool>(), 0..6u8).prop_map(|(on, cat)| Op::DebugLogging { on, cat }),
        1 => Just(Op::FreeAndRenew),
    ]
}

fn case(end: u32) -> impl Strategy<Value = Case<Op>> {
    cases(op(end), MAX_OPS)
}

/// Runs one case; returns the number of calls made.
fn execute(
    fmu: &'static Fmu3,
    reference: &[Vec<u64>],
    case: &Case<Op>,
) -> Result<usize, TestCaseError> {
    let f = &fmu.f;
    let others: Vec<&str> = instance_functions3().collect();
    let mut inst = hooked(fmu, case.hook);
    let mut witness = Witness::new(fmu, "witness");
    // A source of FMI 2.0 FMU states (freed at the end by itself).
    let two = Inst::new(conformance::fmu(fmu.id), "fmi2");
    let mut states2: Vec<FmuState> = Vec::new();
    let mut fatal = false;
    let mut states: Vec<FmuState> = Vec::new();
    let mut buffers: Vec<Vec<u8>> = Vec::new();
    let mut calls = 0usize;
    // The log categories switched on: logStatusWarning, logStatusError, logStatusFatal,
    // logCalls (loggingOn = false at instantiation).
    let mut cats = [true, true, true, false];
    for op in &case.ops {
        let c = inst.c;
        let logged_before = inst.log.records().len();
        let st: Option<i32> = unsafe {
            match op {
                Op::Enter { tol, start, stop } => Some(inst.enter_init_with(*tol, *start, *stop)),
                Op::Exit => Some(inst.exit_init()),
                Op::Terminate => Some(inst.terminate()),
                Op::Reset => Some(inst.reset()),
                Op::Step { at_now, t, h } => {
                    let t = if *at_now { inst.t } else { *t };
                    Some(inst.step3(t, *h).0)
                }
                Op::SetFloat64(v, x) => Some(inst.set_real(v, x)),
                Op::SetInt32(v, x) => Some(inst.set_integer(v, x)),
                Op::SetBoolean(v, x) => {
                    Some((f.set_boolean)(c, v.as_ptr(), v.len(), x.as_ptr(), x.len()))
                }
                Op::GetFloat64(v) => Some(inst.get_real(v).0),
                Op::GetInt32(v) => Some(inst.get_integer(v).0),
                Op::GetBoolean(v) => Some(inst.get_boolean(v).0),
                Op::WrongNValues(get, v, nv) => {
                    let nv = if *nv == v.len() { nv + 1 } else { *nv };
                    let mut buf = vec![0.0f64; nv.max(v.len())];
                    Some(if *get {
                        (f.get_float64)(c, v.as_ptr(), v.len(), buf.as_mut_ptr(), nv)
                    } else {
                        (f.set_float64)(c, v.as_ptr(), v.len(), buf.as_ptr(), nv)
                    })
                }
                Op::NullArray(which) => {
                    let n = 1 + (*which as usize % 3);
                    let mut buf = [0.0f64; 3];
                    let vr = [0u32; 3];
                    Some(match which % 6 {
                        0 => (f.get_float64)(c, null(), n, buf.as_mut_ptr(), n),
                        1 => (f.get_float64)(c, vr.as_ptr(), n, null_mut(), n),
                        2 => (f.set_float64)(c, null(), n, buf.as_ptr(), n),
                        3 => (f.set_float64)(c, vr.as_ptr(), n, null(), n),
                        4 => (f.deserialize_fmu_state)(c, null(), n, &mut null_mut()),
                        _ => (f.set_debug_logging)(c, 1, n, null()),
                    })
                }
                Op::GetState => {
                    let (st, s) = inst.get_state();
                    if st == OK {
                        prop_assert!(!s.is_null());
                        states.push(s);
                    }
                    Some(st)
                }
                Op::GetStateInto(i) => pick(&states, *i).map(|mut s| inst.get_state_into(&mut s)),
                Op::SetState(i) => pick(&states, *i).map(|s| inst.set_state(s)),
                Op::FreeState(i) => pick(&states, *i).map(|mut s| {
                    let st = inst.free_state(&mut s);
                    // The (now dangling, if freed) pointer stays in the pool: later calls must
                    // refuse it.
                    st
                }),
                Op::Serialize(i) => pick(&states, *i).map(|s| {
                    let (st, b) = inst.serialize(s);
                    if st == OK {
                        buffers.push(b);
                    }
                    st
                }),
                Op::Deserialize { src, mutation, pos } => {
                    let b = mutated(&buffers, *src, *mutation, *pos);
                    let (st, s) = inst.deserialize(&b);
                    if st == OK {
                        prop_assert!(!s.is_null());
                        states.push(s);
                    } else {
                        prop_assert!(s.is_null());
                    }
                    Some(st)
                }
                Op::Fmi2State => {
                    let (st, s) = two.get_state();
                    prop_assert_eq!(st, OK);
                    states2.push(s);
                    states.push(s);
                    None
                }
                Op::Other(i) => match others[*i] {
                    "fmi3FreeInstance" => None,
                    name => {
                        let s = pick(&states, *i).unwrap_or(null_mut());
                        call_harmless3(f, c, name, inst.t, fmu.md.step_size, s)
                    }
                },
                Op::DebugLogging { on, cat } => {
                    let names = [
                        c"logStatusWarning",
                        c"logStatusError",
                        c"logStatusFatal",
                        c"logCalls",
                        c"bogus",
                    ];
                    if *cat as usize >= names.len() {
                        Some((f.set_debug_logging)(c, *on as u8, 0, null()))
                    } else {
                        let p = [names[*cat as usize].as_ptr()];
                        Some((f.set_debug_logging)(c, *on as u8, 1, p.as_ptr()))
                    }
                }
                Op::FreeAndRenew => {
                    let stale = exclusive(|| {
                        (f.free_instance)(c);
                        (f.free_instance)(c);
                        [
                            call_harmless3(f, c, "fmi3DoStep", 0.0, 1e-3, null_mut()),
                            call_harmless3(f, c, "fmi3Terminate", 0.0, 1e-3, null_mut()),
                            call_harmless3(f, c, "fmi3Reset", 0.0, 1e-3, null_mut()),
                        ]
                    });
                    prop_assert_eq!(stale, [Some(ERROR); 3], "a freed instance answered");
                    inst.forget();
                    inst = hooked(fmu, case.hook);
                    fatal = false;
                    cats = [true, true, true, false];
                    None
                }
            }
        };
        if let Some(st) = st {
            calls += 1;
            prop_assert!(
                (OK..=FATAL).contains(&st),
                "{:?} returned {}, not an fmi3Status",
                op,
                st
            );
            if fatal {
                prop_assert_eq!(
                    st,
                    FATAL,
                    "{:?} after fmi3Fatal returned {}",
                    op,
                    status_name3(st)
                );
            }
            if st == FATAL {
                fatal = true;
            }
            if let (Op::DebugLogging { on, cat }, OK) = (op, st) {
                match *cat {
                    0..=3 => cats[*cat as usize] = *on,
                    4 => unreachable!("an unknown category accepted"),
                    _ => cats = [*on; 4],
                }
            }
            let category_on = match st {
                WARNING => cats[0],
                ERROR => cats[1],
                FATAL => cats[2],
                _ => true,
            };
            if st != OK && category_on {
                let new = &inst.log.records()[logged_before..];
                prop_assert!(
                    new.iter().any(|r| r.status == st),
                    "{:?} returned {} without logging it (logged: {:?})",
                    op,
                    status_name3(st),
                    new
                );
            }
        }
        if witness.k < reference.len() {
            witness.step();
        }
    }
    // Each edition's FMU states are freed by an instance of that edition.
    for mut s in states2.iter().copied() {
        prop_assert_eq!(two.free_state(&mut s), OK);
    }
    let states = states
        .into_iter()
        .filter(|s| !states2.contains(s))
        .collect();
    after_case(
        &inst,
        &Inst3::new(fmu, "janitor"),
        states,
        &witness,
        reference,
    )?;
    Ok(calls)
}

/// Random FMI 3.0 call sequences on FMU `id`.
fn fmi3_random_call_sequences(id: &str) {
    let fmu = fmu3(id);
    let reference = Witness::reference(fmu, MAX_OPS);
    // A system FMU's steps run the initial-speed search (seconds): 20 cases a round instead of
    // 200, as in the FMI 2.0 suite.
    let per_round: u32 = if SYSTEM_IDS.contains(&id) { 20 } else { 200 };
    fuzz(
        &format!("{id} (FMI 3.0)"),
        per_round,
        case(fmu.md.vr_end()),
        |c| execute(fmu, &reference, &c),
    );
}

per_fmu!(fmi3_random_call_sequences);
