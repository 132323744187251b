//! The monolithic floor: the co-simulation algorithm (`crashsim::engine::run`, the same
//! code as the master's) over the models called in-process, with no FMI in between (no C ABI,
//! no state machine, no value-reference or range checks, no registry, no panic guard).
//!
//! Each component of the plan becomes an in-process unit (`InProcess`) of the model type this
//! crate links for its model identifier (`abs`, `vehicle`, `occupant`): the values live in an
//! [`fmi2cs::Io`], the model is a [`fmi2cs::Model`], and each FMI call of the algorithm does to
//! them what the FMI layer's instance does. The plan's value references (from the packaged
//! modelDescription) address the model's variable table, which [`Mono::new`] checks by name and
//! type. Same wiring, parameter bindings, overrides, communication points, input rules and
//! initialization as the co-simulation, by construction.
//!
//! [`Mono`] is a [`Units`]: the study on top of it ([`run_scenario`], [`resolve`]) is
//! `crashsim::study::run` over those units, so the results can be compared bit for bit.

use abs::Abs;
use crashsim::engine::{self, ssd::System, Fmu, Overrides, Plan, Refinement, Rows, Settings};
use crashsim::engine::{Unit, Units};
use crashsim::study::{self, Outcome, Record, Resolved, Scenario};
use crashsim::Error;
use fmi2cs::{Causality, Io, Model};
use occupant::OccupantFmu;
use vehicle::VehicleFmu;

/// A model called in-process, as a [`Unit`]. Like the FMI layer's instance: during
/// initialization, reading outputs builds the model from the current values and writes its
/// outputs; leaving initialization builds the model that the steps advance; a step advances it
/// with the inputs (and input derivatives) set for its start and writes its outputs.
///
/// It checks nothing: the value references it gets must be its model's ([`Mono::new`] checks
/// that the plan's are).
struct InProcess<M: Model> {
    name: String,
    io: Io,
    start: f64,
    initializing: bool,
    model: Option<M>,
}

impl<M: Model> InProcess<M> {
    /// An instance named `name` with the table's start values.
    fn new(name: &str) -> Self {
        InProcess {
            name: name.to_string(),
            io: Io::from_table(M::variables()),
            start: M::info().default_start,
            initializing: false,
            model: None,
        }
    }

    fn build(&self) -> Result<M, Error> {
        M::initialize(&self.io, self.start).map_err(|e| self.error(e))
    }

    fn error(&self, e: String) -> Error {
        Error::new(format!("{}: {e}", self.name))
    }

    /// Gets values through `put`, after computing the outputs if it is initializing and an
    /// output (or calculated parameter) is read.
    fn get(&mut self, vrs: &[u32], mut put: impl FnMut(usize, &Io, u32)) -> Result<(), Error> {
        let table = M::variables();
        let calculated = vrs.iter().any(|&vr| {
            matches!(
                table[vr as usize].causality,
                Causality::Output | Causality::CalculatedParameter
            )
        });
        if self.initializing && calculated {
            let model = self.build()?;
            model.outputs(&mut self.io);
        }
        for (i, &vr) in vrs.iter().enumerate() {
            put(i, &self.io, vr);
        }
        Ok(())
    }
}

impl<M: Model> Unit for InProcess<M> {
    fn setup_experiment(&mut self, start: f64, _stop: Option<f64>) -> Result<(), Error> {
        self.start = start;
        Ok(())
    }

    fn enter_initialization_mode(&mut self) -> Result<(), Error> {
        self.initializing = true;
        Ok(())
    }

    fn exit_initialization_mode(&mut self) -> Result<(), Error> {
        let model = self.build()?;
        model.outputs(&mut self.io);
        self.model = Some(model);
        self.initializing = false;
        Ok(())
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Error> {
        for (&vr, &x) in vrs.iter().zip(values) {
            self.io.set_real(vr, x);
        }
        Ok(())
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Error> {
        for (&vr, &x) in vrs.iter().zip(values) {
            self.io.set_integer(vr, x);
        }
        Ok(())
    }

    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Error> {
        for (&vr, &x) in vrs.iter().zip(values) {
            self.io.set_boolean(vr, x != 0);
        }
        Ok(())
    }

    /// First-order derivatives (the only order the algorithm passes).
    fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        _orders: &[i32],
        values: &[f64],
    ) -> Result<(), Error> {
        for (&vr, &x) in vrs.iter().zip(values) {
            self.io.set_derivative(vr as usize, x);
        }
        Ok(())
    }

    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Error> {
        self.get(vrs, |i, io, vr| values[i] = io.real(vr))
    }

    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Error> {
        self.get(vrs, |i, io, vr| values[i] = io.integer(vr))
    }

    fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Error> {
        self.get(vrs, |i, io, vr| values[i] = io.boolean(vr) as i32)
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        let Some(model) = self.model.as_mut() else {
            return Err(self.error("do_step before exit_initialization_mode".into()));
        };
        match model.step(&self.io, t, h) {
            Ok(()) => {
                model.outputs(&mut self.io);
                Ok(())
            }
            Err(e) => Err(self.error(e)),
        }
    }

    fn terminate(&mut self) -> Result<(), Error> {
        Ok(())
    }
}

/// Makes the in-process unit of a component, by its name.
type MakeUnit = fn(&str) -> Box<dyn Unit>;

fn make<M: Model>(name: &str) -> Box<dyn Unit> {
    Box::new(InProcess::<M>::new(name))
}

/// The in-process unit maker for `fmu` if model `M` has its identifier: checks that every
/// variable of the FMU is the model's variable of that value reference (same name and type),
/// and that both interpolate inputs alike.
fn maker_of<M: Model>(component: &str, fmu: &Fmu) -> Option<Result<MakeUnit, Error>> {
    let info = M::info();
    if fmu.model_identifier != info.model_identifier {
        return None;
    }
    let table = M::variables();
    let misfit = |what: String| {
        Some(Err(Error::new(format!(
            "component {component}: {} does not fit the {} model linked in-process: {what} \
             (rebuild with ./build.sh)",
            fmu.path.display(),
            info.model_identifier
        ))))
    };
    if fmu.vars.len() != table.len() {
        return misfit(format!(
            "{} variables, the model has {}",
            fmu.vars.len(),
            table.len()
        ));
    }
    for v in &fmu.vars {
        match table.get(v.vr as usize) {
            Some(m) if m.name == v.name && m.ty.as_str() == v.ty.name() => {}
            Some(m) => {
                return misfit(format!(
                    "value reference {} is {} ({}), in the model {} ({})",
                    v.vr,
                    v.name,
                    v.ty.name(),
                    m.name,
                    m.ty.as_str()
                ))
            }
            None => return misfit(format!("no variable with value reference {}", v.vr)),
        }
    }
    if fmu.can_interpolate_inputs != info.can_interpolate_inputs {
        return misfit("canInterpolateInputs differs".into());
    }
    Some(Ok(make::<M>))
}

/// The system as the monolithic master runs it: the plan and an in-process model per
/// component.
pub struct Mono<'p> {
    plan: &'p Plan,
    makers: Vec<MakeUnit>,
}

impl<'p> Mono<'p> {
    /// Maps the components of `plan` (made from `system`) onto the model types by the FMU's
    /// model identifier (`abs`, `vehicle`, `occupant`).
    pub fn new(system: &System, plan: &'p Plan) -> Result<Mono<'p>, Error> {
        let names: Vec<&str> = system.components.iter().map(|c| c.name.as_str()).collect();
        if names != plan.names {
            return Err(Error::new(format!(
                "the plan has components {}, the system {}",
                plan.names.join(", "),
                names.join(", ")
            )));
        }
        let mut makers = Vec::new();
        for (name, fmu) in plan.names.iter().zip(&plan.fmus) {
            let maker = maker_of::<Abs>(name, fmu)
                .or_else(|| maker_of::<VehicleFmu>(name, fmu))
                .or_else(|| maker_of::<OccupantFmu>(name, fmu))
                .unwrap_or_else(|| {
                    Err(Error::new(format!(
                        "component {name}: the monolithic master knows abs, vehicle and \
                         occupant, not {}",
                        fmu.model_identifier
                    )))
                })?;
            makers.push(maker);
        }
        Ok(Mono { plan, makers })
    }

    /// The monolithic counterpart of a co-simulation of the plan: same arguments, same rows.
    pub fn run(
        &self,
        overrides: &Overrides,
        settings: Settings,
        sink: &mut Rows,
    ) -> Result<(), Error> {
        let plan = self.plan;
        engine::run(
            plan,
            overrides,
            settings,
            Refinement::None,
            &mut &*self,
            sink,
        )
        .map(|_| ())
    }
}

/// Each component of a plan (the system's, or one [`Plan::restricted`] to some of its
/// components) gets the model of the system's component of the same name.
impl Units for &Mono<'_> {
    fn make(&mut self, plan: &Plan, i: usize) -> Result<Box<dyn Unit>, Error> {
        let k = self.plan.component(&plan.names[i])?;
        Ok((self.makers[k])(&plan.names[i]))
    }
}

/// Counts the co-simulation runs and the simulated seconds a study makes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Work {
    pub runs: u32,
    pub simulated_s: f64,
    pub steps: u64,
}

/// The units of `inner`, counted: a run makes its first component's unit once, whose steps are
/// the run's communication steps.
struct Counted<'a> {
    inner: &'a mut dyn Units,
    work: std::rc::Rc<std::cell::Cell<Work>>,
}

impl Units for Counted<'_> {
    fn make(&mut self, plan: &Plan, i: usize) -> Result<Box<dyn Unit>, Error> {
        let unit = self.inner.make(plan, i)?;
        if i > 0 {
            return Ok(unit);
        }
        let mut w = self.work.get();
        w.runs += 1;
        self.work.set(w);
        Ok(Box::new(Stepping {
            inner: unit,
            work: std::rc::Rc::clone(&self.work),
        }))
    }
}

/// A unit whose steps are counted.
struct Stepping {
    inner: Box<dyn Unit>,
    work: std::rc::Rc<std::cell::Cell<Work>>,
}

macro_rules! passed_on {
    ($unit:ident, $call:ident, $method:ident($($arg:ident),*)) => {
        $unit.inner.$method($($arg),*)
    };
}

impl Unit for Stepping {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), Error> {
        self.inner.setup_experiment(start, stop)
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        let mut w = self.work.get();
        w.steps += 1;
        w.simulated_s += h;
        self.work.set(w);
        self.inner.do_step(t, h)
    }
    fn save_state(&mut self) -> Result<bool, Error> {
        self.inner.save_state()
    }
    fn restore_state(&mut self) -> Result<(), Error> {
        self.inner.restore_state()
    }
    crashsim::unit_calls!(passed_on);
}

/// `crashsim::study::resolve` over the monolithic units (the same search function), counted
/// in `work`.
pub fn resolve(
    m: &Mono,
    plan: &Plan,
    scenario: &Scenario,
    work: &mut Work,
) -> Result<Resolved, Error> {
    let cell = std::rc::Rc::new(std::cell::Cell::new(*work));
    let mut counted = Counted {
        inner: &mut &*m,
        work: std::rc::Rc::clone(&cell),
    };
    let r = study::resolve(plan, scenario, &mut counted);
    *work = cell.get();
    r
}

/// `crashsim::study::run` (without CSV) over the monolithic units, counted in `work`.
pub fn run_scenario(
    m: &Mono,
    plan: &Plan,
    scenario: &Scenario,
    work: &mut Work,
) -> Result<Outcome, Error> {
    let cell = std::rc::Rc::new(std::cell::Cell::new(*work));
    let mut counted = Counted {
        inner: &mut &*m,
        work: std::rc::Rc::clone(&cell),
    };
    let r = study::run(plan, scenario, &mut counted, Record::Peaks);
    *work = cell.get();
    r
}
