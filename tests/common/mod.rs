//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// A file under `../shared/data`. Outside CI, a missing `../shared` skips the test with a printed
/// reason (a user's clone); in CI (`CI=true`) it fails, so the real-data tests always run there.
pub fn shared_data(relative: &str) -> Option<PathBuf> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/data")
        .join(relative);
    if path.exists() {
        return Some(path);
    }
    if std::env::var("CI").is_ok_and(|v| v == "true" || v == "1") {
        panic!(
            "{} is missing; CI must run with ../shared beside the clone",
            path.display()
        );
    }
    eprintln!(
        "skipped: {} is not here (../shared is not beside this clone)",
        path.display()
    );
    None
}

/// An external tool on PATH; missing is a skip outside CI and a failure in CI (.ci/run installs it).
pub fn tool(name: &str) -> bool {
    let found = Command::new(name)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !found {
        if std::env::var("CI").is_ok_and(|v| v == "true" || v == "1") {
            panic!("{name} is not installed; .ci/run installs it");
        }
        eprintln!("skipped: {name} is not installed");
    }
    found
}

pub fn run_tool(cmd: &mut Command) {
    let out = cmd.output().expect("tool runs");
    assert!(
        out.status.success(),
        "{cmd:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Files in `dir`, names sorted (for checking that a failed run left nothing behind).
pub fn listing(dir: &Path) -> Vec<String> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut names: Vec<String> = entries
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}
