//! Stage `junctions`: groups graph nodes into physical junctions. Nodes of three or more legs that a
//! short road joins (dual carriageways crossing, a short link inside a junction) become one
//! junction, as netconvert's `--junctions.join` does; roundabout rings and roads on bridges or in
//! tunnels are never joined, and a group never grows wider than `EXTENT_FACTOR` times the distance.

use super::Context;
use super::grouping::{check_legs, find, regroup, split_legless};
use crate::BuildError;
use roadgen_ir::{RoadGraph, Segment, SegmentId};

/// A joined junction's nodes fit in a box whose diagonal is at most this many join distances.
const EXTENT_FACTOR: f64 = 2.5;

pub fn run(cx: &mut Context, graph: &mut RoadGraph) -> Result<(), BuildError> {
    let distance = cx.options.junction_join;
    if distance > 0.0 {
        let groups = join_groups(graph, distance);
        regroup(graph, Some(groups));
    }
    check_legs(graph, cx.input)
}

fn degree(graph: &RoadGraph) -> Vec<u32> {
    let mut d = vec![0u32; graph.nodes.len()];
    for s in &graph.segments {
        d[s.from.index()] += 1;
        d[s.to.index()] += 1;
    }
    d
}

/// Union-find over the nodes, shortest joining segment first (deterministic: ties by id).
fn join_groups(graph: &RoadGraph, distance: f64) -> Vec<u32> {
    let degree = degree(graph);
    let n = graph.nodes.len();
    let mut parent: Vec<u32> = (0..n as u32).collect();
    let mut extent: Vec<roadgen_ir::BBox> = graph
        .nodes
        .iter()
        .map(|n| std::iter::once(n.pos).collect())
        .collect();
    let mut candidates: Vec<(f64, SegmentId)> = graph
        .segments
        .iter()
        .filter(|s| joins(s, &degree, distance))
        .map(|s| (roadgen_ir::polyline_length(&s.points), s.id))
        .collect();
    candidates.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    for (_, id) in candidates {
        let s = graph.segment(id);
        let (a, b) = (
            find(&mut parent, s.from.index() as u32),
            find(&mut parent, s.to.index() as u32),
        );
        if a == b {
            continue;
        }
        let merged = extent[a as usize].union(extent[b as usize]);
        if merged.diagonal() > EXTENT_FACTOR * distance {
            continue;
        }
        let (keep, gone) = (a.min(b), a.max(b));
        parent[gone as usize] = keep;
        extent[keep as usize] = merged;
    }
    let mut group: Vec<u32> = (0..n as u32).map(|i| find(&mut parent, i)).collect();
    split_legless(graph, &mut group);
    group
}

fn joins(s: &Segment, degree: &[u32], distance: f64) -> bool {
    !s.attrs.roundabout
        && !s.attrs.bridge
        && !s.attrs.tunnel
        && degree[s.from.index()] >= 3
        && degree[s.to.index()] >= 3
        && roadgen_ir::polyline_length(&s.points) < distance
}
