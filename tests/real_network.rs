//! The semantic network of real data: the Andorra la Vella clip and the whole Andorra extract build
//! with no structural violation (the build fails on any), no overlapping Links, no seam gap, and
//! what is left (overlapping Intersections, a few invalid outlines, Links over Intersections)
//! stays at or below what it was when last measured, so a change that makes it worse fails here.

mod common;

use roadgen::{BuildOptions, build, pipeline::Silent};

#[test]
fn andorra_clip_network_quality() {
    let Some(clip) = common::shared_data("andorra/andorra-la-vella-clip-2021-06-22.osm") else {
        return;
    };
    let o = build(&clip, &BuildOptions::default(), &Silent).unwrap();
    let q = &o.summary().network.quality;
    assert_eq!(
        (
            q.invalid_link_polygons,
            q.invalid_intersection_polygons,
            q.seam_gaps
        ),
        (0, 0, 0),
        "{q:?}"
    );
    assert_eq!(o.summary().network.passes.convex_fallbacks, 0);
    assert_eq!(q.overlapping_links, 0, "{q:?}");
    // Left, as measured (issue 20): a slip road (way 386898799) crossing the leg of a junction
    // whose cut lies beyond it, on the way to the next junction 20 m on (the two are no longer
    // merged into one Intersection of 40 m or more): cutting the Intersection back would split it.
    assert!(
        q.links_overlapping_foreign_intersections <= 2 && q.max_foreign_overlap < 11.0,
        "{q:?}"
    );
    // Left, as measured: one pair of Intersections overlapping by 1.99 m² (the two ends of a road
    // 3 m long, way 762680100, whose junctions cannot be cut back without losing a cut point).
    assert!(
        q.overlapping_intersections <= 1 && q.max_intersection_overlap < 2.5,
        "{q:?}"
    );
    // Intersections are not oversized (p95 362 m² before forks got gore noses, issue 20).
    assert!(
        q.intersection_area_median < 100.0
            && q.intersection_area_p95 < 280.0
            && q.intersection_area_max < 1000.0,
        "{q:?}"
    );
    assert!(
        o.summary().network.passes.max_smoothing_deviation
            <= roadgen::geometry::smooth::MAX_DEVIATION
    );
    // Every incoming lane has a way on, every outgoing lane a way in (checked by the build), and
    // there are about as many I_Lanes as a junction of this town needs.
    let n = o.summary().network.clone();
    assert!(
        n.ilanes > n.intersections * 2,
        "{} I_Lanes for {} Intersections",
        n.ilanes,
        n.intersections
    );
}

#[test]
fn andorra_whole_network_quality() {
    let Some(pbf) = common::shared_data("andorra/andorra-2021-06-22.osm.pbf") else {
        return;
    };
    let o = build(&pbf, &BuildOptions::default(), &Silent).unwrap();
    let q = &o.summary().network.quality;
    assert_eq!((q.invalid_link_polygons, q.seam_gaps), (0, 0), "{q:?}");
    // Left, as measured: one pair of Links of two roads overlapping by 0.22 m² at node 51396271.
    assert!(
        q.overlapping_links <= 1 && q.max_link_overlap < 0.25,
        "{q:?}"
    );
    // Left, as measured with OGC validity on the GeoJSON's coordinates (issue 20; 380 before the
    // outlines stage): two Intersections whose outline goes back and forth by 30 cm between two
    // cut points, and one Link 0.1 m² over a foreign Intersection where a dropped kerb point
    // moved its edge.
    assert!(q.invalid_intersection_polygons <= 2, "{q:?}");
    // And Links over foreign Intersections: the clip's slip road (10.97 m², see above) and one of
    // 0.1 m² where a dropped kerb point moved an edge.
    assert!(
        q.links_overlapping_foreign_intersections <= 3 && q.max_foreign_overlap < 11.0,
        "{q:?}"
    );
    assert_eq!(o.summary().network.passes.convex_fallbacks, 0);
    // Left, as measured: five pairs of Intersections overlapping, the largest 52 m² (the two ends
    // of a parking-aisle loop a few metres long), the others under 7 m².
    assert!(
        q.overlapping_intersections <= 5 && q.max_intersection_overlap < 55.0,
        "{q:?}"
    );
    // p95 408 m² and the largest 3,104 m² before forks got gore noses and merged junctions were
    // held to 40 m (issue 20; netconvert's junction shapes: p95 176 m²).
    assert!(
        q.intersection_area_median < 100.0
            && q.intersection_area_p95 < 310.0
            && q.intersection_area_max < 1000.0,
        "{q:?}"
    );
}
