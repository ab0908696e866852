//! The junctions of the road graph from a grouping of its nodes: one junction per node (the
//! `topology` stage), nodes joined by short roads (`junctions`), junctions merged at roads too
//! short for both Intersections (the pipeline's merging fixed point). Each junction gets its legs
//! in order around it and whether it is signalised. Not a stage: the step those three share.

use crate::BuildError;
use roadgen_ir::{
    End, Junction, JunctionId, JunctionKind, Leg, NodeId, Point2, RoadGraph, Segment,
};
use std::path::Path;

/// How far along a leg its direction is taken (metres), so a kink at the node does not count.
const LEG_DIRECTION_DISTANCE: f64 = 10.0;
/// OSM maps traffic lights either on the junction node or, as often, on each approach way at
/// its stop line. A junction is signalised when a node of it carries the tag, or when at least
/// `SIGNALLED_LEGS` of its legs have one within `SIGNAL_REACH` metres of it (netconvert's
/// `--tls.guess-signals` looks 25 m out); one leg alone is a pedestrian crossing's light.
const SIGNAL_REACH: f64 = 25.0;
const SIGNALLED_LEGS: usize = 2;

/// The most legs a junction may have. Real ones have a handful (the largest OSM nodes a few
/// dozen); every pair of legs gets lanes through the junction, so a node of thousands of ways
/// would take minutes and gigabytes. Above this the build stops and names the node.
pub const MAX_LEGS: usize = 128;

/// The first junction (in junction order) with more than [`MAX_LEGS`] legs, as an error naming
/// `input`'s node.
pub fn check_legs(graph: &RoadGraph, input: &Path) -> Result<(), BuildError> {
    match graph.junctions.iter().find(|j| j.legs.len() > MAX_LEGS) {
        Some(j) => Err(BuildError::JunctionTooLarge {
            file: input.to_owned(),
            node: graph.junction_node_id(j.id),
            legs: j.legs.len(),
            max: MAX_LEGS,
        }),
        None => Ok(()),
    }
}

/// The representative of `i`'s group in a union-find forest (`parent[i] == i` at a root),
/// halving the paths it walks.
pub fn find(parent: &mut [u32], mut i: u32) -> u32 {
    while parent[i as usize] != i {
        parent[i as usize] = parent[parent[i as usize] as usize];
        i = parent[i as usize];
    }
    i
}

/// Groups that would have fewer than two roads leading out (a small closed network swallowed
/// whole) are split back into their nodes: as one junction, their roads would vanish.
pub fn split_legless(graph: &RoadGraph, group: &mut [u32]) {
    let mut out = vec![0u32; group.len()];
    let mut size = vec![0u32; group.len()];
    for &g in group.iter() {
        size[g as usize] += 1;
    }
    for s in &graph.segments {
        let (a, b) = (group[s.from.index()], group[s.to.index()]);
        if a != b {
            out[a as usize] += 1;
            out[b as usize] += 1;
        }
    }
    for (i, g) in group.iter_mut().enumerate() {
        if size[*g as usize] > 1 && out[*g as usize] < 2 {
            *g = i as u32;
        }
    }
}

/// Rebuilds the junction list from a grouping of nodes (`group[node]` = any representative of its
/// group), or one junction per node when `None`. Sets each node's junction, marks segments with both
/// ends in one joined junction as internal to it, and orders each junction's legs by angle.
pub fn regroup(graph: &mut RoadGraph, group: Option<Vec<u32>>) {
    let group = group.unwrap_or_else(|| (0..graph.nodes.len() as u32).collect());
    // Junctions numbered by their smallest node id, which is the order of first appearance.
    let mut junction_of_group = vec![u32::MAX; graph.nodes.len()];
    let mut members: Vec<Vec<NodeId>> = Vec::new();
    for (i, &g) in group.iter().enumerate() {
        if junction_of_group[g as usize] == u32::MAX {
            junction_of_group[g as usize] = members.len() as u32;
            members.push(Vec::new());
        }
        let j = junction_of_group[g as usize];
        members[j as usize].push(NodeId::new(i));
        graph.nodes[i].junction = JunctionId::new(j as usize);
    }
    let mut legs: Vec<Vec<Leg>> = vec![Vec::new(); members.len()];
    for s in &mut graph.segments {
        let (jf, jt) = (graph.nodes[s.from].junction, graph.nodes[s.to].junction);
        if jf == jt && members[jf.index()].len() > 1 {
            s.internal_to = Some(jf);
        } else {
            s.internal_to = None;
            legs[jf.index()].push(Leg {
                segment: s.id,
                end: End::Start,
            });
            legs[jt.index()].push(Leg {
                segment: s.id,
                end: End::End,
            });
        }
    }
    graph.junctions = members
        .into_iter()
        .zip(legs)
        .enumerate()
        .map(|(j, (nodes, mut legs))| {
            let centre = mean(nodes.iter().map(|n| graph.nodes[*n].pos));
            let mut keyed: Vec<(f64, Leg)> = legs
                .drain(..)
                .map(|l| (leg_angle(&graph.segments[l.segment], l.end, centre), l))
                .collect();
            keyed.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.segment.cmp(&b.1.segment)));
            let legs: Vec<Leg> = keyed.into_iter().map(|(_, l)| l).collect();
            let kind = match legs.len() {
                0 | 1 => JunctionKind::DeadEnd,
                2 => JunctionKind::Continuation,
                _ => JunctionKind::Junction,
            };
            let signalled_legs = legs
                .iter()
                .filter(|l| signal_near(&graph.segments[l.segment], l.end))
                .count();
            let traffic_signals = nodes.iter().any(|n| graph.nodes[*n].traffic_signals)
                || (kind == JunctionKind::Junction && signalled_legs >= SIGNALLED_LEGS);
            Junction {
                id: JunctionId::new(j),
                nodes,
                centre,
                legs,
                kind,
                traffic_signals,
            }
        })
        .collect();
}

fn mean(points: impl Iterator<Item = Point2>) -> Point2 {
    let (mut x, mut y, mut n) = (0.0, 0.0, 0.0);
    for p in points {
        x += p.x;
        y += p.y;
        n += 1.0;
    }
    Point2::new(x / n, y / n)
}

/// Direction in [0, 2π) counter-clockwise from east, from the junction centre to the point
/// `LEG_DIRECTION_DISTANCE` along the leg (or its middle, if shorter).
/// Whether a `highway=traffic_signals` node lies on the segment within `SIGNAL_REACH` of `end`.
fn signal_near(s: &Segment, end: End) -> bool {
    if s.signals.is_empty() {
        return false;
    }
    let st = crate::geometry::polyline::stations(&s.points);
    let total = st[st.len() - 1];
    s.signals.iter().any(|&i| {
        let along = st[i as usize];
        let from_end = if end == End::Start {
            along
        } else {
            total - along
        };
        from_end <= SIGNAL_REACH
    })
}

fn leg_angle(s: &Segment, end: End, centre: Point2) -> f64 {
    let pts: Vec<Point2> = match end {
        End::Start => s.points.clone(),
        End::End => s.points.iter().rev().copied().collect(),
    };
    let total = roadgen_ir::polyline_length(&pts);
    let target = LEG_DIRECTION_DISTANCE.min(total / 2.0);
    let p = point_along(&pts, target);
    // For a one-node junction the centre is the node itself; for a joined one, the leg's own node
    // lies off-centre, so the direction from the centre is the one that orders legs around it.
    let origin = if p.distance(centre) < 1e-9 {
        pts[0]
    } else {
        centre
    };
    let a = (p.y - origin.y).atan2(p.x - origin.x);
    if a < 0.0 {
        a + std::f64::consts::TAU
    } else {
        a
    }
}

fn point_along(pts: &[Point2], distance: f64) -> Point2 {
    let mut left = distance;
    for w in pts.windows(2) {
        let d = w[0].distance(w[1]);
        if d >= left {
            let t = if d > 0.0 { left / d } else { 0.0 };
            return Point2::new(
                w[0].x + t * (w[1].x - w[0].x),
                w[0].y + t * (w[1].y - w[0].y),
            );
        }
        left -= d;
    }
    *pts.last().expect("segments have points")
}
