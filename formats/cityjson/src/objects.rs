//! The CityJSON object and its City Objects, written in one pass with serde (the Andorra file
//! has millions of triangles, so no `serde_json::Value` tree of the whole file).

use crate::vertices::{SCALE, Vertices};
use roadgen_ir::{GroundMesh, Intersection, Network, PartKind, Road, Surface, TriMesh};
use serde::Serialize;
use serde::ser::SerializeMap;
use serde_json::{Map, Value, json};
use std::collections::{BTreeMap, BTreeSet};
use std::io::{self, Write};

/// The geometries' level of detail: the road surfaces in 3D with their semantics.
const LOD: &str = "2";

#[derive(Serialize)]
struct CityObject {
    #[serde(rename = "type")]
    kind: &'static str,
    #[serde(skip_serializing_if = "Map::is_empty")]
    attributes: Map<String, Value>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    parents: Vec<String>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    children: Vec<String>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    geometry: Vec<Geometry>,
}

impl CityObject {
    fn new(kind: &'static str, attributes: Value) -> Self {
        let Value::Object(mut attributes) = attributes else {
            unreachable!("attributes are written as an object")
        };
        // An attribute without a value (a road without a name) is left out.
        attributes.retain(|_, v| !v.is_null());
        Self {
            kind,
            attributes,
            parents: Vec::new(),
            children: Vec::new(),
            geometry: Vec::new(),
        }
    }
}

/// Every surface is a triangle (planar by construction).
#[derive(Serialize)]
struct Geometry {
    #[serde(rename = "type")]
    kind: &'static str,
    lod: &'static str,
    boundaries: Vec<[[u32; 3]; 1]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    semantics: Option<Semantics>,
}

#[derive(Serialize)]
struct Semantics {
    surfaces: Vec<Value>,
    values: Vec<u32>,
}

/// A geometry being built: triangles under their semantic surface.
struct Builder<'v> {
    vertices: &'v mut Vertices,
    boundaries: Vec<[[u32; 3]; 1]>,
    surfaces: Vec<Value>,
    values: Vec<u32>,
}

impl<'v> Builder<'v> {
    fn new(vertices: &'v mut Vertices) -> Self {
        Self {
            vertices,
            boundaries: Vec::new(),
            surfaces: Vec::new(),
            values: Vec::new(),
        }
    }

    /// Adds the triangles under a semantic surface: the same one as before when it is equal (a
    /// deck's two sides), else a new one (none when no triangle is left).
    fn add(&mut self, semantic: Value, triangles: impl IntoIterator<Item = [[f64; 3]; 3]>) {
        let known = self.surfaces.iter().position(|s| *s == semantic);
        let index = known.unwrap_or(self.surfaces.len()) as u32;
        let before = self.boundaries.len();
        for t in triangles {
            if let Some(ring) = self.vertices.triangle(t) {
                self.boundaries.push([ring]);
                self.values.push(index);
            }
        }
        if known.is_none() && self.boundaries.len() > before {
            self.surfaces.push(semantic);
        }
    }

    /// The geometry, with its semantics unless `plain`; none when it has no surface.
    fn finish(self, kind: &'static str, plain: bool) -> Option<Geometry> {
        (!self.boundaries.is_empty()).then(|| Geometry {
            kind,
            lod: LOD,
            boundaries: self.boundaries,
            semantics: (!plain).then_some(Semantics {
                surfaces: self.surfaces,
                values: self.values,
            }),
        })
    }
}

fn mesh_triangles(m: &TriMesh) -> impl Iterator<Item = [[f64; 3]; 3]> + '_ {
    m.triangles
        .iter()
        .map(|t| t.map(|i| m.positions[i as usize]))
}

fn ground_triangles<'a>(
    g: &'a GroundMesh,
    faces: &'a [usize],
) -> impl Iterator<Item = [[f64; 3]; 3]> + 'a {
    faces
        .iter()
        .map(|&f| g.triangles[f].map(|i| g.positions[i as usize]))
}

/// City Objects in the order they are written (a map in the file).
struct Ordered(Vec<(String, CityObject)>);

impl Serialize for Ordered {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (id, o) in &self.0 {
            map.serialize_entry(id, o)?;
        }
        map.end()
    }
}

#[derive(Serialize)]
struct Transform {
    scale: [f64; 3],
    translate: [f64; 3],
}

#[derive(Serialize)]
struct CityJson<'a> {
    #[serde(rename = "type")]
    kind: &'static str,
    version: &'static str,
    transform: Transform,
    metadata: Value,
    #[serde(rename = "CityObjects")]
    city_objects: Ordered,
    vertices: &'a [[i64; 3]],
}

fn road_id(r: &Road) -> String {
    format!("road-{}", r.id.0)
}

fn intersection_id(i: &Intersection) -> String {
    format!("intersection-{}", i.id.0)
}

fn way_id(way: i64) -> String {
    format!("way-{way}")
}

pub fn write_city_json(net: &Network, out: &mut dyn Write) -> io::Result<()> {
    let mut vertices = Vertices::default();
    let faces = net
        .ground
        .as_ref()
        .map(faces_by_surface)
        .unwrap_or_default();
    let mut objects: Vec<(String, CityObject)> = Vec::new();
    if let (Some(g), Some(f)) = (&net.ground, faces.get(&Surface::Terrain)) {
        let mut b = Builder::new(&mut vertices);
        b.add(Value::Null, ground_triangles(g, f));
        let mut terrain = CityObject::new(
            "TINRelief",
            json!({ "texture": g.texture.as_ref().map(|t| &t.source) }),
        );
        terrain.geometry.extend(b.finish("CompositeSurface", true));
        objects.push(("terrain".into(), terrain));
    }

    // The ways, in the order their first section comes, each with its sections and
    // Intersections as children.
    let mut ways: Vec<i64> = Vec::new();
    let mut children: BTreeMap<i64, Vec<String>> = BTreeMap::new();
    for r in &net.roads {
        let c = children.entry(r.way_id).or_insert_with(|| {
            ways.push(r.way_id);
            Vec::new()
        });
        c.push(road_id(r));
    }
    let mut parents_of: Vec<Vec<String>> = Vec::new();
    for i in &net.intersections {
        let meeting: BTreeSet<i64> = i
            .links
            .iter()
            .map(|(l, _)| net.roads[net.links[l.0 as usize].road.0 as usize].way_id)
            .collect();
        for w in &meeting {
            children.entry(*w).or_default().push(intersection_id(i));
        }
        parents_of.push(meeting.into_iter().map(way_id).collect());
    }
    for w in &ways {
        let first = net
            .roads
            .iter()
            .find(|r| r.way_id == *w)
            .expect("a way comes from its roads");
        let a = &first.attrs;
        let mut way = CityObject::new(
            "Road",
            json!({
                "osm_id": w, "name": a.name, "ref": a.reference, "function": a.class,
                "bridge": a.bridge, "tunnel": a.tunnel, "layer": a.layer,
            }),
        );
        way.children = children.remove(w).unwrap_or_default();
        objects.push((way_id(*w), way));
    }

    for r in &net.roads {
        objects.extend(section(net, r, &faces, &mut vertices));
    }
    for (i, parents) in net.intersections.iter().zip(parents_of) {
        let mut o = CityObject::new(
            "Road",
            json!({
                "class": "intersection", "osm_nodes": i.nodes, "height": i.height,
                "roundabout": i.roundabout, "traffic_signals": i.traffic_signals,
            }),
        );
        o.parents = parents;
        let on_ground = faces.contains_key(&Surface::Intersection(i.id));
        o.attributes.insert("ground".into(), on_ground.into());
        let mut b = Builder::new(&mut vertices);
        let surface = json!({ "type": "TrafficArea", "function": "intersection" });
        if let (Some(g), Some(f)) = (&net.ground, faces.get(&Surface::Intersection(i.id))) {
            b.add(surface, ground_triangles(g, f));
        } else if let Some(Some(flat)) = net
            .scene
            .as_ref()
            .and_then(|s| s.intersections.get(i.id.0 as usize))
        {
            b.add(surface, mesh_triangles(flat));
        }
        o.geometry.extend(b.finish("MultiSurface", false));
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
            "start": r.start.map(|i| format!("intersection-{}", i.0)),
            "end": r.end.map(|i| format!("intersection-{}", i.0)),
        }),
    );
    o.parents = vec![way_id(r.way_id)];
    let links = [(r.left_link, "left"), (r.right_link, "right")];
    // Its surface is cut out of the terrain (shares the TIN's vertices along its edges).
    let on_ground = links
        .iter()
        .any(|(l, _)| faces.contains_key(&Surface::Link(*l)));
    o.attributes.insert("ground".into(), on_ground.into());
    let parts = net
        .scene
        .as_ref()
        .and_then(|s| s.roads.get(r.id.0 as usize))
        .map_or(&[][..], |p| p);
    let mut carriageways = parts.iter().filter(|p| p.kind == PartKind::Carriageway);
    let mut b = Builder::new(vertices);
    for (link, side) in links {
        let surface = json!({ "type": "TrafficArea", "link": link.0, "side": side });
        let ground = faces.get(&Surface::Link(link));
        let deck = carriageways.next();
        match (&net.ground, ground, deck) {
            // The scene has a carriageway exactly where the ground mesh does not carry the Link.
            (_, _, Some(d)) => b.add(surface, mesh_triangles(&d.mesh)),
            (Some(g), Some(f), None) => b.add(surface, ground_triangles(g, f)),
            _ => {}
        }
    }
    for p in parts.iter().filter(|p| p.kind == PartKind::Marking) {
        b.add(
            json!({ "type": "TransportationMarking" }),
            mesh_triangles(&p.mesh),
        );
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
            PartKind::Carriageway | PartKind::Marking => continue,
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
        out.push((format!("{prefix}-{}", r.id.0), s));
    }
    out
}

/// The ground mesh's triangles by what they are part of.
fn faces_by_surface(g: &GroundMesh) -> BTreeMap<Surface, Vec<usize>> {
    let mut out: BTreeMap<Surface, Vec<usize>> = BTreeMap::new();
    for (f, s) in g.surfaces.iter().enumerate() {
        out.entry(*s).or_default().push(f);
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
