//! The system inside one crash.fmu instance: its loaded FMUs, the co-simulation, the time grid.
//!
//! The inner grid is crashsim's: `t_k = t_start + k·h` with `h = communication_step`, each step
//! `fmi2DoStep(t_k, h)` on every component in Gauss-Seidel order, so the results at the grid's
//! points are those of `crashsim`. An outer step to `T`:
//!
//! 1. if the previous outer step ended between two grid points, the system goes back to the
//!    grid point it saved before its look-ahead (below);
//! 2. it steps along the grid up to the last grid point at or before `T` (to 1e-9 steps);
//! 3. if `T` lies between two grid points, it saves the system (every inner FMU's state), takes
//!    one shorter step to `T` (the look-ahead, whose outputs the outer master reads) and will go
//!    back at the next outer step; an inner FMU that cannot save its state makes the short step
//!    final instead (the grid then resumes at the next grid point, and the results are no longer
//!    crashsim's exactly).
//!
//! The runtime lives in the instance's slot ([`fmi2cs::context::with_slot`]): it is dropped at
//! `fmi2FreeInstance`, and with it the inner instances and the folders the inner FMUs were
//! unpacked into.

use crate::layout::{self, layout};
use crashsim::engine::{logging, Fmus, Overrides, Plan, SavedSystem, Settings, System};
use crashsim::study::Scenario;
use fmi2cs::{Io, VarType};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Arc;

/// A system captured for an FMU state ([`crate::Crash::Saved`]).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Saved {
    system: SavedSystem,
    /// The grid point the system is at (or, after a look-ahead, the one it goes back to).
    k: u64,
    /// The system's time.
    ti: f64,
    /// `ti` is the grid point `k` (no final short step was taken).
    on_grid: bool,
    /// The system at grid point `k` before a look-ahead to `ti`.
    lookahead: Option<SavedSystem>,
    start: f64,
    v0: f64,
    barrier_distance: f64,
    /// The row column of each output of the layout.
    columns: Vec<Option<usize>>,
}

impl Saved {
    pub(crate) fn check(&self) -> Result<(), String> {
        if !(self.ti.is_finite() && self.start.is_finite()) {
            return Err("the FMU state has a time that is not finite".to_string());
        }
        Ok(())
    }

    pub(crate) fn write_outputs(&self, io: &mut Io) {
        write_row(
            io,
            &self.system.curr,
            &self.columns,
            self.v0,
            self.barrier_distance,
        );
    }
}

/// The loaded system of one instance.
pub struct Runtime {
    /// The running system (it owns its plan, which `plan` shares).
    system: Option<System>,
    plan: Arc<Plan>,
    /// The parameter values (and start time) it was built from.
    key: Vec<u64>,
    start: f64,
    h: f64,
    k: u64,
    ti: f64,
    on_grid: bool,
    lookahead: Option<SavedSystem>,
    /// Which inner FMUs can save their state (all: look-ahead and FMU states possible).
    can_save: Vec<bool>,
    stepped: bool,
    v0: f64,
    barrier_distance: f64,
    /// For each output of the layout, its column in the system's rows (None: the component's
    /// FMU, a replacement, lacks it; crash.fmu reports 0).
    columns: Vec<Option<usize>>,
}

// SAFETY: the runtime is only used within calls of its own instance, which FMI 2.0 allows from one
// thread at a time; the inner instances are FMU instances, which follow the same rule.
unsafe impl Send for Runtime {}

/// Runs `f` on the instance's runtime.
pub fn with_runtime<R>(f: impl FnOnce(&mut Runtime) -> Result<R, String>) -> Result<R, String> {
    clear_last_error();
    fmi2cs::context::with_slot(|slot| {
        match slot.as_mut().and_then(|b| b.downcast_mut::<Runtime>()) {
            Some(rt) => f(rt),
            None => Err("the system is not loaded (no fmi2ExitInitializationMode yet)".to_string()),
        }
    })
    .unwrap_or_else(|| Err("crash.fmu called outside an FMI call".to_string()))
}

/// The parameter values a runtime depends on: every parameter's bits, masked where the runtime
/// writes them back (the resolved v0 and barrier distance with the search on), and the start
/// time.
fn key_of(io: &Io, start: f64) -> Vec<u64> {
    let l = layout();
    let search = io.boolean(layout::SEARCH_INITIAL_SPEED as u32);
    let mut key: Vec<u64> = (0..layout::SYSTEM.len())
        .map(|vr| io.real(vr as u32).to_bits())
        .collect();
    for p in &l.parameters {
        let resolved = p.component_name == "vehicle" && matches!(p.name, "v0" | "barrier_distance");
        key.push(if search && resolved {
            0
        } else {
            io.real(p.vr as u32).to_bits()
        });
    }
    key.push(start.to_bits());
    key
}

/// The folder of the resources: FMI 2.0's `fmuResourceLocation` (a `file:` URI,
/// percent-encoded: [`crate::uri`]) or FMI 3.0's `resourcePath` (an absolute path, as given).
fn resource_folder() -> Result<PathBuf, String> {
    let fmi3 = fmi2cs::context::edition() == Some(fmi2cs::instance::Edition::Fmi3);
    let (what, call) = if fmi3 {
        ("resourcePath", "fmi3InstantiateCoSimulation")
    } else {
        ("fmuResourceLocation", "fmi2Instantiate")
    };
    let given = fmi2cs::context::resource_location().ok_or_else(|| {
        format!("no {what} was given to {call}: crash.fmu needs its resources/ folder")
    })?;
    let path = if fmi3 {
        let path = PathBuf::from(&given);
        if !path.is_absolute() {
            return Err(format!("resourcePath = {given:?} is not an absolute path"));
        }
        path
    } else {
        crate::uri::path_of(&given)?
    };
    if !path.join("SystemStructure.ssd").is_file() {
        return Err(format!(
            "{what} {given:?}: {} holds no SystemStructure.ssd",
            path.display()
        ));
    }
    Ok(path)
}

/// What crash.fmu reads of a component's FMU from its modelDescription.xml (without unpacking
/// the rest).
struct Interface {
    model_identifier: String,
    /// (name, causality) of every variable.
    vars: Vec<(String, String)>,
    /// `canGetAndSetFMUstate` and `canSerializeFMUstate`.
    can_serialize_state: bool,
}

/// The [`Interface`] of the FMU at `path`.
fn interface_of(path: &std::path::Path) -> Result<Interface, String> {
    let what = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let file = std::fs::File::open(path).map_err(|e| what(&e))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| what(&e))?;
    let mut xml = String::new();
    std::io::Read::read_to_string(
        &mut zip.by_name("modelDescription.xml").map_err(|e| what(&e))?,
        &mut xml,
    )
    .map_err(|e| what(&e))?;
    let md = crashsim::engine::md::ModelDescription::parse(&xml)
        .map_err(|e| what(&format!("modelDescription.xml: {e}")))?;
    Ok(Interface {
        can_serialize_state: md.can_get_and_set_fmu_state && md.can_serialize_fmu_state,
        model_identifier: md.model_identifier,
        vars: md.vars.into_iter().map(|v| (v.name, v.causality)).collect(),
    })
}

/// A parameter value of crash.fmu as a scenario's JSON value.
fn json_value(ty: VarType, x: f64) -> serde_json::Value {
    match ty {
        VarType::Real => serde_json::Number::from_f64(x)
            .map(serde_json::Value::Number)
            .unwrap_or(serde_json::Value::Null),
        VarType::Integer => serde_json::Value::from(x as i64),
        VarType::Boolean => serde_json::Value::Bool(x != 0.0),
    }
}

/// A crashsim error as crash.fmu reports it, with the last error an inner FMU logged on this
/// thread if the error does not say it already (crashsim's instance calls add it themselves).
fn err(e: crashsim::Error) -> String {
    match logging::take_last_error() {
        Some(m) if !e.0.contains(&m) => format!("{} ({m})", e.0),
        _ => e.0,
    }
}

fn clear_last_error() {
    logging::clear_last_error();
}

impl Runtime {
    /// Makes sure the instance holds a runtime built from `io` (reusing one built from the same
    /// values that has not stepped yet: the layer builds the model at every read of an output
    /// during initialization). With `resolved`, v0 and the barrier distance are those (no
    /// search).
    pub fn ensure(io: &Io, start: f64, resolved: Option<(f64, f64)>) -> Result<(), String> {
        let key = key_of(io, start);
        clear_last_error();
        fmi2cs::context::with_slot(|slot| {
            if let Some(rt) = slot.as_mut().and_then(|b| b.downcast_mut::<Runtime>()) {
                if rt.key == key && !rt.stepped {
                    return Ok(());
                }
            }
            // The old system goes before the new one loads.
            *slot = None;
            let rt = Runtime::build(io, start, key, resolved)?;
            *slot = Some(Box::new(rt));
            Ok(())
        })
        .unwrap_or_else(|| Err("crash.fmu called outside an FMI call".to_string()))
    }

    /// Puts a saved system back (into this instance's runtime, built again if it is not the
    /// one the state was taken with).
    pub fn restore(io: &Io, s: &Saved) -> Result<(), String> {
        let key = key_of(io, s.start);
        let same = with_runtime(|rt| Ok(rt.key == key)).unwrap_or(false);
        if !same {
            Self::ensure(io, s.start, Some((s.v0, s.barrier_distance)))?;
        }
        with_runtime(|rt| {
            let system = rt.system.as_mut().expect("a built runtime has a system");
            system
                .restore(&s.system)
                .map_err(|e| format!("fmi2SetFMUstate: {e}"))?;
            rt.k = s.k;
            rt.ti = s.ti;
            rt.on_grid = s.on_grid;
            rt.lookahead = s.lookahead.clone();
            rt.v0 = s.v0;
            rt.barrier_distance = s.barrier_distance;
            rt.stepped = true;
            Ok(())
        })
    }

    fn build(
        io: &Io,
        start: f64,
        key: Vec<u64>,
        resolved: Option<(f64, f64)>,
    ) -> Result<Runtime, String> {
        let l = layout();
        let dir = resource_folder()?;
        let mut system = crashsim::engine::ssd::System::read(&dir).map_err(err)?;
        let mut replaced = vec![false; l.components.len()];
        let mut can_save = vec![false; l.components.len()];
        for (ci, name) in l.components.iter().enumerate() {
            let Some(c) = system.components.iter().find(|c| c.name == *name) else {
                return Err(format!(
                    "resources/SystemStructure.ssd has no component {name}"
                ));
            };
            let Interface {
                model_identifier: identifier,
                vars,
                can_serialize_state,
            } = interface_of(&c.fmu)?;
            can_save[ci] = can_serialize_state;
            let same = identifier == l.model_identifiers[ci]
                && vars.len() == l.interfaces[ci].len()
                && l.interfaces[ci].iter().all(|(n, causality)| {
                    vars.iter().any(|(m, k)| m == n && k == causality.as_str())
                });
            if !same {
                let path = c.fmu.clone();
                fmi2cs::context::warning(&format!(
                    "component {name}: resources/{} is not the FMU crash.fmu was built with (modelIdentifier {}): it runs under the rules of crashsim --controller (the connections' variables must exist; bindings and parameters it lacks are skipped)",
                    path.file_name().and_then(|f| f.to_str()).unwrap_or("?"),
                    identifier
                ));
                system.replace_fmu(name, &path).map_err(err)?;
                replaced[ci] = true;
            }
        }
        let plan = Arc::new(Plan::new(&system).map_err(err)?);
        let search = io.boolean(layout::SEARCH_INITIAL_SPEED as u32);
        let h = io.real(layout::COMMUNICATION_STEP as u32);
        let ctrl = plan.component("controller").map_err(err)?;
        let case_param = l.parameter("controller", "case").expect("abs has a case");
        let case = io.integer(case_param.vr as u32);
        if plan.fmus[ctrl].var("case").is_none() {
            fmi2cs::context::warning(&format!(
                "the controller {} has no parameter case: controller.case = {case} is not applied (it runs its own control law)",
                plan.fmus[ctrl].model_identifier
            ));
        }
        // Every other parameter whose value differs from crash.fmu's start (the SSD's binding
        // or the component's start, which the plan already sets) is a scenario parameter.
        let mut parameters: BTreeMap<String, BTreeMap<String, serde_json::Value>> = BTreeMap::new();
        let (mut v0, mut barrier) = (f64::NAN, f64::NAN);
        for p in &l.parameters {
            let x = io.real(p.vr as u32);
            match (p.component_name, p.name) {
                ("vehicle", "v0") => v0 = x,
                ("vehicle", "barrier_distance") => barrier = x,
                ("controller", "case") => {}
                (c, n) => {
                    if x.to_bits() == p.start.to_bits() {
                        continue;
                    }
                    let i = plan.component(c).map_err(err)?;
                    if plan.fmus[i].var(n).is_none() {
                        fmi2cs::context::warning(&format!(
                            "{c}.{n} = {x} is not applied: the component's FMU {} has no parameter {n}",
                            plan.fmus[i].model_identifier
                        ));
                        continue;
                    }
                    parameters
                        .entry(c.to_string())
                        .or_default()
                        .insert(n.to_string(), json_value(p.ty, x));
                }
            }
        }
        let scenario = Scenario {
            id: "crash_fmu".to_string(),
            title: "crash.fmu".to_string(),
            case,
            impact_speed: io.real(layout::IMPACT_SPEED as u32),
            precrash_time: io.real(layout::PRECRASH_TIME as u32),
            after_impact: 0.0,
            communication_step: h,
            parameters,
        };
        if let Some((v, b)) = resolved {
            (v0, barrier) = (v, b);
        } else if search {
            for (n, x, s) in [
                ("v0", v0, l.parameter("vehicle", "v0")),
                (
                    "barrier_distance",
                    barrier,
                    l.parameter("vehicle", "barrier_distance"),
                ),
            ] {
                if s.is_some_and(|s| s.start.to_bits() != x.to_bits()) {
                    fmi2cs::context::warning(&format!(
                        "vehicle.{n} = {x} is not used: search_initial_speed is true, so the search sets it"
                    ));
                }
            }
            scenario.validate().map_err(|e| {
                format!(
                    "{} (crash.fmu's parameters: case = controller.case, impact_speed, precrash_time, communication_step)",
                    e.0
                )
            })?;
            let r = crashsim::study::resolve(&plan, &scenario, &mut Fmus).map_err(err)?;
            fmi2cs::context::info(&format!(
                "initial-speed search: vehicle.v0 = {} m/s, vehicle.barrier_distance = {} m (impact at {} m/s, {} iterations)",
                r.v0, r.barrier_distance, r.impact_speed, r.iterations
            ));
            (v0, barrier) = (r.v0, r.barrier_distance);
        }
        let overrides: Overrides =
            crashsim::study::overrides(&plan, &scenario, v0, barrier).map_err(err)?;
        let settings = Settings {
            start,
            stop: start,
            step: h,
            input_derivatives: true,
        };
        let stop = fmi2cs::context::stop_time();
        let mut sys =
            System::new(Arc::clone(&plan), &overrides, settings, stop, &mut Fmus).map_err(err)?;
        sys.initialize(start).map_err(err)?;
        let columns = l
            .outputs
            .iter()
            .map(|o| plan.column(o.component_name, o.name).ok())
            .collect::<Vec<_>>();
        for (o, c) in l.outputs.iter().zip(&columns) {
            if c.is_none() {
                fmi2cs::context::warning(&format!(
                    "{}.{}: the component's FMU has no such output; crash.fmu reports 0",
                    o.component_name, o.name
                ));
            }
        }
        // Per component of the plan (SSD order, which is the layout's).
        let can_save: Vec<bool> = plan
            .names
            .iter()
            .map(|n| {
                l.components
                    .iter()
                    .position(|c| c == n)
                    .is_some_and(|i| can_save[i])
            })
            .collect();
        Ok(Runtime {
            system: Some(sys),
            plan,
            key,
            start,
            h,
            k: 0,
            ti: start,
            on_grid: true,
            lookahead: None,
            can_save,
            stepped: false,
            v0,
            barrier_distance: barrier,
            columns,
        })
    }

    /// One outer step from `t` to `t + h_outer` (see the module documentation).
    pub fn step(&mut self, t: f64, h_outer: f64) -> Result<(), String> {
        self.stepped = true;
        let system = self.system.as_mut().expect("a built runtime has a system");
        let target = t + h_outer;
        let eps = 1e-9 * self.h;
        if let Some(s) = self.lookahead.take() {
            system.restore(&s).map_err(err)?;
            self.ti = self.start + self.k as f64 * self.h;
            self.on_grid = true;
        }
        loop {
            let next = self.start + (self.k + 1) as f64 * self.h;
            if next > target + eps {
                break;
            }
            if self.on_grid {
                let tk = self.start + self.k as f64 * self.h;
                system.step(tk, self.h).map_err(err)?;
            } else {
                system.step(self.ti, next - self.ti).map_err(err)?;
            }
            self.k += 1;
            self.ti = next;
            self.on_grid = true;
        }
        let rest = target - self.ti;
        if rest > eps {
            if self.can_save.iter().all(|&c| c) && self.on_grid {
                self.lookahead = Some(system.save().map_err(err)?);
                system.step(self.ti, rest).map_err(err)?;
            } else {
                system.step(self.ti, rest).map_err(err)?;
                self.on_grid = false;
            }
            self.ti = target;
        }
        Ok(())
    }

    /// Every output into `io`, and the resolved v0 and barrier distance into their parameters.
    pub fn write_outputs(&self, io: &mut Io) {
        let row = self.system.as_ref().expect("built").outputs();
        write_row(io, row, &self.columns, self.v0, self.barrier_distance);
    }

    /// The system captured for an FMU state.
    pub fn save(&mut self) -> Result<Saved, String> {
        if !self.can_save.iter().all(|&c| c) {
            let names: Vec<&str> = self
                .can_save
                .iter()
                .zip(&self.plan.names)
                .filter(|(c, _)| !**c)
                .map(|(_, n)| n.as_str())
                .collect();
            return Err(format!(
                "the component FMU of {} cannot get and serialize its state",
                names.join(", ")
            ));
        }
        let system = self.system.as_mut().expect("built").save().map_err(err)?;
        Ok(Saved {
            system,
            k: self.k,
            ti: self.ti,
            on_grid: self.on_grid,
            lookahead: self.lookahead.clone(),
            start: self.start,
            v0: self.v0,
            barrier_distance: self.barrier_distance,
            columns: self.columns.clone(),
        })
    }
}

fn write_row(io: &mut Io, row: &[f64], columns: &[Option<usize>], v0: f64, barrier: f64) {
    let l = layout();
    for (o, c) in l.outputs.iter().zip(columns) {
        io.set_real(
            o.vr as u32,
            c.and_then(|c| row.get(c).copied()).unwrap_or(0.0),
        );
    }
    if let Some(p) = l.parameter("vehicle", "v0") {
        io.set_real(p.vr as u32, v0);
    }
    if let Some(p) = l.parameter("vehicle", "barrier_distance") {
        io.set_real(p.vr as u32, barrier);
    }
}

/// The inner FMUs' messages, passed on to the outer master's logger.
fn forward(level: log::Level, msg: &str) {
    match level {
        log::Level::Error => fmi2cs::context::error(msg),
        log::Level::Warn => fmi2cs::context::warning(msg),
        _ => fmi2cs::context::info(msg),
    };
}

/// Installs crashsim's logger forwarding to the outer master's (once per process, before
/// crashsim would install it writing to stderr).
pub fn install_logger() {
    logging::init_forwarding(forward);
}
