//! The ends of a Seg_Axis where the Intersections cut it: straight for their last metre, and
//! the two cut points square to that piece, where the Links, the lanes and every writer's lanes
//! end. Not a stage: the geometry the intersections, links, lanes and clearance stages (and the
//! seam measure) share.

use crate::geometry::{offset, polyline};
use roadgen_ir::{Point2, Road};

/// How much of each end of a Seg_Axis is one straight piece (metres).
///
/// Beyond the paper: the cut lines (and so the ends of the Links, of the lanes and of every
/// writer's lanes) are square to the Seg_Axis's end piece. A cut that falls a few centimetres past
/// a vertex would make that piece a short stub with its own direction, and readers that take a
/// lane's end direction from the last half metre or so (OpenDRIVE readers sampling roads every
/// 0.5 m: pyxodr, esmini's previews) would put a lane end beside the connecting road's, by up to
/// the lane's offset times the turn. The chord over the last metre is the end direction instead;
/// it is within a sagitta (L²/8R, 2 cm at the tightest bends the roads pass leaves) of the axis.
pub const STRAIGHT_END: f64 = 1.0;
/// A Seg_Axis shorter than this is one straight piece: readers sampling every half metre see
/// only its two ends (pyxodr takes round(L / 0.5) samples, two below 1.25 m).
const STRAIGHT_ROAD: f64 = 1.25;

/// How long the straight end pieces of a Seg_Axis `len` long are.
pub fn straight_end(len: f64) -> f64 {
    STRAIGHT_END.min(len / 2.0)
}

/// The Seg_Axis with its first and last [`STRAIGHT_END`] replaced by their chords (a short one
/// by its chord, or by two chords meeting half way).
pub fn straight_ends(axis: Vec<Point2>) -> Vec<Point2> {
    let len = polyline::length(&axis);
    let (first, last) = (axis[0], *axis.last().expect("axis"));
    if axis.len() <= 2 {
        return axis;
    }
    if len < STRAIGHT_ROAD {
        return vec![first, last];
    }
    let d = straight_end(len);
    let st = polyline::stations(&axis);
    let mut out = vec![first, polyline::point_at(&axis, d)];
    out.extend(
        axis.iter()
            .zip(&st)
            .filter(|&(_, &s)| s > d + 1e-6 && s < len - d - 1e-6)
            .map(|(p, _)| *p),
    );
    out.push(polyline::point_at(&axis, len - d));
    out.push(last);
    polyline::dedup(&mut out);
    out
}

/// The cut of a leg and its two cut points (right, left of the outward direction): square to the
/// Seg_Axis's end piece, so the Links, the lanes and every writer's lanes end on the same line.
pub fn cut_points(r: &Road, at_end: bool) -> (f64, Point2, Point2) {
    let hw = r.attrs.width / 2.0;
    if at_end {
        let outward_cut = polyline::length(&r.axis) - r.cut_end;
        (
            outward_cut,
            seg_end_point(r, true, hw),
            seg_end_point(r, true, -hw),
        )
    } else {
        (
            r.cut_start,
            seg_end_point(r, false, -hw),
            seg_end_point(r, false, hw),
        )
    }
}

/// The point `d` left of the Seg_Axis's start or end, square to its end piece.
pub fn seg_end_point(r: &Road, at_end: bool, d: f64) -> Point2 {
    let s = if at_end {
        polyline::length(&r.seg_axis)
    } else {
        0.0
    };
    offset::point_at(&r.seg_axis, s, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn arc(radius: f64, degrees: usize) -> Vec<Point2> {
        (0..=degrees)
            .map(|d| {
                let a = (d as f64).to_radians();
                Point2::new(radius * a.sin(), radius * (1.0 - a.cos()))
            })
            .collect()
    }

    #[test]
    fn seg_axis_ends_are_one_straight_metre() {
        let axis = arc(10.0, 90);
        let len = polyline::length(&axis);
        let out = straight_ends(axis.clone());
        let n = out.len();
        assert_eq!((out[0], out[n - 1]), (axis[0], axis[axis.len() - 1]));
        assert!((out[0].distance(out[1]) - STRAIGHT_END).abs() < 1e-3);
        assert!((out[n - 2].distance(out[n - 1]) - STRAIGHT_END).abs() < 1e-3);
        // In between it is the axis; the chords are within their sagitta of it (1/(8R) = 1.25 cm).
        for p in &out {
            assert!(polyline::distance_to(&axis, *p) < 1e-9);
        }
        for p in &axis {
            let d = polyline::distance_to(&out, *p);
            assert!(d <= 0.013, "{d}");
        }
        assert!(len - polyline::length(&out) < 1e-3);
    }

    #[test]
    fn a_short_seg_axis_is_one_chord_or_two() {
        let short = polyline::slice(&arc(10.0, 90), 0.0, 1.2);
        assert_eq!(straight_ends(short.clone()).len(), 2);
        let middling = polyline::slice(&arc(10.0, 90), 0.0, 1.8);
        let out = straight_ends(middling.clone());
        assert_eq!(out.len(), 3);
        assert!((out[0].distance(out[1]) - 0.9).abs() < 1e-3);
    }
}
