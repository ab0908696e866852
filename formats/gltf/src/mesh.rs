//! Triangle meshes in glTF's frame: x east, y up, z south (−north), metres from our local origin
//! (so the float32 positions stay precise).

use roadgen_ir::{GroundMesh, Ortho, Point2, TriMesh};

/// One surface: positions, texture coordinates (empty when untextured) and counter-clockwise
/// (seen from above, or from outside) triangles.
#[derive(Default)]
pub struct Mesh {
    pub positions: Vec<[f32; 3]>,
    pub uvs: Vec<[f32; 2]>,
    pub indices: Vec<u32>,
    /// Written with smooth vertex normals (the terrain); without, viewers shade each triangle
    /// flat, which is right for roads and markings and keeps the file smaller.
    pub smooth: bool,
}

/// A local point at a height, in glTF's frame.
pub fn gl(p: Point2, h: f64) -> [f32; 3] {
    [p.x as f32, h as f32, -p.y as f32]
}

impl Mesh {
    /// Appends a mesh of the scene, in glTF's frame.
    pub fn append(&mut self, m: &TriMesh) {
        let base = self.positions.len() as u32;
        self.positions.extend(
            m.positions
                .iter()
                .map(|&[x, y, h]| gl(Point2::new(x, y), h)),
        );
        self.indices
            .extend(m.triangles.iter().flatten().map(|i| base + i));
    }

    /// The triangles `faces` of the ground mesh, with their own copy of the vertices they use
    /// (same positions as the terrain's, so the seam closes), textured when `texture` is given.
    pub fn from_ground(ground: &GroundMesh, faces: &[usize], texture: Option<&Ortho>) -> Mesh {
        let mut m = Mesh::default();
        let mut index = std::collections::HashMap::new();
        for &f in faces {
            for v in ground.triangles[f] {
                let i = *index.entry(v).or_insert_with(|| {
                    let [x, y, h] = ground.positions[v as usize];
                    m.positions.push(gl(Point2::new(x, y), h));
                    if let Some(t) = texture {
                        let [u, w] = t.uv(x, y);
                        m.uvs.push([u as f32, w as f32]);
                    }
                    (m.positions.len() - 1) as u32
                });
                m.indices.push(i);
            }
        }
        m
    }

    /// Vertex normals: the area-weighted mean of the faces around each vertex (smooth terrain,
    /// flat roads), up where a vertex has no face.
    pub fn normals(&self) -> Vec<[f32; 3]> {
        let mut n = vec![[0.0f64; 3]; self.positions.len()];
        for t in self.indices.chunks(3) {
            let [a, b, c] = [0, 1, 2].map(|k| self.positions[t[k] as usize].map(f64::from));
            let (u, v) = (
                [0, 1, 2].map(|k| b[k] - a[k]),
                [0, 1, 2].map(|k| c[k] - a[k]),
            );
            let f = [
                u[1] * v[2] - u[2] * v[1],
                u[2] * v[0] - u[0] * v[2],
                u[0] * v[1] - u[1] * v[0],
            ];
            for &i in t {
                for k in 0..3 {
                    n[i as usize][k] += f[k];
                }
            }
        }
        n.iter()
            .map(|v| {
                let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                if len > 0.0 {
                    [0, 1, 2].map(|k| (v[k] / len) as f32)
                } else {
                    [0.0, 1.0, 0.0]
                }
            })
            .collect()
    }

    pub fn is_empty(&self) -> bool {
        self.indices.is_empty()
    }
}
