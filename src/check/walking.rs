//! Invariants of the walking areas and crossings (`walking` stage on): a walking area joins lanes
//! pedestrians walk in that reach its Intersection (each lane end at most one), a crossing leads
//! between two walking areas of its Intersection, and its foes are I_Lanes there from or onto the
//! road it crosses.

use super::violations::Violations;
use roadgen_ir::{IdVec, Lane, Mode, Network};

pub fn check(net: &Network) -> Violations {
    let mut v = Violations::default();
    // Per lane, how many walking areas join it at each end (start, end).
    let mut joined: IdVec<Lane, [u8; 2]> = IdVec::filled([0, 0], net.lanes.len());
    for (i, a) in net.walking_areas.iter().enumerate() {
        let x = &net.intersections[a.intersection];
        if a.id.index() != i || a.polygon.len() < 3 {
            v.add(|| format!("walking area {i}: bad id or polygon"));
        }
        for &s in &a.lanes {
            let l = &net.lanes[s];
            let at = if l.to == Some(x.id) {
                1
            } else if l.from == Some(x.id) {
                0
            } else {
                v.add(|| {
                    format!(
                        "walking area {i}: lane {} is not at its junction",
                        s.index()
                    )
                });
                continue;
            };
            if !l.kind.is_walkway() && !l.allowed.contains(Mode::Pedestrian) {
                v.add(|| {
                    format!(
                        "walking area {i}: pedestrians may not walk lane {}",
                        s.index()
                    )
                });
            }
            joined[s][at] += 1;
        }
    }
    for (l, ends) in joined.iter().enumerate() {
        if ends.iter().any(|&e| e > 1) {
            v.add(|| format!("lane {l}: in more than one walking area at one end"));
        }
    }
    for (i, c) in net.crossings.iter().enumerate() {
        let x = &net.intersections[c.intersection];
        let ours = |a: roadgen_ir::WalkingAreaId| {
            net.walking_areas
                .get(a.index())
                .is_some_and(|w| w.intersection == x.id)
        };
        if c.id.index() != i
            || !ours(c.from)
            || !ours(c.to)
            || c.from == c.to
            || c.centre.len() < 2
            || c.width.is_nan()
            || c.width <= 0.0
        {
            v.add(|| format!("crossing {i}: bad id, walking areas, centre line or width"));
        }
        for f in &c.foes {
            let il = &net.ilanes[f.ilane];
            let roads = [net.lanes[il.from].road, net.lanes[il.to].road];
            if il.intersection != x.id || !roads.contains(&c.road) {
                v.add(|| format!("crossing {i}: I_Lane {} is not over it", f.ilane.index()));
            }
        }
    }
    v
}

/// Stops (`stops` stage on): each on a lane for vehicles that admits its vehicles, within it.
pub fn check_stops(net: &Network) -> Violations {
    let mut v = Violations::default();
    for (i, s) in net.stops.iter().enumerate() {
        let Some(lane) = net.lanes.get(s.lane.index()) else {
            v.add(|| format!("stop {i}: no lane {}", s.lane.index()));
            continue;
        };
        let length = crate::geometry::polyline::length(&lane.centre);
        let ok = s.id.index() == i
            && lane.kind.is_vehicle_way()
            && lane.allowed.contains(match s.kind {
                roadgen_ir::StopKind::Bus => Mode::Bus,
                roadgen_ir::StopKind::Tram => Mode::Tram,
            })
            && 0.0 <= s.start
            && s.start < s.end
            && s.end <= length + 1e-6;
        if !ok {
            v.add(|| format!("stop {i}: bad id, lane or stretch"));
        }
    }
    v
}
