//! Hairpin fillets: where an axis still bends tighter than a radius after easing (a switchback
//! drawn with a few vertices at its apex, which curve shortening only pulls together), the stretch
//! around the bend is replaced by one cubic Bezier that leaves and rejoins the axis along it and
//! bends no tighter than the radius anywhere — the widest curve the legs leave room for, found
//! by widening the stretch a metre at a time.
//!
//! Written by hand: no crate fits a curvature-bounded curve into a polyline.

use super::{bezier, polyline};
use roadgen_ir::Point2;

/// How far (metres) either side of a tight bend the replaced stretch may reach.
const MAX_REACH: f64 = 30.0;
/// The stretch grows by this much (metres) each side per try.
const STEP: f64 = 1.0;
/// Handle lengths tried, as fractions of the stretch's chord (a semicircle's Bezier has about
/// 0.67 on each side of a chord equal to its diameter).
const HANDLES: [f64; 6] = [0.35, 0.5, 0.67, 0.85, 1.0, 1.25];
/// Fillets are designed this much wider than asked, so the sampled curve passes a vertex-wise
/// check of its radius too.
const DESIGN_MARGIN: f64 = 1.05;
/// Samples for the radius check of a candidate curve.
const RADIUS_SAMPLES: usize = 64;
/// The fillet is sampled about this often (metres).
const SPACING: f64 = 0.5;

/// Replaces the stretch around each bend of `points` tighter than `min_radius` (by `tight`, the
/// radius measure the caller uses at a vertex) with a Bezier bending no tighter than `min_radius`
/// and no further than `max_move` from the axis; the ends never move. Returns how many bends were
/// filleted.
pub fn fillet_tight_bends(
    points: &mut Vec<Point2>,
    min_radius: f64,
    max_move: f64,
    tight: impl Fn(&[Point2], usize) -> f64,
) -> usize {
    let mut done = 0;
    let mut from = 1;
    // Each fillet changes the vertices: look for the next tight one after it.
    while let Some(i) =
        (from..points.len().saturating_sub(1)).find(|&i| tight(points, i) < min_radius)
    {
        match fillet_at(points, i, min_radius, max_move, &tight) {
            Some((curve, end)) => {
                *points = curve;
                from = end;
                done += 1;
            }
            None => from = i + 1,
        }
    }
    done
}

/// The axis with the stretch around vertex `i` filleted, if a fillet fits, and the index of the
/// fillet's last point in it.
fn fillet_at(
    points: &[Point2],
    i: usize,
    min_radius: f64,
    max_move: f64,
    tight: &impl Fn(&[Point2], usize) -> f64,
) -> Option<(Vec<Point2>, usize)> {
    let st = polyline::stations(points);
    let len = st[st.len() - 1];
    // The run of tight vertices the bend is made of.
    let (mut first, mut last) = (i, i);
    while last + 2 < points.len() && tight(points, last + 1) < min_radius {
        last += 1;
    }
    while first > 1 && tight(points, first - 1) < min_radius {
        first -= 1;
    }
    // With the stations computed once: `polyline::point_at` and `tangent_at` compute them per
    // call, which over every try at every tight vertex of a long way was quadratic (a way of 150
    // nodes crammed into a metre took 17 s).
    let point_at = |s: f64| polyline::point_at_stations(points, &st, s);
    let tangent_at = |s: f64| polyline::tangent_at_stations(points, &st, s);
    let mut reach = STEP;
    while reach <= MAX_REACH {
        let (s0, s1) = ((st[first] - reach).max(0.0), (st[last] + reach).min(len));
        let (a, b) = (point_at(s0), point_at(s1));
        let (ta, tb) = (tangent_at(s0), tangent_at((s1 - 1e-6).max(0.0)));
        let chord = a.distance(b);
        // The stretch replaced, taken once the first candidate is round enough to compare.
        let mut old: Option<Vec<Point2>> = None;
        for k in HANDLES.map(|h| h * chord) {
            let c = [a, a + ta * k, b - tb * k, b];
            if min_bezier_radius(&c) < DESIGN_MARGIN * min_radius {
                continue;
            }
            let curve = bezier::sample(&c, SPACING);
            let old = old.get_or_insert_with(|| polyline::slice_at_stations(points, &st, s0, s1));
            let strays = old
                .iter()
                .any(|p| polyline::distance_to(&curve, *p) > max_move)
                || curve
                    .iter()
                    .any(|p| polyline::distance_to(old, *p) > max_move);
            if strays {
                continue;
            }
            // A vertex of the axis just before or after the fillet would leave a stub piece,
            // which turns as tightly as it is short: it goes.
            let mut out = polyline::slice(points, 0.0, s0);
            if out.len() > 2 && out[out.len() - 2].distance(a) < SPACING / 2.0 {
                out.remove(out.len() - 2);
            }
            out.pop();
            out.extend(curve);
            let end = out.len() - 1;
            let mut tail = polyline::slice(points, s1, len);
            if tail.len() > 2 && tail[1].distance(b) < SPACING / 2.0 {
                tail.remove(1);
            }
            out.extend(tail.into_iter().skip(1));
            return Some((out, end));
        }
        if s0 <= 0.0 && s1 >= len {
            break;
        }
        reach += STEP;
    }
    None
}

/// The smallest radius of curvature of a cubic Bezier, sampled.
fn min_bezier_radius(c: &[Point2; 4]) -> f64 {
    let d1 = [c[1] - c[0], c[2] - c[1], c[3] - c[2]];
    let d2 = [d1[1] - d1[0], d1[2] - d1[1]];
    (0..=RADIUS_SAMPLES)
        .map(|k| {
            let t = k as f64 / RADIUS_SAMPLES as f64;
            let u = 1.0 - t;
            let v = (d1[0] * (u * u) + d1[1] * (2.0 * u * t) + d1[2] * (t * t)) * 3.0;
            let acc = (d2[0] * u + d2[1] * t) * 6.0;
            let turn = v.cross(acc).abs();
            if turn < 1e-12 {
                f64::INFINITY
            } else {
                v.norm().powi(3) / turn
            }
        })
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::smooth;

    #[test]
    fn a_switchback_gets_the_widest_curve_its_legs_allow() {
        // Legs 8 m apart, joined by a sharp apex: a 3.25 m radius fits (a semicircle would be 4).
        let input = vec![
            Point2::new(0.0, 0.0),
            Point2::new(40.0, 0.0),
            Point2::new(44.0, 4.0),
            Point2::new(40.0, 8.0),
            Point2::new(0.0, 8.0),
        ];
        let mut axis = smooth::catmull_rom(&input);
        let before = axis.clone();
        assert!(smooth::tightest_bend(&axis) < 3.25);
        assert!(fillet_tight_bends(&mut axis, 3.25, 5.0, smooth::bend_radius) >= 1);
        assert!(
            smooth::tightest_bend(&axis) >= 3.25,
            "{}",
            smooth::tightest_bend(&axis)
        );
        assert_eq!(
            (axis[0], axis[axis.len() - 1]),
            (before[0], before[before.len() - 1])
        );
        assert!(
            axis.iter()
                .all(|p| polyline::distance_to(&before, *p) <= 5.0)
        );
    }

    #[test]
    fn legs_too_close_are_left_alone() {
        let input = vec![
            Point2::new(0.0, 0.0),
            Point2::new(40.0, 0.0),
            Point2::new(41.0, 1.0),
            Point2::new(40.0, 2.0),
            Point2::new(0.0, 2.0),
        ];
        let mut axis = smooth::catmull_rom(&input);
        let before = axis.clone();
        assert_eq!(
            fillet_tight_bends(&mut axis, 3.25, 5.0, smooth::bend_radius),
            0
        );
        assert_eq!(axis, before);
    }
}
