//! Pass `intersections`: the paper's section 3.2, steps 2 to 4. For each pair of angularly
//! neighbouring legs of a junction, a corner arc of radius R = v²/(127(u+i)) tangent to both road
//! boundaries (the smaller design speed governs); each leg is cut across at the farthest tangent
//! point of its two corners; the Intersection polygon runs along the cut lines, the boundaries and
//! the corner arcs (sampled, so the kerb is round).
//!
//! Beyond the paper: a leg is also cut no nearer than where its surface stops overlapping the
//! other legs' (slip roads drawn alongside a carriageway, forks whose boundaries never cross), up
//! to `GORE_MAX`; very acute corners have their tangent distances limited to `MAX_CUT` from the
//! junction (plus a joined junction's extent) and are counted as clamped. Junctions joined by a
//! road too short for both of their Intersections are merged into one and the pass starts again;
//! roads that still are too short (roundabout rings, bridges, merges that would grow too large)
//! have their cuts shortened in proportion. The outline (`outline`) falls back to a straight
//! cut-to-cut ring, then to the union of the Intersection's pieces, then to the paper's convex
//! polygon, when the rounded one is not simple.

mod legs;
mod outline;

use super::Build;
use crate::BuildError;
use crate::geometry::{offset, polyline};
use legs::{Corner, Leg, Reach, corner, legs_of, overlap_extent, reach};
use rayon::prelude::*;
use roadgen_ir::{
    Intersection, IntersectionId, JunctionId, Point2, Road, RoadGraph, RoadId, Segment,
};
use std::collections::BTreeMap;

/// The paper's L_dis: the size an Intersection may reach from its junction (metres).
pub const MAX_CUT: f64 = 30.0;
/// Where two boundaries only part farther out than `MAX_CUT` (very acute forks), the legs are cut
/// where they part, up to this far: the gore between them belongs to the Intersection.
pub const GORE_MAX: f64 = 80.0;
/// Every leg is cut at least this far from its node, so an Intersection always has an area.
pub const MIN_CUT: f64 = 1.0;
/// Junctions merged because of a short road between them may span at most this (metres).
const MAX_MERGED_EXTENT: f64 = 80.0;
/// A roundabout ring piece shorter than this (metres; an exit a car length after an entry) is
/// no Link of its own: its two junctions are merged like any other too short road's.
const SHORT_RING_PIECE: f64 = 6.0;
/// Rounds of merging before the remaining short roads are shortened instead.
const MERGE_ROUNDS: usize = 4;

/// The corners of one junction.
struct Work {
    junction: usize,
    legs: Vec<Leg>,
    corners: Vec<Option<Corner>>,
}

/// Phase 1: corners and the cut each leg wants (per road: at its start, at its end).
/// A leg's road, whether the leg is its end (else its start), and the cut the junction wants.
type Want = (RoadId, bool, f64);

fn plan(graph: &RoadGraph, roads: &[Road]) -> (Vec<Work>, Vec<f64>, Vec<f64>) {
    let mut road_of_segment: Vec<Option<RoadId>> = vec![None; graph.segments.len()];
    for r in roads {
        road_of_segment[r.segment.0 as usize] = Some(r.id);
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
                        .map(|o| overlap_extent(&reaches[i], &reaches[o]))
                        .fold(0.0, f64::max);
                    let want = left
                        .max(right)
                        .max(overlap)
                        .clamp(MIN_CUT, limit.max(GORE_MAX));
                    (leg.road, leg.at_end, want)
                })
                .collect();
            let work = Work {
                junction: ji,
                legs,
                corners,
            };
            (work, wants)
        })
        .collect();
    let mut works = Vec::with_capacity(planned.len());
    let mut want_start = vec![0.0f64; roads.len()];
    let mut want_end = vec![0.0f64; roads.len()];
    for (work, wants) in planned {
        for (road, at_end, want) in wants {
            let slot = if at_end {
                &mut want_end
            } else {
                &mut want_start
            };
            slot[road.0 as usize] = slot[road.0 as usize].max(want);
        }
        works.push(work);
    }
    (works, want_start, want_end)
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
fn merge_groups(
    graph: &RoadGraph,
    roads: &[Road],
    ws: &[f64],
    we: &[f64],
) -> Option<(Vec<u32>, u64)> {
    let mut parent: Vec<u32> = (0..graph.junctions.len() as u32).collect();
    let mut extent: Vec<roadgen_ir::BBox> = graph
        .junctions
        .iter()
        .map(|j| j.nodes.iter().map(|n| graph.node(*n).pos).collect())
        .collect();
    // Legs leading out of each group: a merge must leave at least two, or the group would no
    // longer be an Intersection and its roads would vanish from the network.
    let mut legs: Vec<usize> = graph.junctions.iter().map(|j| j.legs.len()).collect();
    fn find(p: &mut [u32], mut i: u32) -> u32 {
        while p[i as usize] != i {
            p[i as usize] = p[p[i as usize] as usize];
            i = p[i as usize];
        }
        i
    }
    let mut merged = 0;
    for r in roads {
        let a = &r.attrs;
        if ws[r.id.0 as usize] + we[r.id.0 as usize] <= room(r)
            || (a.roundabout && polyline::length(&r.axis) > SHORT_RING_PIECE)
        {
            continue;
        }
        let s = graph.segment(r.segment);
        let (ja, jb) = (graph.node(s.from).junction, graph.node(s.to).junction);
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
        let (x, y) = (find(&mut parent, ja.0), find(&mut parent, jb.0));
        let both = extent[x as usize].union(extent[y as usize]);
        let legs_after = (legs[x as usize] + legs[y as usize]).saturating_sub(2);
        if x == y || both.diagonal() > MAX_MERGED_EXTENT || legs_after < 2 {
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
        .map(|n| find(&mut parent, n.junction.0))
        .collect::<Vec<_>>();
    // `rebuild` wants a node id as each group's representative.
    let mut first_node = vec![u32::MAX; graph.junctions.len()];
    for (i, g) in group.iter().enumerate() {
        if first_node[*g as usize] == u32::MAX {
            first_node[*g as usize] = i as u32;
        }
    }
    let mut group: Vec<u32> = group.iter().map(|g| first_node[*g as usize]).collect();
    super::junctions::split_legless(graph, &mut group);
    // Merges that stand: how many junctions fewer there are.
    let after = group
        .iter()
        .collect::<std::collections::BTreeSet<_>>()
        .len();
    let merged = (graph.junctions.len() - after.min(graph.junctions.len())) as u64;
    (merged > 0).then_some((group, merged))
}

/// The shortest Seg_Axis the cuts leave, where the road is long enough (metres).
const MIN_SEG_AXIS: f64 = 0.8;

/// Pass body.
pub fn run(b: &mut Build) -> Result<(), BuildError> {
    let (works, want_start, want_end) = {
        let mut round = 0;
        loop {
            let graph = b.graph.as_ref().expect("graph");
            let roads = &b.network.as_ref().expect("roads pass ran").roads;
            let (works, ws, we) = plan(graph, roads);
            let merge = if round < MERGE_ROUNDS {
                merge_groups(graph, roads, &ws, &we)
            } else {
                None
            };
            let Some((groups, merged)) = merge else {
                break (works, ws, we);
            };
            b.stats.merged_for_short_roads += merged;
            let graph = b.graph.as_mut().expect("graph");
            super::junctions::rebuild(graph, Some(groups));
            b.network.as_mut().expect("network").roads = super::roads::roads_of(graph, &b.axes);
            round += 1;
        }
    };
    // Junctions merged for short roads between them have the legs of all.
    super::junctions::check_legs(b)?;
    let graph = b.graph.as_ref().expect("graph");
    let net = b.network.as_mut().expect("roads pass ran");

    // Phase 2: reconcile the two cuts of each road.
    for r in &mut net.roads {
        let len = polyline::length(&r.axis);
        let (a, z) = (want_start[r.id.0 as usize], want_end[r.id.0 as usize]);
        // What the cuts leave of a road: 1 m, or half of a short one, and never under 0.8 m
        // unless the road itself is shorter (OpenDRIVE readers sample roads every half metre;
        // pyxodr fails on a road with fewer than two samples).
        let min_link = (0.5 * len).clamp(MIN_SEG_AXIS, 1.0).min(0.9 * len);
        let room = len - min_link;
        let (a, z) = if a + z > room {
            b.stats.short_roads += 1;
            let k = room / (a + z);
            (a * k, z * k)
        } else {
            (a, z)
        };
        r.cut_start = a;
        r.cut_end = len - z;
        r.seg_axis = straight_ends(polyline::slice(&r.axis, r.cut_start, r.cut_end));
    }

    // Phase 3: polygons with the final cuts, each junction's on its own (in parallel: a polygon
    // reads the roads' cuts, not their ends), then numbered in junction order.
    let mut internal_of: BTreeMap<JunctionId, Vec<&Segment>> = BTreeMap::new();
    for s in &graph.segments {
        if let Some(j) = s.internal_to {
            internal_of.entry(j).or_default().push(s);
        }
    }
    let polygons: Vec<(Vec<Point2>, u32, bool)> = {
        let roads = &net.roads;
        works
            .par_iter()
            .map(|w| {
                let j = &graph.junctions[w.junction];
                let internal: Vec<Vec<Point2>> = internal_of
                    .get(&j.id)
                    .into_iter()
                    .flatten()
                    .map(|s| outline::surface(&b.axes[s.id.0 as usize], s.attrs.width / 2.0))
                    .collect();
                outline::polygon_of(&w.legs, &w.corners, roads, &internal)
            })
            .collect()
    };
    let mut intersections = Vec::with_capacity(works.len());
    for (w, (polygon, clamped, fallback)) in works.into_iter().zip(polygons) {
        let j = &graph.junctions[w.junction];
        let id = IntersectionId(intersections.len() as u32);
        for leg in &w.legs {
            let r = &mut net.roads[leg.road.0 as usize];
            if leg.at_end {
                r.end = Some(id)
            } else {
                r.start = Some(id)
            }
        }
        let roundabout = w
            .legs
            .iter()
            .any(|l| net.roads[l.road.0 as usize].attrs.roundabout);
        intersections.push(Intersection {
            id,
            junction: j.id,
            nodes: {
                let mut ids: Vec<i64> = j.nodes.iter().map(|n| graph.node(*n).source_id).collect();
                ids.sort_unstable();
                ids
            },
            polygon,
            links: Vec::new(),
            clamped_corners: clamped,
            convex_fallback: fallback,
            traffic_signals: j.traffic_signals,
            height: None,
            roundabout,
            ilanes: Vec::new(),
        });
    }
    b.stats.clamped_corners = intersections
        .iter()
        .map(|i| u64::from(i.clamped_corners))
        .sum();
    b.stats.convex_fallbacks = intersections.iter().filter(|i| i.convex_fallback).count() as u64;
    net.intersections = intersections;
    Ok(())
}

/// How much of each end of a Seg_Axis is one straight piece (metres).
///
/// Beyond the paper: the cut lines (and so the ends of the Links, of the lanes and of every
/// writer's lanes) are square to the Seg_Axis's end piece. A cut that falls a few centimetres past
/// a vertex would make that piece a short stub with its own direction, and readers that take a
/// lane's end direction from the last half metre or so (OpenDRIVE readers sampling roads every
/// 0.5 m: pyxodr, esmini's previews) would put a lane end beside the connecting road's, by up to
/// the lane's offset times the turn. The chord over the last metre is the end direction instead;
/// it is within a sagitta (L²/8R, 2 cm at the tightest bends the roads pass leaves) of the axis.
pub const STRAIGHT_END: f64 = 1.0;
/// A Seg_Axis shorter than this is one straight piece: readers sampling every half metre see
/// only its two ends (pyxodr takes round(L / 0.5) samples, two below 1.25 m).
const STRAIGHT_ROAD: f64 = 1.25;

/// How long the straight end pieces of a Seg_Axis `len` long are.
pub fn straight_end(len: f64) -> f64 {
    STRAIGHT_END.min(len / 2.0)
}

/// The Seg_Axis with its first and last [`STRAIGHT_END`] replaced by their chords (a short one
/// by its chord, or by two chords meeting half way).
fn straight_ends(axis: Vec<Point2>) -> Vec<Point2> {
    let len = polyline::length(&axis);
    let (first, last) = (axis[0], *axis.last().expect("axis"));
    if axis.len() <= 2 {
        return axis;
    }
    if len < STRAIGHT_ROAD {
        return vec![first, last];
    }
    let d = straight_end(len);
    let st = polyline::stations(&axis);
    let mut out = vec![first, polyline::point_at(&axis, d)];
    out.extend(
        axis.iter()
            .zip(&st)
            .filter(|&(_, &s)| s > d + 1e-6 && s < len - d - 1e-6)
            .map(|(p, _)| *p),
    );
    out.push(polyline::point_at(&axis, len - d));
    out.push(last);
    polyline::dedup(&mut out);
    out
}

/// The cut of a leg and its two cut points (right, left of the outward direction): square to the
/// Seg_Axis's end piece, so the Links, the lanes and every writer's lanes end on the same line.
pub fn cut_points(r: &Road, at_end: bool) -> (f64, Point2, Point2) {
    let hw = r.attrs.width / 2.0;
    if at_end {
        let outward_cut = polyline::length(&r.axis) - r.cut_end;
        (
            outward_cut,
            seg_end_point(r, true, hw),
            seg_end_point(r, true, -hw),
        )
    } else {
        (
            r.cut_start,
            seg_end_point(r, false, -hw),
            seg_end_point(r, false, hw),
        )
    }
}

/// The point `d` left of the Seg_Axis's start or end, square to its end piece.
pub fn seg_end_point(r: &Road, at_end: bool, d: f64) -> Point2 {
    let s = if at_end {
        polyline::length(&r.seg_axis)
    } else {
        0.0
    };
    offset::point_at(&r.seg_axis, s, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn arc(radius: f64, degrees: usize) -> Vec<Point2> {
        (0..=degrees)
            .map(|d| {
                let a = (d as f64).to_radians();
                Point2::new(radius * a.sin(), radius * (1.0 - a.cos()))
            })
            .collect()
    }

    #[test]
    fn seg_axis_ends_are_one_straight_metre() {
        let axis = arc(10.0, 90);
        let len = polyline::length(&axis);
        let out = straight_ends(axis.clone());
        let n = out.len();
        assert_eq!((out[0], out[n - 1]), (axis[0], axis[axis.len() - 1]));
        assert!((out[0].distance(out[1]) - STRAIGHT_END).abs() < 1e-3);
        assert!((out[n - 2].distance(out[n - 1]) - STRAIGHT_END).abs() < 1e-3);
        // In between it is the axis; the chords are within their sagitta of it (1/(8R) = 1.25 cm).
        for p in &out {
            assert!(polyline::distance_to(&axis, *p) < 1e-9);
        }
        for p in &axis {
            let d = polyline::distance_to(&out, *p);
            assert!(d <= 0.013, "{d}");
        }
        assert!(len - polyline::length(&out) < 1e-3);
    }

    #[test]
    fn a_short_seg_axis_is_one_chord_or_two() {
        let short = polyline::slice(&arc(10.0, 90), 0.0, 1.2);
        assert_eq!(straight_ends(short.clone()).len(), 2);
        let middling = polyline::slice(&arc(10.0, 90), 0.0, 1.8);
        let out = straight_ends(middling.clone());
        assert_eq!(out.len(), 3);
        assert!((out[0].distance(out[1]) - 0.9).abs() < 1e-3);
    }
}
