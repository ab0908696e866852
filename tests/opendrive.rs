//! The OpenDRIVE writer: the `.xodr` of small fixtures is pinned by snapshots; the demo, the
//! Andorra la Vella clip and the whole Andorra extract (all with their DEMs) read back within the
//! issue's tolerances of the network they came from (reference line ≤ 5 cm from the Seg_Axis, lane
//! borders ≤ 10 cm from the Link boundaries, elevation ≤ 1 cm from the profile, linked lanes
//! ≤ 1 cm apart) and pass `check-xodr` (ASAM XSD 1.8, qc-opendrive, netconvert, pyxodr).

mod common;

use common::fixtures::named;
use common::xodr::{Fidelity, measure};
use common::{build_with_dem, demo_3d, run_checker, shared_data, shared_tool};
use roadgen::{BuildOptions, Outcome, build, pipeline::Silent};
use std::path::Path;

fn xodr_text(o: &Outcome) -> String {
    let mut out = Vec::new();
    roadgen_opendrive::write_xodr(o.network(), &mut out).unwrap();
    String::from_utf8(out).unwrap()
}

fn assert_faithful(f: &Fidelity) {
    eprintln!("{f:?}");
    assert!(f.reference_line <= 0.05, "{f:?}");
    assert!(f.lane_borders <= 0.10, "{f:?}");
    assert!(f.elevation <= 0.01, "{f:?}");
    assert!(f.link_gap <= 0.01 && f.link_step <= 0.01, "{f:?}");
    assert_eq!(f.signals_in_place, f.signalised_entries, "{f:?}");
    assert_eq!(f.stray_signals, 0, "{f:?}");
}

/// check-xodr passes: the 1.8 schema, every qc-opendrive rule without an error (its smoothness
/// rule holds linked lanes to 1 cm, evaluated exactly), netconvert imports it, and pyxodr's largest
/// gap between linked lanes' centre lines is at most `max_gap`. pyxodr resamples every road at
/// half a metre and takes a lane's end direction from the last sample step, which is why every
/// Seg_Axis ends in a straight metre (`stages::ends::STRAIGHT_END`); our exact figure is
/// `Fidelity::link_gap`. Last, libOpenDRIVE (odrviewer.io's and GDAL's reader) loads it without
/// a single warning.
fn assert_checks(xodr: &str, dir: &Path, max_gap: &str) {
    let Some(checker) = shared_tool("check-xodr") else {
        return;
    };
    let file = dir.join("out.xodr");
    std::fs::write(&file, xodr).unwrap();
    let r = run_checker(
        &checker,
        &[
            file.to_str().unwrap(),
            "--max-gap",
            max_gap,
            "--strict-libopendrive",
        ],
    );
    assert_eq!(
        r.get("result").map(String::as_str),
        Some("PASS"),
        "{}",
        r["output"]
    );
    for key in ["qc_errors", "xsd_errors", "netconvert_errors"] {
        let v = r[key].split_whitespace().next().unwrap();
        assert_eq!(v, "0", "{key}: {}", r["output"]);
    }
}

/// check-xodr's steps for a file too large for its schema step (`scripts/check-xodr-large.py`,
/// with check-xodr's own venv, which running check-xodr once installs).
fn large_check(file: &Path, max_gap: &str) -> Option<std::collections::BTreeMap<String, String>> {
    let checker = shared_tool("check-xodr")?;
    let sample = shared_tool("samples/valid-curve-1.8.xodr")?;
    run_checker(&checker, &[sample.to_str().unwrap()]);
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/check-xodr-large.py");
    Some(run_checker(
        &common::sumo_binary("python"),
        &[
            script.to_str().unwrap(),
            file.to_str().unwrap(),
            "--max-gap",
            max_gap,
        ],
    ))
}

#[test]
fn the_large_file_check_agrees_with_check_xodr_on_its_samples() {
    let samples = [
        ("valid-curve-1.8.xodr", "PASS"),
        ("broken-schema-1.8.xodr", "FAIL (xsd netconvert pyxodr)"),
        ("broken-gap-1.8.xodr", "FAIL (asam-qc pyxodr)"),
    ];
    for (name, want) in samples {
        let Some(file) = shared_tool(&format!("samples/{name}")) else {
            return;
        };
        let r = large_check(&file, "0.1").unwrap();
        assert_eq!(r["result"], want, "{name}: {}", r["output"]);
    }
}

/// The fixture's `.xodr` is pinned, reads back within the tolerances and passes the checker.
fn fixture(name: &str) {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join(format!("{name}.osm"));
    std::fs::write(&input, named(name)).unwrap();
    let o = build(&input, &BuildOptions::default(), &Silent).unwrap();
    let xodr = xodr_text(&o);
    insta::with_settings!({snapshot_path => "../snapshots", prepend_module_to_snapshot => false}, {
        insta::assert_snapshot!(format!("opendrive_{name}"), xodr);
    });
    assert_faithful(&measure(o.network(), &xodr));
    assert_checks(&xodr, dir.path(), "0.01");
}

#[test]
fn t_junction() {
    fixture("t");
}

#[test]
fn x_junction() {
    fixture("x");
}

#[test]
fn roundabout_entries() {
    fixture("roundabout");
}

#[test]
fn bridge_over_a_road() {
    fixture("bridge");
}

#[test]
fn demo_reads_back_and_passes_the_checker() {
    let dir = tempfile::tempdir().unwrap();
    let o = demo_3d(dir.path());
    let xodr = xodr_text(&o);
    let f = measure(o.network(), &xodr);
    assert!(
        f.signalised_entries > 0,
        "the demo has a signalised junction: {f:?}"
    );
    assert_faithful(&f);
    // The same network gives the same bytes.
    assert_eq!(xodr, xodr_text(&o));
    assert_checks(&xodr, dir.path(), "0.01");
}

#[test]
fn andorra_clip_reads_back_and_passes_the_checker() {
    let (Some(clip), Some(hgt)) = (
        shared_data("andorra/andorra-la-vella-clip-2021-06-22.osm"),
        shared_data("andorra/N42E001.hgt.zip"),
    ) else {
        return;
    };
    let o = build_with_dem(&clip, hgt);
    let xodr = xodr_text(&o);
    assert_faithful(&measure(o.network(), &xodr));
    let dir = tempfile::tempdir().unwrap();
    assert_checks(&xodr, dir.path(), "0.01");
}

/// The whole extract on its SRTM GeoTIFF, read back, and checked by check-xodr's steps with the
/// schema step split (check-xodr itself takes hours on this 47 MB file, in the XSD's identity
/// constraints).
#[test]
fn andorra_whole_reads_back() {
    let (Some(pbf), Some(tif)) = (
        shared_data("andorra/andorra-2021-06-22.osm.pbf"),
        shared_data("andorra/andorra_srtm3_dem.tif"),
    ) else {
        return;
    };
    let o = build_with_dem(&pbf, tif);
    let xodr = xodr_text(&o);
    let f = measure(o.network(), &xodr);
    eprintln!("{f:?}");
    assert!(f.reference_line <= 0.05, "{f:?}");
    assert!(f.elevation <= 0.01, "{f:?}");
    assert!(f.link_gap <= 0.01 && f.link_step <= 0.01, "{f:?}");
    assert!(f.lane_borders <= 0.10, "{f:?}");
    assert!(f.signalised_entries > 0, "{f:?}");
    assert_eq!(f.signals_in_place, f.signalised_entries, "{f:?}");
    assert_eq!(f.stray_signals, 0, "{f:?}");
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("andorra.xodr");
    std::fs::write(&file, &xodr).unwrap();
    if let Some(r) = large_check(&file, "0.01") {
        assert_eq!(r["result"], "PASS", "{}", r["output"]);
        for key in [
            "qc_errors",
            "xsd_errors",
            "xsd_identity_errors",
            "netconvert_errors",
        ] {
            let v = r[key].split_whitespace().next().unwrap();
            assert_eq!(v, "0", "{key}: {}", r["output"]);
        }
    }
    libopendrive_loads_without_a_warning(&file);
}

/// check-xodr's libOpenDRIVE step alone (the schema step of a whole country takes hours): the
/// file loads, meshes and routes with no warning, linked lanes within 1 cm in 3D.
fn libopendrive_loads_without_a_warning(file: &Path) {
    let Some(checker) = shared_tool("check-xodr") else {
        return;
    };
    let r = run_checker(
        &checker,
        &[
            file.to_str().unwrap(),
            "--libopendrive-only",
            "--strict-libopendrive",
            "--max-gap",
            "0.01",
        ],
    );
    assert_eq!(r["result"], "PASS", "{}", r["output"]);
    assert_eq!(r["libopendrive_warnings"], "0", "{}", r["output"]);
}
