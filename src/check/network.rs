//! Invariants of the semantic network, from the `roads` stage on: each checked from the stage
//! that makes it (Intersections, Links, I_Lanes, meshes).

use super::violations::Violations;
use crate::stages::PassId;
use roadgen_ir::{Network, RoadGraph, Side};

/// Headings of I_Lane ends and their lanes agree within this (radians): 0.5°.
const HEADING_TOLERANCE: f64 = 0.5 * std::f64::consts::PI / 180.0;
/// I_Lane ends lie on their lanes' ends within this (metres).
const POSITION_TOLERANCE: f64 = 1e-3;

/// Structural invariants of the semantic network, of what the stages up to `after` have made.
pub fn check(net: &Network, g: &RoadGraph, after: PassId) -> Violations {
    let mut v = Violations::default();
    for (i, r) in net.roads.iter().enumerate() {
        if r.id.index() != i || r.seg_axis.len() < 2 || r.cut_start >= r.cut_end {
            v.add(|| {
                format!(
                    "road {i} (way {}): bad id, Seg_Axis or cuts {}..{}",
                    r.way_id, r.cut_start, r.cut_end
                )
            });
        }
        let seg = g.segment(r.segment);
        for (end, at) in [(r.start, seg.from), (r.end, seg.to)] {
            let j = g.junction(g.node(at).junction);
            let expect = j.legs.len() >= 2;
            match end {
                Some(id)
                    if !expect
                        || net
                            .intersections
                            .get(id.index())
                            .is_none_or(|x| x.junction != j.id) =>
                {
                    v.add(|| format!("road {i}: end at the wrong Intersection"))
                }
                None if expect && after >= PassId::Intersections => {
                    v.add(|| format!("road {i}: end without its Intersection"))
                }
                _ => {}
            }
        }
        if after >= PassId::Links {
            for (id, side) in [(r.left_link, Side::Left), (r.right_link, Side::Right)] {
                match net.links.get(id.index()) {
                    Some(l) if l.road == r.id && l.side == side && l.polygon.len() >= 3 => {}
                    _ => v.add(|| format!("road {i}: its {side:?} Link is missing or wrong")),
                }
            }
        }
    }
    if after >= PassId::Links {
        for inter in &net.intersections {
            let legs = g.junction(inter.junction).legs.len();
            if inter.links.len() != 2 * legs {
                v.add(|| {
                    format!(
                        "intersection {}: {} Links for {legs} legs",
                        inter.id.index(),
                        inter.links.len()
                    )
                });
            }
        }
    }
    for (i, l) in net.lanes.iter().enumerate() {
        let r = &net.roads[l.road];
        let (from, to) = if l.forward {
            (r.start, r.end)
        } else {
            (r.end, r.start)
        };
        if l.id.index() != i
            || l.centre.len() < 2
            || (from, to) != (l.from, l.to)
            || ![r.left_link, r.right_link].contains(&l.link)
        {
            v.add(|| {
                format!(
                    "lane {i} (way {}): bad id, centre line, ends or Link",
                    r.way_id
                )
            });
        }
    }
    for (i, il) in net.ilanes.iter().enumerate() {
        let (f, t) = (&net.lanes[il.from], &net.lanes[il.to]);
        if f.to != Some(il.intersection) || t.from != Some(il.intersection) {
            v.add(|| format!("I_Lane {i}: its lanes do not meet at its Intersection"));
            continue;
        }
        let (fe, ts) = (*f.centre.last().expect("lane"), t.centre[0]);
        let (ie, is) = (*il.centre.last().expect("curve"), il.centre[0]);
        if fe.distance(is) > POSITION_TOLERANCE || ts.distance(ie) > POSITION_TOLERANCE {
            v.add(|| {
                format!(
                    "I_Lane {i}: ends {:.4} m / {:.4} m from its lanes",
                    fe.distance(is),
                    ts.distance(ie)
                )
            });
        }
        let angle = |a: roadgen_ir::Point2, b: roadgen_ir::Point2| {
            crate::geometry::signed_angle(a, b).abs()
        };
        let n = f.centre.len();
        let f_dir = (f.centre[n - 1] - f.centre[n - 2]).unit();
        let t_dir = (t.centre[1] - t.centre[0]).unit();
        let i_start = (il.control[1] - il.control[0]).unit();
        let i_end = (il.control[3] - il.control[2]).unit();
        if angle(f_dir, i_start) > HEADING_TOLERANCE || angle(t_dir, i_end) > HEADING_TOLERANCE {
            v.add(|| format!("I_Lane {i}: heading differs from its lanes by more than 0.5°"));
        }
        let both = f.allowed.intersection(t.allowed);
        let denied = net.intersections[il.intersection].forbidden_to(f.road, t.road);
        if il.allowed != both.without(denied) || il.allowed.is_empty() {
            v.add(|| {
                format!(
                    "I_Lane {i}: admits {:?}, its lanes have {:?} in common, restrictions forbid {:?}",
                    il.allowed, both, denied
                )
            });
        }
    }
    if after >= PassId::ILanes {
        let mut exits: roadgen_ir::IdVec<roadgen_ir::Lane, _> =
            roadgen_ir::IdVec::filled(0u32, net.lanes.len());
        let mut entries: roadgen_ir::IdVec<roadgen_ir::Lane, _> =
            roadgen_ir::IdVec::filled(0u32, net.lanes.len());
        for il in &net.ilanes {
            exits[il.from] += 1;
            entries[il.to] += 1;
        }
        // Per Intersection, the roads that lanes leave it on and arrive on.
        let mut leaving: roadgen_ir::IdVec<roadgen_ir::Intersection, _> =
            roadgen_ir::IdVec::filled(Vec::new(), net.intersections.len());
        let mut arriving: roadgen_ir::IdVec<roadgen_ir::Intersection, _> =
            roadgen_ir::IdVec::filled(Vec::new(), net.intersections.len());
        // Sidewalks are joined by walking areas, not I_Lanes; cycle lanes by I_Lanes.
        let traffic = || net.lanes.iter().filter(|l| l.kind.is_vehicle_way());
        for l in traffic() {
            if let Some(i) = l.from {
                leaving[i].push((l.road, l.allowed));
            }
            if let Some(i) = l.to {
                arriving[i].push((l.road, l.allowed));
            }
        }
        for l in traffic() {
            // A lane with no exit is fine only where every exit would be a U-turn (no lane leaves the
            // Intersection on another road), or admits none of the lane's road users that turn
            // restrictions let make the movement, and likewise for entries.
            let forbidden = |i: roadgen_ir::IntersectionId, from, to| {
                net.intersections[i].forbidden_to(from, to)
            };
            if let Some(i) = l.to
                && exits[l.id] == 0
                && leaving[i].iter().any(|(r, m)| {
                    *r != l.road
                        && !m
                            .intersection(l.allowed)
                            .without(forbidden(i, l.road, *r))
                            .is_empty()
                })
            {
                v.add(|| {
                    format!(
                        "lane {} (way {}) has no I_Lane out of intersection {}",
                        l.id.index(),
                        net.roads[l.road].way_id,
                        i.index()
                    )
                });
            }
            if let Some(i) = l.from
                && entries[l.id] == 0
                && arriving[i].iter().any(|(r, m)| {
                    *r != l.road
                        && !m
                            .intersection(l.allowed)
                            .without(forbidden(i, *r, l.road))
                            .is_empty()
                })
            {
                v.add(|| {
                    format!(
                        "lane {} (way {}) is reached by no I_Lane in intersection {}",
                        l.id.index(),
                        net.roads[l.road].way_id,
                        i.index()
                    )
                });
            }
        }
    }
    if after >= PassId::Walking {
        v.merge(super::walking::check(net));
    }
    if after >= PassId::Stops {
        v.merge(super::walking::check_stops(net));
    }
    if after >= PassId::Kerbs {
        v.merge(super::meshes::check_raised(net));
    }
    if after >= PassId::GroundMesh {
        v.merge(super::meshes::check(net));
    }
    v
}
