//! Whether a ring stays valid once a writer rounds it: GeoJSON's 7 decimals of a degree (1.1 cm or
//! less), CityJSON's millimetre grid. A surface cut along another's edge, or a kerb arc meeting a
//! cut point at a shallow angle, can leave a sliver or a neck thinner than that, which rounding
//! folds into a self-intersection that GIS validity (GEOS) refuses.

use roadgen_ir::Point2;

/// Whether the ring is OGC-valid on the writers' grid and has no neck under it.
pub fn stays_valid(ring: &[Point2]) -> bool {
    valid_when_rounded(ring) && no_neck(ring, WRITTEN_GRID)
}

/// Whether the ring stays valid once the `outlines` stage has cleaned it
/// ([`super::ring_clean`], keeping the points of `keep`) and a writer has rounded it: what a
/// stage before `outlines` asks of a ring it makes.
pub fn stays_valid_cleaned(ring: &[Point2], keep: &[Point2]) -> bool {
    let kept = super::coincident::PointIndex::new(keep);
    let (cleaned, _) = super::ring_clean::clean(
        ring,
        &|p| kept.first_within(p, 1e-6).is_some(),
        super::ring_clean::TOLERANCES,
    );
    stays_valid(&cleaned)
}

/// The grid a writer's rounding is taken as (metres): 7 decimals of a degree are 1.1 cm or less.
const WRITTEN_GRID: f64 = 0.02;

/// Whether the ring stays OGC-valid (`geo`'s validation) when its points are rounded to
/// `WRITTEN_GRID`: a cut along another surface's edge can leave a sliver thinner than that, which
/// a writer's rounding folds into a self-intersection.
fn valid_when_rounded(ring: &[Point2]) -> bool {
    use geo::Validation;
    let snap = |v: f64| (v / WRITTEN_GRID).round() * WRITTEN_GRID;
    let mut coords: Vec<(f64, f64)> = ring.iter().map(|p| (snap(p.x), snap(p.y))).collect();
    coords.dedup();
    geo::Polygon::new(geo::LineString::from(coords), vec![]).is_valid()
}

/// Whether no point of the ring comes within `within` of an edge two or more places away
/// along it: a neck or a near touch that rounding can close (rounding moves each point by up to
/// half the grid).
fn no_neck(ring: &[Point2], within: f64) -> bool {
    use geo::{Distance, Euclidean};
    let n = ring.len();
    let geo_point = |p: Point2| geo::Point::new(p.x, p.y);
    (0..n).all(|k| {
        let (next, prev) = ((k + 1) % n, (k + n - 1) % n);
        let near = |j: usize| ring[k].distance(ring[j]) < within;
        (0..n)
            .filter(|&i| {
                // Edge i runs from point i to point i + 1: skip the two edges of point k, and
                // the next ones where k's neighbour on them is within reach anyway (points a
                // few millimetres apart, which cleaning merges).
                i != k
                    && (i + 1) % n != k
                    && !(i == next && near(next))
                    && !((i + 1) % n == prev && near(prev))
            })
            .all(|i| {
                let edge = geo::Line::new(
                    geo::coord! { x: ring[i].x, y: ring[i].y },
                    geo::coord! { x: ring[(i + 1) % n].x, y: ring[(i + 1) % n].y },
                );
                Euclidean.distance(&geo_point(ring[k]), &edge) >= within
            })
    })
}
