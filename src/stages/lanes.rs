//! Stage `lanes`: L_Lanes inside each Link, from the lane counts per direction. The carriageway is
//! divided evenly: under right-hand traffic forward lanes fill it from the right edge and backward
//! lanes from the left edge (left-hand traffic mirrors it), so on two-way roads the divider is the
//! Seg_Axis when both directions have as many lanes. Lanes are numbered from the kerb and carry who may
//! use them (the road's lane uses, [`crate::access`]). Lane centre lines are offsets of the
//! Seg_Axis.

use super::ends::seg_end_point;
use super::{Built, Context};
use crate::BuildError;
use crate::geometry::offset;
use roadgen_ir::{DrivingSide, Lane, LaneId, LaneUse, Side};

pub fn run(_: &mut Context, b: &mut Built) -> Result<(), BuildError> {
    let net = &mut b.network;
    let side = net.driving_side;
    let mut lanes = Vec::new();
    for r in &net.roads {
        let a = &r.attrs;
        let (f, bw) = (a.lanes_forward, a.lanes_backward);
        let lw = a.width / f64::from(f + bw);
        let half = a.width / 2.0;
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
        for (forward, count, turn_list, use_list, speed_list) in [
            (true, f, fwd_turns, fwd_uses, fwd_speeds),
            (false, bw, bwd_turns, bwd_uses, bwd_speeds),
        ] {
            for k in 0..count {
                // From the right edge forward and the left edge backward, mirrored on the left.
                let off = side.sign()
                    * if forward {
                        -half + (f64::from(k) + 0.5) * lw
                    } else {
                        half - (f64::from(k) + 0.5) * lw
                    };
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
                    index_from_kerb: k,
                    offset: off,
                    width: lw,
                    centre,
                    from,
                    to,
                    turns: turn_list[k as usize].clone(),
                    allowed: use_list[k as usize].allowed,
                    destination_only: use_list[k as usize].destination_only,
                    speed_kmh: speed_list[k as usize],
                    heights: None,
                });
                net.links[link].lanes.push(id);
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
