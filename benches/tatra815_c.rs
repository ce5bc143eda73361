//! Tatra815 against a hand-written C loop of the same equations
//! (`benches/c/tatra815_ref.c`, compiled here by the `cc` crate with
//! `-O3 -march=native`), side by side in one criterion run:
//!
//! - `tatra815_vs_c_10s`: 10 s of driving, 1 ms communication steps, 0.5 ms
//!   RK4 steps (20 000), the road heights under the six tyres changing every
//!   communication step, the six tyre loads stored after each: (a) the C
//!   loop, (b) the Rust model alone (`set_road`, `do_step`, `tyre_forces`),
//!   (c) the packaged .fmu through the C ABI via the master's loader (one
//!   fmi2SetReal, fmi2DoStep, fmi2GetReal per step);
//! - `tatra815_end_to_end`: (a) the C loop over 1000 s (2·10⁶ RK4 steps, the
//!   road inputs at 0), (b) the whole process
//!   `wheelroad simulate Tatra815.fmu --stop 1000 --step 0.001 --set solver.step=0.0005
//!   --record tyre.frontRight.Fz --output FILE` (start, unzip, 10⁶ steps, 10⁶ CSV rows) into a
//!   new file (the previous iteration's is removed before the timing starts), and (b2) the same
//!   process over the previous iteration's file: the kernel then also frees that file's 27 MB of
//!   page cache, work that is not the run's (≈ 7 ms on the 2-core VM, docs/benchmarks.md).
//!
//! Each group also times the C loop compiled with `-ffp-contract=off`
//! (`a2_c_loop_no_fma*`): GCC contracts `a*b + c` into fused multiply-adds by
//! default, which changes the rounding, and the Rust model cannot do that
//! without changing its results; without contraction the C loop does the
//! model's arithmetic to the bit (`tests/c_reference.rs`). And each group times the C loop
//! compiled for the target the FMU's library is built for (`a3_c_loop_x86_64*`: `-O3`
//! alone, the baseline x86-64 instruction set, which has no fused multiply-add, so again
//! the model's arithmetic to the bit): `-march=native` lets the C loop use this CPU's
//! instructions (FMA, AVX-512 on the 2-core VM), which a library that must run on any
//! x86-64 cannot. The ratios against all three are printed, labelled.
//!
//! Before timing, the C loop and the Rust model must give the same tyre loads
//! to rounding (the bench stops otherwise; bit for bit for the loop without
//! contraction), so the comparison is of the same work. At the end the ratios
//! C time / Rust time (1 = as fast as C) are printed twice: from criterion's medians, and
//! from interleaved rounds (every workload five times in a row a round, 100 rounds of the
//! 10 s runs and 21 of the end-to-end ones; the ratios of the last runs, each right after
//! runs of itself, and end to end also those of the first runs, right after the other
//! workloads) as the median and range of the per-round ratios — the figure to quote on a
//! host whose speed drifts between criterion's groups.

use std::hint::black_box;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use wheelroad::master::{open_fmu, Instance};
use wheelroad::model::{Context, Model};
use wheelroad::vehicle::tatra815::{Tatra815, TYRES};

mod common;
#[path = "c/mod.rs"]
mod cref;

use common::H;
use cref::{CLoop, CParams};

/// Communication steps of the 10 s runs.
const STEPS: usize = 10_000;
/// RK4 steps per communication step (0.5 ms in 1 ms).
const SUB: u32 = 2;
const DT: f64 = H / SUB as f64;

/// The largest difference between the C loop's and the model's tyre loads
/// over `roads`, relative to the largest dynamic load |F − F_static|.
fn max_difference(c: &CLoop, roads: &[[f64; 6]]) -> f64 {
    let mut m = Tatra815::new(&Context::default());
    m.initialize(0.0).expect("default Tatra815 initializes");
    let p = CParams::of(&m);
    let mut y = [0.0; 18];
    let mut fc = Vec::new();
    c.run(&p, &mut y, roads, roads.len(), SUB, DT, &mut fc);
    let (mut diff, mut scale) = (0.0f64, 0.0f64);
    for (k, z) in roads.iter().enumerate() {
        m.set_road(*z);
        m.do_step(k as f64 * H, H).expect("a step on the bench road");
        for (j, f) in m.tyre_forces().iter().enumerate() {
            diff = diff.max((f - fc[k][j]).abs());
            scale = scale.max((f - p.fz0[j]).abs());
        }
    }
    diff / scale
}

/// criterion's median [ns] of `group/id` from this run, if it ran.
fn median_ns(group: &str, id: &str) -> Option<f64> {
    let target = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).or_else(|| {
        let exe = std::env::current_exe().ok()?;
        Some(exe.parent()?.parent()?.parent()?.to_path_buf())
    })?;
    let text =
        std::fs::read_to_string(target.join("criterion").join(group).join(id).join("new/estimates.json")).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    v["median"]["point_estimate"].as_f64()
}

/// Runs each workload once per round, `rounds` times, the order rotated from round to
/// round (round r starts with workload r mod n), and returns each workload's times [s]:
/// `[first, last]` per round of the runs in a row of [`in_a_row`].
/// A workload times itself (so that set-up such as removing the last output is not timed).
/// This host's speed drifts by 10–100 % from one minute to the next; criterion times one
/// workload after the other, so the ratio of two of its medians carries that drift, while
/// the ratio within a round compares runs made seconds apart.
fn paired(rounds: usize, work: &mut [Box<dyn FnMut() -> [Duration; 2] + '_>]) -> Vec<Vec<[f64; 2]>> {
    let n = work.len();
    let mut t = vec![Vec::with_capacity(rounds); n];
    for r in 0..rounds {
        for k in 0..n {
            let i = (r + k) % n;
            t[i].push(work[i]().map(|d| d.as_secs_f64()));
        }
    }
    t
}

/// A workload: `n` communication steps of the C loop `c` (from rest, over `roads` repeated),
/// the tyre loads into `fz`.
fn c_workload<'a>(
    c: &'a CLoop,
    p: &'a CParams,
    roads: &'a [[f64; 6]],
    n: usize,
    fz: &'a mut Vec<[f64; 6]>,
) -> impl FnMut() + 'a {
    move || {
        let mut y = [0.0; 18];
        c.run(p, &mut y, roads, n, SUB, DT, fz);
        black_box(fz[n - 1][0]);
    }
}

/// Runs of each workload a round ([`in_a_row`]).
const IN_A_ROW: usize = 5;

/// `f` as a workload of [`paired`]: [`IN_A_ROW`] runs in a row, `before` (not timed) ahead
/// of each; returns the times of the first and the last. The last is the one the ratios are
/// taken from: it follows runs of itself, as criterion's iterations do, while the first
/// follows the other workloads, and on the 2-core VM the whole process ran 7–20 % slower
/// then while the C loops' times did not change (docs/benchmarks.md). Both are printed.
fn in_a_row(mut before: impl FnMut(), mut f: impl FnMut()) -> impl FnMut() -> [Duration; 2] {
    move || {
        let mut t = [Duration::ZERO; 2];
        for k in 0..IN_A_ROW {
            before();
            let s = Instant::now();
            f();
            t[usize::from(k > 0)] = s.elapsed();
        }
        t
    }
}

/// The median of `t`.
fn median(t: &[f64]) -> f64 {
    let mut t = t.to_vec();
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

/// The median, minimum and maximum over the rounds of `num[r] / den[r]`.
fn ratio_stats(num: &[f64], den: &[f64]) -> (f64, f64, f64) {
    let mut r: Vec<f64> = num.iter().zip(den).map(|(a, b)| a / b).collect();
    r.sort_by(f64::total_cmp);
    (r[r.len() / 2], r[0], r[r.len() - 1])
}

/// The C loops timed: criterion id, label in the report, compiler flags beyond `-O3`, and
/// whether the loop does the model's arithmetic to the bit (checked before timing).
const C_LOOPS: [(&str, &str, &[&str], bool); 3] = [
    ("a_c_loop", "", &["-march=native"], false),
    ("a2_c_loop_no_fma", ", C without FMA", &["-march=native", "-ffp-contract=off"], true),
    ("a3_c_loop_x86_64", ", C for the FMU's target (x86-64)", &[], true),
];

fn side_by_side(c: &mut Criterion) {
    let tmp = tempfile::tempdir().expect("a temporary folder");
    let roads = common::road_table(STEPS);
    let loops: Vec<CLoop> = C_LOOPS
        .iter()
        .map(|&(id, _, flags, exact)| {
            let l = CLoop::build(tmp.path(), id, flags).unwrap_or_else(|e| panic!("{e}"));
            let rel = max_difference(&l, &roads);
            println!(
                "C loop ({}) vs the Rust model: largest load difference {rel:.1e} of the largest dynamic load",
                l.flags
            );
            if exact {
                assert!(rel == 0.0, "the C loop {} differs from the Rust model by {rel:e} (relative)", l.flags);
            } else {
                assert!(
                    rel < 1e-9,
                    "the C loop and the Rust model differ by {rel:e} (relative): not the same computation"
                );
            }
            l
        })
        .collect();

    let mut m0 = Tatra815::new(&Context::default());
    m0.initialize(0.0).expect("default Tatra815 initializes");
    let p = CParams::of(&m0);

    // Each workload is one closure with its own buffers, timed by criterion and then again
    // in interleaved rounds (`paired`).
    let mut fz_c_loops: Vec<Vec<[f64; 6]>> = loops.iter().map(|_| Vec::with_capacity(STEPS)).collect();
    let mut c_loops: Vec<_> =
        loops.iter().zip(fz_c_loops.iter_mut()).map(|(l, fz)| c_workload(l, &p, &roads, STEPS, fz)).collect();
    let (mut fz_b, mut fz_c) = (Vec::new(), Vec::new());
    let mut rust_model = || {
        let mut m = Tatra815::new(&Context::default());
        m.initialize(0.0).expect("default Tatra815 initializes");
        fz_b.clear();
        for (k, z) in roads.iter().enumerate() {
            m.set_road(*z);
            m.do_step(k as f64 * H, H).expect("a step on the bench road");
            fz_b.push(m.tyre_forces());
        }
        black_box(fz_b[STEPS - 1][0]);
    };
    let (_dir, fmu_path) = common::packaged_fmu("Tatra815");
    let fmu = open_fmu(&fmu_path).expect("the packaged Tatra815.fmu opens");
    let table = Tatra815::table();
    let vrs = |pattern: &str| -> Vec<u32> {
        TYRES.iter().map(|t| table.vr(&pattern.replace("TYRE", t)).expect("a Tatra815 variable")).collect()
    };
    let (road_vr, fz_vr) = (vrs("road.TYRE.z"), vrs("tyre.TYRE.Fz"));
    let inst = Instance::new(&fmu, "bench", false).expect("an instance of Tatra815.fmu");
    let mut through_c_abi = || {
        inst.reset().unwrap();
        inst.setup_experiment(0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        let (f, comp) = (inst.functions(), inst.component());
        fz_c.clear();
        for (k, z) in roads.iter().enumerate() {
            let mut out = [0.0f64; 6];
            // SAFETY: a valid instance, arrays of 6 value references and values.
            unsafe {
                assert_eq!((f.fmi2SetReal)(comp, road_vr.as_ptr(), 6, z.as_ptr()), 0);
                assert_eq!((f.fmi2DoStep)(comp, k as f64 * H, H, 1), 0);
                assert_eq!((f.fmi2GetReal)(comp, fz_vr.as_ptr(), 6, out.as_mut_ptr()), 0);
            }
            fz_c.push(out);
        }
        black_box(fz_c[STEPS - 1][0]);
    };
    let mut g = c.benchmark_group("tatra815_vs_c_10s");
    g.measurement_time(Duration::from_secs(8)).sample_size(20);
    for (w, (id, ..)) in c_loops.iter_mut().zip(C_LOOPS) {
        g.bench_function(id, |b| b.iter(&mut *w));
    }
    g.bench_function("b_rust_model", |b| b.iter(&mut rust_model));
    g.bench_function("c_rust_fmu_through_c_abi", |b| b.iter(&mut through_c_abi));
    g.finish();

    // End to end: the whole `wheelroad simulate` process against the C loop's 2·10⁶ RK4 steps.
    let n_comm = 1_000_000;
    let flat = [[0.0; 6]];
    let mut fz_long: Vec<Vec<[f64; 6]>> = loops.iter().map(|_| Vec::with_capacity(n_comm)).collect();
    let mut c_loops_1000s: Vec<_> =
        loops.iter().zip(fz_long.iter_mut()).map(|(l, fz)| c_workload(l, &p, &flat, n_comm, fz)).collect();
    let out = tmp.path().join("fz.csv");
    let exe = env!("CARGO_BIN_EXE_wheelroad");
    let simulate = || {
        let o = std::process::Command::new(exe)
            .arg("simulate")
            .arg(&fmu_path)
            .args(["--stop", "1000", "--step", "0.001", "--set", "solver.step=0.0005"])
            .args(["--record", "tyre.frontRight.Fz", "--output"])
            .arg(&out)
            .output()
            .expect("wheelroad runs");
        assert!(o.status.success(), "wheelroad simulate failed: {}", String::from_utf8_lossy(&o.stderr));
    };
    // Not timed: the previous iteration's output goes.
    let remove_output = || {
        let _ = std::fs::remove_file(&out);
    };
    let mut g = c.benchmark_group("tatra815_end_to_end");
    g.measurement_time(Duration::from_secs(10)).sample_size(10);
    for (w, (id, ..)) in c_loops_1000s.iter_mut().zip(C_LOOPS) {
        g.bench_function(format!("{id}_1000s"), |b| b.iter(&mut *w));
    }
    g.bench_function("b_wheelroad_simulate_process", |b| {
        b.iter_batched(remove_output, |()| simulate(), BatchSize::PerIteration)
    });
    g.bench_function("b2_wheelroad_simulate_process_over_the_last_file", |b| b.iter(simulate));
    g.finish();

    // Only a real `cargo bench` run writes fresh estimates (not `cargo test --benches`).
    if !std::env::args().any(|a| a == "--bench") {
        return;
    }
    let ratio = |g: &str, c_id: &str, r_id: &str| -> Option<f64> { Some(median_ns(g, c_id)? / median_ns(g, r_id)?) };
    const E2E: &str = "tatra815_end_to_end";
    for (c_id, label, ..) in C_LOOPS {
        let c_long = format!("{c_id}_1000s");
        for (what, g, c_id, r_id) in [
            ("the Rust model alone", "tatra815_vs_c_10s", c_id, "b_rust_model"),
            ("the Rust model through the C ABI", "tatra815_vs_c_10s", c_id, "c_rust_fmu_through_c_abi"),
            ("end to end (wheelroad simulate)", E2E, &c_long, "b_wheelroad_simulate_process"),
            (
                "end to end (wheelroad simulate) over the last file",
                E2E,
                &c_long,
                "b2_wheelroad_simulate_process_over_the_last_file",
            ),
        ] {
            if let Some(r) = ratio(g, c_id, r_id) {
                println!("speed of {what}{label} relative to the C loop (C time / Rust time, medians): {r:.3}");
            }
        }
    }

    // The same ratios from interleaved rounds (each round runs every workload IN_A_ROW times).
    let n_c = C_LOOPS.len();
    let rounds = 100;
    let mut work: Vec<Box<dyn FnMut() -> [Duration; 2] + '_>> =
        c_loops.iter_mut().map(|w| Box::new(in_a_row(|| (), w)) as Box<dyn FnMut() -> [Duration; 2]>).collect();
    work.push(Box::new(in_a_row(|| (), &mut rust_model)));
    work.push(Box::new(in_a_row(|| (), &mut through_c_abi)));
    let t = paired(rounds, &mut work);
    drop(work);
    let e2e_rounds = 21;
    let mut work: Vec<Box<dyn FnMut() -> [Duration; 2] + '_>> =
        c_loops_1000s.iter_mut().map(|w| Box::new(in_a_row(|| (), w)) as Box<dyn FnMut() -> [Duration; 2]>).collect();
    work.push(Box::new(in_a_row(remove_output, simulate)));
    let u = paired(e2e_rounds, &mut work);
    // Each workload's own medians in the rounds beside criterion's, so that a difference
    // between the kinds of ratio can be traced to the workload that differs.
    let column = |t: &[[f64; 2]], k: usize| -> Vec<f64> { t.iter().map(|r| r[k]).collect() };
    let ids_10s =
        C_LOOPS.iter().map(|(id, ..)| id.to_string()).chain(["b_rust_model".into(), "c_rust_fmu_through_c_abi".into()]);
    let ids_e2e = C_LOOPS.iter().map(|(id, ..)| format!("{id}_1000s")).chain(["b_wheelroad_simulate_process".into()]);
    for (g, ids, times) in [("tatra815_vs_c_10s", ids_10s.collect::<Vec<_>>(), &t), (E2E, ids_e2e.collect(), &u)] {
        for (id, times) in ids.iter().zip(times.iter()) {
            let crit = median_ns(g, id).map_or("–".to_string(), |ns| format!("{:.3} ms", ns * 1e-6));
            println!(
                "{g}/{id}: median {:.3} ms in the interleaved rounds (the first run of each round {:.3} ms), {crit} by criterion",
                median(&column(times, 1)) * 1e3,
                median(&column(times, 0)) * 1e3
            );
        }
    }
    for (i, (_, label, ..)) in C_LOOPS.iter().enumerate() {
        for (what, k, c_times, r_times, n) in [
            ("the Rust model alone", 1, &t[i], &t[n_c], rounds),
            ("the Rust model through the C ABI", 1, &t[i], &t[n_c + 1], rounds),
            ("end to end (wheelroad simulate)", 1, &u[i], &u[n_c], e2e_rounds),
            ("end to end (wheelroad simulate), the first run of each round", 0, &u[i], &u[n_c], e2e_rounds),
        ] {
            let (med, lo, hi) = ratio_stats(&column(c_times, k), &column(r_times, k));
            println!(
                "speed of {what}{label} relative to the C loop, in {n} interleaved rounds (C time / Rust time): \
                 median {med:.3}, range {lo:.3}–{hi:.3}"
            );
        }
    }
}

criterion_group!(benches, side_by_side);
criterion_main!(benches);
