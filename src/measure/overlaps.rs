//! Surfaces on one level that overlap by more than rounding ([`OVERLAP_TOLERANCE`]): Links
//! (the two of one road too: they should share only their Seg_Axis), Links over an Intersection
//! that is not at either end of their road, Links over their own Intersections (they should share
//! only the cut line), and Intersections over each other. The pairs GEOS finds over 0.5 m² in the
//! GeoJSON (`check-geojson`) are among these.

use super::quality::{GIS_OVERLAP, Quality, example, node_of};
use crate::geometry::overlay::{OVERLAP_TOLERANCE, envelope, to_geo};
use rayon::prelude::*;
use roadgen_ir::{IntersectionId, Network, RoadGraph};
use rstar::RTree;
use rstar::primitives::{GeomWithData, Rectangle};

fn overlap(a: &geo::Polygon<f64>, b: &geo::Polygon<f64>) -> f64 {
    use geo::{Area, BooleanOps};
    a.intersection(b).unsigned_area()
}

/// Every Link's polygon, for the boolean operations.
pub(super) fn link_polygons(net: &Network) -> Vec<geo::Polygon<f64>> {
    net.links.par_iter().map(|l| to_geo(&l.polygon)).collect()
}

/// The Intersections' boxes.
pub(super) struct IntersectionIndex(RTree<GeomWithData<Rectangle<[f64; 2]>, IntersectionId>>);

impl IntersectionIndex {
    pub(super) fn new(net: &Network) -> Self {
        Self(RTree::bulk_load(
            net.intersections
                .iter()
                .map(|i| GeomWithData::new(Rectangle::from_aabb(envelope(&i.polygon)), i.id))
                .collect(),
        ))
    }
}

/// Links on one level, wherever they are (not only around a shared Intersection: parallel roads
/// mapped too close overlap without meeting), a road's two Links among them.
pub(super) fn between_links(
    net: &Network,
    graph: &RoadGraph,
    link_polys: &[geo::Polygon<f64>],
    q: &mut Quality,
) {
    let link_tree = RTree::bulk_load(
        net.links
            .iter()
            .map(|l| GeomWithData::new(Rectangle::from_aabb(envelope(&l.polygon)), l.id.index()))
            .collect(),
    );
    let link_overlaps: Vec<Vec<(usize, f64)>> = net
        .links
        .par_iter()
        .enumerate()
        .map(|(a, link)| {
            let ra = &net.roads[link.road];
            link_tree
                .locate_in_envelope_intersecting(envelope(&link.polygon))
                .filter_map(|hit| {
                    let b = hit.data;
                    let rb = &net.roads[net.links[b].road];
                    if b <= a || ra.attrs.level() != rb.attrs.level() {
                        return None;
                    }
                    let o = overlap(&link_polys[a], &link_polys[b]);
                    (o > OVERLAP_TOLERANCE).then_some((b, o))
                })
                .collect()
        })
        .collect();
    for (a, hits) in link_overlaps.into_iter().enumerate() {
        let ra = &net.roads[net.links[a].road];
        for (b, o) in hits {
            let rb = &net.roads[net.links[b].road];
            q.overlapping_links += 1;
            q.max_link_overlap = q.max_link_overlap.max(o);
            if o > GIS_OVERLAP {
                q.gis_overlapping_pairs += 1;
            }
            let shared = [ra.start, ra.end]
                .into_iter()
                .flatten()
                .find(|i| rb.start == Some(*i) || rb.end == Some(*i));
            example(q, "overlapping_links", || match shared {
                Some(i) => format!(
                    "ways {} and {} at node {}: {o:.2} m²",
                    ra.way_id,
                    rb.way_id,
                    node_of(net, graph, i)
                ),
                None => format!("ways {} and {}: {o:.2} m²", ra.way_id, rb.way_id),
            });
        }
    }
}

/// Links against Intersections on the same level: those away from their own road's ends
/// (`links_overlapping_foreign_intersections`), and their own beyond the cut line
/// (`links_overlapping_own_intersections`).
pub(super) fn links_over_intersections(
    net: &Network,
    graph: &RoadGraph,
    link_polys: &[geo::Polygon<f64>],
    tree: &IntersectionIndex,
    q: &mut Quality,
) {
    let ground = (0, false, false);
    // Per Link, the Intersections it overlaps: on a level of theirs, or (as a GIS check takes
    // every Intersection) on the ground.
    let hits: Vec<Vec<(roadgen_ir::IntersectionId, f64, bool)>> = net
        .links
        .par_iter()
        .enumerate()
        .map(|(li, link)| {
            let r = &net.roads[link.road];
            let on_ground = r.attrs.level() == ground;
            tree.0
                .locate_in_envelope_intersecting(envelope(&link.polygon))
                .filter_map(|hit| {
                    let id = hit.data;
                    let inter = &net.intersections[id];
                    let same_level = inter
                        .links
                        .iter()
                        .any(|(l, _)| net.link_level(*l) == r.attrs.level());
                    if !same_level && !on_ground {
                        return None;
                    }
                    let o = overlap(&link_polys[li], &to_geo(&inter.polygon));
                    (o > OVERLAP_TOLERANCE).then_some((id, o, same_level))
                })
                .collect()
        })
        .collect();
    for (li, hits) in hits.into_iter().enumerate() {
        let r = &net.roads[net.links[li].road];
        for (id, o, same_level) in hits {
            if r.attrs.level() == ground && o > GIS_OVERLAP {
                q.gis_overlapping_pairs += 1;
                if !same_level {
                    q.gis_pairs_off_ground_intersections += 1;
                    example(q, "gis_pairs_off_ground_intersections", || {
                        format!(
                            "way {} by the junction at node {} off the ground: {o:.2} m²",
                            r.way_id,
                            node_of(net, graph, id)
                        )
                    });
                }
            }
            if !same_level {
                continue;
            }
            if r.start == Some(id) || r.end == Some(id) {
                q.links_overlapping_own_intersections += 1;
                q.max_own_overlap = q.max_own_overlap.max(o);
                example(q, "links_overlapping_own_intersections", || {
                    format!(
                        "way {} over its junction at node {}: {o:.2} m²",
                        r.way_id,
                        node_of(net, graph, id)
                    )
                });
                continue;
            }
            q.links_overlapping_foreign_intersections += 1;
            q.max_foreign_overlap = q.max_foreign_overlap.max(o);
            example(q, "links_overlapping_foreign_intersections", || {
                format!(
                    "way {} over the junction at node {}: {o:.2} m²",
                    r.way_id,
                    node_of(net, graph, id)
                )
            });
        }
    }
}

/// Intersections against each other, on a shared level.
pub(super) fn between_intersections(
    net: &Network,
    graph: &RoadGraph,
    tree: &IntersectionIndex,
    q: &mut Quality,
) {
    let inter_polys: Vec<geo::Polygon<f64>> = net
        .intersections
        .iter()
        .map(|i| to_geo(&i.polygon))
        .collect();
    let levels = |x: &roadgen_ir::Intersection| {
        x.links
            .iter()
            .map(|(l, _)| net.link_level(*l))
            .collect::<std::collections::BTreeSet<_>>()
    };
    for (a, x) in net.intersections.iter().enumerate() {
        for hit in tree.0.locate_in_envelope_intersecting(envelope(&x.polygon)) {
            let b = hit.data.index();
            if b <= a || levels(x).is_disjoint(&levels(&net.intersections[b])) {
                continue;
            }
            let o = overlap(&inter_polys[a], &inter_polys[b]);
            if o > OVERLAP_TOLERANCE {
                q.overlapping_intersections += 1;
                q.max_intersection_overlap = q.max_intersection_overlap.max(o);
                example(q, "overlapping_intersections", || {
                    format!(
                        "junctions at nodes {} and {}: {o:.2} m²",
                        node_of(net, graph, x.id),
                        node_of(net, graph, net.intersections[b].id)
                    )
                });
            }
        }
    }
}
