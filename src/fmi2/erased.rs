//! Type erasure between a concrete [`Model`] and the export layer: one
//! object-safe trait, implemented once for every model through its variable
//! table, so the extern "C" functions are not generic and adding a model
//! touches nothing here.

use std::sync::Arc;

use crate::model::{BaseType, Causality, Context, Kind, Model, StateReader, StateWriter, StepOutcome, Table, Variability};

/// What the instance layer needs to know of a variable to police get/set.
#[derive(Clone, Copy, Debug)]
pub struct VarInfo<'a> {
    pub name: &'a str,
    pub base: BaseType,
    pub causality: Causality,
    pub variability: Variability,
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
    fn set_real(&mut self, vr: u32, v: f64) -> Result<(), String>;
    fn set_integer(&mut self, vr: u32, v: i32) -> Result<(), String>;
    fn set_boolean(&mut self, vr: u32, v: bool) -> Result<(), String>;
    fn set_string(&mut self, vr: u32, v: &str) -> Result<(), String>;
    fn initialize(&mut self, t0: f64) -> Result<(), String>;
    fn tunable_changed(&mut self) -> Result<(), String>;
    fn update_outputs(&mut self);
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, String>;
    fn reset(&mut self, ctx: &Context);
    fn clone_box(&self) -> Box<dyn ErasedModel>;
    fn save_state(&self, w: &mut StateWriter);
    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), String>;
}

/// A concrete model with its (shared, immutable) variable table.
pub struct Erased<M: Model> {
    model: M,
    table: Arc<Table<M>>,
}

impl<M: Model> Erased<M> {
    pub fn boxed(ctx: &Context) -> Box<dyn ErasedModel> {
        Box::new(Erased { model: M::new(ctx), table: Arc::new(M::table()) })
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
    fn set_real(&mut self, vr: u32, x: f64) -> Result<(), String> {
        let table = Arc::clone(&self.table);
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
                        return Err(format!("value {x} {unit} for \"{name}\" (vr {vr}) is out of range: it must be {rel} {lo} {unit}"));
                    }
                }
                if let Some(hi) = max {
                    if x > hi {
                        return Err(format!("value {x} {unit} for \"{name}\" (vr {vr}) is out of range: it must be <= {hi} {unit}"));
                    }
                }
                set(&mut self.model, v.arg, x);
                Ok(())
            }
            Kind::Real { set: None, .. } => Err(format!("variable \"{}\" (vr {vr}) cannot be set", v.name)),
            _ => Err(wrong_type(&v.name, vr, v.base_type(), "Real")),
        }
    }
    fn set_integer(&mut self, vr: u32, x: i32) -> Result<(), String> {
        let table = Arc::clone(&self.table);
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
                set(&mut self.model, v.arg, x);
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
                set(&mut self.model, v.arg, x);
                Ok(())
            }
            Kind::Integer { set: None, .. } | Kind::Enumeration { set: None, .. } => {
                Err(format!("variable \"{}\" (vr {vr}) cannot be set", v.name))
            }
            _ => Err(wrong_type(&v.name, vr, v.base_type(), "Integer or Enumeration")),
        }
    }
    fn set_boolean(&mut self, vr: u32, x: bool) -> Result<(), String> {
        let table = Arc::clone(&self.table);
        let v = table.vars.get(vr as usize).ok_or_else(|| format!("unknown value reference {vr}"))?;
        match v.kind {
            Kind::Boolean { set: Some(set), .. } => {
                set(&mut self.model, v.arg, x);
                Ok(())
            }
            Kind::Boolean { set: None, .. } => Err(format!("variable \"{}\" (vr {vr}) cannot be set", v.name)),
            _ => Err(wrong_type(&v.name, vr, v.base_type(), "Boolean")),
        }
    }
    fn set_string(&mut self, vr: u32, x: &str) -> Result<(), String> {
        let table = Arc::clone(&self.table);
        let v = table.vars.get(vr as usize).ok_or_else(|| format!("unknown value reference {vr}"))?;
        match v.kind {
            Kind::Str { set: Some(set), .. } => {
                set(&mut self.model, v.arg, x);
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
        Box::new(Erased { model: self.model.clone(), table: Arc::clone(&self.table) })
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
