//! Input derivatives in the FMI 3.0 edition.
//!
//! FMI 3.0 Co-Simulation has no `fmi2SetRealInputDerivatives`. A model that interpolates its
//! inputs (`ModelInfo::can_interpolate_inputs`) therefore declares in its FMI 3.0 edition, for
//! each continuous Real input `u`, one more input `der(u)`: a `<Float64>` whose `derivative`
//! attribute names `u`'s value reference, the first time derivative of `u` over the coming
//! communication step, start 0 (`u` held, what a master that knows nothing of it gets). Setting
//! it is what `fmi2SetRealInputDerivatives` of order 1 is in the FMI 2.0 edition, so a master
//! that sets it gets the FMI 2.0 edition's numbers bit for bit. Their value references follow
//! `time`'s: `time_vr + 1 + k` for the k-th such input of the table.

use super::time_vr;
use crate::vars::{Causality, VarType, Variability, Variable};
use crate::{Model, ValueRef};
use std::sync::OnceLock;

/// One `der(u)` input: the value reference of `u` and the variable `der(u)`.
#[derive(Debug)]
pub struct InputDerivative {
    pub of: ValueRef,
    pub var: Variable,
}

/// The unit of a time derivative of a quantity in `unit` (`m` → `m/s`, `m/s` → `m/s2`,
/// `m/s2` → `m/s3`), if the layer knows it ([`crate::xml::UNITS`]).
fn per_second(unit: &str) -> Option<&'static str> {
    let d = if let Some(base) = unit.strip_suffix("/s2") {
        format!("{base}/s3")
    } else if let Some(base) = unit.strip_suffix("/s") {
        format!("{base}/s2")
    } else {
        format!("{unit}/s")
    };
    crate::xml::UNITS
        .iter()
        .find(|(n, _)| *n == d)
        .map(|(n, _)| *n)
}

fn make(vars: &[Variable]) -> Vec<InputDerivative> {
    vars.iter()
        .enumerate()
        .filter(|(_, v)| {
            v.ty == VarType::Real
                && v.causality == Causality::Input
                && v.variability == Variability::Continuous
        })
        .map(|(vr, v)| {
            let name: &'static str = Box::leak(format!("der({})", v.name).into_boxed_str());
            let description: &'static str = Box::leak(
                format!(
                    "First time derivative of {} over the coming communication step (0: {} is \
                     held); fmi2SetRealInputDerivatives of order 1 in the FMI 2.0 edition",
                    v.name, v.name
                )
                .into_boxed_str(),
            );
            InputDerivative {
                of: vr as ValueRef,
                var: Variable {
                    name,
                    ty: VarType::Real,
                    causality: Causality::Input,
                    variability: Variability::Continuous,
                    initial: None,
                    start: Some(0.0),
                    min: None,
                    max: None,
                    unit: v.unit.and_then(per_second),
                    description,
                },
            }
        })
        .collect()
}

type Slots = [OnceLock<(&'static str, &'static [InputDerivative])>; 16];

/// The `der(u)` inputs of `M`'s FMI 3.0 edition (none unless it interpolates its inputs),
/// made once per model of the binary.
pub fn input_derivatives<M: Model>() -> &'static [InputDerivative] {
    static SLOTS: Slots = [const { OnceLock::new() }; 16];
    let info = M::info();
    if !info.can_interpolate_inputs {
        return &[];
    }
    for slot in &SLOTS {
        let (id, list) = slot.get_or_init(|| {
            (
                info.model_identifier,
                Box::leak(make(M::variables()).into_boxed_slice()),
            )
        });
        if *id == info.model_identifier {
            return list;
        }
    }
    panic!("more than 16 models with input derivatives in one binary")
}

/// The `der(u)` input at value reference `vr`, if there is one.
pub fn input_derivative<M: Model>(vr: ValueRef) -> Option<&'static InputDerivative> {
    let k = vr.checked_sub(time_vr::<M>() + 1)?;
    input_derivatives::<M>().get(k as usize)
}
