//! Triangles for the scene: a simple polygon with a height per vertex, a quad, a point at a height.

use roadgen_ir::{Point2, TriMesh};

/// Adds a simple polygon (any orientation, closing point repeated or not) with a height per
/// vertex, facing up or down. On earcut: the invariants hold the polygons simple.
pub(super) fn add_polygon(
    m: &mut TriMesh,
    ring: &[Point2],
    height: impl Fn(Point2) -> f64,
    up: bool,
) {
    add_polygon_with_holes(m, ring, &[], height, up);
}

/// [`add_polygon`] with holes (rings inside it, any orientation, apart from each other).
pub(super) fn add_polygon_with_holes(
    m: &mut TriMesh,
    outer: &[Point2],
    holes: &[Vec<Point2>],
    height: impl Fn(Point2) -> f64,
    up: bool,
) {
    let open = |ring: &[Point2]| -> Vec<Point2> {
        match ring {
            [first, .., last] if first == last => ring[..ring.len() - 1].to_vec(),
            _ => ring.to_vec(),
        }
    };
    let mut ring = open(outer);
    if ring.len() < 3 {
        return;
    }
    let mut starts: Vec<u32> = Vec::new();
    for h in holes.iter().map(|h| open(h)).filter(|h| h.len() >= 3) {
        starts.push(ring.len() as u32);
        ring.extend(h);
    }
    let base = m.positions.len() as u32;
    let flat: Vec<[f64; 2]> = ring.iter().map(|p| [p.x, p.y]).collect();
    let mut tris: Vec<u32> = Vec::new();
    earcut::Earcut::new().earcut(flat.iter().copied(), &starts, &mut tris);
    for p in &ring {
        m.positions.push([p.x, p.y, height(*p)]);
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
        m.triangles.push([base + t[0], base + i, base + j]);
    }
}

/// Adds a quad `a b c d` (counter-clockwise seen from the side it faces) as two triangles.
pub(super) fn add_quad(m: &mut TriMesh, corners: [[f64; 3]; 4]) {
    let base = m.positions.len() as u32;
    m.positions.extend(corners);
    m.triangles
        .extend([[base, base + 1, base + 2], [base, base + 2, base + 3]]);
}

/// A local point at a height.
pub(super) fn at(p: Point2, h: f64) -> [f64; 3] {
    [p.x, p.y, h]
}
