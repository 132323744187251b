//! Reaching the states of the state machine from outside.

use crate::*;

/// The states of FMI 2.0 Co-Simulation (section 4.2.4) that a synchronous FMU can be brought to
/// from outside. (StepInProgress, StepFailed and StepCanceled need an asynchronous fmi2DoStep
/// that returns fmi2Pending or fmi2Discard, which these FMUs never do.)
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reach {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
    Fatal,
}

impl Reach {
    pub const ALL: [Reach; 6] = [
        Reach::Instantiated,
        Reach::InitializationMode,
        Reach::StepComplete,
        Reach::Terminated,
        Reach::Error,
        Reach::Fatal,
    ];
    /// The name the FMUs use in their messages (and in a serialized FMU state).
    pub fn name(self) -> &'static str {
        match self {
            Reach::Instantiated => "Instantiated",
            Reach::InitializationMode => "InitializationMode",
            Reach::StepComplete => "StepComplete",
            Reach::Terminated => "Terminated",
            Reach::Error => "Error",
            Reach::Fatal => "Fatal",
        }
    }
}

/// Drives a fresh instance into the Error state with a genuine model failure where the model can
/// fail (vehicle: every input 1e308 overflows the state to NaN; occupant: inputs of 1e10 make
/// the accelerations non-finite). The abs controller cannot fail in fmi2DoStep, so for it the
/// Error state is restored from an FMU state recorded in Error (see [`forge_state`]).
pub fn make_error(inst: &mut Inst) {
    let md = inst.md();
    let vrs: Vec<Vr> = md.inputs(VarType::Real).map(|v| v.vr).collect();
    match inst.fmu.id {
        "vehicle" | "occupant" => {
            let big = if inst.fmu.id == "vehicle" {
                1e308
            } else {
                1e10
            };
            assert_eq!(inst.set_real(&vrs, &vec![big; vrs.len()]), OK);
            let t = inst.t;
            let st = inst.do_step(t, md.step_size);
            assert_eq!(st, ERROR, "{}: the failing step returned {st}", inst.fmu.id);
            assert!(
                inst.log.find(&["fmi2DoStep from t =", "failed"]).is_some(),
                "{}",
                inst.log.text()
            );
        }
        _ => {
            let bytes = inst.snapshot().expect("snapshot");
            let forged = forge_state(&bytes, "Error");
            let (st, mut s) = inst.deserialize(&forged);
            assert_eq!(st, OK, "forged Error state refused: {}", inst.log.text());
            assert_eq!(inst.set_state(s), OK, "{}", inst.log.text());
            assert_eq!(inst.free_state(&mut s), OK);
        }
    }
    assert_eq!(inst.machine_state().as_deref(), Some("Error"));
    inst.log.clear();
}

/// A fresh instance brought to `state` (StepComplete, Terminated: after one step from the start
/// time, so the FMU's time is one step size). For Fatal the model panics in fmi2DoStep through the
/// `FMI2CS_TEST_PANIC` hook. The log is cleared.
pub fn reach(fmu: &'static Fmu, name: &str, state: Reach) -> Inst {
    let mut inst = if state == Reach::Fatal {
        Inst::with_panic(fmu, name, "fmi2DoStep")
    } else {
        Inst::new(fmu, name)
    };
    let h = fmu.md.step_size;
    match state {
        Reach::Instantiated => {}
        Reach::InitializationMode => {
            assert_eq!(inst.setup(None), OK);
            assert_eq!(inst.enter_init(), OK);
        }
        Reach::StepComplete | Reach::Terminated | Reach::Error => {
            inst.init();
            inst.step_ok(h);
            if state == Reach::Terminated {
                assert_eq!(inst.terminate(), OK);
            }
            if state == Reach::Error {
                make_error(&mut inst);
            }
        }
        Reach::Fatal => {
            inst.init();
            let st = inst.do_step(inst.t, h);
            assert_eq!(st, FATAL, "{}", inst.log.text());
            assert!(inst
                .log
                .find(&[
                    "fmi2DoStep: internal error (panic: test hook: panic on purpose in fmi2DoStep)"
                ])
                .is_some());
        }
    }
    if state != Reach::Fatal {
        assert_eq!(inst.machine_state().as_deref(), Some(state.name()));
    }
    inst.log.clear();
    inst
}
