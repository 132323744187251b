//! The model description: the facts of `fmu-<id>/modelDescription.xml` that the tests use, read
//! by the master's reader.

use crate::Vr;
use crashsim::engine::md as engine;

/// The variables as the master reads them; their base types (`Ty`, here `VarType`) are only
/// Real, Integer and Boolean, which [`ModelDescription::parse`] makes sure of (an fmi2cs FMU
/// has no others).
pub use engine::{FmiVersion, Ty as VarType, Var};

#[derive(Clone, Debug)]
pub struct ModelDescription {
    /// 2.0 or 3.0 (`fmiVersion`).
    pub fmi_version: FmiVersion,
    /// The FMI 2.0 `guid`, or the FMI 3.0 `instantiationToken`.
    pub guid: String,
    pub model_identifier: String,
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
    pub can_interpolate_inputs: bool,
    pub vars: Vec<Var>,
}

/// Refuses a variable of a base type the suite does not test, naming it.
fn check_type(v: &Var) -> Result<(), String> {
    match v.ty {
        VarType::Real | VarType::Integer | VarType::Boolean => Ok(()),
        other => Err(format!(
            "ScalarVariable \"{}\": type <{}> is not supported (allowed: <Real>, <Integer>, <Boolean>)",
            v.name,
            other.name()
        )),
    }
}

impl ModelDescription {
    /// The facts the tests need, read by the master's modelDescription reader
    /// (`crashsim::engine::md`, any XML layout), with what the suite requires on top: a
    /// `<DefaultExperiment>` with `stopTime` and `stepSize`, and Real, Integer and Boolean
    /// variables only (an fmi2cs FMU has no others). `Err` names what is missing or malformed.
    pub fn parse(xml: &str) -> Result<ModelDescription, String> {
        let md = engine::ModelDescription::parse(xml)?;
        let de = md
            .default_experiment
            .ok_or("<fmiModelDescription> has no <DefaultExperiment> element")?;
        let required = |x: Option<f64>, name: &str| {
            x.ok_or_else(|| format!("<DefaultExperiment> has no attribute {name}"))
        };
        md.vars.iter().try_for_each(check_type)?;
        Ok(ModelDescription {
            fmi_version: md.fmi_version,
            guid: md.guid,
            model_identifier: md.model_identifier,
            start_time: de.start_time.unwrap_or(0.0),
            stop_time: required(de.stop_time, "stopTime")?,
            step_size: required(de.step_size, "stepSize")?,
            can_interpolate_inputs: md.can_interpolate_inputs,
            vars: md.vars,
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
    fn the_suite_refuses_what_it_cannot_test_naming_it() {
        // (ONE_LINE with `from` replaced by `to`; the reader's own refusals are tested in
        // crashsim::engine::md.)
        let cases = [
            ("<DefaultExperiment stepSize='1e-3' stopTime=' 2 '/>", "",
                "<fmiModelDescription> has no <DefaultExperiment> element"),
            ("stepSize='1e-3'", "", "<DefaultExperiment> has no attribute stepSize"),
            ("stopTime=' 2 '", "", "<DefaultExperiment> has no attribute stopTime"),
            ("<Integer/>", "<String/>",
                "ScalarVariable \"k\": type <String> is not supported (allowed: <Real>, <Integer>, <Boolean>)"),
            ("' 2 '", "'soon'", "<DefaultExperiment stopTime=\"soon\">: not a number"),
        ];
        for (from, to, want) in cases {
            let xml = ONE_LINE.replace(from, to);
            assert_ne!(xml, ONE_LINE, "{from:?} is not in the sample");
            let e = ModelDescription::parse(&xml).expect_err(want);
            assert!(e.contains(want), "{e:?} does not contain {want:?}");
        }
    }
}
