//! Smoothing of road axes: a centripetal Catmull-Rom spline through the input vertices, with each
//! piece's tangents shortened where needed so it never strays more than `MAX_DEVIATION` from the
//! input polyline.
//!
//! It passes through every OSM vertex (so the axis stays on the data), does not overshoot or form
//! cusps (the centripetal parameterisation), and needs no fitting. Written by hand: the spline
//! crates on crates.io use the uniform parameterisation and have no deviation bound.

use super::{add, scale, sub};
use roadgen_ir::Point2;

/// Pieces shorter than this are not subdivided.
const MIN_PIECE: f64 = 2.0;
/// Each piece is sampled about every `SPACING` metres.
const SPACING: f64 = 2.0;
/// Vertices turning by less than this (radians) are left straight: nothing to smooth.
const STRAIGHT: f64 = 0.02;
/// The largest distance between the smoothed axis and the input (metres); sharp corners of the input
/// (street corners drawn with one vertex) stay nearly sharp rather than bulge out.
pub const MAX_DEVIATION: f64 = 0.5;

pub fn catmull_rom(points: &[Point2]) -> Vec<Point2> {
    let n = points.len();
    if n < 3 {
        return points.to_vec();
    }
    // Phantom end points continue the first and last pieces straight, so the curve leaves each end
    // node in the direction of the input.
    let first = sub(scale(points[0], 2.0), points[1]);
    let last = sub(scale(points[n - 1], 2.0), points[n - 2]);
    let at = |i: isize| -> Point2 {
        if i < 0 {
            first
        } else if i as usize >= n {
            last
        } else {
            points[i as usize]
        }
    };
    let mut out = vec![points[0]];
    for i in 0..n - 1 {
        let (p0, p1, p2, p3) = (
            at(i as isize - 1),
            points[i],
            points[i + 1],
            at(i as isize + 2),
        );
        let len = p1.distance(p2);
        let bends = |a: Point2, b: Point2, c: Point2| {
            super::signed_angle(sub(b, a), sub(c, b)).abs() > STRAIGHT
        };
        let curved = (i > 0 && bends(p0, p1, p2)) || (i + 2 < n && bends(p1, p2, p3));
        if len >= MIN_PIECE && curved {
            let (m1, m2) = tangents(p0, p1, p2, p3);
            let pieces = (len / SPACING).ceil() as usize;
            let sample = |k: f64| -> Vec<Point2> {
                (1..pieces)
                    .map(|j| hermite(p1, scale(m1, k), p2, scale(m2, k), j as f64 / pieces as f64))
                    .collect()
            };
            let mut pts = sample(1.0);
            let dev = pts
                .iter()
                .map(|q| super::polyline::distance_to(&[p1, p2], *q))
                .fold(0.0, f64::max);
            if dev > MAX_DEVIATION {
                // The deviation from the chord grows linearly with the tangents' length.
                pts = sample(MAX_DEVIATION / dev * 0.99);
            }
            out.extend(pts);
        }
        out.push(p2);
    }
    super::polyline::dedup(&mut out);
    out
}

/// Hermite tangents at p1 and p2 of the centripetal (alpha = 1/2) Catmull-Rom piece, for the
/// parameter running 0..1 over the piece.
fn tangents(p0: Point2, p1: Point2, p2: Point2, p3: Point2) -> (Point2, Point2) {
    let knot = |a: Point2, b: Point2| a.distance(b).sqrt().max(1e-6);
    let (d0, d1, d2) = (knot(p0, p1), knot(p1, p2), knot(p2, p3));
    let m = |a: Point2, b: Point2, c: Point2, da: f64, db: f64| -> Point2 {
        // (b - a)/da - (c - a)/(da + db) + (c - b)/db, scaled to the piece's knot span.
        let t = add(
            sub(
                scale(sub(b, a), 1.0 / da),
                scale(sub(c, a), 1.0 / (da + db)),
            ),
            scale(sub(c, b), 1.0 / db),
        );
        scale(t, d1)
    };
    (m(p0, p1, p2, d0, d1), m(p1, p2, p3, d1, d2))
}

fn hermite(p1: Point2, m1: Point2, p2: Point2, m2: Point2, t: f64) -> Point2 {
    let (t2, t3) = (t * t, t * t * t);
    let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
    let h10 = t3 - 2.0 * t2 + t;
    let h01 = -2.0 * t3 + 3.0 * t2;
    let h11 = t3 - t2;
    Point2::new(
        h00 * p1.x + h10 * m1.x + h01 * p2.x + h11 * m2.x,
        h00 * p1.y + h10 * m1.y + h01 * p2.y + h11 * m2.y,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::polyline::distance_to;

    #[test]
    fn passes_through_vertices_and_stays_close() {
        let pts: Vec<Point2> = [
            (0.0, 0.0),
            (20.0, 0.0),
            (30.0, 10.0),
            (30.0, 30.0),
            (10.0, 40.0),
        ]
        .iter()
        .map(|&(x, y)| Point2::new(x, y))
        .collect();
        let s = catmull_rom(&pts);
        for p in &pts {
            assert!(s.iter().any(|q| q.distance(*p) < 1e-9));
        }
        assert_eq!((s[0], *s.last().unwrap()), (pts[0], pts[4]));
        let worst = s.iter().map(|q| distance_to(&pts, *q)).fold(0.0, f64::max);
        assert!(worst <= MAX_DEVIATION, "{worst}");
        assert!(s.len() > 20);
    }

    #[test]
    fn zigzags_stay_within_the_bound() {
        let pts: Vec<Point2> = [
            (0.0, 250.0),
            (-10.0, 330.0),
            (40.0, 380.0),
            (-20.0, 430.0),
            (30.0, 480.0),
        ]
        .iter()
        .map(|&(x, y)| Point2::new(x, y))
        .collect();
        let s = catmull_rom(&pts);
        let worst = s.iter().map(|q| distance_to(&pts, *q)).fold(0.0, f64::max);
        assert!(worst <= MAX_DEVIATION && worst > 0.3, "{worst}");
    }

    #[test]
    fn straight_lines_stay_as_they_are() {
        let pts = vec![
            Point2::new(0.0, 0.0),
            Point2::new(50.0, 0.0),
            Point2::new(100.0, 0.0),
        ];
        assert_eq!(catmull_rom(&pts), pts);
    }
}

#[cfg(test)]
mod circle_tests {
    use super::*;
    use crate::geometry::polyline::distance_to;

    #[test]
    fn polygonal_circle_stays_within_its_sagitta() {
        let pts: Vec<Point2> = (0..=16)
            .map(|k| {
                let a = k as f64 * std::f64::consts::TAU / 16.0;
                Point2::new(25.0 * a.cos(), 25.0 * a.sin())
            })
            .collect();
        let s = catmull_rom(&pts);
        let worst = s.iter().map(|q| distance_to(&pts, *q)).fold(0.0, f64::max);
        // The chord's sagitta is 25 (1 - cos(π/16)) = 0.48 m.
        assert!(worst < 0.5, "{worst}");
    }
}
