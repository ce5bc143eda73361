//! Car.fmu through the C ABI of the packaged .fmu (via the master's loader): 1 ms communication steps
//! with the default internal step (0.1 ms: 10 RK4 sub-steps of the 32 states, four MF tyres with
//! transient slip), per step one fmi2SetReal of the driver's inputs (steering-wheel angle, engine
//! torque, brake pressure), one fmi2DoStep and one fmi2GetReal of twelve outputs (chassis motion and
//! the four tyre loads). On the flat pad (`road.track = flat`) and on the straight road with an
//! ISO 8608 class C profile (`road.track = straight`, `road.source = iso8608`). The car starts at
//! 20 m/s in 4th gear with a slowly weaving steering wheel. Criterion reports the time per 1000 steps
//! (1 s simulated): simulated s per wall s = 1 s / that time.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};
use wheelroad::master::{open_fmu, Instance};
use wheelroad::model::Model;
use wheelroad::vehicle::car::Car;

mod common;

use common::H;
const STEPS: usize = 1000;

fn c_abi(c: &mut Criterion) {
    let mut g = c.benchmark_group("car_fmu_1000_steps");
    g.measurement_time(Duration::from_secs(20)).sample_size(10);
    let (_dir, path) = common::packaged_fmu("Car");
    let fmu = open_fmu(&path).unwrap();
    let table = Car::table();
    let vr = |n: &str| table.vr(n).unwrap();
    let inputs = [vr("driver.steeringWheelAngle"), vr("powertrain.engineTorque"), vr("brake.pressure")];
    let outs: Vec<u32> = [
        "chassis.x",
        "chassis.y",
        "chassis.z",
        "chassis.roll",
        "chassis.pitch",
        "chassis.yaw",
        "chassis.ax",
        "chassis.ay",
        "wheel.frontLeft.Fz",
        "wheel.frontRight.Fz",
        "wheel.rearLeft.Fz",
        "wheel.rearRight.Fz",
    ]
    .iter()
    .map(|n| vr(n))
    .collect();
    let u: Vec<[f64; 3]> = (0..STEPS)
        .map(|k| {
            let t = k as f64 * H;
            [0.6 * (2.0 * t).sin(), 60.0, 0.0]
        })
        .collect();
    let (speed, gear, track, source) =
        (vr("initial.speed"), vr("powertrain.gear"), vr("road.track"), vr("road.source"));
    let inst = Instance::new(&fmu, "bench", false).unwrap();
    // The stochastic-uneven surface (road.source = surface, road.surface.type = stochasticUneven,
    // the 10th item) with 20 % of the road covered by defects up to 30 mm.
    let (stype, share) = (vr("road.surface.type"), vr("road.surface.unevenness"));
    type Case<'a> = (&'a str, &'a str, i32, Option<(i32, f64)>);
    let cases: [Case; 3] = [
        ("flat_pad", "flat", 1, None),
        ("straight_iso_class_c", "straight", 2, None),
        ("straight_uneven_20_percent", "straight", 3, Some((10, 0.2))),
    ];
    for (name, road, src, uneven) in cases {
        g.bench_function(name, |b| {
            b.iter(|| {
                inst.reset().unwrap();
                inst.set_real(&[speed], &[20.0]).unwrap();
                inst.set_integer(&[gear, source], &[4, src]).unwrap();
                if let Some((ty, i)) = uneven {
                    inst.set_integer(&[stype], &[ty]).unwrap();
                    inst.set_real(&[share], &[i]).unwrap();
                }
                inst.set_string(&[track], &[road]).unwrap();
                inst.setup_experiment(0.0, None).unwrap();
                inst.enter_initialization_mode().unwrap();
                inst.exit_initialization_mode().unwrap();
                let f = inst.functions();
                let c = inst.component();
                let mut out = [0.0f64; 12];
                let mut acc = 0.0;
                for (k, uk) in u.iter().enumerate() {
                    // SAFETY: valid instance, arrays of matching length.
                    unsafe {
                        assert_eq!((f.fmi2SetReal)(c, inputs.as_ptr(), 3, uk.as_ptr()), 0);
                        assert_eq!((f.fmi2DoStep)(c, k as f64 * H, H, 1), 0);
                        assert_eq!((f.fmi2GetReal)(c, outs.as_ptr(), 12, out.as_mut_ptr()), 0);
                    }
                    acc += out[2];
                }
                black_box(acc)
            })
        });
    }
    g.finish();
}

criterion_group!(benches, c_abi);
criterion_main!(benches);
