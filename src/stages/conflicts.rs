//! Stage `conflicts`: pairs of I_Lanes of one Intersection that cross, merge into one lane, or split
//! from one lane, and which of the two gives way. Right of way: the approach of the higher road
//! class wins (a roundabout's ring outranks its entries, the main road through the junction its side
//! roads of the same class); between equal approaches straight on beats a
//! right turn, which beats a left turn, and otherwise traffic from the right goes first (right
//! before left). At traffic signals, approaches from opposite directions get green together, so
//! there the turns alone decide: a left turn yields to the oncoming through traffic whatever the
//! classes of the two roads. Under left-hand traffic all of it is mirrored (left turns before
//! right turns, traffic from the left first, right turns yield to the oncoming traffic).

use super::{Built, Context};
use crate::BuildError;
use crate::geometry::intersect;
use roadgen_ir::{
    Conflict, ConflictKind, ILane, Intersection, MAX_REGULATED_ILANES, Network, Point2, RoadId,
    Turn,
};

/// The warning for an Intersection left without right of way.
pub const UNREGULATED: &str =
    "junction too complicated for right of way (more I_Lanes than SUMO allows): left unregulated";

pub fn run(cx: &mut Context, b: &mut Built) -> Result<(), BuildError> {
    let Built {
        graph,
        network: net,
        ..
    } = b;
    let mut conflicts = Vec::new();
    for inter in &net.intersections {
        if inter.ilanes.len() > MAX_REGULATED_ILANES {
            let node = graph.junction_node_id(inter.junction);
            cx.diagnostics.warn(UNREGULATED, || {
                format!(
                    "junction at node {node}: {} I_Lanes, at most {MAX_REGULATED_ILANES}",
                    inter.ilanes.len()
                )
            });
            continue;
        }
        let main = main_road(net, inter);
        let ils: Vec<&ILane> = inter.ilanes.iter().map(|id| &net.ilanes[*id]).collect();
        for (x, a) in ils.iter().enumerate() {
            for c in &ils[x + 1..] {
                let kind = if a.from == c.from {
                    ConflictKind::Diverging
                } else if a.to == c.to {
                    ConflictKind::Merging
                } else if crosses(a, c) {
                    ConflictKind::Crossing
                } else {
                    continue;
                };
                let yields = (kind != ConflictKind::Diverging).then(|| {
                    if gives_way(net, &main, inter.traffic_signals, a, c) {
                        a.id
                    } else {
                        c.id
                    }
                });
                conflicts.push(Conflict {
                    a: a.id,
                    b: c.id,
                    kind,
                    yields,
                });
            }
        }
    }
    net.conflicts = conflicts;
    Ok(())
}

fn crosses(a: &ILane, b: &ILane) -> bool {
    let ends = [
        a.centre[0],
        *a.centre.last().expect("curve"),
        b.centre[0],
        *b.centre.last().expect("curve"),
    ];
    intersect::polylines_cross(&a.centre, &b.centre, &ends, 0.05)
}

/// A leg of an Intersection: a road and whether its end (rather than its start) is there.
type LegKey = (RoadId, bool);

/// The leg an I_Lane comes from: its lane arrives at the road's end when it runs forward.
fn approach(net: &Network, il: &ILane) -> LegKey {
    let lane = &net.lanes[il.from];
    (lane.road, lane.forward)
}

/// The main road through an Intersection, as a driver reads it (and netconvert computes it): the
/// two legs of the highest class that continue each other most nearly straight (with only one leg
/// of the highest class, it and the straightest leg of the next). Traffic from the main road goes
/// before traffic from side roads of the same class.
fn main_road(net: &Network, inter: &Intersection) -> Vec<LegKey> {
    let mut legs: Vec<(LegKey, i32, Point2)> = Vec::new();
    let mut roads: Vec<RoadId> = inter
        .links
        .iter()
        .map(|(l, _)| net.links[*l].road)
        .collect();
    roads.sort_unstable();
    roads.dedup();
    for r in roads.iter().map(|id| &net.roads[*id]) {
        for at_end in [false, true] {
            let here = if at_end { r.end } else { r.start };
            if here != Some(inter.id) {
                continue;
            }
            let a = &r.seg_axis;
            let out = if at_end {
                a[a.len() - 2] - a[a.len() - 1]
            } else {
                a[1] - a[0]
            };
            legs.push(((r.id, at_end), r.attrs.priority, out.unit()));
        }
    }
    legs.sort_by_key(|l| std::cmp::Reverse(l.1));
    let Some(&(first, top, _)) = legs.first() else {
        return Vec::new();
    };
    // Pairs with the first leg's class among them, the straightest continuation first.
    let mut best: Option<(i32, f64, LegKey, LegKey)> = None;
    for (i, a) in legs.iter().enumerate() {
        for b in &legs[i + 1..] {
            if a.1 != top {
                continue;
            }
            // Opposite directions (dot −1) continue each other straight.
            let straightness = -a.2.dot(b.2);
            let key = (b.1, straightness);
            if best.is_none_or(|(p, s, _, _)| (key.0, key.1) > (p, s)) {
                best = Some((key.0, key.1, a.0, b.0));
            }
        }
    }
    match best {
        Some((_, _, a, b)) => vec![a, b],
        None => vec![first],
    }
}

/// Rank of the approach an I_Lane comes from: class, a roundabout's ring above its entries, the
/// main road above side roads.
fn rank(net: &Network, main: &[LegKey], il: &ILane) -> i32 {
    let leg = approach(net, il);
    let road = &net.roads[leg.0];
    4 * road.attrs.priority
        + if road.attrs.roundabout { 1000 } else { 0 }
        + if main.contains(&leg) { 1 } else { 0 }
}

/// Whether `a` gives way to `b` (at a signalised Intersection or not).
fn gives_way(net: &Network, main: &[LegKey], signalised: bool, a: &ILane, b: &ILane) -> bool {
    let (ra, rb) = (rank(net, main, a), rank(net, main, b));
    if ra != rb && !signalised {
        return ra < rb;
    }
    // Straight on beats the kerb-side turn, which beats the turn across the oncoming traffic
    // (which merges behind the oncoming kerb-side turn): right before left under right-hand
    // traffic, left before right under left-hand.
    let side = net.driving_side;
    let order = |t: Turn| match t {
        Turn::Straight => 3,
        Turn::UTurn => 0,
        t if t == side.kerb_turn() => 2,
        _ => 1,
    };
    if order(a.turn) != order(b.turn) {
        return order(a.turn) < order(b.turn);
    }
    // Priority to the right (to the left under left-hand traffic): `a` yields when `b` comes
    // from that side.
    let heading = (a.control[1] - a.control[0]).unit();
    let towards_b = b.control[0] - a.control[0];
    let from_priority_side = side.sign() * heading.cross(towards_b) < 0.0;
    if towards_b.norm() < 1e-9 {
        return a.id > b.id;
    }
    from_priority_side
}
