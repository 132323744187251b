//! The state machine on a small test model, in safe Rust (no C ABI): every call in every
//! state against the FMI 2.0 state table, refusals that change nothing, range and NaN
//! checks, FMU states and their serialization, reset, and a model error.

use super::serialized::FORMAT;
use super::*;
use crate::vars::VarType;
use crate::{ModelInfo, ValueRef, Variable, Variables};

#[test]
fn panic_hook_scoped_to_an_instance_name() {
    assert_eq!(panic_hook(None, "a"), None);
    assert_eq!(
        panic_hook(Some("fmi2DoStep"), "a").as_deref(),
        Some("fmi2DoStep")
    );
    assert_eq!(
        panic_hook(Some("fmi2DoStep@a"), "a").as_deref(),
        Some("fmi2DoStep")
    );
    assert_eq!(panic_hook(Some("fmi2DoStep@a"), "vehicle"), None);
    assert_eq!(panic_hook(Some("fmi2DoStep@"), "a"), None);
}
use std::cell::RefCell;
use std::ffi::CStr;
use std::os::raw::c_char;

/// The table in a module of its own, since the tests need neither the macro's `ALL` nor
/// `def` nor the variant of the constant (they look variables up by name).
/// The test model's parameters.
#[derive(crate::Variables)]
#[fmi(parameter, default)]
struct Params {
    /// Integrator gain
    #[fmi(start = 2.0, unit = "1/s", min = 0.0, max = 10.0)]
    gain: f64,
    /// Cross-checked with gain: gain * count <= 50
    #[fmi(start = 1, min = 1, max = 10)]
    count: i32,
}

/// The test model's input.
#[derive(crate::Variables)]
#[fmi(input, default)]
struct Inputs {
    /// Input, ramped across a step by its derivative
    #[fmi(start = 0.0, unit = "m", min = -100.0, max = 100.0)]
    u: f64,
}

/// The test model's outputs.
#[derive(crate::Variables)]
#[fmi(output)]
struct Outputs {
    /// gain * u at the start, then y' = gain * u
    #[fmi(unit = "m")]
    y: f64,
    /// y > 100 m
    big: bool,
}

/// A constant.
#[derive(crate::Variables)]
#[fmi(parameter, default)]
struct Constants {
    /// A constant
    #[fmi(causality = "local", variability = "constant", start = 3.0, unit = "m")]
    offset: f64,
}

/// The test model's variables in value-reference order.
#[derive(crate::Variables)]
#[fmi(group)]
struct Vars {
    params: Params,
    inputs: Inputs,
    outputs: Outputs,
    constants: Constants,
}

/// `y(t0) = gain * u(t0)`, then `y' = gain * u`; a step that would take |y| above 1000 m
/// fails (and changes nothing).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub(crate) struct TestModel {
    gain: f64,
    y: f64,
}

impl Model for TestModel {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "fmi2cs_state_machine_test",
        model_name: "fmi2cs_state_machine_test",
        description: "The model of fmi2cs's state-machine tests",
        author: "fmi2cs",
        version: "1",
        default_start: 0.0,
        default_stop: 10.0,
        default_step: 0.1,
        can_interpolate_inputs: true,
        fixed_internal_step: None,
    };
    fn variables() -> &'static [Variable] {
        Vars::table()
    }
    fn initialize(io: &Io, _t0: f64) -> Result<Self, String> {
        let Params { gain, count } = Params::read(io, Vars::PARAMS);
        if gain * count as f64 > 50.0 {
            return Err(format!(
                "gain * count = {} must be at most 50",
                gain * count as f64
            ));
        }
        Ok(TestModel {
            gain,
            y: gain * Inputs::read(io, Vars::INPUTS).u,
        })
    }
    fn step(&mut self, io: &Io, _t: f64, h: f64) -> Result<(), String> {
        let (u, du) = (
            Inputs::read(io, Vars::INPUTS).u,
            Inputs::read_derivatives(io, Vars::INPUTS).u,
        );
        let y = self.y + self.gain * (u + 0.5 * du * h) * h;
        if y.abs() > 1000.0 {
            return Err(format!("y = {y} m would leave [-1000, 1000] m"));
        }
        self.y = y;
        Ok(())
    }
    fn outputs(&self, io: &mut Io) {
        let big = self.y > 100.0;
        Outputs { y: self.y, big }.write(io, Vars::OUTPUTS);
    }
    fn check_restored(&self) -> Result<(), String> {
        if (0.0..=10.0).contains(&self.gain) {
            Ok(())
        } else {
            Err(format!("restored gain = {} is outside [0, 10]", self.gain))
        }
    }
}

type Inst = Instance<TestModel>;

// ---- a logger that keeps the messages -----------------------------------------------------

thread_local! {
    /// What this thread's test instances logged (each test runs on its own thread).
    static LOG: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
}

type PlainLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    *const c_char,
    fmi2Status,
    *const c_char,
    *const c_char,
);

/// Keeps the message, `%%` turned back into `%`. Never panics.
unsafe extern "C" fn capture(
    _env: fmi2ComponentEnvironment,
    _instance: *const c_char,
    _status: fmi2Status,
    _category: *const c_char,
    message: *const c_char,
) {
    let text = CStr::from_ptr(message).to_string_lossy().replace("%%", "%");
    let _ = LOG.try_with(|l| l.try_borrow_mut().map(|mut l| l.push(text)));
}

fn logger() -> fmi2CallbackLogger {
    // SAFETY: the logger type is C-variadic, which stable Rust cannot define. `Instance::log`
    // passes no variadic arguments, and on x86_64 System V (the platform the FMUs are built
    // for) a non-variadic function may then be called through a variadic pointer: the caller
    // only also sets %al, which the callee ignores (as in the conformance crate's logger).
    unsafe { std::mem::transmute::<Option<PlainLogger>, fmi2CallbackLogger>(Some(capture)) }
}

/// The messages logged since the last call.
fn take_log() -> Vec<String> {
    LOG.with(|l| std::mem::take(&mut *l.borrow_mut()))
}

// ---- helpers --------------------------------------------------------------------------------

fn new() -> Inst {
    Instance::new("test", logger(), std::ptr::null_mut(), false)
}

fn vr(name: &str) -> ValueRef {
    TestModel::variables()
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}")) as ValueRef
}

fn set_real(inst: &mut Inst, name: &str, value: f64) -> CallResult {
    inst.set("fmi2SetReal", VarType::Real, &[vr(name)], &[value])
}

fn set_count(inst: &mut Inst, value: f64) -> CallResult {
    inst.set("fmi2SetInteger", VarType::Integer, &[vr("count")], &[value])
}

fn get(inst: &mut Inst, call: &str, ty: VarType, name: &str) -> CallResult<f64> {
    let mut out = f64::NAN;
    inst.get(call, ty, &[vr(name)], |_, v| out = v)?;
    Ok(out)
}

fn get_real(inst: &mut Inst, name: &str) -> CallResult<f64> {
    get(inst, "fmi2GetReal", VarType::Real, name)
}

fn initialized() -> Inst {
    let mut inst = new();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

/// A new instance brought into `state` by the calls a master would make (StepFailed, which
/// this layer's synchronous fmi2DoStep never returns, through an FMU state taken in it), with
/// the log emptied.
fn in_state(state: State) -> Inst {
    let mut inst = new();
    match state {
        State::Instantiated => {}
        State::InitializationMode => inst.enter_initialization_mode().unwrap(),
        State::StepComplete => inst = initialized(),
        State::StepFailed => {
            inst = initialized();
            let mut snap = inst.get_fmu_state().unwrap();
            snap.state = State::StepFailed;
            inst.set_fmu_state(&snap).unwrap();
        }
        State::Terminated => {
            inst = initialized();
            inst.terminate().unwrap();
        }
        State::Error => {
            inst = initialized();
            set_real(&mut inst, "u", 100.0).unwrap();
            assert!(inst.do_step(0.0, 10.0).is_err());
        }
        State::Fatal => {
            inst.fatal("test: fatal on purpose");
        }
    }
    assert_eq!(inst.state(), state);
    take_log();
    inst
}

/// Everything an FMU state captures, as text: equal fingerprints, equal instances.
fn fingerprint(inst: &Inst) -> String {
    serde_json::to_string(&inst.snap).expect("serializable")
}

/// Runs `call` and checks that it was refused with `message` and changed nothing.
fn assert_refused(inst: &mut Inst, call: impl FnOnce(&mut Inst) -> CallResult, message: &str) {
    let (state, before) = (inst.state(), fingerprint(inst));
    take_log();
    assert_eq!(
        call(inst),
        Err(fmi2Status::fmi2Error),
        "expected: {message}"
    );
    assert_eq!(
        inst.state(),
        state,
        "a refusal changed the state ({message})"
    );
    assert_eq!(
        fingerprint(inst),
        before,
        "a refusal changed values ({message})"
    );
    assert_eq!(take_log(), [message]);
}

/// Steps of `h` from the instance's time; the output `y` after each.
fn run(inst: &mut Inst, steps: usize, h: f64) -> Vec<f64> {
    (0..steps)
        .map(|_| {
            let t = inst.time();
            inst.do_step(t, h).unwrap();
            get_real(inst, "y").unwrap()
        })
        .collect()
}

/// An initialized instance with a ramping input, 10 steps in.
fn running() -> Inst {
    let mut inst = new();
    start_ramp(&mut inst);
    inst
}

/// From Instantiated: gain 3, u = 1 ramping at 0.5/s, initialized, 10 steps of 0.1.
fn start_ramp(inst: &mut Inst) {
    set_real(inst, "gain", 3.0).unwrap();
    inst.enter_initialization_mode().unwrap();
    set_real(inst, "u", 1.0).unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.set_input_derivatives(&[vr("u")], &[1], &[0.5])
        .unwrap();
    run(inst, 10, 0.1);
}

#[test]
fn the_test_model_has_a_valid_table() {
    crate::xml::check_table(TestModel::variables()).unwrap();
}

// ---- the state table --------------------------------------------------------------------

const STATES: [State; 7] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepFailed,
    State::Terminated,
    State::Error,
    State::Fatal,
];

fn letter(s: State) -> char {
    match s {
        State::Instantiated => 'I',
        State::InitializationMode => 'N',
        State::StepComplete => 'C',
        State::StepFailed => 'F',
        State::Terminated => 'T',
        State::Error => 'E',
        State::Fatal => 'X',
    }
}

/// The FMI 2.0 Co-Simulation state table (section 4.2.4), written down from the standard for
/// the states this layer has: I instantiated, N initialization mode, C step complete,
/// F step failed, T terminated, E error (X fatal: no call but fmi2FreeInstance). StepInProgress
/// and StepCanceled are never entered (the FMU runs synchronously), so fmi2CancelStep is
/// allowed nowhere.
const STATE_TABLE: &[(&str, &str)] = &[
    ("fmi2SetDebugLogging", "INCFTE"),
    ("fmi2SetupExperiment", "I"),
    ("fmi2EnterInitializationMode", "I"),
    ("fmi2ExitInitializationMode", "N"),
    ("fmi2Terminate", "CF"),
    ("fmi2Reset", "INCFTE"),
    ("fmi2GetReal", "NCFTE"),
    ("fmi2GetInteger", "NCFTE"),
    ("fmi2GetBoolean", "NCFTE"),
    ("fmi2GetString", "NCFTE"),
    ("fmi2SetReal", "INC"),
    ("fmi2SetString", "INC"),
    ("fmi2GetFMUstate", "INCFTE"),
    ("fmi2SetFMUstate", "INCFTE"),
    ("fmi2FreeFMUstate", "INCFTE"),
    ("fmi2SerializedFMUstateSize", "INCFTE"),
    ("fmi2SerializeFMUstate", "INCFTE"),
    ("fmi2DeSerializeFMUstate", "INCFTE"),
    ("fmi2GetDirectionalDerivative", "NCFTE"),
    ("fmi2SetRealInputDerivatives", "INC"),
    ("fmi2GetRealOutputDerivatives", "CFTE"),
    ("fmi2DoStep", "C"),
    ("fmi2CancelStep", ""),
    ("fmi2GetStatus", "CFT"),
    ("fmi2GetRealStatus", "CFT"),
    ("fmi2GetIntegerStatus", "CFT"),
    ("fmi2GetBooleanStatus", "CFT"),
    ("fmi2GetStringStatus", "CFT"),
];

/// Makes `call` with arguments that are valid wherever the call is allowed. Calls that
/// `Instance` has no method for (the C layer checks their state and does the rest) are checked
/// with the set of states the C layer gives them.
fn perform(inst: &mut Inst, call: &str) -> CallResult {
    match call {
        "fmi2SetDebugLogging" => inst.set_debug_logging(true, &["logStatusError"]),
        "fmi2SetupExperiment" => inst.setup_experiment(Some(1e-6), 0.0, Some(10.0)),
        "fmi2EnterInitializationMode" => inst.enter_initialization_mode(),
        "fmi2ExitInitializationMode" => inst.exit_initialization_mode(),
        "fmi2Terminate" => inst.terminate(),
        "fmi2Reset" => inst.reset(),
        "fmi2GetReal" => get(inst, call, VarType::Real, "y").map(drop),
        "fmi2GetInteger" => get(inst, call, VarType::Integer, "count").map(drop),
        "fmi2GetBoolean" => get(inst, call, VarType::Boolean, "big").map(drop),
        "fmi2SetReal" => set_real(inst, "u", 1.0),
        "fmi2GetFMUstate" => inst.get_fmu_state().map(drop),
        "fmi2SetFMUstate" => {
            let snap = in_state(State::StepComplete).get_fmu_state().unwrap();
            inst.set_fmu_state(&snap)
        }
        "fmi2SetRealInputDerivatives" => inst.set_input_derivatives(&[vr("u")], &[1], &[0.5]),
        "fmi2DoStep" => {
            let t = inst.time();
            inst.do_step(t, 0.1)
        }
        "fmi2GetString" => inst.check_state(call, allowed::GET),
        "fmi2SetString" => inst.check_state(call, allowed::SET),
        "fmi2FreeFMUstate" => inst.check_state(call, allowed::FREE_FMU_STATE),
        "fmi2SerializedFMUstateSize" | "fmi2SerializeFMUstate" | "fmi2DeSerializeFMUstate" => {
            inst.check_state(call, allowed::SERIALIZE)
        }
        "fmi2GetDirectionalDerivative" => inst.check_state(call, allowed::DIRECTIONAL),
        "fmi2GetRealOutputDerivatives" => inst.check_state(call, allowed::GET_OUTPUT_DERIVATIVES),
        "fmi2CancelStep" => inst.check_state(call, allowed::CANCEL_STEP),
        "fmi2GetStatus"
        | "fmi2GetRealStatus"
        | "fmi2GetIntegerStatus"
        | "fmi2GetBooleanStatus"
        | "fmi2GetStringStatus" => inst.check_state(call, allowed::GET_STATUS),
        other => panic!("no test call for {other}"),
    }
}

/// The state after an accepted `call` made in `state`.
fn state_after(call: &str, state: State) -> State {
    match call {
        "fmi2EnterInitializationMode" => State::InitializationMode,
        "fmi2ExitInitializationMode" | "fmi2SetFMUstate" => State::StepComplete,
        "fmi2Terminate" => State::Terminated,
        "fmi2Reset" => State::Instantiated,
        _ => state,
    }
}

#[test]
fn every_call_in_every_state_follows_the_state_table() {
    for &(call, allowed_in) in STATE_TABLE {
        for state in STATES {
            let mut inst = in_state(state);
            if allowed_in.contains(letter(state)) {
                let r = perform(&mut inst, call);
                assert_eq!(r, Ok(()), "{call} in {}: {:?}", state.name(), take_log());
                assert_eq!(inst.state(), state_after(call, state), "{call}");
            } else {
                let message = format!("illegal call sequence: {call} in state {}", state.name());
                assert_refused(&mut inst, |i| perform(i, call), &message);
            }
        }
    }
}

#[test]
fn a_run_goes_through_the_states_in_order() {
    let mut inst = new();
    assert_eq!(inst.state(), State::Instantiated);
    inst.setup_experiment(None, 0.0, Some(1.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    assert_eq!(inst.state(), State::InitializationMode);
    inst.exit_initialization_mode().unwrap();
    assert_eq!(inst.state(), State::StepComplete);
    run(&mut inst, 10, 0.1);
    assert_eq!(inst.state(), State::StepComplete);
    assert!((inst.time() - 1.0).abs() < 1e-12, "{}", inst.time());
    inst.terminate().unwrap();
    assert_eq!(inst.state(), State::Terminated);
    inst.reset().unwrap();
    assert_eq!(inst.state(), State::Instantiated);
    assert!(take_log().is_empty());
}

// ---- ranges, NaN and what may be set when ---------------------------------------------------

#[test]
fn parameters_are_range_checked_at_exit_initialization() {
    let mut inst = new();
    // Accepted when set: parameters are checked together when the model is built.
    set_real(&mut inst, "gain", 11.0).unwrap();
    inst.enter_initialization_mode().unwrap();
    let e = "gain = 11 is outside its allowed range [0, 10] 1/s";
    assert_refused(
        &mut inst,
        |i| i.exit_initialization_mode(),
        &format!("fmi2ExitInitializationMode: {e}"),
    );
    // Reading an output in initialization mode builds the model, so it is refused the same
    // way; reading the parameter is not.
    assert_refused(
        &mut inst,
        |i| get_real(i, "y").map(drop),
        &format!("fmi2GetReal: {e}"),
    );
    assert_eq!(get_real(&mut inst, "gain"), Ok(11.0));
    // The bounds are inclusive.
    set_real(&mut inst, "gain", 10.0).unwrap();
    set_count(&mut inst, 0.0).unwrap();
    assert_refused(
        &mut inst,
        |i| i.exit_initialization_mode(),
        "fmi2ExitInitializationMode: count = 0 is outside its allowed range [1, 10]",
    );
    set_count(&mut inst, 5.0).unwrap();
    inst.exit_initialization_mode().unwrap();
    assert_eq!(inst.state(), State::StepComplete);
}

#[test]
fn a_failed_cross_check_keeps_initialization_mode() {
    let mut inst = new();
    set_real(&mut inst, "gain", 10.0).unwrap();
    set_count(&mut inst, 6.0).unwrap();
    inst.enter_initialization_mode().unwrap();
    assert_refused(
        &mut inst,
        |i| i.exit_initialization_mode(),
        "fmi2ExitInitializationMode: gain * count = 60 must be at most 50",
    );
    set_count(&mut inst, 5.0).unwrap();
    inst.exit_initialization_mode().unwrap();
}

#[test]
fn outputs_in_initialization_mode_follow_what_was_set() {
    let mut inst = in_state(State::InitializationMode);
    set_real(&mut inst, "u", 5.0).unwrap();
    assert_eq!(get_real(&mut inst, "y"), Ok(10.0));
    set_real(&mut inst, "u", -2.5).unwrap();
    assert_eq!(get_real(&mut inst, "y"), Ok(-5.0));
    inst.exit_initialization_mode().unwrap();
    assert_eq!(get_real(&mut inst, "y"), Ok(-5.0));
}

#[test]
fn inputs_are_range_checked_on_every_set() {
    for state in [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
    ] {
        let mut inst = in_state(state);
        assert_refused(
            &mut inst,
            |i| set_real(i, "u", 100.5),
            "fmi2SetReal: u = 100.5 is outside its allowed range [-100, 100] m",
        );
        assert_refused(
            &mut inst,
            |i| set_real(i, "u", -250.0),
            "fmi2SetReal: u = -250 is outside its allowed range [-100, 100] m",
        );
        set_real(&mut inst, "u", -100.0).unwrap();
        set_real(&mut inst, "u", 100.0).unwrap();
    }
    // All values of a call are checked before any is written.
    let mut inst = new();
    assert_refused(
        &mut inst,
        |i| {
            i.set(
                "fmi2SetReal",
                VarType::Real,
                &[vr("gain"), vr("u")],
                &[3.0, 200.0],
            )
        },
        "fmi2SetReal: u = 200 is outside its allowed range [-100, 100] m",
    );
    inst.enter_initialization_mode().unwrap();
    assert_eq!(get_real(&mut inst, "gain"), Ok(2.0));
}

#[test]
fn nan_and_infinity_are_refused() {
    for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut inst = new();
        for name in ["gain", "u"] {
            assert_refused(
                &mut inst,
                |i| set_real(i, name, value),
                &format!("fmi2SetReal: {name} = {value} is not a finite number"),
            );
        }
        assert_refused(
            &mut inst,
            |i| i.setup_experiment(None, value, None),
            &format!("fmi2SetupExperiment: startTime = {value} is not finite"),
        );
        assert_refused(
            &mut inst,
            |i| i.setup_experiment(Some(value), 0.0, None),
            &format!("fmi2SetupExperiment: tolerance = {value} must be > 0"),
        );
        if !value.is_nan() {
            continue;
        }
        assert_refused(
            &mut inst,
            |i| i.setup_experiment(None, 0.0, Some(value)),
            "fmi2SetupExperiment: stopTime = NaN must be finite and >= startTime = 0",
        );
        assert_refused(
            &mut inst,
            |i| i.set_input_derivatives(&[vr("u")], &[1], &[value]),
            "fmi2SetRealInputDerivatives: derivative of u = NaN is not finite",
        );
        let mut inst = initialized();
        assert_refused(
            &mut inst,
            |i| i.do_step(value, 0.1),
            "fmi2DoStep: currentCommunicationPoint = NaN does not match the FMU's time 0",
        );
        assert_refused(
            &mut inst,
            |i| i.do_step(0.0, value),
            "fmi2DoStep: communicationStepSize = NaN must be > 0 and finite",
        );
    }
}

#[test]
fn sets_the_standard_forbids_are_refused() {
    let mut inst = initialized();
    assert_refused(
        &mut inst,
        |i| set_real(i, "gain", 1.0),
        "fmi2SetReal: cannot set gain (vr 0): it is a fixed parameter and the instance is in \
         state StepComplete (set parameters before fmi2ExitInitializationMode)",
    );
    assert_refused(
        &mut inst,
        |i| set_real(i, "offset", 1.0),
        "fmi2SetReal: cannot set offset (vr 5): it is a constant",
    );
    assert_refused(
        &mut inst,
        |i| set_real(i, "y", 1.0),
        "fmi2SetReal: cannot set y (vr 3): its causality is output",
    );
    assert_refused(
        &mut inst,
        |i| set_real(i, "count", 1.0),
        "fmi2SetReal: value reference 1 is count of type Integer, not Real",
    );
    assert_refused(
        &mut inst,
        |i| i.set("fmi2SetReal", VarType::Real, &[99], &[1.0]),
        "fmi2SetReal: unknown value reference 99 (this FMU has 0..5)",
    );
    assert_refused(
        &mut inst,
        |i| get(i, "fmi2GetBoolean", VarType::Boolean, "y").map(drop),
        "fmi2GetBoolean: value reference 3 is y of type Real, not Boolean",
    );
    assert_refused(
        &mut inst,
        |i| i.set_input_derivatives(&[vr("gain")], &[1], &[0.0]),
        "fmi2SetRealInputDerivatives: gain (vr 0) is not an input (causality parameter)",
    );
    assert_refused(
        &mut inst,
        |i| i.set_input_derivatives(&[vr("u")], &[2], &[0.0]),
        "fmi2SetRealInputDerivatives: derivative order 2 for u is not supported (only order 1)",
    );
    // Before initialization the parameter is settable, an output still is not.
    let mut inst = new();
    set_real(&mut inst, "gain", 1.0).unwrap();
    assert_refused(
        &mut inst,
        |i| set_real(i, "y", 1.0),
        "fmi2SetReal: cannot set y (vr 3): its causality is output",
    );
}

#[test]
fn do_step_checks_time_and_stop_time() {
    let mut inst = new();
    assert_refused(
        &mut inst,
        |i| i.setup_experiment(None, 1.0, Some(0.5)),
        "fmi2SetupExperiment: stopTime = 0.5 must be finite and >= startTime = 1",
    );
    inst.setup_experiment(None, 1.0, Some(1.5)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    assert_eq!(inst.time(), 1.0);
    assert_refused(
        &mut inst,
        |i| i.do_step(0.0, 0.1),
        "fmi2DoStep: currentCommunicationPoint = 0 does not match the FMU's time 1",
    );
    for h in [0.0, -0.1] {
        assert_refused(
            &mut inst,
            |i| i.do_step(1.0, h),
            &format!("fmi2DoStep: communicationStepSize = {h} must be > 0 and finite"),
        );
    }
    assert_refused(
        &mut inst,
        |i| i.do_step(1.0, 0.6),
        "fmi2DoStep: step to 1.6 would pass stopTime = 1.5 set in fmi2SetupExperiment",
    );
    inst.do_step(1.0, 0.5).unwrap();
    assert_eq!(inst.time(), 1.5);
}

#[test]
fn debug_logging_switches_categories() {
    let mut inst = initialized();
    assert_refused(
        &mut inst,
        |i| i.set_debug_logging(false, &["logStatusError", "logNothing"]),
        "fmi2SetDebugLogging: unknown log category \"logNothing\" (known: logStatusWarning, \
         logStatusError, logStatusFatal, logCalls)",
    );
    // Call tracing is off unless asked for.
    run(&mut inst, 1, 0.1);
    assert!(take_log().is_empty());
    inst.set_debug_logging(true, &[]).unwrap();
    run(&mut inst, 1, 0.1);
    assert_eq!(
        take_log(),
        ["fmi2DoStep(currentCommunicationPoint=0.1, communicationStepSize=0.1)"]
    );
    // With logStatusError off a refusal is still a refusal, but silent.
    inst.set_debug_logging(false, &["logStatusError", "logCalls"])
        .unwrap();
    assert_eq!(inst.do_step(0.0, 0.1), Err(fmi2Status::fmi2Error));
    assert!(take_log().is_empty());
}

// ---- model errors ---------------------------------------------------------------------------

#[test]
fn a_model_error_moves_to_error() {
    let mut inst = initialized();
    run(&mut inst, 2, 0.5);
    let y = get_real(&mut inst, "y").unwrap();
    set_real(&mut inst, "u", 100.0).unwrap();
    take_log();
    assert_eq!(inst.do_step(1.0, 10.0), Err(fmi2Status::fmi2Error));
    assert_eq!(inst.state(), State::Error);
    assert_eq!(
        take_log(),
        ["fmi2DoStep from t = 1 with h = 10 failed: y = 2000 m would leave [-1000, 1000] m"]
    );
    // The failed step did not advance: time and outputs are those of the last good step.
    assert_eq!(inst.time(), 1.0);
    assert_eq!(get_real(&mut inst, "y"), Ok(y));
    // An FMU state taken in Error restores Error; reset starts over.
    let snap = inst.get_fmu_state().unwrap();
    assert_eq!(snap.state, State::Error);
    inst.reset().unwrap();
    inst.set_fmu_state(&snap).unwrap();
    assert_eq!(inst.state(), State::Error);
    inst.reset().unwrap();
    assert_eq!(fingerprint(&inst), fingerprint(&new()));
}

// ---- FMU state, serialization, reset --------------------------------------------------------

#[test]
fn an_fmu_state_restores_everything() {
    let mut inst = running();
    let snap = inst.get_fmu_state().unwrap();
    let at_snap = fingerprint(&inst);
    let ahead = run(&mut inst, 10, 0.1);
    let time_ahead = inst.time();
    inst.set_fmu_state(&snap).unwrap();
    assert_eq!(fingerprint(&inst), at_snap);
    let again = run(&mut inst, 10, 0.1);
    assert_eq!(bits(&again), bits(&ahead));
    assert_eq!(inst.time().to_bits(), time_ahead.to_bits());
    // Into another instance, even one that was never initialized.
    let mut other = new();
    other.set_fmu_state(&snap).unwrap();
    assert_eq!(bits(&run(&mut other, 10, 0.1)), bits(&ahead));
    // A state taken before initialization takes the instance back there.
    let fresh = new().get_fmu_state().unwrap();
    inst.set_fmu_state(&fresh).unwrap();
    assert_eq!(inst.state(), State::Instantiated);
    assert_eq!(fingerprint(&inst), fingerprint(&new()));
}

fn bits(xs: &[f64]) -> Vec<u64> {
    xs.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn a_serialized_fmu_state_round_trips() {
    let mut inst = running();
    let snap = inst.get_fmu_state().unwrap();
    let bytes = serialize_state(&snap, Edition::Fmi2);
    let back = deserialize_state::<TestModel>(&bytes, Edition::Fmi2).unwrap();
    assert_eq!(
        serde_json::to_string(&back).unwrap(),
        serde_json::to_string(&snap).unwrap()
    );
    let ahead = run(&mut inst, 10, 0.1);
    let mut other = new();
    other.set_fmu_state(&back).unwrap();
    assert_eq!(bits(&run(&mut other, 10, 0.1)), bits(&ahead));
}

#[test]
fn a_corrupted_serialized_fmu_state_is_refused() {
    let snap = running().get_fmu_state().unwrap();
    let bytes = serialize_state(&snap, Edition::Fmi2);
    let text = String::from_utf8(bytes.clone()).unwrap();
    let edited = |from: &str, to: &str| {
        assert!(text.contains(from), "{from} not in {text}");
        deserialize_state::<TestModel>(text.replacen(from, to, 1).as_bytes(), Edition::Fmi2)
            .unwrap_err()
    };
    let e = deserialize_state::<TestModel>(&bytes[..bytes.len() - 1], Edition::Fmi2).unwrap_err();
    assert!(
        e.starts_with("not a serialized FMU state of this FMU"),
        "{e}"
    );
    let e = edited("\"gain\":3.0", "\"gain\":4.0");
    assert_eq!(
        e,
        "the FMU state's checksum does not match its content (corrupted)"
    );
    let e = edited(FORMAT, "fmi2cs-fmu-state-1");
    assert!(e.starts_with("unknown FMU state format"), "{e}");
    let e = edited(TestModel::INFO.model_identifier, "another_fmu");
    assert!(e.starts_with("the FMU state belongs to another_fmu"), "{e}");
    // A misspelt optional field that was null parses to the same content.
    let e = edited("\"stop_time\":null", "\"stop_tima\":null");
    assert!(e.contains("bytes differ"), "{e}");
    // Any one flipped bit, anywhere.
    for i in 0..bytes.len() {
        for bit in 0..8 {
            let mut b = bytes.clone();
            b[i] ^= 1 << bit;
            assert!(
                deserialize_state::<TestModel>(&b, Edition::Fmi2).is_err(),
                "bit {bit} of byte {i} flipped was accepted"
            );
        }
    }
    // A consistent buffer (right checksum) with a model that fails its own check.
    let mut bad = snap.clone();
    bad.model.as_mut().unwrap().gain = 20.0;
    let e = deserialize_state::<TestModel>(&serialize_state(&bad, Edition::Fmi2), Edition::Fmi2)
        .unwrap_err();
    assert_eq!(e, "restored gain = 20 is outside [0, 10]");
    // A value that JSON cannot hold (NaN is written as null) does not come back as a number.
    let mut nan = snap.clone();
    nan.io.set_real(vr("u"), f64::NAN);
    let e = deserialize_state::<TestModel>(&serialize_state(&nan, Edition::Fmi2), Edition::Fmi2)
        .unwrap_err();
    assert!(
        e.starts_with("not a serialized FMU state of this FMU"),
        "{e}"
    );
}

#[test]
fn set_fmu_state_refuses_what_the_layer_could_not_have_taken() {
    let good = running().get_fmu_state().unwrap();
    let mut inst = initialized();
    let mut check = |edit: &dyn Fn(&mut Snapshot<TestModel>), message: &str| {
        let mut s = good.clone();
        edit(&mut s);
        assert_refused(
            &mut inst,
            |i| i.set_fmu_state(&s),
            &format!("fmi2SetFMUstate: {message}"),
        );
    };
    check(
        &|s| s.state = State::Fatal,
        "the FMU state was taken in state Fatal",
    );
    check(
        &|s| s.model = None,
        "the FMU state is in state StepComplete but has no model",
    );
    check(
        &|s| s.io = Io::from_table(&[]),
        "the FMU state has the wrong number of variables",
    );
    check(
        &|s| s.time = f64::NAN,
        "the FMU state has a time that is not finite",
    );
    check(
        &|s| s.model.as_mut().unwrap().gain = -1.0,
        "restored gain = -1 is outside [0, 10]",
    );
}

#[test]
fn reset_returns_to_the_state_after_instantiation() {
    let fresh = fingerprint(&new());
    let first = {
        let mut inst = running();
        run(&mut inst, 5, 0.1)
    };
    let mut inst = new();
    inst.setup_experiment(None, 2.0, Some(5.0)).unwrap();
    set_real(&mut inst, "u", 7.0).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.reset().unwrap();
    assert_eq!(fingerprint(&inst), fresh);
    let mut inst = running();
    inst.reset().unwrap();
    assert_eq!(fingerprint(&inst), fresh);
    assert_eq!(inst.time(), TestModel::INFO.default_start);
    assert!(inst.model().is_none());
    // The same run again gives the same numbers.
    start_ramp(&mut inst);
    assert_eq!(bits(&run(&mut inst, 5, 0.1)), bits(&first));
}
