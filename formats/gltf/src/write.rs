//! `.glb`: one buffer holding every mesh's data and the terrain's picture; a node for the terrain,
//! one per road and per Intersection named by its id with its ids and class in `extras`; the
//! georeference in the asset's `extras` (positions are metres from our local origin, y up).

use crate::mesh::Mesh;
use gltf_json as json;
use json::validation::{Checked::Valid, USize64};
use roadgen_ir::{GroundMesh, Intersection, Network, Part, PartKind, Paving, Road, Surface};
use std::collections::BTreeMap;
use std::io::{self, Write};

/// Asphalt for Links, a little lighter for Intersections (so junctions read in a viewer).
const ROAD_COLOUR: [f32; 4] = [0.22, 0.22, 0.23, 1.0];
const JUNCTION_COLOUR: [f32; 4] = [0.30, 0.30, 0.31, 1.0];
const MARKING_COLOUR: [f32; 4] = [0.95, 0.95, 0.92, 1.0];
const CONCRETE_COLOUR: [f32; 4] = [0.62, 0.61, 0.58, 1.0];
const MOUTH_COLOUR: [f32; 4] = [0.03, 0.03, 0.03, 1.0];
const RAIL_COLOUR: [f32; 4] = [0.48, 0.47, 0.46, 1.0];
/// Paving slabs for sidewalks, a lighter concrete for the kerb's face, and the red of painted
/// cycle lanes.
const WALKWAY_COLOUR: [f32; 4] = [0.66, 0.64, 0.60, 1.0];
const KERB_COLOUR: [f32; 4] = [0.78, 0.77, 0.74, 1.0];
const CYCLE_LANE_COLOUR: [f32; 4] = [0.62, 0.24, 0.20, 1.0];
/// Terrain without a picture.
const GROUND_COLOUR: [f32; 4] = [0.45, 0.52, 0.35, 1.0];

struct Materials {
    road: json::Index<json::Material>,
    junction: json::Index<json::Material>,
    marking: json::Index<json::Material>,
    concrete: Option<json::Index<json::Material>>,
    mouth: Option<json::Index<json::Material>>,
    rail: Option<json::Index<json::Material>>,
    walkway: Option<json::Index<json::Material>>,
    kerb: Option<json::Index<json::Material>>,
    cycle_lane: Option<json::Index<json::Material>>,
}

pub fn write_glb(net: &Network, out: &mut dyn Write) -> io::Result<()> {
    let mut root = json::Root {
        asset: json::Asset {
            generator: Some(format!("roadgen {}", env!("CARGO_PKG_VERSION"))),
            extras: raw(&serde_json::json!({
                "proj": net.georef.proj,
                "epsg": net.georef.epsg,
                "origin": [net.georef.origin.x, net.georef.origin.y],
                "axes": "x east, y up, z south; metres from origin",
            })),
            ..Default::default()
        },
        ..Default::default()
    };
    // Kerbs and walkways wherever a surface is raised (in the ground mesh or the scene).
    let raised = net.links.iter().any(|l| !l.raised.is_empty())
        || net.intersections.iter().any(|i| !i.raised.is_empty());
    let mats = Materials {
        road: root.push(material("asphalt", ROAD_COLOUR, false)),
        junction: root.push(material("junction asphalt", JUNCTION_COLOUR, false)),
        marking: root.push(material("road marking", MARKING_COLOUR, false)),
        // Only what the file uses (an unused material is a validator remark).
        concrete: net
            .roads
            .iter()
            .any(|r| r.attrs.is_elevated() || r.attrs.tunnel)
            .then(|| root.push(material("concrete", CONCRETE_COLOUR, true))),
        mouth: net
            .roads
            .iter()
            .any(|r| r.attrs.tunnel && r.profile.is_some())
            .then(|| root.push(material("tunnel mouth", MOUTH_COLOUR, true))),
        rail: net
            .lanes
            .iter()
            .any(|l| l.allowed.contains(roadgen_ir::Mode::Tram))
            .then(|| root.push(material("tram rail", RAIL_COLOUR, false))),
        walkway: raised.then(|| root.push(material("sidewalk", WALKWAY_COLOUR, false))),
        kerb: raised.then(|| root.push(material("kerb", KERB_COLOUR, false))),
        cycle_lane: scene_has(net, PartKind::CycleLane)
            .then(|| root.push(material("cycle lane", CYCLE_LANE_COLOUR, false))),
    };
    let mut bin: Vec<u8> = Vec::new();
    let mut nodes = Vec::new();
    let faces = net
        .ground_mesh
        .as_ref()
        .map(GroundMesh::faces_by_surface)
        .unwrap_or_default();
    if let Some(g) = &net.ground_mesh {
        let material = terrain_material(&mut root, &mut bin, g)?;
        let mut m = Mesh::from_ground(
            g,
            faces.get(&Surface::Terrain).map_or(&[], |v| v),
            g.texture.as_ref(),
        );
        m.smooth = true;
        let extras = serde_json::json!({ "texture": g.texture.as_ref().map(|t| &t.source) });
        nodes.extend(node(
            &mut root,
            &mut bin,
            &[(&m, material)],
            "terrain".into(),
            extras,
        ));
    }
    for r in &net.roads {
        let parts = road_parts(net, r, &faces);
        let on_ground = !r.attrs.tunnel
            && !r.attrs.is_elevated()
            && [r.left_link, r.right_link]
                .iter()
                .any(|l| faces.contains_key(&Surface::Link(*l)));
        let (overlays, parts) = split_overlays(&mats, &parts);
        let extras = serde_json::json!({
            "road": r.id.index(), "way": r.way_id, "class": r.attrs.class, "layer": r.attrs.layer,
            "bridge": r.attrs.bridge, "tunnel": r.attrs.tunnel, "elevated": r.attrs.is_elevated(),
            // The surface is cut out of the terrain (shares its seam).
            "ground": on_ground,
        });
        nodes.extend(node(
            &mut root,
            &mut bin,
            &parts,
            format!("road {}", r.id.index()),
            extras,
        ));
        let extras = serde_json::json!({ "road": r.id.index(), "ground": false });
        let name = format!("road {} overlay", r.id.index());
        nodes.extend(node(&mut root, &mut bin, &overlays, name, extras));
    }
    for i in &net.intersections {
        let parts = intersection_parts(net, i, &faces);
        let on_ground = faces.contains_key(&Surface::Intersection(i.id));
        let extras = serde_json::json!({ "intersection": i.id.index(), "nodes": i.nodes, "ground": on_ground });
        let name = format!("intersection {}", i.id.index());
        let (overlays, parts) = split_overlays(&mats, &parts);
        nodes.extend(node(&mut root, &mut bin, &parts, name, extras));
        let extras = serde_json::json!({ "intersection": i.id.index(), "ground": false });
        let name = format!("intersection {} overlay", i.id.index());
        nodes.extend(node(&mut root, &mut bin, &overlays, name, extras));
    }
    let buffer = root.push(json::Buffer {
        byte_length: USize64(bin.len() as u64),
        name: None,
        uri: None,
        extensions: None,
        extras: None,
    });
    for v in &mut root.buffer_views {
        v.buffer = buffer;
    }
    let scene = root.push(json::Scene {
        extensions: None,
        extras: None,
        name: Some("roads".into()),
        nodes,
    });
    root.scene = Some(scene);
    let text = json::serialize::to_vec(&root).map_err(io::Error::other)?;
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let glb = gltf::binary::Glb {
        header: gltf::binary::Header {
            magic: *b"glTF",
            version: 2,
            length: 0, // to_writer computes it
        },
        json: text.into(),
        bin: Some(bin.into()),
    };
    glb.to_writer(out)
        .map_err(|e| io::Error::other(e.to_string()))
}

fn raw(v: &serde_json::Value) -> json::Extras {
    Some(serde_json::value::to_raw_value(v).expect("JSON"))
}

fn material(name: &str, colour: [f32; 4], double_sided: bool) -> json::Material {
    json::Material {
        name: Some(name.into()),
        double_sided,
        pbr_metallic_roughness: json::material::PbrMetallicRoughness {
            base_color_factor: json::material::PbrBaseColorFactor(colour),
            metallic_factor: json::material::StrengthFactor(0.0),
            roughness_factor: json::material::StrengthFactor(0.9),
            ..Default::default()
        },
        ..Default::default()
    }
}

/// Which material a part of a road is drawn in.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Road,
    Junction,
    Walkway,
    Kerb,
    Marking,
    CycleLane,
    Concrete,
    Mouth,
    Rail,
}

impl Kind {
    /// Lies on the surface rather than being part of it: drawn in a node of its own, off the
    /// ground sheet (markings stay with their surface; readers know their material).
    fn is_overlay(self) -> bool {
        matches!(self, Kind::Rail | Kind::CycleLane)
    }
}

/// The non-empty parts with their materials: those lying on the surface, and the rest.
type Drawn<'a> = Vec<(&'a Mesh, json::Index<json::Material>)>;
fn split_overlays<'a>(mats: &Materials, parts: &'a [(Mesh, Kind)]) -> (Drawn<'a>, Drawn<'a>) {
    let (overlays, rest): (Vec<_>, Vec<_>) = parts
        .iter()
        .filter(|(m, _)| !m.is_empty())
        .partition(|(_, k)| k.is_overlay());
    let with =
        |v: Vec<&'a (Mesh, Kind)>| v.into_iter().map(|(m, k)| (m, *k_of(mats, *k))).collect();
    (with(overlays), with(rest))
}

fn k_of(m: &Materials, k: Kind) -> &json::Index<json::Material> {
    match k {
        Kind::Road => &m.road,
        Kind::Junction => &m.junction,
        Kind::Marking => &m.marking,
        Kind::Walkway => m.walkway.as_ref().expect("pushed when a surface is raised"),
        Kind::Kerb => m.kerb.as_ref().expect("pushed when a surface is raised"),
        Kind::CycleLane => m
            .cycle_lane
            .as_ref()
            .expect("pushed when the scene has one"),
        Kind::Concrete => m.concrete.as_ref().expect("pushed when a road needs it"),
        Kind::Mouth => m.mouth.as_ref().expect("pushed when a road needs it"),
        Kind::Rail => m.rail.as_ref().expect("pushed when a lane has trams"),
    }
}

/// Whether any road or Intersection of the scene has a part of `kind`.
fn scene_has(net: &Network, kind: PartKind) -> bool {
    net.scene.as_ref().is_some_and(|s| {
        s.roads
            .iter()
            .chain(&s.intersections)
            .flatten()
            .any(|p| p.kind == kind && !p.mesh.is_empty())
    })
}

/// The ground mesh's triangles `faces`, one mesh per paving, carriageway first: in `flush`'s
/// material, the walkways', the kerbs'.
fn ground_parts(g: &GroundMesh, faces: &[usize], flush: Kind) -> Vec<(Mesh, Kind)> {
    let mut by: BTreeMap<Paving, Vec<usize>> = BTreeMap::new();
    for &f in faces {
        by.entry(g.pavings[f]).or_default().push(f);
    }
    by.into_iter()
        .map(|(p, f)| {
            let kind = match p {
                Paving::Flush => flush,
                Paving::Raised => Kind::Walkway,
                Paving::Kerb => Kind::Kerb,
            };
            (Mesh::from_ground(g, &f, None), kind)
        })
        .collect()
}

/// The scene's parts after `parts`, consecutive ones of one material merged.
fn push_scene(
    parts: &mut Vec<(Mesh, Kind)>,
    scene: &[Part],
    kind_of: impl Fn(PartKind) -> Option<Kind>,
) {
    for part in scene {
        let Some(kind) = kind_of(part.kind) else {
            continue;
        };
        match parts.last_mut() {
            Some((m, k)) if *k == kind => m.append(&part.mesh),
            _ => {
                let mut m = Mesh::default();
                m.append(&part.mesh);
                parts.push((m, kind));
            }
        }
    }
}

/// The material of a scene part, the carriageway's being `carriageway`.
fn kind_of(p: PartKind, carriageway: Kind) -> Kind {
    match p {
        PartKind::Carriageway => carriageway,
        PartKind::Walkway => Kind::Walkway,
        PartKind::Kerb => Kind::Kerb,
        PartKind::Marking => Kind::Marking,
        PartKind::CycleLane => Kind::CycleLane,
        PartKind::Rail => Kind::Rail,
        PartKind::DeckUnderside | PartKind::DeckSide | PartKind::PortalWall => Kind::Concrete,
        PartKind::PortalMouth => Kind::Mouth,
    }
}

/// A road's surface (from the ground mesh when it is on the ground, else the scene's deck), its
/// markings, and a bridge's deck structure or a tunnel's portals, in the scene's order with
/// consecutive parts of one material merged. A tunnel's carriageway is not drawn: it is inside the
/// mountain.
fn road_parts(net: &Network, r: &Road, faces: &BTreeMap<Surface, Vec<usize>>) -> Vec<(Mesh, Kind)> {
    let mut parts: Vec<(Mesh, Kind)> = Vec::new();
    let ground: Vec<usize> = [r.left_link, r.right_link]
        .iter()
        .flat_map(|l| faces.get(&Surface::Link(*l)).into_iter().flatten().copied())
        .collect();
    let on_ground = !(ground.is_empty() || r.attrs.is_elevated() || r.attrs.tunnel);
    if let Some(g) = net.ground_mesh.as_ref().filter(|_| on_ground) {
        parts.extend(ground_parts(g, &ground, Kind::Road));
    }
    let scene: &[Part] = net
        .scene
        .as_ref()
        .and_then(|s| s.roads.get(r.id.index()))
        .map_or(&[], |p| p);
    // A tunnel's surfaces are inside the mountain.
    let inside = |k: PartKind| {
        r.attrs.tunnel
            && matches!(
                k,
                PartKind::Carriageway | PartKind::Walkway | PartKind::Kerb
            )
    };
    push_scene(&mut parts, scene, |k| {
        (!inside(k)).then(|| kind_of(k, Kind::Road))
    });
    parts
}

/// An Intersection's surfaces (from the ground mesh, else the scene's flat ones), its crossings'
/// stripes and its rails.
fn intersection_parts(
    net: &Network,
    i: &Intersection,
    faces: &BTreeMap<Surface, Vec<usize>>,
) -> Vec<(Mesh, Kind)> {
    let mut parts = Vec::new();
    if let (Some(g), Some(f)) = (&net.ground_mesh, faces.get(&Surface::Intersection(i.id))) {
        parts.extend(ground_parts(g, f, Kind::Junction));
    }
    let scene: &[Part] = net
        .scene
        .as_ref()
        .and_then(|s| s.intersections.get(i.id.index()))
        .map_or(&[], |p| p);
    push_scene(&mut parts, scene, |k| Some(kind_of(k, Kind::Junction)));
    parts
}

/// The terrain's material: its picture as a PNG in the buffer, or a plain colour.
fn terrain_material(
    root: &mut json::Root,
    bin: &mut Vec<u8>,
    g: &GroundMesh,
) -> io::Result<json::Index<json::Material>> {
    let mut m = material("terrain", [1.0, 1.0, 1.0, 1.0], false);
    let Some(t) = &g.texture else {
        m.pbr_metallic_roughness.base_color_factor =
            json::material::PbrBaseColorFactor(GROUND_COLOUR);
        return Ok(root.push(m));
    };
    let png = encode_png(t)?;
    let bytes = view(root, bin, png.into_iter(), None);
    let image = root.push(json::Image {
        buffer_view: Some(bytes),
        mime_type: Some(json::image::MimeType("image/png".into())),
        name: Some(t.source.clone()),
        uri: None,
        extensions: None,
        extras: None,
    });
    let sampler = root.push(json::texture::Sampler {
        mag_filter: Some(Valid(json::texture::MagFilter::Linear)),
        min_filter: Some(Valid(json::texture::MinFilter::LinearMipmapLinear)),
        wrap_s: Valid(json::texture::WrappingMode::ClampToEdge),
        wrap_t: Valid(json::texture::WrappingMode::ClampToEdge),
        ..Default::default()
    });
    let texture = root.push(json::Texture {
        sampler: Some(sampler),
        source: image,
        name: None,
        extensions: None,
        extras: None,
    });
    m.pbr_metallic_roughness.base_color_texture = Some(json::texture::Info {
        index: texture,
        tex_coord: 0,
        extensions: None,
        extras: None,
    });
    Ok(root.push(m))
}

fn encode_png(t: &roadgen_ir::Ortho) -> io::Result<Vec<u8>> {
    let mut out = Vec::new();
    let mut enc = png::Encoder::new(&mut out, t.cols as u32, t.rows as u32);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    let mut w = enc.write_header().map_err(io::Error::other)?;
    w.write_image_data(&t.rgb).map_err(io::Error::other)?;
    w.finish().map_err(io::Error::other)?;
    Ok(out)
}

/// A node with a mesh of the non-empty parts (none when all are empty), the data appended to
/// `bin`.
fn node(
    root: &mut json::Root,
    bin: &mut Vec<u8>,
    parts: &[(&Mesh, json::Index<json::Material>)],
    name: String,
    extras: serde_json::Value,
) -> Option<json::Index<json::Node>> {
    let primitives: Vec<json::mesh::Primitive> = parts
        .iter()
        .filter(|(m, _)| !m.is_empty())
        .map(|(m, material)| primitive(root, bin, m, *material))
        .collect();
    if primitives.is_empty() {
        return None;
    }
    let mesh = root.push(json::Mesh {
        extensions: None,
        extras: None,
        name: Some(name.clone()),
        primitives,
        weights: None,
    });
    Some(root.push(json::Node {
        mesh: Some(mesh),
        name: Some(name),
        extras: raw(&extras),
        ..Default::default()
    }))
}

fn primitive(
    root: &mut json::Root,
    bin: &mut Vec<u8>,
    m: &Mesh,
    material: json::Index<json::Material>,
) -> json::mesh::Primitive {
    let (mut min, mut max) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
    for p in &m.positions {
        for k in 0..3 {
            min[k] = min[k].min(p[k]);
            max[k] = max[k].max(p[k]);
        }
    }
    use json::accessor::{ComponentType, Type};
    use json::buffer::Target;
    let positions = view(
        root,
        bin,
        m.positions.iter().flatten().flat_map(|v| v.to_le_bytes()),
        Some(Target::ArrayBuffer),
    );
    let bounds = Some((serde_json::json!(min), serde_json::json!(max)));
    let mut attributes = BTreeMap::new();
    attributes.insert(
        Valid(json::mesh::Semantic::Positions),
        accessor(
            root,
            positions,
            m.positions.len(),
            (ComponentType::F32, Type::Vec3),
            bounds,
        ),
    );
    if m.smooth {
        let normals = m.normals();
        let normal_view = view(
            root,
            bin,
            normals.iter().flatten().flat_map(|v| v.to_le_bytes()),
            Some(Target::ArrayBuffer),
        );
        attributes.insert(
            Valid(json::mesh::Semantic::Normals),
            accessor(
                root,
                normal_view,
                normals.len(),
                (ComponentType::F32, Type::Vec3),
                None,
            ),
        );
    }

    if !m.uvs.is_empty() {
        let uvs = view(
            root,
            bin,
            m.uvs.iter().flatten().flat_map(|v| v.to_le_bytes()),
            Some(Target::ArrayBuffer),
        );
        attributes.insert(
            Valid(json::mesh::Semantic::TexCoords(0)),
            accessor(
                root,
                uvs,
                m.uvs.len(),
                (ComponentType::F32, Type::Vec2),
                None,
            ),
        );
    }
    // Two bytes an index where they fit (most roads), four elsewhere (the terrain).
    let (indices, kind) = if m.positions.len() <= usize::from(u16::MAX) {
        let bytes = m.indices.iter().flat_map(|v| (*v as u16).to_le_bytes());
        (
            view(root, bin, bytes, Some(Target::ElementArrayBuffer)),
            ComponentType::U16,
        )
    } else {
        let bytes = m.indices.iter().flat_map(|v| v.to_le_bytes());
        (
            view(root, bin, bytes, Some(Target::ElementArrayBuffer)),
            ComponentType::U32,
        )
    };
    let index_accessor = accessor(root, indices, m.indices.len(), (kind, Type::Scalar), None);
    json::mesh::Primitive {
        attributes,
        extensions: None,
        extras: None,
        indices: Some(index_accessor),
        material: Some(material),
        mode: Valid(json::mesh::Mode::Triangles),
        targets: None,
    }
}

/// An accessor of `count` elements of `kind` over a whole buffer view, with its (min, max) where
/// glTF requires them (positions).
fn accessor(
    root: &mut json::Root,
    view: json::Index<json::buffer::View>,
    count: usize,
    kind: (json::accessor::ComponentType, json::accessor::Type),
    bounds: Option<(serde_json::Value, serde_json::Value)>,
) -> json::Index<json::Accessor> {
    let (min, max) = bounds.unzip();
    root.push(json::Accessor {
        buffer_view: Some(view),
        byte_offset: None,
        count: USize64(count as u64),
        component_type: Valid(json::accessor::GenericComponentType(kind.0)),
        extensions: None,
        extras: None,
        type_: Valid(kind.1),
        min,
        max,
        name: None,
        normalized: false,
        sparse: None,
    })
}

/// A buffer view over `bytes`, appended to `bin` at a 4-byte boundary; its buffer is set once
/// the buffer exists.
fn view(
    root: &mut json::Root,
    bin: &mut Vec<u8>,
    bytes: impl Iterator<Item = u8>,
    target: Option<json::buffer::Target>,
) -> json::Index<json::buffer::View> {
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let start = bin.len();
    bin.extend(bytes);
    root.push(json::buffer::View {
        buffer: json::Index::new(0),
        byte_length: USize64((bin.len() - start) as u64),
        byte_offset: Some(USize64(start as u64)),
        byte_stride: None,
        name: None,
        target: target.map(Valid),
        extensions: None,
        extras: None,
    })
}
