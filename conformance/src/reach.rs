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
    /// The name the FMUs use for the state in FMI 3.0 (an instance whose model failed is in
    /// Terminated, as FMI 3.0 says of an `fmi3Error`; the layer names it apart).
    pub fn name3(self) -> &'static str {
        match self {
            Reach::StepComplete => "StepMode",
            Reach::Error => "Terminated (after an error)",
            other => other.name(),
        }
    }
}

/// Drives a fresh instance into the Error state with a genuine model failure where the model can
/// fail (vehicle: every input 1e308 overflows the state to NaN; occupant: inputs of 1e10 make
/// the accelerations non-finite). The abs controller cannot fail in its DoStep, so for it the
/// Error state is restored from an FMU state recorded in Error (see [`forge_state`]).
pub fn make_error<I: Importer>(inst: &mut I) {
    let md = inst.md();
    let id = inst.id();
    let vrs: Vec<Vr> = md.inputs(VarType::Real).map(|v| v.vr).collect();
    match id {
        "vehicle" | "occupant" => {
            let big = if id == "vehicle" { 1e308 } else { 1e10 };
            assert_eq!(inst.set_real(&vrs, &vec![big; vrs.len()]), OK);
            let t = inst.t();
            let st = inst.do_step(t, md.step_size);
            assert_eq!(st, ERROR, "{id}: the failing step returned {st}");
            let from = format!("{} from t =", <I::Fmu as Edition>::DO_STEP);
            assert!(
                inst.sink().find(&[&from, "failed"]).is_some(),
                "{}",
                inst.sink().text()
            );
        }
        _ => {
            let bytes = inst.snapshot().expect("snapshot");
            let forged = forge_state(&bytes, "Error");
            let (st, mut s) = inst.deserialize(&forged);
            assert_eq!(st, OK, "forged Error state refused: {}", inst.sink().text());
            assert_eq!(inst.set_state(s), OK, "{}", inst.sink().text());
            assert_eq!(inst.free_state(&mut s), OK);
        }
    }
    assert_eq!(
        inst.machine_state().as_deref(),
        Some(I::Fmu::state_name(Reach::Error))
    );
    inst.sink().clear();
}

/// A fresh instance of either edition brought to `state` (StepComplete, Terminated: after one
/// step from the start time, so the FMU's time is one step size). For Fatal the model panics in
/// DoStep through the `FMI2CS_TEST_PANIC` hook. The log is cleared.
pub fn reach<F: Edition>(fmu: &'static F, name: &str, state: Reach) -> F::Inst {
    let mut inst = fmu.instance(name, (state == Reach::Fatal).then_some(F::DO_STEP));
    let h = inst.md().step_size;
    match state {
        Reach::Instantiated => {}
        Reach::InitializationMode => assert_eq!(inst.begin_init(), OK),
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
            let t = inst.t();
            let st = inst.do_step(t, h);
            assert_eq!(st, FATAL, "{}", inst.sink().text());
            let want = format!(
                "{0}: internal error (panic: test hook: panic on purpose in {0})",
                F::DO_STEP
            );
            assert!(
                inst.sink().find(&[&want]).is_some(),
                "{}",
                inst.sink().text()
            );
        }
    }
    if state != Reach::Fatal {
        assert_eq!(inst.machine_state().as_deref(), Some(F::state_name(state)));
    }
    inst.sink().clear();
    inst
}
