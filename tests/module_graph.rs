//! The modules of every crate form no circle: `scripts/module-cycles.py` builds the `use` graph
//! (through re-exports) and fails on any strongly connected component of two or more modules.

use std::path::Path;
use std::process::Command;

#[test]
fn no_module_depends_on_itself_through_others() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = Command::new("python3")
        .arg(root.join("scripts/module-cycles.py"))
        .output()
        .expect("python3 runs");
    let report = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{report}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Every crate was looked at.
    assert!(
        report.contains("src: ") && report.contains("formats/opendrive/src: "),
        "{report}"
    );
}
