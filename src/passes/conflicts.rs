//! Pass `conflicts`: pairs of I_Lanes of one Intersection that cross, merge into one lane, or split
//! from one lane, and which of the two gives way. Right of way: the approach of the higher road
//! class wins (a roundabout's ring outranks its entries); between equal classes straight on beats a
//! right turn, which beats a left turn, and otherwise traffic from the right goes first (right
//! before left).

use super::Build;
use crate::BuildError;
use crate::geometry::{self, intersect};
use roadgen_ir::{Conflict, ConflictKind, ILane, Network, Turn};

pub fn run(b: &mut Build) -> Result<(), BuildError> {
    let net = b.network.as_mut().expect("network");
    let mut conflicts = Vec::new();
    for inter in &net.intersections {
        let ils: Vec<&ILane> = inter
            .ilanes
            .iter()
            .map(|id| &net.ilanes[id.0 as usize])
            .collect();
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
                let yields = (kind != ConflictKind::Diverging)
                    .then(|| if gives_way(net, a, c) { a.id } else { c.id });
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

/// Rank of the approach an I_Lane comes from.
fn rank(net: &Network, il: &ILane) -> i32 {
    let road = &net.roads[net.lanes[il.from.0 as usize].road.0 as usize];
    road.attrs.priority + if road.attrs.roundabout { 100 } else { 0 }
}

/// Whether `a` gives way to `b`.
fn gives_way(net: &Network, a: &ILane, b: &ILane) -> bool {
    let (ra, rb) = (rank(net, a), rank(net, b));
    if ra != rb {
        return ra < rb;
    }
    // Straight on beats turning right, which beats turning left (a left turn crosses the
    // oncoming traffic and merges behind the oncoming right turn).
    let order = |t: Turn| match t {
        Turn::Straight => 3,
        Turn::Right => 2,
        Turn::Left => 1,
        Turn::UTurn => 0,
    };
    if order(a.turn) != order(b.turn) {
        return order(a.turn) < order(b.turn);
    }
    // Right before left: `a` yields when `b` comes from its right.
    let heading = geometry::unit(geometry::sub(a.control[1], a.control[0]));
    let towards_b = geometry::sub(b.control[0], a.control[0]);
    let from_right = geometry::cross(heading, towards_b) < 0.0;
    if geometry::norm(towards_b) < 1e-9 {
        return a.id > b.id;
    }
    from_right
}
