//! Nearest points on a long polyline, indexed: an R-tree of its pieces, for the many queries the
//! terrain makes against one Seg_Axis (a linear scan per query was seconds on a country).

use roadgen_ir::Point2;
use rstar::RTree;
use rstar::primitives::{GeomWithData, Line};

type Piece = GeomWithData<Line<[f64; 2]>, usize>;

pub struct PolylineIndex {
    points: Vec<Point2>,
    stations: Vec<f64>,
    tree: RTree<Piece>,
}

impl PolylineIndex {
    pub fn new(points: &[Point2]) -> Self {
        let pieces = points
            .windows(2)
            .enumerate()
            .map(|(i, w)| GeomWithData::new(Line::new([w[0].x, w[0].y], [w[1].x, w[1].y]), i))
            .collect();
        Self {
            points: points.to_vec(),
            stations: super::polyline::stations(points),
            tree: RTree::bulk_load(pieces),
        }
    }

    /// Arc length of the point of the polyline nearest to `p`, and the distance to it; the same
    /// answer as [`roadgen_ir::polyline_project`] (up to ties).
    pub fn project(&self, p: Point2) -> (f64, f64) {
        let Some(piece) = self.tree.nearest_neighbor([p.x, p.y]) else {
            return (0.0, self.points.first().map_or(0.0, |q| q.distance(p)));
        };
        let i = piece.data;
        let (a, b) = (self.points[i], self.points[i + 1]);
        let d = b - a;
        let len2 = d.dot(d);
        let t = if len2 > 0.0 {
            ((p - a).dot(d) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let q = a.lerp(b, t);
        (self.stations[i] + t * len2.sqrt(), q.distance(p))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn agrees_with_the_linear_scan(
            pts in prop::collection::vec((-50.0f64..50.0, -50.0f64..50.0), 2..30),
            q in (-80.0f64..80.0, -80.0f64..80.0),
        ) {
            let line: Vec<Point2> = pts.iter().map(|&(x, y)| Point2::new(x, y)).collect();
            let p = Point2::new(q.0, q.1);
            let (_, d_index) = PolylineIndex::new(&line).project(p);
            let (_, d_scan) = roadgen_ir::polyline_project(&line, p);
            prop_assert!((d_index - d_scan).abs() < 1e-9);
        }
    }
}
