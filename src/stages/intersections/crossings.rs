//! The crossings mapped at a junction: on a node of it (`highway=crossing` where a footway meets
//! the road, or a crossing standing on its own, which the `topology` stage made a junction of two
//! legs), or on a leg within [`CROSSING_AT_JUNCTION`] of it. The Intersection records them by the
//! leg crossed; its legs are cut far enough out to hold them, and the `walking` stage lays its
//! crossing there, marked as mapped.

use crate::geometry::polyline;
use crate::stages::topology::CROSSING_AT_JUNCTION;
use roadgen_ir::{CrossingKind, End, IdVec, Junction, RoadGraph, RoadId, Segment};

/// The legs of `j` with a crossing mapped on or beside them, sorted by road, one per road. A
/// crossing on a node of two legs crosses the first; on a node of more, every leg has one.
pub(super) fn tagged(
    graph: &RoadGraph,
    road_of_segment: &IdVec<Segment, Option<RoadId>>,
    j: &Junction,
) -> Vec<(RoadId, CrossingKind)> {
    let mut out: Vec<(RoadId, CrossingKind)> = Vec::new();
    let on_node = j.nodes.iter().find_map(|n| graph.node(*n).crossing);
    for (k, leg) in j.legs.iter().enumerate() {
        let Some(road) = road_of_segment[leg.segment] else {
            continue;
        };
        let s = graph.segment(leg.segment);
        let beside = nearest_crossing(s, leg.end);
        let at_node = on_node.filter(|_| k == 0 || j.legs.len() > 2);
        if let Some(kind) = beside.or(at_node) {
            out.push((road, kind));
        }
    }
    out.sort_by_key(|(r, _)| *r);
    out.dedup_by_key(|(r, _)| *r);
    out
}

/// The kind of the crossing on `s` nearest its `end`, if one lies within reach of it and nearer
/// it than the other end.
fn nearest_crossing(s: &Segment, end: End) -> Option<CrossingKind> {
    if s.crossings.is_empty() {
        return None;
    }
    let st = polyline::stations(&s.points);
    let total = st[st.len() - 1];
    s.crossings
        .iter()
        .map(|c| {
            let along = st[c.index as usize];
            let (here, there) = match end {
                End::Start => (along, total - along),
                End::End => (total - along, along),
            };
            (here, there, c.kind)
        })
        .filter(|&(here, there, _)| here < CROSSING_AT_JUNCTION && here <= there)
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, _, kind)| kind)
}
