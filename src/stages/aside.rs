//! Stage `aside`: footpaths and cycleways mapped on a road's surface are moved out beside it.
//! OSM maps a sidewalk or a cycle track as a way of its own a metre or two from the road's centre
//! line (way 330824513 in Andorra runs 1.6–3.5 m from the axis of CG-2, whose carriageway is 5 m
//! wide; a cycleway and a shared footway are drawn 0.5–2 m apart). At the widths the typemap gives
//! them the two surfaces overlap by hundreds of square metres, which no cut can repair (a cut must
//! keep both Seg_Axes) and which a GIS, a simulator and a 3D reader all see. Drawn where they are
//! meant to be, beside each other, they do not.
//!
//! Who moves: a road without car lanes (a path) beside one that outranks it (higher class, then
//! wider, then the earlier way), on the same level and running alongside it. Each axis point is
//! pushed straight away from the other's axis until the two surfaces are `GAP` apart; the pushes
//! taper off along the path at `TAPER` so that it bends, not jumps, and are nothing at the path's
//! ends (its junction nodes, shared with other roads, stay where they are). Roads closer than a
//! path can be pushed are left to the `widths` stage, which runs next.

// Room left between the surfaces and what runs alongside: as the widths stage has them.
use super::widths::{ALONGSIDE, GAP};
use super::{Built, Context};
use crate::BuildError;
use crate::geometry::polyline;
use roadgen_ir::JunctionKind::DeadEnd;
use roadgen_ir::{Mode, Point2, Road};
use rstar::RTree;
use rstar::primitives::{GeomWithData, Line};

/// How fast a push tapers off along the path (metres per metre): 1 in 4, a gentle bend.
const TAPER: f64 = 0.25;
/// A push larger than this (metres) is not made: the path is not beside the road but a
/// different mapping (a path along the middle of a square), left as it is.
const MAX_PUSH: f64 = 8.0;
/// Spacing (metres) of the points a pushed axis is drawn through.
const STEP: f64 = 2.0;

type Piece = GeomWithData<Line<[f64; 2]>, usize>;

pub fn run(cx: &mut Context, b: &mut Built) -> Result<(), BuildError> {
    let roads = &b.network.roads;
    let paths: Vec<usize> = (0..roads.len()).filter(|&i| is_path(&roads[i])).collect();
    if paths.is_empty() {
        return Ok(());
    }
    let mut moved = vec![0.0f64; roads.len()];
    // One pass, against the roads as mapped: a path pushed again from where the first push left
    // it would bend twice as sharply near the ends that stay.
    {
        let tree = RTree::bulk_load(pieces(&b.network.roads));
        let reach = b
            .network
            .roads
            .iter()
            .map(|r| r.attrs.width)
            .fold(0.0, f64::max);
        let pushed: Vec<(usize, Vec<Point2>, f64)> = paths
            .iter()
            .filter_map(|&p| {
                let s = b.graph.segment(b.network.roads[p].segment);
                let dead_end = |n| b.graph.junction(b.graph.node(n).junction).kind == DeadEnd;
                let free = [dead_end(s.from), dead_end(s.to)];
                let (axis, most) = pushed_axis(&b.network.roads, p, free, &tree, reach)?;
                Some((p, axis, most))
            })
            .collect();
        for (p, axis, most) in pushed {
            moved[p] = moved[p].max(most);
            let r = &mut b.network.roads[p];
            r.cut_end = polyline::length(&axis);
            r.seg_axis = axis.clone();
            b.axes.set(r.segment, axis.clone());
            r.axis = axis;
        }
    }
    for (r, &m) in b.network.roads.iter().zip(&moved) {
        if m > 0.0 {
            cx.stats.paths_moved_aside += 1;
            cx.stats.max_path_move = cx.stats.max_path_move.max(m);
            cx.diagnostics.warn(
                "path mapped on a road's surface moved out beside it",
                || format!("way {}: up to {m:.1} m", r.way_id),
            );
        }
    }
    Ok(())
}

/// A road no car may use: a footway, a cycleway, steps, a path.
fn is_path(r: &Road) -> bool {
    let uses = r
        .attrs
        .lane_use_forward
        .iter()
        .chain(&r.attrs.lane_use_backward);
    let mut uses = uses.peekable();
    uses.peek().is_some() && uses.all(|u| !u.allowed.contains(Mode::Car))
}

/// Whether `a` gives way to `b`: the lower class, then the narrower, then the later way.
fn yields(a: &Road, b: &Road) -> bool {
    (a.attrs.priority, -a.attrs.width, -a.way_id) < (b.attrs.priority, -b.attrs.width, -b.way_id)
}

fn pieces(roads: &[Road]) -> Vec<Piece> {
    roads
        .iter()
        .enumerate()
        .flat_map(|(i, r)| {
            r.axis
                .windows(2)
                .map(move |w| GeomWithData::new(Line::new([w[0].x, w[0].y], [w[1].x, w[1].y]), i))
        })
        .collect()
}

/// The path `p`'s axis pushed out of the roads it yields to, and its largest push; None if no
/// point moves. An end in `free` (a dead end) may move too; the others stay.
fn pushed_axis(
    roads: &[Road],
    p: usize,
    free: [bool; 2],
    tree: &RTree<Piece>,
    reach: f64,
) -> Option<(Vec<Point2>, f64)> {
    let path = &roads[p];
    // Pushed point by point, the axis needs points where it bends: one every STEP.
    let axis = &densified(&path.axis);
    let n = axis.len();
    let st = polyline::stations(axis);
    let length = st[n - 1];
    // Per point, its normal (to the left), and how far it must go to the left and to the right
    // to clear the roads it overlaps on either side.
    let normal: Vec<Point2> = (0..n)
        .map(|k| {
            (axis[(k + 1).min(n - 1)] - axis[k.saturating_sub(1)])
                .unit()
                .left()
        })
        .collect();
    let mut need_left = vec![0.0f64; n];
    let mut need_right = vec![0.0f64; n];
    for k in 0..n {
        let v = axis[k];
        let along = normal[k].left() * -1.0;
        let env = rstar::AABB::from_corners([v.x - reach, v.y - reach], [v.x + reach, v.y + reach]);
        for piece in tree.locate_in_envelope_intersecting(env) {
            let o = piece.data;
            let other = &roads[o];
            if o == p || other.attrs.level() != path.attrs.level() {
                continue;
            }
            let (a, b) = (
                Point2::new(piece.geom().from[0], piece.geom().from[1]),
                Point2::new(piece.geom().to[0], piece.geom().to[1]),
            );
            let (s, _) = polyline::project(&[a, b], v);
            let foot = polyline::point_at(&[a, b], s);
            let d = v.distance(foot);
            let need = (path.attrs.width + other.attrs.width) / 2.0 + GAP;
            // The road lies to the right when the point is left of it.
            let on_right = (v - foot).dot(normal[k]) >= 0.0;
            let angle = crate::geometry::signed_angle(along, b - a).abs();
            let alongside = angle.min(std::f64::consts::PI - angle) <= ALONGSIDE;
            let pushes = yields(path, other) && alongside;
            if pushes && d < need && need - d <= MAX_PUSH {
                if on_right {
                    need_left[k] = need_left[k].max(need - d);
                } else {
                    need_right[k] = need_right[k].max(need - d);
                }
            }
        }
    }
    // Tapered along the path (each point takes the largest need near it, less TAPER a metre of
    // the distance between: a field that changes by at most TAPER a metre), and nothing at the
    // ends that stay.
    let cap = |k: usize| {
        let from_start = if free[0] { f64::INFINITY } else { st[k] };
        let from_end = if free[1] {
            f64::INFINITY
        } else {
            length - st[k]
        };
        TAPER * from_start.min(from_end)
    };
    let (left, right) = (tapered(&need_left, &st), tapered(&need_right, &st));
    let shift: Vec<f64> = (0..n)
        .map(|k| (left[k] - right[k]).clamp(-cap(k), cap(k)))
        .collect();
    let most = shift.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if most <= 0.01 {
        return None;
    }
    let out: Vec<Point2> = (0..n).map(|k| axis[k] + normal[k] * shift[k]).collect();
    // Shifted along its normals, a path that bends tighter than the shift would fold: such a path
    // stays where it is.
    let turns = |line: &[Point2]| -> Vec<f64> {
        line.windows(3)
            .map(|w| crate::geometry::signed_angle(w[1] - w[0], w[2] - w[1]).abs())
            .collect()
    };
    let folds = turns(&out)
        .iter()
        .zip(turns(axis))
        .any(|(after, before)| *after > before + MAX_EXTRA_TURN);
    (!folds).then_some((out, most))
}

/// The most a shift may sharpen a bend of the path (radians).
const MAX_EXTRA_TURN: f64 = 0.35;

/// `need` spread along the stations `st`: at each point the largest of `need[j] - TAPER * |st[k] -
/// st[j]|` (two sweeps).
fn tapered(need: &[f64], st: &[f64]) -> Vec<f64> {
    let n = need.len();
    let mut out = need.to_vec();
    for k in 1..n {
        out[k] = out[k].max(out[k - 1] - TAPER * (st[k] - st[k - 1]));
    }
    for k in (0..n - 1).rev() {
        out[k] = out[k].max(out[k + 1] - TAPER * (st[k + 1] - st[k]));
    }
    out
}

/// `axis` drawn through evenly spaced points, `STEP` apart or a little less: pushed point by point,
/// a path needs points where it will bend, and points much closer than that would turn its
/// normals with every centimetre of a push.
fn densified(axis: &[Point2]) -> Vec<Point2> {
    let length = polyline::length(axis);
    let k = (length / STEP).ceil().max(1.0) as usize;
    let mut out = polyline::points_at(axis, (0..=k).map(|i| length * i as f64 / k as f64));
    // The ends exactly (junction nodes other roads share).
    (out[0], out[k]) = (axis[0], axis[axis.len() - 1]);
    out
}
