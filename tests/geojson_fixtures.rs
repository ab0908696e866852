//! Snapshot tests of the GeoJSON of small fixture junctions (T, X, Y, 5-leg, skewed, roundabout),
//! so any change to the shapes, lanes or relations shows up as a reviewable diff. The preview of
//! each is written next to the snapshots' temporary files for a look when one changes.

mod common;

use common::fixtures::named;
use roadgen::write::{OUTPUTS, OutputOptions, write_outputs};
use roadgen::{BuildOptions, build, pipeline::Silent};

fn check(name: &str) {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join(format!("{name}.osm"));
    std::fs::write(&input, named(name)).unwrap();
    let outcome = build(&input, &BuildOptions::default(), &Silent).unwrap();
    let q = &outcome.summary().network.quality;
    assert_eq!(
        (
            q.invalid_intersection_polygons,
            q.overlapping_links,
            q.seam_gaps
        ),
        (0, 0, 0),
        "{name}: {q:?}"
    );
    let formats: Vec<_> = OUTPUTS.iter().filter(|f| f.name == "geojson").collect();
    let written = write_outputs(
        dir.path(),
        name,
        &formats,
        &outcome,
        &OutputOptions::default(),
    )
    .unwrap();
    let text = std::fs::read_to_string(&written[0]).unwrap();
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path("../snapshots");
    settings.set_prepend_module_to_snapshot(false);
    settings.bind(|| insta::assert_snapshot!(format!("geojson_{name}"), text));
}

#[test]
fn t_junction() {
    check("t");
}

#[test]
fn x_junction() {
    check("x");
}

#[test]
fn y_junction() {
    check("y");
}

#[test]
fn five_legs() {
    check("five");
}

#[test]
fn skewed_x() {
    check("skewed");
}

#[test]
fn roundabout_entries() {
    check("roundabout");
}

/// A slip road joining a 70 mph trunk carriageway at a shallow angle (as the A1's at Rutland's
/// node 4034531594): it runs within the carriageway's width for over 100 m before the node. The
/// Intersection reaches out to where the two part, so no Link overlaps another, by our measure and
/// by GEOS's.
#[test]
fn a_fast_slip_road_merging_at_a_shallow_angle_overlaps_nothing() {
    use common::fixtures::{osm_node, osm_way};
    let mut s = String::from("<osm version=\"0.6\">\n");
    for (id, x, y) in [
        (1, 0.0, -400.0),
        (2, 0.0, 0.0),
        (3, 0.0, 200.0),
        (5, 40.0, -300.0),
        (6, 8.0, -180.0),
    ] {
        s += &osm_node(id, x, y);
    }
    let trunk = [
        ("highway", "trunk"),
        ("oneway", "yes"),
        ("lanes", "2"),
        ("maxspeed", "70 mph"),
    ];
    s += &osm_way(10, &[1, 2], &trunk);
    s += &osm_way(11, &[2, 3], &trunk);
    s += &osm_way(
        12,
        &[5, 6, 2],
        &[("highway", "trunk_link"), ("oneway", "yes")],
    );
    s += "</osm>\n";
    let dir = tempfile::tempdir().unwrap();
    let o = common::fixtures::build(dir.path(), "merge", &s);
    let q = &o.summary().network.quality;
    assert_eq!(q.overlapping_links, 0, "{:?}", q.examples);
    let formats: Vec<_> = OUTPUTS.iter().filter(|f| f.name == "geojson").collect();
    let written =
        write_outputs(dir.path(), "merge", &formats, &o, &OutputOptions::default()).unwrap();
    if let Some(checker) = common::shared_tool("check-geojson") {
        let r = common::run_checker(&checker, &[written[0].to_str().unwrap()]);
        assert_eq!(r["result"], "PASS", "{}", r["output"]);
    }
}

/// A T junction of two bridges over a residential street, and a ground road joining one bridge's
/// far end: the Intersections say the level their roads share (the T's), or null (the bridge's
/// end, where a ground road and a bridge meet).
#[test]
fn intersections_say_their_level() {
    use common::{osm_node, osm_way};
    let mut s = String::from("<osm version=\"0.6\">\n");
    for (id, x, y) in [
        (1, -100.0, 0.0),
        (2, 0.0, 0.0),
        (3, 100.0, 0.0),
        (4, 0.0, 100.0),
        (5, -30.0, -80.0),
        (6, 30.0, 80.0),
        (7, 100.0, -100.0),
        (8, 200.0, 0.0),
    ] {
        s += &osm_node(id, x, y);
    }
    let bridge = [("highway", "primary"), ("bridge", "yes"), ("layer", "1")];
    s += &osm_way(10, &[1, 2, 3], &bridge);
    s += &osm_way(11, &[2, 4], &bridge);
    s += &osm_way(12, &[5, 6], &[("highway", "residential")]);
    s += &osm_way(13, &[3, 7], &[("highway", "primary")]);
    s += &osm_way(14, &[3, 8], &[("highway", "primary")]);
    s += "</osm>\n";
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("levels.osm");
    std::fs::write(&input, s).unwrap();
    let outcome = build(&input, &BuildOptions::default(), &Silent).unwrap();
    let formats: Vec<_> = OUTPUTS.iter().filter(|f| f.name == "geojson").collect();
    let written = write_outputs(
        dir.path(),
        "levels",
        &formats,
        &outcome,
        &OutputOptions::default(),
    )
    .unwrap();
    let text = std::fs::read_to_string(&written[0]).unwrap();
    let json: serde_json::Value = serde_json::from_str(&text).unwrap();
    let levels: Vec<(serde_json::Value, serde_json::Value)> = json["features"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| &f["properties"])
        .filter(|p| p["layer"] == "intersections")
        .map(|p| (p["layer_index"].clone(), p["bridge"].clone()))
        .collect();
    let on_bridge = (serde_json::json!(1), serde_json::json!(true));
    let mixed = (serde_json::Value::Null, serde_json::Value::Null);
    assert_eq!(levels.len(), 2, "{levels:?}");
    assert!(
        levels.contains(&on_bridge) && levels.contains(&mixed),
        "{levels:?}"
    );
}
