//! Type erasure between a concrete [`Model`] and the export layer: one
//! object-safe trait, implemented once for every model through its variable
//! table, so the extern "C" functions are not generic and adding a model
//! touches nothing here.

use std::sync::Arc;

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
    pub state: &'static str,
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
    fn tunable_changed(&mut self) -> Result<(), String>;
    fn update_outputs(&mut self);
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, String>;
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
                phase.state
            ))
        }
    }
    batch_set!(set_reals, set_real, f64);
    batch_set!(set_integers, set_integer, i32);
    batch_set!(set_booleans, set_boolean, bool);
    batch_get!(get_reals, get_real, f64);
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
}

/// What fmi2SetReal/fmi2GetReal need of a Real variable, without the
/// strings and enum matching of the full row.
struct FastReal<M> {
    get: Option<crate::model::GetReal<M>>,
    set: Option<crate::model::SetReal<M>>,
    arg: usize,
    lo: f64,
    hi: f64,
    strict_lo: bool,
    /// Settable [before initialization ends, while stepping] (and has a setter).
    settable: [bool; 2],
    /// A tunable parameter (setting it while stepping re-derives the model).
    tunable_parameter: bool,
}

impl<M> FastReal<M> {
    fn of(v: &crate::model::VarDef<M>) -> FastReal<M> {
        let configuring = SetPhase { stepping: false, state: "" };
        let stepping = SetPhase { stepping: true, state: "" };
        match &v.kind {
            Kind::Real { get, set, min, max, positive, .. } => FastReal {
                get: Some(*get),
                set: *set,
                arg: v.arg,
                lo: min.unwrap_or(f64::NEG_INFINITY),
                hi: max.unwrap_or(f64::INFINITY),
                strict_lo: *positive,
                settable: [
                    set.is_some() && settable_now(v, configuring).is_some(),
                    set.is_some() && settable_now(v, stepping).is_some(),
                ],
                tunable_parameter: settable_now(v, stepping) == Some(true),
            },
            _ => FastReal {
                get: None,
                set: None,
                arg: 0,
                lo: 0.0,
                hi: 0.0,
                strict_lo: false,
                settable: [false; 2],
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
        Box::new(Erased { model: M::new(ctx), table: Arc::new(table), fast })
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
    /// Fast path of the default: one compact-table lookup per value to
    /// check, one to store; the detailed message is built only when a value
    /// fails (by the default, per-value path).
    fn set_reals(&mut self, vrs: &[u32], vals: &[f64], phase: SetPhase) -> Result<bool, String> {
        let stepping = phase.stepping as usize;
        let mut tunable = false;
        for (vr, x) in vrs.iter().zip(vals.iter()) {
            let x = *x;
            match self.fast.get(*vr as usize) {
                Some(f)
                    if f.settable[stepping]
                        && x.is_finite()
                        && x >= f.lo
                        && x <= f.hi
                        && !(f.strict_lo && x == f.lo) =>
                {
                    tunable |= f.tunable_parameter & phase.stepping;
                }
                _ => {
                    for (vr, x) in vrs.iter().zip(vals.iter()) {
                        self.check_settable(*vr, phase)?;
                        self.set_real(*vr, *x, false)?;
                    }
                    return Err("a value was refused".into()); // not reached: the loop above names it
                }
            }
        }
        let Erased { model, fast, .. } = self;
        for (vr, x) in vrs.iter().zip(vals.iter()) {
            let f = &fast[*vr as usize];
            if let Some(set) = f.set {
                set(model, f.arg, *x);
            }
        }
        Ok(tunable)
    }
    fn get_reals(&self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            match self.fast.get(*vr as usize) {
                Some(FastReal { get: Some(get), arg, .. }) => *o = get(&self.model, *arg),
                _ => *o = self.get_real(*vr)?, // the error message
            }
        }
        Ok(())
    }
    fn set_real(&mut self, vr: u32, x: f64, commit: bool) -> Result<(), String> {
        let Erased { model, table, .. } = self;
        let v = table.vars.get(vr as usize).ok_or_else(|| format!("unknown value reference {vr}"))?;
        match v.kind {
            Kind::Real { set: Some(set), min, max, positive, unit, .. } => {
                let name = &v.name;
                if !x.is_finite() {
                    return Err(format!("value {x} for \"{name}\" (vr {vr}) is not a finite number"));
                }
                if let Some(lo) = min {
                    if x < lo || (positive && x <= lo) {
                        let rel = if positive { ">" } else { ">=" };
                        return Err(format!(
                            "value {x} {unit} for \"{name}\" (vr {vr}) is out of range: it must be {rel} {lo} {unit}"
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
    fn tunable_changed(&mut self) -> Result<(), String> {
        self.model.tunable_changed()
    }
    fn update_outputs(&mut self) {
        self.model.update_outputs()
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, String> {
        self.model.do_step(t, h)
    }
    fn reset(&mut self, ctx: &Context) {
        self.model = M::new(ctx);
    }
    fn clone_box(&self) -> Box<dyn ErasedModel> {
        Box::new(Erased { model: self.model.clone(), table: Arc::clone(&self.table), fast: Arc::clone(&self.fast) })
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
