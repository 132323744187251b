//! The variable table: the one source of truth for an FMU's interface.
//!
//! A model declares each variable once, as a field of a struct deriving
//! [`Variables`](crate::Variables); the derive builds the table of [`Variable`]s, indexed by value
//! reference. The C-ABI layer, the modelDescription.xml and the documentation tables all come
//! from that table.

/// FMI 2.0 `causality` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

impl Causality {
    pub const fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

/// FMI 2.0 `variability` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub const fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// FMI 2.0 `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

impl Initial {
    pub const fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// The FMI 2.0 base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

impl VarType {
    /// The type's name in an edition: FMI 3.0 calls them Float64, Int32 and Boolean.
    pub const fn name_in(self, edition: crate::instance::Edition) -> &'static str {
        match (edition, self) {
            (crate::instance::Edition::Fmi3, VarType::Real) => "Float64",
            (crate::instance::Edition::Fmi3, VarType::Integer) => "Int32",
            _ => self.as_str(),
        }
    }

    /// The type's FMI 2.0 name.
    pub const fn as_str(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
        }
    }
}

/// One scalar variable. Its value reference is its position in the table.
///
/// Start, min and max are kept as `f64` for every type (an Integer's or Boolean's value is exact
/// in an `f64`); Booleans use 0 and 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variable {
    pub name: &'static str,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` leaves the attribute out (the standard's default applies).
    pub initial: Option<Initial>,
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// SI unit as written in the modelDescription (for example `m/s2`); `None` for dimensionless.
    pub unit: Option<&'static str>,
    pub description: &'static str,
}

impl Variable {
    const fn new(
        name: &'static str,
        ty: VarType,
        causality: Causality,
        variability: Variability,
    ) -> Self {
        Variable {
            name,
            ty,
            causality,
            variability,
            initial: None,
            start: None,
            min: None,
            max: None,
            unit: None,
            description: "",
        }
    }

    /// A fixed Real parameter with its start value and unit.
    pub const fn parameter(name: &'static str, start: f64, unit: &'static str) -> Self {
        let mut v = Self::new(
            name,
            VarType::Real,
            Causality::Parameter,
            Variability::Fixed,
        );
        v.start = Some(start);
        v.initial = Some(Initial::Exact);
        if !unit.is_empty() {
            v.unit = Some(unit);
        }
        v
    }

    /// A fixed Integer parameter.
    pub const fn integer_parameter(name: &'static str, start: i32) -> Self {
        let mut v = Self::new(
            name,
            VarType::Integer,
            Causality::Parameter,
            Variability::Fixed,
        );
        v.start = Some(start as f64);
        v.initial = Some(Initial::Exact);
        v
    }

    /// A fixed Boolean parameter.
    pub const fn boolean_parameter(name: &'static str, start: bool) -> Self {
        let mut v = Self::new(
            name,
            VarType::Boolean,
            Causality::Parameter,
            Variability::Fixed,
        );
        v.start = Some(if start { 1.0 } else { 0.0 });
        v.initial = Some(Initial::Exact);
        v
    }

    /// A continuous Real input with its start value (used until the master sets it).
    pub const fn input(name: &'static str, start: f64, unit: &'static str) -> Self {
        let mut v = Self::new(
            name,
            VarType::Real,
            Causality::Input,
            Variability::Continuous,
        );
        v.start = Some(start);
        if !unit.is_empty() {
            v.unit = Some(unit);
        }
        v
    }

    /// A continuous Real output, calculated by the model.
    pub const fn output(name: &'static str, unit: &'static str) -> Self {
        let mut v = Self::new(
            name,
            VarType::Real,
            Causality::Output,
            Variability::Continuous,
        );
        v.initial = Some(Initial::Calculated);
        if !unit.is_empty() {
            v.unit = Some(unit);
        }
        v
    }

    /// A discrete Real output (changes only at sample instants).
    pub const fn discrete_output(name: &'static str, unit: &'static str) -> Self {
        let mut v = Self::output(name, unit);
        v.variability = Variability::Discrete;
        v
    }

    /// A discrete Boolean output.
    pub const fn boolean_output(name: &'static str) -> Self {
        let mut v = Self::new(
            name,
            VarType::Boolean,
            Causality::Output,
            Variability::Discrete,
        );
        v.initial = Some(Initial::Calculated);
        v
    }

    /// A Real constant (cannot be set).
    pub const fn constant(name: &'static str, value: f64, unit: &'static str) -> Self {
        let mut v = Self::new(name, VarType::Real, Causality::Local, Variability::Constant);
        v.start = Some(value);
        v.initial = Some(Initial::Exact);
        if !unit.is_empty() {
            v.unit = Some(unit);
        }
        v
    }

    /// Allowed range, inclusive (checked at `fmi2ExitInitializationMode` for parameters and on
    /// every set for inputs).
    pub const fn range(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
        self
    }

    /// Lower bound only, inclusive.
    pub const fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }

    /// Upper bound only, inclusive.
    pub const fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }

    /// Human-readable description (unit and source for parameters).
    pub const fn describe(mut self, description: &'static str) -> Self {
        self.description = description;
        self
    }

    /// Whether a master may set this variable in the given phase.
    pub fn settable(&self, after_initialization: bool) -> bool {
        match (self.causality, self.variability) {
            (_, Variability::Constant) => false,
            (Causality::Input, _) => true,
            (Causality::Parameter, Variability::Tunable) => true,
            (Causality::Parameter, _) => !after_initialization,
            (_, _) => {
                !after_initialization
                    && matches!(self.initial, Some(Initial::Exact) | Some(Initial::Approx))
            }
        }
    }

    /// Checks `value` against the declared range; the message names variable, value and range.
    pub fn check_range(&self, value: f64) -> Result<(), String> {
        let below = self.min.is_some_and(|m| value < m);
        let above = self.max.is_some_and(|m| value > m);
        if below || above {
            return Err(format!(
                "{} = {} is outside its allowed range {}",
                self.name,
                value,
                self.range_text()
            ));
        }
        Ok(())
    }

    /// The allowed range as text, for messages and documentation, e.g. `[0, 1e6] m`.
    pub fn range_text(&self) -> String {
        let lo = self.min.map_or("-inf".to_string(), |v| format!("{v}"));
        let hi = self.max.map_or("+inf".to_string(), |v| format!("{v}"));
        match self.unit {
            Some(u) => format!("[{lo}, {hi}] {u}"),
            None => format!("[{lo}, {hi}]"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn range_messages_name_variable_value_and_range() {
        let v = Variable::parameter("mass", 1200.0, "kg").range(1.0, 1e5);
        assert!(v.check_range(1200.0).is_ok());
        let e = v.check_range(-3.0).unwrap_err();
        assert_eq!(e, "mass = -3 is outside its allowed range [1, 100000] kg");
        let e = Variable::parameter("r", 0.3, "m")
            .min(0.01)
            .check_range(0.0)
            .unwrap_err();
        assert!(e.contains("[0.01, +inf] m"), "{e}");
    }

    #[test]
    fn settable_follows_the_standard() {
        let p = Variable::parameter("p", 1.0, "");
        assert!(p.settable(false) && !p.settable(true));
        let i = Variable::input("u", 0.0, "");
        assert!(i.settable(false) && i.settable(true));
        let o = Variable::output("y", "");
        assert!(!o.settable(false) && !o.settable(true));
        let c = Variable::constant("c", 1.0, "");
        assert!(!c.settable(false));
    }
}
