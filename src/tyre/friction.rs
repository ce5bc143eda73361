//! Friction laws: the grip coefficient μ(V) a road offers over the vehicle
//! speed V [km/h], and how a law sets the Magic Formula's peak.
//!
//! The grip source ("The influence of roughness, evenness and road geometry
//! on wheel-road interaction") judges grip with two speed laws: the
//! Lamm–Herring parabola for a wet road and a medium tread, and the
//! Stribeck model (in full, simplified, and with its speed constant taken
//! from the road texture). It proposes the *inverted* Stribeck model: μ0
//! (and V_s) are not constants of the road but fitted to the grip a
//! simulation or a measurement engages, and compared with Lamm–Herring
//! ([`fit_inverted_stribeck`]).
//!
//! A law says what **peak** grip the road offers at a speed, so it scales
//! the Magic Formula's peak D = μ·F_z (Pacejka, *Tire and Vehicle
//! Dynamics*, § 4.3): the friction scaling factor becomes
//!
//! ```text
//! λ_μ(V) = μ_s · μ_law(V) / μ_file,   μ_file = PDX1·LMUX  (PDY1·LMUY for F_y)
//! ```
//!
//! so at nominal load (where the file's peak friction is exactly μ_file)
//! the tyre's peak friction becomes μ_s·μ_law(V); the file's load
//! dependence (PDX2, PDY2) and curve shapes (B, C, E) stay. With the
//! `constant` law λ_μ = μ_s: the tyre file as measured, times the surface
//! factor. See [`lambda_mu`] and `docs/friction.md`.
//!
//! Every law here is a pure function of V; none knows a vehicle or a tyre.

use std::fmt;
use std::str::FromStr;

use thiserror::Error;

/// Upper end [km/h] of the speed range on which a law is checked
/// ([`FrictionLaw::validate`]): the range of the Lamm–Herring measurements
/// and of the grip source's comparison (its Fig. 27, 0–150 km/h).
pub const V_CHECK_MAX_KMH: f64 = 150.0;

/// Lamm–Herring is held constant above this speed [km/h] (its parabola has
/// its minimum at 149.5 km/h and rises again beyond, which is not a
/// property of wet grip but the end of the fitted range).
pub const LAMM_HERRING_V_MAX_KMH: f64 = 150.0;

/// The largest grip coefficient a law may give on 0–150 km/h, and the
/// largest μ0: no tyre on a road reaches 3 (dry asphalt ≈ 1.0–1.2, racing
/// slicks ≈ 1.8); a larger value is a unit slip (a percentage, say).
pub const MU_MAX: f64 = 3.0;

/// The largest mean profile depth [mm] the texture form accepts: road
/// macrotexture is 0.1–3 mm (ISO 13473-1 places texture wavelengths up to
/// 50 mm in macrotexture, with depths of a few mm); 10 mm is megatexture or
/// damage, outside the form's range.
pub const MPD_MAX_MM: f64 = 10.0;

/// The defaults of the Stribeck constants, the grip source's values: with
/// μ0 = 0.7 and V_s = 80 km/h the simplified law reproduces Lamm–Herring at
/// 100 km/h (0.2006 against 0.189).
pub const DEFAULT_MU0: f64 = 0.7;
/// Default Stribeck speed V_s [km/h] (see [`DEFAULT_MU0`]).
pub const DEFAULT_VS_KMH: f64 = 80.0;
/// Default Stribeck exponent a (1: the exponential decay of the PIARC model).
pub const DEFAULT_A: f64 = 1.0;
/// Default Stribeck linear coefficient γ [h/km] (0: no viscous rise).
pub const DEFAULT_GAMMA: f64 = 0.0;

/// A grip law μ(V) over the vehicle speed V [km/h].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FrictionLaw {
    /// The tyre file as it is: [`FrictionLaw::mu`] returns None and
    /// λ_μ = μ_s.
    Constant,
    /// Lamm–Herring, wet road, medium tread:
    /// f_a = 0.214 (V/100)² − 0.64 (V/100) + 0.615, held constant above
    /// 150 km/h ([`lamm_herring`]).
    LammHerring,
    /// Stribeck: μ = μ0·exp(−(V/V_s)^a) + γ·V ([`stribeck`]).
    Stribeck {
        /// Grip at zero speed [1].
        mu0: f64,
        /// Stribeck speed V_s [km/h].
        vs_kmh: f64,
        /// Exponent a [1].
        a: f64,
        /// Linear (viscous) coefficient γ [h/km, i.e. 1/(km/h)].
        gamma: f64,
    },
    /// Simplified Stribeck (the source's VERT): μ = μ0·exp(−V/V_s).
    StribeckSimplified {
        /// Grip at zero speed [1].
        mu0: f64,
        /// Stribeck speed V_s [km/h].
        vs_kmh: f64,
    },
    /// Simplified Stribeck with the speed constant from the road texture:
    /// μ = μ0·exp(−V/V_s), V_s = 117·MPD^a·κ^0.9 ([`texture_vs_kmh`]).
    Texture {
        /// Grip at zero speed [1].
        mu0: f64,
        /// Mean profile depth MPD [mm].
        mpd_mm: f64,
        /// Exponent of MPD (the source's device constant) [1].
        a: f64,
        /// Fixed longitudinal slip κ = (V − Rω)/V, 0 < κ < 1 [1].
        slip: f64,
    },
}

/// Lamm–Herring's grip coefficient for a wet road and a medium tread,
///
/// ```text
/// f_a(V) = 0.214 (V/100)² − 0.64 (V/100) + 0.615,   V in km/h,
/// ```
///
/// as the grip source uses it (Lamm's road-design friction curve after
/// Herring's skid measurements). The parabola has its minimum
/// 0.615 − 0.64²/(4·0.214) = 0.136495 at V = 149.5 km/h and rises again
/// beyond, which is the end of the fitted range, not wet-road physics: it is
/// held at f_a(150 km/h) = 0.1365 for V > 150 km/h (continuous there). |V|
/// is used (the grip does not depend on the direction of travel).
pub fn lamm_herring(v_kmh: f64) -> f64 {
    let x = v_kmh.abs().min(LAMM_HERRING_V_MAX_KMH) / 100.0;
    0.214 * x * x - 0.64 * x + 0.615
}

/// The Stribeck law as the grip source writes it,
///
/// ```text
/// μ(V) = μ0 · exp(−(V/V_s)^a) + γ·V,   V, V_s in km/h, γ in h/km,
/// ```
///
/// the lubricated-friction (Stribeck) curve in the form of Do, Marsac and
/// Mosset's tribology model of tyre/wet-road friction, which generalises
/// the PIARC model (a = 1, γ = 0). γ > 0 adds a viscous rise, γ < 0 a
/// further linear fall. This is the raw formula; [`FrictionLaw::mu`] floors
/// it at 0. |V| is used.
pub fn stribeck(mu0: f64, vs_kmh: f64, a: f64, gamma: f64, v_kmh: f64) -> f64 {
    let v = v_kmh.abs();
    mu0 * (-(v / vs_kmh).powf(a)).exp() + gamma * v
}

/// The Stribeck speed from the road texture, the grip source's Eq. 16:
///
/// ```text
/// V_s = 117 · MPD^a · κ^0.9   [km/h],   MPD in mm,
/// ```
///
/// with κ = (V − Rω)/V > 0 the longitudinal slip in braking (the source's
/// sign) and a the source's device constant. κ is a FIXED parameter of the
/// law (the slip of the condition judged, e.g. the slip of peak braking),
/// never the instantaneous slip of a running simulation: that changes sign
/// between braking and driving, where κ^0.9 is undefined, and passes
/// through 0, where V_s → 0. Used in the simplified Stribeck form
/// μ0·exp(−V/V_s).
pub fn texture_vs_kmh(mpd_mm: f64, a: f64, slip: f64) -> f64 {
    117.0 * mpd_mm.powf(a) * slip.powf(0.9)
}

/// The name of a law without its constants: the command line's words
/// (`constant|lamm-herring|stribeck|stribeck-simplified|texture`) and the
/// FMUs' Enumeration items (constant, lammHerring, stribeck,
/// stribeckSimplified, texture; values 1–5 in that order).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LawKind {
    Constant,
    LammHerring,
    Stribeck,
    StribeckSimplified,
    Texture,
}

impl LawKind {
    /// Every law, in the order of the FMU Enumeration (value = index + 1).
    pub const ALL: [LawKind; 5] =
        [LawKind::Constant, LawKind::LammHerring, LawKind::Stribeck, LawKind::StribeckSimplified, LawKind::Texture];

    /// The command-line name (kebab case).
    pub fn name(self) -> &'static str {
        match self {
            LawKind::Constant => "constant",
            LawKind::LammHerring => "lamm-herring",
            LawKind::Stribeck => "stribeck",
            LawKind::StribeckSimplified => "stribeck-simplified",
            LawKind::Texture => "texture",
        }
    }

    /// The FMU Enumeration item name (lower camel case).
    pub fn fmi_item(self) -> &'static str {
        match self {
            LawKind::Constant => "constant",
            LawKind::LammHerring => "lammHerring",
            LawKind::Stribeck => "stribeck",
            LawKind::StribeckSimplified => "stribeckSimplified",
            LawKind::Texture => "texture",
        }
    }

    /// The FMU Enumeration value (1-based, the order of [`LawKind::ALL`]).
    pub fn fmi_value(self) -> i32 {
        LawKind::ALL.iter().position(|k| *k == self).map_or(0, |i| i as i32 + 1)
    }

    /// The law of an FMU Enumeration value, None outside 1–5.
    pub fn from_fmi_value(v: i32) -> Option<LawKind> {
        usize::try_from(v).ok().and_then(|v| v.checked_sub(1)).and_then(|i| LawKind::ALL.get(i).copied())
    }

    /// One line for help texts and Enumeration item descriptions.
    pub fn description(self) -> &'static str {
        match self {
            LawKind::Constant => "the tyre file as it is (lambda_mu = mu_s)",
            LawKind::LammHerring => "Lamm-Herring, wet road, medium tread: 0.214 (V/100)^2 - 0.64 (V/100) + 0.615",
            LawKind::Stribeck => "Stribeck: mu0 exp(-(V/V_s)^a) + gamma V",
            LawKind::StribeckSimplified => "simplified Stribeck: mu0 exp(-V/V_s)",
            LawKind::Texture => "simplified Stribeck with V_s = 117 MPD^a kappa^0.9 from the road texture",
        }
    }
}

impl fmt::Display for LawKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for LawKind {
    type Err = FrictionError;

    /// Accepts the command-line names and the FMU item names, any case,
    /// `_` for `-`; on a typo the error suggests the closest name.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let t = s.trim();
        let norm = t.to_ascii_lowercase().replace('_', "-");
        for k in LawKind::ALL {
            if norm == k.name() || norm == k.fmi_item().to_ascii_lowercase() {
                return Ok(k);
            }
        }
        let suggestion = LawKind::ALL
            .iter()
            .map(|k| (strsim::levenshtein(&norm, k.name()).min(strsim::levenshtein(&norm, k.fmi_item())), k.name()))
            .min_by_key(|(d, _)| *d)
            .filter(|(d, name)| *d <= 3.max(name.len() / 3))
            .map(|(_, name)| name);
        Err(FrictionError::UnknownLaw { given: t.to_string(), suggestion })
    }
}

/// One constant of a law: its key (as in [`LawConstants`]), symbol, value
/// and unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Constant {
    pub key: &'static str,
    pub symbol: &'static str,
    pub value: f64,
    pub unit: &'static str,
}

/// The constants a caller gives for a law by name (the command line, an
/// FMU's parameters); None takes the default, or is an error when the law
/// has none ([`FrictionLaw::from_constants`]).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LawConstants {
    /// μ0 [1] (Stribeck, simplified Stribeck, texture; default 0.7).
    pub mu0: Option<f64>,
    /// V_s [km/h] (Stribeck, simplified Stribeck; default 80).
    pub vs_kmh: Option<f64>,
    /// a [1] (Stribeck, texture; default 1).
    pub a: Option<f64>,
    /// γ [h/km] (Stribeck; default 0).
    pub gamma: Option<f64>,
    /// MPD [mm] (texture; required).
    pub mpd_mm: Option<f64>,
    /// κ [1] (texture; required).
    pub slip: Option<f64>,
}

/// What went wrong with a law, its constants, a λ_μ or a fit.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FrictionError {
    #[error("{symbol} ({key}) = {value} {unit} is not allowed: {requirement}")]
    BadConstant { key: &'static str, symbol: &'static str, value: f64, unit: &'static str, requirement: String },
    #[error(
        "the law {law} gives mu = {mu:.6} at V = {v_kmh:.2} km/h: a grip coefficient must stay positive on 0–150 km/h"
    )]
    NonPositive { law: String, v_kmh: f64, mu: f64 },
    #[error(
        "the law {law} gives mu = {mu:.4} at V = {v_kmh:.2} km/h, above {max} (no tyre on a road grips that much)"
    )]
    TooHigh { law: String, v_kmh: f64, mu: f64, max: f64 },
    #[error("unknown friction law \"{given}\"{}; known: constant, lamm-herring, stribeck, stribeck-simplified, texture",
        .suggestion.map(|s| format!(" (did you mean \"{s}\"?)")).unwrap_or_default())]
    UnknownLaw { given: String, suggestion: Option<&'static str> },
    #[error("{symbol} ({key}) has no meaning for the {law} law")]
    NotApplicable { key: &'static str, symbol: &'static str, law: &'static str },
    #[error("the {law} law needs {symbol} ({key}) [{unit}]: it has no default")]
    Missing { key: &'static str, symbol: &'static str, unit: &'static str, law: &'static str },
    #[error("the inverted Stribeck fit of {params} parameter(s) needs at least {params} point(s), got {n}")]
    TooFewPoints { n: usize, params: usize },
    #[error("point {index} (speed_kmh = {speed_kmh}, f = {f}): {reason}")]
    BadPoint { index: usize, speed_kmh: f64, f: f64, reason: &'static str },
    #[error(
        "every point is at V = {v_kmh} km/h: V_s cannot be fitted from one speed (give points at two speeds or more, or fix V_s)"
    )]
    OneSpeed { v_kmh: f64 },
    #[error(
        "the grip of the data does not fall with speed (best exponential rate {rate_per_kmh:.3e} h/km ≤ 0): \
         the simplified Stribeck law cannot describe it; fix V_s to fit μ0 alone"
    )]
    NotDecaying { rate_per_kmh: f64 },
    #[error("the inverted Stribeck fit did not converge ({iterations} iterations)")]
    NoConvergence { iterations: usize },
}

fn bad(key: &'static str, symbol: &'static str, value: f64, unit: &'static str, req: &str) -> FrictionError {
    FrictionError::BadConstant { key, symbol, value, unit, requirement: req.to_string() }
}

/// μ0: finite, 0 < μ0 ≤ [`MU_MAX`].
fn check_mu0(mu0: f64) -> Result<(), FrictionError> {
    if !(mu0.is_finite() && mu0 > 0.0 && mu0 <= MU_MAX) {
        return Err(bad("mu0", "μ0", mu0, "(dimensionless)", "the grip at zero speed must be positive and at most 3"));
    }
    Ok(())
}

fn check_positive(key: &'static str, symbol: &'static str, v: f64, unit: &'static str) -> Result<(), FrictionError> {
    if !(v.is_finite() && v > 0.0) {
        return Err(bad(key, symbol, v, unit, "must be positive and finite"));
    }
    Ok(())
}

impl FrictionLaw {
    /// The law's name.
    pub fn kind(&self) -> LawKind {
        match self {
            FrictionLaw::Constant => LawKind::Constant,
            FrictionLaw::LammHerring => LawKind::LammHerring,
            FrictionLaw::Stribeck { .. } => LawKind::Stribeck,
            FrictionLaw::StribeckSimplified { .. } => LawKind::StribeckSimplified,
            FrictionLaw::Texture { .. } => LawKind::Texture,
        }
    }

    /// The grip coefficient at the vehicle speed `v_kmh` [km/h] (|V| is
    /// used); None for [`FrictionLaw::Constant`] (the tyre file decides).
    ///
    /// - Lamm–Herring: [`lamm_herring`] (held constant above 150 km/h).
    /// - Stribeck: [`stribeck`], floored at 0: a friction coefficient is
    ///   never negative. Only a law with γ < 0 reaches the floor, and
    ///   [`FrictionLaw::validate`] refuses one that does so below 150 km/h.
    /// - Simplified Stribeck: μ0·exp(−V/V_s).
    /// - Texture: μ0·exp(−V/V_s), V_s = [`texture_vs_kmh`].
    ///
    /// A non-finite speed gives a non-finite μ (NaN), never a panic.
    pub fn mu(&self, v_kmh: f64) -> Option<f64> {
        match *self {
            FrictionLaw::Constant => None,
            _ => self.raw(v_kmh).map(|m| m.max(0.0)),
        }
    }

    /// The law's formula without the floor at 0 (None for Constant).
    fn raw(&self, v_kmh: f64) -> Option<f64> {
        let v = v_kmh.abs();
        match *self {
            FrictionLaw::Constant => None,
            FrictionLaw::LammHerring => Some(lamm_herring(v)),
            FrictionLaw::Stribeck { mu0, vs_kmh, a, gamma } => Some(stribeck(mu0, vs_kmh, a, gamma, v)),
            FrictionLaw::StribeckSimplified { mu0, vs_kmh } => Some(mu0 * (-v / vs_kmh).exp()),
            FrictionLaw::Texture { mu0, mpd_mm, a, slip } => Some(mu0 * (-v / texture_vs_kmh(mpd_mm, a, slip)).exp()),
        }
    }

    /// The Stribeck speed V_s [km/h] of a Stribeck-type law (for the
    /// texture form the one computed from MPD, a and κ); None otherwise.
    pub fn vs_kmh(&self) -> Option<f64> {
        match *self {
            FrictionLaw::Stribeck { vs_kmh, .. } | FrictionLaw::StribeckSimplified { vs_kmh, .. } => Some(vs_kmh),
            FrictionLaw::Texture { mpd_mm, a, slip, .. } => Some(texture_vs_kmh(mpd_mm, a, slip)),
            _ => None,
        }
    }

    /// The law's constants with symbols and units (empty for Constant and
    /// Lamm–Herring, whose constants are fixed).
    pub fn constants(&self) -> Vec<Constant> {
        let c = |key, symbol, value, unit| Constant { key, symbol, value, unit };
        match *self {
            FrictionLaw::Constant | FrictionLaw::LammHerring => vec![],
            FrictionLaw::Stribeck { mu0, vs_kmh, a, gamma } => vec![
                c("mu0", "μ0", mu0, "1"),
                c("vs_kmh", "V_s", vs_kmh, "km/h"),
                c("a", "a", a, "1"),
                c("gamma", "γ", gamma, "h/km"),
            ],
            FrictionLaw::StribeckSimplified { mu0, vs_kmh } => {
                vec![c("mu0", "μ0", mu0, "1"), c("vs_kmh", "V_s", vs_kmh, "km/h")]
            }
            FrictionLaw::Texture { mu0, mpd_mm, a, slip } => vec![
                c("mu0", "μ0", mu0, "1"),
                c("mpd_mm", "MPD", mpd_mm, "mm"),
                c("a", "a", a, "1"),
                c("slip", "κ", slip, "1"),
            ],
        }
    }

    /// Builds a law from its name and the constants given; a constant left
    /// out takes its default (μ0 = 0.7, V_s = 80 km/h, a = 1, γ = 0 h/km);
    /// the texture form has no default MPD or κ. A constant the law does not
    /// have is an error, not ignored. The result is validated.
    pub fn from_constants(kind: LawKind, c: &LawConstants) -> Result<FrictionLaw, FrictionError> {
        let given: [(&'static str, &'static str, bool); 6] = [
            ("mu0", "μ0", c.mu0.is_some()),
            ("vs_kmh", "V_s", c.vs_kmh.is_some()),
            ("a", "a", c.a.is_some()),
            ("gamma", "γ", c.gamma.is_some()),
            ("mpd_mm", "MPD", c.mpd_mm.is_some()),
            ("slip", "κ", c.slip.is_some()),
        ];
        let takes: &[&str] = match kind {
            LawKind::Constant | LawKind::LammHerring => &[],
            LawKind::Stribeck => &["mu0", "vs_kmh", "a", "gamma"],
            LawKind::StribeckSimplified => &["mu0", "vs_kmh"],
            LawKind::Texture => &["mu0", "a", "mpd_mm", "slip"],
        };
        if let Some((key, symbol, _)) = given.iter().find(|(k, _, g)| *g && !takes.contains(k)) {
            return Err(FrictionError::NotApplicable { key, symbol, law: kind.name() });
        }
        let mu0 = c.mu0.unwrap_or(DEFAULT_MU0);
        let vs_kmh = c.vs_kmh.unwrap_or(DEFAULT_VS_KMH);
        let a = c.a.unwrap_or(DEFAULT_A);
        let law = match kind {
            LawKind::Constant => FrictionLaw::Constant,
            LawKind::LammHerring => FrictionLaw::LammHerring,
            LawKind::Stribeck => FrictionLaw::Stribeck { mu0, vs_kmh, a, gamma: c.gamma.unwrap_or(DEFAULT_GAMMA) },
            LawKind::StribeckSimplified => FrictionLaw::StribeckSimplified { mu0, vs_kmh },
            LawKind::Texture => {
                let mpd_mm = c.mpd_mm.ok_or(FrictionError::Missing {
                    key: "mpd_mm",
                    symbol: "MPD",
                    unit: "mm",
                    law: kind.name(),
                })?;
                let slip =
                    c.slip.ok_or(FrictionError::Missing { key: "slip", symbol: "κ", unit: "1", law: kind.name() })?;
                FrictionLaw::Texture { mu0, mpd_mm, a, slip }
            }
        };
        law.validate()?;
        Ok(law)
    }

    /// Refuses non-finite or non-physical constants (μ0 ∉ (0, 3], V_s ≤ 0,
    /// a ≤ 0, non-finite γ, MPD ∉ (0, 10] mm, κ ∉ (0, 1)), each with a
    /// message naming the constant, its value and unit; then refuses a law
    /// whose value is ≤ 0 anywhere on 0–150 km/h (a grip coefficient that
    /// vanishes would make the tyre force vanish or flip) or above 3.
    ///
    /// Where the law can reach 0: every term but γ·V is positive and
    /// non-increasing in V, so with γ ≥ 0 the law is positive everywhere
    /// and with γ < 0 it is decreasing, its minimum at 150 km/h. The check
    /// samples 0–150 km/h every 0.5 km/h (150 included; for the exponentials
    /// an underflow to 0 counts as 0) and locates the first zero crossing by
    /// bisection for the message.
    pub fn validate(&self) -> Result<(), FrictionError> {
        match *self {
            FrictionLaw::Constant | FrictionLaw::LammHerring => {}
            FrictionLaw::Stribeck { mu0, vs_kmh, a, gamma } => {
                check_mu0(mu0)?;
                check_positive("vs_kmh", "V_s", vs_kmh, "km/h")?;
                check_positive("a", "a", a, "(dimensionless)")?;
                if !gamma.is_finite() {
                    return Err(bad("gamma", "γ", gamma, "h/km", "must be finite"));
                }
            }
            FrictionLaw::StribeckSimplified { mu0, vs_kmh } => {
                check_mu0(mu0)?;
                check_positive("vs_kmh", "V_s", vs_kmh, "km/h")?;
            }
            FrictionLaw::Texture { mu0, mpd_mm, a, slip } => {
                check_mu0(mu0)?;
                if !(mpd_mm.is_finite() && mpd_mm > 0.0 && mpd_mm <= MPD_MAX_MM) {
                    return Err(bad(
                        "mpd_mm",
                        "MPD",
                        mpd_mm,
                        "mm",
                        "the mean profile depth must be positive and at most 10 mm (road macrotexture is 0.1–3 mm)",
                    ));
                }
                check_positive("a", "a", a, "(dimensionless)")?;
                if !(slip.is_finite() && slip > 0.0 && slip < 1.0) {
                    return Err(bad(
                        "slip",
                        "κ",
                        slip,
                        "(dimensionless)",
                        "the fixed slip κ = (V − Rω)/V must lie strictly between 0 and 1 (braking, wheel not locked)",
                    ));
                }
            }
        }
        let Some(_) = self.raw(0.0) else { return Ok(()) };
        let f = |v: f64| self.raw(v).unwrap_or(f64::NAN);
        const N: usize = 300;
        let grid = |k: usize| V_CHECK_MAX_KMH * k as f64 / N as f64;
        let mut prev = 0.0;
        for k in 0..=N {
            let v = grid(k);
            let m = f(v);
            if m.is_nan() || m <= 0.0 {
                // First point at or below 0 (or NaN): bisect between the last good one and it.
                let (mut lo, mut hi) = (prev, v);
                if k > 0 && m.is_finite() {
                    for _ in 0..60 {
                        let mid = 0.5 * (lo + hi);
                        if f(mid) > 0.0 {
                            lo = mid;
                        } else {
                            hi = mid;
                        }
                    }
                }
                return Err(FrictionError::NonPositive { law: self.to_string(), v_kmh: hi, mu: f(hi) });
            }
            if m > MU_MAX {
                return Err(FrictionError::TooHigh { law: self.to_string(), v_kmh: v, mu: m, max: MU_MAX });
            }
            prev = v;
        }
        Ok(())
    }
}

impl fmt::Display for FrictionLaw {
    /// `stribeck-simplified (μ0 = 0.7, V_s = 80 km/h)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.kind().name())?;
        let c = self.constants();
        if !c.is_empty() {
            let parts: Vec<String> = c
                .iter()
                .map(|c| {
                    if c.unit == "1" {
                        format!("{} = {}", c.symbol, c.value)
                    } else {
                        format!("{} = {} {}", c.symbol, c.value, c.unit)
                    }
                })
                .collect();
            write!(f, " ({})", parts.join(", "))?;
        }
        Ok(())
    }
}

/// The friction scaling factor that makes the Magic Formula's peak follow
/// the law:
///
/// ```text
/// λ_μ(V) = μ_s · μ_law(V) / μ_file;   with Constant: λ_μ = μ_s,
/// ```
///
/// μ_s the road's surface factor (the grip source's "μ … to be multiplied
/// by the corresponding tyre friction coefficient", 1 by default), μ_file
/// the file's own peak friction at nominal load (PDX1·LMUX for F_x,
/// PDY1·LMUY for F_y). It multiplies LMUX (LMUY), so the peak D = μ·F_z
/// (Pacejka, § 4.3.2) at nominal load becomes μ_s·μ_law(V)·F_z, while
/// the load dependence (PDX2/PDY2) and the curve shape stay the file's.
///
/// Preconditions: μ_file > 0 and finite (a parsed tyre file guarantees
/// it), μ_s ≥ 0; [`lambda_mu_checked`] checks them.
pub fn lambda_mu(law: &FrictionLaw, mu_s: f64, v_kmh: f64, mu_file: f64) -> f64 {
    match law.mu(v_kmh) {
        None => mu_s,
        Some(mu) => mu_s * mu / mu_file,
    }
}

/// [`lambda_mu`] with its inputs checked: μ_s finite and ≥ 0, V finite,
/// μ_file finite and > 0.
pub fn lambda_mu_checked(law: &FrictionLaw, mu_s: f64, v_kmh: f64, mu_file: f64) -> Result<f64, FrictionError> {
    if !(mu_s.is_finite() && mu_s >= 0.0) {
        return Err(bad("mu_s", "μ_s", mu_s, "(dimensionless)", "the surface factor must be finite and ≥ 0"));
    }
    if !v_kmh.is_finite() {
        return Err(bad("v_kmh", "V", v_kmh, "km/h", "the vehicle speed must be finite"));
    }
    if !(mu_file.is_finite() && mu_file > 0.0) {
        return Err(bad(
            "mu_file",
            "μ_file",
            mu_file,
            "(dimensionless)",
            "the tyre file's peak friction (PDX1·LMUX or PDY1·LMUY) must be positive",
        ));
    }
    Ok(lambda_mu(law, mu_s, v_kmh, mu_file))
}

/// The result of the inverted Stribeck fit: the simplified law
/// μ0·exp(−V/V_s) that best explains a set of (V, f) pairs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StribeckFit {
    /// Fitted grip at zero speed [1].
    pub mu0: f64,
    /// Stribeck speed [km/h] (the given one when `vs_fixed`).
    pub vs_kmh: f64,
    /// V_s was given, not fitted.
    pub vs_fixed: bool,
    /// Residual RMS sqrt(Σ (f_i − μ(V_i))² / n) [1].
    pub rms: f64,
    /// Number of points.
    pub n: usize,
    /// Levenberg–Marquardt iterations after the log-linear start (0 with V_s fixed).
    pub iterations: usize,
    /// Standard error of μ0 from the residual variance Σr²/(n − p) and
    /// (JᵀJ)⁻¹ (None when n = p: no degrees of freedom left).
    pub mu0_se: Option<f64>,
    /// Standard error of V_s [km/h] (None when V_s is fixed or n = p).
    pub vs_se_kmh: Option<f64>,
}

impl StribeckFit {
    /// The fitted law.
    pub fn law(&self) -> FrictionLaw {
        FrictionLaw::StribeckSimplified { mu0: self.mu0, vs_kmh: self.vs_kmh }
    }
}

fn sse(points: &[(f64, f64)], mu0: f64, c: f64) -> f64 {
    points.iter().map(|&(v, f)| (f - mu0 * (-c * v).exp()).powi(2)).sum()
}

/// The inverted Stribeck model (the grip source's proposal): the grip
/// coefficients f_i a simulation or a measurement engages at speeds V_i
/// [km/h] are explained by the simplified law f = μ0·exp(−V/V_s), fitted
/// by least squares, Σ (f_i − μ0·exp(−V_i/V_s))² → min:
///
/// - **V_s given** (`vs_kmh = Some`): linear in μ0, closed form
///   μ0 = Σ f_i g_i / Σ g_i², g_i = exp(−V_i/V_s) (one parameter: ≥ 1 point).
/// - **both free**: the start is the weighted linear least squares of
///   ln f_i = ln μ0 − V_i/V_s with weights f_i² (δ ln f ≈ δf/f, so the
///   weights make the log residuals approximate the absolute ones), then
///   Levenberg–Marquardt (Marquardt's diagonal scaling) on the nonlinear
///   problem in (μ0, c = 1/V_s) until the step is below 1e-12 relative.
///   Two parameters: ≥ 2 points at ≥ 2 speeds. Data whose best rate c is
///   ≤ 0 (grip not falling with speed) is refused: the law decays.
///
/// Refuses fewer points than parameters, f ≤ 0 (the law is positive),
/// negative speeds, and non-finite values, naming the point (1-based).
pub fn fit_inverted_stribeck(points: &[(f64, f64)], vs_kmh: Option<f64>) -> Result<StribeckFit, FrictionError> {
    let params = if vs_kmh.is_some() { 1 } else { 2 };
    for (i, &(v, f)) in points.iter().enumerate() {
        let p = |reason| FrictionError::BadPoint { index: i + 1, speed_kmh: v, f, reason };
        if !v.is_finite() || !f.is_finite() {
            return Err(p("values must be finite"));
        }
        if v < 0.0 {
            return Err(p("the speed must be ≥ 0 km/h"));
        }
        if f <= 0.0 {
            return Err(p("the grip coefficient f must be positive"));
        }
    }
    let n = points.len();
    if n < params {
        return Err(FrictionError::TooFewPoints { n, params });
    }
    let dof = n - params;
    if let Some(vs) = vs_kmh {
        check_positive("vs_kmh", "V_s", vs, "km/h")?;
        let (fg, gg) = points.iter().fold((0.0, 0.0), |(fg, gg), &(v, f)| {
            let g = (-v / vs).exp();
            (fg + f * g, gg + g * g)
        });
        if gg.is_nan() || gg <= 0.0 {
            return Err(bad("vs_kmh", "V_s", vs, "km/h", "exp(−V/V_s) underflows at every speed of the data"));
        }
        let mu0 = fg / gg;
        let s = sse(points, mu0, 1.0 / vs);
        let mu0_se = (dof > 0).then(|| (s / dof as f64 / gg).sqrt());
        return Ok(StribeckFit {
            mu0,
            vs_kmh: vs,
            vs_fixed: true,
            rms: (s / n as f64).sqrt(),
            n,
            iterations: 0,
            mu0_se,
            vs_se_kmh: None,
        });
    }
    let v0 = points[0].0;
    if points.iter().all(|p| p.0 == v0) {
        return Err(FrictionError::OneSpeed { v_kmh: v0 });
    }
    // Start: weighted linear least squares of ln f = α + β V, w = f².
    let sw: f64 = points.iter().map(|p| p.1 * p.1).sum();
    let xm = points.iter().map(|p| p.1 * p.1 * p.0).sum::<f64>() / sw;
    let ym = points.iter().map(|p| p.1 * p.1 * p.1.ln()).sum::<f64>() / sw;
    let (sxy, sxx) = points.iter().fold((0.0, 0.0), |(sxy, sxx), &(v, f)| {
        let w = f * f;
        (sxy + w * (v - xm) * (f.ln() - ym), sxx + w * (v - xm) * (v - xm))
    });
    let beta = sxy / sxx;
    let (mut mu0, mut c) = ((ym - beta * xm).exp(), -beta);
    // Levenberg–Marquardt on r_i = f_i − μ0 e^{−c V_i}; J_i = (e^{−cV_i}, −μ0 V_i e^{−cV_i}).
    let normal = |mu0: f64, c: f64| {
        let (mut a, mut g) = ([[0.0f64; 2]; 2], [0.0f64; 2]);
        for &(v, f) in points {
            let e = (-c * v).exp();
            let j = [e, -mu0 * v * e];
            let r = f - mu0 * e;
            for p in 0..2 {
                g[p] += j[p] * r;
                for q in 0..2 {
                    a[p][q] += j[p] * j[q];
                }
            }
        }
        (a, g)
    };
    let mut s = sse(points, mu0, c);
    let mut lambda = 1e-3;
    let mut iterations = 0;
    let mut converged = false;
    const MAX_IT: usize = 500;
    while iterations < MAX_IT {
        iterations += 1;
        let (a, g) = normal(mu0, c);
        let mut stepped = false;
        while lambda < 1e16 {
            let m = [[a[0][0] * (1.0 + lambda), a[0][1]], [a[1][0], a[1][1] * (1.0 + lambda)]];
            let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
            if !(det.is_finite() && det > 0.0) {
                lambda *= 10.0;
                continue;
            }
            let d0 = (g[0] * m[1][1] - g[1] * m[0][1]) / det;
            let d1 = (m[0][0] * g[1] - m[1][0] * g[0]) / det;
            let (mu_n, c_n) = (mu0 + d0, c + d1);
            let s_n = sse(points, mu_n, c_n);
            if s_n.is_finite() && s_n <= s {
                let small = d0.abs() <= 1e-12 * mu0.abs().max(1e-300) && d1.abs() <= 1e-12 * c.abs().max(1e-12);
                mu0 = mu_n;
                c = c_n;
                s = s_n;
                lambda = (lambda / 10.0).max(1e-12);
                stepped = true;
                if small || s == 0.0 {
                    converged = true;
                }
                break;
            }
            lambda *= 10.0;
        }
        // No step lowers the sum any more: at the minimum within round-off.
        if !stepped || converged {
            converged = true;
            break;
        }
    }
    if !converged {
        return Err(FrictionError::NoConvergence { iterations });
    }
    if !(c > 0.0 && c.is_finite()) {
        return Err(FrictionError::NotDecaying { rate_per_kmh: c });
    }
    let (mu0_se, vs_se_kmh) = if dof > 0 {
        let (a, _) = normal(mu0, c);
        let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        let var = s / dof as f64;
        if det > 0.0 {
            let se_mu0 = (var * a[1][1] / det).sqrt();
            let se_c = (var * a[0][0] / det).sqrt();
            (Some(se_mu0), Some(se_c / (c * c)))
        } else {
            (None, None)
        }
    } else {
        (None, None)
    };
    Ok(StribeckFit {
        mu0,
        vs_kmh: 1.0 / c,
        vs_fixed: false,
        rms: (s / n as f64).sqrt(),
        n,
        iterations,
        mu0_se,
        vs_se_kmh,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng as _, SeedableRng as _};

    fn simplified(mu0: f64, vs_kmh: f64) -> FrictionLaw {
        FrictionLaw::StribeckSimplified { mu0, vs_kmh }
    }

    #[test]
    fn lamm_herring_at_100_kmh_is_0_189() {
        let mu = FrictionLaw::LammHerring.mu(100.0).unwrap();
        assert_eq!(mu, 0.214 - 0.64 + 0.615);
        assert!((mu - 0.189).abs() < 1e-15, "{mu}");
        assert_eq!(FrictionLaw::LammHerring.mu(0.0), Some(0.615));
        // 50 km/h: 0.214·0.25 − 0.32 + 0.615.
        assert!((lamm_herring(50.0) - 0.3485).abs() < 1e-15);
        // Direction of travel does not matter.
        assert_eq!(lamm_herring(-100.0), lamm_herring(100.0));
    }

    #[test]
    fn lamm_herring_is_held_constant_above_150_kmh() {
        let at150 = lamm_herring(150.0);
        assert!((at150 - 0.1365).abs() < 1e-15, "{at150}");
        for v in [150.001, 160.0, 200.0, 300.0, 1e4] {
            assert_eq!(lamm_herring(v), at150, "{v}");
        }
        // The parabola itself would rise again: 0.214·4 − 1.28 + 0.615 at 200 km/h.
        assert!(0.214 * 4.0 - 1.28 + 0.615 > at150 + 0.05);
        // Below 150 it still falls into 150 (the vertex is at 149.5, 5e-6 lower).
        assert!(lamm_herring(140.0) > at150);
        assert!((lamm_herring(149.53) - (0.615 - 0.64f64.powi(2) / (4.0 * 0.214))).abs() < 1e-8);
    }

    #[test]
    fn simplified_stribeck_reproduces_lamm_herring_near_100_kmh() {
        let mu = simplified(0.7, 80.0).mu(100.0).unwrap();
        assert!((mu - 0.2006).abs() < 1e-4, "{mu}");
        assert!((mu - 0.7 * (-1.25f64).exp()).abs() < 1e-15);
        assert_eq!(simplified(0.7, 80.0).mu(0.0), Some(0.7));
    }

    #[test]
    fn full_stribeck_matches_its_formula_and_reduces_to_the_simplified() {
        let s = FrictionLaw::Stribeck { mu0: 0.9, vs_kmh: 60.0, a: 2.0, gamma: 1e-4 };
        let want = 0.9 * (-(100.0f64 / 60.0).powi(2)).exp() + 1e-4 * 100.0;
        assert!((s.mu(100.0).unwrap() - want).abs() < 1e-15);
        let one = FrictionLaw::Stribeck { mu0: 0.7, vs_kmh: 80.0, a: 1.0, gamma: 0.0 };
        for v in [0.0, 33.0, 100.0, 150.0, 250.0] {
            assert!((one.mu(v).unwrap() - simplified(0.7, 80.0).mu(v).unwrap()).abs() < 1e-15);
        }
    }

    #[test]
    fn texture_form_by_hand() {
        // MPD = 0.8 mm, a = 0.5, κ = 0.2: V_s = 117·√0.8·0.2^0.9.
        let vs = 117.0 * 0.8f64.sqrt() * (0.9 * 0.2f64.ln()).exp();
        assert!((vs - 24.584300249).abs() < 1e-8, "{vs}");
        assert!((texture_vs_kmh(0.8, 0.5, 0.2) - vs).abs() < 1e-12);
        let t = FrictionLaw::Texture { mu0: 0.8, mpd_mm: 0.8, a: 0.5, slip: 0.2 };
        assert!((t.vs_kmh().unwrap() - vs).abs() < 1e-12);
        assert!((t.mu(100.0).unwrap() - 0.8 * (-100.0 / vs).exp()).abs() < 1e-15);
        assert!((t.mu(100.0).unwrap() - 0.0136942373).abs() < 1e-9);
        // MPD = 1 mm: MPD^a = 1 for any a; κ → 1 gives the upper end 117 km/h.
        assert!((texture_vs_kmh(1.0, 3.0, 0.999999) - 117.0).abs() < 1e-3);
        // Deeper texture, slower decay.
        assert!(texture_vs_kmh(1.5, 0.7, 0.15) > texture_vs_kmh(0.5, 0.7, 0.15));
        t.validate().unwrap();
    }

    #[test]
    fn lambda_mu_with_constant_is_the_surface_factor() {
        for mu_s in [0.0, 0.8, 1.0, 1.2] {
            for v in [0.0, 50.0, 200.0] {
                assert_eq!(lambda_mu(&FrictionLaw::Constant, mu_s, v, 1.17), mu_s);
            }
        }
        assert_eq!(FrictionLaw::Constant.mu(80.0), None);
    }

    #[test]
    fn lambda_mu_sets_the_peak_to_the_law() {
        let laws = [
            FrictionLaw::LammHerring,
            simplified(0.7, 80.0),
            FrictionLaw::Stribeck { mu0: 1.0, vs_kmh: 90.0, a: 1.3, gamma: 2e-4 },
            FrictionLaw::Texture { mu0: 0.9, mpd_mm: 1.1, a: 0.6, slip: 0.3 },
        ];
        for law in laws {
            for (mu_s, mu_file) in [(1.0, 1.2), (0.8, 0.95), (1.2, 1.0)] {
                for v in [0.0, 40.0, 100.0, 150.0] {
                    let l = lambda_mu(&law, mu_s, v, mu_file);
                    let want = mu_s * law.mu(v).unwrap();
                    assert!((l * mu_file - want).abs() < 1e-14, "{law} {v}");
                }
            }
        }
        // A wet road at 100 km/h: a file with μ_file = 1.2 gets its peak from 1.2 down to 0.189.
        let l = lambda_mu(&FrictionLaw::LammHerring, 1.0, 100.0, 1.2);
        assert!((1.2 * l - 0.189).abs() < 1e-12);
    }

    #[test]
    fn lambda_mu_checked_refuses_bad_inputs() {
        let lh = FrictionLaw::LammHerring;
        assert!(lambda_mu_checked(&lh, 1.0, 100.0, 0.0).is_err());
        assert!(lambda_mu_checked(&lh, 1.0, 100.0, f64::NAN).is_err());
        assert!(lambda_mu_checked(&lh, -0.1, 100.0, 1.0).is_err());
        assert!(lambda_mu_checked(&lh, 1.0, f64::INFINITY, 1.0).is_err());
        let e = lambda_mu_checked(&lh, 1.0, 100.0, -1.0).unwrap_err().to_string();
        assert!(e.contains("μ_file") && e.contains("-1"), "{e}");
        assert_eq!(lambda_mu_checked(&lh, 1.0, 100.0, 1.0).unwrap(), lamm_herring(100.0));
    }

    #[test]
    fn validate_refuses_bad_constants_naming_them() {
        let cases: Vec<(FrictionLaw, &str, &str)> = vec![
            (simplified(0.0, 80.0), "μ0", "0"),
            (simplified(-0.3, 80.0), "μ0", "-0.3"),
            (simplified(70.0, 80.0), "μ0", "70"),
            (simplified(f64::NAN, 80.0), "μ0", "NaN"),
            (simplified(0.7, 0.0), "V_s", "km/h"),
            (simplified(0.7, -5.0), "V_s", "-5"),
            (simplified(0.7, f64::INFINITY), "V_s", "inf"),
            (FrictionLaw::Stribeck { mu0: 0.7, vs_kmh: 80.0, a: 0.0, gamma: 0.0 }, "a", "0"),
            (FrictionLaw::Stribeck { mu0: 0.7, vs_kmh: 80.0, a: 1.0, gamma: f64::NAN }, "γ", "h/km"),
            (FrictionLaw::Texture { mu0: 0.7, mpd_mm: 0.0, a: 1.0, slip: 0.2 }, "MPD", "mm"),
            (FrictionLaw::Texture { mu0: 0.7, mpd_mm: 25.0, a: 1.0, slip: 0.2 }, "MPD", "25"),
            (FrictionLaw::Texture { mu0: 0.7, mpd_mm: 1.0, a: -1.0, slip: 0.2 }, "a", "-1"),
            (FrictionLaw::Texture { mu0: 0.7, mpd_mm: 1.0, a: 1.0, slip: 0.0 }, "κ", "0"),
            (FrictionLaw::Texture { mu0: 0.7, mpd_mm: 1.0, a: 1.0, slip: 1.0 }, "κ", "1"),
            (FrictionLaw::Texture { mu0: 0.7, mpd_mm: 1.0, a: 1.0, slip: -0.1 }, "κ", "-0.1"),
        ];
        for (law, symbol, value) in cases {
            let e = law.validate().expect_err(&format!("{law:?} must be refused"));
            assert!(matches!(e, FrictionError::BadConstant { .. }), "{e:?}");
            let m = e.to_string();
            assert!(m.contains(symbol) && m.contains(value), "{m}");
        }
        FrictionLaw::Constant.validate().unwrap();
        FrictionLaw::LammHerring.validate().unwrap();
        simplified(0.7, 80.0).validate().unwrap();
    }

    #[test]
    fn validate_refuses_a_law_that_reaches_zero_below_150_kmh() {
        // 0.7 e^{−V/80} − 0.004 V: at 100 km/h 0.2006 − 0.4 < 0.
        let s = FrictionLaw::Stribeck { mu0: 0.7, vs_kmh: 80.0, a: 1.0, gamma: -0.004 };
        let e = s.validate().unwrap_err();
        let FrictionError::NonPositive { v_kmh, .. } = e else { panic!("{e:?}") };
        // The crossing: 0.7 e^{−V/80} = 0.004 V (found by bisection).
        assert!((0.7 * (-v_kmh / 80.0).exp() - 0.004 * v_kmh).abs() < 1e-9, "{v_kmh}");
        assert!(v_kmh > 0.0 && v_kmh < 150.0);
        assert!(e.to_string().contains("km/h"), "{e}");
        // A small negative γ that stays positive to 150 km/h is accepted …
        let ok = FrictionLaw::Stribeck { mu0: 0.7, vs_kmh: 80.0, a: 1.0, gamma: -0.0007 };
        assert!(ok.raw(150.0).unwrap() > 0.0);
        ok.validate().unwrap();
        // … and floored at 0 where it would go negative beyond.
        assert_eq!(ok.mu(400.0), Some(0.0));
        assert!(ok.raw(400.0).unwrap() < 0.0);
        // Just below zero at 150 km/h.
        let g = -(0.7 * (-150.0f64 / 80.0).exp()) / 150.0 * 1.0001;
        assert!(FrictionLaw::Stribeck { mu0: 0.7, vs_kmh: 80.0, a: 1.0, gamma: g }.validate().is_err());
        // An exponential that underflows to 0 on the range.
        assert!(simplified(0.7, 0.1).validate().is_err());
        // A viscous rise beyond any grip.
        let hi = FrictionLaw::Stribeck { mu0: 0.7, vs_kmh: 80.0, a: 1.0, gamma: 0.05 };
        assert!(matches!(hi.validate(), Err(FrictionError::TooHigh { .. })));
    }

    #[test]
    fn law_names_parse_and_format() {
        for k in LawKind::ALL {
            assert_eq!(k.name().parse::<LawKind>().unwrap(), k);
            assert_eq!(k.fmi_item().parse::<LawKind>().unwrap(), k);
            assert_eq!(k.to_string(), k.name());
            assert_eq!(LawKind::from_fmi_value(k.fmi_value()), Some(k));
        }
        assert_eq!(LawKind::Constant.fmi_value(), 1);
        assert_eq!(LawKind::Texture.fmi_value(), 5);
        assert_eq!(LawKind::from_fmi_value(0), None);
        assert_eq!(LawKind::from_fmi_value(6), None);
        assert_eq!(LawKind::from_fmi_value(-1), None);
        assert_eq!("Lamm_Herring".parse::<LawKind>().unwrap(), LawKind::LammHerring);
        assert_eq!(" STRIBECK-SIMPLIFIED ".parse::<LawKind>().unwrap(), LawKind::StribeckSimplified);
        let e = "lamm-hering".parse::<LawKind>().unwrap_err();
        assert_eq!(e, FrictionError::UnknownLaw { given: "lamm-hering".into(), suggestion: Some("lamm-herring") });
        assert!(e.to_string().contains("did you mean \"lamm-herring\""), "{e}");
        let e = "stribek".parse::<LawKind>().unwrap_err();
        assert!(matches!(e, FrictionError::UnknownLaw { suggestion: Some("stribeck"), .. }), "{e:?}");
        let e = "xyzzyxyzzy-plugh".parse::<LawKind>().unwrap_err();
        assert!(matches!(e, FrictionError::UnknownLaw { suggestion: None, .. }), "{e:?}");
        assert_eq!(simplified(0.7, 80.0).to_string(), "stribeck-simplified (μ0 = 0.7, V_s = 80 km/h)");
    }

    #[test]
    fn from_constants_defaults_and_refusals() {
        let c = LawConstants::default();
        assert_eq!(FrictionLaw::from_constants(LawKind::StribeckSimplified, &c).unwrap(), simplified(0.7, 80.0));
        assert_eq!(
            FrictionLaw::from_constants(LawKind::Stribeck, &c).unwrap(),
            FrictionLaw::Stribeck { mu0: 0.7, vs_kmh: 80.0, a: 1.0, gamma: 0.0 }
        );
        let e = FrictionLaw::from_constants(LawKind::LammHerring, &LawConstants { mu0: Some(0.5), ..c }).unwrap_err();
        assert!(matches!(e, FrictionError::NotApplicable { key: "mu0", .. }), "{e:?}");
        let e = FrictionLaw::from_constants(LawKind::StribeckSimplified, &LawConstants { gamma: Some(0.1), ..c })
            .unwrap_err();
        assert!(matches!(e, FrictionError::NotApplicable { key: "gamma", .. }), "{e:?}");
        let e = FrictionLaw::from_constants(LawKind::Texture, &LawConstants { mpd_mm: Some(1.0), ..c }).unwrap_err();
        assert!(matches!(e, FrictionError::Missing { key: "slip", .. }), "{e:?}");
        let t =
            FrictionLaw::from_constants(LawKind::Texture, &LawConstants { mpd_mm: Some(1.0), slip: Some(0.2), ..c })
                .unwrap();
        assert_eq!(t, FrictionLaw::Texture { mu0: 0.7, mpd_mm: 1.0, a: 1.0, slip: 0.2 });
        let e = FrictionLaw::from_constants(LawKind::StribeckSimplified, &LawConstants { vs_kmh: Some(-1.0), ..c })
            .unwrap_err();
        assert!(matches!(e, FrictionError::BadConstant { key: "vs_kmh", .. }), "{e:?}");
    }

    fn synthetic(mu0: f64, vs: f64, speeds: &[f64]) -> Vec<(f64, f64)> {
        speeds.iter().map(|&v| (v, mu0 * (-v / vs).exp())).collect()
    }

    #[test]
    fn fit_recovers_exact_synthetic_data() {
        let speeds: Vec<f64> = (0..=15).map(|k| 10.0 * k as f64).collect();
        let pts = synthetic(0.83, 64.0, &speeds);
        let fit = fit_inverted_stribeck(&pts, None).unwrap();
        assert!((fit.mu0 - 0.83).abs() < 1e-12, "{fit:?}");
        assert!((fit.vs_kmh - 64.0).abs() < 1e-9, "{fit:?}");
        assert!(fit.rms < 1e-14, "{fit:?}");
        assert_eq!(fit.n, 16);
        assert!(!fit.vs_fixed);
        // Two points determine the law exactly (n = p: no standard errors).
        let two = fit_inverted_stribeck(&synthetic(0.6, 90.0, &[20.0, 120.0]), None).unwrap();
        assert!((two.mu0 - 0.6).abs() < 1e-12 && (two.vs_kmh - 90.0).abs() < 1e-9, "{two:?}");
        assert_eq!((two.mu0_se, two.vs_se_kmh), (None, None));
    }

    #[test]
    fn fit_recovers_noisy_synthetic_data_within_its_standard_errors() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let sigma = 0.01;
        let pts: Vec<(f64, f64)> = (0..60)
            .map(|k| {
                let v = 2.5 * k as f64;
                // Uniform noise of standard deviation σ.
                let noise = sigma * 3f64.sqrt() * (2.0 * rng.random::<f64>() - 1.0);
                (v, 0.7 * (-v / 80.0).exp() + noise)
            })
            .collect();
        let fit = fit_inverted_stribeck(&pts, None).unwrap();
        let (se_mu, se_vs) = (fit.mu0_se.unwrap(), fit.vs_se_kmh.unwrap());
        assert!((fit.mu0 - 0.7).abs() < 4.0 * se_mu, "{fit:?}");
        assert!((fit.vs_kmh - 80.0).abs() < 4.0 * se_vs, "{fit:?}");
        assert!((fit.mu0 - 0.7).abs() < 0.02 && (fit.vs_kmh - 80.0).abs() < 6.0, "{fit:?}");
        // The residual RMS is the noise level.
        assert!((fit.rms - sigma).abs() < 0.3 * sigma, "{fit:?}");
        // Least squares: no nearby (μ0, V_s) has a smaller sum of squares.
        let s = |m: f64, vs: f64| sse(&pts, m, 1.0 / vs);
        let best = s(fit.mu0, fit.vs_kmh);
        for (dm, dv) in [(1e-4, 0.0), (-1e-4, 0.0), (0.0, 0.05), (0.0, -0.05), (1e-4, -0.05), (-1e-4, 0.05)] {
            assert!(s(fit.mu0 + dm, fit.vs_kmh + dv) > best, "{dm} {dv}");
        }
        assert!(fit.iterations >= 1);
    }

    #[test]
    fn fit_with_vs_fixed_has_the_closed_form() {
        let speeds = [30.0, 60.0, 90.0, 120.0];
        let pts = synthetic(0.55, 80.0, &speeds);
        let fit = fit_inverted_stribeck(&pts, Some(80.0)).unwrap();
        assert!((fit.mu0 - 0.55).abs() < 1e-14 && fit.vs_fixed && fit.vs_kmh == 80.0, "{fit:?}");
        assert_eq!(fit.iterations, 0);
        // With a different V_s: μ0 = Σ f g / Σ g², and the residuals are orthogonal to g.
        let fit = fit_inverted_stribeck(&pts, Some(50.0)).unwrap();
        let g: Vec<f64> = speeds.iter().map(|v| (-v / 50.0f64).exp()).collect();
        let dot: f64 = pts.iter().zip(&g).map(|(p, g)| (p.1 - fit.mu0 * g) * g).sum();
        assert!(dot.abs() < 1e-15, "{dot}");
        assert!(fit.rms > 1e-3);
        // One point is enough for one parameter: μ0 = f·e^{V/V_s}.
        let one = fit_inverted_stribeck(&[(100.0, 0.2)], Some(80.0)).unwrap();
        assert!((one.mu0 - 0.2 * 1.25f64.exp()).abs() < 1e-14 && one.rms < 1e-15);
    }

    #[test]
    fn fit_refuses_bad_data() {
        assert_eq!(fit_inverted_stribeck(&[(10.0, 0.5)], None), Err(FrictionError::TooFewPoints { n: 1, params: 2 }));
        assert_eq!(fit_inverted_stribeck(&[], Some(80.0)), Err(FrictionError::TooFewPoints { n: 0, params: 1 }));
        let e = fit_inverted_stribeck(&[(10.0, 0.5), (20.0, 0.0)], None).unwrap_err();
        assert!(matches!(e, FrictionError::BadPoint { index: 2, .. }), "{e:?}");
        let e = fit_inverted_stribeck(&[(10.0, 0.5), (20.0, -0.1)], None).unwrap_err();
        assert!(e.to_string().contains("positive"), "{e}");
        let e = fit_inverted_stribeck(&[(f64::NAN, 0.5), (20.0, 0.4)], None).unwrap_err();
        assert!(matches!(e, FrictionError::BadPoint { index: 1, .. }), "{e:?}");
        let e = fit_inverted_stribeck(&[(10.0, f64::INFINITY), (20.0, 0.4)], None).unwrap_err();
        assert!(matches!(e, FrictionError::BadPoint { index: 1, .. }), "{e:?}");
        let e = fit_inverted_stribeck(&[(-10.0, 0.5), (20.0, 0.4)], None).unwrap_err();
        assert!(matches!(e, FrictionError::BadPoint { index: 1, .. }), "{e:?}");
        let e = fit_inverted_stribeck(&[(50.0, 0.5), (50.0, 0.4)], None).unwrap_err();
        assert!(matches!(e, FrictionError::OneSpeed { .. }), "{e:?}");
        // Grip rising with speed: no decaying law fits.
        let e = fit_inverted_stribeck(&[(20.0, 0.3), (60.0, 0.4), (100.0, 0.5)], None).unwrap_err();
        assert!(matches!(e, FrictionError::NotDecaying { .. }), "{e:?}");
        let e = fit_inverted_stribeck(&[(20.0, 0.3)], Some(0.0)).unwrap_err();
        assert!(matches!(e, FrictionError::BadConstant { key: "vs_kmh", .. }), "{e:?}");
    }
}
