//! Arc-length queries on polylines.

use roadgen_ir::Point2;

/// Cumulative arc length at each vertex.
pub fn stations(points: &[Point2]) -> Vec<f64> {
    let mut s = Vec::with_capacity(points.len());
    let mut acc = 0.0;
    for (i, p) in points.iter().enumerate() {
        if i > 0 {
            acc += points[i - 1].distance(*p);
        }
        s.push(acc);
    }
    s
}

pub fn length(points: &[Point2]) -> f64 {
    roadgen_ir::polyline_length(points)
}

/// Index `i` of the piece `[i, i+1]` that holds arc length `s` (clamped), and the fraction along it.
fn locate(points: &[Point2], st: &[f64], s: f64) -> (usize, f64) {
    let n = points.len();
    if s <= 0.0 {
        return (0, 0.0);
    }
    let i = match st.binary_search_by(|v| v.total_cmp(&s)) {
        Ok(i) => i.min(n - 2),
        Err(i) => (i - 1).min(n - 2),
    };
    let d = st[i + 1] - st[i];
    let t = if d > 0.0 {
        ((s - st[i]) / d).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (i, t)
}

/// The point at arc length `s` (clamped to the ends).
pub fn point_at(points: &[Point2], s: f64) -> Point2 {
    point_at_stations(points, &stations(points), s)
}

/// [`point_at`] with the polyline's stations given, for many queries on one polyline.
pub fn point_at_stations(points: &[Point2], st: &[f64], s: f64) -> Point2 {
    let (i, t) = locate(points, st, s);
    points[i].lerp(points[i + 1], t)
}

/// The points at many arc lengths, computing the stations once (`point_at` per call is O(n)).
pub fn points_at(points: &[Point2], at: impl IntoIterator<Item = f64>) -> Vec<Point2> {
    let st = stations(points);
    at.into_iter()
        .map(|s| {
            let (i, t) = locate(points, &st, s);
            points[i].lerp(points[i + 1], t)
        })
        .collect()
}

/// For each of `queries` (which run along the polyline, as an offset of it does), the arc length
/// of the nearest point, searching only a few pieces around the previous answer: O(n) for a whole
/// offset line instead of O(n²).
pub fn project_along(points: &[Point2], queries: &[Point2]) -> Vec<f64> {
    const WINDOW: usize = 24;
    let st = stations(points);
    let pieces = points.len().saturating_sub(1);
    let mut at = 0usize;
    queries
        .iter()
        .map(|&p| {
            let lo = at.saturating_sub(WINDOW);
            let hi = (at + WINDOW).min(pieces);
            let mut best = (f64::INFINITY, 0.0, at);
            for k in lo..hi {
                let (a, b) = (points[k], points[k + 1]);
                let d = b - a;
                let len2 = d.x * d.x + d.y * d.y;
                let t = if len2 > 0.0 {
                    ((p - a).dot(d) / len2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                let dist = a.lerp(b, t).distance(p);
                if dist < best.0 {
                    best = (dist, st[k] + t * (st[k + 1] - st[k]), k);
                }
            }
            at = best.2;
            best.1
        })
        .collect()
}

/// Unit tangent at arc length `s`: the direction of the piece that holds it.
pub fn tangent_at(points: &[Point2], s: f64) -> Point2 {
    tangent_at_stations(points, &stations(points), s)
}

/// [`tangent_at`] with the polyline's stations given.
pub fn tangent_at_stations(points: &[Point2], st: &[f64], s: f64) -> Point2 {
    let (i, _) = locate(points, st, s);
    (points[i + 1] - points[i]).unit()
}

/// The part of the polyline between arc lengths `s0 < s1`, with exact end points.
pub fn slice(points: &[Point2], s0: f64, s1: f64) -> Vec<Point2> {
    slice_at_stations(points, &stations(points), s0, s1)
}

/// [`slice`](fn@slice) with the polyline's stations given, for many slices of one polyline.
pub fn slice_at_stations(points: &[Point2], st: &[f64], s0: f64, s1: f64) -> Vec<Point2> {
    let (i0, t0) = locate(points, st, s0);
    let (i1, t1) = locate(points, st, s1);
    let mut out = vec![points[i0].lerp(points[i0 + 1], t0)];
    for (k, p) in points.iter().enumerate().take(i1 + 1).skip(i0 + 1) {
        if st[k] > s0 && st[k] < s1 {
            out.push(*p);
        }
    }
    let end = points[i1].lerp(points[i1 + 1], t1);
    if out.last().is_none_or(|p| p.distance(end) > 1e-9) || out.len() == 1 {
        out.push(end);
    }
    dedup(&mut out);
    out
}

/// Removes consecutive points closer than 1 µm.
pub fn dedup(points: &mut Vec<Point2>) {
    points.dedup_by(|b, a| a.distance(*b) < 1e-6);
}

/// Arc length of the point of the polyline nearest to `p`, and the distance to it (the IR's, which
/// the format crates use too).
pub fn project(points: &[Point2], p: Point2) -> (f64, f64) {
    roadgen_ir::polyline_project(points, p)
}

/// Distance from `p` to the polyline.
pub fn distance_to(points: &[Point2], p: Point2) -> f64 {
    project(points, p).1
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point2 {
        Point2::new(x, y)
    }

    #[test]
    fn arc_length_queries() {
        let l = [p(0.0, 0.0), p(10.0, 0.0), p(10.0, 10.0)];
        assert_eq!(length(&l), 20.0);
        assert_eq!(point_at(&l, 15.0), p(10.0, 5.0));
        assert_eq!(point_at(&l, 99.0), p(10.0, 10.0));
        assert_eq!(tangent_at(&l, 12.0), p(0.0, 1.0));
        assert_eq!(
            slice(&l, 5.0, 15.0),
            vec![p(5.0, 0.0), p(10.0, 0.0), p(10.0, 5.0)]
        );
        assert_eq!(slice(&l, 10.0, 12.0), vec![p(10.0, 0.0), p(10.0, 2.0)]);
        let (s, d) = project(&l, p(12.0, 4.0));
        assert!((s - 14.0).abs() < 1e-12 && (d - 2.0).abs() < 1e-12);
        assert_eq!(points_at(&l, [5.0, 15.0]), vec![p(5.0, 0.0), p(10.0, 5.0)]);
        // An offset line projected in one sweep gives what a full projection gives.
        let offset = [p(0.0, 1.0), p(9.0, 1.0), p(9.0, 10.0)];
        let fast = project_along(&l, &offset);
        let slow: Vec<f64> = offset.iter().map(|q| project(&l, *q).0).collect();
        assert_eq!(fast, slow);
    }
}
