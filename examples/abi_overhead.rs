//! The cost of the C boundary for Tatra815, counted instead of timed: runs
//! `STEPS` communication steps of 1 ms (0.5 ms internal step) either as the
//! plain Rust model loop (`a`) or through the exported fmi2 functions called
//! in-process (`c`: one fmi2SetReal of the 6 road heights, one fmi2DoStep,
//! one fmi2GetReal of the 6 tyre loads per step), like `benches/tatra815.rs`.
//!
//! Instructions per step, deterministic on any machine (the README quotes them):
//!
//!     cargo build --release --example abi_overhead
//!     for m in a c; do for n in 1000 3000; do
//!       valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!         target/release/examples/abi_overhead $m $n 2>&1 | grep Collected; done; done
//!
//! (count(3000) − count(1000)) / 2000 is the cost of one step; the difference
//! between `b` (or `c`) and `a` is what the export layer adds. Mode `i` is the
//! model loop on the road inside the model (`road.source = iso8608`, class C,
//! 15 m/s), the path of the per-stage road lookup; `i STEPS 1 CHANGE_AT` sets
//! `road.iso.class = D` while stepping after CHANGE_AT steps (a road change ahead). A third
//! argument R repeats the run R times and prints the best wall time.
//!
//! On a noisy machine wall times of separate runs scatter more than the
//! difference sought; `ratio STEPS R` alternates runs of `a` and `b` R times
//! and prints the quartiles of the per-pair ratio b/a (neighbours in time
//! share the machine's state), the figure the README quotes next to
//! criterion's.

use wheelroad::model::{Context, Model};
use wheelroad::vehicle::tatra815::{Tatra815, TYRES};

const H: f64 = 1e-3;

fn main() {
    let usage = "usage: abi_overhead a|b|c|i|ratio STEPS [REPEATS [CHANGE_AT]]";
    let mode = std::env::args().nth(1).expect(usage);
    let steps: usize = std::env::args().nth(2).and_then(|s| s.parse().ok()).expect(usage);
    let reps: usize = std::env::args().nth(3).map(|s| s.parse().expect(usage)).unwrap_or(1);
    let change_at: Option<usize> = std::env::args().nth(4).map(|s| s.parse().expect(usage));
    let roads: Vec<[f64; 6]> =
        (0..steps).map(|k| std::array::from_fn(|j| 0.01 * (7.0 * k as f64 * H + j as f64).sin())).collect();
    if mode == "ratio" {
        return ratio(&roads, reps);
    }
    let mut best = f64::INFINITY;
    let mut acc = 0.0;
    let fmu = (mode == "b").then(packaged);
    for _ in 0..reps {
        let t0 = std::time::Instant::now();
        acc += match mode.as_str() {
            "a" => rust_loop(&roads).0,
            "b" => loader_loop(&fmu.as_ref().unwrap().1, &roads).0,
            "c" => exports_loop(&roads).0,
            "i" => road_loop(steps, change_at).0,
            _ => panic!("{usage}"),
        };
        best = best.min(t0.elapsed().as_secs_f64());
    }
    println!("checksum {acc}");
    eprintln!("best of {reps}: {:.3} ms", best * 1e3);
}

fn ratio(roads: &[[f64; 6]], reps: usize) {
    let (_dir, fmu) = packaged();
    let mut r: Vec<f64> = (0..reps)
        .map(|_| {
            let a = rust_loop(roads).1;
            let b = loader_loop(&fmu, roads).1;
            b / a
        })
        .collect();
    r.sort_by(f64::total_cmp);
    let q = |p: f64| r[((r.len() - 1) as f64 * p).round() as usize];
    println!("b/a over {reps} pairs: quartiles {:.3} {:.3} {:.3}", q(0.25), q(0.5), q(0.75));
}

/// Tatra815.fmu packaged from `target/release/libwheelroad.so` into a temporary folder.
fn packaged() -> (tempfile::TempDir, wheelroad::master::Fmu) {
    let exe = std::env::current_exe().unwrap();
    let lib = exe.parent().and_then(|d| d.parent()).unwrap().join("libwheelroad.so");
    let dir = tempfile::tempdir().unwrap();
    let reg = wheelroad::registry::by_identifier("Tatra815").unwrap();
    let path = wheelroad::fmu::package::write_fmu(reg, &lib, dir.path()).unwrap();
    let fmu = wheelroad::master::open_fmu(&path).unwrap();
    (dir, fmu)
}

fn loader_loop(fmu: &wheelroad::master::Fmu, roads: &[[f64; 6]]) -> (f64, f64) {
    let table = Tatra815::table();
    let road_vr: Vec<u32> = TYRES.iter().map(|t| table.vr(&format!("road.{t}.z")).unwrap()).collect();
    let fz_vr: Vec<u32> = TYRES.iter().map(|t| table.vr(&format!("tyre.{t}.Fz")).unwrap()).collect();
    let inst = wheelroad::master::Instance::new(fmu, "overhead", false).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let (f, c) = (inst.functions(), inst.component());
    let mut out = [0.0f64; 6];
    let mut acc = 0.0;
    let t0 = std::time::Instant::now();
    for (k, z) in roads.iter().enumerate() {
        // SAFETY: a valid instance, arrays of 6 value references and values.
        unsafe {
            assert_eq!((f.fmi2SetReal)(c, road_vr.as_ptr(), 6, z.as_ptr()), 0);
            assert_eq!((f.fmi2DoStep)(c, k as f64 * H, H, 1), 0);
            assert_eq!((f.fmi2GetReal)(c, fz_vr.as_ptr(), 6, out.as_mut_ptr()), 0);
        }
        acc += out[0];
    }
    (acc, t0.elapsed().as_secs_f64())
}

fn rust_loop(roads: &[[f64; 6]]) -> (f64, f64) {
    let mut m = Tatra815::new(&Context::default());
    m.initialize(0.0).unwrap();
    let mut acc = 0.0;
    let t0 = std::time::Instant::now();
    for (k, z) in roads.iter().enumerate() {
        m.set_road(*z);
        m.do_step(k as f64 * H, H).unwrap();
        acc += m.tyre_forces()[0];
    }
    (acc, t0.elapsed().as_secs_f64())
}

/// The model loop on the iso8608 road inside the model (class C, 15 m/s), a change to class D
/// set while stepping after `change_at` steps if given.
fn road_loop(steps: usize, change_at: Option<usize>) -> (f64, f64) {
    let table = Tatra815::table();
    let mut m = Tatra815::new(&Context::default());
    table.set_choice(&mut m, "road.source", "iso8608").unwrap();
    table.set_choice(&mut m, "road.iso.class", "C").unwrap();
    table.set_real(&mut m, "vehicle.speed", 15.0).unwrap();
    m.initialize(0.0).unwrap();
    let mut acc = 0.0;
    let t0 = std::time::Instant::now();
    for k in 0..steps {
        if change_at == Some(k) {
            table.set_choice(&mut m, "road.iso.class", "D").unwrap();
        }
        m.do_step(k as f64 * H, H).unwrap();
        acc += m.tyre_forces()[0];
    }
    (acc, t0.elapsed().as_secs_f64())
}

fn exports_loop(roads: &[[f64; 6]]) -> (f64, f64) {
    use wheelroad::fmi2::exports as x;
    let table = Tatra815::table();
    let road_vr: Vec<u32> = TYRES.iter().map(|t| table.vr(&format!("road.{t}.z")).unwrap()).collect();
    let fz_vr: Vec<u32> = TYRES.iter().map(|t| table.vr(&format!("tyre.{t}.Fz")).unwrap()).collect();
    let cb = wheelroad::fmi2::types::fmi2CallbackFunctions::none();
    let guid = std::ffi::CString::new(wheelroad::model::guid::<Tatra815>()).unwrap();
    let mut acc = 0.0;
    // SAFETY: a valid instance, arrays of 6 value references and values.
    unsafe {
        let c = x::fmi2Instantiate(c"overhead".as_ptr(), 1, guid.as_ptr(), std::ptr::null(), &cb, 0, 0);
        assert!(!c.is_null());
        assert_eq!(x::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(x::fmi2EnterInitializationMode(c), 0);
        assert_eq!(x::fmi2ExitInitializationMode(c), 0);
        let mut out = [0.0f64; 6];
        let t0 = std::time::Instant::now();
        for (k, z) in roads.iter().enumerate() {
            assert_eq!(x::fmi2SetReal(c, road_vr.as_ptr(), 6, z.as_ptr()), 0);
            assert_eq!(x::fmi2DoStep(c, k as f64 * H, H, 1), 0);
            assert_eq!(x::fmi2GetReal(c, fz_vr.as_ptr(), 6, out.as_mut_ptr()), 0);
            acc += out[0];
        }
        let dt = t0.elapsed().as_secs_f64();
        x::fmi2FreeInstance(c);
        (acc, dt)
    }
}
