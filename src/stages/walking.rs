//! Stage `walking`: the walking areas and crossings of each Intersection that pedestrians reach.
//!
//! Going round an Intersection clockwise, its boundary is a leg's mouth (between the leg's two
//! Links), a corner, the next leg's mouth, and so on. Pedestrians arrive at a Link's end on its
//! sidewalk, or, on a road without one, on its kerb lane where that admits them. A leg whose
//! carriageway is closed to pedestrians (a road with sidewalks, a trunk road) is a barrier; the
//! mouth of any other leg is walked over, as the road is. A walking area fills the corners between
//! two barriers and the mouths between them, joining the pedestrians' lanes there and the
//! crossings ending there; where no leg is a barrier, it is the whole Intersection. A crossing goes
//! over a barrier's mouth, from the walking area before it to the one after it, when both exist
//! and differ and the Intersection has three legs or more (where one road meets the next, the
//! sidewalks simply go on). This is how netconvert models pedestrians at a junction.
//!
//! A crossing lies just inside the Intersection, so vehicles wait for it at their stop lines and
//! their I_Lanes pass over it; those are its foes. At a signalised Intersection it has its own
//! signal; elsewhere it is as mapped (a zebra, where vehicles give way), or unmarked, where
//! pedestrians wait for a gap, except in front of vehicles turning into the road they cross, which
//! give way to them. A crossing mapped on a leg is laid even where none would be guessed: on a
//! road where two ways meet, or on a junction of two legs the crossing itself makes.
//!
//! Loops (a road with both ends at one Intersection) are left without walking areas.

use super::ends::seg_end_point;
use super::{Built, Context};
use crate::BuildError;
use crate::geometry::{offset, overlay, polygon, polyline, written};
use roadgen_ir::{
    Crossing, CrossingFoe, CrossingId, CrossingKind, IdVec, Intersection, LaneId, Link, LinkId,
    Mode, Network, Point2, RoadId, Side, WalkingArea, WalkingAreaId,
};

/// A crossing's width (metres): a zebra's stripes are 2.5 to 4 m long.
pub const CROSSING_WIDTH: f64 = 3.0;

/// Roads shorter than this (metres of Seg_Axis) are not crossed: they join two nodes of one real
/// junction (a dual carriageway's gap, a split approach), where a crossing would stand in both,
/// and vehicles, which may not stop on it, could not wait between them.
pub const MIN_CROSSED_ROAD: f64 = 15.0;

/// The warning for Intersections left without walking areas.
pub const LOOP_SKIPPED: &str =
    "sidewalks at a junction a road leaves and returns to: no walking areas or crossings there";

/// The warning for walking areas whose strip along the kerb folded over itself (a corner tighter
/// than the sidewalk is wide) and that were drawn another way.
pub const RING_REPAIRED: &str =
    "walking area folded at a tight corner (drawn as the corner's hull or its largest part)";

/// The width of a walking area's strip where no leg beside it has a sidewalk (metres).
const DEFAULT_STRIP: f64 = 2.0;

pub fn run(cx: &mut Context, b: &mut Built) -> Result<(), BuildError> {
    let net = &mut b.network;
    if net.lanes.iter().all(|l| !l.kind.is_walkway()) {
        return Ok(());
    }
    let walk_lane = walk_lanes(net);
    let mut areas: Vec<WalkingArea> = Vec::new();
    let mut crossings: Vec<Crossing> = Vec::new();
    let mut repaired = 0;
    for x in &net.intersections {
        let Some(legs) = legs(net, x, &walk_lane) else {
            cx.diagnostics
                .warn(LOOP_SKIPPED, || format!("junction at nodes {:?}", x.nodes));
            continue;
        };
        plan(net, x, &legs, &mut areas, &mut crossings, &mut repaired);
    }
    if repaired > 0 {
        cx.diagnostics
            .warn_many(RING_REPAIRED, repaired, || "walking areas".to_owned());
    }
    net.walking_areas = areas;
    net.crossings = crossings;
    Ok(())
}

/// The lane pedestrians walk in each Link: its sidewalk or verge, else its kerb lane (index 0) if
/// that admits them.
fn walk_lanes(net: &Network) -> IdVec<Link, Option<LaneId>> {
    let mut out: IdVec<Link, Option<LaneId>> = IdVec::filled(None, net.links.len());
    for l in net.lanes.iter().filter(|l| l.kind.is_walkway()) {
        out[l.link] = Some(l.id);
    }
    for link in &net.links {
        if out[link.id].is_none() {
            // Only a kerb lane: a one-way road's far Link holds its inner lanes.
            out[link.id] = link.lanes.iter().copied().find(|l| {
                let l = &net.lanes[*l];
                l.index_from_kerb == 0 && l.allowed.contains(Mode::Pedestrian)
            });
        }
    }
    out
}

/// One leg's end at an Intersection: its road, where its surface and carriageway meet the cut
/// line, and where pedestrians walk.
struct Leg {
    road: RoadId,
    /// Per Link (in clockwise order): the surface's outer corner on the cut line, the
    /// carriageway's edge there (the kerb, or the outer corner without a sidewalk), and the lane
    /// pedestrians walk in.
    outer: [Point2; 2],
    kerb: [Point2; 2],
    walk: [Option<LaneId>; 2],
    /// Its carriageway is closed to pedestrians.
    barrier: bool,
    /// The road's direction into the Intersection.
    inward: Point2,
}

/// The legs of `x` in clockwise order; `None` for a loop, or Links not paired by leg.
fn legs(
    net: &Network,
    x: &Intersection,
    walk_lane: &IdVec<Link, Option<LaneId>>,
) -> Option<Vec<Leg>> {
    let n = x.links.len();
    let road = |k: usize| net.links[x.links[k % n].0].road;
    if n < 4 || n % 2 == 1 {
        return None;
    }
    // Rotate so that the ring starts at a leg's first Link.
    let first = (0..n).find(|&k| road(k) == road(k + 1))?;
    let mut legs = Vec::with_capacity(n / 2);
    for i in 0..n / 2 {
        let (k, k2) = (first + 2 * i, first + 2 * i + 1);
        let r = &net.roads[road(k)];
        if road(k2) != r.id || (r.start == Some(x.id) && r.end == Some(x.id)) {
            return None;
        }
        let at_end = r.end == Some(x.id);
        let links = [x.links[k % n].0, x.links[k2 % n].0];
        let half = r.attrs.width / 2.0;
        let sign = |l: LinkId| match net.links[l].side {
            Side::Left => 1.0,
            Side::Right => -1.0,
        };
        let outer = links.map(|l| seg_end_point(r, at_end, sign(l) * half));
        let walk = links.map(|l| walk_lane[l]);
        let on_walkway = |l: Option<LaneId>| l.is_some_and(|l| net.lanes[l].kind.is_walkway());
        let kerb = [0, 1].map(|k| {
            let width = match net.links[links[k]].side {
                Side::Left => r.attrs.sidewalk_left,
                Side::Right => r.attrs.sidewalk_right,
            };
            if on_walkway(walk[k]) {
                seg_end_point(r, at_end, sign(links[k]) * (half - width))
            } else {
                outer[k]
            }
        });
        let barrier = links.iter().all(|l| {
            net.links[*l].lanes.iter().all(|id| {
                let lane = &net.lanes[*id];
                lane.kind.is_walkway() || !lane.allowed.contains(Mode::Pedestrian)
            })
        });
        let a = &r.seg_axis;
        let inward = if at_end {
            (a[a.len() - 1] - a[a.len() - 2]).unit()
        } else {
            (a[0] - a[1]).unit()
        };
        legs.push(Leg {
            road: r.id,
            outer,
            kerb,
            walk,
            barrier,
            inward,
        });
    }
    Some(legs)
}

/// The walking areas and crossings of `x`, appended to the lists.
fn plan(
    net: &Network,
    x: &Intersection,
    legs: &[Leg],
    areas: &mut Vec<WalkingArea>,
    crossings: &mut Vec<Crossing>,
    repaired: &mut u64,
) {
    let n = legs.len();
    // Corner i lies between leg i and leg i+1. Runs of corners between barriers: each starts at
    // a barrier leg b (its first corner is corner b) and ends at the next barrier (one run of
    // every corner from leg 0 when there is none).
    let barriers: Vec<usize> = (0..n).filter(|&i| legs[i].barrier).collect();
    let runs: Vec<(usize, usize)> = if barriers.is_empty() {
        vec![(0, n)]
    } else {
        barriers
            .iter()
            .enumerate()
            .map(|(k, &b)| {
                let until = barriers[(k + 1) % barriers.len()];
                (b, (until + n - b - 1) % n + 1)
            })
            .collect()
    };
    let anchors: Vec<usize> = legs
        .iter()
        .flat_map(|l| l.outer)
        .map(|p| nearest_vertex(&x.polygon, p))
        .collect();
    // The runs pedestrians reach (starting at leg `b`, `corners` corners long); crossings come
    // after, over the barriers between two of them.
    let mut planned = Vec::new();
    for &(b, corners) in &runs {
        let lanes: Vec<LaneId> = (0..corners)
            .flat_map(|c| {
                let (a, z) = (&legs[(b + c) % n], &legs[(b + c + 1) % n]);
                [a.walk[1], z.walk[0]]
            })
            .flatten()
            .collect();
        if lanes.is_empty() {
            continue;
        }
        planned.push((b, corners, lanes));
    }
    // Per leg, the planned run that ends at it and the one that starts at it.
    let ending: Vec<Option<usize>> = (0..n)
        .map(|i| planned.iter().position(|p| (p.0 + p.1) % n == i))
        .collect();
    let starting: Vec<Option<usize>> = (0..n)
        .map(|i| planned.iter().position(|p| p.0 == i))
        .collect();
    let tagged = |i: usize| {
        x.tagged_crossings
            .iter()
            .find(|(r, _)| *r == legs[i].road)
            .map(|(_, k)| *k)
    };
    let crossed: Vec<bool> = (0..n)
        .map(|i| {
            let long = polyline::length(&net.roads[legs[i].road].seg_axis) >= MIN_CROSSED_ROAD;
            (n >= 3 || tagged(i).is_some())
                && long
                && legs[i].barrier
                && ending[i].is_some()
                && starting[i].is_some()
                && ending[i] != starting[i]
        })
        .collect();
    // The walking area of each planned run, if it joins enough to be one.
    let mut area_of: Vec<Option<WalkingAreaId>> = vec![None; planned.len()];
    for (run, (b, corners, lanes)) in planned.iter().enumerate() {
        let (b, corners) = (*b, *corners);
        let e = (b + corners) % n;
        let joins = lanes.len() + usize::from(crossed[b]) + usize::from(crossed[e]);
        if joins < 2 {
            continue;
        }
        let ring = if corners == n && barriers.is_empty() {
            x.polygon.clone()
        } else {
            corner_ring(
                x,
                legs,
                &anchors,
                b,
                corners,
                [crossed[b], crossed[e]],
                repaired,
            )
        };
        area_of[run] = Some(WalkingAreaId::new(areas.len()));
        areas.push(WalkingArea {
            id: WalkingAreaId::new(areas.len()),
            intersection: x.id,
            polygon: ring,
            lanes: lanes.clone(),
        });
    }
    for (i, leg) in legs.iter().enumerate() {
        if !crossed[i] {
            continue;
        }
        let kind = match (tagged(i), x.traffic_signals) {
            (_, true) => CrossingKind::Signals,
            // Pedestrian lights apart from the junction's (which has none): a priority crossing
            // is the nearest the network can say.
            (Some(CrossingKind::Signals), false) => CrossingKind::Zebra,
            (Some(kind), false) => kind,
            (None, false) => CrossingKind::Unmarked,
        };
        // From the area of the run ending at leg i to that of the run starting there.
        let area = |run: Option<usize>| run.and_then(|r| area_of[r]);
        let (Some(from), Some(to)) = (area(ending[i]), area(starting[i])) else {
            continue;
        };
        let mid = leg.inward * (CROSSING_WIDTH / 2.0);
        let mut c = Crossing {
            id: CrossingId::new(crossings.len()),
            intersection: x.id,
            road: leg.road,
            from,
            to,
            centre: vec![leg.kerb[0] + mid, leg.kerb[1] + mid],
            width: CROSSING_WIDTH,
            kind,
            foes: Vec::new(),
        };
        c.foes = foes(net, x, &c);
        crossings.push(c);
    }
}

/// The I_Lanes of `x` from or onto the crossing's road, and which of them give way: all of them
/// where pedestrians come first, else those turning onto the road crossed.
fn foes(net: &Network, x: &Intersection, c: &Crossing) -> Vec<CrossingFoe> {
    x.ilanes
        .iter()
        .filter_map(|&id| {
            let il = &net.ilanes[id];
            let (from, to) = (net.lanes[il.from].road, net.lanes[il.to].road);
            if from != c.road && to != c.road {
                return None;
            }
            Some(CrossingFoe {
                ilane: id,
                ilane_yields: c.pedestrians_first() || net.turns_onto(id, c.road),
            })
        })
        .collect()
}

/// The ring of a walking area over the corners from leg `b` on: the Intersection's edge from leg
/// b's outer corner round to the last leg's, and back along that edge moved into the Intersection
/// by the sidewalks' width, ending at the two legs' kerbs, so the area is the strip the sidewalks
/// make round the corner. (A chord from kerb to kerb would cut across the carriageway, and out
/// of the Intersection where the corner is concave.) Where the strip folds, a corner tighter than
/// the sidewalk is wide, the chord ring is tried, then the largest part of the strip, then its hull;
/// `repaired` counts those.
fn corner_ring(
    x: &Intersection,
    legs: &[Leg],
    anchors: &[usize],
    b: usize,
    corners: usize,
    [crossed_first, crossed_last]: [bool; 2],
    repaired: &mut u64,
) -> Vec<Point2> {
    let n = legs.len();
    let (first, last) = (&legs[b], &legs[(b + corners) % n]);
    let mut edge = Vec::new();
    for c in 0..corners {
        let (i, k) = ((b + c) % n, (b + c + 1) % n);
        edge.push(legs[i].outer[1]);
        edge.extend(corner_arc(&x.polygon, anchors, 2 * i + 1, 2 * k));
        edge.push(legs[k].outer[0]);
    }
    polyline::dedup(&mut edge);
    // The sidewalks' width at the two ends (none where the kerb is the outer corner).
    let widths: Vec<f64> = [
        first.outer[1].distance(first.kerb[1]),
        last.outer[0].distance(last.kerb[0]),
    ]
    .into_iter()
    .filter(|w| *w > 0.1)
    .collect();
    let width = if widths.is_empty() {
        DEFAULT_STRIP
    } else {
        widths.iter().sum::<f64>() / widths.len() as f64
    };
    let mut strip = edge.clone();
    if edge.len() >= 2 {
        // The edge runs clockwise round the Intersection: its inside is on the right.
        let mut inner: Vec<Point2> = offset::offset(&edge, -width)
            .into_iter()
            .map(|o| o.p)
            .collect();
        let m = inner.len() - 1;
        if first.kerb[1] != first.outer[1] {
            inner[0] = first.kerb[1];
        }
        if last.kerb[0] != last.outer[0] {
            inner[m] = last.kerb[0];
        }
        strip.extend(offset::without_loops(inner).into_iter().rev());
    }
    let chord = || {
        let mut ring = edge.clone();
        ring.push(last.kerb[0]);
        if crossed_last {
            ring.push(last.kerb[0] + last.inward * CROSSING_WIDTH);
        }
        if crossed_first {
            ring.push(first.kerb[1] + first.inward * CROSSING_WIDTH);
        }
        ring.push(first.kerb[1]);
        ring
    };
    if let Some(ring) = valid(strip.clone()) {
        return ring;
    }
    *repaired += 1;
    if let Some(ring) = valid(chord()) {
        return ring;
    }
    let parts = geo::unary_union(&[overlay::to_geo(&strip)]);
    let largest = parts
        .0
        .iter()
        .max_by(|a, b| geo::Area::unsigned_area(*a).total_cmp(&geo::Area::unsigned_area(*b)));
    if let Some(ring) = largest.and_then(|p| valid(overlay::outer_ring(p, &strip))) {
        return ring;
    }
    let mut hull = polygon::convex_hull(&strip);
    polygon::make_ccw(&mut hull);
    hull
}

/// The ring deduplicated, open, counter-clockwise, if it stays valid once written.
fn valid(mut ring: Vec<Point2>) -> Option<Vec<Point2>> {
    polyline::dedup(&mut ring);
    while ring.len() > 1 && ring[0].distance(ring[ring.len() - 1]) < 1e-6 {
        ring.pop();
    }
    polygon::make_ccw(&mut ring);
    written::stays_valid(&ring).then_some(ring)
}

fn nearest_vertex(ring: &[Point2], p: Point2) -> usize {
    (0..ring.len())
        .min_by(|&a, &b| ring[a].distance(p).total_cmp(&ring[b].distance(p)))
        .unwrap_or(0)
}

/// The Intersection polygon's vertices strictly between the outer corners `from` and `to` (indices
/// into `anchors`, the vertices nearest each Link's outer corner), going round the way that passes
/// no other Link's corner; none when neither way does (a corner too tight to round).
fn corner_arc(ring: &[Point2], anchors: &[usize], from: usize, to: usize) -> Vec<Point2> {
    let n = ring.len();
    let (a, b) = (anchors[from], anchors[to]);
    let others: Vec<usize> = anchors
        .iter()
        .enumerate()
        .filter(|&(k, _)| k != from && k != to)
        .map(|(_, &v)| v)
        .collect();
    for step in [n - 1, 1] {
        let mut out = Vec::new();
        let mut k = (a + step) % n;
        let mut clear = a != b;
        while k != b && clear {
            clear = !others.contains(&k);
            out.push(ring[k]);
            k = (k + step) % n;
        }
        if clear {
            return out;
        }
    }
    Vec::new()
}
