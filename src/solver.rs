//! Fixed-step integrators.
//!
//! [`rk4_step`] is the classical fourth-order Runge–Kutta method (the fixed-step
//! method of the Tatra 815 and Mišún studies; docs/architecture.md, "Numerics"), over a state of fixed
//! size `N` held in a stack array: no heap allocation per step.

/// Smallest internal step `solver.step` [s]: 1 µs. For the fixed-step models
/// (Mis2, Tatra815): their fastest modes (wheel hop and drive-line torsion,
/// at most a few 100 Hz with physical parameters) are resolved by RK4 with
/// steps of 1e-4 s; below 1 µs a step only costs time: 1 s of simulated
/// time takes 1e6 RK4 steps (about half a second for Mis2) at the bound.
pub const MIN_SOLVER_STEP: f64 = 1e-6;

/// Default of `solver.maxSubSteps`: 1e6 internal steps per communication
/// step (at most about 0.5 s of work; a communication step of 100 s at
/// Mis2's default solver.step of 1e-4 s, 500 s at Tatra815's 5e-4 s). A
/// normal run never reaches it; a longer step is discarded (fmi2Discard at the last internal step reached).
pub const DEFAULT_MAX_SUB_STEPS: i32 = 1_000_000;

/// Largest `solver.maxSubSteps`: 1e7 internal steps (about 5 s of work in
/// one fmi2DoStep, which no importer can interrupt; FMI 2.0 fmi2DoStep: a
/// step the FMU cannot complete is discarded, fmi2Discard).
pub const MAX_MAX_SUB_STEPS: i32 = 10_000_000;

/// A right-hand side `y' = f(t, y)` of a system of `N` first-order
/// equations, for [`rk4_step_with`].
///
/// A model's hot loop implements it on a small struct with
/// `#[inline(always)]` on [`Rhs::eval`], so that the four evaluations of a
/// step are compiled into the step itself (a closure passed to
/// [`rk4_step`] is a separate function that the compiler may decline to
/// inline, four calls per step with the state through memory).
pub trait Rhs<const N: usize> {
    /// Writes the derivative at (t, y) into `dydt` (every component).
    fn eval(&mut self, t: f64, y: &[f64; N], dydt: &mut [f64; N]);
}

/// A closure as an [`Rhs`] (what [`rk4_step`] integrates).
struct Closure<'f, F>(&'f mut F);

impl<const N: usize, F: FnMut(f64, &[f64; N], &mut [f64; N])> Rhs<N> for Closure<'_, F> {
    #[inline(always)]
    fn eval(&mut self, t: f64, y: &[f64; N], dydt: &mut [f64; N]) {
        (self.0)(t, y, dydt)
    }
}

/// One step of the classical Runge–Kutta method of order 4 for
/// `y' = f(t, y)`, advancing `y` from `t` to `t + h` in place
/// ([`rk4_step_with`] with `f` a closure; the same operations).
///
/// `f(t, y, dydt)` writes the derivative into `dydt` (every component must
/// be written).
#[inline]
pub fn rk4_step<const N: usize>(y: &mut [f64; N], t: f64, h: f64, f: &mut impl FnMut(f64, &[f64; N], &mut [f64; N])) {
    rk4_step_with(y, t, h, &mut Closure(f));
}

/// One step of the classical Runge–Kutta method of order 4 for
/// `y' = f(t, y)`, advancing `y` from `t` to `t + h` in place.
///
/// Butcher tableau:
///
/// ```text
///   0   |
///   1/2 | 1/2
///   1/2 | 0    1/2
///   1   | 0    0    1
///   ----+--------------------
///       | 1/6  1/3  1/3  1/6
/// ```
///
/// i.e. k1 = f(t, y), k2 = f(t + h/2, y + h/2·k1), k3 = f(t + h/2, y + h/2·k2),
/// k4 = f(t + h, y + h·k3), y ← y + h/6·(k1 + 2k2 + 2k3 + k4), evaluated in
/// exactly this order (h/2·k and h/6·(…) as written: the results are
/// reproducible to the bit). Five `[f64; N]` temporaries live on the stack;
/// no allocation, and every index is a loop bound `N` known at compile time.
#[inline(always)]
pub fn rk4_step_with<const N: usize>(y: &mut [f64; N], t: f64, h: f64, f: &mut impl Rhs<N>) {
    let mut k1 = [0.0; N];
    let mut k2 = [0.0; N];
    let mut k3 = [0.0; N];
    let mut k4 = [0.0; N];
    let mut tmp = [0.0; N];
    let h2 = 0.5 * h;

    f.eval(t, y, &mut k1);
    for i in 0..N {
        tmp[i] = y[i] + h2 * k1[i];
    }
    f.eval(t + h2, &tmp, &mut k2);
    for i in 0..N {
        tmp[i] = y[i] + h2 * k2[i];
    }
    f.eval(t + h2, &tmp, &mut k3);
    for i in 0..N {
        tmp[i] = y[i] + h * k3[i];
    }
    f.eval(t + h, &tmp, &mut k4);
    let h6 = h / 6.0;
    for i in 0..N {
        y[i] += h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Integrates y' = -y from y(0) = 1 to t = 1 with `n` steps; returns the
    /// absolute error against e^-1.
    fn decay_error(n: usize) -> f64 {
        let h = 1.0 / n as f64;
        let mut y = [1.0];
        let mut f = |_t: f64, y: &[f64; 1], d: &mut [f64; 1]| d[0] = -y[0];
        for i in 0..n {
            rk4_step(&mut y, i as f64 * h, h, &mut f);
        }
        (y[0] - (-1.0f64).exp()).abs()
    }

    #[test]
    fn rk4_is_fourth_order_on_decay() {
        let e1 = decay_error(10);
        let e2 = decay_error(20);
        let e3 = decay_error(40);
        let r1 = e1 / e2;
        let r2 = e2 / e3;
        assert!(e1 < 1e-5, "error with h=0.1 too large: {e1}");
        assert!((r1 - 16.0).abs() < 1.0, "error ratio {r1} not ~16");
        assert!((r2 - 16.0).abs() < 0.5, "error ratio {r2} not ~16");
    }

    #[test]
    fn rk4_uses_time_argument() {
        // y' = t² on [0, 1]: RK4 (Simpson for quadrature) is exact for cubics.
        let mut y = [0.0];
        let mut f = |t: f64, _y: &[f64; 1], d: &mut [f64; 1]| d[0] = t * t;
        for i in 0..4 {
            rk4_step(&mut y, i as f64 * 0.25, 0.25, &mut f);
        }
        assert!((y[0] - 1.0 / 3.0).abs() < 1e-15, "{}", y[0]);
    }

    #[test]
    fn rk4_harmonic_oscillator_2d() {
        // x'' = -x: after 2π the state returns to (1, 0) to within RK4 error.
        let n = 1000;
        let h = 2.0 * std::f64::consts::PI / n as f64;
        let mut y = [1.0, 0.0];
        let mut f = |_t: f64, y: &[f64; 2], d: &mut [f64; 2]| {
            d[0] = y[1];
            d[1] = -y[0];
        };
        for i in 0..n {
            rk4_step(&mut y, i as f64 * h, h, &mut f);
        }
        assert!((y[0] - 1.0).abs() < 1e-9 && y[1].abs() < 1e-9, "{y:?}");
    }
}
