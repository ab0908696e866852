//! Douglas–Peucker compression (the paper's step before 3D), from `geo`.

use geo::{LineString, Simplify};
use roadgen_ir::Point2;

/// Compresses a polyline, keeping both end points, so no point moves more than `tolerance`.
pub fn douglas_peucker(points: &[Point2], tolerance: f64) -> Vec<Point2> {
    if points.len() <= 2 || tolerance <= 0.0 {
        return points.to_vec();
    }
    let line: LineString<f64> = points.iter().map(|p| (p.x, p.y)).collect();
    line.simplify(tolerance)
        .0
        .into_iter()
        .map(|c| Point2::new(c.x, c.y))
        .collect()
}
