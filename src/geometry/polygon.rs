//! Simple polygon checks on closed rings (first point not repeated).

use roadgen_ir::Point2;

/// Twice the signed area: positive for counter-clockwise rings.
pub fn signed_area2(ring: &[Point2]) -> f64 {
    let n = ring.len();
    (0..n).map(|i| ring[i].cross(ring[(i + 1) % n])).sum()
}

pub fn area(ring: &[Point2]) -> f64 {
    signed_area2(ring).abs() / 2.0
}

/// The distance from `p` to the ring's outline (its closing edge included).
pub fn distance_to_boundary(ring: &[Point2], p: Point2) -> f64 {
    match ring {
        [] => f64::INFINITY,
        [only] => only.distance(p),
        [first, .., last] => super::polyline::distance_to(ring, p)
            .min(super::polyline::distance_to(&[*last, *first], p)),
    }
}

/// Makes a ring counter-clockwise.
pub fn make_ccw(ring: &mut [Point2]) {
    if signed_area2(ring) < 0.0 {
        ring.reverse();
    }
}

/// A ring is simple when it has three or more distinct points, a non-zero area, and no two
/// non-adjacent edges touch.
pub fn is_simple(ring: &[Point2]) -> bool {
    let n = ring.len();
    if n < 3 || area(ring) < 1e-9 {
        return false;
    }
    let edge = |i: usize| (ring[i], ring[(i + 1) % n]);
    let adjacent = |i: usize, j: usize| j == i + 1 || (i == 0 && j == n - 1);
    if (0..n).any(|i| ring[i].distance(ring[(i + 1) % n]) < 1e-9) {
        return false;
    }
    let crosses = |i: usize, j: usize| {
        let ((a0, a1), (b0, b1)) = (edge(i), edge(j));
        super::intersect::segments(a0, a1, b0, b1).is_some()
    };
    if n <= SMALL_RING || forced_pairwise() {
        return !(0..n).any(|i| (i + 1..n).any(|j| !adjacent(i, j) && crosses(i, j)));
    }
    // Long rings: only the pairs whose boxes meet (the same answer, without n² pairs).
    let index = super::segment_index::SegmentIndex::new((0..n).map(edge));
    !(0..n).any(|i| {
        let (a0, a1) = edge(i);
        index
            .near(a0, a1)
            .any(|j| j > i && !adjacent(i, j) && crosses(i, j))
    })
}

/// Rings up to this many points are checked pair by pair (faster than building an index).
const SMALL_RING: usize = 64;

#[cfg(not(test))]
fn forced_pairwise() -> bool {
    false
}

#[cfg(test)]
fn forced_pairwise() -> bool {
    PAIRWISE.with(|p| p.get())
}

#[cfg(test)]
thread_local! {
    /// Tests compare the indexed check with the pairwise one on the same rings.
    static PAIRWISE: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Whether `p` lies inside the ring (even-odd rule).
pub fn contains(ring: &[Point2], p: Point2) -> bool {
    let n = ring.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            inside = !inside;
        }
    }
    inside
}

/// Whether the segment `a-b` crosses the ring's outline or lies inside it.
pub fn segment_touches_ring(a: Point2, b: Point2, ring: &[Point2]) -> bool {
    let n = ring.len();
    (0..n).any(|i| super::intersect::segments(a, b, ring[i], ring[(i + 1) % n]).is_some())
        || contains(ring, a.lerp(b, 0.5))
}

/// Whether a vertex of either ring lies inside the other: a cheap test before an exact overlay
/// (it misses only overlaps made by edges crossing with no vertex inside, like a thin X).
pub fn rings_share_a_vertex_inside(a: &[Point2], b: &[Point2]) -> bool {
    a.iter().any(|p| contains(b, *p)) || b.iter().any(|p| contains(a, *p))
}

/// Convex hull (Andrew's monotone chain), counter-clockwise.
pub fn convex_hull(points: &[Point2]) -> Vec<Point2> {
    let mut pts = points.to_vec();
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    pts.dedup_by(|a, b| a.distance(*b) < 1e-9);
    if pts.len() < 3 {
        return pts;
    }
    let mut hull: Vec<Point2> = Vec::with_capacity(pts.len() * 2);
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &Point2>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && (hull[hull.len() - 1] - hull[hull.len() - 2]).cross(p - hull[hull.len() - 2])
                    <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ring(v: &[(f64, f64)]) -> Vec<Point2> {
        v.iter().map(|&(x, y)| Point2::new(x, y)).collect()
    }

    #[test]
    fn simple_and_not() {
        let sq = ring(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]);
        assert!(is_simple(&sq));
        assert_eq!(area(&sq), 1.0);
        let bow = ring(&[(0.0, 0.0), (1.0, 1.0), (1.0, 0.0), (0.0, 1.0)]);
        assert!(!is_simple(&bow));
        assert!(contains(&sq, Point2::new(0.5, 0.5)) && !contains(&sq, Point2::new(1.5, 0.5)));
        assert!(segment_touches_ring(
            Point2::new(-1.0, 0.5),
            Point2::new(0.5, 0.5),
            &sq
        ));
        assert!(segment_touches_ring(
            Point2::new(0.2, 0.5),
            Point2::new(0.8, 0.5),
            &sq
        ));
        assert!(!segment_touches_ring(
            Point2::new(2.0, 0.0),
            Point2::new(2.0, 1.0),
            &sq
        ));
        let hull = convex_hull(&ring(&[
            (0.0, 0.0),
            (2.0, 0.0),
            (1.0, 0.5),
            (2.0, 2.0),
            (0.0, 2.0),
        ]));
        assert_eq!(hull.len(), 4);
        assert!(signed_area2(&hull) > 0.0);
    }
}

#[cfg(test)]
mod indexed_tests {
    use super::*;

    /// A star-shaped ring of `n` points with radii from a fixed sequence: simple.
    fn star(n: usize) -> Vec<Point2> {
        (0..n)
            .map(|k| {
                let a = k as f64 / n as f64 * std::f64::consts::TAU;
                let r = 10.0 + ((k * 7919) % 13) as f64;
                Point2::new(r * a.cos(), r * a.sin())
            })
            .collect()
    }

    fn both(ring: &[Point2]) -> (bool, bool) {
        let indexed = is_simple(ring);
        PAIRWISE.with(|p| p.set(true));
        let pairwise = is_simple(ring);
        PAIRWISE.with(|p| p.set(false));
        (indexed, pairwise)
    }

    #[test]
    fn the_indexed_check_agrees_with_the_pairwise_one() {
        for n in [65, 200, 1000] {
            let ring = star(n);
            assert_eq!(both(&ring), (true, true), "{n}");
            // Two points swapped far apart: the ring crosses itself.
            let mut crossed = ring.clone();
            crossed.swap(3, n / 2);
            assert_eq!(both(&crossed), (false, false), "{n}");
            // A point pulled across the ring's far side.
            let mut spike = ring.clone();
            spike[n / 3] = Point2::new(-spike[n / 3].x * 1.9, -spike[n / 3].y * 1.9);
            let (a, b) = both(&spike);
            assert_eq!(a, b, "{n}");
            assert!(!a, "{n}");
        }
    }
}
