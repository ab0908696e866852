//! The network as City Objects: the terrain, a Road per way with its sections and Intersections,
//! bridges and tunnels.

use crate::model::{
    Builder, CityJson, CityObject, Ordered, Transform, ground_triangles, mesh_triangles,
};
use crate::vertices::{SCALE, Vertices};
use roadgen_ir::{GroundMesh, Intersection, Network, PartKind, Paving, Road, Surface};
use serde_json::{Value, json};
use std::collections::{BTreeMap, BTreeSet};
use std::io::{self, Write};

fn road_id(r: &Road) -> String {
    format!("road-{}", r.id.index())
}

fn intersection_id(i: &Intersection) -> String {
    format!("intersection-{}", i.id.index())
}

fn way_id(way: i64) -> String {
    format!("way-{way}")
}

pub fn write_city_json(net: &Network, out: &mut dyn Write) -> io::Result<()> {
    let mut vertices = Vertices::default();
    let faces = net
        .ground_mesh
        .as_ref()
        .map(GroundMesh::faces_by_surface)
        .unwrap_or_default();
    let mut objects: Vec<(String, CityObject)> = Vec::new();
    if let (Some(g), Some(f)) = (&net.ground_mesh, faces.get(&Surface::Terrain)) {
        objects.push(("terrain".into(), terrain(g, f, &mut vertices)));
    }
    let (ways, parents_of) = ways(net);
    objects.extend(ways);
    for r in &net.roads {
        objects.extend(section(net, r, &faces, &mut vertices));
    }
    for (i, parents) in net.intersections.iter().zip(parents_of) {
        let mut o = intersection(net, i, &faces, &mut vertices);
        o.parents = parents;
        objects.push((intersection_id(i), o));
    }
    let file = CityJson {
        kind: "CityJSON",
        version: "2.0",
        transform: Transform {
            scale: [SCALE; 3],
            translate: [net.georef.origin.x, net.georef.origin.y, 0.0],
        },
        metadata: metadata(net, &vertices),
        city_objects: Ordered(objects),
        vertices: &vertices.list,
    };
    let mut w = io::BufWriter::new(out);
    serde_json::to_writer(&mut w, &file).map_err(io::Error::other)?;
    w.write_all(b"\n")?;
    w.flush()
}

/// The terrain's triangles of the ground mesh as one TIN.
fn terrain(g: &GroundMesh, faces: &[usize], vertices: &mut Vertices) -> CityObject {
    let mut b = Builder::new(vertices);
    b.add(Value::Null, ground_triangles(g, faces));
    let mut o = CityObject::new(
        "TINRelief",
        json!({ "texture": g.texture.as_ref().map(|t| &t.source) }),
    );
    o.geometry.extend(b.finish("CompositeSurface", true));
    o
}

/// A `Road` per OSM way, in the order their first section comes, with its sections and the
/// Intersections it meets as children; and each Intersection's parents (the ways meeting there).
fn ways(net: &Network) -> (Vec<(String, CityObject)>, Vec<Vec<String>>) {
    let mut first: Vec<&Road> = Vec::new();
    let mut children: BTreeMap<i64, Vec<String>> = BTreeMap::new();
    for r in &net.roads {
        children
            .entry(r.way_id)
            .or_insert_with(|| {
                first.push(r);
                Vec::new()
            })
            .push(road_id(r));
    }
    let mut parents_of = Vec::with_capacity(net.intersections.len());
    for i in &net.intersections {
        let meeting: BTreeSet<i64> = i
            .links
            .iter()
            .map(|(l, _)| net.roads[net.links[*l].road.index()].way_id)
            .collect();
        for w in &meeting {
            children.entry(*w).or_default().push(intersection_id(i));
        }
        parents_of.push(meeting.into_iter().map(way_id).collect());
    }
    let ways = first
        .into_iter()
        .map(|r| {
            let a = &r.attrs;
            let mut way = CityObject::new(
                "Road",
                json!({
                    "osm_id": r.way_id, "name": a.name, "ref": a.reference, "function": a.class,
                    "bridge": a.bridge, "tunnel": a.tunnel, "layer": a.layer,
                }),
            );
            way.children = children.remove(&r.way_id).unwrap_or_default();
            (way_id(r.way_id), way)
        })
        .collect();
    (ways, parents_of)
}

/// An Intersection's surface: from the ground mesh, else the scene's flat one.
fn intersection(
    net: &Network,
    i: &Intersection,
    faces: &BTreeMap<Surface, Vec<usize>>,
    vertices: &mut Vertices,
) -> CityObject {
    let ground = faces.get(&Surface::Intersection(i.id));
    let mut o = CityObject::new(
        "Road",
        json!({
            "class": "intersection", "osm_nodes": i.nodes, "height": i.height,
            "roundabout": i.roundabout, "traffic_signals": i.traffic_signals,
            "ground": ground.is_some(),
        }),
    );
    let mut b = Builder::new(vertices);
    let surface = |p: Paving| match p {
        Paving::Flush => json!({ "type": "TrafficArea", "function": "intersection" }),
        Paving::Raised => json!({ "type": "AuxiliaryTrafficArea", "function": "walking area" }),
        Paving::Kerb => kerb(),
    };
    if let (Some(g), Some(f)) = (&net.ground_mesh, ground) {
        add_ground(&mut b, g, f, surface);
    }
    let parts = net
        .scene
        .as_ref()
        .and_then(|s| s.intersections.get(i.id.index()))
        .map_or(&[][..], |p| p);
    for p in parts {
        let semantic = match p.kind {
            PartKind::Carriageway => surface(Paving::Flush),
            PartKind::Walkway => surface(Paving::Raised),
            PartKind::Kerb => surface(Paving::Kerb),
            PartKind::Marking => json!({ "type": "TransportationMarking", "function": "crossing" }),
            _ => continue,
        };
        b.add(semantic, mesh_triangles(&p.mesh));
    }
    o.geometry.extend(b.finish("MultiSurface", false));
    o
}

/// A kerb's face: CityGML's auxiliary area between the traffic areas it divides.
fn kerb() -> Value {
    json!({ "type": "AuxiliaryTrafficArea", "function": "kerb" })
}

/// The ground mesh's triangles `faces`, each under the semantic surface of its paving.
fn add_ground(b: &mut Builder, g: &GroundMesh, faces: &[usize], surface: impl Fn(Paving) -> Value) {
    for p in [Paving::Flush, Paving::Raised, Paving::Kerb] {
        let of: Vec<usize> = faces
            .iter()
            .copied()
            .filter(|&f| g.pavings[f] == p)
            .collect();
        b.add(surface(p), ground_triangles(g, &of));
    }
}

/// A road segment's section (its Links' surfaces and markings), and its Bridge or Tunnel.
fn section(
    net: &Network,
    r: &Road,
    faces: &BTreeMap<Surface, Vec<usize>>,
    vertices: &mut Vertices,
) -> Vec<(String, CityObject)> {
    let a = &r.attrs;
    let id = road_id(r);
    let mut o = CityObject::new(
        "Road",
        json!({
            "class": "section", "osm_id": r.way_id, "name": a.name, "function": a.class,
            "lanes": a.lanes_forward + a.lanes_backward, "lanes_forward": a.lanes_forward,
            "lanes_backward": a.lanes_backward, "oneway": a.oneway, "width": a.width,
            "speed_kmh": a.speed_kmh, "layer": a.layer, "bridge": a.bridge, "tunnel": a.tunnel,
            "elevated": a.is_elevated(), "roundabout": a.roundabout,
            "driving_side": net.driving_side,
            "start": r.start.map(|i| format!("intersection-{}", i.index())),
            "end": r.end.map(|i| format!("intersection-{}", i.index())),
        }),
    );
    o.parents = vec![way_id(r.way_id)];
    // Who may use each lane, from the kerb of each direction, where a lane is not open to all
    // (the TrafficAreas' usage says whom each Link admits).
    let lanes: Vec<_> = [r.left_link, r.right_link]
        .iter()
        .flat_map(|l| &net.links[*l].lanes)
        .map(|l| &net.lanes[*l])
        .collect();
    if lanes
        .iter()
        .any(|l| l.allowed != roadgen_ir::Modes::ALL || !l.destination_only.is_empty())
    {
        let list: Vec<_> = lanes
            .iter()
            .map(|l| {
                json!({
                    "forward": l.forward, "index": l.index_from_kerb, "allowed": l.allowed,
                    "destination_only": l.destination_only,
                })
            })
            .collect();
        o.attributes.insert("lane_access".into(), list.into());
    }
    let links = [(r.left_link, "left"), (r.right_link, "right")];
    // Its surface is cut out of the terrain (shares the TIN's vertices along its edges).
    let on_ground = links
        .iter()
        .any(|(l, _)| faces.contains_key(&Surface::Link(*l)));
    o.attributes.insert("ground".into(), on_ground.into());
    let parts = net
        .scene
        .as_ref()
        .and_then(|s| s.roads.get(r.id.index()))
        .map_or(&[][..], |p| p);
    let mut carriageways = parts.iter().filter(|p| p.kind == PartKind::Carriageway);
    let mut b = Builder::new(vertices);
    for (link, side) in links {
        // CityGML's usage of a (auxiliary) traffic area: the road users its lanes admit, those
        // on the carriageway and those behind the kerb.
        let usage = |raised: bool| {
            net.links[link]
                .lanes
                .iter()
                .map(|l| &net.lanes[*l])
                .filter(|l| l.kind.is_raised() == raised)
                .fold(roadgen_ir::Modes::NONE, |m, l| m.union(l.allowed))
        };
        let surface = |p: Paving| match p {
            Paving::Flush => json!({
                "type": "TrafficArea", "link": link.index(), "side": side, "usage": usage(false),
            }),
            Paving::Raised => json!({
                "type": "AuxiliaryTrafficArea", "function": "sidewalk", "link": link.index(),
                "side": side, "usage": usage(true),
            }),
            Paving::Kerb => kerb(),
        };
        let ground = faces.get(&Surface::Link(link));
        let deck = carriageways.next();
        match (&net.ground_mesh, ground, deck) {
            // The scene has a carriageway exactly where the ground mesh does not carry the Link.
            (_, _, Some(d)) => b.add(surface(Paving::Flush), mesh_triangles(&d.mesh)),
            (Some(g), Some(f), None) => add_ground(&mut b, g, f, surface),
            _ => {}
        }
    }
    for p in parts {
        let semantic = match p.kind {
            PartKind::Walkway => {
                json!({ "type": "AuxiliaryTrafficArea", "function": "sidewalk", "usage": ["pedestrian"] })
            }
            PartKind::Kerb => kerb(),
            PartKind::Marking => json!({ "type": "TransportationMarking" }),
            PartKind::CycleLane => {
                json!({ "type": "TrafficArea", "function": "cycle lane", "usage": ["bicycle"] })
            }
            _ => continue,
        };
        b.add(semantic, mesh_triangles(&p.mesh));
    }
    o.geometry.extend(b.finish("MultiSurface", false));
    let mut out = vec![(id.clone(), o)];

    // The structure around the road: a bridge's deck, a tunnel's portals.
    let mut b = Builder::new(vertices);
    for p in parts {
        let kind = match p.kind {
            PartKind::DeckUnderside => "OuterCeilingSurface",
            PartKind::DeckSide | PartKind::PortalWall => "WallSurface",
            PartKind::PortalMouth => "ClosureSurface",
            PartKind::Carriageway
            | PartKind::Walkway
            | PartKind::Kerb
            | PartKind::Marking
            | PartKind::CycleLane
            | PartKind::Rail => continue,
        };
        b.add(json!({ "type": kind }), mesh_triangles(&p.mesh));
    }
    if let Some(g) = b.finish("MultiSurface", false) {
        let (kind, prefix) = if a.tunnel {
            ("Tunnel", "tunnel")
        } else {
            ("Bridge", "bridge")
        };
        let mut s = CityObject::new(
            kind,
            json!({ "road": id, "osm_id": r.way_id, "name": a.name, "layer": a.layer }),
        );
        s.geometry.push(g);
        out.push((format!("{prefix}-{}", r.id.index()), s));
    }
    out
}

fn metadata(net: &Network, vertices: &Vertices) -> Value {
    let mut m = json!({ "title": "road network generated by roadgen" });
    if let Some(epsg) = net.georef.epsg {
        m["referenceSystem"] = json!(format!("https://www.opengis.net/def/crs/EPSG/0/{epsg}"));
    }
    if let Some((lo, hi)) = vertices.bounds() {
        let origin = [net.georef.origin.x, net.georef.origin.y, 0.0];
        let real = |v: [i64; 3]| [0, 1, 2].map(|k| origin[k] + v[k] as f64 * SCALE);
        let (lo, hi) = (real(lo), real(hi));
        m["geographicalExtent"] = json!([lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]]);
    }
    m
}
