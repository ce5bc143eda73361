//! Type erasure between a concrete [`Model`] and the export layer: one
//! object-safe trait, implemented once for every model through its variable
//! table, so the extern "C" functions are not generic and adding a model
//! touches nothing here.

use std::sync::Arc;

use super::state::State;

use crate::model::{
    BaseType, Causality, Context, Kind, Model, StateReader, StateWriter, StepOutcome, Table, Variability,
};

/// What the instance layer needs to know of a variable to police get/set.
#[derive(Clone, Copy, Debug)]
pub struct VarInfo<'a> {
    pub name: &'a str,
    pub base: BaseType,
    pub causality: Causality,
    pub variability: Variability,
}

/// When a variable may be set (FMI 2.0 §4.2.4): before initialization ends
/// every parameter and input; while stepping only inputs and tunable
/// parameters. `state` names the instance's state for messages.
#[derive(Clone, Copy, Debug)]
pub struct SetPhase {
    pub stepping: bool,
    pub state: State,
}

macro_rules! batch_set {
    ($name:ident, $one:ident, $t:ty) => {
        /// Sets several values in one call, all or nothing: every value is
        /// checked (settable now, in range) before any is stored. Returns
        /// whether a tunable parameter changed. One virtual call per fmi2
        /// call: the loop runs in the model's own monomorphized code.
        fn $name(&mut self, vrs: &[u32], vals: &[$t], phase: SetPhase) -> Result<bool, String> {
            let mut tunable = false;
            for (vr, v) in vrs.iter().zip(vals.iter()) {
                tunable |= self.check_settable(*vr, phase)?;
                self.$one(*vr, *v, false)?;
            }
            for (vr, v) in vrs.iter().zip(vals.iter()) {
                self.$one(*vr, *v, true)?;
            }
            Ok(tunable)
        }
    };
}

macro_rules! batch_get {
    ($name:ident, $one:ident, $t:ty) => {
        /// Reads several values in one virtual call.
        fn $name(&self, vrs: &[u32], out: &mut [$t]) -> Result<(), String> {
            for (vr, o) in vrs.iter().zip(out.iter_mut()) {
                *o = self.$one(*vr)?;
            }
            Ok(())
        }
    };
}

/// A model behind a vtable.
pub trait ErasedModel: Send {
    fn identifier(&self) -> &'static str;
    fn version(&self) -> &'static str;
    fn var_info(&self, vr: u32) -> Option<VarInfo<'_>>;
    fn get_real(&self, vr: u32) -> Result<f64, String>;
    fn get_integer(&self, vr: u32) -> Result<i32, String>;
    fn get_boolean(&self, vr: u32) -> Result<bool, String>;
    fn get_string(&self, vr: u32) -> Result<String, String>;
    /// Checks `v` for `vr`, and stores it when `commit` (a check-only pass
    /// lets a multi-value set be all or nothing without copying the model).
    fn set_real(&mut self, vr: u32, v: f64, commit: bool) -> Result<(), String>;
    fn set_integer(&mut self, vr: u32, v: i32, commit: bool) -> Result<(), String>;
    fn set_boolean(&mut self, vr: u32, v: bool, commit: bool) -> Result<(), String>;
    fn set_string(&mut self, vr: u32, v: &str, commit: bool) -> Result<(), String>;
    fn initialize(&mut self, t0: f64) -> Result<(), String>;
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>);
    fn tunable_changed(&mut self) -> Result<(), String>;
    fn update_outputs(&mut self);
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, String>;
    fn take_warning(&mut self) -> Option<String>;
    fn reset(&mut self, ctx: &Context);
    fn clone_box(&self) -> Box<dyn ErasedModel>;
    fn save_state(&self, w: &mut StateWriter);
    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), String>;

    /// Whether `vr` may be set in `phase`; Ok(true) for a tunable parameter.
    fn check_settable(&self, vr: u32, phase: SetPhase) -> Result<bool, String> {
        let info = self.var_info(vr).ok_or_else(|| format!("unknown value reference {vr}"))?;
        let ok = if phase.stepping {
            info.causality == Causality::Input
                || (info.causality == Causality::Parameter && info.variability == Variability::Tunable)
        } else {
            matches!(info.causality, Causality::Parameter | Causality::Input)
                && info.variability != Variability::Constant
        };
        if ok {
            Ok(phase.stepping && info.causality == Causality::Parameter)
        } else {
            Err(format!(
                "variable \"{}\" (vr {vr}, causality {}, variability {}) cannot be set in state {}",
                info.name,
                info.causality.as_str(),
                info.variability.as_str(),
                phase.state.name()
            ))
        }
    }
    batch_set!(set_reals, set_real, f64);
    batch_set!(set_integers, set_integer, i32);
    batch_set!(set_booleans, set_boolean, bool);
    /// Reads several Reals in one virtual call (`&mut`: it plans the list,
    /// see `Plans`).
    fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String>;
    /// The hot path of fmi2SetReal: if `vrs` is a planned list (an earlier
    /// `set_reals` of it) and every value is accepted, stores them and
    /// returns true; otherwise stores nothing and returns false (the caller
    /// then takes `set_reals`, which reports what is wrong). `vals` has the
    /// length of `vrs`.
    fn set_reals_planned(&mut self, vrs: &[u32], vals: &[f64]) -> bool;
    /// The hot path of fmi2GetReal: reads a planned list, or returns false.
    fn get_reals_planned(&mut self, vrs: &[u32], out: &mut [f64]) -> bool;
    batch_get!(get_integers, get_integer, i32);
    batch_get!(get_booleans, get_boolean, bool);
}

/// A concrete model with its (shared, immutable) variable table.
pub struct Erased<M: Model> {
    model: M,
    table: Arc<Table<M>>,
    /// The Real rows of the table in a compact form for the hot path of
    /// fmi2SetReal/fmi2GetReal (derived from `table`, indexed by vr).
    fast: Arc<[FastReal<M>]>,
    /// The value-reference lists of the last fmi2SetReal/fmi2GetReal calls
    /// that named only slot-backed variables, resolved (see [`Plans`]).
    set_plans: Plans,
    get_plans: Plans,
}

/// A list of value references resolved once: the slot of each variable
/// and the values it accepts. Importers pass the same list every step
/// (fmpy, the bundled master and every co-simulation master built around a
/// fixed connection set do), so after the first call a fmi2SetReal or
/// fmi2GetReal of slot-backed variables costs a comparison of the list, a
/// range test per value and a copy — one `memcpy` when the slots are
/// consecutive, as a model's hot inputs and outputs usually are.
struct Plan {
    vrs: Box<[u32]>,
    slots: Box<[u32]>,
    /// `[lo, hi]` accepted by fmi2SetReal per value (as [`FastReal::accept`];
    /// the same in both phases: only inputs are slot-backed and settable).
    lo: Box<[f64]>,
    hi: Box<[f64]>,
    /// The first slot, when the slots are `first, first + 1, …`.
    run: Option<usize>,
}

impl Plan {
    /// Whether every value is accepted (no early exit: the loop vectorizes).
    #[inline]
    fn accepts(&self, vals: &[f64]) -> bool {
        let mut ok = self.lo.len() == vals.len();
        for ((lo, hi), x) in self.lo.iter().zip(self.hi.iter()).zip(vals) {
            ok &= (*lo <= *x) & (*x <= *hi);
        }
        ok
    }
}

/// The longest value-reference list that is planned.
pub const PLAN_MAX_LEN: usize = 256;

/// The few most recently used plans (most recent first).
#[derive(Default)]
struct Plans(Vec<Plan>);

impl Plans {
    /// Plans kept per direction, and the longest list planned.
    const KEEP: usize = 4;
    const MAX_LEN: usize = PLAN_MAX_LEN;

    /// The plan of `vrs`, if it has one.
    #[inline]
    fn find(&self, vrs: &[u32]) -> Option<&Plan> {
        // Element by element, not `==` on the slices: that is a call of libc's memcmp, ≈ 20
        // instructions a step for the one- to six-value lists of a co-simulation step.
        self.0.iter().find(|p| p.vrs.len() == vrs.len() && p.vrs.iter().zip(vrs).all(|(a, b)| a == b))
    }
    /// Resolves `vrs` if every one is a slot-backed Real of `fast` that
    /// accepts the same values in both phases.
    #[cold]
    fn learn<M>(&mut self, fast: &[FastReal<M>], n_slots: usize, vrs: &[u32]) {
        if vrs.is_empty() || vrs.len() > Self::MAX_LEN {
            return;
        }
        let rows: Option<Vec<&FastReal<M>>> = vrs
            .iter()
            .map(|&vr| {
                let f = fast.get(vr as usize)?;
                let same = f.accept[0].iter().zip(&f.accept[1]).all(|(a, b)| a.to_bits() == b.to_bits());
                (f.slot && same && f.arg < n_slots.min(u32::MAX as usize)).then_some(f)
            })
            .collect();
        let Some(rows) = rows else { return };
        let first = rows[0].arg;
        let plan = Plan {
            vrs: vrs.into(),
            slots: rows.iter().map(|f| f.arg as u32).collect(),
            lo: rows.iter().map(|f| f.accept[1][0]).collect(),
            hi: rows.iter().map(|f| f.accept[1][1]).collect(),
            run: rows.iter().enumerate().all(|(i, f)| f.arg == first + i).then_some(first),
        };
        self.0.truncate(Self::KEEP - 1);
        self.0.insert(0, plan);
    }
}

/// What fmi2SetReal/fmi2GetReal need of a Real variable, without the
/// strings and enum matching of the full row.
struct FastReal<M> {
    get: Option<crate::model::GetReal<M>>,
    /// The setter; a no-op for rows that cannot be set (never called for
    /// them: their `accept` range is empty).
    set: crate::model::SetReal<M>,
    arg: usize,
    /// The value is `slots()[arg]` of the model (its accessors are
    /// `slot_get`/`slot_set`): such rows can be planned.
    slot: bool,
    /// `[lo, hi]` of the values accepted [before initialization ends, while
    /// stepping]: the variable's range (min and max inclusive, as in the
    /// XML) narrowed to finite numbers, NaN when the variable cannot
    /// be set in that phase. So one test `lo <= x && x <= hi` checks that the
    /// variable is settable, the value finite and in range (NaN fails it).
    accept: [[f64; 2]; 2],
    /// A tunable parameter (setting it while stepping re-derives the model).
    tunable_parameter: bool,
}

fn no_set<M>(_: &mut M, _: usize, _: f64) {}

impl<M> FastReal<M> {
    fn of(v: &crate::model::VarDef<M>) -> FastReal<M> {
        let stepping = SetPhase { stepping: true, state: State::StepComplete };
        match &v.kind {
            Kind::Real { get, set, min, max, slot, .. } => {
                let lo = min.unwrap_or(f64::NEG_INFINITY).max(f64::MIN);
                let hi = max.unwrap_or(f64::INFINITY).min(f64::MAX);
                let accept = |stepping| match (set, settable_now(v, SetPhase { stepping, state: State::StepComplete }))
                {
                    (Some(_), Some(_)) => [lo, hi],
                    _ => [f64::NAN; 2],
                };
                FastReal {
                    get: Some(*get),
                    set: set.unwrap_or(no_set),
                    arg: v.arg,
                    slot: *slot,
                    accept: [accept(false), accept(true)],
                    tunable_parameter: settable_now(v, stepping) == Some(true),
                }
            }
            _ => FastReal {
                get: None,
                set: no_set,
                arg: 0,
                slot: false,
                accept: [[f64::NAN; 2]; 2],
                tunable_parameter: false,
            },
        }
    }
}

/// The settability rule of [`ErasedModel::check_settable`] on a table row;
/// Some(tunable parameter?) when settable.
#[inline]
fn settable_now<M>(v: &crate::model::VarDef<M>, phase: SetPhase) -> Option<bool> {
    let ok = if phase.stepping {
        v.causality == Causality::Input
            || (v.causality == Causality::Parameter && v.variability == Variability::Tunable)
    } else {
        matches!(v.causality, Causality::Parameter | Causality::Input) && v.variability != Variability::Constant
    };
    ok.then_some(phase.stepping && v.causality == Causality::Parameter)
}

impl<M: Model> Erased<M> {
    pub fn boxed(ctx: &Context) -> Box<dyn ErasedModel> {
        let table = M::table();
        let fast: Arc<[FastReal<M>]> = table.vars.iter().map(FastReal::of).collect();
        Box::new(Erased {
            model: M::new(ctx),
            table: Arc::new(table),
            fast,
            set_plans: Plans::default(),
            get_plans: Plans::default(),
        })
    }
    /// fmi2SetReal's full path: one compact-table lookup and one range test
    /// per value to check, one lookup and the setter to store; the detailed
    /// message is built only when a value fails (by the per-value path, out
    /// of line). Plans the list for the hot path when it can.
    fn set_reals_checked(&mut self, vrs: &[u32], vals: &[f64], phase: SetPhase) -> Result<bool, String> {
        let p = phase.stepping as usize;
        if self.set_plans.find(vrs).is_none() {
            self.set_plans.learn(&self.fast, self.model.slots().len(), vrs);
        }
        let mut tunable = false;
        for (vr, &x) in vrs.iter().zip(vals) {
            match self.fast.get(*vr as usize) {
                Some(f) if f.accept[p][0] <= x && x <= f.accept[p][1] => tunable |= f.tunable_parameter,
                _ => return Err(self.refusal(vrs, vals, phase)),
            }
        }
        let Erased { model, fast, .. } = self;
        for (vr, &x) in vrs.iter().zip(vals) {
            let f = &fast[*vr as usize];
            (f.set)(model, f.arg, x); // slot rows: `slot_set`
        }
        Ok(tunable && phase.stepping)
    }
    /// fmi2GetReal's full path (plans the list for the hot path when it can).
    fn get_reals_checked(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        if self.get_plans.find(vrs).is_none() {
            self.get_plans.learn(&self.fast, self.model.slots().len(), vrs);
        }
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            match self.fast.get(*vr as usize) {
                Some(FastReal { get: Some(get), arg, .. }) => *o = get(&self.model, *arg),
                _ => return Err(self.get_real(*vr).err().unwrap_or_default()),
            }
        }
        Ok(())
    }
    /// The message for the first value of a set that the fast path refused
    /// (the per-value path names the variable, the value and the rule).
    #[cold]
    #[inline(never)]
    fn refusal(&mut self, vrs: &[u32], vals: &[f64], phase: SetPhase) -> String {
        for (vr, x) in vrs.iter().zip(vals) {
            if let Err(e) = self.check_settable(*vr, phase).and_then(|_| self.set_real(*vr, *x, false)) {
                return e;
            }
        }
        "a value was refused".into() // not reached: the fast and the detailed rules agree
    }
    fn var(&self, vr: u32) -> Result<&crate::model::VarDef<M>, String> {
        self.table
            .vars
            .get(vr as usize)
            .ok_or_else(|| format!("unknown value reference {vr} (this model has 0..{})", self.table.len()))
    }
}

fn wrong_type(name: &str, vr: u32, is: BaseType, want: &str) -> String {
    format!("variable \"{name}\" (vr {vr}) is of type {}, not {want}", is.as_str())
}

impl<M: Model> ErasedModel for Erased<M> {
    fn identifier(&self) -> &'static str {
        M::IDENTIFIER
    }
    fn version(&self) -> &'static str {
        M::VERSION
    }
    fn var_info(&self, vr: u32) -> Option<VarInfo<'_>> {
        self.table.vars.get(vr as usize).map(|v| VarInfo {
            name: &v.name,
            base: v.base_type(),
            causality: v.causality,
            variability: v.variability,
        })
    }
    fn get_real(&self, vr: u32) -> Result<f64, String> {
        let v = self.var(vr)?;
        match v.kind {
            Kind::Real { get, .. } => Ok(get(&self.model, v.arg)),
            _ => Err(wrong_type(&v.name, vr, v.base_type(), "Real")),
        }
    }
    fn get_integer(&self, vr: u32) -> Result<i32, String> {
        let v = self.var(vr)?;
        match v.kind {
            Kind::Integer { get, .. } | Kind::Enumeration { get, .. } => Ok(get(&self.model, v.arg)),
            _ => Err(wrong_type(&v.name, vr, v.base_type(), "Integer or Enumeration")),
        }
    }
    fn get_boolean(&self, vr: u32) -> Result<bool, String> {
        let v = self.var(vr)?;
        match v.kind {
            Kind::Boolean { get, .. } => Ok(get(&self.model, v.arg)),
            _ => Err(wrong_type(&v.name, vr, v.base_type(), "Boolean")),
        }
    }
    fn get_string(&self, vr: u32) -> Result<String, String> {
        let v = self.var(vr)?;
        match v.kind {
            Kind::Str { get, .. } => Ok(get(&self.model, v.arg)),
            _ => Err(wrong_type(&v.name, vr, v.base_type(), "String")),
        }
    }
    /// A range test per value, then a copy into the slots.
    fn set_reals_planned(&mut self, vrs: &[u32], vals: &[f64]) -> bool {
        let Some(plan) = self.set_plans.find(vrs) else { return false };
        if !plan.accepts(vals) {
            return false;
        }
        let slots = self.model.slots_mut();
        match plan.run.and_then(|a| slots.get_mut(a..a + vals.len())) {
            Some(run) => run.copy_from_slice(vals),
            None => {
                for (&s, &x) in plan.slots.iter().zip(vals) {
                    if let Some(d) = slots.get_mut(s as usize) {
                        *d = x; // planned: always in range
                    }
                }
            }
        }
        true
    }
    fn get_reals_planned(&mut self, vrs: &[u32], out: &mut [f64]) -> bool {
        let Some(plan) = self.get_plans.find(vrs) else { return false };
        let slots = self.model.slots();
        match plan.run.and_then(|a| slots.get(a..a + out.len())) {
            // One value (a master recording one output): a move, not a call of memcpy.
            Some([x]) if out.len() == 1 => out[0] = *x,
            Some(run) => out.copy_from_slice(run),
            None => {
                for (&s, o) in plan.slots.iter().zip(out.iter_mut()) {
                    *o = slots.get(s as usize).copied().unwrap_or(f64::NAN); // planned: always in range
                }
            }
        }
        true
    }
    fn set_reals(&mut self, vrs: &[u32], vals: &[f64], phase: SetPhase) -> Result<bool, String> {
        self.set_reals_checked(vrs, vals, phase)
    }
    fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        self.get_reals_checked(vrs, out)
    }
    fn set_real(&mut self, vr: u32, x: f64, commit: bool) -> Result<(), String> {
        let Erased { model, table, .. } = self;
        let v = table.vars.get(vr as usize).ok_or_else(|| format!("unknown value reference {vr}"))?;
        match v.kind {
            Kind::Real { set: Some(set), min, max, unit, .. } => {
                let name = &v.name;
                if !x.is_finite() {
                    return Err(format!("value {x} for \"{name}\" (vr {vr}) is not a finite number"));
                }
                if let Some(lo) = min {
                    if x < lo {
                        return Err(format!(
                            "value {x} {unit} for \"{name}\" (vr {vr}) is out of range: it must be >= {lo} {unit}"
                        ));
                    }
                }
                if let Some(hi) = max {
                    if x > hi {
                        return Err(format!(
                            "value {x} {unit} for \"{name}\" (vr {vr}) is out of range: it must be <= {hi} {unit}"
                        ));
                    }
                }
                if commit {
                    set(model, v.arg, x);
                }
                Ok(())
            }
            Kind::Real { set: None, .. } => Err(format!("variable \"{}\" (vr {vr}) cannot be set", v.name)),
            _ => Err(wrong_type(&v.name, vr, v.base_type(), "Real")),
        }
    }
    fn set_integer(&mut self, vr: u32, x: i32, commit: bool) -> Result<(), String> {
        let Erased { model, table, .. } = self;
        let v = table.vars.get(vr as usize).ok_or_else(|| format!("unknown value reference {vr}"))?;
        match v.kind {
            Kind::Integer { set: Some(set), min, max, .. } => {
                if min.is_some_and(|lo| x < lo) || max.is_some_and(|hi| x > hi) {
                    return Err(format!(
                        "value {x} for \"{}\" (vr {vr}) is out of range [{}, {}]",
                        v.name,
                        min.map_or("-inf".into(), |m| m.to_string()),
                        max.map_or("inf".into(), |m| m.to_string())
                    ));
                }
                if commit {
                    set(model, v.arg, x);
                }
                Ok(())
            }
            Kind::Enumeration { set: Some(set), ty, .. } => {
                if !ty.contains(x) {
                    let items: Vec<String> =
                        ty.items.iter().enumerate().map(|(k, (n, _))| format!("{}={n}", k + 1)).collect();
                    return Err(format!(
                        "value {x} for \"{}\" (vr {vr}) is not an item of {} ({})",
                        v.name,
                        ty.name,
                        items.join(", ")
                    ));
                }
                if commit {
                    set(model, v.arg, x);
                }
                Ok(())
            }
            Kind::Integer { set: None, .. } | Kind::Enumeration { set: None, .. } => {
                Err(format!("variable \"{}\" (vr {vr}) cannot be set", v.name))
            }
            _ => Err(wrong_type(&v.name, vr, v.base_type(), "Integer or Enumeration")),
        }
    }
    fn set_boolean(&mut self, vr: u32, x: bool, commit: bool) -> Result<(), String> {
        let Erased { model, table, .. } = self;
        let v = table.vars.get(vr as usize).ok_or_else(|| format!("unknown value reference {vr}"))?;
        match v.kind {
            Kind::Boolean { set: Some(set), .. } => {
                if commit {
                    set(model, v.arg, x);
                }
                Ok(())
            }
            Kind::Boolean { set: None, .. } => Err(format!("variable \"{}\" (vr {vr}) cannot be set", v.name)),
            _ => Err(wrong_type(&v.name, vr, v.base_type(), "Boolean")),
        }
    }
    fn set_string(&mut self, vr: u32, x: &str, commit: bool) -> Result<(), String> {
        let Erased { model, table, .. } = self;
        let v = table.vars.get(vr as usize).ok_or_else(|| format!("unknown value reference {vr}"))?;
        match v.kind {
            Kind::Str { set: Some(set), .. } => {
                if commit {
                    set(model, v.arg, x);
                }
                Ok(())
            }
            Kind::Str { set: None, .. } => Err(format!("variable \"{}\" (vr {vr}) cannot be set", v.name)),
            _ => Err(wrong_type(&v.name, vr, v.base_type(), "String")),
        }
    }
    fn initialize(&mut self, t0: f64) -> Result<(), String> {
        self.model.initialize(t0)
    }
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) {
        self.model.setup_experiment(start, stop)
    }
    fn tunable_changed(&mut self) -> Result<(), String> {
        self.model.tunable_changed()
    }
    fn update_outputs(&mut self) {
        self.model.update_outputs()
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, String> {
        self.model.do_step(t, h)
    }
    fn take_warning(&mut self) -> Option<String> {
        self.model.take_warning()
    }
    fn reset(&mut self, ctx: &Context) {
        self.model = M::new(ctx);
    }
    fn clone_box(&self) -> Box<dyn ErasedModel> {
        Box::new(Erased {
            model: self.model.clone(),
            table: Arc::clone(&self.table),
            fast: Arc::clone(&self.fast),
            set_plans: Plans::default(),
            get_plans: Plans::default(),
        })
    }
    fn save_state(&self, w: &mut StateWriter) {
        self.model.save_state(w)
    }
    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        // Load into a copy so a corrupt buffer leaves the model untouched.
        let mut m = self.model.clone();
        m.load_state(r)?;
        self.model = m;
        Ok(())
    }
}

/// One entry of the registry of models the library serves: fmi2Instantiate
/// picks the entry whose GUID matches.
pub struct ModelEntry {
    pub identifier: &'static str,
    pub guid: fn() -> String,
    pub create: fn(&Context) -> Box<dyn ErasedModel>,
}

impl ModelEntry {
    pub const fn of<M: Model>() -> ModelEntry {
        ModelEntry { identifier: M::IDENTIFIER, guid: crate::model::guid::<M>, create: Erased::<M>::boxed }
    }
}
