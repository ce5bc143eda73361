//! The road changed while stepping (issue 13, the road part), through the C ABI in-process,
//! the bundled master and fmpy: a class change C → E ahead of the Tatra815 lorry and of the
//! Mis2 wheel leaves everything bit for bit equal until the front tyre reaches x_s, makes no
//! jump in any tyre force at the join, and gives the forces of the new class after it; FMU
//! states taken before and after the change restore the old road and the splice; bad values
//! set in Step mode are refused naming the variable; fmpy (an FMU2Slave loop) and the master
//! agree on a mid-run class change (docs/roads.md, "Changing the road while stepping").

mod common;

use common::inst::Inst;
use common::*;
use wheelroad::fmi2::exports::*;
use wheelroad::fmi2::types::*;
use wheelroad::master::md::Value;
use wheelroad::master::open_fmu;
use wheelroad::master::simulate::{simulate, InputTable, SimOptions};
use wheelroad::road::source::{CHANGE_BLEND, CHANGE_MARGIN};
use wheelroad::vehicle::mis2::Mis2;
use wheelroad::vehicle::tatra815::Tatra815;

/// Recorded rows: time, then the recorded variables.
type Rows = Vec<Vec<f64>>;

/// Steps `i` from `k0` to `k1` (steps of `h`), recording `names` after each step; `change` is
/// called at step k before its fmi2DoStep.
fn run(i: &Inst, k0: usize, k1: usize, h: f64, names: &[String], mut change: impl FnMut(usize, &Inst)) -> Rows {
    let mut rows = Vec::new();
    for k in k0..k1 {
        change(k, i);
        i.step(k as f64 * h, h);
        let mut r = vec![(k + 1) as f64 * h];
        r.extend(i.get(names));
        rows.push(r);
    }
    rows
}

fn bits(rows: &[Vec<f64>]) -> Vec<Vec<u64>> {
    rows.iter().map(|r| r.iter().map(|x| x.to_bits()).collect()).collect()
}

/// Largest one-step change of column `c` over the rows `range`.
fn max_jump(rows: &[Vec<f64>], c: usize, range: std::ops::Range<usize>) -> f64 {
    range.filter(|&k| k > 0).map(|k| (rows[k][c] - rows[k - 1][c]).abs()).fold(0.0, f64::max)
}

/// RMS of column `c` about its mean over the rows `range`.
fn rms(rows: &[Vec<f64>], c: usize, range: std::ops::Range<usize>) -> f64 {
    let n = range.len() as f64;
    let mean = range.clone().map(|k| rows[k][c]).sum::<f64>() / n;
    (range.map(|k| (rows[k][c] - mean).powi(2)).sum::<f64>() / n).sqrt()
}

const H: f64 = 1e-3;

fn tatra(class: i32) -> Inst {
    let i = Inst::new::<Tatra815>("ahead");
    assert_eq!(i.set_int("road.source", 2), fmi2OK);
    assert_eq!(i.set_int("road.iso.class", class), fmi2OK);
    i.init();
    i
}

fn tatra_names() -> Vec<String> {
    let mut n: Vec<String> = TYRES.iter().map(|t| format!("tyre.{t}.Fz")).collect();
    n.extend(TYRES.iter().map(|t| format!("tyre.{t}.x")));
    n
}

/// Tatra815 on class C at 10 m/s, the class set to E at t = 2 s while stepping: until the
/// front tyre reaches x_s = x_front + v·h + margin every force is bit for bit the run without
/// change; across the join no tyre force moves by more in one step than it does anywhere on
/// class C before the change or on class E alone (the bound a step in the road would break by
/// far: a 4x rougher road under a 1e6 N/m tyre jumps by kN); once every tyre is 3 m past the
/// join, each tyre's dynamic-force RMS is within 3 % of the run on class E alone over the same
/// distance. FMU states taken before and after the change restore the old road and the splice,
/// also serialized into a fresh instance.
#[test]
fn tatra815_class_change_ahead_of_the_lorry() {
    let names = tatra_names();
    let (kc, kend) = (2000usize, 8000usize);
    let c = tatra(3);
    let before = run(&c, 0, kc, H, &names, |_, _| {});
    let s_before = c.get_state();
    let front = before.last().unwrap()[7]; // tyre.frontRight.x at t = 2 s
    let xs = front + 10.0 * H + CHANGE_MARGIN;
    let mut changed = before.clone();
    changed.extend(run(&c, kc, kc + 1000, H, &names, |k, i| {
        if k == kc {
            assert_eq!(i.set_int("road.iso.class", 5), fmi2OK, "{:?}", i.cb.messages());
        }
    }));
    let s_after = c.get_state();
    changed.extend(run(&c, kc + 1000, kend, H, &names, |_, _| {}));
    // The same run without the change, and class E alone.
    let plain = run(&tatra(3), 0, kend, H, &names, |_, _| {});
    let e_only = run(&tatra(5), 0, kend, H, &names, |_, _| {});

    // Bit for bit until the front tyre reaches x_s.
    let reach = changed.iter().position(|r| r[7] >= xs).expect("the front tyre reaches x_s");
    assert!(reach > kc + 40, "x_s is ahead: reached at step {reach}");
    assert_eq!(bits(&changed[..reach]), bits(&plain[..reach]), "nothing changes before the front tyre reaches x_s");
    assert_ne!(bits(&changed[reach..reach + 300]), bits(&plain[reach..reach + 300]), "the new road shows");

    for (j, tyre) in TYRES.iter().enumerate() {
        let (f, x) = (1 + j, 7 + j);
        // Steps while tyre j crosses the join, with 0.5 m on either side.
        let at = |pos: f64| changed.iter().position(|r| r[x] >= pos).expect("tyre j crosses the join");
        let (a, b) = (at(xs - 0.5), at(xs + CHANGE_BLEND + 0.5));
        let join = max_jump(&changed, f, a..b);
        let bound = max_jump(&plain, f, 1..kc).max(max_jump(&e_only, f, 1..kend));
        assert!(join <= bound, "tyre {}: one-step change {join} N at the join > {bound} N", tyre);
        // The statistics of class E after the join.
        let from =
            at(xs + CHANGE_BLEND + 3.0).max(changed.iter().position(|r| r[12] >= xs + CHANGE_BLEND + 3.0).unwrap());
        let (r_new, r_e) = (rms(&changed, f, from..kend), rms(&e_only, f, from..kend));
        let r_c = rms(&plain, f, from..kend);
        assert!((r_new - r_e).abs() <= 0.03 * r_e, "tyre {}: RMS {r_new} N after the change vs {r_e} N on E", tyre);
        assert!(r_e > 1.5 * r_c, "tyre {}: class E ({r_e} N) is rougher than C ({r_c} N)", tyre);
    }

    // A state taken before the change restores the old road; one taken after, the splice.
    c.set_state(s_before);
    let again = run(&c, kc, kend, H, &names, |_, _| {});
    assert_eq!(bits(&again), bits(&plain[kc..]), "the state before the change restores the old road");
    c.set_state(s_after);
    let again = run(&c, kc + 1000, kend, H, &names, |_, _| {});
    assert_eq!(bits(&again), bits(&changed[kc + 1000..]), "the state after the change restores the splice");
    let buf = c.serialize(s_after);
    let fresh = Inst::new::<Tatra815>("ahead");
    let s2 = fresh.deserialize(&buf);
    fresh.set_state(s2);
    let again = run(&fresh, kc + 1000, kend, H, &names, |_, _| {});
    assert_eq!(bits(&again), bits(&changed[kc + 1000..]), "serialized into a fresh instance");
    // Repeated changes stack: back to C at 5 s, each ahead of the then-current position.
    c.set_state(s_after);
    let back = run(&c, kc + 1000, kend, H, &names, |k, i| {
        if k == 5000 {
            assert_eq!(i.set_int("road.iso.class", 3), fmi2OK);
        }
    });
    let at5 = 5000 - (kc + 1000) - 1;
    let xs2 = back[at5][7] + 10.0 * H + CHANGE_MARGIN;
    let reach2 = back.iter().position(|r| r[7] >= xs2).unwrap();
    assert_eq!(bits(&back[..reach2]), bits(&changed[kc + 1000..kc + 1000 + reach2]), "the first splice holds");
    let last = back.len() - 1000..back.len();
    let (r_back, r_c) = (rms(&back, 1, last.clone()), rms(&plain, 1, kend - 1000..kend));
    assert!((r_back - r_c).abs() <= 0.05 * r_c, "back on class C: RMS {r_back} N vs {r_c} N");
    fresh.free_state(s2);
    c.free_state(s_before);
    c.free_state(s_after);
}

/// Bad values set in Step mode are fmi2Error naming the variable: a class out of RoadClass,
/// a negative s0, a surface parameter on an iso8608 road, any road change with road.source =
/// inputs; Mis2: a bevel too long for its plank (a rule across parameters, checked at the
/// set), after which the last accepted value is back.
#[test]
fn bad_road_changes_in_step_mode_name_the_variable() {
    let cases: [(&str, i32, f64, &[&str]); 3] = [
        ("road.iso.class", 9, 0.0, &["road.iso.class", "not an item"]),
        ("road.iso.s0", 0, -1e-6, &["road.iso.s0", ">= 0"]),
        ("road.surface.height", 0, 0.05, &["road.surface.height", "iso8608"]),
    ];
    for (name, iv, rv, words) in cases {
        let i = tatra(3);
        i.step(0.0, H);
        let st = if name == "road.iso.class" { i.set_int(name, iv) } else { i.set_real(name, rv) };
        assert_eq!(st, fmi2Error, "{name}");
        for w in words {
            assert!(i.cb.any(w), "{name}: {w:?} not in {:?}", i.cb.messages());
        }
    }
    let i = Inst::new::<Tatra815>("ahead");
    i.init();
    i.step(0.0, H);
    assert_eq!(i.set_int("road.iso.class", 5), fmi2Error);
    assert!(i.cb.any("road.iso.class = 5 (E) cannot be changed while stepping") && i.cb.any("inputs"));

    let m = Inst::new::<Mis2>("ahead");
    assert_eq!(m.set_int("road.source", 3), fmi2OK);
    assert_eq!(m.set_int("road.surface.type", 5), fmi2OK); // plank
    m.init();
    m.step(0.0, H);
    let mut s = m.get_state();
    assert_eq!(m.set_real("road.surface.bevel", 0.4), fmi2Error);
    assert!(m.cb.any("road.surface.bevel"), "{:?}", m.cb.messages());
    m.set_state(s);
    assert_eq!(m.get(&["road.surface.bevel".into()])[0], 0.0, "the refused value is not kept");
    unsafe { fmi2FreeFMUstate(m.c, &mut s) };
}

fn mis2(class: i32) -> Inst {
    let i = Inst::new::<Mis2>("ahead");
    assert_eq!(i.set_int("road.source", 2), fmi2OK);
    assert_eq!(i.set_int("road.iso.class", class), fmi2OK);
    assert_eq!(i.set_real("vehicle.speed0", 5.0), fmi2OK);
    i.init();
    i
}

/// Mis2 on class C at 5 m/s, the class set to E at t = 1 s: bit for bit the run without change
/// until the wheel's front x + R reaches x_s = x + R + ẋ·h + margin; across the join the radial
/// tyre force moves in one step by no more than anywhere on C before or on E alone; 3 m past
/// the join its RMS is within 5 % of the run on E alone; the FMU state before the change
/// restores the old road, the one after it the splice (the envelope table included).
#[test]
fn mis2_class_change_ahead_of_the_wheel() {
    let names: Vec<String> =
        ["tyre.FR", "vehicle.x", "road.envelope", "tyre.Fx"].iter().map(|s| s.to_string()).collect();
    let (kc, kend) = (1000usize, 5000usize);
    let r = 0.5;
    let c = mis2(3);
    let mut changed = run(&c, 0, kc, H, &names, |_, _| {});
    let s_before = c.get_state();
    let x_c = changed.last().unwrap()[2];
    let v_c = {
        let v = c.get(&["vehicle.speed".into()]);
        v[0]
    };
    let xs = x_c + r + v_c * H + CHANGE_MARGIN;
    changed.extend(run(&c, kc, kc + 500, H, &names, |k, i| {
        if k == kc {
            assert_eq!(i.set_int("road.iso.class", 5), fmi2OK, "{:?}", i.cb.messages());
        }
    }));
    let s_after = c.get_state();
    changed.extend(run(&c, kc + 500, kend, H, &names, |_, _| {}));
    let plain = run(&mis2(3), 0, kend, H, &names, |_, _| {});
    let e_only = run(&mis2(5), 0, kend, H, &names, |_, _| {});
    assert!(changed.last().unwrap()[2] > xs + CHANGE_BLEND + 8.0, "the wheel drives well past the join");

    let reach = changed.iter().position(|row| row[2] + r >= xs - 0.01).unwrap();
    assert!(reach > kc + 50, "x_s is ahead of the wheel");
    assert_eq!(bits(&changed[..reach]), bits(&plain[..reach]), "nothing changes before the wheel reaches x_s");
    let at = |pos: f64| changed.iter().position(|row| row[2] >= pos).unwrap();
    let (a, b) = (at(xs - r - 0.5), at(xs + CHANGE_BLEND + r + 0.5));
    let join = max_jump(&changed, 1, a..b);
    let bound = max_jump(&plain, 1, 1..kc).max(max_jump(&e_only, 1, 1..kend));
    assert!(join <= bound, "one-step change of F_R {join} N at the join > {bound} N");
    let from = at(xs + CHANGE_BLEND + r + 3.0);
    let (r_new, r_e, r_c) = (rms(&changed, 1, from..kend), rms(&e_only, 1, from..kend), rms(&plain, 1, from..kend));
    assert!((r_new - r_e).abs() <= 0.05 * r_e, "F_R RMS {r_new} N after the change vs {r_e} N on E");
    assert!(r_e > 2.0 * r_c, "class E ({r_e} N) is rougher than C ({r_c} N)");

    c.set_state(s_before);
    assert_eq!(bits(&run(&c, kc, kend, H, &names, |_, _| {})), bits(&plain[kc..]), "the old road");
    let buf = c.serialize(s_after);
    let fresh = Inst::new::<Mis2>("ahead");
    let s2 = fresh.deserialize(&buf);
    fresh.set_state(s2);
    assert_eq!(bits(&run(&fresh, kc + 500, kend, H, &names, |_, _| {})), bits(&changed[kc + 500..]), "the splice");
    fresh.free_state(s2);
    c.free_state(s_before);
    c.free_state(s_after);
}

/// A mid-run class change C → E at t = 1 s on Tatra815 (iso8608 road): the bundled master (the
/// class as a tunable input column) and fmpy (`fmpy_tool.py steprun --grid`: an FMU2Slave loop
/// setting it in Step mode, on the master's grid) give the same tyre forces within 1e-9 of their
/// largest magnitude.
#[test]
fn fmpy_and_the_master_agree_on_a_mid_run_class_change() {
    let fz: Vec<String> = TYRES.iter().map(|t| format!("tyre.{t}.Fz")).collect();
    let path = fmu_path("Tatra815");
    let fmu = open_fmu(&path).unwrap();
    let inputs = InputTable::new(
        vec!["time".into(), "road.iso.class".into()],
        vec![vec![0.0, 3.0], vec![1.0, 3.0], vec![1.0, 5.0], vec![3.0, 5.0]],
    )
    .unwrap();
    let opts = SimOptions {
        stop: Some(3.0),
        step: Some(H),
        inputs: Some(inputs),
        start_values: vec![("road.source".into(), Value::Integer(2))],
        record: fz.clone(),
        ..Default::default()
    };
    let master = simulate(&fmu, &opts).unwrap();
    assert_eq!(master.rows.len(), 3001);
    let plain = {
        let o = SimOptions { inputs: None, ..opts.clone() };
        simulate(&fmu, &o).unwrap()
    };
    let late = master.rows.len() - 1;
    assert!((master.rows[late][1] - plain.rows[late][1]).abs() > 100.0, "the class change shows in the master's run");
    let Some(py) = python() else { return };
    let out = tempfile::NamedTempFile::new().unwrap();
    fmpy(
        &py,
        &[
            "steprun",
            path.to_str().unwrap(),
            out.path().to_str().unwrap(),
            "--stop",
            "3",
            "--step",
            "1e-3",
            "--grid",
            "--start",
            "road.source=2",
            "--change",
            "1.0:road.iso.class=5",
            "--record",
            &fz.join(","),
        ],
    );
    let (h, rows) = read_csv(out.path());
    assert_tables_agree("fmpy vs master", (&h, &rows), (&master.columns, &master.rows), 1e-9);
}
