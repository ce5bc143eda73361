//! The `.tir` reader: ADAMS / MF-Tyre "TeimOrbit" tyre property files.
//!
//! A property file is a sequence of lines (LF or CRLF):
//!
//! - `[SECTION]` opens a block (`[UNITS]`, `[MODEL]`, `[DIMENSION]`, `[VERTICAL]`,
//!   `[SCALING_COEFFICIENTS]`, `[LONGITUDINAL_COEFFICIENTS]`, …);
//! - `KEY = value` with a number (`1e+006`, `-.5`), a quoted string (`'PAC2002'`, `"meter"`) or a
//!   bare word; `$` starts a comment to the end of the line (outside quotes);
//! - a line starting with `!` or `$` is a comment;
//! - `{col1 col2 …}` starts a table inside the current section (e.g. `[SHAPE]`), whose following lines
//!   are rows of numbers.
//!
//! Keys and section names are case-insensitive (kept upper-case). `[UNITS]` names the units of the file
//! (length meter/mm/cm/inch, force newton/kN/lbf, angle radian/degree, mass kg, time second, pressure
//! pascal/bar/psi, each with a few common spellings); every known key has a dimension
//! ([`Dim`], the table is `mf::COEFFICIENTS`) and its value is converted to SI on reading. The Magic
//! Formula coefficients themselves are dimensionless by definition (Pacejka, Tire and Vehicle Dynamics,
//! 2006, §4.3.2: loads normalised by F_z0, lengths by R0, angles in radians) and are read as written.
//!
//! Versions: `FITTYP = 5` or `52`, or `PROPERTY_FILE_FORMAT = 'PAC2002'` without a `FITTYP` line, mean
//! MF 5.2 / PAC2002. Anything else is an error naming the line.
//!
//! Errors name the file and the line (`truck.tir:57: PDX1 = 0.7x: not a number`). Unknown keys are kept
//! and reported (once each) in the [`TirReport`]; coefficients the file does not give take the
//! standard's defaults (0; scaling factors 1) and the report lists them.

use std::collections::HashMap;
use std::fmt;
use std::path::Path;

use super::mf::{Coef, Role, TyreParams, TyreSide, COEFFICIENTS, REQUIRED};

pub use super::mf::Dim;

/// The built-in truck tyre's property file (the project's file, numbers of Pacejka's Appendix 3 tyre).
pub const TRUCK_TIR: &str = include_str!("../../assets/tyres/truck_315_80R22.5.tir");
/// The built-in car tyre's property file (the project's file, numbers of Project Chrono's sedan tyre).
pub const CAR_TIR: &str = include_str!("../../assets/tyres/car_245_40R18.tir");

impl TyreParams {
    /// The built-in truck tyre 315/80 R22.5 (assets/tyres/truck_315_80R22.5.tir: the numbers of the
    /// typical truck tyre of Pacejka, Tire and Vehicle Dynamics, Appendix 3).
    pub fn builtin_truck() -> TyreParams {
        // The embedded file is the project's and is read by a unit test: it cannot fail at run time.
        Self::from_tir_str(TRUCK_TIR, "truck_315_80R22.5.tir").map(|r| r.0).expect("built-in truck tyre parses")
    }

    /// The built-in car tyre 245/40 R18 (assets/tyres/car_245_40R18.tir: Project Chrono's sedan tyre).
    pub fn builtin_car() -> TyreParams {
        Self::from_tir_str(CAR_TIR, "car_245_40R18.tir").map(|r| r.0).expect("built-in car tyre parses")
    }

    /// A built-in tyre by name ("truck", "car"), with its report.
    pub fn builtin(name: &str) -> Option<(TyreParams, TirReport)> {
        match name.to_ascii_lowercase().as_str() {
            "truck" => Self::from_tir_str(TRUCK_TIR, "truck_315_80R22.5.tir").ok(),
            "car" => Self::from_tir_str(CAR_TIR, "car_245_40R18.tir").ok(),
            _ => None,
        }
    }

    /// Reads a property file from disk.
    pub fn from_file(path: &Path) -> Result<(TyreParams, TirReport), TirError> {
        let name = path.display().to_string();
        let bytes = std::fs::read(path).map_err(|e| TirError::Io { file: name.clone(), msg: e.to_string() })?;
        // Property files are ASCII; a stray Latin-1 byte in a comment must not make the file unreadable.
        let text = String::from_utf8_lossy(&bytes);
        Self::from_tir_str(&text, &name)
    }

    /// Reads a property file's text; `name` names it in messages.
    pub fn from_tir_str(text: &str, name: &str) -> Result<(TyreParams, TirReport), TirError> {
        read(text, name)
    }
}

/// An error reading a property file. The messages name the file (and the line where there is one).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TirError {
    /// The file cannot be read.
    #[error("{file}: cannot read: {msg}")]
    Io { file: String, msg: String },
    /// A line that is not understood, a broken number, an unknown unit, an unsupported version.
    #[error("{file}:{line}: {msg}")]
    Line { file: String, line: usize, msg: String },
    /// A required key is missing.
    #[error("{file}: required key {key} is missing ({what})")]
    Missing { file: String, key: &'static str, what: &'static str },
    /// A value the formula cannot use (e.g. FNOMIN ≤ 0, PDX1 = 0 that would divide).
    #[error("{file}:{line}: {key} = {value}: {msg}")]
    Invalid { file: String, line: usize, key: String, value: String, msg: String },
}

/// One unknown key (kept, not fatal).
#[derive(Debug, Clone, PartialEq)]
pub struct UnknownKey {
    pub section: String,
    pub key: String,
    pub value: String,
    pub line: usize,
}

/// A table under a `{...}` header (e.g. `[SHAPE]` `{radial width}`), numbers as written.
#[derive(Debug, Clone, PartialEq)]
pub struct TirTable {
    pub section: String,
    pub header: String,
    pub rows: Vec<Vec<f64>>,
    pub line: usize,
}

/// What reading a file found: version, units, defaulted coefficients, unknown keys, tables.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TirReport {
    /// The file's name as given (used in messages).
    pub file: String,
    /// `PROPERTY_FILE_FORMAT` as written (empty when absent).
    pub property_file_format: String,
    /// `FITTYP` when the file has one.
    pub fittyp: Option<u32>,
    /// The model the file is evaluated with (always "MF 5.2 / PAC2002" today).
    pub version: String,
    /// The units of `[UNITS]`: (key, unit as written or the SI default, factor to SI).
    pub units: Vec<(String, String, f64)>,
    /// Coefficients absent from the file that took the standard's default.
    pub defaulted: Vec<&'static str>,
    /// Keys not known to the reader (kept, reported once each).
    pub unknown: Vec<UnknownKey>,
    /// Known keys outside MF 5.2 (MF 6.x, inflation-pressure terms) that the file sets away from their
    /// default, so the file describes more than MF 5.2 evaluates: (key, value).
    pub unused_nonzero: Vec<(&'static str, f64)>,
    /// Other warnings (duplicate keys, ...).
    pub warnings: Vec<String>,
    /// Tables (e.g. `[SHAPE]`).
    pub tables: Vec<TirTable>,
}

impl TirReport {
    /// One line per warning: unknown keys, duplicates, unused non-zero terms.
    pub fn warning_lines(&self) -> Vec<String> {
        let mut w: Vec<String> = self
            .unknown
            .iter()
            .map(|u| {
                format!(
                    "{}:{}: unknown key {} = {} in [{}] (kept, not used)",
                    self.file, u.line, u.key, u.value, u.section
                )
            })
            .collect();
        w.extend(self.warnings.iter().cloned());
        for (k, v) in &self.unused_nonzero {
            w.push(format!("{}: {k} = {v} is not part of MF 5.2 / PAC2002 and is not used", self.file));
        }
        w
    }
}

/// A value as written.
#[derive(Debug, Clone, PartialEq)]
enum Value {
    Num(f64),
    Quoted(String),
    Bare(String),
}

#[derive(Debug, Clone)]
struct Entry {
    section: String,
    key: String,
    raw: String,
    value: Value,
    line: usize,
}

/// The lexical content of a file: entries and tables, nothing interpreted yet.
struct Lexed {
    entries: Vec<Entry>,
    tables: Vec<TirTable>,
}

/// Removes a `$` comment that is outside quotes.
fn strip_comment(s: &str) -> &str {
    let mut quote: Option<char> = None;
    for (i, c) in s.char_indices() {
        match (quote, c) {
            (None, '\'' | '"') => quote = Some(c),
            (Some(q), c) if c == q => quote = None,
            (None, '$') => return &s[..i],
            _ => {}
        }
    }
    s
}

fn parse_value(raw: &str) -> Option<Value> {
    let r = raw.trim();
    for q in ['\'', '"'] {
        if let Some(rest) = r.strip_prefix(q) {
            return rest.strip_suffix(q).map(|v| Value::Quoted(v.trim().to_string()));
        }
    }
    match r.parse::<f64>() {
        Ok(v) => Some(Value::Num(v)),
        Err(_) => Some(Value::Bare(r.to_string())),
    }
}

fn lex(text: &str, file: &str) -> Result<Lexed, TirError> {
    let err = |line: usize, msg: String| TirError::Line { file: file.to_string(), line, msg };
    let mut section = String::new();
    let mut entries = Vec::new();
    let mut tables: Vec<TirTable> = Vec::new();
    let mut in_table = false;
    // `str::lines` splits at LF and drops a CR before it: CRLF and LF files read the same.
    for (i, raw_line) in text.lines().enumerate() {
        let line = i + 1;
        let t = raw_line.trim_start_matches('\u{feff}').trim();
        if t.is_empty() || t.starts_with('!') || t.starts_with('$') {
            continue;
        }
        if let Some(rest) = t.strip_prefix('[') {
            let Some(name) = strip_comment(rest).trim().strip_suffix(']') else {
                return Err(err(line, format!("{t}: a section header must read [NAME]")));
            };
            section = name.trim().to_ascii_uppercase();
            in_table = false;
            continue;
        }
        let body = strip_comment(t).trim();
        if body.is_empty() {
            continue;
        }
        if let Some(rest) = body.strip_prefix('{') {
            let Some(h) = rest.strip_suffix('}') else {
                return Err(err(line, format!("{body}: a table header must read {{col1 col2 ...}}")));
            };
            tables.push(TirTable { section: section.clone(), header: h.trim().to_string(), rows: Vec::new(), line });
            in_table = true;
            continue;
        }
        if let Some((k, v)) = body.split_once('=') {
            let key = k.trim().to_ascii_uppercase();
            if key.is_empty() || key.contains(char::is_whitespace) {
                return Err(err(line, format!("{body}: expected KEY = value")));
            }
            let raw = v.trim().to_string();
            let Some(value) = parse_value(&raw) else {
                return Err(err(line, format!("{key} = {raw}: unterminated quoted string")));
            };
            if section.is_empty() {
                return Err(err(line, format!("{key} = {raw}: key outside any [SECTION]")));
            }
            entries.push(Entry { section: section.clone(), key, raw, value, line });
            in_table = false;
            continue;
        }
        if in_table {
            let mut row = Vec::new();
            for w in body.split_whitespace() {
                match w.parse::<f64>() {
                    Ok(x) => row.push(x),
                    Err(_) => return Err(err(line, format!("table row \"{body}\": {w} is not a number"))),
                }
            }
            if let Some(tb) = tables.last_mut() {
                tb.rows.push(row);
            }
            continue;
        }
        return Err(err(line, format!("\"{body}\": expected KEY = value, [SECTION], {{table header}} or a comment")));
    }
    Ok(Lexed { entries, tables })
}

/// A unit name → factor to SI, for one dimension of `[UNITS]`.
fn unit_factor(dim_key: &str, unit: &str) -> Result<f64, &'static str> {
    let u = unit.trim().to_ascii_lowercase();
    let f = match dim_key {
        "LENGTH" => match u.as_str() {
            "meter" | "metre" | "meters" | "metres" | "m" => Some(1.0),
            "mm" | "millimeter" | "millimetre" | "millimeters" => Some(1e-3),
            "cm" | "centimeter" | "centimetre" | "centimeters" => Some(1e-2),
            "km" | "kilometer" | "kilometre" => Some(1e3),
            "inch" | "inches" | "in" => Some(0.0254),
            "foot" | "feet" | "ft" => Some(0.3048),
            _ => None,
        }
        .ok_or("unknown length unit (known: meter, mm, cm, km, inch, foot)"),
        "FORCE" => match u.as_str() {
            "newton" | "newtons" | "n" => Some(1.0),
            "kn" | "kilonewton" | "kilonewtons" => Some(1e3),
            "lbf" | "pound_force" | "pound-force" => Some(4.448_221_615_260_5),
            "kgf" | "kilogram_force" => Some(9.806_65),
            _ => None,
        }
        .ok_or("unknown force unit (known: newton, kN, lbf, kgf)"),
        "ANGLE" => match u.as_str() {
            "radian" | "radians" | "rad" => Some(1.0),
            "degree" | "degrees" | "deg" => Some(std::f64::consts::PI / 180.0),
            _ => None,
        }
        .ok_or("unknown angle unit (known: radian, degree)"),
        "MASS" => match u.as_str() {
            "kg" | "kilogram" | "kilograms" => Some(1.0),
            "gram" | "grams" | "g" => Some(1e-3),
            "tonne" | "t" => Some(1e3),
            "lbm" | "pound_mass" => Some(0.453_592_37),
            _ => None,
        }
        .ok_or("unknown mass unit (known: kg, gram, tonne, lbm)"),
        "TIME" => match u.as_str() {
            "second" | "seconds" | "sec" | "s" => Some(1.0),
            "millisecond" | "milliseconds" | "ms" => Some(1e-3),
            "minute" | "minutes" | "min" => Some(60.0),
            "hour" | "hours" | "h" => Some(3600.0),
            _ => None,
        }
        .ok_or("unknown time unit (known: second, millisecond, minute, hour)"),
        "PRESSURE" => match u.as_str() {
            "pascal" | "pascals" | "pa" => Some(1.0),
            "kpa" | "kilopascal" => Some(1e3),
            "mpa" | "megapascal" => Some(1e6),
            "bar" => Some(1e5),
            "psi" => Some(6_894.757_293_168),
            _ => None,
        }
        .ok_or("unknown pressure unit (known: pascal, kPa, MPa, bar, psi)"),
        _ => Err("unknown [UNITS] key (known: LENGTH, FORCE, ANGLE, MASS, TIME, PRESSURE)"),
    }?;
    Ok(f)
}

/// SI factors of the six base dimensions of a file.
#[derive(Debug, Clone, Copy)]
struct Units {
    length: f64,
    force: f64,
    angle: f64,
    mass: f64,
    time: f64,
    pressure: f64,
}

impl Units {
    fn factor(&self, d: Dim) -> f64 {
        match d {
            Dim::One => 1.0,
            Dim::Length => self.length,
            Dim::Force => self.force,
            Dim::Angle => self.angle,
            Dim::Mass => self.mass,
            Dim::Time => self.time,
            Dim::Pressure => self.pressure,
            Dim::Speed => self.length / self.time,
            Dim::Stiffness => self.force / self.length,
            Dim::Damping => self.force * self.time / self.length,
        }
    }
}

/// Known keys that hold text or switches (read, recorded, not coefficients).
const TEXT_KEYS: &[&str] = &[
    "FILE_TYPE",
    "FILE_VERSION",
    "FILE_FORMAT",
    "PROPERTY_FILE_FORMAT",
    "FITTYP",
    "TYRESIDE",
    "USE_MODE",
    "BELT_DYNAMICS",
    "CONTACT_MODEL",
    "FE_METHOD",
    "LOCAL_SOLVER",
    "LOCAL_SOLVER_HP",
    "MESSAGES",
    "HMAX_LOCAL",
    "TIME_SWITCH_INTEG",
    "TYRE_DESCRIPTION",
    "MANUFACTURER",
    "TYRE_NAME",
];

/// Reads a property file's text. `file` names it in messages and the report.
pub fn read(text: &str, file: &str) -> Result<(TyreParams, TirReport), TirError> {
    let lexed = lex(text, file)?;
    let line_err = |line: usize, msg: String| TirError::Line { file: file.to_string(), line, msg };

    // [UNITS] first: the factors apply to every other section wherever it stands.
    let mut units = Units { length: 1.0, force: 1.0, angle: 1.0, mass: 1.0, time: 1.0, pressure: 1.0 };
    let mut unit_names: Vec<(String, String, f64)> = ["LENGTH", "FORCE", "ANGLE", "MASS", "TIME", "PRESSURE"]
        .iter()
        .map(|k| (k.to_string(), String::new(), 1.0))
        .collect();
    let defaults_si = ["meter", "newton", "radian", "kg", "second", "pascal"];
    for (slot, d) in unit_names.iter_mut().zip(defaults_si) {
        slot.1 = format!("{d} (default)");
    }
    for e in lexed.entries.iter().filter(|e| e.section == "UNITS") {
        let name = match &e.value {
            Value::Quoted(s) | Value::Bare(s) => s.clone(),
            Value::Num(_) => e.raw.clone(),
        };
        let f = unit_factor(&e.key, &name).map_err(|m| line_err(e.line, format!("{} = {}: {m}", e.key, e.raw)))?;
        match e.key.as_str() {
            "LENGTH" => units.length = f,
            "FORCE" => units.force = f,
            "ANGLE" => units.angle = f,
            "MASS" => units.mass = f,
            "TIME" => units.time = f,
            "PRESSURE" => units.pressure = f,
            _ => {}
        }
        if let Some(slot) = unit_names.iter_mut().find(|s| s.0 == e.key) {
            slot.1 = name;
            slot.2 = f;
        }
    }

    let coef: HashMap<&str, &Coef> = COEFFICIENTS.iter().map(|c| (c.key, c)).collect();
    let mut p = TyreParams::defaults();
    let mut report = TirReport { file: file.to_string(), units: unit_names, ..Default::default() };
    let mut seen: HashMap<String, usize> = HashMap::new();
    let mut fmt_line: Option<usize> = None;
    let mut fittyp_line = 0usize;
    let mut side_set = false;
    for e in lexed.entries.iter().filter(|e| e.section != "UNITS") {
        if let Some(first) = seen.insert(e.key.clone(), e.line) {
            report.warnings.push(format!(
                "{file}:{}: {} given again (first on line {first}); the later value is used",
                e.line, e.key
            ));
        }
        if let Some(c) = coef.get(e.key.as_str()) {
            let v = match &e.value {
                Value::Num(v) => *v,
                _ => return Err(line_err(e.line, format!("{} = {}: not a number", e.key, e.raw))),
            };
            if !v.is_finite() {
                return Err(line_err(e.line, format!("{} = {}: not a finite number", e.key, e.raw)));
            }
            p.set(c.key, v * units.factor(c.dim));
            continue;
        }
        let text_of = |v: &Value| match v {
            Value::Quoted(s) | Value::Bare(s) => s.clone(),
            Value::Num(_) => e.raw.clone(),
        };
        match e.key.as_str() {
            "PROPERTY_FILE_FORMAT" => {
                report.property_file_format = text_of(&e.value);
                fmt_line = Some(e.line);
            }
            "FITTYP" => {
                let Value::Num(v) = e.value else {
                    return Err(line_err(e.line, format!("FITTYP = {}: not a number", e.raw)));
                };
                if !(v >= 0.0 && v.fract() == 0.0 && v < 1000.0) {
                    return Err(line_err(e.line, format!("FITTYP = {}: not a fit type number", e.raw)));
                }
                report.fittyp = Some(v as u32);
                fittyp_line = e.line;
            }
            "TYRESIDE" => {
                p.side = match text_of(&e.value).to_ascii_uppercase().as_str() {
                    "LEFT" | "L" | "SYMMETRIC" => TyreSide::Left,
                    "RIGHT" | "R" => TyreSide::Right,
                    _ => return Err(line_err(e.line, format!("TYRESIDE = {}: expected 'LEFT' or 'RIGHT'", e.raw))),
                };
                side_set = true;
            }
            "USE_MODE" => match e.value {
                Value::Num(v) => p.use_mode = v,
                _ => return Err(line_err(e.line, format!("USE_MODE = {}: not a number", e.raw))),
            },
            k if TEXT_KEYS.contains(&k) => {}
            _ => report.unknown.push(UnknownKey {
                section: e.section.clone(),
                key: e.key.clone(),
                value: e.raw.clone(),
                line: e.line,
            }),
        }
    }
    report.tables = lexed.tables;

    // The version.
    let pff = report.property_file_format.to_ascii_uppercase();
    match report.fittyp {
        Some(5 | 52) => {}
        Some(61 | 62) => {
            return Err(line_err(
                fittyp_line,
                format!(
                    "FITTYP = {}: MF 6.1/6.2 is not implemented (supported: MF 5.2 / PAC2002, FITTYP 5 or 52)",
                    report.fittyp.unwrap_or(0)
                ),
            ))
        }
        Some(n) => {
            return Err(line_err(
                fittyp_line,
                format!("FITTYP = {n}: unsupported Magic Formula version (supported: MF 5.2 / PAC2002, FITTYP 5 or 52)"),
            ))
        }
        None => match fmt_line {
            Some(_) if pff == "PAC2002" => {}
            Some(l) => {
                return Err(line_err(
                    l,
                    format!(
                        "PROPERTY_FILE_FORMAT = '{}': unsupported version without FITTYP (supported: 'PAC2002', or FITTYP 5/52)",
                        report.property_file_format
                    ),
                ))
            }
            None => {
                return Err(TirError::Missing {
                    file: file.to_string(),
                    key: "PROPERTY_FILE_FORMAT",
                    what: "the version: 'PAC2002', or a FITTYP line (5 or 52)",
                })
            }
        },
    }
    report.version = "MF 5.2 / PAC2002".to_string();
    p.property_file_format = report.property_file_format.clone();
    p.fittyp = report.fittyp;
    p.name = file.to_string();

    // Required keys, defaults, unused terms.
    for (key, what) in REQUIRED {
        if !seen.contains_key(*key) {
            return Err(TirError::Missing { file: file.to_string(), key, what });
        }
    }
    for c in COEFFICIENTS {
        if !seen.contains_key(c.key) {
            report.defaulted.push(c.key);
        } else if c.role == Role::Ignored {
            let v = p.get(c.key).unwrap_or(c.default);
            if v != c.default {
                report.unused_nonzero.push((c.key, v));
            }
        }
    }
    if !side_set {
        report.defaulted.push("TYRESIDE");
    }
    let line_of = |k: &str| seen.get(k).copied().unwrap_or(0);
    p.validate().map_err(|(key, msg)| TirError::Invalid {
        file: file.to_string(),
        line: line_of(key),
        key: key.to_string(),
        value: format!("{}", p.get(key).unwrap_or(f64::NAN)),
        msg: msg.to_string(),
    })?;
    Ok((p, report))
}

impl fmt::Display for TirReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "file: {}", self.file)?;
        let fit = self.fittyp.map(|n| format!(", FITTYP {n}")).unwrap_or_else(|| ", no FITTYP".to_string());
        writeln!(
            f,
            "format: PROPERTY_FILE_FORMAT '{}'{fit} → evaluated as {}",
            self.property_file_format, self.version
        )?;
        let u: Vec<String> = self.units.iter().map(|(k, n, x)| format!("{k} {n} (×{x:e} to SI)")).collect();
        writeln!(f, "units: {}", u.join("; "))?;
        if self.defaulted.is_empty() {
            writeln!(f, "defaulted: none")?;
        } else {
            writeln!(f, "defaulted ({}, 0 or scaling factor 1): {}", self.defaulted.len(), self.defaulted.join(" "))?;
        }
        if self.unknown.is_empty() {
            writeln!(f, "unknown keys: none")?;
        } else {
            let u: Vec<String> = self.unknown.iter().map(|u| format!("{} (line {})", u.key, u.line)).collect();
            writeln!(f, "unknown keys ({}, kept, not used): {}", self.unknown.len(), u.join(", "))?;
        }
        for t in &self.tables {
            writeln!(f, "table [{}] {{{}}}: {} rows (line {})", t.section, t.header, t.rows.len(), t.line)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tyre::mf::{steady_state, SlipInput};

    fn shared_text(name: &str) -> String {
        let path = crate::tyre::shared_data_dir().join("tyres").join(name);
        std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
    }

    const TRUCK: &str = "truck_315_80R22.5_pac2002.tir";
    const CAR: &str = "car_245_40R18_pac2002.tir";

    fn line_of(text: &str, needle: &str) -> usize {
        text.lines().position(|l| l.contains(needle)).map(|i| i + 1).unwrap_or_else(|| panic!("{needle}"))
    }

    fn err(text: &str) -> String {
        read(text, "t.tir").map(|_| ()).expect_err("should fail").to_string()
    }

    /// A small file with every construct: a header block, `$` and `!` comments, quoted strings (both
    /// quotes), lower-case keys and sections, a comment after a value, a table, an unknown key.
    const SMALL: &str = "$----- header\n! a comment line\n[mdi_header]\nFILE_TYPE = 'tir'\nfile_version = 3.0\n\
[Units]\nlength = \"meter\"\nFORCE='newton' $ comment\n[MODEL]\nproperty_file_format = 'PAC2002'\n\
TYRESIDE = 'RIGHT'\nLONGVL = 20 $ measurement speed\n[DIMENSION]\nUNLOADED_RADIUS = 0.3\n[SHAPE]\n\
{radial width}\n 1.0 0.0\n 0.9 1.0\n[VERTICAL]\nVERTICAL_STIFFNESS = 2.5e+005\nFNOMIN = 4000\n\
[LONGITUDINAL_COEFFICIENTS]\nPCX1 = 1.6\nPDX1 = 1.0\nPKX1 = 20\npex1 = -.5\n[LATERAL_COEFFICIENTS]\n\
PCY1 = 1.3\nPDY1 = 0.9\nPKY1 = -15\nPKY2 = 1.8\nMY_OWN_KEY = 7 $ not MF\n";

    #[test]
    fn every_construct_reads_with_either_line_end() {
        let (p, r) = read(SMALL, "small.tir").unwrap_or_else(|e| panic!("{e}"));
        assert_eq!((p.longvl, p.unloaded_radius, p.vertical_stiffness, p.fnomin), (20.0, 0.3, 2.5e5, 4000.0));
        assert_eq!((p.pcx1, p.pdx1, p.pkx1, p.pex1, p.pky1), (1.6, 1.0, 20.0, -0.5, -15.0));
        assert_eq!(p.side, TyreSide::Right);
        assert_eq!(r.property_file_format, "PAC2002");
        assert_eq!(r.fittyp, None);
        assert_eq!(r.version, "MF 5.2 / PAC2002");
        assert_eq!(r.tables.len(), 1);
        assert_eq!(r.tables[0].section, "SHAPE");
        assert_eq!(r.tables[0].header, "radial width");
        assert_eq!(r.tables[0].rows, vec![vec![1.0, 0.0], vec![0.9, 1.0]]);
        assert_eq!(r.unknown.len(), 1);
        assert_eq!((r.unknown[0].key.as_str(), r.unknown[0].line), ("MY_OWN_KEY", 32));
        assert!(r.warning_lines()[0].contains("small.tir:32: unknown key MY_OWN_KEY"), "{:?}", r.warning_lines());
        // Defaults: scaling factors 1, the rest 0, each listed.
        assert_eq!((p.lmux, p.lky, p.pdx2, p.rbx1), (1.0, 1.0, 0.0, 0.0));
        for k in ["LMUX", "PDX2", "RBX1", "QSY1", "FZMIN", "FZMAX"] {
            assert!(r.defaulted.contains(&k), "{k} not in {:?}", r.defaulted);
        }
        assert!(!r.defaulted.contains(&"PDX1") && !r.defaulted.contains(&"TYRESIDE"));
        assert_eq!((p.fzmin, p.fzmax), (0.0, f64::INFINITY));
        let crlf = SMALL.replace('\n', "\r\n");
        let (q, r2) = read(&crlf, "small.tir").unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(p, q);
        assert_eq!(r, r2);
        // The formula works on it.
        let f = steady_state(&p, &SlipInput { kappa: 0.05, alpha: 0.05, ..SlipInput::new(4000.0, 20.0) });
        assert!(f.fx > 0.0 && f.fy < 0.0 && f.fx.is_finite() && f.mz.is_finite());
    }

    #[test]
    fn shared_pac2002_files_without_fittyp_read_as_mf52_with_no_unknown_keys() {
        for (name, n_defaulted_min) in [(TRUCK, 0), (CAR, 20)] {
            let text = shared_text(name);
            assert!(!text.contains("FITTYP"));
            let (p, r) = read(&text, name).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(r.version, "MF 5.2 / PAC2002");
            assert_eq!(r.property_file_format, "PAC2002");
            assert!(r.unknown.is_empty(), "{name}: {:?}", r.unknown);
            assert!(r.defaulted.len() >= n_defaulted_min, "{name}: {:?}", r.defaulted);
            assert!(p.fnomin > 0.0 && p.fzmax > p.fzmin);
        }
        let (_, r) = read(&shared_text(CAR), CAR).unwrap_or_else(|e| panic!("{e}"));
        assert!(r.defaulted.contains(&"RBX1") && r.defaulted.contains(&"QSY1") && r.defaulted.contains(&"LKG"));
        assert_eq!(r.tables.len(), 1);
        assert_eq!(r.tables[0].rows.len(), 4);
        // Neither file sets an MF 6.x term away from its default: no warning at all.
        let (_, rt) = read(&shared_text(TRUCK), TRUCK).unwrap_or_else(|e| panic!("{e}"));
        assert!(rt.defaulted.is_empty(), "{:?}", rt.defaulted);
        assert!(rt.warning_lines().is_empty() && r.warning_lines().is_empty(), "{:?}", rt.warning_lines());
        let (_, r6) = read(&shared_text(TRUCK).replace("PPX1                       = 0.0", "PPX1 = 0.3"), TRUCK)
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(r6.unused_nonzero, vec![("PPX1", 0.3)]);
        assert!(r6.warning_lines()[0].contains("PPX1 = 0.3 is not part of MF 5.2"), "{:?}", r6.warning_lines());
    }

    /// Writes the SI text in mm / kN / degree (and a changed time unit for speed and damping):
    /// every known dimensional value converted, the MF coefficients left as they are.
    fn to_mm_kn_deg(si: &str) -> String {
        let dims: std::collections::HashMap<&str, Dim> = COEFFICIENTS.iter().map(|c| (c.key, c.dim)).collect();
        let mut out = String::new();
        for line in si.lines() {
            let t = line.trim();
            let new = if let Some((k, v)) = t.split_once('=') {
                let key = k.trim().to_ascii_uppercase();
                let v = v.split('$').next().unwrap_or("").trim();
                match key.as_str() {
                    "LENGTH" => "LENGTH = 'mm'".to_string(),
                    "FORCE" => "FORCE = 'kN'".to_string(),
                    "ANGLE" => "ANGLE = 'degree'".to_string(),
                    "PRESSURE" => "PRESSURE = 'bar'".to_string(),
                    "TIME" => "TIME = 'millisecond'".to_string(),
                    _ => match (dims.get(key.as_str()), v.parse::<f64>()) {
                        (Some(d), Ok(x)) => {
                            let f = match d {
                                Dim::Length => 1e3,
                                Dim::Force => 1e-3,
                                Dim::Angle => 180.0 / std::f64::consts::PI,
                                Dim::Pressure => 1e-5,
                                Dim::Speed => 1.0, // mm/ms = m/s
                                Dim::Stiffness => 1e-3 / 1e3,
                                Dim::Damping => 1e-3 * 1e3 / 1e3,
                                Dim::Mass | Dim::Time | Dim::One => 1.0,
                            };
                            format!("{key} = {:e} $ converted", x * f)
                        }
                        _ => line.to_string(),
                    },
                }
            } else {
                line.to_string()
            };
            out.push_str(&new);
            out.push('\n');
        }
        out
    }

    #[test]
    fn a_file_in_mm_kn_deg_gives_the_forces_of_its_si_twin() {
        let si = shared_text(TRUCK);
        let other = to_mm_kn_deg(&si);
        assert!(other.contains("FNOMIN = 3.5e1") && other.contains("UNLOADED_RADIUS = 5.48e2"), "{other}");
        assert!(other.contains("LENGTH = 'mm'") && other.contains("ANGLE = 'degree'"));
        let (a, _) = read(&si, "si.tir").unwrap_or_else(|e| panic!("{e}"));
        let (b, rb) = read(&other, "mm.tir").unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(rb.units[0].2, 1e-3);
        for c in COEFFICIENTS {
            let (x, y) = (a.get(c.key).unwrap_or(0.0), b.get(c.key).unwrap_or(1.0));
            assert!((x - y).abs() <= 1e-12 * x.abs(), "{}: {x} vs {y}", c.key);
        }
        for (k, al, g) in [(0.05, 0.03, 0.0), (-0.2, -0.1, 0.02), (0.0, 0.2, -0.05)] {
            let s = SlipInput { kappa: k, alpha: al, gamma: g, ..SlipInput::new(40e3, 20.0) };
            let (fa, fb) = (steady_state(&a, &s), steady_state(&b, &s));
            for (x, y) in [(fa.fx, fb.fx), (fa.fy, fb.fy), (fa.mz, fb.mz), (fa.my, fb.my), (fa.mx, fb.mx)] {
                assert!((x - y).abs() <= 1e-9 * x.abs().max(1e-6), "{fa:?} vs {fb:?}");
            }
            assert!((a.effective_rolling_radius(40e3) - b.effective_rolling_radius(40e3)).abs() < 1e-12);
        }
        // Inch / lbf / psi spellings are known too.
        let t = SMALL.replace("length = \"meter\"", "length = 'inch'").replace("FORCE='newton'", "FORCE='lbf'");
        let (p, _) = read(&t, "in.tir").unwrap_or_else(|e| panic!("{e}"));
        assert!((p.unloaded_radius - 0.3 * 0.0254).abs() < 1e-15);
        assert!((p.fnomin - 4000.0 * 4.448_221_615_260_5).abs() < 1e-9);
    }

    #[test]
    fn a_missing_required_key_is_an_error_naming_it() {
        let text = shared_text(TRUCK);
        for (key, _) in crate::tyre::mf::REQUIRED {
            let cut: String = text
                .lines()
                .filter(|l| l.split('=').next().map(|k| k.trim()) != Some(*key))
                .map(|l| format!("{l}\n"))
                .collect();
            let e = err(&cut);
            assert!(e.contains(&format!("required key {key} is missing")), "{key}: {e}");
        }
    }

    #[test]
    fn errors_name_the_file_and_line() {
        let text = shared_text(TRUCK);
        let l = line_of(&text, "PDX1 ");
        let broken = text.replace("0.77751 ", "0.7x    ");
        let e = read(&broken, "truck.tir").map(|_| ()).expect_err("broken number");
        assert_eq!(e.to_string(), format!("truck.tir:{l}: PDX1 = 0.7x: not a number"));
        let l = line_of(&text, "LENGTH");
        let e = err(&text.replace("'meter'", "'furlong'"));
        assert!(e.starts_with(&format!("t.tir:{l}: LENGTH = 'furlong': unknown length unit")), "{e}");
        let e = err(&text.replace("'pascal'", "'atm'"));
        assert!(e.contains("unknown pressure unit"), "{e}");
        let l = line_of(&text, "PROPERTY_FILE_FORMAT");
        let e = err(&text.replace("'PAC2002'", "'MF_05'"));
        assert!(e.starts_with(&format!("t.tir:{l}: PROPERTY_FILE_FORMAT = 'MF_05': unsupported version")), "{e}");
        let with_fit = |n: &str| text.replace("USE_MODE ", &format!("FITTYP = {n}\nUSE_MODE "));
        let lf = line_of(&with_fit("61"), "FITTYP");
        let e = err(&with_fit("61"));
        assert!(e.starts_with(&format!("t.tir:{lf}: FITTYP = 61: MF 6.1/6.2 is not implemented")), "{e}");
        assert!(err(&with_fit("7")).contains("FITTYP = 7: unsupported Magic Formula version"));
        // FITTYP 5 or 52 with another format name reads as MF 5.2.
        for n in ["5", "52"] {
            let t = with_fit(n).replace("'PAC2002'", "'MF_05'");
            let (_, r) = read(&t, "t.tir").unwrap_or_else(|e| panic!("{e}"));
            assert_eq!((r.fittyp, r.version.as_str()), (Some(n.parse().unwrap_or(0)), "MF 5.2 / PAC2002"));
        }
        assert!(err("[MODEL]\nLONGVL = 1\n").contains("required key PROPERTY_FILE_FORMAT is missing"));
        assert!(err("[MODEL\n").contains("t.tir:1: [MODEL: a section header"));
        assert!(err("[MODEL]\njust words\n").contains("t.tir:2: \"just words\": expected KEY = value"));
        assert!(err("[MODEL]\nTYRESIDE = 'UP'\n").contains("t.tir:2: TYRESIDE = 'UP'"));
        assert!(err("[MODEL]\nX = 'open\n").contains("t.tir:2: X = 'open: unterminated"));
        assert!(err("[SHAPE]\n{a b}\n1 2\n1 zz\n").contains("t.tir:4: table row \"1 zz\": zz is not a number"));
        // A value that would divide: named with its line.
        let l = line_of(&text, "PKY2 ");
        let e = err(&text.replace("3.3343 ", "0      "));
        assert!(e.starts_with(&format!("t.tir:{l}: PKY2 = 0: must not be 0")), "{e}");
        let e = err(&text.replace("35000  ", "-35000 "));
        assert!(e.contains("FNOMIN = -35000: must be > 0"), "{e}");
    }

    #[test]
    fn unknown_and_duplicate_keys_are_reported_not_fatal() {
        let text = shared_text(TRUCK).replace("QSY1 ", "FOO_BAR = 1.5\nQSY1 ");
        let (_, r) = read(&text, "t.tir").unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(r.unknown.len(), 1);
        assert_eq!((r.unknown[0].key.as_str(), r.unknown[0].value.as_str()), ("FOO_BAR", "1.5"));
        assert_eq!(r.unknown[0].section, "ROLLING_COEFFICIENTS");
        let text = shared_text(TRUCK).replace("QSY1 ", "QSY1 = 0.5\nQSY1 ");
        let (p, r) = read(&text, "t.tir").unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(p.qsy1, 0.008);
        assert!(r.warnings.iter().any(|w| w.contains("QSY1 given again")), "{:?}", r.warnings);
    }
}
