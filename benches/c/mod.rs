//! The C reference loop of Tatra815's equations (`benches/c/tatra815_ref.c`):
//! compiled at run time by the `cc` crate's compiler detection into a shared
//! library and loaded with libloading, so that the normal build never
//! compiles it. Shared by `benches/tatra815_c.rs` and `tests/c_reference.rs`.
// Each user uses part of it.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use wheelroad::vehicle::tatra815::{RhsConstants, Tatra815};

/// The constants of the C right-hand side (`wr_t815` in the C file).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct CParams {
    pub geom: [f64; 5],
    pub k: [f64; 10],
    pub cd: [f64; 10],
    pub minv: [f64; 9],
    pub fz0: [f64; 6],
    pub bilateral: i32,
}

impl CParams {
    /// The constants the model built at initialization.
    pub fn of(m: &Tatra815) -> CParams {
        let RhsConstants { geom, k, c, minv, fz0, bilateral } = m.rhs_constants();
        CParams { geom, k, cd: c, minv, fz0, bilateral: i32::from(bilateral) }
    }
}

type RunFn = unsafe extern "C" fn(*const CParams, *mut f64, *const f64, usize, usize, u32, f64, *mut f64);

/// The loaded C loop.
pub struct CLoop {
    _lib: libloading::Library,
    run: RunFn,
    /// The compiler command line's flags (for the report).
    pub flags: String,
}

impl CLoop {
    /// Compiles the reference with `-O3` plus `flags` into `dir` and loads it.
    pub fn build(dir: &Path, name: &str, flags: &[&str]) -> Result<CLoop, String> {
        let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("benches/c/tatra815_ref.c");
        let target = env!("WHEELROAD_BUILD_TARGET");
        let mut b = cc::Build::new();
        b.target(target).host(target).opt_level(3).debug(false).cargo_metadata(false).cargo_warnings(false);
        b.emit_rerun_if_env_changed(false).pic(true).warnings(true);
        for f in flags {
            b.flag(f);
        }
        let tool = b.try_get_compiler().map_err(|e| format!("no C compiler for {target}: {e}"))?;
        let out = dir.join(format!("lib{name}.so"));
        let mut cmd = tool.to_command();
        cmd.arg("-shared").arg("-o").arg(&out).arg(&src);
        let shown = format!("{cmd:?}");
        let status = cmd.status().map_err(|e| format!("cannot run the C compiler ({shown}): {e}"))?;
        if !status.success() {
            return Err(format!("the C compiler failed ({shown}): {status}"));
        }
        // SAFETY: a library we just compiled from our own source; it has no initializers.
        let lib =
            unsafe { libloading::Library::new(&out) }.map_err(|e| format!("cannot load {}: {e}", out.display()))?;
        // SAFETY: the symbol has the signature of `wr_t815_run` in the C file.
        let run = unsafe { lib.get::<RunFn>(b"wr_t815_run\0") }.map_err(|e| e.to_string())?;
        let run = *run;
        Ok(CLoop {
            _lib: lib,
            run,
            flags: std::iter::once("-O3").chain(flags.iter().copied()).collect::<Vec<_>>().join(" "),
        })
    }

    /// `n_comm` communication steps of `n_sub` RK4 steps of `dt` each, the
    /// road of step k `road[k % road.len()]`; returns the six tyre loads
    /// after each communication step into `fz` (resized to `n_comm` rows;
    /// kept as it is when it has that length already, so that a repeated
    /// run times the loop, not the allocation).
    #[allow(clippy::too_many_arguments)]
    pub fn run(
        &self,
        p: &CParams,
        y: &mut [f64; 18],
        road: &[[f64; 6]],
        n_comm: usize,
        n_sub: u32,
        dt: f64,
        fz: &mut Vec<[f64; 6]>,
    ) {
        assert!(!road.is_empty());
        if fz.len() != n_comm {
            fz.clear();
            fz.resize(n_comm, [0.0; 6]);
        }
        // SAFETY: y has 18 values, road `road.len()` rows of 6, fz `n_comm` rows of 6.
        unsafe {
            (self.run)(p, y.as_mut_ptr(), road.as_ptr().cast(), road.len(), n_comm, n_sub, dt, fz.as_mut_ptr().cast())
        }
    }
}
