//! CityJSON's structures as serde types, and a builder of geometries from triangles. Written in
//! one pass by serde (the Andorra file has millions of triangles, so there is no
//! `serde_json::Value` tree of the whole file).

use crate::vertices::Vertices;
use roadgen_ir::{GroundMesh, TriMesh};
use serde::Serialize;
use serde::ser::SerializeMap;
use serde_json::{Map, Value};

/// The geometries' level of detail: the road surfaces in 3D with their semantics.
pub const LOD: &str = "2";

#[derive(Serialize)]
pub struct CityObject {
    #[serde(rename = "type")]
    pub kind: &'static str,
    #[serde(skip_serializing_if = "Map::is_empty")]
    pub attributes: Map<String, Value>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub parents: Vec<String>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub children: Vec<String>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub geometry: Vec<Geometry>,
}

impl CityObject {
    pub fn new(kind: &'static str, attributes: Value) -> Self {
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
pub struct Geometry {
    #[serde(rename = "type")]
    pub kind: &'static str,
    pub lod: &'static str,
    pub boundaries: Vec<[[u32; 3]; 1]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub semantics: Option<Semantics>,
}

#[derive(Serialize)]
pub struct Semantics {
    pub surfaces: Vec<Value>,
    pub values: Vec<u32>,
}

/// A geometry being built: triangles under their semantic surface.
pub struct Builder<'v> {
    vertices: &'v mut Vertices,
    boundaries: Vec<[[u32; 3]; 1]>,
    surfaces: Vec<Value>,
    values: Vec<u32>,
}

impl<'v> Builder<'v> {
    pub fn new(vertices: &'v mut Vertices) -> Self {
        Self {
            vertices,
            boundaries: Vec::new(),
            surfaces: Vec::new(),
            values: Vec::new(),
        }
    }

    /// Adds the triangles under a semantic surface: the same one as before when it is equal (a
    /// deck's two sides), else a new one (none when no triangle is left).
    pub fn add(&mut self, semantic: Value, triangles: impl IntoIterator<Item = [[f64; 3]; 3]>) {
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
    pub fn finish(self, kind: &'static str, plain: bool) -> Option<Geometry> {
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

pub fn mesh_triangles(m: &TriMesh) -> impl Iterator<Item = [[f64; 3]; 3]> + '_ {
    m.triangles
        .iter()
        .map(|t| t.map(|i| m.positions[i as usize]))
}

pub fn ground_triangles<'a>(
    g: &'a GroundMesh,
    faces: &'a [usize],
) -> impl Iterator<Item = [[f64; 3]; 3]> + 'a {
    faces
        .iter()
        .map(|&f| g.triangles[f].map(|i| g.positions[i as usize]))
}

/// City Objects in the order they are written (a map in the file).
pub struct Ordered(pub Vec<(String, CityObject)>);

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
pub struct Transform {
    pub scale: [f64; 3],
    pub translate: [f64; 3],
}

#[derive(Serialize)]
pub struct CityJson<'a> {
    #[serde(rename = "type")]
    pub kind: &'static str,
    pub version: &'static str,
    pub transform: Transform,
    pub metadata: Value,
    #[serde(rename = "CityObjects")]
    pub city_objects: Ordered,
    pub vertices: &'a [[i64; 3]],
}
