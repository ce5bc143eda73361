//! The steady-state Magic Formula, MF 5.2 / PAC2002 (Pacejka, *Tire and Vehicle Dynamics*, 2nd ed.,
//! 2006, §4.3.2 "Full set of equations"; the PAC2002 form of the ADAMS/Tire property files).
//!
//! Axis system ISO-W (x forward, y left, z up) at the contact point. Inputs: longitudinal slip κ [1],
//! slip angle α [rad] (it enters the formula directly: α_y = α + S_Hy, no α* = tan α), camber γ [rad],
//! vertical load F_z [N], forward speed V_x [m/s]. The file is evaluated as written: with PKY1 < 0 the
//! cornering stiffness is negative and F_y < 0 for α > 0. [`TyreSide`] is recorded and not used here — a
//! model that mounts a tyre on the other side of the vehicle mirrors F_y, M_x, M_z and γ itself.
//!
//! The basic curve (Pacejka 2006 eq. 4.49):
//!
//! ```text
//! y(x) = D sin(C atan(B x − E (B x − atan(B x)))),    B = K / (C D)
//! ```
//!
//! Common quantities: F_z0' = LFZO · FNOMIN, df_z = (F_z − F_z0') / F_z0' (4.E1–4.E2). The load is limited
//! to [FZMIN, FZMAX] inside the formula; below FZMIN the forces and moments computed at FZMIN are scaled
//! by F_z / FZMIN so that they go to zero with the load (a wheel that unloads does not jump), at
//! F_z ≤ 0 (wheel off the road) everything is zero. [`TyreForces::fz_limited`] says when F_z was limited.
//!
//! Pure longitudinal slip (4.E9–4.E18, PAC2002 camber form γ_x = γ · LGAX):
//!
//! ```text
//! S_Hx = (PHX1 + PHX2 df_z) LHX                κ_x = κ + S_Hx
//! C_x  = PCX1 LCX
//! μ_x  = (PDX1 + PDX2 df_z)(1 − PDX3 γ_x²) LMUX          D_x = μ_x F_z
//! E_x  = (PEX1 + PEX2 df_z + PEX3 df_z²)(1 − PEX4 sgn κ_x) LEX   (≤ 1)
//! K_x  = F_z (PKX1 + PKX2 df_z) exp(PKX3 df_z) LKX        B_x = K_x / (C_x D_x)
//! S_Vx = F_z (PVX1 + PVX2 df_z) LVX LMUX
//! F_x0 = D_x sin(C_x atan(B_x κ_x − E_x (B_x κ_x − atan(B_x κ_x)))) + S_Vx
//! ```
//!
//! Pure lateral slip (4.E19–4.E30, PAC2002 form, γ_y = γ · LGAY):
//!
//! ```text
//! S_Hy = (PHY1 + PHY2 df_z) LHY + PHY3 γ_y            α_y = α + S_Hy
//! C_y  = PCY1 LCY
//! μ_y  = (PDY1 + PDY2 df_z)(1 − PDY3 γ_y²) LMUY          D_y = μ_y F_z
//! E_y  = (PEY1 + PEY2 df_z)(1 − (PEY3 + PEY4 γ_y) sgn α_y) LEY   (≤ 1)
//! K_y  = PKY1 F_z0' sin(2 atan(F_z / (PKY2 F_z0'))) (1 − PKY3 |γ_y|) LKY      B_y = K_y / (C_y D_y)
//! S_Vy = F_z ((PVY1 + PVY2 df_z) LVY + (PVY3 + PVY4 df_z) γ_y) LMUY
//! F_y0 = D_y sin(C_y atan(B_y α_y − E_y (B_y α_y − atan(B_y α_y)))) + S_Vy
//! ```
//!
//! Aligning moment, pure slip (4.E31–4.E49, PAC2002 form, γ_z = γ · LGAZ): pneumatic trail t and residual
//! torque M_zr,
//!
//! ```text
//! S_Ht = QHZ1 + QHZ2 df_z + (QHZ3 + QHZ4 df_z) γ_z     α_t = α + S_Ht
//! S_Hf = S_Hy + S_Vy / K_y                              α_r = α + S_Hf
//! B_t  = (QBZ1 + QBZ2 df_z + QBZ3 df_z²)(1 + QBZ4 γ_z + QBZ5 |γ_z|) LKY / LMUY
//! C_t  = QCZ1
//! D_t  = F_z (QDZ1 + QDZ2 df_z)(1 + QDZ3 γ_z + QDZ4 γ_z²)(R0 / F_z0') LTR
//! E_t  = (QEZ1 + QEZ2 df_z + QEZ3 df_z²)(1 + (QEZ4 + QEZ5 γ_z)(2/π) atan(B_t C_t α_t))   (≤ 1)
//! B_r  = QBZ9 LKY / LMUY + QBZ10 B_y C_y
//! D_r  = F_z ((QDZ6 + QDZ7 df_z) LRES + (QDZ8 + QDZ9 df_z) γ_z) R0 LMUY
//! t    = D_t cos(C_t atan(B_t α_t − E_t (B_t α_t − atan(B_t α_t)))) cos α
//! M_zr = D_r cos(atan(B_r α_r)) cos α
//! M_z0 = −t F_y0 + M_zr
//! ```
//!
//! Combined slip (4.E50–4.E78, PAC2002 form): the weighting functions
//!
//! ```text
//! B_xα = RBX1 cos(atan(RBX2 κ)) LXAL,  C_xα = RCX1,  E_xα = REX1 + REX2 df_z (≤ 1),  S_Hxα = RHX1
//! G_xα = cos(C_xα atan(B_xα α_s − E_xα (B_xα α_s − atan(B_xα α_s)))) / (same at α_s = S_Hxα),  α_s = α + S_Hxα
//! F_x  = G_xα F_x0
//! B_yκ = RBY1 cos(atan(RBY2 (α − RBY3))) LYKA,  C_yκ = RCY1,  E_yκ = REY1 + REY2 df_z (≤ 1)
//! S_Hyκ = RHY1 + RHY2 df_z,  κ_s = κ + S_Hyκ
//! G_yκ = cos(C_yκ atan(B_yκ κ_s − E_yκ (B_yκ κ_s − atan(B_yκ κ_s)))) / (same at κ_s = S_Hyκ)
//! D_Vyκ = μ_y F_z (RVY1 + RVY2 df_z + RVY3 γ_y) cos(atan(RVY4 α))
//! S_Vyκ = D_Vyκ sin(RVY5 atan(RVY6 κ)) LVYKA
//! F_y  = G_yκ F_y0 + S_Vyκ
//! ```
//!
//! and the combined aligning moment with the equivalent slip angles and the arm s of F_x:
//!
//! ```text
//! α_t,eq = atan(√(tan² α_t + (K_x/K_y)² κ²)) sgn α_t      α_r,eq = atan(√(tan² α_r + (K_x/K_y)² κ²)) sgn α_r
//! t    = D_t cos(C_t atan(B_t α_t,eq − E_t (B_t α_t,eq − atan(B_t α_t,eq)))) cos α
//! M_zr = D_r cos(atan(B_r α_r,eq)) cos α
//! s    = R0 (SSZ1 + SSZ2 F_y / F_z0' + (SSZ3 + SSZ4 df_z) γ_z) LS
//! M_z  = −t (F_y − S_Vyκ) + M_zr + s F_x
//! ```
//!
//! Rolling resistance and overturning moment (PAC2002; F_z0 = FNOMIN):
//!
//! ```text
//! M_y = −sgn(V_x) R0 F_z LMY (QSY1 + QSY2 F_x / F_z0 + QSY3 |V_x / LONGVL| + QSY4 (V_x / LONGVL)⁴)
//! M_x = R0 F_z (QSX1 LVMX − QSX2 γ + QSX3 F_y / F_z0) LMX
//! ```
//!
//! The friction a road offers enters through `lambda_mu_x`, `lambda_mu_y` of [`SlipInput`]: they multiply
//! LMUX and LMUY wherever those appear (peaks, vertical shifts, B_t, D_r), so the curve shapes and the
//! load dependence of the file stay.

/// The side of the vehicle the tyre was measured for (`TYRESIDE` of the file; recorded, not mirrored here).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TyreSide {
    #[default]
    Left,
    Right,
}

/// What a known key is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// A term of the MF 5.2 / PAC2002 equations of this module (forces, moments, R_e, relaxation lengths).
    Formula,
    /// Recorded for other layers: dimensions, validity ranges, damping, low-speed and belt terms.
    Info,
    /// Not part of MF 5.2 (MF 6.x, inflation-pressure terms): read and kept, not used.
    Ignored,
}

/// The physical dimension of a key's value: what `[UNITS]` converts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dim {
    /// Dimensionless (every Magic Formula coefficient, scaling factors, ratios).
    One,
    Length,
    Force,
    Angle,
    Mass,
    Time,
    Pressure,
    /// Length / time.
    Speed,
    /// Force / length.
    Stiffness,
    /// Force · time / length.
    Damping,
}

impl Dim {
    /// The SI unit's symbol.
    pub fn si(self) -> &'static str {
        match self {
            Dim::One => "1",
            Dim::Length => "m",
            Dim::Force => "N",
            Dim::Angle => "rad",
            Dim::Mass => "kg",
            Dim::Time => "s",
            Dim::Pressure => "Pa",
            Dim::Speed => "m/s",
            Dim::Stiffness => "N/m",
            Dim::Damping => "N·s/m",
        }
    }
}

/// One known numeric key of a property file: its dimension (for `[UNITS]`), the standard's default, and
/// its [`Role`].
#[derive(Debug, Clone, Copy)]
pub struct Coef {
    pub key: &'static str,
    pub dim: Dim,
    pub default: f64,
    pub role: Role,
    pub doc: &'static str,
}

/// Keys a file must give (they divide or set the scale; a silent 0 would break the formula), with what
/// they are.
pub const REQUIRED: &[(&str, &str)] = &[
    ("FNOMIN", "nominal wheel load [N]"),
    ("UNLOADED_RADIUS", "free tyre radius [m]"),
    ("VERTICAL_STIFFNESS", "vertical stiffness [N/m]"),
    ("LONGVL", "measurement speed [m/s]"),
    ("PCX1", "shape factor C_x"),
    ("PDX1", "longitudinal friction μ_x at FNOMIN"),
    ("PKX1", "longitudinal slip stiffness K_x/F_z at FNOMIN"),
    ("PCY1", "shape factor C_y"),
    ("PDY1", "lateral friction μ_y at FNOMIN"),
    ("PKY1", "maximum of the cornering stiffness K_y/F_z0"),
    ("PKY2", "load at which K_y is maximum, /F_z0"),
];

macro_rules! coefficients {
    ($( $field:ident $key:literal $dim:ident $role:ident $default:expr => $doc:literal; )*) => {
        /// Every coefficient of an MF 5.2 / PAC2002 property file, in SI after unit conversion. The fields
        /// are named after the .tir keys in lower snake case; absent keys hold the standard's default
        /// (0; scaling factors 1). Build one with [`TyreParams::from_tir_str`], [`TyreParams::from_file`],
        /// [`TyreParams::builtin_truck`] or [`TyreParams::builtin_car`].
        #[derive(Debug, Clone, PartialEq)]
        pub struct TyreParams {
            $( #[doc = $doc] pub $field: f64, )*
            /// `TYRESIDE` (recorded; no mirroring in this module).
            pub side: TyreSide,
            /// `USE_MODE` as written (informational; this module always evaluates combined slip).
            pub use_mode: f64,
            /// `PROPERTY_FILE_FORMAT` as written.
            pub property_file_format: String,
            /// `FITTYP` when the file has one.
            pub fittyp: Option<u32>,
            /// The file's name (or the built-in's).
            pub name: String,
        }

        /// The table of known numeric keys: key, dimension, default, role.
        pub const COEFFICIENTS: &[Coef] = &[
            $( Coef { key: $key, dim: Dim::$dim, default: $default, role: $role, doc: $doc }, )*
        ];

        impl TyreParams {
            /// Every coefficient at the standard's default (a starting point for the reader; not a tyre).
            pub fn defaults() -> TyreParams {
                TyreParams {
                    $( $field: $default, )*
                    side: TyreSide::Left,
                    use_mode: 4.0,
                    property_file_format: String::new(),
                    fittyp: None,
                    name: String::new(),
                }
            }

            /// Sets a coefficient by its .tir key (upper case); false for an unknown key.
            pub fn set(&mut self, key: &str, v: f64) -> bool {
                match key {
                    $( $key => { self.$field = v; true } )*
                    _ => false,
                }
            }

            /// A coefficient by its .tir key (upper case).
            pub fn get(&self, key: &str) -> Option<f64> {
                match key {
                    $( $key => Some(self.$field), )*
                    _ => None,
                }
            }
        }
    };
}

/// Used by the MF 5.2 equations of this module.
const F: Role = Role::Formula;
/// Recorded for other layers (dimensions, validity ranges, damping, low-speed and belt terms).
const I: Role = Role::Info;
/// Not part of MF 5.2 (MF 6.x, pressure terms): read, not used; reported when not at its default.
const X: Role = Role::Ignored;

coefficients! {
    // [MODEL]
    longvl "LONGVL" Speed F 0.0 => "Measurement speed [m/s] (reference of the M_y speed terms).";
    vxlow "VXLOW" Speed I 1.0 => "Speed below which forces are faded out [m/s] (for the transient layer; MF-Tyre default 1 m/s).";
    // [DIMENSION]
    unloaded_radius "UNLOADED_RADIUS" Length F 0.0 => "Free tyre radius R0 [m].";
    width "WIDTH" Length I 0.0 => "Nominal section width [m].";
    aspect_ratio "ASPECT_RATIO" One I 0.0 => "Nominal aspect ratio [1].";
    rim_radius "RIM_RADIUS" Length I 0.0 => "Nominal rim radius [m].";
    rim_width "RIM_WIDTH" Length I 0.0 => "Rim width [m].";
    bottoming_radius "BOTTOMING_RADIUS" Length I 0.0 => "Radius at which the rim hits the road [m].";
    // [TIRE_CONDITIONS]
    ip "IP" Pressure I 0.0 => "Inflation pressure [Pa] (MF 6.x; not used by MF 5.2).";
    ip_nom "IP_NOM" Pressure I 0.0 => "Nominal inflation pressure [Pa] (MF 6.x; not used by MF 5.2).";
    // [VERTICAL]
    vertical_stiffness "VERTICAL_STIFFNESS" Stiffness F 0.0 => "Vertical stiffness C_z [N/m].";
    vertical_damping "VERTICAL_DAMPING" Damping I 0.0 => "Vertical damping K_z [N·s/m] (for the vertical model of a vehicle).";
    breff "BREFF" One F 0.0 => "Low-load stiffness factor of the effective rolling radius.";
    dreff "DREFF" One F 0.0 => "Peak value factor of the effective rolling radius.";
    freff "FREFF" One F 0.0 => "High-load stiffness factor of the effective rolling radius.";
    fnomin "FNOMIN" Force F 0.0 => "Nominal wheel load F_z0 [N].";
    dynamic_stiffness "DYNAMIC_STIFFNESS" Stiffness I 0.0 => "Dynamic stiffness rate (not used).";
    dynamic_damping "DYNAMIC_DAMPING" Damping I 0.0 => "Dynamic damping (not used).";
    // [LONG_SLIP_RANGE], [SLIP_ANGLE_RANGE], [INCLINATION_ANGLE_RANGE] (validity ranges, recorded)
    kpumin "KPUMIN" One I 0.0 => "Minimum valid longitudinal slip [1] (recorded, the input is not limited).";
    kpumax "KPUMAX" One I 0.0 => "Maximum valid longitudinal slip [1] (recorded).";
    alpmin "ALPMIN" Angle I 0.0 => "Minimum valid slip angle [rad] (recorded).";
    alpmax "ALPMAX" Angle I 0.0 => "Maximum valid slip angle [rad] (recorded).";
    cammin "CAMMIN" Angle I 0.0 => "Minimum valid camber [rad] (recorded).";
    cammax "CAMMAX" Angle I 0.0 => "Maximum valid camber [rad] (recorded).";
    // [VERTICAL_FORCE_RANGE]
    fzmin "FZMIN" Force F 0.0 => "Minimum load of the formula [N] (default 0: no lower limit).";
    fzmax "FZMAX" Force F f64::INFINITY => "Maximum load of the formula [N] (absent: no upper limit).";
    // [SCALING_COEFFICIENTS]
    lfzo "LFZO" One F 1.0 => "Scale factor of the nominal (rated) load.";
    lcx "LCX" One F 1.0 => "Scale factor of the F_x shape factor.";
    lmux "LMUX" One F 1.0 => "Scale factor of the F_x peak friction.";
    lex "LEX" One F 1.0 => "Scale factor of the F_x curvature factor.";
    lkx "LKX" One F 1.0 => "Scale factor of the F_x slip stiffness.";
    lhx "LHX" One F 1.0 => "Scale factor of the F_x horizontal shift.";
    lvx "LVX" One F 1.0 => "Scale factor of the F_x vertical shift.";
    lgax "LGAX" One F 1.0 => "Scale factor of camber for F_x.";
    lcy "LCY" One F 1.0 => "Scale factor of the F_y shape factor.";
    lmuy "LMUY" One F 1.0 => "Scale factor of the F_y peak friction.";
    ley "LEY" One F 1.0 => "Scale factor of the F_y curvature factor.";
    lky "LKY" One F 1.0 => "Scale factor of the cornering stiffness.";
    lhy "LHY" One F 1.0 => "Scale factor of the F_y horizontal shift.";
    lvy "LVY" One F 1.0 => "Scale factor of the F_y vertical shift.";
    lgay "LGAY" One F 1.0 => "Scale factor of camber for F_y.";
    lkg "LKG" One X 1.0 => "Scale factor of camber stiffness (MF 5.2 scales camber through LGAY; read, not used).";
    ltr "LTR" One F 1.0 => "Scale factor of the peak of the pneumatic trail.";
    lres "LRES" One F 1.0 => "Scale factor of the offset of the residual torque.";
    lgaz "LGAZ" One F 1.0 => "Scale factor of camber for M_z.";
    lxal "LXAL" One F 1.0 => "Scale factor of the α influence on F_x.";
    lyka "LYKA" One F 1.0 => "Scale factor of the κ influence on F_y.";
    lvyka "LVYKA" One F 1.0 => "Scale factor of the κ-induced F_y.";
    ls "LS" One F 1.0 => "Scale factor of the moment arm of F_x.";
    lsgkp "LSGKP" One F 1.0 => "Scale factor of the relaxation length of F_x.";
    lsgal "LSGAL" One F 1.0 => "Scale factor of the relaxation length of F_y.";
    lgyr "LGYR" One I 1.0 => "Scale factor of the gyroscopic torque (not used by the steady state).";
    lmx "LMX" One F 1.0 => "Scale factor of the overturning couple.";
    lvmx "LVMX" One F 1.0 => "Scale factor of the M_x vertical shift.";
    lmy "LMY" One F 1.0 => "Scale factor of the rolling resistance torque.";
    lcz "LCZ" One F 1.0 => "Scale factor of the vertical stiffness (C_z of the rolling radius).";
    lip "LIP" One X 1.0 => "Scale factor of the inflation pressure (MF 6.x; not used).";
    // [LONGITUDINAL_COEFFICIENTS]
    pcx1 "PCX1" One F 0.0 => "Shape factor C_x.";
    pdx1 "PDX1" One F 0.0 => "Longitudinal friction μ_x at F_z0.";
    pdx2 "PDX2" One F 0.0 => "Variation of μ_x with load.";
    pdx3 "PDX3" One F 0.0 => "Variation of μ_x with camber squared.";
    pex1 "PEX1" One F 0.0 => "Longitudinal curvature E_x at F_z0.";
    pex2 "PEX2" One F 0.0 => "Variation of E_x with load.";
    pex3 "PEX3" One F 0.0 => "Variation of E_x with load squared.";
    pex4 "PEX4" One F 0.0 => "Factor of E_x while driving.";
    pkx1 "PKX1" One F 0.0 => "Longitudinal slip stiffness K_x/F_z at F_z0.";
    pkx2 "PKX2" One F 0.0 => "Variation of K_x/F_z with load.";
    pkx3 "PKX3" One F 0.0 => "Exponent of K_x/F_z with load.";
    phx1 "PHX1" One F 0.0 => "Horizontal shift S_Hx at F_z0.";
    phx2 "PHX2" One F 0.0 => "Variation of S_Hx with load.";
    pvx1 "PVX1" One F 0.0 => "Vertical shift S_Vx/F_z at F_z0.";
    pvx2 "PVX2" One F 0.0 => "Variation of S_Vx/F_z with load.";
    ppx1 "PPX1" One X 0.0 => "Pressure effect on K_x (MF 6.x; not used).";
    ppx2 "PPX2" One X 0.0 => "Pressure effect on K_x (MF 6.x; not used).";
    ppx3 "PPX3" One X 0.0 => "Pressure effect on μ_x (MF 6.x; not used).";
    ppx4 "PPX4" One X 0.0 => "Pressure effect on μ_x (MF 6.x; not used).";
    rbx1 "RBX1" One F 0.0 => "Slope factor of the combined-slip F_x reduction.";
    rbx2 "RBX2" One F 0.0 => "Variation of that slope with κ.";
    rcx1 "RCX1" One F 0.0 => "Shape factor of the combined-slip F_x reduction.";
    rex1 "REX1" One F 0.0 => "Curvature factor of combined F_x.";
    rex2 "REX2" One F 0.0 => "Variation of the curvature of combined F_x with load.";
    rhx1 "RHX1" One F 0.0 => "Shift factor of the combined-slip F_x reduction.";
    ptx1 "PTX1" One F 0.0 => "Relaxation length σ_κ0/F_z at F_z0 (×R0/F_z0).";
    ptx2 "PTX2" One F 0.0 => "Variation of σ_κ0/F_z with load.";
    ptx3 "PTX3" One F 0.0 => "Exponent of σ_κ0/F_z with load.";
    ptx4 "PTX4" One I 0.0 => "Low-speed damping (transient layer; not used here).";
    // [OVERTURNING_COEFFICIENTS]
    qsx1 "QSX1" One F 0.0 => "Lateral-force-induced overturning moment.";
    qsx2 "QSX2" One F 0.0 => "Camber-induced overturning couple.";
    qsx3 "QSX3" One F 0.0 => "F_y-induced overturning couple.";
    qsx4 "QSX4" One X 0.0 => "MF 6.x overturning term (not used).";
    qsx5 "QSX5" One X 0.0 => "MF 6.x overturning term (not used).";
    qsx6 "QSX6" One X 0.0 => "MF 6.x overturning term (not used).";
    qsx7 "QSX7" One X 0.0 => "MF 6.x overturning term (not used).";
    qsx8 "QSX8" One X 0.0 => "MF 6.x overturning term (not used).";
    qsx9 "QSX9" One X 0.0 => "MF 6.x overturning term (not used).";
    qsx10 "QSX10" One X 0.0 => "MF 6.x overturning term (not used).";
    qsx11 "QSX11" One X 0.0 => "MF 6.x overturning term (not used).";
    qpx1 "QPX1" One X 0.0 => "MF 6.x pressure effect on M_x (not used).";
    // [LATERAL_COEFFICIENTS]
    pcy1 "PCY1" One F 0.0 => "Shape factor C_y.";
    pdy1 "PDY1" One F 0.0 => "Lateral friction μ_y at F_z0.";
    pdy2 "PDY2" One F 0.0 => "Variation of μ_y with load.";
    pdy3 "PDY3" One F 0.0 => "Variation of μ_y with camber squared.";
    pey1 "PEY1" One F 0.0 => "Lateral curvature E_y at F_z0.";
    pey2 "PEY2" One F 0.0 => "Variation of E_y with load.";
    pey3 "PEY3" One F 0.0 => "Zero-order camber dependency of E_y.";
    pey4 "PEY4" One F 0.0 => "Variation of E_y with camber.";
    pky1 "PKY1" One F 0.0 => "Maximum of the cornering stiffness K_y/F_z0.";
    pky2 "PKY2" One F 0.0 => "Load at which K_y is maximum, /F_z0.";
    pky3 "PKY3" One F 0.0 => "Variation of K_y/F_z0 with camber.";
    phy1 "PHY1" One F 0.0 => "Horizontal shift S_Hy at F_z0.";
    phy2 "PHY2" One F 0.0 => "Variation of S_Hy with load.";
    phy3 "PHY3" One F 0.0 => "Variation of S_Hy with camber.";
    pvy1 "PVY1" One F 0.0 => "Vertical shift S_Vy/F_z at F_z0.";
    pvy2 "PVY2" One F 0.0 => "Variation of S_Vy/F_z with load.";
    pvy3 "PVY3" One F 0.0 => "Variation of S_Vy/F_z with camber.";
    pvy4 "PVY4" One F 0.0 => "Variation of S_Vy/F_z with camber and load.";
    ppy1 "PPY1" One X 0.0 => "Pressure effect on K_y (MF 6.x; not used).";
    ppy2 "PPY2" One X 0.0 => "Pressure effect on K_y (MF 6.x; not used).";
    ppy3 "PPY3" One X 0.0 => "Pressure effect on μ_y (MF 6.x; not used).";
    ppy4 "PPY4" One X 0.0 => "Pressure effect on μ_y (MF 6.x; not used).";
    rby1 "RBY1" One F 0.0 => "Slope factor of the combined-slip F_y reduction.";
    rby2 "RBY2" One F 0.0 => "Variation of that slope with α.";
    rby3 "RBY3" One F 0.0 => "Shift of α in that slope.";
    rcy1 "RCY1" One F 0.0 => "Shape factor of the combined-slip F_y reduction.";
    rey1 "REY1" One F 0.0 => "Curvature factor of combined F_y.";
    rey2 "REY2" One F 0.0 => "Variation of the curvature of combined F_y with load.";
    rhy1 "RHY1" One F 0.0 => "Shift factor of the combined-slip F_y reduction.";
    rhy2 "RHY2" One F 0.0 => "Variation of that shift with load.";
    rvy1 "RVY1" One F 0.0 => "κ-induced side force S_Vyκ/(μ_y F_z) at F_z0.";
    rvy2 "RVY2" One F 0.0 => "Variation of S_Vyκ/(μ_y F_z) with load.";
    rvy3 "RVY3" One F 0.0 => "Variation of S_Vyκ/(μ_y F_z) with camber.";
    rvy4 "RVY4" One F 0.0 => "Variation of S_Vyκ/(μ_y F_z) with α.";
    rvy5 "RVY5" One F 0.0 => "Variation of S_Vyκ/(μ_y F_z) with κ.";
    rvy6 "RVY6" One F 0.0 => "Variation of S_Vyκ/(μ_y F_z) with atan κ.";
    pty1 "PTY1" One F 0.0 => "Peak of the relaxation length σ_α0/R0.";
    pty2 "PTY2" One F 0.0 => "F_z/F_z0 where σ_α0 is extreme.";
    pty3 "PTY3" One I 0.0 => "Artificial low-speed damping (transient layer; not used here).";
    // [ROLLING_COEFFICIENTS]
    qsy1 "QSY1" One F 0.0 => "Rolling resistance torque coefficient.";
    qsy2 "QSY2" One F 0.0 => "Rolling resistance torque depending on F_x.";
    qsy3 "QSY3" One F 0.0 => "Rolling resistance torque depending on speed.";
    qsy4 "QSY4" One F 0.0 => "Rolling resistance torque depending on speed⁴.";
    qsy5 "QSY5" One X 0.0 => "MF 6.x rolling resistance, camber (not used).";
    qsy6 "QSY6" One X 0.0 => "MF 6.x rolling resistance, camber and load (not used).";
    qsy7 "QSY7" One X 0.0 => "MF 6.x rolling resistance, load (not used).";
    qsy8 "QSY8" One X 0.0 => "MF 6.x rolling resistance, pressure (not used).";
    // [ALIGNING_COEFFICIENTS]
    qbz1 "QBZ1" One F 0.0 => "Trail slope factor B_t at F_z0.";
    qbz2 "QBZ2" One F 0.0 => "Variation of B_t with load.";
    qbz3 "QBZ3" One F 0.0 => "Variation of B_t with load squared.";
    qbz4 "QBZ4" One F 0.0 => "Variation of B_t with camber.";
    qbz5 "QBZ5" One F 0.0 => "Variation of B_t with |camber|.";
    qbz9 "QBZ9" One F 0.0 => "Slope factor B_r of the residual torque.";
    qbz10 "QBZ10" One F 0.0 => "Slope factor B_r of the residual torque (× B_y C_y).";
    qcz1 "QCZ1" One F 0.0 => "Shape factor C_t of the pneumatic trail.";
    qdz1 "QDZ1" One F 0.0 => "Peak trail D_t/(F_z R0/F_z0).";
    qdz2 "QDZ2" One F 0.0 => "Variation of the peak trail with load.";
    qdz3 "QDZ3" One F 0.0 => "Variation of the peak trail with camber.";
    qdz4 "QDZ4" One F 0.0 => "Variation of the peak trail with camber squared.";
    qdz6 "QDZ6" One F 0.0 => "Peak residual torque D_r/(F_z R0).";
    qdz7 "QDZ7" One F 0.0 => "Variation of D_r/(F_z R0) with load.";
    qdz8 "QDZ8" One F 0.0 => "Variation of D_r/(F_z R0) with camber.";
    qdz9 "QDZ9" One F 0.0 => "Variation of D_r/(F_z R0) with camber and load.";
    qez1 "QEZ1" One F 0.0 => "Trail curvature E_t at F_z0.";
    qez2 "QEZ2" One F 0.0 => "Variation of E_t with load.";
    qez3 "QEZ3" One F 0.0 => "Variation of E_t with load squared.";
    qez4 "QEZ4" One F 0.0 => "Variation of E_t with the sign of α_t.";
    qez5 "QEZ5" One F 0.0 => "Variation of E_t with camber and the sign of α_t.";
    qhz1 "QHZ1" One F 0.0 => "Trail horizontal shift S_Ht at F_z0.";
    qhz2 "QHZ2" One F 0.0 => "Variation of S_Ht with load.";
    qhz3 "QHZ3" One F 0.0 => "Variation of S_Ht with camber.";
    qhz4 "QHZ4" One F 0.0 => "Variation of S_Ht with camber and load.";
    qpz1 "QPZ1" One X 0.0 => "MF 6.x pressure effect on the trail (not used).";
    qpz2 "QPZ2" One X 0.0 => "MF 6.x pressure effect on the residual torque (not used).";
    ssz1 "SSZ1" One F 0.0 => "Nominal s/R0: effect of F_x on M_z.";
    ssz2 "SSZ2" One F 0.0 => "Variation of s/R0 with F_y/F_z0.";
    ssz3 "SSZ3" One F 0.0 => "Variation of s/R0 with camber.";
    ssz4 "SSZ4" One F 0.0 => "Variation of s/R0 with load and camber.";
    qtz1 "QTZ1" One I 0.0 => "Gyration torque constant (transient layer; not used here).";
    mbelt "MBELT" Mass I 0.0 => "Belt mass of the wheel [kg] (transient layer; not used here).";
}

/// The inputs of one evaluation. Slips are those the caller has (steady-state or already relaxed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlipInput {
    /// Vertical load [N] (≥ 0; limited to [FZMIN, FZMAX] inside the formula).
    pub fz: f64,
    /// Longitudinal slip κ [1].
    pub kappa: f64,
    /// Slip angle α [rad]; enters the formula directly (no tan).
    pub alpha: f64,
    /// Camber (inclination) γ [rad].
    pub gamma: f64,
    /// Wheel-centre forward speed V_x [m/s] (rolling-resistance speed terms).
    pub vx: f64,
    /// Extra multiplier on LMUX (friction law × road μ_s; 1 = the file as it is; negative counts as 0).
    pub lambda_mu_x: f64,
    /// Extra multiplier on LMUY.
    pub lambda_mu_y: f64,
}

impl SlipInput {
    /// Free rolling at load `fz` and speed `vx`: no slip, no camber, the file's friction.
    pub fn new(fz: f64, vx: f64) -> SlipInput {
        SlipInput { fz, kappa: 0.0, alpha: 0.0, gamma: 0.0, vx, lambda_mu_x: 1.0, lambda_mu_y: 1.0 }
    }
}

/// Forces [N] and moments [N·m] at the contact point, ISO-W axes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TyreForces {
    pub fx: f64,
    pub fy: f64,
    /// The vertical load the forces belong to (the input, ≥ 0) [N].
    pub fz: f64,
    pub mx: f64,
    pub my: f64,
    pub mz: f64,
    /// F_z was outside [FZMIN, FZMAX] and was limited inside the formula.
    pub fz_limited: bool,
}

/// The load of one evaluation: F_z inside the formula, df_z, the factor below FZMIN.
#[derive(Debug, Clone, Copy)]
struct Load {
    fz: f64,
    dfz: f64,
    fz0s: f64,
    scale: f64,
    limited: bool,
}

impl Load {
    fn new(p: &TyreParams, fz_in: f64) -> Option<Load> {
        if fz_in.is_nan() || fz_in <= 0.0 {
            return None;
        }
        let lo = p.fzmin.max(0.0);
        let (fz, scale, limited) = if fz_in < lo {
            (lo, fz_in / lo, true)
        } else if fz_in > p.fzmax {
            (p.fzmax, 1.0, true)
        } else {
            (fz_in, 1.0, false)
        };
        let fz0s = p.lfzo * p.fnomin;
        Some(Load { fz, dfz: (fz - fz0s) / fz0s, fz0s, scale, limited })
    }
}

#[inline]
fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// a / b, 0 when b = 0 (a zero peak makes the whole curve zero; no 0/0).
#[inline]
fn div0(a: f64, b: f64) -> f64 {
    if b == 0.0 {
        0.0
    } else {
        a / b
    }
}

/// cos(atan x) = 1/√(1 + x²) (exact; one square root instead of two transcendental calls).
#[inline]
fn cos_atan(x: f64) -> f64 {
    1.0 / (1.0 + x * x).sqrt()
}

/// sin(2 atan x) = 2x / (1 + x²) (exact).
#[inline]
fn sin_2atan(x: f64) -> f64 {
    2.0 * x / (1.0 + x * x)
}

/// The argument of the sine/cosine of the Magic Formula: C atan(B x − E (B x − atan(B x))).
#[inline]
fn mf_arg(b: f64, c: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    c * (bx - e * (bx - bx.atan())).atan()
}

/// Pure longitudinal slip: F_x0 and what combined slip and M_z reuse.
#[derive(Debug, Clone, Copy)]
struct Long {
    fx0: f64,
    kx: f64,
}

fn long_pure(p: &TyreParams, ld: &Load, kappa: f64, gamma: f64, lmux: f64) -> Long {
    let (fz, dfz) = (ld.fz, ld.dfz);
    let gx = gamma * p.lgax;
    let shx = (p.phx1 + p.phx2 * dfz) * p.lhx;
    let kx_ = kappa + shx;
    let cx = p.pcx1 * p.lcx;
    let mux = (p.pdx1 + p.pdx2 * dfz) * (1.0 - p.pdx3 * gx * gx) * lmux;
    let dx = mux * fz;
    let ex = ((p.pex1 + p.pex2 * dfz + p.pex3 * dfz * dfz) * (1.0 - p.pex4 * sgn(kx_)) * p.lex).min(1.0);
    let kx = fz * (p.pkx1 + p.pkx2 * dfz) * (p.pkx3 * dfz).exp() * p.lkx;
    let bx = div0(kx, cx * dx);
    let svx = fz * (p.pvx1 + p.pvx2 * dfz) * p.lvx * lmux;
    Long { fx0: dx * mf_arg(bx, cx, ex, kx_).sin() + svx, kx }
}

/// Pure lateral slip: F_y0 and what combined slip and M_z reuse.
#[derive(Debug, Clone, Copy)]
struct Lat {
    fy0: f64,
    ky: f64,
    mu_y: f64,
    shy: f64,
    svy: f64,
    by: f64,
    cy: f64,
}

fn lat_pure(p: &TyreParams, ld: &Load, alpha: f64, gamma: f64, lmuy: f64) -> Lat {
    let (fz, dfz) = (ld.fz, ld.dfz);
    let gy = gamma * p.lgay;
    let shy = (p.phy1 + p.phy2 * dfz) * p.lhy + p.phy3 * gy;
    let ay = alpha + shy;
    let cy = p.pcy1 * p.lcy;
    let mu_y = (p.pdy1 + p.pdy2 * dfz) * (1.0 - p.pdy3 * gy * gy) * lmuy;
    let dy = mu_y * fz;
    let ey = ((p.pey1 + p.pey2 * dfz) * (1.0 - (p.pey3 + p.pey4 * gy) * sgn(ay)) * p.ley).min(1.0);
    let ky = p.pky1 * ld.fz0s * sin_2atan(fz / (p.pky2 * ld.fz0s)) * (1.0 - p.pky3 * gy.abs()) * p.lky;
    let by = div0(ky, cy * dy);
    let svy = fz * ((p.pvy1 + p.pvy2 * dfz) * p.lvy + (p.pvy3 + p.pvy4 * dfz) * gy) * lmuy;
    Lat { fy0: dy * mf_arg(by, cy, ey, ay).sin() + svy, ky, mu_y, shy, svy, by, cy }
}

/// The aligning-moment coefficients (trail and residual torque) of one load and camber.
struct Align {
    at: f64,
    ar: f64,
    bt: f64,
    ct: f64,
    dt: f64,
    et: f64,
    br: f64,
    dr: f64,
}

fn align(p: &TyreParams, ld: &Load, alpha: f64, gamma: f64, y: &Lat, lmuy: f64) -> Align {
    let (fz, dfz) = (ld.fz, ld.dfz);
    let gz = gamma * p.lgaz;
    let r0 = p.unloaded_radius;
    let sht = p.qhz1 + p.qhz2 * dfz + (p.qhz3 + p.qhz4 * dfz) * gz;
    let at = alpha + sht;
    let shf = y.shy + div0(y.svy, y.ky);
    let ar = alpha + shf;
    let ky_mu = div0(p.lky, lmuy);
    let bt = (p.qbz1 + p.qbz2 * dfz + p.qbz3 * dfz * dfz) * (1.0 + p.qbz4 * gz + p.qbz5 * gz.abs()) * ky_mu;
    let ct = p.qcz1;
    let dt = fz * (p.qdz1 + p.qdz2 * dfz) * (1.0 + p.qdz3 * gz + p.qdz4 * gz * gz) * (r0 / ld.fz0s) * p.ltr;
    let et = ((p.qez1 + p.qez2 * dfz + p.qez3 * dfz * dfz)
        * (1.0 + (p.qez4 + p.qez5 * gz) * std::f64::consts::FRAC_2_PI * (bt * ct * at).atan()))
    .min(1.0);
    let br = p.qbz9 * ky_mu + p.qbz10 * y.by * y.cy;
    let dr = fz * ((p.qdz6 + p.qdz7 * dfz) * p.lres + (p.qdz8 + p.qdz9 * dfz) * gz) * r0 * lmuy;
    Align { at, ar, bt, ct, dt, et, br, dr }
}

impl Align {
    /// Pneumatic trail t and residual torque M_zr at the (equivalent) slip angles `at`, `ar`.
    fn trail_residual(&self, at: f64, ar: f64, alpha: f64) -> (f64, f64) {
        let ca = alpha.cos();
        let t = self.dt * mf_arg(self.bt, self.ct, self.et, at).cos() * ca;
        let mzr = self.dr * cos_atan(self.br * ar) * ca;
        (t, mzr)
    }
}

fn lambda(x: f64) -> f64 {
    // NaN.max(0) = 0: a NaN multiplier counts as no grip rather than poisoning every output.
    x.max(0.0)
}

fn zero(fz: f64) -> TyreForces {
    TyreForces { fz: fz.max(0.0), ..Default::default() }
}

/// Pure longitudinal slip F_x0(κ, F_z, γ) [N] (α ignored).
pub fn pure_fx(p: &TyreParams, s: &SlipInput) -> f64 {
    let Some(ld) = Load::new(p, s.fz) else { return 0.0 };
    long_pure(p, &ld, s.kappa, s.gamma, p.lmux * lambda(s.lambda_mu_x)).fx0 * ld.scale
}

/// Pure lateral slip F_y0(α, F_z, γ) [N] (κ ignored).
pub fn pure_fy(p: &TyreParams, s: &SlipInput) -> f64 {
    let Some(ld) = Load::new(p, s.fz) else { return 0.0 };
    lat_pure(p, &ld, s.alpha, s.gamma, p.lmuy * lambda(s.lambda_mu_y)).fy0 * ld.scale
}

/// Pure-slip aligning moment M_z0(α, F_z, γ) = −t F_y0 + M_zr [N·m] (κ ignored).
pub fn pure_mz(p: &TyreParams, s: &SlipInput) -> f64 {
    let Some(ld) = Load::new(p, s.fz) else { return 0.0 };
    let lmuy = p.lmuy * lambda(s.lambda_mu_y);
    let y = lat_pure(p, &ld, s.alpha, s.gamma, lmuy);
    let a = align(p, &ld, s.alpha, s.gamma, &y, lmuy);
    let (t, mzr) = a.trail_residual(a.at, a.ar, s.alpha);
    (-t * y.fy0 + mzr) * ld.scale
}

/// The combined-slip weighting function G_xα(κ, α, F_z) (1 at α = 0).
pub fn g_x_alpha(p: &TyreParams, fz: f64, kappa: f64, alpha: f64) -> f64 {
    let Some(ld) = Load::new(p, fz) else { return 1.0 };
    gxa(p, &ld, kappa, alpha)
}

fn gxa(p: &TyreParams, ld: &Load, kappa: f64, alpha: f64) -> f64 {
    let shxa = p.rhx1;
    let bxa = p.rbx1 * cos_atan(p.rbx2 * kappa) * p.lxal;
    let cxa = p.rcx1;
    let exa = (p.rex1 + p.rex2 * ld.dfz).min(1.0);
    let g0 = mf_arg(bxa, cxa, exa, shxa).cos();
    mf_arg(bxa, cxa, exa, alpha + shxa).cos() / g0
}

/// The combined-slip weighting function G_yκ(κ, α, F_z) (1 at κ = 0).
pub fn g_y_kappa(p: &TyreParams, fz: f64, kappa: f64, alpha: f64) -> f64 {
    let Some(ld) = Load::new(p, fz) else { return 1.0 };
    gyk(p, &ld, kappa, alpha)
}

fn gyk(p: &TyreParams, ld: &Load, kappa: f64, alpha: f64) -> f64 {
    let shyk = p.rhy1 + p.rhy2 * ld.dfz;
    let byk = p.rby1 * cos_atan(p.rby2 * (alpha - p.rby3)) * p.lyka;
    let cyk = p.rcy1;
    let eyk = (p.rey1 + p.rey2 * ld.dfz).min(1.0);
    let g0 = mf_arg(byk, cyk, eyk, shyk).cos();
    mf_arg(byk, cyk, eyk, kappa + shyk).cos() / g0
}

/// The κ-induced side force S_Vyκ [N] at the formula's load.
fn svyk(p: &TyreParams, ld: &Load, s: &SlipInput, mu_y: f64) -> f64 {
    let gy = s.gamma * p.lgay;
    let dvyk = mu_y * ld.fz * (p.rvy1 + p.rvy2 * ld.dfz + p.rvy3 * gy) * cos_atan(p.rvy4 * s.alpha);
    dvyk * (p.rvy5 * (p.rvy6 * s.kappa).atan()).sin() * p.lvyka
}

/// Combined slip, full MF 5.2 / PAC2002: F_x, F_y, M_z (with the s-arm of F_x), M_y, M_x.
pub fn steady_state(p: &TyreParams, s: &SlipInput) -> TyreForces {
    let Some(ld) = Load::new(p, s.fz) else { return zero(s.fz) };
    let lmux = p.lmux * lambda(s.lambda_mu_x);
    let lmuy = p.lmuy * lambda(s.lambda_mu_y);
    let x = long_pure(p, &ld, s.kappa, s.gamma, lmux);
    let y = lat_pure(p, &ld, s.alpha, s.gamma, lmuy);

    let fx = gxa(p, &ld, s.kappa, s.alpha) * x.fx0;
    let svyk = svyk(p, &ld, s, y.mu_y);
    let fy = gyk(p, &ld, s.kappa, s.alpha) * y.fy0 + svyk;

    // Combined M_z: equivalent slip angles (PAC2002, with tan).
    let a = align(p, &ld, s.alpha, s.gamma, &y, lmuy);
    let r = div0(x.kx, y.ky) * s.kappa;
    let r2 = r * r;
    let eq = |ang: f64| (ang.tan().powi(2) + r2).sqrt().atan() * sgn(ang);
    let (t, mzr) = a.trail_residual(eq(a.at), eq(a.ar), s.alpha);
    let r0 = p.unloaded_radius;
    let gz = s.gamma * p.lgaz;
    let arm = r0 * (p.ssz1 + p.ssz2 * fy / ld.fz0s + (p.ssz3 + p.ssz4 * ld.dfz) * gz) * p.ls;
    let mz = -t * (fy - svyk) + mzr + arm * fx;

    // Rolling resistance and overturning moment (F_z0 = FNOMIN).
    let vr = s.vx / p.longvl;
    let my =
        -sgn(s.vx) * r0 * ld.fz * p.lmy * (p.qsy1 + p.qsy2 * fx / p.fnomin + p.qsy3 * vr.abs() + p.qsy4 * vr.powi(4));
    let mx = r0 * ld.fz * (p.qsx1 * p.lvmx - p.qsx2 * s.gamma + p.qsx3 * fy / p.fnomin) * p.lmx;

    let k = ld.scale;
    TyreForces { fx: fx * k, fy: fy * k, fz: s.fz, mx: mx * k, my: my * k, mz: mz * k, fz_limited: ld.limited }
}

/// Slip stiffnesses at load `fz`, no camber: (K_x = ∂F_x0/∂κ, K_y = ∂F_y0/∂α at zero slip) [N/1, N/rad],
/// the file's friction. These are B C D of the pure-slip curves (4.E15, 4.E25).
pub fn slip_stiffness(p: &TyreParams, fz: f64) -> (f64, f64) {
    let Some(ld) = Load::new(p, fz) else { return (0.0, 0.0) };
    let x = long_pure(p, &ld, 0.0, 0.0, p.lmux);
    let y = lat_pure(p, &ld, 0.0, 0.0, p.lmuy);
    (x.kx * ld.scale, y.ky * ld.scale)
}

/// Peak friction coefficients (μ_x, μ_y) = D/F_z at load `fz`, no camber, the file's friction.
pub fn peak_mu(p: &TyreParams, fz: f64) -> (f64, f64) {
    let Some(ld) = Load::new(p, fz) else { return (0.0, 0.0) };
    ((p.pdx1 + p.pdx2 * ld.dfz) * p.lmux, (p.pdy1 + p.pdy2 * ld.dfz) * p.lmuy)
}

impl TyreParams {
    /// PDX1 · LMUX: the file's peak F_x friction at nominal load.
    pub fn mu_file_x(&self) -> f64 {
        self.pdx1 * self.lmux
    }

    /// PDY1 · LMUY: the file's peak F_y friction at nominal load.
    pub fn mu_file_y(&self) -> f64 {
        self.pdy1 * self.lmuy
    }

    /// Relaxation lengths (σ_κ, σ_α) [m] at load `fz`, no camber (PAC2002 / MF 5.2 form, Pacejka 2006
    /// §4.3.2; F_z0 = FNOMIN, F_z0' = LFZO F_z0, df_z as in the formula, F_z limited to [0, FZMAX]):
    ///
    /// ```text
    /// σ_κ = F_z (PTX1 + PTX2 df_z) exp(−PTX3 df_z) (R0 / F_z0) LSGKP
    /// σ_α = PTY1 sin(2 atan(F_z / (PTY2 F_z0'))) R0 LFZO LSGAL
    /// ```
    pub fn relaxation_lengths(&self, fz: f64) -> (f64, f64) {
        let fz = if fz > 0.0 { fz.min(self.fzmax) } else { 0.0 };
        let fz0s = self.lfzo * self.fnomin;
        let dfz = (fz - fz0s) / fz0s;
        let r0 = self.unloaded_radius;
        let sk = fz * (self.ptx1 + self.ptx2 * dfz) * (-self.ptx3 * dfz).exp() * (r0 / self.fnomin) * self.lsgkp;
        let sa = self.pty1 * (2.0 * (fz / (self.pty2 * fz0s)).atan()).sin() * r0 * self.lfzo * self.lsgal;
        (sk, sa)
    }

    /// Effective rolling radius R_e [m] at load `fz` (MF-Tyre form, Pacejka 2006 §9.2.3):
    ///
    /// ```text
    /// R_e = R0 − ρ_Fz0 (DREFF atan(BREFF ρ_d) + FREFF ρ_d),  ρ_Fz0 = F_z0 / C_z,  ρ_d = ρ / ρ_Fz0,
    /// ρ = F_z / C_z,  C_z = VERTICAL_STIFFNESS · LCZ,  F_z0 = FNOMIN
    /// ```
    /// (F_z < 0 counts as 0: R_e = R0 off the road).
    pub fn effective_rolling_radius(&self, fz: f64) -> f64 {
        let cz = self.vertical_stiffness * self.lcz;
        let rho = fz.max(0.0) / cz;
        let rho0 = self.fnomin / cz;
        let rd = rho / rho0;
        self.unloaded_radius - rho0 * (self.dreff * (self.breff * rd).atan() + self.freff * rd)
    }

    /// The load range of the formula [N]: (FZMIN, FZMAX).
    pub fn load_range(&self) -> (f64, f64) {
        (self.fzmin, self.fzmax)
    }

    /// Checks the values the formula divides by or scales with; Err((key, why)).
    pub(crate) fn validate(&self) -> Result<(), (&'static str, &'static str)> {
        let pos: [(&'static str, f64); 5] = [
            ("FNOMIN", self.fnomin),
            ("UNLOADED_RADIUS", self.unloaded_radius),
            ("VERTICAL_STIFFNESS", self.vertical_stiffness),
            ("LONGVL", self.longvl),
            ("LFZO", self.lfzo),
        ];
        for (k, v) in pos {
            if v.is_nan() || v <= 0.0 {
                return Err((k, "must be > 0"));
            }
        }
        if self.lcz.is_nan() || self.lcz <= 0.0 {
            return Err(("LCZ", "must be > 0"));
        }
        let nonzero: [(&'static str, f64); 5] =
            [("PCX1", self.pcx1), ("PDX1", self.pdx1), ("PCY1", self.pcy1), ("PDY1", self.pdy1), ("PKY2", self.pky2)];
        for (k, v) in nonzero {
            if v == 0.0 {
                return Err((k, "must not be 0 (the Magic Formula divides by it)"));
            }
        }
        if self.fzmin < 0.0 {
            return Err(("FZMIN", "must be ≥ 0 N"));
        }
        if self.fzmax.is_nan() || self.fzmax <= self.fzmin {
            return Err(("FZMAX", "must be > FZMIN"));
        }
        Ok(())
    }
}

/// Characteristic curves of a tyre, one per load: what `wheelroad tyre curves` writes and plots.
#[derive(Debug, Clone, PartialEq)]
pub struct Curves {
    /// The loads [N].
    pub loads: Vec<f64>,
    /// κ grid [1] of F_x–κ (α = 0).
    pub kappa: Vec<f64>,
    /// F_x [N] per load over `kappa`.
    pub fx: Vec<Vec<f64>>,
    /// α grid [rad] of F_y–α and M_z–α (κ = 0).
    pub alpha: Vec<f64>,
    /// F_y [N] per load over `alpha`.
    pub fy: Vec<Vec<f64>>,
    /// M_z [N·m] per load over `alpha`.
    pub mz: Vec<Vec<f64>>,
    /// The fixed slip angles [rad] of the combined-slip curves.
    pub ellipse_alpha: Vec<f64>,
    /// Combined slip: per load, per fixed α, (F_x, F_y) [N] over `kappa`.
    pub ellipse: Vec<Vec<(Vec<f64>, Vec<f64>)>>,
    /// F_z grid [N] of R_e–F_z.
    pub re_fz: Vec<f64>,
    /// R_e [m] over `re_fz`.
    pub re: Vec<f64>,
}

/// The slip angles of the combined-slip curves [rad]: 1°, 2°, 4°, 8°.
pub const ELLIPSE_ALPHA_DEG: [f64; 4] = [1.0, 2.0, 4.0, 8.0];

/// The characteristic curves at `loads` [N] with `n` points each (κ ∈ [−1, 1], α ∈ [−0.35, 0.35] rad,
/// F_z ∈ [0, FZMAX] or [0, 2.5 FNOMIN] without FZMAX), no camber, V_x = LONGVL, the file's friction.
pub fn curves(p: &TyreParams, loads: &[f64], n: usize) -> Curves {
    let n = n.max(2);
    let grid = |a: f64, b: f64| -> Vec<f64> { (0..n).map(|i| a + (b - a) * i as f64 / (n - 1) as f64).collect() };
    let kappa = grid(-1.0, 1.0);
    let alpha = grid(-0.35, 0.35);
    let fz_top = if p.fzmax.is_finite() { p.fzmax } else { 2.5 * p.fnomin };
    let re_fz = grid(0.0, fz_top);
    let re = re_fz.iter().map(|&f| p.effective_rolling_radius(f)).collect();
    let ellipse_alpha: Vec<f64> = ELLIPSE_ALPHA_DEG.iter().map(|d| d.to_radians()).collect();
    let (mut fx, mut fy, mut mz, mut ellipse) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for &fz in loads {
        let base = SlipInput::new(fz, p.longvl);
        fx.push(kappa.iter().map(|&k| steady_state(p, &SlipInput { kappa: k, ..base }).fx).collect());
        let lat: Vec<TyreForces> = alpha.iter().map(|&a| steady_state(p, &SlipInput { alpha: a, ..base })).collect();
        fy.push(lat.iter().map(|f| f.fy).collect());
        mz.push(lat.iter().map(|f| f.mz).collect());
        ellipse.push(
            ellipse_alpha
                .iter()
                .map(|&a| {
                    let f: Vec<TyreForces> =
                        kappa.iter().map(|&k| steady_state(p, &SlipInput { kappa: k, alpha: a, ..base })).collect();
                    (f.iter().map(|f| f.fx).collect(), f.iter().map(|f| f.fy).collect())
                })
                .collect(),
        );
    }
    Curves { loads: loads.to_vec(), kappa, fx, alpha, fy, mz, ellipse_alpha, ellipse, re_fz, re }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shared(name: &str) -> TyreParams {
        let path = crate::tyre::shared_data_dir().join("tyres").join(name);
        TyreParams::from_file(&path).unwrap_or_else(|e| panic!("{e}")).0
    }

    fn input(fz: f64, kappa: f64, alpha: f64) -> SlipInput {
        SlipInput { kappa, alpha, ..SlipInput::new(fz, 16.7) }
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs().max(1e-300)
    }

    /// The maximum of f on [a, b] (unimodal there) by golden-section search.
    fn golden_max(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> (f64, f64) {
        let g = (5f64.sqrt() - 1.0) / 2.0;
        let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
        for _ in 0..200 {
            if f(c) > f(d) {
                b = d;
            } else {
                a = c;
            }
            c = b - g * (b - a);
            d = a + g * (b - a);
        }
        let x = 0.5 * (a + b);
        (x, f(x))
    }

    /// The peak of g over x in (lo, hi): a grid to bracket it, then golden section.
    fn peak(g: impl Fn(f64) -> f64, lo: f64, hi: f64) -> f64 {
        let n = 2000;
        let xs: Vec<f64> = (0..=n).map(|i| lo + (hi - lo) * i as f64 / n as f64).collect();
        let (mut best, mut bv) = (0, f64::NEG_INFINITY);
        for (i, &x) in xs.iter().enumerate() {
            if g(x) > bv {
                bv = g(x);
                best = i;
            }
        }
        let a = xs[best.saturating_sub(1)];
        let b = xs[(best + 1).min(n)];
        golden_max(&g, a, b).1
    }

    #[test]
    fn builtin_tyres_equal_the_shared_files_in_every_coefficient() {
        for (builtin, file) in [
            (TyreParams::builtin_truck(), "truck_315_80R22.5_pac2002.tir"),
            (TyreParams::builtin_car(), "car_245_40R18_pac2002.tir"),
        ] {
            let s = shared(file);
            for c in COEFFICIENTS {
                assert_eq!(builtin.get(c.key), s.get(c.key), "{file}: {}", c.key);
            }
            assert_eq!(builtin.side, s.side);
            assert_eq!(builtin.property_file_format, s.property_file_format);
        }
        let t = TyreParams::builtin_truck();
        assert_eq!((t.fnomin, t.unloaded_radius, t.pdx1, t.pky1), (35000.0, 0.548, 0.77751, -10.289));
    }

    #[test]
    fn slope_at_zero_slip_is_the_slip_stiffness() {
        for p in [TyreParams::builtin_truck(), TyreParams::builtin_car()] {
            for f in [0.5, 1.0, 1.7] {
                let fz = f * p.fnomin;
                let fz0 = p.lfzo * p.fnomin;
                let dfz = (fz - fz0) / fz0;
                // K_x from the PKX terms, K_y from the PKY terms, by hand.
                let kx = fz * (p.pkx1 + p.pkx2 * dfz) * (p.pkx3 * dfz).exp();
                let ky = p.pky1 * fz0 * (2.0 * (fz / (p.pky2 * fz0)).atan()).sin();
                let shx = p.phx1 + p.phx2 * dfz;
                let shy = p.phy1 + p.phy2 * dfz;
                let h = 1e-6;
                let dx = (pure_fx(&p, &input(fz, -shx + h, 0.0)) - pure_fx(&p, &input(fz, -shx - h, 0.0))) / (2.0 * h);
                let dy = (pure_fy(&p, &input(fz, 0.0, -shy + h)) - pure_fy(&p, &input(fz, 0.0, -shy - h))) / (2.0 * h);
                assert!(rel(dx, kx) < 1e-6, "{}: K_x {dx} vs {kx}", p.name);
                assert!(rel(dy, ky) < 1e-6, "{}: K_y {dy} vs {ky}", p.name);
                let (kx2, ky2) = slip_stiffness(&p, fz);
                assert!(rel(kx2, kx) < 1e-12 && rel(ky2, ky) < 1e-12);
            }
        }
        // The file's sign: PKY1 < 0 → F_y < 0 for α > 0, and the aligning moment turns back (M_z F_y < 0).
        let p = TyreParams::builtin_truck();
        let f = steady_state(&p, &input(p.fnomin, 0.0, 2f64.to_radians()));
        assert!(f.fy < 0.0 && f.mz > 0.0, "{f:?}");
    }

    #[test]
    fn peak_fx_is_d_plus_svx() {
        for p in [TyreParams::builtin_truck(), TyreParams::builtin_car()] {
            for f in [1.0, 1.5] {
                let fz = f * p.fnomin;
                let fz0 = p.lfzo * p.fnomin;
                let dfz = (fz - fz0) / fz0;
                let dx = (p.pdx1 + p.pdx2 * dfz) * fz;
                let svx = fz * (p.pvx1 + p.pvx2 * dfz);
                let top = peak(|k| pure_fx(&p, &input(fz, k, 0.0)), 0.0, 1.0);
                assert!(rel(top, dx + svx) < 1e-9, "{}: peak {top} vs D_x + S_Vx {}", p.name, dx + svx);
                let bottom = -peak(|k| -pure_fx(&p, &input(fz, k, 0.0)), -1.0, 0.0);
                assert!(rel(bottom, -dx + svx) < 1e-9, "{}: braking peak {bottom} vs {}", p.name, -dx + svx);
                let dy = (p.pdy1 + p.pdy2 * dfz) * fz;
                let svy = fz * (p.pvy1 + p.pvy2 * dfz);
                // PKY1 < 0: the positive peak of F_y is at α < 0.
                let top_y = peak(|a| pure_fy(&p, &input(fz, 0.0, a)), -1.2, 0.0);
                assert!(rel(top_y, dy + svy) < 1e-9, "{}: F_y peak {top_y} vs {}", p.name, dy + svy);
            }
        }
    }

    #[test]
    fn fx_is_odd_about_the_shifts_and_pex4_makes_it_asymmetric() {
        let mut p = TyreParams::builtin_truck();
        let fz = p.fnomin;
        let (shx, svx) = (p.phx1, fz * p.pvx1);
        let pair = |p: &TyreParams, u: f64| {
            (pure_fx(p, &input(fz, -shx + u, 0.0)) - svx, pure_fx(p, &input(fz, -shx - u, 0.0)) - svx)
        };
        // The file's PEX4 = 2.65e-6 ≠ 0: driving and braking curves differ (slightly) beyond the peak.
        let (a, b) = pair(&p, 0.3);
        assert!((a + b).abs() > 1e-8 * a.abs(), "{a} {b}");
        p.pex4 = 0.0;
        for u in [1e-3, 0.02, 0.1, 0.3, 0.9] {
            let (a, b) = pair(&p, u);
            assert!((a + b).abs() < 1e-9 * a.abs(), "u {u}: {a} {b}");
        }
    }

    #[test]
    fn weighting_functions_are_one_without_the_other_slip_and_combined_fx_is_smaller() {
        let p = TyreParams::builtin_truck();
        let fz = p.fnomin;
        for k in [-0.5, -0.1, 0.0, 0.05, 0.3] {
            assert!((g_x_alpha(&p, fz, k, 0.0) - 1.0).abs() < 1e-15);
        }
        for a in [-0.3, -0.05, 0.0, 0.02, 0.2] {
            assert!((g_y_kappa(&p, fz, 0.0, a) - 1.0).abs() < 1e-15);
            let s = input(fz, 0.0, a);
            assert!(rel(steady_state(&p, &s).fy, pure_fy(&p, &s)) < 1e-14);
        }
        for k in [-0.8, -0.2, -0.05, 0.03, 0.1, 0.4] {
            for a in [0.0, 0.01, 0.05, 0.1, 0.2, 0.5, -0.05, -0.2] {
                let s = input(fz, k, a);
                let (c, pure) = (steady_state(&p, &s).fx, pure_fx(&p, &s));
                assert!(c.abs() <= pure.abs() * (1.0 + 1e-12), "κ {k} α {a}: {c} vs {pure}");
            }
        }
        // A real reduction at a large slip angle.
        let s = input(fz, 0.1, 0.2);
        assert!(steady_state(&p, &s).fx.abs() < 0.8 * pure_fx(&p, &s).abs());
        // The car file has no combined-slip block: the defaults (0) give no reduction.
        let c = TyreParams::builtin_car();
        assert!((g_x_alpha(&c, c.fnomin, 0.1, 0.2) - 1.0).abs() < 1e-15);
    }

    #[test]
    fn combined_mz_at_zero_kappa_is_pure_mz_plus_the_fx_arm() {
        let p = TyreParams::builtin_truck();
        let fz = p.fnomin;
        for a in [-0.2, -0.03, 0.01, 0.05, 0.3] {
            let s = input(fz, 0.0, a);
            let f = steady_state(&p, &s);
            let arm = p.unloaded_radius * (p.ssz1 + p.ssz2 * f.fy / fz);
            let expect = pure_mz(&p, &s) + arm * f.fx;
            assert!((f.mz - expect).abs() < 1e-9 * expect.abs().max(1.0), "α {a}: {} vs {expect}", f.mz);
        }
        // Braking at a slip angle changes M_z (the s-arm and the equivalent slip angles).
        let f0 = steady_state(&p, &input(fz, 0.0, 0.05));
        let f1 = steady_state(&p, &input(fz, -0.1, 0.05));
        assert!((f1.mz - f0.mz).abs() > 0.01 * f0.mz.abs());
    }

    #[test]
    fn scaling_factors_do_what_they_name() {
        let base = TyreParams::builtin_truck();
        let fz = base.fnomin;
        let peak_x = |p: &TyreParams| peak(|k| pure_fx(p, &input(fz, k, 0.0)), 0.0, 1.0);
        let peak_y = |p: &TyreParams| peak(|a| pure_fy(p, &input(fz, 0.0, a)), -1.2, 0.0);
        let slope = |p: &TyreParams| slip_stiffness(p, fz);
        let mut p = base.clone();
        p.lmux = 0.5;
        assert!(rel(peak_x(&p), 0.5 * peak_x(&base)) < 1e-9);
        p = base.clone();
        p.lmuy = 0.5;
        assert!(rel(peak_y(&p), 0.5 * peak_y(&base)) < 1e-9);
        p = base.clone();
        p.lkx = 2.0;
        assert!(rel(slope(&p).0, 2.0 * slope(&base).0) < 1e-12);
        let h = 1e-6;
        let d = |p: &TyreParams| {
            (pure_fx(p, &input(fz, -p.phx1 + h, 0.0)) - pure_fx(p, &input(fz, -p.phx1 - h, 0.0))) / (2.0 * h)
        };
        assert!(rel(d(&p), 2.0 * d(&base)) < 1e-6);
        p = base.clone();
        p.lky = 2.0;
        assert!(rel(slope(&p).1, 2.0 * slope(&base).1) < 1e-12);
        // λ_μ of the input multiplies LMUX / LMUY: the same as editing the file.
        let mut half = base.clone();
        half.lmux = 0.5;
        half.lmuy = 0.5;
        for (k, a) in [(0.05, 0.02), (-0.3, 0.1), (0.0, -0.2)] {
            let s = SlipInput { lambda_mu_x: 0.5, lambda_mu_y: 0.5, ..input(fz, k, a) };
            let (x, y) = (steady_state(&base, &s), steady_state(&half, &input(fz, k, a)));
            assert!(rel(x.fx, y.fx) < 1e-14 && rel(x.fy, y.fy) < 1e-14 && rel(x.mz, y.mz) < 1e-14);
        }
        // Zero grip: zero forces, no NaN.
        let s = SlipInput { lambda_mu_x: 0.0, lambda_mu_y: 0.0, ..input(fz, 0.1, 0.1) };
        let f = steady_state(&base, &s);
        assert!(f.fx == 0.0 && f.fy == 0.0 && f.mz == 0.0, "{f:?}");
    }

    #[test]
    fn rolling_radius_relaxation_and_moments_by_hand() {
        let p = TyreParams::builtin_truck();
        // R_e at F_z = FNOMIN: ρ_d = 1.
        let re = 0.548 - (35000.0 / 1e6) * (0.5 * 3.5f64.atan() + (-0.005));
        assert!((p.effective_rolling_radius(35000.0) - re).abs() < 1e-15);
        assert_eq!(p.effective_rolling_radius(0.0), 0.548);
        assert!(p.effective_rolling_radius(70000.0) < re);
        let (sk, sa) = p.relaxation_lengths(35000.0);
        assert!((sk - 1.5 * 0.548).abs() < 1e-12, "{sk}");
        assert!((sa - 1.2 * (2.0 * (1.0f64 / 2.5).atan()).sin() * 0.548).abs() < 1e-12, "{sa}");
        // M_y free rolling at LONGVL: −R0 F_z QSY1 (QSY2..4 are 0 in this file); backwards it turns.
        let f = steady_state(&p, &SlipInput::new(35000.0, 16.7));
        assert!((f.my + 0.548 * 35000.0 * 0.008).abs() < 1e-9, "{}", f.my);
        assert!((steady_state(&p, &SlipInput::new(35000.0, -16.7)).my - 0.548 * 35000.0 * 0.008).abs() < 1e-9);
        // M_x with the QSX terms set.
        let mut q = p.clone();
        q.qsx1 = 0.01;
        q.qsx2 = 0.5;
        q.qsx3 = 0.2;
        let s = SlipInput { gamma: 0.02, ..input(35000.0, 0.0, 0.03) };
        let f = steady_state(&q, &s);
        let mx = 0.548 * 35000.0 * (0.01 - 0.5 * 0.02 + 0.2 * f.fy / 35000.0);
        assert!((f.mx - mx).abs() < 1e-9 * mx.abs(), "{} vs {mx}", f.mx);
        assert_eq!(steady_state(&p, &s).mx, 0.0);
    }

    #[test]
    fn load_is_limited_to_the_file_range_and_reported() {
        let p = TyreParams::builtin_truck();
        assert_eq!((p.fzmin, p.fzmax), (1750.0, 78750.0));
        let at = |fz: f64| steady_state(&p, &input(fz, 0.1, 0.05));
        assert!(!at(35000.0).fz_limited && !at(1750.0).fz_limited && !at(78750.0).fz_limited);
        let (hi, top) = (at(100_000.0), at(78750.0));
        assert!(hi.fz_limited && hi.fx == top.fx && hi.fy == top.fy && hi.mz == top.mz && hi.fz == 100_000.0);
        let (lo, bottom) = (at(700.0), at(1750.0));
        assert!(lo.fz_limited);
        assert!(rel(lo.fx, bottom.fx * 0.4) < 1e-14 && rel(lo.fy, bottom.fy * 0.4) < 1e-14);
        for fz in [0.0, -10.0, f64::NAN] {
            let f = at(fz);
            assert!(f.fx == 0.0 && f.fy == 0.0 && f.mz == 0.0 && f.my == 0.0 && !f.fz_limited, "{fz}: {f:?}");
        }
        // Above FZMAX this fit's slip stiffness would turn negative; limited, it stays positive.
        assert!(slip_stiffness(&p, 150_000.0).0 > 0.0);
    }

    #[test]
    fn curves_have_the_asked_shape() {
        let p = TyreParams::builtin_truck();
        let c = curves(&p, &[17500.0, 35000.0], 1000);
        assert_eq!((c.kappa.len(), c.fx.len(), c.fx[1].len(), c.ellipse[0].len()), (1000, 2, 1000, 4));
        assert_eq!(c.re.len(), 1000);
        // More load, more peak force.
        let mx = |v: &[f64]| v.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b));
        assert!(mx(&c.fx[1]) > mx(&c.fx[0]));
    }
}
