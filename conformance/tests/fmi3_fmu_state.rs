//! FMI 3.0, part 4: FMU states through `fmi3GetFMUState`, `fmi3SetFMUState`,
//! `fmi3SerializeFMUState` and `fmi3DeserializeFMUState`: get / set and serialize / deserialize
//! give bit-identical continuations; bad buffers (truncated at every length, bit-flipped, random,
//! another FMU's, the FMI 2.0 edition's) are refused with fmi3Error and a logged reason and are
//! never read past their end (guard page); an FMU state of one edition is refused by the other;
//! forged states the FMI 3.0 edition cannot be in are refused.

use conformance::*;

const T1: usize = 40;
const T2: usize = 120;

#[test]
fn get_set_state_replays_bit_identically() {
    for id in fmi3_ids() {
        let mut inst = Inst3::new(fmu3(id), "replay");
        inst.init();
        inst.run(0, T1);
        let (st, mut s) = inst.get_state();
        assert_eq!(st, OK);
        let t1 = inst.t;
        let first = inst.run(T1, T2);
        assert_eq!(inst.set_state(s), OK, "{}", inst.log.text());
        assert_eq!(inst.machine_state().as_deref(), Some("StepMode"));
        inst.t = t1;
        let second = inst.run(T1, T2);
        assert_eq!(first, second, "{id}: the replay from the FMU state differs");
        // fmi3GetFMUState with *FMUState set overwrites that state in place.
        let mut s2 = s;
        assert_eq!((inst.get_state_into(&mut s2), s2), (OK, s), "{id}");
        let t2 = inst.t;
        let third = inst.run(T2, T2 + 5);
        assert_eq!(inst.set_state(s), OK);
        inst.t = t2;
        assert_eq!(
            inst.run(T2, T2 + 5),
            third,
            "{id}: the in-place state differs"
        );
        assert_eq!(inst.free_state(&mut s), OK);
        assert!(s.is_null());
        assert!(inst.log.records().is_empty(), "{}", inst.log.text());
    }
}

#[test]
fn serialized_state_continues_bit_identically_in_a_fresh_instance() {
    for id in fmi3_ids() {
        let fmu = fmu3(id);
        let mut a = Inst3::new(fmu, "source");
        a.init();
        a.run(0, T1);
        let (st, mut s) = a.get_state();
        assert_eq!(st, OK);
        let (st, bytes) = a.serialize(s);
        assert_eq!(st, OK, "{}", a.log.text());
        let t1 = a.t;
        let expected = a.run(T1, T2);
        // A fresh instance, only instantiated: deserialize, set, continue.
        let mut b = Inst3::new(fmu, "fresh");
        let (st, mut s2) = b.deserialize(&bytes);
        assert_eq!(st, OK, "{}", b.log.text());
        assert_eq!(b.set_state(s2), OK, "{}", b.log.text());
        assert_eq!(b.machine_state().as_deref(), Some("StepMode"));
        b.t = t1;
        assert_eq!(
            b.run(T1, T2),
            expected,
            "{id}: continuation after deserialization differs"
        );
        // The same bytes again, and the same bits as the FMI 2.0 edition's continuation.
        let (st, again) = b.serialize(s2);
        assert_eq!((st, &again), (OK, &bytes));
        let mut two = Inst::new(conformance::fmu(id), "fmi2");
        two.init();
        assert_eq!(
            two.run(0, T2)[T1..],
            expected[..],
            "{id}: FMI 2.0 and 3.0 differ"
        );
        assert_eq!(a.free_state(&mut s), OK);
        assert_eq!(b.free_state(&mut s2), OK);
        assert!(b.log.records().is_empty(), "{}", b.log.text());
    }
}

#[test]
fn bad_buffers_are_refused_without_reading_out_of_bounds() {
    let ids = fmi3_ids();
    let serialized: Vec<Vec<u8>> = ids
        .iter()
        .map(|id| {
            let mut a = reach(fmu3(id), "src", Reach::StepComplete);
            a.run(1, 10);
            a.snapshot().unwrap()
        })
        .collect();
    for (i, id) in ids.iter().enumerate() {
        let fmu = fmu3(id);
        let mut inst = reach(fmu, "victim", Reach::StepComplete);
        let good = &serialized[i];
        let fmi2_bytes = reach(conformance::fmu(id), "fmi2", Reach::StepComplete)
            .snapshot()
            .unwrap();
        let largest = serialized
            .iter()
            .chain([&fmi2_bytes])
            .map(Vec::len)
            .max()
            .unwrap();
        let g = Guarded::new(largest.max(4096) + 1);
        let (st, mut s) = deserialize_guarded(&inst, &g, good);
        assert_eq!(st, OK, "{}", inst.log.text());
        assert_eq!(inst.free_state(&mut s), OK);
        let before = inst.fingerprint();
        let refused = |inst: &Inst3, bytes: &[u8], what: &str| {
            let (st, s) = deserialize_guarded(inst, &g, bytes);
            assert_eq!((st, s.is_null()), (ERROR, true), "{id}: {what} accepted");
            let r = inst
                .log
                .take()
                .pop()
                .unwrap_or_else(|| panic!("{id}: {what}: nothing logged"));
            assert_eq!(r.status, ERROR);
            assert!(r.message.starts_with("fmi3DeserializeFMUState: "), "{r}");
            r.message
        };
        for n in 0..good.len() {
            refused(&inst, &good[..n], &format!("truncated to {n}"));
        }
        for (j, other) in ids.iter().enumerate().filter(|(j, _)| *j != i) {
            refused(&inst, &serialized[j], &format!("{other}'s state"));
        }
        // The FMI 2.0 edition's buffer of the same FMU: its GUID is not the instantiationToken.
        let m = refused(&inst, &fmi2_bytes, "the FMI 2.0 edition's state");
        let guid = &conformance::fmu(id).md.guid;
        assert!(m.contains(guid) && m.contains(&fmu.md.guid), "{m}");
        let mut rng = XorShift(0x9E37_79B9_7F4A_7C15 ^ (i as u64 + 3));
        for _ in 0..200 {
            let n = (rng.next() % (good.len() as u64 + 64)) as usize;
            let mut b: Vec<u8> = (0..n).map(|_| rng.next() as u8).collect();
            if n > 1 && rng.next() & 1 == 0 {
                b[0] = b'{';
            }
            refused(&inst, &b[..n.min(g.data_pages * PAGE)], "a random buffer");
        }
        for _ in 0..200 {
            let mut b = good.clone();
            let pos = (rng.next() % b.len() as u64) as usize;
            b[pos] ^= 1 << (rng.next() % 8);
            refused(&inst, &b, &format!("a bit flip at {pos}"));
        }
        assert_eq!(
            inst.fingerprint(),
            before,
            "{id}: a refused buffer changed the instance"
        );
        inst.step_ok(fmu.md.step_size);
    }
}

#[test]
fn fmu_states_stay_in_their_edition() {
    for id in fmi3_ids() {
        let (f2, f3) = (fmu(id), fmu3(id));
        let mut two = reach(f2, "two", Reach::StepComplete);
        let mut three = reach(f3, "three", Reach::StepComplete);
        let (st, mut s2) = two.get_state();
        assert_eq!(st, OK);
        let (st, mut s3) = three.get_state();
        assert_eq!(st, OK);
        let before = three.fingerprint();
        // An FMI 2.0 FMU state given to fmi3SetFMUState, and the other way round: refused.
        let st = three.set_state(s2);
        let r = expect_refused(&three, st, ERROR, &["fmi3SetFMUState"]);
        assert_eq!(r.category, "logStatusError");
        assert_eq!(three.fingerprint(), before);
        let st = two.set_state(s3);
        expect_refused(&two, st, ERROR, &["fmi2SetFMUstate"]);
        // The FMI 3.0 serialized state to fmi2DeSerializeFMUstate: refused.
        let bytes3 = three.snapshot().unwrap();
        let (st, s) = two.deserialize(&bytes3);
        assert!(s.is_null());
        expect_refused(&two, st, ERROR, &["fmi2DeSerializeFMUstate", &f3.md.guid]);
        assert_eq!(two.free_state(&mut s2), OK);
        assert_eq!(three.free_state(&mut s3), OK);
        three.log.clear();
        three.step_ok(f3.md.step_size);
    }
}

/// A serialized state whose state name was edited (checksum fixed, see [`forge_state`]): a
/// state the FMI 3.0 edition has no counterpart of (StepFailed: FMI 3.0's StepDiscarded, which
/// these FMUs never enter) or Fatal is refused; one in Error is accepted and restores
/// Terminated (after an error).
#[test]
fn forged_states_the_fmi3_edition_cannot_be_in_are_refused() {
    for id in fmi3_ids() {
        let fmu = fmu3(id);
        let src = reach(fmu, "src", Reach::StepComplete);
        let bytes = src.snapshot().unwrap();
        let mut inst = Inst3::new(fmu, "victim");
        for target in ["StepFailed", "Fatal"] {
            let (st, s) = inst.deserialize(&forge_state(&bytes, target));
            assert!(s.is_null(), "{id}: {target} accepted");
            expect_refused(&inst, st, ERROR, &["fmi3DeserializeFMUState"]);
            inst.log.clear();
        }
        let (st, mut s) = inst.deserialize(&forge_state(&bytes, "Error"));
        assert_eq!(st, OK, "{}", inst.log.text());
        assert_eq!(inst.set_state(s), OK);
        assert_eq!(inst.free_state(&mut s), OK);
        assert_eq!(
            inst.machine_state().as_deref(),
            Some("Terminated (after an error)")
        );
        assert_eq!(inst.reset(), OK);
        inst.init();
        inst.step_ok(fmu.md.step_size);
    }
}

/// A state holding NaN (the vehicle after its state diverged) cannot be serialized, but is
/// restorable in memory.
#[test]
fn a_state_holding_nan_is_refused_by_serialization_but_restorable_in_memory() {
    let fmu = fmu3("vehicle");
    let mut inst = reach(fmu, "nan", Reach::Error);
    let (st, mut s) = inst.get_state();
    assert_eq!(st, OK);
    let (st, bytes) = inst.serialize(s);
    expect_refused(&inst, st, ERROR, &["fmi3SerializedFMUStateSize: this FMU state cannot be serialized: it holds a value that is not a finite number"]);
    assert!(bytes.is_empty());
    inst.log.clear();
    let mut buf = vec![0u8; 100_000];
    let st = unsafe { (fmu.f.serialize_fmu_state)(inst.c, s, buf.as_mut_ptr(), buf.len()) };
    expect_refused(
        &inst,
        st,
        ERROR,
        &["fmi3SerializeFMUState: this FMU state cannot be serialized"],
    );
    assert!(buf.iter().all(|b| *b == 0));
    assert_eq!(inst.reset(), OK);
    assert_eq!(inst.set_state(s), OK);
    assert_eq!(
        inst.machine_state().as_deref(),
        Some("Terminated (after an error)")
    );
    assert_eq!(inst.free_state(&mut s), OK);
}
