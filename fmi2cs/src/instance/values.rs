//! Getting and setting values: value-reference, type, causality, NaN and range checks.

use super::{allowed, CallResult, Edition, Instance, State};
use crate::vars::{Causality, VarType, Variable};
use crate::{Model, ValueRef};

impl<M: Model> Instance<M> {
    // ---- get and set -------------------------------------------------------------------------

    /// The variable behind `vr`, of type `ty`. An FMI 3.0 instance also has the independent
    /// variable `time`, at the value reference after the table's ([`crate::fmi3::TIME`]), and
    /// after it the `der(u)` inputs of a model that interpolates its inputs
    /// ([`crate::fmi3::input_derivatives`]).
    pub(crate) fn variable(
        &self,
        call: &str,
        vr: ValueRef,
        ty: VarType,
    ) -> CallResult<&'static Variable> {
        let table = M::variables();
        let fmi3 = self.edition() == Edition::Fmi3;
        let time = (fmi3 && vr as usize == table.len()).then_some(&crate::fmi3::TIME);
        let der = fmi3
            .then(|| crate::fmi3::input_derivative::<M>(vr).map(|d| &d.var))
            .flatten();
        let ed = self.edition();
        match table.get(vr as usize).or(time).or(der) {
            Some(v) if v.ty == ty => Ok(v),
            Some(v) => Err(self.error(&format!(
                "{call}: value reference {vr} is {} of type {}, not {}",
                v.name,
                v.ty.name_in(ed),
                ty.name_in(ed)
            ))),
            None => Err(self.error(&format!(
                "{call}: unknown value reference {vr} (this FMU has 0..{}{})",
                table.len().saturating_sub(1),
                match (self.edition(), crate::fmi3::input_derivatives::<M>().len()) {
                    (super::Edition::Fmi2, _) => String::new(),
                    (super::Edition::Fmi3, 0) => format!(" and {} for time", table.len()),
                    (super::Edition::Fmi3, k) => format!(
                        ", {} for time and {}..{} for the input derivatives",
                        table.len(),
                        table.len() + 1,
                        table.len() + k
                    ),
                }
            ))),
        }
    }

    /// The input whose derivative the FMI 3.0 `der(u)` input at `vr` is (known to be one).
    fn derivative_of(vr: ValueRef) -> ValueRef {
        crate::fmi3::input_derivative::<M>(vr)
            .expect("checked by Instance::variable")
            .of
    }

    /// During initialization, outputs are calculated from the current parameters and inputs.
    fn refresh_initial_outputs(&mut self, call: &str) -> CallResult {
        if self.snap.state == State::InitializationMode {
            let model = self.build_model(call)?;
            model.outputs(&mut self.snap.io);
        }
        Ok(())
    }

    /// `fmi2GetReal` / `fmi2GetInteger` / `fmi2GetBoolean`: values go to `out` through `put`.
    pub fn get(
        &mut self,
        call: &str,
        ty: VarType,
        vrs: &[ValueRef],
        mut put: impl FnMut(usize, f64),
    ) -> CallResult {
        self.check_state(call, allowed::GET)?;
        let mut reads_calculated = false;
        for &vr in vrs {
            let var = self.variable(call, vr, ty)?;
            reads_calculated |= matches!(
                var.causality,
                Causality::Output | Causality::CalculatedParameter
            );
        }
        if reads_calculated {
            self.refresh_initial_outputs(call)?;
        }
        let n = M::variables().len();
        for (i, &vr) in vrs.iter().enumerate() {
            // Only an FMI 3.0 instance got past `variable` with the value reference of time or
            // of a `der(u)` input.
            let value = match (vr as usize).cmp(&n) {
                std::cmp::Ordering::Less => self.snap.io.raw(vr as usize),
                std::cmp::Ordering::Equal => self.snap.time,
                std::cmp::Ordering::Greater => self.snap.io.derivative(Self::derivative_of(vr)),
            };
            put(i, value);
        }
        Ok(())
    }

    /// `fmi2SetReal` / `fmi2SetInteger` / `fmi2SetBoolean`. All values are checked before any is
    /// written, so a refused call leaves every value as it was.
    pub fn set(&mut self, call: &str, ty: VarType, vrs: &[ValueRef], values: &[f64]) -> CallResult {
        self.check_state(call, allowed::SET)?;
        let after_init = self.snap.state == State::StepComplete;
        for (&vr, &value) in vrs.iter().zip(values) {
            let var = self.variable(call, vr, ty)?;
            if !var.settable(after_init) {
                let why = match (var.causality, var.variability) {
                    (_, crate::Variability::Constant) => "it is a constant".to_string(),
                    (Causality::Parameter, _) => format!(
                        "it is a {} parameter and the instance is in state {} (set parameters before {})",
                        var.variability.as_str(),
                        self.state_name(),
                        self.call_name("fmi2ExitInitializationMode", "fmi3ExitInitializationMode")
                    ),
                    (c, _) => format!("its causality is {}", c.as_str()),
                };
                return Err(
                    self.error(&format!("{call}: cannot set {} (vr {vr}): {why}", var.name))
                );
            }
            if !value.is_finite() {
                return Err(self.error(&format!(
                    "{call}: {} = {value} is not a finite number",
                    var.name
                )));
            }
            if var.causality == Causality::Input {
                if let Err(e) = var.check_range(value) {
                    return Err(self.error(&format!("{call}: {e}")));
                }
            }
        }
        let n = M::variables().len();
        for (&vr, &value) in vrs.iter().zip(values) {
            if vr as usize > n {
                // A `der(u)` input of the FMI 3.0 edition (checked by `variable`).
                self.snap
                    .io
                    .set_derivative(Self::derivative_of(vr) as usize, value);
            } else {
                self.snap.io.set_raw(vr as usize, value);
            }
        }
        Ok(())
    }

    pub fn set_input_derivatives(
        &mut self,
        vrs: &[ValueRef],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult {
        let call = "fmi2SetRealInputDerivatives";
        self.check_state(call, allowed::SET_INPUT_DERIVATIVES)?;
        if !M::info().can_interpolate_inputs && !vrs.is_empty() {
            return Err(self.error(&format!(
                "{call}: this FMU does not interpolate inputs (canInterpolateInputs=\"false\")"
            )));
        }
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let var = self.variable(call, vr, VarType::Real)?;
            if var.causality != Causality::Input {
                return Err(self.error(&format!(
                    "{call}: {} (vr {vr}) is not an input (causality {})",
                    var.name,
                    var.causality.as_str()
                )));
            }
            if order != 1 {
                return Err(self.error(&format!(
                    "{call}: derivative order {order} for {} is not supported (only order 1)",
                    var.name
                )));
            }
            if !value.is_finite() {
                return Err(self.error(&format!(
                    "{call}: derivative of {} = {value} is not finite",
                    var.name
                )));
            }
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            self.snap.io.set_derivative(vr as usize, value);
        }
        Ok(())
    }
}
