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

/// Arc length of a cubic over p ∈ [0, 1]: 5-point Gauss–Legendre on halves of the range, halved
/// again wherever a half and its two halves disagree (sharp turns, where the speed nearly
/// vanishes), to well under a micrometre.
fn arc_length(u: &[f64; 4], v: &[f64; 4]) -> f64 {
    let whole = gauss(u, v, 0.0, 1.0);
    adaptive(u, v, 0.0, 1.0, whole, 24)
}

fn adaptive(u: &[f64; 4], v: &[f64; 4], a: f64, b: f64, whole: f64, depth: u32) -> f64 {
    let m = (a + b) / 2.0;
    let (left, right) = (gauss(u, v, a, m), gauss(u, v, m, b));
    if depth == 0 || (left + right - whole).abs() <= 1e-10 {
        return left + right;
    }
    adaptive(u, v, a, m, left, depth - 1) + adaptive(u, v, m, b, right, depth - 1)
}

fn gauss(u: &[f64; 4], v: &[f64; 4], a: f64, b: f64) -> f64 {
    const NODES: [(f64, f64); 5] = [
        (0.0, 0.568_888_888_888_888_9),
        (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
        (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
        (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
        (0.906_179_845_938_664, 0.236_926_885_056_189_1),
    ];
    let (mid, half) = ((a + b) / 2.0, (b - a) / 2.0);
    NODES
        .iter()
        .map(|(x, w)| {
            let p = mid + half * x;
            w * half * dpoly(u, p).hypot(dpoly(v, p))
        })
        .sum()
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

fn tangents_with_ends(points: &[Point2], ends: Option<(Point2, Point2)>) -> Vec<Point2> {
    let mut t = tangents(points);
    if let (Some((a, b)), Some(last)) = (ends, t.len().checked_sub(1)) {
        (t[0], t[last]) = (a, b);
    }
    t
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

#[cfg(any(test, feature = "read-back"))]
fn distance_to(r: &ParamPoly3, q: Point2) -> f64 {
    nearest(r, q).0
}

/// The point of a record nearest to `q`: its distance and parameter. The nearest of 24 samples,
/// refined by a golden-section search of the parameter around it; in the record's own frame, on
/// squared distances (this runs for every vertex the fit tries).
pub fn nearest(r: &ParamPoly3, q: Point2) -> (f64, f64) {
    const SAMPLES: usize = 24;
    const ROUNDS: usize = 36;
    let (cos, sin) = (r.hdg.cos(), r.hdg.sin());
    let (dx, dy) = (q.x - r.x, q.y - r.y);
    let (qu, qv) = (dx * cos + dy * sin, -dx * sin + dy * cos);
    let d2 = |p: f64| {
        let (u, v) = (poly(&r.u, p) - qu, poly(&r.v, p) - qv);
        u * u + v * v
    };
    let mut best = (f64::INFINITY, 0.0);
    for k in 0..=SAMPLES {
        let t = k as f64 / SAMPLES as f64;
        let d = d2(t);
        if d < best.0 {
            best = (d, t);
        }
    }
    let step = 1.0 / SAMPLES as f64;
    let (mut lo, mut hi) = ((best.1 - step).max(0.0), (best.1 + step).min(1.0));
    const G: f64 = 0.618_033_988_749_894_9;
    let (mut a, mut b) = (hi - G * (hi - lo), lo + G * (hi - lo));
    let (mut fa, mut fb) = (d2(a), d2(b));
    for _ in 0..ROUNDS {
        if fa < fb {
            hi = b;
            (b, fb) = (a, fa);
            a = hi - G * (hi - lo);
            fa = d2(a);
        } else {
            lo = a;
            (a, fa) = (b, fb);
            b = lo + G * (hi - lo);
            fb = d2(b);
        }
    }
    let p = (lo + hi) / 2.0;
    let d = d2(p);
    if d < best.0 {
        (d.sqrt(), p)
    } else {
        (best.0.sqrt(), best.1)
    }
}

/// Whether record `r` (from vertex `i` to `j`) keeps every vertex, and the quarter points of every
/// piece between them, within `tolerance`.
fn within(points: &[Point2], r: &ParamPoly3, i: usize, j: usize, tolerance: f64) -> bool {
    let mut params = Vec::with_capacity(j - i + 1);
    for q in &points[i..=j] {
        let (d, p) = nearest(r, *q);
        if d > tolerance {
            return false;
        }
        params.push(p);
    }
    (i..j).all(|k| {
        let (p0, p1) = (params[k - i], params[k + 1 - i]);
        [0.25, 0.5, 0.75].iter().all(|f| {
            segment_distance(points[k], points[k + 1], r.point(p0 + f * (p1 - p0))) <= tolerance
        })
    })
}

fn segment_distance(a: Point2, b: Point2, q: Point2) -> f64 {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((q.x - a.x) * dx + (q.y - a.y) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    q.distance(Point2::new(a.x + t * dx, a.y + t * dy))
}

/// Largest distance from the polyline's vertices to the nearest of the records.
#[cfg(any(test, feature = "read-back"))]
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

/// A polyline's records and where they start on it.
#[derive(Clone, Debug, PartialEq)]
pub struct Fitted {
    pub records: Vec<ParamPoly3>,
    /// `joints[k]`: the vertex of `points` record `k` starts at; the last entry is the last vertex.
    pub joints: Vec<usize>,
    /// The polyline as fitted: the input with points added on it (see [`densify`]).
    pub points: Vec<Point2>,
}

/// The polyline as Hermite records within `tolerance` of it both ways (every vertex near the
/// curve, and the curve near every polyline piece). Each record is as long as it can be: from its
/// first vertex, the last vertex that still fits is found by galloping then bisecting. Down to
/// single polyline pieces, which hold their two vertices exactly. Pieces meet in position and
/// heading (the vertex tangents are shared), so the line is G1.
#[cfg(any(test, feature = "read-back"))]
pub fn fit(points: &[Point2], tolerance: f64) -> Fitted {
    fit_with_ends(points, tolerance, None)
}

/// Pieces from vertex `from` to `to`, each the longest that fits: galloping 1, 2, 4, ... vertices
/// ahead, then bisecting beyond the last that fitted.
fn gallop(
    from: usize,
    to: usize,
    fits: &dyn Fn(usize, usize) -> bool,
    pieces: &mut Vec<(usize, usize)>,
) {
    let mut i = from;
    while i < to {
        let (mut good, mut step) = (i + 1, 1);
        while good < to && fits(i, (good + step).min(to)) {
            good = (good + step).min(to);
            step *= 2;
        }
        let mut bad = (good + step).min(to + 1);
        while bad - good > 1 {
            let mid = (good + bad) / 2;
            if fits(i, mid) {
                good = mid;
            } else {
                bad = mid;
            }
        }
        pieces.push((i, good));
        i = good;
    }
}

/// How much of each end of a reference line is straight at most (metres), where its end run is
/// long enough: readers that sample a road every half metre (pyxodr: up to 0.875 m apart on short
/// roads) take a lane's end direction from the last sample step, so a curve there would put the
/// lane's end beside the connecting road's. The generation makes each Seg_Axis's last metre one
/// straight piece for this.
pub const STRAIGHT_END: f64 = 0.9;

/// Adds a point on the straight run at each end (the end piece and the pieces going on in line with
/// it), [`STRAIGHT_END`] from the end or 90 % of a shorter run, and returns the indices of the two
/// points: the pieces between them and the ends become straight records.
fn straight_ends(points: &mut Vec<Point2>) -> (usize, usize) {
    let n = points.len();
    // One piece is straight already.
    if n < 3 {
        return (0, n.saturating_sub(1));
    }
    let bends = |a: Point2, b: Point2, c: Point2| {
        ((b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x)).abs()
            > 1e-9 * a.distance(b) * b.distance(c)
    };
    // The farthest vertex in line with the end piece, walking from `end` by `step`; `None` when
    // the whole polyline is one line.
    let run_to = |pts: &[Point2], end: usize, step: isize| {
        let mut k = end as isize + step;
        while k + step >= 0 && ((k + step) as usize) < pts.len() {
            let (a, b, c) = (
                pts[(k + step) as usize],
                pts[k as usize],
                pts[(k - step) as usize],
            );
            if bends(a, b, c) {
                return Some(k as usize);
            }
            k += step;
        }
        None
    };
    let at = |from: Point2, to: Point2| {
        let len = from.distance(to);
        let d = STRAIGHT_END.min(0.9 * len);
        Point2::new(
            from.x + (to.x - from.x) * d / len,
            from.y + (to.y - from.y) * d / len,
        )
    };
    let (Some(a), Some(b)) = (run_to(points, 0, 1), run_to(points, n - 1, -1)) else {
        return (0, n - 1);
    };
    // The new point goes into the run, after the last vertex nearer the end than it.
    let end_point = at(points[n - 1], points[b]);
    let d_end = points[n - 1].distance(end_point);
    let mut k_end = n - 1;
    while k_end > b + 1 && points[n - 1].distance(points[k_end - 1]) < d_end {
        k_end -= 1;
    }
    points.insert(k_end, end_point);
    let start_point = at(points[0], points[a]);
    let d_start = points[0].distance(start_point);
    let mut k_start = 1;
    while k_start < a && points[0].distance(points[k_start]) < d_start {
        k_start += 1;
    }
    points.insert(k_start, start_point);
    (k_start, k_end + 1)
}

/// [`fit`] with the headings at the two ends given (unit vectors), where the line must leave and
/// arrive square to a cut line rather than along its first and last pieces.
pub fn fit_with_ends(points: &[Point2], tolerance: f64, ends: Option<(Point2, Point2)>) -> Fitted {
    let mut points = densify(points, tolerance, ends);
    let (a, b) = straight_ends(&mut points);
    let points = &points[..];
    let t = tangents_with_ends(points, ends);
    let last = points.len() - 1;
    let fits = |i: usize, j: usize| {
        j - i <= 1 || within(points, &hermite(points, &t, i, j, 0.0), i, j, tolerance)
    };
    let mut pieces = Vec::new();
    // The straight end pieces are records of their own.
    for (from, to) in [(0, a), (a, b), (b, last)] {
        gallop(from, to, &fits, &mut pieces);
    }
    let mut s = 0.0;
    let mut joints: Vec<usize> = pieces.iter().map(|p| p.0).collect();
    joints.push(points.len() - 1);
    let records = pieces
        .into_iter()
        .map(|(i, j)| {
            let r = hermite(points, &t, i, j, s);
            s += r.length;
            r
        })
        .collect();
    Fitted {
        records,
        joints,
        points: points.to_vec(),
    }
}

/// The polyline with points added on long pieces next to a corner, where a G1 curve turning at the
/// corner would stray from the piece: a Hermite piece whose end tangent is φ off its chord bulges
/// up to (4/27)·L·sin φ, so pieces next to a corner are cut to half the tolerance's worth of that.
/// The added points lie on the polyline; its shape and arc lengths do not change.
pub fn densify(points: &[Point2], tolerance: f64, ends: Option<(Point2, Point2)>) -> Vec<Point2> {
    const BULGE: f64 = 4.0 / 27.0;
    let t = tangents_with_ends(points, ends);
    let mut out = Vec::with_capacity(points.len());
    out.push(points[0]);
    for k in 0..points.len().saturating_sub(1) {
        let (a, b) = (points[k], points[k + 1]);
        let len = a.distance(b);
        if len > 0.0 {
            let dir = Point2::new((b.x - a.x) / len, (b.y - a.y) / len);
            let room = |tan: Point2| {
                let sin = (tan.x * dir.y - tan.y * dir.x).abs();
                0.5 * tolerance / (BULGE * sin.max(1e-12))
            };
            let (ra, rb) = (room(t[k]), room(t[k + 1]));
            if ra < len / 2.0 {
                out.push(Point2::new(a.x + ra * dir.x, a.y + ra * dir.y));
            }
            if rb < len / 2.0 {
                out.push(Point2::new(b.x - rb * dir.x, b.y - rb * dir.y));
            }
        }
        out.push(b);
    }
    out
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
        let r = fit(&pts, 0.01).records;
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
        let r = fit(&pts, 0.05).records;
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
    fn ends_in_line_become_straight_records() {
        // A road coming out of a bend into a straight end run of 1 m, split by a vertex (as the
        // densifier splits pieces), at both ends.
        let mut pts: Vec<Point2> = vec![p(0.0, 0.0), p(0.4, 0.0), p(1.0, 0.0)];
        pts.extend((1..=30).map(|i| {
            let a = (3.0 * i as f64).to_radians();
            p(1.0 + 20.0 * a.sin(), 20.0 * (1.0 - a.cos()))
        }));
        let (q, o) = (pts[pts.len() - 1], pts[pts.len() - 2]);
        let l = q.distance(o);
        let (dx, dy) = ((q.x - o.x) / l, (q.y - o.y) / l);
        pts.push(p(q.x + 0.3 * dx, q.y + 0.3 * dy));
        pts.push(p(q.x + dx, q.y + dy));
        let r = fit(&pts, 0.02).records;
        assert!(deviation(&pts, &r) <= 0.02);
        for end in [&r[0], &r[r.len() - 1]] {
            assert!((end.length - STRAIGHT_END).abs() < 1e-9, "{end:?}");
            assert!(
                (end.heading(0.0) - end.heading(1.0)).abs() < 1e-12,
                "{end:?}"
            );
        }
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
