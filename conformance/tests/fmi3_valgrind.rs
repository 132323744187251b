//! FMI 3.0, part 7: memory errors. An FMI 3.0 harness run (every tested FMU: instantiation and
//! its refusals, initialization, steps with the test signal, gets and sets, FMU states get, set,
//! serialize, deserialize and free, hostile calls — NULL arrays and output pointers, unknown value
//! references, NaN, wrong `nValues`, foreign, FMI 2.0 and freed instances, bad buffers — a panic
//! becoming fmi3Fatal, terminate, reset, double free) runs in this test binary under valgrind
//! memcheck, which must find no invalid read or write, no use of uninitialised memory, no invalid
//! free and no definite leak, as `tools/valgrind_study.sh` requires of the FMI 2.0 study.
//!
//! The harness is the `#[ignore]`d test `harness`; the test `fmi3_harness_is_clean_under_valgrind`
//! runs this binary again under valgrind with `--ignored --exact harness`. Without valgrind on
//! the PATH the test says so and passes (`./build.sh test` installs it for the study's valgrind
//! test).

use conformance::*;
use std::process::Command;
use std::ptr::{null, null_mut};

/// What the harness does to one FMU.
fn exercise(fmu: &'static Fmu3) {
    let h = fmu.md.step_size;
    let f = &fmu.f;
    // Refused instantiations.
    let mut a = InstantiateArgs3::new(fmu, "bad");
    a.token = Some("{wrong}".into());
    assert!(Inst3::try_new(fmu, &a).is_err());
    a = InstantiateArgs3::new(fmu, "bad");
    a.event_mode_used = true;
    assert!(Inst3::try_new(fmu, &a).is_err());
    // A run with FMU states.
    let mut inst = Inst3::new(fmu, "run");
    inst.init();
    inst.run(0, 30);
    let (st, mut s) = inst.get_state();
    assert_eq!(st, OK);
    let (st, bytes) = inst.serialize(s);
    assert_eq!(st, OK);
    let t = inst.t;
    let first = inst.run(30, 40);
    assert_eq!(inst.set_state(s), OK);
    inst.t = t;
    assert_eq!(inst.run(30, 40), first);
    let (st, mut s2) = inst.deserialize(&bytes);
    assert_eq!(st, OK);
    let (st, _) = inst.deserialize(&bytes[..bytes.len() / 2]);
    assert_eq!(st, ERROR);
    let mut flipped = bytes.clone();
    flipped[bytes.len() / 3] ^= 4;
    assert_eq!(inst.deserialize(&flipped).0, ERROR);
    assert_eq!(inst.free_state(&mut s2), OK);
    assert_eq!(inst.free_state(&mut s), OK);
    assert_eq!(inst.free_state(&mut s), OK, "a NULL state is ignored");
    // Hostile calls.
    let c = inst.c;
    let y = fmu.md.outputs().next().unwrap();
    unsafe {
        assert_eq!(
            (f.get_float64)(c, null(), 2, [0.0; 2].as_mut_ptr(), 2),
            ERROR
        );
        assert_eq!((f.get_float64)(c, &y.vr, 1, null_mut(), 1), ERROR);
        assert_eq!(
            (f.get_float64)(c, &y.vr, 1, [0.0; 2].as_mut_ptr(), 2),
            ERROR
        );
        let mut b = 0u8;
        assert_eq!(
            (f.do_step)(c, inst.t, h, 1, &mut b, null_mut(), &mut b, &mut 0.0),
            ERROR
        );
    }
    assert_eq!(inst.get_real(&[u32::MAX]).0, ERROR);
    if let Some(u) = fmu.md.inputs(VarType::Real).next() {
        assert_eq!(inst.set_real(&[u.vr], &[f64::NAN]), ERROR);
    }
    for func in instance_functions3().filter(|f| *f != "fmi3FreeInstance") {
        unsafe { call_harmless3(f, c, func, inst.t, h, null_mut()) };
        assert_eq!(
            unsafe { call_harmless3(f, null_mut(), func, 0.0, h, null_mut()) },
            Some(ERROR)
        );
    }
    let mut two = Inst::new(conformance::fmu(fmu.id), "two");
    assert_eq!(
        unsafe { call_harmless3(f, two.c, "fmi3Terminate", 0.0, h, null_mut()) },
        Some(ERROR)
    );
    unsafe { (f.free_instance)(two.c) };
    two.free();
    // (The calls by name went through fmi3Terminate and fmi3Reset: start over.)
    assert_eq!(inst.reset(), OK);
    inst.init();
    inst.step_ok(h);
    assert_eq!(inst.terminate(), OK);
    assert_eq!(inst.reset(), OK);
    inst.init();
    inst.step_ok(h);
    // A freed instance, freed again.
    let c = inst.c;
    inst.free();
    exclusive(|| unsafe {
        assert_eq!((f.terminate)(c), ERROR);
        (f.free_instance)(c);
    });
    // A panic.
    let mut p = Inst3::with_panic(fmu, "panic", "fmi3DoStep");
    p.init();
    assert_eq!(p.step3(p.t, h).0, FATAL);
    assert_eq!(p.terminate(), FATAL);
    p.free();
}

#[test]
#[ignore = "run under valgrind by fmi3_harness_is_clean_under_valgrind"]
fn harness() {
    for id in fmi3_ids() {
        exercise(fmu3(id));
    }
    eprintln!("fmi3 harness: done");
}

#[test]
fn fmi3_harness_is_clean_under_valgrind() {
    let Some(valgrind) = std::env::var_os("PATH").and_then(|p| {
        std::env::split_paths(&p)
            .map(|d| d.join("valgrind"))
            .find(|v| v.is_file())
    }) else {
        eprintln!("valgrind not found on the PATH: the FMI 3.0 valgrind check did not run");
        return;
    };
    // The libraries and descriptions are loaded by the child; resolve the skips here so that
    // the child's choice is the same.
    let ids = fmi3_ids();
    assert!(!ids.is_empty());
    let dir = std::env::temp_dir().join(format!("conformance-valgrind-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let t0 = std::time::Instant::now();
    let out = Command::new(valgrind)
        .args([
            "--tool=memcheck",
            "--error-exitcode=99",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite",
            "--show-leak-kinds=definite",
            "--num-callers=30",
        ])
        .arg(format!("--log-file={}", dir.join("valgrind.log").display()))
        .arg(std::env::current_exe().unwrap())
        .args([
            "--ignored",
            "--exact",
            "harness",
            "--test-threads=1",
            "--nocapture",
        ])
        .output()
        .expect("valgrind");
    let log = std::fs::read_to_string(dir.join("valgrind.log")).unwrap_or_default();
    let _ = std::fs::remove_dir_all(&dir);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let summary: Vec<&str> = log
        .lines()
        .filter(|l| {
            l.contains("ERROR SUMMARY") || l.contains("definitely lost") || l.contains("Invalid")
        })
        .collect();
    eprintln!(
        "valgrind: the FMI 3.0 harness ({}) in {:.1} s: exit {:?}; {}",
        ids.join(", "),
        t0.elapsed().as_secs_f64(),
        out.status.code(),
        summary.join("; ")
    );
    assert!(
        out.status.success(),
        "valgrind found errors or the harness failed (exit {:?}):\n{}\n{}",
        out.status.code(),
        &log[log.len().saturating_sub(20000)..],
        stderr
    );
    assert!(stderr.contains("fmi3 harness: done"), "{stderr}");
    assert!(log.contains("ERROR SUMMARY: 0 errors"), "{log}");
    assert!(
        log.contains("definitely lost: 0 bytes in 0 blocks")
            || log.contains("no leaks are possible"),
        "{log}"
    );
}
