//! Tunable parameters and Mis2's gear input through the C ABI (docs/fmu.md, "Tunable
//! parameters"; docs/mis2.md, "Gear shift"): every tunable parameter of Mis2 and Tatra815, set in
//! Step mode, shows at the next fmi2DoStep and not before, and a state taken before restores it;
//! a fixed parameter is still refused in Step mode; a gear shift by `drive.gearCommand` while
//! driving (engine speed, wheel speed, clutch torque, energy bookkeeping).

mod common;

use common::inst::Inst;
use common::*;
use wheelroad::fmi2::types::*;
use wheelroad::model::{Causality, Kind, Model, Variability};
use wheelroad::vehicle::mis2::{Mis2, DEFAULT_RATIOS};
use wheelroad::vehicle::tatra815::Tatra815;

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// A tunable parameter of a table: its name, and the start value (Real) or item (Enumeration).
enum Tunable {
    Real(String, f64),
    Enum(String, i32),
}

fn tunables<M: Model>() -> Vec<Tunable> {
    M::table()
        .vars
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.variability == Variability::Tunable)
        // The road's geometry (`road.iso.*`, `road.surface.*` but μ_s) changes ahead of the
        // vehicle, not at once under it: `tests/road_change.rs` checks those.
        .filter(|v| !v.name.starts_with("road.") || v.name == "road.surface.frictionScale")
        .map(|v| match v.kind {
            Kind::Real { start: Some(s), .. } => Tunable::Real(v.name.clone(), s),
            Kind::Enumeration { start: Some(s), .. } => Tunable::Enum(v.name.clone(), s),
            _ => panic!("{}: a tunable parameter of another type", v.name),
        })
        .collect()
}

fn real_outputs<M: Model>() -> Vec<u32> {
    let t = M::table();
    (0..t.vars.len() as u32)
        .filter(|&vr| {
            let v = &t.vars[vr as usize];
            v.causality == Causality::Output && matches!(v.kind, Kind::Real { .. })
        })
        .collect()
}

/// One model's case: how to set it up before initialization for parameter `name`, and what to
/// feed it before every step k.
struct Case {
    setup: fn(&Inst, &str),
    feed: fn(&Inst, usize),
    /// The new value of a Real tunable of start `s`.
    new_value: fn(&str, f64) -> f64,
}

fn mis2_case() -> Case {
    Case {
        setup: |i, name| {
            if let Some(n) = name.strip_prefix("drive.ratios[") {
                // A table gear shows only while it is in use.
                assert_eq!(i.set_int("drive.gearCommand", n.trim_end_matches(']').parse().unwrap()), fmi2OK);
            }
            if name == "drive.ratio" {
                assert_eq!(i.set_int("drive.gear", 3), fmi2OK);
            }
            if name == "road.surface.frictionScale" {
                // μ_s acts on a surface road: a flat one here.
                assert_eq!(i.set_int("road.source", 3), fmi2OK);
                assert_eq!(i.set_int("road.surface.type", 1), fmi2OK);
                assert_eq!(i.set_real("road.grid.length", 20.0), fmi2OK);
            }
        },
        feed: |i, _| assert_eq!(i.set_real("drive.engine.torque", 300.0), fmi2OK),
        // A low grip shows in the forces under the drive torque (a 10 % change would not slide).
        new_value: |n, s| if n == "tyre.friction" || n == "road.surface.frictionScale" { 0.05 } else { 1.1 * s },
    }
}

fn tatra_case() -> Case {
    Case {
        setup: |_, _| {},
        feed: |i, k| {
            // Six different road inputs: every mode moves.
            let t = k as f64 * 1e-3;
            for (j, w) in TYRES.iter().enumerate() {
                let z = 0.02 * (t * (6.0 + j as f64)).sin();
                assert_eq!(i.set_real(&format!("road.{w}.z"), z), fmi2OK);
            }
        },
        new_value: |_, s| 1.1 * s,
    }
}

/// Every tunable parameter of `M`: set in Step mode at t = 0.2 s it reads back at once, no output
/// moves before the next fmi2DoStep (bit for bit), the outputs after that step differ from the
/// same step without the change, and an FMU state taken before the set restores the old value
/// (the step then reproduces the unchanged run bit for bit). `fixed` is refused in Step mode.
fn every_tunable_shows_at_the_next_step<M: Model>(case: Case, fixed: (&str, f64)) -> usize {
    let outs = real_outputs::<M>();
    let list = tunables::<M>();
    for p in &list {
        let name = match p {
            Tunable::Real(n, _) | Tunable::Enum(n, _) => n.as_str(),
        };
        let i = Inst::new::<M>("tunables");
        (case.setup)(&i, name);
        i.init();
        let n = 200;
        for k in 0..n {
            (case.feed)(&i, k);
            i.step(k as f64 * 1e-3, 1e-3);
        }
        let before = i.get_state();
        let o0 = i.reals(&outs);
        // The reference: the next step without the change.
        (case.feed)(&i, n);
        i.step(n as f64 * 1e-3, 1e-3);
        let reference = i.reals(&outs);
        i.set_state(before);
        let st = match p {
            Tunable::Real(_, s) => {
                let v = (case.new_value)(name, *s);
                let st = i.set_real(name, v);
                assert_eq!(st, fmi2OK, "{name}: {:?}", i.cb.messages());
                assert_eq!(i.real(name), v, "{name} reads back at once");
                st
            }
            Tunable::Enum(_, s) => {
                let st = i.set_int(name, if *s == 1 { 2 } else { 1 });
                assert_eq!(st, fmi2OK, "{name}: {:?}", i.cb.messages());
                st
            }
        };
        assert_eq!(st, fmi2OK);
        assert_eq!(bits(&i.reals(&outs)), bits(&o0), "{name}: an output moved before the next step");
        (case.feed)(&i, n);
        i.step(n as f64 * 1e-3, 1e-3);
        let changed = i.reals(&outs);
        assert_ne!(bits(&changed), bits(&reference), "{name}: the change does not show at the next step");
        // The state taken before the set restores the old value and the unchanged run.
        i.set_state(before);
        match p {
            Tunable::Real(_, s) => assert_eq!(i.real(name), *s, "{name}: restored"),
            Tunable::Enum(_, s) => assert_eq!(i.int(name), *s, "{name}: restored"),
        }
        (case.feed)(&i, n);
        i.step(n as f64 * 1e-3, 1e-3);
        assert_eq!(bits(&i.reals(&outs)), bits(&reference), "{name}: the restored state replays the unchanged step");
        i.free_state(before);
        // A fixed parameter is refused in Step mode, with the usual message.
        i.cb.clear();
        assert_eq!(i.set_real(fixed.0, fixed.1), fmi2Error, "{}", fixed.0);
        assert!(i.cb.any("cannot be set in state") && i.cb.any(fixed.0), "{:?}", i.cb.messages());
    }
    list.len()
}

#[test]
fn every_mis2_tunable_shows_at_the_next_step_and_a_state_restores_it() {
    let n = every_tunable_shows_at_the_next_step::<Mis2>(mis2_case(), ("wheel.radius", 0.45));
    // tyre.friction, tyre.rollingResistance, drive.ratio, 12 drive.ratios, drive.gear, μ_s.
    assert_eq!(n, 17);
}

#[test]
fn every_tatra815_tunable_shows_at_the_next_step_and_a_state_restores_it() {
    let n = every_tunable_shows_at_the_next_step::<Tatra815>(tatra_case(), ("geometry.a", 3.0));
    // Masses and inertias (9), suspension k and c (8), tyre k and c (12).
    assert_eq!(n, 29);
}

/// Drives Mis2 on its flat default road in table gear 4 (i = 20.5) from 30 km/h with a 300 N·m
/// engine torque for 1 s, then shifts by `drive.gearCommand` to gear 5 (i' = 15.76) and drives
/// on for `after` s; returns the samples of (time, engine speed, wheel speed, clutch torque,
/// energy, engine angle, wheel angle, k_D, vehicle speed, tangential tyre deflection u) after
/// every step, and the index of the shift step.
fn shift_run(i: &Inst, after: f64) -> (Vec<[f64; 10]>, usize) {
    assert_eq!(i.set_real("vehicle.speed0", 30.0 / 3.6), fmi2OK);
    assert_eq!(i.set_int("drive.gearCommand", 4), fmi2OK);
    i.init();
    let names = [
        "drive.engine.speed",
        "wheel.speed",
        "drive.clutch.torque",
        "energy.total",
        "drive.engine.angle",
        "wheel.angle",
        "drive.stiffness",
        "vehicle.speed",
        "tyre.tangentialDeflection",
    ];
    let vrs: Vec<u32> = names.iter().map(|n| (i.vr)(n)).collect();
    let h = 1e-3;
    let (n1, n2) = (1000, 1000 + (after / h).round() as usize);
    let mut rows = Vec::new();
    let sample = |t: f64| {
        let v = i.reals(&vrs);
        [t, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]]
    };
    rows.push(sample(0.0));
    for k in 0..n2 {
        if k == n1 {
            assert_eq!(i.set_int("drive.gearCommand", 5), fmi2OK);
            assert_eq!(i.int("drive.gearInUse"), 4, "not before the next step");
        }
        assert_eq!(i.set_real("drive.engine.torque", 300.0), fmi2OK);
        i.step(k as f64 * h, h);
        rows.push(sample((k + 1) as f64 * h));
    }
    assert_eq!(i.int("drive.gearInUse"), 5);
    assert_eq!(i.real("drive.ratioInUse"), DEFAULT_RATIOS[4]);
    (rows, n1)
}

/// A shift by `drive.gearCommand` while driving (default damping, a 300 N·m engine torque applied
/// at t = 0, so the lightly damped drive line still rings at the shift): across the shift step
/// the engine speed changes by the ratio i'/i (to the 1 ms of dynamics, 1e-3 relative) and the
/// wheel speed by no more than in a step without a shift (no jump); the clutch torque
/// M_S = M_D/i jumps by the gearbox's torque conversion i/i' (M_D = k_D θ + b_D θ̇ is kept with
/// the twist θ; 2 % for the 1 ms of dynamics).
///
/// The bound on the clutch torque afterwards is the drive line's own. Reduced to the wheel axle
/// the drive line is a chain of three inertias, the engine J1 = J_M i'², the wheel J2 = J_K and
/// the vehicle J3 = (M0 + MK) R², joined by the drive line k_D' and the tyre's tangential spring
/// (k_T u, lever R). Under the engine torque T_e the chain's equilibrium accelerates every inertia
/// at α = T_e i' / (J1 + J2 + J3), with the twists θ_eq = (J2 + J3) α / k_D' and
/// u_eq = −(M0 + MK) R α / k_T. The energy of the free oscillation about it,
///
///     E_osc = ½ Σ J_j (ω_j − ω̄)² + ½ k_D' (θ − θ_eq)² + ½ k_T (u − u_eq)²,   ω̄ = Σ J_j ω_j / Σ J_j
///
/// (ω1 = ω_M/i', ω2 = ω_K, ω3 = ẋ/R), is constant without damping and falls with it, so after the
/// shift |θ − θ_eq| ≤ A = sqrt(2 E_osc / k_D') and
///
///     |M_S| ≤ (k_D' (|θ_eq| + A) + b_D' ω_n A) / i',   ω_n = sqrt(k_D' / J_eff), J_eff = J1 J2' / (J1 + J2'), J2' = J2 + J3
///
/// with E_osc of the state an ideal shift leaves (the state before the shift step with the twist
/// kept and the engine re-mapped). Asserted with a 5 % margin (the vertical motion and the tyre's damping are outside
/// the chain). A spike beyond it would be energy put into the drive line by the shift itself.
#[test]
fn a_gear_shift_by_the_gear_command_jumps_the_engine_speed_by_the_ratio_and_not_the_wheel() {
    let i = Inst::new::<Mis2>("tunables");
    let (rows, s) = shift_run(&i, 1.0);
    let (ia, ib) = (DEFAULT_RATIOS[3], DEFAULT_RATIOS[4]);
    let q = ib / ia;
    let (pre, shift, post) = (rows[s - 1], rows[s], rows[s + 1]);
    assert!((post[1] / shift[1] / q - 1.0).abs() < 1e-3, "engine {} -> {} rad/s (q = {q})", shift[1], post[1]);
    let dw_before = (shift[2] - pre[2]).abs();
    let dw_shift = (post[2] - shift[2]).abs();
    assert!(dw_shift <= 3.0 * dw_before + 1e-6, "wheel speed step {dw_shift} rad/s vs {dw_before} before");
    let (ms0, ms1) = (shift[3], post[3]);
    assert!((ms1 / ms0 * q - 1.0).abs() < 0.02, "clutch torque {ms0} -> {ms1} N.m (i/i' = {})", 1.0 / q);
    // The drive line's bound (see above), from the state before the shift step mapped by the
    // ideal shift (ω_M/i and θ = φ_M/i − φ_K at the wheel axle are kept; J1 is the new gear's):
    // a shift that did not keep the twist would show beyond it.
    let (te, jm, jk, kt) =
        (300.0, i.real("drive.engine.inertia"), i.real("wheel.inertia"), i.real("tyre.tangential.k"));
    let (mass, rw) = (i.real("body.mass") + i.real("wheel.mass"), i.real("wheel.radius"));
    let (kd, bd) = (i.real("drive.stiffness"), i.real("drive.damping"));
    let js = [jm * ib * ib, jk, mass * rw * rw];
    let jsum: f64 = js.iter().sum();
    let alpha = te * ib / jsum;
    let (theta_eq, u_eq) = ((js[1] + js[2]) * alpha / kd, -mass * rw * alpha / kt);
    let osc = |r: &[f64; 10], i_old: f64| {
        let w = [r[1] / i_old, r[2], r[8] / rw];
        let wbar = (0..3).map(|j| js[j] * w[j]).sum::<f64>() / jsum;
        let theta = r[5] / i_old - r[6];
        (0..3).map(|j| 0.5 * js[j] * (w[j] - wbar).powi(2)).sum::<f64>()
            + 0.5 * kd * (theta - theta_eq).powi(2)
            + 0.5 * kt * (r[9] - u_eq).powi(2)
    };
    let amp = (2.0 * osc(&shift, ia) / kd).sqrt();
    let jeff = js[0] * (js[1] + js[2]) / jsum;
    let bound = (kd * (theta_eq.abs() + amp) + bd * (kd / jeff).sqrt() * amp) / ib;
    let peak = rows[s + 1..].iter().map(|r| r[3].abs()).fold(0.0, f64::max);
    println!(
        "clutch torque {ms0:.1} -> {ms1:.1} N.m at the shift; peak after {peak:.1} N.m, drive-line bound {bound:.1} N.m (equilibrium {:.1} N.m)",
        kd * theta_eq / ib
    );
    assert!(peak <= 1.05 * bound, "clutch torque peak {peak} N.m after the shift, bound {bound} N.m");
    assert!(peak > 0.5 * bound, "the bound must be a tight one: peak {peak} N.m, bound {bound} N.m");
}

/// Energy bookkeeping across a shift by `drive.gearCommand` (every damping zero, μ = 1e9,
/// f_r = 0: nothing dissipates). With the engine torque T_e held over each step the engine's
/// work is exact, T_e·Δφ_M, and the shift adds the synchronizer's discrete term, so
///
///     E(t) − E(0) = Σ_steps T_e (φ_M(t_k+1) − φ_M(t_k⁺)) + ΔE_shift,
///     ΔE_shift = ½ J_M (ω_M'² − ω_M²) + ½ (k_D' − k_D) θ²,   θ = φ_M/i − φ_K
///
/// (φ_M(t_k⁺) = (i'/i) φ_M(t_k) at the shift step); the residual is RK4's (< 1e-6 of the work).
#[test]
fn a_gear_shift_by_the_gear_command_keeps_the_energy_bookkeeping() {
    let i = Inst::new::<Mis2>("tunables");
    for n in ["suspension.c", "tyre.radial.c", "tyre.tangential.c", "drive.halfAxle.c", "drive.clutch.c"] {
        assert_eq!(i.set_real(n, 0.0), fmi2OK);
    }
    assert_eq!(i.set_real("tyre.friction", 1e9), fmi2OK);
    assert_eq!(i.set_real("tyre.rollingResistance", 0.0), fmi2OK);
    let (rows, s) = shift_run(&i, 0.5);
    let (ia, ib) = (DEFAULT_RATIOS[3], DEFAULT_RATIOS[4]);
    let q = ib / ia;
    let jm = i.real("drive.engine.inertia");
    let mut work = 0.0;
    for k in 0..rows.len() - 1 {
        let from = if k == s { q * rows[k][5] } else { rows[k][5] };
        work += 300.0 * (rows[k + 1][5] - from);
    }
    let r = rows[s];
    let theta = r[5] / ia - r[6];
    let de_shift = 0.5 * jm * ((q * r[1]).powi(2) - r[1] * r[1]) + 0.5 * (rows[s + 1][7] - r[7]) * theta * theta;
    let de = rows.last().unwrap()[4] - rows[0][4];
    let residual = de - work - de_shift;
    println!("E(1.5 s) - E(0) = {de:.3} J, engine work {work:.3} J, shift {de_shift:.3} J, residual {residual:.3e} J");
    assert!(de_shift < -100.0, "an upshift takes kinetic energy out of the engine: {de_shift} J");
    assert!(residual.abs() < 1e-6 * work.abs(), "residual {residual} J of a work of {work} J");
}
