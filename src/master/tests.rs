//! Unit tests of the loader core (archive, XML, binding, logger, inputs).

use std::io::Write;
use std::os::raw::c_int;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::archive::{ArchiveLimits, Fmu};
use super::error::MasterError;
use super::instance::{Instance, InstanceOptions};
use super::library::Binding;
use super::logger::{self, LogSink};
use super::md::{self, *};
use super::simulate::{find_events, interpolate, next_event, ColumnKind, InputTable, SimResult};
use crate::fmi2::types::CS_FUNCTION_NAMES;

const FULL_XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Demo" guid="{1234-abcd}"
    description="A demo &amp; test" generationTool="wheelroad 0.1.0"
    variableNamingConvention="structured" numberOfEventIndicators="2">
  <CoSimulation modelIdentifier="Demo" needsExecutionTool="false"
      canHandleVariableCommunicationStepSize="true" canInterpolateInputs="1"
      maxOutputDerivativeOrder="1" canRunAsynchronuously="false"
      canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"
      canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false">
    <SourceFiles><File name="demo.c"/></SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="km/h" factor="3.6"/></Unit>
    <Unit name="degC"><BaseUnit K="1" offset="273.15"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Speed" description="a speed"><Real quantity="Velocity" unit="m/s" displayUnit="km/h" min="0" max="100"/></SimpleType>
    <SimpleType name="Count"><Integer quantity="N" min="0" max="10"/></SimpleType>
    <SimpleType name="Flag"><Boolean/></SimpleType>
    <SimpleType name="Text"><String/></SimpleType>
    <SimpleType name="RoadClass"><Enumeration>
      <Item name="A" value="1" description="very good"/>
      <Item name="B" value="2"/>
    </Enumeration></SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors"/>
    <Category name="logAll"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" description="position" initial="exact">
      <Real start="1.5" unit="m" nominal="2"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="1"><Real derivative="1"/></ScalarVariable>
    <ScalarVariable name="v" valueReference="2" causality="input"><Real declaredType="Speed" start="3"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="3" causality="parameter" variability="fixed"><Integer declaredType="Count" start="4"/></ScalarVariable>
    <ScalarVariable name="on" valueReference="4" causality="output"><Boolean/></ScalarVariable>
    <ScalarVariable name="label" valueReference="5" causality="parameter" variability="tunable"><String start="hi"/></ScalarVariable>
    <ScalarVariable name="road" valueReference="6" causality="parameter" variability="fixed"><Enumeration declaredType="RoadClass" start="2"/></ScalarVariable>
    <ScalarVariable name="k" valueReference="7" variability="constant" causality="output"><Real start="9.81"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="8" causality="output"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies=""/>
      <Unknown index="8"/>
      <Unknown index="9" dependencies="1 3" dependenciesKind="dependent fixed"/>
    </Outputs>
    <Derivatives><Unknown index="2" dependencies="1"/></Derivatives>
    <InitialUnknowns><Unknown index="2"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#;

#[test]
fn parses_every_element() {
    let m = md::parse(FULL_XML).unwrap();
    assert_eq!(m.fmi_version, "2.0");
    assert_eq!(m.model_name, "Demo");
    assert_eq!(m.guid, "{1234-abcd}");
    assert_eq!(m.description.as_deref(), Some("A demo & test"));
    assert_eq!(m.generation_tool.as_deref(), Some("wheelroad 0.1.0"));
    assert_eq!(m.variable_naming_convention, NamingConvention::Structured);
    assert_eq!(m.number_of_event_indicators, 2);

    let cs = &m.co_simulation;
    assert_eq!(cs.model_identifier, "Demo");
    assert!(!cs.needs_execution_tool);
    assert!(cs.can_handle_variable_communication_step_size);
    assert!(cs.can_interpolate_inputs);
    assert_eq!(cs.max_output_derivative_order, 1);
    assert!(!cs.can_run_asynchronuously);
    assert!(!cs.can_be_instantiated_only_once_per_process);
    assert!(cs.can_not_use_memory_management_functions);
    assert!(cs.can_get_and_set_fmu_state);
    assert!(cs.can_serialize_fmu_state);
    assert!(!cs.provides_directional_derivative);
    assert_eq!(cs.source_files, vec!["demo.c"]);

    assert_eq!(m.unit_definitions.len(), 2);
    let ms = m.unit_definition("m/s").unwrap();
    let bu = ms.base_unit.as_ref().unwrap();
    assert_eq!((bu.m, bu.s, bu.kg, bu.factor, bu.offset), (1, -1, 0, 1.0, 0.0));
    assert_eq!(ms.display_units[0], DisplayUnit { name: "km/h".into(), factor: 3.6, offset: 0.0 });
    assert_eq!(m.unit_definition("degC").unwrap().base_unit.as_ref().unwrap().offset, 273.15);
    assert_eq!(m.unit_definition("degC").unwrap().base_unit.as_ref().unwrap().k, 1);

    assert_eq!(m.type_definitions.len(), 5);
    let speed = m.type_definition("Speed").unwrap();
    assert_eq!(speed.description.as_deref(), Some("a speed"));
    match &speed.kind {
        TypeKind::Real(r) => {
            assert_eq!(r.quantity.as_deref(), Some("Velocity"));
            assert_eq!(r.unit.as_deref(), Some("m/s"));
            assert_eq!(r.display_unit.as_deref(), Some("km/h"));
            assert_eq!((r.min, r.max), (Some(0.0), Some(100.0)));
        }
        k => panic!("{k:?}"),
    }
    assert_eq!(
        m.type_definition("Count").unwrap().kind,
        TypeKind::Integer { quantity: Some("N".into()), min: Some(0), max: Some(10) }
    );
    assert_eq!(m.type_definition("Flag").unwrap().kind, TypeKind::Boolean);
    assert_eq!(m.type_definition("Text").unwrap().kind, TypeKind::String);
    match &m.type_definition("RoadClass").unwrap().kind {
        TypeKind::Enumeration { items, .. } => {
            assert_eq!(items.len(), 2);
            assert_eq!(items[0], EnumItem { name: "A".into(), value: 1, description: Some("very good".into()) });
            assert_eq!(items[1].description, None);
        }
        k => panic!("{k:?}"),
    }

    assert_eq!(m.log_categories.len(), 2);
    assert_eq!(m.log_categories[0].description.as_deref(), Some("errors"));
    let de = m.default_experiment.as_ref().unwrap();
    assert_eq!(
        (de.start_time, de.stop_time, de.tolerance, de.step_size),
        (Some(0.0), Some(10.0), Some(1e-6), Some(0.01))
    );

    assert_eq!(m.model_variables.len(), 9);
    let x = m.variable_by_name("x").unwrap();
    assert_eq!((x.value_reference, x.causality, x.variability), (0, Causality::Local, Variability::Continuous));
    assert_eq!((x.initial, x.initial_given), (Some(Initial::Exact), true));
    assert_eq!(x.start, Some(Value::Real(1.5)));
    assert_eq!(x.nominal, Some(2.0));
    assert_eq!(m.effective_unit(x), Some("m"));
    let dx = m.variable_by_name("der(x)").unwrap();
    assert_eq!(dx.derivative, Some(1));
    assert_eq!(dx.initial, Some(Initial::Calculated));
    let v = m.variable_by_name("v").unwrap();
    assert_eq!((v.causality, v.initial, v.declared_type.as_deref()), (Causality::Input, None, Some("Speed")));
    assert_eq!(v.unit, None);
    assert_eq!(m.effective_unit(v), Some("m/s"));
    let n = m.variable_by_name("n").unwrap();
    assert_eq!(
        (n.var_type, n.start.clone(), n.initial),
        (VarType::Integer, Some(Value::Integer(4)), Some(Initial::Exact))
    );
    let on = m.variable_by_name("on").unwrap();
    assert_eq!(
        (on.var_type, on.variability, on.initial),
        (VarType::Boolean, Variability::Discrete, Some(Initial::Calculated))
    );
    let label = m.variable_by_name("label").unwrap();
    assert_eq!(label.start, Some(Value::String("hi".into())));
    let road = m.variable_by_name("road").unwrap();
    assert_eq!((road.var_type, road.start.clone()), (VarType::Enumeration, Some(Value::Integer(2))));
    assert_eq!(m.enumeration_items(road).unwrap()[1].name, "B");
    let k = m.variable_by_name("k").unwrap();
    assert_eq!((k.variability, k.initial), (Variability::Constant, Some(Initial::Exact)));
    assert!(m.variable_by_name("nope").is_none());
    assert_eq!(m.outputs().count(), 3);

    let s = &m.model_structure;
    assert_eq!(s.outputs.len(), 3);
    assert_eq!(s.outputs[0].dependencies, Some(vec![]));
    assert_eq!(s.outputs[1].dependencies, None);
    assert_eq!(s.outputs[2].dependencies, Some(vec![1, 3]));
    assert_eq!(s.outputs[2].dependencies_kind, Some(vec!["dependent".to_string(), "fixed".to_string()]));
    assert_eq!(s.derivatives[0].index, 2);
    assert_eq!(s.initial_unknowns.len(), 1);
}

#[test]
fn parse_errors_name_the_problem() {
    assert!(matches!(
        md::parse(&FULL_XML.replace("fmiVersion=\"2.0\"", "fmiVersion=\"1.0\"")),
        Err(ParseError::UnsupportedVersion { found }) if found == "1.0"
    ));
    let no_cs = FULL_XML.replace("<CoSimulation", "<ModelExchange").replace("</CoSimulation>", "</ModelExchange>");
    assert_eq!(md::parse(&no_cs), Err(ParseError::NoCoSimulation));
    // A broken tag: the error gives a line.
    let broken = FULL_XML.replace("</ModelVariables>", "</ModelVariablez>");
    match md::parse(&broken) {
        Err(ParseError::Xml { pos, .. }) => assert!(pos.line > 1, "{pos}"),
        other => panic!("{other:?}"),
    }
    let truncated = &FULL_XML[..FULL_XML.len() / 2];
    assert!(matches!(md::parse(truncated), Err(ParseError::Xml { .. })));
    let bad_vr = FULL_XML.replace("valueReference=\"3\"", "valueReference=\"three\"");
    match md::parse(&bad_vr) {
        Err(ParseError::BadAttribute { attribute, pos, .. }) => {
            assert_eq!(attribute, "valueReference");
            assert_eq!(pos.line, FULL_XML[..FULL_XML.find("name=\"n\"").unwrap()].lines().count());
        }
        other => panic!("{other:?}"),
    }
    let illegal = FULL_XML.replace(
        r#"name="n" valueReference="3" causality="parameter" variability="fixed""#,
        r#"name="n" valueReference="3" causality="parameter" variability="continuous""#,
    );
    assert!(matches!(md::parse(&illegal), Err(ParseError::BadVariable { .. })));
    let bad_type = FULL_XML.replace(r#"declaredType="Speed""#, r#"declaredType="Nope""#);
    assert!(matches!(md::parse(&bad_type), Err(ParseError::BadVariable { .. })));
    let bad_index = FULL_XML.replace(r#"<Unknown index="8"/>"#, r#"<Unknown index="10"/>"#);
    assert!(matches!(md::parse(&bad_index), Err(ParseError::BadAttribute { .. })));
}

// --- archives --------------------------------------------------------------

fn write_zip(path: &Path, entries: &[(&str, &[u8])]) {
    let f = std::fs::File::create(path).unwrap();
    let mut z = zip::ZipWriter::new(f);
    for (name, data) in entries {
        z.start_file(*name, zip::write::SimpleFileOptions::default()).unwrap();
        z.write_all(data).unwrap();
    }
    z.finish().unwrap();
}

/// Opens `entries` as an .fmu unpacked under a private directory and checks
/// nothing is left there afterwards.
fn open_entries(entries: &[(&str, &[u8])]) -> Result<(), MasterError> {
    let dir = tempfile::tempdir().unwrap();
    let fmu_path = dir.path().join("t.fmu");
    write_zip(&fmu_path, entries);
    let unpack = dir.path().join("unpack");
    std::fs::create_dir(&unpack).unwrap();
    let r = Fmu::open_in(&fmu_path, ArchiveLimits::default(), Some(&unpack)).map(drop);
    assert_eq!(std::fs::read_dir(&unpack).unwrap().count(), 0, "temporary files left behind");
    r
}

fn minimal_xml() -> String {
    FULL_XML.to_string()
}

#[test]
fn archive_errors() {
    let xml = minimal_xml();
    let md_entry = ("modelDescription.xml", xml.as_bytes());
    let so: &[u8] = b"not really a library";
    let bin = ("binaries/linux64/Demo.so", so);

    // A good archive opens and is removed on drop.
    {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("ok.fmu");
        write_zip(&p, &[md_entry, bin, ("resources/a.txt", b"x"), ("documentation/", b"")]);
        let unpack = dir.path().join("u");
        std::fs::create_dir(&unpack).unwrap();
        let fmu = Fmu::open_in(&p, ArchiveLimits::default(), Some(&unpack)).unwrap();
        assert_eq!(fmu.model_description().guid, "{1234-abcd}");
        assert!(fmu.library_path().ends_with("binaries/linux64/Demo.so"));
        assert!(fmu.resource_uri().starts_with("file:///") && fmu.resource_uri().ends_with("/resources"));
        assert!(fmu.root().join("resources/a.txt").is_file());
        // Loading the fake library fails with a clear error.
        assert!(matches!(fmu.binding(), Err(MasterError::Load { .. })));
        // Opening the extracted directory works too.
        let again = super::open_fmu(fmu.root()).unwrap();
        assert_eq!(again.model_description().model_name, "Demo");
        drop(again);
        drop(fmu);
        assert_eq!(std::fs::read_dir(&unpack).unwrap().count(), 0);
    }

    let e = open_entries(&[md_entry, bin, ("../evil.txt", b"x")]).unwrap_err();
    assert!(matches!(&e, MasterError::UnsafeEntry { entry, .. } if entry == "../evil.txt"), "{e}");
    let e = open_entries(&[md_entry, bin, ("resources/../../evil.txt", b"x")]).unwrap_err();
    assert!(matches!(e, MasterError::UnsafeEntry { .. }), "{e}");
    let e = open_entries(&[md_entry, bin, ("/etc/evil", b"x")]).unwrap_err();
    assert!(matches!(&e, MasterError::UnsafeEntry { reason, .. } if reason.contains("absolute")), "{e}");
    let e = open_entries(&[md_entry, bin, ("binaries\\linux64\\x.so", b"x")]).unwrap_err();
    assert!(matches!(&e, MasterError::UnsafeEntry { reason, .. } if reason.contains("backslash")), "{e}");
    let e = open_entries(&[bin]).unwrap_err();
    assert!(matches!(e, MasterError::MissingModelDescription { .. }), "{e}");
    let v1 = xml.replace("fmiVersion=\"2.0\"", "fmiVersion=\"1.0\"");
    let e = open_entries(&[("modelDescription.xml", v1.as_bytes()), bin]).unwrap_err();
    assert!(matches!(e, MasterError::ModelDescription(ParseError::UnsupportedVersion { .. })), "{e}");
    assert!(e.to_string().contains("1.0"));
    let e = open_entries(&[("modelDescription.xml", b"<fmiModelDescription fmiVersion=\"2.0\"><Co"), bin]).unwrap_err();
    assert!(matches!(e, MasterError::ModelDescription(ParseError::Xml { .. })), "{e}");
    let e = open_entries(&[md_entry, ("binaries/win64/Demo.dll", so)]).unwrap_err();
    assert!(matches!(&e, MasterError::MissingBinary { expected, .. } if expected == "binaries/linux64/Demo.so"), "{e}");
    assert!(e.to_string().contains("binaries/linux64/Demo.so"));

    // Not a zip, and empty.
    let dir = tempfile::tempdir().unwrap();
    let unpack = dir.path().join("u");
    std::fs::create_dir(&unpack).unwrap();
    let p = dir.path().join("text.fmu");
    std::fs::write(&p, "hello, I am not a zip file").unwrap();
    let e = Fmu::open_in(&p, ArchiveLimits::default(), Some(&unpack)).unwrap_err();
    assert!(matches!(e, MasterError::NotZip { .. }), "{e}");
    let p = dir.path().join("empty.fmu");
    std::fs::write(&p, "").unwrap();
    let e = Fmu::open_in(&p, ArchiveLimits::default(), Some(&unpack)).unwrap_err();
    assert!(matches!(e, MasterError::EmptyFile { .. }), "{e}");
    assert_eq!(std::fs::read_dir(&unpack).unwrap().count(), 0);

    // Limits: entry count and unpacked size.
    let p = dir.path().join("big.fmu");
    let big = vec![0u8; 10_000];
    write_zip(&p, &[md_entry, bin, ("resources/big.bin", &big)]);
    let e = Fmu::open_in(&p, ArchiveLimits { max_total_bytes: 5_000, max_entries: 10 }, Some(&unpack)).unwrap_err();
    assert!(matches!(e, MasterError::ArchiveTooLarge { .. }), "{e}");
    let e = Fmu::open_in(&p, ArchiveLimits { max_total_bytes: 1 << 20, max_entries: 2 }, Some(&unpack)).unwrap_err();
    assert!(matches!(e, MasterError::ArchiveTooLarge { .. }), "{e}");
    assert_eq!(std::fs::read_dir(&unpack).unwrap().count(), 0);
}

// --- the library and the logger ---------------------------------------------

/// The cdylib, built with `cargo build --lib` in this test's profile and
/// target folder (`cargo test` builds the crate only as an rlib for tests).
fn built_library() -> PathBuf {
    static LIB: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    LIB.get_or_init(|| {
        let exe = std::env::current_exe().expect("current exe");
        let profile = exe.parent().and_then(Path::parent).expect("target/<profile>/deps/<test>");
        let release = profile.file_name().is_some_and(|n| n == "release");
        let tree = Path::new(env!("CARGO_MANIFEST_DIR"));
        crate::fmu::package::build_library(tree, release, profile.parent()).expect("build the FMU library")
    })
    .clone()
}

#[test]
fn binds_all_34_functions_of_the_built_library() {
    let b = Binding::load(&built_library()).unwrap();
    assert_eq!(CS_FUNCTION_NAMES.len(), 34);
    for name in CS_FUNCTION_NAMES {
        // SAFETY: only checks the symbol exists.
        let sym = unsafe { b.library().get::<*const ()>(format!("{name}\0").as_bytes()) };
        assert!(sym.is_ok(), "{name}");
    }
    assert_eq!(b.version(), "2.0");
    assert_eq!(b.types_platform(), "default");
    let missing = Binding::load(Path::new("/nonexistent/lib.so")).unwrap_err();
    assert!(matches!(missing, MasterError::Load { .. }));
}

#[test]
fn wrong_guid_returns_null_and_the_message_arrives_through_the_shim() {
    let b = Arc::new(Binding::load(&built_library()).unwrap());
    let opts = InstanceOptions { guid: "{not-a-model}".into(), resource_uri: None, ..Default::default() };
    let e = Instance::with_binding(&b, "probe", opts).unwrap_err();
    match &e {
        MasterError::Instantiate { instance, log } => {
            assert_eq!(instance, "probe");
            assert!(!log.is_empty(), "the FMU logged nothing");
            let r = &log[0];
            assert_eq!(r.instance, "probe");
            assert_eq!(r.status, crate::fmi2::types::fmi2Error);
            assert!(r.message.contains("{not-a-model}"), "{}", r.message);
            assert!(!r.message.contains("%s"), "{}", r.message);
        }
        other => panic!("{other:?}"),
    }
    assert!(e.to_string().contains("{not-a-model}"));
}

#[test]
fn shim_formats_percent_and_numbers() {
    let sink = LogSink::new(None);
    let mut env = logger::new_env(&sink);
    let envp = &mut *env as *mut logger::LogEnv as *mut std::ffi::c_void;
    let long = "y".repeat(5000);
    let long_c = std::ffi::CString::new(long.clone()).unwrap();
    // SAFETY: valid env and C strings; the varargs match the formats.
    unsafe {
        logger::wheelroad_fmi2_logger(envp, c"inst".as_ptr(), 1, c"cat".as_ptr(), c"%s".as_ptr(), c"100 %".as_ptr());
        logger::wheelroad_fmi2_logger(envp, c"inst".as_ptr(), 0, c"cat".as_ptr(), c"%d".as_ptr(), 42 as c_int);
        logger::wheelroad_fmi2_logger(envp, c"inst".as_ptr(), 3, c"cat".as_ptr(), c"x=%s!".as_ptr(), long_c.as_ptr());
        logger::wheelroad_fmi2_logger(envp, c"inst".as_ptr(), 0, c"cat".as_ptr(), std::ptr::null());
    }
    let r = sink.records();
    assert_eq!(r.len(), 4);
    assert_eq!(r[0].message, "100 %");
    assert_eq!((r[0].instance.as_str(), r[0].status, r[0].category.as_str()), ("inst", 1, "cat"));
    assert_eq!(r[1].message, "42");
    assert_eq!(r[2].message, format!("x={long}!"));
    assert_eq!(r[2].status, 3);
    assert_eq!(r[3].message, "(null message)");
}

// --- inputs ------------------------------------------------------------------

#[test]
fn interpolation_follows_fmpy() {
    // t:    0   1   1   2
    // y:    0  10  20  30     (a jump from 10 to 20 at t = 1)
    let t = [0.0, 1.0, 1.0, 2.0];
    let y = [0.0, 10.0, 20.0, 30.0];
    let c = |time, after| interpolate(&t, &y, time, false, after);
    let d = |time, after| interpolate(&t, &y, time, true, after);
    assert_eq!(c(-1.0, true), 0.0); // hold first
    assert_eq!(c(3.0, false), 30.0); // hold last
    assert_eq!(c(0.5, true), 5.0);
    assert_eq!(c(1.0, false), 10.0); // before the jump (initialization)
    assert_eq!(c(1.0, true), 20.0); // after the jump (in the loop)
                                    // just after the jump: the right-hand segment (20 → 30), not 10
    assert!((c(1.0 + 1e-12, false) - 20.0).abs() < 1e-9);
    assert_eq!(c(1.5, true), 25.0);
    assert_eq!(c(2.0, true), 30.0);
    // discrete: held, the sample at `time` only after the event
    assert_eq!(d(0.5, true), 0.0);
    assert_eq!(d(1.0, false), 0.0);
    assert_eq!(d(1.0, true), 20.0);
    assert_eq!(d(1.5, false), 20.0);
    assert_eq!(d(1.0 - 1e-12, true), 20.0); // isclose to the jump
                                            // one row: constant
    assert_eq!(interpolate(&[0.0], &[7.0], 5.0, false, true), 7.0);

    let table = InputTable::new(
        vec!["time".into(), "u".into(), "k".into()],
        vec![vec![0.0, 0.0, 1.0], vec![1.0, 10.0, 1.0], vec![1.0, 20.0, 1.0], vec![2.0, 30.0, 2.0]],
    )
    .unwrap();
    assert_eq!(find_events(&table, &[]), vec![1.0, f64::INFINITY]);
    assert_eq!(find_events(&table, &[1]), vec![1.0, 2.0, f64::INFINITY]);
    let ev = find_events(&table, &[]);
    assert_eq!(next_event(&ev, 0.0), 1.0);
    assert_eq!(next_event(&ev, 1.0 - 1e-12), f64::INFINITY);
    assert_eq!(next_event(&ev, 1.0), f64::INFINITY);
}

#[test]
fn input_table_validation() {
    let h = || vec!["time".to_string(), "u".to_string()];
    assert!(InputTable::new(h(), vec![vec![0.0, 1.0], vec![1.0, 2.0]]).is_ok());
    assert!(matches!(InputTable::new(h(), vec![vec![1.0, 1.0], vec![0.5, 2.0]]), Err(MasterError::Input(_))));
    assert!(matches!(InputTable::new(h(), vec![vec![0.0, f64::NAN]]), Err(MasterError::Input(_))));
    assert!(matches!(InputTable::new(h(), vec![vec![0.0]]), Err(MasterError::Input(_))));
    assert!(matches!(InputTable::new(h(), vec![]), Err(MasterError::Input(_))));
    let t = InputTable::parse_csv("time,u\n0,1\n# comment\n1,true\n").unwrap();
    assert_eq!(t.column("u").unwrap(), &[1.0, 1.0]);
    // parse_csv errors name the line of the text (comments and blanks count)
    let e = |text: &str| InputTable::parse_csv(text).unwrap_err().to_string();
    assert!(e("time,u\n0,1\n\n0.5,2\n# c\n0.2,3\n").contains("line 6: time 0.2 is before the time 0.5 of line 4"));
    assert!(e("time,u,v\n0,1,2\n1,2\n").contains("line 3: 2 values, the header has 3 columns (missing v)"));
    assert!(e("time,u\n0,abc\n").contains("line 2: column \"u\": \"abc\" is not a number"));
    assert!(e("time,u\n0,NaN\n").contains("line 2"));
    assert!(e("time,u,u\n0,1,1\n").contains("line 1: column \"u\" appears twice"));
}

#[test]
fn csv_round_trips_and_has_no_blank_line() {
    let r = SimResult {
        columns: vec!["time".into(), "x".into(), "n".into(), "b".into()],
        kinds: vec![ColumnKind::Real, ColumnKind::Real, ColumnKind::Integer, ColumnKind::Boolean],
        rows: vec![vec![0.0, 0.1 + 0.2, 3.0, 1.0], vec![0.01, -1e-300, -4.0, 0.0]],
    };
    let s = r.to_csv_string();
    assert_eq!(s, "time,x,n,b\n0.0,0.30000000000000004,3,1\n0.01,-1e-300,-4,0\n");
    assert!(!s.ends_with("\n\n"));
    let back: f64 = s.lines().nth(1).unwrap().split(',').nth(1).unwrap().parse().unwrap();
    assert_eq!(back, 0.1 + 0.2);
}
