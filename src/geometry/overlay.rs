//! Between our rings and `geo`/`rstar`: conversions, boxes, and putting exact points back on an
//! overlay's result (boolean operations work on a snapped grid).

use roadgen_ir::{BBox, Point2};

/// Overlaps of two surfaces below this area (m²) are rounding, not overlaps: the clearance stage
/// leaves them, the quality measures do not count them.
pub const OVERLAP_TOLERANCE: f64 = 0.1;

/// How near an overlay's vertex must be to an exact point to be moved onto it (metres): the
/// boolean operations' snapping is well under this.
pub const SNAP_DISTANCE: f64 = 1e-3;

/// A ring (first point not repeated) as a `geo` polygon.
pub fn to_geo(ring: &[Point2]) -> geo::Polygon<f64> {
    geo::Polygon::new(ring.iter().map(|p| (p.x, p.y)).collect(), Vec::new())
}

/// The outer ring of a `geo` polygon, first point not repeated, with every vertex within
/// [`SNAP_DISTANCE`] of one of `exact` moved onto it.
pub fn outer_ring(poly: &geo::Polygon<f64>, exact: &[Point2]) -> Vec<Point2> {
    let mut ring: Vec<Point2> = poly
        .exterior()
        .coords()
        .map(|c| Point2::new(c.x, c.y))
        .collect();
    ring.pop();
    let index = super::coincident::PointIndex::new(exact);
    for p in &mut ring {
        if let Some(k) = index.first_within(*p, SNAP_DISTANCE) {
            *p = exact[k];
        }
    }
    ring
}

/// The bounding box of a ring, for an R-tree.
pub fn envelope(ring: &[Point2]) -> rstar::AABB<[f64; 2]> {
    let b: BBox = ring.iter().copied().collect();
    rstar::AABB::from_corners([b.min_x, b.min_y], [b.max_x, b.max_y])
}
