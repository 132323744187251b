//! One communication step of the coupled units, in Gauss-Seidel order (see [`super`]): the
//! outputs they exchange, how each input is fed, and the buffers of the FMI calls.

use super::fmu::{Ty, VarInfo};
use super::grid::Settings;
use super::plan::{Link, Plan};
use super::unit::Unit;
use crate::Error;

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
pub(super) struct Coupled {
    pub(super) units: Vec<Box<dyn Unit>>,
    /// Where each component's outputs start in a row.
    offsets: Vec<usize>,
    /// Every output at the start of the communication step.
    pub(super) prev: Vec<f64>,
    /// Every output, newest values (the row the sink receives).
    pub(super) curr: Vec<f64>,
    readers: Vec<OutputReader>,
    inputs: Vec<InputBuf>,
    h: f64,
    input_derivatives: bool,
}

impl Coupled {
    pub(super) fn new(plan: &Plan, units: Vec<Box<dyn Unit>>, settings: &Settings) -> Self {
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
    pub(super) fn initialize(&mut self, plan: &Plan, start: f64) -> Result<(), Error> {
        self.initialize_units(plan)
            .map_err(|e| Error::new(format!("in initialization at t = {start}: {e}")))
    }

    fn initialize_units(&mut self, plan: &Plan) -> Result<(), Error> {
        for _ in 0..2 {
            for i in 0..self.units.len() {
                self.set_inputs(plan, i, Feed::Initialization)?;
                self.read_outputs(plan, i)?;
            }
        }
        for unit in self.units.iter_mut() {
            unit.exit_initialization_mode()?;
        }
        for i in 0..self.units.len() {
            self.read_outputs(plan, i)?;
        }
        Ok(())
    }

    /// One communication step from `t`: each component in turn gets its inputs, steps and
    /// gives its outputs.
    pub(super) fn step(&mut self, plan: &Plan, t: f64, h: f64) -> Result<(), Error> {
        self.h = h;
        self.prev.copy_from_slice(&self.curr);
        let at = |t: f64| move |e: Error| Error::new(format!("at t = {t}: {e}"));
        for i in 0..self.units.len() {
            self.set_inputs(plan, i, Feed::Step).map_err(at(t))?;
            self.units[i].do_step(t, self.h).map_err(at(t))?;
            self.read_outputs(plan, i).map_err(at(t + self.h))?;
        }
        Ok(())
    }

    /// Saves every unit's state at `t` (a communication point) and returns the outputs read
    /// there; `None` if a unit cannot save its state.
    pub(super) fn save(&mut self, t: f64) -> Result<Option<Vec<f64>>, Error> {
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
    pub(super) fn restore(&mut self, row: Vec<f64>, t: f64) -> Result<(), Error> {
        for unit in self.units.iter_mut() {
            unit.restore_state()
                .map_err(|e| Error::new(format!("at t = {t}: {e}")))?;
        }
        self.curr = row;
        Ok(())
    }

    pub(super) fn terminate(&mut self) -> Result<(), Error> {
        for unit in self.units.iter_mut() {
            unit.terminate()?;
        }
        Ok(())
    }

    /// Sets the inputs of component `i` as `feed` says.
    fn set_inputs(&mut self, plan: &Plan, i: usize, feed: Feed) -> Result<(), Error> {
        let links = &plan.links[i];
        if links.is_empty() {
            return Ok(());
        }
        let interpolate =
            feed == Feed::Step && self.input_derivatives && plan.fmus[i].can_interpolate_inputs;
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
    fn read_outputs(&mut self, plan: &Plan, i: usize) -> Result<(), Error> {
        let o = self.offsets[i];
        let w = plan.outputs[i].len();
        self.readers[i].read(self.units[i].as_mut(), &mut self.curr[o..o + w])?;
        // A value that is not a number goes no further (not to an input, not to the results):
        // the error names the component and the output it came from.
        if let Some(k) = self.curr[o..o + w].iter().position(|x| !x.is_finite()) {
            return Err(Error::new(format!(
                "{}: output {} = {} is not a finite number{}",
                plan.names[i],
                plan.outputs[i][k].name,
                self.curr[o + k],
                Self::feeds(plan, i, k)
            )));
        }
        Ok(())
    }

    /// `" (it feeds a.x, b.y)"`: the inputs output `k` of component `i` is connected to.
    fn feeds(plan: &Plan, i: usize, k: usize) -> String {
        let mut to = Vec::new();
        for (d, links) in plan.links.iter().enumerate() {
            for l in links.iter().filter(|l| l.src == i && l.src_out == k) {
                let fmu = &plan.fmus[d];
                if let Some(v) = fmu.vars.iter().find(|v| v.vr == l.dst_vr && v.ty == l.ty) {
                    to.push(format!("{}.{}", plan.names[d], v.name));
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
