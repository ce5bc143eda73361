//! Every generated modelDescription.xml read a second, independent way and
//! compared with our own parser `wheelroad::master::md`: with `fmi-schema`
//! (the schema crate of fmi-rs, the `fmi` crate of the design card), and,
//! for the attributes fmi-schema 0.8 does not model, with a separate raw
//! attribute reader below (quick-xml events, no shared code with md.rs).
//!
//! fmi-schema 0.8 models of a ScalarVariable only name, valueReference,
//! description, causality, variability, initial and, of its typed child,
//! the element (Real, Integer, …), declaredType and start of Real, Integer
//! and Boolean; not unit, displayUnit, min, max (of the variable),
//! Enumeration's or String's declaredType and start, nor the Items of an
//! Enumeration type. Those come from the raw reader. Both the golden files
//! in `modelDescription/` and a freshly generated XML of every model in
//! `wheelroad::registry::MODELS` are read.

use std::collections::BTreeMap;
use std::str::FromStr as _;

use fmi_schema::fmi2 as fs;
use quick_xml::events::{BytesStart, Event};
use wheelroad::master::md::{self, Causality, Initial, TypeKind, Value, VarType, Variability};

/// The XML texts to check: (label, text) for the golden file and a fresh one.
fn sources() -> Vec<(String, String)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    let mut out = Vec::new();
    for reg in wheelroad::registry::MODELS {
        let id = reg.fmi.identifier;
        let golden = dir.join(format!("{id}.xml"));
        let text = std::fs::read_to_string(&golden).unwrap_or_else(|e| panic!("{}: {e}", golden.display()));
        out.push((format!("modelDescription/{id}.xml"), text));
        out.push((format!("{id} (generated)"), (reg.model_description)()));
    }
    assert_eq!(out.len(), 2 * wheelroad::registry::MODELS.len());
    out
}

fn causality(c: &fs::Causality) -> Causality {
    match c {
        fs::Causality::Parameter => Causality::Parameter,
        fs::Causality::CalculatedParameter => Causality::CalculatedParameter,
        fs::Causality::Input => Causality::Input,
        fs::Causality::Output => Causality::Output,
        fs::Causality::Local => Causality::Local,
        fs::Causality::Independent => Causality::Independent,
    }
}

fn variability(v: &fs::Variability) -> Variability {
    match v {
        fs::Variability::Constant => Variability::Constant,
        fs::Variability::Fixed => Variability::Fixed,
        fs::Variability::Tunable => Variability::Tunable,
        fs::Variability::Discrete => Variability::Discrete,
        fs::Variability::Continuous => Variability::Continuous,
    }
}

fn initial(i: &fs::Initial) -> Initial {
    match i {
        fs::Initial::Exact => Initial::Exact,
        fs::Initial::Approx => Initial::Approx,
        fs::Initial::Calculated => Initial::Calculated,
    }
}

/// A raw element: its name and attributes, in document order of its kind.
#[derive(Debug, Default, Clone)]
struct Raw {
    name: String,
    attrs: BTreeMap<String, String>,
}

fn raw_of(e: &BytesStart<'_>) -> Raw {
    let name = e.name().as_ref().to_owned();
    let mut attrs = BTreeMap::new();
    for a in e.attributes() {
        let a = a.unwrap();
        let key = a.key.as_ref().to_owned();
        let value = a.normalized_value(quick_xml::XmlVersion::Implicit1_0).unwrap().into_owned();
        attrs.insert(key, value);
    }
    Raw { name, attrs }
}

/// What the raw reader collects: for every ScalarVariable its typed child
/// (in order), and for every SimpleType its typed child and Items.
#[derive(Debug, Default)]
struct RawDoc {
    var_children: Vec<Raw>,
    types: Vec<(Raw, Raw, Vec<Raw>)>,
}

fn read_raw(xml: &str) -> RawDoc {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut path: Vec<String> = Vec::new();
    let mut doc = RawDoc::default();
    loop {
        let ev = reader.read_event().unwrap();
        let (e, empty) = match &ev {
            Event::Start(e) => (Some(e.clone()), false),
            Event::Empty(e) => (Some(e.clone()), true),
            Event::End(_) => {
                path.pop();
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let Some(e) = e else { continue };
        let r = raw_of(&e);
        let parent = path.last().map(String::as_str);
        match (parent, r.name.as_str()) {
            (Some("ScalarVariable"), _) => doc.var_children.push(r.clone()),
            (Some("TypeDefinitions"), "SimpleType") => doc.types.push((r.clone(), Raw::default(), Vec::new())),
            (Some("SimpleType"), _) => doc.types.last_mut().unwrap().1 = r.clone(),
            (Some("Enumeration"), "Item") if path.iter().any(|p| p == "TypeDefinitions") => {
                doc.types.last_mut().unwrap().2.push(r.clone())
            }
            _ => {}
        }
        if !empty {
            path.push(r.name);
        }
    }
    doc
}

fn num(s: Option<&String>) -> Option<f64> {
    s.map(|t| f64::from_str(t).unwrap_or_else(|e| panic!("{t:?}: {e}")))
}

#[test]
fn every_model_description_agrees_with_fmi_schema_and_a_raw_read() {
    let mut variables = 0;
    for (label, xml) in sources() {
        let ours = md::parse(&xml).unwrap_or_else(|e| panic!("{label}: our parser: {e}"));
        let theirs = fs::Fmi2ModelDescription::from_str(&xml).unwrap_or_else(|e| panic!("{label}: fmi-schema: {e}"));
        let raw = read_raw(&xml);
        let l = label.as_str();

        // The root.
        assert_eq!(theirs.fmi_version, ours.fmi_version, "{l}");
        assert_eq!(theirs.model_name, ours.model_name, "{l}");
        assert_eq!(theirs.guid, ours.guid, "{l}");
        assert_eq!(theirs.description, ours.description, "{l}");
        assert_eq!(theirs.author, ours.author, "{l}");
        assert_eq!(theirs.version, ours.version, "{l}");
        assert_eq!(theirs.generation_tool, ours.generation_tool, "{l}");
        assert_eq!(theirs.number_of_event_indicators.unwrap_or(0), ours.number_of_event_indicators, "{l}");
        let naming = theirs.variable_naming_convention.as_deref().unwrap_or("flat");
        assert_eq!(naming == "structured", ours.variable_naming_convention == md::NamingConvention::Structured, "{l}");
        assert_eq!(theirs.model_exchange.is_some(), ours.model_exchange_identifier.is_some(), "{l}");

        // CoSimulation: the identifier and every capability flag.
        let cs = theirs.co_simulation.as_ref().unwrap_or_else(|| panic!("{l}: no CoSimulation"));
        let oc = &ours.co_simulation;
        assert_eq!(cs.model_identifier, oc.model_identifier, "{l}");
        let f = |b: Option<bool>| b.unwrap_or(false);
        let flags = [
            ("needsExecutionTool", f(cs.needs_execution_tool), oc.needs_execution_tool),
            (
                "canHandleVariableCommunicationStepSize",
                f(cs.can_handle_variable_communication_step_size),
                oc.can_handle_variable_communication_step_size,
            ),
            ("canInterpolateInputs", f(cs.can_interpolate_inputs), oc.can_interpolate_inputs),
            ("canRunAsynchronuously", f(cs.can_run_asynchronuously), oc.can_run_asynchronuously),
            (
                "canBeInstantiatedOnlyOncePerProcess",
                f(cs.can_be_instantiated_only_once_per_process),
                oc.can_be_instantiated_only_once_per_process,
            ),
            (
                "canNotUseMemoryManagementFunctions",
                f(cs.can_not_use_memory_management_functions),
                oc.can_not_use_memory_management_functions,
            ),
            ("canGetAndSetFMUstate", f(cs.can_get_and_set_fmu_state), oc.can_get_and_set_fmu_state),
            ("canSerializeFMUstate", f(cs.can_serialize_fmu_state), oc.can_serialize_fmu_state),
            (
                "providesDirectionalDerivative",
                f(cs.provides_directional_derivative),
                oc.provides_directional_derivative,
            ),
        ];
        for (name, a, b) in flags {
            assert_eq!(a, b, "{l}: CoSimulation {name}");
        }
        assert_eq!(cs.max_output_derivative_order.unwrap_or(0), oc.max_output_derivative_order, "{l}");
        // Our models state every flag: a flag fmi-schema reads as absent would
        // hide a spelling difference.
        assert!(cs.can_get_and_set_fmu_state.is_some() && cs.can_run_asynchronuously.is_some(), "{l}");

        // DefaultExperiment.
        let (de, ode) = (theirs.default_experiment.as_ref(), ours.default_experiment.as_ref());
        assert_eq!(de.is_some(), ode.is_some(), "{l}");
        if let (Some(de), Some(ode)) = (de, ode) {
            assert_eq!(de.start_time, ode.start_time, "{l}: startTime");
            assert_eq!(de.stop_time, ode.stop_time, "{l}: stopTime");
            assert_eq!(de.tolerance, ode.tolerance, "{l}: tolerance");
            assert_eq!(de.step_size, ode.step_size, "{l}: stepSize");
        }

        // Units: names, SI exponents, factor/offset, display units.
        let units = theirs.unit_definitions.as_ref().map(|u| u.units.as_slice()).unwrap_or_default();
        assert_eq!(units.len(), ours.unit_definitions.len(), "{l}: units");
        assert!(!units.is_empty(), "{l}: our models declare their units");
        for (u, ou) in units.iter().zip(&ours.unit_definitions) {
            assert_eq!(u.name, ou.name, "{l}");
            match (&u.base_unit, &ou.base_unit) {
                (Some(b), Some(ob)) => {
                    let e = |x: Option<i32>| x.unwrap_or(0);
                    assert_eq!(
                        [e(b.kg), e(b.m), e(b.s), e(b.a), e(b.k), e(b.mol), e(b.cd), e(b.rad)],
                        [ob.kg, ob.m, ob.s, ob.a, ob.k, ob.mol, ob.cd, ob.rad],
                        "{l}: unit {}",
                        u.name
                    );
                    assert_eq!(b.factor.unwrap_or(1.0), ob.factor, "{l}: unit {}", u.name);
                    assert_eq!(b.offset.unwrap_or(0.0), ob.offset, "{l}: unit {}", u.name);
                }
                (None, None) => {}
                (a, b) => panic!("{l}: unit {}: BaseUnit {a:?} vs {b:?}", u.name),
            }
            assert_eq!(u.display_unit.len(), ou.display_units.len(), "{l}: unit {}", u.name);
            for (d, od) in u.display_unit.iter().zip(&ou.display_units) {
                assert_eq!(d.name, od.name, "{l}");
                assert_eq!(d.factor.unwrap_or(1.0), od.factor, "{l}: display unit {}", d.name);
                assert_eq!(d.offset.unwrap_or(0.0), od.offset, "{l}: display unit {}", d.name);
            }
        }

        // Type definitions (fmi-schema: name, description, kind, Real and
        // Integer attributes; raw: the Enumeration items).
        let types = theirs.type_definitions.as_ref().map(|t| t.types.as_slice()).unwrap_or_default();
        assert_eq!(types.len(), ours.type_definitions.len(), "{l}: types");
        assert_eq!(raw.types.len(), ours.type_definitions.len(), "{l}: raw types");
        for ((t, ot), (rt, rkind, ritems)) in types.iter().zip(&ours.type_definitions).zip(&raw.types) {
            assert_eq!(t.name, ot.name, "{l}");
            assert_eq!(rt.attrs.get("name"), Some(&ot.name), "{l}");
            assert_eq!(t.description, ot.description, "{l}: type {}", t.name);
            match (&t.elem, &ot.kind) {
                (fs::SimpleTypeElement::Real(a), TypeKind::Real(oa)) => {
                    assert_eq!(a.unit, oa.unit, "{l}: type {}", t.name);
                    assert_eq!(a.display_unit, oa.display_unit, "{l}: type {}", t.name);
                    assert_eq!(a.quantity, oa.quantity, "{l}: type {}", t.name);
                    assert_eq!(a.min, oa.min, "{l}: type {}", t.name);
                    assert_eq!(a.max, oa.max, "{l}: type {}", t.name);
                    assert_eq!(a.nominal, oa.nominal, "{l}: type {}", t.name);
                }
                (fs::SimpleTypeElement::Integer(a), TypeKind::Integer { min, max, quantity }) => {
                    assert_eq!(a.min, min.map(f64::from), "{l}: type {}", t.name);
                    assert_eq!(a.max, max.map(f64::from), "{l}: type {}", t.name);
                    assert_eq!(&a.quantity, quantity, "{l}: type {}", t.name);
                }
                (fs::SimpleTypeElement::Boolean, TypeKind::Boolean) => {}
                (fs::SimpleTypeElement::String, TypeKind::String) => {}
                (fs::SimpleTypeElement::Enumeration, TypeKind::Enumeration { items, .. }) => {
                    assert_eq!(rkind.name, "Enumeration", "{l}");
                    assert_eq!(ritems.len(), items.len(), "{l}: type {}", t.name);
                    assert!(!items.is_empty(), "{l}: type {}", t.name);
                    for (ri, it) in ritems.iter().zip(items) {
                        assert_eq!(ri.attrs.get("name"), Some(&it.name), "{l}: type {}", t.name);
                        assert_eq!(ri.attrs.get("value").map(|v| v.parse::<i32>().unwrap()), Some(it.value), "{l}");
                        assert_eq!(ri.attrs.get("description"), it.description.as_ref(), "{l}: item {}", it.name);
                    }
                }
                (a, b) => panic!("{l}: type {}: fmi-schema {a:?}, ours {b:?}", t.name),
            }
        }

        // Variables.
        let vars = &theirs.model_variables.variables;
        assert_eq!(vars.len(), ours.model_variables.len(), "{l}: variables");
        assert_eq!(raw.var_children.len(), ours.model_variables.len(), "{l}: raw variables");
        for ((v, ov), rc) in vars.iter().zip(&ours.model_variables).zip(&raw.var_children) {
            let n = v.name.as_str();
            assert_eq!(n, ov.name, "{l}");
            assert_eq!(v.value_reference, ov.value_reference, "{l}: {n}");
            assert_eq!(v.description, ov.description, "{l}: {n}");
            assert_eq!(causality(&v.causality), ov.causality, "{l}: {n}");
            let var = v.variability.as_ref().map(variability).unwrap_or(Variability::Continuous);
            assert_eq!(var, ov.variability, "{l}: {n}");
            // `initial`: as written (our parser also fills in the default).
            assert_eq!(v.initial.is_some(), ov.initial_given, "{l}: {n}");
            if let Some(i) = &v.initial {
                assert_eq!(Some(initial(i)), ov.initial, "{l}: {n}");
            }
            // The typed child: element, declaredType and start (fmi-schema
            // where it models them, else raw), unit/displayUnit/min/max (raw).
            match (&v.elem, ov.var_type) {
                (fs::ScalarVariableElement::Real(r), VarType::Real) => {
                    assert_eq!(r.declared_type, ov.declared_type, "{l}: {n}");
                    let start = ov.start.as_ref().map(|s| match s {
                        Value::Real(x) => x.to_bits(),
                        other => panic!("{l}: {n}: start {other:?}"),
                    });
                    assert_eq!(r.start.map(f64::to_bits), start, "{l}: {n}: start");
                    assert_eq!(num(rc.attrs.get("start")).map(f64::to_bits), start, "{l}: {n}: raw start");
                    assert_eq!(rc.attrs.get("unit"), ov.unit.as_ref(), "{l}: {n}: unit");
                    assert_eq!(rc.attrs.get("displayUnit"), ov.display_unit.as_ref(), "{l}: {n}: displayUnit");
                    assert_eq!(num(rc.attrs.get("min")), ov.min, "{l}: {n}: min");
                    assert_eq!(num(rc.attrs.get("max")), ov.max, "{l}: {n}: max");
                    if let Some(u) = &ov.unit {
                        assert!(units.iter().any(|d| &d.name == u), "{l}: {n}: unit {u} is defined");
                    }
                }
                (fs::ScalarVariableElement::Integer(i), VarType::Integer) => {
                    assert_eq!(i.declared_type, ov.declared_type, "{l}: {n}");
                    let start = ov.start.as_ref().map(|s| match s {
                        Value::Integer(x) => *x,
                        other => panic!("{l}: {n}: start {other:?}"),
                    });
                    assert_eq!(i.start, start, "{l}: {n}: start");
                    assert_eq!(num(rc.attrs.get("min")), ov.min, "{l}: {n}: min");
                    assert_eq!(num(rc.attrs.get("max")), ov.max, "{l}: {n}: max");
                }
                (fs::ScalarVariableElement::Boolean(b), VarType::Boolean) => {
                    assert_eq!(b.declared_type, ov.declared_type, "{l}: {n}");
                    let start = ov.start.as_ref().map(|s| match s {
                        Value::Boolean(x) => *x,
                        other => panic!("{l}: {n}: start {other:?}"),
                    });
                    assert_eq!(b.start, start, "{l}: {n}: start");
                }
                (fs::ScalarVariableElement::Enumeration, VarType::Enumeration) => {
                    assert_eq!(rc.name, "Enumeration", "{l}: {n}");
                    assert_eq!(rc.attrs.get("declaredType"), ov.declared_type.as_ref(), "{l}: {n}: declaredType");
                    let dt = ov.declared_type.as_deref().unwrap_or_else(|| panic!("{l}: {n}: no declaredType"));
                    assert!(types.iter().any(|t| t.name == dt), "{l}: {n}: type {dt} is defined");
                    let start = ov.start.as_ref().map(|s| match s {
                        Value::Integer(x) => *x,
                        other => panic!("{l}: {n}: start {other:?}"),
                    });
                    assert_eq!(rc.attrs.get("start").map(|s| s.parse::<i32>().unwrap()), start, "{l}: {n}: start");
                }
                (fs::ScalarVariableElement::String, VarType::String) => {
                    assert_eq!(rc.name, "String", "{l}: {n}");
                    let start = ov.start.as_ref().map(|s| match s {
                        Value::String(x) => x.clone(),
                        other => panic!("{l}: {n}: start {other:?}"),
                    });
                    assert_eq!(rc.attrs.get("start"), start.as_ref(), "{l}: {n}: start");
                    assert_eq!(rc.attrs.get("declaredType"), ov.declared_type.as_ref(), "{l}: {n}");
                }
                (a, b) => panic!("{l}: {n}: fmi-schema reads {a:?}, ours {b:?}"),
            }
            variables += 1;
        }

        // ModelStructure: outputs, derivatives and initial unknowns, with
        // dependencies (fmi-schema cannot tell an absent attribute from an
        // empty one; ours can, so compare the lists).
        let ms = &theirs.model_structure;
        let lists = [
            ("Outputs", &ms.outputs.unknowns, &ours.model_structure.outputs),
            ("Derivatives", &ms.derivatives.unknowns, &ours.model_structure.derivatives),
            ("InitialUnknowns", &ms.initial_unknowns.unknowns, &ours.model_structure.initial_unknowns),
        ];
        for (what, a, b) in lists {
            assert_eq!(a.len(), b.len(), "{l}: {what}");
            for (u, ou) in a.iter().zip(b.iter()) {
                assert_eq!(u.index, ou.index, "{l}: {what}");
                let deps = ou.dependencies.clone().unwrap_or_default();
                assert_eq!(u.dependencies, deps, "{l}: {what} index {}", u.index);
            }
        }
        // Every output is listed in Outputs, in order (FMI 2.0 §2.2.8).
        let outputs: Vec<u32> = ours
            .model_variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(k, _)| k as u32 + 1)
            .collect();
        assert_eq!(ms.outputs.unknowns.iter().map(|u| u.index).collect::<Vec<_>>(), outputs, "{l}: Outputs");
    }
    assert!(variables > 200, "only {variables} variables compared");
}

/// The raw reader and fmi-schema are not blind: a changed attribute is seen.
#[test]
fn the_second_readers_see_a_difference() {
    let (_, xml) = sources().into_iter().find(|(l, _)| l.starts_with("Mis2")).unwrap();
    let ours = md::parse(&xml).unwrap();
    let solver = ours.variable_by_name("solver.step").unwrap();
    let min = solver.min.unwrap();
    let changed = xml.replacen(&format!("min=\"{}\"", wheelroad::model::fmt_real(min)), "min=\"0.5\"", 1);
    assert_ne!(changed, xml, "the min attribute of solver.step is written as fmt_real");
    let raw = read_raw(&changed);
    let mins: Vec<Option<f64>> = raw.var_children.iter().map(|r| num(r.attrs.get("min"))).collect();
    assert!(
        mins.contains(&Some(0.5)) && !read_raw(&xml).var_children.iter().any(|r| num(r.attrs.get("min")) == Some(0.5))
    );
    let theirs =
        fs::Fmi2ModelDescription::from_str(&xml.replacen("valueReference=\"1\"", "valueReference=\"999\"", 1)).unwrap();
    assert_eq!(theirs.model_variables.variables[1].value_reference, 999);
}
