//! Planar geometry the stages need, one algorithm a module. Hand-written where no well-kept crate
//! does the job (one-sided offsets of open polylines, centripetal Catmull-Rom through OSM vertices,
//! arc-length queries); Douglas–Peucker and polygon overlap come from `geo`. Vector arithmetic on
//! points is the IR's ([`Point2`]'s operators and methods).

pub mod bezier;
pub mod coincident;
pub mod fillet;
pub mod intersect;
pub mod mesh_repair;
pub mod nearest;
pub mod offset;
pub mod overlay;
pub mod polygon;
pub mod polyline;
pub mod ring_clean;
pub mod ring_insert;
pub mod segment_index;
pub mod simplify;
pub mod smooth;
pub mod written;

use roadgen_ir::Point2;

/// Angle of `b` relative to `a`, in (-π, π], positive counter-clockwise.
pub fn signed_angle(a: Point2, b: Point2) -> f64 {
    a.cross(b).atan2(a.dot(b))
}
