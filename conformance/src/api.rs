//! What an instance of either edition offers the checks: the value and FMU-state calls, and the
//! helpers built on them (outputs as bit patterns, the test signal on the inputs, snapshots), so
//! that the witness, the fingerprints and the comparisons are written once for FMI 2.0
//! ([`Inst`]) and FMI 3.0 ([`Inst3`]).

use crate::*;

/// An instance of an FMU, in one edition: the raw statuses of its calls.
pub trait Importer {
    /// The loaded FMU in this edition.
    type Fmu: Edition<Inst = Self>;
    /// The FMU's model identifier.
    fn id(&self) -> &'static str;
    fn md(&self) -> &'static ModelDescription;
    /// The instance name it was instantiated with.
    fn name(&self) -> &[u8];
    /// What the instance logged.
    fn sink(&self) -> &LogSink;
    fn get_real(&self, vrs: &[Vr]) -> (i32, Vec<f64>);
    fn get_integer(&self, vrs: &[Vr]) -> (i32, Vec<i32>);
    /// Booleans widened to `i32` (0 or 1 as the FMU wrote them).
    fn get_boolean(&self, vrs: &[Vr]) -> (i32, Vec<i32>);
    fn set_real(&mut self, vrs: &[Vr], vals: &[f64]) -> i32;
    fn set_integer(&mut self, vrs: &[Vr], vals: &[i32]) -> i32;
    fn set_boolean(&mut self, vrs: &[Vr], vals: &[i32]) -> i32;
    fn get_state(&self) -> (i32, FmuState);
    fn set_state(&mut self, s: FmuState) -> i32;
    fn free_state(&self, s: &mut FmuState) -> i32;
    /// The size, then the bytes (an empty buffer if the size was refused).
    fn serialize(&self, s: FmuState) -> (i32, Vec<u8>);
    /// Deserializes `n` bytes at `p`.
    ///
    /// # Safety
    /// `p` must point to `n` readable bytes (or be anything, if the FMU is to refuse it).
    unsafe fn deserialize_raw(&self, p: *const u8, n: usize) -> (i32, FmuState);
    fn deserialize(&self, bytes: &[u8]) -> (i32, FmuState) {
        // SAFETY: a slice.
        unsafe { self.deserialize_raw(bytes.as_ptr(), bytes.len()) }
    }
    /// The FMU state function that overwrites `*s` in place when it is not NULL.
    fn get_state_into(&self, s: &mut FmuState) -> i32;
    /// The FMU's time as this importer tracks it (start time, plus every accepted step).
    fn t(&self) -> f64;
    /// Sets the tracked time (after restoring an FMU state).
    fn set_t(&mut self, t: f64);
    /// Into initialization mode with the default experiment (the start time, no tolerance,
    /// no stop time): FMI 2.0 `fmi2SetupExperiment` and `fmi2EnterInitializationMode`, FMI 3.0
    /// `fmi3EnterInitializationMode`. The first status that is not OK, else OK.
    fn begin_init(&mut self) -> i32;
    fn exit_init(&mut self) -> i32;
    fn terminate(&mut self) -> i32;
    /// One step from `t` (the time is tracked when it is accepted).
    fn do_step(&mut self, t: f64, h: f64) -> i32;
    /// The state-machine state, in this edition's names, as the FMU sees it.
    fn machine_state(&self) -> Option<String>;

    /// Steps from step `k0` to `k1` with the deterministic inputs; the outputs after each step.
    fn run(&mut self, k0: usize, k1: usize) -> Vec<Vec<u64>> {
        (k0..k1)
            .map(|k| {
                self.drive_inputs(k);
                self.step_ok(self.md().step_size);
                self.outputs_bits()
            })
            .collect()
    }

    /// Enter and exit initialization; all must be OK.
    fn init(&mut self) -> &mut Self
    where
        Self: Sized,
    {
        for (what, st) in [("enter", self.begin_init()), ("exit", self.exit_init())] {
            assert_eq!(
                st,
                OK,
                "{}: {what} initialization: {}",
                self.id(),
                self.sink().text()
            );
        }
        self
    }

    /// A step of `h` from the tracked time; must be OK.
    fn step_ok(&mut self, h: f64) {
        let t = self.t();
        let st = self.do_step(t, h);
        assert_eq!(
            st,
            OK,
            "{}: DoStep({t}, {h}): {}",
            self.id(),
            self.sink().text()
        );
    }

    /// Sets a variable by name from an f64 (converted to the variable's type).
    fn set_by_name(&mut self, name: &str, value: f64) -> i32 {
        let v = self
            .md()
            .vars
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"));
        match v.ty {
            VarType::Real => self.set_real(&[v.vr], &[value]),
            VarType::Integer => self.set_integer(&[v.vr], &[value as i32]),
            VarType::Boolean => self.set_boolean(&[v.vr], &[(value != 0.0) as i32]),
            other => unreachable!(
                "{name}: <{}>, refused by ModelDescription::parse",
                other.name()
            ),
        }
    }

    /// Reads one variable with the Get function of its type: the status and the value as an
    /// IEEE-754 bit pattern (Integers and Booleans widened as unsigned 32-bit numbers).
    fn read_bits(&self, v: &Var) -> (i32, u64) {
        match v.ty {
            VarType::Real => {
                let (st, x) = self.get_real(&[v.vr]);
                (st, x[0].to_bits())
            }
            VarType::Integer => {
                let (st, x) = self.get_integer(&[v.vr]);
                (st, x[0] as u32 as u64)
            }
            VarType::Boolean => {
                let (st, x) = self.get_boolean(&[v.vr]);
                (st, x[0] as u32 as u64)
            }
            other => unreachable!(
                "{}: <{}>, refused by ModelDescription::parse",
                v.name,
                other.name()
            ),
        }
    }

    /// Every output, as IEEE-754 bit patterns (Integers and Booleans widened), for bit-identical
    /// comparisons. Panics unless the reads return OK.
    fn outputs_bits(&self) -> Vec<u64> {
        self.md()
            .outputs()
            .map(|v| {
                let (st, b) = self.read_bits(v);
                assert_eq!(st, OK, "{}: {}", v.name, self.sink().text());
                b
            })
            .collect()
    }

    /// Sets every Real input to the deterministic test signal for step `k` (see [`signal`]);
    /// an FMI 3.0 input that carries another input's derivative (`der(u)`) stays at its start
    /// 0, as the FMI 2.0 edition gets no input derivatives here, so both editions run alike.
    fn drive_inputs(&mut self, k: usize) {
        let md = self.md();
        let (vrs, vals): (Vec<Vr>, Vec<f64>) = md
            .inputs(VarType::Real)
            .filter(|v| v.derivative.is_none())
            .enumerate()
            .map(|(i, v)| (v.vr, signal(md, v, i, k)))
            .unzip();
        let st = self.set_real(&vrs, &vals);
        assert_eq!(
            st,
            OK,
            "{}: setting inputs: {}",
            self.id(),
            self.sink().text()
        );
    }

    /// The instance's complete observable state as a serialized FMU state (get, serialize,
    /// free); `None` if any of the three calls is refused (for example in Fatal).
    fn snapshot(&self) -> Option<Vec<u8>> {
        let (st, mut s) = self.get_state();
        if st != OK {
            return None;
        }
        let (st2, bytes) = self.serialize(s);
        let st3 = self.free_state(&mut s);
        (st2 == OK && st3 == OK).then_some(bytes)
    }

    /// Everything observable about the instance, to check that a refused call changed nothing:
    /// the serialized FMU state, or (where it cannot be serialized) every variable's value read
    /// back.
    fn fingerprint(&self) -> Option<Vec<u8>> {
        if let Some(b) = self.snapshot() {
            return Some(b);
        }
        let (st, mut s) = self.get_state();
        if st != OK {
            return None;
        }
        self.free_state(&mut s);
        let mut out = Vec::new();
        for v in &self.md().vars {
            out.extend_from_slice(&self.read_bits(v).1.to_le_bytes());
        }
        Some(out)
    }
}

/// A loaded FMU in one edition ([`Fmu`], [`Fmu3`]): how to make an instance, and the names the
/// edition gives calls and states.
pub trait Edition: Sync + 'static {
    type Inst: Importer<Fmu = Self>;
    /// `"fmi2DoStep"` or `"fmi3DoStep"`.
    const DO_STEP: &'static str;
    /// `"fmi2ExitInitializationMode"` or `"fmi3ExitInitializationMode"`.
    const EXIT_INIT: &'static str;
    /// A new instance named `name` (panics if instantiation fails); with `panic_in`, its model
    /// panics on purpose in that function (`FMI2CS_TEST_PANIC`).
    fn instance(&'static self, name: &str, panic_in: Option<&str>) -> Self::Inst;
    /// The name of a reachable state in this edition (as the FMU names it in its messages).
    fn state_name(state: Reach) -> &'static str;
    /// A new instance named `name`, initialized (start time, no stop time), all calls OK.
    fn initialized(&'static self, name: &str) -> Self::Inst {
        let mut inst = self.instance(name, None);
        inst.init();
        inst
    }
}

impl Edition for Fmu {
    type Inst = Inst;
    const DO_STEP: &'static str = "fmi2DoStep";
    const EXIT_INIT: &'static str = "fmi2ExitInitializationMode";
    fn instance(&'static self, name: &str, panic_in: Option<&str>) -> Inst {
        match panic_in {
            None => Inst::new(self, name),
            Some(f) => Inst::with_panic(self, name, f),
        }
    }
    fn state_name(state: Reach) -> &'static str {
        state.name()
    }
}

impl Edition for Fmu3 {
    type Inst = Inst3;
    const DO_STEP: &'static str = "fmi3DoStep";
    const EXIT_INIT: &'static str = "fmi3ExitInitializationMode";
    fn instance(&'static self, name: &str, panic_in: Option<&str>) -> Inst3 {
        match panic_in {
            None => Inst3::new(self, name),
            Some(f) => Inst3::with_panic(self, name, f),
        }
    }
    fn state_name(state: Reach) -> &'static str {
        state.name3()
    }
}
