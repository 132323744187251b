//! The one reader of a Co-Simulation FMU's `modelDescription.xml`, FMI 2.0 or 3.0: the
//! master's ([`super::Fmu`]), crash.fmu's (a component's interface, read from its zip) and the
//! conformance suite's.
//!
//! It is parsed as XML (any layout, attribute order, quoting, entities and comments) and is as
//! lenient as an importer must be with what the standard makes optional (no
//! `<DefaultExperiment>`, String and Enumeration variables), but it refuses what is malformed: a
//! missing required attribute, a number or boolean that is not one, two elements where the
//! schema allows one. Every error names the element, the attribute and the value. An FMI 3.0
//! description is read into the same facts: `Float64`, `Int32` and `Boolean` variables as Real,
//! Integer and Boolean, the `instantiationToken` as the GUID; variables of the other FMI 3 types
//! and array variables are refused, naming them, since the master cannot drive them.

/// The FMI version of a model description (`fmiVersion`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmiVersion {
    V2,
    V3,
}

/// FMI 2.0 base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ty {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl Ty {
    const ALL: [Ty; 5] = [
        Ty::Real,
        Ty::Integer,
        Ty::Boolean,
        Ty::String,
        Ty::Enumeration,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Ty::Real => "Real",
            Ty::Integer => "Integer",
            Ty::Boolean => "Boolean",
            Ty::String => "String",
            Ty::Enumeration => "Enumeration",
        }
    }
}

/// One `<ScalarVariable>`.
#[derive(Clone, Debug, PartialEq)]
pub struct Var {
    pub name: String,
    pub vr: u32,
    pub ty: Ty,
    /// `parameter`, `input`, `output`, ... (`local` where the attribute is absent).
    pub causality: String,
    /// `constant`, `fixed`, ... (`continuous` where the attribute is absent).
    pub variability: String,
    /// The `start` of a Real, Integer, Enumeration (as a number) or Boolean (0 or 1).
    pub start: Option<f64>,
    /// The `unit` of a Real.
    pub unit: Option<String>,
    /// The `min` and `max` of a Real, Integer or Enumeration.
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// The `derivative` of a Real: the value reference of the variable this one is the time
    /// derivative of (an FMI 3.0 input `der(u)` carries the derivative of input `u`).
    pub derivative: Option<u32>,
}

impl Var {
    pub fn is_input(&self) -> bool {
        self.causality == "input"
    }
    pub fn is_output(&self) -> bool {
        self.causality == "output"
    }
    pub fn is_parameter(&self) -> bool {
        self.causality == "parameter"
    }
}

/// `<DefaultExperiment>`: each attribute is optional.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// What the project reads of a Co-Simulation FMU's model description.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelDescription {
    pub fmi_version: FmiVersion,
    /// FMI 2.0's `guid`, FMI 3.0's `instantiationToken`.
    pub guid: String,
    pub model_identifier: String,
    pub can_interpolate_inputs: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub default_experiment: Option<DefaultExperiment>,
    pub vars: Vec<Var>,
}

type Node<'a, 'i> = roxmltree::Node<'a, 'i>;

fn attr<'a>(n: Node<'a, '_>, name: &str) -> Result<&'a str, String> {
    n.attribute(name)
        .ok_or_else(|| format!("<{}> has no attribute {name}", n.tag_name().name()))
}

/// An `xs:boolean` attribute, `false` where it is absent.
fn flag(n: Node, name: &str) -> Result<bool, String> {
    n.attribute(name).map_or(Ok(false), |v| xs_bool(n, name, v))
}

fn xs_bool(n: Node, name: &str, value: &str) -> Result<bool, String> {
    match value.trim() {
        "true" | "1" => Ok(true),
        "false" | "0" => Ok(false),
        _ => Err(format!(
            "<{} {name}=\"{value}\">: not a boolean (allowed: true, false, 1, 0)",
            n.tag_name().name()
        )),
    }
}

/// An optional numeric attribute; present but not a number is an error.
fn number(n: Node, name: &str) -> Result<Option<f64>, String> {
    n.attribute(name)
        .map(|v| {
            v.trim()
                .parse()
                .map_err(|_| format!("<{} {name}=\"{v}\">: not a number", n.tag_name().name()))
        })
        .transpose()
}

/// The child element `name` of `parent`, if there is one; two are an error.
fn optional_child<'a, 'i>(
    parent: Node<'a, 'i>,
    name: &str,
) -> Result<Option<Node<'a, 'i>>, String> {
    let mut found = parent.children().filter(|n| n.has_tag_name(name));
    match (found.next(), found.next()) {
        (n, None) => Ok(n),
        (Some(_), Some(_)) => Err(format!(
            "<{}> has more than one <{name}> element",
            parent.tag_name().name()
        )),
        (None, Some(_)) => unreachable!("a second match without a first"),
    }
}

fn child<'a, 'i>(parent: Node<'a, 'i>, name: &str) -> Result<Node<'a, 'i>, String> {
    optional_child(parent, name)?
        .ok_or_else(|| format!("<{}> has no <{name}> element", parent.tag_name().name()))
}

/// The unit of each declared type with one, by the type's name.
type Units = std::collections::HashMap<String, String>;

/// The units of `<TypeDefinitions>`: FMI 2.0's `<SimpleType name><Real unit/>`, FMI 3.0's
/// `<Float64Type name unit/>` (and `Float32Type`).
fn declared_units(root: Node) -> Result<Units, String> {
    let Some(defs) = optional_child(root, "TypeDefinitions")? else {
        return Ok(Units::new());
    };
    let mut units = Units::new();
    for t in defs.children().filter(|n| n.is_element()) {
        let unit = match t.tag_name().name() {
            "SimpleType" => t
                .children()
                .find(|n| n.has_tag_name("Real"))
                .and_then(|r| r.attribute("unit")),
            "Float64Type" | "Float32Type" => t.attribute("unit"),
            _ => None,
        };
        if let Some(u) = unit {
            units.insert(attr(t, "name")?.to_string(), u.to_string());
        }
    }
    Ok(units)
}

impl Var {
    /// An FMI 2.0 `<ScalarVariable>` with its type element.
    fn parse(sv: Node, units: &Units) -> Result<Var, String> {
        let name = attr(sv, "name")?;
        let ctx = |e: String| format!("ScalarVariable \"{name}\": {e}");
        let allowed = || {
            let names: Vec<String> = Ty::ALL.iter().map(|t| format!("<{}>", t.name())).collect();
            names.join(", ")
        };
        let te = sv
            .children()
            .find(|n| n.is_element() && !n.has_tag_name("Annotations"))
            .ok_or_else(|| ctx(format!("no type element (one of {})", allowed())))?;
        let tag = te.tag_name().name();
        let ty = Ty::ALL
            .into_iter()
            .find(|t| t.name() == tag)
            .ok_or_else(|| {
                ctx(format!(
                    "type <{tag}> is not an FMI 2.0 type (allowed: {})",
                    allowed()
                ))
            })?;
        Var::of(sv, te, ty, "continuous", units).map_err(ctx)
    }

    /// An FMI 3.0 variable element (`<Float64>`, `<Int32>`, ...), which holds its attributes.
    fn parse3(v: Node, units: &Units) -> Result<Var, String> {
        let tag = v.tag_name().name();
        let name = attr(v, "name")?;
        let ctx = |e: String| format!("<{tag}> variable \"{name}\": {e}");
        let ty = match tag {
            "Float64" => Ty::Real,
            "Int32" => Ty::Integer,
            "Boolean" => Ty::Boolean,
            "String" => Ty::String,
            "Enumeration" => Ty::Enumeration,
            _ => {
                return Err(ctx(
                    "this master drives only <Float64>, <Int32>, <Boolean>, <String> and \
                     <Enumeration> variables"
                        .into(),
                ))
            }
        };
        if v.children().any(|n| n.has_tag_name("Dimension")) {
            return Err(ctx(
                "an array variable (<Dimension>): this master drives scalars only".into(),
            ));
        }
        let variability = if ty == Ty::Real {
            "continuous"
        } else {
            "discrete"
        };
        Var::of(v, v, ty, variability, units).map_err(ctx)
    }

    /// The variable of element `sv` whose values (start, unit, range) are on element `te`; a
    /// Real without a `unit` of its own has its declared type's (`declaredType`, `units`).
    fn of(sv: Node, te: Node, ty: Ty, variability: &str, units: &Units) -> Result<Var, String> {
        let vr_text = attr(sv, "valueReference")?;
        let vr = vr_text.trim().parse().map_err(|_| {
            format!(
                "valueReference = \"{vr_text}\" is not an unsigned 32-bit integer (0..={})",
                u32::MAX
            )
        })?;
        let start = match (ty, te.attribute("start")) {
            (Ty::Boolean, Some(s)) => Some(xs_bool(te, "start", s)? as u8 as f64),
            (Ty::String, _) => None,
            _ => number(te, "start")?,
        };
        let range = |a: &str| match ty {
            Ty::Real | Ty::Integer | Ty::Enumeration => number(te, a),
            Ty::Boolean | Ty::String => Ok(None),
        };
        Ok(Var {
            name: attr(sv, "name")?.to_string(),
            vr,
            ty,
            causality: sv.attribute("causality").unwrap_or("local").to_string(),
            variability: sv
                .attribute("variability")
                .unwrap_or(variability)
                .to_string(),
            start,
            unit: (ty == Ty::Real)
                .then(|| {
                    te.attribute("unit").map(str::to_string).or_else(|| {
                        te.attribute("declaredType")
                            .and_then(|t| units.get(t).cloned())
                    })
                })
                .flatten(),
            min: range("min")?,
            max: range("max")?,
            derivative: match ty {
                Ty::Real => te
                    .attribute("derivative")
                    .map(|d| {
                        d.trim()
                            .parse()
                            .map_err(|_| format!("derivative = \"{d}\" is not a value reference"))
                    })
                    .transpose()?,
                _ => None,
            },
        })
    }
}

impl ModelDescription {
    /// The FMI 3.0 inputs that carry another input's first time derivative (an input whose
    /// `derivative` names an input): `(vr of u, vr of der(u))`.
    pub fn input_derivatives(&self) -> Vec<(u32, u32)> {
        self.vars
            .iter()
            .filter(|d| d.is_input())
            .filter_map(|d| {
                let of = d.derivative?;
                self.vars
                    .iter()
                    .any(|u| u.vr == of && u.is_input() && u.ty == Ty::Real)
                    .then_some((of, d.vr))
            })
            .collect()
    }

    /// Reads a modelDescription.xml of a Co-Simulation FMU. `Err` names what is missing or
    /// malformed.
    pub fn parse(xml: &str) -> Result<ModelDescription, String> {
        let doc =
            roxmltree::Document::parse(xml).map_err(|e| format!("not well-formed XML: {e}"))?;
        let root = doc.root_element();
        if !root.has_tag_name("fmiModelDescription") {
            return Err(format!(
                "the root element is <{}>, not <fmiModelDescription>",
                root.tag_name().name()
            ));
        }
        let cs = child(root, "CoSimulation")?;
        let default_experiment = optional_child(root, "DefaultExperiment")?
            .map(|de| -> Result<DefaultExperiment, String> {
                Ok(DefaultExperiment {
                    start_time: number(de, "startTime")?,
                    stop_time: number(de, "stopTime")?,
                    tolerance: number(de, "tolerance")?,
                    step_size: number(de, "stepSize")?,
                })
            })
            .transpose()?;
        let version = attr(root, "fmiVersion")?;
        let units = declared_units(root)?;
        let variables = child(root, "ModelVariables")?;
        match version.trim().split('.').next() {
            Some("2") => Ok(ModelDescription {
                fmi_version: FmiVersion::V2,
                guid: attr(root, "guid")?.to_string(),
                model_identifier: attr(cs, "modelIdentifier")?.to_string(),
                can_interpolate_inputs: flag(cs, "canInterpolateInputs")?,
                can_get_and_set_fmu_state: flag(cs, "canGetAndSetFMUstate")?,
                can_serialize_fmu_state: flag(cs, "canSerializeFMUstate")?,
                default_experiment,
                vars: variables
                    .children()
                    .filter(|n| n.has_tag_name("ScalarVariable"))
                    .map(|n| Var::parse(n, &units))
                    .collect::<Result<_, _>>()?,
            }),
            // FMI 3.0 Co-Simulation has no input derivatives (canInterpolateInputs is gone): an
            // FMU that takes them has `der(u)` inputs (`input_derivatives`).
            Some("3") => {
                let mut md = ModelDescription {
                    fmi_version: FmiVersion::V3,
                    guid: attr(root, "instantiationToken")?.to_string(),
                    model_identifier: attr(cs, "modelIdentifier")?.to_string(),
                    can_interpolate_inputs: false,
                    can_get_and_set_fmu_state: flag(cs, "canGetAndSetFMUState")?,
                    can_serialize_fmu_state: flag(cs, "canSerializeFMUState")?,
                    default_experiment,
                    vars: variables
                        .children()
                        .filter(|n| n.is_element() && !n.has_tag_name("Annotations"))
                        .map(|n| Var::parse3(n, &units))
                        .collect::<Result<_, _>>()?,
                };
                md.can_interpolate_inputs = !md.input_derivatives().is_empty();
                Ok(md)
            }
            _ => Err(format!(
                "<fmiModelDescription fmiVersion=\"{version}\">: this reader reads FMI 2.0 and 3.0"
            )),
        }
    }
}

#[cfg(test)]
mod tests;
