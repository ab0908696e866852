//! OpenDRIVE junctions: one per Intersection, its connecting roads, the priorities from the
//! I_Lane conflicts, its 1.8 boundary, and the roundabout groups.

use crate::types::{Connecting, OdrJunction, OdrRoad, Segment};
use roadgen_ir::{DrivingSide, Intersection, Network};
use std::collections::{BTreeMap, BTreeSet};

pub(crate) fn junctions<'a>(
    net: &'a Network,
    roads: &[OdrRoad],
    connecting: &[Connecting],
) -> Vec<OdrJunction<'a>> {
    // (high, low) connecting road ids per junction, from one pass over the conflicts: both
    // I_Lanes of a conflict are in the same Intersection.
    let first = net.roads.len();
    let mut priorities = vec![BTreeSet::new(); net.intersections.len()];
    for c in &net.conflicts {
        if let Some(y) = c.yields {
            let other = if y == c.a { c.b } else { c.a };
            let junction = net.ilanes[y].intersection.index();
            priorities[junction].insert((first + other.index(), first + y.index()));
        }
    }
    net.intersections
        .iter()
        .zip(priorities)
        .map(|(i, priorities)| {
            let conn: Vec<usize> = i.ilanes.iter().map(|il| il.index()).collect();
            OdrJunction {
                id: i.id.index(),
                intersection: i,
                boundary: boundary(net, i, roads, connecting, &conn),
                connecting: conn,
                priorities: priorities.into_iter().collect(),
            }
        })
        .collect()
}

/// The junction's outline in 1.8 terms, counter-clockwise: across each road's end (a joint),
/// then along the connecting road that follows the kerb to the next road: the one from this
/// road into the next (its right edge), or else one from the next road into this (its left edge).
fn boundary(
    net: &Network,
    i: &Intersection,
    roads: &[OdrRoad],
    connecting: &[Connecting],
    conn: &[usize],
) -> Vec<Segment> {
    // Legs counter-clockwise: the Links are listed clockwise, a road's two Links side by side.
    let mut legs: Vec<usize> = Vec::new();
    for (link, _) in i.links.iter().rev() {
        let road = net.links[*link].road.index();
        if legs.last() != Some(&road) {
            legs.push(road);
        }
    }
    if legs.len() > 1 && legs.first() == legs.last() {
        legs.pop();
    }
    let mut at_end = Vec::with_capacity(legs.len());
    for &r in &legs {
        let road = &net.roads[r];
        match (road.start == Some(i.id), road.end == Some(i.id)) {
            (true, true) => return Vec::new(),
            (_, e) => at_end.push(e),
        }
    }
    let mut out = Vec::new();
    for (k, (&a, &a_end)) in legs.iter().zip(&at_end).enumerate() {
        let (right, left) = roads[a].lane_count();
        // Counter-clockwise across a road's end: from its left to its right lanes where it ends
        // here, the other way where it starts here.
        let (l, r) = (left, -right);
        let (from_lane, to_lane) = if a_end { (l, r) } else { (r, l) };
        out.push(Segment::Joint {
            road: a,
            at_end: a_end,
            from_lane,
            to_lane,
        });
        let b = legs[(k + 1) % legs.len()];
        if b == a {
            continue;
        }
        let between = |from: usize, to: usize| {
            let mut found: Vec<&Connecting> = conn
                .iter()
                .map(|&c| &connecting[c])
                .filter(|c| c.from.road == from && c.to.road == to)
                .collect();
            // The outermost lanes follow the kerb most closely.
            found.sort_by_key(|c| (-c.from.lane.abs(), -c.to.lane.abs(), c.id));
            found.first().map(|c| c.id)
        };
        // Between two legs, the kerb-side turn's outer edge: from `a` to `b` under right-hand
        // traffic (its lane −1's right border), from `b` to `a` under left-hand (its lane 1's left
        // border, walked backwards); else the turn the other way, by its inner edge (the centre
        // lane's border).
        let (kerb, other) = match net.driving_side {
            DrivingSide::Right => (between(a, b), between(b, a)),
            DrivingSide::Left => (between(b, a), between(a, b)),
        };
        let right_hand = net.driving_side == DrivingSide::Right;
        if let Some(id) = kerb {
            out.push(Segment::Lane {
                road: id,
                lane: if right_hand { -1 } else { 1 },
                reversed: !right_hand,
            });
        } else if let Some(id) = other {
            out.push(Segment::Lane {
                road: id,
                lane: 0,
                reversed: right_hand,
            });
        }
    }
    out
}

/// Intersections of each roundabout: the ones joined by roundabout ring roads.
pub(crate) fn roundabouts(net: &Network) -> Vec<Vec<usize>> {
    let n = net.intersections.len();
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    for r in net.roads.iter().filter(|r| r.attrs.roundabout) {
        if let (Some(a), Some(b)) = (r.start, r.end) {
            let (a, b) = (a.index(), b.index());
            if net.intersections[a].roundabout && net.intersections[b].roundabout {
                let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
                parent[ra.max(rb)] = ra.min(rb);
            }
        }
    }
    let mut groups: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
    for i in (0..n).filter(|&i| net.intersections[i].roundabout) {
        let root = find(&mut parent, i);
        groups.entry(root).or_default().push(i);
    }
    groups.into_values().filter(|g| g.len() > 1).collect()
}
