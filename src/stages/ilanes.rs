//! Stage `ilanes`: which incoming lane connects to which outgoing lane in each Intersection, and the
//! I_Lane between them: a cubic Bezier leaving the incoming L_Lane's end along its heading and
//! reaching the outgoing L_Lane's start along its heading. Connectors record the Links joined.
//!
//! Lane choice, in the spirit of the paper's Algorithm 1 (lanes paired in order, counts clamped):
//! right turns leave from the rightmost lane into the rightmost lane, left turns from the leftmost
//! into the leftmost (both as seen from the kerb: mirrored under left-hand traffic, where the
//! leftmost lane is the kerb's), straight movements pair lanes in order; OSM `turn:lanes`
//! overrides this where tagged. Lanes are paired among those that admit the same road users (a
//! bus lane into the next bus lane), and an I_Lane admits what both its lanes admit. No U-turns, and no movement a turn restriction forbids
//! ([`super::restrictions`]). Lanes that no rule served are connected afterwards so that every
//! incoming lane has an exit and every outgoing lane an entry where the law allows one.

use super::{Built, Context};
use crate::BuildError;
use crate::geometry::{self, bezier, polyline};
use roadgen_ir::{Connector, ILane, ILaneId, Lane, LaneId, Modes, Point2, RoadId, Turn};
use std::collections::{BTreeMap, BTreeSet};

/// The way on at a junction may bend by up to this (radians, 60°) and still be straight on.
const CONTINUATION_WITHIN: f64 = 1.05;

fn end_heading(l: &Lane) -> Point2 {
    let c = &l.centre;
    (c[c.len() - 1] - c[c.len() - 2]).unit()
}

fn start_heading(l: &Lane) -> Point2 {
    (l.centre[1] - l.centre[0]).unit()
}

/// The angle (radians, left positive) from the end of `from` to the start of `to`.
fn turn_angle(from: &Lane, to: &Lane) -> f64 {
    geometry::signed_angle(end_heading(from), start_heading(to))
}

/// The movement classes a `turn:lanes` entry allows (`none` and empty mean straight on).
fn allowed(entry: &str) -> BTreeSet<u8> {
    let mut set = BTreeSet::new();
    for part in entry.split(';').map(str::trim) {
        match part {
            "left" | "slight_left" | "sharp_left" => drop(set.insert(2)),
            "right" | "slight_right" | "sharp_right" => drop(set.insert(0)),
            "through" | "" | "none" | "merge_to_left" | "merge_to_right" => drop(set.insert(1)),
            "reverse" => {}
            _ => drop(set.insert(1)),
        }
    }
    set
}

fn class_code(t: Turn) -> u8 {
    match t {
        Turn::Right => 0,
        Turn::Straight => 1,
        Turn::Left | Turn::UTurn => 2,
    }
}

pub fn run(cx: &mut Context, b: &mut Built) -> Result<(), BuildError> {
    let restrictions = super::restrictions::by_junction(&b.graph, &mut cx.diagnostics);
    let mut applied = BTreeSet::new();
    let net = &mut b.network;
    let side = net.driving_side;
    let mut ilanes = Vec::new();
    let mut connectors = BTreeSet::new();
    let mut incoming: Vec<Vec<LaneId>> = vec![Vec::new(); net.intersections.len()];
    let mut outgoing: Vec<Vec<LaneId>> = vec![Vec::new(); net.intersections.len()];
    // Sidewalks are joined by the Intersections' walking areas, not by I_Lanes; cycle lanes are
    // joined like the carriageway's lanes.
    for l in net.lanes.iter().filter(|l| l.kind.is_vehicle_way()) {
        if let Some(i) = l.to {
            incoming[i.index()].push(l.id);
        }
        if let Some(i) = l.from {
            outgoing[i.index()].push(l.id);
        }
    }
    for inter in 0..net.intersections.len() {
        let lane = |id: LaneId| &net.lanes[id];
        // Group by road (a leg), lanes ordered from the kerb.
        let group = |ids: &[LaneId]| -> BTreeMap<RoadId, Vec<LaneId>> {
            let mut g: BTreeMap<RoadId, Vec<LaneId>> = BTreeMap::new();
            for &id in ids {
                g.entry(lane(id).road).or_default().push(id);
            }
            for v in g.values_mut() {
                v.sort_by_key(|id| lane(*id).index_from_kerb);
            }
            g
        };
        let (ins, outs) = (group(&incoming[inter]), group(&outgoing[inter]));
        // The movements the turn restrictions here forbid: no I_Lane for them, and none of the
        // fallbacks below may make one.
        let forbidden = match restrictions.get(&net.intersections[inter].junction) {
            Some(here) => {
                let leg = |(road, lanes): (&RoadId, &Vec<LaneId>), arriving: bool| {
                    let r = &net.roads[*road];
                    // Arriving forward (or leaving backward), a lane is at its road's end.
                    let at_end = lane(lanes[0]).forward == arriving;
                    super::restrictions::LegEnd {
                        road: *road,
                        way: r.way_id,
                        node: if at_end { r.end_node } else { r.start_node },
                    }
                };
                let in_legs: Vec<_> = ins.iter().map(|l| leg(l, true)).collect();
                let out_legs: Vec<_> = outs.iter().map(|l| leg(l, false)).collect();
                let (forbidden, ids) = super::restrictions::forbidden_at(
                    &b.graph,
                    here,
                    &net.intersections[inter],
                    &in_legs,
                    &out_legs,
                    &mut cx.diagnostics,
                );
                applied.extend(ids);
                forbidden
            }
            None => Vec::new(),
        };
        net.intersections[inter].forbidden = forbidden;
        let here = &net.intersections[inter];
        // Whom the restrictions forbid a movement.
        let denied = |from: RoadId, to: RoadId| here.forbidden_to(from, to);
        // A leg may be entered from another if some lane arriving by it admits someone the
        // restrictions let through.
        let allowed_move = |from: RoadId, to: RoadId| {
            let deny = denied(from, to);
            ins[&from]
                .iter()
                .any(|l| !lane(*l).allowed.without(deny).is_empty())
        };
        // The movement from each incoming leg to each outgoing leg, decided once per leg pair so
        // that every I_Lane of it is labelled alike and lanes are paired for it consistently.
        let mut leg_turn: BTreeMap<(RoadId, RoadId), Turn> = BTreeMap::new();
        let mut pairs: BTreeMap<(LaneId, LaneId), Turn> = BTreeMap::new();
        for (in_road, in_lanes) in &ins {
            // Targets: every other leg with outgoing lanes, ordered from the sharpest right turn.
            // The movement is filled in by `relabel`, from the targets' angles to each other.
            let mut targets: Vec<(f64, Turn, &Vec<LaneId>, RoadId)> = outs
                .iter()
                .filter(|(r, _)| *r != in_road && allowed_move(*in_road, **r))
                .map(|(r, v)| {
                    (
                        turn_angle(lane(in_lanes[0]), lane(v[0])),
                        Turn::Straight,
                        v,
                        *r,
                    )
                })
                .collect();
            targets.sort_by(|a, b| a.0.total_cmp(&b.0));
            relabel(&mut targets);
            for t in &targets {
                leg_turn.insert((*in_road, t.3), t.1);
            }
            // Lanes that admit the same road users are paired among themselves, each group
            // with the outgoing lanes that suit it best ([`suited`]): a bus lane continues into
            // the bus lane beyond, the general lanes into the general lanes.
            for group in groups(in_lanes, &lane) {
                let n = group.len();
                let tagged = group.iter().all(|id| lane(*id).turns.is_some());
                for (_, turn, out_lanes, out_road) in &targets {
                    let modes = lane(group[0]).allowed.without(denied(*in_road, *out_road));
                    if modes.is_empty() {
                        continue;
                    }
                    let out_lanes = suited(out_lanes, modes, &lane);
                    if out_lanes.is_empty() {
                        continue;
                    }
                    let p = out_lanes.len();
                    let code = class_code(*turn);
                    let mut from: Vec<usize> = if tagged {
                        (0..n)
                            .filter(|&k| {
                                allowed(lane(group[k]).turns.as_deref().unwrap_or(""))
                                    .contains(&code)
                            })
                            .collect()
                    } else {
                        Vec::new()
                    };
                    // Lanes are numbered from the kerb: the kerb-side turn (right under
                    // right-hand traffic) leaves from lane 0 into lane 0, the turn across the
                    // oncoming traffic (and a U-turn) from the innermost lane into the innermost.
                    let kerb_side = *turn == side.kerb_turn();
                    if from.is_empty() {
                        from = match turn {
                            Turn::Straight => (0..n).collect(),
                            _ if kerb_side => vec![0],
                            _ => vec![n - 1],
                        };
                    }
                    let m = from.len();
                    for (rank, &k) in from.iter().enumerate() {
                        let target = match turn {
                            Turn::Straight => (rank * p / m).min(p - 1),
                            _ if kerb_side => rank.min(p - 1),
                            _ => p.saturating_sub(m - rank).min(p - 1),
                        };
                        pairs.insert((group[k], out_lanes[target]), *turn);
                    }
                    // Straight on into more lanes than arrive: the lanes fan out, so that every
                    // lane of the way on can be reached from the lanes before it (a road
                    // widening from one lane to two must not leave traffic in a lane that only
                    // turns).
                    if *turn == Turn::Straight && p > m {
                        for (q, out) in out_lanes.iter().enumerate() {
                            pairs.insert((group[from[q * m / p]], *out), *turn);
                        }
                    }
                }
            }
            // An incoming lane no rule served takes the straightest target it may enter.
            for (k, id) in in_lanes.iter().enumerate() {
                if pairs.keys().any(|(f, _)| f == id) {
                    continue;
                }
                let modes = lane(*id).allowed;
                let best = targets
                    .iter()
                    .map(|(a, turn, v, r)| {
                        (
                            a,
                            turn,
                            suited(v, modes.without(denied(*in_road, *r)), &lane),
                        )
                    })
                    .filter(|(_, _, v)| !v.is_empty())
                    .min_by(|a, b| a.0.abs().total_cmp(&b.0.abs()));
                if let Some((_, turn, best)) = best {
                    let n = in_lanes.len();
                    pairs.insert((*id, best[(k * best.len() / n).min(best.len() - 1)]), *turn);
                }
            }
        }
        // An outgoing lane nobody reaches takes the straightest incoming leg's nearest lane that
        // shares a road user with it.
        for (out_road, out_lanes) in &outs {
            for (q, id) in out_lanes.iter().enumerate() {
                if pairs.keys().any(|(_, t)| t == id) {
                    continue;
                }
                let modes = lane(*id).allowed;
                let best = ins
                    .iter()
                    .filter(|(r, _)| *r != out_road && allowed_move(**r, *out_road))
                    .map(|(r, v)| (r, suited(v, modes.without(denied(*r, *out_road)), &lane)))
                    .filter(|(_, v)| !v.is_empty())
                    .map(|(r, v)| (turn_angle(lane(v[0]), lane(*id)).abs(), r, v))
                    .min_by(|a, b| a.0.total_cmp(&b.0));
                if let Some((_, r, v)) = best {
                    let turn = leg_turn[&(*r, *out_road)];
                    pairs.insert(
                        (v[(q * v.len() / out_lanes.len()).min(v.len() - 1)], *id),
                        turn,
                    );
                }
            }
        }
        for ((f, t), turn) in pairs {
            let (lf, lt) = (lane(f), lane(t));
            let modes = lf
                .allowed
                .intersection(lt.allowed)
                .without(denied(lf.road, lt.road));
            if modes.is_empty() {
                continue;
            }
            let control = controls(lf, lt, turn);
            let centre = bezier::sample(&control, 1.0);
            let length = polyline::length(&centre);
            let id = ILaneId::new(ilanes.len());
            connectors.insert((inter, lf.link, lt.link));
            ilanes.push(ILane {
                id,
                intersection: roadgen_ir::IntersectionId::new(inter),
                from: f,
                to: t,
                turn,
                allowed: modes,
                control,
                centre,
                length,
            });
        }
    }
    // A restriction whose via lies on no Intersection (a dead end, say) would be lost unseen.
    let at_intersections: BTreeSet<_> = net.intersections.iter().map(|i| i.junction).collect();
    for list in restrictions
        .iter()
        .filter(|(j, _)| !at_intersections.contains(*j))
        .map(|(_, l)| l)
    {
        for r in list {
            cx.diagnostics.warn(
                &super::restrictions::skipped("its via is on no junction of two or more legs"),
                || format!("relation {}", r.id),
            );
        }
    }
    cx.stats.turn_restrictions_applied = applied.len() as u64;
    for il in &ilanes {
        net.intersections[il.intersection].ilanes.push(il.id);
    }
    net.connectors = connectors
        .into_iter()
        .map(|(i, from, to)| Connector {
            intersection: roadgen_ir::IntersectionId::new(i),
            from,
            to,
        })
        .collect();
    net.ilanes = ilanes;
    Ok(())
}

/// The lanes of a leg (ordered from the kerb) in groups that admit the same road users, in the
/// order of their first lane.
fn groups<'a>(lanes: &[LaneId], lane: &impl Fn(LaneId) -> &'a Lane) -> Vec<Vec<LaneId>> {
    let mut groups: Vec<Vec<LaneId>> = Vec::new();
    for &id in lanes {
        match groups
            .iter_mut()
            .find(|g| lane(g[0]).allowed == lane(id).allowed)
        {
            Some(g) => g.push(id),
            None => groups.push(vec![id]),
        }
    }
    groups
}

/// The outgoing lanes (ordered from the kerb) a group of lanes admitting `modes` continues into:
/// those admitting the same road users, else those admitting all of them and more (a bus lane
/// into a street without one), else those admitting some of them (a street into a busway).
fn suited<'a>(lanes: &[LaneId], modes: Modes, lane: &impl Fn(LaneId) -> &'a Lane) -> Vec<LaneId> {
    let tiers: [&dyn Fn(Modes) -> bool; 3] =
        [&|m| m == modes, &|m| m.intersection(modes) == modes, &|m| {
            !m.intersection(modes).is_empty()
        }];
    for fits in tiers {
        let v: Vec<LaneId> = lanes
            .iter()
            .copied()
            .filter(|id| fits(lane(*id).allowed))
            .collect();
        if !v.is_empty() {
            return v;
        }
    }
    Vec::new()
}

/// Leg movements relative to each other (targets sorted from the sharpest right): the straightest
/// target within `CONTINUATION_WITHIN` of straight ahead is the way on, targets right of it are
/// right turns and left of it left turns, however the road bends. Without such a target (the stem
/// of a T) each is right or left by its own angle.
fn relabel<L, R>(targets: &mut [(f64, Turn, L, R)]) {
    let on = (0..targets.len())
        .filter(|&i| targets[i].0.abs() < CONTINUATION_WITHIN)
        .min_by(|&i, &j| targets[i].0.abs().total_cmp(&targets[j].0.abs()));
    for (i, t) in targets.iter_mut().enumerate() {
        t.1 = match on {
            Some(s) if i == s => Turn::Straight,
            Some(s) if i < s => Turn::Right,
            Some(_) => Turn::Left,
            None if t.0 < 0.0 => Turn::Right,
            None => Turn::Left,
        };
    }
}

/// Bezier control points: handles along the lanes' headings, a third of the chord for straight
/// movements and more for turns (0.55 of the chord approximates a quarter circle).
fn controls(from: &Lane, to: &Lane, turn: Turn) -> [Point2; 4] {
    let p0 = *from.centre.last().expect("lane");
    let p3 = to.centre[0];
    let chord = p0.distance(p3);
    let k = if turn == Turn::Straight {
        1.0 / 3.0
    } else {
        0.39
    };
    let h = chord * k;
    [
        p0,
        p0 + end_heading(from) * h,
        p3 - start_heading(to) * h,
        p3,
    ]
}
