//! One FMU instance through the exported C functions, called in-process (no library loaded):
//! `fmi2Instantiate` of a model's GUID, value references from its variable table, the calls the
//! ABI tests make, `fmi2FreeInstance` on drop. Shared by `fmi2_abi.rs`, `tunables.rs`,
//! `road_change.rs` and `bounds.rs`.

use std::ffi::CString;
use std::ptr::null_mut;

use wheelroad::fmi2::exports::*;
use wheelroad::fmi2::types::*;
use wheelroad::master::md;
use wheelroad::model::{guid, Model};

use super::Callbacks;

pub struct Inst {
    pub c: fmi2Component,
    pub cb: Box<Callbacks>,
    /// The model's value reference of a variable name (panics on an unknown name).
    pub vr: Box<dyn Fn(&str) -> u32>,
}

impl Inst {
    /// An instance of `M` named `name` (Co-Simulation, resources at
    /// `file:///tmp/wheelroad%20res/`, not visible, no logging); asserts that it is not null.
    pub fn new<M: Model>(name: &str) -> Inst {
        let vr = |n: &str| M::table().vr(n).unwrap_or_else(|| panic!("no variable {n}"));
        Inst::instantiate(name, &guid::<M>(), Box::new(vr))
    }
    /// An instance of the registered model `identifier` (as [`Inst::new`]); value references
    /// from its modelDescription.xml.
    pub fn of_registered(identifier: &str, name: &str) -> Inst {
        let reg = wheelroad::registry::by_identifier(identifier).unwrap_or_else(|| panic!("no model {identifier}"));
        let md = md::parse(&(reg.model_description)()).expect("our XML parses");
        let guid = md.guid.clone();
        let vr = move |n: &str| md.variable_by_name(n).unwrap_or_else(|| panic!("no variable {n}")).value_reference;
        Inst::instantiate(name, &guid, Box::new(vr))
    }
    fn instantiate(name: &str, guid: &str, vr: Box<dyn Fn(&str) -> u32>) -> Inst {
        let cb = Callbacks::new();
        let name = CString::new(name).unwrap();
        let res = CString::new("file:///tmp/wheelroad%20res/").unwrap();
        let g = CString::new(guid).unwrap();
        let c =
            unsafe { fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, g.as_ptr(), res.as_ptr(), &cb.functions, 0, 0) };
        assert!(!c.is_null(), "fmi2Instantiate: {:?}", cb.messages());
        Inst { c, cb, vr }
    }
    pub fn set_real(&self, name: &str, v: f64) -> fmi2Status {
        let vr = (self.vr)(name);
        unsafe { fmi2SetReal(self.c, &vr, 1, &v) }
    }
    pub fn set_int(&self, name: &str, v: i32) -> fmi2Status {
        let vr = (self.vr)(name);
        unsafe { fmi2SetInteger(self.c, &vr, 1, &v) }
    }
    /// The Real `name` (asserts fmi2OK).
    pub fn real(&self, name: &str) -> f64 {
        self.reals(&[(self.vr)(name)])[0]
    }
    /// The Integer `name` (asserts fmi2OK).
    pub fn int(&self, name: &str) -> i32 {
        let vr = (self.vr)(name);
        let mut v = 0;
        assert_eq!(unsafe { fmi2GetInteger(self.c, &vr, 1, &mut v) }, fmi2OK, "{:?}", self.cb.messages());
        v
    }
    /// The Reals of the value references `vrs` (asserts fmi2OK).
    pub fn reals(&self, vrs: &[u32]) -> Vec<f64> {
        let mut v = vec![0.0; vrs.len()];
        assert_eq!(
            unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) },
            fmi2OK,
            "{:?}",
            self.cb.messages()
        );
        v
    }
    /// The Reals `names` (asserts fmi2OK).
    pub fn get(&self, names: &[String]) -> Vec<f64> {
        let vrs: Vec<u32> = names.iter().map(|n| (self.vr)(n)).collect();
        self.reals(&vrs)
    }
    /// fmi2SetupExperiment(0, no tolerance, no stop time), fmi2EnterInitializationMode and
    /// fmi2ExitInitializationMode, each asserted fmi2OK.
    pub fn init(&self) {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(self.c), fmi2OK, "{:?}", self.cb.messages());
            assert_eq!(fmi2ExitInitializationMode(self.c), fmi2OK, "{:?}", self.cb.messages());
        }
    }
    /// fmi2DoStep(t, h) with noSetFMUStatePriorToCurrentPoint, its status.
    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }
    /// [`Inst::do_step`], asserted fmi2OK.
    pub fn step(&self, t: f64, h: f64) {
        assert_eq!(self.do_step(t, h), fmi2OK, "t = {t}: {:?}", self.cb.messages());
    }
    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, fmi2OK);
        s
    }
    pub fn set_state(&self, s: fmi2FMUstate) {
        assert_eq!(unsafe { fmi2SetFMUstate(self.c, s) }, fmi2OK, "{:?}", self.cb.messages());
    }
    pub fn free_state(&self, mut s: fmi2FMUstate) {
        assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut s) }, fmi2OK);
    }
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<fmi2Byte> {
        let mut n = 0usize;
        assert_eq!(unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut n) }, fmi2OK);
        let mut buf = vec![0 as fmi2Byte; n];
        assert_eq!(unsafe { fmi2SerializeFMUstate(self.c, s, buf.as_mut_ptr(), n) }, fmi2OK);
        buf
    }
    pub fn deserialize(&self, buf: &[fmi2Byte]) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(unsafe { fmi2DeSerializeFMUstate(self.c, buf.as_ptr(), buf.len(), &mut s) }, fmi2OK);
        s
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}
