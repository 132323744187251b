//! What the random call sequences of both editions share: the value and value-reference
//! strategies, the mutations of serialized FMU states, the checks after a case, and the runner
//! (a fixed seed, or fresh seeds for `CONFORMANCE_FUZZ_SECONDS`).

use crate::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};

/// A random case: whether the fuzzed instance's model panics on purpose (0: no; 1: in DoStep;
/// 2: in ExitInitializationMode, see [`hooked`]), and the calls.
#[derive(Debug, Clone)]
pub struct Case<Op> {
    pub hook: u8,
    pub ops: Vec<Op>,
}

/// Cases of up to `max_ops` calls of `op`, one in five with a panic hook.
pub fn cases<S: Strategy>(op: S, max_ops: usize) -> impl Strategy<Value = Case<S::Value>>
where
    S::Value: std::fmt::Debug + Clone,
{
    (
        prop_oneof![8 => Just(0u8), 1 => Just(1u8), 1 => Just(2u8)],
        prop::collection::vec(op, 1..max_ops),
    )
        .prop_map(|(hook, ops)| Case { hook, ops })
}

/// The fuzzed instance ("fuzz") of a case with panic hook `hook`.
pub fn hooked<F: Edition>(fmu: &'static F, hook: u8) -> F::Inst {
    let panic_in = match hook {
        1 => Some(F::DO_STEP),
        2 => Some(F::EXIT_INIT),
        _ => None,
    };
    fmu.instance("fuzz", panic_in)
}

/// Entry `i` (modulo the length) of a pool, if it has any.
pub fn pick<T: Copy>(pool: &[T], i: usize) -> Option<T> {
    (!pool.is_empty()).then(|| pool[i % pool.len()])
}

/// Random values: ordinary ones, NaN, infinities, huge, subnormal, -0, any bit pattern.
pub fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => -10.0..10.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(1e308),
        1 => Just(-1e308),
        1 => Just(5e-324),
        1 => Just(-0.0),
        1 => any::<f64>(),
    ]
}

/// Up to three value references: mostly valid ones (below `end`), some just past it, u32::MAX.
pub fn vrs(end: u32) -> impl Strategy<Value = Vec<u32>> {
    prop::collection::vec(
        prop_oneof![6 => 0..end, 1 => end..end + 4, 1 => Just(u32::MAX)],
        0..4,
    )
}

/// Buffer `src` of the pool (or a stub) after `mutation`: 0 none, 1 truncated, 2 one bit
/// flipped, 3 junk; `pos` picks where.
pub fn mutated(pool: &[Vec<u8>], src: usize, mutation: u8, pos: usize) -> Vec<u8> {
    let mut b = if pool.is_empty() {
        b"{\"format\":\"fmi2cs-fmu-state-2\"}".to_vec()
    } else {
        pool[src % pool.len()].clone()
    };
    match mutation {
        1 => b.truncate(pos % (b.len() + 1)),
        2 if !b.is_empty() => {
            let p = pos % b.len();
            b[p] ^= 1 << (pos % 8);
        }
        3 => b = (0..(pos % 300)).map(|k| (k * 31 + pos) as u8).collect(),
        _ => {}
    }
    b
}

/// After a case: the fuzzed instance's records name it and use the declared categories, every
/// FMU state left in `states` is freed (or refused, if dangling) by `janitor`, and the witness
/// logged nothing and matches `reference`.
pub fn after_case<F: Edition>(
    inst: &F::Inst,
    janitor: &F::Inst,
    states: Vec<FmuState>,
    witness: &Witness<F>,
    reference: &[Vec<u64>],
) -> Result<(), TestCaseError> {
    for r in inst.sink().records() {
        prop_assert_eq!(&r.instance, &inst.name().to_vec());
        prop_assert!(
            [
                "logStatusWarning",
                "logStatusError",
                "logStatusFatal",
                "logCalls"
            ]
            .contains(&r.category.as_str()),
            "{}",
            r
        );
    }
    for mut s in states {
        let st = janitor.free_state(&mut s);
        prop_assert!(st == OK || st == ERROR);
    }
    let log = witness.inst.sink();
    prop_assert!(
        log.records().is_empty(),
        "the witness logged: {}",
        log.text()
    );
    for (k, (a, b)) in witness.trace.iter().zip(reference).enumerate() {
        prop_assert_eq!(
            a,
            b,
            "the witness differs from the undisturbed run at step {}",
            k
        );
    }
    Ok(())
}

/// Runs `per_round` cases of `strategy` through `case` (which returns the number of FMI calls
/// it made) with a fixed seed; with `CONFORMANCE_FUZZ_SECONDS` set, rounds with fresh seeds
/// for that long. Panics with proptest's minimal failing case; prints the totals.
pub fn fuzz<S: Strategy>(
    what: &str,
    per_round: u32,
    strategy: S,
    case: impl Fn(S::Value) -> Result<usize, TestCaseError>,
) {
    let budget = std::env::var("CONFORMANCE_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse::<f64>().ok());
    let t0 = std::time::Instant::now();
    let (mut cases, mut rounds) = (0u64, 0u64);
    let calls = std::sync::atomic::AtomicUsize::new(0);
    loop {
        let config = Config {
            cases: per_round,
            failure_persistence: None,
            max_shrink_iters: 2000,
            ..Config::default()
        };
        // Fixed seed by default (reproducible); fresh random seeds in fuzz mode.
        let mut runner = match budget {
            None => {
                TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha))
            }
            Some(_) => TestRunner::new(config),
        };
        let result = runner.run(&strategy, |c| {
            calls.fetch_add(case(c)?, std::sync::atomic::Ordering::Relaxed);
            Ok(())
        });
        if let Err(e) = result {
            panic!("{what}: {e}");
        }
        cases += u64::from(per_round);
        rounds += 1;
        match budget {
            Some(b) if t0.elapsed().as_secs_f64() < b => continue,
            _ => break,
        }
    }
    eprintln!(
        "{what}: {cases} random cases ({rounds} rounds), {} FMI calls, {:.1} s",
        calls.into_inner(),
        t0.elapsed().as_secs_f64()
    );
}
