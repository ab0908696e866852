//! `.glb`: one buffer holding every mesh's positions then indices, a node per road and per
//! Intersection named by its id with its ids and class in `extras`, the georeference in the
//! asset's `extras` (positions are metres from our local origin, y up).

use crate::mesh::{Mesh, intersection_mesh, road_mesh};
use gltf_json as json;
use json::validation::{Checked::Valid, USize64};
use roadgen_ir::Network;
use std::io::{self, Write};

/// Asphalt for Links, a little lighter for Intersections (so junctions read in a viewer).
const ROAD_COLOUR: [f32; 4] = [0.22, 0.22, 0.23, 1.0];
const JUNCTION_COLOUR: [f32; 4] = [0.30, 0.30, 0.31, 1.0];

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
    let road_material = root.push(material("asphalt", ROAD_COLOUR));
    let junction_material = root.push(material("junction asphalt", JUNCTION_COLOUR));
    let mut bin: Vec<u8> = Vec::new();
    let mut nodes = Vec::new();
    for r in &net.roads {
        let m = road_mesh(net, r);
        let extras = serde_json::json!({
            "road": r.id.0, "way": r.way_id, "class": r.attrs.class, "layer": r.attrs.layer,
        });
        nodes.extend(node(
            &mut root,
            &mut bin,
            &m,
            format!("road {}", r.id.0),
            extras,
            road_material,
        ));
    }
    for i in &net.intersections {
        let m = intersection_mesh(&i.polygon, i.height);
        let extras = serde_json::json!({ "intersection": i.id.0, "nodes": i.nodes });
        let name = format!("intersection {}", i.id.0);
        nodes.extend(node(
            &mut root,
            &mut bin,
            &m,
            name,
            extras,
            junction_material,
        ));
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

fn material(name: &str, colour: [f32; 4]) -> json::Material {
    json::Material {
        name: Some(name.into()),
        pbr_metallic_roughness: json::material::PbrMetallicRoughness {
            base_color_factor: json::material::PbrBaseColorFactor(colour),
            metallic_factor: json::material::StrengthFactor(0.0),
            roughness_factor: json::material::StrengthFactor(0.9),
            ..Default::default()
        },
        ..Default::default()
    }
}

/// A node with the mesh (None for an empty one), its data appended to `bin`.
fn node(
    root: &mut json::Root,
    bin: &mut Vec<u8>,
    m: &Mesh,
    name: String,
    extras: serde_json::Value,
    material: json::Index<json::Material>,
) -> Option<json::Index<json::Node>> {
    if m.indices.is_empty() {
        return None;
    }
    let (mut min, mut max) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
    for p in &m.positions {
        for k in 0..3 {
            min[k] = min[k].min(p[k]);
            max[k] = max[k].max(p[k]);
        }
    }
    let positions = view(
        root,
        bin,
        m.positions.iter().flatten().flat_map(|v| v.to_le_bytes()),
        json::buffer::Target::ArrayBuffer,
    );
    let indices = view(
        root,
        bin,
        m.indices.iter().flat_map(|v| v.to_le_bytes()),
        json::buffer::Target::ElementArrayBuffer,
    );
    use json::accessor::{ComponentType, Type};
    let bounds = Some((serde_json::json!(min), serde_json::json!(max)));
    let position_accessor = accessor(
        root,
        positions,
        m.positions.len(),
        (ComponentType::F32, Type::Vec3),
        bounds,
    );
    let index_accessor = accessor(
        root,
        indices,
        m.indices.len(),
        (ComponentType::U32, Type::Scalar),
        None,
    );
    let mesh = root.push(json::Mesh {
        extensions: None,
        extras: None,
        name: Some(name.clone()),
        primitives: vec![json::mesh::Primitive {
            attributes: [(Valid(json::mesh::Semantic::Positions), position_accessor)].into(),
            extensions: None,
            extras: None,
            indices: Some(index_accessor),
            material: Some(material),
            mode: Valid(json::mesh::Mode::Triangles),
            targets: None,
        }],
        weights: None,
    });
    Some(root.push(json::Node {
        mesh: Some(mesh),
        name: Some(name),
        extras: raw(&extras),
        ..Default::default()
    }))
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
    target: json::buffer::Target,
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
        target: Some(Valid(target)),
        extensions: None,
        extras: None,
    })
}
