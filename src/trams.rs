//! Tram tracks in the street (with `--classes tram`): a road way that carries rails, tagged
//! `railway=tram` on the road itself or `embedded_rails=tram` as OSM's tram mapping guide
//! prefers, has them in the innermost lane of each direction, which then admits trams too.
//! Tracks on their own alignment are `railway=tram` ways of their own, built as the typemap's
//! `tram` class.

use crate::tags::Way;
use roadgen_ir::{DrivingSide, Mode, RoadAttrs};

/// Whether a road way carries tram rails on its carriageway.
pub fn has_rails(way: &Way) -> bool {
    let listed = |key: &str| {
        way.tags
            .get(key)
            .is_some_and(|v| v.split(';').any(|r| r.trim() == "tram"))
    };
    way.class != "tram" && (listed("railway") || listed("embedded_rails"))
}

/// Lets trams use the innermost lane of each direction of `attrs` (the road of `way`).
pub fn embed(attrs: &mut RoadAttrs, way: &Way, side: DrivingSide) {
    if !has_rails(way) {
        return;
    }
    // The lists run left to right looking along their direction: the innermost lane is the
    // first under right-hand traffic, the last under left-hand.
    for uses in [&mut attrs.lane_use_forward, &mut attrs.lane_use_backward] {
        let inner = match side {
            DrivingSide::Right => uses.first_mut(),
            DrivingSide::Left => uses.last_mut(),
        };
        if let Some(u) = inner {
            u.allowed = u.allowed.with(Mode::Tram, true);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use roadgen_ir::Diagnostics;

    fn tram_lanes(tags: &[(&str, &str)], side: DrivingSide) -> (Vec<bool>, Vec<bool>) {
        crate::tags::with_residential_way(tags, false, |way| {
            let mut attrs = crate::tags::road_attrs(
                way,
                &crate::typemap::Typemap::built_in(),
                side,
                &mut Diagnostics::default(),
            );
            embed(&mut attrs, way, side);
            let trams = |u: &Vec<roadgen_ir::LaneUse>| {
                u.iter().map(|u| u.allowed.contains(Mode::Tram)).collect()
            };
            (
                trams(&attrs.lane_use_forward),
                trams(&attrs.lane_use_backward),
            )
        })
    }

    #[test]
    fn rails_in_the_street_are_in_its_innermost_lanes() {
        let two_each = [("lanes", "4"), ("embedded_rails", "tram")];
        assert_eq!(
            tram_lanes(&two_each, DrivingSide::Right),
            (vec![true, false], vec![true, false])
        );
        assert_eq!(
            tram_lanes(&two_each, DrivingSide::Left),
            (vec![false, true], vec![false, true])
        );
        assert_eq!(
            tram_lanes(&[("railway", "tram")], DrivingSide::Right),
            (vec![true], vec![true])
        );
        assert_eq!(
            tram_lanes(&[("embedded_rails", "rail")], DrivingSide::Right),
            (vec![false], vec![false])
        );
    }
}
