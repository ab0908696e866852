//! Every input a fuzz target crashed on (`fuzz/regressions/<target>/`), through the same reader
//! as its target: each now reads or fails with an error naming the file, without panicking. The
//! `network` target's inputs are kept as the OSM XML they stood for.

use std::path::{Path, PathBuf};

fn cases(target: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/regressions")
        .join(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no cases in {}", dir.display());
    files
}

/// The case's error, which must name it; `None` if it read.
fn error_naming<T, E: std::fmt::Display>(path: &Path, r: Result<T, E>) -> Option<String> {
    let e = r.err()?.to_string();
    let name = path.file_name().unwrap().to_string_lossy();
    assert!(e.contains(&*name), "{e}");
    Some(e)
}

#[test]
fn geotiff_cases_are_errors() {
    for path in cases("geotiff") {
        let e = error_naming(&path, roadgen_dem::read_geotiff(&path, None));
        assert!(e.is_some(), "{} read", path.display());
    }
}

#[test]
fn imagery_cases_are_errors() {
    for path in cases("imagery") {
        let e = error_naming(&path, roadgen_dem::read_imagery(&path, Some(4326)));
        assert!(e.is_some(), "{} read", path.display());
    }
}

#[test]
fn network_cases_build_or_fail_cleanly() {
    for path in cases("network") {
        let options = roadgen::BuildOptions {
            allow_missing_nodes: true,
            ..Default::default()
        };
        match roadgen::build(&path, &options, &roadgen::pipeline::Silent) {
            Ok(outcome) => {
                let out = roadgen::write::OutputOptions::default();
                // As the fuzz target wrote them: these cases have no DEM.
                let formats: Vec<_> = roadgen::write::network_only_outputs(false).collect();
                let prepared = roadgen::write::Prepared::new(&outcome, &out, &formats);
                for format in formats {
                    for file in format.files {
                        (file.write)(&prepared, &mut std::io::sink()).unwrap();
                    }
                }
            }
            Err(e) => {
                error_naming(&path, Err::<(), _>(e));
            }
        }
    }
}

#[test]
fn geojson_cases_are_errors() {
    for path in cases("geojson") {
        let mapping = roadgen_ir::AttributeMapping::default();
        let e = error_naming(&path, roadgen_geojson::read_geojson(&path, &mapping));
        assert!(e.is_some(), "{} read", path.display());
    }
}
