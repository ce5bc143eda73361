//! The driving experiment on c1 (`wheelroad::vehicle::track_system::run`, what `wheelroad track`
//! runs): TrackDriver's driver and Car.fmu's car over the whole 2500 m. Three full runs, each once
//! for the binary: the ideal run covers the plan within 1 % of the 100 km/h limit with every wheel
//! in the lane; μ_s 0.8 with the same driver widens the path by at least 5 cm; 20 % unevenness
//! (path_const 30 mm) gives a larger spread of the wheel loads and rolling radii than ideal 1.

use std::sync::OnceLock;

use wheelroad::vehicle::track_system::{run, Run, Settings, Surface};

fn full(s: &Settings) -> Run {
    run(s, true, &|_| {}).unwrap_or_else(|e| panic!("{s:?}: {e}"))
}

fn ideal() -> &'static Run {
    static R: OnceLock<Run> = OnceLock::new();
    R.get_or_init(|| full(&Settings::default()))
}

#[test]
fn the_ideal_run_covers_c1_within_the_limit_and_the_lane() {
    let m = ideal().summary;
    eprintln!("ideal 1: {m:?}");
    assert!(m.distance_m >= 2500.0 && m.distance_m < 2501.0, "distance {} m", m.distance_m);
    assert!(m.speed_max_kmh <= 101.0, "speed max {} km/h", m.speed_max_kmh);
    assert!(m.speed_max_kmh > 95.0, "the straights reach the limit: {} km/h", m.speed_max_kmh);
    assert!(!m.left_lane, "a wheel left the lane (offset max {} m)", m.lateral_offset_max_m);
    // The bends are driven near the plan's a_y,max of 7 m/s².
    assert!(m.ay_max_ms2 > 5.0 && m.ay_max_ms2 < 9.0, "a_y max {} m/s²", m.ay_max_ms2);
    // Every wheel's contact point stays within the 3.75 m lane at every sample.
    let r = ideal();
    for w in wheelroad::vehicle::car::params::WHEELS {
        let n = r.column(&format!("Car.wheel.{w}.contact.n")).unwrap();
        assert!(n.iter().all(|x| (x - r.lane_centre).abs() <= 0.5 * r.lane_width), "{w}");
    }
}

#[test]
fn mu_s_08_widens_the_path_by_5_cm() {
    let low = full(&Settings { mu_scale: 0.8, ..Settings::default() }).summary;
    let m = ideal().summary;
    eprintln!("lateral offset max: μ_s 1 {:.3} m, μ_s 0.8 {:.3} m", m.lateral_offset_max_m, low.lateral_offset_max_m);
    assert!(
        low.lateral_offset_max_m >= m.lateral_offset_max_m + 0.05,
        "μ_s 0.8: {} m, μ_s 1: {} m",
        low.lateral_offset_max_m,
        m.lateral_offset_max_m
    );
}

#[test]
fn unevenness_20_percent_spreads_the_loads_and_rolling_radii() {
    let u = full(&Settings {
        surface: Surface::Uneven { unevenness: 0.2, path_const: 0.03 },
        mu_scale: 0.8,
        ..Settings::default()
    })
    .summary;
    let m = ideal().summary;
    eprintln!(
        "F_z std {:.1} → {:.1} N, R_e std {:.4} → {:.4} mm",
        m.fz_std_N,
        u.fz_std_N,
        m.re_std_m * 1e3,
        u.re_std_m * 1e3
    );
    assert!(u.fz_std_N > m.fz_std_N, "F_z std: 20 % {} N, ideal {} N", u.fz_std_N, m.fz_std_N);
    assert!(u.re_std_m > m.re_std_m, "R_e std: 20 % {} m, ideal {} m", u.re_std_m, m.re_std_m);
}
