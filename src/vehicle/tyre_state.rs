//! A tyre's parameters in an FMU state (fmi2GetFMUstate / fmi2SerializeFMUstate), shared by the
//! models that carry a Magic Formula tyre (Tyre.fmu, Car.fmu): every coefficient of the
//! coefficient table in its order, the side the file was measured on, and the file's name, so
//! that a restored state has the tyre it was taken with even if the file has changed since.

use crate::model::{StateReader, StateWriter};
use crate::tyre::mf::{TyreParams, TyreSide, COEFFICIENTS};

/// Writes `t` into a state.
pub(crate) fn save_tyre(t: &TyreParams, w: &mut StateWriter) {
    let v: Vec<f64> = COEFFICIENTS.iter().map(|c| t.get(c.key).unwrap_or(c.default)).collect();
    w.f64s(&v);
    w.bool(t.side == TyreSide::Right);
    w.str(&t.name);
}

/// Reads a tyre written by [`save_tyre`].
pub(crate) fn load_tyre(r: &mut StateReader<'_>) -> Result<TyreParams, String> {
    let v = r.f64s()?;
    if v.len() != COEFFICIENTS.len() {
        return Err(format!(
            "serialized state has {} tyre coefficients where {} were expected",
            v.len(),
            COEFFICIENTS.len()
        ));
    }
    let mut t = TyreParams::defaults();
    for (c, x) in COEFFICIENTS.iter().zip(v) {
        t.set(c.key, x);
    }
    t.side = if r.bool()? { TyreSide::Right } else { TyreSide::Left };
    t.name = r.str()?;
    Ok(t)
}
