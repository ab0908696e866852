//! Stage `conflicts`: pairs of I_Lanes of one Intersection that cross, merge into one lane, or split
//! from one lane, and which of the two gives way. Right of way: the approach of the higher road
//! class wins (a roundabout's ring outranks its entries, the main road through the junction its side
//! roads of the same class); between equal approaches straight on beats a
//! right turn, which beats a left turn, and otherwise traffic from the right goes first (right
//! before left). At traffic signals, approaches from opposite directions get green together, so
//! there the turns alone decide: a left turn yields to the oncoming through traffic whatever the
//! classes of the two roads. Under left-hand traffic all of it is mirrored (left turns before
//! right turns, traffic from the left first, right turns yield to the oncoming traffic).
//!
//! Stop and give-way signs come before all of that: an approach past a sign gives way to every
//! approach that passes none, whatever the classes, and the main road is one without signs. A
//! sign on the junction node itself governs the approaches other than the main road's (the OSM
//! wiki's reading), and is recorded on their Roads here; `stop=all`, or a stop sign on every
//! approach, makes the Intersection an all-way stop.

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
    signs_at_junction_nodes(graph, net);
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
        let all_way = inter.all_way_stop;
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
                    // At an all-way stop the classes do not count: the turns and sides do.
                    if gives_way(net, &main, inter.traffic_signals || all_way, a, c) {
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

/// What a sign takes off an approach's class rank: more than any class difference.
const SIGNED: i32 = 10_000;

/// A leg of an Intersection: a road and whether its end (rather than its start) is there.
type LegKey = (RoadId, bool);

/// The leg an I_Lane comes from: its lane arrives at the road's end when it runs forward.
fn approach(net: &Network, il: &ILane) -> LegKey {
    let lane = &net.lanes[il.from];
    (lane.road, lane.forward)
}

/// The legs of an Intersection: each road end there, with the road.
fn legs_of(net: &Network, inter: &Intersection) -> Vec<LegKey> {
    let mut roads: Vec<RoadId> = inter
        .links
        .iter()
        .map(|(l, _)| net.links[*l].road)
        .collect();
    roads.sort_unstable();
    roads.dedup();
    let mut out = Vec::new();
    for r in roads.iter().map(|id| &net.roads[*id]) {
        for at_end in [false, true] {
            if (if at_end { r.end } else { r.start }) == Some(inter.id) {
                out.push((r.id, at_end));
            }
        }
    }
    out
}

/// The sign traffic arriving on a leg meets.
fn sign_of(net: &Network, leg: LegKey) -> Option<roadgen_ir::ApproachSign> {
    net.roads[leg.0].sign_at(leg.1)
}

/// Signs on junction nodes govern the approaches other than the main road's; an Intersection
/// where `stop=all` is mapped, or every approach (three or more) has a stop sign, is an all-way
/// stop.
fn signs_at_junction_nodes(graph: &roadgen_ir::RoadGraph, net: &mut Network) {
    for i in 0..net.intersections.len() {
        let inter = &net.intersections[i];
        let node_sign = graph.junctions[inter.junction]
            .nodes
            .iter()
            .find_map(|n| graph.node(*n).sign);
        let legs = legs_of(net, inter);
        if let Some(sign) = node_sign {
            let main = if sign.all_way {
                Vec::new()
            } else {
                main_road(net, inter)
            };
            for leg in legs.iter().filter(|l| !main.contains(l)) {
                if sign_of(net, *leg).is_none() {
                    let r = &mut net.roads[leg.0];
                    *(if leg.1 {
                        &mut r.sign_at_end
                    } else {
                        &mut r.sign_at_start
                    }) = Some(sign);
                }
            }
        }
        let signs: Vec<_> = legs.iter().map(|l| sign_of(net, *l)).collect();
        let all_way = signs.iter().flatten().any(|s| s.all_way)
            || (legs.len() >= 3
                && signs
                    .iter()
                    .all(|s| s.is_some_and(|s| s.kind == roadgen_ir::PrioritySign::Stop)));
        net.intersections[i].all_way_stop = all_way && !net.intersections[i].traffic_signals;
    }
}

/// The main road through an Intersection, as a driver reads it (and netconvert computes it): the
/// two legs of the highest class that continue each other most nearly straight (with only one leg
/// of the highest class, it and the straightest leg of the next). Traffic from the main road goes
/// before traffic from side roads of the same class.
fn main_road(net: &Network, inter: &Intersection) -> Vec<LegKey> {
    let mut legs: Vec<(LegKey, i32, Point2)> = Vec::new();
    for (road, at_end) in legs_of(net, inter) {
        let r = &net.roads[road];
        let a = &r.seg_axis;
        let out = if at_end {
            a[a.len() - 2] - a[a.len() - 1]
        } else {
            a[1] - a[0]
        };
        // A leg past a sign is no part of the main road, whatever its class.
        let signed = sign_of(net, (road, at_end)).is_some();
        let priority = r.attrs.priority - if signed { SIGNED } else { 0 };
        legs.push(((r.id, at_end), priority, out.unit()));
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
    let signed = sign_of(net, leg).is_some();
    4 * (road.attrs.priority - if signed { SIGNED } else { 0 })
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
