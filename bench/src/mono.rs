//! The monolithic floor: the Gauss-Seidel algorithm of `crashsim::cosim::run` written directly
//! against the Rust model types, in one process, with no FMI in between (no C ABI, no state
//! machine, no value-reference checks, no registry, no panic guard).
//!
//! Same wiring (the SSD's connections), same parameter bindings (the SSD's `.ssv` sets, then
//! the run's overrides), same communication points `t_k = start + k·h`, same input rules
//! (a source that has not stepped gives its value at `t`; one that has gives its newest value,
//! or, for the interpolating occupant, the value at `t` and the chord derivative), the same
//! initialization (propagate twice, then build the models from the final inputs). The
//! controller and the vehicle go through [`fmi2cs::Model`] and [`fmi2cs::Io`]; the occupant,
//! whose input derivatives `Io` does not let a caller outside the layer set, through its
//! physics struct (`occupant::physics::Occupant::advance(start, rate, h)`), exactly what
//! `OccupantFmu::step` calls.
//!
//! The study on top of it ([`run_scenario`]) is `crashsim::study::run_scenario` with the same
//! root search (Illinois regula falsi), so the results can be compared bit for bit.

use abs::Abs;
use crashsim::cosim::{Overrides, Plan, Settings, Sink};
use crashsim::scenario::Scenario;
use crashsim::ssd::{System, Value};
use crashsim::study::{self, Outcome, Resolved, FAR_AWAY};
use crashsim::Error;
use fmi2cs::{Io, Model, Variable};
use occupant::physics::{Occupant, Outputs as OccOut, VehicleMotion};
use occupant::{OccupantFmu, Var as OVar};
use vehicle::VehicleFmu;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Controller,
    Vehicle,
    Occupant,
}

/// One input and where its value comes from (the cosim's `Link`).
#[derive(Clone, Copy, Debug)]
struct Link {
    src: usize,
    src_out: usize,
    dst_vr: u32,
}

/// How an output of a component is read into the row.
#[derive(Clone, Copy)]
enum Reader {
    /// `io.real(vr)` after `Model::outputs` (Booleans are already 0/1).
    Io(u32),
    /// A field of the occupant's physics outputs.
    Occ(fn(&OccOut) -> f64),
}

/// The system as the monolithic master needs it, built once.
pub struct Mono {
    kinds: Vec<Kind>,
    names: Vec<String>,
    links: Vec<Vec<Link>>,
    readers: Vec<Vec<Reader>>,
    /// Start values with the SSD's parameter bindings applied, per component.
    base: Vec<Io>,
    can_interpolate: Vec<bool>,
    widths: Vec<usize>,
    offsets: Vec<usize>,
}

fn table(kind: Kind) -> &'static [Variable] {
    match kind {
        Kind::Controller => Abs::variables(),
        Kind::Vehicle => VehicleFmu::variables(),
        Kind::Occupant => OccupantFmu::variables(),
    }
}

fn vr_of(kind: Kind, name: &str) -> Result<u32, Error> {
    table(kind)
        .iter()
        .position(|v| v.name == name)
        .map(|p| p as u32)
        .ok_or_else(|| Error::new(format!("{kind:?} has no variable {name}")))
}

fn set(io: &mut Io, vr: u32, value: &Value) {
    match value {
        Value::Real(x) => io.set_real(vr, *x),
        Value::Integer(x) => io.set_integer(vr, *x),
        Value::Boolean(x) => io.set_boolean(vr, *x),
    }
}

fn occupant_field(name: &str) -> Option<fn(&OccOut) -> f64> {
    Some(match name {
        "x1" => |o| o.x1,
        "x1_dot" => |o| o.x1_dot,
        "x1_ddot" => |o| o.x1_ddot,
        "theta2" => |o| o.theta2,
        "theta2_dot" => |o| o.theta2_dot,
        "theta2_ddot" => |o| o.theta2_ddot,
        "theta3" => |o| o.theta3,
        "theta3_dot" => |o| o.theta3_dot,
        "theta3_ddot" => |o| o.theta3_ddot,
        "neck_angle" => |o| o.neck_angle,
        "neck_angle_ddot" => |o| o.neck_angle_ddot,
        "lower_body_displacement" => |o| o.lower_body_displacement,
        "upper_belt_stretch" => |o| o.upper_belt_stretch,
        "head_displacement" => |o| o.head_displacement,
        "belt_force_lower" => |o| o.belt_force_lower,
        "belt_force_upper" => |o| o.belt_force_upper,
        "head_acceleration" => |o| o.head_acceleration,
        "chest_acceleration" => |o| o.chest_acceleration,
        "energy_kinetic" => |o| o.energy_kinetic,
        "energy_potential" => |o| o.energy_potential,
        "energy_dissipated" => |o| o.energy_dissipated,
        _ => return None,
    })
}

const MOTION: [OVar; 8] = [
    OVar::X,
    OVar::V,
    OVar::Z,
    OVar::ZDot,
    OVar::ZDdot,
    OVar::Theta,
    OVar::ThetaDot,
    OVar::ThetaDdot,
];

fn motion(value: impl Fn(OVar) -> f64) -> VehicleMotion {
    let m = MOTION.map(value);
    VehicleMotion {
        x: m[0],
        v: m[1],
        z: m[2],
        z_dot: m[3],
        z_ddot: m[4],
        theta: m[5],
        theta_dot: m[6],
        theta_ddot: m[7],
    }
}

/// A model being run (a few per run, held in place: the size difference does not matter).
#[allow(clippy::large_enum_variant)]
enum Live {
    Controller(Abs),
    Vehicle(VehicleFmu),
    Occupant(Occupant),
}

impl Mono {
    /// Maps the system's components onto the model types by the FMU's model identifier
    /// (`abs`, `vehicle`, `occupant`); the plan gives the output columns.
    pub fn new(system: &System, plan: &Plan) -> Result<Mono, Error> {
        let mut kinds = Vec::new();
        for f in &plan.fmus {
            kinds.push(match f.model_identifier.as_str() {
                "abs" => Kind::Controller,
                "vehicle" => Kind::Vehicle,
                "occupant" => Kind::Occupant,
                other => {
                    return Err(Error::new(format!(
                        "the monolithic master knows abs, vehicle and occupant, not {other}"
                    )))
                }
            });
        }
        let n = kinds.len();
        let index = |name: &str| {
            plan.names
                .iter()
                .position(|c| c == name)
                .ok_or_else(|| Error::new(format!("no component {name}")))
        };
        let mut links = vec![Vec::new(); n];
        for k in &system.connections {
            let (s, d) = (index(&k.start_element)?, index(&k.end_element)?);
            let src_out = plan.outputs[s]
                .iter()
                .position(|o| o.name == k.start_connector)
                .ok_or_else(|| Error::new(format!("no output {}", k.start_connector)))?;
            links[d].push(Link {
                src: s,
                src_out,
                dst_vr: vr_of(kinds[d], &k.end_connector)?,
            });
        }
        let mut readers = Vec::new();
        for (i, outs) in plan.outputs.iter().enumerate() {
            let mut r = Vec::new();
            for o in outs {
                r.push(if kinds[i] == Kind::Occupant {
                    Reader::Occ(occupant_field(&o.name).ok_or_else(|| {
                        Error::new(format!("occupant output {} is not mapped", o.name))
                    })?)
                } else {
                    Reader::Io(vr_of(kinds[i], &o.name)?)
                });
            }
            readers.push(r);
        }
        let mut base = Vec::new();
        for (i, ps) in plan.parameters.iter().enumerate() {
            let mut io = Io::from_table(table(kinds[i]));
            for (name, value) in ps {
                set(&mut io, vr_of(kinds[i], name)?, value);
            }
            base.push(io);
        }
        let widths: Vec<usize> = plan.outputs.iter().map(|o| o.len()).collect();
        let offsets = widths
            .iter()
            .scan(0, |acc, w| {
                let o = *acc;
                *acc += w;
                Some(o)
            })
            .collect();
        Ok(Mono {
            kinds,
            names: plan.names.clone(),
            links,
            readers,
            base,
            can_interpolate: plan.fmus.iter().map(|f| f.can_interpolate_inputs).collect(),
            widths,
            offsets,
        })
    }

    fn read(&self, i: usize, live: Option<&Live>, io: &Io, out: &mut [f64]) {
        let occ = match live {
            Some(Live::Occupant(o)) => Some(o.outputs()),
            _ => None,
        };
        for (slot, r) in out.iter_mut().zip(&self.readers[i]) {
            *slot = match r {
                Reader::Io(vr) => io.real(*vr),
                Reader::Occ(f) => f(occ.as_ref().expect("occupant outputs")),
            };
        }
    }

    /// Sets the inputs of component `i` into `io` (values) and `der` (first derivatives).
    #[allow(clippy::too_many_arguments)]
    fn set_inputs(
        &self,
        i: usize,
        io: &mut Io,
        der: &mut [f64],
        prev: &[f64],
        curr: &[f64],
        stepped: Option<(&[bool], bool)>,
        h: f64,
    ) {
        let interpolate = self.can_interpolate[i] && stepped.is_some_and(|(_, d)| d);
        for l in &self.links[i] {
            let col = self.offsets[l.src] + l.src_out;
            let src_stepped = stepped.is_some_and(|(s, _)| s[l.src]);
            if !src_stepped {
                io.set_real(l.dst_vr, curr[col]);
            } else if interpolate {
                io.set_real(l.dst_vr, prev[col]);
                der[l.dst_vr as usize] = (curr[col] - prev[col]) / h;
            } else {
                io.set_real(l.dst_vr, curr[col]);
            }
        }
    }

    fn build(&self, i: usize, io: &Io, t0: f64) -> Result<Live, Error> {
        let e = |m: String| Error::new(format!("{}: {m}", self.names[i]));
        Ok(match self.kinds[i] {
            Kind::Controller => Live::Controller(Abs::initialize(io, t0).map_err(e)?),
            Kind::Vehicle => Live::Vehicle(VehicleFmu::initialize(io, t0).map_err(e)?),
            Kind::Occupant => Live::Occupant(
                OccupantFmu::initialize(io, t0)
                    .map_err(e)?
                    .occupant()
                    .clone(),
            ),
        })
    }

    /// The monolithic counterpart of `crashsim::cosim::run`: same arguments, same rows.
    pub fn run(
        &self,
        overrides: &Overrides,
        settings: Settings,
        sink: &mut Sink,
    ) -> Result<(), Error> {
        let Settings {
            start,
            stop,
            step: h,
            input_derivatives,
        } = settings;
        if !(h > 0.0 && h.is_finite() && stop >= start) {
            return Err(Error::new("bad settings"));
        }
        let n_steps = ((stop - start) / h - 1e-9).ceil().max(0.0) as u64;
        let n = self.kinds.len();
        let mut io: Vec<Io> = self.base.clone();
        for (comp, name, value) in overrides {
            let i = self
                .names
                .iter()
                .position(|c| c == comp)
                .ok_or_else(|| Error::new(format!("no component {comp}")))?;
            set(&mut io[i], vr_of(self.kinds[i], name)?, value);
        }
        let mut der: Vec<Vec<f64>> = (0..n)
            .map(|i| vec![0.0; table(self.kinds[i]).len()])
            .collect();
        let total: usize = self.widths.iter().sum();
        let mut prev = vec![0.0; total];
        let mut curr = vec![0.0; total];

        // Initialization: propagate twice; the models built in the second pass are the ones
        // fmi2ExitInitializationMode builds (same parameters and inputs).
        let mut live: Vec<Option<Live>> = (0..n).map(|_| None).collect();
        for _ in 0..2 {
            for i in 0..n {
                self.set_inputs(i, &mut io[i], &mut der[i], &curr, &curr, None, h);
                let m = self.build(i, &io[i], start)?;
                match &m {
                    Live::Controller(a) => a.outputs(&mut io[i]),
                    Live::Vehicle(v) => v.outputs(&mut io[i]),
                    Live::Occupant(_) => {}
                }
                let (o, w) = (self.offsets[i], self.widths[i]);
                self.read(i, Some(&m), &io[i], &mut curr[o..o + w]);
                live[i] = Some(m);
            }
        }
        let mut live: Vec<Live> = live.into_iter().map(|m| m.expect("built")).collect();
        sink(start, &curr)?;

        let mut stepped = vec![false; n];
        for k in 0..n_steps {
            let t = start + k as f64 * h;
            prev.copy_from_slice(&curr);
            stepped.iter_mut().for_each(|s| *s = false);
            for i in 0..n {
                self.set_inputs(
                    i,
                    &mut io[i],
                    &mut der[i],
                    &prev,
                    &curr,
                    Some((&stepped, input_derivatives)),
                    h,
                );
                let at = |e: String| Error::new(format!("at t = {t}: {}: {e}", self.names[i]));
                match &mut live[i] {
                    Live::Controller(a) => {
                        a.step(&io[i], t, h).map_err(at)?;
                        a.outputs(&mut io[i]);
                    }
                    Live::Vehicle(v) => {
                        v.step(&io[i], t, h).map_err(at)?;
                        v.outputs(&mut io[i]);
                    }
                    Live::Occupant(o) => {
                        let (x, d) = (&io[i], &der[i]);
                        let start_m = motion(|v| x.real(v));
                        let rate = motion(|v| d[v as usize]);
                        o.advance(&start_m, &rate, h).map_err(at)?;
                    }
                }
                let (o, w) = (self.offsets[i], self.widths[i]);
                self.read(i, Some(&live[i]), &io[i], &mut curr[o..o + w]);
                stepped[i] = true;
            }
            sink(start + (k + 1) as f64 * h, &curr)?;
        }
        Ok(())
    }
}

/// Counts the co-simulation runs and the simulated seconds a study makes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Work {
    pub runs: u32,
    pub simulated_s: f64,
    pub steps: u64,
}

/// A master: runs a system with overrides and settings, streaming rows (the shape of
/// `crashsim::cosim::run`).
pub trait Master {
    fn run(&self, overrides: &Overrides, settings: Settings, sink: &mut Sink) -> Result<(), Error>;
}

impl Master for Mono {
    fn run(&self, o: &Overrides, s: Settings, sink: &mut Sink) -> Result<(), Error> {
        Mono::run(self, o, s, sink)
    }
}

/// The Rust co-simulation master as a [`Master`] (to count its work with the same search).
pub struct Cosim<'a>(pub &'a Plan);

impl Master for Cosim<'_> {
    fn run(&self, o: &Overrides, s: Settings, sink: &mut Sink) -> Result<(), Error> {
        crashsim::cosim::run(self.0, o, s, sink)
    }
}

fn counted(
    m: &dyn Master,
    work: &mut Work,
    o: &Overrides,
    s: Settings,
    sink: &mut Sink,
) -> Result<(), Error> {
    work.runs += 1;
    work.simulated_s += s.stop - s.start;
    work.steps += ((s.stop - s.start) / s.step - 1e-9).ceil().max(0.0) as u64;
    m.run(o, s, sink)
}

/// `crashsim::study::resolve` over any master (the same search function).
pub fn resolve(
    m: &dyn Master,
    plan: &Plan,
    scenario: &Scenario,
    work: &mut Work,
) -> Result<Resolved, Error> {
    let cv = plan.column("vehicle", "v")?;
    let cu = plan.column("vehicle", "rail_tip_travel_upper")?;
    let cl = plan.column("vehicle", "rail_tip_travel_lower")?;
    study::search_initial_speed(scenario, |v0| {
        let mut last = (f64::NAN, f64::NAN);
        let settings = Settings {
            start: 0.0,
            stop: scenario.precrash_time,
            step: scenario.communication_step,
            input_derivatives: true,
        };
        counted(
            m,
            work,
            &study::overrides(plan, scenario, v0, FAR_AWAY)?,
            settings,
            &mut |_, row| {
                last = (row[cv], row[cu].max(row[cl]));
                Ok(())
            },
        )?;
        Ok(last)
    })
}

/// `crashsim::study::run_scenario` (without CSV) over any master.
pub fn run_scenario(
    m: &dyn Master,
    plan: &Plan,
    scenario: &Scenario,
    work: &mut Work,
) -> Result<Outcome, Error> {
    scenario.validate()?;
    let resolved = resolve(m, plan, scenario, work)?;
    let mut tracker = study::Tracker::new(plan, scenario)?;
    let ov = study::overrides(plan, scenario, resolved.v0, resolved.barrier_distance)?;
    counted(
        m,
        work,
        &ov,
        study::full_run_settings(scenario),
        &mut |t, row| {
            tracker.observe(t, row);
            Ok(())
        },
    )?;
    Ok(tracker.finish(scenario.clone(), resolved))
}
