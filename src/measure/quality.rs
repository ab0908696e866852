//! The measures as the report gives them, and how each names the places behind it.

use roadgen_ir::{IntersectionId, Network, RoadGraph};

/// Geometric quality of the network: counted, reported, and held at zero by the tests on the demo
/// and on real data (they are not fatal: a user's odd input should still give a network).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct Quality {
    pub invalid_link_polygons: u64,
    pub invalid_intersection_polygons: u64,
    /// Pairs of Links on one level whose polygons overlap (a road's own two too), and the
    /// largest such area (m²).
    pub overlapping_links: u64,
    pub max_link_overlap: f64,
    /// Links overlapping an Intersection that is not at either end of their road (same layer).
    pub links_overlapping_foreign_intersections: u64,
    pub max_foreign_overlap: f64,
    /// Links overlapping their own Intersection beyond the cut line they share (same level).
    pub links_overlapping_own_intersections: u64,
    pub max_own_overlap: f64,
    /// Pairs of Intersections sharing a level whose polygons overlap, and the largest such area.
    pub overlapping_intersections: u64,
    pub max_intersection_overlap: f64,
    /// The pairs a GIS check sees (check-geojson's rules, on our coordinates before the writers
    /// round them): Links on one level and Links on the ground level against any Intersection,
    /// overlapping by more than [`GIS_OVERLAP`]. It takes every Intersection to be on the ground,
    /// so it counts a ground Link under a junction on a bridge or over one in a tunnel; those are
    /// also counted apart.
    pub gis_overlapping_pairs: u64,
    /// Of those, ground Links under or over an Intersection none of whose legs is on the ground
    /// level (a junction on a bridge or in a tunnel: over each other by design).
    pub gis_pairs_off_ground_intersections: u64,
    /// Link cut points that are not vertices of their Intersection's polygon.
    pub seam_gaps: u64,
    /// Intersection areas (m²): median, 95th percentile, largest.
    pub intersection_area_median: f64,
    pub intersection_area_p95: f64,
    pub intersection_area_max: f64,
    /// The ground mesh as a 3D reader sees it (float32 positions welded): triangles under 1 mm²
    /// or with a repeated vertex, and edges of more than two triangles.
    pub ground_degenerate_triangles: u64,
    pub ground_nonmanifold_edges: u64,
    /// The first few places behind each non-zero counter, by OSM way id, to look at.
    pub examples: std::collections::BTreeMap<String, Vec<String>>,
}

const MAX_EXAMPLES: usize = 50;

/// The overlap (m²) check-geojson lets a pair of surfaces have.
pub const GIS_OVERLAP: f64 = 0.5;

pub(super) fn example(q: &mut Quality, counter: &str, what: impl FnOnce() -> String) {
    let list = q.examples.entry(counter.to_owned()).or_default();
    if list.len() < MAX_EXAMPLES {
        list.push(what());
    }
}

/// Where an Intersection is, for people: the OSM id of its (first) junction node.
pub(super) fn node_of(net: &Network, graph: &RoadGraph, i: IntersectionId) -> i64 {
    graph.junction_node_id(net.intersections[i].junction)
}
