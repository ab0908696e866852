//! `.xodr`: the header, the roads, the connecting roads, the junctions and the roundabout groups,
//! in the order the 1.8 schema wants them (header, roads, controllers, junctions, groups).

use crate::model::OdrNet;
use crate::profile::Poly3;
use crate::signals::Signal;
use crate::types::{Connecting, OdrJunction, OdrRoad, Segment};
use quick_xml::Writer;
use quick_xml::events::{BytesCData, BytesDecl, BytesEnd, BytesStart, Event};
use roadgen_ir::{Crossing, CrossingKind, KERB_HEIGHT, Modes, Network, Point2};
use std::io::{self, Write};

pub fn write_xodr(net: &Network, out: &mut dyn Write) -> io::Result<()> {
    let m = OdrNet::new(net);
    let mut w = Writer::new_with_indent(out, b' ', 1);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    open(&mut w, "OpenDRIVE", &[])?;
    header(&mut w, net)?;
    let mut lights: Vec<Vec<&Signal>> = vec![Vec::new(); m.roads.len()];
    for s in &m.signals {
        lights[s.road].push(s);
    }
    let mut crossings: Vec<Vec<&Crossing>> = vec![Vec::new(); m.roads.len()];
    for c in &net.crossings {
        crossings[c.road.index()].push(c);
    }
    for ((r, lights), crossings) in m.roads.iter().zip(&lights).zip(&crossings) {
        road(&mut w, r, lights, crossings)?;
    }
    for c in &m.connecting {
        connecting(&mut w, &m, c)?;
    }
    for c in &m.controllers {
        let id = controller_id(c.junction);
        let name = format!("traffic lights of junction {}", c.junction);
        open(&mut w, "controller", &[("id", &id), ("name", &name)])?;
        for &s in &c.signals {
            empty(
                &mut w,
                "control",
                &[("signalId", &m.signals[s].id.to_string())],
            )?;
        }
        close(&mut w, "controller")?;
    }
    for j in &m.junctions {
        junction(&mut w, &m, j.id, j)?;
    }
    for (k, group) in m.roundabouts.iter().enumerate() {
        let id = k.to_string();
        open(
            &mut w,
            "junctionGroup",
            &[("id", &id), ("type", "roundabout")],
        )?;
        for j in group {
            empty(&mut w, "junctionReference", &[("junction", &j.to_string())])?;
        }
        close(&mut w, "junctionGroup")?;
    }
    for s in &net.stops {
        station(&mut w, net, s)?;
    }
    close(&mut w, "OpenDRIVE")?;
    w.into_inner().write_all(b"\n")
}

/// Our coordinates are projected coordinates minus the origin: the `offset` (as netconvert
/// writes it) takes them back, the `geoReference` names the projected CRS. No date, so the same
/// input gives the same bytes.
fn header<W: Write>(w: &mut Writer<W>, net: &Network) -> io::Result<()> {
    let g = &net.georef;
    let b = g.local_bbox;
    open(
        w,
        "header",
        &[
            ("revMajor", "1"),
            ("revMinor", "8"),
            ("name", "roadgen"),
            ("version", env!("CARGO_PKG_VERSION")),
            ("vendor", "roadgen"),
            ("north", &num(b.max_y)),
            ("south", &num(b.min_y)),
            ("east", &num(b.max_x)),
            ("west", &num(b.min_x)),
        ],
    )?;
    open(w, "geoReference", &[])?;
    w.write_event(Event::CData(BytesCData::new(g.proj.as_str())))?;
    close(w, "geoReference")?;
    empty(
        w,
        "offset",
        &[
            ("x", &num(g.origin.x)),
            ("y", &num(g.origin.y)),
            ("z", "0"),
            ("hdg", "0"),
        ],
    )?;
    close(w, "header")
}

/// OpenDRIVE's road type for an OSM highway class, where one says more than `unknown`.
fn road_type(class: &str) -> &'static str {
    match class {
        "motorway" | "motorway_link" => "motorway",
        "trunk" | "trunk_link" => "townExpressway",
        "primary" | "primary_link" | "secondary" | "secondary_link" => "townArterial",
        "tertiary" | "tertiary_link" => "townCollector",
        "residential" | "unclassified" => "townLocal",
        "living_street" => "townPlayStreet",
        "service" => "townPrivate",
        "track" => "lowSpeed",
        _ => "unknown",
    }
}

/// A public transport stop as a station with one platform: the stretch of the road's reference
/// line beside the lane its vehicles stop in, on that lane's side.
fn station<W: Write>(w: &mut Writer<W>, net: &Network, s: &roadgen_ir::Stop) -> io::Result<()> {
    let lane = &net.lanes[s.lane.index()];
    let road = &net.roads[lane.road.index()];
    let along = |p: roadgen_ir::Point2| roadgen_ir::polyline_project(&road.seg_axis, p).0;
    let (a, b) = (along(s.line[0]), along(*s.line.last().expect("a stretch")));
    let id = s.id.index().to_string();
    let name = s.name.clone().unwrap_or_else(|| format!("stop {}", s.node));
    open(
        w,
        "station",
        &[("id", &id), ("name", &name), ("type", "small")],
    )?;
    open(w, "platform", &[("id", &id), ("name", &name)])?;
    empty(
        w,
        "segment",
        &[
            ("roadId", &road.id.index().to_string()),
            ("sStart", &num(a.min(b))),
            ("sEnd", &num(a.max(b))),
            ("side", if lane.offset < 0.0 { "right" } else { "left" }),
        ],
    )?;
    close(w, "platform")?;
    close(w, "station")
}

/// A junction has at most one controller, so its number is the controller's (readers parse
/// controller ids as integers, as for signals).
fn controller_id(junction: usize) -> String {
    junction.to_string()
}

fn road<W: Write>(
    w: &mut Writer<W>,
    r: &OdrRoad,
    lights: &[&Signal],
    crossings: &[&Crossing],
) -> io::Result<()> {
    let a = &r.road.attrs;
    let id = r.road.id.index().to_string();
    let len = num(r.line.length);
    let mut attrs = vec![("id", id.as_str()), ("length", &len), ("junction", "-1")];
    attrs.push(("rule", rule(r.side)));
    if let Some(n) = &a.name {
        attrs.push(("name", n));
    }
    open(w, "road", &attrs)?;
    let ends = [("predecessor", r.predecessor), ("successor", r.successor)];
    if ends.iter().any(|e| e.1.is_some()) {
        open(w, "link", &[])?;
        for (tag, end) in ends {
            if let Some(j) = end {
                let j = j.to_string();
                empty(w, tag, &[("elementType", "junction"), ("elementId", &j)])?;
            }
        }
        close(w, "link")?;
    }
    road_type_element(w, a.class.as_str(), a.speed_kmh)?;
    plan_view(w, &r.line.records)?;
    elevation(w, &r.elevation)?;
    open(w, "lanes", &[])?;
    let on_axis = matches!(r.lane_offset.as_slice(), [p] if *p == Poly3::constant(0.0, 0.0));
    if !on_axis {
        for p in &r.lane_offset {
            poly(w, "laneOffset", "s", p)?;
        }
    }
    open(w, "laneSection", &[("s", "0")])?;
    if !r.left.is_empty() {
        open(w, "left", &[])?;
        for k in (0..r.left.len()).rev() {
            road_lane(w, r, k as i32 + 1, k + 1 == r.left.len())?;
        }
        close(w, "left")?;
    }
    // The centre line: the divider of a two-way road, the left edge of a one-way one.
    centre_lane(w, "solid")?;
    if !r.right.is_empty() {
        open(w, "right", &[])?;
        for k in 0..r.right.len() {
            road_lane(w, r, -(k as i32 + 1), k + 1 == r.right.len())?;
        }
        close(w, "right")?;
    }
    close(w, "laneSection")?;
    close(w, "lanes")?;
    objects(w, r, crossings)?;
    signals(w, lights)?;
    close(w, "road")
}

fn signals<W: Write>(w: &mut Writer<W>, lights: &[&Signal]) -> io::Result<()> {
    if lights.is_empty() {
        return Ok(());
    }
    open(w, "signals", &[])?;
    for l in lights {
        use crate::signals::{self as sig, SignalKind};
        let id = l.id.to_string();
        let (s, t) = (num(l.s), num(l.t));
        let orientation = if l.forward { "+" } else { "-" };
        let mut attrs = vec![("id", id.as_str())];
        let (z, size) = match l.kind {
            SignalKind::TrafficLight => (num(sig::Z_OFFSET), (num(sig::HEIGHT), num(sig::WIDTH))),
            SignalKind::Sign(_) => (
                num(sig::SIGN_Z_OFFSET),
                (num(sig::SIGN_SIZE), num(sig::SIGN_SIZE)),
            ),
        };
        let (name, dynamic, kind) = match l.kind {
            SignalKind::TrafficLight => ("traffic light", "yes", sig::TRAFFIC_LIGHT_TYPE),
            SignalKind::Sign(roadgen_ir::PrioritySign::Stop) => ("stop", "no", sig::STOP_TYPE),
            SignalKind::Sign(roadgen_ir::PrioritySign::GiveWay) => {
                ("give way", "no", sig::GIVE_WAY_TYPE)
            }
        };
        attrs.extend([
            ("name", name),
            ("s", &s),
            ("t", &t),
            ("zOffset", &z),
            ("orientation", orientation),
            ("dynamic", dynamic),
        ]);
        if matches!(l.kind, SignalKind::Sign(_)) {
            attrs.push(("country", "DE"));
        }
        attrs.extend([
            ("type", kind),
            ("subtype", "-1"),
            ("height", &size.0),
            ("width", &size.1),
        ]);
        open(w, "signal", &attrs)?;
        let (from, to) = l.lanes;
        empty(
            w,
            "validity",
            &[("fromLane", &from.to_string()), ("toLane", &to.to_string())],
        )?;
        close(w, "signal")?;
    }
    close(w, "signals")
}

fn road_type_element<W: Write>(w: &mut Writer<W>, class: &str, speed: f64) -> io::Result<()> {
    open(w, "type", &[("s", "0"), ("type", road_type(class))])?;
    empty(w, "speed", &[("max", &num(speed)), ("unit", "km/h")])?;
    close(w, "type")
}

/// The road's objects: the crosswalks over it, and a bridge or tunnel over the whole road (our
/// roads are split where a way's `bridge` or `tunnel` tag changes). OSM rarely says what a
/// bridge is made of; `concrete` is the common case.
fn objects<W: Write>(w: &mut Writer<W>, r: &OdrRoad, crossings: &[&Crossing]) -> io::Result<()> {
    let a = &r.road.attrs;
    if !a.bridge && !a.tunnel && crossings.is_empty() {
        return Ok(());
    }
    open(w, "objects", &[])?;
    for c in crossings {
        crosswalk(w, r, c)?;
    }
    let len = num(r.line.length);
    // One structure per road at most, so the road's number is the structure's.
    let id = r.road.id.index().to_string();
    if a.bridge {
        empty(
            w,
            "bridge",
            &[
                ("id", &id),
                ("s", "0"),
                ("length", &len),
                ("type", "concrete"),
            ],
        )?;
    } else if a.tunnel {
        empty(
            w,
            "tunnel",
            &[
                ("id", &id),
                ("s", "0"),
                ("length", &len),
                ("type", "standard"),
            ],
        )?;
    }
    close(w, "objects")
}

/// A pedestrian crossing as a `crosswalk` object with its outline, the rectangle its centre
/// line sweeps at its width (simulators such as CARLA walk their pedestrians over these). The
/// crossing lies at the road's end, often a little inside the junction: the object's origin is
/// the point of the reference line nearest to it (s within the road), and the corners are given
/// in the object's frame (`cornerLocal`), so they are exact wherever that origin falls. Its
/// name says the kind (`zebra`, `signals`, `unmarked`).
fn crosswalk<W: Write>(w: &mut Writer<W>, r: &OdrRoad, c: &Crossing) -> io::Result<()> {
    let (a, b) = (
        c.centre[0],
        *c.centre.last().expect("a crossing's centre line"),
    );
    let mid = a.lerp(b, 0.5);
    let (u, _) = r.line.project_near(mid, 0, f64::INFINITY);
    let s = r.line.s_at(u);
    let (p, h) = r.line.pose(s);
    let (cos, sin) = (h.cos(), h.sin());
    let local = |q: Point2| {
        let d = q - p;
        (d.x * cos + d.y * sin, -d.x * sin + d.y * cos)
    };
    let t = local(mid).1;
    let across = (b - a).unit().left() * (c.width / 2.0);
    let corners = [a + across, b + across, b - across, a - across];
    let kind = match c.kind {
        CrossingKind::Zebra => "zebra",
        CrossingKind::Signals => "signals",
        CrossingKind::Unmarked => "unmarked",
    };
    let id = format!("crossing{}", c.id.index());
    let length = num(a.distance(b));
    let width = num(c.width);
    // The object's u axis runs along the crossing (its length), v across it (its width).
    let (du, dv) = local(b);
    let (au, av) = local(a);
    let hdg = (dv - av).atan2(du - au);
    let (hc, hs) = (hdg.cos(), hdg.sin());
    open(
        w,
        "object",
        &[
            ("id", &id),
            ("name", kind),
            ("s", &num(s)),
            ("t", &num(t)),
            ("zOffset", "0"),
            ("type", "crosswalk"),
            ("orientation", "none"),
            ("length", &length),
            ("width", &width),
            ("hdg", &num(hdg)),
            ("pitch", "0"),
            ("roll", "0"),
        ],
    )?;
    open(w, "outlines", &[])?;
    open(
        w,
        "outline",
        &[
            ("id", "0"),
            ("fillType", "paint"),
            ("outer", "true"),
            ("closed", "true"),
        ],
    )?;
    for (k, q) in corners.iter().enumerate() {
        let (x, y) = local(*q);
        let (x, y) = (x, y - t);
        empty(
            w,
            "cornerLocal",
            &[
                ("u", &num(x * hc + y * hs)),
                ("v", &num(-x * hs + y * hc)),
                ("z", "0"),
                ("height", "0"),
                ("id", &k.to_string()),
            ],
        )?;
    }
    close(w, "outline")?;
    close(w, "outlines")?;
    close(w, "object")
}

fn road_lane<W: Write>(w: &mut Writer<W>, r: &OdrRoad, id: i32, outermost: bool) -> io::Result<()> {
    let lane = if id > 0 {
        r.left[id as usize - 1]
    } else {
        r.right[(-id) as usize - 1]
    };
    let kind = crate::access::lane_type(lane.allowed);
    open(w, "lane", &[("id", &id.to_string()), ("type", kind)])?;
    for p in r.lane_width(id) {
        poly(w, "width", "sOffset", &p)?;
    }
    let sidewalk = |l: Option<&&roadgen_ir::Lane>| l.is_some_and(|l| l.kind.is_walkway());
    let (side, k) = if id > 0 {
        (&r.left, id as usize - 1)
    } else {
        (&r.right, (-id) as usize - 1)
    };
    // Each lane's mark is on its outer border: the road's edge, or between lanes of one
    // direction; a carriageway lane's edge line where a sidewalk, verge or cycle lane is beyond
    // it, and none at a walkway's back.
    let (kind, change) = if sidewalk(side.get(k)) {
        ("none", "none")
    } else if outermost
        || sidewalk(side.get(k + 1))
        || side.get(k + 1).is_some_and(|l| l.kind.is_cycleway())
    {
        ("solid", "none")
    } else {
        ("broken", "both")
    };
    road_mark(w, kind, Some(change))?;
    empty(
        w,
        "speed",
        &[
            ("sOffset", "0"),
            ("max", &num(lane.speed_kmh)),
            ("unit", "km/h"),
        ],
    )?;
    access(w, lane.allowed, lane.destination_only)?;
    if lane.kind.is_raised() {
        // Raised by the kerb over the carriageway.
        let up = num(KERB_HEIGHT);
        empty(
            w,
            "height",
            &[("sOffset", "0"), ("inner", &up), ("outer", &up)],
        )?;
    }
    close(w, "lane")
}

/// The lane's `<access>` rule where it has one (after `speed`, as the schema orders): one
/// element per road user, in the `restriction` attribute. OpenDRIVE 1.8 also allows
/// `<restriction>` children, but netconvert's reader requires the attribute.
fn access<W: Write>(w: &mut Writer<W>, modes: Modes, destination: Modes) -> io::Result<()> {
    let Some((rule, who)) = crate::access::rule(modes, destination) else {
        return Ok(());
    };
    for t in who {
        empty(
            w,
            "access",
            &[("sOffset", "0"), ("rule", rule), ("restriction", t)],
        )?;
    }
    Ok(())
}

fn centre_lane<W: Write>(w: &mut Writer<W>, mark: &str) -> io::Result<()> {
    open(w, "center", &[])?;
    open(w, "lane", &[("id", "0"), ("type", "none")])?;
    road_mark(w, mark, None)?;
    close(w, "lane")?;
    close(w, "center")
}

fn road_mark<W: Write>(w: &mut Writer<W>, kind: &str, change: Option<&str>) -> io::Result<()> {
    let mut attrs = vec![("sOffset", "0"), ("type", kind), ("color", "standard")];
    if kind != "none" {
        attrs.push(("weight", "standard"));
        attrs.push(("width", "0.12"));
    }
    if let Some(c) = change {
        attrs.push(("laneChange", c));
    }
    empty(w, "roadMark", &attrs)
}

fn plan_view<W: Write>(
    w: &mut Writer<W>,
    records: &[crate::geometry::ParamPoly3],
) -> io::Result<()> {
    open(w, "planView", &[])?;
    for r in records {
        open(
            w,
            "geometry",
            &[
                ("s", &num(r.s)),
                ("x", &num(r.x)),
                ("y", &num(r.y)),
                ("hdg", &num(r.hdg)),
                ("length", &num(r.length)),
            ],
        )?;
        empty(
            w,
            "paramPoly3",
            &[
                ("aU", &num(r.u[0])),
                ("bU", &num(r.u[1])),
                ("cU", &num(r.u[2])),
                ("dU", &num(r.u[3])),
                ("aV", &num(r.v[0])),
                ("bV", &num(r.v[1])),
                ("cV", &num(r.v[2])),
                ("dV", &num(r.v[3])),
                ("pRange", "normalized"),
            ],
        )?;
        close(w, "geometry")?;
    }
    close(w, "planView")
}

fn elevation<W: Write>(w: &mut Writer<W>, records: &[Poly3]) -> io::Result<()> {
    open(w, "elevationProfile", &[])?;
    for p in records {
        poly(w, "elevation", "s", p)?;
    }
    close(w, "elevationProfile")
}

fn connecting<W: Write>(w: &mut Writer<W>, m: &OdrNet, c: &Connecting) -> io::Result<()> {
    let id = c.id.to_string();
    let junction = c.junction.to_string();
    let len = num(c.line.length);
    open(
        w,
        "road",
        &[
            ("id", &id),
            ("length", &len),
            ("junction", &junction),
            ("rule", rule(c.side)),
        ],
    )?;
    open(w, "link", &[])?;
    for (tag, end) in [("predecessor", c.from), ("successor", c.to)] {
        let road = end.road.to_string();
        let contact = if end.at_end { "end" } else { "start" };
        empty(
            w,
            tag,
            &[
                ("elementType", "road"),
                ("elementId", &road),
                ("contactPoint", contact),
            ],
        )?;
    }
    close(w, "link")?;
    let class = m.roads[c.from.road].road.attrs.class.as_str();
    road_type_element(w, class, c.speed_kmh)?;
    plan_view(w, &c.line.records)?;
    elevation(w, &[Poly3::constant(0.0, c.height)])?;
    open(w, "lanes", &[])?;
    poly(w, "laneOffset", "s", &c.lane_offset())?;
    open(w, "laneSection", &[("s", "0")])?;
    // The schema's order: left, center, right.
    let one_lane = |w: &mut Writer<W>, side: &str, id: &str| -> io::Result<()> {
        open(w, side, &[])?;
        let kind = crate::access::lane_type(c.allowed);
        open(w, "lane", &[("id", id), ("type", kind)])?;
        open(w, "link", &[])?;
        empty(w, "predecessor", &[("id", &c.from.lane.to_string())])?;
        empty(w, "successor", &[("id", &c.to.lane.to_string())])?;
        close(w, "link")?;
        poly(w, "width", "sOffset", &c.lane_width())?;
        road_mark(w, "none", None)?;
        empty(
            w,
            "speed",
            &[
                ("sOffset", "0"),
                ("max", &num(c.speed_kmh)),
                ("unit", "km/h"),
            ],
        )?;
        access(w, c.allowed, Modes::NONE)?;
        close(w, "lane")?;
        close(w, side)
    };
    if c.lane_id() > 0 {
        one_lane(w, "left", "1")?;
        centre_lane(w, "none")?;
    } else {
        centre_lane(w, "none")?;
        one_lane(w, "right", "-1")?;
    }
    close(w, "laneSection")?;
    close(w, "lanes")?;
    close(w, "road")
}

/// OpenDRIVE's `rule` attribute of a road.
fn rule(side: roadgen_ir::DrivingSide) -> &'static str {
    match side {
        roadgen_ir::DrivingSide::Right => "RHT",
        roadgen_ir::DrivingSide::Left => "LHT",
    }
}

fn junction<W: Write>(w: &mut Writer<W>, m: &OdrNet, id: usize, j: &OdrJunction) -> io::Result<()> {
    let nodes: Vec<String> = j.intersection.nodes.iter().map(i64::to_string).collect();
    let name = format!("node {}", nodes.join(" "));
    open(
        w,
        "junction",
        &[
            ("id", &id.to_string()),
            ("name", &name),
            ("type", "default"),
        ],
    )?;
    for (k, &c) in j.connecting.iter().enumerate() {
        let c = &m.connecting[c];
        open(
            w,
            "connection",
            &[
                ("id", &k.to_string()),
                ("incomingRoad", &c.from.road.to_string()),
                ("connectingRoad", &c.id.to_string()),
                ("contactPoint", "start"),
            ],
        )?;
        empty(
            w,
            "laneLink",
            &[
                ("from", &c.from.lane.to_string()),
                ("to", &c.lane_id().to_string()),
            ],
        )?;
        close(w, "connection")?;
    }
    for (high, low) in &j.priorities {
        empty(
            w,
            "priority",
            &[("high", &high.to_string()), ("low", &low.to_string())],
        )?;
    }
    // Controllers are in junction order.
    if m.controllers
        .binary_search_by_key(&id, |c| c.junction)
        .is_ok()
    {
        empty(w, "controller", &[("id", &controller_id(id))])?;
    }
    if !j.boundary.is_empty() {
        open(w, "boundary", &[])?;
        for seg in &j.boundary {
            match seg {
                Segment::Joint {
                    road,
                    at_end,
                    from_lane,
                    to_lane,
                } => empty(
                    w,
                    "segment",
                    &[
                        ("type", "joint"),
                        ("roadId", &road.to_string()),
                        ("contactPoint", if *at_end { "end" } else { "start" }),
                        ("jointLaneStart", &from_lane.to_string()),
                        ("jointLaneEnd", &to_lane.to_string()),
                    ],
                )?,
                Segment::Lane {
                    road,
                    lane,
                    reversed,
                } => {
                    // The schema takes `start`/`end` here (a number must be above 0).
                    let (from, to) = if *reversed {
                        ("end", "start")
                    } else {
                        ("start", "end")
                    };
                    empty(
                        w,
                        "segment",
                        &[
                            ("type", "lane"),
                            ("roadId", &road.to_string()),
                            ("boundaryLane", &lane.to_string()),
                            ("sStart", from),
                            ("sEnd", to),
                        ],
                    )?
                }
            }
        }
        close(w, "boundary")?;
    }
    close(w, "junction")
}

fn poly<W: Write>(w: &mut Writer<W>, name: &str, s_name: &str, p: &Poly3) -> io::Result<()> {
    empty(
        w,
        name,
        &[
            (s_name, &num(p.s)),
            ("a", &num(p.a)),
            ("b", &num(p.b)),
            ("c", &num(p.c)),
            ("d", &num(p.d)),
        ],
    )
}

/// A number with ten significant digits (enough for µm on a 10 km network and for the smallest
/// cubic coefficients), trailing zeros dropped, one spelling of zero.
pub fn num(v: f64) -> String {
    const DIGITS: i32 = 10;
    debug_assert!(v.is_finite(), "a non-finite number in the OpenDRIVE model");
    if v == 0.0 || !v.is_finite() {
        return "0".to_owned();
    }
    let exp = v.abs().log10().floor() as i32;
    let s = if (-5..DIGITS).contains(&exp) {
        let decimals = (DIGITS - 1 - exp).max(0) as usize;
        trim(format!("{v:.decimals$}"))
    } else {
        let m = format!("{:.*e}", (DIGITS - 1) as usize, v);
        let (mantissa, e) = m.split_once('e').expect("exponent");
        format!("{}e{e}", trim(mantissa.to_owned()))
    };
    if s == "-0" { "0".to_owned() } else { s }
}

fn trim(s: String) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        s
    }
}

fn open<W: Write>(w: &mut Writer<W>, name: &str, attrs: &[(&str, &str)]) -> io::Result<()> {
    let mut e = BytesStart::new(name);
    for a in attrs {
        e.push_attribute(*a);
    }
    w.write_event(Event::Start(e))
}

fn close<W: Write>(w: &mut Writer<W>, name: &str) -> io::Result<()> {
    w.write_event(Event::End(BytesEnd::new(name)))
}

fn empty<W: Write>(w: &mut Writer<W>, name: &str, attrs: &[(&str, &str)]) -> io::Result<()> {
    let mut e = BytesStart::new(name);
    for a in attrs {
        e.push_attribute(*a);
    }
    w.write_event(Event::Empty(e))
}

#[cfg(test)]
mod tests {
    use super::num;

    #[test]
    fn numbers_are_short_and_exact_enough() {
        assert_eq!(num(0.0), "0");
        assert_eq!(num(-0.0), "0");
        assert_eq!(num(3.5), "3.5");
        assert_eq!(num(-1234.56789012345), "-1234.56789");
        assert_eq!(num(1.0e-7), "1e-7");
        assert_eq!(num(0.000123456789012), "0.000123456789");
        assert_eq!(num(-2.5e-12), "-2.5e-12");
    }
}
