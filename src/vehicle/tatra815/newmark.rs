//! Newmark's average-acceleration method for Tatra815 (`solver.integrator = newmark`;
//! docs/tatra815.md, "Newmark integration"): the implicit method the pavement-load source
//! offers beside RK4 (Newmark 1959, "A method of computation for structural dynamics",
//! ASCE J. Eng. Mech. Div. 85; γ = 1/2, β = 1/4, the trapezoidal rule).
//!
//! The system: 9 degrees of freedom r with a diagonal mass matrix M, and 10 springs with
//! dampers beside them, elongations e = Aᵀr − U (U the road under the 6 tyre springs 4..9,
//! 0 for the suspension 0..3), M r̈ = −A s, s_j = k_j e_j + c_j ė_j; a tyre cannot pull:
//! where F_j,static − s_j ≤ 0 it has lifted off and s_j = F_j,static (the unilateral law of the
//! model's right-hand side). Over a step h from (r_n, ṙ_n, r̈_n) with the road at t_{n+1}:
//!
//! ```text
//! r_{n+1} = r̃ + β h² r̈_{n+1},   r̃ = r_n + h ṙ_n + (1/2 − β) h² r̈_n
//! ṙ_{n+1} = ṽ + γ h r̈_{n+1},    ṽ = ṙ_n + (1 − γ) h r̈_n
//! M r̈_{n+1} + A s(r_{n+1}, ṙ_{n+1}) = 0
//! ```
//!
//! For a set of tyres in contact the equation is linear in a = r̈_{n+1}:
//!
//! ```text
//! (M + A diag(w) Aᵀ) a = −A s̃,   w_j = β h² k_j + γ h c_j (0 for a lifted tyre),
//! ```
//!
//! s̃ the spring forces at the predictor (r̃, ṽ) (F_j,static for a lifted tyre). The set is
//! found by iterating (an active-set, i.e. semi-smooth Newton, iteration): start from the set of
//! the predictor, solve, take the set of the solution's linear spring forces, until it repeats.
//! The matrix is symmetric positive definite; its inverse is kept per set (at most 2⁶) for the
//! step h it was built for. The method is unconditionally stable and second-order accurate,
//! and for a linear undamped system it conserves ½ṙᵀMṙ + ½rᵀKr (tests in
//! `src/vehicle/tatra815/tests.rs`). This file knows nothing else of the model: the model
//! builds one [`Newmark`] with its parameters whenever they change.

use nalgebra::{SMatrix, SVector};

/// Most active-set iterations in one step before it is given up (the sets are at most 2⁶).
const MAX_ITERATIONS: usize = 64;

/// The first tyre spring (springs 4..9 are the tyres, in the model's tyre order).
const TYRE0: usize = 4;

/// The system and the inverses of (M + A diag(w) Aᵀ) per set of tyres in contact (bit t:
/// tyre t), for the step `h`.
#[derive(Clone, Debug)]
pub(super) struct Newmark {
    /// diag(M).
    mass: [f64; 9],
    /// Spring stiffnesses and dampers.
    k: [f64; 10],
    c: [f64; 10],
    /// Aᵀ, row j = spring j's elongation in terms of r.
    at: [[f64; 9]; 10],
    /// Static tyre loads F_t,static [N].
    fz0: [f64; 6],
    /// The step the inverses are for (NaN: none yet).
    h: f64,
    inverse: Vec<Option<SMatrix<f64, 9, 9>>>,
}

impl Newmark {
    /// The method for the system of the module documentation.
    pub(super) fn new(mass: [f64; 9], k: [f64; 10], c: [f64; 10], at: [[f64; 9]; 10], fz0: [f64; 6]) -> Newmark {
        Newmark { mass, k, c, at, fz0, h: f64::NAN, inverse: Vec::new() }
    }

    /// The spring forces s of the linear law at y = [r, ṙ] over the road U, U̇, before the
    /// unilateral clamp.
    fn linear_forces(&self, y: &[f64; 18], road: &[f64; 6], road_rate: &[f64; 6]) -> [f64; 10] {
        std::array::from_fn(|j| {
            let row = &self.at[j];
            let (mut e, mut ed) = (0.0, 0.0);
            for q in 0..9 {
                e += row[q] * y[q];
                ed += row[q] * y[9 + q];
            }
            if j >= TYRE0 {
                e -= road[j - TYRE0];
                ed -= road_rate[j - TYRE0];
            }
            self.k[j] * e + self.c[j] * ed
        })
    }

    /// The set of tyres in contact for spring forces `s`: bit t set where F_t,static − s_{t+4} > 0
    /// (every tyre with the bilateral law).
    fn contact_set(&self, s: &[f64; 10], bilateral: bool) -> usize {
        (0..6).filter(|&t| bilateral || self.fz0[t] - s[t + TYRE0] > 0.0).fold(0, |m, t| m | 1 << t)
    }

    /// (M + A diag(w) Aᵀ)⁻¹ for the contact set `set` and step `h`, built on first use.
    fn inverse(&mut self, h: f64, set: usize) -> Result<SMatrix<f64, 9, 9>, String> {
        if self.h != h {
            self.h = h;
            self.inverse = vec![None; 64];
        }
        if let Some(inv) = self.inverse[set] {
            return Ok(inv);
        }
        let (beta, gamma) = (0.25 * h * h, 0.5 * h);
        let mut m = SMatrix::<f64, 9, 9>::from_diagonal(&SVector::<f64, 9>::from(self.mass));
        for (j, row) in self.at.iter().enumerate() {
            if j >= TYRE0 && set & (1 << (j - TYRE0)) == 0 {
                continue;
            }
            let w = beta * self.k[j] + gamma * self.c[j];
            for p in 0..9 {
                for q in 0..9 {
                    m[(p, q)] += row[p] * w * row[q];
                }
            }
        }
        let inv =
            m.cholesky().ok_or("the Newmark matrix M + A diag(βh²k + γhc) Aᵀ is not positive definite")?.inverse();
        self.inverse[set] = Some(inv);
        Ok(inv)
    }

    /// One step of length `h`: `y` = [r, ṙ] and `acc` = r̈ from t_n to t_{n+1}, `road` the
    /// road heights U and rates U̇ under the tyres at t_{n+1}. Errors: the active-set iteration
    /// did not settle in [`MAX_ITERATIONS`] iterations (the state is then unchanged).
    pub(super) fn step(
        &mut self,
        h: f64,
        y: &mut [f64; 18],
        acc: &mut [f64; 9],
        (road, road_rate): (&[f64; 6], &[f64; 6]),
        bilateral: bool,
    ) -> Result<(), String> {
        let (beta, gamma) = (0.25 * h * h, 0.5 * h);
        // The predictor (r̃, ṽ) and its linear spring forces s̃.
        let mut pred = [0.0; 18];
        for i in 0..9 {
            pred[i] = y[i] + h * y[9 + i] + beta * acc[i];
            pred[9 + i] = y[9 + i] + gamma * acc[i];
        }
        let s_pred = self.linear_forces(&pred, road, road_rate);
        let mut set = self.contact_set(&s_pred, bilateral);
        for _ in 0..MAX_ITERATIONS {
            // −A s̃ with the lifted tyres at their static loads.
            let mut f = SVector::<f64, 9>::zeros();
            for (j, row) in self.at.iter().enumerate() {
                let lifted = j >= TYRE0 && set & (1 << (j - TYRE0)) == 0;
                let s = if lifted { self.fz0[j - TYRE0] } else { s_pred[j] };
                for q in 0..9 {
                    f[q] -= row[q] * s;
                }
            }
            let a = self.inverse(h, set)? * f;
            // The state at t_{n+1} and the contact set of its linear spring forces.
            let mut next = pred;
            for i in 0..9 {
                next[i] += beta * a[i];
                next[9 + i] += gamma * a[i];
            }
            let new_set = self.contact_set(&self.linear_forces(&next, road, road_rate), bilateral);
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
