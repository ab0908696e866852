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
    // No two Links overlap (ways 270166515 and 656707525, one street drawn twice between two
    // junctions, did by 1.4 m² until such twins were merged into one Intersection); no Link over a
    // foreign Intersection (the slip road 386898799 crossed one by
    // 10.97 m² while merged junctions reached 40 m); Links over their own Intersection beyond the
    // cut line by at most 4.51 m² (way 176491682 at node 281059704; parking aisles drawn twice
    // side by side made Intersections 50 m long and such overlaps of 2.75 m² while a gore could
    // reach 80 m).
    assert_eq!(q.overlapping_links, 0, "{q:?}");
    assert_eq!(q.links_overlapping_foreign_intersections, 0, "{q:?}");
    assert!(q.max_own_overlap < 4.6, "{q:?}");
    assert_eq!(q.overlapping_intersections, 0, "{q:?}");
    // Intersections are not oversized (p95 362 m² before forks got gore noses, 265 m² with merged
    // junctions up to 40 m across and gores up to 80 m long, issue 20).
    assert!(
        q.intersection_area_median < 100.0
            && q.intersection_area_p95 < 245.0
            && q.intersection_area_max < 850.0,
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
    // No two Links overlap (as in the clip).
    assert_eq!(q.overlapping_links, 0, "{q:?}");
    // OGC validity on the GeoJSON's coordinates (issue 20; 380 invalid before the outlines stage).
    assert_eq!(q.invalid_intersection_polygons, 0, "{q:?}");
    // And one Link 0.1 m² over a foreign Intersection where a dropped kerb point moved its edge
    // (way 761847578); Links over their own Intersection by at most 4.51 m², as in the clip.
    assert!(
        q.links_overlapping_foreign_intersections <= 1 && q.max_foreign_overlap < 0.15,
        "{q:?}"
    );
    assert!(q.max_own_overlap < 4.6, "{q:?}");
    assert_eq!(o.summary().network.passes.convex_fallbacks, 0);
    // Left, as measured: five pairs of Intersections overlapping, the largest 6.82 m² (nodes
    // 51581699 and 354962603), the others under 2 m².
    assert!(
        q.overlapping_intersections <= 5 && q.max_intersection_overlap < 7.0,
        "{q:?}"
    );
    // p95 408 m² and the largest 3,104 m² before forks got gore noses and merged junctions were
    // held to 40 m, then to 25 m with gores up to 50 m long, p95 256 m² and the largest 808 m²
    // (issue 20; netconvert's junction shapes: p95 176 m², and the limit 1.5 times that).
    assert!(
        q.intersection_area_median < 100.0
            && q.intersection_area_p95 < 260.0
            && q.intersection_area_max < 850.0,
        "{q:?}"
    );
}
