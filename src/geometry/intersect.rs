//! Segment and polyline intersections.

use roadgen_ir::Point2;

/// Where segments `a0-a1` and `b0-b1` cross: the fractions along each, both in [0, 1].
/// Parallel segments do not cross.
pub fn segments(a0: Point2, a1: Point2, b0: Point2, b1: Point2) -> Option<(f64, f64)> {
    let r = a1 - a0;
    let s = b1 - b0;
    let denom = r.cross(s);
    if denom.abs() < 1e-12 {
        return None;
    }
    let qp = b0 - a0;
    let t = qp.cross(s) / denom;
    let u = qp.cross(r) / denom;
    ((0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u)).then_some((t, u))
}

/// The first crossing of two polylines, ordered by arc length along `a` (then `b`): the point and
/// the arc lengths along each.
pub fn first_crossing(a: &[Point2], b: &[Point2]) -> Option<(Point2, f64, f64)> {
    let mut sa = 0.0;
    for wa in a.windows(2) {
        let la = wa[0].distance(wa[1]);
        let mut best: Option<(f64, f64)> = None;
        let mut sb = 0.0;
        for wb in b.windows(2) {
            let lb = wb[0].distance(wb[1]);
            if let Some((t, u)) = segments(wa[0], wa[1], wb[0], wb[1]) {
                let cand = (sa + t * la, sb + u * lb);
                if best.is_none_or(|b| cand.0 < b.0 || (cand.0 == b.0 && cand.1 < b.1)) {
                    best = Some(cand);
                }
            }
            sb += lb;
        }
        if let Some((s_a, s_b)) = best {
            return Some((super::polyline::point_at(a, s_a), s_a, s_b));
        }
        sa += la;
    }
    None
}

/// Whether two polylines cross anywhere, ignoring touches within `eps` of the given shared end
/// points.
pub fn polylines_cross(a: &[Point2], b: &[Point2], ignore: &[Point2], eps: f64) -> bool {
    for wa in a.windows(2) {
        for wb in b.windows(2) {
            if let Some((t, _)) = segments(wa[0], wa[1], wb[0], wb[1]) {
                let p = wa[0].lerp(wa[1], t);
                if !ignore.iter().any(|q| q.distance(p) < eps) {
                    return true;
                }
            }
        }
    }
    false
}
