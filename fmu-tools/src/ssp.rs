//! The SSP 1.0 system of the study: `ssp/SystemStructure.ssd` and the parameter sets in
//! `ssp/resources/*.ssv`, generated from the FMUs' variable tables so that every connector
//! has the FMU's name, kind, type and unit.

use fmi2cs::{Causality, Model, VarType, Variable};
use std::fmt::Write;

/// A component of the system: its name in the SSD and the FMU it instantiates.
pub struct Component {
    pub name: &'static str,
    pub model_identifier: &'static str,
    pub variables: &'static [Variable],
    /// Parameter values the study sets on this component (name, value), bound through
    /// `resources/<name>.ssv`.
    pub parameters: Vec<(&'static str, f64)>,
}

impl Component {
    pub fn of<M: Model>(name: &'static str, parameters: Vec<(&'static str, f64)>) -> Self {
        Component {
            name,
            model_identifier: M::info().model_identifier,
            variables: M::variables(),
            parameters,
        }
    }

    fn var(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }
}

/// One connection: (start component, output) → (end component, input).
pub type Connection = (&'static str, &'static str, &'static str, &'static str);

/// Every input of every component is fed by the output of the same name of another component.
pub fn connections(components: &[Component]) -> Result<Vec<Connection>, String> {
    let mut out = Vec::new();
    for end in components {
        for input in end
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
        {
            let sources: Vec<&Component> = components
                .iter()
                .filter(|c| c.name != end.name)
                .filter(|c| {
                    c.var(input.name)
                        .is_some_and(|v| v.causality == Causality::Output)
                })
                .collect();
            match sources.as_slice() {
                [s] => out.push((
                    s.name,
                    s.var(input.name).map(|v| v.name).unwrap_or_default(),
                    end.name,
                    input.name,
                )),
                [] => {
                    return Err(format!(
                        "{}.{}: no component has an output of that name",
                        end.name, input.name
                    ))
                }
                _ => {
                    return Err(format!(
                        "{}.{}: several outputs of that name",
                        end.name, input.name
                    ))
                }
            }
        }
    }
    Ok(out)
}

fn kind(v: &Variable) -> Option<&'static str> {
    match v.causality {
        Causality::Input => Some("input"),
        Causality::Output => Some("output"),
        Causality::Parameter => Some("parameter"),
        Causality::CalculatedParameter => Some("calculatedParameter"),
        _ => None,
    }
}

fn type_element(v: &Variable) -> String {
    match (v.ty, v.unit) {
        (VarType::Real, Some(u)) => format!(r#"<ssc:Real unit="{u}"/>"#),
        (VarType::Real, None) => "<ssc:Real/>".to_string(),
        (VarType::Integer, _) => "<ssc:Integer/>".to_string(),
        (VarType::Boolean, _) => "<ssc:Boolean/>".to_string(),
    }
}

/// The parameter set of one component as an `.ssv` document.
pub fn ssv(component: &Component) -> Result<String, String> {
    let mut s = String::new();
    let _ = writeln!(s, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        s,
        r#"<ssv:ParameterSet xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="{}">"#,
        component.name
    );
    let _ = writeln!(s, "  <ssv:Parameters>");
    for (name, value) in &component.parameters {
        let v = component
            .var(name)
            .ok_or_else(|| format!("{}: no parameter {name}", component.name))?;
        let value = fmi2cs::xml::num(*value);
        let elem = match (v.ty, v.unit) {
            (VarType::Real, Some(u)) => format!(r#"<ssv:Real value="{value}" unit="{u}"/>"#),
            (VarType::Real, None) => format!(r#"<ssv:Real value="{value}"/>"#),
            (VarType::Integer, _) => format!(r#"<ssv:Integer value="{value}"/>"#),
            (VarType::Boolean, _) => format!(r#"<ssv:Boolean value="{}"/>"#, value != "0"),
        };
        let _ = writeln!(
            s,
            r#"    <ssv:Parameter name="{name}">{elem}</ssv:Parameter>"#
        );
    }
    let _ = writeln!(s, "  </ssv:Parameters>");
    let _ = writeln!(s, "</ssv:ParameterSet>");
    Ok(s)
}

/// The System Structure Description.
pub fn ssd(components: &[Component], stop_time: f64) -> Result<String, String> {
    let conns = connections(components)?;
    let mut s = String::new();
    let _ = writeln!(s, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        s,
        r#"<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="crash" generationTool="fmu-tools {}">"#,
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        s,
        r#"  <ssd:System name="crash" description="Controller, vehicle and occupant FMUs of the crash study, co-simulated controller -> vehicle -> occupant">"#
    );
    let _ = writeln!(s, "    <ssd:Elements>");
    for c in components {
        let _ = writeln!(
            s,
            r#"      <ssd:Component name="{}" type="application/x-fmu-sharedlibrary" source="resources/{}.fmu">"#,
            c.name, c.model_identifier
        );
        let _ = writeln!(s, "        <ssd:Connectors>");
        for v in c.variables {
            if let Some(k) = kind(v) {
                let _ = writeln!(
                    s,
                    r#"          <ssd:Connector name="{}" kind="{k}">{}</ssd:Connector>"#,
                    v.name,
                    type_element(v)
                );
            }
        }
        let _ = writeln!(s, "        </ssd:Connectors>");
        if !c.parameters.is_empty() {
            let _ = writeln!(s, "        <ssd:ParameterBindings>");
            let _ = writeln!(
                s,
                r#"          <ssd:ParameterBinding type="application/x-ssp-parameter-set" source="resources/{}.ssv"/>"#,
                c.name
            );
            let _ = writeln!(s, "        </ssd:ParameterBindings>");
        }
        let _ = writeln!(s, "      </ssd:Component>");
    }
    let _ = writeln!(s, "    </ssd:Elements>");
    let _ = writeln!(s, "    <ssd:Connections>");
    for (a, ac, b, bc) in conns {
        let _ = writeln!(
            s,
            r#"      <ssd:Connection startElement="{a}" startConnector="{ac}" endElement="{b}" endConnector="{bc}"/>"#
        );
    }
    let _ = writeln!(s, "    </ssd:Connections>");
    let _ = writeln!(s, "  </ssd:System>");
    let mut units: Vec<&str> = components
        .iter()
        .flat_map(|c| c.variables.iter().filter_map(|v| v.unit))
        .collect();
    units.sort_unstable();
    units.dedup();
    let _ = writeln!(s, "  <ssd:Units>");
    for u in units {
        let e = fmi2cs::xml::unit_exponents(u).ok_or_else(|| format!("unit {u} unknown"))?;
        let mut attrs = String::new();
        for (name, exp) in ["kg", "m", "s", "rad"].iter().zip(e) {
            if exp != 0 {
                let _ = write!(attrs, r#" {name}="{exp}""#);
            }
        }
        let _ = writeln!(
            s,
            r#"    <ssc:Unit name="{u}"><ssc:BaseUnit{attrs}/></ssc:Unit>"#
        );
    }
    let _ = writeln!(s, "  </ssd:Units>");
    let _ = writeln!(
        s,
        r#"  <ssd:DefaultExperiment startTime="0" stopTime="{}"/>"#,
        fmi2cs::xml::num(stop_time)
    );
    let _ = writeln!(s, "</ssd:SystemStructureDescription>");
    Ok(s)
}
