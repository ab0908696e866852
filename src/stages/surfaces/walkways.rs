//! A surface the scene draws (a deck, a road or an Intersection without terrain) with its raised
//! parts carved out: the carriageway at its height, the walkways `KERB_HEIGHT` above it, and the
//! kerb's face wherever a walkway's edge runs inside the surface (along its own outline the
//! walkway simply ends, as the surface does).

use super::mesh::{add_polygon, add_polygon_with_holes, add_quad, at};
use crate::geometry::overlay;
use geo::BooleanOps;
use roadgen_ir::{KERB_HEIGHT, Point2, TriMesh};

/// A walkway edge whose middle is this near the surface's outline lies on it (metres).
const ON_OUTLINE: f64 = 1e-3;

#[derive(Default)]
pub(super) struct Carved {
    pub carriageway: TriMesh,
    pub walkway: TriMesh,
    pub kerb: TriMesh,
}

pub(super) fn carve(
    polygon: &[Point2],
    raised: &[Vec<Point2>],
    height: impl Fn(Point2) -> f64,
) -> Carved {
    let mut out = Carved::default();
    if raised.is_empty() {
        add_polygon(&mut out.carriageway, polygon, &height, true);
        return out;
    }
    let walkways = geo::MultiPolygon(raised.iter().map(|r| overlay::to_geo(r)).collect());
    let rest = geo::MultiPolygon(vec![overlay::to_geo(polygon)]).difference(&walkways);
    for piece in &rest.0 {
        let ring = |l: &geo::LineString<f64>| -> Vec<Point2> {
            l.coords().map(|c| Point2::new(c.x, c.y)).collect()
        };
        let holes: Vec<Vec<Point2>> = piece.interiors().iter().map(ring).collect();
        add_polygon_with_holes(
            &mut out.carriageway,
            &ring(piece.exterior()),
            &holes,
            &height,
            true,
        );
    }
    for r in raised {
        add_polygon(&mut out.walkway, r, |p| height(p) + KERB_HEIGHT, true);
        for k in 0..r.len() {
            let (a, b) = (r[k], r[(k + 1) % r.len()]);
            if crate::geometry::polygon::distance_to_boundary(polygon, a.lerp(b, 0.5)) <= ON_OUTLINE
            {
                continue;
            }
            // The ring is counter-clockwise: the walkway on the edge's left, the face looks right.
            let (ha, hb) = (height(a), height(b));
            add_quad(
                &mut out.kerb,
                [
                    at(a, ha),
                    at(b, hb),
                    at(b, hb + KERB_HEIGHT),
                    at(a, ha + KERB_HEIGHT),
                ],
            );
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point2 {
        Point2::new(x, y)
    }

    fn area(m: &TriMesh) -> f64 {
        m.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.positions[i as usize]);
                crate::geometry::mesh_repair::triangle_area(a, b, c)
            })
            .sum()
    }

    #[test]
    fn a_sidewalk_is_carved_out_and_stepped_up() {
        // A 10 × 5 m Link with a 2 m sidewalk along its far side.
        let link = [p(0.0, 0.0), p(10.0, 0.0), p(10.0, 5.0), p(0.0, 5.0)];
        let sidewalk = vec![p(0.0, 3.0), p(10.0, 3.0), p(10.0, 5.0), p(0.0, 5.0)];
        let c = carve(&link, &[sidewalk], |_| 100.0);
        assert!((area(&c.carriageway) - 30.0).abs() < 1e-9);
        assert!((area(&c.walkway) - 20.0).abs() < 1e-9);
        assert!(
            c.walkway
                .positions
                .iter()
                .all(|v| v[2] == 100.0 + KERB_HEIGHT)
        );
        // One face, along y = 3 only (the other edges are the Link's own), facing the carriageway.
        assert_eq!(c.kerb.triangles.len(), 2);
        assert!((area(&c.kerb) - 10.0 * KERB_HEIGHT).abs() < 1e-9);
        let [a, b, q] = c.kerb.triangles[0].map(|i| c.kerb.positions[i as usize]);
        let normal_y = (b[2] - a[2]) * (q[0] - a[0]) - (b[0] - a[0]) * (q[2] - a[2]);
        assert!(normal_y < 0.0, "the kerb faces the carriageway (−y)");
    }
}
