//! Measured profiles from files: CSV and OpenCRG ASCII (docs/roads.md, "Measured profiles").
//!
//! # CSV
//! Columns `x, z` or `x, z_left, z_right` [m], separated by commas,
//! semicolons, tabs or spaces. Blank lines and lines starting with `#` are
//! skipped (a `#` later in a line starts a comment). One header line is
//! allowed as the first non-comment line (recognised by a non-numeric first
//! field). Every row must have the header's (or the first row's) column
//! count, 2 or 3; x must increase strictly. Errors carry the 1-based line.
//!
//! # OpenCRG (subset)
//! The ASCII layout of ASAM OpenCRG 1.x: blocks `$CT` (free comment text,
//! kept), `$ROAD_CRG` (`KEY = value` records; used:
//! `REFERENCE_LINE_START_U`, `REFERENCE_LINE_END_U`,
//! `REFERENCE_LINE_INCREMENT`, `LONG_SECTION_V_RIGHT`, `LONG_SECTION_V_LEFT`,
//! `LONG_SECTION_V_INCREMENT`; other keys are checked for the `KEY = number`
//! form and otherwise ignored: the reference line's x, y, heading, slope and
//! banking are not applied, u is the road's x), `$KD_Definition` (`#:LRFI`
//! or `#:LDFI`, `U:` virtual channels, `D:` data channels), optional
//! `$ROAD_CRG_OPTS`/`$ROAD_CRG_MODS` blocks (skipped), `$!`/`*` comment lines
//! and `!` in-line comments, then the `$$$$…` separator and the data records.
//! Data: fixed fields of 10 (LRFI) or 20 (LDFI) characters, 8 or 4 per
//! 80-character record, a row wrapping over several records when there are
//! more channels; a field starting with `*` is missing (NaN). Channels
//! named `reference line u` give u explicitly; `reference line phi`,
//! `… slope`, `… banking` are read and ignored; every other `D:` channel is
//! a long section, at the v given in its name (`… at v = 0.5`) or else at
//! `LONG_SECTION_V_RIGHT + i·LONG_SECTION_V_INCREMENT`. Not supported (an
//! error): the binary formats KRBI/KDBI, `$ROAD_CRG_FILE` includes.

use super::{Profile, Result, RoadError, Track};
use std::path::Path;

/// A measured profile on possibly non-uniform, strictly increasing x.
#[derive(Debug, Clone, PartialEq)]
pub struct Measured {
    /// Positions [m], strictly increasing.
    pub x: Vec<f64>,
    /// Left (or only) track [m].
    pub left: Vec<f64>,
    /// Right track [m], if the file has one.
    pub right: Option<Vec<f64>>,
}

impl Measured {
    /// The heights of `track` (the left one for both on a one-track profile).
    fn track(&self, track: Track) -> &[f64] {
        match (track, &self.right) {
            (Track::Right, Some(r)) => r,
            _ => &self.left,
        }
    }

    /// Height at x, linear between points, end values held beyond the ends.
    pub fn height(&self, track: Track, x: f64) -> f64 {
        let z = self.track(track);
        let n = self.x.len();
        if x <= self.x[0] {
            return z[0];
        }
        if x >= self.x[n - 1] {
            return z[n - 1];
        }
        let i = locate(&self.x, x);
        let f = (x - self.x[i - 1]) / (self.x[i] - self.x[i - 1]);
        z[i - 1] + f * (z[i] - z[i - 1])
    }

    /// Slope ∂z/∂x at x of the linear interpolation of [`Measured::height`]
    /// (right-continuous at the points), 0 beyond the ends.
    pub fn slope(&self, track: Track, x: f64) -> f64 {
        let z = self.track(track);
        let n = self.x.len();
        if n < 2 || x < self.x[0] || x >= self.x[n - 1] {
            return 0.0;
        }
        let i = locate(&self.x, x);
        (z[i] - z[i - 1]) / (self.x[i] - self.x[i - 1])
    }

    /// [`Measured::height`] and [`Measured::slope`] from one lookup of the points.
    #[inline]
    pub fn height_slope(&self, track: Track, x: f64) -> (f64, f64) {
        let z = self.track(track);
        let n = self.x.len();
        if n < 2 || x < self.x[0] || x >= self.x[n - 1] {
            return (self.height(track, x), 0.0);
        }
        let i = locate(&self.x, x);
        let (dz, dx) = (z[i] - z[i - 1], self.x[i] - self.x[i - 1]);
        // at x_0 the height is z_0 and the slope the first cell's, as the two functions give
        let height = if x == self.x[0] { z[0] } else { z[i - 1] + (x - self.x[i - 1]) / dx * dz };
        (height, dz / dx)
    }

    /// Resample linearly onto `x_k = x_first + k·dx`, k = 0 … ⌊(x_last − x_first)/dx⌋.
    pub fn resample(&self, dx: f64) -> Result<Profile> {
        if !(dx > 0.0 && dx.is_finite()) {
            return Err(RoadError::Invalid(format!("dx = {dx} must be positive")));
        }
        let x0 = self.x[0];
        let span = self.x[self.x.len() - 1] - x0;
        let n = (span / dx * (1.0 + 1e-12)).floor() as usize + 1;
        let at = |t: Track| (0..n).map(|k| self.height(t, x0 + k as f64 * dx)).collect::<Vec<f64>>();
        let right = self.right.as_ref().map(|_| at(Track::Right));
        Profile::from_samples(x0, dx, at(Track::Left), right)
    }
}

/// The number of points x_k ≤ `v` of the strictly increasing, non-empty `x`: the same as
/// `x.partition_point(|p| *p <= v)`, but found from the guess of a uniform spacing,
/// `(v − x_0)/(x_last − x_0)·(n − 1)`, by galloping from it and then bisecting the bracket.
/// On the evenly spaced profiles that profilometers and `road generate` write the guess is
/// the answer or next to it (a lookup costs O(1) instead of the log₂ n steps of bisection,
/// each a likely cache miss on kilometres of road); on any other spacing it costs at most
/// about twice the bisection. A vehicle on a file road looks up every tyre at every RK4 stage.
#[inline]
fn locate(x: &[f64], v: f64) -> usize {
    let n = x.len();
    let (first, last) = (x[0], x[n - 1]);
    let guess = if v > first && v < last { ((v - first) / (last - first) * (n - 1) as f64) as usize } else { 0 };
    let guess = if v >= last { n } else { guess.min(n - 1) };
    let (lo, hi) = if guess < n && x[guess] <= v {
        // the answer is above the guess: probe guess + 1, + 2, + 4, …
        let (mut lo, mut step) = (guess + 1, 1);
        loop {
            let probe = lo + step - 1;
            if probe >= n {
                break (lo, n);
            }
            if x[probe] > v {
                break (lo, probe);
            }
            lo = probe + 1;
            step *= 2;
        }
    } else {
        // the answer is at or below the guess: probe guess − 1, − 2, − 4, …
        let (mut hi, mut step) = (guess, 1);
        loop {
            if hi == 0 {
                break (0, 0);
            }
            let probe = hi - step.min(hi);
            if x[probe] <= v {
                break (probe + 1, hi);
            }
            hi = probe;
            step *= 2;
        }
    };
    lo + x[lo..hi].partition_point(|p| *p <= v)
}

/// A measured profile seen through a tyre contact-length filter: the moving average over a
/// length L centred on x of the profile of [`Measured::height`] (linear between the points,
/// the end values held beyond the ends), as `road.iso.contactLength` filters a generated road
/// and as the IRI averages a profile over 250 mm (docs/roads.md, "Band limits and
/// contact-length filter"). Exact, with no resampling:
///
/// ```text
/// z̄(x)    = (1/L) ∫ z(s) ds over [x − L/2, x + L/2]  = z_ref + (G(x + L/2) − G(x − L/2)) / L
/// ∂z̄/∂x   = (z(x + L/2) − z(x − L/2)) / L
/// G(x)    = ∫ (z(s) − z_ref) ds over [x_0, x]:  G_k = G_{k−1} + (x_k − x_{k−1})·(z_{k−1} + z_k − 2 z_ref)/2,
///           G(x) = G_{k−1} + (x − x_{k−1})·(z_{k−1} + z(x) − 2 z_ref)/2 for x_{k−1} ≤ x < x_k
/// ```
///
/// z is continuous, so z̄ is C¹: its slope has no jump at the points, where the point-contact
/// profile's slope jumps (and with it a damped tyre's force). z_ref, the track's mean height,
/// keeps G small, so that a profile of absolute elevations loses no digits to the difference.
#[derive(Debug, Clone, PartialEq)]
pub struct Averaged {
    measured: Measured,
    /// L [m] (> 0).
    length: f64,
    /// z_ref and G_k of the left (or only) track.
    left: (f64, Vec<f64>),
    /// The same of the right track, if the profile has one.
    right: Option<(f64, Vec<f64>)>,
}

impl Measured {
    /// The profile through a contact-length filter of length `length` [m] (> 0, finite).
    pub fn averaged(self, length: f64) -> Result<Averaged> {
        if !(length > 0.0 && length.is_finite()) {
            return Err(RoadError::Invalid(format!("contact length {length} m must be positive")));
        }
        let integral = |z: &[f64]| {
            let z_ref = z.iter().sum::<f64>() / z.len() as f64;
            let mut g = Vec::with_capacity(z.len());
            let mut sum = 0.0;
            g.push(0.0);
            for k in 1..z.len() {
                sum += (self.x[k] - self.x[k - 1]) * ((z[k - 1] - z_ref) + (z[k] - z_ref)) / 2.0;
                g.push(sum);
            }
            (z_ref, g)
        };
        let left = integral(&self.left);
        let right = self.right.as_deref().map(integral);
        Ok(Averaged { measured: self, length, left, right })
    }
}

impl Averaged {
    /// z_ref and G_k of `track` (those of the left one on a one-track profile, as
    /// [`Measured`] takes its heights).
    fn integral(&self, track: Track) -> &(f64, Vec<f64>) {
        match (track, &self.right) {
            (Track::Right, Some(r)) => r,
            _ => &self.left,
        }
    }

    /// z(x) and G(x) of `track` (the notation of [`Averaged`]), from one lookup of the points.
    #[inline]
    fn height_integral(&self, track: Track, x: f64) -> (f64, f64) {
        let m = &self.measured;
        let (z, (z_ref, g)) = (m.track(track), self.integral(track));
        let n = m.x.len();
        if x <= m.x[0] {
            return (z[0], (x - m.x[0]) * (z[0] - z_ref));
        }
        if x >= m.x[n - 1] {
            return (z[n - 1], g[n - 1] + (x - m.x[n - 1]) * (z[n - 1] - z_ref));
        }
        let i = locate(&m.x, x);
        let (x0, z0) = (m.x[i - 1], z[i - 1]);
        let zx = z0 + (x - x0) / (m.x[i] - x0) * (z[i] - z0);
        (zx, g[i - 1] + (x - x0) * ((z0 - z_ref) + (zx - z_ref)) / 2.0)
    }

    /// The averaged height z̄ and its slope ∂z̄/∂x of `track` at `x` [m].
    #[inline]
    pub fn height_slope(&self, track: Track, x: f64) -> (f64, f64) {
        let h = self.length / 2.0;
        let (za, ga) = self.height_integral(track, x - h);
        let (zb, gb) = self.height_integral(track, x + h);
        (self.integral(track).0 + (gb - ga) / self.length, (zb - za) / self.length)
    }
}

fn perr(file: &str, line: usize, msg: impl Into<String>) -> RoadError {
    RoadError::Parse { file: file.to_string(), line, msg: msg.into() }
}

fn read(path: &Path) -> Result<(String, String)> {
    let text = std::fs::read(path).map_err(|e| RoadError::Io { path: path.display().to_string(), error: e })?;
    // OpenCRG is ISO-8859-1: map bytes to chars so any file reads.
    let text = match String::from_utf8(text) {
        Ok(s) => s,
        Err(e) => e.into_bytes().iter().map(|&b| b as char).collect(),
    };
    Ok((text, format!("{}: ", path.display())))
}

/// Read a CSV profile file (see the module documentation).
pub fn read_csv(path: impl AsRef<Path>) -> Result<Measured> {
    let (text, name) = read(path.as_ref())?;
    parse_csv_named(&text, &name)
}

/// Parse CSV text (see the module documentation).
pub fn parse_csv(text: &str) -> Result<Measured> {
    parse_csv_named(text, "")
}

fn parse_csv_named(text: &str, file: &str) -> Result<Measured> {
    let mut cols: Option<usize> = None;
    let mut seen_row = false;
    let (mut x, mut l, mut r) = (Vec::new(), Vec::new(), Vec::new());
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let body = raw.split('#').next().unwrap_or("").trim();
        if body.is_empty() {
            continue;
        }
        let fields: Vec<&str> =
            body.split(|c: char| c == ',' || c == ';' || c.is_whitespace()).filter(|f| !f.is_empty()).collect();
        if !seen_row && fields[0].parse::<f64>().is_err() {
            seen_row = true;
            if !(2..=3).contains(&fields.len()) {
                return Err(perr(file, line, format!("header names {} columns; expected 2 or 3", fields.len())));
            }
            cols = Some(fields.len());
            continue;
        }
        seen_row = true;
        let want = *cols.get_or_insert(fields.len());
        if !(2..=3).contains(&want) {
            return Err(perr(file, line, format!("{want} columns; expected x,z or x,z_left,z_right")));
        }
        if fields.len() != want {
            return Err(perr(file, line, format!("expected {want} columns, found {}", fields.len())));
        }
        let mut v = [0.0; 3];
        for (c, f) in fields.iter().enumerate() {
            v[c] = f
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| perr(file, line, format!("column {}: '{f}' is not a number", c + 1)))?;
        }
        if let Some(&prev) = x.last() {
            if !(v[0] > prev) {
                return Err(perr(file, line, format!("x = {} does not increase (previous x = {prev})", v[0])));
            }
        }
        x.push(v[0]);
        l.push(v[1]);
        if want == 3 {
            r.push(v[2]);
        }
    }
    if x.is_empty() {
        return Err(perr(file, text.lines().count().max(1), "no data rows"));
    }
    Ok(Measured { x, left: l, right: (cols == Some(3)).then_some(r) })
}

/// A parsed OpenCRG file: long sections on the u grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Crg {
    /// The `$CT` comment text.
    pub comment: String,
    /// Longitudinal positions u [m] (strictly increasing).
    pub u: Vec<f64>,
    /// Lateral position v [m] of each long section (left positive).
    pub v: Vec<f64>,
    /// Heights: `z[section][row]`, NaN where missing.
    pub z: Vec<Vec<f64>>,
    /// True when u is the uniform grid of the `$ROAD_CRG` block.
    pub uniform: bool,
}

/// Read an OpenCRG ASCII file (see the module documentation).
pub fn read_crg(path: impl AsRef<Path>) -> Result<Crg> {
    let (text, name) = read(path.as_ref())?;
    parse_crg_named(&text, &name)
}

/// Parse OpenCRG ASCII text (see the module documentation).
pub fn parse_crg(text: &str) -> Result<Crg> {
    parse_crg_named(text, "")
}

#[derive(PartialEq, Clone, Copy)]
enum Block {
    None,
    Ct,
    Road,
    Kd,
    Skip,
}

enum Chan {
    U,
    Ignored,
    Section(Option<f64>),
}

fn parse_crg_named(text: &str, file: &str) -> Result<Crg> {
    let lines: Vec<&str> = text.lines().collect();
    let mut block = Block::None;
    let mut comment = String::new();
    let mut keys: Vec<(String, f64)> = Vec::new();
    let mut format: Option<usize> = None; // field width
    let mut chans: Vec<Chan> = Vec::new();
    let mut data_start = None;
    for (i, raw) in lines.iter().enumerate() {
        let line = i + 1;
        if raw.starts_with("$$$$") {
            data_start = Some(i + 1);
            break;
        }
        if block == Block::Ct && !raw.starts_with('$') {
            comment.push_str(raw);
            comment.push('\n');
            continue;
        }
        if raw.starts_with('*') || raw.starts_with("$!") {
            continue;
        }
        let body = raw.split('!').next().unwrap_or("").trim();
        if body.is_empty() {
            continue;
        }
        if let Some(name) = body.strip_prefix('$') {
            let name = name.trim().to_ascii_uppercase();
            block = match name.as_str() {
                "" => Block::None,
                "CT" => Block::Ct,
                "ROAD_CRG" => Block::Road,
                "KD_DEFINITION" => Block::Kd,
                "ROAD_CRG_OPTS" | "ROAD_CRG_MODS" => Block::Skip,
                "ROAD_CRG_FILE" => return Err(perr(file, line, "$ROAD_CRG_FILE includes are not supported")),
                other => return Err(perr(file, line, format!("unknown block ${other}"))),
            };
            continue;
        }
        match block {
            Block::Road | Block::Skip => {
                let Some((k, v)) = body.split_once('=') else {
                    return Err(perr(file, line, format!("expected KEY = value, found '{body}'")));
                };
                let k = k.trim().to_ascii_uppercase();
                if k.is_empty() {
                    return Err(perr(file, line, format!("record without a key: '{body}'")));
                }
                if block == Block::Road {
                    let v: f64 = v
                        .trim()
                        .parse()
                        .map_err(|_| perr(file, line, format!("{k}: '{}' is not a number", v.trim())))?;
                    keys.push((k, v));
                }
            }
            Block::Kd => {
                if let Some(f) = body.strip_prefix("#:") {
                    format = Some(match f.trim().to_ascii_uppercase().as_str() {
                        "LRFI" => 10,
                        "LDFI" => 20,
                        other => {
                            return Err(perr(file, line, format!("data format {other} not supported (LRFI, LDFI)")))
                        }
                    });
                } else if let Some(d) = body.strip_prefix("D:") {
                    let name = d.split(',').next().unwrap_or("").trim().to_ascii_lowercase();
                    if name.is_empty() {
                        return Err(perr(file, line, "D: channel without a name"));
                    }
                    chans.push(if name == "reference line u" {
                        Chan::U
                    } else if name.starts_with("reference line") {
                        Chan::Ignored
                    } else {
                        let v = name.split_once("v =").or_else(|| name.split_once("v=")).map(|(_, v)| {
                            v.trim().parse::<f64>().map_err(|_| perr(file, line, format!("cannot read v in '{name}'")))
                        });
                        Chan::Section(v.transpose()?)
                    });
                } else if body.len() > 1 && body.as_bytes()[1] == b':' && body.as_bytes()[0].is_ascii_uppercase() {
                    // U:, V: … virtual channels: not in the data
                } else {
                    return Err(perr(file, line, format!("unexpected record in $KD_Definition: '{body}'")));
                }
            }
            Block::Ct => unreachable!("handled above"),
            Block::None => return Err(perr(file, line, format!("record outside any block: '{body}'"))),
        }
    }
    let eof = lines.len().max(1);
    let data_start = data_start.ok_or_else(|| perr(file, eof, "no $$$$ separator before the data"))?;
    let width = format.ok_or_else(|| perr(file, data_start, "no #: data format in $KD_Definition"))?;
    let nsec = chans.iter().filter(|c| matches!(c, Chan::Section(_))).count();
    if nsec == 0 {
        return Err(perr(file, data_start, "no long-section D: channel"));
    }
    let key = |k: &str| keys.iter().rev().find(|(n, _)| n == k).map(|(_, v)| *v);
    // data rows
    let nch = chans.len();
    let per = 80 / width;
    let mut values: Vec<f64> = Vec::new();
    let mut rows: Vec<(usize, Vec<f64>)> = Vec::new();
    for (i, raw) in lines.iter().enumerate().skip(data_start) {
        let line = i + 1;
        if raw.trim().is_empty() {
            continue;
        }
        let chars: Vec<char> = raw.chars().collect();
        let need = (nch - values.len()).min(per);
        let mut got = 0;
        for f in 0..per {
            let a = f * width;
            if a >= chars.len() {
                break;
            }
            let field: String = chars[a..(a + width).min(chars.len())].iter().collect();
            let t = field.trim();
            if t.is_empty() {
                break;
            }
            if got == need {
                return Err(perr(file, line, format!("more than {nch} values in a data row")));
            }
            let v = if t.starts_with('*') {
                f64::NAN
            } else {
                t.parse::<f64>().map_err(|_| {
                    perr(file, line, format!("field {} ('{t}') is not a number ({width}-character fields)", f + 1))
                })?
            };
            values.push(v);
            got += 1;
        }
        if got < need {
            return Err(perr(file, line, format!("expected {need} values in this record, found {got}")));
        }
        if values.len() == nch {
            rows.push((line, std::mem::take(&mut values)));
        }
    }
    if !values.is_empty() {
        return Err(perr(file, eof, "the last data row is incomplete"));
    }
    if rows.is_empty() {
        return Err(perr(file, eof, "no data rows"));
    }
    // u
    let ucol = chans.iter().position(|c| matches!(c, Chan::U));
    let (u, uniform) = if let Some(c) = ucol {
        let mut u: Vec<f64> = Vec::with_capacity(rows.len());
        for (line, r) in &rows {
            if let Some(&p) = u.last() {
                if !(r[c] > p) {
                    return Err(perr(file, *line, format!("u = {} does not increase (previous u = {p})", r[c])));
                }
            }
            u.push(r[c]);
        }
        (u, false)
    } else {
        let s = key("REFERENCE_LINE_START_U").unwrap_or(0.0);
        let inc = key("REFERENCE_LINE_INCREMENT")
            .ok_or_else(|| perr(file, data_start, "REFERENCE_LINE_INCREMENT missing in $ROAD_CRG"))?;
        if !(inc > 0.0) {
            return Err(perr(file, data_start, format!("REFERENCE_LINE_INCREMENT = {inc} must be positive")));
        }
        if let Some(e) = key("REFERENCE_LINE_END_U") {
            let want = ((e - s) / inc).round() as usize + 1;
            if want != rows.len() {
                return Err(perr(
                    file,
                    rows[rows.len() - 1].0,
                    format!("{} data rows, but u = {s} … {e} step {inc} needs {want}", rows.len()),
                ));
            }
        }
        ((0..rows.len()).map(|k| s + k as f64 * inc).collect(), true)
    };
    // v of each section
    let vr = key("LONG_SECTION_V_RIGHT");
    let vi = key("LONG_SECTION_V_INCREMENT");
    let mut v = Vec::with_capacity(nsec);
    let mut z = Vec::with_capacity(nsec);
    let mut isec = 0;
    for (c, ch) in chans.iter().enumerate() {
        if let Chan::Section(sv) = ch {
            let vv = match (sv, vr, vi) {
                (Some(x), _, _) => *x,
                (None, Some(r), Some(inc)) => r + isec as f64 * inc,
                (None, Some(r), None) if nsec == 1 => r,
                _ if nsec == 1 => 0.0,
                _ => {
                    return Err(perr(
                        file,
                        data_start,
                        "long sections without v: LONG_SECTION_V_RIGHT/INCREMENT missing",
                    ))
                }
            };
            v.push(vv);
            z.push(rows.iter().map(|(_, r)| r[c]).collect());
            isec += 1;
        }
    }
    for w in v.windows(2) {
        if !(w[1] > w[0]) {
            return Err(perr(file, data_start, format!("long sections' v do not increase ({} then {})", w[0], w[1])));
        }
    }
    Ok(Crg { comment, u, v, z, uniform })
}

impl Crg {
    /// Heights along u at lateral position `v`: linear between the two
    /// neighbouring long sections (held beyond the outer ones); a missing
    /// (NaN) value takes the nearest valid section's value at the same u.
    pub fn track(&self, v: f64) -> Result<Vec<f64>> {
        let ns = self.v.len();
        let j = self.v.partition_point(|s| *s <= v); // v[j-1] ≤ v < v[j]
        (0..self.u.len())
            .map(|k| {
                let at = |s: usize| -> Option<f64> {
                    let val = self.z[s][k];
                    if val.is_finite() {
                        return Some(val);
                    }
                    // nearest valid section in v
                    (0..ns)
                        .filter(|&t| self.z[t][k].is_finite())
                        .min_by(|&a, &b| (self.v[a] - self.v[s]).abs().total_cmp(&(self.v[b] - self.v[s]).abs()))
                        .map(|t| self.z[t][k])
                };
                let val = if j == 0 {
                    at(0)
                } else if j == ns {
                    at(ns - 1)
                } else {
                    let f = (v - self.v[j - 1]) / (self.v[j] - self.v[j - 1]);
                    match (at(j - 1), at(j)) {
                        (Some(a), Some(b)) => Some(a + f * (b - a)),
                        _ => None,
                    }
                };
                val.ok_or_else(|| RoadError::Invalid(format!("no valid height at u = {}", self.u[k])))
            })
            .collect()
    }

    /// The tracks at `v_left` (and `v_right`) as a measured profile.
    pub fn measured(&self, v_left: f64, v_right: Option<f64>) -> Result<Measured> {
        Ok(Measured {
            x: self.u.clone(),
            left: self.track(v_left)?,
            right: v_right.map(|v| self.track(v)).transpose()?,
        })
    }

    /// The tracks as a uniform [`Profile`] (u grid of a file without an
    /// explicit u channel; otherwise an error: use [`Crg::measured`] and
    /// [`Measured::resample`]).
    pub fn profile(&self, v_left: f64, v_right: Option<f64>) -> Result<Profile> {
        if !self.uniform || self.u.len() < 2 {
            return Err(RoadError::Invalid("CRG u grid is not uniform; resample it".into()));
        }
        let m = self.measured(v_left, v_right)?;
        Profile::from_samples(self.u[0], self.u[1] - self.u[0], m.left, m.right)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    fn write(dir: &tempfile::TempDir, name: &str, text: &str) -> std::path::PathBuf {
        let p = dir.path().join(name);
        std::fs::File::create(&p).unwrap().write_all(text.as_bytes()).unwrap();
        p
    }

    fn err_text(r: Result<impl std::fmt::Debug>) -> String {
        r.expect_err("should fail").to_string()
    }

    #[test]
    fn csv_good_files() {
        let d = tempfile::tempdir().unwrap();
        let p =
            write(&d, "a.csv", "# measured\nx,z_left,z_right\n0.0, 0.01, 0.02\n0.5,0.03,-0.01 # note\n\n1.0;0.0;0.0\n");
        let m = read_csv(&p).unwrap();
        assert_eq!(m.x, vec![0.0, 0.5, 1.0]);
        assert_eq!(m.left, vec![0.01, 0.03, 0.0]);
        assert_eq!(m.right, Some(vec![0.02, -0.01, 0.0]));
        assert!((m.height(Track::Left, 0.25) - 0.02).abs() < 1e-15);
        let p = write(&d, "b.csv", "0 0\n0.1 0.001\n0.3 0.003\n");
        let m = read_csv(&p).unwrap();
        assert!(m.right.is_none());
        let pr = m.resample(0.1).unwrap();
        assert_eq!(pr.len(), 4);
        assert!((pr.left[2] - 0.002).abs() < 1e-15);
    }

    #[test]
    fn csv_bad_files_name_the_line() {
        let d = tempfile::tempdir().unwrap();
        let e = err_text(read_csv(write(&d, "m.csv", "x,zl,zr\n0,0,0\n1,0\n")));
        assert!(e.contains("line 3") && e.contains("expected 3 columns"), "{e}");
        let e = err_text(read_csv(write(&d, "t.csv", "0,0\n# c\n1,abc\n")));
        assert!(e.contains("line 3") && e.contains("'abc' is not a number"), "{e}");
        let e = err_text(read_csv(write(&d, "n.csv", "0,0\n1,0\n0.5,0\n")));
        assert!(e.contains("line 3") && e.contains("does not increase"), "{e}");
        let e = err_text(read_csv(write(&d, "h.csv", "0,0\nx,z\n")));
        assert!(e.contains("line 2"), "{e}");
        assert!(e.contains("n.csv") || e.contains("h.csv"));
        let e = err_text(read_csv(write(&d, "one.csv", "x\n0\n")));
        assert!(e.contains("line 1"), "{e}");
        let e = err_text(read_csv(d.path().join("missing.csv")));
        assert!(e.contains("cannot read"), "{e}");
    }

    const CRG: &str = "\
$CT                                 ! comment text block
test road, 3 sections
$!**********************************************************
$ROAD_CRG                           ! crg road parameters
REFERENCE_LINE_START_U   = 0.0
REFERENCE_LINE_END_U     = 0.4
REFERENCE_LINE_INCREMENT = 0.1
REFERENCE_LINE_START_X   = 5.0      ! ignored
LONG_SECTION_V_RIGHT     =-1.0
LONG_SECTION_V_LEFT      = 1.0
LONG_SECTION_V_INCREMENT = 1.0
$!**********************************************************
$KD_Definition
#:LRFI
U:reference line u,m,0,0.1
D:long section 1,m
D:long section 2,m
D:long section 3,m
$
* a comment line
$$$$$$$$10$$$$$$$$20$$$$$$$$30$$$$$$$$40$$$$$$$$50$$$$$$$$60$$$$$$$$70$$$$$$$$80
 0.0100000 0.0000000 0.0200000
 0.0100000 0.0100000-0.0100000
 *missing* 0.0200000 0.0000000
 0.0300000 0.0300000 0.0300000
 0.0000000 0.0000000 0.0000000
";

    #[test]
    fn crg_good_file() {
        let d = tempfile::tempdir().unwrap();
        let c = read_crg(write(&d, "a.crg", CRG)).unwrap();
        assert_eq!(c.v, vec![-1.0, 0.0, 1.0]);
        assert_eq!(c.u.len(), 5);
        assert!((c.u[4] - 0.4).abs() < 1e-15);
        assert!(c.comment.contains("test road"));
        assert_eq!(c.z[2][1], -0.01);
        assert!(c.z[0][2].is_nan());
        // left track (v = +0.5): between sections 2 and 3
        let p = c.profile(0.5, Some(-1.0)).unwrap();
        assert!((p.left[0] - 0.01).abs() < 1e-15);
        assert!((p.left[1] - 0.0).abs() < 1e-15);
        let r = p.right.as_ref().unwrap();
        assert!((r[1] - 0.01).abs() < 1e-15);
        assert!((r[2] - 0.02).abs() < 1e-15, "missing value takes the nearest section's");
        assert!((p.dx - 0.1).abs() < 1e-15);
    }

    #[test]
    fn crg_explicit_u_and_ldfi() {
        let text = "$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 1.0\n$\n$KD_Definition\n#:LDFI\nD:reference line u,m\nD:long section at v = 0.0,m\n$\n$$$$\n               0.000            0.100000\n               2.000            0.300000\n";
        let c = parse_crg(text).unwrap();
        assert_eq!(c.u, vec![0.0, 2.0]);
        assert!(!c.uniform);
        let m = c.measured(0.0, None).unwrap();
        assert!((m.height(Track::Left, 1.0) - 0.2).abs() < 1e-15);
        assert!(c.profile(0.0, None).is_err());
        let bad = text.replace("               2.000", "              -2.000");
        let e = err_text(parse_crg(&bad));
        assert!(e.contains("line 11") && e.contains("does not increase"), "{e}");
    }

    #[test]
    fn crg_bad_files_name_the_line() {
        let d = tempfile::tempdir().unwrap();
        let e = err_text(read_crg(write(
            &d,
            "k.crg",
            &CRG.replace("REFERENCE_LINE_INCREMENT = 0.1", "REFERENCE_LINE_INCREMENT 0.1"),
        )));
        assert!(e.contains("line 7") && e.contains("KEY = value"), "{e}");
        let e = err_text(parse_crg(&CRG.replace("= 0.1\n", "= abc\n")));
        assert!(e.contains("line 7") && e.contains("not a number"), "{e}");
        let e = err_text(parse_crg(&CRG.replace("$KD_Definition", "$KD_DEFINITON")));
        assert!(e.contains("line 13") && e.contains("unknown block"), "{e}");
        let e = err_text(parse_crg(&CRG.replace("#:LRFI", "#:KRBI")));
        assert!(e.contains("line 14") && e.contains("KRBI"), "{e}");
        let e = err_text(parse_crg(&CRG.replace(" 0.0300000 0.0300000 0.0300000", " 0.0300000 0.03x0000 0.0300000")));
        assert!(e.contains("line 25") && e.contains("not a number"), "{e}");
        let e = err_text(parse_crg(&CRG.replace(" 0.0300000 0.0300000 0.0300000", " 0.0300000 0.0300000")));
        assert!(e.contains("line 25") && e.contains("expected 3 values"), "{e}");
        let e = err_text(parse_crg(&CRG.replace("= 0.4\n", "= 0.5\n")));
        assert!(e.contains("line 26") && e.contains("needs 6"), "{e}");
        let e = err_text(parse_crg(&CRG.replace("D:long section 2,m", "Q long section 2")));
        assert!(e.contains("line 17") && e.contains("unexpected record"), "{e}");
    }

    /// The moving average by quadrature, computed locally: the trapezoid rule with the
    /// window's ends and every point inside it as nodes (exact for the piecewise-linear z),
    /// against `Averaged`'s difference of running integrals from the first point.
    fn quadrature(m: &Measured, track: Track, x: f64, l: f64) -> f64 {
        let (a, b) = (x - l / 2.0, x + l / 2.0);
        let mut nodes: Vec<f64> = m.x.iter().copied().filter(|&p| p > a && p < b).collect();
        nodes.push(a);
        nodes.push(b);
        nodes.sort_by(f64::total_cmp);
        let mut sum = 0.0;
        for w in nodes.windows(2) {
            let (za, zb) = (m.height(track, w[0]), m.height(track, w[1]));
            sum += (w[1] - w[0]) * (za + zb) / 2.0;
        }
        sum / l
    }

    fn rough(n: usize, offset: f64) -> Measured {
        // non-uniform x, two tracks, a pseudo-random profile
        let mut x = vec![0.0];
        for k in 1..n {
            x.push(x[k - 1] + 0.01 + 0.005 * ((k * 7919) % 13) as f64 / 13.0);
        }
        let z = |k: usize, p: usize| offset + 0.01 * (((k * p) % 17) as f64 / 17.0 - 0.5);
        let left = (0..n).map(|k| z(k, 31)).collect();
        let right = Some((0..n).map(|k| z(k, 37)).collect());
        Measured { x, left, right }
    }

    #[test]
    fn averaged_is_the_moving_average() {
        let m = rough(400, 0.0);
        let (first, last) = (m.x[0], m.x[m.x.len() - 1]);
        let a = m.clone().averaged(0.23).unwrap();
        let mut worst: f64 = 0.0;
        // inside, across the ends and beyond them (the end values held)
        for k in 0..2000 {
            let x = first - 0.5 + (last - first + 1.0) * k as f64 / 1999.0;
            for t in [Track::Left, Track::Right] {
                let want = quadrature(&m, t, x, 0.23);
                worst = worst.max((a.height_slope(t, x).0 - want).abs());
            }
        }
        assert!(worst < 1e-15, "largest difference {worst:e} m");
        // a one-track profile gives the left track for both
        let one = Measured { right: None, ..m.clone() }.averaged(0.23).unwrap();
        assert_eq!(one.height_slope(Track::Right, 1.0), one.height_slope(Track::Left, 1.0));
        assert_eq!(one.height_slope(Track::Left, 1.0), a.height_slope(Track::Left, 1.0));
        for l in [0.0, -0.1, f64::NAN, f64::INFINITY] {
            assert!(m.clone().averaged(l).is_err(), "{l}");
        }
    }

    /// A straight line stays itself inside (the average of a linear function is its middle
    /// value), and a profile of absolute elevations loses no digits.
    #[test]
    fn averaged_keeps_lines_and_elevations() {
        let x: Vec<f64> = (0..=1000).map(|k| k as f64 * 0.01).collect();
        let line = Measured { left: x.iter().map(|x| 0.3 + 0.02 * x).collect(), right: None, x: x.clone() };
        let a = line.averaged(0.25).unwrap();
        for k in 0..=100 {
            let x = 0.125 + (10.0 - 0.25) * k as f64 / 100.0;
            let (z, s) = a.height_slope(Track::Left, x);
            assert!((z - (0.3 + 0.02 * x)).abs() < 1e-15 && (s - 0.02).abs() < 1e-13, "{x}: {z} {s}");
        }
        let (low, high) = (rough(3000, 0.0).averaged(0.2).unwrap(), rough(3000, 350.0).averaged(0.2).unwrap());
        for k in 0..500 {
            let x = 0.3 + k as f64 * 0.07;
            let (a, b) = (low.height_slope(Track::Left, x), high.height_slope(Track::Left, x));
            assert!((b.0 - 350.0 - a.0).abs() < 1e-12, "{x}: {:e}", b.0 - 350.0 - a.0);
            assert!((b.1 - a.1).abs() < 1e-9, "{x}: slopes {} {}", a.1, b.1);
        }
    }

    /// The slope is the derivative of the height, and both are continuous where the
    /// point-contact profile's slope jumps.
    #[test]
    fn averaged_is_c1() {
        let m = rough(200, 0.0);
        let a = m.clone().averaged(0.3).unwrap();
        let h = 1e-6;
        for k in 0..300 {
            let x = 0.2 + k as f64 * 0.005;
            let (z, s) = a.height_slope(Track::Left, x);
            let fd = (a.height_slope(Track::Left, x + h).0 - a.height_slope(Track::Left, x - h).0) / (2.0 * h);
            assert!((fd - s).abs() < 1e-6, "{x}: slope {s}, difference quotient {fd}");
            assert!(z.is_finite());
        }
        // at x = x_k + L/2 the window's end crosses the point x_k: no jump in either
        let e = 1e-9;
        for k in 5..50 {
            let x = m.x[k] + 0.15;
            let (lo, hi) = (a.height_slope(Track::Left, x - e), a.height_slope(Track::Left, x + e));
            let raw = (m.slope(Track::Left, m.x[k] - e) - m.slope(Track::Left, m.x[k] + e)).abs();
            assert!((hi.0 - lo.0).abs() < 1e-9 && (hi.1 - lo.1).abs() < 1e-6, "{x}: {lo:?} {hi:?}");
            assert!(raw > 1e-3 || k % 17 == 0, "the raw slope jumps at x_{k} ({raw})");
        }
    }

    /// `locate` is `partition_point` on every spacing, for every kind of value.
    #[test]
    fn locate_is_partition_point() {
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut grids: Vec<Vec<f64>> = vec![vec![0.5], vec![0.0, 1.0]];
        for n in [3usize, 10, 1000, 100_000] {
            grids.push((0..n).map(|k| k as f64 * 0.01).collect()); // uniform
            grids.push((0..n).map(|k| (k as f64 * 0.01 * 1e6).round() / 1e6 + 5.0).collect()); // decimal text
            let mut jitter = vec![0.0];
            let mut clustered = vec![-3.0];
            for k in 1..n {
                jitter.push(jitter[k - 1] + 0.01 * (0.5 + next()));
                clustered.push(clustered[k - 1] + if k % 100 < 3 { 10.0 } else { 1e-3 * next() + 1e-9 });
            }
            grids.push(jitter);
            grids.push(clustered);
            grids.push((0..n).map(|k| (k as f64 / n as f64 * 20.0).exp()).collect());
            // geometric
        }
        for x in &grids {
            let (first, last) = (x[0], x[x.len() - 1]);
            let mut values: Vec<f64> = x.iter().step_by((x.len() / 500).max(1)).copied().collect(); // exact hits
            values.extend([first - 1.0, last + 1.0, f64::NEG_INFINITY, f64::INFINITY, f64::NAN, first, last]);
            for _ in 0..2000 {
                values.push(first - 0.1 + (last - first + 0.2) * next());
            }
            for v in values {
                assert_eq!(locate(x, v), x.partition_point(|p| *p <= v), "v = {v} on {} points", x.len());
            }
        }
    }

    /// One lookup gives what the two functions give, to the bit, at the points too.
    #[test]
    fn height_slope_is_height_and_slope() {
        let m = rough(300, 0.0);
        let mut xs: Vec<f64> = m.x.clone();
        xs.extend((0..3000).map(|k| -0.5 + k as f64 * 0.002));
        xs.extend([f64::NEG_INFINITY, f64::INFINITY]);
        for t in [Track::Left, Track::Right] {
            for &x in &xs {
                let (z, s) = m.height_slope(t, x);
                assert_eq!((z.to_bits(), s.to_bits()), (m.height(t, x).to_bits(), m.slope(t, x).to_bits()), "{x}");
            }
        }
    }
}
