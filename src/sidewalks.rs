//! Sidewalks beside a road's carriageway (`--sidewalks`): which sides and how wide, from OSM's
//! `sidewalk`, `sidewalk:both|left|right` and `sidewalk[:side]:width` tags, else the typemap's
//! guess for the class on roads of 50 km/h or less (netconvert's `--sidewalks.guess` keeps to
//! that speed too). `separate` means a footway mapped on its own: no sidewalk here, so it is not
//! there twice. Where a road has a sidewalk, its carriageway is closed to pedestrians. A road with
//! none that pedestrians may walk gets verges instead (the typemap's `verge_width`, 0 for classes
//! where they share the carriageway): on rural roads they walk beside the traffic, and a simulator
//! that put them in a lane would have its cars crawl behind them.

use crate::tag_values::parse_width;
use crate::tags::Way;
use roadgen_ir::{Diagnostics, Mode, RoadAttrs};

/// Guessed sidewalks only on roads this slow (km/h): faster ones are rural roads or arterials.
const GUESS_MAX_SPEED: f64 = 50.0;

/// Widens `attrs` (the road of `way`, already in its forward direction) by its sidewalks.
pub fn add(attrs: &mut RoadAttrs, way: &Way, diag: &mut Diagnostics) {
    let (left, right) = sides(way, attrs.speed_kmh, diag);
    let walked = attrs
        .lane_use_forward
        .iter()
        .chain(&attrs.lane_use_backward)
        .any(|u| u.allowed.contains(Mode::Pedestrian));
    let separate = way
        .tags
        .iter()
        .any(|(k, v)| k.starts_with("sidewalk") && v == "separate");
    if !left && !right && walked && !separate && way.spec.verge_width > 0.0 {
        // No sidewalk: pedestrians walk the verges, beside the traffic.
        let verge = way.spec.verge_width;
        (attrs.sidewalk_left, attrs.sidewalk_right, attrs.verges) = (verge, verge, true);
        attrs.width += 2.0 * verge;
        close_carriageway(attrs);
        return;
    }
    let mut width = |on: bool, side: &str| -> f64 {
        if !on {
            return 0.0;
        }
        let keys = [
            format!("sidewalk:{side}:width"),
            "sidewalk:both:width".to_owned(),
            "sidewalk:width".to_owned(),
        ];
        for key in &keys {
            if let Some(v) = way.tags.get(key) {
                match parse_width(v) {
                    Some(w) if w > 0.0 => return w,
                    _ => diag.warn("unreadable sidewalk width (the typemap's used)", || {
                        format!("way {}: {key}={v}", way.id)
                    }),
                }
            }
        }
        way.spec.sidewalk_width
    };
    let (left, right) = (width(left, "left"), width(right, "right"));
    // Tags name the sides of the way as drawn; a reversed way's left is its forward right.
    (attrs.sidewalk_left, attrs.sidewalk_right) = if way.reversed {
        (right, left)
    } else {
        (left, right)
    };
    attrs.width += attrs.sidewalk_left + attrs.sidewalk_right;
    if left > 0.0 || right > 0.0 {
        close_carriageway(attrs);
    }
}

/// Pedestrians off the carriageway (they have their walkways), unless it is theirs alone.
fn close_carriageway(attrs: &mut RoadAttrs) {
    for u in attrs
        .lane_use_forward
        .iter_mut()
        .chain(attrs.lane_use_backward.iter_mut())
    {
        let without = u.allowed.with(Mode::Pedestrian, false);
        if !without.is_empty() {
            u.allowed = without;
            u.destination_only = u.destination_only.intersection(without);
        }
    }
}

/// Whether the way as drawn has a sidewalk on its left and on its right.
fn sides(way: &Way, speed: f64, diag: &mut Diagnostics) -> (bool, bool) {
    let value = |key: &str| way.tags.get(key).map(|v| v.trim());
    let mut unreadable = |key: &str, v: &str| {
        diag.warn("unreadable sidewalk tag (ignored)", || {
            format!("way {}: {key}={v}", way.id)
        })
    };
    let tagged = [
        "sidewalk",
        "sidewalk:both",
        "sidewalk:left",
        "sidewalk:right",
    ]
    .iter()
    .any(|k| way.tags.contains_key(*k));
    let guess = !tagged && way.spec.sidewalks && speed <= GUESS_MAX_SPEED;
    let (mut left, mut right) = (guess, guess);
    match value("sidewalk") {
        Some("both" | "yes") => (left, right) = (true, true),
        Some("left") => (left, right) = (true, false),
        Some("right") => (left, right) = (false, true),
        Some("no" | "none" | "separate") => (left, right) = (false, false),
        Some(v) => unreadable("sidewalk", v),
        None => {}
    }
    let mut one = |key: &str, slot: &mut bool| match value(key) {
        Some("yes") => *slot = true,
        Some("no" | "separate") => *slot = false,
        Some(v) => unreadable(key, v),
        None => {}
    };
    let mut both = left && right;
    one("sidewalk:both", &mut both);
    if way.tags.contains_key("sidewalk:both") {
        (left, right) = (both, both);
    }
    one("sidewalk:left", &mut left);
    one("sidewalk:right", &mut right);
    (left, right)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sides_of(tags: &[(&str, &str)], speed: f64) -> (bool, bool) {
        crate::tags::with_residential_way(tags, false, |way| {
            sides(way, speed, &mut Diagnostics::default())
        })
    }

    #[test]
    fn tags_decide_the_sides_and_the_class_guesses_the_rest() {
        assert_eq!(sides_of(&[], 50.0), (true, true));
        assert_eq!(sides_of(&[], 60.0), (false, false));
        assert_eq!(sides_of(&[("sidewalk", "left")], 90.0), (true, false));
        assert_eq!(sides_of(&[("sidewalk", "separate")], 30.0), (false, false));
        assert_eq!(sides_of(&[("sidewalk:right", "yes")], 30.0), (false, true));
        assert_eq!(
            sides_of(&[("sidewalk:both", "yes"), ("sidewalk:left", "no")], 30.0),
            (false, true)
        );
        assert_eq!(
            sides_of(
                &[("sidewalk", "both"), ("sidewalk:right", "separate")],
                30.0
            ),
            (true, false)
        );
    }
}
