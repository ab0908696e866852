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

/// An OSM XML node `x`, `y` metres east and north of 42.5 N, 1.5 E (the fixtures' origin).
pub fn osm_node(id: i64, x: f64, y: f64) -> String {
    let lat = 42.5 + y / 111_320.0;
    let lon = 1.5 + x / (111_320.0 * 42.5f64.to_radians().cos());
    format!("<node id=\"{id}\" lat=\"{lat:.9}\" lon=\"{lon:.9}\"/>\n")
}

/// An OSM XML way.
pub fn osm_way(id: i64, refs: &[i64], tags: &[(&str, &str)]) -> String {
    let mut s = format!("<way id=\"{id}\">");
    for r in refs {
        s += &format!("<nd ref=\"{r}\"/>");
    }
    for (k, v) in tags {
        s += &format!("<tag k=\"{k}\" v=\"{v}\"/>");
    }
    s + "</way>\n"
}
