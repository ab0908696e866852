//! Who may use each lane of a road, from OSM's access tags over the typemap's default for the
//! class ([`crate::typemap::ClassSpec::allow`]).
//!
//! For each mode the most specific key that is set decides (OSM's access hierarchy: `motorcar`
//! before `motor_vehicle` before `vehicle` before `access`; `bus` and `taxi` before `psv`), a
//! lane's entry of `<key>:lanes` before the road's `<key>:forward|backward` before `<key>`.
//! Bus lanes come from `busway=*`, `lanes:bus` / `lanes:psv` and `bus:lanes` / `psv:lanes`; a
//! one-way road with `oneway:bicycle=no`, `oneway:bus=no` or `busway=opposite_lane` gets a lane
//! against its direction for those modes only, as netconvert builds it. Lane lists run left to
//! right looking along their direction, as OSM's `:lanes` tags do.

use roadgen_ir::{Diagnostics, DrivingSide, LaneUse, Mode, Modes, Tags};

/// The keys that decide for a mode, most specific first (`access` is the last for all).
fn keys(mode: Mode) -> &'static [&'static str] {
    match mode {
        Mode::Car => &["motorcar", "motor_vehicle", "vehicle", "access"],
        Mode::Taxi => &[
            "taxi",
            "psv",
            "motorcar",
            "motor_vehicle",
            "vehicle",
            "access",
        ],
        Mode::Bus => &["bus", "psv", "motor_vehicle", "vehicle", "access"],
        Mode::Hgv => &["hgv", "motor_vehicle", "vehicle", "access"],
        Mode::Delivery => &["goods", "motor_vehicle", "vehicle", "access"],
        Mode::Motorcycle => &["motorcycle", "motor_vehicle", "vehicle", "access"],
        Mode::Bicycle => &["bicycle", "vehicle", "access"],
        Mode::Pedestrian => &["foot", "access"],
        Mode::Emergency => &["emergency", "motor_vehicle", "vehicle", "access"],
        // Rails decide, not access tags: the class (a `railway=tram` way) or the road's
        // embedded tracks.
        Mode::Tram => &[],
    }
}

/// The modes an access key speaks for (`psv`: buses and taxis; `motor_vehicle`: every motor
/// vehicle), by the hierarchy above; nothing for keys roadgen does not know.
pub fn modes_of_key(key: &str) -> Modes {
    Mode::ALL
        .into_iter()
        .filter(|m| keys(*m).contains(&key))
        .fold(Modes::NONE, |set, m| set.with(m, true))
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Verdict {
    Yes,
    /// Only to reach a destination on the road (no through traffic).
    Destination,
    No,
}

/// An access value's meaning; `None` for values that say nothing about who (`unknown`) or that
/// roadgen does not read.
fn verdict(value: &str) -> Option<Verdict> {
    match value.trim() {
        "yes" | "designated" | "permissive" | "official" | "discouraged" => Some(Verdict::Yes),
        "destination" | "private" | "delivery" | "customers" | "permit" => {
            Some(Verdict::Destination)
        }
        "no" | "agricultural" | "forestry" | "use_sidepath" | "military" => Some(Verdict::No),
        _ => None,
    }
}

/// The lane uses of a road's two directions, and how many lanes each direction has after bus
/// lanes and contraflow lanes were added where the tags imply them.
pub struct RoadUse {
    /// One entry per lane, left to right.
    pub forward: Vec<LaneUse>,
    pub backward: Vec<LaneUse>,
}

pub struct Request<'a> {
    pub way_id: i64,
    pub tags: &'a Tags,
    pub class_allow: Modes,
    pub oneway: bool,
    /// `forward` / `backward` as the way's node order has them (swapped for reversed ways).
    pub fwd_key: &'a str,
    pub bwd_key: &'a str,
    pub lanes_forward: u8,
    pub lanes_backward: u8,
    /// Whether the lane counts came from tags (a bus lane then is one of them).
    pub lanes_tagged: bool,
    pub side: DrivingSide,
}

/// Who may use each lane, and the lane counts the uses need.
pub fn road_use(r: &Request, diag: &mut Diagnostics) -> RoadUse {
    let mut default = r.class_allow;
    if r.tags.get("motorroad").is_some_and(|v| v == "yes") {
        default = default.intersection(Modes::MOTOR);
    }
    let road = |dir: &str| direction_default(r.tags, dir, default);
    let (fwd, bwd) = (road(r.fwd_key), road(r.bwd_key));

    // Bus lanes per direction (at the kerb), from busway=*, lanes:bus / lanes:psv.
    let busway = bus_lanes(r);
    let mut forward = lanes(r, r.fwd_key, fwd, r.lanes_forward, busway.0, diag);
    let backward = if r.oneway {
        // The modes that may go against a one-way road get a lane of their own.
        let mut contra = Modes::NONE;
        let no = |k: &str| {
            r.tags
                .get(k)
                .is_some_and(|v| matches!(v.as_str(), "no" | "false" | "0"))
        };
        if no("oneway:bicycle") {
            contra = contra.with(Mode::Bicycle, true);
        }
        if no("oneway:bus") || no("oneway:psv") || busway.1 > 0 {
            contra = contra.with(Mode::Bus, true);
        }
        if no("oneway:psv") {
            contra = contra.with(Mode::Taxi, true);
        }
        let contra = contra.intersection(bwd.allowed);
        if contra.is_empty() {
            Vec::new()
        } else {
            vec![LaneUse {
                allowed: contra,
                destination_only: bwd.destination_only.intersection(contra),
            }]
        }
    } else {
        lanes(r, r.bwd_key, bwd, r.lanes_backward, busway.1, diag)
    };
    if forward.is_empty() {
        forward.push(fwd);
    }
    RoadUse { forward, backward }
}

/// The road-level use of one direction: each mode's most specific key, with `:dir` before the
/// plain key.
fn direction_default(tags: &Tags, dir: &str, default: Modes) -> LaneUse {
    let mut u = LaneUse {
        allowed: Modes::NONE,
        destination_only: Modes::NONE,
    };
    for m in Mode::ALL {
        let v = keys(m)
            .iter()
            .find_map(|k| {
                tags.get(&format!("{k}:{dir}"))
                    .or_else(|| tags.get(*k))
                    .and_then(|v| verdict(v))
            })
            .unwrap_or(if default.contains(m) {
                Verdict::Yes
            } else {
                Verdict::No
            });
        apply(&mut u, m, v);
    }
    u
}

fn apply(u: &mut LaneUse, m: Mode, v: Verdict) {
    u.allowed = u.allowed.with(m, v != Verdict::No);
    u.destination_only = u.destination_only.with(m, v == Verdict::Destination);
}

/// How many lanes at the kerb of each direction (forward, backward) are bus lanes, from
/// `busway`, `busway:left|right|both` and `lanes:bus` / `lanes:psv` (with `:forward|backward`).
fn bus_lanes(r: &Request) -> (u8, u8) {
    let t = r.tags;
    let lane = |k: &str| t.get(k).is_some_and(|v| v == "lane");
    let opposite = |k: &str| t.get(k).is_some_and(|v| v == "opposite_lane");
    // busway:right is the right side of the way: forward traffic's under right-hand traffic,
    // backward traffic's under left-hand.
    let (right_is_fwd, left_is_fwd) = match r.side {
        DrivingSide::Right => (true, false),
        DrivingSide::Left => (false, true),
    };
    let (mut f, mut b) = (0u8, 0u8);
    let mut add = |fwd: bool| if fwd { f = 1 } else { b = 1 };
    if lane("busway") || lane("busway:both") {
        add(true);
        if !r.oneway {
            add(false);
        }
    }
    for (k, fwd) in [("busway:right", right_is_fwd), ("busway:left", left_is_fwd)] {
        if lane(k) {
            add(fwd);
        }
        if opposite(k) {
            add(false);
        }
    }
    if opposite("busway") {
        add(false);
    }
    let count = |k: &str| t.get(k).and_then(|v| crate::tag_values::parse_lanes(v));
    for key in ["lanes:bus", "lanes:psv"] {
        let (kf, kb) = (
            format!("{key}:{}", r.fwd_key),
            format!("{key}:{}", r.bwd_key),
        );
        if let Some(n) = count(&kf) {
            f = f.max(n);
        }
        if let Some(n) = count(&kb) {
            b = b.max(n);
        }
        if let Some(n) = count(key) {
            if r.oneway {
                f = f.max(n);
            } else if count(&kf).is_none() && count(&kb).is_none() {
                // Split between the two directions, the odd one forward.
                f = f.max(n.div_ceil(2));
                b = b.max(n / 2);
            }
        }
    }
    (f, b)
}

/// The lanes of one direction, left to right: the road-level use, then the kerb's bus lanes,
/// then each lane's `<key>:lanes` entries.
fn lanes(
    r: &Request,
    dir: &str,
    road: LaneUse,
    mut count: u8,
    bus: u8,
    diag: &mut Diagnostics,
) -> Vec<LaneUse> {
    if count == 0 {
        return Vec::new();
    }
    let psv = r.tags.contains_key("lanes:psv") || r.tags.contains_key(&format!("lanes:psv:{dir}"));
    let bus_only = Modes::of(Mode::Bus)
        .with(Mode::Emergency, true)
        .with(Mode::Taxi, psv);
    let bus = bus.min(count);
    // On a road cars may use, an untagged count is the class's general lanes: bus lanes come on
    // top; a tagged one includes them, but keeps a lane for cars (as netconvert). On a road
    // cars may not use, the bus lanes are among its lanes.
    let cars = road.allowed.contains(Mode::Car);
    if bus > 0 && cars && (!r.lanes_tagged || count <= bus) {
        count = count.saturating_add(bus).min(16);
    }
    let mut list = vec![road; count as usize];
    // The kerb: the right end of the list under right-hand traffic, the left under left-hand.
    let kerb = |k: usize| match r.side {
        DrivingSide::Right => count as usize - 1 - k,
        DrivingSide::Left => k,
    };
    for k in 0..bus as usize {
        let l = &mut list[kerb(k)];
        l.allowed = road
            .allowed
            .intersection(bus_only)
            .union(Modes::of(Mode::Bus));
        l.destination_only = road.destination_only.intersection(l.allowed);
    }
    // Per-lane tags (bus:lanes=|||designated, access:lanes=yes|no, ...).
    let mut per_lane = |key: &str| -> Option<Vec<String>> {
        let v = if r.oneway {
            r.tags
                .get(&format!("{key}:lanes"))
                .or_else(|| r.tags.get(&format!("{key}:lanes:{dir}")))
        } else {
            r.tags.get(&format!("{key}:lanes:{dir}"))
        }?;
        let entries: Vec<String> = v.split('|').map(|s| s.trim().to_owned()).collect();
        if entries.len() == count as usize {
            Some(entries)
        } else {
            diag.warn(
                "lane access tag with another number of lanes than the road (ignored)",
                || format!("way {}: {key}:lanes={v} on {count} lanes", r.way_id),
            );
            None
        }
    };
    let mut lists: Vec<(&str, Vec<String>)> = Vec::new();
    for key in [
        "motorcar",
        "motor_vehicle",
        "vehicle",
        "access",
        "taxi",
        "psv",
        "bus",
        "hgv",
        "goods",
        "motorcycle",
        "bicycle",
        "foot",
        "emergency",
    ] {
        if let Some(l) = per_lane(key) {
            lists.push((key, l));
        }
    }
    if lists.is_empty() {
        return list;
    }
    for (k, lane) in list.iter_mut().enumerate() {
        let entry = |key: &str| {
            lists
                .iter()
                .find(|(n, _)| *n == key)
                .and_then(|(_, l)| verdict(&l[k]))
        };
        for m in Mode::ALL {
            // The most specific key with an entry for this lane decides; none: the road's.
            if let Some(v) = keys(m).iter().find_map(|key| entry(key)) {
                apply(lane, m, v);
            }
        }
        // A lane designated for buses (bus:lanes=designated) is theirs alone, unless another
        // key of the lane admits more.
        let designated = ["bus", "psv"].iter().any(|key| {
            lists
                .iter()
                .any(|(n, l)| n == key && l[k].trim() == "designated")
        });
        let admits_others = ["motorcar", "motor_vehicle", "vehicle", "access"]
            .iter()
            .any(|key| entry(key) == Some(Verdict::Yes));
        if designated && !admits_others {
            let psv_lane = lists
                .iter()
                .any(|(n, l)| *n == "psv" && l[k].trim() == "designated");
            let mut only = bus_only.with(Mode::Taxi, psv_lane || psv);
            if entry("bicycle") == Some(Verdict::Yes) {
                only = only.with(Mode::Bicycle, true);
            }
            lane.allowed = lane.allowed.intersection(only).union(Modes::of(Mode::Bus));
            lane.destination_only = lane.destination_only.intersection(lane.allowed);
        }
    }
    list
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tags(list: &[(&str, &str)]) -> Tags {
        list.iter()
            .map(|(k, v)| ((*k).to_owned(), (*v).to_owned()))
            .collect()
    }

    fn uses(list: &[(&str, &str)], oneway: bool, f: u8, b: u8, tagged: bool) -> RoadUse {
        let t = tags(list);
        let r = Request {
            way_id: 1,
            tags: &t,
            class_allow: Modes::ALL,
            oneway,
            fwd_key: "forward",
            bwd_key: "backward",
            lanes_forward: f,
            lanes_backward: b,
            lanes_tagged: tagged,
            side: DrivingSide::Right,
        };
        road_use(&r, &mut Diagnostics::default())
    }

    fn names(d: &[LaneUse]) -> Vec<String> {
        d.iter().map(|l| l.allowed.names()).collect()
    }

    #[test]
    fn hierarchy() {
        let u = uses(&[("motor_vehicle", "no")], false, 1, 1, false);
        assert_eq!(names(&u.forward), ["bicycle pedestrian"]);
        let u = uses(
            &[("access", "no"), ("bus", "yes"), ("psv", "yes")],
            false,
            1,
            1,
            false,
        );
        assert_eq!(names(&u.forward), ["taxi bus"]);
        let u = uses(&[("motor_vehicle:backward", "no")], false, 1, 1, false);
        assert_eq!(names(&u.forward), [Modes::ALL.names()]);
        assert_eq!(names(&u.backward), ["bicycle pedestrian"]);
        let u = uses(&[("access", "private")], false, 1, 1, false);
        assert_eq!(u.forward[0].allowed, Modes::ALL);
        assert_eq!(u.forward[0].destination_only, Modes::ALL);
    }

    #[test]
    fn bus_lanes_and_contraflow() {
        // busway=lane on an untagged two-way road: a bus lane added at each kerb.
        let u = uses(&[("busway", "lane")], false, 1, 1, false);
        assert_eq!(
            names(&u.forward),
            [Modes::ALL.names(), "bus emergency".into()]
        );
        assert_eq!(
            names(&u.backward),
            [Modes::ALL.names(), "bus emergency".into()]
        );
        // bus:lanes on a tagged one-way road: the lanes as listed.
        let u = uses(
            &[("bus:lanes", "||designated"), ("lanes", "3")],
            true,
            3,
            0,
            true,
        );
        assert_eq!(
            names(&u.forward),
            [
                Modes::ALL.names(),
                Modes::ALL.names(),
                "bus emergency".into()
            ]
        );
        assert!(u.backward.is_empty());
        // oneway:bicycle=no: a lane for bicycles against the one-way.
        let u = uses(&[("oneway:bicycle", "no")], true, 1, 0, false);
        assert_eq!(names(&u.backward), ["bicycle"]);
        // A road for buses only (motor_vehicle=no, psv=yes) with lanes:bus: no lane added.
        let u = uses(
            &[("motor_vehicle", "no"), ("psv", "yes"), ("lanes:bus", "2")],
            false,
            1,
            1,
            false,
        );
        assert_eq!(names(&u.forward), ["bus"]);
        assert_eq!(names(&u.backward), ["bus"]);
        // lanes:psv=1 on two lanes tagged: one general lane is left.
        let u = uses(&[("lanes:psv", "1")], true, 2, 0, true);
        assert_eq!(
            names(&u.forward),
            [Modes::ALL.names(), "taxi bus emergency".into()]
        );
    }
}
