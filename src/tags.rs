//! Road attributes from OSM tags, with the typemap filling what the tags leave out.

use crate::typemap::{ClassSpec, Typemap};
use roadgen_ir::{Diagnostics, DrivingSide, Mode, Modes, RoadAttrs, Tags};

pub use crate::tag_values::{parse_lanes, parse_maxspeed, parse_width};

/// Which way a road may be driven, relative to its node order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    Both,
    Forward,
    /// `oneway=-1`: against the node order; the way is reversed before it is split.
    Backward,
}

pub fn direction(tags: &Tags, spec: &ClassSpec) -> Direction {
    // A track's trams run the way it says (OSM's railway key for it), else the way it is drawn
    // as the class says, as netconvert's `--osm.railway.oneway-default`.
    if !tags.contains_key("oneway") && !tags.contains_key("highway") {
        match tags.get("railway:preferred_direction").map(String::as_str) {
            Some("forward") => return Direction::Forward,
            Some("backward") => return Direction::Backward,
            Some("both") => return Direction::Both,
            _ => {}
        }
    }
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

/// A way's `layer` (0 where untagged), None where it cannot be read or lies outside -5..=5.
fn layer(tags: &Tags) -> Option<i8> {
    match tags.get("layer") {
        Some(v) => v.trim().parse::<i8>().ok().filter(|l| (-5..=5).contains(l)),
        None => Some(0),
    }
}

/// The level a way is on, as [`roadgen_ir::RoadAttrs::level`] has it (an unreadable layer is 0).
pub fn level(tags: &Tags) -> (i8, bool, bool) {
    (
        layer(tags).unwrap_or(0),
        flag(tags, "bridge"),
        flag(tags, "tunnel"),
    )
}

/// What [`road_attrs`] reads a way's tags with.
pub struct Way<'a> {
    pub id: i64,
    pub tags: &'a Tags,
    pub class: &'a str,
    pub spec: &'a ClassSpec,
    /// The way was reversed (`oneway=-1`), which also swaps its `:forward` and `:backward` tags.
    pub reversed: bool,
    /// The country the data is in (ISO 3166-1 alpha-2), for zone codes without one.
    pub country: Option<&'a str>,
}

/// For unit tests that read a way's tags: `f` on a residential way (id 1) with `tags`, drawn in
/// its forward direction or `reversed`.
#[cfg(test)]
pub(crate) fn with_residential_way<R>(
    tags: &[(&str, &str)],
    reversed: bool,
    f: impl FnOnce(&Way) -> R,
) -> R {
    let tags: Tags = tags
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect();
    let spec = crate::typemap::Typemap::built_in()
        .class("residential")
        .expect("the built-in typemap has residential roads")
        .clone();
    f(&Way {
        id: 1,
        tags: &tags,
        class: "residential",
        spec: &spec,
        reversed,
        country: None,
    })
}

/// The narrowest sidewalk, verge or footway (metres): two of SUMO's 0.64 m walking stripes, so
/// people walking both ways pass each other (on one stripe they jam).
pub const MIN_WALKWAY_WIDTH: f64 = 1.3;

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
        ..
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
    let speeds = speeds(way, typemap, fwd_key, bwd_key, oneway, diag);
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
    let mut uses = uses;
    // A way only pedestrians use has no directions: people walk it both ways side by side, so
    // it is one walkway of its whole width (a simulator's pedestrians walk a lane either way),
    // not two half-width lanes each too narrow for two people to pass.
    let walkers_only = uses
        .forward
        .iter()
        .chain(&uses.backward)
        .all(|u| u.allowed == Modes::of(Mode::Pedestrian));
    if walkers_only && !uses.backward.is_empty() {
        uses.forward.truncate(1);
        uses.backward.clear();
    }
    let (lanes_forward, lanes_backward) = (uses.forward.len() as u8, uses.backward.len() as u8);
    let lane_speed_forward = speeds.lanes(true, lanes_forward, way_id, diag);
    let lane_speed_backward = speeds.lanes(false, lanes_backward, way_id, diag);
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
    // Two walking stripes at least, as for sidewalks: a narrower footway is one where people
    // step aside to pass, which a simulator's pedestrians cannot.
    let width = if walkers_only {
        width.max(MIN_WALKWAY_WIDTH)
    } else {
        width
    };
    let speed_kmh = speeds.road;
    let layer = match (tags.get("layer"), layer(tags)) {
        (Some(v), None) => {
            diag.warn("unreadable layer (0 used)", || {
                format!("way {way_id}: layer={v}")
            });
            0
        }
        (_, l) => l.unwrap_or(0),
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
        sidewalk_left: 0.0,
        sidewalk_right: 0.0,
        verges: false,
        cycle_left: None,
        cycle_right: None,
        speed_kmh,
        design_speed_kmh: spec.design_speed,
        side_friction: spec.side_friction,
        superelevation: spec.superelevation,
        priority: spec.priority,
        turn_lanes_forward,
        turn_lanes_backward,
        lane_use_forward: uses.forward,
        lane_use_backward: uses.backward,
        lane_speed_forward,
        lane_speed_backward,
        speed_unlimited: speeds.unlimited,
        roundabout: is_roundabout(tags),
        bridge: flag(tags, "bridge"),
        tunnel: flag(tags, "tunnel"),
        layer,
    }
}

/// The speed limits a way's tags give (km/h).
struct Speeds {
    /// The road's own limit (`maxspeed`, else a zone code, else the class's).
    road: f64,
    /// Per direction (`maxspeed:forward` / `:backward`), and per lane (`maxspeed:lanes`).
    forward: f64,
    backward: f64,
    lanes_forward: Option<Vec<f64>>,
    lanes_backward: Option<Vec<f64>>,
    /// `maxspeed:advisory`: what a bend is signed for, below the limit.
    advisory: Option<f64>,
    /// `maxspeed=none`: no limit (the typemap's `none` speed drives it).
    unlimited: bool,
}

impl Speeds {
    /// One speed per lane, left to right: the lane's own, else its direction's, capped by the
    /// advisory speed.
    fn lanes(&self, forward: bool, count: u8, way_id: i64, diag: &mut Diagnostics) -> Vec<f64> {
        let (list, dir) = if forward {
            (&self.lanes_forward, self.forward)
        } else {
            (&self.lanes_backward, self.backward)
        };
        let cap = |v: f64| self.advisory.map_or(v, |a| v.min(a));
        match list {
            Some(l) if l.len() == count as usize => l.iter().map(|v| cap(*v)).collect(),
            Some(l) => {
                diag.warn(
                    "maxspeed:lanes with another number of lanes than the road (ignored)",
                    || format!("way {way_id}: {} speeds on {count} lanes", l.len()),
                );
                vec![cap(dir); count as usize]
            }
            None => vec![cap(dir); count as usize],
        }
    }
}

/// The speed tags of a way: `maxspeed` (numbers, units, zone codes), the zone codes of
/// `source:maxspeed`, `maxspeed:type` and `zone:maxspeed` where `maxspeed` is missing (codes
/// without a country are the data's country's), `maxspeed:forward|backward`, `maxspeed:lanes`
/// and `maxspeed:advisory`.
fn speeds(
    way: &Way,
    typemap: &Typemap,
    fwd_key: &str,
    bwd_key: &str,
    oneway: bool,
    diag: &mut Diagnostics,
) -> Speeds {
    let tags = way.tags;
    let mut read = |key: &str| -> Option<f64> {
        let v = tags.get(key)?;
        let code = |v: &str| qualified(v, way.country);
        match parse_maxspeed(&code(v), typemap) {
            Some(s) => Some(s),
            None => {
                diag.warn("unreadable maxspeed (typemap speed used)", || {
                    format!("way {}: {key}={v}", way.id)
                });
                None
            }
        }
    };
    let zone = ["source:maxspeed", "maxspeed:type", "zone:maxspeed"]
        .iter()
        .find_map(|k| {
            let v = tags.get(*k)?;
            parse_maxspeed(&qualified(v, way.country), typemap)
        });
    let road = read("maxspeed").or(zone).unwrap_or(way.spec.speed);
    let forward = read(&format!("maxspeed:{fwd_key}")).unwrap_or(road);
    let backward = read(&format!("maxspeed:{bwd_key}")).unwrap_or(road);
    let mut lane_list = |key: String| -> Option<Vec<f64>> {
        let v = tags.get(&key)?;
        let list: Option<Vec<f64>> = v
            .split('|')
            .map(|e| match e.trim() {
                // An empty entry or `none` in a lane list leaves that lane at its road's limit.
                "" => Some(f64::NAN),
                e => parse_maxspeed(&qualified(e, way.country), typemap),
            })
            .collect();
        if list.is_none() {
            diag.warn("unreadable maxspeed (typemap speed used)", || {
                format!("way {}: {key}={v}", way.id)
            });
        }
        list
    };
    let fill = |l: Option<Vec<f64>>, dir: f64| {
        l.map(|l| {
            l.into_iter()
                .map(|v| if v.is_nan() { dir } else { v })
                .collect()
        })
    };
    let (lanes_forward, lanes_backward) = if oneway {
        (
            fill(
                lane_list("maxspeed:lanes".into())
                    .or_else(|| lane_list(format!("maxspeed:lanes:{fwd_key}"))),
                forward,
            ),
            None,
        )
    } else {
        (
            fill(lane_list(format!("maxspeed:lanes:{fwd_key}")), forward),
            fill(lane_list(format!("maxspeed:lanes:{bwd_key}")), backward),
        )
    };
    let advisory = tags
        .get("maxspeed:advisory")
        .and_then(|v| parse_maxspeed(v, typemap));
    Speeds {
        road,
        forward,
        backward,
        lanes_forward,
        lanes_backward,
        advisory,
        unlimited: tags.get("maxspeed").is_some_and(|v| v.trim() == "none"),
    }
}

/// A zone code as the typemap keys it: `urban` is the data's country's (`PT:urban`), and
/// `UK:` is `GB:` (both are in use).
fn qualified(v: &str, country: Option<&str>) -> String {
    let v = v.trim();
    if let Some(rest) = v.strip_prefix("UK:") {
        return format!("GB:{rest}");
    }
    let is_code = v.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
        && !matches!(v, "none" | "walk" | "signals" | "variable");
    match country {
        Some(c) if is_code && !v.contains(':') => format!("{c}:{v}"),
        _ => v.to_owned(),
    }
}

/// The public transport stop a node maps, if any: `highway=bus_stop`, `railway=tram_stop`, or
/// `public_transport=platform|stop_position` with `bus=yes` / `tram=yes` (a bus stop where
/// neither says; `train`, `subway` and `ferry` stops are not on roads).
pub fn stop_kind(tags: &roadgen_ir::Tags) -> Option<roadgen_ir::StopKind> {
    use roadgen_ir::StopKind::{Bus, Tram};
    let is = |k: &str, v: &str| tags.get(k).is_some_and(|x| x == v);
    if is("highway", "bus_stop") {
        return Some(Bus);
    }
    if is("railway", "tram_stop") {
        return Some(Tram);
    }
    let pt = tags.get("public_transport").map(String::as_str);
    if !matches!(pt, Some("platform" | "stop_position")) {
        return None;
    }
    if is("tram", "yes") && !is("bus", "yes") {
        Some(Tram)
    } else if is("bus", "yes")
        || !["train", "subway", "ferry", "light_rail", "monorail"]
            .iter()
            .any(|m| is(m, "yes"))
    {
        Some(Bus)
    } else {
        None
    }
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
            country: None,
        };
        (road_attrs(&way, &t, DrivingSide::Right, &mut d), d)
    }

    #[test]
    fn a_way_for_walkers_alone_is_one_walkway_two_stripes_wide_at_least() {
        let (a, _) = attrs(&[("highway", "footway"), ("width", "1")]);
        assert_eq!((a.lanes_forward, a.lanes_backward), (1, 0));
        assert_eq!(a.width, MIN_WALKWAY_WIDTH);
        let (a, _) = attrs(&[("highway", "footway"), ("width", "3")]);
        assert_eq!((a.lanes_forward, a.lanes_backward, a.width), (1, 0, 3.0));
        // Bicycles on it too: a lane each way, as mapped.
        let (a, _) = attrs(&[("highway", "path"), ("width", "1")]);
        assert_eq!((a.lanes_forward, a.lanes_backward, a.width), (1, 1, 1.0));
    }

    #[test]
    fn maxspeed_forms() {
        let t = Typemap::built_in();
        assert_eq!(parse_maxspeed("50", &t), Some(50.0));
        assert!((parse_maxspeed("30 mph", &t).unwrap() - 48.28).abs() < 0.01);
        assert_eq!(parse_maxspeed("FR:urban", &t), Some(50.0));
        assert_eq!(parse_maxspeed("DE:zone30", &t), Some(30.0));
        assert!((parse_maxspeed("GB:zone20", &t).unwrap() - 32.19).abs() < 0.01);
        assert_eq!(parse_maxspeed("none", &t), Some(130.0));
        assert_eq!(parse_maxspeed("50;30", &t), Some(50.0));
        assert_eq!(parse_maxspeed("70 km/h", &t), Some(70.0));
        assert_eq!(parse_maxspeed("signals", &t), None);
        assert_eq!(parse_maxspeed("XX:urban", &t), None);
    }

    #[test]
    fn speed_per_direction_lane_and_zone() {
        let (a, _) = attrs(&[
            ("highway", "primary"),
            ("maxspeed:forward", "70"),
            ("maxspeed:backward", "90"),
        ]);
        assert_eq!(
            (a.lane_speed_forward[0], a.lane_speed_backward[0]),
            (70.0, 90.0)
        );
        let (a, _) = attrs(&[
            ("highway", "motorway"),
            ("lanes", "3"),
            ("maxspeed:lanes", "120|100|"),
            ("maxspeed", "90"),
        ]);
        assert_eq!(a.lane_speed_forward, [120.0, 100.0, 90.0]);
        let (a, _) = attrs(&[("highway", "motorway"), ("maxspeed", "none")]);
        assert!(a.speed_unlimited && a.speed_kmh == 130.0);
        let (a, _) = attrs(&[("highway", "residential"), ("maxspeed:advisory", "20")]);
        assert_eq!(a.lane_speed_forward, [20.0]);
        assert_eq!(a.speed_kmh, 50.0);
        // A zone code instead of a number, in another key, UK for GB.
        let (a, _) = attrs(&[
            ("highway", "unclassified"),
            ("source:maxspeed", "UK:nsl_single"),
        ]);
        assert!((a.speed_kmh - 96.56).abs() < 0.01);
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
