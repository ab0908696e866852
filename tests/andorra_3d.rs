//! The whole Andorra extract in 3D (issues 7 and 8): one build with the terrain mesh feeds both
//! mesh writers, so the longest build of the test suite runs once.

mod common;

use common::build_with_terrain;
use common::{city, glb, shared_data, surface_height_errors};

/// The whole extract with its DEM, built once with its terrain (the longest build of the tests),
/// through both mesh writers: each file passes its checker and the roads close on the terrain, and
/// the road triangles of the ground mesh sit on their own surfaces (all but where two overlap).
#[test]
fn andorra_glb_and_city_json_are_valid_and_watertight() {
    let (Some(pbf), Some(tif)) = (
        shared_data("andorra/andorra-2021-06-22.osm.pbf"),
        shared_data("andorra/andorra_srtm3_dem.tif"),
    ) else {
        return;
    };
    let o = build_with_terrain(&pbf, tif);
    let dir = tempfile::tempdir().unwrap();
    let file = glb::write(&o, dir.path());
    eprintln!("{} bytes", std::fs::metadata(&file).unwrap().len());
    glb::assert_valid(&file);
    glb::assert_watertight(&file);
    // Issue 20: 168 degenerate triangles and one edge of four triangles before the ground mesh
    // was repaired, and then a few where the outlines of two roads side by side at heights a
    // metre apart cross (vertices a fraction of a millimetre apart in plan, collapsed since).
    let (degenerate, crowded) = glb::ground_topology(&glb::read(&file));
    eprintln!("ground: {degenerate} degenerate triangles, {crowded} edges of 3+ triangles");
    assert_eq!((degenerate, crowded), (0, 0));
    std::fs::remove_file(&file).unwrap();
    let (worst, off, n) = surface_height_errors(o.network());
    eprintln!("{off} of {n} road vertices more than 1 cm off their surface, worst {worst:.2} m");
    assert!((off as f64) < 0.005 * n as f64, "{off} of {n}");

    let file = city::write(&o, dir.path());
    eprintln!("{} bytes", std::fs::metadata(&file).unwrap().len());
    city::assert_valid(&file);
    let json = city::read(&file);
    let r = city::measure(&json);
    eprintln!("{r:#?}");
    let net = o.network();
    assert_eq!(r.objects["Road/section"], net.roads.len());
    assert_eq!(r.objects["Road/intersection"], net.intersections.len());
    assert!(
        r.objects["Bridge"] > 100 && r.objects["Tunnel"] > 10,
        "{:?}",
        r.objects
    );
    assert_eq!(r.orphan_sections, 0);
    assert!(r.road_boundary_edges > 100_000);
    assert_eq!(
        r.boundary_edges_off_tin, 0,
        "road outline edges the TIN lacks"
    );
    assert_eq!((r.unused_vertices, r.duplicate_vertices), (0, 0));
}
