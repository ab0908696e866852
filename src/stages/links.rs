//! Stage `links`: the paper's step 5. The Seg_Axis of each road is its axis between the two cuts;
//! its two Links are the halves between the Seg_Axis and each outer boundary, closed by the cut
//! lines. Boundaries are compressed with Douglas–Peucker; the cut points are kept exactly, so the
//! Links meet their Intersections without a gap. Each Intersection lists its Links clockwise with
//! the paper's signs.

use super::ends::{seg_end_point, straight_end};
use super::{Built, Context};
use crate::BuildError;
use crate::geometry::{offset, polygon, polyline, simplify};
use roadgen_ir::{DrivingSide, Link, Point2, Road, Side, Sign};

pub fn run(cx: &mut Context, b: &mut Built) -> Result<(), BuildError> {
    let tolerance = cx.options.simplify_tolerance;
    let Built {
        graph,
        network: net,
        ..
    } = b;
    let mut links = Vec::with_capacity(2 * net.roads.len());
    for r in &net.roads {
        for side in [Side::Left, Side::Right] {
            let id = if side == Side::Left {
                r.left_link
            } else {
                r.right_link
            };
            debug_assert_eq!(id.index(), links.len());
            let boundary = simplify::douglas_peucker(&boundary(r, side), tolerance);
            let mut ring: Vec<Point2> = match side {
                // Seg_Axis forward, boundary backward: counter-clockwise.
                Side::Left => r
                    .seg_axis
                    .iter()
                    .copied()
                    .chain(boundary.iter().rev().copied())
                    .collect(),
                Side::Right => boundary
                    .iter()
                    .copied()
                    .chain(r.seg_axis.iter().rev().copied())
                    .collect(),
            };
            polyline::dedup(&mut ring);
            polygon::make_ccw(&mut ring);
            if let Some(tip) = crossed_cut_lines(r, &boundary) {
                // A short Link on the inside of a bend sharper than its width: its two cut lines
                // cross before they reach the boundary, so the Link ends at their crossing (the
                // Intersections on both sides cover the rest).
                ring = r.seg_axis.clone();
                ring.push(tip);
                polygon::make_ccw(&mut ring);
            }
            links.push(Link {
                id,
                road: r.id,
                side,
                boundary,
                polygon: ring,
                lanes: Vec::new(),
                raised: Vec::new(),
            });
        }
    }
    // Clockwise around each Intersection: its legs are stored counter-clockwise.
    let mut per: roadgen_ir::IdVec<roadgen_ir::Intersection, _> =
        roadgen_ir::IdVec::filled(Vec::new(), net.intersections.len());
    let road_of_segment: std::collections::HashMap<_, _> =
        net.roads.iter().map(|r| (r.segment, r)).collect();
    for inter in &net.intersections {
        let j = graph.junction(inter.junction);
        for leg in j.legs.iter().rev() {
            let Some(r) = road_of_segment.get(&leg.segment) else {
                continue;
            };
            let at_end = leg.end == roadgen_ir::End::End;
            // Clockwise at a leg: the right Link then the left one where the road ends, the left
            // then the right where it starts. The first carries traffic in under right-hand
            // traffic (into the end the right Link's, into the start the left Link's), out under
            // left-hand.
            let (first, second) = if at_end {
                (r.right_link, r.left_link)
            } else {
                (r.left_link, r.right_link)
            };
            let (a, b) = match net.driving_side {
                DrivingSide::Right => (Sign::Plus, Sign::Minus),
                DrivingSide::Left => (Sign::Minus, Sign::Plus),
            };
            per[inter.id].push((first, a));
            per[inter.id].push((second, b));
        }
    }
    for (inter, list) in net.intersections.iter_mut().zip(per) {
        inter.links = list;
    }
    net.links = links;
    Ok(())
}

/// Where the Link's two cut lines (Seg_Axis end to boundary end, at each end) cross, if they do.
fn crossed_cut_lines(r: &Road, boundary: &[Point2]) -> Option<Point2> {
    let (a0, a1) = (r.seg_axis[0], *r.seg_axis.last().expect("axis"));
    let (b0, b1) = (boundary[0], *boundary.last().expect("boundary"));
    let (t, _) = crate::geometry::intersect::segments(a0, b0, a1, b1)?;
    Some(a0.lerp(b0, t))
}

/// The outer boundary on `side` between the cuts, in the axis direction, with exact cut points;
/// along the Seg_Axis's straight end pieces it is straight too (from the cut point to the offset
/// of the axis where the piece ends).
fn boundary(r: &Road, side: Side) -> Vec<Point2> {
    let d = if side == Side::Left {
        r.attrs.width / 2.0
    } else {
        -r.attrs.width / 2.0
    };
    offset_line(r, d)
}

/// The line `d` left of the axis (negative: right) between the cuts, as the Link's boundary is
/// drawn (exact cut points, straight along the straight end pieces, untangled at hairpins): the
/// boundary itself, or a kerb inside it.
pub fn offset_line(r: &Road, d: f64) -> Vec<Point2> {
    let end = straight_end(r.cut_end - r.cut_start);
    let (s0, s1) = (r.cut_start + end, r.cut_end - end);
    let mut out = vec![seg_end_point(r, false, d)];
    out.extend(
        offset::offset(&r.axis, d)
            .into_iter()
            .filter(|o| o.s > s0 + 1e-6 && o.s < s1 - 1e-6)
            .map(|o| o.p),
    );
    out.push(seg_end_point(r, true, d));
    polyline::dedup(&mut out);
    // On the inside of a hairpin whose arms are closer than the road is wide, the far arm's
    // boundary crosses the near arm's cut line: the Link's outline, Seg_Axis end to cut line to
    // boundary, is cut where it loops, and its boundary starts where it crosses the cut line.
    let (Some(&first), Some(&last)) = (r.seg_axis.first(), r.seg_axis.last()) else {
        return out;
    };
    let path: Vec<Point2> = std::iter::once(first)
        .chain(out)
        .chain(std::iter::once(last))
        .collect();
    let untangled = offset::without_loops(path);
    untangled[1..untangled.len() - 1].to_vec()
}
