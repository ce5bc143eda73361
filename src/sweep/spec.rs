//! The SPEC of a sweep (a JSON file, docs/sweep.md "The SPEC"): what to run,
//! the parameter sets, the outputs and the statistics; its checks (every
//! error names the place in the JSON as a path, e.g.
//! `$.grid["body.mass"][2]`) and the expansion into cases.
//!
//! Cases: each entry of `cases` (one empty case without them) × every
//! combination of the `grid` lists (the first list varies slowest) × every
//! seed of `seeds` (fastest), numbered from 0 in that order. The `parameters`
//! are set in every run. Object keys keep the order they have in the file
//! (the table's columns follow it).

use std::path::{Path, PathBuf};

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};

use super::stats::Statistic;

/// Most runs a SPEC may expand to.
pub const MAX_RUNS: usize = 1_000_000;

/// A JSON value that keeps the order of object keys (and duplicates, which
/// the checks refuse).
#[derive(Debug, Clone, PartialEq)]
pub enum Json {
    Null,
    Bool(bool),
    Int(i64),
    Num(f64),
    Str(String),
    Arr(Vec<Json>),
    Obj(Vec<(String, Json)>),
}

impl<'de> Deserialize<'de> for Json {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Json, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Json;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a JSON value")
            }
            fn visit_bool<E>(self, v: bool) -> Result<Json, E> {
                Ok(Json::Bool(v))
            }
            fn visit_i64<E>(self, v: i64) -> Result<Json, E> {
                Ok(Json::Int(v))
            }
            fn visit_u64<E>(self, v: u64) -> Result<Json, E> {
                Ok(i64::try_from(v).map(Json::Int).unwrap_or(Json::Num(v as f64)))
            }
            fn visit_f64<E>(self, v: f64) -> Result<Json, E> {
                Ok(Json::Num(v))
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Json, E> {
                Ok(Json::Str(v.to_owned()))
            }
            fn visit_string<E>(self, v: String) -> Result<Json, E> {
                Ok(Json::Str(v))
            }
            fn visit_unit<E>(self) -> Result<Json, E> {
                Ok(Json::Null)
            }
            fn visit_none<E>(self) -> Result<Json, E> {
                Ok(Json::Null)
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut a: A) -> Result<Json, A::Error> {
                let mut v = Vec::new();
                while let Some(x) = a.next_element()? {
                    v.push(x);
                }
                Ok(Json::Arr(v))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut a: A) -> Result<Json, A::Error> {
                let mut v = Vec::new();
                while let Some((k, x)) = a.next_entry::<String, Json>()? {
                    v.push((k, x));
                }
                Ok(Json::Obj(v))
            }
        }
        d.deserialize_any(V)
    }
}

impl Json {
    fn kind(&self) -> &'static str {
        match self {
            Json::Null => "null",
            Json::Bool(_) => "a boolean",
            Json::Int(_) | Json::Num(_) => "a number",
            Json::Str(_) => "a string",
            Json::Arr(_) => "an array",
            Json::Obj(_) => "an object",
        }
    }
    fn as_f64(&self) -> Option<f64> {
        match self {
            Json::Int(i) => Some(*i as f64),
            Json::Num(x) => Some(*x),
            _ => None,
        }
    }
}

/// A parameter value of a run.
#[derive(Debug, Clone, PartialEq)]
pub enum Param {
    /// A JSON integer (written without a fraction or exponent).
    Int(i64),
    Num(f64),
    Bool(bool),
    /// Text: an Enumeration item, a String variable, a study's class letter.
    Text(String),
}

impl Param {
    /// The number, for a numeric parameter.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Param::Int(i) => Some(*i as f64),
            Param::Num(x) => Some(*x),
            _ => None,
        }
    }
}

impl std::fmt::Display for Param {
    /// As in the result table: integers as integers, other numbers in
    /// Rust's shortest round-trip form (`{:?}`), booleans `true`/`false`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Param::Int(i) => write!(f, "{i}"),
            Param::Num(x) => write!(f, "{x:?}"),
            Param::Bool(b) => write!(f, "{b}"),
            Param::Text(s) => f.write_str(s),
        }
    }
}

/// The study of a study SPEC (`"study": …`).
///
/// Adding a study takes a variant here, its name in [`Study::name`], its parameter
/// names and outputs in [`Study::parameters`] and [`Study::outputs`], their units, and
/// one arm in `super::run::run_study`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Study {
    /// `wheelroad pavement-load` for one class and seed a run (docs/road-commands.md).
    PavementLoad,
    /// `wheelroad obstacle` for one obstacle a run (docs/obstacle.md).
    Obstacle,
    /// `wheelroad braking` for one stop a run (docs/braking.md).
    Braking,
}

/// The braking study's figures of a run (one value a run: the keys of
/// `study::braking::Summary` as `wheelroad braking --json` writes them, a test checks it;
/// `wheel_locked` and `stopped` as 0/1). Its time-history outputs are
/// `study::braking::COLUMNS` after `t_s`.
pub const BRAKING_FIGURES: [&str; 17] = [
    "stopping_distance_m",
    "stopping_time_s",
    "mean_decel_ms2",
    "grip_mean",
    "grip_max",
    "kappa_min",
    "wheel_locked",
    "re_min_m",
    "re_max_m",
    "re_std_m",
    "fz_static_N",
    "fz_min_N",
    "fz_max_N",
    "fz_std_N",
    "lift_off_share",
    "brake_torque_Nm",
    "stopped",
];

impl Study {
    pub const ALL: [Study; 3] = [Study::PavementLoad, Study::Obstacle, Study::Braking];

    pub fn name(self) -> &'static str {
        match self {
            Study::PavementLoad => "pavement-load",
            Study::Obstacle => "obstacle",
            Study::Braking => "braking",
        }
    }

    pub fn parse(s: &str) -> Option<Study> {
        Study::ALL.into_iter().find(|st| st.name() == s)
    }

    /// The parameters a run of the study takes (the command's flags).
    pub fn parameters(self) -> &'static [&'static str] {
        match self {
            Study::PavementLoad => {
                &["class", "speed", "seed", "bilateral", "contactLength", "dx", "samples", "solverStep", "integrator"]
            }
            Study::Obstacle => &["obstacle", "height", "length", "speed", "gear", "mass", "torque"],
            Study::Braking => &[
                "speed",
                "surface",
                "unevenness",
                "pathConst",
                "class",
                "seed",
                "muScale",
                "friction",
                "brakeTorque",
                "brakeRise",
                "abs",
                "tir",
            ],
        }
    }

    /// The unit of a parameter ("" for a name, a count, a seed or a switch), as the
    /// command's flags take it.
    pub fn parameter_unit(self, name: &str) -> &'static str {
        match (self, name) {
            (_, "speed") => "km/h",
            (Study::PavementLoad, "contactLength" | "dx") | (Study::Obstacle, "height" | "length") => "m",
            (Study::PavementLoad, "solverStep") => "s",
            (Study::Obstacle, "mass") => "kg",
            (Study::Obstacle, "torque") | (Study::Braking, "brakeTorque") => "N·m",
            (Study::Braking, "pathConst") => "m",
            (Study::Braking, "brakeRise") => "s",
            (Study::Braking, "unevenness" | "muScale") => "1",
            _ => "",
        }
    }

    /// The unit of an output: the tyre loads in N; the obstacle's and the braking study's
    /// outputs by their names' suffixes (`_s`, `_m`, `_kmh`, `_ms` m/s, `_ms2` m/s², `_rads`
    /// rad/s, `_N`, `_Nm`, `_rad`; the rest, e.g. `in_contact`, `grip`, `kappa`, is 1).
    pub fn output_unit(self, name: &str) -> &'static str {
        match self {
            Study::PavementLoad => "N",
            Study::Obstacle | Study::Braking => match name.rsplit_once('_').map_or("", |(_, u)| u) {
                "s" => "s",
                "m" => "m",
                "kmh" => "km/h",
                "ms" => "m/s",
                "ms2" => "m/s²",
                "rads" => "rad/s",
                "N" => "N",
                "Nm" => "N·m",
                "rad" => "rad",
                _ => "1",
            },
        }
    }

    /// The signals a run records.
    pub fn outputs(self) -> Vec<String> {
        match self {
            Study::PavementLoad => crate::vehicle::tatra815::TYRES.iter().map(|t| format!("{t}.Fz")).collect(),
            Study::Obstacle => crate::study::obstacle::COLUMNS[1..].iter().map(|c| c.to_string()).collect(),
            Study::Braking => {
                crate::study::braking::COLUMNS[1..].iter().chain(&BRAKING_FIGURES).map(|c| c.to_string()).collect()
            }
        }
    }
}

/// What a sweep runs.
#[derive(Debug, Clone, PartialEq)]
pub enum Target {
    /// An FMI 2.0 Co-Simulation FMU (path resolved against the SPEC's folder).
    Fmu(PathBuf),
    Study(Study),
}

/// A parameter column of the table: its name and where the SPEC gives it.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    pub name: String,
    /// The JSON path of its first mention (for errors).
    pub path: String,
}

/// The seeds of a SPEC: `name` = first, first + 1, …, first + count − 1.
#[derive(Debug, Clone, PartialEq)]
pub struct Seeds {
    pub name: String,
    pub first: i64,
    pub count: usize,
}

/// A checked SPEC.
#[derive(Debug, Clone, PartialEq)]
pub struct Spec {
    pub target: Target,
    pub start: Option<f64>,
    pub stop: Option<f64>,
    /// The communication step [s].
    pub step: Option<f64>,
    /// Statistics over the samples at t >= from [s] (default: all samples).
    pub from: Option<f64>,
    /// Set in every run, with their JSON paths.
    pub parameters: Vec<(String, Param, String)>,
    pub cases: Vec<Vec<(String, Param)>>,
    pub grid: Vec<(String, Vec<Param>)>,
    pub seeds: Option<Seeds>,
    pub outputs: Vec<String>,
    pub statistics: Vec<Statistic>,
    /// The parameter columns: case keys (first-seen order), grid keys, the seed.
    pub columns: Vec<Column>,
    /// The SPEC's folder: a relative path in it (`fmu`, the braking study's `tir`) is
    /// resolved against it.
    pub base: PathBuf,
}

/// One run: its number and a value per parameter column (None: not set in
/// this case).
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    pub index: usize,
    pub values: Vec<Option<Param>>,
}

fn quote(k: &str) -> String {
    format!("[{}]", serde_json::Value::String(k.to_owned()))
}

fn param(v: &Json, path: &str) -> Result<Param, String> {
    match v {
        Json::Int(i) => Ok(Param::Int(*i)),
        Json::Num(x) => Ok(Param::Num(*x)),
        Json::Bool(b) => Ok(Param::Bool(*b)),
        Json::Str(s) => Ok(Param::Text(s.clone())),
        other => {
            Err(format!("{path}: a parameter value must be a number, a string or a boolean, not {}", other.kind()))
        }
    }
}

fn object<'a>(v: &'a Json, path: &str) -> Result<&'a [(String, Json)], String> {
    match v {
        Json::Obj(o) => {
            for (i, (k, _)) in o.iter().enumerate() {
                if o[..i].iter().any(|(k2, _)| k2 == k) {
                    return Err(format!("{path}{}: the key appears twice", quote(k)));
                }
                if k.is_empty() {
                    return Err(format!("{path}: an empty key"));
                }
            }
            Ok(o)
        }
        other => Err(format!("{path}: expected an object, found {}", other.kind())),
    }
}

fn array<'a>(v: &'a Json, path: &str) -> Result<&'a [Json], String> {
    match v {
        Json::Arr(a) => Ok(a),
        other => Err(format!("{path}: expected an array, found {}", other.kind())),
    }
}

fn number(v: &Json, path: &str, unit: &str) -> Result<f64, String> {
    let x = v.as_f64().ok_or_else(|| format!("{path}: expected a number [{unit}], found {}", v.kind()))?;
    if !x.is_finite() {
        return Err(format!("{path}: {x} {unit} is not a finite number"));
    }
    Ok(x)
}

/// The top-level keys.
pub const KEYS: [&str; 12] =
    ["fmu", "study", "start", "stop", "step", "from", "parameters", "grid", "cases", "seeds", "outputs", "statistics"];

impl Spec {
    /// Reads and checks a SPEC file; a relative `fmu` is resolved against the file's folder.
    pub fn read(path: &Path) -> Result<Spec, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let base = path.parent().unwrap_or(Path::new("."));
        Spec::parse(&text, base).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Parses and checks a SPEC text; `base`: the folder a relative `fmu` is in.
    pub fn parse(text: &str, base: &Path) -> Result<Spec, String> {
        let doc: Json = serde_json::from_str(text).map_err(|e| format!("not valid JSON: {e}"))?;
        let top = object(&doc, "$")?;
        let get = |k: &str| top.iter().find(|(n, _)| n == k).map(|(_, v)| v);
        for (k, _) in top {
            if !KEYS.contains(&k.as_str()) {
                return Err(format!("$.{k}: unknown key (the keys are {})", KEYS.join(", ")));
            }
        }
        let target = match (get("fmu"), get("study")) {
            (Some(_), Some(_)) => return Err("$: give either \"fmu\" or \"study\", not both".into()),
            (None, None) => {
                let names: Vec<&str> = Study::ALL.iter().map(|s| s.name()).collect();
                return Err(format!("$: give \"fmu\" (an .fmu file) or \"study\" ({})", names.join(", ")));
            }
            (Some(Json::Str(f)), None) => {
                if f.is_empty() {
                    return Err("$.fmu: an empty path".into());
                }
                Target::Fmu(base.join(f))
            }
            (Some(v), None) => return Err(format!("$.fmu: expected a path (a string), found {}", v.kind())),
            (None, Some(Json::Str(s))) => Target::Study(Study::parse(s).ok_or_else(|| {
                let names: Vec<&str> = Study::ALL.iter().map(|s| s.name()).collect();
                format!("$.study: unknown study {s:?}: give one of {}", names.join(", "))
            })?),
            (None, Some(v)) => return Err(format!("$.study: expected a study name (a string), found {}", v.kind())),
        };
        let time = |k: &str| get(k).map(|v| number(v, &format!("$.{k}"), "s")).transpose();
        let (start, stop, step, from) = (time("start")?, time("stop")?, time("step")?, time("from")?);
        if let Target::Study(s) = target {
            for k in ["start", "stop", "step"] {
                if get(k).is_some() {
                    return Err(format!(
                        "$.{k}: does not apply to the study {}: its time and step follow from its own parameters",
                        s.name()
                    ));
                }
            }
        }
        if let (Some(a), Some(b)) = (start, stop) {
            if b < a {
                return Err(format!("$.stop: {b} s is before $.start = {a} s"));
            }
        }
        if let Some(h) = step {
            if h <= 0.0 {
                return Err(format!("$.step: {h} s must be positive"));
            }
        }

        let mut columns: Vec<Column> = Vec::new();
        let mut parameters = Vec::new();
        if let Some(p) = get("parameters") {
            for (k, v) in object(p, "$.parameters")? {
                let path = format!("$.parameters{}", quote(k));
                parameters.push((k.clone(), param(v, &path)?, path));
            }
        }
        let fixed = |name: &str| parameters.iter().find(|(n, _, _)| n == name).map(|(_, _, p)| p.clone());
        let mut cases = Vec::new();
        if let Some(c) = get("cases") {
            let list = array(c, "$.cases")?;
            if list.is_empty() {
                return Err("$.cases: an empty list (leave the key out for one case)".into());
            }
            for (i, case) in list.iter().enumerate() {
                let cp = format!("$.cases[{i}]");
                let mut vals = Vec::new();
                for (k, v) in object(case, &cp)? {
                    let path = format!("{cp}{}", quote(k));
                    if let Some(p) = fixed(k) {
                        return Err(format!("{path}: also given in {p}"));
                    }
                    vals.push((k.clone(), param(v, &path)?));
                    if !columns.iter().any(|c| c.name == *k) {
                        columns.push(Column { name: k.clone(), path });
                    }
                }
                cases.push(vals);
            }
        } else {
            cases.push(Vec::new());
        }
        let mut grid = Vec::new();
        if let Some(g) = get("grid") {
            let obj = object(g, "$.grid")?;
            if obj.is_empty() {
                return Err("$.grid: an empty grid (leave the key out, or give each parameter a list)".into());
            }
            for (k, v) in obj {
                let path = format!("$.grid{}", quote(k));
                if let Some(p) = fixed(k).or_else(|| columns.iter().find(|c| c.name == *k).map(|c| c.path.clone())) {
                    return Err(format!("{path}: also given in {p}"));
                }
                let list = array(v, &path)?;
                if list.is_empty() {
                    return Err(format!("{path}: an empty list of values (the grid would have no case)"));
                }
                let vals = list
                    .iter()
                    .enumerate()
                    .map(|(i, x)| param(x, &format!("{path}[{i}]")))
                    .collect::<Result<Vec<_>, _>>()?;
                grid.push((k.clone(), vals));
                columns.push(Column { name: k.clone(), path });
            }
        }
        let seeds = match get("seeds") {
            None => None,
            Some(s) => {
                let obj = object(s, "$.seeds")?;
                let field = |k: &str| obj.iter().find(|(n, _)| n == k).map(|(_, v)| v);
                for (k, _) in obj {
                    if !["name", "first", "count"].contains(&k.as_str()) {
                        return Err(format!("$.seeds.{k}: unknown key (the keys are name, first, count)"));
                    }
                }
                let name = match field("name") {
                    Some(Json::Str(n)) if !n.is_empty() => n.clone(),
                    Some(v) => return Err(format!("$.seeds.name: expected a parameter name, found {}", v.kind())),
                    None => return Err("$.seeds: give \"name\" (the seed parameter), \"first\" and \"count\"".into()),
                };
                let int = |k: &str| match field(k) {
                    Some(Json::Int(i)) => Ok(*i),
                    Some(v) => Err(format!("$.seeds.{k}: expected an integer, found {}", v.kind())),
                    None => Err(format!("$.seeds.{k}: missing")),
                };
                let first = int("first")?;
                let count = int("count")?;
                if count < 1 {
                    return Err(format!("$.seeds.count: {count} must be at least 1"));
                }
                let path = "$.seeds.name".to_string();
                if let Some(p) =
                    fixed(&name).or_else(|| columns.iter().find(|c| c.name == name).map(|c| c.path.clone()))
                {
                    return Err(format!("{path}: {name:?} is also given in {p}"));
                }
                columns.push(Column { name: name.clone(), path });
                Some(Seeds { name, first, count: count.min(MAX_RUNS as i64 + 1) as usize })
            }
        };
        let mut outputs = Vec::new();
        match get("outputs") {
            None => return Err("$.outputs: missing (the variables to record and reduce to statistics)".into()),
            Some(o) => {
                let list = array(o, "$.outputs")?;
                if list.is_empty() {
                    return Err("$.outputs: an empty list".into());
                }
                for (i, v) in list.iter().enumerate() {
                    match v {
                        Json::Str(s) if !s.is_empty() => {
                            if outputs.contains(s) {
                                return Err(format!("$.outputs[{i}]: {s:?} appears twice"));
                            }
                            outputs.push(s.clone())
                        }
                        other => {
                            return Err(format!("$.outputs[{i}]: expected a variable name, found {}", other.kind()))
                        }
                    }
                }
            }
        }
        let statistics = match get("statistics") {
            None => ["min", "max", "mean", "rms", "std", "dlc", "final"]
                .iter()
                .map(|s| Statistic::parse(s))
                .collect::<Result<Vec<_>, _>>()?,
            Some(s) => {
                let list = array(s, "$.statistics")?;
                if list.is_empty() {
                    return Err("$.statistics: an empty list".into());
                }
                let mut out: Vec<Statistic> = Vec::new();
                for (i, v) in list.iter().enumerate() {
                    let Json::Str(n) = v else {
                        return Err(format!("$.statistics[{i}]: expected a statistic's name, found {}", v.kind()));
                    };
                    let st = Statistic::parse(n).map_err(|e| format!("$.statistics[{i}]: {e}"))?;
                    if out.iter().any(|o| o.name() == st.name()) {
                        return Err(format!("$.statistics[{i}]: {n:?} appears twice"));
                    }
                    out.push(st);
                }
                out
            }
        };
        let base = base.to_path_buf();
        let spec = Spec {
            target,
            start,
            stop,
            step,
            from,
            parameters,
            cases,
            grid,
            seeds,
            outputs,
            statistics,
            columns,
            base,
        };
        let n = spec.run_count();
        if n > MAX_RUNS {
            return Err(format!("$: the SPEC expands to {n} runs, more than {MAX_RUNS}"));
        }
        if let Target::Study(s) = spec.target {
            spec.check_names(s.parameters(), &s.outputs(), &format!("the study {}", s.name()))?;
        }
        Ok(spec)
    }

    /// The number of runs (saturating).
    pub fn run_count(&self) -> usize {
        let g = self.grid.iter().fold(1usize, |a, (_, v)| a.saturating_mul(v.len()));
        self.cases.len().saturating_mul(g).saturating_mul(self.seeds.as_ref().map_or(1, |s| s.count))
    }

    /// Every parameter name with the path of its first mention.
    pub fn parameter_names(&self) -> Vec<(&str, &str)> {
        let mut v: Vec<(&str, &str)> = self.parameters.iter().map(|(n, _, p)| (n.as_str(), p.as_str())).collect();
        v.extend(self.columns.iter().map(|c| (c.name.as_str(), c.path.as_str())));
        v
    }

    /// Checks parameter and output names against what the target has
    /// (`what`: "the FMU Tatra815"); the error names the SPEC path and the
    /// closest name.
    pub fn check_names(&self, params: &[&str], outputs: &[String], what: &str) -> Result<(), String> {
        let hint = |n: &str, all: &mut dyn Iterator<Item = &str>| {
            all.map(|c| (strsim::jaro_winkler(n, c), c))
                .filter(|(s, _)| *s > 0.8)
                .max_by(|a, b| a.0.total_cmp(&b.0))
                .map(|(_, c)| format!(" (did you mean {c:?}?)"))
                .unwrap_or_default()
        };
        for (n, path) in self.parameter_names() {
            if !params.contains(&n) {
                return Err(format!("{path}: {what} has no parameter {n:?}{}", hint(n, &mut params.iter().copied())));
            }
        }
        for (i, o) in self.outputs.iter().enumerate() {
            if !outputs.contains(o) {
                return Err(format!(
                    "$.outputs[{i}]: {what} has no variable {o:?}{}",
                    hint(o, &mut outputs.iter().map(String::as_str))
                ));
            }
        }
        Ok(())
    }

    /// The statistic columns' names: `<output>.<statistic>` for each output, each statistic.
    pub fn stat_columns(&self) -> Vec<String> {
        self.outputs.iter().flat_map(|o| self.statistics.iter().map(move |s| format!("{o}.{}", s.name()))).collect()
    }

    /// The runs, in table order.
    pub fn cases(&self) -> Vec<Case> {
        let col = |n: &str| self.columns.iter().position(|c| c.name == n).unwrap_or(usize::MAX);
        let mut out = Vec::with_capacity(self.run_count());
        let grid_n: usize = self.grid.iter().map(|(_, v)| v.len()).product();
        let seeds = self.seeds.as_ref().map_or(1, |s| s.count);
        for case in &self.cases {
            for g in 0..grid_n {
                for s in 0..seeds {
                    let mut values = vec![None; self.columns.len()];
                    for (k, v) in case {
                        values[col(k)] = Some(v.clone());
                    }
                    // mixed radix, the last grid list fastest
                    let mut rest = g;
                    for (k, list) in self.grid.iter().rev() {
                        values[col(k)] = Some(list[rest % list.len()].clone());
                        rest /= list.len();
                    }
                    if let Some(sd) = &self.seeds {
                        values[col(&sd.name)] = Some(Param::Int(sd.first + s as i64));
                    }
                    out.push(Case { index: out.len(), values });
                }
            }
        }
        out
    }

    /// The parameters of one run by name: the fixed ones, then the case's.
    pub fn assignments<'a>(&'a self, case: &'a Case) -> Vec<(&'a str, &'a Param)> {
        let mut v: Vec<(&str, &Param)> = self.parameters.iter().map(|(n, p, _)| (n.as_str(), p)).collect();
        for (c, val) in self.columns.iter().zip(&case.values) {
            if let Some(p) = val {
                v.push((c.name.as_str(), p));
            }
        }
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Result<Spec, String> {
        Spec::parse(s, Path::new("/x"))
    }

    #[test]
    fn expansion_order_and_columns() {
        let s = parse(
            r#"{"fmu": "a.fmu", "stop": 1, "cases": [{"c": "x"}, {"c": "y", "d": 2}],
                "grid": {"b": [1, 2], "a": [0.5, 1.5, 2.5]}, "seeds": {"name": "s", "first": 7, "count": 2},
                "outputs": ["o"], "statistics": ["max", "p95"]}"#,
        )
        .unwrap();
        assert_eq!(s.target, Target::Fmu(PathBuf::from("/x/a.fmu")));
        let names: Vec<&str> = s.columns.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names, ["c", "d", "b", "a", "s"]);
        let cases = s.cases();
        assert_eq!(cases.len(), 2 * 2 * 3 * 2);
        let row = |i: usize| {
            cases[i]
                .values
                .iter()
                .map(|v| v.as_ref().map_or(String::new(), |p| p.to_string()))
                .collect::<Vec<_>>()
                .join(",")
        };
        assert_eq!(row(0), "x,,1,0.5,7");
        assert_eq!(row(1), "x,,1,0.5,8");
        assert_eq!(row(2), "x,,1,1.5,7");
        assert_eq!(row(6), "x,,2,0.5,7");
        assert_eq!(row(12), "y,2,1,0.5,7");
        assert_eq!(s.stat_columns(), ["o.max", "o.p95"]);
    }

    #[test]
    fn errors_name_the_place() {
        let cases = [
            (r#"{"fmu": "a.fmu", "outputs": ["o"], "grid": {}}"#, "$.grid: an empty grid"),
            (r#"{"fmu": "a.fmu", "outputs": ["o"], "grid": {"m": []}}"#, "$.grid[\"m\"]: an empty list"),
            (r#"{"fmu": "a.fmu", "outputs": ["o"], "grid": {"m": [1, [2]]}}"#, "$.grid[\"m\"][1]: a parameter value"),
            (r#"{"fmu": "a.fmu", "outputs": ["o"], "statistics": ["median"]}"#, "$.statistics[0]: \"median\""),
            (r#"{"fmu": "a.fmu", "outputs": ["o"], "step": 0}"#, "$.step: 0 s must be positive"),
            (r#"{"fmu": "a.fmu", "outputs": [], "step": 1}"#, "$.outputs: an empty list"),
            (r#"{"fmu": "a.fmu", "outputs": ["o"], "speed": 1}"#, "$.speed: unknown key"),
            (r#"{"study": "pavement-load", "outputs": ["frontLeft.Fz"], "stop": 1}"#, "$.stop: does not apply"),
            (
                r#"{"study": "pavement-load", "outputs": ["frontLeft.Fz"], "grid": {"sped": [1]}}"#,
                "did you mean \"speed\"",
            ),
            (r#"{"study": "obstacle", "outputs": ["F_R"]}"#, "$.outputs[0]: the study obstacle has no variable"),
            (
                r#"{"fmu": "a.fmu", "outputs": ["o"], "parameters": {"m": 1}, "grid": {"m": [1]}}"#,
                "$.grid[\"m\"]: also given in $.parameters[\"m\"]",
            ),
            (r#"{"fmu": "a.fmu", "outputs": ["o"], "seeds": {"name": "s", "first": 1, "count": 0}}"#, "$.seeds.count"),
            (r#"{"fmu": "a.fmu", "outputs": ["o"], "#, "not valid JSON"),
            (r#"{"fmu": "a.fmu", "fmu": "b.fmu", "outputs": ["o"]}"#, "$[\"fmu\"]: the key appears twice"),
        ];
        for (text, want) in cases {
            let e = parse(text).unwrap_err();
            assert!(e.contains(want), "{text}: {e}");
        }
    }

    /// Every study output and parameter has its unit: the obstacle history's by the column
    /// name's suffix (t_s, x_m, v_kmh, F_R_N, M_S_Nm, contact_angle_rad; in_contact 0/1).
    #[test]
    fn study_units() {
        let units: Vec<&str> = Study::Obstacle.outputs().iter().map(|o| Study::Obstacle.output_unit(o)).collect();
        assert_eq!(units, ["m", "km/h", "m", "m", "m", "m", "N", "N", "N", "N", "N·m", "N·m", "N·m", "rad", "1"]);
        assert!(Study::PavementLoad.outputs().iter().all(|o| Study::PavementLoad.output_unit(o) == "N"));
        let p = |s: Study| s.parameters().iter().map(|n| s.parameter_unit(n)).collect::<Vec<_>>();
        assert_eq!(p(Study::PavementLoad), ["", "km/h", "", "", "m", "m", "", "s", ""]);
        assert_eq!(p(Study::Obstacle), ["", "m", "m", "km/h", "", "kg", "N·m"]);
        assert_eq!(p(Study::Braking), ["km/h", "", "1", "m", "", "", "1", "", "N·m", "s", "", ""]);
        let b: Vec<&str> = Study::Braking.outputs().iter().map(|o| Study::Braking.output_unit(o)).collect();
        assert_eq!(b[..11], ["m", "m/s", "rad/s", "1", "N", "N", "m", "1", "m", "N·m", "1"]);
        assert_eq!(b[11..14], ["m", "s", "m/s²"]);
        assert_eq!(b[14..], ["1", "1", "1", "1", "m", "m", "m", "N", "N", "N", "N", "1", "N·m", "1"]);
    }
}
