//! modelDescription.xml (FMI 2.0) into typed structures.
//!
//! The document is first read with quick-xml into a small element tree (each
//! element remembers its byte offset, so every error can name a line and
//! column), then the tree is walked into [`ModelDescription`]. Defaults are
//! the standard's (FMI 2.0, §2.2): causality `local`, variability
//! `continuous` for Real (fmpy, like the standard's schema, makes a non-Real
//! variable without variability `discrete`), `initial` from the table of
//! §2.2.7 (parameters and constants `exact`, inputs and the independent
//! variable none, everything else `calculated`).

use std::fmt;

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

/// Where in the document something is (1-based line and column, byte offset).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Pos {
    pub line: usize,
    pub column: usize,
    pub byte: usize,
}

impl fmt::Display for Pos {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}, column {} (byte {})", self.line, self.column, self.byte)
    }
}

/// Why modelDescription.xml was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParseError {
    #[error("malformed XML at {pos}: {message}")]
    Xml { pos: Pos, message: String },
    #[error("the root element is <{found}>, expected <fmiModelDescription>")]
    WrongRoot { found: String },
    #[error("fmiVersion is {found:?}: only FMI 2.0 (fmiVersion=\"2.0\") is supported")]
    UnsupportedVersion { found: String },
    #[error("the FMU does not support Co-Simulation (no <CoSimulation> element)")]
    NoCoSimulation,
    #[error("<{element}> at {pos}: attribute {attribute} is required")]
    MissingAttribute { element: String, attribute: &'static str, pos: Pos },
    #[error("<{element}> at {pos}: attribute {attribute}={value:?}: {reason}")]
    BadAttribute { element: String, attribute: String, value: String, reason: String, pos: Pos },
    #[error("<ScalarVariable name={name:?}> at {pos}: {reason}")]
    BadVariable { name: String, reason: String, pos: Pos },
    #[error("<{element}> at {pos}: {reason}")]
    Invalid { element: String, reason: String, pos: Pos },
}

// ---------------------------------------------------------------------------
// The typed model description
// ---------------------------------------------------------------------------

/// A value of one of the FMI 2.0 base types (also what the instance API sets
/// and gets by name).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Real(v) => write!(f, "{v:?}"),
            Value::Integer(v) => write!(f, "{v}"),
            Value::Boolean(v) => write!(f, "{v}"),
            Value::String(v) => write!(f, "{v:?}"),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum NamingConvention {
    #[default]
    Flat,
    Structured,
}

/// `<fmiModelDescription>` and everything below it.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub description: Option<String>,
    pub author: Option<String>,
    pub version: Option<String>,
    pub copyright: Option<String>,
    pub license: Option<String>,
    pub generation_tool: Option<String>,
    pub generation_date_and_time: Option<String>,
    pub variable_naming_convention: NamingConvention,
    pub number_of_event_indicators: u32,
    /// `<ModelExchange modelIdentifier=…>` when the FMU also offers ME.
    pub model_exchange_identifier: Option<String>,
    pub co_simulation: CoSimulation,
    pub unit_definitions: Vec<Unit>,
    pub type_definitions: Vec<SimpleType>,
    pub log_categories: Vec<LogCategory>,
    pub default_experiment: Option<DefaultExperiment>,
    pub model_variables: Vec<ScalarVariable>,
    pub model_structure: ModelStructure,
}

/// `<CoSimulation>` with every capability flag of FMI 2.0 (defaults false / 0).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CoSimulation {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    /// Spelled as in the standard ("Asynchronuously").
    pub can_run_asynchronuously: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
    /// `<SourceFiles><File name=…>`.
    pub source_files: Vec<String>,
}

/// `<Unit>` of `<UnitDefinitions>`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Unit {
    pub name: String,
    pub base_unit: Option<BaseUnit>,
    pub display_units: Vec<DisplayUnit>,
}

/// `<BaseUnit>`: the SI exponents, and `value_SI = factor·value + offset`
/// (FMI 2.0 §2.2.2).
#[derive(Debug, Clone, PartialEq)]
pub struct BaseUnit {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
    pub factor: f64,
    pub offset: f64,
}

impl Default for BaseUnit {
    fn default() -> Self {
        BaseUnit { kg: 0, m: 0, s: 0, a: 0, k: 0, mol: 0, cd: 0, rad: 0, factor: 1.0, offset: 0.0 }
    }
}

/// `<DisplayUnit>`: `display = factor·unit + offset`.
#[derive(Debug, Clone, PartialEq)]
pub struct DisplayUnit {
    pub name: String,
    pub factor: f64,
    pub offset: f64,
}

/// `<SimpleType>` of `<TypeDefinitions>`.
#[derive(Debug, Clone, PartialEq)]
pub struct SimpleType {
    pub name: String,
    pub description: Option<String>,
    pub kind: TypeKind,
}

#[derive(Debug, Clone, PartialEq)]
pub enum TypeKind {
    Real(RealAttributes),
    Integer { quantity: Option<String>, min: Option<i32>, max: Option<i32> },
    Boolean,
    String,
    Enumeration { quantity: Option<String>, items: Vec<EnumItem> },
}

/// The attributes shared by `<Real>` in a SimpleType and in a ScalarVariable.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RealAttributes {
    pub quantity: Option<String>,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    pub relative_quantity: bool,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub nominal: Option<f64>,
    pub unbounded: bool,
}

/// `<Item name value description>` of an Enumeration type.
#[derive(Debug, Clone, PartialEq)]
pub struct EnumItem {
    pub name: String,
    pub value: i32,
    pub description: Option<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct LogCategory {
    pub name: String,
    pub description: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Default)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// Which typed child a ScalarVariable has.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl VarType {
    pub fn name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Enumeration => "Enumeration",
        }
    }
}

/// `<ScalarVariable>` with its typed child's attributes. `min`/`max` of an
/// Integer or Enumeration are held as f64 (exact for every i32).
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub description: Option<String>,
    pub causality: Causality,
    pub variability: Variability,
    /// The effective `initial` (given, or the standard's default); `None`
    /// where the standard allows none (inputs, the independent variable).
    pub initial: Option<Initial>,
    /// Whether `initial` was written in the XML.
    pub initial_given: bool,
    pub can_handle_multiple_set_per_time_instant: Option<bool>,
    pub var_type: VarType,
    pub declared_type: Option<String>,
    pub start: Option<Value>,
    pub quantity: Option<String>,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    pub relative_quantity: bool,
    pub unbounded: bool,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub nominal: Option<f64>,
    /// 1-based index of the state this variable is the derivative of.
    pub derivative: Option<u32>,
    pub reinit: bool,
    /// Where the element is in the XML.
    pub pos: Pos,
}

/// An `<Unknown>` of ModelStructure (indices are 1-based, as in the XML).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Unknown {
    pub index: u32,
    /// `None`: attribute absent (depends on everything); `Some(vec![])`: on nothing.
    pub dependencies: Option<Vec<u32>>,
    pub dependencies_kind: Option<Vec<String>>,
}

#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModelStructure {
    pub outputs: Vec<Unknown>,
    pub derivatives: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
}

impl ModelDescription {
    /// The variable with this exact name.
    pub fn variable_by_name(&self, name: &str) -> Option<&ScalarVariable> {
        self.model_variables.iter().find(|v| v.name == name)
    }

    /// The variable at a 1-based ModelStructure index.
    pub fn variable_by_index(&self, index: u32) -> Option<&ScalarVariable> {
        (index as usize).checked_sub(1).and_then(|i| self.model_variables.get(i))
    }

    pub fn type_definition(&self, name: &str) -> Option<&SimpleType> {
        self.type_definitions.iter().find(|t| t.name == name)
    }

    pub fn unit_definition(&self, name: &str) -> Option<&Unit> {
        self.unit_definitions.iter().find(|u| u.name == name)
    }

    /// The variable's unit: its own, else its declared type's.
    pub fn effective_unit<'a>(&'a self, var: &'a ScalarVariable) -> Option<&'a str> {
        if let Some(u) = var.unit.as_deref() {
            return Some(u);
        }
        let t = self.type_definition(var.declared_type.as_deref()?)?;
        match &t.kind {
            TypeKind::Real(r) => r.unit.as_deref(),
            _ => None,
        }
    }

    /// The items of an Enumeration variable's declared type.
    pub fn enumeration_items(&self, var: &ScalarVariable) -> Option<&[EnumItem]> {
        let t = self.type_definition(var.declared_type.as_deref()?)?;
        match &t.kind {
            TypeKind::Enumeration { items, .. } => Some(items),
            _ => None,
        }
    }

    /// Every variable with causality output, in document order.
    pub fn outputs(&self) -> impl Iterator<Item = &ScalarVariable> {
        self.model_variables.iter().filter(|v| v.causality == Causality::Output)
    }
}

// ---------------------------------------------------------------------------
// A minimal element tree
// ---------------------------------------------------------------------------

#[derive(Debug)]
pub(crate) struct Element {
    pub(crate) name: String,
    pub(crate) attrs: Vec<(String, String)>,
    pub(crate) children: Vec<Element>,
    pub(crate) pos: Pos,
}

fn position(src: &str, byte: usize) -> Pos {
    let byte = byte.min(src.len());
    let before = &src.as_bytes()[..byte];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let line_start = before.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
    Pos { line, column: byte - line_start + 1, byte }
}

/// Line and column of increasing byte offsets in one pass: [`position`]
/// scans from the start of the text, which made reading a document
/// quadratic in its size (one scan per element).
struct Locator<'a> {
    src: &'a [u8],
    byte: usize,
    line: usize,
    line_start: usize,
}

impl<'a> Locator<'a> {
    fn new(src: &'a str) -> Self {
        Locator { src: src.as_bytes(), byte: 0, line: 1, line_start: 0 }
    }
    fn at(&mut self, byte: usize) -> Pos {
        let byte = byte.min(self.src.len());
        if byte < self.byte {
            *self = Locator { src: self.src, byte: 0, line: 1, line_start: 0 };
        }
        for (i, b) in self.src[self.byte..byte].iter().enumerate() {
            if *b == b'\n' {
                self.line += 1;
                self.line_start = self.byte + i + 1;
            }
        }
        self.byte = byte;
        Pos { line: self.line, column: byte - self.line_start + 1, byte }
    }
}

/// Elements nested deeper than this are refused: a modelDescription.xml
/// needs five levels (vendor annotations a few more), and the tree is
/// dropped recursively, so a document of 100 000 nested elements would
/// overflow the stack.
const MAX_DEPTH: usize = 256;

fn start_element(e: &BytesStart<'_>, pos: Pos) -> Result<Element, ParseError> {
    let name = e.name().as_ref().to_owned();
    let mut attrs = Vec::new();
    for a in e.attributes() {
        let a = a.map_err(|err| ParseError::Xml { pos, message: format!("in <{name}>: {err}") })?;
        let key = a.key.as_ref().to_owned();
        let value = a
            .normalized_value(quick_xml::XmlVersion::Implicit1_0)
            .map_err(|err| ParseError::Xml { pos, message: format!("in <{name}> attribute {key}: {err}") })?
            .into_owned();
        attrs.push((key, value));
    }
    Ok(Element { name, attrs, children: Vec::new(), pos })
}

pub(crate) fn parse_tree(src: &str) -> Result<Element, ParseError> {
    let mut reader = Reader::from_str(src);
    reader.config_mut().trim_text(true);
    let mut stack: Vec<Element> = Vec::new();
    let mut root: Option<Element> = None;
    let mut loc = Locator::new(src);
    loop {
        let offset = reader.buffer_position() as usize;
        let ev = reader.read_event().map_err(|err| ParseError::Xml {
            pos: position(src, reader.error_position() as usize),
            message: err.to_string(),
        })?;
        let start_at = |o: usize| {
            // buffer_position before the event points at or before its '<'.
            o + src[o..].find('<').unwrap_or(0)
        };
        match ev {
            Event::Start(e) => {
                let el = start_element(&e, loc.at(start_at(offset)))?;
                if stack.len() >= MAX_DEPTH {
                    return Err(ParseError::Xml {
                        pos: el.pos,
                        message: format!("elements nested deeper than {MAX_DEPTH} levels"),
                    });
                }
                stack.push(el);
            }
            Event::Empty(e) => {
                let el = start_element(&e, loc.at(start_at(offset)))?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None if root.is_none() => root = Some(el),
                    None => return Err(ParseError::Xml { pos: el.pos, message: "more than one root element".into() }),
                }
            }
            Event::End(_) => {
                let el = stack.pop().ok_or_else(|| ParseError::Xml {
                    pos: position(src, offset),
                    message: "unexpected closing tag".into(),
                })?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None if root.is_none() => root = Some(el),
                    None => return Err(ParseError::Xml { pos: el.pos, message: "more than one root element".into() }),
                }
            }
            Event::Text(t) if stack.is_empty() && !t.as_ref().trim().is_empty() => {
                return Err(ParseError::Xml {
                    pos: position(src, offset),
                    message: "text outside the root element".into(),
                });
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if let Some(open) = stack.last() {
        return Err(ParseError::Xml {
            pos: position(src, src.len()),
            message: format!("unexpected end of document: <{}> (opened at {}) is not closed", open.name, open.pos),
        });
    }
    root.ok_or_else(|| ParseError::Xml { pos: position(src, 0), message: "no root element".into() })
}

impl Element {
    fn attr(&self, key: &str) -> Option<&str> {
        self.attrs.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
    }
    fn string(&self, key: &str) -> Option<String> {
        self.attr(key).map(str::to_owned)
    }
    fn required(&self, key: &'static str) -> Result<String, ParseError> {
        self.string(key).ok_or_else(|| ParseError::MissingAttribute {
            element: self.name.clone(),
            attribute: key,
            pos: self.pos,
        })
    }
    fn bad(&self, key: &str, value: &str, reason: impl Into<String>) -> ParseError {
        ParseError::BadAttribute {
            element: self.name.clone(),
            attribute: key.to_owned(),
            value: value.to_owned(),
            reason: reason.into(),
            pos: self.pos,
        }
    }
    fn parsed<T: std::str::FromStr>(&self, key: &str, what: &str) -> Result<Option<T>, ParseError> {
        match self.attr(key) {
            None => Ok(None),
            Some(v) => v.trim().parse::<T>().map(Some).map_err(|_| self.bad(key, v, format!("not {what}"))),
        }
    }
    fn real(&self, key: &str) -> Result<Option<f64>, ParseError> {
        match self.attr(key) {
            None => Ok(None),
            Some(v) => parse_xs_double(v).map(Some).ok_or_else(|| self.bad(key, v, "not a number (xs:double)")),
        }
    }
    fn int(&self, key: &str) -> Result<Option<i32>, ParseError> {
        self.parsed::<i32>(key, "a 32-bit integer")
    }
    fn uint(&self, key: &str) -> Result<Option<u32>, ParseError> {
        self.parsed::<u32>(key, "an unsigned 32-bit integer")
    }
    fn boolean(&self, key: &str) -> Result<Option<bool>, ParseError> {
        match self.attr(key) {
            None => Ok(None),
            Some(v) => parse_xs_boolean(v).map(Some).ok_or_else(|| self.bad(key, v, "not a boolean (true/false/1/0)")),
        }
    }
    fn flag(&self, key: &str) -> Result<bool, ParseError> {
        Ok(self.boolean(key)?.unwrap_or(false))
    }
    fn child(&self, name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.name == name)
    }
    fn children_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Element> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }
}

/// xs:double: decimal or scientific notation, plus INF, -INF, NaN.
fn parse_xs_double(s: &str) -> Option<f64> {
    let s = s.trim();
    match s {
        "INF" | "+INF" => Some(f64::INFINITY),
        "-INF" => Some(f64::NEG_INFINITY),
        "NaN" => Some(f64::NAN),
        _ if s.chars().all(|c| c.is_ascii_digit() || matches!(c, '+' | '-' | '.' | 'e' | 'E')) && !s.is_empty() => {
            s.parse().ok()
        }
        _ => None,
    }
}

fn parse_xs_boolean(s: &str) -> Option<bool> {
    match s.trim() {
        "true" | "1" => Some(true),
        "false" | "0" => Some(false),
        _ => None,
    }
}

// ---------------------------------------------------------------------------
// Tree → typed structures
// ---------------------------------------------------------------------------

/// Parses the text of a modelDescription.xml. The version is checked first
/// (so an FMI 1.0 or 3.0 file is reported as such, not as a list of missing
/// attributes), then the CoSimulation element, then everything else.
pub fn parse(src: &str) -> Result<ModelDescription, ParseError> {
    let root = parse_tree(src)?;
    if root.name != "fmiModelDescription" {
        return Err(ParseError::WrongRoot { found: root.name });
    }
    let fmi_version = root.required("fmiVersion")?;
    if fmi_version.trim() != "2.0" {
        return Err(ParseError::UnsupportedVersion { found: fmi_version });
    }
    let cs = root.child("CoSimulation").ok_or(ParseError::NoCoSimulation)?;

    let mut md = ModelDescription {
        fmi_version,
        model_name: root.required("modelName")?,
        guid: root.required("guid")?,
        description: root.string("description"),
        author: root.string("author"),
        version: root.string("version"),
        copyright: root.string("copyright"),
        license: root.string("license"),
        generation_tool: root.string("generationTool"),
        generation_date_and_time: root.string("generationDateAndTime"),
        variable_naming_convention: match root.attr("variableNamingConvention") {
            None | Some("flat") => NamingConvention::Flat,
            Some("structured") => NamingConvention::Structured,
            Some(v) => return Err(root.bad("variableNamingConvention", v, "expected flat or structured")),
        },
        number_of_event_indicators: root.uint("numberOfEventIndicators")?.unwrap_or(0),
        model_exchange_identifier: root.child("ModelExchange").and_then(|me| me.string("modelIdentifier")),
        co_simulation: parse_co_simulation(cs)?,
        ..Default::default()
    };

    if let Some(ud) = root.child("UnitDefinitions") {
        for u in ud.children_named("Unit") {
            md.unit_definitions.push(parse_unit(u)?);
        }
    }
    if let Some(td) = root.child("TypeDefinitions") {
        for t in td.children_named("SimpleType") {
            md.type_definitions.push(parse_simple_type(t)?);
        }
    }
    if let Some(lc) = root.child("LogCategories") {
        for c in lc.children_named("Category") {
            md.log_categories.push(LogCategory { name: c.required("name")?, description: c.string("description") });
        }
    }
    if let Some(de) = root.child("DefaultExperiment") {
        md.default_experiment = Some(DefaultExperiment {
            start_time: de.real("startTime")?,
            stop_time: de.real("stopTime")?,
            tolerance: de.real("tolerance")?,
            step_size: de.real("stepSize")?,
        });
    }
    let mv = root.child("ModelVariables").ok_or_else(|| ParseError::Invalid {
        element: "fmiModelDescription".into(),
        reason: "no <ModelVariables> element".into(),
        pos: root.pos,
    })?;
    for v in mv.children_named("ScalarVariable") {
        let var = parse_variable(v, &md)?;
        md.model_variables.push(var);
    }
    let ms = root.child("ModelStructure").ok_or_else(|| ParseError::Invalid {
        element: "fmiModelDescription".into(),
        reason: "no <ModelStructure> element".into(),
        pos: root.pos,
    })?;
    let n = md.model_variables.len() as u32;
    let unknowns = |name: &str| -> Result<Vec<Unknown>, ParseError> {
        let mut out = Vec::new();
        if let Some(list) = ms.child(name) {
            for u in list.children_named("Unknown") {
                out.push(parse_unknown(u, n)?);
            }
        }
        Ok(out)
    };
    md.model_structure = ModelStructure {
        outputs: unknowns("Outputs")?,
        derivatives: unknowns("Derivatives")?,
        initial_unknowns: unknowns("InitialUnknowns")?,
    };
    Ok(md)
}

fn parse_co_simulation(cs: &Element) -> Result<CoSimulation, ParseError> {
    let mut out = CoSimulation {
        model_identifier: cs.required("modelIdentifier")?,
        needs_execution_tool: cs.flag("needsExecutionTool")?,
        can_handle_variable_communication_step_size: cs.flag("canHandleVariableCommunicationStepSize")?,
        can_interpolate_inputs: cs.flag("canInterpolateInputs")?,
        max_output_derivative_order: cs.uint("maxOutputDerivativeOrder")?.unwrap_or(0),
        can_run_asynchronuously: cs.flag("canRunAsynchronuously")?,
        can_be_instantiated_only_once_per_process: cs.flag("canBeInstantiatedOnlyOncePerProcess")?,
        can_not_use_memory_management_functions: cs.flag("canNotUseMemoryManagementFunctions")?,
        can_get_and_set_fmu_state: cs.flag("canGetAndSetFMUstate")?,
        can_serialize_fmu_state: cs.flag("canSerializeFMUstate")?,
        provides_directional_derivative: cs.flag("providesDirectionalDerivative")?,
        source_files: Vec::new(),
    };
    let id = &out.model_identifier;
    if id.is_empty() || id.contains(['/', '\\']) || id.contains("..") {
        return Err(cs.bad("modelIdentifier", id, "not a valid file name"));
    }
    if let Some(sf) = cs.child("SourceFiles") {
        for f in sf.children_named("File") {
            out.source_files.push(f.required("name")?);
        }
    }
    Ok(out)
}

fn parse_unit(u: &Element) -> Result<Unit, ParseError> {
    let base_unit = match u.child("BaseUnit") {
        None => None,
        Some(b) => {
            let e = |k: &str| -> Result<i32, ParseError> { Ok(b.int(k)?.unwrap_or(0)) };
            Some(BaseUnit {
                kg: e("kg")?,
                m: e("m")?,
                s: e("s")?,
                a: e("A")?,
                k: e("K")?,
                mol: e("mol")?,
                cd: e("cd")?,
                rad: e("rad")?,
                factor: b.real("factor")?.unwrap_or(1.0),
                offset: b.real("offset")?.unwrap_or(0.0),
            })
        }
    };
    let mut display_units = Vec::new();
    for d in u.children_named("DisplayUnit") {
        display_units.push(DisplayUnit {
            name: d.required("name")?,
            factor: d.real("factor")?.unwrap_or(1.0),
            offset: d.real("offset")?.unwrap_or(0.0),
        });
    }
    Ok(Unit { name: u.required("name")?, base_unit, display_units })
}

fn real_attributes(e: &Element) -> Result<RealAttributes, ParseError> {
    Ok(RealAttributes {
        quantity: e.string("quantity"),
        unit: e.string("unit"),
        display_unit: e.string("displayUnit"),
        relative_quantity: e.flag("relativeQuantity")?,
        min: e.real("min")?,
        max: e.real("max")?,
        nominal: e.real("nominal")?,
        unbounded: e.flag("unbounded")?,
    })
}

const TYPE_ELEMENTS: [&str; 5] = ["Real", "Integer", "Boolean", "String", "Enumeration"];

fn parse_simple_type(t: &Element) -> Result<SimpleType, ParseError> {
    let name = t.required("name")?;
    let child =
        t.children.iter().find(|c| TYPE_ELEMENTS.contains(&c.name.as_str())).ok_or_else(|| ParseError::Invalid {
            element: format!("SimpleType name={name:?}"),
            reason: "no Real, Integer, Boolean, String or Enumeration child".into(),
            pos: t.pos,
        })?;
    let kind = match child.name.as_str() {
        "Real" => TypeKind::Real(real_attributes(child)?),
        "Integer" => {
            TypeKind::Integer { quantity: child.string("quantity"), min: child.int("min")?, max: child.int("max")? }
        }
        "Boolean" => TypeKind::Boolean,
        "String" => TypeKind::String,
        _ => {
            let mut items = Vec::new();
            for it in child.children_named("Item") {
                let value = it.int("value")?.ok_or_else(|| ParseError::MissingAttribute {
                    element: "Item".into(),
                    attribute: "value",
                    pos: it.pos,
                })?;
                items.push(EnumItem { name: it.required("name")?, value, description: it.string("description") });
            }
            if items.is_empty() {
                return Err(ParseError::Invalid {
                    element: format!("SimpleType name={name:?}"),
                    reason: "an Enumeration needs at least one Item".into(),
                    pos: child.pos,
                });
            }
            TypeKind::Enumeration { quantity: child.string("quantity"), items }
        }
    };
    Ok(SimpleType { name, description: t.string("description"), kind })
}

fn parse_variable(v: &Element, md: &ModelDescription) -> Result<ScalarVariable, ParseError> {
    let name = v.required("name")?;
    let bad = |reason: String| ParseError::BadVariable { name: name.clone(), reason, pos: v.pos };
    let value_reference = v.uint("valueReference")?.ok_or_else(|| ParseError::MissingAttribute {
        element: format!("ScalarVariable name={name:?}"),
        attribute: "valueReference",
        pos: v.pos,
    })?;
    let child = v
        .children
        .iter()
        .find(|c| TYPE_ELEMENTS.contains(&c.name.as_str()))
        .ok_or_else(|| bad("no Real, Integer, Boolean, String or Enumeration child".into()))?;
    let var_type = match child.name.as_str() {
        "Real" => VarType::Real,
        "Integer" => VarType::Integer,
        "Boolean" => VarType::Boolean,
        "String" => VarType::String,
        _ => VarType::Enumeration,
    };
    let causality = match v.attr("causality") {
        None | Some("local") => Causality::Local,
        Some("parameter") => Causality::Parameter,
        Some("calculatedParameter") => Causality::CalculatedParameter,
        Some("input") => Causality::Input,
        Some("output") => Causality::Output,
        Some("independent") => Causality::Independent,
        Some(o) => return Err(bad(format!("unknown causality {o:?}"))),
    };
    let variability = match v.attr("variability") {
        None if var_type == VarType::Real => Variability::Continuous,
        None => Variability::Discrete,
        Some("constant") => Variability::Constant,
        Some("fixed") => Variability::Fixed,
        Some("tunable") => Variability::Tunable,
        Some("discrete") => Variability::Discrete,
        Some("continuous") => Variability::Continuous,
        Some(o) => return Err(bad(format!("unknown variability {o:?}"))),
    };
    if variability == Variability::Continuous && var_type != VarType::Real {
        return Err(bad(format!("a {} variable cannot be continuous", var_type.name())));
    }
    use Causality as C;
    use Variability as V;
    let legal = match causality {
        C::Parameter | C::CalculatedParameter => matches!(variability, V::Fixed | V::Tunable),
        C::Input => matches!(variability, V::Discrete | V::Continuous),
        C::Output => matches!(variability, V::Constant | V::Discrete | V::Continuous),
        C::Local => true,
        C::Independent => variability == V::Continuous,
    };
    if !legal {
        return Err(bad(format!("illegal combination causality={causality:?} variability={variability:?}")));
    }
    let initial_given = v.attr("initial").is_some();
    let initial = match v.attr("initial") {
        Some("exact") => Some(Initial::Exact),
        Some("approx") => Some(Initial::Approx),
        Some("calculated") => Some(Initial::Calculated),
        Some(o) => return Err(bad(format!("unknown initial {o:?}"))),
        None => match (causality, variability) {
            (C::Input | C::Independent, _) => None,
            (_, V::Constant) | (C::Parameter, _) => Some(Initial::Exact),
            _ => Some(Initial::Calculated),
        },
    };
    if initial.is_some() && matches!(causality, C::Input | C::Independent) {
        return Err(bad("an input or the independent variable has no initial attribute".into()));
    }
    let declared_type = child.string("declaredType");
    if let Some(dt) = &declared_type {
        let t = md.type_definition(dt).ok_or_else(|| bad(format!("declaredType {dt:?} is not in TypeDefinitions")))?;
        let matches = matches!(
            (&t.kind, var_type),
            (TypeKind::Real(_), VarType::Real)
                | (TypeKind::Integer { .. }, VarType::Integer)
                | (TypeKind::Boolean, VarType::Boolean)
                | (TypeKind::String, VarType::String)
                | (TypeKind::Enumeration { .. }, VarType::Enumeration)
        );
        if !matches {
            return Err(bad(format!("declaredType {dt:?} is not a {} type", var_type.name())));
        }
    } else if var_type == VarType::Enumeration {
        return Err(bad("an Enumeration variable needs a declaredType".into()));
    }
    let start = match child.attr("start") {
        None => None,
        Some(s) => Some(match var_type {
            VarType::Real => Value::Real(child.real("start")?.unwrap_or_default()),
            VarType::Integer | VarType::Enumeration => Value::Integer(child.int("start")?.unwrap_or_default()),
            VarType::Boolean => Value::Boolean(child.boolean("start")?.unwrap_or_default()),
            VarType::String => Value::String(s.to_owned()),
        }),
    };
    let (min, max) = match var_type {
        VarType::Real => (child.real("min")?, child.real("max")?),
        VarType::Integer | VarType::Enumeration => (child.int("min")?.map(f64::from), child.int("max")?.map(f64::from)),
        _ => (None, None),
    };
    let is_real = var_type == VarType::Real;
    Ok(ScalarVariable {
        value_reference,
        description: v.string("description"),
        causality,
        variability,
        initial,
        initial_given,
        can_handle_multiple_set_per_time_instant: v.boolean("canHandleMultipleSetPerTimeInstant")?,
        var_type,
        declared_type,
        start,
        quantity: child.string("quantity"),
        unit: if is_real { child.string("unit") } else { None },
        display_unit: if is_real { child.string("displayUnit") } else { None },
        relative_quantity: is_real && child.flag("relativeQuantity")?,
        unbounded: is_real && child.flag("unbounded")?,
        min,
        max,
        nominal: if is_real { child.real("nominal")? } else { None },
        derivative: if is_real { child.uint("derivative")? } else { None },
        reinit: is_real && child.flag("reinit")?,
        pos: v.pos,
        name,
    })
}

fn parse_unknown(u: &Element, n_vars: u32) -> Result<Unknown, ParseError> {
    let index = u.uint("index")?.ok_or_else(|| ParseError::MissingAttribute {
        element: "Unknown".into(),
        attribute: "index",
        pos: u.pos,
    })?;
    let check = |i: u32, key: &str, raw: &str| {
        if i == 0 || i > n_vars {
            Err(u.bad(key, raw, format!("index {i} is outside 1..={n_vars}")))
        } else {
            Ok(i)
        }
    };
    check(index, "index", u.attr("index").unwrap_or_default())?;
    let dependencies = match u.attr("dependencies") {
        None => None,
        Some(raw) => {
            let mut deps = Vec::new();
            for w in raw.split_whitespace() {
                let i: u32 = w.parse().map_err(|_| u.bad("dependencies", raw, format!("{w:?} is not an index")))?;
                deps.push(check(i, "dependencies", raw)?);
            }
            Some(deps)
        }
    };
    let dependencies_kind = match u.attr("dependenciesKind") {
        None => None,
        Some(raw) => {
            let kinds: Vec<String> = raw.split_whitespace().map(str::to_owned).collect();
            for k in &kinds {
                if !matches!(k.as_str(), "dependent" | "constant" | "fixed" | "tunable" | "discrete") {
                    return Err(u.bad("dependenciesKind", raw, format!("unknown kind {k:?}")));
                }
            }
            if dependencies.as_ref().map(Vec::len) != Some(kinds.len()) {
                return Err(u.bad("dependenciesKind", raw, "needs one kind per entry of dependencies"));
            }
            Some(kinds)
        }
    };
    Ok(Unknown { index, dependencies, dependencies_kind })
}
