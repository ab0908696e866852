//! Stage `widths`: roads whose widths are guesses (lanes × the typemap's lane width) but whose
//! mapped axes run closer to another road than those widths allow (dual carriageways drawn a few
//! metres apart, a service road alongside a street) are narrowed to fit, down to
//! `MIN_LANE_WIDTH` a lane, and counted; so are roads that come back beside themselves (a loop
//! whose arms run close before they meet). Roads that cross without a junction are left alone: that
//! is a different problem (a missing node or a missing layer tag), reported elsewhere.

use super::intersections::MAX_CUT;
use super::{Built, Context};
use crate::BuildError;
use crate::geometry::{self, intersect, polyline};
use crate::tags::MIN_WALKWAY_WIDTH;
use roadgen_ir::{CycleWay, Point2, RoadAttrs};
use rstar::primitives::{GeomWithData, Line};
use rstar::{AABB, RTree};

/// The narrowest lane a road is narrowed to (metres).
pub const MIN_LANE_WIDTH: f64 = 2.5;
/// Road pieces meeting at less than this angle (radians) count as running alongside each other.
pub const ALONGSIDE: f64 = 0.5;
/// The narrowest cycle lane kept (metres): a bicycle's width with a little room.
const MIN_CYCLE_WIDTH: f64 = 1.0;

/// Near a junction two roads share, closeness is the Intersection's business, not the widths'.
const NEAR_SHARED_JUNCTION: f64 = MAX_CUT;
/// Axis pieces are compared in lengths of at most this (metres).
const PIECE: f64 = 10.0;
/// Room left between the two roads after narrowing (metres).
pub const GAP: f64 = 0.2;

type Piece = GeomWithData<Line<[f64; 2]>, (usize, f64, f64)>;

fn segment_distance(a0: Point2, a1: Point2, b0: Point2, b1: Point2) -> f64 {
    let d = |p: Point2, q0: Point2, q1: Point2| polyline::distance_to(&[q0, q1], p);
    d(a0, b0, b1)
        .min(d(a1, b0, b1))
        .min(d(b0, a0, a1))
        .min(d(b1, a0, a1))
}

pub fn run(cx: &mut Context, b: &mut Built) -> Result<(), BuildError> {
    let Built {
        graph,
        network: net,
        ..
    } = b;
    let roads = &net.roads;
    let mut pieces: Vec<Piece> = Vec::new();
    for (i, r) in roads.iter().enumerate() {
        let st = polyline::stations(&r.axis);
        for k in 0..r.axis.len() - 1 {
            // Long straight pieces are cut into short ones, so the part near a junction can be told
            // from the rest.
            let n = ((st[k + 1] - st[k]) / PIECE).ceil().max(1.0) as usize;
            for m in 0..n {
                let (t0, t1) = (m as f64 / n as f64, (m + 1) as f64 / n as f64);
                let p = r.axis[k].lerp(r.axis[k + 1], t0);
                let q = r.axis[k].lerp(r.axis[k + 1], t1);
                let span = st[k + 1] - st[k];
                let data = (i, st[k] + t0 * span, st[k] + t1 * span);
                pieces.push(GeomWithData::new(Line::new([p.x, p.y], [q.x, q.y]), data));
            }
        }
    }
    let tree = RTree::bulk_load(pieces.clone());
    let max_half = roads
        .iter()
        .map(|r| r.attrs.width / 2.0)
        .fold(0.0, f64::max);
    let ends: Vec<_> = roads
        .iter()
        .map(|r| {
            let s = graph.segment(r.segment);
            (graph.node(s.from).junction, graph.node(s.to).junction)
        })
        .collect();
    let lengths: Vec<f64> = roads.iter().map(|r| polyline::length(&r.axis)).collect();
    // Per road, the widest it may be.
    let mut limit: Vec<f64> = roads.iter().map(|r| r.attrs.width).collect();
    // Per road, whether what narrows it is on its left, on its right.
    let mut beside: Vec<[bool; 2]> = vec![[false; 2]; roads.len()];
    for piece in &pieces {
        let (i, s0, s1) = piece.data;
        let r = &roads[i];
        let (p0, p1) = (
            Point2::new(piece.geom().from[0], piece.geom().from[1]),
            Point2::new(piece.geom().to[0], piece.geom().to[1]),
        );
        let reach = r.attrs.width / 2.0 + max_half;
        let env = AABB::from_corners(
            [p0.x.min(p1.x) - reach, p0.y.min(p1.y) - reach],
            [p0.x.max(p1.x) + reach, p0.y.max(p1.y) + reach],
        );
        let len_r = lengths[i];
        for other in tree.locate_in_envelope_intersecting(env) {
            let (o, t0, t1) = other.data;
            // A road beside itself (a loop's arms near its neck) counts as beside another, away
            // from its own bends, whose insides the offsets cut out.
            let own_bend = o == i && (t0 - s0).abs() < 2.0 * r.attrs.width + 2.0 * PIECE;
            if own_bend || roads[o].attrs.level() != r.attrs.level() {
                continue;
            }
            let ro = &roads[o];
            let (q0, q1) = (
                Point2::new(other.geom().from[0], other.geom().from[1]),
                Point2::new(other.geom().to[0], other.geom().to[1]),
            );
            if intersect::segments(p0, p1, q0, q1).is_some() {
                continue;
            }
            let angle = geometry::signed_angle(p1 - p0, q1 - q0).abs();
            if angle.min(std::f64::consts::PI - angle) > ALONGSIDE {
                continue;
            }
            // Near a junction both roads reach, their closeness is the Intersection's to handle.
            let ((ra, rz), (oa, oz), len_o) = (ends[i], ends[o], lengths[o]);
            let near = |j| {
                let r_near = (j == ra && s0 < NEAR_SHARED_JUNCTION)
                    || (j == rz && len_r - s1 < NEAR_SHARED_JUNCTION);
                let o_near = (j == oa && t0 < NEAR_SHARED_JUNCTION)
                    || (j == oz && len_o - t1 < NEAR_SHARED_JUNCTION);
                r_near || o_near
            };
            if [oa, oz].iter().any(|j| (*j == ra || *j == rz) && near(*j)) {
                continue;
            }
            let d = segment_distance(p0, p1, q0, q1);
            let need = (r.attrs.width + ro.attrs.width) / 2.0;
            if d < need - GAP {
                let k = ((2.0 * d - 2.0 * GAP) / (2.0 * need)).max(0.0);
                limit[i] = limit[i].min(r.attrs.width * k);
                let (pm, qm) = (p0.lerp(p1, 0.5), q0.lerp(q1, 0.5));
                beside[i][usize::from((p1 - p0).cross(qm - pm) < 0.0)] = true;
            }
        }
    }
    for (i, r) in net.roads.iter_mut().enumerate() {
        let lanes = f64::from(r.attrs.lanes_forward + r.attrs.lanes_backward);
        let narrowed = limit[i].max(lanes * MIN_LANE_WIDTH);
        if narrowed < r.attrs.width - 1e-6 {
            let before = r.attrs.width;
            let mut attrs = r.attrs.clone();
            // A neighbour on one side only (a dual carriageway's other half) takes the walkway
            // and cycle lane on that side first: they would be in the median, while the outer
            // ones are the street's, and pedestrians need them to go along it.
            if let [true, false] | [false, true] = beside[i] {
                give_up_side(&mut attrs, beside[i][0], before - narrowed);
            }
            if narrowed < attrs.width - 1e-6 {
                shrink_in_proportion(&mut attrs, narrowed, lanes);
            }
            for a in [&mut r.attrs, &mut graph.segments[r.segment].attrs] {
                a.width = attrs.width;
                a.lane_width = attrs.lane_width;
                a.sidewalk_left = attrs.sidewalk_left;
                a.sidewalk_right = attrs.sidewalk_right;
                a.cycle_left = attrs.cycle_left;
                a.cycle_right = attrs.cycle_right;
            }
            cx.diagnostics.warn(
                "road narrowed to fit beside another (mapped closer than its width)",
                || format!("way {}: {before:.1} m to {:.1} m", r.way_id, attrs.width),
            );
        }
    }
    Ok(())
}

/// Narrows the walkway and cycle lane on one side (`left`, else right) of `attrs` by `excess`
/// metres in proportion, dropping those that end below their minimum; the carriageway keeps its
/// width, so the road may end narrower than asked.
pub fn give_up_side(attrs: &mut RoadAttrs, left: bool, excess: f64) {
    let (walk, cycle) = if left {
        (&mut attrs.sidewalk_left, &mut attrs.cycle_left)
    } else {
        (&mut attrs.sidewalk_right, &mut attrs.cycle_right)
    };
    let side = *walk + cycle.map_or(0.0, |c| c.width);
    if side <= 0.0 {
        return;
    }
    (*walk, *cycle) = scaled(*walk, *cycle, ((side - excess) / side).max(0.0));
    let after = *walk + cycle.map_or(0.0, |c| c.width);
    attrs.width -= side - after;
}

/// Shrinks the whole cross-section of `attrs` to `narrowed` in proportion, the lanes no narrower
/// than their minimum (the sidewalks and cycle lanes give up the rest).
fn shrink_in_proportion(attrs: &mut RoadAttrs, narrowed: f64, lanes: f64) {
    let before = attrs.width;
    let walks = attrs.sidewalk_left + attrs.sidewalk_right + attrs.cycle_width();
    let carriageway = ((before - walks) * narrowed / before)
        .max(lanes * MIN_LANE_WIDTH)
        .min(narrowed);
    let walks_k = if walks > 0.0 {
        (narrowed - carriageway) / walks
    } else {
        0.0
    };
    (attrs.sidewalk_left, attrs.cycle_left) =
        scaled(attrs.sidewalk_left, attrs.cycle_left, walks_k);
    (attrs.sidewalk_right, attrs.cycle_right) =
        scaled(attrs.sidewalk_right, attrs.cycle_right, walks_k);
    let carriageway = narrowed - attrs.sidewalk_left - attrs.sidewalk_right - attrs.cycle_width();
    attrs.width = narrowed;
    attrs.lane_width = carriageway / lanes;
}

/// A side's walkway and cycle lane `k` times as wide. A walkway squeezed below two walking
/// stripes is dropped (people walking both ways could not pass on it), and so is a cycle lane
/// below a bicycle's width.
fn scaled(walk: f64, cycle: Option<CycleWay>, k: f64) -> (f64, Option<CycleWay>) {
    let kept = |w: f64, min: f64| if w * k < min { 0.0 } else { w * k };
    let cycle = cycle.and_then(|c| {
        let width = kept(c.width, MIN_CYCLE_WIDTH);
        (width > 0.0).then_some(CycleWay { width, ..c })
    });
    (kept(walk, MIN_WALKWAY_WIDTH), cycle)
}
