//! Seams between Links and Intersections: every Link's two cut points at an Intersection are
//! vertices of its polygon, so the surfaces share their edge.

use super::quality::{Quality, example, node_of};
use crate::stages::ends::cut_points;
use roadgen_ir::{Network, RoadGraph};

pub(super) fn count_gaps(net: &Network, graph: &RoadGraph, q: &mut Quality) {
    for inter in &net.intersections {
        let ids: Vec<usize> = inter.links.iter().map(|(l, _)| l.index()).collect();
        // Seams: every Link's two cut points at this Intersection are polygon vertices.
        for &l in &ids {
            let link = &net.links[l];
            let r = &net.roads[link.road];
            let at_end = r.end == Some(inter.id);
            let (_, right, left) = cut_points(r, at_end);
            for p in [right, left] {
                if !inter.polygon.iter().any(|v| v.distance(p) < 1e-6) {
                    q.seam_gaps += 1;
                    example(q, "seam_gaps", || {
                        format!("way {} at node {}", r.way_id, node_of(net, graph, inter.id))
                    });
                }
            }
        }
    }
}
