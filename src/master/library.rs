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
        let lib = unsafe { open_now(path) }.map_err(|e| {
            let reason = system_reason(&e);
            let hint = load_hint(&reason, path);
            MasterError::Load { path: path.to_owned(), reason: with_hint(reason, hint) }
        })?;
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

/// Opens the library with every symbol bound now (`RTLD_NOW | RTLD_LOCAL`
/// on Unix, as fmpy's ctypes does): an undefined symbol — a function as well
/// as a data object — is reported here, with the loader's message, instead
/// of aborting the process at the first call that needs it (what lazy
/// binding does with an unresolved function).
///
/// # Safety
/// As [`Library::new`]: the library's initialisers run.
unsafe fn open_now(path: &Path) -> Result<Library, libloading::Error> {
    #[cfg(unix)]
    {
        use libloading::os::unix::{Library as UnixLibrary, RTLD_LOCAL, RTLD_NOW};
        UnixLibrary::open(Some(path), RTLD_NOW | RTLD_LOCAL).map(Library::from)
    }
    #[cfg(not(unix))]
    {
        Library::new(path)
    }
}

/// The system's own reason for a failed load: libloading's error says only
/// "dlopen failed"; the loader's text (`dlerror()`) is its source.
fn system_reason(e: &libloading::Error) -> String {
    use std::error::Error as _;
    match e.source() {
        Some(src) => {
            let text = src.to_string();
            if text.trim().is_empty() {
                e.to_string()
            } else {
                text
            }
        }
        None => e.to_string(),
    }
}

fn with_hint(reason: String, hint: Option<String>) -> String {
    match hint {
        Some(h) => format!("{reason}\n  hint: {h}"),
        None => reason,
    }
}

/// A hint for the common reasons a library does not load, from the
/// loader's message (glibc's `dlerror()` texts): a missing Python library,
/// a glibc newer than the machine's, a 32-bit library, a missing
/// dependency (named with `ldd` when it is available), not an ELF file.
pub fn load_hint(reason: &str, path: &Path) -> Option<String> {
    if let Some(sym) = undefined_symbol(reason) {
        if sym.starts_with("_Py") || sym.starts_with("Py") {
            return Some(format!(
                "the library uses the Python C API ({sym}) but does not link libpython: it expects to run inside a \
                 Python process (e.g. an FMU exported by PythonFMU). Load the Python library into wheelroad first: \
                 LD_PRELOAD=\"$(python3 -c 'import sysconfig, os; print(os.path.join(sysconfig.get_config_var(\"LIBDIR\"), \
                 sysconfig.get_config_var(\"LDLIBRARY\")))')\" wheelroad simulate … (the libpython3.X.so of the Python \
                 the FMU was built for, with its packages installed), or run the FMU from Python (fmpy)"
            ));
        }
        return Some(format!(
            "the library refers to {sym}, which neither it nor the libraries it depends on define: it was built \
             against another version of one of its dependencies, or expects the host program to provide the symbol"
        ));
    }
    if let Some(v) = glibc_needed(reason) {
        let have = machine_glibc().map(|h| format!(" (this machine has glibc {h})")).unwrap_or_default();
        return Some(format!(
            "the library was built against glibc {v}, newer than this machine's{have}: rebuild the FMU on an older \
             system (an older glibc), or run it on a machine with glibc >= {v}"
        ));
    }
    if reason.contains("wrong ELF class: ELFCLASS32") {
        return Some(
            "this is a 32-bit library, and this wheelroad is a 64-bit program: binaries/linux64 must hold an x86_64 \
             library (a 32-bit one belongs in binaries/linux32)"
                .to_string(),
        );
    }
    if reason.contains("wrong ELF class") || reason.contains("ELF file's machine") || reason.contains("wrong machine") {
        return Some("the library is built for another processor or word size than this wheelroad".to_string());
    }
    if reason.contains("cannot open shared object file") {
        let missing = missing_dependencies(path);
        let named = if missing.is_empty() {
            "a library it depends on (a NEEDED entry) is not found".to_string()
        } else {
            format!("ldd lists {} as not found", missing.join(", "))
        };
        return Some(format!(
            "{named}: install it, or put the folder that holds it on LD_LIBRARY_PATH (an FMU should carry the \
             libraries it needs next to its own, with an $ORIGIN run path)"
        ));
    }
    if reason.contains("invalid ELF header") || reason.contains("file too short") {
        return Some(
            "the file is not an ELF shared library (a text file, a truncated download, or a library for another \
             operating system such as a Windows DLL or a macOS dylib renamed to .so)"
                .to_string(),
        );
    }
    None
}

/// The symbol of glibc's "undefined symbol: NAME" (up to a space or a comma).
fn undefined_symbol(reason: &str) -> Option<&str> {
    let rest = &reason[reason.find("undefined symbol: ")? + "undefined symbol: ".len()..];
    let end = rest.find(|c: char| c.is_whitespace() || c == ',' || c == '(').unwrap_or(rest.len());
    Some(&rest[..end]).filter(|s| !s.is_empty())
}

/// The version of "version `GLIBC_2.xx' not found".
fn glibc_needed(reason: &str) -> Option<&str> {
    let rest = &reason[reason.find("`GLIBC_")? + "`GLIBC_".len()..];
    let end = rest.find(['\'', '`', ' ']).unwrap_or(rest.len());
    Some(&rest[..end]).filter(|_| reason.contains("not found"))
}

/// The glibc version of this process (`gnu_get_libc_version()`).
fn machine_glibc() -> Option<String> {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        extern "C" {
            fn gnu_get_libc_version() -> *const std::os::raw::c_char;
        }
        // SAFETY: glibc returns a static NUL-terminated string.
        Some(unsafe { c_string(gnu_get_libc_version()) })
    }
    #[cfg(not(all(target_os = "linux", target_env = "gnu")))]
    {
        None
    }
}

/// The dependencies `ldd` reports as "not found" (empty when `ldd` is not
/// available or finds none).
fn missing_dependencies(path: &Path) -> Vec<String> {
    let Ok(out) = std::process::Command::new("ldd").arg(path).output() else {
        return Vec::new();
    };
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter(|l| l.contains("=> not found"))
        .filter_map(|l| l.split_whitespace().next().map(str::to_owned))
        .collect()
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
