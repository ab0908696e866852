//! The report's quality measures: how good the network's geometry is, as a GIS reader would see
//! it (invalid polygons, overlapping surfaces, seams, Intersection sizes). Counted and reported,
//! never fatal (a user's odd input should still give a network); the tests hold them at zero on
//! the demo and on real data. The invariants that are fatal are [`crate::check`].

mod areas;
mod overlaps;
mod polygons;
mod seams;

use roadgen_ir::{IntersectionId, Network, RoadGraph};

/// Geometric quality of the network: counted, reported, and held at zero by the tests on the demo
/// and on real data (they are not fatal: a user's odd input should still give a network).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct Quality {
    pub invalid_link_polygons: u64,
    pub invalid_intersection_polygons: u64,
    /// Pairs of Links of different roads on one level whose polygons overlap, and the largest
    /// such area (m²).
    pub overlapping_links: u64,
    pub max_link_overlap: f64,
    /// Links overlapping an Intersection that is not at either end of their road (same layer).
    pub links_overlapping_foreign_intersections: u64,
    pub max_foreign_overlap: f64,
    /// Pairs of Intersections sharing a level whose polygons overlap, and the largest such area.
    pub overlapping_intersections: u64,
    pub max_intersection_overlap: f64,
    /// Link cut points that are not vertices of their Intersection's polygon.
    pub seam_gaps: u64,
    /// Intersection areas (m²): median, 95th percentile, largest.
    pub intersection_area_median: f64,
    pub intersection_area_p95: f64,
    pub intersection_area_max: f64,
    /// The first few places behind each non-zero counter, by OSM way id, to look at.
    pub examples: std::collections::BTreeMap<String, Vec<String>>,
}

const MAX_EXAMPLES: usize = 50;

fn example(q: &mut Quality, counter: &str, what: impl FnOnce() -> String) {
    let list = q.examples.entry(counter.to_owned()).or_default();
    if list.len() < MAX_EXAMPLES {
        list.push(what());
    }
}

/// Where an Intersection is, for people: the OSM id of its (first) junction node.
fn node_of(net: &Network, graph: &RoadGraph, i: IntersectionId) -> i64 {
    graph.junction_node_id(net.intersections[i].junction)
}

/// Every measure. The costly ones (simplicity, polygon overlaps) run in parallel; the counters and
/// examples are then taken in the same order as one thread would, so the report does not change.
pub fn measure(net: &Network, graph: &RoadGraph) -> Quality {
    let mut q = Quality::default();
    polygons::count_invalid(net, &mut q);
    let links = overlaps::link_polygons(net);
    overlaps::between_links(net, graph, &links, &mut q);
    seams::count_gaps(net, graph, &mut q);
    let intersections = overlaps::IntersectionIndex::new(net);
    overlaps::links_over_foreign_intersections(net, graph, &links, &intersections, &mut q);
    overlaps::between_intersections(net, graph, &intersections, &mut q);
    areas::intersection_areas(net, &mut q);
    q
}
