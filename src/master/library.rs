//! Binding an FMU's shared library: all 34 FMI 2.0 Co-Simulation functions
//! are resolved up front (as fmpy does), so a missing symbol is reported at
//! load time, naming it, and never at the first call.

use std::any::Any;
use std::path::{Path, PathBuf};

use libloading::Library;

use super::error::MasterError;
use crate::fmi2::types::*;

macro_rules! functions {
    ($($field:ident: $ty:ident = $name:literal,)*) => {
        /// Typed pointers to the 34 functions, public so benchmarks can make
        /// direct C calls. Valid only while the owning [`Binding`] is alive.
        #[derive(Clone, Copy)]
        #[allow(non_snake_case)]
        pub struct Fmi2Functions {
            $(pub $field: $ty,)*
        }

        /// The C names, in the order of the fields (and of `CS_FUNCTION_NAMES`).
        const FIELD_NAMES: &[&str] = &[$($name,)*];

        impl Fmi2Functions {
            /// # Safety
            /// `lib` must be an FMI 2.0 library whose symbols have the standard's signatures.
            unsafe fn resolve(lib: &Library, path: &Path) -> Result<Self, MasterError> {
                Ok(Fmi2Functions {
                    $($field: {
                        let sym: libloading::Symbol<'_, $ty> = lib
                            .get(concat!($name, "\0").as_bytes())
                            .map_err(|_| MasterError::MissingSymbol { path: path.to_owned(), symbol: $name })?;
                        *sym
                    },)*
                })
            }
        }
    };
}

functions! {
    fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE = "fmi2GetTypesPlatform",
    fmi2GetVersion: fmi2GetVersionTYPE = "fmi2GetVersion",
    fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE = "fmi2SetDebugLogging",
    fmi2Instantiate: fmi2InstantiateTYPE = "fmi2Instantiate",
    fmi2FreeInstance: fmi2FreeInstanceTYPE = "fmi2FreeInstance",
    fmi2SetupExperiment: fmi2SetupExperimentTYPE = "fmi2SetupExperiment",
    fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE = "fmi2EnterInitializationMode",
    fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE = "fmi2ExitInitializationMode",
    fmi2Terminate: fmi2TerminateTYPE = "fmi2Terminate",
    fmi2Reset: fmi2ResetTYPE = "fmi2Reset",
    fmi2GetReal: fmi2GetRealTYPE = "fmi2GetReal",
    fmi2GetInteger: fmi2GetIntegerTYPE = "fmi2GetInteger",
    fmi2GetBoolean: fmi2GetBooleanTYPE = "fmi2GetBoolean",
    fmi2GetString: fmi2GetStringTYPE = "fmi2GetString",
    fmi2SetReal: fmi2SetRealTYPE = "fmi2SetReal",
    fmi2SetInteger: fmi2SetIntegerTYPE = "fmi2SetInteger",
    fmi2SetBoolean: fmi2SetBooleanTYPE = "fmi2SetBoolean",
    fmi2SetString: fmi2SetStringTYPE = "fmi2SetString",
    fmi2GetFMUstate: fmi2GetFMUstateTYPE = "fmi2GetFMUstate",
    fmi2SetFMUstate: fmi2SetFMUstateTYPE = "fmi2SetFMUstate",
    fmi2FreeFMUstate: fmi2FreeFMUstateTYPE = "fmi2FreeFMUstate",
    fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE = "fmi2SerializedFMUstateSize",
    fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE = "fmi2SerializeFMUstate",
    fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE = "fmi2DeSerializeFMUstate",
    fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE = "fmi2GetDirectionalDerivative",
    fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE = "fmi2SetRealInputDerivatives",
    fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE = "fmi2GetRealOutputDerivatives",
    fmi2DoStep: fmi2DoStepTYPE = "fmi2DoStep",
    fmi2CancelStep: fmi2CancelStepTYPE = "fmi2CancelStep",
    fmi2GetStatus: fmi2GetStatusTYPE = "fmi2GetStatus",
    fmi2GetRealStatus: fmi2GetRealStatusTYPE = "fmi2GetRealStatus",
    fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE = "fmi2GetIntegerStatus",
    fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE = "fmi2GetBooleanStatus",
    fmi2GetStringStatus: fmi2GetStringStatusTYPE = "fmi2GetStringStatus",
}

/// A loaded FMU library and its 34 functions. Share it as `Arc<Binding>`:
/// every [`super::Instance`] holds a clone, so the library is unloaded only
/// after the last instance was freed.
pub struct Binding {
    fns: Fmi2Functions,
    path: PathBuf,
    // Field order is drop order: the library is unloaded, then `keep_alive`
    // (e.g. the FMU's extracted directory) is dropped.
    // (`_keep_alive` is only held, never read.)
    lib: Library,
    _keep_alive: Option<Box<dyn Any + Send + Sync>>,
}

impl std::fmt::Debug for Binding {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Binding").field("path", &self.path).finish_non_exhaustive()
    }
}

impl Binding {
    /// Loads the library at `path` and resolves all 34 functions.
    pub fn load(path: &Path) -> Result<Binding, MasterError> {
        Self::load_keeping(path, None)
    }

    /// As [`Binding::load`], keeping `keep_alive` until after the unload.
    pub fn load_keeping(path: &Path, keep_alive: Option<Box<dyn Any + Send + Sync>>) -> Result<Binding, MasterError> {
        debug_assert_eq!(FIELD_NAMES, &CS_FUNCTION_NAMES[..]);
        if !path.is_file() {
            return Err(MasterError::Load { path: path.to_owned(), reason: "no such file".into() });
        }
        // SAFETY: loading a library runs its initialisers; an FMU's library
        // is trusted code by the nature of co-simulation.
        let lib = unsafe { Library::new(path) }
            .map_err(|e| MasterError::Load { path: path.to_owned(), reason: e.to_string() })?;
        // SAFETY: the types are the standard's signatures (fmi2/types.rs).
        let fns = unsafe { Fmi2Functions::resolve(&lib, path)? };
        Ok(Binding { fns, path: path.to_owned(), lib, _keep_alive: keep_alive })
    }

    /// The raw function pointers (valid while `self` is alive).
    pub fn functions(&self) -> &Fmi2Functions {
        &self.fns
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// `fmi2GetVersion()` ("2.0" for an FMI 2.0 library).
    pub fn version(&self) -> String {
        // SAFETY: takes no arguments and returns a static string.
        unsafe { c_string((self.fns.fmi2GetVersion)()) }
    }

    /// `fmi2GetTypesPlatform()` ("default").
    pub fn types_platform(&self) -> String {
        // SAFETY: as above.
        unsafe { c_string((self.fns.fmi2GetTypesPlatform)()) }
    }

    #[doc(hidden)]
    pub fn library(&self) -> &Library {
        &self.lib
    }
}

/// Copies a C string (NULL → empty).
///
/// # Safety
/// `p` must be NULL or point to a NUL-terminated string.
pub(crate) unsafe fn c_string(p: *const std::os::raw::c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        std::ffi::CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}
