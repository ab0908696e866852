//! Pass `intersections`: the paper's section 3.2, steps 2 to 4. For each pair of angularly
//! neighbouring legs of a junction, a corner arc of radius R = v²/(127(u+i)) tangent to both road
//! boundaries (the smaller design speed governs); each leg is cut across at the farthest tangent
//! point of its two corners; the Intersection polygon runs along the cut lines, the boundaries and
//! the corner arcs (sampled, so the kerb is round).
//!
//! Very acute corners would push the tangent points far out; tangent distances are limited to
//! `MAX_CUT` from the junction (plus a joined junction's extent) and such corners are counted as
//! clamped. Roads too short for both of their cuts have them shortened in proportion.

use super::Build;
use crate::BuildError;
use crate::geometry::{self, bezier, intersect, offset, polygon, polyline};
use roadgen_ir::{End, Intersection, IntersectionId, Junction, Point2, Road, RoadGraph, RoadId};

/// The paper's L_dis: the size an Intersection may reach from its junction (metres).
pub const MAX_CUT: f64 = 30.0;
/// Where two boundaries only part farther out than `MAX_CUT` (very acute forks), the legs are cut
/// where they part, up to this far: the gore between them belongs to the Intersection.
pub const GORE_MAX: f64 = 80.0;
/// Every leg is cut at least this far from its node, so an Intersection always has an area.
pub const MIN_CUT: f64 = 1.0;
/// Boundaries are extended behind the leg's node by this many metres, so that corners of joined
/// junctions (legs from different nodes) are found too.
const BACK: f64 = 20.0;
/// Corners whose legs are more than this far apart (radians, on the corner's side) are not rounded:
/// the kerb runs straight from one cut to the next.
const REFLEX: f64 = std::f64::consts::PI * 0.97;
/// Largest kerb radius at a roundabout entry or exit (metres).
const RING_CORNER_RADIUS: f64 = 4.0;
/// Arc samples per corner.
const ARC_SPACING: f64 = 1.0;

/// One leg of a junction, seen from the junction: its road's axis oriented outward.
struct Leg {
    road: RoadId,
    at_end: bool,
    /// Outward axis, extended `BACK` metres behind the node.
    axis: Vec<Point2>,
    half_width: f64,
    /// Direction from the junction centre (radians), as the junction pass ordered the legs.
    angle: f64,
    radius: f64,
}

impl Leg {
    fn left(&self) -> Vec<Point2> {
        offset::offset(&self.axis, self.half_width)
            .into_iter()
            .map(|o| o.p)
            .collect()
    }
    fn right(&self) -> Vec<Point2> {
        offset::offset(&self.axis, -self.half_width)
            .into_iter()
            .map(|o| o.p)
            .collect()
    }
}

/// The corner between leg `i`'s left boundary and the next leg's right boundary.
#[derive(Clone, Debug)]
struct Corner {
    /// Arc lengths along the two outward axes (from the node) of the tangent points.
    s_i: f64,
    s_j: f64,
    /// Tangent points and the arc between them (both ends included).
    arc: Vec<Point2>,
    /// Where the two boundaries cross.
    apex: Point2,
    clamped: bool,
}

/// Corner radius for two roads: the one with the smaller design speed governs.
fn radius(r: &Road) -> f64 {
    let a = &r.attrs;
    let r = a.design_speed_kmh.powi(2) / (127.0 * (a.side_friction + a.superelevation));
    // Kerbs where a road meets a roundabout's ring are tighter than the ring's own design radius
    // allows; on small rings, a normal corner would eat the ring segment between two entries.
    if a.roundabout {
        r.min(RING_CORNER_RADIUS)
    } else {
        r
    }
}

fn outward_axis(r: &Road, at_end: bool) -> Vec<Point2> {
    let mut axis = r.axis.clone();
    if at_end {
        axis.reverse();
    }
    let dir = geometry::unit(geometry::sub(axis[1], axis[0]));
    axis.insert(0, geometry::sub(axis[0], geometry::scale(dir, BACK)));
    axis
}

fn legs_of(j: &Junction, road_of_segment: &[Option<RoadId>], roads: &[Road]) -> Vec<Leg> {
    let n = j.legs.len() as f64;
    j.legs
        .iter()
        .enumerate()
        .map(|(k, l)| {
            let road = road_of_segment[l.segment.0 as usize].expect("legs are roads");
            let r = &roads[road.0 as usize];
            let at_end = l.end == End::End;
            let axis = outward_axis(r, at_end);
            let d = geometry::sub(axis[2.min(axis.len() - 1)], j.centre);
            let angle = if d.x == 0.0 && d.y == 0.0 {
                k as f64 / n
            } else {
                d.y.atan2(d.x)
            };
            Leg {
                road,
                at_end,
                axis,
                half_width: r.attrs.width / 2.0,
                angle,
                radius: radius(r),
            }
        })
        .collect()
}

/// The CCW angle from leg a to leg b in (0, 2π].
fn gap(a: f64, b: f64) -> f64 {
    let g = (b - a).rem_euclid(std::f64::consts::TAU);
    if g <= 1e-12 { std::f64::consts::TAU } else { g }
}

fn corner(a: &Leg, b: &Leg, limit: f64) -> Option<Corner> {
    if gap(a.angle, b.angle) > REFLEX {
        return None;
    }
    let (la, rb) = (a.left(), b.right());
    let (_, sa, sb) = intersect::first_crossing(&la, &rb)?;
    let ta = polyline::tangent_at(&la, sa);
    let tb = polyline::tangent_at(&rb, sb);
    let theta = geometry::dot(ta, tb).clamp(-1.0, 1.0).acos();
    if theta < 1e-6 {
        return None;
    }
    let radius = a.radius.min(b.radius);
    let mut d = radius / (theta / 2.0).tan();
    // Arc lengths along the boundaries from the node (the boundaries start BACK behind it).
    let (na, nb) = (sa - BACK, sb - BACK);
    let mut clamped = false;
    if na + d > limit || nb + d > limit {
        d = (limit - na).min(limit - nb).max(0.0);
        clamped = true;
    }
    let (pa, pb) = (
        polyline::point_at(&la, sa + d),
        polyline::point_at(&rb, sb + d),
    );
    // A cubic Bezier close to the circular arc of the (possibly reduced) radius.
    let r_eff = d * (theta / 2.0).tan();
    let turn = std::f64::consts::PI - theta;
    let h = 4.0 / 3.0 * (turn / 4.0).tan() * r_eff;
    let (ta2, tb2) = (
        polyline::tangent_at(&la, sa + d),
        polyline::tangent_at(&rb, sb + d),
    );
    let control = [
        pa,
        geometry::sub(pa, geometry::scale(ta2, h)),
        geometry::sub(pb, geometry::scale(tb2, h)),
        pb,
    ];
    let arc = if d > 0.0 {
        bezier::sample(&control, ARC_SPACING)
    } else {
        vec![pa, pb]
    };
    let (s_i, _) = polyline::project(&a.axis, pa);
    let (s_j, _) = polyline::project(&b.axis, pb);
    Some(Corner {
        s_i: s_i - BACK,
        s_j: s_j - BACK,
        arc,
        apex: polyline::point_at(&la, sa),
        clamped,
    })
}

/// Cross-sections are tried this far apart when looking for where two legs stop overlapping.
const OVERLAP_STEP: f64 = 1.0;

/// What the overlap test needs of a leg: its cross-sections every `OVERLAP_STEP` metres from the
/// node out to `GORE_MAX`, and its surface that far (with its box).
struct Reach {
    sections: Vec<(f64, Point2, Point2)>,
    surface: Vec<Point2>,
    bbox: roadgen_ir::BBox,
}

fn reach(leg: &Leg) -> Reach {
    let len = polyline::length(&leg.axis) - BACK;
    let axis = polyline::slice(
        &leg.axis,
        BACK,
        BACK + len.min(GORE_MAX + 2.0 * leg.half_width),
    );
    let surface = if axis.len() >= 2 {
        self::surface(&axis, leg.half_width)
    } else {
        Vec::new()
    };
    let bbox = surface.iter().copied().collect();
    let st = polyline::stations(&axis);
    let mut sections = Vec::new();
    let mut s = MIN_CUT;
    let mut piece = 0;
    while s <= len.min(GORE_MAX) && axis.len() >= 2 {
        while piece + 2 < axis.len() && st[piece + 1] < s {
            piece += 1;
        }
        let d = st[piece + 1] - st[piece];
        let t = if d > 0.0 {
            ((s - st[piece]) / d).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let p = geometry::lerp(axis[piece], axis[piece + 1], t);
        let n = geometry::scale(
            geometry::left(geometry::unit(geometry::sub(axis[piece + 1], axis[piece]))),
            leg.half_width,
        );
        sections.push((s, geometry::add(p, n), geometry::sub(p, n)));
        s += OVERLAP_STEP;
    }
    Reach {
        sections,
        surface,
        bbox,
    }
}

/// How far along leg `a` (from its node) its surface still overlaps leg `b`'s, up to `GORE_MAX`:
/// the farthest cross-section of `a` that touches `b`'s surface, plus one step.
fn overlap_extent(a: &Reach, b: &Reach) -> f64 {
    if b.surface.len() < 3 {
        return 0.0;
    }
    let in_box = |p: &Point2| {
        p.x >= b.bbox.min_x && p.x <= b.bbox.max_x && p.y >= b.bbox.min_y && p.y <= b.bbox.max_y
    };
    let last = a
        .sections
        .iter()
        .rev()
        .find(|(_, l, r)| {
            (in_box(l) || in_box(r) || in_box(&geometry::lerp(*l, *r, 0.5)))
                && polygon::segment_touches_ring(*l, *r, &b.surface)
        })
        .map_or(0.0, |(s, _, _)| *s);
    if last > 0.0 { last + OVERLAP_STEP } else { 0.0 }
}

/// Junctions merged because of a short road between them may span at most this (metres).
const MAX_MERGED_EXTENT: f64 = 60.0;
/// Rounds of merging before the remaining short roads are shortened instead.
const MERGE_ROUNDS: usize = 4;

/// The corners of one junction.
struct Work {
    junction: usize,
    legs: Vec<Leg>,
    corners: Vec<Option<Corner>>,
}

/// Phase 1: corners and the cut each leg wants (per road: at its start, at its end).
fn plan(graph: &RoadGraph, roads: &[Road]) -> (Vec<Work>, Vec<f64>, Vec<f64>) {
    let mut road_of_segment: Vec<Option<RoadId>> = vec![None; graph.segments.len()];
    for r in roads {
        road_of_segment[r.segment.0 as usize] = Some(r.id);
    }
    let mut works = Vec::new();
    let mut want_start = vec![0.0f64; roads.len()];
    let mut want_end = vec![0.0f64; roads.len()];
    for (ji, j) in graph.junctions.iter().enumerate() {
        if j.legs.len() < 2 {
            continue;
        }
        let legs = legs_of(j, &road_of_segment, roads);
        let extent: roadgen_ir::BBox = j.nodes.iter().map(|n| graph.node(*n).pos).collect();
        let limit = MAX_CUT + extent.diagonal();
        let k = legs.len();
        let corners: Vec<Option<Corner>> = (0..k)
            .map(|i| corner(&legs[i], &legs[(i + 1) % k], limit))
            .collect();
        let reaches: Vec<Reach> = legs.iter().map(reach).collect();
        for (i, leg) in legs.iter().enumerate() {
            let left = corners[i].as_ref().map_or(0.0, |c| c.s_i);
            let right = corners[(i + k - 1) % k].as_ref().map_or(0.0, |c| c.s_j);
            // Beyond its corners, a leg is cut where its surface stops overlapping the other legs'
            // (slip roads drawn alongside a carriageway, forks whose boundaries never cross).
            let overlap = (0..k)
                .filter(|&o| o != i)
                .map(|o| overlap_extent(&reaches[i], &reaches[o]))
                .fold(0.0, f64::max);
            let want = left
                .max(right)
                .max(overlap)
                .clamp(MIN_CUT, limit.max(GORE_MAX));
            let slot = if leg.at_end {
                &mut want_end
            } else {
                &mut want_start
            };
            slot[leg.road.0 as usize] = slot[leg.road.0 as usize].max(want);
        }
        works.push(Work {
            junction: ji,
            legs,
            corners,
        });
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
/// Intersection per entry, nor on bridges or in tunnels).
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
            || a.roundabout
            || a.bridge
            || a.tunnel
        {
            continue;
        }
        let s = graph.segment(r.segment);
        let (ja, jb) = (graph.node(s.from).junction, graph.node(s.to).junction);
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
    let graph = b.graph.as_ref().expect("graph");
    let net = b.network.as_mut().expect("roads pass ran");

    // Phase 2: reconcile the two cuts of each road.
    for r in &mut net.roads {
        let len = polyline::length(&r.axis);
        let (a, z) = (want_start[r.id.0 as usize], want_end[r.id.0 as usize]);
        let min_link = (0.2 * len).min(1.0);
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
        r.seg_axis = polyline::slice(&r.axis, r.cut_start, r.cut_end);
    }

    // Phase 3: polygons with the final cuts.
    let mut intersections = Vec::with_capacity(works.len());
    for w in works {
        let j = &graph.junctions[w.junction];
        let id = IntersectionId(intersections.len() as u32);
        let internal: Vec<Vec<Point2>> = graph
            .segments
            .iter()
            .filter(|s| s.internal_to == Some(j.id))
            .map(|s| surface(&b.axes[s.id.0 as usize], s.attrs.width / 2.0))
            .collect();
        let (polygon, clamped, fallback) = polygon_of(&w.legs, &w.corners, &net.roads, &internal);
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
            polygon,
            links: Vec::new(),
            clamped_corners: clamped,
            convex_fallback: fallback,
            traffic_signals: j.traffic_signals,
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

/// The cut of a leg and its two cut points (right, left of the outward direction), computed on the
/// road's own axis so the Links get the very same coordinates.
pub fn cut_points(r: &Road, at_end: bool) -> (f64, Point2, Point2) {
    let hw = r.attrs.width / 2.0;
    if at_end {
        let s = r.cut_end;
        let outward_cut = polyline::length(&r.axis) - s;
        (
            outward_cut,
            offset::point_at(&r.axis, s, hw),
            offset::point_at(&r.axis, s, -hw),
        )
    } else {
        let s = r.cut_start;
        (
            s,
            offset::point_at(&r.axis, s, -hw),
            offset::point_at(&r.axis, s, hw),
        )
    }
}

/// The road surface along `axis`, `half_width` each side, as a ring.
fn surface(axis: &[Point2], half_width: f64) -> Vec<Point2> {
    let right: Vec<Point2> = offset::offset(axis, -half_width)
        .into_iter()
        .map(|o| o.p)
        .collect();
    let left: Vec<Point2> = offset::offset(axis, half_width)
        .into_iter()
        .map(|o| o.p)
        .collect();
    right.into_iter().chain(left.into_iter().rev()).collect()
}

/// The outline of the union of an Intersection's pieces, with the cut points put back exactly
/// (the union works on a snapped grid), if it is one simple polygon.
fn union_outline(
    legs: &[Leg],
    corners: &[Option<Corner>],
    cuts: &[(f64, Point2, Point2)],
    internal: &[Vec<Point2>],
) -> Option<Vec<Point2>> {
    let ring =
        |pts: &[Point2]| geo::Polygon::new(pts.iter().map(|p| (p.x, p.y)).collect(), Vec::new());
    let mut pieces = Vec::new();
    let mut middle = Vec::new();
    for (leg, (c, r, l)) in legs.iter().zip(cuts) {
        let stub = polyline::slice(&leg.axis, BACK, BACK + c.max(MIN_CUT / 2.0));
        let mut surf = surface(&stub, leg.half_width);
        let n = surf.len();
        // The stub's outer corners are the cut points themselves.
        surf[n / 2 - 1] = *r;
        surf[n / 2] = *l;
        middle.push(surf[0]);
        middle.push(surf[n - 1]);
        pieces.push(ring(&surf));
    }
    for c in corners.iter().flatten() {
        let mut fill = c.arc.clone();
        fill.push(c.apex);
        pieces.push(ring(&fill));
    }
    let mut hull = polygon::convex_hull(&middle);
    polygon::make_ccw(&mut hull);
    pieces.push(ring(&hull));
    pieces.extend(internal.iter().map(|s| ring(s)));
    let union = geo::unary_union(&pieces);
    let [only] = union.0.as_slice() else {
        return None;
    };
    let mut out: Vec<Point2> = only
        .exterior()
        .coords()
        .map(|c| Point2::new(c.x, c.y))
        .collect();
    out.pop();
    for p in &mut out {
        for (_, r, l) in cuts {
            for q in [r, l] {
                if p.distance(*q) < 1e-3 {
                    *p = *q;
                }
            }
        }
    }
    closed_simple(out)
}

/// The ring closed, deduplicated, counter-clockwise, if it is a simple polygon.
fn closed_simple(mut ring: Vec<Point2>) -> Option<Vec<Point2>> {
    polyline::dedup(&mut ring);
    while ring.len() > 1 && ring[0].distance(*ring.last().expect("ring")) < 1e-6 {
        ring.pop();
    }
    polygon::make_ccw(&mut ring);
    polygon::is_simple(&ring).then_some(ring)
}

fn polygon_of(
    legs: &[Leg],
    corners: &[Option<Corner>],
    roads: &[Road],
    internal: &[Vec<Point2>],
) -> (Vec<Point2>, u32, bool) {
    let k = legs.len();
    let cuts: Vec<(f64, Point2, Point2)> = legs
        .iter()
        .map(|l| cut_points(&roads[l.road.0 as usize], l.at_end))
        .collect();
    let mut ring: Vec<Point2> = Vec::new();
    let mut clamped = 0;
    for i in 0..k {
        let j = (i + 1) % k;
        let (ci, ri, li) = cuts[i];
        ring.push(ri);
        ring.push(li);
        if let Some(c) = &corners[i] {
            clamped += u32::from(c.clamped);
            let (cj, _, _) = cuts[j];
            // A cut shortened below its tangent point: start the arc at the cut instead.
            if c.s_i > ci + 1e-6 || c.s_j > cj + 1e-6 {
                clamped += 1;
                continue;
            }
            // Along leg i's left boundary from the cut back to the tangent point, the arc, then
            // along leg j's right boundary out to its cut.
            let la = legs[i].left();
            let (sa_cut, _) = polyline::project(&la, li);
            let (sa_t, _) = polyline::project(&la, c.arc[0]);
            if sa_cut - sa_t > 1e-6 {
                let mut back = polyline::slice(&la, sa_t, sa_cut);
                back.reverse();
                ring.extend(back.into_iter().skip(1));
            }
            ring.extend(c.arc.iter().copied());
            let rb = legs[j].right();
            let (_, _, rj) = cuts[j];
            let (sb_t, _) = polyline::project(&rb, *c.arc.last().expect("arc"));
            let (sb_cut, _) = polyline::project(&rb, rj);
            if sb_cut - sb_t > 1e-6 {
                let out = polyline::slice(&rb, sb_t, sb_cut);
                ring.extend(
                    out.into_iter()
                        .skip(1)
                        .take_while(|p| p.distance(rj) > 1e-6),
                );
            }
        }
    }
    if let Some(ring) = closed_simple(ring) {
        return (ring, clamped, false);
    }
    // Without the kerb arcs: straight from cut to cut, which keeps the seams with the Links.
    let straight: Vec<Point2> = cuts.iter().flat_map(|c| [c.1, c.2]).collect();
    if let Some(ring) = closed_simple(straight.clone()) {
        return (ring, clamped + k as u32, false);
    }
    // The union of the pieces the Intersection is made of: each leg's surface up to its cut, the
    // kerb corners, the middle between the legs, and roads inside a joined junction.
    if let Some(ring) = union_outline(legs, corners, &cuts, internal) {
        return (ring, clamped + k as u32, false);
    }
    // The paper's convex polygon of the cut points, when nothing else gives a simple outline.
    let points = straight;
    let mut hull = polygon::convex_hull(&points);
    polygon::make_ccw(&mut hull);
    (hull, clamped, true)
}
