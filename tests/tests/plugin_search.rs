//! Plugins are found by name only in folders no other user can write to.
//! Regression (issue 16, item 11): a tailhook binary in a world-writable
//! folder made that folder (and the one above it) a plugin folder, so any
//! user could plant a library the next run would load by name.

use std::os::unix::fs::PermissionsExt;
use std::path::Path;
use std::process::Command;
use tailhook_tests::{plugin, tailhook_binary, workspace_root};

/// `tailhook check` of the two-mass scenario with the binary and the two
/// plugins it names copied into `dir` at `mode`.
fn check_from(dir: &Path, mode: u32) -> std::process::Output {
    std::fs::create_dir_all(dir).unwrap();
    let exe = dir.join("tailhook");
    std::fs::copy(tailhook_binary(), &exe).unwrap();
    for name in ["twomass-left", "twomass-right"] {
        let lib = plugin(name);
        std::fs::copy(&lib, dir.join(lib.file_name().unwrap())).unwrap();
    }
    std::fs::set_permissions(dir, std::fs::Permissions::from_mode(mode)).unwrap();
    let out = Command::new(&exe)
        .args(["check"])
        .arg(workspace_root().join("scenarios/verification/two_mass_oscillator.toml"))
        .env_remove("TAILHOOK_PLUGIN_PATH")
        .output()
        .unwrap();
    std::fs::set_permissions(dir, std::fs::Permissions::from_mode(0o755)).unwrap();
    out
}

#[test]
fn a_world_writable_folder_is_never_searched_for_plugins() {
    let d = tempfile::tempdir().unwrap();
    let trusted = check_from(&d.path().join("owned"), 0o755);
    assert!(trusted.status.success(), "{}", String::from_utf8_lossy(&trusted.stderr));
    let open = check_from(&d.path().join("open"), 0o777);
    let stderr = String::from_utf8_lossy(&open.stderr);
    assert_eq!(open.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("twomass-left"), "{stderr}");
    assert!(stderr.contains("not searched, being world-writable"), "the message says why: {stderr}");
}
