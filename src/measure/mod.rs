//! The report's quality measures: how good the network's geometry is, as a GIS reader would see
//! it (invalid polygons, overlapping surfaces, seams, Intersection sizes). Counted and reported,
//! never fatal (a user's odd input should still give a network); the tests hold them at zero on
//! the demo and on real data. The invariants that are fatal are [`crate::check`].

mod areas;
mod ground;
mod overlaps;
mod polygons;
mod quality;
mod seams;

pub use quality::{GIS_OVERLAP, Quality};
use roadgen_ir::{Network, RoadGraph};

/// Every measure. The costly ones (simplicity, polygon overlaps) run in parallel; the counters and
/// examples are then taken in the same order as one thread would, so the report does not change.
pub fn measure(net: &Network, graph: &RoadGraph) -> Quality {
    let mut q = Quality::default();
    polygons::count_invalid(net, &mut q);
    let links = overlaps::link_polygons(net);
    overlaps::between_links(net, graph, &links, &mut q);
    seams::count_gaps(net, graph, &mut q);
    let intersections = overlaps::IntersectionIndex::new(net);
    overlaps::links_over_intersections(net, graph, &links, &intersections, &mut q);
    overlaps::between_intersections(net, graph, &intersections, &mut q);
    areas::intersection_areas(net, &mut q);
    ground::ground_topology(net, &mut q);
    q
}
