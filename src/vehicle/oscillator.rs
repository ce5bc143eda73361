//! A harmonic oscillator x'' = −ω²x split into two tiny models, the test
//! case of the co-simulation master: [`OscillatorPosition`] integrates
//! x' = v from its input v, [`OscillatorVelocity`] integrates v' = −ω²x from
//! its input x. Coupled both ways they reproduce x(t) = x0·cos(ωt) (for
//! v0 = 0) to first order in the communication step.
//!
//! Both are exported through the same generic layer as the vehicle models.
//! Each integrates its own state exactly over a communication step with its
//! input held (x += v·h, v −= ω²·x·h): no solver, no sub-steps. A `maxStep`
//! parameter (0: unlimited) makes a step longer than it a discarded step
//! that does not advance, so a master's rollback can be exercised.

use crate::model::{
    check_step_size, write_state_tag, Context, DefaultExperiment, GetReal, Model, SetReal, StateReader, StateWriter,
    StepOutcome, Table, Variability,
};

/// Checks `h` and the `maxStep` limit shared by both models.
fn check_step(t: f64, h: f64, max_step: f64) -> Result<Option<StepOutcome>, String> {
    check_step_size(h)?;
    if max_step > 0.0 && h > max_step * (1.0 + 1e-12) {
        return Ok(Some(StepOutcome::Discard {
            last_time: t,
            message: format!("communication step h = {h} s exceeds maxStep = {max_step} s; the step was not taken"),
        }));
    }
    Ok(None)
}

/// Reads the tag of [`write_state_tag`] (without a check of trailing bytes, as these two
/// models always did).
fn read_tag<M: Model>(r: &mut StateReader<'_>) -> Result<(), String> {
    let tag = r.str()?;
    if tag != format!("{} {}", M::IDENTIFIER, M::VERSION) {
        return Err(format!("the state is of {tag:?}, not {} {}", M::IDENTIFIER, M::VERSION));
    }
    Ok(())
}

/// The `maxStep` parameter row of both models.
fn max_step_parameter<M: Model>(t: &mut Table<M>, get: GetReal<M>, set: SetReal<M>) {
    t.real("maxStep", "Largest communication step accepted; a longer one is discarded (0: unlimited)", "s", get)
        .parameter(Variability::Fixed, 0.0, set)
        .non_negative();
}

fn check_max_step(max_step: f64) -> Result<(), String> {
    if !(max_step.is_finite() && max_step >= 0.0) {
        return Err(format!("maxStep = {max_step} s must be finite and >= 0 (0: unlimited)"));
    }
    Ok(())
}

/// x' = v: position from a velocity input.
#[derive(Clone, Debug)]
pub struct OscillatorPosition {
    x0: f64,
    max_step: f64,
    v: f64,
    x: f64,
    time: f64,
}

impl Model for OscillatorPosition {
    const IDENTIFIER: &'static str = "OscillatorPosition";
    const DESCRIPTION: &'static str =
        "Half of a split harmonic oscillator: integrates the position x' = v from the velocity input (test model)";
    const VERSION: &'static str = "1.0";

    fn new(_ctx: &Context) -> Self {
        OscillatorPosition { x0: 1.0, max_step: 0.0, v: 0.0, x: 1.0, time: 0.0 }
    }

    fn table() -> Table<Self> {
        let mut t: Table<Self> = Table::new();
        t.real("x0", "Initial position x(t0)", "m", |m: &Self, _| m.x0).parameter(
            Variability::Fixed,
            1.0,
            |m, _, v| m.x0 = v,
        );
        max_step_parameter(&mut t, |m: &Self, _| m.max_step, |m, _, v| m.max_step = v);
        t.real("v", "Velocity input, held over a communication step", "m/s", |m: &Self, _| m.v)
            .input(0.0, |m, _, v| m.v = v);
        t.real("x", "Position (the state): x += v·h per communication step", "m", |m: &Self, _| m.x).depends_on(&[]);
        t
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment { start: 0.0, stop: 1.0, step: 1e-2 }
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        check_max_step(self.max_step)?;
        if !self.x0.is_finite() {
            return Err(format!("x0 = {} m must be finite", self.x0));
        }
        self.x = self.x0;
        self.time = start_time;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, String> {
        if let Some(discard) = check_step(t, h, self.max_step)? {
            return Ok(discard);
        }
        self.x += self.v * h;
        self.time = t + h;
        Ok(StepOutcome::Done)
    }

    fn save_state(&self, w: &mut StateWriter) {
        write_state_tag::<Self>(w);
        for v in [self.x0, self.max_step, self.v, self.x, self.time] {
            w.f64(v);
        }
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        read_tag::<Self>(r)?;
        *self = OscillatorPosition { x0: r.f64()?, max_step: r.f64()?, v: r.f64()?, x: r.f64()?, time: r.f64()? };
        Ok(())
    }
}

/// v' = −ω²x: velocity from a position input.
#[derive(Clone, Debug)]
pub struct OscillatorVelocity {
    omega: f64,
    v0: f64,
    max_step: f64,
    x: f64,
    v: f64,
    time: f64,
}

impl Model for OscillatorVelocity {
    const IDENTIFIER: &'static str = "OscillatorVelocity";
    const DESCRIPTION: &'static str =
        "Half of a split harmonic oscillator: integrates the velocity v' = -omega^2 x from the position input (test model)";
    const VERSION: &'static str = "1.0";

    fn new(_ctx: &Context) -> Self {
        OscillatorVelocity { omega: 1.0, v0: 0.0, max_step: 0.0, x: 0.0, v: 0.0, time: 0.0 }
    }

    fn table() -> Table<Self> {
        let mut t: Table<Self> = Table::new();
        t.real("omega", "Angular frequency of the oscillator", "rad/s", |m: &Self, _| m.omega)
            .parameter(Variability::Fixed, 1.0, |m, _, v| m.omega = v)
            .non_negative();
        t.real("v0", "Initial velocity v(t0)", "m/s", |m: &Self, _| m.v0).parameter(
            Variability::Fixed,
            0.0,
            |m, _, v| m.v0 = v,
        );
        max_step_parameter(&mut t, |m: &Self, _| m.max_step, |m, _, v| m.max_step = v);
        t.real("x", "Position input, held over a communication step", "m", |m: &Self, _| m.x)
            .input(0.0, |m, _, v| m.x = v);
        t.real("v", "Velocity (the state): v -= omega^2·x·h per communication step", "m/s", |m: &Self, _| m.v)
            .depends_on(&[]);
        t
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment { start: 0.0, stop: 1.0, step: 1e-2 }
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        check_max_step(self.max_step)?;
        if !(self.omega.is_finite() && self.omega >= 0.0) {
            return Err(format!("omega = {} rad/s must be finite and >= 0", self.omega));
        }
        if !self.v0.is_finite() {
            return Err(format!("v0 = {} m/s must be finite", self.v0));
        }
        self.v = self.v0;
        self.time = start_time;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, String> {
        if let Some(discard) = check_step(t, h, self.max_step)? {
            return Ok(discard);
        }
        self.v -= self.omega * self.omega * self.x * h;
        self.time = t + h;
        Ok(StepOutcome::Done)
    }

    fn save_state(&self, w: &mut StateWriter) {
        write_state_tag::<Self>(w);
        for v in [self.omega, self.v0, self.max_step, self.x, self.v, self.time] {
            w.f64(v);
        }
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        read_tag::<Self>(r)?;
        *self = OscillatorVelocity {
            omega: r.f64()?,
            v0: r.f64()?,
            max_step: r.f64()?,
            x: r.f64()?,
            v: r.f64()?,
            time: r.f64()?,
        };
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_exactly_and_discards_long_steps() {
        let mut p = OscillatorPosition::new(&Context::default());
        p.initialize(0.0).unwrap();
        p.v = 2.0;
        assert_eq!(p.do_step(0.0, 0.5).unwrap(), StepOutcome::Done);
        assert_eq!(p.x, 2.0);
        p.max_step = 0.1;
        assert!(matches!(p.do_step(0.5, 0.2).unwrap(), StepOutcome::Discard { last_time, .. } if last_time == 0.5));
        assert_eq!(p.x, 2.0);
        let mut q = OscillatorVelocity::new(&Context::default());
        q.omega = 2.0;
        q.initialize(0.0).unwrap();
        q.x = 1.0;
        q.do_step(0.0, 0.25).unwrap();
        assert_eq!(q.v, -1.0);
        let mut w = StateWriter::default();
        q.save_state(&mut w);
        let mut r = OscillatorVelocity::new(&Context::default());
        r.load_state(&mut StateReader::new(&w.buf)).unwrap();
        assert_eq!((r.v, r.omega, r.x), (-1.0, 2.0, 1.0));
    }
}
