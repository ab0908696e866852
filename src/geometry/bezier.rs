//! Cubic Bezier curves.

use roadgen_ir::Point2;

pub fn point(c: &[Point2; 4], t: f64) -> Point2 {
    let u = 1.0 - t;
    let (a, b, cc, d) = (u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t);
    Point2::new(
        a * c[0].x + b * c[1].x + cc * c[2].x + d * c[3].x,
        a * c[0].y + b * c[1].y + cc * c[2].y + d * c[3].y,
    )
}

/// The curve sampled at about `spacing` metres (at least 4 pieces), ends exact.
pub fn sample(c: &[Point2; 4], spacing: f64) -> Vec<Point2> {
    let rough = c[0].distance(c[1]) + c[1].distance(c[2]) + c[2].distance(c[3]);
    let n = ((rough / spacing).ceil() as usize).clamp(4, 200);
    let mut pts: Vec<Point2> = (0..=n).map(|i| point(c, i as f64 / n as f64)).collect();
    pts[0] = c[0];
    pts[n] = c[3];
    super::polyline::dedup(&mut pts);
    if pts.len() < 2 {
        // All four control points at one place (a lane ending where the next begins): still a
        // curve of two points, so it has ends, and writers can take its first and last piece.
        pts = vec![c[0], c[3]];
    }
    pts
}
