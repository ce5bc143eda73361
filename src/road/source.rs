//! The road source of a model: every road parameter of an FMU, in one place
//! (shared by the vehicle models; the interface agreed in
//! `notes/road_source_api.md`).
//!
//! A model that embeds a [`RoadConfig`] implements [`HasRoad`] and calls
//! [`add_parameters`] from its `Model::table()`; its `initialize` calls
//! [`RoadConfig::check`] and [`RoadConfig::build`] (once: rebuild only when
//! the configuration changed), and its `save_state`/`load_state` call
//! [`RoadConfig::save`]/[`RoadConfig::load`]. The built road is an immutable
//! [`BuiltRoad`] shared by `Arc` (FMU states and clones share it).
//!
//! # Parameters (SI units; start value = default)
//!
//! All `fixed`, except in Tatra815 and Mis2 ([`HasRoad::TUNABLE_ROAD`]) the class and the
//! surface's geometry ([`TUNABLE`]: `road.iso.class`, `road.iso.s0`, every `road.surface.*`
//! but `frictionScale`), which are `tunable`: set while stepping, the new road replaces the
//! old one ahead of the vehicle at the next step ([`RoadChange`], [`BuiltRoad::spliced`],
//! [`RoadConfig::check_change`]; docs/roads.md, "Changing the road while stepping").
//!
//! | name | type | unit | default | meaning |
//! |---|---|---|---|---|
//! | `road.source` | Enumeration `RoadSource` | – | `inputs` | `inputs`: the model's road inputs; `iso8608`, `surface`, `file`: a road inside the FMU |
//! | `road.iso.class` | Enumeration `RoadClass` | – | `C` | ISO 8608 class A…H: S(Ω0) = the class's geometric mean 1e-6·4^k |
//! | `road.iso.s0` | Real ≥ 0 | m2/(rad/m) | 0 | S(Ω0) at Ω0 = 1 rad/m; 0 = take the class's |
//! | `road.iso.waviness` | Real [0, 10] | 1 | 2 | waviness w of S(Ω) = S(Ω0)(Ω/Ω0)^−w |
//! | `road.iso.seed` | Integer ≥ 0 | – | 1 | seed of the ChaCha20 phase stream ([`super::iso8608`]) |
//! | `road.iso.correlation` | Real [−1, 1] | 1 | 0 | R: z_right = R·z_left + √(1−R²)·z_indep |
//! | `road.iso.coherenceWaveNumber` | Real ≥ 0 | rad/m | 0 | Ω_c of the wave-number dependent coherence γ(Ω) = exp(−Ω/Ω_c) instead of R; 0 = constant R |
//! | `road.iso.length` | Real ≥ 1 | m | 102.4 | profile length (period) N·Δx, N = round(length/dx) |
//! | `road.iso.dx` | Real ≥ 1e-4 | m | 0.01 | sample spacing Δx |
//! | `road.iso.nMin` | Real ≥ 0 | 1/m | 0 | lower band limit [cycle/m], 0 = none |
//! | `road.iso.nMax` | Real ≥ 0 | 1/m | 0 | upper band limit [cycle/m], 0 = none (the grid's N/2 − 1) |
//! | `road.iso.contactLength` | Real ≥ 0 | m | 0 | tyre contact-length filter (moving average), 0 = point contact |
//! | `road.surface.type` | Enumeration `SurfaceType` | – | `step` | flat, step, rampUp, rampDown, plank, potHole, roof, sine, sineSweep, stochasticUneven |
//! | `road.surface.height` | Real | m | 0.02 | step/ramp/plank/roof height, pot-hole depth, sine amplitude |
//! | `road.surface.length` | Real ≥ 1e-3 | m | 0.5 | plank/pot-hole/roof length, sweep length |
//! | `road.surface.start` | Real | m | 10 | start x0 of the obstacle (edge of a step) |
//! | `road.surface.offset` | Real | m | 0 | height offset added everywhere |
//! | `road.surface.slope` | Real ≥ 1e-4 | 1 | 0.1 | ramp slope |dz/dx| (rampUp rises, rampDown falls) |
//! | `road.surface.bevel` | Real ≥ 0 | m | 0 | plank edge (bevel) length, 0 = vertical edges |
//! | `road.surface.wavelength` | Real ≥ 1e-3 | m | 2 | sine wave length; sweep start wave length |
//! | `road.surface.wavelengthEnd` | Real ≥ 1e-3 | m | 0.5 | sweep end wave length |
//! | `road.surface.waves` | Real ≥ 0 | 1 | 0 | number of sine waves, 0 = endless |
//! | `road.surface.frictionScale` | Real ≥ 0 | 1 | 1 | friction scale μ_s of the surface |
//! | `road.surface.tracks` | Enumeration `SurfaceTracks` | – | `both` | which tracks carry the surface (the other is flat at the offset) |
//! | `road.surface.unevenness` | Real [0, 1] | 1 | 0.1 | stochasticUneven: share i of the road covered by defects |
//! | `road.surface.defectDepth` | Real ≥ 0 | m | 0.03 | stochasticUneven: path_const, the largest defect depth/height |
//! | `road.surface.correlation` | Real [0, 1] | 1 | 0 | stochasticUneven: share of 2 m segments where the right track repeats the left's defects |
//! | `road.surface.unevenLength` | Real [1, 1e6] | m | 1000 | stochasticUneven: length of the uneven section from `road.surface.start` |
//! | `road.surface.seed` | Integer ≥ 0 | – | 1 | stochasticUneven: seed of the ChaCha20 defect stream |
//! | `road.surface.unevenBase` | Enumeration `UnevenBase` | – | `flat` | stochasticUneven: base profile, flat or ISO 8608 class A…H |
//! | `road.file` | String | – | "" | CSV (`x,z` or `x,z_left,z_right`) or OpenCRG `.crg` file; relative to the FMU's `resources` folder unless absolute |
//! | `road.file.vLeft` | Real | m | 0.98 | OpenCRG: lateral position v of the left track (v > 0 is left) |
//! | `road.file.vRight` | Real | m | −0.98 | OpenCRG: lateral position v of the right track |
//! | `road.file.contactLength` | Real ≥ 0 | m | 0 | tyre contact-length filter of the file's profile (moving average, exact: [`Averaged`]), 0 = point contact |
//!
//! Single values are checked where they are set (the table's min/max); the
//! rules across parameters in [`RoadConfig::check`] (at
//! fmi2ExitInitializationMode): N = round(length/dx) in [4, 10⁸], nMax > nMin,
//! 2·bevel ≤ plank length, a non-empty `road.file` for the `file` source.
//!
//! # Lookup
//! [`BuiltRoad::z`] is the height of a track at x; [`BuiltRoad::slope`] its
//! derivative ∂z/∂x (for the road's vertical velocity U̇ = v·∂z/∂x).
//! * `iso8608`: the generated [`Profile`] (two tracks), linear between the
//!   samples and **periodic** with period N·Δx (as in "Dynamic load on pavement — numerical
//!   analysis": the profile is periodic, wrapped; docs/roads.md, "Roads inside the FMUs"); x = 0 is sample 0.
//! * `surface`: the defining formula of [`Surface::height`] (exact, no sampling).
//! * `file`: the file's points, linear between them, the end values held
//!   beyond the ends (a one-track file gives the same height on both tracks);
//!   with `road.file.contactLength` L > 0 the moving average of that over L
//!   centred on x, and its slope, exactly ([`Averaged`]).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::file::{read_crg, read_csv, Averaged, Measured};
use super::iso8608::{generate, RoadClass, RoadSpec};
use super::surface::{Surface, SurfaceKind, Uneven};
use super::{Profile, Track};
use crate::model::{EnumType, GetReal, Model, RealBuilder, SetReal, StateReader, StateWriter, Table, Variability};

/// Where the road heights under the tyres come from (parameter `road.source`).
/// Items, in this order: inputs, iso8608, surface, file.
pub static ROAD_SOURCE: EnumType = EnumType {
    name: "RoadSource",
    description: "Source of the road heights under the tyres",
    items: &[
        ("inputs", "The model's road-height inputs give the road under each tyre"),
        ("iso8608", "ISO 8608 random profile generated inside the FMU (road.iso.*), two tracks, periodic"),
        ("surface", "Deterministic surface inside the FMU (road.surface.*)"),
        ("file", "Measured profile read from road.file (CSV or OpenCRG .crg)"),
    ],
};

/// ISO 8608 road class (parameter `road.iso.class`).
pub static ROAD_CLASS: EnumType = EnumType {
    name: "RoadClass",
    description: "ISO 8608 road class (S(1 rad/m) = geometric mean 1e-6*4^k m2/(rad/m), A: k = 0)",
    items: &[
        ("A", "S(Omega0) = 1e-6 m2/(rad/m)"),
        ("B", "S(Omega0) = 4e-6 m2/(rad/m)"),
        ("C", "S(Omega0) = 16e-6 m2/(rad/m)"),
        ("D", "S(Omega0) = 64e-6 m2/(rad/m)"),
        ("E", "S(Omega0) = 256e-6 m2/(rad/m)"),
        ("F", "S(Omega0) = 1024e-6 m2/(rad/m)"),
        ("G", "S(Omega0) = 4096e-6 m2/(rad/m)"),
        ("H", "S(Omega0) = 16384e-6 m2/(rad/m)"),
    ],
};

/// Deterministic surface type (parameter `road.surface.type`, docs/roads.md, "Deterministic surfaces").
pub static SURFACE_TYPE: EnumType = EnumType {
    name: "SurfaceType",
    description: "Deterministic road surface (docs/roads.md, Deterministic surfaces)",
    items: &[
        ("flat", "z = offset"),
        ("step", "z = height for x >= start (vertical edge)"),
        ("rampUp", "inclined plane rising with road.surface.slope from start until road.surface.height"),
        ("rampDown", "inclined plane falling with road.surface.slope from start until -road.surface.height"),
        ("plank", "rectangular bump of height and length, bevelled edges of road.surface.bevel"),
        ("potHole", "rectangular hole of depth road.surface.height and length"),
        ("roof", "triangular obstacle of height and length"),
        ("sine", "z = height*sin(2*pi*(x - start)/wavelength) for x >= start (road.surface.waves waves, 0 = endless)"),
        ("sineSweep", "sine of amplitude height, wave length from wavelength to wavelengthEnd over length"),
        (
            "stochasticUneven",
            "pot-holes and bumps covering a share road.surface.unevenness of the road (depth up to road.surface.defectDepth)",
        ),
    ],
};

/// Base profile under the defects of the stochastic-uneven surface
/// (parameter `road.surface.unevenBase`): flat, or an ISO 8608 class.
pub static UNEVEN_BASE: EnumType = EnumType {
    name: "UnevenBase",
    description: "Base profile under the defects of the stochastic-uneven surface",
    items: &[
        ("flat", "Flat base (z = offset)"),
        ("A", "ISO 8608 class A"),
        ("B", "ISO 8608 class B"),
        ("C", "ISO 8608 class C"),
        ("D", "ISO 8608 class D"),
        ("E", "ISO 8608 class E"),
        ("F", "ISO 8608 class F"),
        ("G", "ISO 8608 class G"),
        ("H", "ISO 8608 class H"),
    ],
};

/// Which tracks carry a deterministic surface (parameter `road.surface.tracks`).
pub static SURFACE_TRACKS: EnumType = EnumType {
    name: "SurfaceTracks",
    description: "Tracks that carry the deterministic surface (the other one is flat at the offset)",
    items: &[("both", "Both tracks"), ("left", "Left track only"), ("right", "Right track only")],
};

/// The road source as a Rust enum (item k of [`ROAD_SOURCE`] is value k + 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// The model's inputs.
    Inputs,
    /// ISO 8608 random profile.
    Iso8608,
    /// Deterministic surface.
    Surface,
    /// Measured file.
    File,
}

pub use super::iso8608::MAX_SAMPLES;

/// Smallest sample spacing of a road (`road.iso.dx`, Mis2's `road.grid.dx`):
/// 0.1 mm, ten times finer than a profilometer's 1 mm; a finer grid only
/// costs memory and time (N = length/dx samples).
pub const MIN_DX: f64 = 1e-4;

/// Smallest length of an obstacle or a wave (`road.surface.length`,
/// `wavelength`, `wavelengthEnd`): 1 mm.
pub const MIN_LENGTH: f64 = 1e-3;

/// `road.iso.*`.
#[derive(Clone, Debug, PartialEq)]
pub struct IsoConfig {
    /// `road.iso.class`: item of [`ROAD_CLASS`] (1 = A).
    pub class: i32,
    /// `road.iso.s0` [m²/(rad/m)]; 0 = the class's geometric mean.
    pub s0: f64,
    /// `road.iso.waviness`.
    pub waviness: f64,
    /// `road.iso.seed` (≥ 0).
    pub seed: i32,
    /// `road.iso.correlation` R in [−1, 1].
    pub correlation: f64,
    /// `road.iso.length` [m].
    pub length: f64,
    /// `road.iso.dx` [m].
    pub dx: f64,
    /// `road.iso.nMin` [cycle/m], 0 = none.
    pub n_min: f64,
    /// `road.iso.nMax` [cycle/m], 0 = none.
    pub n_max: f64,
    /// `road.iso.contactLength` [m], 0 = point contact.
    pub contact_length: f64,
    /// `road.iso.coherenceWaveNumber` Ω_c [rad/m], 0 = the constant correlation R.
    pub coherence_wavenumber: f64,
}

/// `road.surface.*`.
#[derive(Clone, Debug, PartialEq)]
pub struct SurfaceConfig {
    /// `road.surface.type`: item of [`SURFACE_TYPE`].
    pub kind: i32,
    /// `road.surface.height` [m].
    pub height: f64,
    /// `road.surface.length` [m].
    pub length: f64,
    /// `road.surface.start` [m].
    pub start: f64,
    /// `road.surface.offset` [m].
    pub offset: f64,
    /// `road.surface.slope` (> 0).
    pub slope: f64,
    /// `road.surface.bevel` [m], 0 = none.
    pub bevel: f64,
    /// `road.surface.wavelength` [m].
    pub wavelength: f64,
    /// `road.surface.wavelengthEnd` [m].
    pub wavelength_end: f64,
    /// `road.surface.waves`, 0 = endless.
    pub waves: f64,
    /// `road.surface.frictionScale`.
    pub friction_scale: f64,
    /// `road.surface.tracks`: item of [`SURFACE_TRACKS`].
    pub tracks: i32,
}

/// `road.surface.*` of the stochastic-uneven surface (`road.surface.type =
/// stochasticUneven`, [`super::surface::Uneven`]).
#[derive(Clone, Debug, PartialEq)]
pub struct UnevenConfig {
    /// `road.surface.unevenness`: share i of the road covered by defects, [0, 1].
    pub unevenness: f64,
    /// `road.surface.defectDepth`: path_const, the largest depth/height [m].
    pub defect_depth: f64,
    /// `road.surface.correlation`: correlation of the tracks' defects, [0, 1].
    pub correlation: f64,
    /// `road.surface.unevenLength`: length of the uneven section from `road.surface.start` [m].
    pub length: f64,
    /// `road.surface.seed` (≥ 0).
    pub seed: i32,
    /// `road.surface.unevenBase`: item of [`UNEVEN_BASE`] (1 = flat).
    pub base: i32,
}

impl Default for UnevenConfig {
    fn default() -> Self {
        UnevenConfig { unevenness: 0.1, defect_depth: 0.03, correlation: 0.0, length: 1000.0, seed: 1, base: 1 }
    }
}

/// `road.file*`.
#[derive(Clone, Debug, PartialEq)]
pub struct FileConfig {
    /// `road.file`: path, absolute or relative to the resources folder.
    pub path: String,
    /// `road.file.vLeft` [m] (OpenCRG only).
    pub v_left: f64,
    /// `road.file.vRight` [m] (OpenCRG only).
    pub v_right: f64,
    /// `road.file.contactLength` [m], 0 = point contact.
    pub contact_length: f64,
}

/// Every road parameter of a model (plain data; `Default` = the documented defaults).
#[derive(Clone, Debug, PartialEq)]
pub struct RoadConfig {
    /// `road.source`: item of [`ROAD_SOURCE`] (1 = inputs).
    pub source: i32,
    /// The ISO 8608 generator's parameters.
    pub iso: IsoConfig,
    /// The deterministic surface's parameters.
    pub surface: SurfaceConfig,
    /// The measured file.
    pub file: FileConfig,
    /// The stochastic-uneven surface's parameters.
    pub uneven: UnevenConfig,
}

impl Default for RoadConfig {
    fn default() -> Self {
        RoadConfig {
            source: 1,
            iso: IsoConfig {
                class: 3,
                s0: 0.0,
                waviness: 2.0,
                seed: 1,
                correlation: 0.0,
                length: 102.4,
                dx: 0.01,
                n_min: 0.0,
                n_max: 0.0,
                contact_length: 0.0,
                coherence_wavenumber: 0.0,
            },
            surface: SurfaceConfig {
                kind: 2,
                height: 0.02,
                length: 0.5,
                start: 10.0,
                offset: 0.0,
                slope: 0.1,
                bevel: 0.0,
                wavelength: 2.0,
                wavelength_end: 0.5,
                waves: 0.0,
                friction_scale: 1.0,
                tracks: 1,
            },
            file: FileConfig { path: String::new(), v_left: 0.98, v_right: -0.98, contact_length: 0.0 },
            uneven: UnevenConfig::default(),
        }
    }
}

/// A model that carries a [`RoadConfig`].
pub trait HasRoad {
    /// The road parameters.
    fn road(&self) -> &RoadConfig;
    /// The road parameters, for the setters.
    fn road_mut(&mut self) -> &mut RoadConfig;
    /// Called after a road parameter was set (e.g. to mark derived data stale).
    fn road_changed(&mut self) {}
    /// True for a model whose road class and surface are tunable ([`TUNABLE`]: the road
    /// changes ahead of the vehicle, [`RoadChange`]); false keeps every `road.*` fixed.
    const TUNABLE_ROAD: bool = false;
    /// Called after a tunable road parameter ([`TUNABLE`]) was set; by default the same as
    /// [`HasRoad::road_changed`]. A model with [`HasRoad::TUNABLE_ROAD`] marks the change to be
    /// applied at the next step (ahead of the vehicle) instead.
    fn road_tuned(&mut self) {
        self.road_changed();
    }
}

/// Adds every `road.*` parameter (the table in the module documentation) to
/// a model's variable table, `road.source` first.
pub fn add_parameters<M: Model + HasRoad>(t: &mut Table<M>) {
    use Variability::Fixed;
    let d = RoadConfig::default();
    t.enumeration("road.source", "Source of the road heights under the tyres", &ROAD_SOURCE, |m: &M, _| {
        m.road().source
    })
    .parameter(Fixed)
    .start_int(d.source, |m: &mut M, _, v| {
        m.road_mut().source = v;
        m.road_changed();
    });
    // ISO 8608.
    let tun = if M::TUNABLE_ROAD { Variability::Tunable } else { Fixed };
    t.enumeration("road.iso.class", "ISO 8608 road class (source iso8608)", &ROAD_CLASS, |m: &M, _| m.road().iso.class)
        .parameter(tun)
        .start_int(d.iso.class, |m: &mut M, _, v| {
            m.road_mut().iso.class = v;
            m.road_tuned();
        });
    t.integer("road.iso.seed", "Seed of the ChaCha20 random phase stream", |m: &M, _| m.road().iso.seed)
        .parameter(Fixed)
        .start_int(d.iso.seed, |m: &mut M, _, v| {
            m.road_mut().iso.seed = v;
            m.road_changed();
        })
        .int_range(0, i32::MAX);
    let iso_rows: [Row; 9] = [
        ("s0", "PSD S(Omega0) at Omega0 = 1 rad/m (0 = the class's geometric mean)", "m2/(rad/m)", Bound::NonNegative),
        ("waviness", "Waviness w of S(Omega) = S(Omega0)*(Omega/Omega0)^-w", "1", Bound::Range(0.0, 10.0)),
        (
            "correlation",
            "Correlation R of the right track with the left: z_right = R*z_left + sqrt(1 - R^2)*z_indep",
            "1",
            Bound::Range(-1.0, 1.0),
        ),
        (
            "length",
            "Profile length N*dx (the period of the periodic profile; >= 1 m, N = length/dx <= 1e8 samples)",
            "m",
            Bound::AtLeast(1.0),
        ),
        (
            "dx",
            "Sample spacing dx of the generated profile (>= 0.1 mm: finer than any measured road; N = length/dx <= 1e8)",
            "m",
            Bound::AtLeast(MIN_DX),
        ),
        ("nMin", "Lower band limit in cycle/m (0 = none)", "1/m", Bound::NonNegative),
        ("nMax", "Upper band limit in cycle/m (0 = none: the grid's limit)", "1/m", Bound::NonNegative),
        (
            "contactLength",
            "Tyre contact-length filter: moving average over this length (0 = point contact)",
            "m",
            Bound::NonNegative,
        ),
        (
            "coherenceWaveNumber",
            "Wave-number dependent coherence gamma = exp(-Omega/Omegac) of the tracks instead of R (0 = constant R)",
            "rad/m",
            Bound::NonNegative,
        ),
    ];
    real_rows(
        t,
        "road.iso",
        &iso_rows,
        |i| if i == 0 { tun } else { Fixed },
        |i| *iso_field(&d.iso, i),
        |m: &M, i| *iso_field(&m.road().iso, i),
        |m: &mut M, i, v| {
            *iso_field_mut(&mut m.road_mut().iso, i) = v;
            if i == 0 {
                m.road_tuned();
            } else {
                m.road_changed();
            }
        },
    );
    // Deterministic surface.
    t.enumeration("road.surface.type", "Deterministic surface type (source surface)", &SURFACE_TYPE, |m: &M, _| {
        m.road().surface.kind
    })
    .parameter(tun)
    .start_int(d.surface.kind, |m: &mut M, _, v| {
        m.road_mut().surface.kind = v;
        m.road_tuned();
    });
    let rows: [Row; 10] = [
        ("height", "Height of step, ramp, plank and roof; depth of the pot-hole; sine amplitude", "m", Bound::Free),
        (
            "length",
            "Length of plank, pot-hole and roof; length of the sine sweep (>= 1 mm)",
            "m",
            Bound::AtLeast(MIN_LENGTH),
        ),
        ("start", "Start x0 of the obstacle (the edge of a step)", "m", Bound::Free),
        ("offset", "Height offset of the surface", "m", Bound::Free),
        ("slope", "Ramp slope |dz/dx| (>= 1e-4: a flatter ramp is a flat road)", "1", Bound::AtLeast(1e-4)),
        ("bevel", "Plank edge (bevel) length (0 = vertical edges)", "m", Bound::NonNegative),
        ("wavelength", "Sine wave length; start wave length of the sweep (>= 1 mm)", "m", Bound::AtLeast(MIN_LENGTH)),
        ("wavelengthEnd", "End wave length of the sine sweep (>= 1 mm)", "m", Bound::AtLeast(MIN_LENGTH)),
        ("waves", "Number of sine waves (0 = endless)", "1", Bound::NonNegative),
        ("frictionScale", "Friction scale factor mu_s of the surface", "1", Bound::NonNegative),
    ];
    // Every geometric row is tunable; frictionScale (the last) is not.
    real_rows(
        t,
        "road.surface",
        &rows,
        |i| if i == FRICTION_FIELD { Fixed } else { tun },
        |i| *surface_field(&d.surface, i),
        |m: &M, i| *surface_field(&m.road().surface, i),
        |m: &mut M, i, v| {
            *surface_field_mut(&mut m.road_mut().surface, i) = v;
            if i == FRICTION_FIELD {
                m.road_changed();
            } else {
                m.road_tuned();
            }
        },
    );
    t.enumeration(
        "road.surface.tracks",
        "Tracks that carry the surface (the other is flat at the offset)",
        &SURFACE_TRACKS,
        |m: &M, _| m.road().surface.tracks,
    )
    .parameter(tun)
    .start_int(d.surface.tracks, |m: &mut M, _, v| {
        m.road_mut().surface.tracks = v;
        m.road_tuned();
    });
    // Measured file.
    t.string(
        "road.file",
        "Road profile file (CSV x,z or x,z_left,z_right; or OpenCRG .crg), absolute or relative to the FMU's resources folder",
        |m: &M, _| m.road().file.path.clone(),
    )
    .parameter(Fixed)
    .start_str("", |m: &mut M, _, v| {
        m.road_mut().file.path = v.to_string();
        m.road_changed();
    });
    t.real("road.file.vLeft", "OpenCRG: lateral position v of the left track (v > 0 is left)", "m", |m: &M, _| {
        m.road().file.v_left
    })
    .parameter(Fixed, d.file.v_left, |m: &mut M, _, v| {
        m.road_mut().file.v_left = v;
        m.road_changed();
    });
    t.real("road.file.vRight", "OpenCRG: lateral position v of the right track", "m", |m: &M, _| m.road().file.v_right)
        .parameter(Fixed, d.file.v_right, |m: &mut M, _, v| {
            m.road_mut().file.v_right = v;
            m.road_changed();
        });
    t.real(
        "road.file.contactLength",
        "Tyre contact-length filter of the file's profile: moving average over this length (0 = point contact)",
        "m",
        |m: &M, _| m.road().file.contact_length,
    )
    .parameter(Fixed, d.file.contact_length, |m: &mut M, _, v| {
        m.road_mut().file.contact_length = v;
        m.road_changed();
    })
    .non_negative();
    add_uneven_parameters(t);
}

/// The stochastic-uneven surface's rows (`road.surface.type = stochasticUneven`).
fn add_uneven_parameters<M: Model + HasRoad>(t: &mut Table<M>) {
    let tun = if M::TUNABLE_ROAD { Variability::Tunable } else { Variability::Fixed };
    let d = UnevenConfig::default();
    let rows: [Row; 4] = [
        (
            "unevenness",
            "Stochastic-uneven: share i of the road covered by pot-holes and bumps (0..1)",
            "1",
            Bound::Range(0.0, 1.0),
        ),
        ("defectDepth", "Stochastic-uneven: largest defect depth/height path_const", "m", Bound::NonNegative),
        (
            "correlation",
            "Stochastic-uneven: correlation of the tracks (share of 2 m segments with the same defects; 1 = equal tracks)",
            "1",
            Bound::Range(0.0, 1.0),
        ),
        (
            "unevenLength",
            "Stochastic-uneven: length of the uneven section from road.surface.start (<= 1e6 m)",
            "m",
            Bound::Range(1.0, 1e6),
        ),
    ];
    real_rows(
        t,
        "road.surface",
        &rows,
        |_| tun,
        |i| *uneven_field(&d, i),
        |m: &M, i| *uneven_field(&m.road().uneven, i),
        |m: &mut M, i, v| {
            *uneven_field_mut(&mut m.road_mut().uneven, i) = v;
            m.road_tuned();
        },
    );
    t.integer("road.surface.seed", "Stochastic-uneven: seed of the ChaCha20 defect stream", |m: &M, _| {
        m.road().uneven.seed
    })
    .parameter(tun)
    .start_int(d.seed, |m: &mut M, _, v| {
        m.road_mut().uneven.seed = v;
        m.road_tuned();
    })
    .int_range(0, i32::MAX);
    t.enumeration(
        "road.surface.unevenBase",
        "Stochastic-uneven: base profile under the defects (flat or an ISO 8608 class)",
        &UNEVEN_BASE,
        |m: &M, _| m.road().uneven.base,
    )
    .parameter(tun)
    .start_int(d.base, |m: &mut M, _, v| {
        m.road_mut().uneven.base = v;
        m.road_tuned();
    });
}

/// A Real parameter row: (name after the prefix, description, unit, range).
type Row = (&'static str, &'static str, &'static str, Bound);

/// Adds Real parameters `prefix.name` for `rows`, row i with the accessors' argument i, the
/// variability `variability(i)` and the start value `default(i)`.
fn real_rows<M>(
    t: &mut Table<M>,
    prefix: &str,
    rows: &[Row],
    variability: impl Fn(usize) -> Variability,
    default: impl Fn(usize) -> f64,
    get: GetReal<M>,
    set: SetReal<M>,
) {
    for (i, (name, text, unit, b)) in rows.iter().enumerate() {
        let row =
            t.real(format!("{prefix}.{name}"), *text, unit, get).parameter(variability(i), default(i), set).arg(i);
        b.apply(row);
    }
}

/// The range of a Real road parameter (checked where it is set).
#[derive(Clone, Copy)]
enum Bound {
    Free,
    NonNegative,
    /// min only (inclusive, as FMI's `min`): for a parameter that must be
    /// > 0, the smallest value that still makes sense physically.
    AtLeast(f64),
    Range(f64, f64),
}

impl Bound {
    fn apply<M>(self, row: RealBuilder<'_, M>) {
        match self {
            Bound::Free => row,
            Bound::NonNegative => row.non_negative(),
            Bound::AtLeast(lo) => row.min(lo),
            Bound::Range(lo, hi) => row.min(lo).max(hi),
        };
    }
}

/// `$get(c, i)` / `$get_mut(c, i)`: the i-th of the listed f64 fields of
/// `$ty` (the order of its parameter rows in [`add_parameters`]; the last one
/// for larger i).
macro_rules! indexed_fields {
    ($get:ident, $get_mut:ident, $ty:ty, [$($f:ident),+]) => {
        fn $get(c: &$ty, i: usize) -> &f64 {
            let all = [$(&c.$f),+];
            let last = all.len() - 1;
            all[i.min(last)]
        }
        fn $get_mut(c: &mut $ty, i: usize) -> &mut f64 {
            let all = [$(&mut c.$f),+];
            let last = all.len() - 1;
            all.into_iter().nth(i.min(last)).expect("index clamped to the fields")
        }
    };
}

indexed_fields!(
    iso_field,
    iso_field_mut,
    IsoConfig,
    [s0, waviness, correlation, length, dx, n_min, n_max, contact_length, coherence_wavenumber]
);
indexed_fields!(
    surface_field,
    surface_field_mut,
    SurfaceConfig,
    [height, length, start, offset, slope, bevel, wavelength, wavelength_end, waves, friction_scale]
);

indexed_fields!(uneven_field, uneven_field_mut, UnevenConfig, [unevenness, defect_depth, correlation, length]);

const ISO_FIELDS: usize = 9;
const UNEVEN_FIELDS: usize = 4;
const SURFACE_FIELDS: usize = 10;
/// Index of `frictionScale` among the surface fields (the one surface row that is not tunable).
const FRICTION_FIELD: usize = 9;

impl RoadConfig {
    /// The source as an enum (`None` for a value outside [`ROAD_SOURCE`]).
    pub fn source_kind(&self) -> Option<Source> {
        match self.source {
            1 => Some(Source::Inputs),
            2 => Some(Source::Iso8608),
            3 => Some(Source::Surface),
            4 => Some(Source::File),
            _ => None,
        }
    }

    /// True when the road is built inside the model (any source but `inputs`).
    pub fn is_internal(&self) -> bool {
        !matches!(self.source_kind(), Some(Source::Inputs))
    }

    /// The generator spec of the `iso8608` source (two tracks).
    pub fn iso_spec(&self) -> Result<RoadSpec, String> {
        let c = &self.iso;
        if !ROAD_CLASS.contains(c.class) {
            return Err(format!("road.iso.class = {} is not an item of RoadClass", c.class));
        }
        let class = RoadClass::ALL[(c.class - 1) as usize];
        let s0 = if c.s0 > 0.0 { c.s0 } else { class.s0_mean() };
        let mut spec = RoadSpec::new(s0, c.length, c.dx, c.seed.max(0) as u64).with_two_tracks(c.correlation);
        spec.waviness = c.waviness;
        spec.n_min = (c.n_min > 0.0).then_some(c.n_min);
        spec.n_max = (c.n_max > 0.0).then_some(c.n_max);
        spec.contact_length = (c.contact_length > 0.0).then_some(c.contact_length);
        spec.coherence_wavenumber = (c.coherence_wavenumber > 0.0).then_some(c.coherence_wavenumber);
        Ok(spec)
    }

    /// The deterministic surface of the `surface` source.
    pub fn surface_spec(&self) -> Result<Surface, String> {
        let s = &self.surface;
        let x0 = s.start;
        let kind = match s.kind {
            1 => SurfaceKind::Flat,
            2 => SurfaceKind::Step { height: s.height, x0 },
            3 => SurfaceKind::Ramp { slope: s.slope, height: s.height.abs(), x0 },
            4 => SurfaceKind::Ramp { slope: -s.slope, height: s.height.abs(), x0 },
            5 => {
                SurfaceKind::Plank { height: s.height, length: s.length, bevel: (s.bevel > 0.0).then_some(s.bevel), x0 }
            }
            6 => SurfaceKind::PotHole { depth: s.height, length: s.length, x0 },
            7 => SurfaceKind::Roof { height: s.height, length: s.length, x0 },
            8 => SurfaceKind::Sine {
                amplitude: s.height,
                wavelength: s.wavelength,
                x0,
                waves: (s.waves > 0.0).then_some(s.waves),
            },
            9 => SurfaceKind::SineSweep {
                amplitude: s.height,
                wl_start: s.wavelength,
                wl_end: s.wavelength_end,
                length: s.length,
                x0,
            },
            10 => SurfaceKind::StochasticUneven(Box::new(self.uneven_spec()?)),
            k => return Err(format!("road.surface.type = {k} is not an item of SurfaceType")),
        };
        let surface = Surface { kind, offset: s.offset, friction_scale: s.friction_scale };
        surface.validate().map_err(|e| format!("road.surface.*: {e}"))?;
        Ok(surface)
    }

    /// The stochastic-uneven road of `road.surface.type = stochasticUneven`
    /// (from `road.surface.start` over `road.surface.unevenLength`).
    pub fn uneven_spec(&self) -> Result<Uneven, String> {
        let u = &self.uneven;
        let base = match u.base {
            1 => None,
            k if UNEVEN_BASE.contains(k) => Some(RoadClass::ALL[(k - 2) as usize]),
            k => return Err(format!("road.surface.unevenBase = {k} is not an item of UnevenBase")),
        };
        Uneven::new(
            u.unevenness,
            u.defect_depth,
            u.seed.max(0) as u64,
            u.correlation,
            self.surface.start,
            u.length,
            base,
        )
        .map_err(|e| format!("road.surface.* (stochasticUneven): {e}"))
    }

    /// Multi-parameter rules of the active source (single values are checked
    /// where they are set). The message names the variables and values.
    pub fn check(&self) -> Result<(), String> {
        let finite = |name: &str, v: f64| -> Result<(), String> {
            if v.is_finite() {
                Ok(())
            } else {
                Err(format!("{name} = {v} is not a finite number"))
            }
        };
        match self.source_kind() {
            None => Err(format!("road.source = {} is not an item of RoadSource", self.source)),
            Some(Source::Inputs) => Ok(()),
            Some(Source::Iso8608) => {
                let c = &self.iso;
                for (n, v) in [
                    ("road.iso.s0", c.s0),
                    ("road.iso.waviness", c.waviness),
                    ("road.iso.correlation", c.correlation),
                    ("road.iso.nMin", c.n_min),
                    ("road.iso.nMax", c.n_max),
                    ("road.iso.contactLength", c.contact_length),
                    ("road.iso.coherenceWaveNumber", c.coherence_wavenumber),
                ] {
                    finite(n, v)?;
                }
                if !(c.length > 0.0 && c.length.is_finite() && c.dx > 0.0 && c.dx.is_finite()) {
                    return Err(format!(
                        "road.iso.length = {} m and road.iso.dx = {} m must both be > 0",
                        c.length, c.dx
                    ));
                }
                let n = (c.length / c.dx).round();
                if !(4.0..=MAX_SAMPLES).contains(&n) {
                    return Err(format!(
                        "road.iso.length / road.iso.dx = {} m / {} m gives N = {n} samples: N must be in [4, {MAX_SAMPLES:e}] \
                         (two tracks of N samples take 16·N bytes, {:.2} GB here, and their FFT a multiple of that)",
                        c.length,
                        c.dx,
                        16.0 * n / 1e9
                    ));
                }
                if !(-1.0..=1.0).contains(&c.correlation) {
                    return Err(format!("road.iso.correlation = {} must be in [-1, 1]", c.correlation));
                }
                if c.n_min > 0.0 && c.n_max > 0.0 && c.n_max <= c.n_min {
                    return Err(format!(
                        "road.iso.nMax = {} 1/m must be > road.iso.nMin = {} 1/m (or 0 for no limit)",
                        c.n_max, c.n_min
                    ));
                }
                self.iso_spec().map(|_| ())
            }
            Some(Source::Surface) => {
                let s = &self.surface;
                for i in 0..SURFACE_FIELDS {
                    finite("road.surface.*", *surface_field(s, i))?;
                }
                if !SURFACE_TRACKS.contains(s.tracks) {
                    return Err(format!("road.surface.tracks = {} is not an item of SurfaceTracks", s.tracks));
                }
                if s.kind == 5 && 2.0 * s.bevel > s.length {
                    return Err(format!(
                        "road.surface.bevel = {} m is too long: two bevels must fit on road.surface.length = {} m",
                        s.bevel, s.length
                    ));
                }
                if (s.kind == 3 || s.kind == 4) && s.height == 0.0 {
                    return Err("road.surface.height = 0 m: a ramp needs a height".into());
                }
                self.surface_spec().map(|_| ())
            }
            Some(Source::File) => {
                if self.file.path.trim().is_empty() {
                    return Err("road.source = file but road.file is empty: give a CSV or .crg file".into());
                }
                finite("road.file.vLeft", self.file.v_left)?;
                finite("road.file.vRight", self.file.v_right)?;
                finite("road.file.contactLength", self.file.contact_length)?;
                if self.file.contact_length < 0.0 {
                    return Err(format!("road.file.contactLength = {} m must be >= 0", self.file.contact_length));
                }
                Ok(())
            }
        }
    }

    /// The file of the `file` source: `road.file` if absolute, else joined to
    /// `resource_dir` (the FMU's resources folder, `Context::resource_dir`).
    pub fn file_path(&self, resource_dir: Option<&Path>) -> Result<PathBuf, String> {
        let p = Path::new(&self.file.path);
        if p.is_absolute() {
            return Ok(p.to_path_buf());
        }
        match resource_dir {
            Some(dir) => Ok(dir.join(p)),
            None => Err(format!(
                "road.file = \"{}\" is a relative path, but the importer gave no resources location to resolve it against; give an absolute path",
                self.file.path
            )),
        }
    }

    /// Builds the road once (at initialization): `None` for `inputs`. A
    /// relative `road.file` is resolved against `resource_dir`. Errors name
    /// the variable (e.g. the file that cannot be read, with the line of a
    /// parse error).
    pub fn build(&self, resource_dir: Option<&Path>) -> Result<Option<Arc<BuiltRoad>>, String> {
        self.check()?;
        let road = match self.source_kind() {
            None | Some(Source::Inputs) => return Ok(None),
            Some(Source::Iso8608) => {
                let spec = self.iso_spec()?;
                let p = generate(&spec).map_err(|e| format!("road.iso.*: {e}"))?;
                BuiltRoad::from_profile(p)
            }
            Some(Source::Surface) => {
                let tracks = match self.surface.tracks {
                    2 => Some(Track::Left),
                    3 => Some(Track::Right),
                    _ => None,
                };
                BuiltRoad { kind: Built::Surface { surface: self.surface_spec()?, only: tracks } }
            }
            Some(Source::File) => {
                let path = self.file_path(resource_dir)?;
                let crg = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("crg"));
                let what = |e: super::RoadError| format!("road.file = \"{}\": {e}", self.file.path);
                let m = if crg {
                    read_crg(&path).and_then(|c| c.measured(self.file.v_left, Some(self.file.v_right))).map_err(what)?
                } else {
                    read_csv(&path).map_err(what)?
                };
                match self.file.contact_length {
                    l if l > 0.0 => BuiltRoad { kind: Built::Averaged(m.averaged(l).map_err(what)?) },
                    _ => BuiltRoad { kind: Built::Measured(m) },
                }
            }
        };
        Ok(Some(Arc::new(road)))
    }

    /// Appends every road parameter to an FMU state.
    pub fn save(&self, w: &mut StateWriter) {
        w.i32(self.source);
        let c = &self.iso;
        w.i32(c.class);
        w.i32(c.seed);
        let f: Vec<f64> = (0..ISO_FIELDS).map(|i| *iso_field(c, i)).collect();
        w.f64s(&f);
        let s = &self.surface;
        w.i32(s.kind);
        w.i32(s.tracks);
        let f: Vec<f64> = (0..SURFACE_FIELDS).map(|i| *surface_field(s, i)).collect();
        w.f64s(&f);
        w.str(&self.file.path);
        w.f64(self.file.v_left);
        w.f64(self.file.v_right);
        w.f64(self.file.contact_length);
        let u = &self.uneven;
        w.i32(u.seed);
        w.i32(u.base);
        let f: Vec<f64> = (0..UNEVEN_FIELDS).map(|i| *uneven_field(u, i)).collect();
        w.f64s(&f);
    }

    /// Reads what [`RoadConfig::save`] wrote; on error `self` is unchanged.
    pub fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        let mut c = RoadConfig { source: r.i32()?, ..RoadConfig::default() };
        c.iso.class = r.i32()?;
        c.iso.seed = r.i32()?;
        let mut v = [0.0; ISO_FIELDS];
        r.f64s_into(&mut v)?;
        for (i, x) in v.iter().enumerate() {
            *iso_field_mut(&mut c.iso, i) = *x;
        }
        c.surface.kind = r.i32()?;
        c.surface.tracks = r.i32()?;
        let mut f = [0.0; SURFACE_FIELDS];
        r.f64s_into(&mut f)?;
        for (i, x) in f.iter().enumerate() {
            *surface_field_mut(&mut c.surface, i) = *x;
        }
        c.file.path = r.str()?;
        c.file.v_left = r.f64()?;
        c.file.v_right = r.f64()?;
        c.file.contact_length = r.f64()?;
        c.uneven.seed = r.i32()?;
        c.uneven.base = r.i32()?;
        let mut f = [0.0; UNEVEN_FIELDS];
        r.f64s_into(&mut f)?;
        for (i, x) in f.iter().enumerate() {
            *uneven_field_mut(&mut c.uneven, i) = *x;
        }
        *self = c;
        Ok(())
    }
}

#[derive(Debug, Clone)]
enum Built {
    Profile(Profile),
    Surface {
        surface: Surface,
        only: Option<Track>,
    },
    Measured(Measured),
    /// A measured profile through the contact-length filter.
    Averaged(Averaged),
    /// A road changed ahead of the vehicle ([`BuiltRoad::spliced`]).
    Spliced(Box<Splice>),
}

/// The old road up to x_s, the new one from x_s + L on, the raised-cosine blend between.
#[derive(Debug, Clone)]
struct Splice {
    old: Arc<BuiltRoad>,
    new: Arc<BuiltRoad>,
    xs: f64,
    blend: f64,
}

impl Splice {
    #[inline]
    fn z_slope(&self, track: Track, x: f64) -> (f64, f64) {
        if x < self.xs {
            return self.old.z_slope(track, x);
        }
        let (zn, sn) = self.new.z_slope(track, x);
        let u = (x - self.xs) / self.blend;
        if u >= 1.0 {
            return (zn, sn);
        }
        let (zo, so) = self.old.z_slope(track, x);
        let (w, dw) = blend_weight(u);
        (zo + w * (zn - zo), so + w * (sn - so) + dw / self.blend * (zn - zo))
    }
}

/// An immutable road: height and slope of either track at any x [m]
/// (one-track roads give the same for both). See the module documentation
/// for the lookup rules of each source.
#[derive(Debug, Clone)]
pub struct BuiltRoad {
    kind: Built,
}

impl BuiltRoad {
    /// A road from a sampled profile (periodic if the profile is).
    pub fn from_profile(p: Profile) -> BuiltRoad {
        BuiltRoad { kind: Built::Profile(p) }
    }

    /// The road `old` changed to `new` ahead of x_s = `xs` [m] with a blend of length
    /// L = `blend` [m] (> 0; docs/roads.md, "Changing the road while stepping"):
    ///
    /// ```text
    /// z(x) = z_old(x)                                  x < x_s
    ///      = z_old(x) + w(u)·(z_new(x) − z_old(x))     x_s ≤ x < x_s + L,  u = (x − x_s)/L
    ///      = z_new(x)                                  x ≥ x_s + L
    /// w(u) = (1 − cos πu)/2   (raised cosine: w = w' = 0 at u = 0, w = 1, w' = 0 at u = 1)
    /// ∂z/∂x = ∂z_old/∂x + w·(∂z_new/∂x − ∂z_old/∂x) + (w'(u)/L)·(z_new − z_old)
    /// ```
    ///
    /// The join is C¹ in the weight: it adds no step and no kink of its own (where both roads
    /// are continuous, so is z; where both are C¹, so is z). Behind x_s the lookup is the old
    /// road's, bit for bit. `old` may itself be spliced: repeated changes stack.
    pub fn spliced(old: Arc<BuiltRoad>, new: Arc<BuiltRoad>, xs: f64, blend: f64) -> BuiltRoad {
        BuiltRoad { kind: Built::Spliced(Box::new(Splice { old, new, xs, blend })) }
    }

    /// Height of `track` at `x` [m].
    #[inline]
    pub fn z(&self, track: Track, x: f64) -> f64 {
        match &self.kind {
            Built::Profile(p) => p.height(track, x),
            Built::Surface { surface, only } => match only {
                Some(t) if *t != track => surface.offset,
                _ => surface.height(track, x),
            },
            Built::Measured(m) => m.height(track, x),
            Built::Averaged(a) => a.height_slope(track, x).0,
            Built::Spliced(s) => s.z_slope(track, x).0,
        }
    }

    /// Slope ∂z/∂x of `track` at `x` (of the same interpolation as [`BuiltRoad::z`]).
    #[inline]
    pub fn slope(&self, track: Track, x: f64) -> f64 {
        match &self.kind {
            Built::Profile(p) => p.slope(track, x),
            Built::Surface { surface, only } => match only {
                Some(t) if *t != track => 0.0,
                _ => surface.slope(track, x),
            },
            Built::Measured(m) => m.slope(track, x),
            Built::Averaged(a) => a.height_slope(track, x).1,
            Built::Spliced(s) => s.z_slope(track, x).1,
        }
    }

    /// [`BuiltRoad::z`] and [`BuiltRoad::slope`] in one lookup.
    #[inline]
    pub fn z_slope(&self, track: Track, x: f64) -> (f64, f64) {
        match &self.kind {
            Built::Profile(p) => p.height_slope(track, x),
            Built::Measured(m) => m.height_slope(track, x),
            Built::Averaged(a) => a.height_slope(track, x),
            Built::Spliced(s) => s.z_slope(track, x),
            _ => (self.z(track, x), self.slope(track, x)),
        }
    }

    /// Friction scale μ_s at x (1 except on a deterministic surface).
    pub fn friction_scale(&self, x: f64) -> f64 {
        match &self.kind {
            Built::Surface { surface, .. } => surface.friction_scale(x),
            Built::Spliced(s) if x < s.xs => s.old.friction_scale(x),
            Built::Spliced(s) => s.new.friction_scale(x),
            _ => 1.0,
        }
    }

    /// The sampled profile of an `iso8608` road (None once the road was changed while stepping).
    pub fn profile(&self) -> Option<&Profile> {
        match &self.kind {
            Built::Profile(p) => Some(p),
            _ => None,
        }
    }
}

/// The road parameters that are tunable in a model with [`HasRoad::TUNABLE_ROAD`] (Tatra815,
/// Mis2): the class and the surface's geometry. Every other `road.*` stays fixed
/// (`road.surface.frictionScale` too).
pub const TUNABLE: [&str; 19] = [
    "road.iso.class",
    "road.iso.s0",
    "road.surface.type",
    "road.surface.height",
    "road.surface.length",
    "road.surface.start",
    "road.surface.offset",
    "road.surface.slope",
    "road.surface.bevel",
    "road.surface.wavelength",
    "road.surface.wavelengthEnd",
    "road.surface.waves",
    "road.surface.tracks",
    "road.surface.unevenness",
    "road.surface.defectDepth",
    "road.surface.correlation",
    "road.surface.unevenLength",
    "road.surface.seed",
    "road.surface.unevenBase",
];

/// Distance [m] added ahead of the frontmost point a tyre can touch in a step when the road
/// changes while stepping ([`RoadChange`]): covers a speed change within the step.
pub const CHANGE_MARGIN: f64 = 0.5;
/// Length L [m] of the raised-cosine join from the old road to the new one ([`BuiltRoad::spliced`]).
pub const CHANGE_BLEND: f64 = 2.0;
/// Most road changes one FMU state carries (a bound on what a corrupt state can make us build).
const MAX_CHANGES: u64 = 1_000_000;

/// The raised-cosine weight w(u) = (1 − cos πu)/2 and dw/du = (π/2)·sin πu of
/// [`BuiltRoad::spliced`], u in [0, 1].
#[inline]
pub fn blend_weight(u: f64) -> (f64, f64) {
    let a = std::f64::consts::PI * u;
    (0.5 - 0.5 * a.cos(), 0.5 * std::f64::consts::PI * a.sin())
}

/// One change of the road while stepping: the road of `cfg` replaces the one before from
/// `xs` [m] on, joined over `blend` [m] ([`BuiltRoad::spliced`]). A model keeps the list of
/// its changes in its FMU state; the road is a deterministic function of the configuration at
/// initialization and this list.
#[derive(Clone, Debug, PartialEq)]
pub struct RoadChange {
    /// The road parameters from x_s on.
    pub cfg: RoadConfig,
    /// x_s [m]: the road behind it is the old one.
    pub xs: f64,
    /// Blend length L [m].
    pub blend: f64,
}

impl RoadChange {
    /// Appends a list of changes to an FMU state.
    pub fn save_all(list: &[RoadChange], w: &mut StateWriter) {
        w.u64(list.len() as u64);
        for c in list {
            c.cfg.save(w);
            w.f64(c.xs);
            w.f64(c.blend);
        }
    }

    /// Reads what [`RoadChange::save_all`] wrote.
    pub fn load_all(r: &mut StateReader<'_>) -> Result<Vec<RoadChange>, String> {
        let n = r.u64()?;
        if n > MAX_CHANGES {
            return Err(format!("serialized state is corrupt: {n} road changes"));
        }
        let mut out = Vec::new();
        for _ in 0..n {
            let mut cfg = RoadConfig::default();
            cfg.load(r)?;
            let (xs, blend) = (r.f64()?, r.f64()?);
            if !(xs.is_finite() && blend > 0.0 && blend.is_finite()) {
                return Err(format!("serialized state is corrupt: a road change at x_s = {xs} m, blend {blend} m"));
            }
            out.push(RoadChange { cfg, xs, blend });
        }
        Ok(out)
    }

    /// The road `base` (built from the configuration at initialization) with every change of
    /// `list` applied in order (each one's road built from its configuration).
    pub fn replay(
        base: &Arc<BuiltRoad>,
        list: &[RoadChange],
        resource_dir: Option<&Path>,
    ) -> Result<Arc<BuiltRoad>, String> {
        let mut road = base.clone();
        for c in list {
            let new = c.cfg.build(resource_dir)?.ok_or("a road change to road.source = inputs")?;
            road = Arc::new(BuiltRoad::spliced(road, new, c.xs, c.blend));
        }
        Ok(road)
    }
}

impl RoadConfig {
    /// The tunable road parameters ([`TUNABLE`]) of `self` that differ from `other`: (name,
    /// value as text).
    fn tuned_differences(&self, other: &RoadConfig) -> Vec<(String, String)> {
        let mut out = Vec::new();
        let mut int = |name: &str, a: i32, b: i32, ty: Option<&EnumType>| {
            if a != b {
                let v = ty.and_then(|t| t.item_name(a)).map_or(a.to_string(), |n| format!("{a} ({n})"));
                out.push((name.to_string(), v));
            }
        };
        int("road.iso.class", self.iso.class, other.iso.class, Some(&ROAD_CLASS));
        int("road.surface.type", self.surface.kind, other.surface.kind, Some(&SURFACE_TYPE));
        int("road.surface.tracks", self.surface.tracks, other.surface.tracks, Some(&SURFACE_TRACKS));
        int("road.surface.seed", self.uneven.seed, other.uneven.seed, None);
        int("road.surface.unevenBase", self.uneven.base, other.uneven.base, Some(&UNEVEN_BASE));
        let mut real = |name: String, a: f64, b: f64| {
            if a.to_bits() != b.to_bits() {
                out.push((name, format!("{a}")));
            }
        };
        real("road.iso.s0".into(), self.iso.s0, other.iso.s0);
        const SURF: [&str; SURFACE_FIELDS] = [
            "height",
            "length",
            "start",
            "offset",
            "slope",
            "bevel",
            "wavelength",
            "wavelengthEnd",
            "waves",
            "frictionScale",
        ];
        for (i, n) in SURF.iter().enumerate().filter(|(i, _)| *i != FRICTION_FIELD) {
            real(format!("road.surface.{n}"), *surface_field(&self.surface, i), *surface_field(&other.surface, i));
        }
        const UNEV: [&str; UNEVEN_FIELDS] = ["unevenness", "defectDepth", "correlation", "unevenLength"];
        for (i, n) in UNEV.iter().enumerate() {
            real(format!("road.surface.{n}"), *uneven_field(&self.uneven, i), *uneven_field(&other.uneven, i));
        }
        out
    }

    /// `self` with the tunable parameters of `from` (and every other one of `self`).
    /// `road.surface.frictionScale` is taken from `from` too: it is not part of the road's
    /// geometry, and a model that makes it tunable applies it on its own (no splice).
    fn with_tunables_of(&self, from: &RoadConfig) -> RoadConfig {
        let mut c = self.clone();
        c.iso.class = from.iso.class;
        c.iso.s0 = from.iso.s0;
        c.surface = from.surface.clone();
        c.uneven = from.uneven.clone();
        c
    }

    /// A change of the road parameters set while stepping, against `applied` (the road in
    /// effect): Ok(false) when there is none (a `road.surface.frictionScale` change alone is
    /// none: it is not geometry), Ok(true) for a change that splices a new road
    /// ahead of the vehicle at the next step. Refused, naming the variable and its value:
    /// a change of a fixed `road.*` parameter; any change with `road.source = inputs` (the
    /// road is the inputs) or `file` (the road is the file); a `road.surface.*` change on an
    /// `iso8608` road and a `road.iso.*` change on a `surface` road (the parameter is not
    /// part of the road: the change would do nothing); a new configuration that
    /// [`RoadConfig::check`] refuses.
    pub fn check_change(&self, applied: &RoadConfig) -> Result<bool, String> {
        if self == applied {
            return Ok(false);
        }
        if applied.with_tunables_of(self) != *self {
            return Err("a fixed road.* parameter changed after initialization: only road.iso.class, road.iso.s0 \
                 and the geometric road.surface.* parameters may change while stepping"
                .into());
        }
        let diff = self.tuned_differences(applied);
        let Some((name, value)) = diff.first() else { return Ok(false) };
        let src = ROAD_SOURCE.item_name(self.source).unwrap_or("?");
        let refuse = |why: &str| Err(format!("{name} = {value} cannot be changed while stepping: {why}"));
        match self.source_kind() {
            Some(Source::Iso8608) => {
                if let Some((n, _)) = diff.iter().find(|(n, _)| n.starts_with("road.surface.")) {
                    return Err(format!(
                        "{n} cannot be changed while stepping with road.source = iso8608: the road does not use it \
                         (only road.iso.class and road.iso.s0 change an iso8608 road)"
                    ));
                }
            }
            Some(Source::Surface) => {
                if let Some((n, _)) = diff.iter().find(|(n, _)| n.starts_with("road.iso.")) {
                    return Err(format!(
                        "{n} cannot be changed while stepping with road.source = surface: the road does not use it \
                         (road.surface.* change a surface road)"
                    ));
                }
            }
            Some(Source::Inputs) => {
                return refuse("with road.source = inputs the road is the model's road inputs; feed the new road there")
            }
            Some(Source::File) => {
                return refuse("with road.source = file the road is the file road.file, which is fixed")
            }
            None => return refuse(&format!("road.source = {src} is not an item of RoadSource")),
        }
        self.check().map_err(|e| format!("{name} = {value} (set while stepping): {e}"))?;
        Ok(true)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    #[test]
    fn iso_road_is_the_generators_two_tracks() {
        let mut c = RoadConfig { source: 2, ..Default::default() };
        c.iso.class = 4;
        c.iso.seed = 7;
        c.iso.length = 20.48;
        let road = c.build(None).unwrap().unwrap();
        let p = generate(&RoadSpec::from_class(RoadClass::D, 20.48, 0.01, 7).with_two_tracks(0.0)).unwrap();
        assert_eq!(road.profile().unwrap(), &p);
        for x in [0.0, 0.005, 3.333, 20.47, 20.48 + 1.2345, -0.5] {
            assert_eq!(road.z(Track::Left, x), p.height(Track::Left, x));
            assert_eq!(road.z(Track::Right, x), p.height(Track::Right, x));
        }
        // Periodic: one period on, the same height.
        assert!((road.z(Track::Right, 1.2345) - road.z(Track::Right, 1.2345 + 20.48)).abs() < 1e-15);
        // s0 overrides the class.
        c.iso.s0 = 4.0 * RoadClass::D.s0_mean();
        let r2 = c.build(None).unwrap().unwrap();
        let ratio = r2.z(Track::Left, 1.0) / road.z(Track::Left, 1.0);
        assert!((ratio - 2.0).abs() < 1e-12, "{ratio}");
        // A coherence wave number reaches the generator.
        c.iso.coherence_wavenumber = 3.0;
        assert_eq!(c.iso_spec().unwrap().coherence_wavenumber, Some(3.0));
        c.iso.coherence_wavenumber = 0.0;
        // Correlation 1: identical tracks.
        c.iso.correlation = 1.0;
        let r3 = c.build(None).unwrap().unwrap();
        assert_eq!(r3.z(Track::Left, 2.0), r3.z(Track::Right, 2.0));
    }

    #[test]
    fn surface_road_and_its_tracks() {
        let mut c = RoadConfig { source: 3, ..Default::default() };
        let r = c.build(None).unwrap().unwrap();
        assert_eq!(r.z(Track::Left, 9.999), 0.0);
        assert_eq!(r.z(Track::Right, 10.0), 0.02);
        c.surface.tracks = 2;
        c.surface.offset = 0.1;
        let r = c.build(None).unwrap().unwrap();
        assert!((r.z(Track::Left, 11.0) - 0.12).abs() < 1e-15);
        assert_eq!(r.z(Track::Right, 11.0), 0.1);
        c.surface.kind = 8;
        c.surface.tracks = 1;
        let r = c.build(None).unwrap().unwrap();
        let want = 0.02 * std::f64::consts::TAU / 2.0 * (std::f64::consts::TAU * 0.25 / 2.0).cos();
        assert!((r.slope(Track::Right, 10.25) - want).abs() < 1e-15);
        c.surface.kind = 4;
        let r = c.build(None).unwrap().unwrap();
        assert!((r.z(Track::Left, 10.1) - (0.1 - 0.01)).abs() < 1e-15);
        c.surface.kind = 5;
        c.surface.bevel = 0.3;
        let e = c.check().unwrap_err();
        assert!(e.contains("road.surface.bevel"), "{e}");
        c.surface.kind = 42;
        assert!(c.check().unwrap_err().contains("road.surface.type"));
    }

    #[test]
    fn stochastic_uneven_road() {
        let mut c = RoadConfig { source: 3, ..Default::default() };
        c.surface.kind = 10;
        c.surface.start = 5.0;
        c.uneven.unevenness = 0.2;
        c.uneven.length = 200.0;
        let r = c.build(None).unwrap().unwrap();
        let u = c.uneven_spec().unwrap();
        assert!(u.defects(Track::Left).iter().all(|d| d.x0 >= 5.0 && d.x0 + d.length <= 205.0));
        let d = u.defects(Track::Right)[3];
        let x = d.x0 + 0.5 * d.length;
        assert_eq!(r.z(Track::Right, x), d.height);
        assert_eq!(r.z(Track::Left, 4.0), 0.0);
        c.uneven.base = 4;
        let r = c.build(None).unwrap().unwrap();
        assert_ne!(r.z(Track::Left, 4.0), 0.0);
        c.uneven.base = 12;
        assert!(c.check().unwrap_err().contains("road.surface.unevenBase"));
        c.uneven.base = 1;
        c.uneven.unevenness = 1.5;
        assert!(c.check().unwrap_err().contains("unevenness"));
    }

    #[test]
    fn file_road_resolves_relative_paths() {
        let dir = tempfile::tempdir().unwrap();
        let mut f = std::fs::File::create(dir.path().join("r.csv")).unwrap();
        writeln!(f, "x,z_left,z_right\n0,0,0\n1,0.01,0.02\n2,0,0").unwrap();
        drop(f);
        let mut c = RoadConfig { source: 4, ..Default::default() };
        assert!(c.check().unwrap_err().contains("road.file"));
        c.file.path = "r.csv".into();
        let e = c.build(None).unwrap_err();
        assert!(e.contains("road.file") && e.contains("relative"), "{e}");
        let r = c.build(Some(dir.path())).unwrap().unwrap();
        assert_eq!(r.z(Track::Left, 0.5), 0.005);
        assert_eq!(r.z(Track::Right, 1.0), 0.02);
        assert_eq!(r.slope(Track::Right, 1.5), -0.02);
        c.file.path = dir.path().join("r.csv").display().to_string();
        assert!(c.build(None).unwrap().is_some());
        c.file.path = "missing.csv".into();
        let e = c.build(Some(dir.path())).unwrap_err();
        assert!(e.contains("road.file = \"missing.csv\"") && e.contains("cannot read"), "{e}");
    }

    #[test]
    fn check_names_the_variables() {
        let mut c = RoadConfig { source: 2, ..Default::default() };
        c.iso.dx = 50.0;
        assert!(c.check().unwrap_err().contains("road.iso.dx"));
        c.iso.dx = 0.01;
        c.iso.n_min = 1.0;
        c.iso.n_max = 0.5;
        assert!(c.check().unwrap_err().contains("road.iso.nMax"));
        c.iso.n_max = 0.0;
        c.iso.correlation = 1.5;
        assert!(c.check().unwrap_err().contains("road.iso.correlation"));
        c.source = 9;
        assert!(c.check().unwrap_err().contains("road.source"));
        assert_eq!(RoadConfig::default().build(None).unwrap().map(|_| ()), None);
    }

    /// A splice of class C into class E: the old road behind x_s bit for bit, the new one
    /// from x_s + L, continuous height and slope across both ends of the join (the slope is the
    /// derivative of the height: central differences), while a join of 1 µm jumps by the
    /// roads' difference (the case the raised cosine avoids).
    #[test]
    fn a_splice_joins_the_old_and_the_new_road_continuously() {
        let mut c = RoadConfig { source: 2, ..Default::default() };
        let old = c.build(None).unwrap().unwrap();
        c.iso.class = 5;
        let new = c.build(None).unwrap().unwrap();
        let (xs, l) = (30.004, CHANGE_BLEND);
        let r = BuiltRoad::spliced(old.clone(), new.clone(), xs, l);
        for k in 0..2990 {
            let x = k as f64 * 0.01001;
            assert!(x < xs);
            for t in [Track::Left, Track::Right] {
                assert_eq!(r.z_slope(t, x), old.z_slope(t, x), "behind x_s at {x}");
                let y = xs + l + x;
                assert_eq!(r.z_slope(t, y), new.z_slope(t, y), "beyond the join at {y}");
            }
        }
        let eps = 1e-7;
        for x in [xs, xs + l] {
            let jump = (r.z(Track::Left, x + eps) - r.z(Track::Left, x - eps)).abs();
            assert!(jump < 1e-6, "height continuous at {x}: {jump} m");
        }
        // Inside the join the slope is the derivative of the height (away from the samples).
        for k in 1..20 {
            let x = xs + 0.1 * k as f64 + 0.0031;
            let h = 1e-6;
            let fd = (r.z(Track::Right, x + h) - r.z(Track::Right, x - h)) / (2.0 * h);
            let s = r.slope(Track::Right, x);
            assert!((fd - s).abs() < 1e-6 * s.abs().max(1e-3), "slope at {x}: {s} vs {fd}");
        }
        let (zo, zn) = (old.z(Track::Left, xs + 0.5), new.z(Track::Left, xs + 0.5));
        assert!((zn - zo).abs() > 1e-3, "the roads differ there");
        let sharp = BuiltRoad::spliced(old, new, xs + 0.5, 1e-6);
        let jump = (sharp.z(Track::Left, xs + 0.5 + 2e-6) - sharp.z(Track::Left, xs + 0.5 - 1e-9)).abs();
        assert!(jump > 0.9 * (zn - zo).abs(), "a 1 µm join jumps: {jump} m");
    }

    #[test]
    fn check_change_names_what_may_not_change() {
        let iso = RoadConfig { source: 2, ..Default::default() };
        let mut c = iso.clone();
        assert!(!c.check_change(&iso).unwrap());
        c.iso.class = 5;
        assert!(c.check_change(&iso).unwrap());
        c.surface.height = 0.05;
        let e = c.check_change(&iso).unwrap_err();
        assert!(e.contains("road.surface.height") && e.contains("iso8608"), "{e}");
        let mut c = iso.clone();
        c.iso.seed = 3;
        assert!(c.check_change(&iso).unwrap_err().contains("fixed"));
        let inputs = RoadConfig::default();
        let mut c = inputs.clone();
        c.iso.s0 = 1e-5;
        let e = c.check_change(&inputs).unwrap_err();
        assert!(e.contains("road.iso.s0 = 0.00001") && e.contains("inputs"), "{e}");
        let surf = RoadConfig { source: 3, ..Default::default() };
        let mut c = surf.clone();
        c.surface.kind = 5;
        c.surface.bevel = 0.4;
        let e = c.check_change(&surf).unwrap_err();
        assert!(e.contains("road.surface.bevel"), "{e}");
        c.surface.bevel = 0.1;
        assert!(c.check_change(&surf).unwrap());
        let mut c = surf.clone();
        c.iso.class = 4;
        let e = c.check_change(&surf).unwrap_err();
        assert!(e.contains("road.iso.class") && e.contains("road.source = surface"), "{e}");
        // The change list round-trips.
        let list = vec![RoadChange { cfg: surf.clone(), xs: 12.5, blend: CHANGE_BLEND }];
        let mut w = StateWriter::default();
        RoadChange::save_all(&list, &mut w);
        assert_eq!(RoadChange::load_all(&mut StateReader::new(&w.buf)).unwrap(), list);
    }

    #[test]
    fn save_load_round_trip() {
        let mut c = RoadConfig { source: 3, ..Default::default() };
        c.iso.seed = 99;
        c.iso.contact_length = 0.2;
        c.iso.coherence_wavenumber = 1.5;
        c.surface.waves = 3.0;
        c.surface.tracks = 3;
        c.file.path = "dir/ä.crg".into();
        c.uneven.seed = 17;
        c.uneven.unevenness = 0.2;
        c.uneven.base = 4;
        let mut w = StateWriter::default();
        c.save(&mut w);
        let mut d = RoadConfig::default();
        d.load(&mut StateReader::new(&w.buf)).unwrap();
        assert_eq!(c, d);
        let mut e = RoadConfig::default();
        assert!(e.load(&mut StateReader::new(&w.buf[..w.buf.len() - 3])).is_err());
        assert_eq!(e, RoadConfig::default());
    }
}
