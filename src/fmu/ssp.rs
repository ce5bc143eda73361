//! Writes an SSP system (an .ssp archive: `SystemStructure.ssd` and the FMUs it names under
//! `resources/`) from a plain description: components, their parameter values and the
//! connections between them (SSP 1.0, "System Structure and Parameterization", Modelica
//! Association 2019). The SSD is in the form the bundled master (`master::cosim`), fmpy 0.3.32's
//! `simulate_ssp` and libcosim read: one flat `ssd:System`, typed connectors, parameter values
//! inline as `ssv:ParameterSet` bindings, and a `DefaultExperiment`.
//!
//! SSP 1.0 has no attribute for the communication step. The step size is written where
//! libcosim reads it, the Open Simulation Platform's annotation of the default experiment
//! (OSP-IS, "Open Simulation Platform Interface Specification"; libcosim's `ssp_parser`):
//!
//! ```text
//! <ssd:DefaultExperiment startTime="0" stopTime="50">
//!   <ssd:Annotations>
//!     <ssc:Annotation type="com.opensimulationplatform">
//!       <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.001"/></osp:Algorithm>
//!     </ssc:Annotation>
//!   </ssd:Annotations>
//! </ssd:DefaultExperiment>
//! ```
//!
//! The bundled master reads the same annotation (`master::cosim::Ssd::step_size`, the default of
//! `wheelroad cosim --step`). fmpy 0.3.32's `simulate_ssp` reads no step size (its default is
//! 1 % of the stop time): pass `step_size` to it explicitly (docs/powertrain.md).

use std::io::Write;
use std::path::{Path, PathBuf};

/// The type of a connector (`ssc:Real`, …).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConnectorType {
    Real,
    Integer,
    Boolean,
    String,
}

impl ConnectorType {
    fn element(self) -> &'static str {
        match self {
            ConnectorType::Real => "Real",
            ConnectorType::Integer => "Integer",
            ConnectorType::Boolean => "Boolean",
            ConnectorType::String => "String",
        }
    }
}

/// A parameter value bound to a component (`ssv:Real` …; an FMI Enumeration is bound by its
/// number as `ssv:Integer`, the form every reader takes).
#[derive(Clone, Debug, PartialEq)]
pub enum ParamValue {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// One FMU of the system.
#[derive(Clone, Debug)]
pub struct Component {
    /// The component's name in the system (`startElement`/`endElement` of the connections).
    pub name: String,
    /// The .fmu file to embed; it is stored as `resources/<file name>`.
    pub fmu: PathBuf,
    /// Parameter values: (variable name, value).
    pub parameters: Vec<(String, ParamValue)>,
    /// Outputs to declare as connectors besides those the connections use (so a master records them).
    pub outputs: Vec<(String, ConnectorType)>,
}

/// A connection `from.0.from.1 → to.0.to.1` (component, variable) of a value of type `ty`.
#[derive(Clone, Debug)]
pub struct Connection {
    pub from: (String, String),
    pub to: (String, String),
    pub ty: ConnectorType,
}

/// A system: its components, connections and default experiment [s].
#[derive(Clone, Debug)]
pub struct System {
    pub name: String,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    pub start: f64,
    pub stop: f64,
    /// The communication step [s] of the default experiment (the OSP annotation, module
    /// documentation); None: no step is written.
    pub step: Option<f64>,
}

/// The namespace of the Open Simulation Platform's SSD annotations.
pub const NS_OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

fn fmu_entry(c: &Component) -> Result<String, String> {
    let name = c
        .fmu
        .file_name()
        .and_then(|n| n.to_str())
        .ok_or_else(|| format!("component {:?}: {} has no file name", c.name, c.fmu.display()))?;
    Ok(format!("resources/{name}"))
}

impl System {
    /// Checks the description: unique component names, every connection between known components,
    /// no input fed twice, a stop time after the start time.
    pub fn check(&self) -> Result<(), String> {
        for (i, c) in self.components.iter().enumerate() {
            if self.components[..i].iter().any(|o| o.name == c.name) {
                return Err(format!("two components are named {:?}", c.name));
            }
        }
        for k in &self.connections {
            for (comp, _) in [&k.from, &k.to] {
                if !self.components.iter().any(|c| &c.name == comp) {
                    return Err(format!(
                        "connection {}.{} -> {}.{}: no component {comp:?}",
                        k.from.0, k.from.1, k.to.0, k.to.1
                    ));
                }
            }
        }
        for (i, k) in self.connections.iter().enumerate() {
            if self.connections[..i].iter().any(|o| o.to == k.to) {
                return Err(format!("input {}.{} is connected twice", k.to.0, k.to.1));
            }
        }
        if !(self.start.is_finite() && self.stop.is_finite() && self.stop > self.start) {
            return Err(format!("stop time {} s must be after the start time {} s", self.stop, self.start));
        }
        if let Some(h) = self.step {
            if !(h.is_finite() && h > 0.0 && h <= self.stop - self.start) {
                return Err(format!(
                    "step size {h} s must be positive and at most the run's length {} s",
                    self.stop - self.start
                ));
            }
        }
        Ok(())
    }

    /// The connectors of component `name`: its connections' ends (inputs), starts (outputs) and
    /// its extra outputs, each once, in that order.
    fn connectors(&self, c: &Component) -> Vec<(String, &'static str, ConnectorType)> {
        let mut out: Vec<(String, &'static str, ConnectorType)> = Vec::new();
        let mut add = |n: &str, kind: &'static str, ty: ConnectorType| {
            if !out.iter().any(|(m, _, _)| m == n) {
                out.push((n.to_string(), kind, ty));
            }
        };
        for k in self.connections.iter().filter(|k| k.to.0 == c.name) {
            add(&k.to.1, "input", k.ty);
        }
        for k in self.connections.iter().filter(|k| k.from.0 == c.name) {
            add(&k.from.1, "output", k.ty);
        }
        for (n, ty) in &c.outputs {
            add(n, "output", *ty);
        }
        out
    }

    /// The text of `SystemStructure.ssd`.
    pub fn ssd(&self) -> Result<String, String> {
        self.check()?;
        let mut s = format!(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssd:SystemStructureDescription version=\"1.0\" name=\"{n}\"\n    xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\"\n    xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\"\n    xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\"\n    xmlns:osp=\"{NS_OSP}\">\n  <ssd:System name=\"{n}\">\n    <ssd:Elements>\n",
            n = esc(&self.name)
        );
        for c in &self.components {
            s.push_str(&format!(
                "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"{}\">\n        <ssd:Connectors>\n",
                esc(&c.name),
                esc(&fmu_entry(c)?)
            ));
            for (n, kind, ty) in self.connectors(c) {
                s.push_str(&format!(
                    "          <ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:{}/></ssd:Connector>\n",
                    esc(&n),
                    ty.element()
                ));
            }
            s.push_str("        </ssd:Connectors>\n");
            if !c.parameters.is_empty() {
                s.push_str("        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n              <ssv:ParameterSet version=\"1.0\" name=\"parameters\">\n                <ssv:Parameters>\n");
                for (n, v) in &c.parameters {
                    let (ty, text) = match v {
                        ParamValue::Real(x) => {
                            if !x.is_finite() {
                                return Err(format!("component {:?}: parameter {n} = {x} is not finite", c.name));
                            }
                            ("Real", format!("{x:?}"))
                        }
                        ParamValue::Integer(i) => ("Integer", i.to_string()),
                        ParamValue::Boolean(b) => ("Boolean", b.to_string()),
                        ParamValue::String(t) => ("String", esc(t)),
                    };
                    s.push_str(&format!(
                        "                  <ssv:Parameter name=\"{}\"><ssv:{ty} value=\"{text}\"/></ssv:Parameter>\n",
                        esc(n)
                    ));
                }
                s.push_str("                </ssv:Parameters>\n              </ssv:ParameterSet>\n            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n        </ssd:ParameterBindings>\n");
            }
            s.push_str("      </ssd:Component>\n");
        }
        s.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
        for k in &self.connections {
            s.push_str(&format!(
                "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>\n",
                esc(&k.from.0),
                esc(&k.from.1),
                esc(&k.to.0),
                esc(&k.to.1)
            ));
        }
        s.push_str(&format!(
            "    </ssd:Connections>\n  </ssd:System>\n  <ssd:DefaultExperiment startTime=\"{:?}\" stopTime=\"{:?}\"",
            self.start, self.stop
        ));
        match self.step {
            None => s.push_str("/>\n"),
            Some(h) => s.push_str(&format!(
                ">\n    <ssd:Annotations>\n      <ssc:Annotation type=\"com.opensimulationplatform\">\n        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"{h:?}\"/></osp:Algorithm>\n      </ssc:Annotation>\n    </ssd:Annotations>\n  </ssd:DefaultExperiment>\n"
            )),
        }
        s.push_str("</ssd:SystemStructureDescription>\n");
        Ok(s)
    }

    /// Writes the .ssp archive to `path`: `SystemStructure.ssd` and each component's .fmu under
    /// `resources/` (an FMU used by several components is stored once).
    pub fn write(&self, path: &Path) -> Result<(), String> {
        let text = self.ssd()?;
        let shown = path.display();
        let f = std::fs::File::create(path).map_err(|e| format!("{shown}: cannot create it: {e}"))?;
        let mut z = zip::ZipWriter::new(f);
        let opt = zip::write::SimpleFileOptions::default();
        let zerr = |e: zip::result::ZipError| format!("{shown}: {e}");
        z.start_file("SystemStructure.ssd", opt).map_err(zerr)?;
        z.write_all(text.as_bytes()).map_err(|e| format!("{shown}: {e}"))?;
        let mut stored: Vec<String> = Vec::new();
        for c in &self.components {
            let entry = fmu_entry(c)?;
            if stored.contains(&entry) {
                continue;
            }
            let bytes = std::fs::read(&c.fmu)
                .map_err(|e| format!("component {:?}: cannot read {}: {e}", c.name, c.fmu.display()))?;
            z.start_file(entry.as_str(), opt).map_err(zerr)?;
            z.write_all(&bytes).map_err(|e| format!("{shown}: {e}"))?;
            stored.push(entry);
        }
        z.finish().map_err(zerr)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sys() -> System {
        System {
            name: "S".into(),
            components: vec![
                Component {
                    name: "A".into(),
                    fmu: "/x/Engine.fmu".into(),
                    parameters: vec![("engine.torqueTable".into(), ParamValue::String("a&b.csv".into()))],
                    outputs: vec![("engine.power".into(), ConnectorType::Real)],
                },
                Component {
                    name: "B".into(),
                    fmu: "/x/Mis2.fmu".into(),
                    parameters: vec![("drive.gear".into(), ParamValue::Integer(2))],
                    outputs: vec![],
                },
            ],
            connections: vec![Connection {
                from: ("A".into(), "engine.torque".into()),
                to: ("B".into(), "drive.engine.torque".into()),
                ty: ConnectorType::Real,
            }],
            start: 0.0,
            stop: 2.5,
            step: Some(1e-3),
        }
    }

    #[test]
    fn the_ssd_reads_back_in_the_masters_parser() {
        let text = sys().ssd().unwrap();
        let ssd = crate::master::cosim::parse_ssd(&text, &|_| Err("no files".into())).unwrap();
        assert_eq!(ssd.components.len(), 2);
        assert_eq!(ssd.components[0].source, "resources/Engine.fmu");
        let names: Vec<&str> = ssd.components[0].connectors.iter().map(|k| k.name.as_str()).collect();
        assert_eq!(names, ["engine.torque", "engine.power"]);
        assert_eq!(ssd.components[1].connectors[0].kind, "input");
        assert_eq!(ssd.connections[0].end_connector, "drive.engine.torque");
        assert_eq!(ssd.stop_time, Some(2.5));
        assert_eq!(ssd.step_size, Some(1e-3));
        assert_eq!(
            ssd.components[0].parameters[0],
            ("engine.torqueTable".to_string(), crate::master::Value::String("a&b.csv".into()))
        );
        assert_eq!(ssd.components[1].parameters[0], ("drive.gear".to_string(), crate::master::Value::Integer(2)));
    }

    #[test]
    fn a_bad_description_is_refused() {
        let mut s = sys();
        s.connections[0].to.0 = "C".into();
        assert!(s.ssd().unwrap_err().contains("no component \"C\""));
        let mut s = sys();
        s.connections.push(s.connections[0].clone());
        assert!(s.ssd().unwrap_err().contains("connected twice"));
        let mut s = sys();
        s.stop = 0.0;
        assert!(s.ssd().unwrap_err().contains("stop time"));
        let mut s = sys();
        s.step = Some(-1e-3);
        assert!(s.ssd().unwrap_err().contains("step size -0.001 s"));
    }
}
