//! Tatra 815: spatial 9-DOF lorry model for pavement load ("Dynamic load on pavement —
//! numerical analysis"; docs/tatra815.md).
//!
//! Degrees of freedom (docs/tatra815.md, "Degrees of freedom"), all measured
//! from static equilibrium:
//!
//! | r  | meaning                         | output name         | mass/inertia |
//! |----|---------------------------------|---------------------|--------------|
//! | r1 | body bounce                     | `body.z`            | m1           |
//! | r2 | body pitch                      | `body.pitch`        | I_y1         |
//! | r3 | body roll                       | `body.roll`         | I_x1         |
//! | r4 | front right wheel vertical      | `wheel.frontRight.z`| m2           |
//! | r5 | front left wheel vertical       | `wheel.frontLeft.z` | m3           |
//! | r6 | right bogie axle vertical       | `bogie.right.z`     | m4           |
//! | r7 | right bogie pitch               | `bogie.right.pitch` | I_y4         |
//! | r8 | left bogie axle vertical        | `bogie.left.z`      | m5           |
//! | r9 | left bogie pitch                | `bogie.left.pitch`  | I_y5         |
//!
//! Ten springs (docs/tatra815.md, "Springs", the table of Aᵀ): rows 1–4 the suspension
//! (front right, front left, rear right, rear left), rows 5–10 the tyres in
//! the order used everywhere in this model (index 0..5): frontRight,
//! frontLeft, rearRight1, rearRight2, rearLeft1, rearLeft2, where 1 is the
//! leading and 2 the trailing bogie axle.
//!
//! Equations (all docs/tatra815.md, "Equations"):
//! - elongation e = Aᵀ r − U, U the road height under each tyre (0 for the
//!   suspension rows);
//! - spring force s = k∘e + c∘ė with ė = Aᵀ ṙ − U̇. The road inputs are held
//!   constant over a communication step (FMI co-simulation inputs are
//!   piecewise constant), so U̇ = 0 inside a step (for a road inside the
//!   model, see "Road source" below);
//! - M r̈ = −A s, M = diag(m1, I_y1, I_x1, m2, m3, m4, I_y4, m5, I_y5);
//! - compressive tyre force (load on the pavement) F_j = F_j,static − s_j;
//!   unilateral law: a tyre cannot pull, so when F_j ≤ 0 the force is 0, the
//!   spring+damper force used in the dynamics is s_j = F_j,static (total
//!   force zero) and `liftOff_j` is true. The bilateral law keeps the linear
//!   law (F may be negative, liftOff always false).
//!
//! Static equilibrium under gravity g = 9.81 m/s²:
//! f_g = −g·[m1, 0, 0, m2, m3, m4, 0, m5, 0], K r_s = f_g with
//! K = A diag(k) Aᵀ, spring forces s_s = k∘(Aᵀ r_s), static tyre loads
//! F_j,static = −s_s,j for rows 5..10.
//!
//! Damping is not in the source (docs/tatra815.md, "Damping"): a damper beside every spring,
//! C = A diag(c) Aᵀ. Defaults (not in the source; damping ratio ≈0.3 per
//! corner): suspension 13 000 N·s/m front, 51 000 N·s/m rear, tyres
//! 2 000 N·s/m each.
//!
//! Road source (`road.source`, [`crate::road::source`]): `inputs` takes U
//! from the six `road.<tyre>.z` inputs, held over a communication step
//! (U̇ = 0), and starts in static equilibrium on the heights they hold at
//! initialization (an external road model's heights at X(0)). With a road inside the model (`iso8608`, `surface`, `file`) the
//! road is built once at initialization and the vehicle is put in static
//! equilibrium on it ([`Tatra815::settle_on_road`]); tyre j then sees its own
//! track ([`TYRE_TRACK`]) at its own position x_j = X − offset_j (offset 0
//! for the front axle, a + b ∓ c for the bogie axles: docs/tatra815.md, "Road input":
//! a delay in distance, not in time), at every RK4 stage time τ of a
//! sub-step from t_i, x_j(τ) = X(t_i) + v·(τ − t_i) − offset_j, and the road
//! moves under the tyre with U̇_j = v·∂z/∂x(x_j), which enters the tyre
//! damper through ė = Aᵀṙ − U̇.
//! The class and the surface are tunable: a change set while stepping
//! replaces the road ahead of the lorry from x_s = X + l_c/2 + v·h + margin
//! on, with a raised-cosine join, inside the road table
//! ([`Tatra815::apply_road_change`], [`BuiltRoad::spliced`]).
//!
//! Integration: fixed-step classical RK4 ([`crate::solver::rk4_step`],
//! docs/architecture.md, "Numerics") with internal step `solver.step`, landing exactly on the
//! communication point; or, with `solver.integrator = newmark`, Newmark's average-acceleration
//! method on the same sub-steps ([`newmark`], docs/tatra815.md "Newmark integration").
//!
//! Speed: the right-hand side is written for it (docs/tatra815.md, "How the
//! right-hand side is computed": A's sparsity, `Derived::new` precomputes
//! everything that depends on the parameters, the RK4 stages inlined through
//! [`rk4_step_with`]); `benches/tatra815_c.rs` times it side by side with a
//! hand-written C loop of the same operations (`benches/c/tatra815_ref.c`,
//! bit for bit the same results: `tests/c_reference.rs`); figures in
//! docs/benchmarks.md.

use nalgebra::{SMatrix, SVector, SymmetricEigen};

use std::path::PathBuf;
use std::sync::Arc;

use crate::model::{
    Context, DefaultExperiment, EnumType, Model, StateReader, StateWriter, StepOutcome, Table, Variability,
};
use crate::road::source::{self, BuiltRoad, HasRoad, RoadChange, RoadConfig, CHANGE_BLEND, CHANGE_MARGIN};
use crate::road::Track;
use crate::solver::{rk4_step_with, Rhs, DEFAULT_MAX_SUB_STEPS, MAX_MAX_SUB_STEPS, MIN_SOLVER_STEP};

/// Gravity [m/s²] used for the static equilibrium.
pub const G: f64 = 9.81;

/// Smallest mass [kg] of a body of the model (the table's `min`, inclusive
/// as FMI's): a mass must be > 0, and below 1 kg nothing is a lorry part.
const MIN_MASS: f64 = 1.0;
/// Smallest moment of inertia [kg·m²] (> 0 is required; 0.01 kg·m² is a
/// small wheel's).
const MIN_INERTIA: f64 = 0.01;
/// Smallest geometry length a…e [m] (> 0 is required; 1 cm).
const MIN_GEOMETRY: f64 = 0.01;
/// Smallest spring stiffness [N/m] (> 0 is required for a static
/// equilibrium: K must be positive definite).
const MIN_STIFFNESS: f64 = 1.0;

/// Tyre contact law (parameter `tyre.contactLaw`).
pub static CONTACT_LAW: EnumType = EnumType {
    name: "ContactLaw",
    description: "Vertical tyre contact law",
    items: &[
        ("unilateral", "Tyre cannot pull: the compressive force is clamped at 0 and the wheel lifts off"),
        ("bilateral", "Linear spring-damper law: the force may become negative (comparison with linear theory)"),
    ],
};

/// Where the road heights under the tyres come from (parameter `road.source`;
/// the shared enumeration of [`crate::road::source`]).
pub use crate::road::source::ROAD_SOURCE;

/// The `rk4` item of a `solver.integrator` enumeration (Tatra815's and Mis2's).
pub const RK4_ITEM: (&str, &str) = ("rk4", "Classical fourth-order Runge-Kutta with fixed internal step solver.step");

/// Integration method (parameter `solver.integrator`): RK4 or Newmark's method.
pub static INTEGRATOR: EnumType = EnumType {
    name: "Integrator",
    description: "Fixed-step integration method",
    items: &[
        RK4_ITEM,
        (
            "newmark",
            "Newmark average acceleration (gamma = 1/2, beta = 1/4) with fixed internal step solver.step: implicit, unconditionally stable, second order; tyre lift-off by an active-set iteration",
        ),
    ],
};

/// `solver.integrator` item of Newmark's method ([`newmark`]).
const NEWMARK: i32 = 2;

/// Tyre names, index 0..5 = spring rows 5..10 of docs/tatra815.md, "Springs".
pub const TYRES: [&str; 6] = ["frontRight", "frontLeft", "rearRight1", "rearRight2", "rearLeft1", "rearLeft2"];
/// The track each tyre runs on (tyre order of [`TYRES`]): right tyres on the
/// right track, left tyres on the left.
pub const TYRE_TRACK: [Track; 6] = [Track::Right, Track::Left, Track::Right, Track::Right, Track::Left, Track::Left];
const TYRE_TEXT: [&str; 6] = [
    "front right tyre (spring 5)",
    "front left tyre (spring 6)",
    "rear right tyre, leading bogie axle (spring 7)",
    "rear right tyre, trailing bogie axle (spring 8)",
    "rear left tyre, leading bogie axle (spring 9)",
    "rear left tyre, trailing bogie axle (spring 10)",
];
/// Suspension names, spring rows 1..4.
const SUSPENSIONS: [&str; 4] = ["frontRight", "frontLeft", "rearRight", "rearLeft"];
const SUSP_TEXT: [&str; 4] = [
    "front right suspension (spring 1)",
    "front left suspension (spring 2)",
    "rear right suspension (spring 3)",
    "rear left suspension (spring 4)",
];

/// Output names and units of r1..r9.
const DOF_NAMES: [(&str, &str); 9] = [
    ("body.z", "m"),
    ("body.pitch", "rad"),
    ("body.roll", "rad"),
    ("wheel.frontRight.z", "m"),
    ("wheel.frontLeft.z", "m"),
    ("bogie.right.z", "m"),
    ("bogie.right.pitch", "rad"),
    ("bogie.left.z", "m"),
    ("bogie.left.pitch", "rad"),
];
const DOF_TEXT: [&str; 9] = [
    "Body bounce r1 (from static equilibrium)",
    "Body pitch r2 (from static equilibrium)",
    "Body roll r3 (from static equilibrium)",
    "Front right wheel vertical displacement r4 (from static equilibrium)",
    "Front left wheel vertical displacement r5 (from static equilibrium)",
    "Right bogie axle vertical displacement r6 (from static equilibrium)",
    "Right bogie pitch r7 (from static equilibrium)",
    "Left bogie axle vertical displacement r8 (from static equilibrium)",
    "Left bogie pitch r9 (from static equilibrium)",
];

/// Parameter names of the diagonal of M, in M order (r1..r9).
const MASS_NAMES: [&str; 9] = [
    "body.mass",
    "body.pitchInertia",
    "body.rollInertia",
    "wheel.frontRight.mass",
    "wheel.frontLeft.mass",
    "bogie.right.mass",
    "bogie.right.pitchInertia",
    "bogie.left.mass",
    "bogie.left.pitchInertia",
];
const GEOM_NAMES: [&str; 5] = ["geometry.a", "geometry.b", "geometry.c", "geometry.d", "geometry.e"];

/// Number of states: r (9) and ṙ (9).
const NS: usize = 18;

fn spring_name(j: usize) -> String {
    if j < 4 {
        format!("suspension.{}", SUSPENSIONS[j])
    } else {
        format!("tyre.{}", TYRES[j - 4])
    }
}

/// The physical parameters every derived matrix depends on.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Params {
    /// diag(M): m1, I_y1, I_x1, m2, m3, m4, I_y4, m5, I_y5 (docs/tatra815.md, "Parameters and defaults").
    mass: [f64; 9],
    /// a, b, c, d, e [m] (docs/tatra815.md, "Parameters and defaults").
    geom: [f64; 5],
    /// Spring stiffnesses k_1..k_10 [N/m].
    k: [f64; 10],
    /// Damper coefficients c_1..c_10 [N·s/m] (not in the source).
    c: [f64; 10],
}

impl Default for Params {
    fn default() -> Self {
        let (ks_f, ks_r, kt_f, kt_r) = (143_716.5, 761_256.0, 1_275_300.0, 2_511_360.0);
        let (cs_f, cs_r, ct) = (13_000.0, 51_000.0, 2_000.0);
        Params {
            mass: [22_950.0, 62_298.0, 22_950.0, 455.0, 455.0, 1_070.0, 466.0, 1_070.0, 466.0],
            geom: [3.135, 1.075, 0.660, 0.993, 0.973],
            k: [ks_f, ks_f, ks_r, ks_r, kt_f, kt_f, kt_r, kt_r, kt_r, kt_r],
            c: [cs_f, cs_f, cs_r, cs_r, ct, ct, ct, ct, ct, ct],
        }
    }
}

impl Params {
    /// Aᵀ (10×9), row j = spring j's elongation in terms of r1..r9
    /// (docs/tatra815.md, "Springs").
    fn a_transposed(&self) -> [[f64; 9]; 10] {
        let [a, b, c, d, e] = self.geom;
        [
            [1.0, -a, -d, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [1.0, -a, d, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0],
            [1.0, b, -e, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0],
            [1.0, b, e, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, -c, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, c, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, -c],
            [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, c],
        ]
    }

    /// K = A diag(w) Aᵀ for spring weights w (k for stiffness, c for damping).
    fn assemble(&self, w: &[f64; 10]) -> SMatrix<f64, 9, 9> {
        let at = self.a_transposed();
        let mut k = SMatrix::<f64, 9, 9>::zeros();
        for (j, row) in at.iter().enumerate() {
            for p in 0..9 {
                if row[p] == 0.0 {
                    continue;
                }
                for q in 0..9 {
                    k[(p, q)] += row[p] * w[j] * row[q];
                }
            }
        }
        k
    }

    /// The stiffness matrix K = A diag(k) Aᵀ (docs/tatra815.md, "Equations").
    fn stiffness(&self) -> SMatrix<f64, 9, 9> {
        self.assemble(&self.k)
    }

    /// The mass matrix M = diag(m1, I_y1, I_x1, m2, m3, m4, I_y4, m5, I_y5).
    #[cfg(test)]
    fn mass_matrix(&self) -> SMatrix<f64, 9, 9> {
        SMatrix::<f64, 9, 9>::from_diagonal(&SVector::<f64, 9>::from(self.mass))
    }

    /// Checks every single-value and cross-parameter rule; the message names
    /// the variable and its value.
    fn validate(&self) -> Result<(), String> {
        for (i, &m) in self.mass.iter().enumerate() {
            // Indices 1, 2, 6, 8 are the moments of inertia (MASS_NAMES).
            let (lo, unit) = if matches!(i, 1 | 2 | 6 | 8) { (MIN_INERTIA, "kg.m2") } else { (MIN_MASS, "kg") };
            if !(m.is_finite() && m >= lo) {
                return Err(format!("{} = {m} {unit} is not physical: it must be >= {lo} {unit}", MASS_NAMES[i]));
            }
        }
        for (i, &g) in self.geom.iter().enumerate() {
            if !(g.is_finite() && g >= MIN_GEOMETRY) {
                return Err(format!(
                    "{} = {g} m is not physical: geometry lengths must be >= {MIN_GEOMETRY} m",
                    GEOM_NAMES[i]
                ));
            }
        }
        for j in 0..10 {
            let k = self.k[j];
            if !(k.is_finite() && k >= MIN_STIFFNESS) {
                return Err(format!(
                    "{}.k = {k} N/m is not physical: stiffness must be >= {MIN_STIFFNESS} N/m",
                    spring_name(j)
                ));
            }
            let c = self.c[j];
            if !(c.is_finite() && c >= 0.0) {
                return Err(format!("{}.c = {c} N.s/m is not physical: damping must be >= 0", spring_name(j)));
            }
        }
        let [a, b, c, _, _] = self.geom;
        if c >= a + b {
            return Err(format!(
                "geometry.c = {c} m must be < geometry.a + geometry.b = {} m (the leading bogie axle must lie behind the front axle)",
                a + b
            ));
        }
        Ok(())
    }
}

/// Every quantity precomputed from [`Params`] for the right-hand side and
/// the outputs, built by [`Derived::new`] and nowhere else: at
/// initialization (and when a saved state is loaded), so a change of any
/// mass, geometry length, stiffness or damper re-runs the whole
/// precomputation (`do_step` refuses to step while a parameter changed
/// since, see `dirty`).
#[derive(Clone, Debug)]
struct Derived {
    /// The parameters these were built from (what save/load restores).
    p: Params,
    /// diag(M)⁻¹.
    minv: [f64; 9],
    /// Static compressive tyre loads F_j,static [N].
    fz0: [f64; 6],
    /// Distance of each tyre behind the front axle [m].
    offset: [f64; 6],
    /// g·Σ masses [N].
    weight: f64,
    /// Newmark's method for these parameters (`solver.integrator = newmark`), with its
    /// matrices per tyre contact set.
    newmark: newmark::Newmark,
    /// The static equilibrium r_s under gravity (K r_s = f_g), measured from the unloaded
    /// springs on a level road at height 0: the reference the state r is measured from.
    rs: [f64; 9],
}

impl Derived {
    /// Checks `p` and computes diag(M)⁻¹, the static equilibrium and its
    /// tyre loads F_j,static, the tyre offsets and the weight.
    fn new(p: &Params) -> Result<Derived, String> {
        p.validate()?;
        let at = p.a_transposed();
        let minv = p.mass.map(|m| 1.0 / m);
        // Static equilibrium: K r_s = f_g, f_g = −g·[m1,0,0,m2,m3,m4,0,m5,0].
        let m = &p.mass;
        let fg = SVector::<f64, 9>::from([-G * m[0], 0.0, 0.0, -G * m[3], -G * m[4], -G * m[5], 0.0, -G * m[7], 0.0]);
        let chol = p
            .stiffness()
            .cholesky()
            .ok_or_else(|| "the stiffness matrix K = A diag(k) A^T is not positive definite".to_string())?;
        let rs = chol.solve(&fg);
        let mut fz0 = [0.0; 6];
        for t in 0..6 {
            let j = t + 4;
            let e: f64 = (0..9).map(|q| at[j][q] * rs[q]).sum();
            fz0[t] = -p.k[j] * e;
            if fz0[t].is_nan() || fz0[t] <= 0.0 {
                return Err(format!(
                    "the static load of tyre.{} is {} N (<= 0): the vehicle does not rest on all six tyres with these parameters",
                    TYRES[t], fz0[t]
                ));
            }
        }
        let [a, b, c, _, _] = p.geom;
        let offset = [0.0, 0.0, a + b - c, a + b + c, a + b - c, a + b + c];
        let weight = G * (m[0] + m[3] + m[4] + m[5] + m[7]);
        let newmark = newmark::Newmark::new(p.mass, p.k, p.c, at, fz0);
        Ok(Derived { p: *p, minv, fz0, offset, weight, rs: std::array::from_fn(|i| rs[i]), newmark })
    }
}

/// Aᵀ x for x = r (`o` = 0) or x = ṙ (`o` = 9), the elongations of the
/// ten springs before the road (docs/tatra815.md, "Springs"): each row of
/// Aᵀ has at most four non-zeros, written out (20 flops instead of 90 for
/// the dense 10×9 product). Called with a constant `o`, so every index is
/// known at compile time (no bounds check).
#[inline(always)]
fn a_t(g: &[f64; 5], y: &[f64; NS], o: usize) -> [f64; 10] {
    let [a, b, _, hd, he] = *g;
    let x = |i: usize| y[o + i];
    let t = a_t_tyres(g, y, o);
    [
        x(0) - a * x(1) - hd * x(2) - x(3),
        x(0) - a * x(1) + hd * x(2) - x(4),
        x(0) + b * x(1) - he * x(2) - x(5),
        x(0) + b * x(1) + he * x(2) - x(7),
        t[0],
        t[1],
        t[2],
        t[3],
        t[4],
        t[5],
    ]
}

/// Rows 5..10 of Aᵀ x (the six tyre springs) alone, the same expressions as in [`a_t`]:
/// what the tyre loads at the end of a step need ([`Tatra815::compute_outputs_at`]).
#[inline(always)]
fn a_t_tyres(g: &[f64; 5], y: &[f64; NS], o: usize) -> [f64; 6] {
    let c = g[2];
    let x = |i: usize| y[o + i];
    [x(3), x(4), x(5) - c * x(6), x(5) + c * x(6), x(7) - c * x(8), x(7) + c * x(8)]
}

/// The force s_j of tyre spring j = t + 5 (t = 0..5, tyre order of [`TYRES`]) from its
/// elongation e_j = (Aᵀr)_j and rate ė_j = (Aᵀṙ)_j over the road U_t, U̇_t, and whether the
/// tyre has lifted off (docs/tatra815.md, "Equations"):
///
/// ```text
/// s_j = k_j (e_j − U_t) + c_j (ė_j − U̇_t);  unilateral law: F_t = F_t,static − s_j ≤ 0 ⇒ s_j = F_t,static (F_t = 0)
/// ```
///
/// One function for the right-hand side ([`rhs`]) and the outputs, so the loads reported
/// are those of the dynamics to the bit.
#[inline(always)]
fn tyre_spring(d: &Derived, t: usize, e: f64, ed: f64, road: f64, road_rate: f64, bilateral: bool) -> (f64, bool) {
    let j = t + 4;
    // e = Aᵀ r − U, ė = Aᵀ ṙ − U̇ on the tyre rows.
    let sj = d.p.k[j] * (e - road) + d.p.c[j] * (ed - road_rate);
    // F = F_static − s; a tyre cannot pull (unilateral law): total force 0.
    let off = !bilateral && d.fz0[t] - sj <= 0.0;
    (if off { d.fz0[t] } else { sj }, off)
}

/// Right-hand side of M r̈ = −A s (docs/tatra815.md, "Equations") for y = [r, ṙ].
///
/// `road` is U under the six tyres, `road_rate` U̇ (zero for the held road
/// inputs; v·∂z/∂x for a road inside the model).
/// Writes ẏ = [ṙ, r̈] into `dy`, the spring forces used in the dynamics into
/// `s` (rows 1..10 of the springs table at indices 0..9) and the lift-off flags
/// into `lift`. The sparse structure of Aᵀ (docs/tatra815.md, "Springs") is
/// written out ([`a_t`], and A s below: ≈ 90 flops an evaluation); the static loads
/// F_j,static and diag(M)⁻¹ come precomputed in [`Derived`].
/// [`Params::a_transposed`] is the same table as a dense matrix (used for K,
/// C and the static equilibrium); a test checks both agree.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn rhs(
    d: &Derived,
    road: &[f64; 6],
    road_rate: &[f64; 6],
    bilateral: bool,
    y: &[f64; NS],
    dy: &mut [f64; NS],
    s: &mut [f64; 10],
    lift: &mut [bool; 6],
) {
    let [a, b, c, hd, he] = d.p.geom;
    let k = &d.p.k;
    let cd = &d.p.c;
    let e = a_t(&d.p.geom, y, 0);
    let ed = a_t(&d.p.geom, y, 9);
    for j in 0..4 {
        s[j] = k[j] * e[j] + cd[j] * ed[j];
    }
    for t in 0..6 {
        let j = t + 4;
        (s[j], lift[t]) = tyre_spring(d, t, e[j], ed[j], road[t], road_rate[t], bilateral);
    }
    // M r̈ = −A s, A = (Aᵀ)ᵀ: column i of the springs table.
    let f = [
        -(s[0] + s[1] + s[2] + s[3]),
        a * (s[0] + s[1]) - b * (s[2] + s[3]),
        hd * (s[0] - s[1]) + he * (s[2] - s[3]),
        s[0] - s[4],
        s[1] - s[5],
        s[2] - s[6] - s[7],
        c * (s[6] - s[7]),
        s[3] - s[8] - s[9],
        c * (s[8] - s[9]),
    ];
    for i in 0..9 {
        dy[i] = y[9 + i];
        dy[9 + i] = f[i] * d.minv[i];
    }
}

/// The right-hand side of a sub-step with the road inputs held
/// (`road.source = inputs`): U the six `road.<tyre>.z` inputs and U̇ =
/// `road_rate`, zero today (FMI co-simulation inputs are piecewise constant;
/// a road-rate input would be stored here). [`Rhs::eval`] is inlined into
/// the RK4 step ([`rk4_step_with`]).
struct HeldRoad<'a> {
    d: &'a Derived,
    road: [f64; 6],
    road_rate: [f64; 6],
    bilateral: bool,
}

impl Rhs<NS> for HeldRoad<'_> {
    #[inline(always)]
    fn eval(&mut self, _t: f64, y: &[f64; NS], dy: &mut [f64; NS]) {
        let (mut s, mut lift) = ([0.0; 10], [false; 6]);
        rhs(self.d, &self.road, &self.road_rate, self.bilateral, y, dy, &mut s, &mut lift);
    }
}

/// The right-hand side with the road-rate inputs given: the road under the tyres is the ramp
/// [`road_ramp`] from the communication point t0 and U̇ the rate inputs.
struct RampRoad<'a> {
    d: &'a Derived,
    road: [f64; 6],
    road_rate: [f64; 6],
    t0: f64,
    bilateral: bool,
}

impl Rhs<NS> for RampRoad<'_> {
    #[inline(always)]
    fn eval(&mut self, tau: f64, y: &[f64; NS], dy: &mut [f64; NS]) {
        let (mut s, mut lift) = ([0.0; 10], [false; 6]);
        let u = road_ramp(&self.road, &self.road_rate, tau - self.t0);
        rhs(self.d, &u, &self.road_rate, self.bilateral, y, dy, &mut s, &mut lift);
    }
}

/// The right-hand side of the sub-step from `t_i` with the road inside the
/// model: at stage time τ the tyres stand at x_j(τ) = X(t_i) + v·(τ − t_i) −
/// offset_j and see U_j and U̇_j = v·∂z/∂x there ([`tyre_road`]).
struct OnRoad<'a> {
    d: &'a Derived,
    road: &'a BuiltRoad,
    x_i: f64,
    t_i: f64,
    v: f64,
    bilateral: bool,
}

impl Rhs<NS> for OnRoad<'_> {
    #[inline(always)]
    fn eval(&mut self, tau: f64, y: &[f64; NS], dy: &mut [f64; NS]) {
        let (u, ud) = tyre_road(self.road, &self.d.offset, self.x_i + self.v * (tau - self.t_i), self.v);
        let (mut s, mut lift) = ([0.0; 10], [false; 6]);
        rhs(self.d, &u, &ud, self.bilateral, y, dy, &mut s, &mut lift);
    }
}

/// The road heights U_j and rates U̇_j = v·∂z/∂x under the six tyres for
/// the front axle at `x_front`: tyre j at x_j = x_front − offset_j on its
/// track ([`TYRE_TRACK`]; docs/tatra815.md, "Road input": the rear tyres see the
/// front's profile at their own position).
#[inline]
fn tyre_road(road: &BuiltRoad, offset: &[f64; 6], x_front: f64, v: f64) -> ([f64; 6], [f64; 6]) {
    let mut u = [0.0; 6];
    let mut ud = [0.0; 6];
    for j in 0..6 {
        let (z, slope) = road.z_slope(TYRE_TRACK[j], x_front - offset[j]);
        u[j] = z;
        ud[j] = v * slope;
    }
    (u, ud)
}

/// The external road over a communication step from t (`road.source = inputs`): the road
/// under tyre j is the ramp U_j(τ) = U_j + U̇_j·(τ − t) through the `road.<tyre>.z` input
/// U_j with the `road.<tyre>.zdot` input U̇_j as its slope, and U̇_j enters the tyre damper
/// (ė = Aᵀṙ − U̇; docs/tatra815.md, "Road input"). A first-order hold: a road source that
/// gives the exact height and rate at each communication point is then followed to O(h²)
/// in U and O(h) in U̇, where holding U would leave an O(h) error in the spring. With
/// U̇ = 0 (the start value) the road is held, as before the rate inputs existed.
#[inline(always)]
fn road_ramp(road: &[f64; 6], rate: &[f64; 6], since: f64) -> [f64; 6] {
    std::array::from_fn(|j| road[j] + rate[j] * since)
}

/// The constants of the right-hand side as built at initialization (a
/// plain copy, for the C reference loop of `benches/` and its test).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RhsConstants {
    /// Geometry a, b, c, d, e [m].
    pub geom: [f64; 5],
    /// Spring stiffnesses k_1..k_10 [N/m].
    pub k: [f64; 10],
    /// Damper coefficients c_1..c_10 [N·s/m].
    pub c: [f64; 10],
    /// diag(M)⁻¹ [1/kg, 1/(kg·m²)].
    pub minv: [f64; 9],
    /// Static compressive tyre loads F_j,static [N].
    pub fz0: [f64; 6],
    /// The bilateral (linear) tyre law instead of the unilateral one.
    pub bilateral: bool,
}

/// Modal analysis result (undamped, docs/tatra815.md, "Modal analysis").
#[derive(Clone, Debug)]
pub struct Modal {
    /// The 9 natural frequencies [Hz], ascending.
    pub frequencies_hz: Vec<f64>,
    /// `modes[k]` = mode shape k over r1..r9, M-orthonormal (φᵀMφ = 1),
    /// signed so that its largest-|component| is positive.
    pub modes: Vec<Vec<f64>>,
}

/// The Tatra 815 model. See the module documentation for the equations.
#[derive(Clone, Debug)]
pub struct Tatra815 {
    // --- parameters
    p: Params,
    x0: f64,
    step: f64,
    max_sub_steps: i32,
    contact_law: i32,
    /// Every `road.*` parameter ([`crate::road::source`]).
    road_cfg: RoadConfig,
    integrator: i32,
    /// The FMU's resources folder (relative `road.file` paths).
    resource_dir: Option<PathBuf>,
    /// The road in use (None for `road.source = inputs`) and the configuration it was built
    /// from at initialization (rebuilt only when that changes); with [`Tatra815::road_changes`]
    /// applied.
    built: Option<(RoadConfig, Arc<BuiltRoad>)>,
    /// The road changes made while stepping, in order ([`Tatra815::apply_road_change`]).
    road_changes: Vec<RoadChange>,
    /// The road parameters last accepted (at initialization, or by a set while stepping): a
    /// refused change restores them. Not part of the FMU state (it equals `road_cfg` there).
    road_accepted: RoadConfig,
    // --- inputs and outputs exchanged every step: `io[ROAD + j]` the road
    // height under tyre j, `io[FORCE + j]` its compressive load, `io[RATE + j]`
    // the road's vertical velocity under tyre j (the model's slot array, see
    // `Model::slots`)
    io: [f64; 18],
    speed: f64,
    // --- state
    time: f64,
    y: [f64; NS],
    x_front: f64,
    /// A parameter was set since the derived data were built.
    dirty: bool,
    /// What was set while stepping and waits for the start of the next step, one flag word
    /// ([`Tatra815::apply_retune`]): [`RETUNE_DERIVED`] (a mass, a stiffness, a damper;
    /// [`Tatra815::rebuild_derived`]), [`RETUNE_ROAD`] (a tunable road parameter;
    /// [`Tatra815::apply_road_change`]); 0 when nothing waits, the one test a step makes.
    retune: u8,
    // --- derived
    d: Derived,
    // --- outputs at the current state (and the forces in `io`)
    lift: [bool; 6],
    /// The time [s] since the road inputs were set at which the outputs were evaluated (the
    /// end of the ramp [`road_ramp`]: the step's length after a step, 0 after a set): the
    /// accelerations are evaluated there when asked for ([`Tatra815::accelerations`]).
    out_since: f64,
}

impl Default for Tatra815 {
    fn default() -> Self {
        Self::new(&Context::default())
    }
}

/// [`Tatra815::retune`] flag: a mass, a stiffness or a damper was set while stepping.
const RETUNE_DERIVED: u8 = 1;
/// [`Tatra815::retune`] flag: a tunable road parameter was set while stepping.
const RETUNE_ROAD: u8 = 2;

/// Offsets in the slot array `io`: road heights, tyre loads, road rates.
const ROAD: usize = 0;
const FORCE: usize = 6;
const RATE: usize = 12;

impl Tatra815 {
    fn road_inputs(&self) -> &[f64; 6] {
        self.io.first_chunk().expect("io holds 18 values")
    }
    fn road_inputs_mut(&mut self) -> &mut [f64; 6] {
        self.io.first_chunk_mut().expect("io holds 18 values")
    }
    fn force_mut(&mut self) -> &mut [f64; 6] {
        (&mut self.io[FORCE..FORCE + 6]).try_into().expect("io holds 18 values")
    }
    fn rate_inputs(&self) -> &[f64; 6] {
        self.io.last_chunk().expect("io holds 18 values")
    }
    fn rate_inputs_mut(&mut self) -> &mut [f64; 6] {
        self.io.last_chunk_mut().expect("io holds 18 values")
    }
    /// Sets the six road heights under the tyres [m] (tyre order of [`TYRES`]).
    pub fn set_road(&mut self, z: [f64; 6]) {
        *self.road_inputs_mut() = z;
    }
    /// Sets the six road rates U̇ under the tyres [m/s] (the `road.<tyre>.zdot` inputs, tyre
    /// order of [`TYRES`]): over the next step the road under tyre j is the ramp
    /// U_j(τ) = U_j + U̇_j·(τ − t) (see [`road_ramp`]).
    pub fn set_road_rate(&mut self, zdot: [f64; 6]) {
        *self.rate_inputs_mut() = zdot;
    }
    /// Sets the forward speed [m/s].
    pub fn set_speed(&mut self, v: f64) {
        self.speed = v;
    }
    /// Compressive tyre loads F_j [N] at the current state.
    pub fn tyre_forces(&self) -> [f64; 6] {
        std::array::from_fn(|j| self.io[FORCE + j])
    }
    /// Static tyre loads F_j,static [N].
    pub fn static_loads(&self) -> [f64; 6] {
        self.d.fz0
    }
    /// The constants of the right-hand side built at the last initialization.
    pub fn rhs_constants(&self) -> RhsConstants {
        RhsConstants {
            geom: self.d.p.geom,
            k: self.d.p.k,
            c: self.d.p.c,
            minv: self.d.minv,
            fz0: self.d.fz0,
            bilateral: self.contact_law == 2,
        }
    }
    /// Lift-off flags at the current state.
    pub fn lift_off(&self) -> [bool; 6] {
        self.lift
    }
    /// Longitudinal positions x_j of the tyres [m].
    pub fn tyre_positions(&self) -> [f64; 6] {
        std::array::from_fn(|j| self.x_front - self.d.offset[j])
    }
    /// Output names and units of r1..r9.
    pub fn dof_names() -> [(&'static str, &'static str); 9] {
        DOF_NAMES
    }
    /// Displacements r1..r9 from static equilibrium.
    pub fn displacements(&self) -> [f64; 9] {
        std::array::from_fn(|i| self.y[i])
    }

    fn mark(&mut self) {
        self.dirty = true;
    }

    /// Puts the vehicle at rest in static equilibrium on the road heights
    /// `z` under the tyres (tyre order of [`TYRES`]), after
    /// [`Model::initialize`]: solves K r = A diag(k) U (U = `z` on the tyre
    /// rows, 0 on the suspension rows), i.e. A s = 0 with s = k∘(Aᵀr − U),
    /// sets ṙ = 0 and holds `z` as the road input.
    ///
    /// For a road plane under the tyres (any height, slope and cross slope)
    /// the vehicle moves rigidly and the tyre loads stay the static loads;
    /// a twisted road (ten springs on nine DOF) leaves a self-equilibrated
    /// set of spring forces, so the tyre loads then differ from the static
    /// loads (their sum is still the weight). Either way the accelerations
    /// are zero: the state stays put while the road under the tyres is held.
    /// Errors: parameters changed since `initialize`, or (unilateral law) a
    /// road so twisted that a tyre would have to pull.
    ///
    /// With a road inside the model (`road.source` ≠ `inputs`),
    /// [`Model::initialize`] does this itself on the road under the tyres
    /// at X(0), and `z` must be those heights.
    pub fn settle_on_road(&mut self, z: [f64; 6]) -> Result<(), String> {
        if self.dirty || self.retune & RETUNE_DERIVED != 0 {
            return Err("parameters were changed after initialize(): call initialize() before settle_on_road()".into());
        }
        if z.iter().all(|v| v.is_finite()) {
            self.set_road(z);
        }
        self.settle(z)
    }

    /// The equilibrium solve of [`Tatra815::settle_on_road`] (leaves the road inputs alone).
    fn settle(&mut self, z: [f64; 6]) -> Result<(), String> {
        if let Some(t) = z.iter().position(|v| !v.is_finite()) {
            return Err(format!("road height under tyre.{} is not finite: {}", TYRES[t], z[t]));
        }
        let p = &self.d.p;
        let at = p.a_transposed();
        let mut rhs_v = SVector::<f64, 9>::zeros();
        for (t, &zt) in z.iter().enumerate() {
            let j = t + 4;
            for (q, a) in at[j].iter().enumerate() {
                rhs_v[q] += a * p.k[j] * zt;
            }
        }
        let chol = p
            .stiffness()
            .cholesky()
            .ok_or_else(|| "the stiffness matrix K = A diag(k) A^T is not positive definite".to_string())?;
        let r = chol.solve(&rhs_v);
        for i in 0..9 {
            self.y[i] = r[i];
            self.y[9 + i] = 0.0;
        }
        self.compute_outputs();
        if let Some(t) = self.lift.iter().position(|&l| l) {
            return Err(format!(
                "the road under the tyres is so twisted that tyre.{} carries no load in static equilibrium",
                TYRES[t]
            ));
        }
        Ok(())
    }

    /// The road built inside the model (`road.source` ≠ `inputs`), after
    /// [`Model::initialize`].
    pub fn built_road(&self) -> Option<&Arc<BuiltRoad>> {
        self.built.as_ref().map(|(_, r)| r)
    }

    /// The road heights U [m] under the six tyres that the model uses now:
    /// the road inputs, or the internal road at the tyre positions.
    pub fn road_under_tyres(&self) -> [f64; 6] {
        match &self.built {
            Some((_, road)) => tyre_road(road, &self.d.offset, self.x_front, self.speed).0,
            None => *self.road_inputs(),
        }
    }

    /// Recomputes forces, lift-off and accelerations at the current state
    /// and inputs (or the internal road at the current tyre positions); `since` is the time
    /// [s] since the road inputs were set (the end of their ramp, [`road_ramp`]).
    ///
    /// Only the tyre loads F_t = F_t,static − s_j and the lift-off flags are computed here (the
    /// six tyre rows of Aᵀr, Aᵀṙ and [`tyre_spring`], the same arithmetic as the right-hand
    /// side's); the accelerations, a whole right-hand side, wait until a get asks for them
    /// ([`Tatra815::accelerations`], at the same point `since`), so a step whose master
    /// records only loads does not pay a ninth right-hand side for them.
    fn compute_outputs_at(&mut self, since: f64) {
        self.out_since = since;
        let (u, ud) = self.output_road();
        let (d, bilateral) = (&self.d, self.contact_law == 2);
        let e = a_t_tyres(&d.p.geom, &self.y, 0);
        let ed = a_t_tyres(&d.p.geom, &self.y, 9);
        let mut f = [0.0; 6];
        for t in 0..6 {
            let (st, off) = tyre_spring(d, t, e[t], ed[t], u[t], ud[t], bilateral);
            f[t] = d.fz0[t] - st;
            self.lift[t] = off;
        }
        *self.force_mut() = f;
    }

    /// The road heights U and rates U̇ under the tyres where the outputs are evaluated: the
    /// internal road at the tyre positions, or the ramp of the inputs at `out_since`.
    #[inline(always)]
    fn output_road(&self) -> ([f64; 6], [f64; 6]) {
        match &self.built {
            Some((_, road)) => tyre_road(road, &self.d.offset, self.x_front, self.speed),
            None => (road_ramp(self.road_inputs(), self.rate_inputs(), self.out_since), *self.rate_inputs()),
        }
    }

    /// The accelerations r̈ at the current state and inputs (M r̈ = −A s, the right-hand
    /// side [`rhs`] at the point of the last [`Tatra815::compute_outputs_at`]) [m/s², rad/s²].
    pub fn accelerations(&self) -> [f64; 9] {
        let (u, ud) = self.output_road();
        let (mut dy, mut s, mut lift) = ([0.0; NS], [0.0; 10], [false; 6]);
        rhs(&self.d, &u, &ud, self.contact_law == 2, &self.y, &mut dy, &mut s, &mut lift);
        std::array::from_fn(|i| dy[9 + i])
    }

    /// `n` steps of Newmark's method ([`newmark`]) of length `dt` from `t`: r̈ at t from the
    /// right-hand side with the road at t (the inputs as set for this step, or the internal
    /// road at the tyres' positions), then at the end of each step the road there (the inputs'
    /// ramp [`road_ramp`] at that time; the internal road at X + v·dt).
    #[inline(never)]
    fn newmark_steps(&mut self, t: f64, n: u64, dt: f64) -> Result<(), String> {
        let (bilateral, v) = (self.contact_law == 2, self.speed);
        let road_at = |m: &Self, x_front: f64, since: f64| match &m.built {
            Some((_, road)) => tyre_road(road, &m.d.offset, x_front, v),
            None => (road_ramp(m.road_inputs(), m.rate_inputs(), since), *m.rate_inputs()),
        };
        let (u, ud) = road_at(self, self.x_front, 0.0);
        let (mut dy, mut s, mut lift) = ([0.0; NS], [0.0; 10], [false; 6]);
        rhs(&self.d, &u, &ud, bilateral, &self.y, &mut dy, &mut s, &mut lift);
        let mut acc: [f64; 9] = std::array::from_fn(|i| dy[9 + i]);
        for i in 0..n {
            let x1 = self.x_front + v * dt;
            let (u, ud) = road_at(self, x1, (i + 1) as f64 * dt);
            self.d
                .newmark
                .step(dt, &mut self.y, &mut acc, (&u, &ud), bilateral)
                .map_err(|e| format!("{e} (the step from t = {} s)", t + i as f64 * dt))?;
            self.x_front = x1;
        }
        Ok(())
    }

    /// [`Tatra815::compute_outputs_at`] right after the inputs were set.
    fn compute_outputs(&mut self) {
        self.compute_outputs_at(0.0);
    }

    /// Applies the tunable parameters set while stepping (masses and inertias, stiffnesses,
    /// dampers: `body.mass` as a payload change) at the start of the next step, and is the one
    /// place that rebuilds what is derived from the parameters ([`Derived`]: M⁻¹, the static
    /// loads, the static equilibrium r_s).
    ///
    /// Semantics: the physical positions and velocities are kept. The state r is measured from
    /// the static equilibrium r_s (K r_s = f_g), so the absolute displacement from the unloaded
    /// springs, q = r_s + r, is what must not jump: r' = r + r_s − r_s', ṙ' = ṙ. The spring
    /// forces k'∘(Aᵀq − U) are then continuous where k is unchanged, and the vehicle moves
    /// from where it was towards its new equilibrium (a payload put on the body sinks it;
    /// energy enters as the work of the added weight). The new reference is reported by the
    /// calculated parameters `<dof>.static` (r_s'), `tyre.<tyre>.Fz0` and `vehicle.weight`.
    fn rebuild_derived(&mut self) -> Result<(), String> {
        let d = Derived::new(&self.p)?;
        for i in 0..9 {
            self.y[i] += self.d.rs[i] - d.rs[i];
        }
        self.d = d;
        self.retune &= !RETUNE_DERIVED;
        Ok(())
    }

    /// Applies what was set while stepping ([`Tatra815::retune`]) at the start of the step of
    /// length `h`: first the derived data ([`Tatra815::rebuild_derived`]), then the road change
    /// ([`Tatra815::apply_road_change`]). Out of line: a step without a pending change only
    /// tests the flag word.
    #[cold]
    #[inline(never)]
    fn apply_retune(&mut self, h: f64) -> Result<(), String> {
        if self.retune & RETUNE_DERIVED != 0 {
            self.rebuild_derived()?;
        }
        if self.retune & RETUNE_ROAD != 0 {
            self.apply_road_change(h)?;
        }
        Ok(())
    }

    /// The road parameters of the road in effect (the last change's, else initialization's).
    fn applied_road(&self) -> Option<&RoadConfig> {
        self.road_changes.last().map(|c| &c.cfg).or(self.built.as_ref().map(|(c, _)| c))
    }

    /// The road changes made while stepping, in order (x_s and blend length of each).
    pub fn road_changes(&self) -> &[RoadChange] {
        &self.road_changes
    }

    /// Applies a road change set while stepping, at the start of the step of length `h`
    /// (docs/tatra815.md, "Changing the road while stepping"): the road of the new parameters
    /// replaces the old one from
    ///
    /// ```text
    /// x_s = max_j x_j + l_c/2 + v·h + margin
    /// ```
    ///
    /// on (x_j the tyre positions now, the front axle's the largest; l_c the contact-length
    /// filter `road.iso.contactLength` of an iso8608 road, 0 for point contact; v·h the
    /// distance the lorry covers in this step; margin = [`CHANGE_MARGIN`]), joined over
    /// L = [`CHANGE_BLEND`] by [`BuiltRoad::spliced`]'s raised cosine. No tyre reaches x_s in
    /// this step, so none sees its road change under it: every tyre meets the new road
    /// through the join, the rear ones later by their offset. The change lives in the road
    /// table ([`BuiltRoad`]), so the per-stage lookup is the same code with or without one.
    fn apply_road_change(&mut self, h: f64) -> Result<(), String> {
        self.retune &= !RETUNE_ROAD;
        let Some(applied) = self.applied_road() else {
            // road.source = inputs: a change was refused where it was set.
            return Ok(());
        };
        if !self.road_cfg.check_change(applied)? {
            return Ok(());
        }
        let Some((base_cfg, old)) = self.built.take() else { return Ok(()) };
        let reach = if self.road_cfg.source == 2 { 0.5 * self.road_cfg.iso.contact_length } else { 0.0 };
        let front = self.tyre_positions().iter().fold(f64::NEG_INFINITY, |a, &x| a.max(x));
        let xs = front + reach + self.speed * h + CHANGE_MARGIN;
        let new = match self.road_cfg.build(self.resource_dir.as_deref()) {
            Ok(Some(r)) => r,
            Ok(None) => {
                self.built = Some((base_cfg, old));
                return Err("a road change to road.source = inputs".into());
            }
            Err(e) => {
                self.built = Some((base_cfg, old));
                return Err(e);
            }
        };
        self.built = Some((base_cfg, Arc::new(BuiltRoad::spliced(old, new, xs, CHANGE_BLEND))));
        self.road_changes.push(RoadChange { cfg: self.road_cfg.clone(), xs, blend: CHANGE_BLEND });
        Ok(())
    }

    /// Undamped modal analysis of (K, M) (docs/tatra815.md, "Modal analysis").
    ///
    /// Method: M is diagonal, so its Cholesky factor is M^½; the symmetric
    /// matrix M^-½ K M^-½ is decomposed with nalgebra's `SymmetricEigen`,
    /// and φ = M^-½ v gives M-orthonormal modes. Each frequency is then
    /// recomputed as the Rayleigh quotient ω² = φᵀKφ (exact for an exact
    /// eigenvector, and bitwise equal for the two symmetric bogie-pitch
    /// modes).
    ///
    /// Degenerate pairs (the two bogie-pitch modes, ω² = 2 k_tyre c² / I_y4,
    /// are exactly equal with symmetric parameters) have no unique basis:
    /// for each pair of eigenvalues equal to within 1e-9 relative, the pair
    /// (u, v) is rotated within its subspace so that the first vector
    /// carries the whole of the DOF p with the largest u_p² + v_p² and the
    /// second none of it: w1 = (u_p u + v_p v)/n, w2 = (−v_p u + u_p v)/n,
    /// n = √(u_p² + v_p²). This is an orthogonal rotation, so M-orthonormality
    /// is kept (the pair is re-normalized anyway); for the bogies it yields
    /// the pure right and the pure left bogie-pitch mode.
    pub fn modal(&self) -> Result<Modal, String> {
        let p = &self.p;
        p.validate()?;
        let k = p.stiffness();
        let mut mih = SMatrix::<f64, 9, 9>::zeros();
        for i in 0..9 {
            mih[(i, i)] = 1.0 / p.mass[i].sqrt();
        }
        let a = mih * k * mih;
        let eig = SymmetricEigen::new(a);
        let mut modes: Vec<(f64, [f64; 9])> = (0..9)
            .map(|col| {
                let phi: [f64; 9] = std::array::from_fn(|i| mih[(i, i)] * eig.eigenvectors[(i, col)]);
                (eig.eigenvalues[col], phi)
            })
            .collect();
        modes.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mnorm = |phi: &[f64; 9]| -> f64 { (0..9).map(|i| p.mass[i] * phi[i] * phi[i]).sum::<f64>().sqrt() };
        // Localize degenerate pairs.
        let mut q = 0;
        while q + 1 < 9 {
            let (l1, l2) = (modes[q].0, modes[q + 1].0);
            if (l2 - l1).abs() <= 1e-9 * l1.abs().max(l2.abs()) {
                let (u, v) = (modes[q].1, modes[q + 1].1);
                let pi = (0..9)
                    .max_by(|&i, &j| (u[i] * u[i] + v[i] * v[i]).total_cmp(&(u[j] * u[j] + v[j] * v[j])))
                    .unwrap_or(0);
                let n = (u[pi] * u[pi] + v[pi] * v[pi]).sqrt();
                let (cu, cv) = (u[pi] / n, v[pi] / n);
                let mut w1: [f64; 9] = std::array::from_fn(|i| cu * u[i] + cv * v[i]);
                let mut w2: [f64; 9] = std::array::from_fn(|i| -cv * u[i] + cu * v[i]);
                // The rotation leaves exactly nothing of DOF p in w2.
                w2[pi] = 0.0;
                for w in [&mut w1, &mut w2] {
                    let nn = mnorm(w);
                    w.iter_mut().for_each(|x| *x /= nn);
                }
                modes[q].1 = w1;
                modes[q + 1].1 = w2;
                q += 2;
            } else {
                q += 1;
            }
        }
        // Sign convention, Rayleigh quotient, final order.
        for (lam, phi) in modes.iter_mut() {
            // The largest-magnitude component, the first one among (near-)ties
            // (a symmetric vehicle has antisymmetric modes with |r6| = |r8|).
            let top = phi.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            let big = (0..9).find(|&i| phi[i].abs() >= top * (1.0 - 1e-9)).unwrap_or(0);
            if phi[big] < 0.0 {
                phi.iter_mut().for_each(|x| *x = -*x);
            }
            let nn = mnorm(phi);
            phi.iter_mut().for_each(|x| *x /= nn);
            let v = SVector::<f64, 9>::from(*phi);
            *lam = v.dot(&(k * v));
        }
        // Stable sort keeps the localized pair in DOF order for equal ω.
        modes.sort_by(|x, y| x.0.total_cmp(&y.0));
        if let Some((lam, _)) = modes.iter().find(|(l, _)| !(*l > 0.0 && l.is_finite())) {
            return Err(format!("modal analysis found a non-positive eigenvalue ω² = {lam}"));
        }
        Ok(Modal {
            frequencies_hz: modes.iter().map(|(l, _)| l.sqrt() / (2.0 * std::f64::consts::PI)).collect(),
            modes: modes.iter().map(|(_, phi)| phi.to_vec()).collect(),
        })
    }

    fn load_inner(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        crate::model::read_state_tag::<Self>(r)?;
        let read_params = |r: &mut StateReader<'_>| -> Result<Params, String> {
            let mut p = Params::default();
            r.f64s_into(&mut p.mass)?;
            r.f64s_into(&mut p.geom)?;
            r.f64s_into(&mut p.k)?;
            r.f64s_into(&mut p.c)?;
            Ok(p)
        };
        self.p = read_params(r)?;
        let built = read_params(r)?;
        self.x0 = r.f64()?;
        self.step = r.f64()?;
        self.max_sub_steps = r.i32()?;
        self.contact_law = r.i32()?;
        self.road_cfg.load(r)?;
        let built_cfg = r.option(|r| {
            let mut c = RoadConfig::default();
            c.load(r).map(|()| c)
        })?;
        self.integrator = r.i32()?;
        r.f64s_into(self.road_inputs_mut())?;
        self.speed = r.f64()?;
        self.time = r.f64()?;
        r.f64s_into(&mut self.y)?;
        self.x_front = r.f64()?;
        self.dirty = r.bool()?;
        let derived = r.bool()?;
        r.f64s_into(self.rate_inputs_mut())?;
        r.f64s_into(self.force_mut())?;
        r.bools_into(&mut self.lift)?;
        self.out_since = r.f64()?;
        let changes = RoadChange::load_all(r)?;
        let road = r.bool()?;
        r.finish()?;
        self.retune = 0;
        if derived {
            self.retune |= RETUNE_DERIVED;
        }
        if road {
            self.retune |= RETUNE_ROAD;
        }
        // Derived data are a deterministic function of the parameters they
        // were built from: rebuilding gives bit-identical matrices.
        self.d = Derived::new(&built).map_err(|e| format!("serialized state has invalid parameters: {e}"))?;
        // The road is a deterministic function of its configuration at initialization and of
        // the changes since: keep the one in use when both match, else build it again.
        if self.built.as_ref().map(|(c, _)| c) != built_cfg.as_ref() || self.road_changes != changes {
            self.built = match built_cfg {
                Some(c) => {
                    let fail = |e: String| format!("serialized state: cannot rebuild its road: {e}");
                    let base = c
                        .build(self.resource_dir.as_deref())
                        .map_err(fail)?
                        .ok_or("serialized state: a built road with road.source = inputs")?;
                    let road = RoadChange::replay(&base, &changes, self.resource_dir.as_deref()).map_err(fail)?;
                    Some((c, road))
                }
                None => None,
            };
        }
        self.road_changes = changes;
        self.road_accepted = self.road_cfg.clone();
        Ok(())
    }

    fn road_source_name(&self) -> &'static str {
        ROAD_SOURCE.item_name(self.road_cfg.source).unwrap_or("?")
    }

    fn check_settings(&self) -> Result<(), String> {
        if !(self.step.is_finite() && self.step >= MIN_SOLVER_STEP && self.step <= 0.1) {
            return Err(format!(
                "solver.step = {} s is invalid: it must be in [{MIN_SOLVER_STEP:e}, 0.1] s",
                self.step
            ));
        }
        if !(1..=MAX_MAX_SUB_STEPS).contains(&self.max_sub_steps) {
            return Err(format!(
                "solver.maxSubSteps = {} is invalid: it must be in [1, {MAX_MAX_SUB_STEPS}] (it bounds the work of one fmi2DoStep)",
                self.max_sub_steps
            ));
        }
        if !self.x0.is_finite() {
            return Err(format!("vehicle.x0 = {} m is not a finite number", self.x0));
        }
        if !CONTACT_LAW.contains(self.contact_law) {
            return Err(format!("tyre.contactLaw = {} is not an item of ContactLaw", self.contact_law));
        }
        if !INTEGRATOR.contains(self.integrator) {
            return Err(format!("solver.integrator = {} is not an item of Integrator", self.integrator));
        }
        Ok(())
    }
}

impl HasRoad for Tatra815 {
    fn road(&self) -> &RoadConfig {
        &self.road_cfg
    }
    fn road_mut(&mut self) -> &mut RoadConfig {
        &mut self.road_cfg
    }
    fn road_changed(&mut self) {
        self.mark();
    }
    const TUNABLE_ROAD: bool = true;
    fn road_tuned(&mut self) {
        self.retune |= RETUNE_ROAD;
    }
}

impl Model for Tatra815 {
    const IDENTIFIER: &'static str = "Tatra815";
    const DESCRIPTION: &'static str =
        "Tatra 815 spatial 9-DOF lorry on six tyres: dynamic tyre loads on the pavement from road heights under each tyre";
    const VERSION: &'static str = "1.3";

    fn new(ctx: &Context) -> Self {
        let p = Params::default();
        let d = Derived::new(&p).expect("default Tatra 815 parameters are valid");
        let mut m = Tatra815 {
            p,
            x0: 4.87,
            step: 5e-4,
            max_sub_steps: DEFAULT_MAX_SUB_STEPS,
            contact_law: 1,
            road_cfg: RoadConfig::default(),
            integrator: 1,
            resource_dir: ctx.resource_dir.clone(),
            built: None,
            road_changes: Vec::new(),
            road_accepted: RoadConfig::default(),
            io: [0.0; 18],
            speed: 10.0,
            time: 0.0,
            y: [0.0; NS],
            x_front: 4.87,
            dirty: false,
            retune: 0,
            lift: [false; 6],
            out_since: 0.0,
            d,
        };
        m.compute_outputs();
        m
    }

    fn table() -> Table<Self> {
        let mut t: Table<Self> = Table::new();
        use Variability::{Fixed, Tunable};
        let def = Params::default();
        // Masses and inertias (docs/tatra815.md, "Parameters and defaults"), in the order of the public contract.
        let mass_rows: [(usize, &str, &str); 9] = [
            (0, "kg", "Sprung mass m1"),
            (1, "kg.m2", "Sprung mass pitch inertia I_y1"),
            (2, "kg.m2", "Sprung mass roll inertia I_x1"),
            (3, "kg", "Front right wheel mass m2"),
            (4, "kg", "Front left wheel mass m3"),
            (5, "kg", "Right bogie axle mass m4"),
            (7, "kg", "Left bogie axle mass m5"),
            (6, "kg.m2", "Right bogie pitch inertia I_y4"),
            (8, "kg.m2", "Left bogie pitch inertia I_y5"),
        ];
        // Masses, stiffnesses and dampers are tunable ([`Tatra815::rebuild_derived`] says how
        // a change while stepping takes effect); geometry and the rest stay fixed.
        for (i, unit, text) in mass_rows {
            t.real(MASS_NAMES[i], text, unit, |m: &Self, i| m.p.mass[i])
                .parameter(Tunable, def.mass[i], |m, i, v| {
                    m.p.mass[i] = v;
                    m.retune |= RETUNE_DERIVED;
                })
                .min(if unit == "kg" { MIN_MASS } else { MIN_INERTIA })
                .arg(i);
        }
        let geom_text = [
            "Geometry a: centre of gravity to front axle",
            "Geometry b: centre of gravity to bogie centre",
            "Geometry c: bogie centre to each bogie axle",
            "Geometry d: half track, front",
            "Geometry e: half track, rear",
        ];
        for i in 0..5 {
            t.real(GEOM_NAMES[i], geom_text[i], "m", |m: &Self, i| m.p.geom[i])
                .parameter(Fixed, def.geom[i], |m, i, v| {
                    m.p.geom[i] = v;
                    m.mark();
                })
                .min(MIN_GEOMETRY)
                .arg(i);
        }
        // Springs 1–10 (suspension, then tyres): stiffness, then damping, per group.
        let spring_text = |j: usize| if j < 4 { SUSP_TEXT[j] } else { TYRE_TEXT[j - 4] };
        for (range, k_word, c_word) in [(0..4, "Stiffness", "Damping"), (4..10, "Radial stiffness", "Radial damping")] {
            for j in range.clone() {
                t.real(
                    format!("{}.k", spring_name(j)),
                    format!("{k_word} k{} of the {}", j + 1, spring_text(j)),
                    "N/m",
                    |m: &Self, j| m.p.k[j],
                )
                .parameter(Tunable, def.k[j], |m, j, v| {
                    m.p.k[j] = v;
                    m.retune |= RETUNE_DERIVED;
                })
                .min(MIN_STIFFNESS)
                .arg(j);
            }
            for j in range {
                let note = if j < 4 { "not in the source; damping ratio ~0.3 per corner" } else { "not in the source" };
                t.real(
                    format!("{}.c", spring_name(j)),
                    format!("{c_word} c{} of the {} ({note})", j + 1, spring_text(j)),
                    "N.s/m",
                    |m: &Self, j| m.p.c[j],
                )
                .parameter(Tunable, def.c[j], |m, j, v| {
                    m.p.c[j] = v;
                    m.retune |= RETUNE_DERIVED;
                })
                .non_negative()
                .arg(j);
            }
        }
        t.real("vehicle.x0", "Initial longitudinal position X(0) of the front axle", "m", |m: &Self, _| m.x0)
            .parameter(Fixed, 4.87, |m, _, v| {
                m.x0 = v;
                m.mark();
            });
        t.real(
            "solver.step",
            "Internal fixed integration step h_int; at least 1e-6 s: a finer step resolves nothing more and costs 1e6 RK4 steps per simulated second",
            "s",
            |m: &Self, _| m.step,
        )
        .parameter(Fixed, 5e-4, |m, _, v| {
            m.step = v;
            m.mark();
        })
        .min(MIN_SOLVER_STEP)
        .max(0.1);
        t.max_sub_steps(
            |m: &Self, _| m.max_sub_steps,
            |m, _, v| {
                m.max_sub_steps = v;
                m.mark();
            },
        );
        t.enumeration(
            "tyre.contactLaw",
            "Vertical tyre contact law (unilateral: lift-off; bilateral: linear)",
            &CONTACT_LAW,
            |m: &Self, _| m.contact_law,
        )
        .parameter(Fixed)
        .start_int(1, |m, _, v| {
            m.contact_law = v;
            m.mark();
        });
        source::add_parameters(&mut t);
        t.enumeration("solver.integrator", "Fixed-step integration method", &INTEGRATOR, |m: &Self, _| m.integrator)
            .parameter(Fixed)
            .start_int(1, |m, _, v| {
                m.integrator = v;
                m.mark();
            });
        // Inputs.
        for j in 0..6 {
            t.real_slot(
                format!("road.{}.z", TYRES[j]),
                format!("Road height U{} under the {} (used with road.source = inputs)", j + 5, TYRE_TEXT[j]),
                "m",
                ROAD + j,
            )
            .input_slot(0.0);
        }
        for j in 0..6 {
            t.real_slot(
                format!("road.{}.zdot", TYRES[j]),
                format!(
                    "Road vertical velocity dU{}/dt under the {} (used with road.source = inputs): over the step the road is the ramp road.{}.z + zdot*(t - t_step) and zdot enters the tyre damper",
                    j + 5,
                    TYRE_TEXT[j],
                    TYRES[j]
                ),
                "m/s",
                RATE + j,
            )
            .input_slot(0.0);
        }
        t.real("vehicle.speed", "Forward speed v (dX/dt of the front axle)", "m/s", |m: &Self, _| m.speed)
            .input(10.0, |m, _, v| m.speed = v)
            .display_unit("km/h")
            .min(0.0)
            .max(100.0);
        // Outputs.
        for j in 0..6 {
            t.real_slot(
                format!("tyre.{}.Fz", TYRES[j]),
                format!("Compressive load F{} of the {} on the pavement", j + 5, TYRE_TEXT[j]),
                "N",
                FORCE + j,
            )
            .depends_on(&[&format!("road.{}.z", TYRES[j]), &format!("road.{}.zdot", TYRES[j])]);
        }
        for j in 0..6 {
            t.real(
                format!("tyre.{}.x", TYRES[j]),
                format!("Longitudinal position x{} of the {} contact point", j + 5, TYRE_TEXT[j]),
                "m",
                |m: &Self, j| m.x_front - m.d.offset[j],
            )
            .depends_on(&[])
            .arg(j);
        }
        for j in 0..6 {
            t.boolean(
                format!("tyre.{}.liftOff", TYRES[j]),
                format!("The {} has left the road (F{} = 0)", TYRE_TEXT[j], j + 5),
                |m: &Self, j| m.lift[j],
            )
            .depends_on(&[&format!("road.{}.z", TYRES[j]), &format!("road.{}.zdot", TYRES[j])])
            .arg(j);
        }
        for i in 0..9 {
            t.real(DOF_NAMES[i].0, DOF_TEXT[i], DOF_NAMES[i].1, |m: &Self, i| m.y[i]).depends_on(&[]).arg(i);
        }
        let roads: Vec<String> = TYRES.iter().flat_map(|n| [format!("road.{n}.z"), format!("road.{n}.zdot")]).collect();
        let roads: Vec<&str> = roads.iter().map(|s| s.as_str()).collect();
        t.real("body.az", "Body vertical acceleration (second derivative of r1)", "m/s2", |m: &Self, _| {
            m.accelerations()[0]
        })
        .depends_on(&roads);
        t.real("vehicle.x", "Longitudinal position X of the front axle", "m", |m: &Self, _| m.x_front).depends_on(&[]);
        // Calculated parameters.
        for j in 0..6 {
            t.real(
                format!("tyre.{}.Fz0", TYRES[j]),
                format!("Static load F{},static of the {} (static equilibrium under gravity)", j + 5, TYRE_TEXT[j]),
                "N",
                |m: &Self, j| m.d.fz0[j],
            )
            .calculated_parameter()
            .tunable()
            .arg(j);
        }
        t.real("vehicle.weight", "Total weight g*(m1 + m2 + m3 + m4 + m5)", "N", |m: &Self, _| m.d.weight)
            .calculated_parameter()
            .tunable();
        for (i, (dof, unit)) in DOF_NAMES.iter().enumerate() {
            t.real(
                format!("{dof}.static"),
                format!(
                    "Static equilibrium r_s{} under gravity from the unloaded springs on a level road: the reference {dof} is measured from (it moves when a mass or stiffness is tuned)",
                    i + 1,
                ),
                unit,
                |m: &Self, i| m.d.rs[i],
            )
            .calculated_parameter()
            .tunable()
            .arg(i);
        }
        t
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment { start: 0.0, stop: 10.0, step: 1e-3 }
    }

    /// A mass, stiffness or damper set while stepping: checked now (the static equilibrium
    /// must exist and load every tyre), applied at the next step ([`Tatra815::rebuild_derived`]).
    /// A road parameter: checked now against the road in use ([`RoadConfig::check_change`]; a
    /// refused one is restored to its last accepted value), applied at the next step ahead of
    /// the lorry ([`Tatra815::apply_road_change`]).
    fn tunable_changed(&mut self) -> Result<(), String> {
        if self.road_cfg != self.road_accepted {
            if let Err(e) = self.road_cfg.check_change(&self.road_accepted) {
                self.road_cfg = self.road_accepted.clone();
                return Err(e);
            }
            self.road_accepted = self.road_cfg.clone();
        }
        Derived::new(&self.p).map(|_| ())
    }

    /// The tyre forces, lift-off flags and accelerations depend directly on
    /// the road heights (F_j = F_j,static − k_j (Aᵀr − U)_j − c_j (Aᵀṙ)_j).
    fn update_outputs(&mut self) {
        self.compute_outputs();
    }

    /// With a road inside the model the road is built here, once (again
    /// only when a `road.*` parameter changed), and the vehicle is put in
    /// static equilibrium on the road under its tyres at X(0)
    /// ([`Tatra815::settle_on_road`]). With `road.source = inputs` the vehicle is put in static
    /// equilibrium on the `road.<tyre>.z` inputs set before (or in) initialization mode; all zero,
    /// the state is the equilibrium on the flat road (y = 0), as before.
    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        self.check_settings()?;
        self.road_cfg.check()?;
        let d = Derived::new(&self.p)?;
        if self.built.as_ref().map(|(c, _)| c) != Some(&self.road_cfg) || !self.road_changes.is_empty() {
            self.built = self.road_cfg.build(self.resource_dir.as_deref())?.map(|r| (self.road_cfg.clone(), r));
        }
        self.road_changes.clear();
        self.road_accepted = self.road_cfg.clone();
        self.d = d;
        self.dirty = false;
        self.retune = 0;
        self.time = start_time;
        self.y = [0.0; NS];
        self.x_front = self.x0;
        if self.built.is_some() {
            let z = self.road_under_tyres();
            self.settle(z).map_err(|e| format!("road.source = {}: {e}", self.road_source_name()))?;
        } else if self.road_inputs().iter().any(|&z| z != 0.0) {
            // road.source = inputs with the heights an external road model set in
            // initialization mode: the same static equilibrium on them as on an internal road.
            let z = *self.road_inputs();
            self.settle(z).map_err(|e| format!("road.source = inputs: {e}"))?;
        } else {
            self.compute_outputs();
        }
        Ok(())
    }

    /// Advances by `h` in n = max(1, ⌈h / solver.step − 1e-9⌉) RK4 steps of
    /// exactly h/n; the front axle position integrates the held speed,
    /// X += v·h/n per sub-step.
    /// Outputs (forces, lift-off, accelerations) are re-evaluated at the new
    /// state. Speed: see the module documentation.
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, String> {
        crate::model::check_step(self.dirty, h)?;
        if self.retune != 0 {
            self.apply_retune(h)?;
        }
        // The plan's end and outcome are taken before the loop: only n and dt stay live in it.
        let sub = crate::model::SubSteps::new(h, self.step, self.max_sub_steps)?;
        let (n_do, dt, end) = (sub.taken, sub.dt, sub.end(t));
        let outcome = sub.outcome(end);
        let bilateral = self.contact_law == 2;
        let d = &self.d;
        let v = self.speed;
        let dx = v * dt;
        if self.integrator == NEWMARK {
            self.newmark_steps(t, n_do, dt)?;
        } else if let Some((_, built)) = &self.built {
            // The road inside the model: every RK4 stage sees the road under
            // each tyre at the tyre's position at the stage time.
            for i in 0..n_do {
                let t_i = t + i as f64 * dt;
                let mut f = OnRoad { d, road: built, x_i: self.x_front, t_i, v, bilateral };
                rk4_step_with(&mut self.y, t_i, dt, &mut f);
                self.x_front += dx;
            }
        } else if *self.rate_inputs() == [0.0; 6] {
            let mut f = HeldRoad { d, road: *self.road_inputs(), road_rate: [0.0; 6], bilateral };
            for i in 0..n_do {
                rk4_step_with(&mut self.y, t + i as f64 * dt, dt, &mut f);
                self.x_front += dx;
            }
        } else {
            // The road rates given: the ramp of [`road_ramp`] from t.
            let (road, rate) = (*self.road_inputs(), *self.rate_inputs());
            let mut f = RampRoad { d, road, road_rate: rate, t0: t, bilateral };
            for i in 0..n_do {
                rk4_step_with(&mut self.y, t + i as f64 * dt, dt, &mut f);
                self.x_front += dx;
            }
        }
        // All finite, tested without an early exit (the 18 tests are independent, a few
        // vector instructions); the first non-finite one is looked for only on failure.
        if !self.y.iter().fold(true, |ok, v| ok & v.is_finite()) {
            let i = self.y.iter().position(|v| !v.is_finite()).unwrap_or(0);
            return Err(format!(
                "the state became non-finite (state {i}) in the step from t = {t} s to {end} s; check the parameters and solver.step"
            ));
        }
        self.time = end;
        self.compute_outputs_at(end - t);
        Ok(outcome)
    }

    crate::model::slots_in!(io);

    fn save_state(&self, w: &mut StateWriter) {
        crate::model::write_state_tag::<Self>(w);
        for p in [&self.p, &self.d.p] {
            w.f64s(&p.mass);
            w.f64s(&p.geom);
            w.f64s(&p.k);
            w.f64s(&p.c);
        }
        w.f64(self.x0);
        w.f64(self.step);
        w.i32(self.max_sub_steps);
        w.i32(self.contact_law);
        self.road_cfg.save(w);
        w.option(self.built.as_ref().map(|(c, _)| c), |w, c| c.save(w));
        w.i32(self.integrator);
        w.f64s(self.road_inputs());
        w.f64(self.speed);
        w.f64(self.time);
        w.f64s(&self.y);
        w.f64(self.x_front);
        w.bool(self.dirty);
        w.bool(self.retune & RETUNE_DERIVED != 0);
        w.f64s(self.rate_inputs());
        w.f64s(&self.io[FORCE..FORCE + 6]);
        w.bools(&self.lift);
        w.f64(self.out_since);
        RoadChange::save_all(&self.road_changes, w);
        w.bool(self.retune & RETUNE_ROAD != 0);
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        let mut m = self.clone();
        m.load_inner(r)?;
        *self = m;
        Ok(())
    }
}

mod newmark;
#[cfg(test)]
mod tests;
