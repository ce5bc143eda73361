//! Reading an .fmu: a zip archive unpacked into a private temporary
//! directory (removed when the [`Fmu`] and every library and instance made
//! from it are dropped), or an already-extracted directory.
//!
//! Unpacking is defensive: an entry with an absolute path, a `..`
//! component, a backslash, a drive letter or a NUL is refused (zip-slip);
//! symbolic links are refused; the total unpacked size and the number of
//! entries are capped, and the size cap is enforced on the bytes actually
//! written, not on the sizes the archive claims.

use std::fs;
use std::io::{Read, Write};
use std::path::{Component, Path, PathBuf};
use std::sync::{Arc, OnceLock};

use super::error::MasterError;
use super::library::Binding;
use super::md::{self, ModelDescription};

/// Limits applied while unpacking.
#[derive(Debug, Clone, Copy)]
pub struct ArchiveLimits {
    pub max_total_bytes: u64,
    pub max_entries: usize,
}

impl Default for ArchiveLimits {
    fn default() -> Self {
        ArchiveLimits { max_total_bytes: 1 << 30, max_entries: 100_000 }
    }
}

/// The platform folder of FMI 2.0 for this build.
pub const PLATFORM: &str = "linux64";
/// The shared-library suffix for this platform.
pub const LIBRARY_SUFFIX: &str = ".so";

/// Where an FMU's files are; owns the temporary directory when unpacked.
#[derive(Debug)]
pub(crate) struct FmuDir {
    root: PathBuf,
    _temp: Option<tempfile::TempDir>,
}

/// An opened FMU: its files, its parsed model description and (loaded on
/// first use, then shared by every instance) its library.
#[derive(Debug)]
pub struct Fmu {
    dir: Arc<FmuDir>,
    md: Arc<ModelDescription>,
    source: PathBuf,
    binding: OnceLock<Arc<Binding>>,
}

/// Opens an .fmu archive or an extracted FMU directory with default limits.
pub fn open_fmu(path: impl AsRef<Path>) -> Result<Fmu, MasterError> {
    Fmu::open_with(path.as_ref(), ArchiveLimits::default())
}

impl Fmu {
    /// Opens `path` (a file: unzip; a directory: use in place).
    pub fn open_with(path: &Path, limits: ArchiveLimits) -> Result<Fmu, MasterError> {
        Fmu::open_in(path, limits, None)
    }

    /// As [`Fmu::open_with`], unpacking under `temp_parent` (default: the
    /// system temporary directory).
    pub fn open_in(path: &Path, limits: ArchiveLimits, temp_parent: Option<&Path>) -> Result<Fmu, MasterError> {
        let meta = fs::metadata(path).map_err(|error| MasterError::Io { path: path.to_owned(), error })?;
        let dir = if meta.is_dir() {
            FmuDir { root: path.to_owned(), _temp: None }
        } else {
            if meta.len() == 0 {
                return Err(MasterError::EmptyFile { path: path.to_owned() });
            }
            let parent = temp_parent.map_or_else(std::env::temp_dir, Path::to_owned);
            let temp = tempfile::Builder::new()
                .prefix("wheelroad-fmu-")
                .tempdir_in(&parent)
                .map_err(|error| MasterError::Io { path: parent.clone(), error })?;
            // On error `temp` is dropped here and the directory removed.
            unpack(path, temp.path(), limits)?;
            FmuDir { root: temp.path().to_owned(), _temp: Some(temp) }
        };
        let md_path = dir.root.join("modelDescription.xml");
        if !md_path.is_file() {
            return Err(MasterError::MissingModelDescription { path: path.to_owned() });
        }
        let bytes = fs::read(&md_path).map_err(|error| MasterError::Io { path: md_path.clone(), error })?;
        let text = String::from_utf8(bytes).map_err(|e| md::ParseError::Xml {
            pos: md::Pos { line: 0, column: 0, byte: e.utf8_error().valid_up_to() },
            message: "the file is not valid UTF-8".into(),
        })?;
        let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
        let model = md::parse(text)?;
        let fmu = Fmu { dir: Arc::new(dir), md: Arc::new(model), source: path.to_owned(), binding: OnceLock::new() };
        let lib = fmu.library_path();
        if !lib.is_file() {
            return Err(MasterError::MissingBinary {
                path: path.to_owned(),
                expected: format!("binaries/{PLATFORM}/{}{LIBRARY_SUFFIX}", fmu.md.co_simulation.model_identifier),
            });
        }
        Ok(fmu)
    }

    pub fn model_description(&self) -> &ModelDescription {
        &self.md
    }

    pub fn model_description_arc(&self) -> &Arc<ModelDescription> {
        &self.md
    }

    /// The directory holding the FMU's files.
    pub fn root(&self) -> &Path {
        &self.dir.root
    }

    /// The path the FMU was opened from.
    pub fn source(&self) -> &Path {
        &self.source
    }

    /// `binaries/linux64/<modelIdentifier>.so`.
    pub fn library_path(&self) -> PathBuf {
        self.dir
            .root
            .join("binaries")
            .join(PLATFORM)
            .join(format!("{}{LIBRARY_SUFFIX}", self.md.co_simulation.model_identifier))
    }

    /// `resources/` (it need not exist).
    pub fn resources_dir(&self) -> PathBuf {
        self.dir.root.join("resources")
    }

    /// The resource location URI for fmi2Instantiate:
    /// `file:///…/resources`, percent-encoded.
    pub fn resource_uri(&self) -> String {
        file_uri(&self.resources_dir())
    }

    /// The bound library, loaded on first call and shared afterwards. It
    /// keeps the extracted directory alive until it is unloaded.
    pub fn binding(&self) -> Result<Arc<Binding>, MasterError> {
        if let Some(b) = self.binding.get() {
            return Ok(b.clone());
        }
        let keep: Box<dyn std::any::Any + Send + Sync> = Box::new(self.dir.clone());
        let b = Arc::new(Binding::load_keeping(&self.library_path(), Some(keep))?);
        Ok(self.binding.get_or_init(|| b).clone())
    }

    /// A new, separately loaded binding (dlopen again; the same file gives
    /// the same handle on Linux, so this mostly matters for cycle tests).
    pub fn load_binding(&self) -> Result<Arc<Binding>, MasterError> {
        let keep: Box<dyn std::any::Any + Send + Sync> = Box::new(self.dir.clone());
        Ok(Arc::new(Binding::load_keeping(&self.library_path(), Some(keep))?))
    }
}

/// Percent-encodes an absolute path into a `file:///` URI (RFC 8089; every
/// byte outside the unreserved set and '/' is encoded).
pub fn file_uri(path: &Path) -> String {
    use std::os::unix::ffi::OsStrExt;
    let abs = if path.is_absolute() {
        path.to_owned()
    } else {
        std::env::current_dir().map(|d| d.join(path)).unwrap_or_else(|_| path.to_owned())
    };
    let mut out = String::from("file://");
    for &b in abs.as_os_str().as_bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'.' | b'_' | b'~' | b'/') {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Checks one entry name and returns the relative path to write it to.
pub(crate) fn safe_entry_path(name: &str) -> Result<PathBuf, &'static str> {
    if name.is_empty() {
        return Err("empty name");
    }
    if name.contains('\\') {
        return Err("backslash in the path (FMU paths use forward slashes only)");
    }
    if name.contains('\0') {
        return Err("NUL byte in the path");
    }
    if name.starts_with('/') {
        return Err("absolute path");
    }
    if name.len() >= 2 && name.as_bytes()[1] == b':' {
        return Err("drive letter in the path");
    }
    let mut out = PathBuf::new();
    for comp in Path::new(name).components() {
        match comp {
            Component::Normal(c) => out.push(c),
            Component::CurDir => {}
            Component::ParentDir => return Err("'..' component in the path"),
            Component::RootDir | Component::Prefix(_) => return Err("absolute path"),
        }
    }
    Ok(out)
}

pub(crate) fn unpack(path: &Path, dest: &Path, limits: ArchiveLimits) -> Result<(), MasterError> {
    let io = |p: &Path| {
        let p = p.to_owned();
        move |error| MasterError::Io { path: p, error }
    };
    let file = fs::File::open(path).map_err(io(path))?;
    let mut zip =
        zip::ZipArchive::new(file).map_err(|e| MasterError::NotZip { path: path.to_owned(), reason: e.to_string() })?;
    if zip.len() > limits.max_entries {
        return Err(MasterError::ArchiveTooLarge {
            path: path.to_owned(),
            reason: format!("{} entries (limit {})", zip.len(), limits.max_entries),
        });
    }
    // Check every name before writing anything.
    let mut targets = Vec::with_capacity(zip.len());
    for i in 0..zip.len() {
        let entry =
            zip.by_index_raw(i).map_err(|e| MasterError::NotZip { path: path.to_owned(), reason: e.to_string() })?;
        let name = String::from_utf8_lossy(entry.name_raw()).into_owned();
        let rel = safe_entry_path(&name).map_err(|reason| MasterError::UnsafeEntry {
            path: path.to_owned(),
            entry: name.clone(),
            reason,
        })?;
        if entry.is_symlink() {
            return Err(MasterError::UnsafeEntry { path: path.to_owned(), entry: name, reason: "symbolic link" });
        }
        targets.push((rel, entry.is_dir() || name.ends_with('/')));
    }
    let mut total: u64 = 0;
    let mut buf = vec![0u8; 64 * 1024];
    for (i, (rel, is_dir)) in targets.into_iter().enumerate() {
        let out_path = dest.join(&rel);
        if is_dir {
            fs::create_dir_all(&out_path).map_err(io(&out_path))?;
            continue;
        }
        if let Some(parent) = out_path.parent() {
            fs::create_dir_all(parent).map_err(io(parent))?;
        }
        let mut entry =
            zip.by_index(i).map_err(|e| MasterError::NotZip { path: path.to_owned(), reason: e.to_string() })?;
        let mut out = fs::File::create(&out_path).map_err(io(&out_path))?;
        loop {
            let n = entry.read(&mut buf).map_err(|e| MasterError::NotZip {
                path: path.to_owned(),
                reason: format!("reading {}: {e}", rel.display()),
            })?;
            if n == 0 {
                break;
            }
            total += n as u64;
            if total > limits.max_total_bytes {
                return Err(MasterError::ArchiveTooLarge {
                    path: path.to_owned(),
                    reason: format!("more than {} bytes unpacked", limits.max_total_bytes),
                });
            }
            out.write_all(&buf[..n]).map_err(io(&out_path))?;
        }
        #[cfg(unix)]
        if let Some(mode) = entry.unix_mode() {
            use std::os::unix::fs::PermissionsExt;
            // Keep the executable bits only; never setuid/setgid/sticky.
            let _ = fs::set_permissions(&out_path, fs::Permissions::from_mode(0o644 | (mode & 0o111)));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entry_names() {
        assert!(safe_entry_path("modelDescription.xml").is_ok());
        assert_eq!(safe_entry_path("./a/b.txt").unwrap(), PathBuf::from("a/b.txt"));
        assert!(safe_entry_path("../evil").is_err());
        assert!(safe_entry_path("a/../../evil").is_err());
        assert!(safe_entry_path("/etc/passwd").is_err());
        assert!(safe_entry_path("a\\b").is_err());
        assert!(safe_entry_path("C:/x").is_err());
    }

    #[test]
    fn uri_is_percent_encoded() {
        assert_eq!(file_uri(Path::new("/tmp/a b/100%/résumé")), "file:///tmp/a%20b/100%25/r%C3%A9sum%C3%A9");
    }
}
