//! Triangle meshes of the road surfaces at their 3D heights, in glTF's frame: x east, y up,
//! z south (−north), metres from our local origin (so the float32 positions stay precise).

use roadgen_ir::{Network, Point2, Road, polyline_project};

/// One surface: positions and counter-clockwise (seen from above) triangles.
#[derive(Default)]
pub struct Mesh {
    pub positions: Vec<[f32; 3]>,
    pub indices: Vec<u32>,
}

impl Mesh {
    /// Adds a simple polygon (any orientation, no repeated closing point) with a height per
    /// vertex. Written on earcut: the polygons are simple (the passes validate them).
    pub fn add_polygon(&mut self, ring: &[Point2], height: impl Fn(Point2) -> f64) {
        if ring.len() < 3 {
            return;
        }
        let base = self.positions.len() as u32;
        let flat: Vec<[f64; 2]> = ring.iter().map(|p| [p.x, p.y]).collect();
        let mut tris: Vec<u32> = Vec::new();
        earcut::Earcut::new().earcut(flat.iter().copied(), &[], &mut tris);
        for p in ring {
            self.positions
                .push([p.x as f32, height(*p) as f32, -p.y as f32]);
        }
        for t in tris.chunks(3) {
            let (a, b, c) = (
                ring[t[0] as usize],
                ring[t[1] as usize],
                ring[t[2] as usize],
            );
            let ccw = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0.0;
            let (i, j) = if ccw { (t[1], t[2]) } else { (t[2], t[1]) };
            self.indices.extend([base + t[0], base + i, base + j]);
        }
    }
}

/// The height of a point of a road's surface: the profile where the point is across from the
/// axis (the cross-section is level), or 0 on a flat network.
pub fn road_height(road: &Road, p: Point2) -> f64 {
    match &road.profile {
        Some(profile) => {
            // On the Seg_Axis (not the whole axis: a hairpin's other leg may be nearer).
            let (u, _) = polyline_project(&road.seg_axis, p);
            profile.height_at((road.cut_start + u).clamp(road.cut_start, road.cut_end))
        }
        None => 0.0,
    }
}

/// A road's two Links as one mesh.
pub fn road_mesh(net: &Network, road: &Road) -> Mesh {
    let mut m = Mesh::default();
    for link in [road.left_link, road.right_link] {
        let ring = &net.links[link.0 as usize].polygon;
        m.add_polygon(open_ring(ring), |p| road_height(road, p));
    }
    m
}

/// The ring without its closing point, if it repeats the first.
fn open_ring(ring: &[Point2]) -> &[Point2] {
    match ring {
        [first, .., last] if first == last => &ring[..ring.len() - 1],
        _ => ring,
    }
}

/// An Intersection's polygon, flat at its height.
pub fn intersection_mesh(ring: &[Point2], height: Option<f64>) -> Mesh {
    let mut m = Mesh::default();
    m.add_polygon(open_ring(ring), |_| height.unwrap_or(0.0));
    m
}
