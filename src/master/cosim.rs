//! Coupled FMUs: an SSP system (an .ssp archive with SystemStructure.ssd
//! and the .fmu files it names) run with a fixed communication step by
//! Jacobi or Gauss–Seidel coupling, optionally with rollback.
//!
//! The SSD is read as fmpy 0.3.32's `fmpy.ssp.ssd` reads it: elements are
//! matched by namespace URI (any prefix) and local name; components are
//! `ssd:System/ssd:Elements/ssd:Component` with `source` and
//! `ssd:Connectors/ssd:Connector`; connections
//! `ssd:Connections/ssd:Connection` (startElement.startConnector →
//! endElement.endConnector); parameter values inline
//! (`ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues/ssv:ParameterSet`)
//! or in an .ssv file of the archive (`source`). Unlike fmpy the bindings
//! are applied (as start values, before initialization), connections are
//! propagated in initialization mode (in connection order, the pass repeated
//! once per component), and outputs of the step
//! [t, t+h] are recorded at t+h, including a row at the start time.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use super::archive::{self, open_fmu, ArchiveLimits, Fmu};
use super::error::MasterError;
use super::instance::{FmuState, Instance, StepStatus};
use super::md::{self, Causality, Element, Value, VarType};
use super::simulate::{ColumnKind, SimResult};

pub const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
pub const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
pub const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
/// The Open Simulation Platform's annotations (the step size libcosim reads).
pub const NS_OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

/// How the components are coupled within a communication step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Algorithm {
    /// Every component steps from the outputs of the previous communication point.
    #[default]
    Jacobi,
    /// Components step one after another in connection order; each one's
    /// outputs are passed on before the next steps.
    GaussSeidel,
}

/// A connector of a component as the SSD declares it.
#[derive(Debug, Clone, PartialEq)]
pub struct SsdConnector {
    pub name: String,
    pub kind: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SsdComponent {
    pub name: String,
    pub source: String,
    pub connectors: Vec<SsdConnector>,
    /// Parameter values bound to this component: (variable name, value).
    pub parameters: Vec<(String, Value)>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SsdConnection {
    pub start_element: String,
    pub start_connector: String,
    pub end_element: String,
    pub end_connector: String,
}

/// The parts of a SystemStructure.ssd the master uses.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Ssd {
    pub name: String,
    pub system_name: String,
    pub components: Vec<SsdComponent>,
    pub connections: Vec<SsdConnection>,
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    /// The communication step of the DefaultExperiment: SSP 1.0 has no attribute for it, so it is
    /// read where libcosim reads it, `ssd:Annotations/ssc:Annotation[@type =
    /// "com.opensimulationplatform"]/osp:Algorithm/osp:FixedStepAlgorithm/@baseStepSize`.
    pub step_size: Option<f64>,
}

/// An element with its namespace resolved.
struct NsEl {
    ns: String,
    local: String,
    attrs: Vec<(String, String)>,
    children: Vec<NsEl>,
    line: usize,
}

impl NsEl {
    fn resolve(e: &Element, scope: &HashMap<String, String>) -> NsEl {
        let mut scope = scope.clone();
        let mut attrs = Vec::new();
        for (k, v) in &e.attrs {
            if k == "xmlns" {
                scope.insert(String::new(), v.clone());
            } else if let Some(p) = k.strip_prefix("xmlns:") {
                scope.insert(p.to_owned(), v.clone());
            } else {
                attrs.push((k.clone(), v.clone()));
            }
        }
        let (prefix, local) = match e.name.split_once(':') {
            Some((p, l)) => (p.to_owned(), l.to_owned()),
            None => (String::new(), e.name.clone()),
        };
        let ns = scope.get(&prefix).cloned().unwrap_or_default();
        let children = e.children.iter().map(|c| NsEl::resolve(c, &scope)).collect();
        NsEl { ns, local, attrs, children, line: e.pos.line }
    }
    fn attr(&self, key: &str) -> Option<&str> {
        self.attrs.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
    }
    fn is(&self, ns: &str, local: &str) -> bool {
        self.ns == ns && self.local == local
    }
    fn child(&self, ns: &str, local: &str) -> Option<&NsEl> {
        self.children.iter().find(|c| c.is(ns, local))
    }
    fn children<'a>(&'a self, ns: &'a str, local: &'a str) -> impl Iterator<Item = &'a NsEl> + 'a {
        self.children.iter().filter(move |c| c.is(ns, local))
    }
    /// `a/b/c` below self, all in namespace `ns` unless a step is `prefix:local`.
    fn path<'a>(&'a self, steps: &[(&'a str, &'a str)]) -> Vec<&'a NsEl> {
        let mut cur = vec![self];
        for (ns, local) in steps {
            cur = cur.into_iter().flat_map(|e| e.children(ns, local)).collect();
        }
        cur
    }
}

fn parse_ns_tree(text: &str) -> Result<NsEl, String> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let root = md::parse_tree(text).map_err(|e| format!("malformed XML: {e}"))?;
    Ok(NsEl::resolve(&root, &HashMap::new()))
}

fn real_attr(e: &NsEl, key: &str) -> Result<Option<f64>, String> {
    match e.attr(key) {
        None => Ok(None),
        Some(s) => s
            .trim()
            .parse::<f64>()
            .map(Some)
            .map_err(|_| format!("line {}: <{}> {key}={s:?} is not a number", e.line, e.local)),
    }
}

/// The parameters of an `ssv:ParameterSet` element: (name, value).
fn parameter_set(set: &NsEl) -> Result<Vec<(String, Value)>, String> {
    let mut out = Vec::new();
    for p in set.path(&[(NS_SSV, "Parameters"), (NS_SSV, "Parameter")]) {
        let name = p.attr("name").ok_or_else(|| format!("line {}: <ssv:Parameter> without a name", p.line))?;
        let typed = p
            .children
            .iter()
            .find(|c| c.ns == NS_SSV)
            .ok_or_else(|| format!("line {}: parameter {name:?} has no value element", p.line))?;
        let text = typed
            .attr("value")
            .ok_or_else(|| format!("line {}: parameter {name:?}: <ssv:{}> has no value", typed.line, typed.local))?;
        let bad = || format!("line {}: parameter {name:?}: {text:?} is not a valid {}", typed.line, typed.local);
        let value = match typed.local.as_str() {
            "Real" => Value::Real(text.trim().parse().map_err(|_| bad())?),
            "Integer" | "Enumeration" => match text.trim().parse::<i32>() {
                Ok(i) => Value::Integer(i),
                Err(_) if typed.local == "Enumeration" => Value::String(text.to_owned()),
                Err(_) => return Err(bad()),
            },
            "Boolean" => match text.trim() {
                "true" | "1" => Value::Boolean(true),
                "false" | "0" => Value::Boolean(false),
                _ => return Err(bad()),
            },
            "String" => Value::String(text.to_owned()),
            other => return Err(format!("line {}: parameter {name:?}: type {other} is not supported", typed.line)),
        };
        out.push((name.to_owned(), value));
    }
    Ok(out)
}

/// The parameter values of the `ssd:ParameterBindings` of `el`; `read`
/// returns the text of an .ssv file named by a binding's `source`.
fn bindings(el: &NsEl, read: &dyn Fn(&str) -> Result<String, String>) -> Result<Vec<(String, Value)>, String> {
    let mut out = Vec::new();
    for b in el.path(&[(NS_SSD, "ParameterBindings"), (NS_SSD, "ParameterBinding")]) {
        let prefix = b.attr("prefix").unwrap_or("");
        let mut values = Vec::new();
        if let Some(src) = b.attr("source") {
            let text = read(src)?;
            let root = parse_ns_tree(&text).map_err(|e| format!("{src}: {e}"))?;
            if !root.is(NS_SSV, "ParameterSet") {
                return Err(format!("{src}: the root element is not ssv:ParameterSet"));
            }
            values.extend(parameter_set(&root).map_err(|e| format!("{src}: {e}"))?);
        }
        for set in b.path(&[(NS_SSD, "ParameterValues"), (NS_SSV, "ParameterSet")]) {
            values.extend(parameter_set(set)?);
        }
        if b.child(NS_SSD, "ParameterMapping").is_some() {
            return Err(format!("line {}: ParameterMapping is not supported", b.line));
        }
        out.extend(values.into_iter().map(|(n, v)| (format!("{prefix}{n}"), v)));
    }
    Ok(out)
}

/// Parses SystemStructure.ssd; `read` gives the text of other files of the
/// archive (parameter sets bound by `source`).
pub fn parse_ssd(text: &str, read: &dyn Fn(&str) -> Result<String, String>) -> Result<Ssd, String> {
    let root = parse_ns_tree(text)?;
    if !root.is(NS_SSD, "SystemStructureDescription") {
        return Err(format!(
            "the root element is <{}> in namespace {:?}, not ssd:SystemStructureDescription ({NS_SSD})",
            root.local, root.ns
        ));
    }
    let system = root.child(NS_SSD, "System").ok_or("no ssd:System element")?;
    let mut ssd = Ssd {
        name: root.attr("name").unwrap_or("").to_owned(),
        system_name: system.attr("name").unwrap_or("").to_owned(),
        ..Default::default()
    };
    if let Some(de) = root.child(NS_SSD, "DefaultExperiment") {
        ssd.start_time = real_attr(de, "startTime")?;
        ssd.stop_time = real_attr(de, "stopTime")?;
        let osp = de
            .path(&[(NS_SSD, "Annotations"), (NS_SSC, "Annotation")])
            .into_iter()
            .filter(|a| a.attr("type") == Some("com.opensimulationplatform"))
            .flat_map(|a| a.path(&[(NS_OSP, "Algorithm"), (NS_OSP, "FixedStepAlgorithm")]))
            .next();
        if let Some(f) = osp {
            let h = real_attr(f, "baseStepSize")?
                .ok_or_else(|| format!("line {}: osp:FixedStepAlgorithm has no baseStepSize", f.line))?;
            if !(h.is_finite() && h > 0.0) {
                return Err(format!("line {}: osp:FixedStepAlgorithm baseStepSize = {h} s must be positive", f.line));
            }
            ssd.step_size = Some(h);
        }
    }
    let elements = system.child(NS_SSD, "Elements");
    if let Some(sub) = elements.and_then(|e| e.child(NS_SSD, "System")) {
        return Err(format!("line {}: nested systems are not supported", sub.line));
    }
    for c in elements.into_iter().flat_map(|e| e.children(NS_SSD, "Component")) {
        let name = c.attr("name").ok_or_else(|| format!("line {}: a component without a name", c.line))?;
        let source = c.attr("source").ok_or_else(|| format!("line {}: component {name:?} has no source", c.line))?;
        if let Some(t) = c.attr("type") {
            if t != "application/x-fmu-sharedlibrary" {
                return Err(format!("line {}: component {name:?} has type {t:?}; only FMUs are supported", c.line));
            }
        }
        if ssd.components.iter().any(|o| o.name == name) {
            return Err(format!("line {}: two components are named {name:?}", c.line));
        }
        let mut connectors = Vec::new();
        for k in c.path(&[(NS_SSD, "Connectors"), (NS_SSD, "Connector")]) {
            let cname = k.attr("name").ok_or_else(|| format!("line {}: a connector without a name", k.line))?;
            let kind =
                k.attr("kind").ok_or_else(|| format!("line {}: connector {name}.{cname} has no kind", k.line))?;
            connectors.push(SsdConnector { name: cname.to_owned(), kind: kind.to_owned() });
        }
        let parameters = bindings(c, read)?;
        ssd.components.push(SsdComponent { name: name.to_owned(), source: source.to_owned(), connectors, parameters });
    }
    // System-level bindings name `Component.variable`.
    for (pname, value) in bindings(system, read)? {
        let target = ssd
            .components
            .iter_mut()
            .find(|c| pname.strip_prefix(c.name.as_str()).is_some_and(|r| r.starts_with('.')))
            .ok_or_else(|| format!("parameter {pname:?} of the system names no component (Component.variable)"))?;
        let var = pname[target.name.len() + 1..].to_owned();
        target.parameters.push((var, value));
    }
    for k in system.path(&[(NS_SSD, "Connections"), (NS_SSD, "Connection")]) {
        let get = |a: &str| {
            k.attr(a).map(str::to_owned).ok_or_else(|| {
                format!(
                    "line {}: a connection without {a} (connections to the system's own connectors are not supported)",
                    k.line
                )
            })
        };
        if k.child(NS_SSD, "LinearTransformation").is_some()
            || k.children.iter().any(|c| c.local.ends_with("Transformation"))
        {
            return Err(format!("line {}: transformations on connections are not supported", k.line));
        }
        ssd.connections.push(SsdConnection {
            start_element: get("startElement")?,
            start_connector: get("startConnector")?,
            end_element: get("endElement")?,
            end_connector: get("endConnector")?,
        });
    }
    if ssd.components.is_empty() {
        return Err("the system has no components".into());
    }
    Ok(ssd)
}

/// An opened .ssp: its unpacked files, the SSD and one opened FMU per component.
#[derive(Debug)]
pub struct SspSystem {
    pub ssd: Ssd,
    pub fmus: Vec<Fmu>,
    path: PathBuf,
    _dir: tempfile::TempDir,
}

impl SspSystem {
    pub fn path(&self) -> &Path {
        &self.path
    }
    /// Binds `value` to `variable` of `component` (a start value applied before initialization,
    /// as the SSD's own bindings), replacing the SSD's binding of that variable if it has one.
    pub fn bind(&mut self, component: &str, variable: &str, value: Value) -> Result<(), MasterError> {
        let c = self.ssd.components.iter_mut().find(|c| c.name == component).ok_or_else(|| {
            MasterError::Argument(format!("--set {component}.{variable}: the system has no component {component:?}"))
        })?;
        c.parameters.retain(|(n, _)| n != variable);
        c.parameters.push((variable.to_owned(), value));
        Ok(())
    }
}

/// Opens an .ssp archive: unpacks it safely (as an .fmu), parses
/// SystemStructure.ssd and opens every component's .fmu.
pub fn open_ssp(path: impl AsRef<Path>) -> Result<SspSystem, MasterError> {
    let path = path.as_ref();
    let err = |message: String| MasterError::Ssp { path: path.to_owned(), message };
    let meta = std::fs::metadata(path).map_err(|error| MasterError::Io { path: path.to_owned(), error })?;
    if meta.len() == 0 || meta.is_dir() {
        return Err(err("not an .ssp archive (an empty file or a directory)".into()));
    }
    let parent = std::env::temp_dir();
    let dir = tempfile::Builder::new()
        .prefix("wheelroad-ssp-")
        .tempdir_in(&parent)
        .map_err(|error| MasterError::Io { path: parent, error })?;
    archive::unpack(path, dir.path(), ArchiveLimits::default())?;
    let root = dir.path().to_owned();
    let ssd_path = root.join("SystemStructure.ssd");
    if !ssd_path.is_file() {
        return Err(err("no SystemStructure.ssd at the top level of the archive".into()));
    }
    let text = std::fs::read_to_string(&ssd_path).map_err(|e| err(format!("SystemStructure.ssd: {e}")))?;
    let read = |name: &str| -> Result<String, String> {
        let rel = archive::safe_entry_path(name).map_err(|r| format!("{name:?}: {r}"))?;
        std::fs::read_to_string(root.join(rel)).map_err(|e| format!("{name}: cannot read it from the archive: {e}"))
    };
    let ssd = parse_ssd(&text, &read).map_err(|m| err(format!("SystemStructure.ssd: {m}")))?;
    let mut fmus = Vec::new();
    for c in &ssd.components {
        let rel = archive::safe_entry_path(&c.source)
            .map_err(|r| err(format!("component {:?}: source {:?}: {r}", c.name, c.source)))?;
        let p = root.join(rel);
        if !p.is_file() {
            return Err(err(format!("component {:?}: {} is not in the archive", c.name, c.source)));
        }
        let fmu = open_fmu(&p).map_err(|e| err(format!("component {:?} ({}): {e}", c.name, c.source)))?;
        fmus.push(fmu);
    }
    Ok(SspSystem { ssd, fmus, path: path.to_owned(), _dir: dir })
}

/// Options of a coupled run.
#[derive(Debug, Clone)]
pub struct CosimOptions {
    /// Communication step [s] (`wheelroad cosim` takes the SSD's [`Ssd::step_size`] when no --step is given).
    pub step: f64,
    /// Default: the SSD's DefaultExperiment, else 0.
    pub start: Option<f64>,
    /// Default: the SSD's DefaultExperiment (else an error).
    pub stop: Option<f64>,
    pub algorithm: Algorithm,
    /// Save every state before each step; on fmi2Discard restore all and
    /// redo the step in halves, down to `step / max_halvings_factor`.
    pub rollback: bool,
    /// The smallest step of a rollback is `step / min_step_divisor`.
    pub min_step_divisor: f64,
    /// `Component.variable` columns; empty: every connector of the SSD.
    pub record: Vec<String>,
    /// fmpy's convention (`fmpy.ssp.simulation.simulate_ssp`): no connection is propagated in
    /// initialization mode, every connected input gets 0 for the first step instead. Only to
    /// reproduce fmpy's results (tests/powertrain_systems.rs); the default propagates the outputs.
    pub connected_inputs_start_at_zero: bool,
}

impl Default for CosimOptions {
    fn default() -> Self {
        CosimOptions {
            step: 0.0,
            start: None,
            stop: None,
            algorithm: Algorithm::Jacobi,
            rollback: false,
            min_step_divisor: 1024.0,
            record: Vec::new(),
            connected_inputs_start_at_zero: false,
        }
    }
}

/// A resolved connection: value references and the base type.
struct Link {
    from: usize,
    from_vr: u32,
    to: usize,
    to_vr: u32,
    ty: VarType,
}

/// A value in transit along a link.
enum Carried {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// The value of the link's output now.
fn fetch(insts: &[Instance], l: &Link) -> Result<Carried, MasterError> {
    let a = &insts[l.from];
    Ok(match l.ty {
        VarType::Real => {
            let mut v = [0.0];
            a.get_real(&[l.from_vr], &mut v)?;
            Carried::Real(v[0])
        }
        VarType::Integer | VarType::Enumeration => {
            let mut v = [0];
            a.get_integer(&[l.from_vr], &mut v)?;
            Carried::Integer(v[0])
        }
        VarType::Boolean => {
            let mut v = [false];
            a.get_boolean(&[l.from_vr], &mut v)?;
            Carried::Boolean(v[0])
        }
        VarType::String => Carried::String(a.get_string(&[l.from_vr])?.swap_remove(0)),
    })
}

/// Sets the link's input to `v`.
fn deliver(insts: &[Instance], l: &Link, v: &Carried) -> Result<(), MasterError> {
    let b = &insts[l.to];
    match v {
        Carried::Real(x) => b.set_real(&[l.to_vr], &[*x]),
        Carried::Integer(i) => b.set_integer(&[l.to_vr], &[*i]),
        Carried::Boolean(x) => b.set_boolean(&[l.to_vr], &[*x]),
        Carried::String(t) => b.set_string(&[l.to_vr], &[t.as_str()]),
    }
}

/// The zero of the link's type (fmpy's start value of every connector).
fn zero(l: &Link) -> Carried {
    match l.ty {
        VarType::Real => Carried::Real(0.0),
        VarType::Integer | VarType::Enumeration => Carried::Integer(0),
        VarType::Boolean => Carried::Boolean(false),
        VarType::String => Carried::String(String::new()),
    }
}

struct Runner<'a> {
    insts: &'a [Instance],
    names: Vec<&'a str>,
    links: Vec<Link>,
    /// Components in stepping order (Gauss–Seidel).
    order: Vec<usize>,
    algorithm: Algorithm,
    states: Option<Vec<FmuState<'a>>>,
    min_step: f64,
}

enum MacroOutcome {
    Done,
    Discarded(usize),
}

impl<'a> Runner<'a> {
    fn push_outputs_of(&self, comp: usize) -> Result<(), MasterError> {
        for l in self.links.iter().filter(|l| l.from == comp) {
            deliver(self.insts, l, &fetch(self.insts, l)?)?;
        }
        Ok(())
    }
    /// Every output is read before any input is set, so an output with direct feedthrough
    /// (Road.fmu's heights from the positions) passes on the value of the communication point,
    /// as libcosim and fmpy pass it, not one already updated by this exchange.
    fn push_all(&self) -> Result<(), MasterError> {
        let values = self.links.iter().map(|l| fetch(self.insts, l)).collect::<Result<Vec<_>, _>>()?;
        for (l, v) in self.links.iter().zip(&values) {
            deliver(self.insts, l, v)?;
        }
        Ok(())
    }
    /// In initialization mode: every link in connection order, each output read after the inputs
    /// set before it (a direct feedthrough, as Road.fmu's heights from the positions, passes the
    /// position just set), the whole pass repeated once per component, so that any acyclic chain
    /// of feedthroughs settles (libcosim iterates its initial exchange the same way).
    fn propagate_initial_values(&self) -> Result<(), MasterError> {
        for _ in 0..self.insts.len() {
            for l in &self.links {
                deliver(self.insts, l, &fetch(self.insts, l)?)?;
            }
        }
        Ok(())
    }
    /// fmpy's start: every connected input 0.
    fn zero_all(&self) -> Result<(), MasterError> {
        for l in &self.links {
            deliver(self.insts, l, &zero(l))?;
        }
        Ok(())
    }

    /// One attempt of the macro step [t, t+h].
    /// `exchange`: whether a Jacobi step ends with its exchange (else [`Runner::finish`] does it,
    /// after the outputs are recorded).
    fn try_step(&self, t: f64, h: f64, exchange: bool) -> Result<MacroOutcome, MasterError> {
        match self.algorithm {
            Algorithm::Jacobi => {
                for &c in &self.order {
                    if self.insts[c].do_step(t, h)? == StepStatus::Discard {
                        return Ok(MacroOutcome::Discarded(c));
                    }
                }
                if exchange {
                    self.push_all()?;
                }
            }
            Algorithm::GaussSeidel => {
                for &c in &self.order {
                    if self.insts[c].do_step(t, h)? == StepStatus::Discard {
                        return Ok(MacroOutcome::Discarded(c));
                    }
                    self.push_outputs_of(c)?;
                }
            }
        }
        Ok(MacroOutcome::Done)
    }

    /// The exchange a Jacobi macro step left to its caller ([`Runner::step`] with `exchange` false).
    fn finish(&self) -> Result<(), MasterError> {
        match self.algorithm {
            Algorithm::Jacobi => self.push_all(),
            Algorithm::GaussSeidel => Ok(()),
        }
    }

    /// The macro step [t, t+h], halved recursively on discard when states are kept; a Jacobi
    /// step's final exchange only when `exchange` (the halves of a redone step exchange between
    /// them).
    fn step(&mut self, t: f64, h: f64, exchange: bool) -> Result<(), MasterError> {
        if let Some(states) = self.states.as_mut() {
            for (inst, s) in self.insts.iter().zip(states.iter_mut()) {
                inst.update_fmu_state(s)?;
            }
        }
        match self.try_step(t, h, exchange)? {
            MacroOutcome::Done => Ok(()),
            MacroOutcome::Discarded(c) => {
                let why = self.insts[c]
                    .logs()
                    .iter()
                    .rev()
                    .find(|r| r.status == crate::fmi2::types::fmi2Discard)
                    .map(|r| format!(": {}", r.message))
                    .unwrap_or_default();
                let Some(states) = self.states.as_ref() else {
                    return Err(MasterError::Simulation(format!(
                        "component {:?} discarded the step from t = {t} s by h = {h} s{why}; run with --rollback to redo such steps with smaller steps",
                        self.names[c]
                    )));
                };
                for (inst, s) in self.insts.iter().zip(states.iter()) {
                    inst.set_fmu_state(s)?;
                }
                let half = h / 2.0;
                if half < self.min_step * (1.0 - 1e-12) {
                    return Err(MasterError::Simulation(format!(
                        "component {:?} discarded the step from t = {t} s by h = {h} s{why}; halving it would go below the minimum step {} s",
                        self.names[c], self.min_step
                    )));
                }
                self.step(t, half, true)?;
                self.step(t + half, half, exchange)
            }
        }
    }
}

fn column_kind(ty: VarType) -> ColumnKind {
    match ty {
        VarType::Real | VarType::String => ColumnKind::Real,
        VarType::Integer | VarType::Enumeration => ColumnKind::Integer,
        VarType::Boolean => ColumnKind::Boolean,
    }
}

fn read_value(inst: &Instance, vr: u32, ty: VarType) -> Result<f64, MasterError> {
    Ok(match ty {
        VarType::Real => {
            let mut v = [0.0];
            inst.get_real(&[vr], &mut v)?;
            v[0]
        }
        VarType::Integer | VarType::Enumeration => {
            let mut v = [0];
            inst.get_integer(&[vr], &mut v)?;
            v[0] as f64
        }
        VarType::Boolean => {
            let mut v = [false];
            inst.get_boolean(&[vr], &mut v)?;
            v[0] as u8 as f64
        }
        VarType::String => f64::NAN,
    })
}

/// Runs the system; the result's columns are `time` and `Component.variable`.
pub fn cosimulate(sys: &SspSystem, o: &CosimOptions) -> Result<SimResult, MasterError> {
    let ssd = &sys.ssd;
    let bad = |message: String| MasterError::Ssp { path: sys.path.clone(), message };
    if !(o.step.is_finite() && o.step > 0.0) {
        return Err(MasterError::Argument(format!("--step {} must be a positive number of seconds", o.step)));
    }
    let start = o.start.or(ssd.start_time).unwrap_or(0.0);
    let stop = o
        .stop
        .or(ssd.stop_time)
        .ok_or_else(|| MasterError::Argument("no --stop given and the SSD has no DefaultExperiment stopTime".into()))?;
    if !(start.is_finite() && stop.is_finite() && stop > start) {
        return Err(MasterError::Argument(format!("stop time {stop} s must be after the start time {start} s")));
    }
    let index = |name: &str| ssd.components.iter().position(|c| c.name == name);
    let variable = |comp: usize, name: &str| -> Result<&md::ScalarVariable, MasterError> {
        let md = sys.fmus[comp].model_description();
        md.variable_by_name(name).ok_or_else(|| {
            bad(format!(
                "component {:?} ({}) has no variable {name:?}",
                ssd.components[comp].name, ssd.components[comp].source
            ))
        })
    };
    // Connectors must exist in the FMUs.
    for (i, c) in ssd.components.iter().enumerate() {
        for k in &c.connectors {
            variable(i, &k.name)?;
        }
    }
    // Resolve the connections.
    let mut links = Vec::new();
    for k in &ssd.connections {
        let desc = format!("{}.{} -> {}.{}", k.start_element, k.start_connector, k.end_element, k.end_connector);
        let from = index(&k.start_element)
            .ok_or_else(|| bad(format!("connection {desc}: no component named {:?}", k.start_element)))?;
        let to = index(&k.end_element)
            .ok_or_else(|| bad(format!("connection {desc}: no component named {:?}", k.end_element)))?;
        for (ci, cname) in [(from, &k.start_connector), (to, &k.end_connector)] {
            if !ssd.components[ci].connectors.iter().any(|c| &c.name == cname) {
                return Err(bad(format!(
                    "connection {desc}: component {:?} declares no connector {cname:?} (known: {})",
                    ssd.components[ci].name,
                    ssd.components[ci].connectors.iter().map(|c| c.name.as_str()).collect::<Vec<_>>().join(", ")
                )));
            }
        }
        let src = variable(from, &k.start_connector)?;
        let dst = variable(to, &k.end_connector)?;
        if !matches!(src.causality, Causality::Output | Causality::Parameter | Causality::CalculatedParameter) {
            return Err(bad(format!("connection {desc}: {}.{} is not an output", k.start_element, k.start_connector)));
        }
        if dst.causality != Causality::Input {
            return Err(bad(format!(
                "connection {desc}: {}.{} is not an input (causality {:?})",
                k.end_element, k.end_connector, dst.causality
            )));
        }
        let numeric = |t: VarType| matches!(t, VarType::Integer | VarType::Enumeration);
        if src.var_type != dst.var_type && !(numeric(src.var_type) && numeric(dst.var_type)) {
            return Err(bad(format!(
                "connection {desc}: a {} output cannot feed a {} input",
                src.var_type.name(),
                dst.var_type.name()
            )));
        }
        if links.iter().any(|l: &Link| l.to == to && l.to_vr == dst.value_reference) {
            return Err(bad(format!("connection {desc}: the input is already connected")));
        }
        links.push(Link { from, from_vr: src.value_reference, to, to_vr: dst.value_reference, ty: src.var_type });
    }
    // Recorded columns.
    let mut columns = vec!["time".to_string()];
    let mut kinds = vec![ColumnKind::Real];
    let mut rec: Vec<(usize, u32, VarType)> = Vec::new();
    let mut is_input: Vec<bool> = Vec::new();
    let names: Vec<String> = if o.record.is_empty() {
        ssd.components.iter().flat_map(|c| c.connectors.iter().map(move |k| format!("{}.{}", c.name, k.name))).collect()
    } else {
        o.record.clone()
    };
    for n in &names {
        let (ci, var) = ssd
            .components
            .iter()
            .enumerate()
            .filter(|(_, c)| n.strip_prefix(c.name.as_str()).is_some_and(|r| r.starts_with('.')))
            .map(|(i, c)| (i, &n[c.name.len() + 1..]))
            .next()
            .ok_or_else(|| {
                MasterError::Argument(format!(
                    "--record {n:?}: no such component (give Component.variable; components: {})",
                    ssd.components.iter().map(|c| c.name.as_str()).collect::<Vec<_>>().join(", ")
                ))
            })?;
        let v = variable(ci, var)?;
        columns.push(n.clone());
        kinds.push(column_kind(v.var_type));
        rec.push((ci, v.value_reference, v.var_type));
        is_input.push(v.causality == Causality::Input);
    }
    if o.rollback {
        if let Some((c, _)) = ssd
            .components
            .iter()
            .zip(&sys.fmus)
            .find(|(_, f)| !f.model_description().co_simulation.can_get_and_set_fmu_state)
        {
            return Err(MasterError::Argument(format!(
                "--rollback needs every FMU to get and set its state; component {:?} ({}) cannot (canGetAndSetFMUstate is false)",
                c.name, c.source
            )));
        }
    }

    // Instantiate, set parameters, initialize.
    let mut insts = Vec::with_capacity(sys.fmus.len());
    for (c, fmu) in ssd.components.iter().zip(&sys.fmus) {
        let inst = Instance::new(fmu, &c.name, false)?;
        // Keep the FMU's reasons for discarded steps (for the error message).
        let cats: Vec<&str> = ["logStatusDiscard", "logStatusWarning"]
            .into_iter()
            .filter(|n| fmu.model_description().log_categories.iter().any(|l| l.name == *n))
            .collect();
        if !cats.is_empty() {
            inst.set_debug_logging(true, &cats)?;
        }
        insts.push(inst);
    }
    for (i, c) in ssd.components.iter().enumerate() {
        insts[i].setup_experiment(start, Some(stop))?;
        for (name, value) in &c.parameters {
            variable(i, name)?;
            insts[i]
                .set_by_name(name, value.clone())
                .map_err(|e| bad(format!("parameter {}.{name} = {value}: {e}", c.name)))?;
        }
    }
    for inst in &insts {
        inst.enter_initialization_mode()?;
    }
    let mut order: Vec<usize> = Vec::new();
    for l in &links {
        for c in [l.from, l.to] {
            if !order.contains(&c) {
                order.push(c);
            }
        }
    }
    for c in 0..insts.len() {
        if !order.contains(&c) {
            order.push(c);
        }
    }
    let mut runner = Runner {
        insts: &insts,
        names: ssd.components.iter().map(|c| c.name.as_str()).collect(),
        links,
        order,
        algorithm: o.algorithm,
        states: None,
        min_step: o.step / o.min_step_divisor,
    };
    if !o.connected_inputs_start_at_zero {
        runner.propagate_initial_values()?;
    }
    for inst in &insts {
        inst.exit_initialization_mode()?;
    }
    if o.connected_inputs_start_at_zero {
        // fmpy initializes every FMU with its own start values and sets the connected inputs
        // to 0 just before the first step.
        runner.zero_all()?;
    }
    if o.rollback {
        runner.states = Some(insts.iter().map(|i| i.get_fmu_state()).collect::<Result<_, _>>()?);
    }
    // A row at t+h: the inputs as the exchange at t+h set them, everything else as the FMUs
    // left it at the end of their step, before the exchange (as fmpy records: the outputs read
    // right after fmi2DoStep, the input connectors after the connections; libcosim's observer
    // reads the same outputs).
    let record = |row: &mut Vec<f64>, inputs: bool| -> Result<(), MasterError> {
        for (k, &(c, vr, ty)) in rec.iter().enumerate() {
            if is_input[k] == inputs {
                row[k + 1] = read_value(&insts[c], vr, ty)?;
            }
        }
        Ok(())
    };
    let mut first = vec![start; rec.len() + 1];
    record(&mut first, false)?;
    record(&mut first, true)?;
    let mut rows = vec![first];
    // Communication points start + n·h (not repeated additions); every
    // step is h exactly (as fmpy passes it), except a shorter last one when
    // stop − start is not a multiple of h; the last row is labelled stop.
    let n_steps = (((stop - start) / o.step) - 1e-9).ceil().max(1.0) as u64;
    let mut t = start;
    for n in 1..=n_steps {
        let grid = start + n as f64 * o.step;
        let h = if n == n_steps && (stop - grid).abs() > 1e-9 * o.step { stop - t } else { o.step };
        runner.step(t, h, false)?;
        t = if n == n_steps { stop } else { grid };
        let mut row = vec![t; rec.len() + 1];
        record(&mut row, false)?;
        runner.finish()?;
        record(&mut row, true)?;
        rows.push(row);
    }
    drop(runner);
    for inst in &insts {
        inst.terminate()?;
    }
    Ok(SimResult { columns, kinds, rows })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn no_files(name: &str) -> Result<String, String> {
        Err(format!("{name}: not found"))
    }

    /// Elements are matched by namespace URI, not by prefix (as lxml does for fmpy).
    #[test]
    fn namespaces_not_prefixes_and_bindings() {
        let text = r#"<SystemStructureDescription xmlns="http://ssp-standard.org/SSP1/SystemStructureDescription"
              xmlns:v="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="S">
          <System name="Sys">
            <Elements>
              <Component name="A" source="resources/a.fmu">
                <Connectors><Connector name="y" kind="output"/></Connectors>
                <ParameterBindings><ParameterBinding source="p.ssv"/></ParameterBindings>
              </Component>
              <Component name="B" source="resources/b.fmu">
                <Connectors><Connector name="u" kind="input"/></Connectors>
              </Component>
            </Elements>
            <ParameterBindings><ParameterBinding><ParameterValues>
              <v:ParameterSet version="1.0" name="p"><v:Parameters>
                <v:Parameter name="B.k"><v:Integer value="3"/></v:Parameter>
                <v:Parameter name="B.on"><v:Boolean value="true"/></v:Parameter>
              </v:Parameters></v:ParameterSet>
            </ParameterValues></ParameterBinding></ParameterBindings>
            <Connections><Connection startElement="A" startConnector="y" endElement="B" endConnector="u"/></Connections>
          </System>
          <DefaultExperiment startTime="0.5" stopTime="2"/>
        </SystemStructureDescription>"#;
        let ssv = r#"<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="q">
            <ssv:Parameters><ssv:Parameter name="gain"><ssv:Real value="2.5" unit="1"/></ssv:Parameter></ssv:Parameters>
        </ssv:ParameterSet>"#;
        let read = |n: &str| if n == "p.ssv" { Ok(ssv.to_string()) } else { no_files(n) };
        let ssd = parse_ssd(text, &read).unwrap();
        assert_eq!((ssd.start_time, ssd.stop_time), (Some(0.5), Some(2.0)));
        assert_eq!(ssd.components[0].parameters, vec![("gain".to_string(), Value::Real(2.5))]);
        assert_eq!(
            ssd.components[1].parameters,
            vec![("k".to_string(), Value::Integer(3)), ("on".to_string(), Value::Boolean(true))]
        );
        assert_eq!(ssd.connections[0].end_connector, "u");
        // The same names in another namespace are not SSD elements.
        let wrong = text.replace("SSP1/SystemStructureDescription", "SSP1/Other");
        assert!(parse_ssd(&wrong, &read).unwrap_err().contains("not ssd:SystemStructureDescription"));
        // A missing .ssv is named.
        let e = parse_ssd(&text.replace("p.ssv", "q.ssv"), &read).unwrap_err();
        assert!(e.contains("q.ssv"), "{e}");
    }
}
