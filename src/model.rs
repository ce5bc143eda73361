//! The model interface: what a model declares once (its variable table) and
//! the small trait it implements. Everything FMI-facing is derived from this:
//! the value references (a variable's index in the table), get/set dispatch
//! in the export layer, the modelDescription.xml, the documentation page and
//! the GUID. Nothing here knows about FMI's C ABI or about vehicles.

use std::fmt::Write as _;

use crate::solver::{DEFAULT_MAX_SUB_STEPS, MAX_MAX_SUB_STEPS};

/// FMI 2.0 causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}
impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}
impl Initial {
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// An enumeration type (an FMI `TypeDefinitions/SimpleType` with an
/// `Enumeration` element). Items are numbered from 1.
#[derive(Debug, PartialEq, Eq)]
pub struct EnumType {
    pub name: &'static str,
    pub description: &'static str,
    /// (item name, description); the value of item k (0-based) is k + 1.
    pub items: &'static [(&'static str, &'static str)],
}

impl EnumType {
    pub fn contains(&self, v: i32) -> bool {
        v >= 1 && (v as usize) <= self.items.len()
    }
    pub fn item_name(&self, v: i32) -> Option<&'static str> {
        if self.contains(v) {
            Some(self.items[(v - 1) as usize].0)
        } else {
            None
        }
    }
    pub fn value_of(&self, name: &str) -> Option<i32> {
        self.items.iter().position(|(n, _)| *n == name).map(|k| k as i32 + 1)
    }
}

/// A unit: name and SI base-unit exponents (kg, m, s, A, K, mol, cd, rad),
/// with optional display units (name, factor, offset): display = factor·value + offset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
    pub display: &'static [(&'static str, f64, f64)],
}

/// Every unit the models use, with its base-unit exponents. A variable names
/// its unit by `Unit::name`; the XML writer emits the definitions used.
pub const UNITS: &[Unit] = &[
    Unit { name: "s", kg: 0, m: 0, s: 1, rad: 0, display: &[] },
    Unit { name: "m", kg: 0, m: 1, s: 0, rad: 0, display: &[("mm", 1000.0, 0.0)] },
    Unit { name: "rad", kg: 0, m: 0, s: 0, rad: 1, display: &[("deg", 57.29577951308232, 0.0)] },
    Unit { name: "kg", kg: 1, m: 0, s: 0, rad: 0, display: &[] },
    Unit { name: "kg.m2", kg: 1, m: 2, s: 0, rad: 0, display: &[] },
    Unit { name: "N", kg: 1, m: 1, s: -2, rad: 0, display: &[("kN", 1e-3, 0.0)] },
    Unit { name: "N/m", kg: 1, m: 0, s: -2, rad: 0, display: &[] },
    Unit { name: "N.s/m", kg: 1, m: 0, s: -1, rad: 0, display: &[] },
    Unit { name: "N.m", kg: 1, m: 2, s: -2, rad: 0, display: &[] },
    Unit { name: "Pa", kg: 1, m: -1, s: -2, rad: 0, display: &[("bar", 1e-5, 0.0)] },
    Unit { name: "N.m/rad", kg: 1, m: 2, s: -2, rad: -1, display: &[] },
    Unit { name: "N.m.s/rad", kg: 1, m: 2, s: -1, rad: -1, display: &[] },
    Unit { name: "m/s", kg: 0, m: 1, s: -1, rad: 0, display: &[("km/h", 3.6, 0.0)] },
    Unit { name: "m/s2", kg: 0, m: 1, s: -2, rad: 0, display: &[] },
    Unit { name: "rad/s", kg: 0, m: 0, s: -1, rad: 1, display: &[("rpm", 9.549296585513721, 0.0)] },
    Unit { name: "rad/s2", kg: 0, m: 0, s: -2, rad: 1, display: &[] },
    Unit { name: "W", kg: 1, m: 2, s: -3, rad: 0, display: &[("kW", 1e-3, 0.0)] },
    Unit { name: "J", kg: 1, m: 2, s: -2, rad: 0, display: &[] },
    Unit { name: "1", kg: 0, m: 0, s: 0, rad: 0, display: &[] },
    Unit { name: "s/m", kg: 0, m: -1, s: 1, rad: 0, display: &[("h/km", 1.0 / 3.6, 0.0)] },
    Unit { name: "1/m", kg: 0, m: -1, s: 0, rad: 0, display: &[] },
    Unit { name: "rad/m", kg: 0, m: -1, s: 0, rad: 1, display: &[] },
    Unit { name: "m2/(rad/m)", kg: 0, m: 3, s: 0, rad: -1, display: &[] },
    Unit { name: "N.m/Pa", kg: 0, m: 3, s: 0, rad: 0, display: &[] },
    Unit { name: "kg/m", kg: 1, m: -1, s: 0, rad: 0, display: &[] },
    Unit { name: "rad.s2/m", kg: 0, m: -1, s: 2, rad: 1, display: &[] },
];

pub fn unit(name: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|u| u.name == name)
}

/// How a Real variable is read and written. `arg` lets one function serve a
/// family of variables (e.g. the six tyres).
pub type GetReal<M> = fn(&M, usize) -> f64;
pub type SetReal<M> = fn(&mut M, usize, f64);
pub type GetInt<M> = fn(&M, usize) -> i32;
pub type SetInt<M> = fn(&mut M, usize, i32);
pub type GetBool<M> = fn(&M, usize) -> bool;
pub type SetBool<M> = fn(&mut M, usize, bool);
pub type GetStr<M> = fn(&M, usize) -> String;
pub type SetStr<M> = fn(&mut M, usize, &str);

/// The typed part of a variable.
pub enum Kind<M> {
    Real {
        unit: &'static str,
        display_unit: Option<&'static str>,
        start: Option<f64>,
        min: Option<f64>,
        max: Option<f64>,
        get: GetReal<M>,
        set: Option<SetReal<M>>,
        /// `get` (and `set`, if any) are [`slot_get`]/[`slot_set`]: the value
        /// is `Model::slots()[arg]`, which the export layer reads and writes
        /// directly (no call per value). Only [`Table::real_slot`] sets it.
        slot: bool,
    },
    Integer {
        start: Option<i32>,
        min: Option<i32>,
        max: Option<i32>,
        get: GetInt<M>,
        set: Option<SetInt<M>>,
    },
    Boolean {
        start: Option<bool>,
        get: GetBool<M>,
        set: Option<SetBool<M>>,
    },
    Enumeration {
        ty: &'static EnumType,
        start: Option<i32>,
        get: GetInt<M>,
        set: Option<SetInt<M>>,
    },
    Str {
        start: Option<&'static str>,
        get: GetStr<M>,
        set: Option<SetStr<M>>,
    },
}

/// The FMI base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl BaseType {
    pub fn as_str(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
            BaseType::Enumeration => "Enumeration",
        }
    }
}

/// One row of a model's variable table. Its value reference is its index.
pub struct VarDef<M> {
    pub name: String,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub arg: usize,
    pub kind: Kind<M>,
    /// For outputs: the inputs whose current value it depends on directly
    /// (ModelStructure `dependencies`); None means "may depend on all".
    pub depends: Option<Vec<String>>,
}

impl<M> VarDef<M> {
    pub fn base_type(&self) -> BaseType {
        match self.kind {
            Kind::Real { .. } => BaseType::Real,
            Kind::Integer { .. } => BaseType::Integer,
            Kind::Boolean { .. } => BaseType::Boolean,
            Kind::Enumeration { .. } => BaseType::Enumeration,
            Kind::Str { .. } => BaseType::String,
        }
    }
    pub fn unit(&self) -> Option<&'static str> {
        match self.kind {
            Kind::Real { unit, .. } => Some(unit),
            _ => None,
        }
    }
    /// Whether an importer may set this variable at all (FMI 2.0 §2.2.7).
    pub fn settable(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
    }
    /// The start value as it appears in the XML (and the docs).
    pub fn start_text(&self) -> Option<String> {
        match &self.kind {
            Kind::Real { start, .. } => start.map(fmt_real),
            Kind::Integer { start, .. } => start.map(|v| v.to_string()),
            Kind::Boolean { start, .. } => start.map(|v| v.to_string()),
            Kind::Enumeration { start, .. } => start.map(|v| v.to_string()),
            Kind::Str { start, .. } => start.map(|s| s.to_string()),
        }
    }
}

/// Shortest decimal text that reads back as the same f64 (Rust's `{:?}`
/// for finite values is round-trip exact), in a form XML schemas accept.
pub fn fmt_real(v: f64) -> String {
    let s = format!("{v:?}");
    // `1e-5` style is valid xs:double; `inf`/`NaN` never occur in tables.
    s
}

/// The variable table of a model, built by the model with a small builder.
pub struct Table<M> {
    pub vars: Vec<VarDef<M>>,
}

/// One fixed Real parameter of a model's parameter array: the row that [`Table::real_params`]
/// turns into a variable (its XML `min`/`max` are these inclusive bounds, as FMI's) and that
/// [`RealParam::check`] checks a value against, so the XML, the check at set and the check at
/// initialization say the same thing. A parameter that must be > 0 gets the smallest value that
/// still makes sense physically as its `min`.
#[derive(Clone, Copy, Debug)]
pub struct RealParam {
    pub name: &'static str,
    pub unit: &'static str,
    pub text: &'static str,
    pub default: f64,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Display unit (e.g. km/h for a speed in m/s).
    pub display: Option<&'static str>,
    /// `Fixed` (the default) or `Tunable`: a tunable parameter may be set while stepping and
    /// takes effect at the next fmi2DoStep (docs/fmu.md, "Tunable parameters").
    pub variability: Variability,
}

/// The lower bound of a [`RealParam`] row: inclusive `Min`, or none.
#[derive(Clone, Copy, Debug)]
pub enum Lower {
    Min(f64),
    Any,
}

/// A [`RealParam`] row with lower bound `lower` and no upper bound (the models' tables write
/// `param(name, unit, default, Min(x), text)`).
pub const fn param(
    name: &'static str,
    unit: &'static str,
    default: f64,
    lower: Lower,
    text: &'static str,
) -> RealParam {
    let min = match lower {
        Lower::Min(lo) => Some(lo),
        Lower::Any => None,
    };
    RealParam::new(name, unit, default, min, text)
}

impl RealParam {
    /// A row with a lower bound `min` (None: unbounded below) and no upper bound.
    pub const fn new(
        name: &'static str,
        unit: &'static str,
        default: f64,
        min: Option<f64>,
        text: &'static str,
    ) -> Self {
        RealParam { name, unit, text, default, min, max: None, display: None, variability: Variability::Fixed }
    }

    /// `v` is finite and within the row's bounds; the message names the parameter, the value,
    /// the bound and the unit.
    pub fn check(&self, v: f64) -> Result<(), String> {
        let (name, unit) = (self.name, self.unit);
        if !v.is_finite() {
            return Err(format!("{name} = {v} {unit} is not physical: it must be finite"));
        }
        if let Some(lo) = self.min {
            if v < lo {
                return Err(format!("{name} = {v} {unit} is not physical: it must be >= {lo} {unit}"));
            }
        }
        if let Some(hi) = self.max {
            if v > hi {
                return Err(format!("{name} = {v} {unit} is out of range: it must be <= {hi} {unit}"));
            }
        }
        Ok(())
    }
}

impl<M> Default for Table<M> {
    fn default() -> Self {
        Table { vars: Vec::new() }
    }
}

impl<M> Table<M> {
    pub fn new() -> Self {
        Self::default()
    }
    pub fn len(&self) -> usize {
        self.vars.len()
    }
    pub fn is_empty(&self) -> bool {
        self.vars.is_empty()
    }
    pub fn by_name(&self, name: &str) -> Option<(u32, &VarDef<M>)> {
        self.vars.iter().enumerate().find(|(_, v)| v.name == name).map(|(i, v)| (i as u32, v))
    }
    pub fn vr(&self, name: &str) -> Option<u32> {
        self.by_name(name).map(|(vr, _)| vr)
    }
    pub fn push(&mut self, v: VarDef<M>) -> u32 {
        self.vars.push(v);
        (self.vars.len() - 1) as u32
    }

    /// The Real parameters `rows` (each fixed or tunable as its row says), row k read and
    /// written by `get(m, k)` / `set(m, k, v)`, in order, with the rows' bounds and display units.
    pub fn real_params(&mut self, rows: &[RealParam], get: GetReal<M>, set: SetReal<M>) {
        for (k, d) in rows.iter().enumerate() {
            let mut b = self.real(d.name, d.text, d.unit, get).parameter(d.variability, d.default, set).arg(k);
            if let Some(lo) = d.min {
                b = b.min(lo);
            }
            if let Some(hi) = d.max {
                b = b.max(hi);
            }
            if let Some(du) = d.display {
                b.display_unit(du);
            }
        }
    }

    /// A Real variable with the given accessors (builder finished by the
    /// `Real` helper's methods).
    pub fn real(
        &mut self,
        name: impl Into<String>,
        description: impl Into<String>,
        unit: &'static str,
        get: GetReal<M>,
    ) -> RealBuilder<'_, M> {
        debug_assert!(self::unit(unit).is_some(), "unit {unit} is not in UNITS");
        let kind =
            Kind::Real { unit, display_unit: None, start: None, min: None, max: None, get, set: None, slot: false };
        let idx = self.push_output(name.into(), description.into(), kind);
        RealBuilder { table: self, idx }
    }

    /// A new row, by default a calculated output (continuous for Real,
    /// discrete for the other types); the builders change that.
    fn push_output(&mut self, name: String, description: String, kind: Kind<M>) -> usize {
        let variability =
            if matches!(kind, Kind::Real { .. }) { Variability::Continuous } else { Variability::Discrete };
        self.push(VarDef {
            name,
            description,
            causality: Causality::Output,
            variability,
            initial: Some(Initial::Calculated),
            arg: 0,
            depends: None,
            kind,
        }) as usize
    }

    pub fn boolean(
        &mut self,
        name: impl Into<String>,
        description: impl Into<String>,
        get: GetBool<M>,
    ) -> VarBuilder<'_, M> {
        let idx = self.push_output(name.into(), description.into(), Kind::Boolean { start: None, get, set: None });
        VarBuilder { table: self, idx }
    }

    pub fn enumeration(
        &mut self,
        name: impl Into<String>,
        description: impl Into<String>,
        ty: &'static EnumType,
        get: GetInt<M>,
    ) -> VarBuilder<'_, M> {
        let idx =
            self.push_output(name.into(), description.into(), Kind::Enumeration { ty, start: None, get, set: None });
        VarBuilder { table: self, idx }
    }

    /// Fixed Enumeration parameters: row `(name, description, type, k)` is read and written by
    /// `get(m, k)` / `set(m, k, v)` and starts at `start[k]`.
    pub fn enum_params(
        &mut self,
        rows: &[(&'static str, &'static str, &'static EnumType, usize)],
        start: &[i32],
        get: GetInt<M>,
        set: SetInt<M>,
    ) {
        for &(name, text, ty, k) in rows {
            self.enumeration(name, text, ty, get).parameter(Variability::Fixed).start_int(start[k], set).arg(k);
        }
    }

    /// The fixed `solver.maxSubSteps` parameter every stepping model has: the most internal steps
    /// one fmi2DoStep may take (default [`DEFAULT_MAX_SUB_STEPS`], in [1, [`MAX_MAX_SUB_STEPS`]]);
    /// a step that needs more is discarded at the last internal step reached.
    pub fn max_sub_steps(&mut self, get: GetInt<M>, set: SetInt<M>) {
        self.integer(
            "solver.maxSubSteps",
            "Maximum internal steps per communication step: a step that needs more is discarded (fmi2Discard at the last internal step reached); at most 1e7, which bounds the work of one fmi2DoStep",
            get,
        )
        .parameter(Variability::Fixed)
        .start_int(DEFAULT_MAX_SUB_STEPS, set)
        .int_range(1, MAX_MAX_SUB_STEPS);
    }

    pub fn integer(
        &mut self,
        name: impl Into<String>,
        description: impl Into<String>,
        get: GetInt<M>,
    ) -> VarBuilder<'_, M> {
        let kind = Kind::Integer { start: None, min: None, max: None, get, set: None };
        let idx = self.push_output(name.into(), description.into(), kind);
        VarBuilder { table: self, idx }
    }

    pub fn string(
        &mut self,
        name: impl Into<String>,
        description: impl Into<String>,
        get: GetStr<M>,
    ) -> VarBuilder<'_, M> {
        let idx = self.push_output(name.into(), description.into(), Kind::Str { start: None, get, set: None });
        VarBuilder { table: self, idx }
    }

    /// Sets a Real variable by name in plain Rust (studies, tests), with the
    /// single-value checks the export layer applies: finite, min, max (both
    /// inclusive, as FMI's: the table's range is the accepted range).
    pub fn set_real(&self, m: &mut M, name: &str, x: f64) -> Result<(), String> {
        let (_, v) = self.by_name(name).ok_or_else(|| format!("there is no variable {name}"))?;
        let Kind::Real { set: Some(set), min, max, unit, .. } = v.kind else {
            return Err(format!("{name} is not a settable Real variable"));
        };
        if !x.is_finite() {
            return Err(format!("{name} = {x} is not a finite number"));
        }
        if let Some(lo) = min {
            if x < lo {
                return Err(format!("{name} = {x} {unit} is out of range: it must be >= {lo} {unit}"));
            }
        }
        if let Some(hi) = max {
            if x > hi {
                return Err(format!("{name} = {x} {unit} is out of range: it must be <= {hi} {unit}"));
            }
        }
        set(m, v.arg, x);
        Ok(())
    }

    /// Sets a String variable by name in plain Rust (studies, benchmarks).
    pub fn set_str(&self, m: &mut M, name: &str, text: &str) -> Result<(), String> {
        let (_, v) = self.by_name(name).ok_or_else(|| format!("there is no variable {name}"))?;
        let Kind::Str { set: Some(set), .. } = v.kind else {
            return Err(format!("{name} is not a settable String variable"));
        };
        set(m, v.arg, text);
        Ok(())
    }

    /// Sets an Enumeration (by item name or number) or an Integer by name.
    pub fn set_choice(&self, m: &mut M, name: &str, item: &str) -> Result<(), String> {
        let (_, v) = self.by_name(name).ok_or_else(|| format!("there is no variable {name}"))?;
        match v.kind {
            Kind::Enumeration { ty, set: Some(set), .. } => {
                let x =
                    ty.value_of(item).or_else(|| item.parse().ok().filter(|x| ty.contains(*x))).ok_or_else(|| {
                        let items: Vec<&str> = ty.items.iter().map(|(n, _)| *n).collect();
                        format!("{name} = {item:?} is not an item of {} ({})", ty.name, items.join(", "))
                    })?;
                set(m, v.arg, x);
                Ok(())
            }
            Kind::Integer { set: Some(set), min, max, .. } => {
                let x: i32 = item.parse().map_err(|_| format!("{name} = {item:?} is not an integer"))?;
                if min.is_some_and(|lo| x < lo) || max.is_some_and(|hi| x > hi) {
                    return Err(format!("{name} = {x} is out of range [{min:?}, {max:?}]"));
                }
                set(m, v.arg, x);
                Ok(())
            }
            _ => Err(format!("{name} is not a settable Enumeration or Integer variable")),
        }
    }

    /// Enumeration types used by the table, each once, in first-use order.
    pub fn enum_types(&self) -> Vec<&'static EnumType> {
        let mut out: Vec<&'static EnumType> = Vec::new();
        for v in &self.vars {
            if let Kind::Enumeration { ty, .. } = v.kind {
                if !out.iter().any(|t| std::ptr::eq(*t, ty)) {
                    out.push(ty);
                }
            }
        }
        out
    }

    /// Units used by the table, each once, in `UNITS` order.
    pub fn units(&self) -> Vec<&'static Unit> {
        UNITS.iter().filter(|u| self.vars.iter().any(|v| v.unit() == Some(u.name))).collect()
    }

    /// A canonical text of the interface (names, types, causalities,
    /// variabilities, units, enumeration items, value references): what the
    /// GUID is derived from, so the GUID changes exactly when the interface does.
    pub fn interface_text(&self, model: &str, version: &str) -> String {
        let mut s = format!("{model};{version};");
        for (vr, v) in self.vars.iter().enumerate() {
            let _ = write!(
                s,
                "{vr}:{}:{}:{}:{}:{};",
                v.name,
                v.base_type().as_str(),
                v.causality.as_str(),
                v.variability.as_str(),
                v.unit().unwrap_or("")
            );
            if let Kind::Enumeration { ty, .. } = v.kind {
                let _ = write!(s, "{}[", ty.name);
                for (n, _) in ty.items {
                    let _ = write!(s, "{n},");
                }
                s.push(']');
            }
        }
        s
    }
}

/// Finishes a Real variable's row.
pub struct RealBuilder<'a, M> {
    table: &'a mut Table<M>,
    idx: usize,
}

fn set_real_field<M>(
    v: &mut VarDef<M>,
    f: impl FnOnce(
        &mut Option<f64>,
        &mut Option<f64>,
        &mut Option<f64>,
        &mut Option<&'static str>,
        &mut Option<SetReal<M>>,
        &mut bool,
    ),
) {
    if let Kind::Real { start, min, max, display_unit, set, slot, .. } = &mut v.kind {
        f(start, min, max, display_unit, set, slot);
    }
}

impl<'a, M> RealBuilder<'a, M> {
    fn var(&mut self) -> &mut VarDef<M> {
        &mut self.table.vars[self.idx]
    }
    /// A parameter (causality parameter, initial exact) with a start value.
    pub fn parameter(mut self, variability: Variability, start: f64, set: SetReal<M>) -> Self {
        let v = self.var();
        v.causality = Causality::Parameter;
        v.variability = variability;
        v.initial = Some(Initial::Exact);
        set_real_field(v, |st, _, _, _, s, slot| {
            *st = Some(start);
            *s = Some(set);
            *slot = false; // a setter of its own: not a plain slot
        });
        self
    }
    /// A continuous input with a start value.
    pub fn input(mut self, start: f64, set: SetReal<M>) -> Self {
        let v = self.var();
        v.causality = Causality::Input;
        v.variability = Variability::Continuous;
        v.initial = None;
        set_real_field(v, |st, _, _, _, s, slot| {
            *st = Some(start);
            *s = Some(set);
            *slot = false; // a setter of its own: not a plain slot
        });
        self
    }
    /// A calculated parameter (fixed, computed at initialization).
    pub fn calculated_parameter(mut self) -> Self {
        let v = self.var();
        v.causality = Causality::CalculatedParameter;
        v.variability = Variability::Fixed;
        v.initial = Some(Initial::Calculated);
        self
    }
    /// Variability tunable: for a calculated parameter that depends on a tunable parameter
    /// (it changes when that one takes effect, at the next fmi2DoStep).
    pub fn tunable(mut self) -> Self {
        self.var().variability = Variability::Tunable;
        self
    }
    pub fn min(mut self, m: f64) -> Self {
        set_real_field(self.var(), |_, mn, _, _, _, _| *mn = Some(m));
        self
    }
    pub fn max(mut self, m: f64) -> Self {
        set_real_field(self.var(), |_, _, mx, _, _, _| *mx = Some(m));
        self
    }
    /// Non-negative: min 0.
    pub fn non_negative(self) -> Self {
        self.min(0.0)
    }
    pub fn display_unit(mut self, d: &'static str) -> Self {
        set_real_field(self.var(), |_, _, _, du, _, _| *du = Some(d));
        self
    }
    pub fn arg(mut self, a: usize) -> Self {
        self.var().arg = a;
        self
    }
    /// The inputs this output depends on directly (empty: none).
    pub fn depends_on(mut self, inputs: &[&str]) -> Self {
        self.var().depends = Some(inputs.iter().map(|s| s.to_string()).collect());
        self
    }
}

/// Reads a Real kept in the model's slot array (see [`Model::slots`]).
pub fn slot_get<M: Model>(m: &M, i: usize) -> f64 {
    m.slots()[i]
}
/// Writes a Real kept in the model's slot array.
pub fn slot_set<M: Model>(m: &mut M, i: usize, x: f64) {
    m.slots_mut()[i] = x;
}

impl<M: Model> Table<M> {
    /// A Real variable kept at `slots()[slot]` of the model: its accessors
    /// are [`slot_get`]/[`slot_set`], and the export layer reads and writes
    /// the slot directly, without a call per value. For the variables an
    /// importer sets or reads every step.
    pub fn real_slot(
        &mut self,
        name: impl Into<String>,
        description: impl Into<String>,
        unit: &'static str,
        slot: usize,
    ) -> RealBuilder<'_, M> {
        let mut b = self.real(name, description, unit, slot_get::<M>).arg(slot);
        set_real_field(b.var(), |_, _, _, _, _, sl| *sl = true);
        b
    }
}

impl<M: Model> RealBuilder<'_, M> {
    /// A continuous input kept in its slot (on a row made by
    /// [`Table::real_slot`]; elsewhere it is an input written by [`slot_set`]
    /// and read by the row's own getter).
    pub fn input_slot(mut self, start: f64) -> Self {
        let mut was_slot = false;
        set_real_field(self.var(), |_, _, _, _, _, sl| was_slot = *sl);
        let mut b = self.input(start, slot_set::<M>);
        set_real_field(b.var(), |_, _, _, _, _, sl| *sl = was_slot);
        b
    }
}

/// Finishes a non-Real variable's row.
pub struct VarBuilder<'a, M> {
    table: &'a mut Table<M>,
    idx: usize,
}

impl<'a, M> VarBuilder<'a, M> {
    fn var(&mut self) -> &mut VarDef<M> {
        &mut self.table.vars[self.idx]
    }
    pub fn arg(mut self, a: usize) -> Self {
        self.var().arg = a;
        self
    }
    /// The inputs this output depends on directly (empty: none).
    pub fn depends_on(mut self, inputs: &[&str]) -> Self {
        self.var().depends = Some(inputs.iter().map(|s| s.to_string()).collect());
        self
    }
    /// Make it a parameter with the given variability.
    pub fn parameter(mut self, variability: Variability) -> Self {
        let v = self.var();
        v.causality = Causality::Parameter;
        v.variability = variability;
        v.initial = Some(Initial::Exact);
        self
    }
    /// Make it a discrete input (an Integer or Boolean input, FMI 2.0 §2.2.7) with start `i`.
    pub fn input_int(mut self, i: i32, set: SetInt<M>) -> Self {
        let v = self.var();
        v.causality = Causality::Input;
        v.variability = Variability::Discrete;
        v.initial = None;
        self.start_int(i, set)
    }
    pub fn start_bool(mut self, b: bool, set: SetBool<M>) -> Self {
        if let Kind::Boolean { start, set: s, .. } = &mut self.var().kind {
            *start = Some(b);
            *s = Some(set);
        }
        self
    }
    pub fn start_int(mut self, i: i32, set: SetInt<M>) -> Self {
        match &mut self.var().kind {
            Kind::Integer { start, set: s, .. } | Kind::Enumeration { start, set: s, .. } => {
                *start = Some(i);
                *s = Some(set);
            }
            _ => {}
        }
        self
    }
    pub fn int_range(mut self, lo: i32, hi: i32) -> Self {
        if let Kind::Integer { min, max, .. } = &mut self.var().kind {
            *min = Some(lo);
            *max = Some(hi);
        }
        self
    }
    pub fn start_str(mut self, v: &'static str, set: SetStr<M>) -> Self {
        if let Kind::Str { start, set: s, .. } = &mut self.var().kind {
            *start = Some(v);
            *s = Some(set);
        }
        self
    }
}

/// The default experiment of a model (modelDescription.xml `DefaultExperiment`).
#[derive(Clone, Copy, Debug)]
pub struct DefaultExperiment {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
}

/// What a step of the model reports.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// Reached the end of the communication step.
    Done,
    /// Could not complete: stopped at `last_time`; the message says why.
    Discard { last_time: f64, message: String },
}

/// Context handed to a model when it is created.
#[derive(Debug, Clone, Default)]
pub struct Context {
    /// The FMU's `resources` folder as a local path, when the importer gave one.
    pub resource_dir: Option<std::path::PathBuf>,
}

/// A model that the export layer can serve. Plain Rust: no FFI, no I/O
/// beyond reading files named by its parameters.
pub trait Model: Clone + Send + 'static {
    /// The modelIdentifier (also the model name and the .fmu's file name).
    const IDENTIFIER: &'static str;
    /// One-line description for the XML and docs.
    const DESCRIPTION: &'static str;
    /// Interface version: part of the GUID and of the serialized state.
    const VERSION: &'static str;

    /// A model with every variable at its start value.
    fn new(ctx: &Context) -> Self;
    /// The variable table. Pure: the same table every call.
    fn table() -> Table<Self>;
    fn default_experiment() -> DefaultExperiment;
    /// A longer description of the model (the documentation page; Markdown-free HTML-safe text).
    fn documentation() -> &'static str {
        Self::DESCRIPTION
    }

    /// Checks the rules that involve several parameters and computes
    /// everything that depends on parameters (static equilibrium, calculated
    /// parameters, initial outputs). Called on entering and leaving
    /// initialization mode (and whenever initial unknowns are read there).
    fn initialize(&mut self, start_time: f64) -> Result<(), String>;
    /// fmi2SetupExperiment's times (FMI 2.0 standard, section 2.1.6): `stop` is the stopTime
    /// when the importer defined it (stopTimeDefined), else None. Called before
    /// [`Model::initialize`]; a model that must check the planned run against its parameters
    /// keeps it for then. Ignored by default.
    fn setup_experiment(&mut self, _start: f64, _stop: Option<f64>) {}
    /// A tunable parameter changed while stepping: re-derive what depends on it.
    fn tunable_changed(&mut self) -> Result<(), String> {
        Ok(())
    }
    /// Inputs changed between steps: recompute the outputs that depend on
    /// them directly (those declaring them in `depends`), so a read after a
    /// write sees the new inputs. Called lazily, before the next read.
    fn update_outputs(&mut self) {}
    /// Advance from `t` by `h` (> 0). Inputs are held over the step.
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, String>;
    /// A message for the importer's log (fmi2Warning, category logStatusWarning) that the last
    /// call raised, taken once: e.g. an input clamped to its range. None by default.
    fn take_warning(&mut self) -> Option<String> {
        None
    }
    /// Appends the complete dynamic state (everything get/set or stepping
    /// can change) so that `load_state` restores it bit for bit.
    fn save_state(&self, w: &mut StateWriter);
    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), String>;

    /// The model's hot Real variables in one array: the rows made by
    /// [`Table::real_slot`] are `slots()[arg]`, which fmi2SetReal and
    /// fmi2GetReal read and write without a call per value. Meant for the
    /// inputs and outputs an importer exchanges every step. None by default.
    fn slots(&self) -> &[f64] {
        &[]
    }
    fn slots_mut(&mut self) -> &mut [f64] {
        &mut []
    }
}

/// The two slot methods of [`Model`] ([`Model::slots`], [`Model::slots_mut`]) over the model's
/// `[f64; N]` field `$field`: `crate::model::slots_in!(io);` in the `impl Model` block.
macro_rules! slots_in {
    ($field:ident) => {
        fn slots(&self) -> &[f64] {
            &self.$field
        }
        fn slots_mut(&mut self) -> &mut [f64] {
            &mut self.$field
        }
    };
}
pub(crate) use slots_in;

/// Writes the tag that opens every model's FMU state: "<modelIdentifier> <version>".
pub fn write_state_tag<M: Model>(w: &mut StateWriter) {
    w.str(&format!("{} {}", M::IDENTIFIER, M::VERSION));
}

/// Reads the tag of [`write_state_tag`] and refuses a state of another model or version.
pub fn read_state_tag<M: Model>(r: &mut StateReader<'_>) -> Result<(), String> {
    let tag = r.str()?;
    let want = format!("{} {}", M::IDENTIFIER, M::VERSION);
    if tag != want {
        return Err(format!("serialized state is of \"{tag}\", not \"{want}\""));
    }
    Ok(())
}

/// Refuses a step before the model was (re)initialized after a parameter change, and a
/// communication step size h that is not a finite number > 0 (the two checks every stepping
/// model makes first in [`Model::do_step`]).
pub fn check_step(dirty: bool, h: f64) -> Result<(), String> {
    if dirty {
        return Err("parameters were changed after initialize(): call initialize() before stepping".into());
    }
    check_step_size(h)
}

/// Refuses a communication step size h that is not a finite number > 0.
pub fn check_step_size(h: f64) -> Result<(), String> {
    if !(h.is_finite() && h > 0.0) {
        return Err(format!("communication step size h = {h} s must be > 0"));
    }
    Ok(())
}

/// Refuses a `solver.maxSubSteps` outside [1, [`MAX_MAX_SUB_STEPS`]].
pub fn check_max_sub_steps(v: i32) -> Result<(), String> {
    if !(1..=MAX_MAX_SUB_STEPS).contains(&v) {
        return Err(format!(
            "solver.maxSubSteps = {v} is out of range: it must be in [1, {MAX_MAX_SUB_STEPS}] (it bounds the work of one fmi2DoStep)"
        ));
    }
    Ok(())
}

/// The internal steps of one communication step of a fixed-step model: h is split into
///
/// ```text
/// n = max(1, ⌈h/step − 1e-9⌉) steps of exactly dt = h/n
/// ```
///
/// (the 1e-9 keeps an h that is a whole multiple of the step, up to rounding, at that many
/// steps), of which at most `limit` (`solver.maxSubSteps`; ≤ 0: no limit) are taken: a step
/// that needs more is discarded at the last internal step reached.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SubSteps {
    /// The communication step h [s].
    pub h: f64,
    /// The internal step asked for, `solver.step` [s].
    pub step: f64,
    /// The internal steps h needs.
    pub n: u64,
    /// The internal steps taken: n, or `limit` when n exceeds it.
    pub taken: u64,
    /// `solver.maxSubSteps`.
    pub limit: i32,
    /// The internal step in use, h/n [s].
    pub dt: f64,
}

impl SubSteps {
    /// Plans the step; refuses an h that needs 1e15 internal steps or more.
    ///
    /// This and the other small methods are `#[inline]` (the messages out of line, `#[cold]`):
    /// they sit on every model's per-step path. The ceiling is taken by [`ceil_at_least_1`] (an integer truncation, inlined), not
    /// `f64::ceil`, which the baseline x86-64 target calls in libm once per communication step.
    #[inline]
    pub fn new(h: f64, step: f64, limit: i32) -> Result<SubSteps, String> {
        let Some(n) = ceil_at_least_1(h / step - 1e-9) else {
            return Err(Self::too_many(h, step));
        };
        let taken = if limit > 0 && n > limit as u64 { limit as u64 } else { n };
        Ok(SubSteps { h, step, n, taken, limit, dt: h / n as f64 })
    }

    #[cold]
    fn too_many(h: f64, step: f64) -> String {
        format!("communication step h = {h} s needs too many internal steps of solver.step = {step} s")
    }

    /// True when the limit cut the step short.
    #[inline]
    pub fn limited(&self) -> bool {
        self.taken < self.n
    }

    /// Where the step from `t` ends: t + h, or the last internal step reached when limited.
    #[inline]
    pub fn end(&self, t: f64) -> f64 {
        if self.limited() {
            t + self.taken as f64 * self.dt
        } else {
            t + self.h
        }
    }

    /// The outcome of the step that ended at `end`: done, or discarded at `end` with a message
    /// naming `solver.maxSubSteps`.
    #[inline]
    pub fn outcome(&self, end: f64) -> StepOutcome {
        if self.limited() {
            self.discard(end)
        } else {
            StepOutcome::Done
        }
    }

    #[cold]
    fn discard(&self, end: f64) -> StepOutcome {
        let (limit, h, n, step) = (self.limit, self.h, self.n, self.step);
        StepOutcome::Discard {
            last_time: end,
            message: format!(
                "solver.maxSubSteps = {limit} reached: the communication step h = {h} s needs {n} internal steps of solver.step = {step} s; stopped at t = {end} s"
            ),
        }
    }
}

/// max(1, ⌈q⌉) as an integer, or None when ⌈q⌉ ≥ 1e15: the same as `q.ceil().max(1.0)`
/// (with ≥ 1e15 refused) for every f64 q, NaN included (`max` gives 1 for it). For
/// 1 < q ≤ 1e15 − 1 the truncation t = q as u64 is exact, and ⌈q⌉ is t, or t + 1 when q has a
/// fraction.
#[inline(always)]
pub fn ceil_at_least_1(q: f64) -> Option<u64> {
    if q.is_nan() || q <= 1.0 {
        return Some(1);
    }
    // ⌈q⌉ ≥ 1e15 ⇔ q > 1e15 − 1 (both integers, exactly representable).
    if q > 1e15 - 1.0 {
        return None;
    }
    let t = q as u64;
    Some(if (t as f64) < q { t + 1 } else { t })
}

/// Writes the parameters of a model that keeps the values it was built from: the Real
/// parameters as set and as built, then the Integer ones as set and as built (without a length:
/// their count is the model's). [`load_params`] reads them back.
pub fn save_params(w: &mut StateWriter, p: &[f64], built_p: &[f64], pi: &[i32], built_pi: &[i32]) {
    w.f64s(p);
    w.f64s(built_p);
    w.i32s_fixed(pi);
    w.i32s_fixed(built_pi);
}

/// Reads what [`save_params`] wrote: the set values into `p` and `pi`; returns the built ones.
pub fn load_params<const NP: usize, const NPI: usize>(
    r: &mut StateReader<'_>,
    p: &mut [f64; NP],
    pi: &mut [i32; NPI],
) -> Result<([f64; NP], [i32; NPI]), String> {
    r.f64s_into(p)?;
    let mut built_p = [0.0; NP];
    r.f64s_into(&mut built_p)?;
    r.i32s_fixed_into(pi)?;
    let mut built_pi = [0; NPI];
    r.i32s_fixed_into(&mut built_pi)?;
    Ok((built_p, built_pi))
}

/// Little-endian binary writer for FMU states.
#[derive(Default)]
pub struct StateWriter {
    pub buf: Vec<u8>,
}

impl StateWriter {
    pub fn f64(&mut self, v: f64) {
        self.buf.extend_from_slice(&v.to_bits().to_le_bytes());
    }
    pub fn u64(&mut self, v: u64) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn i32(&mut self, v: i32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn bool(&mut self, v: bool) {
        self.buf.push(v as u8);
    }
    pub fn f64s(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        for x in v {
            self.f64(*x);
        }
    }
    pub fn bools(&mut self, v: &[bool]) {
        self.u64(v.len() as u64);
        for x in v {
            self.bool(*x);
        }
    }
    pub fn str(&mut self, s: &str) {
        self.u64(s.len() as u64);
        self.buf.extend_from_slice(s.as_bytes());
    }
    /// Integers without a length: the reader knows how many ([`StateReader::i32s_fixed_into`]).
    pub fn i32s_fixed(&mut self, v: &[i32]) {
        for x in v {
            self.i32(*x);
        }
    }
    /// A flag (is there a value?), then the value written by `f` when there is one
    /// ([`StateReader::option`] reads it back).
    pub fn option<T>(&mut self, v: Option<&T>, f: impl FnOnce(&mut Self, &T)) {
        self.bool(v.is_some());
        if let Some(v) = v {
            f(self, v);
        }
    }
}

/// Reader matching [`StateWriter`]; every read checks the remaining length.
pub struct StateReader<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> StateReader<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        StateReader { data, pos: 0 }
    }
    pub fn remaining(&self) -> usize {
        self.data.len() - self.pos
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        if self.remaining() < n {
            return Err(format!(
                "serialized state is truncated: needed {n} more bytes at offset {}, {} left",
                self.pos,
                self.remaining()
            ));
        }
        let s = &self.data[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    pub fn f64(&mut self) -> Result<f64, String> {
        let b = self.take(8)?;
        Ok(f64::from_bits(u64::from_le_bytes(b.try_into().expect("8 bytes"))))
    }
    pub fn u64(&mut self) -> Result<u64, String> {
        let b = self.take(8)?;
        Ok(u64::from_le_bytes(b.try_into().expect("8 bytes")))
    }
    pub fn i32(&mut self) -> Result<i32, String> {
        let b = self.take(4)?;
        Ok(i32::from_le_bytes(b.try_into().expect("4 bytes")))
    }
    pub fn bool(&mut self) -> Result<bool, String> {
        match self.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            x => Err(format!("serialized state is corrupt: boolean byte {x} at offset {}", self.pos - 1)),
        }
    }
    fn len(&mut self, max: usize) -> Result<usize, String> {
        let n = self.u64()?;
        if n as usize > max || n as usize > self.remaining() {
            return Err(format!("serialized state is corrupt: length {n} at offset {}", self.pos - 8));
        }
        Ok(n as usize)
    }
    /// Reads a vector of exactly `out.len()` items (`what`, for the message), each by `read`.
    fn array_into<T>(
        &mut self,
        out: &mut [T],
        what: &str,
        read: impl Fn(&mut Self) -> Result<T, String>,
    ) -> Result<(), String> {
        let n = self.len(usize::MAX)?;
        if n != out.len() {
            return Err(format!("serialized state has {n} {what} where {} were expected", out.len()));
        }
        for x in out.iter_mut() {
            *x = read(self)?;
        }
        Ok(())
    }
    /// Reads a vector of exactly `out.len()` values.
    pub fn f64s_into(&mut self, out: &mut [f64]) -> Result<(), String> {
        self.array_into(out, "values", Self::f64)
    }
    pub fn f64s(&mut self) -> Result<Vec<f64>, String> {
        let n = self.len(self.remaining() / 8)?;
        (0..n).map(|_| self.f64()).collect()
    }
    pub fn bools_into(&mut self, out: &mut [bool]) -> Result<(), String> {
        self.array_into(out, "flags", Self::bool)
    }
    pub fn str(&mut self) -> Result<String, String> {
        let n = self.len(usize::MAX)?;
        let b = self.take(n)?;
        String::from_utf8(b.to_vec()).map_err(|_| "serialized state is corrupt: invalid UTF-8".to_string())
    }
    /// Reads `out.len()` integers written without a length ([`StateWriter::i32s_fixed`]).
    pub fn i32s_fixed_into(&mut self, out: &mut [i32]) -> Result<(), String> {
        for x in out.iter_mut() {
            *x = self.i32()?;
        }
        Ok(())
    }
    /// Reads what [`StateWriter::option`] wrote: the flag, then the value by `f` when it is set.
    pub fn option<T>(&mut self, f: impl FnOnce(&mut Self) -> Result<T, String>) -> Result<Option<T>, String> {
        if self.bool()? {
            f(self).map(Some)
        } else {
            Ok(None)
        }
    }
    /// Refuses bytes left over after the whole state was read.
    pub fn finish(&self) -> Result<(), String> {
        if self.remaining() != 0 {
            return Err(format!("serialized state has {} unexpected trailing bytes", self.remaining()));
        }
        Ok(())
    }
}

/// 128-bit FNV-1a hash of `text`, formatted as a GUID `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
/// Deterministic on every platform and build: the GUID is derived from the
/// interface, not random per build.
pub fn guid_of(text: &str) -> String {
    let x = format!("{:032x}", fnv1a_128(text.as_bytes()));
    format!("{{{}-{}-{}-{}-{}}}", &x[0..8], &x[8..12], &x[12..16], &x[16..20], &x[20..32])
}

/// The 128-bit FNV-1a hash of `bytes` (of [`guid_of`], and of the sweep journal's SPEC and FMU).
pub fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    let mut h = OFFSET;
    for &b in bytes {
        h ^= b as u128;
        h = h.wrapping_mul(PRIME);
    }
    h
}

/// The GUID of model `M`.
pub fn guid<M: Model>() -> String {
    guid_of(&M::table().interface_text(M::IDENTIFIER, M::VERSION))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The integer ceiling of `SubSteps::new` against `f64::ceil` (the former code) on the
    /// edges (integers, their neighbours one ulp away, 1, 1e15 − 1 and 1e15, NaN, ±inf,
    /// negatives) and on 10⁵ random quotients of a communication and an internal step.
    #[test]
    fn ceil_at_least_1_is_ceil_max_1() {
        // The former code of `SubSteps::new`, word for word.
        let former = |q: f64| {
            let need = q.ceil().max(1.0);
            (!(need.is_nan() || need >= 1e15)).then_some(need as u64)
        };
        assert_eq!(ceil_at_least_1(f64::NAN), Some(1), "f64::max gives 1 for NaN");
        let mut qs = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -0.0, 0.0, -1.5, 0.5, 1.0, 1e15, 1e15 - 1.0];
        for k in [1.0f64, 2.0, 3.0, 10.0, 4096.0, 1e9, 1e15 - 1.0, 1e15, 2e15] {
            qs.extend([k, k.next_up(), k.next_down(), k - 1e-9, k + 0.5]);
        }
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        for _ in 0..100_000 {
            // xorshift: h in (0, 10) s, step in (1e-6, 1) s.
            let mut next = || {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                (x >> 11) as f64 / (1u64 << 53) as f64
            };
            let (h, step) = (10.0 * next(), 1e-6 + next());
            qs.push(h / step - 1e-9);
        }
        for q in qs {
            assert_eq!(ceil_at_least_1(q), former(q), "q = {q:e}");
        }
    }

    #[test]
    fn a_real_param_row_checks_its_inclusive_bounds_by_name() {
        let r = RealParam { max: Some(5.0), ..RealParam::new("wheel.radius", "m", 0.5, Some(0.05), "Wheel radius") };
        assert!(r.check(0.05).is_ok() && r.check(5.0).is_ok(), "the bounds are inclusive, as FMI's min/max");
        let e = r.check(0.04).unwrap_err();
        assert!(e.contains("wheel.radius = 0.04 m") && e.contains(">= 0.05 m"), "{e}");
        let e = r.check(5.5).unwrap_err();
        assert!(e.contains("<= 5 m"), "{e}");
        assert!(r.check(f64::NAN).unwrap_err().contains("finite"));
        let free = RealParam::new("x", "1", 0.0, None, "unbounded");
        assert!(free.check(-1e300).is_ok() && free.check(f64::INFINITY).is_err());
    }

    #[test]
    fn guid_is_stable_and_sensitive() {
        let a = guid_of("abc");
        assert_eq!(a, guid_of("abc"));
        assert_ne!(a, guid_of("abd"));
        assert_eq!(a.len(), 38);
        assert!(a.starts_with('{') && a.ends_with('}'));
    }

    #[test]
    fn sub_steps_split_h_exactly_and_a_limit_discards_at_the_last_step_reached() {
        let s = SubSteps::new(1e-3, 1e-4, 100).unwrap();
        assert_eq!((s.n, s.taken, s.dt, s.limited()), (10, 10, 1e-4, false), "a whole multiple up to rounding");
        assert_eq!((s.end(0.5), s.outcome(0.501)), (0.5 + 1e-3, StepOutcome::Done));
        let s = SubSteps::new(1e-3, 3e-4, 100).unwrap();
        assert_eq!((s.n, s.dt), (4, 2.5e-4), "rounded up to equal steps");
        let s = SubSteps::new(1.0, 1e-3, 10).unwrap();
        assert!(s.limited() && s.taken == 10);
        assert_eq!(s.end(2.0), 2.0 + 10.0 * 1e-3);
        let StepOutcome::Discard { last_time, message } = s.outcome(s.end(2.0)) else { panic!("not discarded") };
        assert_eq!(last_time, s.end(2.0));
        assert!(message.starts_with("solver.maxSubSteps = 10 reached") && message.contains("needs 1000"), "{message}");
        assert!(!SubSteps::new(1.0, 1e-3, 0).unwrap().limited(), "a limit <= 0 limits nothing");
        for (h, step) in [(1e9, 1e-9), (1.0, 0.0)] {
            let e = SubSteps::new(h, step, 10).unwrap_err();
            assert!(e.contains("too many internal steps"), "h = {h}, step = {step}: {e}");
        }
        assert!(check_step(true, 1e-3).unwrap_err().contains("call initialize()"));
        for h in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(check_step(false, h).unwrap_err().contains("must be > 0"), "h = {h}");
        }
        assert!(check_step(false, 1e-3).is_ok());
        assert!(check_max_sub_steps(1).is_ok() && check_max_sub_steps(MAX_MAX_SUB_STEPS).is_ok());
        let e = check_max_sub_steps(0).unwrap_err();
        assert!(e.starts_with("solver.maxSubSteps = 0 is out of range: it must be in [1, 10000000]"), "{e}");
    }

    #[test]
    fn params_options_and_fixed_integers_read_back_what_was_written() {
        let mut w = StateWriter::default();
        save_params(&mut w, &[1.0, 2.0], &[3.0, 4.0], &[5, 6, 7], &[8, 9, 10]);
        w.option(Some(&-1.5), |w, x| w.f64(*x));
        w.option(None::<&f64>, |w, x| w.f64(*x));
        let n = w.buf.len();
        assert_eq!(n, 2 * (8 + 16) + 6 * 4 + (1 + 8) + 1, "a length before each f64 array only");
        let mut r = StateReader::new(&w.buf);
        let (mut p, mut pi) = ([0.0; 2], [0; 3]);
        let (bp, bpi) = load_params(&mut r, &mut p, &mut pi).unwrap();
        assert_eq!((p, bp, pi, bpi), ([1.0, 2.0], [3.0, 4.0], [5, 6, 7], [8, 9, 10]));
        assert_eq!(r.option(|r| r.f64()).unwrap(), Some(-1.5));
        assert_eq!(r.option(|r| r.f64()).unwrap(), None);
        r.finish().unwrap();
        let mut longer = w.buf.clone();
        longer.push(0);
        let mut r = StateReader::new(&longer);
        let (mut p, mut pi) = ([0.0; 2], [0; 3]);
        load_params(&mut r, &mut p, &mut pi).unwrap();
        r.option(|r| r.f64()).unwrap();
        r.option(|r| r.f64()).unwrap();
        assert_eq!(r.finish().unwrap_err(), "serialized state has 1 unexpected trailing bytes");
        let (mut p3, mut pi) = ([0.0; 3], [0; 3]);
        assert!(load_params(&mut StateReader::new(&w.buf), &mut p3, &mut pi).unwrap_err().contains("2 values where 3"));
    }

    #[test]
    fn state_reader_refuses_truncation() {
        let mut w = StateWriter::default();
        w.f64s(&[1.0, 2.0]);
        w.str("hi");
        let mut r = StateReader::new(&w.buf[..w.buf.len() - 1]);
        assert_eq!(r.f64s().unwrap(), vec![1.0, 2.0]);
        assert!(r.str().is_err());
        let mut r = StateReader::new(&[0xff; 8]);
        assert!(r.f64s().is_err());
    }
}
