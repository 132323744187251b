use super::*;

/// A description in a layout unlike the generator's: one line, other attribute order, single
/// quotes, entities, comments, white space, an annotation before a type element, and the
/// DefaultExperiment before the variables; a String and an Enumeration variable.
const ONE_LINE: &str = "<?xml version='1.0' encoding='UTF-8'?><!-- c --><fmiModelDescription \
    fmiVersion='2.0' modelName='m &amp; n' guid='{a&quot;b}'><CoSimulation \
    canInterpolateInputs='1' canGetAndSetFMUstate='true' modelIdentifier='m'/>\
    <DefaultExperiment stepSize='1e-3' stopTime=' 2 '/><ModelVariables><!-- v -->\
    <ScalarVariable valueReference='3' name='x&lt;1&gt;' causality='input'>\n\n  \
    <Real max='5' start='0.5' unit='m' min='-5'/></ScalarVariable><ScalarVariable name='on' \
    valueReference='0' variability='fixed' causality='parameter'><Boolean start='true'/>\
    </ScalarVariable><ScalarVariable name='k' valueReference='1'><Integer/></ScalarVariable>\
    <ScalarVariable name='label' valueReference='2'><String start='x'/></ScalarVariable>\
    <ScalarVariable name='mode' valueReference='4'><Annotations/><Enumeration \
    declaredType='Mode' start='2' min='1' max='3'/></ScalarVariable></ModelVariables>\
    </fmiModelDescription>";

#[test]
fn any_layout_parses_to_the_same_facts() {
    let md = ModelDescription::parse(ONE_LINE).unwrap();
    assert_eq!(
        (md.guid.as_str(), md.model_identifier.as_str()),
        ("{a\"b}", "m")
    );
    assert!(md.can_interpolate_inputs && md.can_get_and_set_fmu_state);
    assert!(!md.can_serialize_fmu_state);
    let de = md.default_experiment.unwrap();
    assert_eq!(
        (de.start_time, de.stop_time, de.step_size, de.tolerance),
        (None, Some(2.0), Some(1e-3), None)
    );
    let x = &md.vars[0];
    assert_eq!((x.name.as_str(), x.vr, x.ty), ("x<1>", 3, Ty::Real));
    assert_eq!((x.start, x.min, x.max), (Some(0.5), Some(-5.0), Some(5.0)));
    assert_eq!(x.unit.as_deref(), Some("m"));
    assert!(x.is_input() && x.variability == "continuous");
    let on = &md.vars[1];
    assert_eq!((on.ty, on.start), (Ty::Boolean, Some(1.0)));
    assert!(on.is_parameter() && on.variability == "fixed");
    let k = &md.vars[2];
    assert_eq!(
        (k.ty, k.start, k.causality.as_str()),
        (Ty::Integer, None, "local")
    );
    assert_eq!((md.vars[3].ty, md.vars[3].start), (Ty::String, None));
    let mode = &md.vars[4];
    assert_eq!(
        (mode.ty, mode.start, mode.min, mode.max),
        (Ty::Enumeration, Some(2.0), Some(1.0), Some(3.0))
    );
    let flat = ModelDescription::parse(&ONE_LINE.replace("\n", " ")).unwrap();
    assert_eq!(flat, md);
}

#[test]
fn what_the_standard_makes_optional_may_be_absent() {
    let bare = "<fmiModelDescription fmiVersion='2.0' guid='g'><CoSimulation modelIdentifier='m'/>\
        <ModelVariables/></fmiModelDescription>";
    let md = ModelDescription::parse(bare).unwrap();
    assert_eq!(md.default_experiment, None);
    assert!(!md.can_interpolate_inputs && !md.can_get_and_set_fmu_state);
    assert!(md.vars.is_empty());
}

#[test]
fn malformed_descriptions_are_refused_naming_what_is_wrong() {
    // (ONE_LINE with `from` replaced by `to`, or the whole text where `from` is empty.)
    let cases = [
        ("", "<fmiModelDescription guid='g'>", "not well-formed XML"),
        ("", "<fmu/>", "the root element is <fmu>, not <fmiModelDescription>"),
        ("guid='{a&quot;b}'", "", "<fmiModelDescription> has no attribute guid"),
        ("CoSimulation", "ModelExchange", "<fmiModelDescription> has no <CoSimulation> element"),
        ("modelIdentifier='m'", "", "<CoSimulation> has no attribute modelIdentifier"),
        ("' 2 '", "'soon'", "<DefaultExperiment stopTime=\"soon\">: not a number"),
        ("canInterpolateInputs='1'", "canInterpolateInputs='yes'",
            "<CoSimulation canInterpolateInputs=\"yes\">: not a boolean (allowed: true, false, 1, 0)"),
        ("valueReference='3'", "valueReference='-3'",
            "ScalarVariable \"x<1>\": valueReference = \"-3\" is not an unsigned 32-bit integer (0..=4294967295)"),
        ("valueReference='3'", "", "ScalarVariable \"x<1>\": <ScalarVariable> has no attribute valueReference"),
        ("<Integer/>", "<Bytes/>",
            "ScalarVariable \"k\": type <Bytes> is not an FMI 2.0 type (allowed: <Real>, <Integer>, <Boolean>, <String>, <Enumeration>)"),
        ("<Integer/>", "", "ScalarVariable \"k\": no type element"),
        ("start='0.5'", "start='half'", "ScalarVariable \"x<1>\": <Real start=\"half\">: not a number"),
        ("min='-5'", "min='low'", "ScalarVariable \"x<1>\": <Real min=\"low\">: not a number"),
        ("start='true'", "start='yes'", "ScalarVariable \"on\": <Boolean start=\"yes\">: not a boolean"),
        ("<ModelVariables>", "<DefaultExperiment stopTime='1' stepSize='1'/><ModelVariables>",
            "<fmiModelDescription> has more than one <DefaultExperiment> element"),
    ];
    for (from, to, want) in cases {
        let xml = if from.is_empty() {
            to.to_string()
        } else {
            ONE_LINE.replacen(from, to, 1)
        };
        assert_ne!(xml, ONE_LINE, "{from:?} is not in the sample");
        let e = ModelDescription::parse(&xml).expect_err(want);
        assert!(e.contains(want), "{e:?} does not contain {want:?}");
    }
}

/// An FMI 3.0 description in a layout unlike a generator's: the same facts as an FMI 2.0 one,
/// with the variable's attributes on its type element, `time` as the independent variable.
const FMI3: &str = "<?xml version='1.0'?><fmiModelDescription fmiVersion='3.0' \
    modelName='m' instantiationToken='{tok}'><CoSimulation modelIdentifier='m' \
    canGetAndSetFMUState='true' canSerializeFMUState='1'/><ModelVariables>\
    <Float64 name='time' valueReference='9' causality='independent'/>\
    <Float64 causality='input' name='x' valueReference='3' start='0.5' unit='m' min='-5' max='5'/>\
    <Boolean name='on' valueReference='0' causality='parameter' variability='fixed' start='true'/>\
    <Int32 name='k' valueReference='1' causality='output'/></ModelVariables>\
    <ModelStructure><Output valueReference='1'/></ModelStructure></fmiModelDescription>";

#[test]
fn fmi3_descriptions_read_into_the_same_facts() {
    let md = ModelDescription::parse(FMI3).unwrap();
    assert_eq!(md.fmi_version, FmiVersion::V3);
    assert_eq!(
        (md.guid.as_str(), md.model_identifier.as_str()),
        ("{tok}", "m")
    );
    assert!(md.can_get_and_set_fmu_state && md.can_serialize_fmu_state);
    assert!(!md.can_interpolate_inputs);
    let names: Vec<&str> = md.vars.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(names, ["time", "x", "on", "k"]);
    assert_eq!(md.vars[0].causality, "independent");
    let x = &md.vars[1];
    assert_eq!(
        (x.vr, x.ty, x.start, x.unit.as_deref()),
        (3, Ty::Real, Some(0.5), Some("m"))
    );
    assert_eq!(
        (x.min, x.max, x.variability.as_str()),
        (Some(-5.0), Some(5.0), "continuous")
    );
    let on = &md.vars[2];
    assert_eq!(
        (on.ty, on.start, on.variability.as_str()),
        (Ty::Boolean, Some(1.0), "fixed")
    );
    let k = &md.vars[3];
    assert_eq!((k.ty, k.variability.as_str()), (Ty::Integer, "discrete"));
    assert_eq!(
        ModelDescription::parse(ONE_LINE).unwrap().fmi_version,
        FmiVersion::V2
    );
}

#[test]
fn fmi3_variables_the_master_cannot_drive_are_refused_naming_them() {
    let cases = [
        (
            "<Int32 name='k' valueReference='1' causality='output'/>",
            "<UInt8 name='k' valueReference='1' causality='output'/>",
            "<UInt8> variable \"k\": this master drives only",
        ),
        (
            "<Int32 name='k' valueReference='1' causality='output'/>",
            "<Int32 name='k' valueReference='1' causality='output'><Dimension start='3'/></Int32>",
            "<Int32> variable \"k\": an array variable (<Dimension>)",
        ),
        (
            "start='0.5'",
            "start='half'",
            "<Float64> variable \"x\": <Float64 start=\"half\">: not a number",
        ),
        (
            "instantiationToken='{tok}'",
            "",
            "<fmiModelDescription> has no attribute instantiationToken",
        ),
        (
            "fmiVersion='3.0'",
            "fmiVersion='4.0'",
            "fmiVersion=\"4.0\">: this reader reads FMI 2.0 and 3.0",
        ),
    ];
    for (from, to, want) in cases {
        let xml = FMI3.replace(from, to);
        assert_ne!(xml, FMI3, "{from:?} is not in the sample");
        let e = ModelDescription::parse(&xml).expect_err(want);
        assert!(e.contains(want), "{e:?} does not contain {want:?}");
    }
}

#[test]
fn a_real_without_a_unit_of_its_own_has_its_declared_types() {
    let fmi3 = FMI3
        .replace("start='0.5' unit='m'", "start='0.5' declaredType='Length'")
        .replace("<ModelVariables>", "<TypeDefinitions><Float64Type name='Length' quantity='Length' unit='m'/></TypeDefinitions><ModelVariables>");
    let md = ModelDescription::parse(&fmi3).unwrap();
    assert_eq!(md.vars[1].unit.as_deref(), Some("m"));
    let fmi2 = ONE_LINE
        .replace("unit='m' min='-5'", "declaredType='Length' min='-5'")
        .replace("<DefaultExperiment", "<TypeDefinitions><SimpleType name='Length'><Real unit='m'/></SimpleType></TypeDefinitions><DefaultExperiment");
    assert_ne!(fmi2, ONE_LINE);
    let md = ModelDescription::parse(&fmi2).unwrap();
    let x = md.vars.iter().find(|v| v.name == "x<1>").unwrap();
    assert_eq!(x.unit.as_deref(), Some("m"));
}
