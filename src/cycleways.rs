//! Cycle lanes and tracks beside a road's carriageway (`--cycleways`), from OSM's `cycleway=*`,
//! `cycleway:both|left|right=*`, `cycleway[:side]:oneway` and `cycleway[:side]:width` tags, as
//! the OSM wiki's Bicycle page describes them; and with `--cycleways guess`, painted lanes on
//! roads with none mapped of the typemap's `cycle_lanes` classes in netconvert's `--bikelanes.guess`
//! speed range. That guess widens roads that have no such lane, so it is asked for, not a
//! default: it is for simulations where bicycles would otherwise hold up the cars behind them
//! (a simulator without sublanes cannot overtake them within a lane).
//!
//! The lane model has every lane of a side run with that side's traffic; so does a cycle lane,
//! at the kerb of its direction, inside the sidewalk. On a one-way road, a lane with the traffic
//! goes to the traffic's kerb and a contraflow lane (`opposite_lane`, `:oneway=-1`) to the other
//! side, whichever side it is tagged on; a lane that fits neither (two on one side, a two-way
//! track) is kept as the nearest it can be and counted. `shared_lane`, `share_busway`,
//! `shoulder`, `no` and `separate` are not lanes of their own: bicycles there share the
//! carriageway, or ride a cycleway mapped apart.

use crate::tag_values::parse_width;
use crate::tags::Way;
use roadgen_ir::{CycleWay, Diagnostics, DrivingSide, Mode, RoadAttrs};

/// Widths where none is tagged (metres): a painted lane as guidance recommends (1.5 m, e.g.
/// the UK's LTN 1/20 and Germany's ERA), a one-way track a little wider.
const LANE_WIDTH: f64 = 1.5;
const TRACK_WIDTH: f64 = 2.0;

/// Guessed lanes only on roads faster than this and up to `GUESS_MAX_SPEED` (km/h):
/// netconvert's `--bikelanes.guess` range (5.8 and 22.22 m/s). Slower streets are shared,
/// faster ones are roads cyclists keep off.
const GUESS_MIN_SPEED: f64 = 20.0;
const GUESS_MAX_SPEED: f64 = 80.0;

/// What a side's tags say.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Tagged {
    track: bool,
    /// Runs the way the way is drawn (else against it).
    along_drawing: bool,
    width: f64,
}

/// Adds the cycle lanes of `way` to `attrs` (its road, already in its forward direction),
/// widening it by them; `guess`: also where none is mapped and the class has them.
pub fn add(
    attrs: &mut RoadAttrs,
    way: &Way,
    side: DrivingSide,
    guess: bool,
    diag: &mut Diagnostics,
) {
    // One-way as drawn: oneway=yes (or implied) unreversed, oneway=-1 reversed.
    let oneway = attrs.oneway;
    let traffic_along_drawing = !way.reversed;
    let [left, right] = sides(way, oneway, traffic_along_drawing, side, diag);
    if left.is_none() && right.is_none() {
        if guess && guessed(attrs, way) {
            let lane = Some(CycleWay {
                width: LANE_WIDTH,
                track: false,
            });
            // Forward lanes keep to the right under right-hand traffic; a one-way road has
            // only those, so its one cycle lane is at that kerb.
            let right_forward = side == DrivingSide::Right;
            attrs.cycle_left = if oneway && right_forward { None } else { lane };
            attrs.cycle_right = if oneway && !right_forward { None } else { lane };
            attrs.width += attrs.cycle_width();
        }
        return;
    }
    // In the segment's frame (its forward direction): a reversed way's drawn left is its right.
    let (mut l, mut r) = if way.reversed {
        (right, left)
    } else {
        (left, right)
    };
    let forward = |t: &Tagged| t.along_drawing != way.reversed;
    // The direction each side's lanes run: forward on the right under right-hand traffic.
    let right_forward = side == DrivingSide::Right;
    let fits = |t: &Option<Tagged>, on_right: bool| {
        t.is_none_or(|t| forward(&t) == (on_right == right_forward))
    };
    if !fits(&l, false) || !fits(&r, true) {
        // Swap sides when that makes both fit (a one-way road's lane tagged on its far side).
        if fits(&r, false) && fits(&l, true) {
            (l, r) = (r, l);
        } else {
            diag.warn(
                "cycle lanes on one side in both directions (kept with that side's traffic)",
                || format!("way {}", way.id),
            );
        }
    }
    let cw = |t: Option<Tagged>| {
        t.map(|t| CycleWay {
            width: t.width,
            track: t.track,
        })
    };
    attrs.cycle_left = cw(l);
    attrs.cycle_right = cw(r);
    attrs.width += attrs.cycle_width();
}

/// Whether a road with no cycle lane mapped gets guessed ones: its class has them, bicycles may
/// ride it, it is in the speed range, and no tag says bicycles ride elsewhere or share the lane
/// on purpose (`shared_lane`, `share_busway`, `separate`, `bicycle=use_sidepath`). `cycleway=no`
/// does not stop the guess: it says no lane is painted, which is what the guess is for (as
/// netconvert's `--bikelanes.guess`, which goes by speed alone).
fn guessed(attrs: &RoadAttrs, way: &Way) -> bool {
    let ridden = attrs
        .lane_use_forward
        .iter()
        .chain(&attrs.lane_use_backward)
        .any(|u| u.allowed.contains(Mode::Bicycle));
    let elsewhere = [
        "cycleway",
        "cycleway:both",
        "cycleway:left",
        "cycleway:right",
    ]
    .iter()
    .filter_map(|k| way.tags.get(*k))
    .any(|v| matches!(v.trim(), "shared_lane" | "share_busway" | "separate"))
        || way.tags.get("bicycle").map(|v| v.trim()) == Some("use_sidepath");
    way.spec.cycle_lanes
        && ridden
        && !elsewhere
        && attrs.speed_kmh > GUESS_MIN_SPEED
        && attrs.speed_kmh <= GUESS_MAX_SPEED
}

/// The cycleways the tags put on the way's left and right as drawn.
fn sides(
    way: &Way,
    oneway: bool,
    traffic_along_drawing: bool,
    side: DrivingSide,
    diag: &mut Diagnostics,
) -> [Option<Tagged>; 2] {
    let value = |key: &str| way.tags.get(key).map(|v| v.trim());
    let width = |side_key: &str, track: bool, diag: &mut Diagnostics| -> f64 {
        for key in [
            format!("cycleway:{side_key}:width"),
            "cycleway:both:width".to_owned(),
            "cycleway:width".to_owned(),
        ] {
            if let Some(v) = way.tags.get(&key) {
                match parse_width(v) {
                    Some(w) if w > 0.0 => return w,
                    _ => diag.warn("unreadable cycleway width (the default used)", || {
                        format!("way {}: {key}={v}", way.id)
                    }),
                }
            }
        }
        if track { TRACK_WIDTH } else { LANE_WIDTH }
    };
    // lane / track, and whether it runs against the traffic (`opposite_*`), or None.
    let kind = |key: &str, diag: &mut Diagnostics| -> Option<(bool, bool)> {
        match value(key)? {
            "lane" => Some((false, false)),
            "track" => Some((true, false)),
            "opposite_lane" => Some((false, true)),
            "opposite_track" => Some((true, true)),
            "no"
            | "none"
            | "separate"
            | "shared_lane"
            | "share_busway"
            | "shoulder"
            | "opposite"
            | "opposite_share_busway"
            | "shared" => None,
            v => {
                diag.warn("unreadable cycleway tag (ignored)", || {
                    format!("way {}: {key}={v}", way.id)
                });
                None
            }
        }
    };
    // The drawn side traffic keeps to: the right as drawn under right-hand traffic.
    let kerb_is_right = (side == DrivingSide::Right) == traffic_along_drawing;
    let mut out: [Option<Tagged>; 2] = [None, None];
    if let Some((track, opposite)) = kind("cycleway", diag) {
        let mut on = |is_right: bool| {
            let w = width(if is_right { "right" } else { "left" }, track, diag);
            Tagged {
                track,
                along_drawing: if oneway {
                    traffic_along_drawing != opposite
                } else {
                    // Each side with its own traffic.
                    is_right == (side == DrivingSide::Right)
                },
                width: w,
            }
        };
        if oneway {
            // With the traffic at its kerb; against it on the other side.
            let is_right = kerb_is_right != opposite;
            out[usize::from(is_right)] = Some(on(is_right));
        } else {
            out = [Some(on(false)), Some(on(true))];
        }
    }
    for (slot, name) in [(0usize, "left"), (1, "right")] {
        let is_right = slot == 1;
        let own = kind(&format!("cycleway:{name}"), diag).or_else(|| kind("cycleway:both", diag));
        let Some((track, opposite)) = own else {
            continue;
        };
        let natural = if oneway {
            traffic_along_drawing
        } else {
            is_right == (side == DrivingSide::Right)
        };
        let along_drawing = match value(&format!("cycleway:{name}:oneway")) {
            Some("yes") => true,
            Some("-1") => false,
            Some("no") => {
                diag.warn(
                    "two-way cycle track (modelled one way, with its side)",
                    || format!("way {}", way.id),
                );
                natural != opposite
            }
            _ => natural != opposite,
        };
        let w = width(name, track, diag);
        out[slot] = Some(Tagged {
            track,
            along_drawing,
            width: w,
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A side's cycleway as (width, track).
    type Side = Option<(f64, bool)>;

    /// (left, right) in the segment's frame.
    fn lanes_of(tags: &[(&str, &str)], oneway: bool, reversed: bool) -> (Side, Side) {
        lanes_guessed(tags, oneway, reversed, false)
    }

    /// As `lanes_of`, with `--cycleways guess` when `guess`.
    fn lanes_guessed(
        tags: &[(&str, &str)],
        oneway: bool,
        reversed: bool,
        guess: bool,
    ) -> (Side, Side) {
        let attrs = crate::tags::with_residential_way(tags, reversed, |way| {
            let mut attrs = crate::tags::road_attrs(
                way,
                &crate::typemap::Typemap::built_in(),
                DrivingSide::Right,
                &mut Diagnostics::default(),
            );
            attrs.oneway = oneway;
            add(
                &mut attrs,
                way,
                DrivingSide::Right,
                guess,
                &mut Diagnostics::default(),
            );
            attrs
        });
        let pair = |c: Option<CycleWay>| c.map(|c| (c.width, c.track));
        (pair(attrs.cycle_left), pair(attrs.cycle_right))
    }

    #[test]
    fn tags_put_cycle_lanes_on_the_side_their_traffic_keeps_to() {
        let lane = Some((1.5, false));
        assert_eq!(
            lanes_of(&[("cycleway", "lane")], false, false),
            (lane, lane)
        );
        assert_eq!(lanes_of(&[], false, false), (None, None));
        assert_eq!(
            lanes_of(&[("cycleway:right", "track")], false, false),
            (None, Some((2.0, true)))
        );
        // One-way: with the traffic at its kerb, the contraflow lane on the other side.
        assert_eq!(lanes_of(&[("cycleway", "lane")], true, false), (None, lane));
        assert_eq!(
            lanes_of(&[("cycleway", "opposite_lane")], true, false),
            (lane, None)
        );
        // Tagged on the far side of a one-way road but running with it: at the kerb.
        assert_eq!(
            lanes_of(&[("cycleway:left", "lane")], true, false),
            (None, lane)
        );
        assert_eq!(
            lanes_of(
                &[("cycleway:left", "lane"), ("cycleway:left:oneway", "-1")],
                true,
                false
            ),
            (lane, None)
        );
        // A reversed way (oneway=-1) keeps its lane at the kerb of the traffic.
        assert_eq!(lanes_of(&[("cycleway", "lane")], true, true), (None, lane));
        assert_eq!(
            lanes_of(
                &[("cycleway", "lane"), ("cycleway:width", "1.2")],
                false,
                false
            ),
            (Some((1.2, false)), Some((1.2, false)))
        );
        assert_eq!(
            lanes_of(&[("cycleway", "shared_lane")], false, false),
            (None, None)
        );
    }

    #[test]
    fn guessed_lanes_go_where_no_tag_says_and_bicycles_ride() {
        let lane = Some((1.5, false));
        // The residential test way is 50 km/h: in the range.
        assert_eq!(lanes_guessed(&[], false, false, true), (lane, lane));
        assert_eq!(lanes_guessed(&[], false, false, false), (None, None));
        // One-way: one lane, at the traffic's kerb.
        assert_eq!(lanes_guessed(&[], true, false, true), (None, lane));
        // A tag that says bicycles share the lane or ride elsewhere wins over the guess; one
        // that says no lane is painted does not.
        for said in [
            ("cycleway", "separate"),
            ("cycleway:right", "shared_lane"),
            ("bicycle", "use_sidepath"),
        ] {
            assert_eq!(lanes_guessed(&[said], false, false, true), (None, None));
        }
        assert_eq!(
            lanes_guessed(&[("cycleway", "no")], false, false, true),
            (lane, lane)
        );
        // Where bicycles may not ride, or outside the speed range: none.
        assert_eq!(
            lanes_guessed(&[("bicycle", "no")], false, false, true),
            (None, None)
        );
        assert_eq!(
            lanes_guessed(&[("maxspeed", "20")], false, false, true),
            (None, None)
        );
        assert_eq!(
            lanes_guessed(&[("maxspeed", "90")], false, false, true),
            (None, None)
        );
        // Tagged lanes stay as tagged.
        assert_eq!(
            lanes_guessed(&[("cycleway:left", "lane")], false, false, true),
            (lane, None)
        );
    }
}
