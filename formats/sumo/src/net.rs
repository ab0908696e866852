//! `.net.xml`: the network as SUMO loads it, in the order netconvert writes it (location, types,
//! internal edges, edges, traffic light programs, junctions, connections).

use crate::model::{JunctionKind, Link, SumoNet, dir};
use crate::permissions::{classes, permission};
use crate::tls;
use crate::xml::{XSI, empty, f2, point, schema, shape3, start};
use quick_xml::Writer;
use quick_xml::events::{BytesEnd, BytesStart, Event};
use roadgen_ir::{Modes, Network, Point2, polyline_length};
use std::collections::BTreeMap;
use std::io::{self, Write};

/// The net file version SUMO 1.20 and later write and read.
const NET_VERSION: &str = "1.20";
/// Lateral acceleration (m/s²) a turn's speed is limited by, as netconvert's `limitTurnSpeed`.
const TURN_ACCELERATION: f64 = 5.5;

/// The `.net.xml` of the network `m` was built from.
pub fn write_net(m: &SumoNet, out: &mut dyn Write) -> io::Result<()> {
    let net = m.net;
    let mut w = start(out)?;
    let mut root = BytesStart::new("net");
    root.push_attribute(("version", NET_VERSION));
    root.push_attribute(("junctionCornerDetail", "5"));
    if !net.walking_areas.is_empty() {
        // The pedestrians' router then keeps them to crossings (else they cross anywhere).
        root.push_attribute(("walkingareas", "true"));
    }
    if net.driving_side == roadgen_ir::DrivingSide::Left {
        root.push_attribute(("lefthand", "true"));
    }
    root.push_attribute(("limitTurnSpeed", "5.50"));
    root.push_attribute(XSI);
    let xsd = schema("net_file.xsd");
    root.push_attribute(("xsi:noNamespaceSchemaLocation", xsd.as_str()));
    w.write_event(Event::Start(root))?;
    location(&mut w, net)?;
    types(&mut w, net)?;
    internal_edges(&mut w, m)?;
    edges(&mut w, m)?;
    traffic_lights(&mut w, m)?;
    junctions(&mut w, m)?;
    connections(&mut w, m)?;
    w.write_event(Event::End(BytesEnd::new("net")))?;
    w.into_inner().write_all(b"\n")
}

/// SUMO's coordinates are projected coordinates plus `netOffset`; ours are projected minus the
/// origin, so the offset is minus the origin and our coordinates go in as they are.
pub(crate) fn location<W: Write>(w: &mut Writer<W>, net: &Network) -> io::Result<()> {
    let g = &net.georef;
    let (l, ll) = (g.local_bbox, g.lonlat_bbox);
    let offset = point(Point2::new(-g.origin.x, -g.origin.y));
    let conv = format!(
        "{},{},{},{}",
        f2(l.min_x),
        f2(l.min_y),
        f2(l.max_x),
        f2(l.max_y)
    );
    let orig = format!(
        "{:.6},{:.6},{:.6},{:.6}",
        ll.min_x, ll.min_y, ll.max_x, ll.max_y
    );
    empty(
        w,
        "location",
        &[
            ("netOffset", &offset),
            ("convBoundary", &conv),
            ("origBoundary", &orig),
            ("projParameter", &g.proj),
        ],
    )
}

fn type_id(class: &str) -> String {
    format!("highway.{class}")
}

fn types<W: Write>(w: &mut Writer<W>, net: &Network) -> io::Result<()> {
    // A type admits whom any lane of its roads admits (each lane says its own).
    let mut types = BTreeMap::new();
    for r in &net.roads {
        let t = types
            .entry(r.attrs.class.as_str())
            .or_insert((r.attrs.priority, Modes::NONE));
        for l in net.links[r.left_link]
            .lanes
            .iter()
            .chain(&net.links[r.right_link].lanes)
        {
            t.1 = t.1.union(net.lanes[*l].allowed);
        }
    }
    for (class, (priority, modes)) in types {
        let (key, value) = permission(modes);
        empty(
            w,
            "type",
            &[
                ("id", &type_id(class)),
                ("priority", &priority.to_string()),
                (key, &value),
            ],
        )?;
    }
    Ok(())
}

fn mps(kmh: f64) -> f64 {
    kmh / 3.6
}

/// Changes of heading up to this (radians: 15°, netconvert's `junctions.limit-turn-speed.min-angle`)
/// do not limit the speed, and it is taken off larger ones: a lane that bends a little at a node
/// where a way is split is driven at the road's speed.
const TURN_MIN_ANGLE: f64 = 15.0 * std::f64::consts::PI / 180.0;

/// The speed a vehicle can take an I_Lane at: v = √(a·R), with R its mean radius (length over the
/// change of heading less `TURN_MIN_ANGLE`, as netconvert computes it for its connections), capped
/// by the speed limits of the lanes it joins.
fn turn_speed(link: &Link, limit: f64) -> f64 {
    let c = &link.centre;
    let heading = |p: Point2, q: Point2| (q.y - p.y).atan2(q.x - p.x);
    let (h0, h1) = (heading(c[0], c[1]), heading(c[c.len() - 2], c[c.len() - 1]));
    let mut turn = (h1 - h0).abs() % std::f64::consts::TAU;
    if turn > std::f64::consts::PI {
        turn = std::f64::consts::TAU - turn;
    }
    let turn = turn - TURN_MIN_ANGLE;
    if turn < 1e-3 {
        return limit;
    }
    let radius = link.length / turn;
    limit.min((TURN_ACCELERATION * radius).sqrt()).max(1.0)
}

/// The speed written on crossings and walking areas (m/s), as netconvert writes it: pedestrians
/// keep their own pace below it.
const WALKING_SPEED: &str = "2.78";

/// Crossings and walking areas: one lane each, for pedestrians.
fn walking_edges<W: Write>(w: &mut Writer<W>, m: &SumoNet, ji: usize) -> io::Result<()> {
    let j = &m.junctions[ji];
    let z = j.z;
    let flat = |pts: &[Point2]| z.map(|z| vec![z; pts.len()]);
    for (k, c) in j.crossings.iter().enumerate() {
        let c = &m.net.crossings[c.index()];
        let id = m.crossing_edge_id(ji, k);
        let crossed = m.crossed_edges(ji, c);
        let (length, width) = (f2(polyline_length(&c.centre).max(0.1)), f2(c.width));
        let edge = [("crossingEdges", crossed.join(" "))];
        let lane = [("length", length), ("width", width)];
        let shape = shape3(&c.centre, flat(&c.centre).as_deref());
        pedestrian_edge(w, &id, "crossing", &edge, &lane, &shape)?;
    }
    for (k, a) in j.walking_areas.iter().enumerate() {
        let a = &m.net.walking_areas[a.index()];
        let id = m.walking_edge_id(ji, k);
        // Its length is what a pedestrian walks across it: the widest span of its outline.
        let span = a
            .polygon
            .iter()
            .flat_map(|p| a.polygon.iter().map(move |q| p.distance(*q)))
            .fold(0.1_f64, f64::max);
        let mut ring = a.polygon.clone();
        ring.push(ring[0]);
        let shape = shape3(&ring, flat(&ring).as_deref());
        pedestrian_edge(w, &id, "walkingarea", &[], &[("length", f2(span))], &shape)?;
    }
    Ok(())
}

/// A crossing's or walking area's edge: one lane, for pedestrians.
fn pedestrian_edge<W: Write>(
    w: &mut Writer<W>,
    id: &str,
    function: &str,
    edge: &[(&str, String)],
    lane: &[(&str, String)],
    shape: &str,
) -> io::Result<()> {
    let mut attrs = vec![("id", id), ("function", function)];
    attrs.extend(edge.iter().map(|(k, v)| (*k, v.as_str())));
    let lane_id = format!("{id}_0");
    let mut lane_attrs = vec![
        ("id", lane_id.as_str()),
        ("index", "0"),
        ("allow", "pedestrian"),
        ("speed", WALKING_SPEED),
    ];
    lane_attrs.extend(lane.iter().map(|(k, v)| (*k, v.as_str())));
    lane_attrs.push(("shape", shape));
    w.create_element("edge")
        .with_attributes(attrs)
        .write_inner_content(|w| empty(w, "lane", &lane_attrs))?;
    Ok(())
}

fn internal_edges<W: Write>(w: &mut Writer<W>, m: &SumoNet) -> io::Result<()> {
    for (ji, j) in m.junctions.iter().enumerate() {
        for (k, link) in j.links.iter().enumerate() {
            let (from, to) = (&m.net.lanes[link.from], &m.net.lanes[link.to]);
            let (key, value) = permission(link.allowed);
            let limit = mps(from.speed_kmh).min(mps(to.speed_kmh));
            let id = m.internal_edge_id(ji, k);
            w.create_element("edge")
                .with_attributes([("id", id.as_str()), ("function", "internal")])
                .write_inner_content(|w| {
                    empty(
                        w,
                        "lane",
                        &[
                            ("id", &format!("{id}_0")),
                            ("index", "0"),
                            (key, &value),
                            ("speed", &f2(turn_speed(link, limit))),
                            ("length", &f2(link.length.max(0.1))),
                            ("width", &f2(from.width)),
                            ("shape", &shape3(&link.centre, link.heights.as_deref())),
                        ],
                    )
                })?;
        }
        walking_edges(w, m, ji)?;
    }
    Ok(())
}

fn edges<W: Write>(w: &mut Writer<W>, m: &SumoNet) -> io::Result<()> {
    for e in &m.edges {
        let r = &m.net.roads[e.road];
        let (from, to) = (&m.junctions[e.from].id, &m.junctions[e.to].id);
        let priority = r.attrs.priority.to_string();
        let kind = type_id(&r.attrs.class);
        let mut attrs = vec![
            ("id", e.id.as_str()),
            ("from", from.as_str()),
            ("to", to.as_str()),
            ("priority", priority.as_str()),
            ("type", kind.as_str()),
        ];
        if let Some(name) = &r.attrs.name {
            attrs.push(("name", name.as_str()));
        }
        w.create_element("edge")
            .with_attributes(attrs)
            .write_inner_content(|w| {
                for (i, l) in e.lanes.iter().enumerate() {
                    let lane = &m.net.lanes[*l];
                    let (key, value) = permission(lane.allowed);
                    let speed = f2(mps(lane.speed_kmh));
                    let id = format!("{}_{i}", e.id);
                    let index = i.to_string();
                    let length = f2(polyline_length(&lane.centre).max(0.1));
                    let width = f2(lane.width);
                    let shape = shape3(&lane.centre, lane.heights.as_deref());
                    let attrs = [
                        ("id", id.as_str()),
                        ("index", &index),
                        (key, &value),
                        ("speed", &speed),
                        ("length", &length),
                        ("width", &width),
                        ("shape", &shape),
                    ];
                    if lane.destination_only.is_empty() {
                        empty(w, "lane", &attrs)?;
                    } else {
                        // SUMO has no rule for it: a parameter says who may use the lane only
                        // to reach somewhere on it (access=destination, private, ...).
                        let who = classes(lane.destination_only);
                        w.create_element("lane")
                            .with_attributes(attrs)
                            .write_inner_content(|w| {
                                empty(w, "param", &[("key", "destination_only"), ("value", &who)])
                            })?;
                    }
                }
                Ok(())
            })?;
    }
    Ok(())
}

pub(crate) fn traffic_lights<W: Write>(w: &mut Writer<W>, m: &SumoNet) -> io::Result<()> {
    for j in m
        .junctions
        .iter()
        .filter(|j| j.kind == JunctionKind::TrafficLight)
    {
        w.create_element("tlLogic")
            .with_attributes([
                ("id", j.id.as_str()),
                ("type", "static"),
                ("programID", "0"),
                ("offset", "0"),
            ])
            .write_inner_content(|w| {
                for (duration, state) in tls::phases(m, j) {
                    empty(
                        w,
                        "phase",
                        &[("duration", &duration.to_string()), ("state", &state)],
                    )?;
                }
                Ok(())
            })?;
    }
    Ok(())
}

/// A request row as SUMO writes it: one character per link, link 0 rightmost.
fn bits(row: &[bool]) -> String {
    row.iter()
        .rev()
        .map(|b| if *b { '1' } else { '0' })
        .collect()
}

fn junctions<W: Write>(w: &mut Writer<W>, m: &SumoNet) -> io::Result<()> {
    for (ji, j) in m.junctions.iter().enumerate() {
        // Lanes into the junction: the normal lanes, then the walking areas crossings start from;
        // its internal lanes: the links', then the crossings' (netconvert's order).
        let mut inc: Vec<String> = j.inc_lanes.iter().map(|l| m.lane_id(*l)).collect();
        let mut int: Vec<String> = (0..j.links.len())
            .map(|k| format!("{}_0", m.internal_edge_id(ji, k)))
            .collect();
        for (k, c) in j.crossings.iter().enumerate() {
            let from = m.walking_index(ji, m.net.crossings[c.index()].from);
            let w = format!("{}_0", m.walking_edge_id(ji, from));
            if !inc.contains(&w) {
                inc.push(w);
            }
            int.push(format!("{}_0", m.crossing_edge_id(ji, k)));
        }
        let (x, y) = (f2(j.pos.x), f2(j.pos.y));
        let z = j.z.map(f2);
        let flat = j.z.map(|z| vec![z; j.shape.len()]);
        let (inc, int) = (inc.join(" "), int.join(" "));
        let outline = shape3(&j.shape, flat.as_deref());
        let mut attrs = vec![
            ("id", j.id.as_str()),
            ("type", j.kind.sumo_name()),
            ("x", x.as_str()),
            ("y", y.as_str()),
        ];
        if let Some(z) = &z {
            attrs.push(("z", z.as_str()));
        }
        attrs.extend([
            ("incLanes", inc.as_str()),
            ("intLanes", int.as_str()),
            ("shape", outline.as_str()),
        ]);
        let e = w.create_element("junction").with_attributes(attrs);
        let n = j.links.len() + j.crossings.len();
        if n == 0 || j.kind == JunctionKind::Unregulated {
            e.write_empty()?;
            continue;
        }
        e.write_inner_content(|w| {
            for k in 0..n {
                empty(
                    w,
                    "request",
                    &[
                        ("index", &k.to_string()),
                        ("response", &bits(&j.response[k])),
                        ("foes", &bits(&j.foes[k])),
                        ("cont", "0"),
                    ],
                )?;
            }
            Ok(())
        })?;
    }
    Ok(())
}

fn connections<W: Write>(w: &mut Writer<W>, m: &SumoNet) -> io::Result<()> {
    // From each normal lane through its internal lane, in edge and lane order.
    let mut by_lane: roadgen_ir::IdVec<roadgen_ir::Lane, _> =
        roadgen_ir::IdVec::filled(Vec::new(), m.net.lanes.len());
    for (ji, j) in m.junctions.iter().enumerate() {
        for (k, link) in j.links.iter().enumerate() {
            by_lane[link.from].push((ji, k));
        }
    }
    for e in &m.edges {
        for l in &e.lanes {
            for &(ji, k) in &by_lane[*l] {
                let j = &m.junctions[ji];
                let link = &j.links[k];
                let to = m.edge_of(link.to);
                let from_lane = m.lane_place[link.from].1.to_string();
                let to_lane = m.lane_place[link.to].1.to_string();
                let via = format!("{}_0", m.internal_edge_id(ji, k));
                let index = k.to_string();
                let mut attrs = vec![
                    ("from", e.id.as_str()),
                    ("to", to.id.as_str()),
                    ("fromLane", from_lane.as_str()),
                    ("toLane", to_lane.as_str()),
                    ("via", via.as_str()),
                ];
                let stop_sign = || {
                    crate::model::sign_ahead(m.net, link.from)
                        .is_some_and(|s| s.kind == roadgen_ir::PrioritySign::Stop)
                };
                let state = if j.kind == JunctionKind::TrafficLight {
                    attrs.push(("tl", j.id.as_str()));
                    attrs.push(("linkIndex", index.as_str()));
                    "O"
                } else if j.kind == JunctionKind::AllWayStop {
                    "w"
                } else if j.kind == JunctionKind::PriorityStop && stop_sign() {
                    "s"
                } else if j.response[k].iter().any(|b| *b) {
                    "m"
                } else {
                    "M"
                };
                attrs.push(("dir", dir(link.turn)));
                attrs.push(("state", state));
                empty(w, "connection", &attrs)?;
            }
        }
    }
    // From each internal lane onto the lane it leads to.
    for (ji, j) in m.junctions.iter().enumerate() {
        for (k, link) in j.links.iter().enumerate() {
            let to = m.edge_of(link.to);
            let to_lane = m.lane_place[link.to].1.to_string();
            empty(
                w,
                "connection",
                &[
                    ("from", &m.internal_edge_id(ji, k)),
                    ("to", &to.id),
                    ("fromLane", "0"),
                    ("toLane", &to_lane),
                    ("dir", dir(link.turn)),
                    ("state", "M"),
                ],
            )?;
        }
    }
    for ji in 0..m.junctions.len() {
        walking_connections(w, m, ji)?;
    }
    Ok(())
}

/// Pedestrians' ways through junction `ji`: their lanes into and out of its walking areas, walking
/// areas onto crossings (the crossing's link), crossings onto walking areas.
fn walking_connections<W: Write>(w: &mut Writer<W>, m: &SumoNet, ji: usize) -> io::Result<()> {
    let j = &m.junctions[ji];
    // As the vehicles' connections: the signal's link after the lanes, then direction and state.
    let connect = |w: &mut Writer<W>, ends: [&str; 4], signal: &[(&str, &str)], state: &str| {
        let mut attrs = vec![
            ("from", ends[0]),
            ("to", ends[1]),
            ("fromLane", ends[2]),
            ("toLane", ends[3]),
        ];
        attrs.extend_from_slice(signal);
        attrs.extend([("dir", "s"), ("state", state)]);
        empty(w, "connection", &attrs)
    };
    for (k, a) in j.walking_areas.iter().enumerate() {
        let area = m.walking_edge_id(ji, k);
        for &s in &m.net.walking_areas[a.index()].lanes {
            let (edge, index) = (&m.edge_of(s).id, m.lane_place[s].1.to_string());
            if m.net.lanes[s].to == j.intersection {
                connect(w, [edge, &area, &index, "0"], &[], "M")?;
            } else {
                connect(w, [&area, edge, "0", &index], &[], "M")?;
            }
        }
    }
    for (k, c) in j.crossings.iter().enumerate() {
        let c = &m.net.crossings[c.index()];
        let crossing = m.crossing_edge_id(ji, k);
        let from = m.walking_edge_id(ji, m.walking_index(ji, c.from));
        let to = m.walking_edge_id(ji, m.walking_index(ji, c.to));
        let index = m.crossing_link(ji, k).to_string();
        let (signal, state): (&[(&str, &str)], &str) = if j.kind == JunctionKind::TrafficLight {
            (&[("tl", &j.id), ("linkIndex", &index)], "O")
        } else if c.pedestrians_first() {
            (&[], "M")
        } else {
            (&[], "m")
        };
        connect(w, [&from, &crossing, "0", "0"], signal, state)?;
        connect(w, [&crossing, &to, "0", "0"], &[], "M")?;
    }
    Ok(())
}
