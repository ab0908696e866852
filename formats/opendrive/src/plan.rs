//! A road's reference line as OpenDRIVE readers see it: the fitted records, evaluated at a road
//! coordinate `s` the way readers do it (a normalized `paramPoly3` at `p = (s − s₀)/length`), and
//! the map from arc length along our polyline (where cuts and profiles are measured) to that `s`.

use crate::geometry::{self, Fitted, ParamPoly3};
use roadgen_ir::Point2;

pub struct ReferenceLine {
    pub records: Vec<ParamPoly3>,
    pub length: f64,
    /// The polyline as fitted, the arc length at each of its vertices, and the record each of its
    /// pieces lies on.
    points: Vec<Point2>,
    u: Vec<f64>,
    piece_record: Vec<usize>,
}

impl ReferenceLine {
    /// The polyline fitted within `tolerance`, leaving and arriving along `ends` if given (see
    /// [`geometry::fit_with_ends`]).
    pub fn fit(points: &[Point2], tolerance: f64, ends: Option<(Point2, Point2)>) -> Self {
        let Fitted {
            records,
            joints,
            points,
        } = geometry::fit_with_ends(points, tolerance, ends);
        let mut u = Vec::with_capacity(points.len());
        let mut acc = 0.0;
        for (i, p) in points.iter().enumerate() {
            if i > 0 {
                acc += points[i - 1].distance(*p);
            }
            u.push(acc);
        }
        let mut piece_record = Vec::with_capacity(points.len());
        for k in 0..records.len() {
            piece_record.extend(std::iter::repeat_n(k, joints[k + 1] - joints[k]));
        }
        let length = records.iter().map(|r| r.length).sum();
        Self {
            records,
            length,
            points,
            u,
            piece_record,
        }
    }

    /// One record (a connecting road's Bezier), its polyline being the record itself.
    pub fn single(record: ParamPoly3) -> Self {
        let length = record.length;
        Self {
            points: vec![record.point(0.0), record.point(1.0)],
            records: vec![record],
            length,
            u: vec![0.0, length],
            piece_record: vec![0],
        }
    }

    /// The reader's s of the point `u` metres along our polyline: where on its record a reader
    /// finds the point nearest to it.
    pub fn s_at(&self, u: f64) -> f64 {
        let last = self.u.len() - 1;
        if u <= 0.0 || last == 0 {
            return 0.0;
        }
        if u >= self.u[last] {
            return self.length;
        }
        let i = (self.u.partition_point(|&v| v <= u) - 1).min(last - 1);
        let f = (u - self.u[i]) / (self.u[i + 1] - self.u[i]).max(1e-12);
        let (a, b) = (self.points[i], self.points[i + 1]);
        let q = Point2::new(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y));
        let r = &self.records[self.piece_record[i]];
        r.s + geometry::nearest(r, q).1 * r.length
    }

    /// Arc length along our polyline of the point nearest to `q`, for points that follow each
    /// other along the line: the pieces around
    /// `hint` (the piece the last point fell on) are searched first, the whole line only if
    /// nothing there is within `near` metres. Returns the arc length and the piece.
    pub fn project_near(&self, q: Point2, hint: usize, near: f64) -> (f64, usize) {
        const BEHIND: usize = 8;
        const AHEAD: usize = 64;
        let pieces = self.points.len() - 1;
        let (lo, hi) = (hint.saturating_sub(BEHIND), (hint + AHEAD).min(pieces));
        let (d, u, i) = self.project_range(q, lo, hi);
        if d <= near {
            return (u, i);
        }
        let (_, u, i) = self.project_range(q, 0, pieces);
        (u, i)
    }

    /// The nearest point to `q` on pieces `lo..hi`: its distance, arc length and piece. Pieces
    /// are compared by squared distance: `hypot` on every piece was a twentieth of a whole build.
    fn project_range(&self, q: Point2, lo: usize, hi: usize) -> (f64, f64, usize) {
        let mut best = (f64::INFINITY, 0.0, lo);
        for (k, w) in self.points[lo..=hi.max(lo + 1).min(self.points.len() - 1)]
            .windows(2)
            .enumerate()
        {
            let i = lo + k;
            let (dx, dy) = (w[1].x - w[0].x, w[1].y - w[0].y);
            let len2 = dx * dx + dy * dy;
            let f = if len2 > 0.0 {
                (((q.x - w[0].x) * dx + (q.y - w[0].y) * dy) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let (ex, ey) = (w[0].x + f * dx - q.x, w[0].y + f * dy - q.y);
            let d2 = ex * ex + ey * ey;
            if d2 < best.0 {
                best = (d2, self.u[i] + f * (self.u[i + 1] - self.u[i]), i);
            }
        }
        (best.0.sqrt(), best.1, best.2)
    }

    /// Position and heading of the reference line at `s`, as a reader computes them.
    pub fn pose(&self, s: f64) -> (Point2, f64) {
        pose(&self.records, s)
    }

    /// The point `t` metres left of the reference line at `s`.
    pub fn point(&self, s: f64, t: f64) -> Point2 {
        let (p, h) = self.pose(s);
        Point2::new(p.x - t * h.sin(), p.y + t * h.cos())
    }
}

/// Position and heading at `s` on a chain of records (clamped to its ends).
pub fn pose(records: &[ParamPoly3], s: f64) -> (Point2, f64) {
    let k = records.partition_point(|r| r.s <= s).saturating_sub(1);
    let r = &records[k];
    let p = if r.length > 0.0 {
        ((s - r.s) / r.length).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (r.point(p), r.heading(p))
}
