//! modelDescription.xml, generated from a model's variable table (quick-xml
//! writer). The same table gives the value references and get/set dispatch,
//! so the XML cannot drift from the code.

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use quick_xml::Writer;

use crate::fmi2::instance::LOG_CATEGORIES;
use crate::model::{fmt_real, guid, Causality, Initial, Kind, Model, Table};

/// The generationTool attribute: crate name and version.
pub fn generation_tool() -> String {
    format!("wheelroad {}", env!("CARGO_PKG_VERSION"))
}

/// Co-Simulation capability flags, all honoured by the export layer.
pub const CO_SIMULATION_FLAGS: &[(&str, &str)] = &[
    ("needsExecutionTool", "false"),
    ("canHandleVariableCommunicationStepSize", "true"),
    ("canInterpolateInputs", "false"),
    ("maxOutputDerivativeOrder", "0"),
    ("canRunAsynchronuously", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canNotUseMemoryManagementFunctions", "true"),
    ("canGetAndSetFMUstate", "true"),
    ("canSerializeFMUstate", "true"),
    ("providesDirectionalDerivative", "false"),
];

fn elem<'a>(name: &'a str, attrs: &[(&str, String)]) -> BytesStart<'a> {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    e
}

struct Xml {
    w: Writer<Vec<u8>>,
}

impl Xml {
    fn open(&mut self, name: &str, attrs: &[(&str, String)]) {
        self.w.write_event(Event::Start(elem(name, attrs))).expect("write to Vec");
    }
    fn close(&mut self, name: &str) {
        self.w.write_event(Event::End(BytesEnd::new(name))).expect("write to Vec");
    }
    fn empty(&mut self, name: &str, attrs: &[(&str, String)]) {
        self.w.write_event(Event::Empty(elem(name, attrs))).expect("write to Vec");
    }
    fn comment(&mut self, text: &str) {
        self.w.write_event(Event::Comment(BytesText::new(text))).expect("write to Vec");
    }
}

/// Checks the table against the rules of FMI 2.0 that the XML must meet
/// (unique names, legal causality/variability/initial, start values where
/// required, dependencies naming inputs). A failure is a bug in a model.
pub fn check_table<M: Model>(table: &Table<M>) -> Result<(), String> {
    use crate::model::Variability as V;
    let slots = M::new(&crate::model::Context::default()).slots().len();
    let mut names = std::collections::HashSet::new();
    for v in &table.vars {
        if !names.insert(v.name.as_str()) {
            return Err(format!("variable name {} is not unique", v.name));
        }
        let legal = matches!(
            (v.causality, v.variability, v.initial),
            (Causality::Parameter, V::Fixed | V::Tunable, Some(Initial::Exact))
                | (Causality::CalculatedParameter, V::Fixed | V::Tunable, Some(Initial::Calculated | Initial::Approx))
                | (Causality::Input, V::Discrete | V::Continuous, None)
                | (Causality::Output, V::Constant, Some(Initial::Exact))
                | (Causality::Output, V::Discrete | V::Continuous, Some(_))
                | (Causality::Local, _, _)
                | (Causality::Independent, V::Continuous, None)
        );
        if !legal {
            return Err(format!(
                "variable {}: causality {} with variability {} and initial {:?} is not allowed",
                v.name,
                v.causality.as_str(),
                v.variability.as_str(),
                v.initial
            ));
        }
        if v.variability == V::Continuous && !matches!(v.kind, Kind::Real { .. }) {
            return Err(format!("variable {}: only Real variables can be continuous", v.name));
        }
        if matches!(v.kind, Kind::Real { slot: true, .. }) && v.arg >= slots {
            return Err(format!("variable {}: slot {} is outside the model's {slots} slots", v.name, v.arg));
        }
        let needs_start =
            matches!(v.initial, Some(Initial::Exact | Initial::Approx)) || v.causality == Causality::Input;
        if needs_start != v.start_text().is_some() {
            return Err(format!(
                "variable {}: {} start value",
                v.name,
                if needs_start { "needs a" } else { "must not have a" }
            ));
        }
        if let Some(u) = v.unit() {
            if crate::model::unit(u).is_none() {
                return Err(format!("variable {}: unit {u} is not defined", v.name));
            }
        }
        if let Some(deps) = &v.depends {
            for d in deps {
                match table.by_name(d) {
                    Some((_, dv)) if dv.causality == Causality::Input => {}
                    _ => return Err(format!("variable {}: dependency {d} is not an input", v.name)),
                }
            }
        }
    }
    Ok(())
}

/// The complete modelDescription.xml of model `M`.
pub fn model_description<M: Model>() -> String {
    model_description_as::<M>(false)
}

/// modelDescription.xml of model `M` with every Enumeration written as an Integer ("integer
/// switches", `wheelroad fmu --enumerations-as-integers`, for importers that ignore
/// Enumeration variables, such as libcosim): the same value reference, start, causality and
/// variability, `min`/`max` = the first and last item (1 … n), and the item list appended to
/// the description (`1 = inputs, 2 = iso8608, …`). The binary is the same (FMI 2.0 sets and
/// gets an Enumeration with fmi2SetInteger/fmi2GetInteger), so is the GUID: both descriptions
/// describe the same interface of the same binary.
pub fn model_description_integer_switches<M: Model>() -> String {
    model_description_as::<M>(true)
}

fn switch_description(description: &str, ty: &crate::model::EnumType) -> String {
    let items: Vec<String> = ty.items.iter().enumerate().map(|(k, (n, _))| format!("{} = {n}", k + 1)).collect();
    format!("{description} [Integer switch of {}: {}]", ty.name, items.join(", "))
}

fn model_description_as<M: Model>(integer_switches: bool) -> String {
    let table = M::table();
    if let Err(e) = check_table(&table) {
        panic!("the variable table of {} is invalid: {e}", M::IDENTIFIER);
    }
    let mut x = Xml { w: Writer::new_with_indent(Vec::new(), b' ', 2) };
    x.w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).expect("write to Vec");
    x.open(
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0".into()),
            ("modelName", M::IDENTIFIER.into()),
            ("guid", guid::<M>()),
            ("description", M::DESCRIPTION.into()),
            ("author", "wheelroad developers".into()),
            ("version", M::VERSION.into()),
            ("generationTool", generation_tool()),
            ("variableNamingConvention", "structured".into()),
            ("numberOfEventIndicators", "0".into()),
        ],
    );
    let mut cs = vec![("modelIdentifier", M::IDENTIFIER.to_string())];
    cs.extend(CO_SIMULATION_FLAGS.iter().map(|(k, v)| (*k, v.to_string())));
    x.empty("CoSimulation", &cs);

    x.open("UnitDefinitions", &[]);
    for u in table.units() {
        x.open("Unit", &[("name", u.name.into())]);
        let mut base = Vec::new();
        for (k, e) in [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)] {
            if e != 0 {
                base.push((k, e.to_string()));
            }
        }
        x.empty("BaseUnit", &base);
        for (name, factor, offset) in u.display {
            let mut a = vec![("name", name.to_string()), ("factor", fmt_real(*factor))];
            if *offset != 0.0 {
                a.push(("offset", fmt_real(*offset)));
            }
            x.empty("DisplayUnit", &a);
        }
        x.close("Unit");
    }
    x.close("UnitDefinitions");

    let enums = if integer_switches { Vec::new() } else { table.enum_types() };
    if !enums.is_empty() {
        x.open("TypeDefinitions", &[]);
        for t in enums {
            x.open("SimpleType", &[("name", t.name.into()), ("description", t.description.into())]);
            x.open("Enumeration", &[]);
            for (k, (name, desc)) in t.items.iter().enumerate() {
                x.empty(
                    "Item",
                    &[("name", name.to_string()), ("value", (k + 1).to_string()), ("description", desc.to_string())],
                );
            }
            x.close("Enumeration");
            x.close("SimpleType");
        }
        x.close("TypeDefinitions");
    }

    x.open("LogCategories", &[]);
    for (name, desc) in LOG_CATEGORIES {
        x.empty("Category", &[("name", name.to_string()), ("description", desc.to_string())]);
    }
    x.close("LogCategories");

    let de = M::default_experiment();
    x.empty(
        "DefaultExperiment",
        &[("startTime", fmt_real(de.start)), ("stopTime", fmt_real(de.stop)), ("stepSize", fmt_real(de.step))],
    );

    x.open("ModelVariables", &[]);
    for (vr, v) in table.vars.iter().enumerate() {
        x.comment(&format!(" index {} ", vr + 1));
        let description = match &v.kind {
            Kind::Enumeration { ty, .. } if integer_switches => switch_description(&v.description, ty),
            _ => v.description.clone(),
        };
        let mut a = vec![
            ("name", v.name.clone()),
            ("valueReference", vr.to_string()),
            ("description", description),
            ("causality", v.causality.as_str().into()),
            ("variability", v.variability.as_str().into()),
        ];
        if let Some(i) = v.initial {
            a.push(("initial", i.as_str().into()));
        }
        x.open("ScalarVariable", &a);
        let start = v.start_text();
        match &v.kind {
            Kind::Real { unit, display_unit, min, max, .. } => {
                let mut t = vec![("unit", unit.to_string())];
                if let Some(d) = display_unit {
                    t.push(("displayUnit", d.to_string()));
                }
                if let Some(s) = start {
                    t.push(("start", s));
                }
                if let Some(m) = min {
                    t.push(("min", fmt_real(*m)));
                }
                if let Some(m) = max {
                    t.push(("max", fmt_real(*m)));
                }
                x.empty("Real", &t);
            }
            Kind::Integer { min, max, .. } => {
                let mut t = Vec::new();
                if let Some(s) = start {
                    t.push(("start", s));
                }
                if let Some(m) = min {
                    t.push(("min", m.to_string()));
                }
                if let Some(m) = max {
                    t.push(("max", m.to_string()));
                }
                x.empty("Integer", &t);
            }
            Kind::Boolean { .. } => {
                let t: Vec<(&str, String)> = start.map(|s| ("start", s)).into_iter().collect();
                x.empty("Boolean", &t);
            }
            Kind::Enumeration { ty, .. } if integer_switches => {
                let mut t = Vec::new();
                if let Some(s) = start {
                    t.push(("start", s));
                }
                t.push(("min", "1".to_string()));
                t.push(("max", ty.items.len().to_string()));
                x.empty("Integer", &t);
            }
            Kind::Enumeration { ty, .. } => {
                let mut t = vec![("declaredType", ty.name.to_string())];
                if let Some(s) = start {
                    t.push(("start", s));
                }
                x.empty("Enumeration", &t);
            }
            Kind::Str { .. } => {
                let t: Vec<(&str, String)> = start.map(|s| ("start", s)).into_iter().collect();
                x.empty("String", &t);
            }
        }
        x.close("ScalarVariable");
    }
    x.close("ModelVariables");

    x.open("ModelStructure", &[]);
    let index_of = |name: &str| table.vr(name).map(|vr| (vr + 1).to_string()).expect("checked by check_table");
    let outputs: Vec<_> = table.vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).collect();
    if !outputs.is_empty() {
        x.open("Outputs", &[]);
        for (i, v) in &outputs {
            let mut a = vec![("index", (i + 1).to_string())];
            if let Some(d) = &v.depends {
                a.push(("dependencies", d.iter().map(|n| index_of(n)).collect::<Vec<_>>().join(" ")));
                if !d.is_empty() {
                    a.push(("dependenciesKind", vec!["dependent"; d.len()].join(" ")));
                }
            }
            x.empty("Unknown", &a);
        }
        x.close("Outputs");
    }
    let initial: Vec<_> = table
        .vars
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            (v.causality == Causality::Output && matches!(v.initial, Some(Initial::Approx | Initial::Calculated)))
                || v.causality == Causality::CalculatedParameter
        })
        .collect();
    if !initial.is_empty() {
        x.open("InitialUnknowns", &[]);
        for (i, _) in &initial {
            x.empty("Unknown", &[("index", (i + 1).to_string())]);
        }
        x.close("InitialUnknowns");
    }
    x.close("ModelStructure");
    x.close("fmiModelDescription");
    let mut s = String::from_utf8(x.w.into_inner()).expect("the writer produced UTF-8");
    s.push('\n');
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::tatra815::Tatra815;

    #[test]
    fn the_tatra815_table_is_valid() {
        assert_eq!(check_table(&Tatra815::table()), Ok(()));
    }

    #[test]
    fn a_slot_outside_the_models_slot_array_is_refused() {
        use crate::model::Model;
        let n = Tatra815::new(&crate::model::Context::default()).slots().len();
        let mut t = Tatra815::table();
        t.real_slot("test.beyond", "a slot the model does not have", "m", n).input_slot(0.0);
        let e = check_table(&t).unwrap_err();
        assert!(e.contains("test.beyond") && e.contains(&format!("slot {n} ")), "{e}");
    }
}
