//! The CityJSON writer (issue 8): cjval finds no error and no warning in the demo's file and the
//! bridge fixture's, and read back, the hierarchy holds (each section under its way) and the
//! ground-level road surfaces close on the TIN terrain (their outline edges are TIN edges, on the
//! same vertices). The whole Andorra extract is checked in `andorra_3d.rs`, with the glTF, on one
//! build.

mod common;

use common::city::{self, assert_valid, write};
use common::demo_3d;
use std::collections::BTreeSet;

#[test]
fn demo_city_json_is_valid_and_closes_on_the_terrain() {
    let dir = tempfile::tempdir().unwrap();
    let o = demo_3d(dir.path());
    let file = write(&o, dir.path());
    assert_valid(&file);
    let json = city::read(&file);
    let r = city::measure(&json);
    eprintln!("{r:#?}");
    let net = o.network();
    let ways: BTreeSet<i64> = net.roads.iter().map(|r| r.way_id).collect();
    assert_eq!(r.objects["Road/section"], net.roads.len());
    assert_eq!(r.objects["Road/intersection"], net.intersections.len());
    assert_eq!(r.objects["Road"], ways.len());
    assert_eq!(r.objects["TINRelief"], 1);
    assert_eq!(r.objects["Bridge"], 1, "the demo's one bridge");
    assert_eq!(r.orphan_sections, 0);
    assert!(r.surfaces["TrafficArea"] > 0 && r.surfaces["TransportationMarking"] > 0);
    assert!(r.road_boundary_edges > 0);
    assert_eq!(
        r.boundary_edges_off_tin, 0,
        "road outline edges the TIN lacks"
    );
    assert_eq!((r.unused_vertices, r.duplicate_vertices), (0, 0));
    assert_eq!(
        json["metadata"]["referenceSystem"],
        format!(
            "https://www.opengis.net/def/crs/EPSG/0/{}",
            net.georef.epsg.unwrap()
        )
    );
}

/// The bridge fixture's file (flat: no terrain; earcut surfaces, the deck's underside and sides)
/// is pinned, pretty-printed.
#[test]
fn bridge_fixture_city_json_is_pinned() {
    let dir = tempfile::tempdir().unwrap();
    let o = common::fixtures::build(dir.path(), "bridge", &common::fixtures::bridge());
    let file = write(&o, dir.path());
    assert_valid(&file);
    let json = city::read(&file);
    let r = city::measure(&json);
    assert_eq!(r.objects["Bridge"], 1);
    assert_eq!((r.unused_vertices, r.duplicate_vertices), (0, 0));
    let text = serde_json::to_string_pretty(&json).unwrap();
    insta::with_settings!({snapshot_path => "../snapshots", prepend_module_to_snapshot => false}, {
        insta::assert_snapshot!("cityjson_bridge", text);
    });
}
