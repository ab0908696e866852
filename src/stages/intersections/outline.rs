//! The outline of an Intersection: along its cut lines, boundaries and kerb arcs, with fallbacks
//! when that outline is not a simple polygon.

use super::legs::{BACK, Corner, Leg};
use super::limits::MIN_CUT;
use crate::geometry::written::stays_valid_cleaned;
use crate::geometry::{offset, polygon, polyline};
use crate::stages::ends::cut_points;
use roadgen_ir::{Point2, Road};

/// The outline of the union of an Intersection's pieces, with the cut points put back exactly
/// (the union works on a snapped grid), if it is one simple polygon.
pub(super) fn union_outline(
    legs: &[Leg],
    corners: &[Option<Corner>],
    cuts: &[(f64, Point2, Point2)],
    internal: &[Vec<Point2>],
) -> Option<Vec<Point2>> {
    use crate::geometry::overlay::{outer_ring, to_geo as ring};
    let mut pieces = Vec::new();
    let mut middle = Vec::new();
    for (leg, (c, r, l)) in legs.iter().zip(cuts) {
        let stub = polyline::slice(&leg.axis, BACK, BACK + c.max(MIN_CUT / 2.0));
        let mut surf = offset::band(&stub, leg.half_width);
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
    let exact: Vec<Point2> = cuts.iter().flat_map(|(_, r, l)| [*r, *l]).collect();
    closed_simple(outer_ring(only, &exact))
}

/// The ring closed, deduplicated, counter-clockwise, if it is a simple polygon.
pub(super) fn closed_simple(mut ring: Vec<Point2>) -> Option<Vec<Point2>> {
    polyline::dedup(&mut ring);
    while ring.len() > 1 && ring[0].distance(*ring.last().expect("ring")) < 1e-6 {
        ring.pop();
    }
    polygon::make_ccw(&mut ring);
    polygon::is_simple(&ring).then_some(ring)
}

pub(super) fn polygon_of(
    legs: &[Leg],
    corners: &[Option<Corner>],
    roads: &[Road],
    internal: &[Vec<Point2>],
) -> (Vec<Point2>, u32, bool) {
    let k = legs.len();
    let cuts: Vec<(f64, Point2, Point2)> = legs
        .iter()
        .map(|l| cut_points(&roads[l.road], l.at_end))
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
            let la = &legs[i].left;
            let (sa_cut, _) = polyline::project(la, li);
            let (sa_t, _) = polyline::project(la, c.arc[0]);
            if sa_cut - sa_t > 1e-6 {
                let mut back = polyline::slice(la, sa_t, sa_cut);
                back.reverse();
                ring.extend(back.into_iter().skip(1));
            }
            ring.extend(c.arc.iter().copied());
            let rb = &legs[j].right;
            let (_, _, rj) = cuts[j];
            let (sb_t, _) = polyline::project(rb, *c.arc.last().expect("arc"));
            let (sb_cut, _) = polyline::project(rb, rj);
            if sb_cut - sb_t > 1e-6 {
                let out = polyline::slice(rb, sb_t, sb_cut);
                ring.extend(
                    out.into_iter()
                        .skip(1)
                        .take_while(|p| p.distance(rj) > 1e-6),
                );
            }
        }
    }
    // The cut points, in ring order: what every outline keeps exactly.
    let straight: Vec<Point2> = cuts.iter().flat_map(|c| [c.1, c.2]).collect();
    // The rounded outline, if it stays valid once cleaned and rounded (tiny gore corners can
    // fold it back onto itself).
    if let Some(ring) = closed_simple(ring).filter(|r| stays_valid_cleaned(r, &straight)) {
        return (ring, clamped, false);
    }
    // Without the kerb arcs: straight from cut to cut, which keeps the seams with the Links.
    if let Some(ring) =
        closed_simple(straight.clone()).filter(|r| stays_valid_cleaned(r, &straight))
    {
        return (ring, clamped + k as u32, false);
    }
    // The cut points in angular order around their mean: a star-shaped ring that still keeps every
    // seam (legs of joined junctions can be out of order as seen from their own cut points).
    let mean = straight.iter().fold(Point2::new(0.0, 0.0), |a, p| {
        Point2::new(a.x + p.x, a.y + p.y)
    });
    let mean = Point2::new(
        mean.x / straight.len() as f64,
        mean.y / straight.len() as f64,
    );
    let mut star = straight.clone();
    star.sort_by(|a, b| {
        (a.y - mean.y)
            .atan2(a.x - mean.x)
            .total_cmp(&(b.y - mean.y).atan2(b.x - mean.x))
    });
    if let Some(ring) = closed_simple(star).filter(|r| stays_valid_cleaned(r, &straight)) {
        return (ring, clamped + k as u32, false);
    }
    // The union of the pieces the Intersection is made of: each leg's surface up to its cut, the
    // kerb corners, the middle between the legs, and roads inside a joined junction.
    if let Some(ring) =
        union_outline(legs, corners, &cuts, internal).filter(|r| stays_valid_cleaned(r, &straight))
    {
        return (ring, clamped + k as u32, false);
    }
    // The paper's convex polygon of the cut points, when nothing else gives a simple outline.
    let points = straight;
    let mut hull = polygon::convex_hull(&points);
    polygon::make_ccw(&mut hull);
    (hull, clamped, true)
}
