//! The model description: the facts of `fmu-<id>/modelDescription.xml` that the tests use.

use crate::Vr;

/// The base types of the variables: fmi2cs's own (an fmi2cs FMU has no String variables).
pub use fmi2cs::VarType;

#[derive(Clone, Debug)]
pub struct Var {
    pub name: String,
    pub vr: Vr,
    pub ty: VarType,
    pub causality: String,
    pub variability: String,
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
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

#[derive(Clone, Debug)]
pub struct ModelDescription {
    pub guid: String,
    pub model_identifier: String,
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
    pub can_interpolate_inputs: bool,
    pub vars: Vec<Var>,
}

type XmlNode<'a, 'i> = roxmltree::Node<'a, 'i>;

/// The attribute `name` of element `n` (entities already resolved by the XML parser).
fn attr<'a>(n: XmlNode<'a, '_>, name: &str) -> Result<&'a str, String> {
    n.attribute(name)
        .ok_or_else(|| format!("<{}> has no attribute {name}", n.tag_name().name()))
}

/// An `xs:boolean` attribute value.
fn xs_bool(n: XmlNode, name: &str, value: &str) -> Result<bool, String> {
    match value {
        "true" | "1" => Ok(true),
        "false" | "0" => Ok(false),
        v => Err(format!(
            "<{} {name}=\"{v}\">: not a boolean (allowed: true, false, 1, 0)",
            n.tag_name().name()
        )),
    }
}

/// An optional numeric attribute; present but not a number is an error.
fn number(n: XmlNode, name: &str) -> Result<Option<f64>, String> {
    n.attribute(name)
        .map(|v| {
            v.trim()
                .parse()
                .map_err(|_| format!("<{} {name}=\"{v}\">: not a number", n.tag_name().name()))
        })
        .transpose()
}

/// The one child element `name` of `parent`.
fn child<'a, 'i>(parent: XmlNode<'a, 'i>, name: &str) -> Result<XmlNode<'a, 'i>, String> {
    let mut found = parent.children().filter(|n| n.has_tag_name(name));
    match (found.next(), found.next()) {
        (Some(n), None) => Ok(n),
        (None, _) => Err(format!(
            "<{}> has no <{name}> element",
            parent.tag_name().name()
        )),
        (Some(_), Some(_)) => Err(format!(
            "<{}> has more than one <{name}> element",
            parent.tag_name().name()
        )),
    }
}

impl Var {
    /// One `<ScalarVariable>` element with its type element (`<Real>`, `<Integer>`, `<Boolean>`).
    fn parse(sv: XmlNode) -> Result<Var, String> {
        let name = attr(sv, "name")?;
        let ctx = |e: String| format!("ScalarVariable \"{name}\": {e}");
        let vr_text = attr(sv, "valueReference").map_err(ctx)?;
        let vr = vr_text.trim().parse().map_err(|_| {
            ctx(format!(
                "valueReference = \"{vr_text}\" is not an unsigned 32-bit integer (0..={})",
                u32::MAX
            ))
        })?;
        let types = [VarType::Real, VarType::Integer, VarType::Boolean];
        let te = sv
            .children()
            .find(|n| n.is_element())
            .ok_or_else(|| ctx("no type element (one of <Real>, <Integer>, <Boolean>)".into()))?;
        let tag = te.tag_name().name();
        let ty = types
            .into_iter()
            .find(|t| t.as_str() == tag)
            .ok_or_else(|| {
                ctx(format!(
                    "type <{tag}> is not supported (allowed: <Real>, <Integer>, <Boolean>)"
                ))
            })?;
        let start = match (ty, te.attribute("start")) {
            (VarType::Boolean, Some(s)) => Some(xs_bool(te, "start", s).map_err(ctx)? as u8 as f64),
            _ => number(te, "start").map_err(ctx)?,
        };
        Ok(Var {
            name: name.to_string(),
            vr,
            ty,
            causality: sv.attribute("causality").unwrap_or("local").to_string(),
            variability: sv
                .attribute("variability")
                .unwrap_or("continuous")
                .to_string(),
            start,
            min: number(te, "min").map_err(ctx)?,
            max: number(te, "max").map_err(ctx)?,
        })
    }
}

impl ModelDescription {
    /// Reads the few facts the tests need from a modelDescription.xml, parsed as XML (any
    /// layout, attribute order, quoting and entities). `Err` names what is missing or malformed.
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
        let de = child(root, "DefaultExperiment")?;
        let vars = child(root, "ModelVariables")?
            .children()
            .filter(|n| n.has_tag_name("ScalarVariable"))
            .map(Var::parse)
            .collect::<Result<Vec<_>, _>>()?;
        let required = |n: XmlNode, name: &str| {
            number(n, name)?.ok_or_else(|| format!("<DefaultExperiment> has no attribute {name}"))
        };
        Ok(ModelDescription {
            guid: attr(root, "guid")?.to_string(),
            model_identifier: attr(cs, "modelIdentifier")?.to_string(),
            start_time: number(de, "startTime")?.unwrap_or(0.0),
            stop_time: required(de, "stopTime")?,
            step_size: required(de, "stepSize")?,
            can_interpolate_inputs: match cs.attribute("canInterpolateInputs") {
                Some(v) => xs_bool(cs, "canInterpolateInputs", v)?,
                None => false,
            },
            vars,
        })
    }

    pub fn inputs(&self, ty: VarType) -> impl Iterator<Item = &Var> {
        self.vars.iter().filter(move |v| v.is_input() && v.ty == ty)
    }

    pub fn outputs(&self) -> impl Iterator<Item = &Var> {
        self.vars.iter().filter(|v| v.is_output())
    }

    pub fn first(&self, pred: impl Fn(&Var) -> bool) -> Option<&Var> {
        self.vars.iter().find(|v| pred(v))
    }

    /// One past the highest value reference.
    pub fn vr_end(&self) -> Vr {
        self.vars.iter().map(|v| v.vr + 1).max().unwrap_or(0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{workspace_root, FMU_IDS};

    /// The same facts as fmi2cs writes them (one element per line), in another layout: one
    /// line, other attribute order, single quotes, entities, comments, a second type element's
    /// worth of white space, and the DefaultExperiment before the variables.
    const ONE_LINE: &str = "<?xml version='1.0' encoding='UTF-8'?><!-- c --><fmiModelDescription \
        fmiVersion='2.0' modelName='m &amp; n' guid='{a&quot;b}'><CoSimulation \
        canInterpolateInputs='1' modelIdentifier='m'/><DefaultExperiment stepSize='1e-3' \
        stopTime=' 2 '/><ModelVariables><!-- v --><ScalarVariable valueReference='3' \
        name='x&lt;1&gt;' causality='input'>\n\n  <Real max='5' start='0.5' min='-5'/>\
        </ScalarVariable><ScalarVariable name='on' valueReference='0' variability='fixed' \
        causality='parameter'><Boolean start='true'/></ScalarVariable><ScalarVariable \
        name='k' valueReference='1'><Integer/></ScalarVariable></ModelVariables>\
        </fmiModelDescription>";

    #[test]
    fn any_layout_parses_to_the_same_facts() {
        let md = ModelDescription::parse(ONE_LINE).unwrap();
        assert_eq!(md.guid, "{a\"b}");
        assert_eq!(md.model_identifier, "m");
        assert_eq!(
            (md.start_time, md.stop_time, md.step_size),
            (0.0, 2.0, 1e-3)
        );
        assert!(md.can_interpolate_inputs);
        let x = &md.vars[0];
        assert_eq!((x.name.as_str(), x.vr, x.ty), ("x<1>", 3, VarType::Real));
        assert_eq!((x.start, x.min, x.max), (Some(0.5), Some(-5.0), Some(5.0)));
        assert!(x.is_input() && x.variability == "continuous");
        let on = &md.vars[1];
        assert_eq!((on.ty, on.start), (VarType::Boolean, Some(1.0)));
        assert!(on.is_parameter() && on.variability == "fixed");
        let k = &md.vars[2];
        assert_eq!(
            (k.ty, k.start, k.causality.as_str()),
            (VarType::Integer, None, "local")
        );
        assert_eq!(md.vr_end(), 4);
    }

    #[test]
    fn every_model_description_of_the_project_parses_as_written_and_on_one_line() {
        for id in FMU_IDS {
            let path = workspace_root().join(format!("fmu-{id}/modelDescription.xml"));
            let Ok(xml) = std::fs::read_to_string(&path) else {
                panic!("{}: missing: run ./build.sh first", path.display());
            };
            let md = ModelDescription::parse(&xml).unwrap();
            assert_eq!(md.model_identifier, id);
            assert!(!md.vars.is_empty(), "{id}: no variables");
            let flat = ModelDescription::parse(&xml.replace('\n', " ")).unwrap();
            assert_eq!(format!("{flat:?}"), format!("{md:?}"), "{id}");
        }
    }

    #[test]
    fn malformed_descriptions_are_refused_naming_what_is_wrong() {
        // (ONE_LINE with `from` replaced by `to`, or the whole text where `from` is empty.)
        let cases = [
            ("", "<fmiModelDescription guid='g'>", "not well-formed XML"),
            ("", "<fmu/>", "the root element is <fmu>, not <fmiModelDescription>"),
            ("guid='{a&quot;b}'", "", "<fmiModelDescription> has no attribute guid"),
            ("CoSimulation", "ModelExchange", "<fmiModelDescription> has no <CoSimulation> element"),
            ("stepSize='1e-3'", "", "<DefaultExperiment> has no attribute stepSize"),
            ("' 2 '", "'soon'", "<DefaultExperiment stopTime=\"soon\">: not a number"),
            ("canInterpolateInputs='1'", "canInterpolateInputs='yes'",
                "<CoSimulation canInterpolateInputs=\"yes\">: not a boolean (allowed: true, false, 1, 0)"),
            ("valueReference='3'", "valueReference='-3'",
                "ScalarVariable \"x<1>\": valueReference = \"-3\" is not an unsigned 32-bit integer (0..=4294967295)"),
            ("<Integer/>", "<String/>",
                "ScalarVariable \"k\": type <String> is not supported (allowed: <Real>, <Integer>, <Boolean>)"),
            ("<Integer/>", "", "ScalarVariable \"k\": no type element"),
            ("start='0.5'", "start='half'", "ScalarVariable \"x<1>\": <Real start=\"half\">: not a number"),
            ("start='true'", "start='yes'", "ScalarVariable \"on\": <Boolean start=\"yes\">: not a boolean"),
            ("<ModelVariables>", "<DefaultExperiment stopTime='1' stepSize='1'/><ModelVariables>",
                "<fmiModelDescription> has more than one <DefaultExperiment> element"),
        ];
        for (from, to, want) in cases {
            let xml = if from.is_empty() {
                to.to_string()
            } else {
                ONE_LINE.replace(from, to)
            };
            assert_ne!(xml, ONE_LINE, "{from:?} is not in the sample");
            let e = ModelDescription::parse(&xml).expect_err(want);
            assert!(e.contains(want), "{e:?} does not contain {want:?}");
        }
    }
}
