//! Part 3: Checks in the style of the FMU Compliance Checker (fmuCheck): inputs set before
//! fmi2SetupExperiment, the instance name given back to the logger byte for byte, zero-size
//! array calls, a fixed-step run over the whole DefaultExperiment, fmi2Reset back to the start
//! values, and the exported symbols of the shared library (`nm -D`).

use conformance::*;
use std::ptr::{null, null_mut};

/// fmuCheck sets start values of inputs right after fmi2Instantiate, before
/// fmi2SetupExperiment; they must be taken over into the run.
#[test]
fn inputs_set_before_setup_experiment_are_used() {
    for id in FMU_IDS {
        let fmu = fmu(id);
        // a: inputs set in Instantiated (before fmi2SetupExperiment)
        let mut a = Inst::new(fmu, "early");
        a.drive_inputs(0);
        a.init();
        // b: the same inputs set in initialization mode (the model may use the inputs at the
        // start time to initialize, e.g. the occupant's equilibrium, so both must see them then)
        let mut b = Inst::new(fmu, "late");
        assert_eq!(b.setup(None), OK);
        assert_eq!(b.enter_init(), OK);
        b.drive_inputs(0);
        assert_eq!(b.exit_init(), OK);
        let inputs: Vec<Vr> = fmu.md.inputs(VarType::Real).map(|v| v.vr).collect();
        let (sa, va) = a.get_real(&inputs);
        let (sb, vb) = b.get_real(&inputs);
        assert_eq!((sa, sb), (OK, OK));
        assert_eq!(
            va.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            vb.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            "{id}: inputs set before fmi2SetupExperiment were not kept"
        );
        let h = fmu.md.step_size;
        a.step_ok(h);
        b.step_ok(h);
        assert_eq!(a.outputs_bits(), b.outputs_bits(), "{id}");
        // Parameters too (allowed in Instantiated for initial = exact).
        let p = fmu
            .md
            .first(|v| {
                v.is_parameter() && v.ty == VarType::Real && v.min.is_some() && v.max.is_some()
            })
            .unwrap();
        let mid = 0.5 * (p.min.unwrap() + p.max.unwrap());
        let mut c = Inst::new(fmu, "param_early");
        assert_eq!(c.set_real(&[p.vr], &[mid]), OK, "{}", c.log.text());
        assert_eq!(c.setup(None), OK);
        assert_eq!(c.enter_init(), OK);
        assert_eq!(c.get_real(&[p.vr]), (OK, vec![mid]), "{id}: {}", p.name);
    }
}

/// The logger gets the instance name exactly as passed to fmi2Instantiate (bytes, including
/// spaces, non-ASCII and printf directives), from every kind of message.
#[test]
fn instance_name_is_passed_back_to_the_logger_exactly() {
    let names: [&[u8]; 5] = [
        b"plain",
        b"  leading and trailing spaces  ",
        "ünïcødé ✓ 名前".as_bytes(),
        b"100% %s %n %d {x} \\ \"quoted\"",
        &[b'x'; 1000],
    ];
    for id in FMU_IDS {
        let fmu = fmu(id);
        for name in names {
            let mut a = InstantiateArgs::new(fmu, "x");
            a.name = Some(name.to_vec());
            a.logging_on = true;
            let mut inst = Inst::try_new(fmu, &a).expect("instantiate");
            // A refusal (error), a trace (logCalls) and a warning (status kind unavailable).
            let st = inst.do_step(0.0, 1e-3);
            assert_eq!(st, ERROR);
            inst.init();
            inst.step_ok(fmu.md.step_size);
            let mut k = 0;
            assert_eq!(
                unsafe { (fmu.f.get_status)(inst.c, DO_STEP_STATUS, &mut k) },
                DISCARD
            );
            let recs = inst.log.records();
            assert!(
                recs.iter().any(|r| r.status == ERROR),
                "{id}: {}",
                inst.log.text()
            );
            assert!(
                recs.iter().any(|r| r.category == "logCalls"),
                "{id}: {}",
                inst.log.text()
            );
            assert!(
                recs.iter().any(|r| r.status == WARNING),
                "{id}: {}",
                inst.log.text()
            );
            for r in &recs {
                assert_eq!(r.instance, name, "{id}: instance name changed in {r}");
            }
            // The message itself is pre-formatted with '%' escaped: nothing was interpreted.
            assert!(!recs.iter().any(|r| r.message.contains("(null)")), "{id}");
        }
    }
}

/// fmuCheck calls the Get functions with zero-size arrays (and NULL pointers) at every stage.
#[test]
fn zero_size_array_calls_in_every_state() {
    for id in FMU_IDS {
        let fmu = fmu(id);
        let f = &fmu.f;
        for state in [
            Reach::InitializationMode,
            Reach::StepComplete,
            Reach::Terminated,
            Reach::Error,
        ] {
            let inst = reach(fmu, "zero", state);
            let c = inst.c;
            let mut buf = [0.0f64; 1];
            let mut ibuf = [0i32; 1];
            unsafe {
                for (what, st) in [
                    (
                        "fmi2GetReal(NULL, 0)",
                        (f.get_real)(c, null(), 0, null_mut()),
                    ),
                    (
                        "fmi2GetInteger(NULL, 0)",
                        (f.get_integer)(c, null(), 0, null_mut()),
                    ),
                    (
                        "fmi2GetBoolean(NULL, 0)",
                        (f.get_boolean)(c, null(), 0, null_mut()),
                    ),
                    (
                        "fmi2GetString(NULL, 0)",
                        (f.get_string)(c, null(), 0, null_mut()),
                    ),
                    (
                        "fmi2GetReal(ptr, 0)",
                        (f.get_real)(c, [0].as_ptr(), 0, buf.as_mut_ptr()),
                    ),
                    (
                        "fmi2GetInteger(ptr, 0)",
                        (f.get_integer)(c, [0].as_ptr(), 0, ibuf.as_mut_ptr()),
                    ),
                ] {
                    assert_eq!(st, OK, "{id} {}: {what}: {}", state.name(), inst.log.text());
                }
            }
            assert_eq!(buf[0], 0.0);
            assert!(inst.log.records().is_empty(), "{}", inst.log.text());
        }
        // Set functions with zero-size arrays where Set is allowed.
        for state in [
            Reach::Instantiated,
            Reach::InitializationMode,
            Reach::StepComplete,
        ] {
            let inst = reach(fmu, "zero_set", state);
            unsafe {
                assert_eq!((f.set_real)(inst.c, null(), 0, null()), OK);
                assert_eq!((f.set_integer)(inst.c, null(), 0, null()), OK);
                assert_eq!((f.set_boolean)(inst.c, null(), 0, null()), OK);
                assert_eq!((f.set_string)(inst.c, null(), 0, null()), OK);
            }
            assert!(inst.log.records().is_empty(), "{}", inst.log.text());
        }
    }
}

/// A fixed-step run from startTime to stopTime of the DefaultExperiment, as fmuCheck does: with
/// the stop time given to fmi2SetupExperiment, every step OK, nothing logged, outputs finite,
/// the last step ending exactly at stopTime, and fmi2Terminate accepted.
#[test]
fn default_experiment_fixed_step_run() {
    for id in FMU_IDS {
        let fmu = fmu(id);
        let md = &fmu.md;
        let mut inst = Inst::new(fmu, "fmucheck");
        assert_eq!(inst.setup(Some(md.stop_time)), OK);
        assert_eq!(inst.enter_init(), OK);
        assert_eq!(inst.exit_init(), OK, "{}", inst.log.text());
        let n = ((md.stop_time - md.start_time) / md.step_size).round() as usize;
        let mut steps = 0;
        for k in 0..n {
            // Communication points computed as fmuCheck does: start + k h (no accumulation).
            let t = md.start_time + k as f64 * md.step_size;
            let h = if k + 1 == n {
                md.stop_time - t
            } else {
                md.step_size
            };
            inst.drive_inputs(k);
            let st = inst.do_step(t, h);
            assert_eq!(st, OK, "{id}: step {k} at t = {t}: {}", inst.log.text());
            steps += 1;
        }
        assert_eq!(steps, n);
        let mut t_end = 0.0;
        assert_eq!(
            unsafe { (fmu.f.get_real_status)(inst.c, LAST_SUCCESSFUL_TIME, &mut t_end) },
            OK
        );
        assert!(
            (t_end - md.stop_time).abs() <= 1e-9,
            "{id}: ended at {t_end}"
        );
        for v in md.outputs().filter(|v| v.ty == VarType::Real) {
            let (st, x) = inst.get_real(&[v.vr]);
            assert_eq!(st, OK);
            assert!(x[0].is_finite(), "{id}: {} = {}", v.name, x[0]);
        }
        // One more step would pass stopTime: refused.
        let st = inst.do_step(t_end, md.step_size);
        expect_refused(&inst, st, ERROR, &["would pass stopTime"]);
        inst.log.clear();
        assert_eq!(inst.terminate(), OK);
        let mut term = 0;
        assert_eq!(
            unsafe { (fmu.f.get_boolean_status)(inst.c, TERMINATED, &mut term) },
            OK
        );
        assert_eq!(term, 1);
        assert!(inst.log.records().is_empty(), "{id}: {}", inst.log.text());
        eprintln!(
            "{id}: {n} steps of {} s from {} to {}",
            md.step_size, md.start_time, md.stop_time
        );
    }
}

/// fmi2Reset goes back to Instantiated with the start values: a parameter and an input (if the
/// FMU has one: crash.fmu has none) changed before are at their start values again, the time is the start time again, and the first
/// step afterwards gives the outputs of a fresh instance's first step, bit for bit.
fn reset_restores_start_values(id: &str) {
    let fmu = fmu(id);
    let md = &fmu.md;
    let h = md.step_size;
    let p = md
        .first(|v| {
            v.is_parameter()
                && v.ty == VarType::Real
                && matches!((v.min, v.start, v.max), (Some(lo), Some(s), Some(hi)) if lo < s && s < hi)
        })
        .unwrap_or_else(|| panic!("{id}: no Real parameter with its start inside its range"));
    let (start, changed) = (p.start.unwrap(), 0.5 * (p.start.unwrap() + p.max.unwrap()));
    let u = md.inputs(VarType::Real).next();
    let u0 = u.map_or(0.0, |u| u.start.unwrap_or(0.0));
    let u1 = u.map_or(0.0, |u| {
        (u0 + 0.25).clamp(u.min.unwrap_or(f64::MIN), u.max.unwrap_or(f64::MAX))
    });
    if u.is_some() {
        assert_ne!(u1, u0);
    }
    let mut inst = Inst::new(fmu, "reset");
    assert_eq!(inst.setup(None), OK);
    assert_eq!(inst.enter_init(), OK);
    assert_eq!(
        inst.set_real(&[p.vr], &[changed]),
        OK,
        "{}",
        inst.log.text()
    );
    assert_eq!(inst.exit_init(), OK, "{}", inst.log.text());
    assert_eq!(inst.get_real(&[p.vr]), (OK, vec![changed]));
    if let Some(u) = u {
        assert_eq!(inst.set_real(&[u.vr], &[u1]), OK);
    }
    for _ in 0..5 {
        inst.step_ok(h);
    }
    assert_eq!(inst.reset(), OK, "{}", inst.log.text());
    assert_eq!(inst.machine_state().as_deref(), Some("Instantiated"));
    let st = inst.get_real(&[p.vr]).0;
    expect_refused(
        &inst,
        st,
        ERROR,
        &["illegal call sequence: fmi2GetReal in state Instantiated"],
    );
    inst.log.clear();
    assert_eq!(inst.setup(None), OK);
    assert_eq!(inst.enter_init(), OK);
    let (vrs, values) = match u {
        Some(u) => (vec![p.vr, u.vr], vec![start, u0]),
        None => (vec![p.vr], vec![start]),
    };
    assert_eq!(
        inst.get_real(&vrs),
        (OK, values),
        "{id}: {} and {}",
        p.name,
        u.map_or("(no input)", |u| &u.name[..])
    );
    assert_eq!(inst.exit_init(), OK, "{}", inst.log.text());
    let st = inst.do_step(5.0 * h, h);
    let want = format!(
        "fmi2DoStep: currentCommunicationPoint = {} does not match the FMU's time {}",
        5.0 * h,
        md.start_time
    );
    expect_refused(&inst, st, ERROR, &[&want]);
    inst.log.clear();
    inst.step_ok(h);
    let mut fresh = Inst::new(fmu, "fresh");
    fresh.init();
    fresh.step_ok(h);
    assert_eq!(
        inst.outputs_bits(),
        fresh.outputs_bits(),
        "{id}: the first step after fmi2Reset differs from a fresh instance's"
    );
    assert!(inst.log.records().is_empty(), "{}", inst.log.text());
}

per_fmu!(reset_restores_start_values);

/// The shared library exports exactly the 34 FMI 2.0 Co-Simulation functions among its fmi2*
/// symbols, each defined in it (`nm -D --defined-only`, as a linker or fmuCheck sees them).
/// (tests/test_fmi_layer.py checks that these are what FMPy binds.)
fn exports_exactly_the_fmi2_functions(id: &str) {
    let so = &fmu(id).so;
    let out = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(so)
        .output()
        .unwrap_or_else(|e| panic!("nm (binutils) could not be run: {e}"));
    assert!(
        out.status.success(),
        "nm -D {}: {}",
        so.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    let mut exported: Vec<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| match l.split_whitespace().collect::<Vec<_>>()[..] {
            [_, kind, name] if "TtWi".contains(kind) && name.starts_with("fmi2") => {
                Some(name.to_string())
            }
            _ => None,
        })
        .collect();
    exported.sort();
    let mut want: Vec<String> = FUNCTIONS.iter().map(|s| s.to_string()).collect();
    want.sort();
    assert_eq!(exported, want, "{}", so.display());
}

per_fmu!(exports_exactly_the_fmi2_functions);
