//! The semantic network of real data: the Andorra la Vella clip builds with no structural
//! violation (the build fails on any) and its geometric checks stay at or below what they were
//! when last measured, so a change that makes them worse fails here.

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
    // Left, as measured: one pair of Links overlapping by 0.31 m², and five Links reaching over a
    // neighbouring Intersection by at most 4.7 m² (roads mapped a few metres from a junction they do
    // not meet).
    assert!(
        q.overlapping_links <= 1 && q.max_link_overlap < 0.5,
        "{q:?}"
    );
    assert!(
        q.links_overlapping_foreign_intersections <= 5 && q.max_foreign_overlap < 5.0,
        "{q:?}"
    );
    // Intersections are not oversized.
    assert!(
        q.intersection_area_median < 100.0 && q.intersection_area_p95 < 400.0,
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
