//! Merging junctions joined by a road too short for both of their Intersections (beyond the
//! paper): the pipeline drives it as a fixed point over junctions → roads → cuts. Each round
//! plans the cuts ([`crate::stages::intersections::cuts::plan`]), picks the merges here, regroups
//! the junctions ([`crate::stages::grouping::regroup`]) and rebuilds the roads
//! ([`crate::stages::roads::roads_of`]), until no merge is left or after [`MERGE_ROUNDS`]; the
//! roads that still are too short (roundabout rings, bridges, merges that would grow too large)
//! have their cuts shortened in proportion by the intersections stage.

use super::grouping::{find, split_legless};
use super::intersections::cuts::Cuts;
use crate::geometry::polyline;
use roadgen_ir::{Road, RoadGraph};

/// Junctions merged because of a short road between them may span at most this (metres): a
/// large urban junction, not a wedge of carriageways and ramps running side by side (at 80 m,
/// whole Andorra had Intersections of 3,000 m²). At 40 m, simulated traffic queued where a minor
/// road gives way across a merged junction 30 m long, and a slip road passing one was overlapped
/// by it. At 25 m the whole extract's simulated mean time loss is 6 % lower (over three seeds),
/// closer to what two junctions a short road apart cost in reality.
const MAX_MERGED_EXTENT: f64 = 25.0;
/// Junctions joined by two roads, one too short for them (see [`short_roads`]), are merged up to this
/// span (metres): beyond it, a run of such pairs would make one Intersection of a whole street.
const TWINS_MERGED_EXTENT: f64 = 50.0;
/// A roundabout ring piece shorter than this (metres; an exit a car length after an entry) is
/// no Link of its own: its two junctions are merged like any other too short road's.
const SHORT_RING_PIECE: f64 = 6.0;
/// Rounds of merging before the remaining short roads are shortened instead.
pub const MERGE_ROUNDS: usize = 4;

/// The junctions to merge: `group[node]`, a node of its group, for the grouping step, and how
/// many junctions fewer there are.
pub struct Merge {
    pub group: Vec<u32>,
    pub merged: u64,
}

/// Room a road leaves for its two cuts: its length less a minimal Link.
fn room(r: &Road) -> f64 {
    let len = polyline::length(&r.axis);
    len - (0.2 * len).min(1.0)
}

/// Roads too short for the Intersections at both ends (or a dead end too short for the one it
/// has) whose junctions may be merged into one (not on roundabout rings, which keep an
/// Intersection per entry unless entry and exit are a few metres apart, nor on bridges or in
/// tunnels that lead to other levels).
pub fn short_roads(graph: &RoadGraph, roads: &[Road], cuts: &Cuts) -> Option<Merge> {
    let (ws, we) = (&cuts.want_start, &cuts.want_end);
    let mut parent: Vec<u32> = (0..graph.junctions.len() as u32).collect();
    let mut extent: Vec<roadgen_ir::BBox> = graph
        .junctions
        .iter()
        .map(|j| j.nodes.iter().map(|n| graph.node(*n).pos).collect())
        .collect();
    // Legs leading out of each group: a merge must leave at least two, or the group would no
    // longer be an Intersection and its roads would vanish from the network.
    let mut legs: Vec<usize> = graph.junctions.iter().map(|j| j.legs.len()).collect();
    let too_short = |r: &Road| {
        ws[r.id] + we[r.id] > room(r)
            && !(r.attrs.roundabout && polyline::length(&r.axis) > SHORT_RING_PIECE)
    };
    let junctions = |r: &Road| {
        let s = graph.segment(r.segment);
        (graph.node(s.from).junction, graph.node(s.to).junction)
    };
    let pair =
        |(ja, jb): (roadgen_ir::JunctionId, roadgen_ir::JunctionId)| (ja.min(jb), ja.max(jb));
    // Two junctions joined by a road too short for them and by another road (one street drawn
    // twice, a carriageway pair a metre apart, a parking aisle along a street) are one paved
    // area, up to `TWINS_MERGED_EXTENT`: kept apart, the twins' Links overlap each other, and the
    // corner between them lies where they meet again at the far junction.
    let mut joining = std::collections::BTreeMap::new();
    for r in roads {
        *joining.entry(pair(junctions(r))).or_insert(0usize) += 1;
    }
    let mut merged = 0;
    for r in roads {
        let a = &r.attrs;
        if !too_short(r) {
            continue;
        }
        let (ja, jb) = junctions(r);
        let twins = joining.get(&pair((ja, jb))).is_some_and(|&n| n >= 2);
        // A short bridge or tunnel between junctions at other levels is a structure of its own;
        // between junctions on its own level (a roundabout on a bridge) it is just a short road.
        let level_of_all = |j: roadgen_ir::JunctionId| {
            graph
                .junction(j)
                .legs
                .iter()
                .all(|l| graph.segment(l.segment).attrs.level() == a.level())
        };
        if (a.bridge || a.tunnel) && !(level_of_all(ja) && level_of_all(jb)) {
            continue;
        }
        // A dead-end stub shorter than its junction's cut is absorbed into that Intersection.
        let (la, lb) = (graph.junction(ja).legs.len(), graph.junction(jb).legs.len());
        if la.max(lb) < 2 {
            continue;
        }
        let (x, y) = (
            find(&mut parent, ja.index() as u32),
            find(&mut parent, jb.index() as u32),
        );
        let both = extent[x as usize].union(extent[y as usize]);
        let legs_after = (legs[x as usize] + legs[y as usize]).saturating_sub(2);
        let cap = if twins {
            TWINS_MERGED_EXTENT
        } else {
            MAX_MERGED_EXTENT
        };
        if x == y || both.diagonal() > cap || legs_after < 2 {
            continue;
        }
        let (keep, gone) = (x.min(y), x.max(y));
        parent[gone as usize] = keep;
        extent[keep as usize] = both;
        legs[keep as usize] = legs_after;
        merged += 1;
    }
    if merged == 0 {
        return None;
    }
    let group = graph
        .nodes
        .iter()
        .map(|n| find(&mut parent, n.junction.index() as u32))
        .collect::<Vec<_>>();
    // `rebuild` wants a node id as each group's representative.
    let mut first_node = vec![u32::MAX; graph.junctions.len()];
    for (i, g) in group.iter().enumerate() {
        if first_node[*g as usize] == u32::MAX {
            first_node[*g as usize] = i as u32;
        }
    }
    let mut group: Vec<u32> = group.iter().map(|g| first_node[*g as usize]).collect();
    split_legless(graph, &mut group);
    // Merges that stand: how many junctions fewer there are.
    let after = group
        .iter()
        .collect::<std::collections::BTreeSet<_>>()
        .len();
    let merged = (graph.junctions.len() - after.min(graph.junctions.len())) as u64;
    (merged > 0).then_some(Merge { group, merged })
}
