//! The intersections stage's first step: the corner arcs of every junction and the cut each leg
//! wants (the paper's steps 2 and 3), before the cuts of a road's two ends are reconciled.

use super::legs::{Corner, Leg, Reach, corner, legs_of, overlap_extent, reach};
use super::limits::{CROSSING_ROOM, MAX_CUT, MIN_CUT};
use rayon::prelude::*;
use roadgen_ir::{IdVec, Road, RoadGraph, RoadId};

/// The corners of one junction.
pub(super) struct Work {
    pub(super) junction: usize,
    pub(super) legs: Vec<Leg>,
    pub(super) corners: Vec<Option<Corner>>,
    /// The legs with a crossing mapped on or beside them.
    pub(super) crossings: Vec<(RoadId, roadgen_ir::CrossingKind)>,
}

/// What the Intersections will cut: the corners of every junction of two or more legs (in
/// junction order), and the cut each road's start and end want (by road: the largest its
/// junction wants; both may together want more than the road has).
pub struct Cuts {
    pub(super) works: Vec<Work>,
    pub want_start: IdVec<Road, f64>,
    pub want_end: IdVec<Road, f64>,
}

/// A leg's road, whether the leg is its end (else its start), and the cut the junction wants.
type Want = (RoadId, bool, f64);

/// The corners and the cut each leg wants: the intersections stage's first step, and the cuts
/// step of the pipeline's merging fixed point (which merges junctions whose road between them
/// is too short for both cuts).
pub fn plan(graph: &RoadGraph, roads: &[Road]) -> Cuts {
    let mut road_of_segment: roadgen_ir::IdVec<roadgen_ir::Segment, _> =
        roadgen_ir::IdVec::filled(None, graph.segments.len());
    for r in roads {
        road_of_segment[r.segment] = Some(r.id);
    }
    // Each junction on its own (in parallel), then gathered in junction order: a road's cut is
    // the largest any of its junctions wants, which does not depend on the order.
    let planned: Vec<(Work, Vec<Want>)> = graph
        .junctions
        .par_iter()
        .enumerate()
        .filter(|(_, j)| j.legs.len() >= 2)
        .map(|(ji, j)| {
            let legs = legs_of(j, &road_of_segment, roads);
            let extent: roadgen_ir::BBox = j.nodes.iter().map(|n| graph.node(*n).pos).collect();
            let limit = MAX_CUT + extent.diagonal();
            let k = legs.len();
            let corners: Vec<Option<Corner>> = (0..k)
                .map(|i| corner(&legs[i], &legs[(i + 1) % k], limit))
                .collect();
            let reaches: Vec<Reach> = legs.iter().map(reach).collect();
            let crossings = super::crossings::tagged(graph, &road_of_segment, j);
            let crossed = |road: RoadId| crossings.iter().any(|(r, _)| *r == road);
            let wants = legs
                .iter()
                .enumerate()
                .map(|(i, leg)| {
                    let left = corners[i].as_ref().map_or(0.0, |c| c.s_i);
                    let right = corners[(i + k - 1) % k].as_ref().map_or(0.0, |c| c.s_j);
                    // Beyond its corners, a leg is cut where its surface stops overlapping the
                    // other legs' (slip roads drawn alongside a carriageway, forks whose
                    // boundaries never cross).
                    let overlap = (0..k)
                        .filter(|&o| o != i)
                        .map(|o| {
                            // Two legs meeting at one node touch from the first section on;
                            // legs of joined nodes may start the node group's extent apart.
                            let start = legs[i].half_width + legs[o].half_width + extent.diagonal();
                            let up_to = legs[i].gore_max.min(legs[o].gore_max);
                            overlap_extent(&reaches[i], &reaches[o], start, up_to)
                        })
                        .fold(0.0, f64::max);
                    let room = if crossed(leg.road) {
                        CROSSING_ROOM
                    } else {
                        0.0
                    };
                    let want = left
                        .max(right)
                        .max(overlap)
                        .clamp(MIN_CUT, limit.max(leg.gore_max))
                        .max(room);
                    (leg.road, leg.at_end, want)
                })
                .collect();
            let work = Work {
                junction: ji,
                legs,
                corners,
                crossings,
            };
            (work, wants)
        })
        .collect();
    let mut works = Vec::with_capacity(planned.len());
    let mut want_start: roadgen_ir::IdVec<roadgen_ir::Road, _> =
        roadgen_ir::IdVec::filled(0.0f64, roads.len());
    let mut want_end: roadgen_ir::IdVec<roadgen_ir::Road, _> =
        roadgen_ir::IdVec::filled(0.0f64, roads.len());
    for (work, wants) in planned {
        for (road, at_end, want) in wants {
            let slot = if at_end {
                &mut want_end
            } else {
                &mut want_start
            };
            slot[road] = slot[road].max(want);
        }
        works.push(work);
    }
    Cuts {
        works,
        want_start,
        want_end,
    }
}
