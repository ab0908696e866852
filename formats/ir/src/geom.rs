use serde::{Deserialize, Serialize};

/// A point in a planar, metric CRS (metres). Also used for lon/lat pairs where the field names say so.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Point2 {
    pub x: f64,
    pub y: f64,
}

impl Point2 {
    pub const fn new(x: f64, y: f64) -> Self {
        Self { x, y }
    }

    pub fn distance(self, other: Point2) -> f64 {
        (self.x - other.x).hypot(self.y - other.y)
    }

    pub fn dot(self, other: Point2) -> f64 {
        self.x * other.x + self.y * other.y
    }

    /// The z of the 3D cross product: positive when `other` turns counter-clockwise from `self`.
    pub fn cross(self, other: Point2) -> f64 {
        self.x * other.y - self.y * other.x
    }

    /// Length, as a vector.
    pub fn norm(self) -> f64 {
        self.x.hypot(self.y)
    }

    /// Scaled to length 1, or the zero vector if it has no length (no direction to keep).
    pub fn unit(self) -> Point2 {
        let n = self.norm();
        if n > 0.0 {
            self * (1.0 / n)
        } else {
            Point2::new(0.0, 0.0)
        }
    }

    /// Turned 90° counter-clockwise: the left normal of a direction.
    pub fn left(self) -> Point2 {
        Point2::new(-self.y, self.x)
    }

    /// The point a fraction `t` of the way to `other`.
    pub fn lerp(self, other: Point2, t: f64) -> Point2 {
        Point2::new(
            self.x + t * (other.x - self.x),
            self.y + t * (other.y - self.y),
        )
    }
}

/// Points are vectors too (from the origin), as in geo-types: `a - b` is the vector from `b` to
/// `a`, `p + d * t` the point `t` along `d` from `p`.
impl std::ops::Add for Point2 {
    type Output = Point2;
    fn add(self, o: Point2) -> Point2 {
        Point2::new(self.x + o.x, self.y + o.y)
    }
}

impl std::ops::Sub for Point2 {
    type Output = Point2;
    fn sub(self, o: Point2) -> Point2 {
        Point2::new(self.x - o.x, self.y - o.y)
    }
}

impl std::ops::Mul<f64> for Point2 {
    type Output = Point2;
    fn mul(self, k: f64) -> Point2 {
        Point2::new(self.x * k, self.y * k)
    }
}

impl std::ops::Neg for Point2 {
    type Output = Point2;
    fn neg(self) -> Point2 {
        Point2::new(-self.x, -self.y)
    }
}

/// Length of a polyline, the sum of its pieces.
pub fn polyline_length(points: &[Point2]) -> f64 {
    points.windows(2).map(|w| w[0].distance(w[1])).sum()
}

/// Arc length along the polyline of its point nearest to `q`, and the distance to it.
pub fn polyline_project(points: &[Point2], q: Point2) -> (f64, f64) {
    let mut best = (0.0, f64::INFINITY);
    let mut along = 0.0;
    for w in points.windows(2) {
        let (dx, dy) = (w[1].x - w[0].x, w[1].y - w[0].y);
        let len2 = dx * dx + dy * dy;
        let t = if len2 > 0.0 {
            (((q.x - w[0].x) * dx + (q.y - w[0].y) * dy) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let p = Point2::new(w[0].x + t * dx, w[0].y + t * dy);
        let d = p.distance(q);
        if d < best.1 {
            best = (along + t * len2.sqrt(), d);
        }
        along += len2.sqrt();
    }
    best
}

/// An axis-aligned box. `BBox::EMPTY` grows with [`BBox::include`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BBox {
    pub min_x: f64,
    pub min_y: f64,
    pub max_x: f64,
    pub max_y: f64,
}

impl BBox {
    pub const EMPTY: BBox = BBox {
        min_x: f64::INFINITY,
        min_y: f64::INFINITY,
        max_x: f64::NEG_INFINITY,
        max_y: f64::NEG_INFINITY,
    };

    pub fn include(&mut self, p: Point2) {
        self.min_x = self.min_x.min(p.x);
        self.min_y = self.min_y.min(p.y);
        self.max_x = self.max_x.max(p.x);
        self.max_y = self.max_y.max(p.y);
    }

    pub fn union(mut self, other: BBox) -> BBox {
        self.min_x = self.min_x.min(other.min_x);
        self.min_y = self.min_y.min(other.min_y);
        self.max_x = self.max_x.max(other.max_x);
        self.max_y = self.max_y.max(other.max_y);
        self
    }

    pub fn is_empty(&self) -> bool {
        self.min_x > self.max_x || self.min_y > self.max_y
    }

    pub fn centre(&self) -> Point2 {
        Point2::new(
            (self.min_x + self.max_x) / 2.0,
            (self.min_y + self.max_y) / 2.0,
        )
    }

    pub fn diagonal(&self) -> f64 {
        if self.is_empty() {
            0.0
        } else {
            (self.max_x - self.min_x).hypot(self.max_y - self.min_y)
        }
    }
}

impl FromIterator<Point2> for BBox {
    fn from_iter<I: IntoIterator<Item = Point2>>(iter: I) -> Self {
        let mut b = BBox::EMPTY;
        for p in iter {
            b.include(p);
        }
        b
    }
}

/// Which of the samples `(s, h)` (stations increasing) a polyline needs so that linear
/// interpolation between the kept ones is within `tolerance` of every sample: the first and last
/// and, greedily from the start, each one a longer chord could not skip. Used to sample road
/// outlines and markings as densely as their profile bends, no denser.
pub fn samples_to_keep(samples: &[(f64, f64)], tolerance: f64) -> Vec<usize> {
    let n = samples.len();
    if n <= 2 {
        return (0..n).collect();
    }
    let mut keep = vec![0];
    let mut from = 0;
    let mut to = 2;
    while to < n {
        let (s0, h0) = samples[from];
        let (s1, h1) = samples[to];
        let fits = samples[from + 1..to].iter().all(|&(s, h)| {
            let t = if s1 > s0 { (s - s0) / (s1 - s0) } else { 0.0 };
            (h0 + t * (h1 - h0) - h).abs() <= tolerance
        });
        if fits {
            to += 1;
        } else {
            from = to - 1;
            keep.push(from);
            to = from + 2;
        }
    }
    keep.push(n - 1);
    keep
}

#[cfg(test)]
mod tests {
    use super::samples_to_keep;

    #[test]
    fn a_constant_grade_needs_its_ends_and_a_bend_its_corner() {
        let straight: Vec<(f64, f64)> = (0..10)
            .map(|i| (f64::from(i), 0.1 * f64::from(i)))
            .collect();
        assert_eq!(samples_to_keep(&straight, 0.01), vec![0, 9]);
        let kink: Vec<(f64, f64)> = (0..10)
            .map(|i| (f64::from(i), if i < 5 { 0.0 } else { f64::from(i - 5) }))
            .collect();
        assert_eq!(samples_to_keep(&kink, 0.01), vec![0, 5, 9]);
    }
}
