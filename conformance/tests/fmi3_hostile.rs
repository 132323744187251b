//! FMI 3.0, part 2: hostile callers of the FMI 3.0 functions. NULL and foreign instances (an FMI
//! 2.0 instance among them), NULL arrays with nonzero counts, NULL output pointers of
//! `fmi3DoStep`, unknown value references, values of the wrong type, NaN and infinities, out of
//! range parameters, a wrong `nValues`, bad steps, calls after `fmi3Terminate`, after an error,
//! after a panic and after `fmi3FreeInstance`, the refusals of `fmi3InstantiateCoSimulation`.
//! Every refusal returns `fmi3Error` (or `fmi3Fatal` after a panic) with a logged reason and
//! changes nothing; an undisturbed witness instance of the same FMU, stepped meanwhile, stays
//! bit-identical to a run of its own.

use conformance::*;
use std::ffi::{c_char, c_void, CString};
use std::ptr::{null, null_mut};

/// Runs `body` for every tested FMU with a witness alongside that steps `n` times in total
/// (some of them through the `&mut Witness3` given to `body`), then compares the witness with
/// an undisturbed reference run.
fn with_witness(n: usize, body: impl Fn(&'static Fmu3, &mut Witness<Fmu3>)) {
    for id in fmi3_ids() {
        let fmu = fmu3(id);
        let reference = Witness::reference(fmu, n);
        let mut w = Witness::new(fmu, "witness");
        body(fmu, &mut w);
        while w.k < n {
            w.step();
        }
        w.assert_matches(&reference);
    }
}

/// After refused calls: the instance is as it was (`before`, its fingerprint).
#[track_caller]
fn unchanged(inst: &Inst3, before: &Option<Vec<u8>>) {
    assert_eq!(
        &inst.fingerprint(),
        before,
        "{}: a refused call changed the instance; log:\n{}",
        inst.fmu.id,
        inst.log.text()
    );
}

/// The first Real input, the first output and the `time` variable of FMU `fmu`.
fn some_vars(fmu: &Fmu3) -> (Option<&Var>, &Var, &Var) {
    let md = &fmu.md;
    let u = md.inputs(VarType::Real).next();
    let y = md.outputs().next().expect("an output");
    let time = md.first(|v| v.causality == "independent").expect("time");
    (u, y, time)
}

#[test]
fn null_instance_is_refused_by_every_function() {
    for id in fmi3_ids() {
        let f = &fmu3(id).f;
        for func in instance_functions3() {
            let st = unsafe { call_harmless3(f, null_mut(), func, 0.0, 1e-3, null_mut()) };
            match func {
                "fmi3FreeInstance" => assert_eq!(st, None, "fmi3FreeInstance(NULL) is ignored"),
                _ => assert_eq!(st, Some(ERROR), "{id}: {func}(NULL)"),
            }
        }
    }
}

#[test]
fn foreign_dangling_and_fmi2_instances_are_refused() {
    with_witness(6, |fmu, w| {
        let f = &fmu.f;
        // A pointer to something that is not an instance.
        let mut junk = [0u64; 64];
        let c = junk.as_mut_ptr() as Instance3;
        for func in instance_functions3().filter(|f| *f != "fmi3FreeInstance") {
            let st = unsafe { call_harmless3(f, c, func, 0.0, 1e-3, null_mut()) };
            assert_eq!(st, Some(ERROR), "{}: {func}(foreign pointer)", fmu.id);
        }
        unsafe { (f.free_instance)(c) };
        assert_eq!(junk, [0u64; 64], "the FMU wrote into a foreign pointer");
        w.step();
        // An FMI 2.0 instance of the same library: refused by every fmi3 function, with the
        // reason logged to its own (FMI 2.0) logger; and the other way round.
        let fmu2 = fmu2_of(fmu);
        let mut i2 = Inst::new(fmu2, "fmi2-made");
        i2.init();
        let before = i2.fingerprint();
        for func in instance_functions3().filter(|f| *f != "fmi3FreeInstance") {
            i2.log.clear();
            let st = unsafe { call_harmless3(f, i2.c, func, 0.0, 1e-3, null_mut()) };
            let r = expect_refused(
                &i2,
                st.unwrap(),
                ERROR,
                &[&format!(
                    "{func}: refused, the instance was made by fmi2Instantiate; call the functions of that edition"
                )],
            );
            assert_eq!(r.category, "logStatusError");
        }
        // fmi3FreeInstance of an FMI 2.0 instance: ignored (it stays usable through fmi2*).
        unsafe { (f.free_instance)(i2.c) };
        assert_eq!(i2.fingerprint(), before);
        i2.step_ok(fmu.md.step_size);
        let mut i3 = Inst3::new(fmu, "fmi3-made");
        i3.init();
        let st = unsafe { (fmu2.f.do_step)(i3.c, 0.0, fmu.md.step_size, 1) };
        expect_refused(
            &i3,
            st,
            ERROR,
            &["fmi2DoStep: refused, the instance was made by fmi3InstantiateCoSimulation"],
        );
        w.step();
        // A freed instance: every call refused (with the allocator kept from handing the
        // address out again meanwhile), a second fmi3FreeInstance ignored.
        let mut gone = Inst3::new(fmu, "gone");
        gone.init();
        let c = gone.c;
        gone.free();
        exclusive(|| {
            for func in instance_functions3() {
                let st = unsafe { call_harmless3(f, c, func, 0.0, 1e-3, null_mut()) };
                if func != "fmi3FreeInstance" {
                    assert_eq!(st, Some(ERROR), "{}: {func} after fmi3FreeInstance", fmu.id);
                }
            }
        });
        assert!(gone.log.records().is_empty(), "{}", gone.log.text());
    });
}

/// The FMI 2.0 edition of the same FMU (the same library).
fn fmu2_of(fmu: &Fmu3) -> &'static Fmu {
    let f = conformance::fmu(fmu.id);
    assert_eq!(f.so, fmu.so);
    f
}

#[test]
fn null_arrays_and_null_outputs_are_refused() {
    with_witness(8, |fmu, w| {
        let f = &fmu.f;
        let (u, y, _) = some_vars(fmu);
        let mut inst = reach(fmu, "nulls", Reach::StepComplete);
        let c = inst.c;
        let before = inst.fingerprint();
        let vr = [y.vr];
        let state = |inst: &Inst3| {
            let (st, s) = inst.get_state();
            assert_eq!(st, OK);
            s
        };
        type Case<'a> = (&'a str, Box<dyn Fn(&Inst3) -> i32 + 'a>);
        let cases: Vec<Case> = vec![
            (
                "fmi3GetFloat64: valueReferences is NULL but its length is 1",
                Box::new(|_| unsafe { (f.get_float64)(c, null(), 1, [0.0].as_mut_ptr(), 1) }),
            ),
            (
                "fmi3GetFloat64: values is NULL but its length is 1",
                Box::new(|_| unsafe { (f.get_float64)(c, vr.as_ptr(), 1, null_mut(), 1) }),
            ),
            (
                "fmi3GetInt32: valueReferences is NULL but its length is 2",
                Box::new(|_| unsafe { (f.get_int32)(c, null(), 2, [0i32; 2].as_mut_ptr(), 2) }),
            ),
            (
                "fmi3GetBoolean: values is NULL but its length is 1",
                Box::new(|_| unsafe { (f.get_boolean)(c, vr.as_ptr(), 1, null_mut(), 1) }),
            ),
            (
                "fmi3SetFloat64: valueReferences is NULL but its length is 1",
                Box::new(|_| unsafe { (f.set_float64)(c, null(), 1, [0.0].as_ptr(), 1) }),
            ),
            (
                "fmi3SetFloat64: values is NULL but its length is 1",
                Box::new(|_| unsafe { (f.set_float64)(c, vr.as_ptr(), 1, null(), 1) }),
            ),
            (
                "fmi3SetBoolean: values is NULL but its length is 1",
                Box::new(|_| unsafe { (f.set_boolean)(c, vr.as_ptr(), 1, null(), 1) }),
            ),
            (
                "fmi3SetDebugLogging: categories is NULL but its length is 1",
                Box::new(|_| unsafe { (f.set_debug_logging)(c, 1, 1, null()) }),
            ),
            (
                "fmi3GetFloat32: valueReferences is NULL but its length is 1",
                Box::new(|_| unsafe { (f.get_float32)(c, null(), 1, null_mut(), 1) }),
            ),
            (
                "fmi3GetOutputDerivatives: valueReferences is NULL but its length is 1",
                Box::new(|_| unsafe {
                    (f.get_output_derivatives)(c, null(), 1, null(), [0.0].as_mut_ptr(), 1)
                }),
            ),
            (
                "fmi3GetFMUState",
                Box::new(|_| unsafe { (f.get_fmu_state)(c, null_mut()) }),
            ),
            (
                "fmi3SerializedFMUStateSize",
                Box::new(|inst| {
                    let mut s = state(inst);
                    let r = unsafe { (f.serialized_fmu_state_size)(c, s, null_mut()) };
                    assert_eq!(inst.free_state(&mut s), OK);
                    r
                }),
            ),
            (
                "fmi3SerializeFMUState",
                Box::new(|inst| {
                    let mut s = state(inst);
                    let r = unsafe { (f.serialize_fmu_state)(c, s, null_mut(), 1 << 20) };
                    assert_eq!(inst.free_state(&mut s), OK);
                    r
                }),
            ),
            (
                "fmi3DeserializeFMUState",
                Box::new(|_| unsafe { (f.deserialize_fmu_state)(c, null(), 10, &mut null_mut()) }),
            ),
            (
                "fmi3DeserializeFMUState",
                Box::new(|_| unsafe {
                    (f.deserialize_fmu_state)(c, b"{}".as_ptr(), 2, null_mut())
                }),
            ),
        ];
        for (frag, case) in cases {
            inst.log.clear();
            let st = case(&inst);
            let r = expect_refused(&inst, st, ERROR, &[frag]);
            assert_eq!(r.category, "logStatusError", "{frag}");
            assert!(r.message.contains("NULL"), "{r}");
        }
        unchanged(&inst, &before);
        w.step();
        // fmi3DoStep with each output pointer NULL: refused before the step, time unchanged.
        let h = fmu.md.step_size;
        let t = inst.t;
        let names = [
            "eventHandlingNeeded",
            "terminateSimulation",
            "earlyReturn",
            "lastSuccessfulTime",
        ];
        for (k, name) in names.iter().enumerate() {
            let (mut e, mut ts, mut er, mut lst) = (0u8, 0u8, 0u8, 0.0f64);
            let st = unsafe {
                (f.do_step)(
                    c,
                    t,
                    h,
                    1,
                    if k == 0 { null_mut() } else { &mut e },
                    if k == 1 { null_mut() } else { &mut ts },
                    if k == 2 { null_mut() } else { &mut er },
                    if k == 3 { null_mut() } else { &mut lst },
                )
            };
            expect_refused(&inst, st, ERROR, &[&format!("fmi3DoStep: {name} is NULL")]);
            inst.log.clear();
        }
        unchanged(&inst, &before);
        // NULL arrays with zero counts are fine.
        if let Some(u) = u {
            let _ = u;
            assert_eq!(unsafe { (f.set_float64)(c, null(), 0, null(), 0) }, OK);
            assert_eq!(unsafe { (f.get_float64)(c, null(), 0, null_mut(), 0) }, OK);
        }
        assert!(inst.log.records().is_empty(), "{}", inst.log.text());
        inst.step_ok(h);
    });
}

#[test]
fn unknown_value_references_wrong_types_and_wrong_n_values_are_refused() {
    with_witness(8, |fmu, w| {
        let f = &fmu.f;
        let md = &fmu.md;
        let (u, y, time) = some_vars(fmu);
        let mut inst = reach(fmu, "vrs", Reach::StepComplete);
        let c = inst.c;
        let before = inst.fingerprint();
        let end = md.vr_end();
        for bad in [end, end + 7, u32::MAX] {
            let (st, _) = inst.get_real(&[y.vr, bad]);
            expect_refused(&inst, st, ERROR, &["fmi3GetFloat64", &format!("{bad}")]);
            let st = inst.set_real(&[bad], &[1.0]);
            expect_refused(&inst, st, ERROR, &["fmi3SetFloat64", &format!("{bad}")]);
            let (st, _) = inst.get_integer(&[bad]);
            expect_refused(&inst, st, ERROR, &["fmi3GetInt32", &format!("{bad}")]);
            let (st, _) = inst.get_boolean(&[bad]);
            expect_refused(&inst, st, ERROR, &["fmi3GetBoolean", &format!("{bad}")]);
            let st = unsafe { (f.get_uint16)(c, &bad, 1, [0u16].as_mut_ptr(), 1) };
            expect_refused(
                &inst,
                st,
                ERROR,
                &[&format!("fmi3GetUInt16: unknown value reference {bad} (this FMU has no UInt16 variables)")],
            );
            inst.log.clear();
        }
        // A Float64 variable read as Int32, Boolean and Float32: refused, naming both types.
        let (st, _) = inst.get_integer(&[y.vr]);
        expect_refused(&inst, st, ERROR, &["fmi3GetInt32", &y.name]);
        let (st, _) = inst.get_boolean(&[y.vr]);
        expect_refused(&inst, st, ERROR, &["fmi3GetBoolean", &y.name]);
        let st = unsafe { (f.get_float32)(c, &y.vr, 1, [0f32].as_mut_ptr(), 1) };
        expect_refused(
            &inst,
            st,
            ERROR,
            &[&format!(
                "fmi3GetFloat32: value reference {} is {} of type Float64, not Float32",
                y.vr, y.name
            )],
        );
        // nValues other than nValueReferences (every variable is a scalar).
        let vrs = [y.vr, y.vr];
        let mut x = [0.0f64; 3];
        for nv in [0usize, 1, 3] {
            let st = unsafe { (f.get_float64)(c, vrs.as_ptr(), 2, x.as_mut_ptr(), nv) };
            expect_refused(
                &inst,
                st,
                ERROR,
                &[&format!(
                    "fmi3GetFloat64: nValues = {nv} but nValueReferences = 2"
                )],
            );
            if let Some(u) = u {
                let uv = [u.vr, u.vr];
                let st = unsafe { (f.set_float64)(c, uv.as_ptr(), 2, x.as_ptr(), nv) };
                expect_refused(
                    &inst,
                    st,
                    ERROR,
                    &[&format!(
                        "fmi3SetFloat64: nValues = {nv} but nValueReferences = 2"
                    )],
                );
            }
            inst.log.clear();
        }
        // `time` reads as the FMU's time and cannot be set; an output cannot be set.
        let (st, t) = inst.get_real(&[time.vr]);
        assert_eq!((st, t[0]), (OK, inst.t), "{}", inst.log.text());
        let st = inst.set_real(&[time.vr], &[5.0]);
        expect_refused(&inst, st, ERROR, &["fmi3SetFloat64", "time"]);
        let st = inst.set_real(&[y.vr], &[1.0]);
        expect_refused(&inst, st, ERROR, &["fmi3SetFloat64", &y.name]);
        inst.log.clear();
        unchanged(&inst, &before);
        w.step();
        inst.step_ok(md.step_size);
    });
}

#[test]
fn non_finite_and_out_of_range_values_are_refused() {
    with_witness(8, |fmu, w| {
        let md = &fmu.md;
        let mut inst = reach(fmu, "nan", Reach::StepComplete);
        let before = inst.fingerprint();
        for u in md.inputs(VarType::Real) {
            for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let st = inst.set_real(&[u.vr], &[x]);
                expect_refused(&inst, st, ERROR, &["fmi3SetFloat64", &u.name]);
                inst.log.clear();
            }
        }
        unchanged(&inst, &before);
        w.step();
        inst.step_ok(md.step_size);
        // A ranged parameter outside its range: accepted when set, refused when
        // initialization ends (naming value and range), and correctable.
        let mut n = 0;
        for p in md
            .vars
            .iter()
            .filter(|v| v.is_parameter() && (v.min.is_some() || v.max.is_some()))
            .take(6)
        {
            let mut inst = reach(fmu, "range", Reach::InitializationMode);
            let bad = match (p.min, p.max) {
                (_, Some(hi)) => hi + hi.abs().max(1.0),
                (Some(lo), None) => lo - lo.abs().max(1.0),
                _ => unreachable!(),
            };
            assert_eq!(inst.set_by_name(&p.name, bad), OK, "{}", inst.log.text());
            let st = inst.exit_init();
            expect_refused(
                &inst,
                st,
                ERROR,
                &[&format!(
                    "fmi3ExitInitializationMode: {} = {bad} is outside its allowed range",
                    p.name
                )],
            );
            assert_eq!(inst.machine_state().as_deref(), Some("InitializationMode"));
            inst.log.clear();
            assert_eq!(inst.set_by_name(&p.name, p.start.unwrap()), OK);
            assert_eq!(inst.exit_init(), OK, "{}", inst.log.text());
            n += 1;
        }
        assert!(
            n >= 1 || fmu.id == "crash",
            "{}: no ranged parameter",
            fmu.id
        );
    });
}

#[test]
fn bad_steps_and_bad_experiments_are_refused() {
    with_witness(8, |fmu, w| {
        let h = fmu.md.step_size;
        let mut inst = reach(fmu, "steps", Reach::StepComplete);
        let before = inst.fingerprint();
        let t = inst.t;
        for bad_h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
            let (st, o) = inst.step3(t, bad_h);
            expect_refused(&inst, st, ERROR, &["fmi3DoStep: communicationStepSize ="]);
            assert_eq!(
                o.last_successful_time, t,
                "lastSuccessfulTime after a refusal"
            );
            inst.log.clear();
        }
        for bad_t in [0.0, t + h, f64::NAN] {
            let (st, _) = inst.step3(bad_t, h);
            expect_refused(
                &inst,
                st,
                ERROR,
                &["fmi3DoStep: currentCommunicationPoint ="],
            );
            inst.log.clear();
        }
        unchanged(&inst, &before);
        w.step();
        // Past stopTime.
        let mut s = Inst3::new(fmu, "stop");
        assert_eq!(s.enter_init_with(None, 0.0, Some(10.0 * h)), OK);
        assert_eq!(s.exit_init(), OK);
        let (st, _) = s.step3(0.0, 20.0 * h);
        expect_refused(
            &s,
            st,
            ERROR,
            &["fmi3DoStep: step to", "would pass stopTime"],
        );
        s.step_ok(10.0 * h);
        // Bad experiments: refused, the instance stays in Instantiated.
        let mut e = Inst3::new(fmu, "experiment");
        for (tol, start, stop, frag) in [
            (Some(-1.0), 0.0, None, "tolerance = -1 must be > 0"),
            (
                None,
                1.0,
                Some(0.5),
                "stopTime = 0.5 must be finite and >= startTime = 1",
            ),
            (None, f64::NAN, None, "startTime = NaN is not finite"),
        ] {
            let st = e.enter_init_with(tol, start, stop);
            expect_refused(
                &e,
                st,
                ERROR,
                &[&format!("fmi3EnterInitializationMode: {frag}")],
            );
            assert_eq!(e.machine_state().as_deref(), Some("Instantiated"));
            e.log.clear();
        }
        e.init();
        inst.step_ok(h);
    });
}

#[test]
fn calls_after_terminate_error_fatal_and_reset() {
    with_witness(10, |fmu, w| {
        let h = fmu.md.step_size;
        let (u, y, _) = some_vars(fmu);
        // After fmi3Terminate: reads work, steps and sets are refused, fmi3Reset starts over.
        let mut inst = reach(fmu, "terminated", Reach::Terminated);
        let before = inst.fingerprint();
        let (st, _) = inst.step3(inst.t, h);
        expect_refused(
            &inst,
            st,
            ERROR,
            &["illegal call sequence: fmi3DoStep in state Terminated"],
        );
        if let Some(u) = u {
            let st = inst.set_real(&[u.vr], &[0.0]);
            expect_refused(
                &inst,
                st,
                ERROR,
                &["illegal call sequence: fmi3SetFloat64 in state Terminated"],
            );
        }
        let st = inst.terminate();
        expect_refused(
            &inst,
            st,
            ERROR,
            &["illegal call sequence: fmi3Terminate in state Terminated"],
        );
        assert_eq!(inst.get_real(&[y.vr]).0, OK);
        unchanged(&inst, &before);
        inst.log.clear();
        assert_eq!(inst.reset(), OK, "{}", inst.log.text());
        assert_eq!(inst.machine_state().as_deref(), Some("Instantiated"));
        inst.init();
        inst.step_ok(h);
        w.step();
        // After a model failure: Terminated (after an error); reads, FMU states and fmi3Reset.
        let mut err = reach(fmu, "error", Reach::Error);
        let (st, _) = err.step3(err.t, h);
        expect_refused(
            &err,
            st,
            ERROR,
            &["illegal call sequence: fmi3DoStep in state Terminated (after an error)"],
        );
        let st = err.terminate();
        expect_refused(
            &err,
            st,
            ERROR,
            &["illegal call sequence: fmi3Terminate in state Terminated (after an error)"],
        );
        assert_eq!(err.get_real(&[y.vr]).0, OK);
        err.log.clear();
        assert_eq!(err.reset(), OK);
        err.init();
        err.step_ok(h);
        w.step();
        // A panic (in fmi3DoStep, in fmi3ExitInitializationMode): fmi3Fatal, once logged in the
        // Fatal category; every later call is fmi3Fatal and says so; fmi3FreeInstance works.
        for func in ["fmi3DoStep", "fmi3ExitInitializationMode"] {
            let mut p = Inst3::with_panic(fmu, "panics", func);
            assert_eq!(p.begin_init(), OK);
            let st = if func == "fmi3DoStep" {
                assert_eq!(p.exit_init(), OK);
                p.step3(p.t, h).0
            } else {
                p.exit_init()
            };
            let want =
                format!("{func}: internal error (panic: test hook: panic on purpose in {func})");
            let r = expect_refused(&p, st, FATAL, &[&want]);
            assert_eq!(r.category, "logStatusFatal");
            p.log.clear();
            for later in instance_functions3().filter(|f| *f != "fmi3FreeInstance") {
                let st = unsafe { call_harmless3(&fmu.f, p.c, later, 0.0, h, null_mut()) };
                assert_eq!(st, Some(FATAL), "{}: {later} after a panic", fmu.id);
            }
            assert!(p
                .log
                .records()
                .iter()
                .all(|r| r.status == FATAL && r.message.contains("refused, the instance is in state Fatal (only fmi3FreeInstance is possible)")));
            p.free();
            w.step();
        }
        let mut fresh = Inst3::new(fmu, "after-panic");
        fresh.init();
        fresh.step_ok(h);
    });
}

#[test]
fn instantiate_refusals() {
    with_witness(4, |fmu, w| {
        let base = InstantiateArgs3::new(fmu, "inst");
        let fmi2_guid = fmu2_of(fmu).md.guid.clone();
        assert_ne!(
            fmi2_guid, fmu.md.guid,
            "the GUID and the instantiationToken differ"
        );
        let cases: Vec<(&str, InstantiateArgs3, &str)> = vec![
            (
                "wrong token",
                InstantiateArgs3 {
                    token: Some("{not-it}".into()),
                    ..base.clone()
                },
                "instantiationToken \"{not-it}\" does not match",
            ),
            (
                "the FMI 2.0 GUID",
                InstantiateArgs3 {
                    token: Some(fmi2_guid),
                    ..base.clone()
                },
                "does not match this FMU's",
            ),
            (
                "NULL token",
                InstantiateArgs3 {
                    token: None,
                    ..base.clone()
                },
                "instantiationToken NULL does not match",
            ),
            (
                "empty name",
                InstantiateArgs3 {
                    name: Some(b"  ".to_vec()),
                    ..base.clone()
                },
                "instanceName must be a non-empty string",
            ),
            (
                "NULL name",
                InstantiateArgs3 {
                    name: None,
                    ..base.clone()
                },
                "instanceName must be a non-empty string",
            ),
            (
                "eventModeUsed",
                InstantiateArgs3 {
                    event_mode_used: true,
                    ..base.clone()
                },
                "eventModeUsed = true requested",
            ),
            (
                "required intermediate variables",
                InstantiateArgs3 {
                    required: vec![0],
                    ..base.clone()
                },
                "1 requiredIntermediateVariables given",
            ),
        ];
        for (case, a, frag) in cases {
            let log = Inst3::try_new(fmu, &a)
                .err()
                .unwrap_or_else(|| panic!("{}: {case} accepted", fmu.id));
            let r = log
                .iter()
                .find(|r| r.message.contains(frag))
                .unwrap_or_else(|| panic!("{}: {case}: {log:?}", fmu.id));
            assert_eq!(r.status, ERROR, "{case}");
        }
        w.step();
        // Without logMessage, without instanceEnvironment, without resourcePath (but for a
        // system FMU, which needs its resources/: tests/test_crash_fmu.py covers its refusal):
        // works, and a bad call is refused with nowhere to log.
        let no_path = InstantiateArgs3 {
            resource_path: None,
            ..base.clone()
        };
        let system = SYSTEM_IDS.contains(&fmu.id);
        for a in [
            InstantiateArgs3 {
                with_logger: false,
                ..base.clone()
            },
            InstantiateArgs3 {
                with_env: false,
                ..base.clone()
            },
            if system { base.clone() } else { no_path },
            InstantiateArgs3 {
                visible: true,
                logging_on: true,
                early_return_allowed: true,
                with_intermediate_update: true,
                ..base.clone()
            },
        ] {
            let mut inst = Inst3::try_new(fmu, &a).expect("instantiation");
            inst.init();
            inst.step_ok(fmu.md.step_size);
            let (st, _) = inst.get_real(&[u32::MAX]);
            assert_eq!(st, ERROR);
            if a.with_logger && a.with_env && a.logging_on {
                // loggingOn: the calls are traced (logCalls).
                assert!(
                    inst.log.records().iter().any(|r| r.category == "logCalls"),
                    "{}",
                    inst.log.text()
                );
            }
        }
        // Unsupported interface types: NULL, reason logged.
        let log = LogSink::owned_by(b"me");
        let env = &log as *const LogSink as *mut c_void;
        let (name, token) = (
            CString::new("me").unwrap(),
            CString::new(fmu.md.guid.clone()).unwrap(),
        );
        let me = unsafe {
            (fmu.f.instantiate_model_exchange)(
                name.as_ptr(),
                token.as_ptr(),
                null::<c_char>(),
                0,
                0,
                env,
                Some(capture_log_message),
            )
        };
        assert!(me.is_null());
        assert!(
            log.find(&[
                "fmi3InstantiateModelExchange",
                "supports only Co-Simulation"
            ])
            .is_some(),
            "{}",
            log.text()
        );
    });
}

#[test]
fn fmi3_booleans_are_read_as_bytes() {
    // Every fmi2cs FMU of the list has no Boolean input; a Boolean array is still read as
    // bytes: a byte other than 0 or 1 is not undefined behaviour (refused as an unknown or
    // wrong-typed value reference, or accepted as true, never a crash).
    for id in fmi3_ids() {
        let fmu = fmu3(id);
        let mut inst = reach(fmu, "bools", Reach::StepComplete);
        let vrs: Vec<Vr> = fmu.md.vars.iter().map(|v| v.vr).collect();
        let vals = vec![0xA5u8; vrs.len()];
        let st = unsafe {
            (fmu.f.set_boolean)(inst.c, vrs.as_ptr(), vrs.len(), vals.as_ptr(), vals.len())
        };
        assert!(st == OK || st == ERROR, "{id}: {st}");
        if st == ERROR {
            assert!(!inst.log.records().is_empty());
        }
        inst.log.clear();
        inst.step_ok(fmu.md.step_size);
    }
}
