//! Part 2: Hostile callers: NULL and dangling pointers, NULL arrays, unknown value references,
//! type mismatches, non-finite and out-of-range values, outputs and fixed parameters set,
//! wrong instantiation arguments, no logger or no callbacks at all, bad steps, calls after
//! fmi2Terminate / Error / Fatal, panics in the model, double frees, unsupported functions.
//! Each case checks the status and the logged reason (where there is an instance to log to),
//! and a witness instance of the same FMU, stepped in between, must stay bit-identical to an
//! undisturbed run and log nothing.
//!
//! `CONFORMANCE_PRINT=1 cargo test ... -- --nocapture` prints every (call, status, message) row
//! (the source of docs/hostile-callers.md).

use conformance::*;
use std::os::raw::c_char;
use std::ptr::{null, null_mut};

/// Prints a row for the docs when CONFORMANCE_PRINT is set.
fn row(fmu: &Fmu, case: &str, st: i32, msg: &str) {
    if std::env::var_os("CONFORMANCE_PRINT").is_some() {
        println!("ROW\t{}\t{case}\t{}\t{msg}", fmu.id, status_name(st));
    }
}

/// Runs `body` for every FMU with a witness alongside (see [`witnessed`]).
fn with_witness(n: usize, body: impl Fn(&'static Fmu, &mut Witness)) {
    for id in FMU_IDS {
        witnessed(id, n, &body);
    }
}

/// Runs `body` for FMU `id` with a witness alongside that steps `n` times in total (some of the
/// steps between the hostile calls, through the `&mut Witness` given to `body`), then compares
/// the witness with an undisturbed reference run.
fn witnessed(id: &str, n: usize, body: impl Fn(&'static Fmu, &mut Witness)) {
    let fmu = fmu(id);
    let reference = Witness::reference(fmu, n);
    let mut w = Witness::new(fmu, "witness");
    body(fmu, &mut w);
    let left = n - w.k.min(n);
    w.steps(left);
    assert_eq!(w.k, n, "{id}: the body stepped the witness too often");
    w.assert_matches(&reference);
}

/// A non-finite value as the layer's messages write it (`NaN`, `inf`, `-inf`).
fn shown(x: f64) -> String {
    if x.is_nan() {
        "NaN".to_string()
    } else {
        format!("{x}")
    }
}

/// After refused calls: the instance is as it was (`before`, its fingerprint) and still steps.
#[track_caller]
fn unchanged_and_steps(inst: &mut Inst, before: &Option<Vec<u8>>, fmu: &Fmu) {
    assert_eq!(
        &inst.fingerprint(),
        before,
        "{}: a refused call changed the instance",
        fmu.id
    );
    inst.step_ok(fmu.md.step_size);
}

/// Asserts a refusal, records the row and checks that nothing else changed.
#[track_caller]
fn refused(inst: &Inst, case: &str, st: i32, frags: &[&str]) {
    let r = expect_refused(inst, st, ERROR, frags);
    assert_eq!(r.category, "logStatusError");
    row(inst.fmu, case, st, &r.message);
    inst.log.clear();
}

#[test]
fn null_component_is_refused_by_every_function() {
    with_witness(8, |fmu, w| {
        let f = &fmu.f;
        let c = null_mut();
        let mut d = 0.0f64;
        let mut i = 0i32;
        let mut s: FmuState = null_mut();
        let mut n = 0usize;
        let vr = [0u32];
        let mut p: *const c_char = null();
        let st: Vec<(&str, i32)> = unsafe {
            vec![
                (
                    "fmi2SetDebugLogging",
                    (f.set_debug_logging)(c, 1, 0, null()),
                ),
                (
                    "fmi2SetupExperiment",
                    (f.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0),
                ),
                (
                    "fmi2EnterInitializationMode",
                    (f.enter_initialization_mode)(c),
                ),
                (
                    "fmi2ExitInitializationMode",
                    (f.exit_initialization_mode)(c),
                ),
                ("fmi2Terminate", (f.terminate)(c)),
                ("fmi2Reset", (f.reset)(c)),
                ("fmi2GetReal", (f.get_real)(c, vr.as_ptr(), 1, &mut d)),
                ("fmi2GetInteger", (f.get_integer)(c, vr.as_ptr(), 1, &mut i)),
                ("fmi2GetBoolean", (f.get_boolean)(c, vr.as_ptr(), 1, &mut i)),
                ("fmi2GetString", (f.get_string)(c, vr.as_ptr(), 1, &mut p)),
                ("fmi2SetReal", (f.set_real)(c, vr.as_ptr(), 1, &d)),
                ("fmi2SetInteger", (f.set_integer)(c, vr.as_ptr(), 1, &i)),
                ("fmi2SetBoolean", (f.set_boolean)(c, vr.as_ptr(), 1, &i)),
                ("fmi2SetString", (f.set_string)(c, vr.as_ptr(), 1, &p)),
                ("fmi2GetFMUstate", (f.get_fmu_state)(c, &mut s)),
                ("fmi2SetFMUstate", (f.set_fmu_state)(c, s)),
                ("fmi2FreeFMUstate", (f.free_fmu_state)(c, &mut s)),
                (
                    "fmi2SerializedFMUstateSize",
                    (f.serialized_fmu_state_size)(c, s, &mut n),
                ),
                (
                    "fmi2SerializeFMUstate",
                    (f.serialize_fmu_state)(c, s, null_mut(), 0),
                ),
                (
                    "fmi2DeSerializeFMUstate",
                    (f.deserialize_fmu_state)(c, null(), 0, &mut s),
                ),
                (
                    "fmi2GetDirectionalDerivative",
                    (f.get_directional_derivative)(c, null(), 0, null(), 0, null(), null_mut()),
                ),
                (
                    "fmi2SetRealInputDerivatives",
                    (f.set_real_input_derivatives)(c, null(), 0, null(), null()),
                ),
                (
                    "fmi2GetRealOutputDerivatives",
                    (f.get_real_output_derivatives)(c, null(), 0, null(), null_mut()),
                ),
                ("fmi2DoStep", (f.do_step)(c, 0.0, 1e-3, 1)),
                ("fmi2CancelStep", (f.cancel_step)(c)),
                ("fmi2GetStatus", (f.get_status)(c, 0, &mut i)),
                ("fmi2GetRealStatus", (f.get_real_status)(c, 2, &mut d)),
                ("fmi2GetIntegerStatus", (f.get_integer_status)(c, 0, &mut i)),
                ("fmi2GetBooleanStatus", (f.get_boolean_status)(c, 3, &mut i)),
                ("fmi2GetStringStatus", (f.get_string_status)(c, 0, &mut p)),
            ]
        };
        assert_eq!(st.len(), 30);
        for (name, st) in st {
            assert_eq!(
                st,
                ERROR,
                "{}: {name}(NULL) returned {}",
                fmu.id,
                status_name(st)
            );
        }
        row(
            fmu,
            "every fmi2X(NULL component, ...)",
            ERROR,
            "(nothing: no instance to log to)",
        );
        unsafe { (f.free_instance)(null_mut()) }; // ignored
        assert!(
            s.is_null() && d == 0.0 && i == 0 && n == 0 && p.is_null(),
            "an output was written"
        );
        w.steps(4);
    });
}

#[test]
fn foreign_and_dangling_component_pointers_are_refused() {
    with_witness(8, |fmu, w| {
        // A pointer into the caller's own memory, and a live instance of *another* FMU.
        let mut junk = [0xA5u8; 256];
        let other = FMU_IDS.iter().find(|x| **x != fmu.id).unwrap();
        let mut foreign = Inst::new(conformance::fmu(other), "foreign");
        foreign.init();
        for (what, c) in [
            (
                "a pointer to the caller's memory",
                junk.as_mut_ptr() as Component,
            ),
            ("a live instance of another FMU", foreign.c),
            (
                "the witness pointer + 8",
                (w.inst.c as usize + 8) as Component,
            ),
        ] {
            let st = unsafe { (fmu.f.do_step)(c, 0.0, 1e-3, 1) };
            assert_eq!(st, ERROR, "{}: {what}", fmu.id);
            let mut d = 0.0;
            let st = unsafe { (fmu.f.get_real)(c, [0u32].as_ptr(), 1, &mut d) };
            assert_eq!(st, ERROR, "{}: {what}", fmu.id);
            unsafe { (fmu.f.free_instance)(c) }; // ignored: not an instance of this FMU
            row(
                fmu,
                &format!("any call with {what}"),
                ERROR,
                "(nothing: no instance to log to)",
            );
        }
        assert!(
            junk.iter().all(|b| *b == 0xA5),
            "the FMU wrote into foreign memory"
        );
        w.steps(4);
        foreign.step_ok(foreign.md().step_size); // the other FMU's instance was not touched
        assert!(foreign.log.records().is_empty(), "{}", foreign.log.text());
    });
}

#[test]
fn null_arrays_with_nonzero_counts_are_refused_for_every_array_argument() {
    with_witness(10, |fmu, w| {
        let mut inst = Inst::new(fmu, "nulls");
        inst.init();
        let f = &fmu.f;
        let c = inst.c;
        let Some(u) = fmu.md.inputs(VarType::Real).next() else {
            return eprintln!("{}: no Real input (a closed system): skipped", fmu.id);
        };
        let vr = [u.vr];
        let mut d = [0.0f64; 2];
        let mut iv = [0i32; 2];
        let mut pv: [*const c_char; 2] = [null(); 2];
        let before = inst.fingerprint();
        unsafe {
            macro_rules! case {
                ($case:expr, $call:expr, $msg:expr) => {{
                    let st = $call;
                    refused(&inst, $case, st, &[$msg]);
                    if w.k < 10 {
                        w.step();
                    }
                }};
            }
            case!(
                "fmi2GetReal(vr=NULL, n=2)",
                (f.get_real)(c, null(), 2, d.as_mut_ptr()),
                "fmi2GetReal: vr is NULL but its length is 2"
            );
            case!(
                "fmi2GetReal(value=NULL, n=1)",
                (f.get_real)(c, vr.as_ptr(), 1, null_mut()),
                "fmi2GetReal: value is NULL but its length is 1"
            );
            case!(
                "fmi2GetInteger(vr=NULL, n=1)",
                (f.get_integer)(c, null(), 1, iv.as_mut_ptr()),
                "fmi2GetInteger: vr is NULL but its length is 1"
            );
            case!(
                "fmi2GetBoolean(value=NULL, n=1)",
                (f.get_boolean)(c, vr.as_ptr(), 1, null_mut()),
                "fmi2GetBoolean: value is NULL but its length is 1"
            );
            case!(
                "fmi2GetString(vr=NULL, n=1)",
                (f.get_string)(c, null(), 1, pv.as_mut_ptr()),
                "fmi2GetString: vr is NULL but its length is 1"
            );
            case!(
                "fmi2SetReal(vr=NULL, n=1)",
                (f.set_real)(c, null(), 1, d.as_ptr()),
                "fmi2SetReal: vr is NULL but its length is 1"
            );
            case!(
                "fmi2SetReal(value=NULL, n=1)",
                (f.set_real)(c, vr.as_ptr(), 1, null()),
                "fmi2SetReal: value is NULL but its length is 1"
            );
            case!(
                "fmi2SetInteger(value=NULL, n=1)",
                (f.set_integer)(c, vr.as_ptr(), 1, null()),
                "fmi2SetInteger: value is NULL but its length is 1"
            );
            case!(
                "fmi2SetBoolean(vr=NULL, n=1)",
                (f.set_boolean)(c, null(), 1, iv.as_ptr()),
                "fmi2SetBoolean: vr is NULL but its length is 1"
            );
            case!(
                "fmi2SetString(vr=NULL, n=1)",
                (f.set_string)(c, null(), 1, pv.as_ptr()),
                "fmi2SetString: vr is NULL but its length is 1"
            );
            case!(
                "fmi2SetDebugLogging(categories=NULL, n=2)",
                (f.set_debug_logging)(c, 1, 2, null()),
                "fmi2SetDebugLogging: categories is NULL but its length is 2"
            );
            case!(
                "fmi2SetDebugLogging(categories=[NULL], n=1)",
                (f.set_debug_logging)(c, 1, 1, pv.as_ptr()),
                "fmi2SetDebugLogging: a category is NULL or not UTF-8"
            );
            case!(
                "fmi2SetRealInputDerivatives(vr=NULL, n=1)",
                (f.set_real_input_derivatives)(c, null(), 1, iv.as_ptr(), d.as_ptr()),
                "fmi2SetRealInputDerivatives: vr is NULL but its length is 1"
            );
            case!(
                "fmi2SetRealInputDerivatives(order=NULL, n=1)",
                (f.set_real_input_derivatives)(c, vr.as_ptr(), 1, null(), d.as_ptr()),
                "fmi2SetRealInputDerivatives: order is NULL but its length is 1"
            );
            case!(
                "fmi2SetRealInputDerivatives(value=NULL, n=1)",
                (f.set_real_input_derivatives)(c, vr.as_ptr(), 1, iv.as_ptr(), null()),
                "fmi2SetRealInputDerivatives: value is NULL but its length is 1"
            );
            case!(
                "fmi2GetRealOutputDerivatives(vr=NULL, n=1)",
                (f.get_real_output_derivatives)(c, null(), 1, iv.as_ptr(), d.as_mut_ptr()),
                "fmi2GetRealOutputDerivatives: vr is NULL but its length is 1"
            );
            case!(
                "fmi2GetFMUstate(FMUstate=NULL)",
                (f.get_fmu_state)(c, null_mut()),
                "fmi2GetFMUstate: FMUstate pointer is NULL"
            );
            case!(
                "fmi2SetFMUstate(NULL)",
                (f.set_fmu_state)(c, null_mut()),
                "fmi2SetFMUstate: FMUstate is NULL, freed, or not an FMU state of this FMU"
            );
            case!(
                "fmi2SerializedFMUstateSize(size=NULL)",
                (f.serialized_fmu_state_size)(c, null_mut(), null_mut()),
                "fmi2SerializedFMUstateSize: size pointer is NULL"
            );
            case!(
                "fmi2DeSerializeFMUstate(buffer=NULL, size=10)",
                (f.deserialize_fmu_state)(c, null(), 10, &mut null_mut()),
                "fmi2DeSerializeFMUstate: serializedState is NULL but its length is 10"
            );
            case!(
                "fmi2DeSerializeFMUstate(FMUstate=NULL)",
                (f.deserialize_fmu_state)(c, b"{}".as_ptr().cast(), 2, null_mut()),
                "fmi2DeSerializeFMUstate: FMUstate pointer is NULL"
            );
            case!(
                "fmi2GetRealStatus(value=NULL)",
                (f.get_real_status)(c, LAST_SUCCESSFUL_TIME, null_mut()),
                "fmi2GetRealStatus: value pointer is NULL"
            );
            case!(
                "fmi2GetBooleanStatus(value=NULL)",
                (f.get_boolean_status)(c, TERMINATED, null_mut()),
                "fmi2GetBooleanStatus: value pointer is NULL"
            );
            // The serialize buffer: NULL with a size that fits.
            let (st, mut s) = inst.get_state();
            assert_eq!(st, OK);
            let mut n = 0usize;
            assert_eq!((f.serialized_fmu_state_size)(c, s, &mut n), OK);
            let st = (f.serialize_fmu_state)(c, s, null_mut(), n);
            refused(
                &inst,
                "fmi2SerializeFMUstate(buffer=NULL, size=needed)",
                st,
                &["fmi2SerializeFMUstate: serializedState is NULL but its length is"],
            );
            let mut small = vec![0u8; n - 1];
            let st = (f.serialize_fmu_state)(c, s, small.as_mut_ptr().cast(), n - 1);
            refused(
                &inst,
                "fmi2SerializeFMUstate(size too small)",
                st,
                &[
                    "fmi2SerializeFMUstate: buffer of",
                    "bytes is smaller than the",
                ],
            );
            assert!(
                small.iter().all(|b| *b == 0),
                "wrote into a too-small buffer"
            );
            assert_eq!(inst.free_state(&mut s), OK);
        }
        unchanged_and_steps(&mut inst, &before, fmu);
    });
}

#[test]
fn null_pointers_with_zero_counts_are_fine() {
    with_witness(4, |fmu, w| {
        let mut inst = Inst::new(fmu, "zero");
        let f = &fmu.f;
        let c = inst.c;
        unsafe {
            // Before initialization: the Set calls (allowed in Instantiated).
            assert_eq!((f.set_real)(c, null(), 0, null()), OK);
            assert_eq!((f.set_integer)(c, null(), 0, null()), OK);
            assert_eq!((f.set_boolean)(c, null(), 0, null()), OK);
            assert_eq!((f.set_string)(c, null(), 0, null()), OK);
            assert_eq!((f.set_debug_logging)(c, 0, 0, null()), OK);
            assert_eq!(
                (f.set_real_input_derivatives)(c, null(), 0, null(), null()),
                OK
            );
            inst.init();
            assert_eq!((f.get_real)(c, null(), 0, null_mut()), OK);
            assert_eq!((f.get_integer)(c, null(), 0, null_mut()), OK);
            assert_eq!((f.get_boolean)(c, null(), 0, null_mut()), OK);
            assert_eq!((f.get_string)(c, null(), 0, null_mut()), OK);
            assert_eq!((f.set_real)(c, null(), 0, null()), OK);
            assert_eq!(
                (f.get_real_output_derivatives)(c, null(), 0, null(), null_mut()),
                OK
            );
            let mut s: FmuState = null_mut();
            assert_eq!((f.free_fmu_state)(c, &mut s), OK); // *FMUstate NULL: nothing to free
            assert_eq!((f.free_fmu_state)(c, null_mut()), OK);
        }
        w.steps(2);
        row(
            fmu,
            "Get/Set/SetDebugLogging/derivatives with n = 0 and NULL arrays",
            OK,
            "(nothing logged)",
        );
        assert!(inst.log.records().is_empty(), "{}", inst.log.text());
        inst.step_ok(fmu.md.step_size);
    });
}

#[test]
fn unknown_value_references_are_refused_and_change_nothing() {
    with_witness(12, |fmu, w| {
        let mut inst = Inst::new(fmu, "unknown_vr");
        inst.init();
        let end = fmu.md.vr_end();
        let Some(u) = fmu.md.inputs(VarType::Real).next() else {
            return eprintln!("{}: no Real input (a closed system): skipped", fmu.id);
        };
        let u = u.clone();
        let before = inst.fingerprint();
        for bad in [end, end + 7, u32::MAX] {
            let msg = format!(
                "unknown value reference {bad} (this FMU has 0..{})",
                end - 1
            );
            let st = inst.get_real(&[bad]).0;
            refused(
                &inst,
                &format!("fmi2GetReal(vr={bad})"),
                st,
                &[&format!("fmi2GetReal: {msg}")],
            );
            let st = inst.get_integer(&[bad]).0;
            refused(
                &inst,
                &format!("fmi2GetInteger(vr={bad})"),
                st,
                &[&format!("fmi2GetInteger: {msg}")],
            );
            let st = inst.get_boolean(&[bad]).0;
            refused(
                &inst,
                &format!("fmi2GetBoolean(vr={bad})"),
                st,
                &[&format!("fmi2GetBoolean: {msg}")],
            );
            // A valid value before the bad one is not written either.
            let st = inst.set_real(&[u.vr, bad], &[123.0, 0.0]);
            refused(
                &inst,
                &format!("fmi2SetReal([valid, vr={bad}])"),
                st,
                &[&format!("fmi2SetReal: {msg}")],
            );
            let st = inst.set_integer(&[bad], &[1]);
            refused(
                &inst,
                &format!("fmi2SetInteger(vr={bad})"),
                st,
                &[&format!("fmi2SetInteger: {msg}")],
            );
            let st = inst.set_boolean(&[bad], &[1]);
            refused(
                &inst,
                &format!("fmi2SetBoolean(vr={bad})"),
                st,
                &[&format!("fmi2SetBoolean: {msg}")],
            );
            let st =
                unsafe { (fmu.f.get_string)(inst.c, [bad].as_ptr(), 1, [null(); 1].as_mut_ptr()) };
            refused(&inst, &format!("fmi2GetString(vr={bad})"), st, &[&format!("fmi2GetString: unknown value reference {bad} (this FMU has no String variables)")]);
            w.steps(4);
        }
        // Input derivatives of an unknown vr (only an FMU that interpolates gets that far).
        let st = unsafe {
            (fmu.f.set_real_input_derivatives)(
                inst.c,
                [end].as_ptr(),
                1,
                [1].as_ptr(),
                [1.0].as_ptr(),
            )
        };
        let frag = if fmu.md.can_interpolate_inputs {
            format!("fmi2SetRealInputDerivatives: unknown value reference {end}")
        } else {
            "fmi2SetRealInputDerivatives: this FMU does not interpolate inputs (canInterpolateInputs=\"false\")".to_string()
        };
        refused(
            &inst,
            &format!("fmi2SetRealInputDerivatives(vr={end})"),
            st,
            &[&frag],
        );
        assert_eq!(inst.fingerprint(), before, "{}", fmu.id);
        inst.step_ok(fmu.md.step_size);
    });
}

#[test]
fn non_finite_values_are_refused_for_every_input_and_parameter() {
    with_witness(6, |fmu, w| {
        let mut inst = Inst::new(fmu, "nonfinite");
        assert_eq!(inst.setup(None), OK);
        assert_eq!(inst.enter_init(), OK);
        let before = inst.fingerprint();
        for v in fmu
            .md
            .vars
            .iter()
            .filter(|v| (v.is_input() || v.is_parameter()) && v.ty == VarType::Real)
        {
            for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let st = inst.set_real(&[v.vr], &[x]);
                let shown = shown(x);
                let msg = format!("fmi2SetReal: {} = {shown} is not a finite number", v.name);
                let r = expect_refused(&inst, st, ERROR, &[&msg]);
                if fmu
                    .md
                    .inputs(VarType::Real)
                    .next()
                    .is_some_and(|u| u.vr == v.vr)
                    || v.is_parameter()
                        && v.name
                            == fmu
                                .md
                                .first(|p| p.is_parameter() && p.ty == VarType::Real)
                                .unwrap()
                                .name
                {
                    row(
                        fmu,
                        &format!("fmi2SetReal({} = {shown})", v.name),
                        st,
                        &r.message,
                    );
                }
                inst.log.clear();
            }
        }
        assert_eq!(
            inst.fingerprint(),
            before,
            "{}: a refused NaN was stored",
            fmu.id
        );
        w.steps(3);
        assert_eq!(inst.exit_init(), OK, "{}", inst.log.text());
        // After initialization (StepComplete) too, and the stored value stays.
        let Some(u) = fmu.md.inputs(VarType::Real).next() else {
            return eprintln!("{}: no Real input (a closed system): skipped", fmu.id);
        };
        let before = inst.fingerprint();
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let st = inst.set_real(&[u.vr], &[x]);
            let shown = shown(x);
            let msg = format!("fmi2SetReal: {} = {shown} is not a finite number", u.name);
            refused(
                &inst,
                &format!("fmi2SetReal({} = {shown}) after initialization", u.name),
                st,
                &[&msg],
            );
        }
        assert_eq!(
            inst.fingerprint(),
            before,
            "{}: a refused NaN was stored",
            fmu.id
        );
        // Input derivatives: NaN refused (occupant interpolates; the others refuse any).
        let st = unsafe {
            (fmu.f.set_real_input_derivatives)(
                inst.c,
                [u.vr].as_ptr(),
                1,
                [1].as_ptr(),
                [f64::NAN].as_ptr(),
            )
        };
        let frag = if fmu.md.can_interpolate_inputs {
            format!(
                "fmi2SetRealInputDerivatives: derivative of {} = NaN is not finite",
                u.name
            )
        } else {
            "canInterpolateInputs=\"false\"".to_string()
        };
        refused(&inst, "fmi2SetRealInputDerivatives(NaN)", st, &[&frag]);
        inst.step_ok(fmu.md.step_size);
    });
}

#[test]
fn out_of_range_parameters_are_refused_at_exit_initialization() {
    with_witness(6, |fmu, w| {
        let mut n = 0;
        for p in fmu
            .md
            .vars
            .iter()
            .filter(|v| v.is_parameter() && (v.min.is_some() || v.max.is_some()))
        {
            let mut inst = Inst::new(fmu, "range");
            assert_eq!(inst.setup(None), OK);
            assert_eq!(inst.enter_init(), OK);
            let bad = match (p.min, p.max) {
                (_, Some(hi)) => hi + hi.abs().max(1.0),
                (Some(lo), None) => lo - lo.abs().max(1.0),
                _ => unreachable!(),
            };
            // Accepted when set (ranges are checked when initialization ends), and read back as
            // set: reading a parameter or an input is a plain read.
            assert_eq!(inst.set_by_name(&p.name, bad), OK, "{}", inst.log.text());
            assert_eq!(
                inst.read_bits(p),
                (OK, bits_of(p.ty, bad)),
                "{}",
                inst.log.text()
            );
            if let Some(u) = fmu.md.inputs(VarType::Real).next() {
                assert_eq!(inst.read_bits(u).0, OK, "{}", inst.log.text());
            }
            let range = format!(
                "[{}, {}]",
                p.min.map_or("-inf".to_string(), |x| format!("{x}")),
                p.max.map_or("+inf".to_string(), |x| format!("{x}"))
            );
            let outside = format!("{} = {bad} is outside its allowed range {range}", p.name);
            let st = inst.exit_init();
            let r = expect_refused(
                &inst,
                st,
                ERROR,
                &[&format!("fmi2ExitInitializationMode: {outside}")],
            );
            // Reading an output in initialization mode calculates it, so it checks the same.
            inst.log.clear();
            let y = fmu.md.outputs().next().unwrap();
            let st = inst.read_bits(y).0;
            expect_refused(
                &inst,
                st,
                ERROR,
                &[&format!("fmi2Get{}: {outside}", y.ty.name())],
            );
            if n == 0 {
                row(
                    fmu,
                    &format!("fmi2ExitInitializationMode with {} = {bad}", p.name),
                    st,
                    &r.message,
                );
            }
            n += 1;
            // Still in initialization: fix the value and go on.
            assert_eq!(inst.machine_state().as_deref(), Some("InitializationMode"));
            inst.log.clear();
            assert_eq!(inst.set_by_name(&p.name, p.start.unwrap()), OK);
            assert_eq!(inst.exit_init(), OK, "{}", inst.log.text());
            if n % 8 == 0 && w.k < 5 {
                w.step();
            }
        }
        // The study's FMUs have many ranged parameters; any other FMU of the list at least one.
        let least = if ["abs", "vehicle", "occupant"].contains(&fmu.id) {
            6
        } else {
            1
        };
        assert!(n >= least, "{}: only {n} ranged parameters", fmu.id);
    });
}

#[test]
fn instantiate_refusals_and_accepted_resource_locations() {
    with_witness(7, |fmu, w| {
        let base = InstantiateArgs::new(fmu, "inst");
        let cases: Vec<(&str, InstantiateArgs, String)> = vec![
            ("wrong GUID", InstantiateArgs { guid: Some("{00000000-0000-0000-0000-000000000000}".into()), ..base.clone() },
                format!("fmi2Instantiate: GUID \"{{00000000-0000-0000-0000-000000000000}}\" does not match this FMU's {}", fmu.md.guid)),
            ("NULL GUID", InstantiateArgs { guid: None, ..base.clone() }, "fmi2Instantiate: GUID NULL does not match".into()),
            ("fmuType = fmi2ModelExchange", InstantiateArgs { fmu_type: MODEL_EXCHANGE, ..base.clone() },
                "fmi2Instantiate: fmuType = 0 requested, but".into()),
            ("fmuType = 7", InstantiateArgs { fmu_type: 7, ..base.clone() }, "fmi2Instantiate: fmuType = 7 requested".into()),
            ("empty instance name", InstantiateArgs { name: Some(Vec::new()), ..base.clone() },
                "fmi2Instantiate: instanceName must be a non-empty string".into()),
            ("NULL instance name", InstantiateArgs { name: None, ..base.clone() },
                "fmi2Instantiate: instanceName must be a non-empty string".into()),
            ("instance name of white space only", InstantiateArgs { name: Some(b" \t  ".to_vec()), ..base.clone() },
                "fmi2Instantiate: instanceName must be a non-empty string".into()),
        ];
        for (what, args, msg) in cases {
            let log = Inst::try_new(fmu, &args)
                .err()
                .unwrap_or_else(|| panic!("{}: {what} was accepted", fmu.id));
            let r = log
                .iter()
                .find(|r| r.message.contains(&msg))
                .unwrap_or_else(|| panic!("{}: {what}: {log:?}", fmu.id));
            assert_eq!((r.status, r.category.as_str()), (ERROR, "logStatusError"));
            row(
                fmu,
                &format!("fmi2Instantiate({what})"),
                ERROR,
                &format!("returns NULL; {}", r.message),
            );
            // Without callbacks at all: NULL, quietly, no crash.
            let quiet = InstantiateArgs {
                with_callbacks: false,
                ..args
            };
            assert!(Inst::try_new(fmu, &quiet).is_err());
            w.step();
        }
        // Resources are not used: any location, or none, is accepted (a system FMU needs its
        // resources/: tests/test_crash_fmu.py covers its refusal).
        if SYSTEM_IDS.contains(&fmu.id) {
            return;
        }
        for (what, loc) in [
            ("NULL resourceLocation", None),
            (
                "a nonexistent resourceLocation",
                Some("file:///nonexistent/dir/".to_string()),
            ),
            (
                "a resourceLocation that is not a URI",
                Some("\u{7f}not a uri %s %n".to_string()),
            ),
        ] {
            let mut inst = Inst::try_new(
                fmu,
                &InstantiateArgs {
                    resource_location: loc,
                    ..base.clone()
                },
            )
            .unwrap_or_else(|l| panic!("{}: {what} refused: {l:?}", fmu.id));
            inst.init();
            inst.step_ok(fmu.md.step_size);
            assert!(inst.log.records().is_empty(), "{}", inst.log.text());
            row(
                fmu,
                &format!("fmi2Instantiate({what})"),
                OK,
                "accepted (resources are not used)",
            );
        }
    });
}

#[test]
fn bad_steps_are_refused_and_time_does_not_move() {
    with_witness(10, |fmu, w| {
        let mut inst = Inst::new(fmu, "steps");
        inst.init();
        let h = fmu.md.step_size;
        inst.step_ok(h);
        let before = inst.fingerprint();
        for bad_h in [0.0, -0.0, -1e-3, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let st = inst.do_step(inst.t, bad_h);
            let shown = if bad_h.is_nan() {
                "NaN".into()
            } else {
                format!("{bad_h}")
            };
            refused(
                &inst,
                &format!("fmi2DoStep(h = {shown})"),
                st,
                &[&format!(
                    "fmi2DoStep: communicationStepSize = {shown} must be > 0 and finite"
                )],
            );
        }
        w.steps(3);
        for bad_t in [0.0, 2.0 * h, 0.5, -1.0, f64::NAN, f64::INFINITY] {
            let st = unsafe { (fmu.f.do_step)(inst.c, bad_t, h, 1) };
            let shown = if bad_t.is_nan() {
                "NaN".into()
            } else {
                format!("{bad_t}")
            };
            refused(&inst, &format!("fmi2DoStep(t = {shown}) at time {h}"), st, &[&format!("fmi2DoStep: currentCommunicationPoint = {shown} does not match the FMU's time {h}")]);
        }
        assert_eq!(
            inst.fingerprint(),
            before,
            "{}: a refused step changed the instance",
            fmu.id
        );
        let mut t = 0.0;
        assert_eq!(
            unsafe { (fmu.f.get_real_status)(inst.c, LAST_SUCCESSFUL_TIME, &mut t) },
            OK
        );
        assert_eq!(t, h);
        // Past stopTime.
        let mut s = Inst::new(fmu, "stop");
        assert_eq!(s.setup(Some(10.0 * h)), OK);
        assert_eq!(s.enter_init(), OK);
        assert_eq!(s.exit_init(), OK);
        let st = s.do_step(0.0, 20.0 * h);
        refused(
            &s,
            "fmi2DoStep past stopTime",
            st,
            &["fmi2DoStep: step to", "would pass stopTime"],
        );
        s.step_ok(10.0 * h);
        // A bad fmi2SetupExperiment.
        let mut e = Inst::new(fmu, "setup");
        let st = unsafe { (fmu.f.setup_experiment)(e.c, 1, -1.0, 0.0, 0, 0.0) };
        refused(
            &e,
            "fmi2SetupExperiment(tolerance = -1)",
            st,
            &["fmi2SetupExperiment: tolerance = -1 must be > 0"],
        );
        let st = unsafe { (fmu.f.setup_experiment)(e.c, 0, 0.0, 1.0, 1, 0.5) };
        refused(
            &e,
            "fmi2SetupExperiment(stop < start)",
            st,
            &["fmi2SetupExperiment: stopTime = 0.5 must be finite and >= startTime = 1"],
        );
        let st = unsafe { (fmu.f.setup_experiment)(e.c, 0, 0.0, f64::NAN, 0, 0.0) };
        refused(
            &e,
            "fmi2SetupExperiment(start = NaN)",
            st,
            &["fmi2SetupExperiment: startTime = NaN is not finite"],
        );
        e.init();
        inst.step_ok(h);
    });
}

#[test]
fn calls_after_terminate_error_and_fatal() {
    with_witness(12, |fmu, w| {
        let h = fmu.md.step_size;
        let Some(u) = fmu.md.inputs(VarType::Real).next() else {
            return eprintln!("{}: no Real input (a closed system): skipped", fmu.id);
        };
        let u = u.vr;
        let y = fmu
            .md
            .first(|v| v.is_output() && v.ty == VarType::Real)
            .unwrap()
            .vr;
        // After fmi2Terminate: steps and sets refused, reads fine, fmi2Reset starts over.
        let mut t = reach(fmu, "terminated", Reach::Terminated);
        let st = t.do_step(t.t, h);
        refused(
            &t,
            "fmi2DoStep after fmi2Terminate",
            st,
            &["illegal call sequence: fmi2DoStep in state Terminated"],
        );
        let st = t.set_real(&[u], &[0.0]);
        refused(
            &t,
            "fmi2SetReal after fmi2Terminate",
            st,
            &["illegal call sequence: fmi2SetReal in state Terminated"],
        );
        let st = t.terminate();
        refused(
            &t,
            "fmi2Terminate twice",
            st,
            &["illegal call sequence: fmi2Terminate in state Terminated"],
        );
        assert_eq!(t.get_real(&[y]).0, OK);
        assert_eq!(t.reset(), OK);
        t.init();
        t.step_ok(h);
        w.steps(4);
        // After a model failure (Error): steps, sets, terminate refused; reads allowed; an FMU
        // state taken earlier restores a working instance, and so does fmi2Reset.
        let mut e = reach(fmu, "error", Reach::StepComplete);
        let (st, mut good) = e.get_state();
        assert_eq!(st, OK);
        let good_t = e.t;
        make_error(&mut e);
        let st = e.do_step(e.t, h);
        refused(
            &e,
            "fmi2DoStep in Error",
            st,
            &["illegal call sequence: fmi2DoStep in state Error"],
        );
        let st = e.set_real(&[u], &[0.0]);
        refused(
            &e,
            "fmi2SetReal in Error",
            st,
            &["illegal call sequence: fmi2SetReal in state Error"],
        );
        let st = e.terminate();
        refused(
            &e,
            "fmi2Terminate in Error",
            st,
            &["illegal call sequence: fmi2Terminate in state Error"],
        );
        assert_eq!(e.get_real(&[y]).0, OK, "{}", e.log.text());
        assert_eq!(e.set_state(good), OK, "{}", e.log.text());
        e.t = good_t;
        e.step_ok(h);
        make_error(&mut e);
        assert_eq!(e.reset(), OK);
        e.init();
        e.step_ok(h);
        assert_eq!(e.free_state(&mut good), OK);
        w.steps(4);
        // After fmi2Fatal: everything returns fmi2Fatal with a Fatal log record; FreeInstance works.
        let mut f = reach(fmu, "fatal", Reach::Fatal);
        let st = f.reset();
        let r = expect_refused(&f, st, FATAL, &["fmi2Reset: refused, the instance is in state Fatal (only fmi2FreeInstance is possible)"]);
        row(fmu, "fmi2Reset (any call) after fmi2Fatal", st, &r.message);
        let st = f.get_real(&[y]).0;
        assert_eq!(st, FATAL);
        let (st, s) = f.get_state();
        assert_eq!((st, s.is_null()), (FATAL, true));
        f.free();
        w.steps(4);
    });
}

#[test]
fn double_free_instance_is_ignored() {
    with_witness(6, |fmu, w| {
        let mut inst = Inst::new(fmu, "double_free");
        inst.init();
        inst.step_ok(fmu.md.step_size);
        // Under `exclusive`: no other thread may instantiate and get the freed address meanwhile.
        exclusive(|| unsafe {
            (fmu.f.free_instance)(inst.c);
            (fmu.f.free_instance)(inst.c); // ignored
            (fmu.f.free_instance)(inst.c); // ignored
            assert_eq!((fmu.f.do_step)(inst.c, 0.0, 1e-3, 1), ERROR);
            let mut d = 0.0;
            assert_eq!((fmu.f.get_real)(inst.c, [0].as_ptr(), 1, &mut d), ERROR);
            assert_eq!((fmu.f.terminate)(inst.c), ERROR);
        });
        inst.forget();
        row(
            fmu,
            "fmi2FreeInstance twice; any call on the freed pointer",
            ERROR,
            "second free ignored; calls return fmi2Error (nothing to log to)",
        );
        assert!(inst.log.records().is_empty());
        w.steps(3);
    });
}

#[test]
fn double_free_fmu_state_and_foreign_states_are_refused() {
    with_witness(8, |fmu, w| {
        let mut inst = Inst::new(fmu, "states");
        inst.init();
        let (st, mut s) = inst.get_state();
        assert_eq!(st, OK);
        let dangling = s;
        assert_eq!(inst.free_state(&mut s), OK);
        assert!(s.is_null());
        let mut again = dangling;
        let st = inst.free_state(&mut again);
        refused(
            &inst,
            "fmi2FreeFMUstate twice",
            st,
            &["fmi2FreeFMUstate: FMUstate is not a live FMU state (already freed?)"],
        );
        let st = inst.set_state(dangling);
        refused(
            &inst,
            "fmi2SetFMUstate(freed state)",
            st,
            &["fmi2SetFMUstate: FMUstate is NULL, freed, or not an FMU state of this FMU"],
        );
        let st = inst.serialize(dangling).0;
        refused(&inst, "fmi2SerializedFMUstateSize(freed state)", st, &["fmi2SerializedFMUstateSize: FMUstate is NULL, freed, or not an FMU state of this FMU"]);
        w.steps(3);
        // An FMU state of another FMU, and a pointer to the caller's memory.
        let other = FMU_IDS.iter().find(|x| **x != fmu.id).unwrap();
        let o = reach(conformance::fmu(other), "other", Reach::StepComplete);
        let (st, mut os) = o.get_state();
        assert_eq!(st, OK);
        let mut junk = [0x5Au8; 128];
        for (what, p) in [
            ("another FMU's state", os),
            (
                "a pointer to the caller's memory",
                junk.as_mut_ptr() as FmuState,
            ),
        ] {
            let st = inst.set_state(p);
            refused(
                &inst,
                &format!("fmi2SetFMUstate({what})"),
                st,
                &["fmi2SetFMUstate: FMUstate is NULL, freed, or not an FMU state of this FMU"],
            );
            let mut q = p;
            let st = inst.free_state(&mut q);
            refused(
                &inst,
                &format!("fmi2FreeFMUstate({what})"),
                st,
                &["fmi2FreeFMUstate: FMUstate is not a live FMU state (already freed?)"],
            );
            assert_eq!(q, p);
            let mut pp = p;
            let st = inst.get_state_into(&mut pp);
            refused(
                &inst,
                &format!("fmi2GetFMUstate(*FMUstate = {what})"),
                st,
                &["fmi2GetFMUstate: *FMUstate is neither NULL nor a live FMU state of this FMU"],
            );
        }
        assert!(
            junk.iter().all(|b| *b == 0x5A),
            "the FMU wrote into foreign memory"
        );
        assert_eq!(o.free_state(&mut os), OK);
        w.steps(3);
        inst.step_ok(fmu.md.step_size);
    });
}

#[test]
fn unknown_log_category_and_status_kinds() {
    with_witness(4, |fmu, w| {
        let mut inst = Inst::new(fmu, "misc");
        inst.init();
        let cats = [c"nope".as_ptr()];
        let st = unsafe { (fmu.f.set_debug_logging)(inst.c, 1, 1, cats.as_ptr()) };
        refused(&inst, "fmi2SetDebugLogging(unknown category)", st, &["fmi2SetDebugLogging: unknown log category \"nope\" (known: logStatusWarning, logStatusError, logStatusFatal, logCalls)"]);
        inst.step_ok(fmu.md.step_size);
        for kind in [-1, 4, 1000] {
            let mut d = -1.0;
            let st = unsafe { (fmu.f.get_real_status)(inst.c, kind, &mut d) };
            assert_eq!(st, DISCARD, "{}", inst.log.text());
            // Logged as a warning (fmi2Warning, category logStatusWarning).
            let want = format!("fmi2GetRealStatus: status kind {kind} is not available (the FMU runs synchronously)");
            let r = inst
                .log
                .find(&[&want])
                .unwrap_or_else(|| panic!("{}", inst.log.text()));
            assert_eq!(
                (r.status, r.category.as_str()),
                (WARNING, "logStatusWarning")
            );
            if kind == -1 {
                row(fmu, "fmi2GetRealStatus(kind = -1)", st, &r.message);
            }
            inst.log.clear();
            assert_eq!(d, -1.0);
        }
        w.steps(2);
    });
}

/// `x` as [`Inst::read_bits`] gives back a variable of type `ty` holding it.
fn bits_of(ty: VarType, x: f64) -> u64 {
    match ty {
        VarType::Real => x.to_bits(),
        VarType::Integer => x as i32 as u32 as u64,
        VarType::Boolean => (x != 0.0) as u64,
        other => unreachable!("the suite has no <{}> (TYPES)", other.name()),
    }
}

/// fmi2Set<ty> of one value (1) on `vr`, whatever the variable's own type.
fn set_as(inst: &mut Inst, ty: VarType, vr: Vr) -> i32 {
    match ty {
        VarType::Real => inst.set_real(&[vr], &[1.0]),
        VarType::Integer => inst.set_integer(&[vr], &[1]),
        VarType::Boolean => inst.set_boolean(&[vr], &[1]),
        other => unreachable!("the suite has no <{}> (TYPES)", other.name()),
    }
}

/// fmi2Get<ty> of `vr`, whatever the variable's own type.
fn get_as(inst: &Inst, ty: VarType, vr: Vr) -> i32 {
    match ty {
        VarType::Real => inst.get_real(&[vr]).0,
        VarType::Integer => inst.get_integer(&[vr]).0,
        VarType::Boolean => inst.get_boolean(&[vr]).0,
        other => unreachable!("the suite has no <{}> (TYPES)", other.name()),
    }
}

const TYPES: [VarType; 3] = [VarType::Real, VarType::Integer, VarType::Boolean];

/// The Get and Set functions of another type than the variable's are refused, naming the
/// variable and both types, for the first variable of each type the FMU has (a Real input).
fn type_mismatch(id: &str) {
    witnessed(id, 6, |fmu, w| {
        let mut inst = Inst::new(fmu, "mismatch");
        inst.init();
        let before = inst.fingerprint();
        let mut vars: Vec<&Var> = fmu.md.inputs(VarType::Real).take(1).collect();
        vars.extend(
            TYPES[1..]
                .iter()
                .filter_map(|t| fmu.md.first(|v| v.ty == *t)),
        );
        for v in vars {
            for wrong in TYPES.into_iter().filter(|t| *t != v.ty) {
                let what = format!(
                    "value reference {} is {} of type {}, not {}",
                    v.vr,
                    v.name,
                    v.ty.name(),
                    wrong.name()
                );
                let st = set_as(&mut inst, wrong, v.vr);
                let msg = format!("fmi2Set{}: {what}", wrong.name());
                refused(
                    &inst,
                    &format!("fmi2Set{}({})", wrong.name(), v.name),
                    st,
                    &[&msg],
                );
                let st = get_as(&inst, wrong, v.vr);
                let msg = format!("fmi2Get{}: {what}", wrong.name());
                refused(
                    &inst,
                    &format!("fmi2Get{}({})", wrong.name(), v.name),
                    st,
                    &[&msg],
                );
            }
            w.step();
        }
        unchanged_and_steps(&mut inst, &before, fmu);
    });
}

per_fmu!(type_mismatch);

/// Setting an output (calculated) is refused in initialization mode and after it; setting a
/// fixed parameter is refused after initialization. The message names variable, value reference
/// and why.
fn not_settable(id: &str) {
    witnessed(id, 6, |fmu, w| {
        let mut inst = Inst::new(fmu, "not_settable");
        assert_eq!(inst.setup(None), OK);
        assert_eq!(inst.enter_init(), OK);
        for phase in [Reach::InitializationMode, Reach::StepComplete] {
            let before = inst.fingerprint();
            for y in fmu.md.outputs() {
                let st = set_as(&mut inst, y.ty, y.vr);
                let msg = format!(
                    "fmi2Set{}: cannot set {} (vr {}): its causality is output",
                    y.ty.name(),
                    y.name,
                    y.vr
                );
                refused(
                    &inst,
                    &format!(
                        "fmi2Set{}(output {}) in {}",
                        y.ty.name(),
                        y.name,
                        phase.name()
                    ),
                    st,
                    &[&msg],
                );
            }
            if phase == Reach::StepComplete {
                let fixed = fmu
                    .md
                    .vars
                    .iter()
                    .filter(|v| v.is_parameter() && v.variability == "fixed");
                let mut n = 0;
                for p in fixed {
                    let st = inst.set_by_name(&p.name, p.start.unwrap() + 1.0);
                    let msg = format!(
                        "fmi2Set{}: cannot set {} (vr {}): it is a fixed parameter and the instance is in state StepComplete (set parameters before fmi2ExitInitializationMode)",
                        p.ty.name(),
                        p.name,
                        p.vr
                    );
                    refused(
                        &inst,
                        &format!(
                            "fmi2Set{}(fixed parameter {}) in StepComplete",
                            p.ty.name(),
                            p.name
                        ),
                        st,
                        &[&msg],
                    );
                    n += 1;
                }
                assert!(n > 0, "{}: no fixed parameter", fmu.id);
            }
            assert_eq!(
                inst.fingerprint(),
                before,
                "{}: a refused set changed the instance",
                fmu.id
            );
            assert_eq!(inst.machine_state().as_deref(), Some(phase.name()));
            if phase == Reach::InitializationMode {
                assert_eq!(inst.exit_init(), OK, "{}", inst.log.text());
            }
            w.steps(2);
        }
        inst.step_ok(fmu.md.step_size);
    });
}

per_fmu!(not_settable);

/// An instance made without a logger, or without any callback struct (NULL), works and refuses
/// bad calls with fmi2Error without crashing, having nowhere to log.
fn without_callbacks(id: &str) {
    witnessed(id, 6, |fmu, w| {
        for (what, with_callbacks) in [("a NULL logger", true), ("a NULL callback struct", false)] {
            let args = InstantiateArgs {
                with_logger: false,
                with_callbacks,
                ..InstantiateArgs::new(fmu, "quiet")
            };
            let mut inst = Inst::try_new(fmu, &args).unwrap_or_else(|l| {
                panic!("{}: with {what}: fmi2Instantiate refused: {l:?}", fmu.id)
            });
            let h = fmu.md.step_size;
            let Some(u) = fmu.md.inputs(VarType::Real).next() else {
                return eprintln!("{}: no Real input (a closed system): skipped", fmu.id);
            };
            let u = u.vr;
            let end = fmu.md.vr_end();
            assert_eq!(inst.do_step(0.0, h), ERROR, "{what}: wrong state");
            inst.init();
            let mut d = 0.0;
            let sts = [
                inst.set_real(&[u], &[f64::NAN]),
                inst.get_real(&[end]).0,
                inst.do_step(0.0, -1.0),
                unsafe { (fmu.f.get_real)(inst.c, std::ptr::null(), 1, &mut d) },
                inst.set_by_name(&fmu.md.outputs().next().unwrap().name, 1.0),
            ];
            assert_eq!(sts, [ERROR; 5], "{}: with {what}", fmu.id);
            w.step();
            inst.step_ok(h);
            inst.step_ok(h);
            row(
                fmu,
                &format!("bad calls on an instance with {what}"),
                ERROR,
                "(nothing: nowhere to log)",
            );
        }
    });
}

per_fmu!(without_callbacks);

/// A panic inside the model (the `FMI2CS_TEST_PANIC` hook, in fmi2DoStep or in
/// fmi2ExitInitializationMode) becomes fmi2Fatal with one Fatal record; every later call on that
/// instance returns fmi2Fatal and says so; fmi2FreeInstance works; the process goes on and a
/// fresh instance of the same FMU works.
fn panic_becomes_fatal(id: &str) {
    witnessed(id, 8, |fmu, w| {
        let h = fmu.md.step_size;
        let Some(u) = fmu.md.inputs(VarType::Real).next() else {
            return eprintln!("{}: no Real input (a closed system): skipped", fmu.id);
        };
        let u = u.vr;
        let y = fmu.md.outputs().next().unwrap();
        for function in ["fmi2DoStep", "fmi2ExitInitializationMode"] {
            let mut inst = Inst::with_panic(fmu, "doomed", function);
            assert_eq!(inst.setup(None), OK);
            assert_eq!(inst.enter_init(), OK);
            let mut st = inst.exit_init();
            if function == "fmi2DoStep" {
                assert_eq!(st, OK, "{}", inst.log.text());
                st = inst.do_step(inst.t, h);
            }
            let msg = format!("{function}: internal error (panic: test hook: panic on purpose in {function}); the instance is unusable");
            let r = expect_refused(&inst, st, FATAL, &[&msg]);
            assert_eq!(r.category, "logStatusFatal");
            let fatal = inst
                .log
                .records()
                .into_iter()
                .filter(|r| r.status == FATAL)
                .count();
            assert_eq!(fatal, 1, "{}: {}", fmu.id, inst.log.text());
            row(fmu, &format!("a panic in {function}"), st, &r.message);
            inst.log.clear();
            w.step();
            let (st_state, s) = inst.get_state();
            let t = inst.t;
            let after = [
                ("fmi2DoStep", inst.do_step(t, h)),
                ("fmi2GetReal", inst.read_bits(y).0),
                ("fmi2SetReal", inst.set_real(&[u], &[0.0])),
                ("fmi2GetFMUstate", st_state),
                ("fmi2Terminate", inst.terminate()),
                ("fmi2Reset", inst.reset()),
                ("fmi2SetupExperiment", inst.setup(None)),
            ];
            for (call, st) in after {
                assert_eq!(
                    st, FATAL,
                    "{}: {call} after the panic in {function}",
                    fmu.id
                );
            }
            assert!(s.is_null());
            let recs = inst.log.take();
            assert!(!recs.is_empty());
            for r in recs {
                assert_eq!(
                    (r.status, r.category.as_str()),
                    (FATAL, "logStatusFatal"),
                    "{r}"
                );
                assert!(
                    r.message
                        .contains("refused, the instance is in state Fatal"),
                    "{r}"
                );
            }
            inst.free();
            let mut fresh = Inst::new(fmu, "fresh");
            fresh.init();
            for _ in 0..3 {
                fresh.step_ok(h);
            }
            assert_eq!(fresh.read_bits(y).0, OK);
            assert!(fresh.log.records().is_empty(), "{}", fresh.log.text());
            w.step();
        }
    });
}

per_fmu!(panic_becomes_fatal);

/// Removes `FMI2CS_TEST_PANIC` when dropped (also when the test fails while it is set).
struct UnsetPanicHook;
impl Drop for UnsetPanicHook {
    fn drop(&mut self) {
        std::env::remove_var("FMI2CS_TEST_PANIC");
    }
}

/// The panic hook is read at fmi2Instantiate: setting it afterwards does not affect the instance.
fn panic_hook_read_at_instantiate(id: &str) {
    // A system FMU instantiates the FMUs it holds at its initialization, and they read the hook
    // then (they are FMUs of fmus.txt, whose own test is this one).
    if SYSTEM_IDS.contains(&id) {
        return eprintln!("{id}: its inner FMUs read the hook when they are instantiated: skipped");
    }
    let fmu = fmu(id);
    let mut inst = Inst::new(fmu, "late_hook");
    // Under `exclusive`: no other thread instantiates while the variable is set.
    exclusive(|| {
        let _unset = UnsetPanicHook;
        // Scoped to this instance, as every use of the hook in the suite is.
        std::env::set_var("FMI2CS_TEST_PANIC", "fmi2DoStep@late_hook");
        inst.init();
        inst.step_ok(fmu.md.step_size);
        inst.step_ok(fmu.md.step_size);
    });
    assert!(inst.log.records().is_empty(), "{}", inst.log.text());
}

per_fmu!(panic_hook_read_at_instantiate);

/// What the FMUs do not provide is refused with the reason: input derivatives beyond order 1
/// (or any, without canInterpolateInputs), output derivatives (maxOutputDerivativeOrder = 0), a
/// String access to an existing non-String variable. Call tracing (logCalls) names the
/// arguments, and stops when switched off.
fn unsupported_and_tracing(id: &str) {
    witnessed(id, 6, |fmu, w| {
        let mut inst = Inst::new(fmu, "unsupported");
        inst.init();
        let f = &fmu.f;
        let Some(u) = fmu.md.inputs(VarType::Real).next() else {
            return eprintln!("{}: no Real input (a closed system): skipped", fmu.id);
        };
        let y = fmu
            .md
            .first(|v| v.is_output() && v.ty == VarType::Real)
            .unwrap();
        let before = inst.fingerprint();
        let derivative = |order: i32| unsafe {
            (f.set_real_input_derivatives)(
                inst.c,
                [u.vr].as_ptr(),
                1,
                [order].as_ptr(),
                [1.0].as_ptr(),
            )
        };
        let st = derivative(1);
        if fmu.md.can_interpolate_inputs {
            assert_eq!(st, OK, "{}", inst.log.text());
            let st = derivative(2);
            let msg = format!("fmi2SetRealInputDerivatives: derivative order 2 for {} is not supported (only order 1)", u.name);
            refused(&inst, "fmi2SetRealInputDerivatives(order 2)", st, &[&msg]);
            // (The accepted derivative changed the instance: compare from here.)
        } else {
            refused(&inst, "fmi2SetRealInputDerivatives(order 1)", st, &["fmi2SetRealInputDerivatives: this FMU does not interpolate inputs (canInterpolateInputs=\"false\")"]);
            assert_eq!(inst.fingerprint(), before, "{}", fmu.id);
        }
        let before = inst.fingerprint();
        let mut d = [0.0];
        let st = unsafe {
            (f.get_real_output_derivatives)(
                inst.c,
                [y.vr].as_ptr(),
                1,
                [1].as_ptr(),
                d.as_mut_ptr(),
            )
        };
        refused(&inst, "fmi2GetRealOutputDerivatives(order 1)", st, &["fmi2GetRealOutputDerivatives: output derivatives are not provided (maxOutputDerivativeOrder=\"0\")"]);
        let mut p = [std::ptr::null(); 1];
        let st = unsafe { (f.get_string)(inst.c, [0].as_ptr(), 1, p.as_mut_ptr()) };
        refused(
            &inst,
            "fmi2GetString(vr=0)",
            st,
            &["fmi2GetString: unknown value reference 0 (this FMU has no String variables)"],
        );
        let st = unsafe { (f.set_string)(inst.c, [0].as_ptr(), 1, [c"x".as_ptr()].as_ptr()) };
        refused(
            &inst,
            "fmi2SetString(vr=0)",
            st,
            &["fmi2SetString: unknown value reference 0 (this FMU has no String variables)"],
        );
        assert!(p[0].is_null() && d[0] == 0.0, "an output was written");
        assert_eq!(inst.fingerprint(), before, "{}", fmu.id);
        w.steps(2);
        // Call tracing.
        let cats = [c"logCalls".as_ptr()];
        assert_eq!(
            unsafe { (f.set_debug_logging)(inst.c, 1, 1, cats.as_ptr()) },
            OK
        );
        let (t, h) = (inst.t, fmu.md.step_size);
        inst.step_ok(h);
        let want = format!("fmi2DoStep(currentCommunicationPoint={t}, communicationStepSize={h})");
        let r = inst
            .log
            .find(&[&want])
            .unwrap_or_else(|| panic!("{}: no trace {want:?}: {}", fmu.id, inst.log.text()));
        assert_eq!((r.status, r.category.as_str()), (OK, "logCalls"));
        assert_eq!(
            unsafe { (f.set_debug_logging)(inst.c, 0, 1, cats.as_ptr()) },
            OK
        );
        inst.log.clear();
        inst.step_ok(h);
        assert!(
            inst.log.records().is_empty(),
            "{}: traced after logCalls was switched off: {}",
            fmu.id,
            inst.log.text()
        );
    });
}

per_fmu!(unsupported_and_tracing);
