//! SUMO plain XML: nodes with our Intersection outlines as custom shapes, edges with the road axes
//! and lane widths, connections with our I_Lanes as custom shapes, and the traffic light programs.
//! `netconvert --node-files N --edge-files E --connection-files C --tllogic-files T` rebuilds a
//! network from them that keeps our geometry where netconvert allows custom geometry.

use crate::model::{JunctionKind, Link, SumoNet};
use crate::permissions::permission;
use crate::xml::{XSI, empty, f2, schema, shape, start};
use quick_xml::Writer;
use quick_xml::events::{BytesEnd, BytesStart, Event};
use std::io::{self, Write};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlainFile {
    Nodes,
    Edges,
    Connections,
    TrafficLights,
}

impl PlainFile {
    pub const ALL: [PlainFile; 4] = [
        PlainFile::Nodes,
        PlainFile::Edges,
        PlainFile::Connections,
        PlainFile::TrafficLights,
    ];

    /// Appended to the output name.
    pub fn extension(self) -> &'static str {
        match self {
            PlainFile::Nodes => "nod.xml",
            PlainFile::Edges => "edg.xml",
            PlainFile::Connections => "con.xml",
            PlainFile::TrafficLights => "tll.xml",
        }
    }

    fn root(self) -> (&'static str, &'static str) {
        match self {
            PlainFile::Nodes => ("nodes", "nodes_file.xsd"),
            PlainFile::Edges => ("edges", "edges_file.xsd"),
            PlainFile::Connections => ("connections", "connections_file.xsd"),
            PlainFile::TrafficLights => ("tlLogics", "tllogic_file.xsd"),
        }
    }
}

/// One plain XML file of the network `m` was built from.
pub fn write_plain(m: &SumoNet, file: PlainFile, out: &mut dyn Write) -> io::Result<()> {
    let mut w = start(out)?;
    let (name, xsd) = file.root();
    let mut root = BytesStart::new(name);
    root.push_attribute(("version", "1.20"));
    root.push_attribute(XSI);
    let xsd = schema(xsd);
    root.push_attribute(("xsi:noNamespaceSchemaLocation", xsd.as_str()));
    w.write_event(Event::Start(root))?;
    if m.net.driving_side == roadgen_ir::DrivingSide::Left {
        // Plain XML has no place for the rule of the road: netconvert must be told.
        w.write_event(Event::Comment(quick_xml::events::BytesText::new(
            " left-hand traffic: build with netconvert --lefthand ",
        )))?;
    }
    match file {
        PlainFile::Nodes => nodes(&mut w, m)?,
        PlainFile::Edges => edges(&mut w, m)?,
        PlainFile::Connections => connections(&mut w, m)?,
        PlainFile::TrafficLights => traffic_lights(&mut w, m)?,
    }
    w.write_event(Event::End(BytesEnd::new(name)))?;
    w.into_inner().write_all(b"\n")
}

fn nodes<W: Write>(w: &mut Writer<W>, m: &SumoNet) -> io::Result<()> {
    crate::net::location(w, m.net)?;
    for j in &m.junctions {
        let mut attrs = vec![
            ("id", j.id.clone()),
            ("x", f2(j.pos.x)),
            ("y", f2(j.pos.y)),
            ("type", j.kind.sumo_name().to_owned()),
        ];
        if j.intersection.is_some() {
            attrs.push(("shape", shape(&j.shape)));
        }
        let attrs: Vec<(&str, &str)> = attrs.iter().map(|(k, v)| (*k, v.as_str())).collect();
        empty(w, "node", &attrs)?;
    }
    Ok(())
}

fn edges<W: Write>(w: &mut Writer<W>, m: &SumoNet) -> io::Result<()> {
    for e in &m.edges {
        let r = &m.net.roads[e.road];
        // Every lane carries our shape (netconvert keeps custom lane shapes); the edge's own shape
        // is its middle lane's, for tools that only read edges.
        let axis = m.net.lanes[e.lanes[e.lanes.len() / 2].index()]
            .centre
            .clone();
        let mut attrs = vec![
            ("id", e.id.clone()),
            ("from", m.junctions[e.from].id.clone()),
            ("to", m.junctions[e.to].id.clone()),
            ("priority", r.attrs.priority.to_string()),
            ("type", format!("highway.{}", r.attrs.class)),
            ("numLanes", e.lanes.len().to_string()),
            ("speed", f2(r.attrs.speed_kmh / 3.6)),
            ("shape", shape(&axis)),
            ("spreadType", "center".to_owned()),
        ];
        if let Some(name) = &r.attrs.name {
            attrs.push(("name", name.clone()));
        }
        let attrs: Vec<(&str, &str)> = attrs.iter().map(|(k, v)| (*k, v.as_str())).collect();
        w.create_element("edge")
            .with_attributes(attrs)
            .write_inner_content(|w| {
                for (i, l) in e.lanes.iter().enumerate() {
                    let lane = &m.net.lanes[*l];
                    let (key, value) = permission(lane.allowed);
                    empty(
                        w,
                        "lane",
                        &[
                            ("index", &i.to_string()),
                            (key, &value),
                            ("speed", &f2(lane.speed_kmh / 3.6)),
                            ("width", &f2(lane.width)),
                            ("shape", &shape(&lane.centre)),
                        ],
                    )?;
                }
                Ok(())
            })?;
    }
    Ok(())
}

/// `from`, `to`, `fromLane`, `toLane` of a link's connection.
fn ends(m: &SumoNet, link: &Link) -> [(&'static str, String); 4] {
    [
        ("from", m.edge_of(link.from).id.clone()),
        ("to", m.edge_of(link.to).id.clone()),
        ("fromLane", m.lane_place[link.from].1.to_string()),
        ("toLane", m.lane_place[link.to].1.to_string()),
    ]
}

fn connections<W: Write>(w: &mut Writer<W>, m: &SumoNet) -> io::Result<()> {
    for j in &m.junctions {
        for link in &j.links {
            let mut attrs = ends(m, link).to_vec();
            attrs.push(("shape", shape(&link.centre)));
            // netconvert gives a connection what both its lanes admit; one that a turn
            // restriction closes to some of them (`except=bus`) says whom it keeps.
            let lanes = m.net.lanes[link.from]
                .allowed
                .intersection(m.net.lanes[link.to].allowed);
            if link.allowed != lanes {
                attrs.push(("permissions", crate::permissions::classes(link.allowed)));
            }
            let attrs: Vec<(&str, &str)> = attrs.iter().map(|(k, v)| (*k, v.as_str())).collect();
            empty(w, "connection", &attrs)?;
        }
    }
    // Crossings, with the link index our signal programs give them; netconvert builds the
    // walking areas between them itself.
    for (ji, j) in m.junctions.iter().enumerate() {
        for (k, c) in j.crossings.iter().enumerate() {
            let c = &m.net.crossings[c.index()];
            let crossed = m.crossed_edges(ji, c);
            let (edges, width) = (crossed.join(" "), crate::xml::f2(c.width));
            let index = m.crossing_link(ji, k).to_string();
            let mut attrs = vec![
                ("node", j.id.as_str()),
                ("edges", edges.as_str()),
                (
                    "priority",
                    if c.pedestrians_first() {
                        "true"
                    } else {
                        "false"
                    },
                ),
                ("width", width.as_str()),
            ];
            if j.kind == JunctionKind::TrafficLight {
                attrs.push(("linkIndex", index.as_str()));
            }
            empty(w, "crossing", &attrs)?;
        }
    }
    Ok(())
}

fn traffic_lights<W: Write>(w: &mut Writer<W>, m: &SumoNet) -> io::Result<()> {
    crate::net::traffic_lights(w, m)?;
    for j in m
        .junctions
        .iter()
        .filter(|j| j.kind == JunctionKind::TrafficLight)
    {
        for (k, link) in j.links.iter().enumerate() {
            let mut attrs = ends(m, link).to_vec();
            attrs.push(("tl", j.id.clone()));
            attrs.push(("linkIndex", k.to_string()));
            let attrs: Vec<(&str, &str)> = attrs.iter().map(|(k, v)| (*k, v.as_str())).collect();
            empty(w, "connection", &attrs)?;
        }
    }
    Ok(())
}
