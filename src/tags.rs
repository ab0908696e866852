//! Road attributes from OSM tags, with the typemap filling what the tags leave out.

use crate::typemap::{ClassSpec, Typemap};
use roadgen_ir::{Diagnostics, DrivingSide, RoadAttrs, Tags};

/// Which way a road may be driven, relative to its node order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    Both,
    Forward,
    /// `oneway=-1`: against the node order; the way is reversed before it is split.
    Backward,
}

pub fn direction(tags: &Tags, spec: &ClassSpec) -> Direction {
    match tags.get("oneway").map(String::as_str) {
        Some("yes" | "true" | "1") => Direction::Forward,
        Some("-1" | "reverse") => Direction::Backward,
        Some("no" | "false" | "0") => Direction::Both,
        // reversible / alternating ways change direction over the day; both directions is the
        // closest static model.
        Some(_) => Direction::Both,
        None if spec.oneway || is_roundabout(tags) => Direction::Forward,
        None => Direction::Both,
    }
}

pub fn is_roundabout(tags: &Tags) -> bool {
    matches!(
        tags.get("junction").map(String::as_str),
        Some("roundabout" | "circular")
    )
}

fn flag(tags: &Tags, key: &str) -> bool {
    tags.get(key)
        .is_some_and(|v| !matches!(v.as_str(), "no" | "false" | "0"))
}

/// What [`road_attrs`] reads a way's tags with.
pub struct Way<'a> {
    pub id: i64,
    pub tags: &'a Tags,
    pub class: &'a str,
    pub spec: &'a ClassSpec,
    /// The way was reversed (`oneway=-1`), which also swaps its `:forward` and `:backward` tags.
    pub reversed: bool,
}

/// Road attributes for a way whose node order is already the forward direction (`oneway=-1` ways
/// reversed), under the network's rule of the road (which kerb a bus lane is at).
pub fn road_attrs(
    way: &Way,
    typemap: &Typemap,
    side: DrivingSide,
    diag: &mut Diagnostics,
) -> RoadAttrs {
    let &Way {
        id: way_id,
        tags,
        class,
        spec,
        reversed,
    } = way;
    let oneway = direction(tags, spec) != Direction::Both;
    let (fwd_key, bwd_key) = if reversed {
        ("backward", "forward")
    } else {
        ("forward", "backward")
    };
    let mut lanes_tag = |key: &str| -> Option<u8> {
        let v = tags.get(key)?;
        match parse_lanes(v) {
            Some(n) => Some(n),
            None => {
                diag.warn("unreadable lanes tag (typemap default used)", || {
                    format!("way {way_id}: {key}={v}")
                });
                None
            }
        }
    };
    let total = lanes_tag("lanes");
    let fwd = lanes_tag(&format!("lanes:{fwd_key}"));
    let bwd = lanes_tag(&format!("lanes:{bwd_key}"));
    let (lanes_forward, lanes_backward) = if oneway {
        (fwd.or(total).unwrap_or(spec.lanes), 0)
    } else {
        match (fwd, bwd, total) {
            (Some(f), Some(b), _) => (f, b),
            (Some(f), None, Some(t)) => (f, t.saturating_sub(f).max(1)),
            (None, Some(b), Some(t)) => (t.saturating_sub(b).max(1), b),
            (Some(f), None, None) => (f, spec.lanes),
            (None, Some(b), None) => (spec.lanes, b),
            // An odd total without a split: the extra lane goes forward, as netconvert does.
            (None, None, Some(t)) => (t.div_ceil(2).max(1), (t / 2).max(1)),
            (None, None, None) => (spec.lanes, spec.lanes),
        }
    };
    // Who may use each lane; bus lanes and lanes against a one-way road may add lanes.
    let uses = crate::access::road_use(
        &crate::access::Request {
            way_id,
            tags,
            class_allow: spec.allow,
            oneway,
            fwd_key,
            bwd_key,
            lanes_forward,
            lanes_backward,
            lanes_tagged: total.is_some() || fwd.is_some() || bwd.is_some(),
            side,
        },
        diag,
    );
    let (lanes_forward, lanes_backward) = (uses.forward.len() as u8, uses.backward.len() as u8);
    // A one-way road with a lane against it for some modes is two-way for them.
    let oneway = lanes_backward == 0;
    let lanes_total = f64::from(lanes_forward + lanes_backward);
    let width = match tags.get("width") {
        Some(w) => parse_width(w).unwrap_or_else(|| {
            diag.warn("unreadable width tag (lanes × lane width used)", || {
                format!("way {way_id}: width={w}")
            });
            lanes_total * spec.lane_width
        }),
        None => lanes_total * spec.lane_width,
    };
    let speed_kmh = match tags.get("maxspeed") {
        Some(v) => parse_maxspeed(v, typemap).unwrap_or_else(|| {
            diag.warn("unreadable maxspeed (typemap speed used)", || {
                format!("way {way_id}: maxspeed={v}")
            });
            spec.speed
        }),
        None => spec.speed,
    };
    let layer = match tags.get("layer") {
        Some(v) => match v.trim().parse::<i8>() {
            Ok(l) if (-5..=5).contains(&l) => l,
            _ => {
                diag.warn("unreadable layer (0 used)", || {
                    format!("way {way_id}: layer={v}")
                });
                0
            }
        },
        None => 0,
    };
    let turn = |dir: &str| tags.get(&format!("turn:lanes:{dir}")).cloned();
    let (turn_lanes_forward, turn_lanes_backward) = if oneway {
        (
            tags.get("turn:lanes").cloned().or_else(|| turn(fwd_key)),
            None,
        )
    } else {
        (turn(fwd_key), turn(bwd_key))
    };
    RoadAttrs {
        class: class.to_owned(),
        name: tags.get("name").cloned(),
        reference: tags.get("ref").cloned(),
        lanes_forward,
        lanes_backward,
        oneway,
        width,
        lane_width: width / lanes_total,
        speed_kmh,
        design_speed_kmh: spec.design_speed,
        side_friction: spec.side_friction,
        superelevation: spec.superelevation,
        priority: spec.priority,
        turn_lanes_forward,
        turn_lanes_backward,
        lane_use_forward: uses.forward,
        lane_use_backward: uses.backward,
        roundabout: is_roundabout(tags),
        bridge: flag(tags, "bridge"),
        tunnel: flag(tags, "tunnel"),
        layer,
    }
}

/// `2`, `2;3` (first value). Zero and absurd counts are unreadable.
pub fn parse_lanes(v: &str) -> Option<u8> {
    let first = v.split(';').next()?.trim();
    first.parse::<u8>().ok().filter(|n| (1..=16).contains(n))
}

/// `7`, `7.5 m`, `7m`, `12'6"` (feet and inches), `3 ft`. Metres.
pub fn parse_width(v: &str) -> Option<f64> {
    let v = v.trim().replace(',', ".");
    let metres = if let Some((ft, rest)) = v.split_once('\'') {
        let inches: f64 = rest
            .trim()
            .trim_end_matches('"')
            .trim()
            .parse()
            .unwrap_or(0.0);
        ft.trim().parse::<f64>().ok()? * 0.3048 + inches * 0.0254
    } else if let Some(ft) = v.strip_suffix("ft") {
        ft.trim().parse::<f64>().ok()? * 0.3048
    } else {
        v.trim_end_matches('m').trim().parse::<f64>().ok()?
    };
    // Footpaths can be 0.3 m wide; nothing is 100 m.
    (metres.is_finite() && (0.3..100.0).contains(&metres)).then_some(metres)
}

/// `50`, `30 mph`, `10 knots`, `50;30` (first), zone codes (`FR:urban`, `none`, `DE:zone30`) from the
/// typemap. km/h.
pub fn parse_maxspeed(v: &str, typemap: &Typemap) -> Option<f64> {
    let v = v.split(';').next()?.trim();
    if let Some(&kmh) = typemap.maxspeed.get(v) {
        return Some(kmh);
    }
    if let Some(zone) = v
        .rsplit_once(":zone")
        .map(|(_, n)| n)
        .or_else(|| v.strip_prefix("zone"))
    {
        return zone.trim().parse::<f64>().ok().filter(|s| *s > 0.0);
    }
    let (number, factor) = if let Some(n) = v.strip_suffix("mph") {
        (n, 1.609_344)
    } else if let Some(n) = v.strip_suffix("knots") {
        (n, 1.852)
    } else {
        (
            v.strip_suffix("km/h")
                .or_else(|| v.strip_suffix("kmh"))
                .unwrap_or(v),
            1.0,
        )
    };
    let kmh = number.trim().parse::<f64>().ok()? * factor;
    (kmh.is_finite() && kmh > 0.0 && kmh <= 300.0).then_some(kmh)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tags(list: &[(&str, &str)]) -> Tags {
        list.iter()
            .map(|(k, v)| ((*k).to_owned(), (*v).to_owned()))
            .collect()
    }

    fn attrs(list: &[(&str, &str)]) -> (RoadAttrs, Diagnostics) {
        let t = Typemap::built_in();
        let tags = tags(list);
        let class = tags["highway"].clone();
        let spec = t.class(&class).unwrap();
        let reversed = direction(&tags, spec) == Direction::Backward;
        let mut d = Diagnostics::default();
        let way = Way {
            id: 1,
            tags: &tags,
            class: &class,
            spec,
            reversed,
        };
        (road_attrs(&way, &t, DrivingSide::Right, &mut d), d)
    }

    #[test]
    fn maxspeed_forms() {
        let t = Typemap::built_in();
        assert_eq!(parse_maxspeed("50", &t), Some(50.0));
        assert!((parse_maxspeed("30 mph", &t).unwrap() - 48.28).abs() < 0.01);
        assert_eq!(parse_maxspeed("FR:urban", &t), Some(50.0));
        assert_eq!(parse_maxspeed("DE:zone30", &t), Some(30.0));
        assert_eq!(parse_maxspeed("none", &t), Some(130.0));
        assert_eq!(parse_maxspeed("50;30", &t), Some(50.0));
        assert_eq!(parse_maxspeed("70 km/h", &t), Some(70.0));
        assert_eq!(parse_maxspeed("signals", &t), None);
        assert_eq!(parse_maxspeed("XX:urban", &t), None);
    }

    #[test]
    fn width_forms() {
        assert_eq!(parse_width("7"), Some(7.0));
        assert_eq!(parse_width("7.5 m"), Some(7.5));
        assert_eq!(parse_width("6,5m"), Some(6.5));
        assert!((parse_width("12'6\"").unwrap() - 3.81).abs() < 1e-9);
        assert_eq!(parse_width("wide"), None);
        assert_eq!(parse_width("0"), None);
        assert_eq!(parse_width("0.5"), Some(0.5));
    }

    #[test]
    fn lanes_split_between_directions() {
        let (a, _) = attrs(&[("highway", "primary"), ("lanes", "3")]);
        assert_eq!((a.lanes_forward, a.lanes_backward, a.oneway), (2, 1, false));
        let (a, _) = attrs(&[
            ("highway", "primary"),
            ("lanes", "4"),
            ("lanes:backward", "1"),
        ]);
        assert_eq!((a.lanes_forward, a.lanes_backward), (3, 1));
        let (a, _) = attrs(&[("highway", "primary"), ("lanes", "2"), ("oneway", "yes")]);
        assert_eq!((a.lanes_forward, a.lanes_backward, a.oneway), (2, 0, true));
        let (a, _) = attrs(&[("highway", "residential")]);
        assert_eq!((a.lanes_forward, a.lanes_backward), (1, 1));
        assert_eq!(a.width, 6.0);
    }

    #[test]
    fn oneway_implied_and_reversed() {
        let (a, _) = attrs(&[("highway", "motorway")]);
        assert_eq!((a.lanes_forward, a.lanes_backward, a.oneway), (2, 0, true));
        let (a, _) = attrs(&[("highway", "tertiary"), ("junction", "roundabout")]);
        assert!(a.oneway && a.roundabout);
        let (a, _) = attrs(&[("highway", "motorway"), ("oneway", "no")]);
        assert!(!a.oneway);
        // oneway=-1 with lanes:backward: after reversal those lanes run forward.
        let (a, _) = attrs(&[
            ("highway", "secondary"),
            ("oneway", "-1"),
            ("lanes:backward", "2"),
            ("turn:lanes", "left|through"),
        ]);
        assert_eq!((a.lanes_forward, a.lanes_backward), (2, 0));
        assert_eq!(a.turn_lanes_forward.as_deref(), Some("left|through"));
    }

    #[test]
    fn structure_tags_and_warnings() {
        let (a, d) = attrs(&[
            ("highway", "primary"),
            ("bridge", "viaduct"),
            ("layer", "2"),
            ("tunnel", "no"),
            ("width", "wide"),
            ("maxspeed", "fast"),
        ]);
        assert!(a.bridge && !a.tunnel);
        assert_eq!(a.layer, 2);
        assert_eq!(a.width, 7.0);
        assert_eq!(a.speed_kmh, 80.0);
        assert_eq!(d.total(), 2);
    }
}
