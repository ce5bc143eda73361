//! Newmark's average-acceleration method for Tatra815 (`solver.integrator = newmark`;
//! docs/tatra815.md, "Newmark integration"): the implicit method the pavement-load source
//! offers beside RK4 (Newmark 1959, "A method of computation for structural dynamics",
//! ASCE J. Eng. Mech. Div. 85; γ = 1/2, β = 1/4, the trapezoidal rule).
//!
//! For M r̈ = −A s(r, ṙ, U, U̇) over a step h from (r_n, ṙ_n, r̈_n) with the road at t_{n+1}:
//!
//! ```text
//! r_{n+1} = r̃ + β h² r̈_{n+1},   r̃ = r_n + h ṙ_n + (1/2 − β) h² r̈_n
//! ṙ_{n+1} = ṽ + γ h r̈_{n+1},    ṽ = ṙ_n + (1 − γ) h r̈_n
//! M r̈_{n+1} + A s(r_{n+1}, ṙ_{n+1}) = 0
//! ```
//!
//! The spring forces are linear, s_j = k_j e_j + c_j ė_j (e = Aᵀr − U, ė = Aᵀṙ − U̇), except
//! that a tyre cannot pull: where F_j,static − s_j ≤ 0 the tyre has lifted off and s_j =
//! F_j,static (the unilateral law of the right-hand side). For a set of tyres in contact the
//! equation is linear in a = r̈_{n+1}:
//!
//! ```text
//! (M + A diag(w) Aᵀ) a = −A s̃,   w_j = β h² k_j + γ h c_j (0 for a lifted tyre),
//! ```
//!
//! s̃ the spring forces at the predictor (r̃, ṽ) (F_j,static for a lifted tyre). The set is
//! found by iterating (an active-set, i.e. semi-smooth Newton, iteration): start from the set of
//! the predictor, solve, take the set of the solution's linear spring forces, until it repeats.
//! The matrix is symmetric positive definite; its inverse is kept per set (at most 2⁶) for the
//! step h and the parameters it was built for. The method is unconditionally stable and
//! second-order accurate, and for a linear undamped system it conserves ½ṙᵀMṙ + ½rᵀKr
//! (a test checks both).

use nalgebra::{SMatrix, SVector};

use super::{a_t, Derived, Params, NS};

/// Most active-set iterations in one step before it is given up (the sets are at most 2⁶).
const MAX_ITERATIONS: usize = 64;

/// The inverses of (M + A diag(w) Aᵀ) per set of tyres in contact (bit t: tyre t), for the
/// step and the parameters in `key`.
#[derive(Clone, Debug, Default)]
pub(super) struct Newmark {
    key: Option<(f64, Params)>,
    inverse: Vec<Option<SMatrix<f64, 9, 9>>>,
}

/// The spring forces s (10) of the linear law at y = [r, ṙ] over the road U, U̇, before the
/// unilateral clamp (the right-hand side's arithmetic, [`super::tyre_spring`] without the test).
#[inline]
fn linear_forces(d: &Derived, y: &[f64; NS], road: &[f64; 6], road_rate: &[f64; 6]) -> [f64; 10] {
    let (k, c) = (&d.p.k, &d.p.c);
    let e = a_t(&d.p.geom, y, 0);
    let ed = a_t(&d.p.geom, y, 9);
    std::array::from_fn(|j| {
        if j < 4 {
            k[j] * e[j] + c[j] * ed[j]
        } else {
            k[j] * (e[j] - road[j - 4]) + c[j] * (ed[j] - road_rate[j - 4])
        }
    })
}

/// −A s: the generalized spring forces (the right-hand side's column sums of the springs table).
#[inline]
fn minus_a_s(d: &Derived, s: &[f64; 10]) -> [f64; 9] {
    let [a, b, c, hd, he] = d.p.geom;
    [
        -(s[0] + s[1] + s[2] + s[3]),
        a * (s[0] + s[1]) - b * (s[2] + s[3]),
        hd * (s[0] - s[1]) + he * (s[2] - s[3]),
        s[0] - s[4],
        s[1] - s[5],
        s[2] - s[6] - s[7],
        c * (s[6] - s[7]),
        s[3] - s[8] - s[9],
        c * (s[8] - s[9]),
    ]
}

/// The set of tyres in contact for spring forces `s`: bit t set where F_t,static − s_{t+4} > 0
/// (every tyre with the bilateral law).
#[inline]
fn contact_set(d: &Derived, s: &[f64; 10], bilateral: bool) -> usize {
    (0..6).filter(|&t| bilateral || d.fz0[t] - s[t + 4] > 0.0).fold(0, |m, t| m | 1 << t)
}

impl Newmark {
    /// (M + A diag(w) Aᵀ)⁻¹ for the contact set `set`, built on first use.
    fn inverse(&mut self, d: &Derived, h: f64, set: usize) -> Result<&SMatrix<f64, 9, 9>, String> {
        if self.key != Some((h, d.p)) {
            self.key = Some((h, d.p));
            self.inverse = vec![None; 64];
        }
        if self.inverse[set].is_none() {
            let (beta, gamma) = (0.25 * h * h, 0.5 * h);
            let w: [f64; 10] = std::array::from_fn(|j| {
                if j >= 4 && set & (1 << (j - 4)) == 0 {
                    0.0
                } else {
                    beta * d.p.k[j] + gamma * d.p.c[j]
                }
            });
            let m = d.p.assemble(&w) + SMatrix::<f64, 9, 9>::from_diagonal(&SVector::<f64, 9>::from(d.p.mass));
            let inv =
                m.cholesky().ok_or("the Newmark matrix M + A diag(βh²k + γhc) Aᵀ is not positive definite")?.inverse();
            self.inverse[set] = Some(inv);
        }
        self.inverse[set].as_ref().ok_or_else(|| "no Newmark matrix".into())
    }

    /// One step of length `h`: `y` = [r, ṙ] and `acc` = r̈ from t_n to t_{n+1}, `road` the
    /// road heights U and rates U̇ under the tyres at t_{n+1}. Errors: the active-set iteration did
    /// not settle in [`MAX_ITERATIONS`] iterations (the state is then unchanged).
    pub(super) fn step(
        &mut self,
        d: &Derived,
        h: f64,
        y: &mut [f64; NS],
        acc: &mut [f64; 9],
        (road, road_rate): (&[f64; 6], &[f64; 6]),
        bilateral: bool,
    ) -> Result<(), String> {
        let (beta, gamma) = (0.25 * h * h, 0.5 * h);
        // The predictor (r̃, ṽ) and its linear spring forces s̃.
        let mut pred = [0.0; NS];
        for i in 0..9 {
            pred[i] = y[i] + h * y[9 + i] + beta * acc[i];
            pred[9 + i] = y[9 + i] + gamma * acc[i];
        }
        let s_pred = linear_forces(d, &pred, road, road_rate);
        let mut set = contact_set(d, &s_pred, bilateral);
        for _ in 0..MAX_ITERATIONS {
            let s0: [f64; 10] =
                std::array::from_fn(|j| if j >= 4 && set & (1 << (j - 4)) == 0 { d.fz0[j - 4] } else { s_pred[j] });
            let f = SVector::<f64, 9>::from(minus_a_s(d, &s0));
            let a = self.inverse(d, h, set)? * f;
            // The state at t_{n+1} and the contact set of its linear spring forces.
            let mut next = pred;
            for i in 0..9 {
                next[i] += beta * a[i];
                next[9 + i] += gamma * a[i];
            }
            let s = linear_forces(d, &next, road, road_rate);
            let new_set = contact_set(d, &s, bilateral);
            if new_set == set {
                *y = next;
                *acc = std::array::from_fn(|i| a[i]);
                return Ok(());
            }
            set = new_set;
        }
        Err(format!(
            "the Newmark step's tyre contact set did not settle in {MAX_ITERATIONS} iterations; shorten solver.step"
        ))
    }
}
