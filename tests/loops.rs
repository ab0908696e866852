//! Roads that come back to where they began: a turning loop at the end of a street, whose two
//! ends meet again at the junction where it closes. (A hairpin narrower than its road is tested
//! on real data: `tests/readers_clean.rs`, Porto.)

mod common;

use common::{osm_node, osm_way};
use roadgen::geometry::polygon::area;
use roadgen::{BuildOptions, Outcome, build, pipeline::Silent};

fn build_osm(name: &str, nodes: &[(i64, f64, f64)], ways: &[(i64, &[i64])]) -> Outcome {
    let mut s = String::from("<osm version=\"0.6\">\n");
    for &(id, x, y) in nodes {
        s += &osm_node(id, x, y);
    }
    for (id, refs) in ways {
        s += &osm_way(*id, refs, &[("highway", "service")]);
    }
    s += "</osm>\n";
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join(format!("{name}.osm"));
    std::fs::write(&input, s).unwrap();
    build(&input, &BuildOptions::default(), &Silent).unwrap()
}

/// A street ending in a loop about 30 m across, drawn as one way that comes back to the node
/// where the loop begins (as in OSM; whole Andorra has one at way 762680100).
#[test]
fn a_turning_loop_keeps_its_junctions_small() {
    let nodes = [
        (1, 0.0, 100.0),
        (2, 0.0, 0.0),
        (3, -10.0, -8.0),
        (4, -10.0, -22.0),
        (5, 0.0, -28.0),
        (6, 10.0, -22.0),
        (7, 10.0, -8.0),
    ];
    let o = build_osm("loop", &nodes, &[(10, &[1, 2, 3, 4, 5, 6, 7, 2])]);
    let q = &o.summary().network.quality;
    assert_eq!(
        (
            q.invalid_link_polygons,
            q.invalid_intersection_polygons,
            q.links_overlapping_own_intersections,
            q.links_overlapping_foreign_intersections,
        ),
        (0, 0, 0, 0),
        "{q:?}"
    );
    // The loop's two ends leave the junction 70° apart and meet again only there: the junction is
    // a corner of two service roads, not the loop's whole inside (the two legs of one loop touch
    // again at its far end, which the gore test once took for a fork running 40 m long).
    let n = o.network();
    let largest = n
        .intersections
        .iter()
        .map(|i| area(&i.polygon))
        .fold(0.0, f64::max);
    assert!(largest < 120.0, "largest Intersection {largest:.0} m²");
    // Every piece of the loop keeps a Link of a car length at least.
    for r in &n.roads {
        let len = roadgen::geometry::polyline::length(&r.seg_axis);
        assert!(len > 5.0, "road {} keeps {len:.1} m", r.id);
    }
}
