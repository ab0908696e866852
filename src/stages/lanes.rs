//! Stage `lanes`: L_Lanes inside each Link, from the lane counts per direction, the sidewalks
//! at the surface's edges and the cycle lanes inside them (index 0 of the direction whose kerb they are at: a one-way road's far
//! sidewalk is the only lane of its other direction, as SUMO models it, whose pedestrians walk the
//! first sidewalk of an edge only). The carriageway between them is divided evenly: under right-hand
//! traffic forward lanes fill it from the right edge and backward lanes from the left edge
//! (left-hand traffic mirrors it), so on two-way roads the divider is the Seg_Axis when both
//! directions have as many lanes. Lanes are numbered from the kerb and carry who may use them (the
//! road's lane uses, [`crate::access`]). Lane centre lines are offsets of the Seg_Axis.

use super::ends::seg_end_point;
use super::{Built, Context};
use crate::BuildError;
use crate::geometry::offset;
use roadgen_ir::{DrivingSide, Lane, LaneId, LaneKind, LaneUse, Side};

/// Speed limit written on sidewalks (km/h): 2.78 m/s, as netconvert writes it, above any
/// pedestrian's pace (SUMO's pedestrians walk at most as fast as their lane allows).
const WALKING_SPEED_KMH: f64 = 10.0;

/// What one lane carries, beside its place.
#[derive(Clone)]
struct LaneSpec {
    turns: Option<String>,
    uses: LaneUse,
    speed: f64,
    kind: LaneKind,
}

pub fn run(_: &mut Context, b: &mut Built) -> Result<(), BuildError> {
    let net = &mut b.network;
    let side = net.driving_side;
    let mut lanes = Vec::new();
    for r in &net.roads {
        let a = &r.attrs;
        let (f, bw) = (a.lanes_forward, a.lanes_backward);
        let half = a.width / 2.0;
        let cycle = |c: Option<roadgen_ir::CycleWay>| c.map_or(0.0, |c| c.width);
        let (cycle_left, cycle_right) = (cycle(a.cycle_left), cycle(a.cycle_right));
        // The lanes for motor traffic between the sidewalks and cycle lanes (offsets from the
        // axis, left positive).
        let (right_edge, left_edge) = (
            -half + a.sidewalk_right + cycle_right,
            half - a.sidewalk_left - cycle_left,
        );
        let lw = (left_edge - right_edge) / f64::from(f + bw);
        // turn:lanes, the lane uses and the lanes' speeds list lanes left to right; ours are
        // numbered from the kerb.
        let turns = |tag: &Option<String>, count: u8| {
            let list: Vec<Option<String>> = tag.as_deref().map_or_else(Vec::new, |t| {
                t.split('|').map(|s| Some(s.trim().to_owned())).collect()
            });
            from_kerb(&list, count, None, side)
        };
        let fwd_turns = turns(&a.turn_lanes_forward, f);
        let bwd_turns = turns(&a.turn_lanes_backward, bw);
        let fwd_uses = from_kerb(&a.lane_use_forward, f, LaneUse::OPEN, side);
        let bwd_uses = from_kerb(&a.lane_use_backward, bw, LaneUse::OPEN, side);
        let fwd_speeds = from_kerb(&a.lane_speed_forward, f, a.speed_kmh, side);
        let bwd_speeds = from_kerb(&a.lane_speed_backward, bw, a.speed_kmh, side);
        // The forward direction's kerb: the right edge under right-hand traffic.
        let right_kerb = side == DrivingSide::Right;
        let (fwd_kerb, fwd_far) = if right_kerb {
            (a.sidewalk_right, a.sidewalk_left)
        } else {
            (a.sidewalk_left, a.sidewalk_right)
        };
        let (fwd_cycle, bwd_cycle) = if right_kerb {
            (a.cycle_right, a.cycle_left)
        } else {
            (a.cycle_left, a.cycle_right)
        };
        let mut add = |forward: bool, index: u8, off: f64, width: f64, lane: LaneSpec| {
            let mut centre: Vec<_> = offset::offset(&r.seg_axis, off)
                .into_iter()
                .map(|o| o.p)
                .collect();
            // Exact ends on the cut lines (as the Links' and Intersections' cut points are
            // computed), as the I_Lanes will be built on them.
            let last = centre.len() - 1;
            centre[0] = seg_end_point(r, false, off);
            centre[last] = seg_end_point(r, true, off);
            let (from, to) = if forward {
                (r.start, r.end)
            } else {
                (r.end, r.start)
            };
            if !forward {
                centre.reverse();
            }
            // A lane on the axis (the one lane of a one-way road) is its direction's.
            let half_of = if off < 0.0 {
                Side::Right
            } else if off > 0.0 {
                Side::Left
            } else if forward {
                side.forward_side()
            } else {
                side.forward_side().other()
            };
            let link = if half_of == Side::Left {
                r.left_link
            } else {
                r.right_link
            };
            let id = LaneId::new(lanes.len());
            lanes.push(Lane {
                id,
                road: r.id,
                link,
                forward,
                index_from_kerb: index,
                offset: off,
                width,
                centre,
                from,
                to,
                turns: lane.turns,
                allowed: lane.uses.allowed,
                destination_only: lane.uses.destination_only,
                speed_kmh: lane.speed,
                kind: lane.kind,
                heights: None,
            });
            net.links[link].lanes.push(id);
        };
        // Sidewalk centres: at the kerb of each direction.
        let sidewalk = |kerb_of_forward: bool, width: f64| {
            let at_right = kerb_of_forward == right_kerb;
            if at_right {
                -half + width / 2.0
            } else {
                half - width / 2.0
            }
        };
        let walk = LaneSpec {
            turns: None,
            uses: roadgen_ir::LaneUse {
                allowed: roadgen_ir::Modes::of(roadgen_ir::Mode::Pedestrian),
                destination_only: roadgen_ir::Modes::NONE,
            },
            speed: WALKING_SPEED_KMH,
            kind: if a.verges {
                LaneKind::Verge
            } else {
                LaneKind::Sidewalk
            },
        };
        for (forward, count, turn_list, use_list, speed_list) in [
            (true, f, fwd_turns, fwd_uses, fwd_speeds),
            (false, bw, bwd_turns, bwd_uses, bwd_speeds),
        ] {
            let kerb = if forward { fwd_kerb } else { fwd_far };
            let mut shift = u8::from(kerb > 0.0);
            if shift == 1 {
                add(forward, 0, sidewalk(forward, kerb), kerb, walk.clone());
            }
            // The cycle lane inside the sidewalk.
            if let Some(c) = if forward { fwd_cycle } else { bwd_cycle } {
                let centre = sidewalk(forward, 2.0 * kerb + c.width);
                let lane = LaneSpec {
                    turns: None,
                    uses: roadgen_ir::LaneUse {
                        allowed: roadgen_ir::Modes::of(roadgen_ir::Mode::Bicycle),
                        destination_only: roadgen_ir::Modes::NONE,
                    },
                    speed: a.speed_kmh,
                    kind: if c.track {
                        LaneKind::CycleTrack
                    } else {
                        LaneKind::CycleLane
                    },
                };
                add(forward, shift, centre, c.width, lane);
                shift += 1;
            }
            for k in 0..count {
                // From the direction's kerb edge: the right edge forward under right-hand
                // traffic, the left backward; mirrored on the left.
                let from_right = forward == right_kerb;
                let off = if from_right {
                    right_edge + (f64::from(k) + 0.5) * lw
                } else {
                    left_edge - (f64::from(k) + 0.5) * lw
                };
                let lane = LaneSpec {
                    turns: turn_list[k as usize].clone(),
                    uses: use_list[k as usize],
                    speed: speed_list[k as usize],
                    kind: LaneKind::Traffic,
                };
                add(forward, k + shift, off, lw, lane);
            }
        }
    }
    net.lanes = lanes;
    Ok(())
}

/// A list of `count` per-lane values given left to right, in the kerb's order (reversed under
/// right-hand traffic); `default` for every lane when the list does not have one per lane.
fn from_kerb<T: Clone>(list: &[T], count: u8, default: T, side: DrivingSide) -> Vec<T> {
    let mut out = if list.len() == count as usize {
        list.to_vec()
    } else {
        vec![default; count as usize]
    };
    if side == DrivingSide::Right {
        out.reverse();
    }
    out
}
