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
        let turns = |tag: &Option<String>, count: u8| -> Vec<Option<String>> {
            // turn:lanes lists lanes left to right; ours are numbered from the kerb.
            match tag {
                Some(t) if t.split('|').count() == count as usize => {
                    let mut list: Vec<_> =
                        t.split('|').map(|s| Some(s.trim().to_owned())).collect();
                    if side == DrivingSide::Right {
                        list.reverse();
                    }
                    list
                }
                _ => vec![None; count as usize],
            }
        };
        let fwd_turns = turns(&a.turn_lanes_forward, f);
        let bwd_turns = turns(&a.turn_lanes_backward, bw);
        // Lane uses are listed left to right too.
        let uses = |list: &[LaneUse], count: u8| -> Vec<LaneUse> {
            let mut list = if list.len() == count as usize {
                list.to_vec()
            } else {
                vec![LaneUse::OPEN; count as usize]
            };
            if side == DrivingSide::Right {
                list.reverse();
            }
            list
        };
        let fwd_uses = uses(&a.lane_use_forward, f);
        let bwd_uses = uses(&a.lane_use_backward, bw);
        // And so are the lanes' speeds.
        let speeds = |list: &[f64], count: u8| -> Vec<f64> {
            let mut list = if list.len() == count as usize {
                list.to_vec()
            } else {
                vec![a.speed_kmh; count as usize]
            };
            if side == DrivingSide::Right {
                list.reverse();
            }
            list
        };
        let fwd_speeds = speeds(&a.lane_speed_forward, f);
        let bwd_speeds = speeds(&a.lane_speed_backward, bw);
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
