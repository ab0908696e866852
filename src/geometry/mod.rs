//! Planar geometry the passes need, one algorithm a module. Hand-written where no well-kept crate
//! does the job (one-sided offsets of open polylines, centripetal Catmull-Rom through OSM vertices,
//! arc-length queries); Douglas–Peucker and polygon overlap come from `geo`.

pub mod bezier;
pub mod coincident;
pub mod fillet;
pub mod intersect;
pub mod nearest;
pub mod offset;
pub mod overlay;
pub mod polygon;
pub mod polyline;
pub mod ring_insert;
pub mod segment_index;
pub mod simplify;
pub mod smooth;

use roadgen_ir::Point2;

pub fn sub(a: Point2, b: Point2) -> Point2 {
    Point2::new(a.x - b.x, a.y - b.y)
}

pub fn add(a: Point2, b: Point2) -> Point2 {
    Point2::new(a.x + b.x, a.y + b.y)
}

pub fn scale(a: Point2, k: f64) -> Point2 {
    Point2::new(a.x * k, a.y * k)
}

pub fn dot(a: Point2, b: Point2) -> f64 {
    a.x * b.x + a.y * b.y
}

pub fn cross(a: Point2, b: Point2) -> f64 {
    a.x * b.y - a.y * b.x
}

pub fn norm(a: Point2) -> f64 {
    a.x.hypot(a.y)
}

/// `a` scaled to length 1 (or zero if it has none).
pub fn unit(a: Point2) -> Point2 {
    let n = norm(a);
    if n > 0.0 {
        scale(a, 1.0 / n)
    } else {
        Point2::new(0.0, 0.0)
    }
}

/// `a` turned 90° counter-clockwise: the left normal of a direction.
pub fn left(a: Point2) -> Point2 {
    Point2::new(-a.y, a.x)
}

pub fn lerp(a: Point2, b: Point2, t: f64) -> Point2 {
    Point2::new(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y))
}

/// Angle of `b` relative to `a`, in (-π, π], positive counter-clockwise.
pub fn signed_angle(a: Point2, b: Point2) -> f64 {
    cross(a, b).atan2(dot(a, b))
}
