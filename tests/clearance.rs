//! Surfaces that overlap without meeting are cut back (pass `clearance`): a service road drawn
//! closer beside a street than even the narrowest lanes fit.

mod common;

use common::{osm_node, osm_way};
use roadgen::geometry::polygon::area;
use roadgen::{BuildOptions, Outcome, build, pipeline::Silent};

/// A primary road and a one-way service road 1.8 m beside it, each 100 m long, not connected.
fn side_by_side(gap: f64) -> Outcome {
    let mut s = String::from("<osm version=\"0.6\">\n");
    s += &osm_node(1, 0.0, 0.0);
    s += &osm_node(2, 100.0, 0.0);
    s += &osm_node(3, 0.0, gap);
    s += &osm_node(4, 100.0, gap);
    s += &osm_way(10, &[1, 2], &[("highway", "primary"), ("oneway", "yes")]);
    s += &osm_way(20, &[3, 4], &[("highway", "service"), ("oneway", "yes")]);
    s += "</osm>\n";
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("side.osm");
    std::fs::write(&input, s).unwrap();
    build(&input, &BuildOptions::default(), &Silent).unwrap()
}

#[test]
fn the_lesser_road_yields_and_keeps_its_axis() {
    let o = side_by_side(1.8);
    let n = o.network();
    let q = &o.summary().network.quality;
    assert_eq!(
        (q.overlapping_links, q.invalid_link_polygons),
        (0, 0),
        "{q:?}"
    );
    let warned = o.diagnostics().count(roadgen::stages::clearance::CUT_BACK);
    assert_eq!(warned, 1, "{:?}", o.diagnostics());
    let road = |way| n.roads.iter().find(|r| r.way_id == way).unwrap();
    let (primary, service) = (road(10), road(20));
    // The primary road keeps its full surface; the service road's right Link (towards the
    // primary road) lost the strip under it, its left Link nothing.
    let full = |r: &roadgen_ir::Road| length(&r.seg_axis) * r.attrs.width / 2.0;
    let road_of = |l: roadgen_ir::LinkId| &n.roads[n.links[l].road.index()];
    for l in [primary.left_link, primary.right_link, service.left_link] {
        let a = area(&n.links[l].polygon);
        assert!(
            (a - full(road_of(l))).abs() < 0.5,
            "{a} vs {}",
            full(road_of(l))
        );
    }
    let right = &n.links[service.right_link];
    // The gap in the local projection (the fixture's 1.8 m are in degrees of latitude).
    let gap = roadgen::geometry::polyline::distance_to(&primary.seg_axis, service.seg_axis[0]);
    let overlap =
        length(&service.seg_axis) * ((primary.attrs.width + service.attrs.width) / 2.0 - gap);
    assert!(overlap > 10.0, "the fixture must overlap: {overlap} m²");
    assert!(
        (area(&right.polygon) - (full(service) - overlap)).abs() < 0.5,
        "{} vs {}",
        area(&right.polygon),
        full(service) - overlap
    );
    // The Seg_Axis is still an edge of the cut Link, point for point, and its boundary (now the
    // primary road's edge) runs from cut point to cut point within the service road's half.
    for p in &service.seg_axis {
        assert!(right.polygon.iter().any(|q| q.distance(*p) < 1e-9));
    }
    assert!(right.boundary.len() >= 2);
    for p in &right.boundary {
        let d = roadgen::geometry::polyline::distance_to(&service.seg_axis, *p);
        assert!(d <= service.attrs.width / 2.0 + 1e-6, "{d}");
    }
}

#[test]
fn roads_far_enough_apart_are_left_alone() {
    let o = side_by_side(10.0);
    let n = o.network();
    assert_eq!(
        o.diagnostics().count(roadgen::stages::clearance::CUT_BACK),
        0
    );
    for l in &n.links {
        let r = &n.roads[l.road];
        assert!((area(&l.polygon) - length(&r.seg_axis) * r.attrs.width / 2.0).abs() < 0.5);
    }
}

fn length(p: &[roadgen_ir::Point2]) -> f64 {
    roadgen::geometry::polyline::length(p)
}
