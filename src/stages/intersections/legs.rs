//! The legs of a junction seen from it, the rounded corner between two neighbouring legs, and
//! how far two legs' surfaces overlap.

use super::limits::{FAST_GORE_MAX, FAST_SPEED, GORE_MAX, MIN_CUT};
use crate::geometry::{bezier, intersect, offset, polygon, polyline};
use roadgen_ir::{End, Junction, Point2, Road, RoadId};

/// Boundaries are extended behind the leg's node by this many metres, so that corners of joined
/// junctions (legs from different nodes) are found too.
pub(super) const BACK: f64 = 20.0;
/// Corners whose legs are more than this far apart (radians, on the corner's side) are not rounded:
/// the kerb runs straight from one cut to the next.
pub(super) const REFLEX: f64 = std::f64::consts::PI * 0.97;
/// Largest kerb radius at a roundabout entry or exit (metres).
pub(super) const RING_CORNER_RADIUS: f64 = 4.0;
/// Arc samples per corner.
pub(super) const ARC_SPACING: f64 = 1.0;

/// One leg of a junction, seen from the junction: its road's axis oriented outward.
pub(super) struct Leg {
    pub(super) road: RoadId,
    pub(super) at_end: bool,
    /// Outward axis, extended `BACK` metres behind the node.
    pub(super) axis: Vec<Point2>,
    pub(super) half_width: f64,
    /// How far the leg may be cut where it parts from another of its kind (`GORE_MAX`, or
    /// `FAST_GORE_MAX` on fast roads).
    pub(super) gore_max: f64,
    /// Direction from the junction centre (radians), as the grouping ordered the legs.
    pub(super) angle: f64,
    pub(super) radius: f64,
    /// The outer boundaries left and right of the outward axis (computed once: corners and the
    /// outline both walk them).
    pub(super) left: Vec<Point2>,
    pub(super) right: Vec<Point2>,
}

fn boundary(axis: &[Point2], distance: f64) -> Vec<Point2> {
    offset::offset(axis, distance)
        .into_iter()
        .map(|o| o.p)
        .collect()
}

/// The corner between leg `i`'s left boundary and the next leg's right boundary.
#[derive(Clone, Debug)]
pub(super) struct Corner {
    /// Arc lengths along the two outward axes (from the node) of the tangent points.
    pub(super) s_i: f64,
    pub(super) s_j: f64,
    /// Tangent points and the arc between them (both ends included).
    pub(super) arc: Vec<Point2>,
    /// Where the two boundaries cross.
    pub(super) apex: Point2,
    pub(super) clamped: bool,
}

/// Corner radius for two roads: the one with the smaller design speed governs.
pub(super) fn radius(r: &Road) -> f64 {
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

pub(super) fn outward_axis(r: &Road, at_end: bool) -> Vec<Point2> {
    let mut axis = r.axis.clone();
    if at_end {
        axis.reverse();
    }
    let dir = (axis[1] - axis[0]).unit();
    axis.insert(0, axis[0] - dir * BACK);
    axis
}

pub(super) fn legs_of(
    j: &Junction,
    road_of_segment: &roadgen_ir::IdVec<roadgen_ir::Segment, Option<RoadId>>,
    roads: &[Road],
) -> Vec<Leg> {
    let n = j.legs.len() as f64;
    j.legs
        .iter()
        .enumerate()
        .map(|(k, l)| {
            let road = road_of_segment[l.segment].expect("legs are roads");
            let r = &roads[road];
            let at_end = l.end == End::End;
            let axis = outward_axis(r, at_end);
            let d = axis[2.min(axis.len() - 1)] - j.centre;
            let angle = if d.x == 0.0 && d.y == 0.0 {
                k as f64 / n
            } else {
                d.y.atan2(d.x)
            };
            let half_width = r.attrs.width / 2.0;
            Leg {
                road,
                at_end,
                left: boundary(&axis, half_width),
                right: boundary(&axis, -half_width),
                axis,
                half_width,
                gore_max: if r.attrs.speed_kmh >= FAST_SPEED {
                    FAST_GORE_MAX
                } else {
                    GORE_MAX
                },
                angle,
                radius: radius(r),
            }
        })
        .collect()
}

/// The CCW angle from leg a to leg b in (0, 2π].
pub(super) fn gap(a: f64, b: f64) -> f64 {
    let g = (b - a).rem_euclid(std::f64::consts::TAU);
    if g <= 1e-12 { std::f64::consts::TAU } else { g }
}

pub(super) fn corner(a: &Leg, b: &Leg, limit: f64) -> Option<Corner> {
    if gap(a.angle, b.angle) > REFLEX {
        return None;
    }
    let (la, rb) = (&a.left, &b.right);
    let (_, sa, sb) = intersect::first_crossing(la, rb)?;
    let ta = polyline::tangent_at(la, sa);
    let tb = polyline::tangent_at(rb, sb);
    let theta = ta.dot(tb).clamp(-1.0, 1.0).acos();
    if theta < 1e-6 {
        return None;
    }
    let radius = a.radius.min(b.radius);
    // The kerb's tangent points lie at most `radius` from where the boundaries cross (as at a
    // right angle): at an acute corner (a fork, a slip road leaving a carriageway) the arc of the
    // full radius would run tens of metres along both roads, and the Intersection would fill the
    // wedge between them; there the kerb is the gore's nose, of the radius that fits.
    let mut d = (radius / (theta / 2.0).tan()).min(radius);
    // Arc lengths along the boundaries from the node (the boundaries start BACK behind it).
    let (na, nb) = (sa - BACK, sb - BACK);
    let mut clamped = false;
    if na + d > limit || nb + d > limit {
        d = (limit - na).min(limit - nb).max(0.0);
        clamped = true;
    }
    let (pa, pb) = (
        polyline::point_at(la, sa + d),
        polyline::point_at(rb, sb + d),
    );
    // A cubic Bezier close to the circular arc of the (possibly reduced) radius.
    let r_eff = d * (theta / 2.0).tan();
    let turn = std::f64::consts::PI - theta;
    let h = 4.0 / 3.0 * (turn / 4.0).tan() * r_eff;
    let (ta2, tb2) = (
        polyline::tangent_at(la, sa + d),
        polyline::tangent_at(rb, sb + d),
    );
    let control = [pa, pa - ta2 * h, pb - tb2 * h, pb];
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
        apex: polyline::point_at(la, sa),
        clamped,
    })
}

/// Cross-sections stop this short of the road edges (metres).
pub(super) const OVERLAP_INSET: f64 = 0.05;
/// Cross-sections are tried this far apart when looking for where two legs stop overlapping.
pub(super) const OVERLAP_STEP: f64 = 1.0;

/// What the overlap test needs of a leg: its cross-sections every `OVERLAP_STEP` metres from the
/// node out to its `gore_max`, and its surface that far (with its box).
pub(super) struct Reach {
    pub(super) sections: Vec<(f64, Point2, Point2)>,
    pub(super) surface: Vec<Point2>,
    pub(super) bbox: roadgen_ir::BBox,
}

pub(super) fn reach(leg: &Leg) -> Reach {
    let len = polyline::length(&leg.axis) - BACK;
    let axis = polyline::slice(
        &leg.axis,
        BACK,
        BACK + len.min(leg.gore_max + 2.0 * leg.half_width),
    );
    let surface = if axis.len() >= 2 {
        offset::band(&axis, leg.half_width)
    } else {
        Vec::new()
    };
    let bbox = surface.iter().copied().collect();
    let st = polyline::stations(&axis);
    let mut sections = Vec::new();
    let mut s = MIN_CUT;
    let mut piece = 0;
    while s <= len.min(leg.gore_max) && axis.len() >= 2 {
        while piece + 2 < axis.len() && st[piece + 1] < s {
            piece += 1;
        }
        let d = st[piece + 1] - st[piece];
        let t = if d > 0.0 {
            ((s - st[piece]) / d).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let p = axis[piece].lerp(axis[piece + 1], t);
        // Slightly inset, so that roads which only touch side by side do not count as overlapping.
        let n = (axis[piece + 1] - axis[piece]).unit().left()
            * (leg.half_width - OVERLAP_INSET).max(0.0);
        sections.push((s, p + n, p - n));
        s += OVERLAP_STEP;
    }
    Reach {
        sections,
        surface,
        bbox,
    }
}

/// How far along leg `a` (from its node) its surface still overlaps leg `b`'s, up to `up_to`:
/// the end of the run of cross-sections of `a` touching `b`'s surface that begins within
/// `start_within` metres of the node, plus one step. Only that run is the gore: where the two
/// legs meet again farther on (the two ends of a loop, a road that bends back beside another),
/// they are apart at the junction and the Intersection must not reach out to there.
pub(super) fn overlap_extent(a: &Reach, b: &Reach, start_within: f64, up_to: f64) -> f64 {
    if b.surface.len() < 3 {
        return 0.0;
    }
    let in_box = |p: &Point2| {
        p.x >= b.bbox.min_x && p.x <= b.bbox.max_x && p.y >= b.bbox.min_y && p.y <= b.bbox.max_y
    };
    let touches = |(_, l, r): &&(f64, Point2, Point2)| {
        (in_box(l) || in_box(r) || in_box(&l.lerp(*r, 0.5)))
            && polygon::segment_touches_ring(*l, *r, &b.surface)
    };
    let mut run = a
        .sections
        .iter()
        .take_while(|s| s.0 <= up_to)
        .skip_while(|s| !touches(s) && s.0 <= start_within);
    let last = match run.next() {
        Some(first) if first.0 <= start_within && touches(&first) => run
            .take_while(touches)
            .last()
            .map_or(first.0, |(s, _, _)| *s),
        _ => 0.0,
    };
    if last > 0.0 { last + OVERLAP_STEP } else { 0.0 }
}
