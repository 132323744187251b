//! The co-simulation algorithm: fixed communication step, Gauss-Seidel.
//!
//! Components are stepped in the order they appear in the system (the study's SSD lists
//! controller, vehicle, occupant). In each communication step from `t` to `t + h`:
//!
//! 1. every input of a component is set from the output it is connected to: the value at `t` if
//!    that output's component has not yet stepped in this round, else its newest value;
//! 2. an input of a component that can interpolate inputs (`canInterpolateInputs`) whose source
//!    has already stepped gets the value at `t` and, with `fmi2SetRealInputDerivatives`, the
//!    first derivative `(y(t + h) − y(t)) / h`, so it sees the source's motion over the step;
//! 3. the component is stepped with `fmi2DoStep(t, h)` and its outputs are read.
//!
//! Communication points are `t_k = t_start + k·h` (computed, never accumulated), so the same
//! inputs give bit-identical results.
//!
//! Initialization follows the same order: parameters are set, then every component enters
//! initialization mode; outputs are propagated through the connections twice in component
//! order (so that outputs that depend on inputs settle), and initialization mode is left.

//! The algorithm is written once, over [`Unit`]s: [`run`] drives the plan's FMUs through the C
//! ABI, [`run_units`] any units (the monolithic benchmark gives models called in-process).

use crate::fmu::{Instance, Ty, VarInfo};
use crate::plan::Link;
pub use crate::plan::{Override, Overrides, Plan};
use crate::ssd::Value;
use crate::unit::Unit;
use crate::Error;

/// Communication settings of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    /// Pass first-order input derivatives to FMUs that can interpolate inputs.
    pub input_derivatives: bool,
}

impl Settings {
    /// The number of communication steps: the last communication point is the first
    /// `start + k·step` at or after `stop` (to 1e-9 steps).
    pub fn steps(&self) -> u64 {
        ((self.stop - self.start) / self.step - 1e-9)
            .ceil()
            .max(0.0) as u64
    }
}

/// Receives each communication point: the time and every output ([`Plan::columns`] order).
pub type Sink<'a> = dyn FnMut(f64, &[f64]) -> Result<(), Error> + 'a;

/// Makes the unit of component `i` of the plan, freshly instantiated.
pub type Instantiate<'a, 'p> = dyn FnMut(usize) -> Result<Box<dyn Unit + 'p>, Error> + 'a;

/// Runs the system from `settings.start` to `settings.stop` with the plan's FMUs, through the
/// C ABI. `sink(t, row)` receives every communication point (the row holds every output, in
/// [`Plan::columns`] order); returning an error stops the run.
pub fn run(
    plan: &Plan,
    overrides: &Overrides,
    settings: Settings,
    sink: &mut Sink,
) -> Result<(), Error> {
    run_units(plan, overrides, settings, sink, &mut |i| {
        Ok(Box::new(Instance::new(
            &plan.fmus[i],
            &plan.names[i],
            false,
        )?))
    })
}

/// [`run`] with the units `instantiate` makes (one per component of the plan, whose variables
/// they have: the plan's value references address them).
pub fn run_units<'p>(
    plan: &'p Plan,
    overrides: &Overrides,
    settings: Settings,
    sink: &mut Sink,
    instantiate: &mut Instantiate<'_, 'p>,
) -> Result<(), Error> {
    run_on(
        plan,
        overrides,
        Grid::new(&settings, None)?,
        &settings,
        sink,
        instantiate,
    )
}

/// A finer communication step from a time on: the run is the same as without up to `from`
/// (which must be a communication point), then steps `step` long.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Refine {
    pub from: f64,
    pub step: f64,
}

/// [`run`] with the communication step refined from `refine.from` on.
pub fn run_refined(
    plan: &Plan,
    overrides: &Overrides,
    settings: Settings,
    refine: Refine,
    sink: &mut Sink,
) -> Result<(), Error> {
    run_units_refined(plan, overrides, settings, refine, sink, &mut |i| {
        Ok(Box::new(Instance::new(
            &plan.fmus[i],
            &plan.names[i],
            false,
        )?))
    })
}

/// [`run_refined`] with the units `instantiate` makes.
pub fn run_units_refined<'p>(
    plan: &'p Plan,
    overrides: &Overrides,
    settings: Settings,
    refine: Refine,
    sink: &mut Sink,
    instantiate: &mut Instantiate<'_, 'p>,
) -> Result<(), Error> {
    let grid = Grid::new(&settings, Some(refine))?;
    run_on(plan, overrides, grid, &settings, sink, instantiate)
}

/// [`run_units`], and then the run from `refine.from` on once more with the finer step, from
/// the units' states at `refine.from` (`fmi2GetFMUstate` there, `fmi2SetFMUstate` after the
/// run): `sink` receives the run, `fine` the points of the refined run from `refine.from` on,
/// bit-identical to those of [`run_units_refined`] (the state of a run at a communication
/// point is the units' states and the last outputs read). Returns `Ok(false)`, without calling
/// `fine`, if a unit cannot save its state: the caller then makes the refined run.
pub fn run_units_then_refined<'p>(
    plan: &'p Plan,
    overrides: &Overrides,
    settings: Settings,
    refine: Refine,
    sink: &mut Sink,
    fine: &mut Sink,
    instantiate: &mut Instantiate<'_, 'p>,
) -> Result<bool, Error> {
    let grid = Grid::new(&settings, None)?;
    let fine_grid = Grid::new(&settings, Some(refine))?;
    let (ks, _, _) = fine_grid.fine.expect("a refined grid");
    // The FMUs are told the later of the two runs' stop times.
    let stop = grid.stop.max(fine_grid.stop);
    let units = set_up(plan, overrides, grid.start, Some(stop), instantiate)?;
    let mut system = Coupled::new(plan, units, &settings);
    system.initialize(grid.start)?;
    sink(grid.start, &system.curr)?;
    let mut saved = None;
    // The plain grid's points, `start + k·h` (what `grid.time(k)` gives without a refinement).
    let time = |k: u64| grid.start + k as f64 * grid.h;
    for k in 0..grid.steps {
        if k == ks {
            saved = system.save(time(k))?;
        }
        system.step(time(k), grid.h)?;
        sink(time(k + 1), &system.curr)?;
    }
    let Some(row) = saved else {
        system.terminate()?;
        return Ok(false);
    };
    system.restore(row, fine_grid.time(ks))?;
    fine(fine_grid.time(ks), &system.curr)?;
    for k in ks..fine_grid.steps {
        system.step(fine_grid.time(k), fine_grid.step(k))?;
        fine(fine_grid.time(k + 1), &system.curr)?;
    }
    system.terminate()?;
    Ok(true)
}

fn run_on<'p>(
    plan: &'p Plan,
    overrides: &Overrides,
    grid: Grid,
    settings: &Settings,
    sink: &mut Sink,
    instantiate: &mut Instantiate<'_, 'p>,
) -> Result<(), Error> {
    let units = set_up(plan, overrides, grid.start, Some(grid.stop), instantiate)?;
    let mut system = Coupled::new(plan, units, settings);
    system.initialize(grid.start)?;
    sink(grid.start, &system.curr)?;
    for k in 0..grid.steps {
        system.step(grid.time(k), grid.step(k))?;
        sink(grid.time(k + 1), &system.curr)?;
    }
    system.terminate()
}

/// The communication points of a run: `t_k = start + k·h` for `k = 0..=steps`; with a
/// refinement, `t_k = t_s + (k − k_s)·h_f` from the `k_s`-th point `t_s` on.
#[derive(Clone, Copy)]
struct Grid {
    start: f64,
    h: f64,
    steps: u64,
    /// `t_steps`, the stop time the FMUs are told.
    stop: f64,
    /// `(k_s, t_s, h_f)`.
    fine: Option<(u64, f64, f64)>,
}

impl Grid {
    fn new(settings: &Settings, refine: Option<Refine>) -> Result<Grid, Error> {
        let Settings {
            start,
            stop,
            step: h,
            ..
        } = *settings;
        if !(h > 0.0 && h.is_finite()) {
            return Err(Error::new(format!("communication step = {h} must be > 0")));
        }
        if !(start.is_finite() && stop.is_finite() && stop >= start) {
            return Err(Error::new(format!(
                "stop time {stop} must be finite and >= start time {start}"
            )));
        }
        let steps = settings.steps();
        let mut grid = Grid {
            start,
            h,
            steps,
            stop: start + steps as f64 * h,
            fine: None,
        };
        if let Some(Refine { from, step: hf }) = refine {
            let ks = ((from - start) / h).round();
            if !(hf > 0.0 && hf.is_finite() && hf <= h) {
                return Err(Error::new(format!(
                    "refined communication step = {hf}: out of range (0, {h}] s"
                )));
            }
            if !(ks >= 0.0 && (start + ks * h - from).abs() <= 1e-9 * h && from < grid.stop) {
                return Err(Error::new(format!(
                    "refinement from t = {from} s: must be a communication point (start {start} s, \
                     step {h} s) before the stop time {} s",
                    grid.stop
                )));
            }
            let ts = start + ks * h;
            let nf = ((stop - ts) / hf - 1e-9).ceil().max(0.0) as u64;
            grid.steps = ks as u64 + nf;
            grid.stop = ts + nf as f64 * hf;
            grid.fine = Some((ks as u64, ts, hf));
        }
        Ok(grid)
    }

    fn time(&self, k: u64) -> f64 {
        match self.fine {
            Some((ks, ts, hf)) if k >= ks => ts + (k - ks) as f64 * hf,
            _ => self.start + k as f64 * self.h,
        }
    }

    /// The length of communication step `k` (from `t_k`).
    fn step(&self, k: u64) -> f64 {
        match self.fine {
            Some((ks, _, hf)) if k >= ks => hf,
            _ => self.h,
        }
    }
}

/// Instantiates every unit, sets up the experiment and the SSD's parameter bindings, then the
/// run's overrides, and enters initialization mode.
fn set_up<'p>(
    plan: &'p Plan,
    overrides: &Overrides,
    start: f64,
    stop: Option<f64>,
    instantiate: &mut Instantiate<'_, 'p>,
) -> Result<Vec<Box<dyn Unit + 'p>>, Error> {
    let mut units = Vec::with_capacity(plan.fmus.len());
    for (i, bindings) in plan.parameters.iter().enumerate() {
        let mut unit = instantiate(i)?;
        unit.setup_experiment(start, stop)?;
        for (name, value) in bindings {
            let v = plan.fmus[i].var(name).expect("a checked binding");
            set_value(unit.as_mut(), v, value)?;
        }
        units.push(unit);
    }
    for o in overrides {
        let (i, v) = plan.target(o)?;
        set_value(units[i].as_mut(), v, &o.value)?;
    }
    for unit in units.iter_mut() {
        unit.enter_initialization_mode()?;
    }
    Ok(units)
}

fn set_value(unit: &mut dyn Unit, v: &VarInfo, value: &Value) -> Result<(), Error> {
    match value {
        Value::Real(x) => unit.set_real(&[v.vr], &[*x]),
        Value::Integer(x) => unit.set_integer(&[v.vr], &[*x]),
        Value::Boolean(x) => unit.set_boolean(&[v.vr], &[*x as i32]),
    }
}

/// The algorithm one communication step at a time, for a caller that owns the time loop (an
/// FMU that holds the system, `fmu-crash`): the same set-up, initialization and steps as
/// [`run_units`], driven from outside. Stepping from `t_k = start + k·h` with `h` gives what
/// [`run`] gives at the same points.
pub struct System<'p> {
    coupled: Coupled<'p>,
}

/// What [`System::save`] keeps: each unit's state and the outputs the system exchanges.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SavedSystem {
    pub units: Vec<Vec<u8>>,
    pub prev: Vec<f64>,
    pub curr: Vec<f64>,
}

impl<'p> System<'p> {
    /// Instantiates the units, sets the experiment (`start`, `stop` if known), the SSD's
    /// bindings and `overrides`, and enters initialization mode. `settings.stop` is not used.
    pub fn new(
        plan: &'p Plan,
        overrides: &Overrides,
        settings: Settings,
        stop: Option<f64>,
        instantiate: &mut Instantiate<'_, 'p>,
    ) -> Result<System<'p>, Error> {
        if !(settings.step > 0.0 && settings.step.is_finite()) {
            return Err(Error::new(format!(
                "communication step = {} must be > 0",
                settings.step
            )));
        }
        let units = set_up(plan, overrides, settings.start, stop, instantiate)?;
        Ok(System {
            coupled: Coupled::new(plan, units, &settings),
        })
    }

    /// [`System::new`] with the plan's FMUs through the C ABI.
    pub fn of_plan(
        plan: &'p Plan,
        overrides: &Overrides,
        settings: Settings,
        stop: Option<f64>,
    ) -> Result<System<'p>, Error> {
        Self::new(plan, overrides, settings, stop, &mut |i| {
            Ok(Box::new(Instance::new(
                &plan.fmus[i],
                &plan.names[i],
                false,
            )?))
        })
    }

    /// Propagates the initial values and leaves initialization mode (as [`run`] does).
    pub fn initialize(&mut self, start: f64) -> Result<(), Error> {
        self.coupled.initialize(start)
    }

    /// One communication step from `t` of length `h`.
    pub fn step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        self.coupled.step(t, h)
    }

    /// Every output, newest values, in [`Plan::columns`] order.
    pub fn outputs(&self) -> &[f64] {
        &self.coupled.curr
    }

    /// `fmi2Terminate` on every unit.
    pub fn terminate(&mut self) -> Result<(), Error> {
        self.coupled.terminate()
    }

    /// Every unit's state and the exchanged outputs, to go back to with [`System::restore`].
    pub fn save(&mut self) -> Result<SavedSystem, Error> {
        let mut units = Vec::with_capacity(self.coupled.units.len());
        for (u, name) in self.coupled.units.iter_mut().zip(&self.coupled.plan.names) {
            units.push(
                u.serialize_state()
                    .map_err(|e| Error::new(format!("{name}: {e}")))?,
            );
        }
        Ok(SavedSystem {
            units,
            prev: self.coupled.prev.clone(),
            curr: self.coupled.curr.clone(),
        })
    }

    /// Goes back to a state [`System::save`] gave (of a system of the same plan).
    pub fn restore(&mut self, saved: &SavedSystem) -> Result<(), Error> {
        let c = &mut self.coupled;
        if saved.units.len() != c.units.len()
            || saved.prev.len() != c.prev.len()
            || saved.curr.len() != c.curr.len()
        {
            return Err(Error::new(
                "the saved state is of another system (its sizes differ)",
            ));
        }
        for ((u, s), name) in c.units.iter_mut().zip(&saved.units).zip(&c.plan.names) {
            u.deserialize_state(s)
                .map_err(|e| Error::new(format!("{name}: {e}")))?;
        }
        c.prev.copy_from_slice(&saved.prev);
        c.curr.copy_from_slice(&saved.curr);
        Ok(())
    }
}

/// What the inputs of a component are set from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Feed {
    /// Initialization: every input gets its source's newest output.
    Initialization,
    /// A communication step from `t`, in which the components before this one have stepped.
    /// An input whose source has not stepped gets the source's output at `t`; one whose source
    /// has gets its newest output, or, if the component interpolates inputs and the master
    /// passes derivatives, the output at `t` with the chord derivative.
    Step,
}

/// The units of a run and the outputs they exchange.
struct Coupled<'p> {
    plan: &'p Plan,
    units: Vec<Box<dyn Unit + 'p>>,
    /// Where each component's outputs start in a row.
    offsets: Vec<usize>,
    /// Every output at the start of the communication step.
    prev: Vec<f64>,
    /// Every output, newest values (the row the sink receives).
    curr: Vec<f64>,
    readers: Vec<OutputReader>,
    inputs: Vec<InputBuf>,
    h: f64,
    input_derivatives: bool,
}

impl<'p> Coupled<'p> {
    fn new(plan: &'p Plan, units: Vec<Box<dyn Unit + 'p>>, settings: &Settings) -> Self {
        let offsets: Vec<usize> = plan
            .outputs
            .iter()
            .scan(0, |acc, o| {
                let start = *acc;
                *acc += o.len();
                Some(start)
            })
            .collect();
        let total: usize = plan.outputs.iter().map(|o| o.len()).sum();
        Coupled {
            plan,
            offsets,
            prev: vec![0.0; total],
            curr: vec![0.0; total],
            readers: plan.outputs.iter().map(|o| OutputReader::new(o)).collect(),
            inputs: units.iter().map(|_| InputBuf::default()).collect(),
            units,
            h: settings.step,
            input_derivatives: settings.input_derivatives,
        }
    }

    /// Propagates the outputs twice in component order (so that outputs that depend on inputs
    /// settle), leaves initialization mode and reads the initial outputs.
    fn initialize(&mut self, start: f64) -> Result<(), Error> {
        self.initialize_units()
            .map_err(|e| Error::new(format!("in initialization at t = {start}: {e}")))
    }

    fn initialize_units(&mut self) -> Result<(), Error> {
        for _ in 0..2 {
            for i in 0..self.units.len() {
                self.set_inputs(i, Feed::Initialization)?;
                self.read_outputs(i)?;
            }
        }
        for unit in self.units.iter_mut() {
            unit.exit_initialization_mode()?;
        }
        for i in 0..self.units.len() {
            self.read_outputs(i)?;
        }
        Ok(())
    }

    /// One communication step from `t`: each component in turn gets its inputs, steps and
    /// gives its outputs.
    fn step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        self.h = h;
        self.prev.copy_from_slice(&self.curr);
        let at = |t: f64| move |e: Error| Error::new(format!("at t = {t}: {e}"));
        for i in 0..self.units.len() {
            self.set_inputs(i, Feed::Step).map_err(at(t))?;
            self.units[i].do_step(t, self.h).map_err(at(t))?;
            self.read_outputs(i).map_err(at(t + self.h))?;
        }
        Ok(())
    }

    /// Saves every unit's state at `t` (a communication point) and returns the outputs read
    /// there; `None` if a unit cannot save its state.
    fn save(&mut self, t: f64) -> Result<Option<Vec<f64>>, Error> {
        for unit in self.units.iter_mut() {
            if !unit
                .save_state()
                .map_err(|e| Error::new(format!("at t = {t}: {e}")))?
            {
                return Ok(None);
            }
        }
        Ok(Some(self.curr.clone()))
    }

    /// Restores the states [`Coupled::save`] saved at `t`, with the outputs it returned.
    fn restore(&mut self, row: Vec<f64>, t: f64) -> Result<(), Error> {
        for unit in self.units.iter_mut() {
            unit.restore_state()
                .map_err(|e| Error::new(format!("at t = {t}: {e}")))?;
        }
        self.curr = row;
        Ok(())
    }

    fn terminate(&mut self) -> Result<(), Error> {
        for unit in self.units.iter_mut() {
            unit.terminate()?;
        }
        Ok(())
    }

    /// Sets the inputs of component `i` as `feed` says.
    fn set_inputs(&mut self, i: usize, feed: Feed) -> Result<(), Error> {
        let links = &self.plan.links[i];
        if links.is_empty() {
            return Ok(());
        }
        let interpolate = feed == Feed::Step
            && self.input_derivatives
            && self.plan.fmus[i].can_interpolate_inputs;
        let buf = &mut self.inputs[i];
        buf.clear();
        for l in links {
            let col = self.offsets[l.src] + l.src_out;
            let (prev, curr) = (self.prev[col], self.curr[col]);
            // In a step, the components before `i` have stepped (Gauss-Seidel order).
            let src_stepped = feed == Feed::Step && l.src < i;
            let (value, der) = if !src_stepped {
                (curr, 0.0)
            } else if interpolate && l.ty == Ty::Real {
                (prev, (curr - prev) / self.h)
            } else {
                (curr, 0.0)
            };
            buf.push(l, value, der);
        }
        buf.send(self.units[i].as_mut(), interpolate)
    }

    /// Reads every recorded output of component `i` into its place in the newest row.
    fn read_outputs(&mut self, i: usize) -> Result<(), Error> {
        let o = self.offsets[i];
        let w = self.plan.outputs[i].len();
        self.readers[i].read(self.units[i].as_mut(), &mut self.curr[o..o + w])?;
        // A value that is not a number goes no further (not to an input, not to the results):
        // the error names the component and the output it came from.
        if let Some(k) = self.curr[o..o + w].iter().position(|x| !x.is_finite()) {
            return Err(Error::new(format!(
                "{}: output {} = {} is not a finite number{}",
                self.plan.names[i],
                self.plan.outputs[i][k].name,
                self.curr[o + k],
                self.feeds(i, k)
            )));
        }
        Ok(())
    }

    /// `" (it feeds a.x, b.y)"`: the inputs output `k` of component `i` is connected to.
    fn feeds(&self, i: usize, k: usize) -> String {
        let mut to = Vec::new();
        for (d, links) in self.plan.links.iter().enumerate() {
            for l in links.iter().filter(|l| l.src == i && l.src_out == k) {
                let fmu = &self.plan.fmus[d];
                if let Some(v) = fmu.vars.iter().find(|v| v.vr == l.dst_vr && v.ty == l.ty) {
                    to.push(format!("{}.{}", self.plan.names[d], v.name));
                }
            }
        }
        if to.is_empty() {
            String::new()
        } else {
            format!(" (it feeds {})", to.join(", "))
        }
    }
}

/// The values of one component's inputs, gathered by type, and the calls that set them.
#[derive(Default)]
struct InputBuf {
    real_vr: Vec<u32>,
    real: Vec<f64>,
    der: Vec<f64>,
    int_vr: Vec<u32>,
    int: Vec<i32>,
    bool_vr: Vec<u32>,
    boolean: Vec<i32>,
}

impl InputBuf {
    fn clear(&mut self) {
        self.real_vr.clear();
        self.real.clear();
        self.der.clear();
        self.int_vr.clear();
        self.int.clear();
        self.bool_vr.clear();
        self.boolean.clear();
    }

    /// Adds the input of `l` with `value` (and, for a Real, its derivative `der`).
    fn push(&mut self, l: &Link, value: f64, der: f64) {
        match l.ty {
            Ty::Real => {
                self.real_vr.push(l.dst_vr);
                self.real.push(value);
                self.der.push(der);
            }
            Ty::Integer => {
                self.int_vr.push(l.dst_vr);
                self.int.push(value as i32);
            }
            _ => {
                self.bool_vr.push(l.dst_vr);
                self.boolean.push((value != 0.0) as i32);
            }
        }
    }

    /// Sets the gathered values, and the Real inputs' derivatives if `derivatives`.
    fn send(&self, unit: &mut dyn Unit, derivatives: bool) -> Result<(), Error> {
        if !self.real_vr.is_empty() {
            unit.set_real(&self.real_vr, &self.real)?;
            if derivatives {
                let orders = [1i32; 64];
                for (vrs, ders) in self.real_vr.chunks(64).zip(self.der.chunks(64)) {
                    unit.set_real_input_derivatives(vrs, &orders[..vrs.len()], ders)?;
                }
            }
        }
        if !self.int_vr.is_empty() {
            unit.set_integer(&self.int_vr, &self.int)?;
        }
        if !self.bool_vr.is_empty() {
            unit.set_boolean(&self.bool_vr, &self.boolean)?;
        }
        Ok(())
    }
}

/// Reads one component's recorded outputs: the value references by type (fixed for the run),
/// buffers for the values, and each output's type in row order.
struct OutputReader {
    types: Vec<Ty>,
    real_vr: Vec<u32>,
    int_vr: Vec<u32>,
    bool_vr: Vec<u32>,
    real: Vec<f64>,
    int: Vec<i32>,
    boolean: Vec<i32>,
}

impl OutputReader {
    fn new(outputs: &[VarInfo]) -> Self {
        let mut r = OutputReader {
            types: Vec::with_capacity(outputs.len()),
            real_vr: Vec::new(),
            int_vr: Vec::new(),
            bool_vr: Vec::new(),
            real: Vec::new(),
            int: Vec::new(),
            boolean: Vec::new(),
        };
        for o in outputs {
            r.types.push(o.ty);
            // Recorded outputs are Real, Integer or Boolean (see `Plan::outputs`).
            match o.ty {
                Ty::Real => r.real_vr.push(o.vr),
                Ty::Integer => r.int_vr.push(o.vr),
                _ => r.bool_vr.push(o.vr),
            }
        }
        r.real.resize(r.real_vr.len(), 0.0);
        r.int.resize(r.int_vr.len(), 0);
        r.boolean.resize(r.bool_vr.len(), 0);
        r
    }

    /// Gets every output from `unit` into `out` (Integers and Booleans as 0/1 in `f64`).
    fn read(&mut self, unit: &mut dyn Unit, out: &mut [f64]) -> Result<(), Error> {
        unit.get_real(&self.real_vr, &mut self.real)?;
        if !self.int_vr.is_empty() {
            unit.get_integer(&self.int_vr, &mut self.int)?;
        }
        if !self.bool_vr.is_empty() {
            unit.get_boolean(&self.bool_vr, &mut self.boolean)?;
        }
        let (mut real, mut int, mut boolean) =
            (self.real.iter(), self.int.iter(), self.boolean.iter());
        for (slot, ty) in out.iter_mut().zip(&self.types) {
            *slot = match ty {
                Ty::Real => *real.next().expect("one value per Real output"),
                Ty::Integer => *int.next().expect("one value per Integer output") as f64,
                _ => (*boolean.next().expect("one value per Boolean output") != 0) as i32 as f64,
            };
        }
        Ok(())
    }
}
