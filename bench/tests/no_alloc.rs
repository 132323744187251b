//! "No heap allocation and no formatting in the fmi2DoStep path when logging is off": the FMI
//! layer's C functions are called in-process (`fmi2cs::ffi::*::<Model>`, the functions that
//! `export_fmu!` exports) with a counting global allocator (bench::alloc, per thread).
//!
//! Formatting goes through `format!` into a `String` (a heap allocation) in this code base, so
//! zero allocations also means no message was formatted.

use bench::alloc;
use fmi2cs::ffi;
use fmi2cs::types::*;
use fmi2cs::vars::VarType;
use fmi2cs::Model;
use std::ffi::CString;

struct Inst<M: Model> {
    c: fmi2Component,
    _m: std::marker::PhantomData<M>,
}

fn vr<M: Model>(name: &str) -> u32 {
    M::variables()
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}")) as u32
}

impl<M: Model> Inst<M> {
    /// Instantiated with NULL callbacks (no logger) and loggingOn = false, parameters set,
    /// initialized.
    fn new(params: &[(&str, f64)]) -> Self {
        let name = CString::new("bench").unwrap();
        let guid = CString::new(fmi2cs::guid::<M>()).unwrap();
        let c = unsafe {
            ffi::instantiate::<M>(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                fmi2False,
                fmi2False,
            )
        };
        assert!(!c.is_null());
        let i = Inst {
            c,
            _m: std::marker::PhantomData,
        };
        assert_eq!(
            ffi::setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status::fmi2OK
        );
        for (n, v) in params {
            let ty = M::variables()[vr::<M>(n) as usize].ty;
            if ty == VarType::Integer {
                i.set_int(n, *v as i32);
            } else {
                i.set_reals(&[vr::<M>(n)], &[*v]);
            }
        }
        assert_eq!(ffi::enter_initialization_mode::<M>(c), fmi2Status::fmi2OK);
        assert_eq!(ffi::exit_initialization_mode::<M>(c), fmi2Status::fmi2OK);
        i
    }

    fn set_int(&self, n: &str, v: i32) {
        let r = [vr::<M>(n)];
        let s = unsafe {
            ffi::set_values::<M, i32>(
                self.c,
                "fmi2SetInteger",
                VarType::Integer,
                r.as_ptr(),
                1,
                &v,
                |x| x as f64,
            )
        };
        assert_eq!(s, fmi2Status::fmi2OK);
    }

    fn set_reals(&self, vrs: &[u32], v: &[f64]) {
        let s = unsafe {
            ffi::set_values::<M, f64>(
                self.c,
                "fmi2SetReal",
                VarType::Real,
                vrs.as_ptr(),
                vrs.len(),
                v.as_ptr(),
                |x| x,
            )
        };
        assert_eq!(s, fmi2Status::fmi2OK);
    }

    fn get_reals(&self, vrs: &[u32], out: &mut [f64]) {
        let s = unsafe {
            ffi::get_values::<M, f64>(
                self.c,
                "fmi2GetReal",
                VarType::Real,
                vrs.as_ptr(),
                vrs.len(),
                out.as_mut_ptr(),
                |x| x,
            )
        };
        assert_eq!(s, fmi2Status::fmi2OK);
    }

    fn derivatives(&self, vrs: &[u32], d: &[f64]) {
        let orders = [1; 64];
        let s = unsafe {
            ffi::set_real_input_derivatives::<M>(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                d.as_ptr(),
            )
        };
        assert_eq!(s, fmi2Status::fmi2OK);
    }

    fn do_step(&self, t: f64, h: f64) {
        assert_eq!(
            ffi::do_step::<M>(self.c, t, h, fmi2True),
            fmi2Status::fmi2OK
        );
    }

    fn real_vrs(causality: fmi2cs::Causality) -> Vec<u32> {
        M::variables()
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == causality && v.ty == VarType::Real)
            .map(|(i, _)| i as u32)
            .collect()
    }
}

impl<M: Model> Drop for Inst<M> {
    fn drop(&mut self) {
        ffi::free_instance::<M>(self.c);
    }
}

/// Allocations made by `steps` doSteps of `h` from the instance's time `*t`.
fn count_do_steps<M: Model>(i: &Inst<M>, t: &mut f64, steps: u32, h: f64) -> u64 {
    let (n, ()) = alloc::counting(|| {
        for _ in 0..steps {
            i.do_step(*t, h);
            *t += h;
        }
    });
    n
}

#[test]
fn abs_do_step_does_not_allocate() {
    for case in 1..=5 {
        let mut t = 0.0;
        let i = Inst::<abs::Abs>::new(&[("case", case as f64)]);
        // Inputs that make the relays switch: wheels slower than the car.
        i.set_reals(
            &[
                vr::<abs::Abs>("v"),
                vr::<abs::Abs>("omega_front"),
                vr::<abs::Abs>("theta"),
            ],
            &[20.0, 40.0, 0.01],
        );
        assert_eq!(
            count_do_steps(&i, &mut t, 5_000, 1e-3),
            0,
            "case {case}, h = 1e-3"
        );
        let i = Inst::<abs::Abs>::new(&[("case", case as f64)]);
        t = 0.0;
        assert_eq!(
            count_do_steps(&i, &mut t, 5_000, 1e-5),
            0,
            "case {case}, h = 1e-5"
        );
    }
}

#[test]
fn vehicle_do_step_does_not_allocate() {
    type V = vehicle::VehicleFmu;
    // Braking hard into a barrier 0.5 m away: slip, contact, rail stages, unloading, rebound.
    let mut t = 0.0;
    let i = Inst::<V>::new(&[("v0", 15.0), ("barrier_distance", 0.5)]);
    i.set_reals(
        &[
            vr::<V>("brake_torque_front"),
            vr::<V>("brake_torque_rear"),
            vr::<V>("suspension_force_front"),
            vr::<V>("suspension_force_rear"),
        ],
        &[3000.0, 1500.0, 2000.0, -2000.0],
    );
    assert_eq!(count_do_steps(&i, &mut t, 600, 1e-3), 0, "h = 1e-3");
    let i = Inst::<V>::new(&[("v0", 15.0), ("barrier_distance", 0.01)]);
    t = 0.0;
    assert_eq!(count_do_steps(&i, &mut t, 5_000, 1e-5), 0, "h = 1e-5");
}

#[test]
fn occupant_do_step_does_not_allocate() {
    type O = occupant::OccupantFmu;
    let inputs = Inst::<O>::real_vrs(fmi2cs::Causality::Input);
    // A car decelerating at 30 g and pitching: the belts load up.
    let mut t = 0.0;
    let i = Inst::<O>::new(&[("v", 15.0)]);
    let mut rate = vec![0.0; inputs.len()];
    rate[vr::<O>("v") as usize - inputs[0] as usize] = -300.0;
    rate[vr::<O>("theta_dot") as usize - inputs[0] as usize] = 5.0;
    i.derivatives(&inputs, &rate);
    assert_eq!(count_do_steps(&i, &mut t, 300, 1e-3), 0, "h = 1e-3");
    assert_eq!(count_do_steps(&i, &mut t, 3_000, 1e-5), 0, "h = 1e-5");
}

/// The rest of a master's communication step (set inputs, input derivatives, get outputs) does
/// not allocate either, for up to 64 values per call (the layer converts on the stack).
#[test]
fn set_get_and_derivatives_do_not_allocate() {
    type O = occupant::OccupantFmu;
    type V = vehicle::VehicleFmu;
    let o = Inst::<O>::new(&[("v", 15.0)]);
    let v = Inst::<V>::new(&[("v0", 15.0)]);
    let (oi, oo) = (
        Inst::<O>::real_vrs(fmi2cs::Causality::Input),
        Inst::<O>::real_vrs(fmi2cs::Causality::Output),
    );
    let (vi, vo) = (
        Inst::<V>::real_vrs(fmi2cs::Causality::Input),
        Inst::<V>::real_vrs(fmi2cs::Causality::Output),
    );
    let (vals, ders) = (vec![1.0; oi.len()], vec![0.5; oi.len()]);
    let mut out = vec![0.0; 64];
    let mut t = 0.0;
    let (n, ()) = alloc::counting(|| {
        for _ in 0..1_000 {
            v.set_reals(&vi, &[100.0, 50.0, 0.0, 0.0]);
            v.do_step(t, 1e-3);
            v.get_reals(&vo, &mut out[..vo.len()]);
            o.set_reals(&oi, &vals);
            o.derivatives(&oi, &ders);
            o.do_step(t, 1e-3);
            o.get_reals(&oo, &mut out[..oo.len()]);
            t += 1e-3;
        }
    });
    assert_eq!(n, 0);
}

/// The counter does count (so the zeros above are not vacuous), also inside the layer: a
/// refused call formats its message.
#[test]
fn the_counter_sees_allocations() {
    let (n, v) = alloc::counting(|| std::hint::black_box(vec![1u8; 10]));
    assert!(n >= 1 && v.len() == 10);
    let i = Inst::<abs::Abs>::new(&[]);
    let (n, s) = alloc::counting(|| ffi::do_step::<abs::Abs>(i.c, 5.0, 1e-3, fmi2True));
    assert_eq!(s, fmi2Status::fmi2Error);
    assert!(n >= 1, "a refused doStep formats its message");
}
