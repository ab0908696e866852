//! Paths mapped on a road's surface are moved out beside it (stage `aside`): a footway drawn
//! 1.5 m from a primary road's centre line, as OSM maps sidewalks and cycle tracks of their own.

mod common;

use common::{osm_node, osm_way};
use roadgen::geometry::polyline::distance_to;
use roadgen::{BuildOptions, Outcome, build, pipeline::Silent};

/// A two-way primary road 200 m long, and a footway `gap` metres north of it; with `joined`, the
/// footway's ends are junctions of three footways, one leading north and one on along the
/// road (else dead ends).
fn footway_beside(gap: f64, joined: bool) -> Outcome {
    let mut s = String::from("<osm version=\"0.6\">\n");
    s += &osm_node(1, 0.0, 0.0);
    s += &osm_node(2, 200.0, 0.0);
    s += &osm_node(3, 0.0, gap);
    s += &osm_node(4, 200.0, gap);
    s += &osm_node(5, 0.0, 60.0);
    s += &osm_node(6, 200.0, 60.0);
    s += &osm_way(10, &[1, 2], &[("highway", "primary")]);
    s += &osm_way(20, &[3, 4], &[("highway", "footway")]);
    if joined {
        s += &osm_node(7, -50.0, gap);
        s += &osm_node(8, 250.0, gap);
        for (way, from, to) in [(30, 3, 5), (40, 4, 6), (50, 3, 7), (60, 4, 8)] {
            s += &osm_way(way, &[from, to], &[("highway", "footway")]);
        }
    }
    s += "</osm>\n";
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("aside.osm");
    std::fs::write(&input, s).unwrap();
    let options = BuildOptions {
        extra_classes: vec!["footway".into()],
        ..BuildOptions::default()
    };
    build(&input, &options, &Silent).unwrap()
}

const MOVED: &str = "path mapped on a road's surface moved out beside it";

#[test]
fn a_footway_on_the_road_moves_out_beside_it() {
    let o = footway_beside(1.5, false);
    let n = o.network();
    let road = |way| n.roads.iter().find(|r| r.way_id == way).unwrap();
    let (primary, footway) = (road(10), road(20));
    let need = (primary.attrs.width + footway.attrs.width) / 2.0;
    assert!(
        need > 3.0,
        "the fixture must overlap: {need} m needed, 1.5 m mapped"
    );
    // Every point of the footway clears the primary road's surface; the primary road stays.
    for p in &footway.seg_axis {
        let d = distance_to(&primary.axis, *p);
        assert!(d >= need - 1e-6, "{d} < {need}");
    }
    // The primary road keeps its axis: a straight line 200 m long.
    assert_eq!(primary.axis.len(), 2, "{:?}", primary.axis);
    assert!((roadgen::geometry::polyline::length(&primary.axis) - 200.0).abs() < 0.5);
    let q = &o.summary().network.quality;
    assert_eq!(
        (q.gis_overlapping_pairs, q.overlapping_links),
        (0, 0),
        "{q:?}"
    );
    assert_eq!(o.diagnostics().count(MOVED), 1, "{:?}", o.diagnostics());
    assert_eq!(o.summary().network.passes.paths_moved_aside, 1);
}

#[test]
fn a_footway_between_junctions_keeps_its_ends_and_bends_out() {
    let o = footway_beside(1.5, true);
    let n = o.network();
    let road = |way| n.roads.iter().find(|r| r.way_id == way).unwrap();
    let (primary, footway) = (road(10), road(20));
    let need = (primary.attrs.width + footway.attrs.width) / 2.0;
    // The ends stay on their junction nodes; the middle clears the road; the bend is gentle.
    let (first, last) = (footway.axis[0], *footway.axis.last().unwrap());
    for end in [first, last] {
        assert!(
            (distance_to(&primary.axis, end) - 1.5).abs() < 0.05,
            "{end:?}"
        );
    }
    let middle = footway
        .axis
        .iter()
        .filter(|p| p.distance(first) > 20.0 && p.distance(last) > 20.0)
        .map(|p| distance_to(&primary.axis, *p))
        .fold(f64::INFINITY, f64::min);
    assert!(middle >= need - 1e-6, "{middle} < {need}");
    // The offset from the road changes by at most 1 in 4 along the footway.
    let steepest = footway
        .axis
        .windows(2)
        .map(|w| {
            let (d0, d1) = (
                distance_to(&primary.axis, w[0]),
                distance_to(&primary.axis, w[1]),
            );
            (d1 - d0).abs() / w[0].distance(w[1])
        })
        .fold(0.0, f64::max);
    let profile: Vec<(f64, f64)> = footway
        .axis
        .iter()
        .map(|p| (p.distance(first), distance_to(&primary.axis, *p)))
        .collect();
    assert!(
        steepest <= 0.26,
        "a bend of 1 in {}: {profile:?}",
        1.0 / steepest
    );
}

#[test]
fn a_footway_clear_of_the_road_stays_where_it_is() {
    let o = footway_beside(8.0, false);
    let footway = o.network().roads.iter().find(|r| r.way_id == 20).unwrap();
    assert_eq!(footway.axis.len(), 2, "{:?}", footway.axis);
    assert_eq!(o.diagnostics().count(MOVED), 0);
}
