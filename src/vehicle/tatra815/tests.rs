//! Unit tests of the Tatra 815 model: physics, interface and solver checks.

use super::*;
use crate::model::Kind;

/// Runs from the current state for `t_end` s in communication steps `h`,
/// with road heights `road(t_after_step_start, tyre positions)`; returns
/// the forces and lift-off flags after every step.
fn run(
    m: &mut Tatra815,
    t0: f64,
    t_end: f64,
    h: f64,
    mut road: impl FnMut(f64, [f64; 6]) -> [f64; 6],
) -> Vec<([f64; 6], [bool; 6])> {
    let n = ((t_end - t0) / h).round() as usize;
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let t = t0 + i as f64 * h;
        let z = road(t, m.tyre_positions());
        m.set_road(z);
        assert_eq!(m.do_step(t, h).unwrap(), StepOutcome::Done);
        out.push((m.tyre_forces(), m.lift_off()));
    }
    out
}

fn init(m: &mut Tatra815) {
    m.initialize(0.0).unwrap();
}

#[test]
fn static_loads_sum_to_weight_and_are_positive() {
    let mut m = Tatra815::default();
    init(&mut m);
    let fz0 = m.static_loads();
    let sum: f64 = fz0.iter().sum();
    println!("static loads [N]: {fz0:?}, sum {sum}");
    assert!((sum - 255_060.0).abs() / 255_060.0 < 1e-4, "sum {sum}");
    assert!((m.d.weight - 255_060.0).abs() < 1e-6, "{}", m.d.weight);
    assert!(fz0.iter().all(|&f| f > 0.0), "{fz0:?}");
    // Symmetric vehicle: left = right, and both bogie axles carry the same.
    assert!((fz0[0] - fz0[1]).abs() < 1e-9 * fz0[0]);
    assert!((fz0[2] - fz0[3]).abs() < 1e-6 * fz0[2] && (fz0[2] - fz0[4]).abs() < 1e-6 * fz0[2]);
    // Moment balance about the CG: front load × a = rear load × b.
    let (front, rear) = (fz0[0] + fz0[1], fz0[2] + fz0[3] + fz0[4] + fz0[5]);
    let m_front = 910.0 * G;
    let m_rear = 2140.0 * G;
    let (a, b) = (3.135, 1.075);
    assert!(((front - m_front) * a - (rear - m_rear) * b).abs() < 1e-6 * front * a);
}

#[test]
fn rest_stays_exactly_at_equilibrium() {
    for v in [0.0, 10.0, 33.3] {
        let mut m = Tatra815::default();
        m.set_speed(v);
        init(&mut m);
        let fz0 = m.static_loads();
        for (f, l) in run(&mut m, 0.0, 5.0, 1e-3, |_, _| [0.0; 6]) {
            assert_eq!(f, fz0);
            assert_eq!(l, [false; 6]);
        }
        assert_eq!(m.displacements(), [0.0; 9]);
        assert_eq!(m.accelerations(), [0.0; 9]);
        let x = m.tyre_positions();
        assert!((x[0] - (4.87 + 5.0 * v)).abs() < 1e-9, "{x:?}");
    }
}

/// Plain cyclic Jacobi eigenvalue iteration for a symmetric matrix
/// (an independent check of nalgebra's SymmetricEigen).
fn jacobi_eigenvalues(mut a: [[f64; 9]; 9]) -> Vec<f64> {
    for _sweep in 0..100 {
        let off: f64 = (0..9)
            .flat_map(|i| (0..9).map(move |j| (i, j)))
            .filter(|(i, j)| i != j)
            .map(|(i, j)| a[i][j] * a[i][j])
            .sum();
        if off < 1e-30 {
            break;
        }
        for p in 0..9 {
            for q in p + 1..9 {
                if a[p][q] == 0.0 {
                    continue;
                }
                let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for row in a.iter_mut() {
                    let (akp, akq) = (row[p], row[q]);
                    row[p] = c * akp - s * akq;
                    row[q] = s * akp + c * akq;
                }
                let (rp, rq) = (a[p], a[q]);
                a[p] = std::array::from_fn(|k| c * rp[k] - s * rq[k]);
                a[q] = std::array::from_fn(|k| s * rp[k] + c * rq[k]);
            }
        }
    }
    let mut ev: Vec<f64> = (0..9).map(|i| a[i][i]).collect();
    ev.sort_by(f64::total_cmp);
    ev
}

#[test]
fn modal_analysis_is_accurate() {
    let m = Tatra815::default();
    let modal = m.modal().unwrap();
    println!("frequencies [Hz]: {:?}", modal.frequencies_hz);
    let k = m.p.stiffness();
    let mm = m.p.mass_matrix();
    assert_eq!(modal.frequencies_hz.len(), 9);
    assert_eq!(modal.modes.len(), 9);
    assert!(modal.frequencies_hz.windows(2).all(|w| w[0] <= w[1]));
    let phis: Vec<SVector<f64, 9>> = modal.modes.iter().map(|v| SVector::<f64, 9>::from_column_slice(v)).collect();
    for (f, phi) in modal.frequencies_hz.iter().zip(&phis) {
        let lam = (2.0 * std::f64::consts::PI * f).powi(2);
        let res = (k * phi - lam * (mm * phi)).norm() / (k * phi).norm();
        assert!(res < 1e-10, "residual {res} at {f} Hz");
        // The first of the (near-)largest components is positive.
        let top = phi.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let big = phi.iter().copied().find(|x| x.abs() >= top * (1.0 - 1e-9)).unwrap();
        assert!(big > 0.0, "sign convention");
    }
    for (i, pi) in phis.iter().enumerate() {
        for (j, pj) in phis.iter().enumerate() {
            let g = pi.dot(&(mm * pj));
            let want = if i == j { 1.0 } else { 0.0 };
            assert!((g - want).abs() < 1e-10, "PhiT M Phi [{i},{j}] = {g}");
        }
    }
    // Independent eigenvalues: Jacobi on M^-1/2 K M^-1/2.
    let mut a = [[0.0; 9]; 9];
    for i in 0..9 {
        for j in 0..9 {
            a[i][j] = k[(i, j)] / (m.p.mass[i] * m.p.mass[j]).sqrt();
        }
    }
    let ev = jacobi_eigenvalues(a);
    for (f, lam) in modal.frequencies_hz.iter().zip(&ev) {
        let fj = lam.sqrt() / (2.0 * std::f64::consts::PI);
        assert!((f - fj).abs() < 1e-9 * fj, "{f} vs Jacobi {fj}");
    }
    // Decoupled bogie pitch: det(K − ω²M) has the root ω² = 2 k_tyre c² / I_y4.
    let w2 = 2.0 * 2_511_360.0 * 0.66f64.powi(2) / 466.0;
    let fb = w2.sqrt() / (2.0 * std::f64::consts::PI);
    let hits: Vec<usize> = (0..9).filter(|&i| (modal.frequencies_hz[i] - fb).abs() < 1e-9 * fb).collect();
    assert_eq!(hits.len(), 2, "bogie pitch {fb} Hz twice in {:?}", modal.frequencies_hz);
    assert_eq!(modal.frequencies_hz[hits[0]], modal.frequencies_hz[hits[1]], "exactly equal");
    let det = |lam: f64| (k - lam * mm).determinant() / k.determinant();
    assert!(det(w2).abs() < 1e-9, "det(K - w2 M)/det K = {}", det(w2));
    // Pure right then pure left bogie pitch.
    for (h, dof) in hits.iter().zip([6, 8]) {
        let phi = &modal.modes[*h];
        for (i, x) in phi.iter().enumerate() {
            if i == dof {
                assert!((x - 1.0 / 466f64.sqrt()).abs() < 1e-12, "{phi:?}");
            } else {
                assert!(x.abs() < 1e-12, "mode {h} not localized: {phi:?}");
            }
        }
    }
}

#[test]
fn modal_without_degeneracy_still_orthonormal() {
    let mut m = Tatra815::default();
    m.p.k[9] = 2_000_000.0; // left bogie trailing tyre softer: no exact pair
    let modal = m.modal().unwrap();
    let mm = m.p.mass_matrix();
    let k = m.p.stiffness();
    for (f, v) in modal.frequencies_hz.iter().zip(&modal.modes) {
        let phi = SVector::<f64, 9>::from_column_slice(v);
        let lam = (2.0 * std::f64::consts::PI * f).powi(2);
        assert!((k * phi - lam * (mm * phi)).norm() / (k * phi).norm() < 1e-10);
        assert!((phi.dot(&(mm * phi)) - 1.0).abs() < 1e-12);
    }
}

fn step_road(m: &mut Tatra815, amp: f64) -> Vec<[f64; 6]> {
    let fz0 = m.static_loads();
    run(m, 0.0, 3.0, 1e-3, |t, _| if t >= 0.5 - 1e-12 { [amp; 6] } else { [0.0; 6] })
        .into_iter()
        .map(|(f, l)| {
            assert_eq!(l, [false; 6], "bilateral never lifts off");
            std::array::from_fn(|j| f[j] - fz0[j])
        })
        .collect()
}

/// The tyre road heights of a rigid displacement (h, pitch θ, roll φ)
/// of the whole vehicle, and the r it implies.
fn rigid_road(h: f64, th: f64, ph: f64) -> ([f64; 6], [f64; 9]) {
    let [a, b, c, d, e] = Params::default().geom;
    let z = [
        h - a * th - d * ph,
        h - a * th + d * ph,
        h + (b - c) * th - e * ph,
        h + (b + c) * th - e * ph,
        h + (b - c) * th + e * ph,
        h + (b + c) * th + e * ph,
    ];
    let r = [h, th, ph, z[0], z[1], h + b * th - e * ph, th, h + b * th + e * ph, th];
    (z, r)
}

#[test]
fn settle_on_a_plane_road_keeps_the_static_loads_and_stays_put() {
    for law in [1, 2] {
        let mut m = Tatra815 { contact_law: law, ..Default::default() };
        m.set_speed(0.0);
        init(&mut m);
        let fz0 = m.static_loads();
        let (z, r_rigid) = rigid_road(0.04, 0.003, -0.002);
        m.settle_on_road(z).unwrap();
        let r = m.displacements();
        for i in 0..9 {
            assert!((r[i] - r_rigid[i]).abs() < 1e-12, "r{} = {} vs rigid {}", i + 1, r[i], r_rigid[i]);
        }
        for j in 0..6 {
            assert!((m.tyre_forces()[j] - fz0[j]).abs() < 1e-6, "{:?} vs {fz0:?}", m.tyre_forces());
        }
        assert!(m.accelerations().iter().all(|a| a.abs() < 1e-9), "{:?}", m.accelerations());
        // Zero speed, road held: nothing dynamic happens.
        let out = run(&mut m, 0.0, 2.0, 1e-3, |_, _| z);
        for (f, l) in out {
            assert_eq!(l, [false; 6]);
            for j in 0..6 {
                assert!((f[j] - fz0[j]).abs() < 1e-6, "{f:?}");
            }
        }
        let r2 = m.displacements();
        for i in 0..9 {
            assert!((r2[i] - r[i]).abs() < 1e-12, "r{} drifted {} -> {}", i + 1, r[i], r2[i]);
        }
    }
}

#[test]
fn settle_on_a_twisted_road_is_an_equilibrium() {
    let mut m = Tatra815::default();
    m.set_speed(0.0);
    init(&mut m);
    let z = [0.01, -0.004, 0.006, -0.002, 0.0, 0.003];
    m.settle_on_road(z).unwrap();
    let f0 = m.tyre_forces();
    assert!(f0 != m.static_loads(), "a twist redistributes the loads");
    let sum: f64 = f0.iter().sum();
    assert!((sum - m.d.weight).abs() < 1e-6 * m.d.weight, "{sum}");
    assert!(m.accelerations().iter().all(|a| a.abs() < 1e-9), "{:?}", m.accelerations());
    let r = m.displacements();
    for (f, _) in run(&mut m, 0.0, 2.0, 1e-3, |_, _| z) {
        for j in 0..6 {
            assert!((f[j] - f0[j]).abs() < 1e-6, "{f:?} vs {f0:?}");
        }
    }
    let r2 = m.displacements();
    assert!(r.iter().zip(&r2).all(|(a, b)| (a - b).abs() < 1e-12), "{r:?} -> {r2:?}");
    // A tyre would have to pull: an error under the unilateral law.
    assert!(m.settle_on_road([1.0, -1.0, -1.0, -1.0, 1.0, 1.0]).is_err());
    let mut dirty = Tatra815::default();
    init(&mut dirty);
    dirty.mark();
    assert!(dirty.settle_on_road([0.0; 6]).is_err());
}

#[test]
fn bilateral_response_is_linear() {
    let mut m1 = Tatra815 { contact_law: 2, ..Default::default() };
    init(&mut m1);
    let mut m2 = m1.clone();
    let d1 = step_road(&mut m1, 0.01);
    let d2 = step_road(&mut m2, 0.02);
    let peak = d2.iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
    assert!(peak > 1e3, "the step must excite the tyres: {peak}");
    for (a, b) in d1.iter().zip(&d2) {
        for j in 0..6 {
            assert!((b[j] - 2.0 * a[j]).abs() <= 1e-9 * peak, "{} vs {}", b[j], 2.0 * a[j]);
        }
    }
}

#[test]
fn unilateral_tyre_lifts_off_and_never_pulls() {
    for amp in [-0.3, 0.3] {
        let mut m = Tatra815::default();
        init(&mut m);
        let out = run(&mut m, 0.0, 3.0, 1e-3, |t, _| {
            let z = if t >= 0.5 - 1e-12 { amp } else { 0.0 };
            [z, 0.0, 0.0, 0.0, 0.0, 0.0]
        });
        let mut airborne = 0;
        for (f, l) in &out {
            for j in 0..6 {
                assert!(f[j] >= 0.0, "negative force {f:?}");
                assert_eq!(l[j], f[j] == 0.0, "liftOff must be true exactly while F == 0: {f:?} {l:?}");
            }
            if l[0] {
                assert_eq!(f[0].to_bits(), 0.0f64.to_bits());
                airborne += 1;
            }
        }
        println!("0.3 m step {amp}: front right airborne for {airborne} of {} samples", out.len());
        assert!(airborne > 10, "a {amp} m step must lift the front right tyre off");
        // It lands again and settles (the damped wheel comes back).
        assert!(!out.last().unwrap().1[0]);
    }
}

/// A 0.05 m high, 0.5 m long cosine bump from x = 10 m [m].
fn bump(x: f64) -> f64 {
    let u = x - 10.0;
    if (0.0..0.5).contains(&u) {
        0.025 * (1.0 - (2.0 * std::f64::consts::PI * u / 0.5).cos())
    } else {
        0.0
    }
}

/// Peak tyre force over the [`bump`] at 10 m/s.
fn bump_peak(step: f64) -> f64 {
    let mut m = Tatra815 { step, ..Default::default() };
    init(&mut m);
    run(&mut m, 0.0, 2.0, 1e-3, |_, x| std::array::from_fn(|j| bump(x[j])))
        .iter()
        .flat_map(|(f, _)| f.iter().copied())
        .fold(0.0, f64::max)
}

#[test]
fn halving_the_step_changes_peak_force_little() {
    let p1 = bump_peak(1e-3);
    let p2 = bump_peak(5e-4);
    let rel = (p1 - p2).abs() / p2;
    // Measured: 184 372.39 N (1 ms) vs 184 374.09 N (0.5 ms), a relative
    // change of 9.2e-6 (tolerance 0.5 %).
    println!("bump peak force: {p1} N (1 ms), {p2} N (0.5 ms), relative change {rel:e}");
    assert!(p2 > 1.2 * 48_000.0, "the bump must load the tyres: {p2}");
    assert!(rel < 5e-3, "relative change {rel}");
}

#[test]
fn save_load_continues_bit_identically() {
    let road = |t: f64, _x: [f64; 6]| -> [f64; 6] { std::array::from_fn(|j| 0.05 * (7.0 * t + j as f64).sin()) };
    let mut a = Tatra815::default();
    a.p.c[4] = 2500.0;
    a.contact_law = 1;
    init(&mut a);
    run(&mut a, 0.0, 1.0, 1e-3, road);
    let mut w = StateWriter::default();
    a.save_state(&mut w);
    let mut b = Tatra815::default();
    b.load_state(&mut StateReader::new(&w.buf)).unwrap();
    let fa = run(&mut a, 1.0, 2.0, 1e-3, road);
    let fb = run(&mut b, 1.0, 2.0, 1e-3, road);
    for ((x, lx), (y, ly)) in fa.iter().zip(&fb) {
        assert_eq!(lx, ly);
        for j in 0..6 {
            assert_eq!(x[j].to_bits(), y[j].to_bits());
        }
    }
    assert_eq!(a.y.map(f64::to_bits), b.y.map(f64::to_bits));
    assert_eq!(a.x_front.to_bits(), b.x_front.to_bits());
    // A truncated buffer is refused and leaves the model untouched.
    let mut c = Tatra815::default();
    let before = c.tyre_forces();
    for cut in [1, 9, w.buf.len() / 2, w.buf.len() - 1] {
        let e = c.load_state(&mut StateReader::new(&w.buf[..w.buf.len() - cut]));
        assert!(e.is_err(), "cut {cut}");
    }
    assert_eq!(c.tyre_forces(), before);
    assert_eq!(c.p, Params::default());
    // Trailing garbage is refused too.
    let mut long = w.buf.clone();
    long.push(0);
    assert!(c.load_state(&mut StateReader::new(&long)).is_err());
}

#[test]
fn initialize_rejects_non_physical_values() {
    let mut m = Tatra815::default();
    m.p.mass[0] = 0.0;
    let e = m.initialize(0.0).unwrap_err();
    assert!(e.contains("body.mass") && e.contains('0'), "{e}");

    let mut m = Tatra815::default();
    m.p.geom[2] = 4.21; // c >= a + b = 4.21
    let e = m.initialize(0.0).unwrap_err();
    assert!(e.contains("geometry.c"), "{e}");

    let mut m = Tatra815::default();
    m.p.c[5] = -1.0;
    let e = m.initialize(0.0).unwrap_err();
    assert!(e.contains("tyre.frontLeft.c"), "{e}");

    let mut m = Tatra815::default();
    m.p.k[2] = 0.0;
    let e = m.initialize(0.0).unwrap_err();
    assert!(e.contains("suspension.rearRight.k"), "{e}");

    let mut m = Tatra815 { step: 0.0, ..Default::default() };
    assert!(m.initialize(0.0).unwrap_err().contains("solver.step"));

    // (The static-load check "tyre load <= 0" cannot be triggered with
    // geometry > 0: the CG always lies inside the support polygon and the
    // body support is left/right symmetric, so it is a defensive check.)

    // Idempotent: initializing twice gives the same model.
    let mut m = Tatra815::default();
    init(&mut m);
    run(&mut m, 0.0, 0.2, 1e-3, |_, _| [0.01; 6]);
    init(&mut m);
    let fresh = {
        let mut f = Tatra815::default();
        f.set_road([0.01; 6]);
        init(&mut f);
        f
    };
    assert_eq!(m.y, fresh.y);
    assert_eq!(m.tyre_forces(), fresh.tyre_forces());
    assert_eq!(m.x_front, fresh.x_front);
}

#[test]
fn max_sub_steps_discards_and_substeps_land_on_grid() {
    let mut m = Tatra815 { max_sub_steps: 3, ..Default::default() };
    init(&mut m);
    // 1 ms / 0.5 ms = 2 sub-steps: fine.
    assert_eq!(m.do_step(0.0, 1e-3).unwrap(), StepOutcome::Done);
    match m.do_step(1e-3, 1e-2).unwrap() {
        StepOutcome::Discard { last_time, message } => {
            assert!((last_time - (1e-3 + 3.0 * 1e-2 / 20.0)).abs() < 1e-15, "{last_time}");
            assert!(message.contains("solver.maxSubSteps"), "{message}");
        }
        o => panic!("expected a discard, got {o:?}"),
    }
    // Speed integrates exactly per sub-step: 0.3 s in steps of 0.1 s.
    let mut m = Tatra815::default();
    m.set_speed(12.5);
    init(&mut m);
    for i in 0..3 {
        m.do_step(i as f64 * 0.1, 0.1).unwrap();
    }
    assert!((m.x_front - (4.87 + 12.5 * 0.3)).abs() < 1e-12);
    // Stepping with changed, un-initialized fixed parameters is refused.
    let table = Tatra815::table();
    let (_, v) = table.by_name("geometry.a").unwrap();
    if let Kind::Real { set: Some(set), .. } = v.kind {
        set(&mut m, v.arg, 3.0);
    }
    assert!(m.do_step(0.3, 0.1).is_err());
    init(&mut m);
    assert_eq!(m.p.geom[0], 3.0);
}

#[test]
fn non_finite_state_is_an_error() {
    let mut m = Tatra815 { step: 0.1, ..Default::default() }; // far beyond RK4's stability limit for the tyre modes
    init(&mut m);
    let mut err = None;
    for i in 0..1000 {
        m.set_road([0.01; 6]);
        match m.do_step(i as f64 * 0.1, 0.1) {
            Ok(_) => {}
            Err(e) => {
                err = Some(e);
                break;
            }
        }
    }
    let e = err.expect("an unstable step must end in an error");
    assert!(e.contains("non-finite"), "{e}");
}

#[test]
fn sparse_rhs_matches_dense_matrices() {
    // r̈ = −M⁻¹ (K r + C ṙ − A diag(k) U − A diag(c) U̇) with K, C from the dense Aᵀ table.
    let mut m = Tatra815::default();
    m.p.geom = [3.0, 1.2, 0.7, 1.01, 0.95]; // distinct values catch swapped symbols
    m.contact_law = 2;
    init(&mut m);
    let y: [f64; NS] = std::array::from_fn(|i| 0.01 * ((i * 7 + 3) as f64).sin());
    let road: [f64; 6] = std::array::from_fn(|t| 0.02 * ((t + 1) as f64).cos());
    let rate: [f64; 6] = std::array::from_fn(|t| 0.3 * ((2 * t + 1) as f64).sin());
    let (mut dy, mut s, mut lift) = ([0.0; NS], [0.0; 10], [false; 6]);
    rhs(&m.d, &road, &rate, true, &y, &mut dy, &mut s, &mut lift);
    let k = m.p.stiffness();
    let c = m.p.assemble(&m.p.c);
    let r = SVector::<f64, 9>::from_column_slice(&y[..9]);
    let v = SVector::<f64, 9>::from_column_slice(&y[9..]);
    let at = m.p.a_transposed();
    let mut f = -(k * r + c * v);
    for t in 0..6 {
        for i in 0..9 {
            f[i] += at[t + 4][i] * (m.p.k[t + 4] * road[t] + m.p.c[t + 4] * rate[t]);
        }
    }
    for i in 0..9 {
        assert_eq!(dy[i], y[9 + i]);
        let want = f[i] / m.p.mass[i];
        assert!((dy[9 + i] - want).abs() < 1e-10 * want.abs().max(1.0), "r{}: {} vs {want}", i + 1, dy[9 + i]);
    }
}

#[test]
fn table_is_consistent() {
    let t = Tatra815::table();
    let names: Vec<&str> = t.vars.iter().map(|v| v.name.as_str()).collect();
    for (i, n) in names.iter().enumerate() {
        assert!(!names[..i].contains(n), "duplicate {n}");
    }
    for v in &t.vars {
        assert!(!v.description.is_empty(), "{}", v.name);
        if let Some(u) = v.unit() {
            assert!(crate::model::unit(u).is_some(), "{u}");
        }
    }
    for n in [
        "body.mass",
        "bogie.left.pitchInertia",
        "geometry.e",
        "suspension.rearLeft.c",
        "tyre.rearLeft2.k",
        "tyre.rearRight1.c",
        "vehicle.x0",
        "solver.step",
        "solver.maxSubSteps",
        "tyre.contactLaw",
        "road.source",
        "solver.integrator",
        "road.frontLeft.z",
        "vehicle.speed",
        "tyre.rearLeft1.Fz",
        "tyre.rearRight2.x",
        "tyre.frontRight.liftOff",
        "body.z",
        "body.pitch",
        "body.roll",
        "wheel.frontRight.z",
        "wheel.frontLeft.z",
        "bogie.right.z",
        "bogie.right.pitch",
        "bogie.left.z",
        "bogie.left.pitch",
        "body.az",
        "vehicle.x",
        "tyre.frontLeft.Fz0",
        "vehicle.weight",
    ] {
        assert!(t.vr(n).is_some(), "{n} missing");
    }
    let m = Tatra815::default();
    let get = |n: &str| match t.by_name(n).unwrap().1.kind {
        Kind::Real { get, .. } => get(&m, t.by_name(n).unwrap().1.arg),
        _ => panic!(),
    };
    assert!((get("vehicle.weight") - 255_060.0).abs() < 1e-6);
    assert_eq!(get("tyre.rearLeft2.k"), 2_511_360.0);
    assert_eq!(get("bogie.left.pitchInertia"), 466.0);
    assert_eq!(get("bogie.left.mass"), 1070.0);
    assert_eq!(get("tyre.rearLeft2.x"), 0.0);
    assert!((get("tyre.rearRight1.x") - 1.32).abs() < 1e-12);
    assert_eq!(get("tyre.frontRight.Fz"), m.static_loads()[0]);
    // Start values equal the defaults read back.
    for v in &t.vars {
        if let Kind::Real { start: Some(s), get, .. } = v.kind {
            assert_eq!(get(&m, v.arg), s, "{}", v.name);
        }
    }
}

/// Tatra815 with `road.source = inputs` fed at every communication step by a test-side road
/// source — the exact class-C road that `road.source = iso8608` builds inside the model, and
/// its rate U̇_j = v·∂z/∂x at each tyre — against the internal road: the RMS over 10 s of the
/// difference of each tyre force, relative to that force's dynamic RMS (F − F_static).
/// With `rates = false` the zdot inputs stay 0 (the road held, as before they existed).
fn external_vs_internal(h: f64, rates: Rate, n_max: f64) -> [f64; 6] {
    let t = Tatra815::table();
    let mut int = Tatra815::default();
    t.set_choice(&mut int, "road.source", "iso8608").unwrap();
    t.set_real(&mut int, "road.iso.nMax", n_max).unwrap();
    init(&mut int);
    let road = int.built_road().unwrap().clone();
    let mut ext = Tatra815::default();
    init(&mut ext);
    ext.settle_on_road(int.road_under_tyres()).unwrap();
    let v = ext.speed;
    let n = (10.0 / h).round() as usize;
    let (mut d2, mut f2) = ([0.0; 6], [0.0; 6]);
    for k in 0..n {
        let tk = k as f64 * h;
        let x = ext.tyre_positions();
        let zs: [(f64, f64); 6] = std::array::from_fn(|j| road.z_slope(TYRE_TRACK[j], x[j]));
        ext.set_road(zs.map(|(z, _)| z));
        ext.set_road_rate(std::array::from_fn(|j| match rates {
            Rate::None => 0.0,
            Rate::Start => v * zs[j].1,
        }));
        assert_eq!(ext.do_step(tk, h).unwrap(), StepOutcome::Done);
        assert_eq!(int.do_step(tk, h).unwrap(), StepOutcome::Done);
        let (fe, fi, f0) = (ext.tyre_forces(), int.tyre_forces(), int.static_loads());
        for j in 0..6 {
            d2[j] += (fe[j] - fi[j]).powi(2);
            f2[j] += (fi[j] - f0[j]).powi(2);
        }
    }
    std::array::from_fn(|j| (d2[j] / f2[j]).sqrt())
}

/// What the test-side road source gives as `road.<tyre>.zdot`.
#[derive(Clone, Copy, Debug)]
enum Rate {
    /// Nothing (0): the road held over the step.
    None,
    /// The road's rate v·∂z/∂x at the tyre at the communication point.
    Start,
}

/// The class-C road of ISO 8608 within the standard's band (n ≤ 2.83 cycle/m, `road.iso.nMax`)
/// fed with its rate: within 5 % of each tyre force's dynamic RMS at 1 ms and better at
/// 0.5 ms, where the held road is off by 16 % (front). Measured (this test prints it): held
/// 16/9.5 % (front/rear) at 1 ms; with the rate 3.2/1.2 % at 2 ms, 1.3/0.47 % at 1 ms,
/// 0.78/0.22 % at 0.5 ms. (The full-band road of the default grid, slopes white up to 50 cycle/m,
/// i.e. 500 Hz at 10 m/s, cannot be followed by any input sampled at 1 ms: 50/14 % at 1 ms.)
#[test]
fn road_rate_inputs_reproduce_the_internal_road() {
    const ISO_BAND: f64 = 2.83;
    let held = external_vs_internal(1e-3, Rate::None, ISO_BAND);
    let e: Vec<[f64; 6]> = [2e-3, 1e-3, 5e-4].iter().map(|&h| external_vs_internal(h, Rate::Start, ISO_BAND)).collect();
    println!("zdot = 0, h = 1 ms: difference / dynamic RMS per tyre {held:.4?}");
    for (h, e) in [2.0, 1.0, 0.5].iter().zip(&e) {
        println!("zdot given, h = {h} ms: difference / dynamic RMS per tyre {e:.5?}");
    }
    let full = external_vs_internal(1e-3, Rate::Start, 0.0);
    println!("full band (road.iso.nMax = 0), zdot given, h = 1 ms: {full:.4?}");
    // Without the rate the tyre damper misses c·U̇.
    assert!(held[0] > 0.1, "the held road should be far off at the front: {held:?}");
    for j in 0..6 {
        assert!(e[1][j] < 0.05, "tyre.{}: {:.4} of the dynamic RMS at 1 ms", TYRES[j], e[1][j]);
        assert!(
            e[2][j] < e[1][j],
            "tyre.{}: {:.5} at 0.5 ms is not better than {:.5} at 1 ms",
            TYRES[j],
            e[2][j],
            e[1][j]
        );
        assert!(e[1][j] < e[0][j] && e[1][j] < 0.5 * held[j], "tyre.{}: {:?} vs held {}", TYRES[j], e, held[j]);
    }
}

/// `road.<tyre>.zdot` = 0 leaves the held road bit for bit; a given rate is a ramp of the
/// height over the step (a constant rate on a flat start equals a road rising linearly).
#[test]
#[allow(clippy::needless_range_loop)]
fn a_zero_road_rate_is_the_held_road_and_a_rate_is_a_ramp() {
    let road = |t: f64, _x: [f64; 6]| -> [f64; 6] { std::array::from_fn(|j| 0.01 * (5.0 * t + j as f64).sin()) };
    let mut a = Tatra815::default();
    let mut b = Tatra815::default();
    init(&mut a);
    init(&mut b);
    b.set_road_rate([0.0; 6]);
    let fa = run(&mut a, 0.0, 0.5, 1e-3, road);
    let fb = run(&mut b, 0.0, 0.5, 1e-3, road);
    assert!(fa.iter().zip(&fb).all(|(x, y)| x.0.map(f64::to_bits) == y.0.map(f64::to_bits)));
    // One step of h with U = 0, U̇ = w against h/2-steps fed the ramp's exact mid value and rate:
    // the same road, so nearly the same forces; the held road (U̇ = 0) is far off.
    let w = 0.05;
    let (mut ramp, mut fine, mut held) = (Tatra815::default(), Tatra815::default(), Tatra815::default());
    for m in [&mut ramp, &mut fine, &mut held] {
        init(m);
    }
    let h = 4e-3;
    ramp.set_road_rate([w; 6]);
    ramp.do_step(0.0, h).unwrap();
    fine.set_road_rate([w; 6]);
    fine.do_step(0.0, h / 2.0).unwrap();
    fine.set_road([w * h / 2.0; 6]);
    fine.do_step(h / 2.0, h / 2.0).unwrap();
    held.set_road([w * h; 6]);
    held.do_step(0.0, h).unwrap();
    let f0 = ramp.static_loads();
    for j in 0..6 {
        let (r, f, hd) = (ramp.tyre_forces()[j] - f0[j], fine.tyre_forces()[j] - f0[j], held.tyre_forces()[j] - f0[j]);
        assert!((r - f).abs() < 1e-9 * r.abs().max(1.0), "tyre {j}: ramp {r} N vs split ramp {f} N");
        assert!((r - hd).abs() > 0.1 * r.abs(), "tyre {j}: ramp {r} N vs held {hd} N");
    }
}

/// A payload put on the body while stepping (`body.mass` tunable): applied at the next step,
/// the absolute positions q = r_s + r and the velocities are kept (no jump in any tyre force
/// at the change), the new static equilibrium is reported (`body.z.static`, `Fz0`, weight),
/// and the lorry settles on it: the tyre loads end at the new static loads.
#[test]
#[allow(clippy::needless_range_loop)]
fn a_payload_change_keeps_positions_and_settles_on_the_new_equilibrium() {
    let t = Tatra815::table();
    let mut m = Tatra815::default();
    init(&mut m);
    run(&mut m, 0.0, 0.5, 1e-3, |_, _| [0.0; 6]);
    let (w0, rs0, f_before) = (m.d.weight, m.d.rs, m.tyre_forces());
    let q_before: [f64; 9] = std::array::from_fn(|i| m.d.rs[i] + m.y[i]);
    let v_before: [f64; 9] = std::array::from_fn(|i| m.y[9 + i]);
    t.set_real(&mut m, "body.mass", 22_950.0 + 5_000.0).unwrap();
    m.tunable_changed().unwrap();
    // Not before the next step: the derived data, the outputs and the reference are the old ones.
    m.update_outputs();
    assert_eq!(m.d.weight, w0);
    assert_eq!(m.tyre_forces(), f_before);
    let tiny = 1e-6;
    m.do_step(0.5, tiny).unwrap();
    assert!((m.d.weight - w0 - 5_000.0 * G).abs() < 1e-6, "weight {}", m.d.weight);
    assert!(m.d.rs[0] < rs0[0] - 1e-3, "the body's equilibrium must sink: {} -> {}", rs0[0], m.d.rs[0]);
    for i in 0..9 {
        let q = m.d.rs[i] + m.y[i];
        assert!((q - q_before[i]).abs() < 1e-7, "r{}: absolute position {} -> {q}", i + 1, q_before[i]);
        assert!((m.y[9 + i] - v_before[i]).abs() < 1e-2, "r{}: velocity jumps", i + 1);
    }
    for j in 0..6 {
        // The tyre springs' force is continuous: only the body's added weight starts to act.
        assert!((m.tyre_forces()[j] - f_before[j]).abs() < 1.0, "tyre {j}: {} -> {}", f_before[j], m.tyre_forces()[j]);
    }
    run(&mut m, 0.5 + tiny, 20.0, 1e-3, |_, _| [0.0; 6]);
    let (f, f0) = (m.tyre_forces(), m.static_loads());
    for j in 0..6 {
        assert!((f[j] - f0[j]).abs() < 1e-3 * f0[j], "tyre {j}: {} N vs new static {} N", f[j], f0[j]);
    }
    assert!((f.iter().sum::<f64>() - m.d.weight).abs() < 1e-3 * m.d.weight);
}

/// The outputs computed at the end of a step (the tyre loads and lift-off flags from the six
/// tyre rows alone, `compute_outputs_at`) and the accelerations computed when asked for
/// (`accelerations`) are bit for bit those of one whole right-hand side at the step's end
/// (the former way): held road and road-rate ramp, both contact laws, on a road that lifts a
/// tyre off; and a saved state gives the same accelerations after loading.
#[test]
fn outputs_are_those_of_a_whole_right_hand_side() {
    for (law, rate) in [(1, 0.0), (2, 0.0), (1, 0.4), (2, -0.4)] {
        let mut m = Tatra815 { contact_law: law, ..Tatra815::default() };
        init(&mut m);
        m.set_road_rate([rate, 0.0, -rate, 0.0, 0.5 * rate, 0.0]);
        let h = 1e-3;
        let mut lifted = 0;
        for i in 0..1500 {
            let t = i as f64 * h;
            let z = if (0.2..0.3).contains(&t) { -0.3 } else { 0.02 * (9.0 * t).sin() };
            m.set_road([z, 0.0, 0.0, 0.01, 0.0, 0.0]);
            m.do_step(t, h).unwrap();
            // The end of the ramp as `do_step` has it: (t + h) − t, not h.
            let since = (t + h) - t;
            let (u, ud) = (road_ramp(m.road_inputs(), m.rate_inputs(), since), *m.rate_inputs());
            let (mut dy, mut s, mut lift) = ([0.0; NS], [0.0; 10], [false; 6]);
            rhs(&m.d, &u, &ud, law == 2, &m.y, &mut dy, &mut s, &mut lift);
            let f: [f64; 6] = std::array::from_fn(|t| m.d.fz0[t] - s[t + 4]);
            assert_eq!(m.tyre_forces().map(f64::to_bits), f.map(f64::to_bits), "law {law}, rate {rate}, t = {t}");
            assert_eq!(m.lift_off(), lift, "law {law}, rate {rate}, t = {t}");
            let acc: [f64; 9] = std::array::from_fn(|i| dy[9 + i]);
            assert_eq!(m.accelerations().map(f64::to_bits), acc.map(f64::to_bits), "law {law}, rate {rate}, t = {t}");
            lifted += usize::from(lift[0]);
        }
        if law == 1 {
            assert!(lifted > 10, "the 0.3 m drop must lift the front right tyre off (law {law}, rate {rate})");
        }
        let mut w = StateWriter::default();
        m.save_state(&mut w);
        let mut b = Tatra815::default();
        b.load_state(&mut StateReader::new(&w.buf)).unwrap();
        assert_eq!(b.accelerations().map(f64::to_bits), m.accelerations().map(f64::to_bits));
    }
}

/// A mass and a road class set while stepping wait in the one flag word until the next step
/// ([`Tatra815::apply_retune`]); an FMU state taken while both wait carries both: restored into
/// a fresh model, the next steps equal the original's bit for bit, both changes are applied
/// there (the new weight, one road change ahead), and the forces differ from a run where
/// neither was set.
#[test]
fn pending_retunes_survive_an_fmu_state() {
    let t = Tatra815::table();
    let mut a = Tatra815::default();
    t.set_choice(&mut a, "road.source", "iso8608").unwrap();
    t.set_real(&mut a, "vehicle.speed", 15.0).unwrap();
    init(&mut a);
    let h = 1e-3;
    let steps = |m: &mut Tatra815, k0: usize, n: usize| -> Vec<[u64; 6]> {
        (k0..k0 + n)
            .map(|k| {
                m.do_step(k as f64 * h, h).unwrap();
                m.tyre_forces().map(f64::to_bits)
            })
            .collect()
    };
    steps(&mut a, 0, 200);
    let mut plain = a.clone();
    let w0 = a.d.weight;
    t.set_real(&mut a, "body.mass", 22_950.0 + 5_000.0).unwrap();
    a.tunable_changed().unwrap();
    t.set_choice(&mut a, "road.iso.class", "E").unwrap();
    a.tunable_changed().unwrap();
    assert_eq!(a.retune, RETUNE_DERIVED | RETUNE_ROAD);
    let mut w = StateWriter::default();
    a.save_state(&mut w);
    let mut b = Tatra815::default();
    b.load_state(&mut StateReader::new(&w.buf)).unwrap();
    assert_eq!(b.retune, RETUNE_DERIVED | RETUNE_ROAD);
    let (fa, fb, fp) = (steps(&mut a, 200, 2000), steps(&mut b, 200, 2000), steps(&mut plain, 200, 2000));
    assert_eq!(fa, fb);
    for m in [&a, &b] {
        assert_eq!(m.retune, 0);
        assert_eq!(m.road_changes().len(), 1);
        assert!((m.d.weight - w0 - 5_000.0 * G).abs() < 1e-6, "weight {}", m.d.weight);
    }
    assert_ne!(fa, fp, "the pending changes must show after the next step");
}

/// A model with `solver.integrator = newmark` and the internal step `step`.
fn newmark(step: f64) -> Tatra815 {
    Tatra815 { step, integrator: NEWMARK, ..Default::default() }
}

/// ½ṙᵀMṙ + ½rᵀKr of the state.
fn energy(m: &Tatra815) -> f64 {
    let r = SVector::<f64, 9>::from_fn(|i, _| m.y[i]);
    let v = SVector::<f64, 9>::from_fn(|i, _| m.y[9 + i]);
    0.5 * (v.transpose() * m.p.mass_matrix() * v)[0] + 0.5 * (r.transpose() * m.p.stiffness() * r)[0]
}

/// Newmark's average acceleration conserves the energy of the linear undamped system at any
/// step (the trapezoidal rule), where RK4 at the same step loses it: bilateral tyres, every
/// damper 0, the body and a wheel displaced, 20 s at a 10 ms step (≈ 0.5 of the fastest period).
#[test]
fn newmark_conserves_the_energy_of_the_undamped_linear_system() {
    let mut drift = Vec::new();
    for integrator in [NEWMARK, 1] {
        let mut m = Tatra815 { step: 1e-2, integrator, contact_law: 2, ..Default::default() };
        m.p.c = [0.0; 10];
        init(&mut m);
        m.y[0] = 0.05;
        m.y[3] = -0.02;
        m.y[10] = 0.3;
        let e0 = energy(&m);
        for i in 0..2000 {
            m.do_step(i as f64 * 1e-2, 1e-2).unwrap();
        }
        drift.push((energy(&m) - e0).abs() / e0);
    }
    println!("relative energy drift over 20 s at 10 ms: Newmark {:e}, RK4 {:e}", drift[0], drift[1]);
    assert!(drift[0] < 1e-11, "Newmark: {}", drift[0]);
    assert!(drift[1] > 1e-4, "RK4 at this step is dissipative: {}", drift[1]);
}

/// The peak front tyre force over the bump with Newmark: second order (halving the step
/// quarters the error against RK4 at 0.1 ms, within 3.4–4.6), and within 0.1 % of RK4 at the
/// default 0.5 ms. Lift-off happens here (a 5 cm bump at 36 km/h): the active-set iteration
/// settles every step.
#[test]
fn newmark_converges_at_second_order_to_the_rk4_solution() {
    let peak = |mut m: Tatra815| -> f64 {
        init(&mut m);
        let out = run(&mut m, 0.0, 2.0, 1e-3, |_, x| std::array::from_fn(|j| bump(x[j])));
        assert!(out.iter().any(|(_, l)| l[0]), "the front tyre lifts off");
        // the front right tyre's largest load: a smooth function of the step
        out.iter().map(|(f, _)| f[0]).fold(0.0, f64::max)
    };
    let rk4 = peak(Tatra815 { step: 1e-4, ..Default::default() });
    let errs: Vec<f64> = [1e-3, 5e-4, 2.5e-4].iter().map(|&h| (peak(newmark(h)) - rk4).abs()).collect();
    println!("Newmark peak errors against RK4 at 0.1 ms ({rk4} N): {errs:?} N");
    for w in errs.windows(2) {
        let ratio = w[0] / w[1];
        assert!((3.4..4.6).contains(&ratio), "error ratio {ratio} on halving the step: {errs:?}");
    }
    assert!(errs[1] / rk4 < 1e-3, "at 0.5 ms: {} of {rk4} N", errs[1]);
}

/// Unconditionally stable: at an 80 ms internal step (h·ω ≈ 4.2–5.4 for the wheel-hop modes,
/// ω ≈ 53–68 rad/s, beyond RK4's stability limit h·ω < 2.8) RK4 blows up on a class C road and
/// Newmark stays near the static loads.
#[test]
fn newmark_is_stable_where_rk4_is_not() {
    let table = Tatra815::table();
    let run_with = |integrator: i32| -> Result<f64, String> {
        let mut m = Tatra815 { step: 0.08, integrator, ..Default::default() };
        table.set_choice(&mut m, "road.source", "iso8608").unwrap();
        init(&mut m);
        let mut peak: f64 = 0.0;
        for i in 0..250 {
            m.do_step(i as f64 * 0.08, 0.08)?;
            peak = peak.max(m.tyre_forces().iter().copied().fold(0.0, f64::max));
        }
        Ok(peak)
    };
    let nm = run_with(NEWMARK).unwrap();
    let fz0 = Tatra815::default().static_loads().iter().copied().fold(0.0, f64::max);
    println!("class C, 20 s at 80 ms steps: Newmark peak load {nm} N (static {fz0} N); RK4 {:?}", run_with(1));
    assert!(nm.is_finite() && nm < 2.0 * fz0, "Newmark: {nm} N");
    match run_with(1) {
        Err(e) => assert!(e.contains("non-finite"), "{e}"),
        Ok(p) => assert!(p > 1e3 * fz0, "RK4 must blow up: {p} N"),
    }
}

/// The two methods on the pavement-load run (class C at 10 m/s, 0.5 ms internal step): the
/// tyre loads agree to 0.5 % of the static load at every sample (measured 0.24 %), and Newmark
/// keeps its FMU state like RK4 (a saved state continues bit for bit).
#[test]
fn newmark_agrees_with_rk4_on_a_random_road_and_keeps_its_state() {
    let table = Tatra815::table();
    let mut runs = Vec::new();
    for integrator in [1, NEWMARK] {
        let mut m = Tatra815 { integrator, ..Default::default() };
        table.set_choice(&mut m, "road.source", "iso8608").unwrap();
        init(&mut m);
        let mut out = Vec::new();
        for i in 0..3000 {
            m.do_step(i as f64 * 1e-3, 1e-3).unwrap();
            out.push(m.tyre_forces());
        }
        runs.push(out);
        if integrator == NEWMARK {
            let mut w = StateWriter::default();
            m.save_state(&mut w);
            let mut copy = Tatra815::default(); // RK4 until the state says otherwise
            m.do_step(3.0, 1e-3).unwrap();
            copy.load_state(&mut StateReader::new(&w.buf)).unwrap();
            copy.do_step(3.0, 1e-3).unwrap();
            assert_eq!(m.tyre_forces().map(f64::to_bits), copy.tyre_forces().map(f64::to_bits));
        }
    }
    let fz0 = Tatra815::default().static_loads();
    let worst = (0..3000)
        .flat_map(|i| (0..6).map(move |j| (i, j)))
        .map(|(i, j)| (runs[0][i][j] - runs[1][i][j]).abs() / fz0[j])
        .fold(0.0, f64::max);
    println!("class C, 3 s: largest |Newmark − RK4| = {worst:e} of the static load");
    assert!(worst < 5e-3, "{worst}");
}

/// A non-finite road height is an error of the step with either method (RK4: the state becomes
/// non-finite; Newmark would otherwise take the tyre as lifted off and fly on).
#[test]
fn a_non_finite_road_is_an_error_with_either_method() {
    for (integrator, bad) in [(1, f64::NAN), (NEWMARK, f64::NAN), (NEWMARK, f64::INFINITY)] {
        let mut m = Tatra815 { integrator, ..Default::default() };
        init(&mut m);
        m.do_step(0.0, 1e-3).unwrap();
        m.set_road([0.0, bad, 0.0, 0.0, 0.0, 0.0]);
        let e = m.do_step(1e-3, 1e-3).unwrap_err();
        assert!(e.contains("non-finite") || e.contains("not finite"), "{integrator}: {e}");
    }
}
