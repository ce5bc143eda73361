//! Road.fmu: the road layer of the vehicle FMUs as an FMU of its own, for other people's vehicle
//! models (docs/powertrain.md, "Road.fmu").
//!
//! Up to [`CONTACTS`] contact points, each with an input longitudinal position x_i [m]
//! (`contact[<i>].x`) and speed v_i [m/s] (`contact[<i>].v`) and a track parameter
//! (`contact[<i>].track`: left or right). The outputs are those at a position p_i on its track,
//! for a contact moving at u_i:
//!
//! ```text
//! z_i = z(p_i),   s_i = ∂z/∂x(p_i),   μ_s,i = μ_s(p_i)
//! ż_i = (z(p_i + u_i·h) − z(p_i))/h      the mean rate over the next step, of length h (the last
//!                                         step's); u_i·s_i before the first step (h unknown)
//! u_i = v_i                               (contact[<i>].useSpeed = true, the default)
//! u_i = (x_i − x_i⁻)/h                    (useSpeed = false: the finite difference from x_i⁻,
//!                                          the position held over the last step; 0 before it)
//! ```
//!
//! **What the outputs at a communication point mean.** In FMI 2.0 co-simulation the inputs set
//! before fmi2DoStep(t, h) are the values at t, which the FMU holds or extrapolates over the step,
//! and its outputs after the step are those at t + h. Road.fmu knows the contact's speed, so
//! after a step it answers at the extrapolated position; when the master sets new positions it
//! answers at them (direct feedthrough):
//!
//! ```text
//! after fmi2DoStep(t, h):   p_i = x_i + u_i·h      (outputs.extrapolate = true, the default)
//!                           p_i = x_i              (outputs.extrapolate = false: held)
//! after inputs are set:     p_i = x_i
//! ```
//!
//! Jacobi (every output read before any input is set; libcosim's fixed-step algorithm): the
//! outputs read at t_n come from the positions x(t_{n−1}) set one step earlier. Held, the road
//! lags one step, an O(h) error v·h·∂z/∂x in the height. Extrapolated, p = x(t_{n−1}) + v·h =
//! x(t_n) − ½·ẍ·h² + …: the right position to second order (exact at a constant speed; with the
//! finite-difference speed also second order for a smooth x(t)). Gauss–Seidel with the vehicle
//! stepping first (the shipped systems' order): the master sets x(t_{n+1}) before Road.fmu's step
//! [t_n, t_{n+1}], so the held position already is the one at the step's end, and extrapolating it
//! would put the road one step ahead, as wrong as Jacobi held. From inside the FMU both calling
//! sequences look the same (set x, step), so it cannot tell them apart:
//! `outputs.extrapolate = false` is for such a master.
//!
//! **The rate is the secant over the next step.** An importer that holds the height to first
//! order over its step, U(τ) = z_i + ż_i·(τ − t) (Tatra815 with `road.source = inputs`), meets
//! the road at the next communication point, U(t + h) = z(p_i + u_i·h), only with the secant.
//! The tangent u·∂z/∂x misses it by h·u·Δs wherever the slope changes within the step. An ISO
//! 8608 profile is linear between samples 1 cm apart (`road.iso.dx`), and its slope changes at
//! every sample by as much as the slope itself. At 10 m/s and 1 ms each step crosses one sample:
//! with the tangent the height at the step's end is off by up to 1 cm × Δs, which the stiff tyre
//! turns into a force error of the order of the force's whole dynamic part. At a sample the
//! tangent is also discontinuous: a position one ulp either side of a sample gets the slope of
//! one cell or of the other. The secant is continuous in x and tends to the tangent as h → 0.
//!
//! When the inputs are set again to the values held over the last step (or the FMU state is
//! restored), the step-end outputs stay.
//!
//! The road is the shared road source [`crate::road::source`]: the same `road.*` parameters, built
//! the same way and looked up with the same [`BuiltRoad::z_slope`] as inside Tatra815 and Mis2, so
//! the same settings give bit for bit the same heights and rates as Tatra815's internal road at the
//! same positions (ż = v·∂z/∂x there too). `road.source` starts at `iso8608` here; `inputs` (a road
//! given by the importer) has no meaning for a road model and is refused at initialization.

// `!(a > b)` is deliberate: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::path::PathBuf;
use std::sync::Arc;

use crate::model::{
    check_step, Context, DefaultExperiment, EnumType, Kind, Model, StateReader, StateWriter, StepOutcome, Table,
    Variability,
};
use crate::road::source::{self, BuiltRoad, HasRoad, RoadConfig};
use crate::road::Track;

/// Number of contact points.
pub const CONTACTS: usize = 8;

/// `contact[<i>].track`.
pub static TRACK: EnumType = EnumType {
    name: "Track",
    description: "Wheel track of a contact point",
    items: &[("left", "Left track"), ("right", "Right track (a one-track road answers with its only track)")],
};

// Per contact k the slots 6k … 6k+5: inputs x, v; outputs z, zdot, slope, mu.
const NX: usize = 0;
const NV: usize = 1;
const NZ: usize = 2;
const NZD: usize = 3;
const NS: usize = 4;
const NMU: usize = 5;
const PER: usize = 6;
const NSLOT: usize = PER * CONTACTS;

/// The Road model (module documentation).
#[derive(Clone, Debug)]
pub struct RoadFmu {
    road_cfg: RoadConfig,
    resource_dir: Option<PathBuf>,
    built: Option<(RoadConfig, Arc<BuiltRoad>)>,
    /// Track item (1 left, 2 right) and useSpeed of each contact.
    track: [i32; CONTACTS],
    use_speed: [bool; CONTACTS],
    /// `outputs.extrapolate`: the outputs after a step at the extrapolated positions.
    extrapolate: bool,
    io: [f64; NSLOT],
    /// The positions held over the last communication step, and its length (0 before the first).
    x_prev: [f64; CONTACTS],
    h_prev: f64,
    /// The speeds held over the last step (with `x_prev`: the inputs the step-end outputs belong to).
    v_prev: [f64; CONTACTS],
    /// The outputs at the end of the last step (z, ż, ∂z/∂x, μ_s per contact).
    end: [[f64; 4]; CONTACTS],
    time: f64,
    dirty: bool,
}

impl Default for RoadFmu {
    fn default() -> Self {
        Self::new(&Context::default())
    }
}

impl HasRoad for RoadFmu {
    fn road(&self) -> &RoadConfig {
        &self.road_cfg
    }
    fn road_mut(&mut self) -> &mut RoadConfig {
        &mut self.road_cfg
    }
    fn road_changed(&mut self) {
        self.dirty = true;
    }
}

fn track_of(item: i32) -> Track {
    if item == 2 {
        Track::Right
    } else {
        Track::Left
    }
}

impl RoadFmu {
    /// Sets a Real parameter or input by name (checked as fmi2SetReal checks it).
    pub fn set_real(&mut self, name: &str, v: f64) -> Result<(), String> {
        Self::table().set_real(self, name, v)
    }
    /// Sets an Enumeration (item name or number) or Integer parameter by name.
    pub fn set_choice(&mut self, name: &str, item: &str) -> Result<(), String> {
        Self::table().set_choice(self, name, item)
    }
    /// Sets `outputs.extrapolate`.
    pub fn set_extrapolate(&mut self, on: bool) {
        self.extrapolate = on;
    }
    /// Sets `contact[<i>].useSpeed` (i from 1).
    pub fn set_use_speed(&mut self, i: usize, on: bool) {
        self.use_speed[i - 1] = on;
    }
    /// The outputs (z, ż, ∂z/∂x, μ_s) of contact i (from 1) as they stand (module documentation).
    pub fn contact(&self, i: usize) -> [f64; 4] {
        let b = (i - 1) * PER;
        [self.io[b + NZ], self.io[b + NZD], self.io[b + NS], self.io[b + NMU]]
    }
    /// The road built at initialization.
    pub fn built_road(&self) -> Option<&Arc<BuiltRoad>> {
        self.built.as_ref().map(|(_, r)| r)
    }

    /// (z, ż, ∂z/∂x, μ_s) at position `p` on track `tr` for a contact moving at `v`: ż the mean
    /// rate over the next step of length `h` (the secant, module documentation), the tangent
    /// v·∂z/∂x while no step length is known (h = 0).
    fn at(road: &BuiltRoad, tr: Track, p: f64, v: f64, h: f64) -> [f64; 4] {
        let (z, s) = road.z_slope(tr, p);
        let zd = if h > 0.0 { (road.z(tr, p + v * h) - z) / h } else { v * s };
        [z, zd, s, road.friction_scale(p)]
    }

    fn put(&mut self, k: usize, o: [f64; 4]) {
        let b = k * PER;
        [self.io[b + NZ], self.io[b + NZD], self.io[b + NS], self.io[b + NMU]] = o;
    }

    /// The speed of contact k: its input v, or (useSpeed = false) the finite difference of its
    /// position x from the one held over the last step (0 before the first step).
    fn speed(&self, k: usize) -> f64 {
        let b = k * PER;
        if self.use_speed[k] {
            self.io[b + NV]
        } else if self.h_prev > 0.0 {
            (self.io[b + NX] - self.x_prev[k]) / self.h_prev
        } else {
            0.0
        }
    }

    /// Direct feedthrough: the outputs at the positions as set (module documentation); a contact
    /// whose inputs are those held over the last step keeps its step-end outputs.
    fn compute_outputs(&mut self) {
        let Some((_, road)) = &self.built else { return };
        let road = Arc::clone(road);
        for k in 0..CONTACTS {
            let b = k * PER;
            let (x, v) = (self.io[b + NX], self.io[b + NV]);
            let unchanged = x.to_bits() == self.x_prev[k].to_bits() && v.to_bits() == self.v_prev[k].to_bits();
            let o = if self.h_prev > 0.0 && unchanged {
                self.end[k]
            } else {
                Self::at(&road, track_of(self.track[k]), x, self.speed(k), self.h_prev)
            };
            self.put(k, o);
        }
    }

    /// The outputs at the end of the step [t, t + h] from the inputs held over it (module
    /// documentation); remembers those inputs for the next finite difference.
    fn step_outputs(&mut self, h: f64) {
        let Some((_, road)) = &self.built else { return };
        let road = Arc::clone(road);
        for k in 0..CONTACTS {
            let b = k * PER;
            let (x, v) = (self.io[b + NX], self.io[b + NV]);
            let u = self.speed(k);
            let p = if self.extrapolate { x + u * h } else { x };
            let o = Self::at(&road, track_of(self.track[k]), p, u, h);
            self.end[k] = o;
            self.put(k, o);
            self.x_prev[k] = x;
            self.v_prev[k] = v;
        }
        self.h_prev = h;
    }
}

impl Model for RoadFmu {
    const IDENTIFIER: &'static str = "Road";
    const DESCRIPTION: &'static str = "Road layer for other vehicle models: heights, rates, slopes and friction scale under up to 8 contact points (ISO 8608, deterministic surfaces, measured files)";
    const VERSION: &'static str = "1.0";

    fn new(ctx: &Context) -> Self {
        let road_cfg = RoadConfig { source: 2, ..RoadConfig::default() };
        RoadFmu {
            road_cfg,
            resource_dir: ctx.resource_dir.clone(),
            built: None,
            track: std::array::from_fn(|k| if k % 2 == 0 { 1 } else { 2 }),
            use_speed: [true; CONTACTS],
            extrapolate: true,
            io: [0.0; NSLOT],
            x_prev: [0.0; CONTACTS],
            h_prev: 0.0,
            v_prev: [0.0; CONTACTS],
            end: [[0.0; 4]; CONTACTS],
            time: 0.0,
            dirty: true,
        }
    }

    fn table() -> Table<Self> {
        let mut t: Table<Self> = Table::new();
        source::add_parameters(&mut t);
        // The road source starts at iso8608 (inputs has no meaning for a road model).
        if let Some(v) = t.vars.iter_mut().find(|v| v.name == "road.source") {
            if let Kind::Enumeration { start, .. } = &mut v.kind {
                *start = Some(2);
            }
            v.description =
                "Source of the road (iso8608, surface or file; inputs is refused: Road.fmu is the road)".into();
        }
        for k in 0..CONTACTS {
            let i = k + 1;
            t.enumeration(
                format!("contact[{i}].track"),
                format!("Wheel track of contact point {i}"),
                &TRACK,
                |m: &Self, k| m.track[k],
            )
            .parameter(Variability::Fixed)
            .start_int(if k % 2 == 0 { 1 } else { 2 }, |m, k, v| {
                m.track[k] = v;
                m.dirty = true;
            })
            .arg(k);
            t.boolean(
                format!("contact[{i}].useSpeed"),
                format!("Speed of contact point {i} from its input contact[{i}].v; false: the finite difference of x over the last communication step"),
                |m: &Self, k| m.use_speed[k],
            )
            .parameter(Variability::Fixed)
            .start_bool(true, |m, k, v| {
                m.use_speed[k] = v;
                m.dirty = true;
            })
            .arg(k);
        }
        for k in 0..CONTACTS {
            let i = k + 1;
            let b = k * PER;
            t.real_slot(
                format!("contact[{i}].x"),
                format!("Longitudinal position x of contact point {i} along the road"),
                "m",
                b + NX,
            )
            .input_slot(0.0);
            t.real_slot(
                format!("contact[{i}].v"),
                format!(
                    "Speed dx/dt of contact point {i} (used when contact[{i}].useSpeed; extrapolates x over a step)"
                ),
                "m/s",
                b + NV,
            )
            .input_slot(0.0)
            .display_unit("km/h");
        }
        for k in 0..CONTACTS {
            let i = k + 1;
            let b = k * PER;
            let (x, v) = (format!("contact[{i}].x"), format!("contact[{i}].v"));
            t.real_slot(format!("contact[{i}].z"), format!("Road height z under contact point {i}"), "m", b + NZ)
                .depends_on(&[&x]);
            t.real_slot(
                format!("contact[{i}].zdot"),
                format!("Rate dz/dt of the road under contact point {i}: the mean over the next step, (z(x + v*h) - z(x))/h"),
                "m/s",
                b + NZD,
            )
            .depends_on(&[&x, &v]);
            t.real_slot(
                format!("contact[{i}].slope"),
                format!("Road slope dz/dx under contact point {i}"),
                "1",
                b + NS,
            )
            .depends_on(&[&x]);
            t.real_slot(
                format!("contact[{i}].frictionScale"),
                format!("Surface friction factor mu_s under contact point {i}"),
                "1",
                b + NMU,
            )
            .depends_on(&[&x]);
        }
        t.boolean(
            "outputs.extrapolate",
            "Outputs at the end of a step at the positions extrapolated with the speed, x + v*h (FMI's reading of inputs set at the step's start: a Jacobi master, libcosim's); false: at the held positions (a Gauss-Seidel master that sets the positions of the step's end before Road's step)",
            |m: &Self, _| m.extrapolate,
        )
        .parameter(Variability::Fixed)
        .start_bool(true, |m, _, v| {
            m.extrapolate = v;
            m.dirty = true;
        });
        t
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment { start: 0.0, stop: 1.0, step: 1e-3 }
    }

    fn documentation() -> &'static str {
        "The road of the vehicle FMUs as an FMU: for up to 8 contact points (longitudinal position and speed in, \
         track a parameter) it gives the road height, its rate along the road (slope times speed, or the finite \
         difference of the position), the slope and the surface friction factor. The road.* parameters are those of \
         Tatra815 and Mis2 (ISO 8608 random profile, deterministic surfaces, measured CSV or OpenCRG files), so the \
         same settings give the same road. See docs/powertrain.md."
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        if !self.road_cfg.is_internal() {
            return Err(
                "road.source = inputs: Road.fmu is the road and has no road inputs; choose iso8608, surface or file"
                    .into(),
            );
        }
        if let Some(k) = self.track.iter().position(|v| !TRACK.contains(*v)) {
            return Err(format!("contact[{}].track = {} is not an item of Track", k + 1, self.track[k]));
        }
        let stale = self.built.as_ref().is_none_or(|(c, _)| *c != self.road_cfg);
        if stale {
            let road = self.road_cfg.build(self.resource_dir.as_deref())?.ok_or("road.source builds no road")?;
            self.built = Some((self.road_cfg.clone(), road));
        }
        self.time = start_time;
        self.h_prev = 0.0;
        self.dirty = false;
        self.compute_outputs();
        Ok(())
    }

    fn update_outputs(&mut self) {
        self.compute_outputs();
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, String> {
        check_step(self.dirty, h)?;
        // The road has no dynamic state: the outputs at t + h from the inputs held over the step
        // (extrapolated, module documentation); the step remembers those inputs.
        self.step_outputs(h);
        self.time = t + h;
        Ok(StepOutcome::Done)
    }

    fn save_state(&self, w: &mut StateWriter) {
        crate::model::write_state_tag::<Self>(w);
        self.road_cfg.save(w);
        w.option(self.built.as_ref().map(|(c, _)| c), |w, c| c.save(w));
        w.i32s_fixed(&self.track);
        w.bools(&self.use_speed);
        w.bool(self.extrapolate);
        w.f64s(&self.io);
        w.f64s(&self.x_prev);
        w.f64(self.h_prev);
        w.f64s(&self.v_prev);
        w.f64s(self.end.as_flattened());
        w.f64(self.time);
        w.bool(self.dirty);
    }

    /// The built road is not serialized: it is rebuilt (deterministically, bit for bit) from the
    /// configuration it was built from, unless this instance already holds it.
    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        crate::model::read_state_tag::<Self>(r)?;
        let mut m = self.clone();
        m.road_cfg.load(r)?;
        let built_cfg = r.option(|r| {
            let mut c = RoadConfig::default();
            c.load(r).map(|()| c)
        })?;
        r.i32s_fixed_into(&mut m.track)?;
        r.bools_into(&mut m.use_speed)?;
        m.extrapolate = r.bool()?;
        r.f64s_into(&mut m.io)?;
        r.f64s_into(&mut m.x_prev)?;
        m.h_prev = r.f64()?;
        r.f64s_into(&mut m.v_prev)?;
        r.f64s_into(m.end.as_flattened_mut())?;
        m.time = r.f64()?;
        m.dirty = r.bool()?;
        r.finish()?;
        m.built = match built_cfg {
            None => None,
            Some(c) => match &self.built {
                Some((have, road)) if *have == c => Some((c, Arc::clone(road))),
                _ => {
                    let road = c
                        .build(m.resource_dir.as_deref())
                        .map_err(|e| format!("serialized state: {e}"))?
                        .ok_or("serialized state: a built road with road.source = inputs")?;
                    Some((c, road))
                }
            },
        };
        *self = m;
        Ok(())
    }

    crate::model::slots_in!(io);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::tatra815::{Tatra815, TYRE_TRACK};

    /// Tatra815 on its internal class-C road and Road.fmu with the same road.* settings, at the
    /// tyres' positions: the same heights and rates, bit for bit.
    #[test]
    #[allow(clippy::needless_range_loop)] // j indexes the positions, the heights and the tracks together
    fn heights_and_rates_at_tatras_tyres_equal_tatras_internal_road_bit_for_bit() {
        let mut tatra = Tatra815::default();
        let mut road = RoadFmu::default();
        for (name, item) in [("road.source", "iso8608"), ("road.iso.class", "C"), ("road.iso.seed", "7")] {
            Tatra815::table().set_choice(&mut tatra, name, item).unwrap();
            road.set_choice(name, item).unwrap();
        }
        Tatra815::table().set_real(&mut tatra, "road.iso.length", 204.8).unwrap();
        road.set_real("road.iso.length", 204.8).unwrap();
        for (j, tr) in TYRE_TRACK.iter().enumerate() {
            road.set_choice(&format!("contact[{}].track", j + 1), if *tr == Track::Left { "left" } else { "right" })
                .unwrap();
        }
        tatra.set_speed(12.5);
        tatra.initialize(0.0).unwrap();
        road.initialize(0.0).unwrap();
        let mut checked = 0;
        for k in 0..2000 {
            if k % 50 == 0 {
                let x = tatra.tyre_positions();
                for j in 0..6 {
                    road.set_real(&format!("contact[{}].x", j + 1), x[j]).unwrap();
                    road.set_real(&format!("contact[{}].v", j + 1), 12.5).unwrap();
                }
                road.update_outputs();
                let want = tatra.road_under_tyres();
                let built = tatra.built_road().unwrap();
                for j in 0..6 {
                    let [z, zd, s, mu] = road.contact(j + 1);
                    assert_eq!(z.to_bits(), want[j].to_bits(), "tyre {j} at x = {}", x[j]);
                    let (_, slope) = built.z_slope(TYRE_TRACK[j], x[j]);
                    assert_eq!(zd.to_bits(), (12.5 * slope).to_bits());
                    assert_eq!((s.to_bits(), mu), (slope.to_bits(), 1.0));
                    checked += 1;
                }
            }
            tatra.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        assert_eq!(checked, 240);
        assert!(tatra.tyre_positions()[0] > 24.0, "the truck moved over the road");
    }

    /// The outputs after a step are those at the position extrapolated with the speed; the rate is
    /// the secant over the next step, so a first-order hold z + ż·h meets the road there; new
    /// positions are answered at once (feedthrough), the held ones give back the step-end outputs;
    /// `outputs.extrapolate = false` holds the positions.
    #[test]
    fn extrapolated_outputs_at_the_end_of_a_step_and_the_secant_rate() {
        let (v, h) = (10.0, 1e-3);
        let mut r = RoadFmu::default();
        r.initialize(0.0).unwrap();
        let road = r.built_road().unwrap().clone();
        let z = |x: f64| road.z(Track::Left, x);
        let x0 = 3.004;
        r.set_real("contact[1].x", x0).unwrap();
        r.set_real("contact[1].v", v).unwrap();
        r.update_outputs();
        let (_, s0) = road.z_slope(Track::Left, x0);
        assert_eq!(r.contact(1)[..3], [z(x0), v * s0, s0], "before the first step: the tangent");
        r.do_step(0.0, h).unwrap();
        let p = x0 + v * h;
        let [zp, zdp, sp, _] = r.contact(1);
        assert_eq!((zp, sp), (z(p), road.z_slope(Track::Left, p).1), "at x + v·h");
        assert_eq!(zdp, (z(p + v * h) - z(p)) / h, "the secant over the next step");
        assert!((zp + zdp * h - z(p + v * h)).abs() < 1e-15, "the first-order hold meets the road");
        assert!((zp - z(x0)).abs() > 1e-5, "the road moved under the contact in one step");
        // Jacobi at a constant speed: the step-end outputs from x(t_0) are the feedthrough at x(t_1).
        let mut g = r.clone();
        g.set_real("contact[1].x", x0 + v * h).unwrap();
        g.update_outputs();
        assert_eq!(g.contact(1), r.contact(1));
        // New positions are answered at once; the held ones give back the step-end outputs.
        r.set_real("contact[1].x", 3.5).unwrap();
        r.update_outputs();
        assert_eq!(r.contact(1)[0], z(3.5));
        r.set_real("contact[1].x", x0).unwrap();
        r.update_outputs();
        assert_eq!(r.contact(1), [zp, zdp, sp, 1.0]);
        // Held (a Gauss–Seidel master that sets the end positions before the step).
        let mut held = RoadFmu::default();
        held.set_extrapolate(false);
        held.initialize(0.0).unwrap();
        held.set_real("contact[1].x", x0).unwrap();
        held.set_real("contact[1].v", v).unwrap();
        held.do_step(0.0, h).unwrap();
        assert_eq!(held.contact(1)[..2], [z(x0), (z(x0 + v * h) - z(x0)) / h]);
    }

    /// useSpeed = false: the speed is the finite difference of the positions, 0 before the first
    /// step (so nothing is extrapolated then); after it the positions are extrapolated with it.
    #[test]
    fn the_finite_difference_rate_and_the_refused_inputs_source() {
        let h = 0.01;
        let mut r = RoadFmu::default();
        r.set_use_speed(1, false);
        r.initialize(0.0).unwrap();
        let road = r.built_road().unwrap().clone();
        let z = |x: f64| road.z(Track::Left, x);
        r.set_real("contact[1].x", 3.0).unwrap();
        r.set_real("contact[1].v", 99.0).unwrap();
        r.update_outputs();
        assert_eq!(r.contact(1)[..2], [z(3.0), 0.0], "no speed before the first step (v is not used)");
        r.do_step(0.0, h).unwrap();
        assert_eq!(r.contact(1)[..2], [z(3.0), 0.0], "nothing to extrapolate with yet");
        r.set_real("contact[1].x", 3.1).unwrap();
        r.update_outputs();
        let u = (3.1 - 3.0) / h;
        assert_eq!(r.contact(1)[..2], [z(3.1), (z(3.1 + u * h) - z(3.1)) / h]);
        r.do_step(h, h).unwrap();
        let p = 3.1 + u * h;
        assert_eq!(r.contact(1)[..2], [z(p), (z(p + u * h) - z(p)) / h], "extrapolated with Δx/h");
        assert!((p - 3.2).abs() < 1e-12);
        assert!(r.contact(1)[1].abs() > 1e-4, "a rough road moves: {}", r.contact(1)[1]);
        r.set_choice("road.source", "inputs").unwrap();
        assert!(r.initialize(0.0).unwrap_err().contains("road.source = inputs"));
    }

    #[test]
    fn state_round_trip_rebuilds_the_same_road() {
        let mut a = RoadFmu::default();
        a.set_use_speed(2, false);
        a.initialize(0.0).unwrap();
        a.set_real("contact[2].x", 1.0).unwrap();
        a.do_step(0.0, 0.01).unwrap();
        let mut w = StateWriter::default();
        a.save_state(&mut w);
        let mut b = RoadFmu::default();
        b.load_state(&mut StateReader::new(&w.buf)).unwrap();
        for m in [&mut a, &mut b] {
            m.set_real("contact[2].x", 1.2).unwrap();
            m.update_outputs();
        }
        assert_eq!(a.contact(2).map(f64::to_bits), b.contact(2).map(f64::to_bits));
    }
}
