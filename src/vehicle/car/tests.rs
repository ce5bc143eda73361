use super::*;

#[test]
fn starts_in_static_equilibrium() {
    let mut m = Car::default();
    m.initialize(0.0).unwrap();
    let w0 = m.y;
    for k in 0..200 {
        m.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    assert!((m.y[IX + 2] - w0[IX + 2]).abs() < 1e-6, "{} {}", m.y[IX + 2], w0[IX + 2]);
}
