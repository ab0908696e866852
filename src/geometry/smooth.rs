//! Smoothing of road axes: a centripetal Catmull-Rom spline through the input vertices, with each
//! piece's tangents shortened where needed so it never strays more than `MAX_DEVIATION` from the
//! input polyline.
//!
//! It passes through every OSM vertex (so the axis stays on the data), does not overshoot or form
//! cusps (the centripetal parameterisation), and needs no fitting. Written by hand: the spline
//! crates on crates.io use the uniform parameterisation and have no deviation bound.

use roadgen_ir::Point2;

/// Pieces shorter than this are not subdivided.
const MIN_PIECE: f64 = 2.0;
/// Each piece is sampled about every `SPACING` metres.
const SPACING: f64 = 2.0;
/// The most the curve turns between two samples (radians, 3°).
const MAX_TURN: f64 = 0.052;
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
    let first = points[0] * 2.0 - points[1];
    let last = points[n - 1] * 2.0 - points[n - 2];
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
        let bends =
            |a: Point2, b: Point2, c: Point2| super::signed_angle(b - a, c - b).abs() > STRAIGHT;
        let curved = (i > 0 && bends(p0, p1, p2)) || (i + 2 < n && bends(p1, p2, p3));
        let (m1, m2) = tangents(p0, p1, p2, p3);
        // Samples every SPACING metres, and close enough that the curve turns at most MAX_TURN
        // between two (a chord then strays from the curve by under len·turn/8).
        let turn = super::signed_angle(m1, m2).abs();
        let pieces = ((len / SPACING).ceil() as usize).max((turn / MAX_TURN).ceil() as usize);
        if curved && (len >= MIN_PIECE || pieces > 1) {
            let sample = |k: f64| -> Vec<Point2> {
                (1..pieces)
                    .map(|j| hermite(p1, m1 * k, p2, m2 * k, j as f64 / pieces as f64))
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

/// Pieces near a tight bend are cut to this length (metres) before the bend is eased, so the
/// easing has vertices to spread the turn over.
const BEND_SPACING: f64 = 1.0;
/// Easing rounds at most (each moves a vertex half way to its neighbours' midpoint).
const BEND_ROUNDS: usize = 400;
/// Vertices this many places either side of a tight one are eased with it.
const BEND_REACH: usize = 3;

/// Radius of the bend at vertex `i`: the shorter of its two pieces over its turn (infinite if
/// straight). On an evenly sampled circle that is its radius; a turn next to a short piece counts
/// as tight, as it is for the offsets (an offset by `t` on the inside reverses a piece shorter than
/// about t·turn/2).
pub fn bend_radius(p: &[Point2], i: usize) -> f64 {
    let (a, b) = (p[i] - p[i - 1], p[i + 1] - p[i]);
    let turn = super::signed_angle(a, b).abs();
    if turn < 1e-9 {
        f64::INFINITY
    } else {
        a.norm().min(b.norm()) / turn
    }
}

/// The radius of a polyline's tightest bend (see `bend_radius`).
pub fn tightest_bend(p: &[Point2]) -> f64 {
    (1..p.len().saturating_sub(1))
        .map(|i| bend_radius(p, i))
        .fold(f64::INFINITY, f64::min)
}

/// Eases the bends of an axis that turn tighter than `min_radius`: a street corner drawn with one
/// vertex, which the spline keeps nearly sharp, would fold the lanes and the kerb on its inside
/// (an offset by more than the radius loops back). Vertices around each tight bend are moved
/// towards their neighbours' midpoint (curve shortening) until every bend is wide enough, or until
/// one more round would move a vertex more than `max_move` from the spline; the ends never move.
/// Returns the radius of the tightest bend left and the farthest a vertex moved.
pub fn widen_bends(points: &mut Vec<Point2>, min_radius: f64, max_move: f64) -> (f64, f64) {
    let tight = |p: &[Point2]| -> Vec<usize> {
        (1..p.len().saturating_sub(1))
            .filter(|&i| bend_radius(p, i) < min_radius)
            .collect()
    };
    if points.len() < 3 || tight(points).is_empty() {
        return (tightest_bend(points), 0.0);
    }
    // Pieces within reach of a tight vertex are cut short; the rest of the axis stays as it is.
    let mut near = vec![false; points.len() - 1];
    for i in tight(points) {
        let reach = 4 * BEND_REACH;
        for n in near
            .iter_mut()
            .take((i + reach).min(points.len() - 1))
            .skip(i.saturating_sub(reach))
        {
            *n = true;
        }
    }
    let mut dense = vec![points[0]];
    for (w, &near) in points.windows(2).zip(&near) {
        let pieces = if near {
            (w[0].distance(w[1]) / BEND_SPACING).ceil().max(1.0) as usize
        } else {
            1
        };
        for k in 1..=pieces {
            dense.push(w[0].lerp(w[1], k as f64 / pieces as f64));
        }
    }
    let origin = dense.clone();
    let n = dense.len();
    let mut t = tight(&dense);
    for _ in 0..BEND_ROUNDS {
        let (Some(&first), Some(&last)) = (t.first(), t.last()) else {
            break;
        };
        // Only the vertices near tight ones move, so a round looks at their span only.
        let (lo, hi) = (
            first.saturating_sub(BEND_REACH).max(1),
            (last + BEND_REACH).min(n - 2),
        );
        let mut active = vec![false; hi + 1 - lo];
        for &i in &t {
            for k in i.saturating_sub(BEND_REACH).max(lo)..=(i + BEND_REACH).min(hi) {
                active[k - lo] = true;
            }
        }
        // A round that would move a vertex too far is not made: stopping part of a bend while
        // the rest moves on would leave a kink.
        let before: Vec<Point2> = dense[lo - 1..=hi + 1].to_vec();
        for i in (lo..=hi).filter(|&i| active[i - lo]) {
            let (prev, here, next) = (before[i - lo], before[i + 1 - lo], before[i + 2 - lo]);
            dense[i] = here.lerp(prev.lerp(next, 0.5), 0.5);
        }
        if (lo..=hi).any(|i| dense[i].distance(origin[i]) > max_move) {
            dense[lo - 1..=hi + 1].copy_from_slice(&before);
            break;
        }
        // Bends change only where vertices moved and next to them.
        let (a, b) = (lo.saturating_sub(1).max(1), (hi + 1).min(n - 2));
        t = (a..=b)
            .filter(|&i| bend_radius(&dense, i) < min_radius)
            .collect();
    }
    let moved = dense
        .iter()
        .zip(&origin)
        .map(|(a, b)| a.distance(*b))
        .fold(0.0, f64::max);
    *points = dense;
    (tightest_bend(points), moved)
}

/// Hermite tangents at p1 and p2 of the centripetal (alpha = 1/2) Catmull-Rom piece, for the
/// parameter running 0..1 over the piece.
fn tangents(p0: Point2, p1: Point2, p2: Point2, p3: Point2) -> (Point2, Point2) {
    let knot = |a: Point2, b: Point2| a.distance(b).sqrt().max(1e-6);
    let (d0, d1, d2) = (knot(p0, p1), knot(p1, p2), knot(p2, p3));
    let m = |a: Point2, b: Point2, c: Point2, da: f64, db: f64| -> Point2 {
        // (b - a)/da - (c - a)/(da + db) + (c - b)/db, scaled to the piece's knot span.
        let t = (b - a) * (1.0 / da) - (c - a) * (1.0 / (da + db)) + (c - b) * (1.0 / db);
        t * d1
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
    fn a_street_corner_is_eased_to_the_radius_asked() {
        let input = vec![
            Point2::new(0.0, 0.0),
            Point2::new(50.0, 0.0),
            Point2::new(50.0, 50.0),
        ];
        let mut axis = catmull_rom(&input);
        let before = axis.clone();
        let (tightest, _) = widen_bends(&mut axis, 5.0, 3.0);
        assert!(tightest >= 5.0, "{tightest}");
        assert_eq!(axis[0], before[0]);
        assert_eq!(axis.last(), before.last());
        // A 5 m fillet of a right angle lies (√2 − 1)·5 ≈ 2.1 m inside the corner.
        let moved = axis
            .iter()
            .map(|p| distance_to(&before, *p))
            .fold(0.0, f64::max);
        assert!(moved > 1.5 && moved <= 3.0, "{moved}");
    }

    #[test]
    fn a_hairpin_too_narrow_moves_no_further_than_allowed() {
        // Legs 2 m apart: no 5 m radius fits; the easing stops at 3 m.
        let input = vec![
            Point2::new(0.0, 0.0),
            Point2::new(40.0, 0.0),
            Point2::new(40.0, 2.0),
            Point2::new(0.0, 2.0),
        ];
        let mut axis = catmull_rom(&input);
        let before = axis.clone();
        let (tightest, _) = widen_bends(&mut axis, 5.0, 3.0);
        assert!(tightest < 5.0);
        assert!(axis.iter().all(|p| distance_to(&before, *p) <= 3.0 + 1e-9));
    }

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
