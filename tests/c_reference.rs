//! The C reference loop of `benches/tatra815_c.rs` computes what the Rust
//! model computes: compiled without floating-point contraction
//! (`-O3 -ffp-contract=off`) its tyre loads equal the model's bit for bit
//! over 2 000 communication steps (4 000 RK4 steps) on a road that changes
//! every step, with the unilateral law (tyres lifting off) and the bilateral
//! one; with `-O3 -march=native` (what the benchmark times; the compiler may
//! fuse multiply-adds) to rounding.

use wheelroad::model::{Context, Model};
use wheelroad::vehicle::tatra815::Tatra815;

#[path = "../benches/c/mod.rs"]
mod cref;

use cref::{CLoop, CParams};

const H: f64 = 1e-3;
const STEPS: usize = 2_000;

/// Road heights that make the tyres lift off now and then (amplitude 6 cm at 5–23 Hz).
fn roads() -> Vec<[f64; 6]> {
    (0..STEPS)
        .map(|k| {
            let t = k as f64 * H;
            std::array::from_fn(|j| 0.06 * (31.0 * t + j as f64).sin() * (145.0 * t + 0.5 * j as f64).sin())
        })
        .collect()
}

/// (the model's loads, the C loop's loads, lift-off seen) for the contact law `law`.
fn both(c: &CLoop, law: i32) -> (Vec<[f64; 6]>, Vec<[f64; 6]>, bool) {
    let mut m = Tatra815::new(&Context::default());
    Tatra815::table().set_choice(&mut m, "tyre.contactLaw", if law == 2 { "bilateral" } else { "unilateral" }).unwrap();
    m.initialize(0.0).unwrap();
    let p = CParams::of(&m);
    assert_eq!(p.bilateral, i32::from(law == 2));
    let roads = roads();
    let mut y = [0.0; 18];
    let mut fc = Vec::new();
    c.run(&p, &mut y, &roads, STEPS, 2, H / 2.0, &mut fc);
    let mut fr = Vec::with_capacity(STEPS);
    let mut lifted = false;
    for (k, z) in roads.iter().enumerate() {
        m.set_road(*z);
        m.do_step(k as f64 * H, H).unwrap();
        fr.push(m.tyre_forces());
        lifted |= m.lift_off().iter().any(|&l| l);
    }
    (fr, fc, lifted)
}

#[test]
fn the_c_loop_is_the_models_computation_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let c = CLoop::build(dir.path(), "t815_exact", &["-ffp-contract=off"]).unwrap_or_else(|e| panic!("{e}"));
    for law in [1, 2] {
        let (fr, fc, lifted) = both(&c, law);
        assert_eq!(lifted, law == 1, "the road must lift tyres off under the unilateral law only");
        for k in 0..STEPS {
            assert_eq!(
                fr[k].map(f64::to_bits),
                fc[k].map(f64::to_bits),
                "law {law}, step {k}: {:?} vs {:?}",
                fr[k],
                fc[k]
            );
        }
        // Not a trivial trajectory: the loads move by kN.
        let spread = fr.iter().map(|f| f[0]).fold(f64::NEG_INFINITY, f64::max)
            - fr.iter().map(|f| f[0]).fold(f64::INFINITY, f64::min);
        assert!(spread > 1e3, "law {law}: the front right load moves by only {spread} N");
    }
}

#[test]
fn the_native_c_loop_agrees_to_rounding() {
    let dir = tempfile::tempdir().unwrap();
    let c = CLoop::build(dir.path(), "t815_native", &["-march=native"]).unwrap_or_else(|e| panic!("{e}"));
    let (fr, fc, _) = both(&c, 2);
    let scale = fr.iter().flatten().fold(0.0f64, |a, f| a.max(f.abs()));
    let diff = fr.iter().zip(&fc).flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs())).fold(0.0, f64::max);
    assert!(diff <= 1e-9 * scale, "the native C loop differs by {diff} N (loads up to {scale} N)");
}
