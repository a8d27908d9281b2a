//! Finding a unit's library from what a scenario names: a plugin name
//! (`twomass-left` is `libtwomass_left.so` on the plugin path), or a path to a
//! library, an unpacked FMU folder or an `.fmu`.
//!
//! The plugin path is `$TAILHOOK_PLUGIN_PATH` (colon-separated), then the
//! folder of the running executable and its parent (so `target/release/tailhook`
//! and the test binaries in `target/release/deps` both find the plugins cargo
//! built beside them).

use std::path::{Path, PathBuf};

/// The file name a plugin name stands for on this platform.
pub fn library_file_name(plugin: &str) -> String {
    format!("{}{}{}", std::env::consts::DLL_PREFIX, plugin.replace('-', "_"), std::env::consts::DLL_SUFFIX)
}

/// Folders searched for plugins by name, in order.
pub fn search_path() -> Vec<PathBuf> {
    let mut dirs = candidate_folders();
    dirs.retain(|d| !world_writable(d));
    dirs
}

/// `$TAILHOOK_PLUGIN_PATH`, then the binary's folder and the one above it.
fn candidate_folders() -> Vec<PathBuf> {
    let mut dirs: Vec<PathBuf> = std::env::var_os("TAILHOOK_PLUGIN_PATH")
        .map(|v| std::env::split_paths(&v).filter(|p| !p.as_os_str().is_empty()).collect())
        .unwrap_or_default();
    if let Some(dir) = std::env::current_exe().ok().as_deref().and_then(Path::parent) {
        dirs.push(dir.to_path_buf());
        dirs.extend(dir.parent().map(Path::to_path_buf));
    }
    dirs
}

/// The folders [`search_path`] would have searched but skipped as world-writable.
pub fn skipped_folders() -> Vec<PathBuf> {
    let mut dirs = candidate_folders();
    dirs.retain(|d| world_writable(d));
    dirs
}

/// Whether anyone may write into `dir` (mode o+w, sticky or not): a library
/// any user can drop there is not one to load by name. Regression (issue 16,
/// item 11): a binary in a world-writable temporary folder made the folder
/// above it a plugin folder.
pub fn world_writable(dir: &Path) -> bool {
    use std::os::unix::fs::PermissionsExt;
    std::fs::metadata(dir).is_ok_and(|m| m.permissions().mode() & 0o002 != 0)
}

/// The `tailhook-unit-host` executable for units with `isolation =
/// "process"`: `$TAILHOOK_UNIT_HOST`, else the first in the plugin folders
/// (beside the tailhook binary when installed, the build's profile folder
/// in a source tree).
pub fn unit_host() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("TAILHOOK_UNIT_HOST") {
        return Some(PathBuf::from(p));
    }
    let name = format!("{}{}", tailhook_interfaces::import::remote::HOST_NAME, std::env::consts::EXE_SUFFIX);
    search_path().into_iter().map(|d| d.join(&name)).find(|p| p.is_file())
}

pub fn looks_like_path(spec: &str) -> bool {
    spec.contains('/')
        || spec.ends_with(".fmu")
        || spec.ends_with(std::env::consts::DLL_SUFFIX)
        || spec.starts_with('.')
}

/// Why a plugin could not be found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ResolveError {
    /// A path that does not exist.
    Missing(PathBuf),
    /// A name not on the plugin path.
    Unknown { name: String, searched: Vec<PathBuf>, known: Vec<String> },
}

impl std::fmt::Display for ResolveError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Missing(p) => write!(f, "plugin file {} does not exist", p.display()),
            Self::Unknown { name, searched, known } => {
                write!(
                    f,
                    "unknown unit plugin \"{name}\": no {} in {}",
                    library_file_name(name),
                    searched.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", ")
                )?;
                if known.is_empty() {
                    write!(f, " (no plugins there at all: build them with `cargo build --release`)")?;
                } else {
                    write!(f, "; known plugins: {}", known.join(", "))?;
                }
                let skipped = skipped_folders();
                if !skipped.is_empty() {
                    let shown: Vec<String> = skipped.iter().map(|p| p.display().to_string()).collect();
                    write!(f, "; not searched, being world-writable: {}", shown.join(", "))?;
                }
                Ok(())
            }
        }
    }
}

/// Resolves a scenario's `plugin` value against `base_dir` and the plugin path.
pub fn resolve(spec: &str, base_dir: &Path) -> Result<PathBuf, ResolveError> {
    if looks_like_path(spec) {
        let p = Path::new(spec);
        let p = if p.is_absolute() { p.to_path_buf() } else { base_dir.join(p) };
        return if p.exists() { Ok(p) } else { Err(ResolveError::Missing(p)) };
    }
    let file = library_file_name(spec);
    let searched = search_path();
    for dir in &searched {
        let candidate = dir.join(&file);
        if candidate.is_file() {
            return Ok(candidate);
        }
    }
    Err(ResolveError::Unknown { name: spec.to_string(), known: known_plugins(&searched), searched })
}

/// Plugin names of the libraries on the path that carry a tailhook description
/// (judged by name only: `lib<name>.so` files next to the tailhook binary).
pub fn known_plugins(dirs: &[PathBuf]) -> Vec<String> {
    let mut names = Vec::new();
    for dir in dirs {
        let Ok(entries) = std::fs::read_dir(dir) else { continue };
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            if let Some(stem) = name
                .strip_prefix(std::env::consts::DLL_PREFIX)
                .and_then(|n| n.strip_suffix(std::env::consts::DLL_SUFFIX))
            {
                names.push(stem.replace('_', "-"));
            }
        }
    }
    names.sort();
    names.dedup();
    names
}

/// Builds every unit plugin of this source tree with cargo, in the profile of
/// the running executable (a test or bench binary under `target/<profile>/deps`),
/// so that a fresh `cargo test` or `cargo bench` finds the plugins its tests load.
/// Does nothing when the executable is not in a cargo target folder.
pub fn build_plugins_from_source(workspace_root: &Path) -> std::io::Result<()> {
    let exe = std::env::current_exe()?;
    let Some(deps) = exe.parent() else { return Ok(()) };
    let profile_dir = if deps.ends_with("deps") { deps.parent() } else { Some(deps) };
    let Some(profile_dir) = profile_dir else { return Ok(()) };
    let Some(target_dir) = profile_dir.parent() else { return Ok(()) };
    let profile = profile_dir.file_name().and_then(|n| n.to_str()).unwrap_or("debug");
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut cmd = std::process::Command::new(cargo);
    cmd.current_dir(workspace_root).arg("build").arg("--workspace").arg("--quiet").arg("--target-dir").arg(target_dir);
    match profile {
        "debug" => {}
        "release" => {
            cmd.arg("--release");
        }
        other => {
            cmd.arg("--profile").arg(other);
        }
    }
    let status = cmd.status()?;
    if status.success() {
        Ok(())
    } else {
        Err(std::io::Error::other(format!("cargo build of the plugins failed: {status}")))
    }
}
