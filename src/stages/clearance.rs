//! Stage `clearance`: where two surfaces on one level overlap although they do not meet there, one
//! is cut back to the other's edge. Causes in real data: an Intersection whose corner arcs reach
//! over a road drawn a few metres past the junction, one-way pairs drawn two metres apart (closer
//! than the narrowest lanes the `widths` stage narrows to), slip roads that stay on the main
//! carriageway beyond the longest gore.
//!
//! Who gives way: an Intersection to a Link passing by; between two Links, the lower class (then
//! the narrower road, then the later way). If that cut would break the shape, the other one is cut
//! instead. A cut is only made if what is left is one simple polygon (of an Intersection cut in
//! pieces, the one piece holding cut points) that keeps the Seg_Axis and every cut point exactly,
//! so the seams between Links and Intersections hold; what cannot be cut is left for the quality
//! measure to count. Every cut of a Link is a repair in the warning summary, with its area.

use super::ends::cut_points;
use super::{Built, Context};
use crate::BuildError;
use crate::geometry::coincident::PointIndex;
use crate::geometry::overlay::OVERLAP_TOLERANCE;
use crate::geometry::overlay::{SNAP_DISTANCE, envelope, outer_ring, to_geo};
use crate::geometry::{polygon, polyline};
use geo::{Area, BooleanOps};
use roadgen_ir::{Network, Point2, Road, RoadGraph, SegmentId, Side};
use rstar::primitives::{GeomWithData, Rectangle};

/// The warning for a Link cut back.
pub const CUT_BACK: &str = "road surface cut back where another overlaps it (mapped too close)";
/// Passes over the overlapping pairs.
const SWEEPS: usize = 2;

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Surface {
    Intersection(usize),
    Link(usize),
}

/// The pairs of surfaces that overlapped before the cuts: the only ones that can overlap after.
pub struct Overlaps(Vec<(Surface, Surface)>);

pub fn run(cx: &mut Context, b: &mut Built) -> Result<Overlaps, BuildError> {
    let Built {
        graph,
        network: net,
        ..
    } = b;
    // Cuts only shrink polygons, so they make no new pairs: those found now are all there are.
    let pairs = overlapping_pairs(net);
    let mut clipped_intersections = std::collections::BTreeSet::new();
    // A cut changes what a later pair sees, and cuts only shrink surfaces (no new pairs): a
    // second sweep takes what the first left.
    for _ in 0..SWEEPS {
        for &(me, other) in &pairs {
            let area = overlap(net, me, other);
            if area <= OVERLAP_TOLERANCE {
                continue;
            }
            let (first, second) = if gives_way(net, me, other) {
                (me, other)
            } else {
                (other, me)
            };
            // Where each holds a point the other covers (both cut points inside the other's
            // surface), cutting one leaves a sliver around its point; cutting the other as well
            // removes most of it.
            for (a, by) in [(first, second), (second, first)] {
                // A Link keeps its cut line on its own Intersection.
                if own(net, a, by) {
                    continue;
                }
                let Some((taken, left)) = cut_back(net, a, by) else {
                    continue;
                };
                match a {
                    Surface::Intersection(i) => {
                        clipped_intersections.insert(i);
                    }
                    Surface::Link(l) => {
                        let what = describe(net, graph, l, by, taken);
                        cx.diagnostics.warn(CUT_BACK, || what);
                    }
                }
                if left <= OVERLAP_TOLERANCE {
                    break;
                }
            }
        }
    }
    cx.stats.clipped_intersections = clipped_intersections.len() as u64;
    Ok(Overlaps(pairs))
}

/// The pairs of surfaces that overlap although they should be apart, each once (Intersections
/// against later Intersections, Links against every Intersection and later Links), in input
/// order: the R-tree's order is not the input's, and the cuts' order must be (same input, same
/// bytes).
fn overlapping_pairs(net: &Network) -> Vec<(Surface, Surface)> {
    let tree = rstar::RTree::bulk_load(
        net.intersections
            .iter()
            .enumerate()
            .map(|(i, x)| (Surface::Intersection(i), &x.polygon))
            .chain(
                net.links
                    .iter()
                    .enumerate()
                    .map(|(i, l)| (Surface::Link(i), &l.polygon)),
            )
            .map(|(s, ring)| GeomWithData::new(Rectangle::from_aabb(envelope(ring)), s))
            .collect(),
    );
    let surfaces = (0..net.intersections.len())
        .map(Surface::Intersection)
        .chain((0..net.links.len()).map(Surface::Link));
    let mut pairs = Vec::new();
    for me in surfaces {
        let mut others: Vec<Surface> = tree
            .locate_in_envelope_intersecting(envelope(ring(net, me)))
            .map(|h| h.data)
            .filter(|&o| {
                let once = match (me, o) {
                    (Surface::Intersection(_), Surface::Link(_)) => false,
                    (Surface::Link(_), Surface::Intersection(_)) => true,
                    _ => o > me,
                };
                once && apart(net, me, o) && overlap(net, me, o) > OVERLAP_TOLERANCE
            })
            .collect();
        others.sort();
        pairs.extend(others.into_iter().map(|o| (me, o)));
    }
    pairs
}

impl Overlaps {
    /// Where surfaces still overlap after the cuts: the overlaps' total area (m²), and the sides
    /// of roads whose walkway and cycle lane should make room there, by the road's segment
    /// (sorted, each once): each Link's own side, and of an Intersection the leg side whose outer
    /// corner lies nearest the overlap (its kerb corner is what reached over).
    pub fn crowding(&self, net: &Network) -> (f64, Vec<(SegmentId, Side)>) {
        let (mut area, mut sides) = (0.0, std::collections::BTreeSet::new());
        for &(a, b) in &self.0 {
            let common = surface_against(net, a, b).intersection(&surface_against(net, b, a));
            let left = common.unsigned_area();
            if left <= OVERLAP_TOLERANCE {
                continue;
            }
            area += left;
            let Some(at) = geo::Centroid::centroid(&common) else {
                continue;
            };
            let at = Point2::new(at.x(), at.y());
            for s in [a, b] {
                let side = match s {
                    Surface::Link(l) => Some((road_of(net, l).segment, net.links[l].side)),
                    Surface::Intersection(i) => nearest_corner(net, i, at),
                };
                sides.extend(side);
            }
        }
        (area, sides.into_iter().collect())
    }
}

/// The leg of Intersection `i` and its side whose cut point (the outer corner of its cut line)
/// lies nearest `at`.
fn nearest_corner(net: &Network, i: usize, at: Point2) -> Option<(SegmentId, Side)> {
    let x = &net.intersections[i];
    x.links
        .iter()
        .flat_map(|(m, _)| {
            let r = road_of(net, m.index());
            let at_end = r.end == Some(x.id) && r.start != Some(x.id);
            let hw = r.attrs.width / 2.0;
            [(hw, Side::Left), (-hw, Side::Right)].map(|(d, side)| {
                let corner = super::ends::seg_end_point(r, at_end, d);
                (corner.distance(at), (r.segment, side))
            })
        })
        .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)))
        .map(|(_, side)| side)
}

fn overlap(net: &Network, a: Surface, b: Surface) -> f64 {
    surface_against(net, a, b)
        .intersection(&surface_against(net, b, a))
        .unsigned_area()
}

/// How far beyond its cut line a Link is taken as overlapping its own Intersection (metres):
/// along the line itself the two only touch, and a boolean cut there would leave slivers
/// thinner than a writer's rounding.
const OWN_CUT_MARGIN: f64 = 0.05;

/// Surface `s` as `other` sees it: a Link against its own Intersection without the strip along
/// their common cut line (within `OWN_CUT_MARGIN` of the line from the Seg_Axis's end to the
/// boundary's), else the whole surface. (A half-plane through the cut line would also drop the
/// part of a Link curving back behind it, where a shallow leg runs along its Intersection.)
fn surface_against(net: &Network, s: Surface, other: Surface) -> geo::Polygon<f64> {
    let whole = to_geo(ring(net, s));
    let (Surface::Link(l), Surface::Intersection(i)) = (s, other) else {
        return whole;
    };
    let Some(at_end) = own_end(net, l, i) else {
        return whole;
    };
    let (axis, boundary) = (&road_of(net, l).seg_axis, &net.links[l].boundary);
    let end = |line: &[Point2]| if at_end { line.last() } else { line.first() }.copied();
    let (Some(a), Some(b)) = (end(axis), end(boundary)) else {
        return whole;
    };
    let along = (b - a).unit();
    let across = along.left() * OWN_CUT_MARGIN;
    let (a, b) = (a - along * OWN_CUT_MARGIN, b + along * OWN_CUT_MARGIN);
    let strip = to_geo(&[a - across, b - across, b + across, a + across]);
    let kept = whole.difference(&strip);
    kept.0
        .into_iter()
        .max_by(|a, b| a.unsigned_area().total_cmp(&b.unsigned_area()))
        .unwrap_or(whole)
}

fn ring(net: &Network, s: Surface) -> &[Point2] {
    match s {
        Surface::Intersection(i) => &net.intersections[i].polygon,
        Surface::Link(l) => &net.links[l].polygon,
    }
}

fn road_of(net: &Network, link: usize) -> &Road {
    &net.roads[net.links[link].road]
}

/// Whether two surfaces should not share any area: Links of different roads on one level, an
/// Intersection and a Link on one of its levels whose road does not end there, two Intersections
/// with a level in common.
fn apart(net: &Network, a: Surface, b: Surface) -> bool {
    let levels = |i: usize| {
        net.intersections[i]
            .links
            .iter()
            .map(|(l, _)| road_of(net, l.index()).attrs.level())
            .collect::<std::collections::BTreeSet<_>>()
    };
    match (a, b) {
        (Surface::Link(a), Surface::Link(b)) => {
            let (a, b) = (road_of(net, a), road_of(net, b));
            a.id != b.id && a.attrs.level() == b.attrs.level()
        }
        (Surface::Link(l), Surface::Intersection(i))
        | (Surface::Intersection(i), Surface::Link(l)) => {
            let (road, id) = (road_of(net, l), net.intersections[i].id);
            // A road's Link and its own Intersection only share their cut line; a road with both
            // ends on one Intersection (a loop) is left as it is.
            !(road.start == Some(id) && road.end == Some(id))
                && levels(i).contains(&road.attrs.level())
        }
        (Surface::Intersection(a), Surface::Intersection(b)) => !levels(a).is_disjoint(&levels(b)),
    }
}

/// Whether `a` is a Link and `b` the Intersection its road ends on.
fn own(net: &Network, a: Surface, b: Surface) -> bool {
    matches!((a, b), (Surface::Link(l), Surface::Intersection(i)) if own_end(net, l, i).is_some())
}

/// Which end of Link `l`'s road is on Intersection `i` (true: its end), if one is; the start
/// first, as for a loop.
fn own_end(net: &Network, l: usize, i: usize) -> Option<bool> {
    let (road, id) = (road_of(net, l), Some(net.intersections[i].id));
    if road.start == id {
        Some(false)
    } else if road.end == id {
        Some(true)
    } else {
        None
    }
}

/// Whether `a` is the one cut back first where it overlaps `b`.
fn gives_way(net: &Network, a: Surface, b: Surface) -> bool {
    match (a, b) {
        (Surface::Link(a), Surface::Link(b)) => {
            let key = |r: &Road| {
                (
                    r.attrs.priority,
                    r.attrs.width.to_bits(),
                    std::cmp::Reverse(r.id),
                )
            };
            key(road_of(net, a)) < key(road_of(net, b))
        }
        // An Intersection gives way to a Link passing by: its corner arcs reached too far.
        (Surface::Link(_), Surface::Intersection(_)) => false,
        (Surface::Intersection(_), Surface::Link(_)) => true,
        // Of two Intersections, the larger: the overlap is the smaller part of it.
        (Surface::Intersection(a), Surface::Intersection(b)) => {
            polygon::area(&net.intersections[a].polygon)
                > polygon::area(&net.intersections[b].polygon)
        }
    }
}

/// Cuts `a` back to the edge of `by` if the result is one simple polygon keeping every point that
/// must stay (Seg_Axis and cut points of a Link; all cut points of an Intersection) and overlapping
/// `by` less than before. Returns the area taken away and the overlap left.
fn cut_back(net: &mut Network, a: Surface, by: Surface) -> Option<(f64, f64)> {
    let theirs = surface_against(net, by, a);
    let rest = to_geo(ring(net, a)).difference(&theirs);
    // Slivers the overlay leaves along a shared edge are not pieces.
    let pieces: Vec<&geo::Polygon<f64>> = rest
        .0
        .iter()
        .filter(|p| p.unsigned_area() > OVERLAP_TOLERANCE)
        .collect();
    let keep: Vec<Point2> = match a {
        Surface::Link(l) => {
            // The cut points where the road meets an Intersection (a dead end has no seam).
            let (link, road) = (&net.links[l], road_of(net, l));
            let mut keep = road.seg_axis.clone();
            if road.start.is_some() {
                keep.push(link.boundary[0]);
            }
            if road.end.is_some() {
                keep.push(*link.boundary.last().expect("boundary"));
            }
            keep
        }
        Surface::Intersection(i) => net.intersections[i]
            .links
            .iter()
            .flat_map(|(m, _)| {
                let r = road_of(net, m.index());
                let (_, right, left) = cut_points(r, r.end == Some(net.intersections[i].id));
                [right, left]
            })
            .collect(),
    };
    let only = match pieces.as_slice() {
        [only] => *only,
        // An Intersection cut in pieces keeps the one holding its cut points if none of the others
        // holds one: they are ground between a Link entering at a shallow angle and a chord of
        // the outline, not pavement of any road.
        many if matches!(a, Surface::Intersection(_)) => {
            let mut holding = many
                .iter()
                .copied()
                .filter(|p| keep.iter().any(|q| touches(p, *q)));
            match (holding.next(), holding.next()) {
                (Some(one), None) => one,
                _ => return None,
            }
        }
        _ => return None,
    };
    let exact: Vec<Point2> = ring(net, a).iter().chain(&keep).copied().collect();
    let mut cut = outer_ring(only, &exact);
    polyline::dedup(&mut cut);
    // Snapping onto exact points can fold a thin neck into a spike or a pinch; keep the lobe
    // that holds the points that must stay.
    let mut cut = untangle(cut, &keep)?;
    polygon::make_ccw(&mut cut);
    // A point that must stay but lies just inside `by` (a cut point a few centimetres over the
    // other's edge) is put back: the overlap it leaves must still be below the tolerance.
    let missing: Vec<Point2> = {
        let (in_cut, in_keep) = (PointIndex::new(&cut), PointIndex::new(&keep));
        let mut missing = vec![false; keep.len()];
        for (i, q) in keep.iter().enumerate() {
            // Against the cut as it will be, with the points put back before this one.
            missing[i] = in_cut.first_within(*q, 1e-9).is_none()
                && !in_keep.within(*q, 1e-9).any(|j| j < i && missing[j]);
        }
        keep.iter()
            .zip(&missing)
            .filter_map(|(q, &m)| m.then_some(*q))
            .collect()
    };
    let restored = !missing.is_empty();
    crate::geometry::ring_insert::insert_on_nearest_edges(&mut cut, &missing);
    let left = if restored {
        to_geo(&cut).intersection(&theirs).unsigned_area()
    } else {
        0.0
    };
    let before = to_geo(ring(net, a)).intersection(&theirs).unsigned_area();
    if !polygon::is_simple(&cut) || left >= before - OVERLAP_TOLERANCE {
        return None;
    }
    // An Intersection cut must not turn what a writer rounds invalid (a Link's cut is rebuilt on
    // its normals below, which leaves no necks).
    let shared: Vec<Point2> = keep.iter().chain(ring(net, by)).copied().collect();
    let written_ok = |r: &[Point2]| crate::geometry::written::stays_valid_cleaned(r, &shared);
    // (Cut by its own Link, the ring must be valid after: that cut is only a nicety; by another
    // surface, no worse than before.)
    if matches!(a, Surface::Intersection(_))
        && !written_ok(&cut)
        && (own(net, by, a) || matches!(by, Surface::Intersection(_)) || written_ok(ring(net, a)))
    {
        return None;
    }
    match a {
        Surface::Link(l) => {
            let (road, side) = (road_of(net, l), net.links[l].side);
            let mut boundary = boundary_of(&cut, road, side);
            // A notch a boolean cut leaves can run back along the road or under its axis,
            // which a lane (an offset of the axis by a width that varies along it) cannot follow:
            // the Link keeps, at each station, the part of the normal up to where it first
            // leaves the cut, if that overlaps no more.
            if let Some((b, ring)) = along_normals(&cut, &boundary, road, side)
                && to_geo(&ring).intersection(&theirs).unsigned_area() <= left + OVERLAP_TOLERANCE
            {
                boundary = b;
                cut = ring;
            }
            // A point put back can double back along the Seg_Axis beyond the cut (a spike,
            // simple in f64, that the writers' rounding folds: way 547248607 in Andorra): no
            // worse than before then.
            if restored && !written_ok(&cut) && written_ok(ring(net, a)) {
                return None;
            }
            net.links[l].boundary = boundary;
            net.links[l].polygon = cut;
        }
        Surface::Intersection(i) => net.intersections[i].polygon = cut,
    }
    Some((before - left, left))
}

/// Whether `q` is in `piece` or on its edge (within the distance `outer_ring` snaps over).
fn touches(piece: &geo::Polygon<f64>, q: Point2) -> bool {
    use geo::{Distance, Euclidean};
    Euclidean.distance(&geo::Point::new(q.x, q.y), piece) <= SNAP_DISTANCE
}

/// The ring without spikes (out to a point and straight back) and, where it passes through one
/// point twice, only the lobe holding every point of `keep` (None if they are split between lobes).
fn untangle(mut ring: Vec<Point2>, keep: &[Point2]) -> Option<Vec<Point2>> {
    let same = |a: Point2, b: Point2| a.distance(b) < 1e-9;
    loop {
        let n = ring.len();
        if n < 3 {
            return None;
        }
        if let Some(i) = (0..n).find(|&i| same(ring[(i + n - 1) % n], ring[(i + 1) % n])) {
            // Drop the spike's tip and one copy of its base.
            let (tip, base) = (i, (i + 1) % n);
            ring.remove(tip.max(base));
            ring.remove(tip.min(base));
            polyline::dedup(&mut ring);
            continue;
        }
        // The first point the ring passes through again, and where it first does.
        let pinch = {
            let index = PointIndex::new(&ring);
            (0..n).find_map(|i| {
                index
                    .within(ring[i], 1e-9)
                    .filter(|&j| j > i)
                    .min()
                    .map(|j| (i, j))
            })
        };
        let Some((i, j)) = pinch else {
            return Some(ring);
        };
        let inner = ring[i..j].to_vec();
        let outer: Vec<Point2> = ring[j..].iter().chain(&ring[..i]).copied().collect();
        let holds_all = |lobe: &[Point2]| {
            let index = PointIndex::new(lobe);
            keep.iter().all(|q| index.first_within(*q, 1e-9).is_some())
        };
        ring = if holds_all(&inner) {
            inner
        } else if holds_all(&outer) {
            outer
        } else {
            return None;
        };
    }
}

fn describe(net: &Network, graph: &RoadGraph, link: usize, by: Surface, area: f64) -> String {
    let way = road_of(net, link).way_id;
    match by {
        Surface::Link(o) => format!(
            "way {way}: {area:.2} m² under way {}",
            road_of(net, o).way_id
        ),
        Surface::Intersection(i) => {
            let node = graph.junction_node_id(net.intersections[i].junction);
            format!("way {way}: {area:.2} m² under the junction at node {node}")
        }
    }
}

/// Spacing (metres) of the normals a cut Link's boundary is rebuilt on.
const NORMAL_STEP: f64 = 0.25;

/// A cut Link's boundary rebuilt on the Seg_Axis's normals: at each station the point where the
/// normal first leaves the cut polygon, each the lower of it and its neighbours' (so the straight
/// pieces between them stay inside a step of the notch), the two cut points kept. With the ring it
/// makes; None if that is not a simple polygon.
fn along_normals(
    cut: &[Point2],
    boundary: &[Point2],
    road: &Road,
    side: Side,
) -> Option<(Vec<Point2>, Vec<Point2>)> {
    use crate::geometry::intersect;
    let axis = &road.seg_axis;
    let sign = if side == Side::Left { 1.0 } else { -1.0 };
    let reach = road.attrs.width / 2.0 + 1.0;
    // The ring's edges other than the Seg_Axis's own.
    let axis_index = crate::geometry::nearest::PolylineIndex::new(axis);
    let on_axis = |p: Point2| axis_index.project(p).1 < 1e-9;
    let edges: Vec<(Point2, Point2)> = (0..cut.len())
        .map(|k| (cut[k], cut[(k + 1) % cut.len()]))
        .filter(|&(a, b)| !(on_axis(a) && on_axis(b)))
        .collect();
    let mut stations = Vec::new();
    for w in axis.windows(2) {
        let n = (w[0].distance(w[1]) / NORMAL_STEP).ceil().max(1.0) as usize;
        let normal = (w[1] - w[0]).unit().left() * sign;
        for k in 0..n {
            stations.push((w[0].lerp(w[1], (k as f64 + 0.5) / n as f64), normal));
        }
    }
    let index = crate::geometry::segment_index::SegmentIndex::new(edges.iter().copied());
    let t: Vec<f64> = stations
        .iter()
        .map(|&(p, n)| {
            let far = p + n * reach;
            index
                .near(p, far)
                .filter_map(|k| intersect::segments(p, far, edges[k].0, edges[k].1))
                .map(|(t, _)| t * reach)
                .filter(|&t| t > 1e-6)
                .fold(reach, f64::min)
        })
        .collect();
    let eroded = (0..t.len()).map(|k| {
        t[k.saturating_sub(1)]
            .min(t[k])
            .min(t[(k + 1).min(t.len() - 1)])
    });
    let mut out = vec![boundary[0]];
    out.extend(stations.iter().zip(eroded).map(|(&(p, n), t)| p + n * t));
    out.push(*boundary.last()?);
    polyline::dedup(&mut out);
    let mut ring: Vec<Point2> = match side {
        Side::Left => axis.iter().chain(out.iter().rev()).copied().collect(),
        Side::Right => out.iter().chain(axis.iter().rev()).copied().collect(),
    };
    polyline::dedup(&mut ring);
    polygon::make_ccw(&mut ring);
    polygon::is_simple(&ring).then_some((out, ring))
}

/// The outer boundary of a cut Link: its ring without the Seg_Axis, in the axis direction, from
/// cut point to cut point.
fn boundary_of(ring: &[Point2], road: &Road, side: Side) -> Vec<Point2> {
    let at = |q: Point2| {
        ring.iter()
            .position(|p| p.distance(q) < 1e-9)
            .expect("a cut keeps the Seg_Axis")
    };
    let (first, last) = (
        at(road.seg_axis[0]),
        at(*road.seg_axis.last().expect("axis")),
    );
    // Counter-clockwise, the left Link runs up the Seg_Axis and back along its boundary; the right
    // Link runs along its boundary and back down the Seg_Axis.
    let (from, to) = match side {
        Side::Left => (last, first),
        Side::Right => (first, last),
    };
    let n = ring.len();
    let mut out = Vec::new();
    let mut k = (from + 1) % n;
    while k != to {
        out.push(ring[k]);
        k = (k + 1) % n;
    }
    if side == Side::Left {
        out.reverse();
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point2 {
        Point2::new(x, y)
    }

    #[test]
    fn spikes_are_dropped() {
        // A square with a spike out to (3, 1) and back from its right edge.
        let ring = vec![
            p(0.0, 0.0),
            p(2.0, 0.0),
            p(2.0, 1.0),
            p(3.0, 1.0),
            p(2.0, 1.0),
            p(2.0, 2.0),
            p(0.0, 2.0),
        ];
        let clean = untangle(ring, &[]).unwrap();
        assert_eq!(
            clean,
            vec![
                p(0.0, 0.0),
                p(2.0, 0.0),
                p(2.0, 1.0),
                p(2.0, 2.0),
                p(0.0, 2.0)
            ]
        );
    }

    #[test]
    fn a_pinch_keeps_the_lobe_with_the_points_that_must_stay() {
        // Two triangles touching at (1, 1): the lower one holds (0, 0), the upper one (0, 2).
        let ring = vec![
            p(0.0, 0.0),
            p(2.0, 0.0),
            p(1.0, 1.0),
            p(2.0, 2.0),
            p(0.0, 2.0),
            p(1.0, 1.0),
        ];
        let lower = untangle(ring.clone(), &[p(0.0, 0.0)]).unwrap();
        assert!(lower.contains(&p(2.0, 0.0)) && !lower.contains(&p(2.0, 2.0)));
        let upper = untangle(ring.clone(), &[p(0.0, 2.0)]).unwrap();
        assert!(upper.contains(&p(2.0, 2.0)) && !upper.contains(&p(2.0, 0.0)));
        assert_eq!(untangle(ring, &[p(0.0, 0.0), p(0.0, 2.0)]), None);
    }

    #[test]
    fn a_point_is_put_back_on_its_nearest_edge() {
        let mut ring = vec![p(0.0, 0.0), p(4.0, 0.0), p(4.0, 4.0), p(0.0, 4.0)];
        crate::geometry::ring_insert::insert_on_nearest_edges(&mut ring, &[p(4.1, 2.0)]);
        assert_eq!(ring[2], p(4.1, 2.0));
        assert!(polygon::is_simple(&ring));
    }
}
