//! Plan-view geometry records. A smoothed axis becomes a chain of `paramPoly3` records (cubic
//! Hermite pieces, `pRange="normalized"`), each in the local frame of its start point and heading,
//! sharing positions and headings at the joints (so the reference line is G1 continuous, which the
//! ASAM smoothness rules ask for). An I_Lane's cubic Bezier is a `paramPoly3` exactly. Each record's
//! `length` is its arc length, integrated numerically to well under the checker's 1 mm tolerance.

use roadgen_ir::Point2;

/// One `<geometry><paramPoly3 .../></geometry>` record.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamPoly3 {
    /// Arc length from the road's start.
    pub s: f64,
    pub x: f64,
    pub y: f64,
    pub hdg: f64,
    pub length: f64,
    /// u(p) = au + bu·p + cu·p² + du·p³ and v(p) likewise, p ∈ [0, 1], in the frame of (x, y, hdg).
    pub u: [f64; 4],
    pub v: [f64; 4],
}

impl ParamPoly3 {
    /// The point at parameter `p` ∈ [0, 1], in the network's coordinates.
    pub fn point(&self, p: f64) -> Point2 {
        let (u, v) = (poly(&self.u, p), poly(&self.v, p));
        let (c, s) = (self.hdg.cos(), self.hdg.sin());
        Point2::new(self.x + u * c - v * s, self.y + u * s + v * c)
    }

    /// Heading (radians) at parameter `p`.
    pub fn heading(&self, p: f64) -> f64 {
        let (du, dv) = (dpoly(&self.u, p), dpoly(&self.v, p));
        self.hdg + dv.atan2(du)
    }
}

fn poly(c: &[f64; 4], p: f64) -> f64 {
    c[0] + p * (c[1] + p * (c[2] + p * c[3]))
}

fn dpoly(c: &[f64; 4], p: f64) -> f64 {
    c[1] + p * (2.0 * c[2] + p * 3.0 * c[3])
}

/// Arc length of a cubic over p ∈ [0, 1]: Gauss–Legendre on 8 sub-intervals of 5 nodes each.
fn arc_length(u: &[f64; 4], v: &[f64; 4]) -> f64 {
    const NODES: [(f64, f64); 5] = [
        (0.0, 0.568_888_888_888_888_9),
        (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
        (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
        (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
        (0.906_179_845_938_664, 0.236_926_885_056_189_1),
    ];
    const PARTS: usize = 8;
    let mut total = 0.0;
    for k in 0..PARTS {
        let (a, b) = (k as f64 / PARTS as f64, (k + 1) as f64 / PARTS as f64);
        let (mid, half) = ((a + b) / 2.0, (b - a) / 2.0);
        for (x, w) in NODES {
            let p = mid + half * x;
            total += w * half * dpoly(u, p).hypot(dpoly(v, p));
        }
    }
    total
}

/// A record from its start point, heading and the cubic in world coordinates relative to the
/// start (coefficients of p¹, p², p³ as vectors).
fn record(s: f64, p0: Point2, b: Point2, c: Point2, d: Point2) -> ParamPoly3 {
    let hdg = b.y.atan2(b.x);
    let (cos, sin) = (hdg.cos(), hdg.sin());
    let local = |q: Point2| (q.x * cos + q.y * sin, -q.x * sin + q.y * cos);
    let (bu, bv) = local(b);
    let (cu, cv) = local(c);
    let (du, dv) = local(d);
    let u = [0.0, bu, cu, du];
    let v = [0.0, bv, cv, dv];
    ParamPoly3 {
        s,
        x: p0.x,
        y: p0.y,
        hdg,
        length: arc_length(&u, &v),
        u,
        v,
    }
}

/// A cubic Bezier (an I_Lane) as one record starting at arc length `s`.
pub fn bezier(s: f64, c: &[Point2; 4]) -> ParamPoly3 {
    let sub = |a: Point2, b: Point2| Point2::new(a.x - b.x, a.y - b.y);
    let comb = |k: [f64; 4]| {
        Point2::new(
            k[0] * c[0].x + k[1] * c[1].x + k[2] * c[2].x + k[3] * c[3].x,
            k[0] * c[0].y + k[1] * c[1].y + k[2] * c[2].y + k[3] * c[3].y,
        )
    };
    // Bernstein to power basis: b = 3(P1 − P0), c = 3(P0 − 2P1 + P2), d = −P0 + 3P1 − 3P2 + P3.
    let b = Point2::new(3.0 * sub(c[1], c[0]).x, 3.0 * sub(c[1], c[0]).y);
    record(
        s,
        c[0],
        b,
        comb([3.0, -6.0, 3.0, 0.0]),
        comb([-1.0, 3.0, -3.0, 1.0]),
    )
}

/// Unit tangents of a polyline at its vertices: the direction between the neighbours (the ends
/// along their one piece).
fn tangents(points: &[Point2]) -> Vec<Point2> {
    let n = points.len();
    (0..n)
        .map(|i| {
            let (a, b) = (points[i.saturating_sub(1)], points[(i + 1).min(n - 1)]);
            let (dx, dy) = (b.x - a.x, b.y - a.y);
            let l = dx.hypot(dy).max(1e-12);
            Point2::new(dx / l, dy / l)
        })
        .collect()
}

/// The Hermite piece from vertex `i` to vertex `j`, its start at arc length `s`.
fn hermite(points: &[Point2], t: &[Point2], i: usize, j: usize, s: f64) -> ParamPoly3 {
    let (p0, p1) = (points[i], points[j]);
    let chord = p0.distance(p1);
    let t0 = Point2::new(t[i].x * chord, t[i].y * chord);
    let t1 = Point2::new(t[j].x * chord, t[j].y * chord);
    let d01 = Point2::new(p1.x - p0.x, p1.y - p0.y);
    let c = Point2::new(
        3.0 * d01.x - 2.0 * t0.x - t1.x,
        3.0 * d01.y - 2.0 * t0.y - t1.y,
    );
    let d = Point2::new(-2.0 * d01.x + t0.x + t1.x, -2.0 * d01.y + t0.y + t1.y);
    record(s, p0, t0, c, d)
}

/// Distance from `q` to a record: the nearest of 64 samples, refined by a ternary search of the
/// parameter around it.
fn distance_to(r: &ParamPoly3, q: Point2) -> f64 {
    const SAMPLES: usize = 64;
    let mut best = (f64::INFINITY, 0.0);
    for k in 0..=SAMPLES {
        let t = k as f64 / SAMPLES as f64;
        let d = r.point(t).distance(q);
        if d < best.0 {
            best = (d, t);
        }
    }
    let step = 1.0 / SAMPLES as f64;
    let (mut lo, mut hi) = ((best.1 - step).max(0.0), (best.1 + step).min(1.0));
    for _ in 0..40 {
        let (m1, m2) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
        if r.point(m1).distance(q) < r.point(m2).distance(q) {
            hi = m2;
        } else {
            lo = m1;
        }
    }
    r.point((lo + hi) / 2.0).distance(q).min(best.0)
}

/// Largest distance from the polyline's vertices to the nearest of the records.
pub fn deviation(points: &[Point2], records: &[ParamPoly3]) -> f64 {
    points
        .iter()
        .map(|q| {
            records
                .iter()
                .map(|r| distance_to(r, *q))
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max)
}

/// The polyline as Hermite records keeping every vertex within `tolerance`: a piece that strays
/// further is split at its middle vertex, down to single polyline pieces (which hold their two
/// vertices exactly). Pieces meet in position and heading (the vertex tangents are shared).
pub fn fit(points: &[Point2], tolerance: f64) -> Vec<ParamPoly3> {
    let t = tangents(points);
    let mut pieces = Vec::new();
    // Depth-first, left to right, so pieces come out in order.
    let mut stack = vec![(0usize, points.len() - 1)];
    while let Some((i, j)) = stack.pop() {
        let r = hermite(points, &t, i, j, 0.0);
        let fits = j - i <= 1
            || points[i..=j]
                .iter()
                .all(|q| distance_to(&r, *q) <= tolerance);
        if fits {
            pieces.push((i, j));
        } else {
            let m = (i + j) / 2;
            stack.push((m, j));
            stack.push((i, m));
        }
    }
    let mut s = 0.0;
    pieces
        .into_iter()
        .map(|(i, j)| {
            let r = hermite(points, &t, i, j, s);
            s += r.length;
            r
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point2 {
        Point2::new(x, y)
    }

    #[test]
    fn a_straight_line_is_one_record_of_its_length() {
        let pts: Vec<Point2> = (0..=10)
            .map(|i| p(3.0 * i as f64, 4.0 * i as f64))
            .collect();
        let r = fit(&pts, 0.01);
        assert_eq!(r.len(), 1);
        assert!((r[0].length - 50.0).abs() < 1e-9, "{}", r[0].length);
        assert!((r[0].hdg - 4f64.atan2(3.0)).abs() < 1e-12);
        let end = r[0].point(1.0);
        assert!(end.distance(p(30.0, 40.0)) < 1e-9);
    }

    #[test]
    fn an_arc_is_fitted_within_tolerance_with_continuous_headings() {
        let pts: Vec<Point2> = (0..=90)
            .map(|i| {
                let a = (i as f64).to_radians();
                p(50.0 * a.cos(), 50.0 * a.sin())
            })
            .collect();
        let r = fit(&pts, 0.05);
        assert!(deviation(&pts, &r) <= 0.05);
        for w in r.windows(2) {
            assert!(w[0].point(1.0).distance(p(w[1].x, w[1].y)) < 1e-9);
            assert!((w[0].heading(1.0) - w[1].hdg).abs() < 1e-9);
            assert!((w[0].s + w[0].length - w[1].s).abs() < 1e-9);
        }
        // A quarter circle of radius 50 m.
        let total: f64 = r.iter().map(|x| x.length).sum();
        assert!(
            (total - 50.0 * std::f64::consts::FRAC_PI_2).abs() < 0.05,
            "{total}"
        );
    }

    #[test]
    fn a_bezier_is_reproduced_exactly() {
        let c = [p(0.0, 0.0), p(10.0, 0.0), p(20.0, 5.0), p(20.0, 15.0)];
        let r = bezier(0.0, &c);
        let at = |t: f64| {
            let m = 1.0 - t;
            p(
                m * m * m * c[0].x
                    + 3.0 * m * m * t * c[1].x
                    + 3.0 * m * t * t * c[2].x
                    + t * t * t * c[3].x,
                m * m * m * c[0].y
                    + 3.0 * m * m * t * c[1].y
                    + 3.0 * m * t * t * c[2].y
                    + t * t * t * c[3].y,
            )
        };
        for k in 0..=10 {
            let t = k as f64 / 10.0;
            assert!(r.point(t).distance(at(t)) < 1e-9);
        }
        assert!(r.hdg.abs() < 1e-12 && (r.heading(1.0) - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
        // Its length against a fine polyline.
        let fine: f64 = (0..1000)
            .map(|k| at(k as f64 / 1000.0).distance(at((k + 1) as f64 / 1000.0)))
            .sum();
        assert!((r.length - fine).abs() < 1e-3, "{} {fine}", r.length);
    }
}
