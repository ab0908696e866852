//! Points found by place within a small tolerance, through an R-tree of the points: snapping an
//! overlay's vertices back onto exact points, finding where a ring passes through one point twice,
//! checking that a ring kept given points. Linear scans per point were seconds on two long roads
//! drawn on each other (every vertex of one ring against every vertex of the other).

use roadgen_ir::Point2;
use rstar::RTree;
use rstar::primitives::GeomWithData;

pub struct PointIndex<'a> {
    points: &'a [Point2],
    tree: RTree<GeomWithData<[f64; 2], usize>>,
}

impl<'a> PointIndex<'a> {
    pub fn new(points: &'a [Point2]) -> Self {
        let tree = RTree::bulk_load(
            points
                .iter()
                .enumerate()
                .map(|(i, p)| GeomWithData::new([p.x, p.y], i))
                .collect(),
        );
        Self { points, tree }
    }

    /// Indices of the points closer to `q` than `tol` (by [`Point2::distance`], the test the
    /// scans made), in no order.
    pub fn within(&self, q: Point2, tol: f64) -> impl Iterator<Item = usize> + '_ {
        // The tree compares squared distances; a hair wider, then the exact test, so rounding in
        // the square cannot lose a point the scan would have found.
        let reach = tol * (1.0 + 1e-6);
        self.tree
            .locate_within_distance([q.x, q.y], reach * reach)
            .map(|g| g.data)
            .filter(move |&i| self.points[i].distance(q) < tol)
    }

    /// The first point (lowest index) closer to `q` than `tol`: what `iter().position` found.
    pub fn first_within(&self, q: Point2, tol: f64) -> Option<usize> {
        self.within(q, tol).min()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn agrees_with_the_linear_scan(
            pts in prop::collection::vec((-5i32..5, -5i32..5, -3i32..3), 1..60),
            q in (-5i32..5, -5i32..5),
            tol in prop::sample::select(vec![1e-9, 1e-3, 0.6, 1.5]),
        ) {
            // Points on a coarse grid, some a hair apart, so that ties and near-ties are common.
            let points: Vec<Point2> = pts
                .iter()
                .map(|&(x, y, e)| Point2::new(x as f64 + e as f64 * 1e-10, y as f64 * 0.5))
                .collect();
            let q = Point2::new(q.0 as f64, q.1 as f64 * 0.5);
            let index = PointIndex::new(&points);
            let scan = points.iter().position(|p| p.distance(q) < tol);
            prop_assert_eq!(index.first_within(q, tol), scan);
            let mut all: Vec<usize> = index.within(q, tol).collect();
            all.sort();
            let scanned: Vec<usize> = (0..points.len()).filter(|&i| points[i].distance(q) < tol).collect();
            prop_assert_eq!(all, scanned);
        }
    }
}
