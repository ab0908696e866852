//! Rings cleaned of what GIS validity (GEOS, `geo`'s `Validation`) refuses once a writer rounds
//! the coordinates: points a centimetre apart, spikes of a few centimetres, and points that go
//! back and forth on a line. Such features come out of offsets and cuts meeting near a cut point;
//! at 7 decimals of a degree (GeoJSON) or a millimetre grid (CityJSON) they turn into
//! self-intersections. Points a caller marks as kept (the cut points two surfaces share) are never
//! moved or dropped.

use roadgen_ir::Point2;

/// What cleaning a ring may do.
#[derive(Clone, Copy, Debug)]
pub struct Tolerances {
    /// Neighbouring points closer than this become one (metres).
    pub merge: f64,
    /// A point nearer than this to the line through its neighbours is dropped (metres).
    pub collinear: f64,
    /// A point where the ring turns back by more than 180° less this angle (radians), with an
    /// arm shorter than `spike_arm`, is a spike and dropped.
    pub spike_angle: f64,
    pub spike_arm: f64,
}

pub const TOLERANCES: Tolerances = Tolerances {
    merge: 0.02,
    collinear: 0.002,
    spike_angle: 0.5,
    spike_arm: 0.5,
};

/// The ring (closed, first point not repeated) with merged, spiked and collinear points dropped,
/// except those `keep` holds; how many were dropped. A ring is never left with fewer than three
/// points.
pub fn clean(
    ring: &[Point2],
    keep: &dyn Fn(Point2) -> bool,
    t: Tolerances,
) -> (Vec<Point2>, usize) {
    let mut r: Vec<Point2> = ring.to_vec();
    let mut dropped = 0;
    loop {
        let before = r.len();
        r = pass(&r, keep, t);
        dropped += before - r.len();
        if r.len() == before || r.len() <= 3 {
            break;
        }
    }
    (r, dropped)
}

/// One sweep: each point is dropped if it is not kept and is too close to the last point kept,
/// a spike, or on the line from the last point kept to the next one.
fn pass(ring: &[Point2], keep: &dyn Fn(Point2) -> bool, t: Tolerances) -> Vec<Point2> {
    let n = ring.len();
    if n <= 3 {
        return ring.to_vec();
    }
    let mut out: Vec<Point2> = Vec::with_capacity(n);
    for i in 0..n {
        let p = ring[i];
        if keep(p) {
            out.push(p);
            continue;
        }
        let prev = out.last().copied().unwrap_or(ring[n - 1]);
        let next = ring[(i + 1) % n];
        let left = n - i - 1 + out.len();
        if left < 3 {
            out.push(p);
            continue;
        }
        // Close to the point before: one of them goes, and that one is kept or came first. Close
        // to the next, which is kept: this one goes (an unkept next is compared with this one in
        // its turn).
        if p.distance(prev) < t.merge || (p.distance(next) < t.merge && keep(next)) {
            continue;
        }
        if is_spike(prev, p, next, t) || near_line(prev, p, next) < t.collinear {
            continue;
        }
        out.push(p);
    }
    // The last point against the first (the ring closes there).
    while out.len() > 3 {
        let (last, first) = (out[out.len() - 1], out[0]);
        if !keep(last) && last.distance(first) < t.merge {
            out.pop();
        } else {
            break;
        }
    }
    out
}

fn is_spike(a: Point2, b: Point2, c: Point2, t: Tolerances) -> bool {
    let (u, v) = (a - b, c - b);
    let (lu, lv) = (u.norm(), v.norm());
    if lu < 1e-12 || lv < 1e-12 {
        return true;
    }
    let angle = crate::geometry::signed_angle(u, v).abs();
    angle < t.spike_angle && lu.min(lv) < t.spike_arm
}

/// Distance from `b` to the segment a–c.
fn near_line(a: Point2, b: Point2, c: Point2) -> f64 {
    let d = c - a;
    let len2 = d.dot(d);
    if len2 < 1e-24 {
        return b.distance(a);
    }
    let s = ((b - a).dot(d) / len2).clamp(0.0, 1.0);
    b.distance(a + d * s)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point2 {
        Point2::new(x, y)
    }

    const NONE: &dyn Fn(Point2) -> bool = &|_| false;

    #[test]
    fn a_centimetre_zigzag_at_a_corner_goes() {
        // A 10 m square whose corner at (10, 0) has a 1 cm back-and-forth after it.
        let ring = vec![
            p(0.0, 0.0),
            p(10.0, 0.0),
            p(9.995, 0.008),
            p(10.0, 0.01),
            p(10.0, 10.0),
            p(0.0, 10.0),
        ];
        let (r, dropped) = clean(&ring, NONE, TOLERANCES);
        assert_eq!(
            r,
            vec![p(0.0, 0.0), p(10.0, 0.0), p(10.0, 10.0), p(0.0, 10.0)],
            "{r:?}"
        );
        assert_eq!(dropped, 2);
    }

    #[test]
    fn kept_points_stay_though_close() {
        let ring = vec![
            p(0.0, 0.0),
            p(10.0, 0.0),
            p(10.0, 0.01),
            p(10.0, 10.0),
            p(0.0, 10.0),
        ];
        let keep = |q: Point2| q == p(10.0, 0.01) || q == p(10.0, 0.0);
        let (r, _) = clean(&ring, &keep, TOLERANCES);
        assert_eq!(r, ring);
    }

    #[test]
    fn a_spike_goes_and_a_sharp_real_corner_stays() {
        // An 8 cm spike sticking out of the bottom edge.
        let ring = vec![
            p(0.0, 0.0),
            p(5.0, 0.0),
            p(5.01, -0.08),
            p(5.025, 0.0),
            p(10.0, 0.0),
            p(10.0, 10.0),
            p(0.0, 10.0),
        ];
        let (r, _) = clean(&ring, NONE, TOLERANCES);
        assert_eq!(
            r,
            vec![p(0.0, 0.0), p(10.0, 0.0), p(10.0, 10.0), p(0.0, 10.0)],
            "{r:?}"
        );
        // A long thin wedge: its 5° tip has long arms, and is a shape, not a spike.
        let wedge = vec![p(0.0, 0.0), p(20.0, 0.0), p(0.0, 1.75), p(-1.0, 1.0)];
        assert_eq!(clean(&wedge, NONE, TOLERANCES).0, wedge);
    }
}
