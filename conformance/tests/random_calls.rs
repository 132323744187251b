//! Part 6: Random call sequences (property-based, `proptest`): per FMU, random sequences of any FMI
//! call with random value references (valid and invalid), random values (NaN, infinities, huge,
//! subnormal, ordinary), NULL arrays, FMU states from a pool (live, freed, deserialized from
//! truncated or bit-flipped buffers), frees, and instances that go Fatal (the panic hook),
//! against a live instance. The property:
//!
//! - the process survives (no crash, no abort);
//! - every status is one of fmi2OK / Warning / Discard / Error / Fatal;
//! - once a call returned fmi2Fatal, every later call on that instance returns fmi2Fatal;
//! - a reference instance of the same FMU, stepped after every call, stays bit-identical to an
//!   undisturbed run and logs nothing.
//!
//! By default 200 cases per FMU (20 for a system FMU, crash.fmu) with a fixed seed (a few seconds
//! in `cargo test`). Set
//! `CONFORMANCE_FUZZ_SECONDS=60` to keep generating cases with fresh random seeds for that long
//! per FMU. Step sizes are capped at 0.01 s: a finite step of 1e300 s is a legitimate (endless)
//! computation, not a robustness bug.

use conformance::*;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use std::os::raw::c_char;
use std::ptr::{null, null_mut};

const MAX_OPS: usize = 40;

#[derive(Debug, Clone)]
enum Op {
    Setup {
        tol: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    Enter,
    Exit,
    Terminate,
    Reset,
    Step {
        at_now: bool,
        t: f64,
        h: f64,
    },
    SetReal(Vec<u32>, Vec<f64>),
    SetInteger(Vec<u32>, Vec<i32>),
    SetBoolean(Vec<u32>, Vec<i32>),
    GetReal(Vec<u32>),
    GetInteger(Vec<u32>),
    GetBoolean(Vec<u32>),
    GetString(Vec<u32>),
    SetString(Vec<u32>),
    /// A NULL array with a nonzero count, in call number `which`.
    NullArray(u8),
    GetState,
    /// Overwrite pool entry `i` in place (fmi2GetFMUstate with *FMUstate != NULL).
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
    InputDerivatives(Vec<u32>, Vec<i32>, Vec<f64>),
    OutputDerivatives(Vec<u32>),
    Directional,
    Cancel,
    Status {
        which: u8,
        kind: i32,
    },
    DebugLogging {
        on: bool,
        cat: u8,
    },
    /// Free the instance (twice), call through the freed pointer, instantiate a new one.
    FreeAndRenew,
}

fn int() -> impl Strategy<Value = i32> {
    prop_oneof![3 => -3..8i32, 1 => any::<i32>()]
}

fn op(end: u32) -> impl Strategy<Value = Op> {
    let h = prop_oneof![
        4 => Just(1e-3),
        2 => 1e-6..1e-2f64,
        1 => Just(0.0),
        1 => Just(-1e-3),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
    ];
    let pairs_f = vrs(end).prop_flat_map(|v| {
        let n = v.len();
        (Just(v), prop::collection::vec(value(), n))
    });
    let pairs_i = vrs(end).prop_flat_map(|v| {
        let n = v.len();
        (Just(v), prop::collection::vec(int(), n))
    });
    let pairs_b = vrs(end).prop_flat_map(|v| {
        let n = v.len();
        (Just(v), prop::collection::vec(int(), n))
    });
    let derivs = vrs(end).prop_flat_map(|v| {
        let n = v.len();
        (
            Just(v),
            prop::collection::vec(prop_oneof![3 => Just(1), 1 => int()], n),
            prop::collection::vec(value(), n),
        )
    });
    prop_oneof![
        2 => (prop::option::of(value()), value(), prop::option::of(value()))
            .prop_map(|(tol, start, stop)| Op::Setup { tol, start: if start.is_finite() && start.abs() < 1.0 { 0.0 } else { start }, stop }),
        3 => Just(Op::Enter),
        3 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        8 => (prop::bool::weighted(0.85), value(), h).prop_map(|(at_now, t, h)| Op::Step { at_now, t, h }),
        4 => pairs_f.prop_map(|(v, x)| Op::SetReal(v, x)),
        2 => pairs_i.prop_map(|(v, x)| Op::SetInteger(v, x)),
        2 => pairs_b.prop_map(|(v, x)| Op::SetBoolean(v, x)),
        2 => vrs(end).prop_map(Op::GetReal),
        1 => vrs(end).prop_map(Op::GetInteger),
        1 => vrs(end).prop_map(Op::GetBoolean),
        1 => vrs(end).prop_map(Op::GetString),
        1 => vrs(end).prop_map(Op::SetString),
        2 => any::<u8>().prop_map(Op::NullArray),
        2 => Just(Op::GetState),
        1 => (0..8usize).prop_map(Op::GetStateInto),
        2 => (0..8usize).prop_map(Op::SetState),
        2 => (0..8usize).prop_map(Op::FreeState),
        2 => (0..8usize).prop_map(Op::Serialize),
        2 => (0..8usize, 0..4u8, any::<usize>()).prop_map(|(src, mutation, pos)| Op::Deserialize { src, mutation, pos }),
        1 => derivs.prop_map(|(v, o, x)| Op::InputDerivatives(v, o, x)),
        1 => vrs(end).prop_map(Op::OutputDerivatives),
        1 => Just(Op::Directional),
        1 => Just(Op::Cancel),
        1 => (0..5u8, prop_oneof![0..4i32, any::<i32>()]).prop_map(|(which, kind)| Op::Status { which, kind }),
        1 => (any::<bool>(), 0..6u8).prop_map(|(on, cat)| Op::DebugLogging { on, cat }),
        1 => Just(Op::FreeAndRenew),
    ]
}

fn case(end: u32) -> impl Strategy<Value = Case<Op>> {
    cases(op(end), MAX_OPS)
}

/// Runs one case; returns the statuses seen (for the statistics).
fn execute(
    fmu: &'static Fmu,
    reference: &[Vec<u64>],
    case: &Case<Op>,
) -> Result<usize, TestCaseError> {
    let f = &fmu.f;
    let mut inst = hooked(fmu, case.hook);
    let mut witness = Witness::new(fmu, "witness");
    let mut fatal = false;
    let mut states: Vec<FmuState> = Vec::new();
    let mut buffers: Vec<Vec<u8>> = Vec::new();
    let mut calls = 0usize;
    for op in &case.ops {
        let c = inst.c;
        let st: Option<i32> = unsafe {
            match op {
                Op::Setup { tol, start, stop } => Some((f.setup_experiment)(
                    c,
                    tol.is_some() as i32,
                    tol.unwrap_or(0.0),
                    *start,
                    stop.is_some() as i32,
                    stop.unwrap_or(0.0),
                )),
                Op::Enter => Some(inst.enter_init()),
                Op::Exit => Some(inst.exit_init()),
                Op::Terminate => Some(inst.terminate()),
                Op::Reset => Some(inst.reset()),
                Op::Step { at_now, t, h } => {
                    let mut now = 0.0;
                    let t = if *at_now
                        && (f.get_real_status)(c, LAST_SUCCESSFUL_TIME, &mut now) == OK
                    {
                        now
                    } else if *at_now {
                        inst.t
                    } else {
                        *t
                    };
                    Some(inst.do_step(t, *h))
                }
                Op::SetReal(v, x) => Some(inst.set_real(v, x)),
                Op::SetInteger(v, x) => Some(inst.set_integer(v, x)),
                Op::SetBoolean(v, x) => Some(inst.set_boolean(v, x)),
                Op::GetReal(v) => Some(inst.get_real(v).0),
                Op::GetInteger(v) => Some(inst.get_integer(v).0),
                Op::GetBoolean(v) => Some(inst.get_boolean(v).0),
                Op::GetString(v) => {
                    let mut out: Vec<*const c_char> = vec![null(); v.len()];
                    Some((f.get_string)(c, v.as_ptr(), v.len(), out.as_mut_ptr()))
                }
                Op::SetString(v) => {
                    let vals: Vec<*const c_char> = vec![c"x".as_ptr(); v.len()];
                    Some((f.set_string)(c, v.as_ptr(), v.len(), vals.as_ptr()))
                }
                Op::NullArray(which) => {
                    let n = 1 + (*which as usize % 3);
                    let mut buf = [0.0f64; 3];
                    let vr = [0u32; 3];
                    Some(match which % 6 {
                        0 => (f.get_real)(c, null(), n, buf.as_mut_ptr()),
                        1 => (f.get_real)(c, vr.as_ptr(), n, null_mut()),
                        2 => (f.set_real)(c, null(), n, buf.as_ptr()),
                        3 => (f.set_real)(c, vr.as_ptr(), n, null()),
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
                Op::GetStateInto(i) => pick(&states, *i).map(|mut s| (f.get_fmu_state)(c, &mut s)),
                Op::SetState(i) => pick(&states, *i).map(|s| inst.set_state(s)),
                Op::FreeState(i) => match pick(&states, *i) {
                    Some(s) => {
                        let mut p = s;
                        let st = inst.free_state(&mut p);
                        if st == OK {
                            prop_assert!(p.is_null());
                        }
                        // Keep the (now dangling) pointer in the pool: later calls must refuse it.
                        Some(st)
                    }
                    None => None,
                },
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
                Op::InputDerivatives(v, o, x) => Some((f.set_real_input_derivatives)(
                    c,
                    v.as_ptr(),
                    v.len(),
                    o.as_ptr(),
                    x.as_ptr(),
                )),
                Op::OutputDerivatives(v) => {
                    let order = vec![1; v.len()];
                    let mut out = vec![0.0; v.len()];
                    Some((f.get_real_output_derivatives)(
                        c,
                        v.as_ptr(),
                        v.len(),
                        order.as_ptr(),
                        out.as_mut_ptr(),
                    ))
                }
                Op::Directional => {
                    let (u, z) = ([0u32], [1u32]);
                    let dv = [1.0];
                    let mut dz = [0.0];
                    Some((f.get_directional_derivative)(
                        c,
                        z.as_ptr(),
                        1,
                        u.as_ptr(),
                        1,
                        dv.as_ptr(),
                        dz.as_mut_ptr(),
                    ))
                }
                Op::Cancel => Some((f.cancel_step)(c)),
                Op::Status { which, kind } => {
                    let (mut i, mut d, mut s) = (0i32, 0.0f64, null::<c_char>());
                    Some(match which {
                        0 => (f.get_status)(c, *kind, &mut i),
                        1 => (f.get_real_status)(c, *kind, &mut d),
                        2 => (f.get_integer_status)(c, *kind, &mut i),
                        3 => (f.get_boolean_status)(c, *kind, &mut i),
                        _ => (f.get_string_status)(c, *kind, &mut s),
                    })
                }
                Op::DebugLogging { on, cat } => {
                    let names = [
                        c"logStatusWarning",
                        c"logStatusError",
                        c"logStatusFatal",
                        c"logCalls",
                        c"bogus",
                    ];
                    if *cat as usize >= names.len() {
                        Some((f.set_debug_logging)(c, *on as i32, 0, null()))
                    } else {
                        let p = [names[*cat as usize].as_ptr()];
                        Some((f.set_debug_logging)(c, *on as i32, 1, p.as_ptr()))
                    }
                }
                Op::FreeAndRenew => {
                    let stale = exclusive(|| {
                        (f.free_instance)(c);
                        (f.free_instance)(c);
                        [(f.do_step)(c, 0.0, 1e-3, 1), (f.terminate)(c), (f.reset)(c)]
                    });
                    prop_assert_eq!(stale, [ERROR; 3], "a freed instance answered");
                    inst.forget();
                    inst = hooked(fmu, case.hook);
                    fatal = false;
                    None
                }
            }
        };
        if let Some(st) = st {
            calls += 1;
            prop_assert!(
                (OK..=FATAL).contains(&st),
                "{op:?} returned {st}, not an fmi2Status"
            );
            if fatal {
                prop_assert_eq!(
                    st,
                    FATAL,
                    "{:?} after fmi2Fatal returned {}",
                    op,
                    status_name(st)
                );
            }
            if st == FATAL {
                fatal = true;
            }
        }
        if witness.k < reference.len() {
            witness.step();
        }
    }
    // (A separate instance frees the FMU states left: the fuzzed one may be Fatal, and the
    // witness must not log.)
    after_case(
        &inst,
        &Inst::new(fmu, "janitor"),
        states,
        &witness,
        reference,
    )?;
    Ok(calls)
}

/// Random call sequences on FMU `id`.
fn random_call_sequences(id: &str) {
    let fmu = fmu(id);
    let reference = Witness::reference(fmu, MAX_OPS);
    // A system FMU's initialization loads the FMUs it holds, and with random parameters it may
    // run the initial-speed search (seconds): 20 cases a round instead of 200.
    let per_round: u32 = if SYSTEM_IDS.contains(&id) { 20 } else { 200 };
    fuzz(id, per_round, case(fmu.md.vr_end()), |c| {
        execute(fmu, &reference, &c)
    });
}

per_fmu!(random_call_sequences);
