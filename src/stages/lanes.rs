//! Stage `lanes`: L_Lanes inside each Link, from the lane counts per direction. The carriageway is
//! divided evenly: forward lanes fill it from the right edge, backward lanes from the left edge
//! (right-hand traffic), so on two-way roads the divider is the Seg_Axis when both directions have
//! as many lanes. Lane centre lines are offsets of the Seg_Axis.

use super::ends::seg_end_point;
use super::{Built, Context};
use crate::BuildError;
use crate::geometry::offset;
use roadgen_ir::{Lane, LaneId, Side};

pub fn run(_: &mut Context, b: &mut Built) -> Result<(), BuildError> {
    let net = &mut b.network;
    let mut lanes = Vec::new();
    for r in &net.roads {
        let a = &r.attrs;
        let (f, bw) = (a.lanes_forward, a.lanes_backward);
        let lw = a.width / f64::from(f + bw);
        let half = a.width / 2.0;
        let turns = |tag: &Option<String>, count: u8| -> Vec<Option<String>> {
            // turn:lanes lists lanes left to right; ours are numbered from the right.
            match tag {
                Some(t) if t.split('|').count() == count as usize => t
                    .split('|')
                    .rev()
                    .map(|s| Some(s.trim().to_owned()))
                    .collect(),
                _ => vec![None; count as usize],
            }
        };
        let fwd_turns = turns(&a.turn_lanes_forward, f);
        let bwd_turns = turns(&a.turn_lanes_backward, bw);
        for (forward, count, turn_list) in [(true, f, fwd_turns), (false, bw, bwd_turns)] {
            for k in 0..count {
                let off = if forward {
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
                let side = if off < 0.0 || (off == 0.0 && forward) {
                    Side::Right
                } else {
                    Side::Left
                };
                let link = if side == Side::Left {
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
                    index_from_right: k,
                    offset: off,
                    width: lw,
                    centre,
                    from,
                    to,
                    turns: turn_list[k as usize].clone(),
                    heights: None,
                });
                net.links[link].lanes.push(id);
            }
        }
    }
    net.lanes = lanes;
    Ok(())
}
