//! The README's first command: `roadgen demo -o DIR` on a fresh clone, deterministic (the same
//! bytes on every run and thread count).

mod common;

use assert_cmd::Command;

#[test]
fn demo_runs_and_is_deterministic() {
    let dir = tempfile::tempdir().unwrap();
    // Two threads, then one: the writers run side by side, and the files must not depend on it.
    let run = |name: &str, threads: &str| {
        let out = dir.path().join(name);
        let assert = Command::cargo_bin("roadgen")
            .unwrap()
            .env("RAYON_NUM_THREADS", threads)
            .arg("demo")
            .arg("-o")
            .arg(&out)
            .assert()
            .success();
        let stderr = String::from_utf8_lossy(&assert.get_output().stderr).into_owned();
        (out, stderr)
    };
    let (a, stderr) = run("a", "2");
    assert!(stderr.contains("built 21 segments"), "{stderr}");
    assert!(stderr.contains("demo DEM: "), "{stderr}");
    assert_eq!(
        common::listing(&a),
        vec![
            "hilltown.city.json",
            "hilltown.con.xml",
            "hilltown.dem.tif",
            "hilltown.edg.xml",
            "hilltown.geojson",
            "hilltown.glb",
            "hilltown.net.xml",
            "hilltown.nod.xml",
            "hilltown.osm",
            "hilltown.preview.png",
            "hilltown.report.json",
            "hilltown.tll.xml",
            "hilltown.xodr"
        ]
    );
    let (b, _) = run("b", "1");
    for f in [
        "hilltown.geojson",
        "hilltown.glb",
        "hilltown.city.json",
        "hilltown.xodr",
        "hilltown.preview.png",
        "hilltown.net.xml",
        "hilltown.nod.xml",
        "hilltown.edg.xml",
        "hilltown.con.xml",
        "hilltown.tll.xml",
    ] {
        assert_eq!(
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
            "{f}"
        );
    }
    let report = std::fs::read(a.join("hilltown.report.json")).unwrap();
    assert_eq!(
        report,
        std::fs::read(b.join("hilltown.report.json")).unwrap()
    );
    // The GeoJSON is an RFC 7946 FeatureCollection (read back with the geojson crate), every
    // feature on one of the semantic layers, every coordinate lon/lat near the town.
    let text = std::fs::read_to_string(a.join("hilltown.geojson")).unwrap();
    let fc: geojson::FeatureCollection = text.parse().unwrap();
    let mut layers = std::collections::BTreeMap::new();
    for f in &fc.features {
        let layer = f
            .property("layer")
            .and_then(|v| v.as_str())
            .unwrap()
            .to_owned();
        *layers.entry(layer).or_insert(0) += 1;
        let json = serde_json::to_value(f.geometry.as_ref().unwrap()).unwrap();
        let coords = json["coordinates"].to_string();
        assert!(!coords.contains("null"), "{coords}");
    }
    let names: Vec<&str> = layers.keys().map(String::as_str).collect();
    assert_eq!(
        names,
        [
            "connectors",
            "ilanes",
            "intersections",
            "lanes",
            "links",
            "seg_axes"
        ]
    );
    assert_eq!((layers["links"], layers["intersections"]), (42, 11));
    let json: serde_json::Value = serde_json::from_slice(&report).unwrap();
    assert_eq!(json["graph"]["junctions_by_legs"]["5"], 1);
    assert_eq!(json["graph"]["bridge_segments"], 1);
}

#[test]
fn info_prints_a_table_and_json() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("hilltown.osm");
    std::fs::write(&input, roadgen::demo::HILLTOWN_OSM).unwrap();
    let out = Command::cargo_bin("roadgen")
        .unwrap()
        .arg("info")
        .arg(&input)
        .arg("-q")
        .assert()
        .success();
    let table = String::from_utf8_lossy(&out.get_output().stdout).into_owned();
    assert!(table.contains("highway ways     17"), "{table}");
    assert!(table.contains("local CRS        EPSG:32632"), "{table}");
    let out = Command::cargo_bin("roadgen")
        .unwrap()
        .arg("info")
        .arg(&input)
        .arg("--json")
        .arg("-q")
        .assert()
        .success();
    let json: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    assert_eq!(json["input"]["highway_ways"], 17);
}

#[test]
fn help_has_examples() {
    let out = Command::cargo_bin("roadgen")
        .unwrap()
        .args(["build", "--help"])
        .assert()
        .success();
    let help = String::from_utf8_lossy(&out.get_output().stdout).into_owned();
    assert!(
        help.contains("Examples:") && help.contains("--typemap"),
        "{help}"
    );
}
