//! Part 4: FMU state: get / set and serialize / deserialize give bit-identical continuations and
//! keep awkward doubles bit for bit; bad buffers (truncated at every length, another FMU's,
//! another GUID or format, random, bit-flipped) are refused with fmi2Error and are never read
//! past their end (each buffer ends at a PROT_NONE guard page, so an out-of-bounds read would
//! crash the test); buffers with a valid checksum but an edited state are refused when
//! inconsistent and never make a later call panic.

use conformance::*;

const T1: usize = 40;
const T2: usize = 120;

#[test]
fn get_set_state_replays_bit_identically() {
    for id in FMU_IDS {
        let fmu = fmu(id);
        let mut inst = Inst::new(fmu, "replay");
        inst.init();
        inst.run(0, T1);
        let (st, mut s) = inst.get_state();
        assert_eq!(st, OK);
        let t1 = inst.t;
        let first = inst.run(T1, T2);
        assert_eq!(inst.set_state(s), OK, "{}", inst.log.text());
        inst.t = t1;
        let second = inst.run(T1, T2);
        assert_eq!(first, second, "{id}: the replay from the FMU state differs");
        // And a third time, after fmi2GetFMUstate overwrote the state in place at t2 and back.
        let (st, s2) = {
            let mut s2 = s;
            (unsafe { (fmu.f.get_fmu_state)(inst.c, &mut s2) }, s2)
        };
        assert_eq!(
            (st, s2),
            (OK, s),
            "{id}: in-place update must keep the pointer"
        );
        assert_eq!(inst.free_state(&mut s), OK);
        assert!(inst.log.records().is_empty(), "{}", inst.log.text());
    }
}

#[test]
fn serialized_state_continues_bit_identically_in_a_fresh_instance() {
    for id in FMU_IDS {
        let fmu = fmu(id);
        let mut a = Inst::new(fmu, "source");
        a.init();
        a.run(0, T1);
        let (st, mut s) = a.get_state();
        assert_eq!(st, OK);
        let (st, bytes) = a.serialize(s);
        assert_eq!(st, OK);
        let t1 = a.t;
        let expected = a.run(T1, T2);
        // A fresh instance, only instantiated: deserialize, set, continue.
        let mut b = Inst::new(fmu, "fresh");
        let (st, mut s2) = b.deserialize(&bytes);
        assert_eq!(st, OK, "{}", b.log.text());
        assert_eq!(b.set_state(s2), OK, "{}", b.log.text());
        assert_eq!(b.machine_state().as_deref(), Some("StepComplete"));
        b.t = t1;
        let got = b.run(T1, T2);
        assert_eq!(
            expected, got,
            "{id}: continuation after deserialization differs"
        );
        // Serializing the restored state gives the same bytes.
        let (st, again) = b.serialize(s2);
        assert_eq!((st, &again), (OK, &bytes));
        assert_eq!(a.free_state(&mut s), OK);
        assert_eq!(b.free_state(&mut s2), OK);
        assert!(b.log.records().is_empty(), "{}", b.log.text());
    }
}

#[test]
fn bad_serialized_buffers_are_refused_without_reading_out_of_bounds() {
    let mut serialized = Vec::new();
    for id in FMU_IDS {
        let mut a = reach(fmu(id), "src", Reach::StepComplete);
        a.run(1, 10);
        serialized.push(a.snapshot().unwrap());
    }
    for (i, id) in FMU_IDS.iter().enumerate() {
        let fmu = fmu(id);
        let inst = reach(fmu, "victim", Reach::StepComplete);
        let good = &serialized[i];
        // Room for every FMU's buffer (they are placed against the guard page below).
        let largest = serialized.iter().map(Vec::len).max().unwrap_or(0);
        let g = Guarded::new(good.len().max(largest).max(4096) + 1);
        // The good buffer at the guard page works.
        let (st, mut s) = deserialize_guarded(&inst, &g, good);
        assert_eq!(st, OK, "{}", inst.log.text());
        assert_eq!(inst.free_state(&mut s), OK);
        // Truncated at every length (0 is an empty buffer).
        for n in 0..good.len() {
            let (st, s) = deserialize_guarded(&inst, &g, &good[..n]);
            assert_eq!(
                (st, s.is_null()),
                (ERROR, true),
                "{id}: truncated to {n} accepted"
            );
        }
        let r = inst
            .log
            .find(&["fmi2DeSerializeFMUstate: not a serialized FMU state of this FMU"]);
        assert!(r.is_some(), "{id}: {}", inst.log.text());
        let msgs = inst.log.take();
        assert_eq!(
            msgs.len(),
            good.len(),
            "{id}: one logged reason per refusal"
        );
        if std::env::var_os("CONFORMANCE_PRINT").is_some() {
            println!(
                "ROW\t{id}\tfmi2DeSerializeFMUstate(truncated)\tfmi2Error\t{}",
                msgs[msgs.len() / 2].message
            );
        }
        // Another FMU's buffers.
        for (j, other) in FMU_IDS.iter().enumerate().filter(|(j, _)| *j != i) {
            let (st, s) = deserialize_guarded(&inst, &g, &serialized[j]);
            assert_eq!(
                (st, s.is_null()),
                (ERROR, true),
                "{id}: {other}'s state accepted"
            );
            let r = inst.log.take().pop().unwrap();
            assert!(r.message.starts_with("fmi2DeSerializeFMUstate: "), "{r}");
            if std::env::var_os("CONFORMANCE_PRINT").is_some() {
                println!(
                    "ROW\t{id}\tfmi2DeSerializeFMUstate({other}'s state)\tfmi2Error\t{}",
                    r.message
                );
            }
        }
        // Random buffers and single bit flips of the good one.
        let mut rng = XorShift(0x9E37_79B9_7F4A_7C15 ^ (i as u64 + 1));
        for _ in 0..300 {
            let n = (rng.next() % (good.len() as u64 + 64)) as usize;
            let mut b: Vec<u8> = (0..n).map(|_| rng.next() as u8).collect();
            if n > 1 && rng.next() & 1 == 0 {
                b[0] = b'{'; // looks like JSON
            }
            let (st, s) = deserialize_guarded(&inst, &g, &b[..n.min(g.data_pages * PAGE)]);
            assert_eq!(
                (st, s.is_null()),
                (ERROR, true),
                "{id}: random buffer accepted"
            );
        }
        for _ in 0..300 {
            let mut b = good.clone();
            let pos = (rng.next() % b.len() as u64) as usize;
            b[pos] ^= 1 << (rng.next() % 8);
            let (st, s) = deserialize_guarded(&inst, &g, &b);
            assert_eq!(
                (st, s.is_null()),
                (ERROR, true),
                "{id}: bit flip at {pos} accepted: {}",
                String::from_utf8_lossy(&b)
            );
        }
        let msgs = inst.log.take();
        assert_eq!(msgs.len(), 600);
        assert!(msgs
            .iter()
            .all(|r| r.status == ERROR && r.message.starts_with("fmi2DeSerializeFMUstate: ")));
        if std::env::var_os("CONFORMANCE_PRINT").is_some() {
            let corrupt = msgs
                .iter()
                .find(|r| r.message.contains("checksum"))
                .map(|r| r.message.clone())
                .unwrap_or_default();
            println!("ROW\t{id}\tfmi2DeSerializeFMUstate(bit flip)\tfmi2Error\t{corrupt}");
            println!(
                "ROW\t{id}\tfmi2DeSerializeFMUstate(random bytes)\tfmi2Error\t{}",
                msgs[0].message
            );
        }
        // The instance still works.
        let mut inst = inst;
        inst.step_ok(fmu.md.step_size);
    }
}

/// A state that holds NaN (vehicle after its state diverged, in Error) cannot be written as
/// JSON: serialization is refused with a reason instead of producing an unreadable buffer
/// (fmi2cs bug found by the state matrix, fixed), while get/set in memory still work.
#[test]
fn a_state_holding_nan_is_refused_by_serialization_but_restorable_in_memory() {
    let fmu = fmu("vehicle");
    let mut inst = reach(fmu, "nan", Reach::Error);
    let (st, mut s) = inst.get_state();
    assert_eq!(st, OK);
    let (st, bytes) = inst.serialize(s);
    let r = expect_refused(&inst, st, ERROR, &["fmi2SerializedFMUstateSize: this FMU state cannot be serialized: it holds a value that is not a finite number"]);
    assert!(bytes.is_empty());
    if std::env::var_os("CONFORMANCE_PRINT").is_some() {
        println!(
            "ROW\tvehicle\tfmi2SerializedFMUstateSize(state holding NaN)\tfmi2Error\t{}",
            r.message
        );
    }
    inst.log.clear();
    let mut buf = vec![0u8; 100_000];
    let st = unsafe { (fmu.f.serialize_fmu_state)(inst.c, s, buf.as_mut_ptr().cast(), buf.len()) };
    expect_refused(
        &inst,
        st,
        ERROR,
        &["fmi2SerializeFMUstate: this FMU state cannot be serialized"],
    );
    assert!(buf.iter().all(|b| *b == 0));
    assert_eq!(inst.reset(), OK);
    assert_eq!(inst.set_state(s), OK);
    assert_eq!(inst.machine_state().as_deref(), Some("Error"));
    assert_eq!(inst.free_state(&mut s), OK);
}

/// Regression (found by the bit-flip test): flipping one bit in the name of an optional field
/// whose value is null ("contact_x" -> "contagt_x" in the vehicle's state) parsed to the same
/// content, so the content checksum matched and the corrupted buffer was accepted. fmi2cs now
/// requires the buffer to be byte-identical to what it writes for the parsed content.
#[test]
fn regression_bit_flip_in_an_ignored_field_name_is_refused() {
    let fmu = fmu("vehicle");
    let inst = reach(fmu, "flip", Reach::StepComplete);
    let good = inst.snapshot().unwrap();
    let text = String::from_utf8(good.clone()).unwrap();
    assert!(
        text.contains("\"contact_x\":null"),
        "the vehicle state layout changed: {text}"
    );
    let bad = text
        .replacen("\"contact_x\":null", "\"contagt_x\":null", 1)
        .into_bytes();
    assert_eq!(bad.len(), good.len());
    let (st, s) = inst.deserialize(&bad);
    let r = expect_refused(&inst, st, ERROR, &["fmi2DeSerializeFMUstate: the FMU state's bytes differ from what this FMU writes for its content (corrupted)"]);
    assert!(s.is_null());
    if std::env::var_os("CONFORMANCE_PRINT").is_some() {
        println!("ROW\tvehicle\tfmi2DeSerializeFMUstate(flipped bit in an ignored field name)\tfmi2Error\t{}", r.message);
    }
}

/// A uniformly distributed number in [0, 1).
fn unit(rng: &mut XorShift) -> f64 {
    (rng.next() >> 11) as f64 / (1u64 << 53) as f64
}

/// Awkward doubles (any finite bit pattern, full mantissas with tiny and huge exponents,
/// subnormals, decimal fractions, -0) in every Real input survive get, serialize, deserialize
/// in a fresh instance and set, bit for bit.
fn awkward_floats_round_trip(id: &str) {
    let fmu = fmu(id);
    let mut a = Inst::new(fmu, "awkward");
    a.init();
    let inputs: Vec<&Var> = fmu.md.inputs(VarType::Real).collect();
    let vrs: Vec<Vr> = inputs.iter().map(|v| v.vr).collect();
    let mut rng = XorShift(0x2545_F491_4F6C_DD1D);
    for trial in 0..40 {
        let vals: Vec<f64> = inputs
            .iter()
            .map(|v| {
                let x = match rng.next() % 6 {
                    0 => 2.0 * unit(&mut rng) - 1.0,
                    1 => {
                        let e = (rng.next() % 601) as i32 - 300;
                        (2e3 * unit(&mut rng) - 1e3) * 10f64.powi(e)
                    }
                    2 => 5e-324 * (1 + rng.next() % 1000) as f64,
                    3 => 0.1 * (1 + rng.next() % 9) as f64,
                    4 => -0.0,
                    _ => loop {
                        let x = f64::from_bits(rng.next());
                        if x.is_finite() {
                            break x;
                        }
                    },
                };
                x.clamp(v.min.unwrap_or(f64::MIN), v.max.unwrap_or(f64::MAX))
            })
            .collect();
        assert_eq!(a.set_real(&vrs, &vals), OK, "{id}: {}", a.log.text());
        let (st, mut s) = a.get_state();
        assert_eq!(st, OK);
        let (st, bytes) = a.serialize(s);
        assert_eq!(st, OK, "{id}: {}", a.log.text());
        let mut b = Inst::new(fmu, &format!("b{trial}"));
        let (st, mut s2) = b.deserialize(&bytes);
        assert_eq!(st, OK, "{id}: {}", b.log.text());
        assert_eq!(b.set_state(s2), OK, "{id}: {}", b.log.text());
        let (st, got) = b.get_real(&vrs);
        assert_eq!(st, OK);
        let bits = |x: &[f64]| x.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(
            bits(&got),
            bits(&vals),
            "{id}: trial {trial}: {vals:?} came back as {got:?}"
        );
        assert_eq!(a.free_state(&mut s), OK);
        assert_eq!(b.free_state(&mut s2), OK);
    }
    assert!(a.log.records().is_empty(), "{}", a.log.text());
}

per_fmu!(awkward_floats_round_trip);

/// The value of the JSON string field `key` in a serialized FMU state.
fn field<'a>(text: &'a str, key: &str) -> &'a str {
    let k = format!("\"{key}\":\"");
    let i = text
        .find(&k)
        .unwrap_or_else(|| panic!("no {key} in {text}"))
        + k.len();
    &text[i..i + text[i..].find('"').unwrap()]
}

/// Well-formed buffers that are not this FMU's state are refused naming the reason: an empty
/// JSON object, another FMU state format, another GUID (the bytes otherwise this FMU's own).
fn foreign_buffers_refused(id: &str) {
    let fmu = fmu(id);
    let mut inst = reach(fmu, "foreign", Reach::StepComplete);
    let good = String::from_utf8(inst.snapshot().unwrap()).unwrap();
    let format = field(&good, "format");
    let guid = field(&good, "guid");
    assert_eq!(guid, fmu.md.guid);
    let other_guid = "{11111111-2222-3333-4444-555555555555}";
    let cases = [
        ("{}".to_string(), "fmi2DeSerializeFMUstate: not a serialized FMU state of this FMU".to_string()),
        (
            good.replacen(&format!("\"format\":\"{format}\""), "\"format\":\"not-an-fmu-state\"", 1),
            format!("fmi2DeSerializeFMUstate: unknown FMU state format \"not-an-fmu-state\" (expected \"{format}\")"),
        ),
        (
            good.replacen(guid, other_guid, 1),
            format!("fmi2DeSerializeFMUstate: the FMU state belongs to {id} {other_guid}, not to {id} {guid}"),
        ),
    ];
    let g = Guarded::new(good.len() + 64);
    for (bytes, msg) in &cases {
        assert_ne!(bytes, &good);
        let (st, s) = deserialize_guarded(&inst, &g, bytes.as_bytes());
        assert!(s.is_null(), "{id}: a state was returned for {bytes}");
        expect_refused(&inst, st, ERROR, &[msg]);
        inst.log.clear();
    }
    // The good buffer still works, and so does the instance.
    let (st, mut s) = deserialize_guarded(&inst, &g, good.as_bytes());
    assert_eq!(st, OK, "{}", inst.log.text());
    assert_eq!(inst.set_state(s), OK);
    assert_eq!(inst.free_state(&mut s), OK);
    inst.step_ok(fmu.md.step_size);
}

per_fmu!(foreign_buffers_refused);

/// The state-machine states a serialized FMU state can name.
const STATE_NAMES: [&str; 7] = [
    "Instantiated",
    "InitializationMode",
    "StepComplete",
    "StepFailed",
    "Terminated",
    "Error",
    "Fatal",
];

/// Buffers of this FMU with a valid checksum whose state name was edited (see [`forge_state`]),
/// from a state taken before initialization (no model) and one taken after a step (with a
/// model): an inconsistent one (a state after initialization without a model, or Fatal) is
/// refused by fmi2DeSerializeFMUstate; a consistent one is accepted, and no call afterwards
/// returns fmi2Fatal (the layer never panics on a state it accepted).
fn forged_states(id: &str) {
    let fmu = fmu(id);
    let h = fmu.md.step_size;
    let sources = [(Reach::Instantiated, false), (Reach::StepComplete, true)];
    let mut accepted = 0;
    for (source, has_model) in sources {
        let src = reach(fmu, "src", source);
        let bytes = src.snapshot().unwrap();
        for target in STATE_NAMES.iter().filter(|s| **s != source.name()) {
            let forged = forge_state(&bytes, target);
            let mut inst = Inst::new(fmu, "victim");
            let (st, mut s) = inst.deserialize(&forged);
            let needs_model = matches!(*target, "StepComplete" | "StepFailed" | "Terminated");
            let why = if *target == "Fatal" {
                Some("fmi2DeSerializeFMUstate: the FMU state was taken in state Fatal".to_string())
            } else if needs_model && !has_model {
                Some(format!(
                    "fmi2DeSerializeFMUstate: the FMU state is in state {target} but has no model"
                ))
            } else {
                None
            };
            if let Some(why) = why {
                assert!(s.is_null());
                expect_refused(&inst, st, ERROR, &[&why]);
                inst.init();
                inst.step_ok(h);
                continue;
            }
            assert_eq!(
                st,
                OK,
                "{id}: {} forged to {target}: {}",
                source.name(),
                inst.log.text()
            );
            assert_eq!(inst.set_state(s), OK, "{}", inst.log.text());
            assert_eq!(inst.free_state(&mut s), OK);
            assert_eq!(inst.machine_state().as_deref(), Some(*target));
            accepted += 1;
            // Whatever the state machine allows from there: nothing panics.
            inst.t = src.t;
            let t = inst.t;
            let y = fmu.md.outputs().next().unwrap();
            // A closed system (crash.fmu) has no input: an output stands in.
            let u = fmu.md.inputs(VarType::Real).next().unwrap_or(y);
            let calls = [
                ("fmi2GetReal", inst.read_bits(y).0),
                (
                    "fmi2SetReal",
                    inst.set_real(&[u.vr], &[u.start.unwrap_or(0.0)]),
                ),
                ("fmi2DoStep", inst.do_step(t, h)),
                ("fmi2EnterInitializationMode", inst.enter_init()),
                ("fmi2ExitInitializationMode", inst.exit_init()),
                ("fmi2GetReal", inst.read_bits(y).0),
                ("fmi2Terminate", inst.terminate()),
            ];
            for (call, st) in calls {
                assert!(
                    (OK..=ERROR).contains(&st),
                    "{id}: {call} after a state forged from {} to {target} returned {}: {}",
                    source.name(),
                    status_name(st),
                    inst.log.text()
                );
            }
            assert_eq!(inst.reset(), OK, "{}", inst.log.text());
            inst.init();
            inst.step_ok(h);
        }
    }
    assert!(
        accepted >= 5,
        "{id}: only {accepted} forged states accepted"
    );
}

per_fmu!(forged_states);
