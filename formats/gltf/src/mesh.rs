//! Triangle meshes in glTF's frame: x east, y up, z south (−north), metres from our local origin
//! (so the float32 positions stay precise).

use roadgen_ir::{GroundMesh, Ortho, Point2};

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
    /// Adds a simple polygon (any orientation, no repeated closing point) with a height per
    /// vertex, facing up. Written on earcut: the polygons are simple (the passes validate them).
    pub fn add_polygon(&mut self, ring: &[Point2], height: impl Fn(Point2) -> f64) {
        self.add_polygon_facing(ring, height, true);
    }

    /// As [`Mesh::add_polygon`], facing up or down.
    pub fn add_polygon_facing(
        &mut self,
        ring: &[Point2],
        height: impl Fn(Point2) -> f64,
        up: bool,
    ) {
        let ring = open_ring(ring);
        if ring.len() < 3 {
            return;
        }
        let base = self.positions.len() as u32;
        let flat: Vec<[f64; 2]> = ring.iter().map(|p| [p.x, p.y]).collect();
        let mut tris: Vec<u32> = Vec::new();
        earcut::Earcut::new().earcut(flat.iter().copied(), &[], &mut tris);
        for p in ring {
            self.positions.push(gl(*p, height(*p)));
        }
        for t in tris.chunks(3) {
            let (a, b, c) = (
                ring[t[0] as usize],
                ring[t[1] as usize],
                ring[t[2] as usize],
            );
            let ccw = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0.0;
            let (i, j) = if ccw == up {
                (t[1], t[2])
            } else {
                (t[2], t[1])
            };
            self.indices.extend([base + t[0], base + i, base + j]);
        }
    }

    /// Adds a quad `a b c d` (counter-clockwise seen from the side it faces).
    pub fn add_quad(&mut self, corners: [[f32; 3]; 4]) {
        let base = self.positions.len() as u32;
        self.positions.extend(corners);
        self.indices
            .extend([base, base + 1, base + 2, base, base + 2, base + 3]);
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

/// The ring without its closing point, if it repeats the first.
pub fn open_ring(ring: &[Point2]) -> &[Point2] {
    match ring {
        [first, .., last] if first == last => &ring[..ring.len() - 1],
        _ => ring,
    }
}
