//! One-sided offset of an open polyline (what `geo` does not have): each vertex moves along its
//! mitred normal, then the loops that appear on the inside of tight bends are cut out.

use roadgen_ir::Point2;

/// Mitres longer than this many offset distances are cut back (very sharp corners).
const MITRE_LIMIT: f64 = 4.0;
/// How many pieces ahead a loop is looked for at the least, and how far along the axis (metres):
/// a loop on the inside of a bend spans about the bend, which fine sampling cuts into many pieces.
const LOOP_WINDOW: usize = 40;
const LOOP_REACH: f64 = 40.0;

/// A point of an offset line with the arc length of the axis point it came from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OffsetPoint {
    pub p: Point2,
    pub s: f64,
}

/// The normal direction at each vertex: the mean of the adjacent pieces' left normals, scaled so
/// the offset keeps its distance from both pieces (a mitre).
fn mitres(points: &[Point2]) -> Vec<Point2> {
    let n = points.len();
    let dirs: Vec<Point2> = points.windows(2).map(|w| (w[1] - w[0]).unit()).collect();
    (0..n)
        .map(|i| {
            let (a, b) = (dirs[i.saturating_sub(1)], dirs[i.min(n - 2)]);
            let na = a.left();
            let m = (na + b.left()).unit();
            let c = m.dot(na);
            if c.abs() < 1e-9 {
                na
            } else {
                m * (1.0 / c).min(MITRE_LIMIT)
            }
        })
        .collect()
}

/// `distance` to the left (negative: right) of `points`, with loops removed.
pub fn offset(points: &[Point2], distance: f64) -> Vec<OffsetPoint> {
    let st = super::polyline::stations(points);
    let raw: Vec<OffsetPoint> = points
        .iter()
        .zip(mitres(points))
        .zip(&st)
        .map(|((p, m), s)| OffsetPoint {
            p: *p + m * distance,
            s: *s,
        })
        .collect();
    remove_loops(raw)
}

/// The offset of one point at arc length `s` of the axis, along the axis normal there: the point
/// the cut lines and seams use, so that neighbours computing it get the same coordinates.
pub fn point_at(points: &[Point2], s: f64, distance: f64) -> Point2 {
    let p = super::polyline::point_at(points, s);
    let t = super::polyline::tangent_at(points, s);
    p + (t.left() * distance)
}

/// `points` with the loops cut out, as [`offset`] cuts them (its first and last points stay), and
/// the far ones too: for a Link's outline, assembled from an offset and exact end points computed
/// apart from it, which must be a simple polygon.
pub fn without_loops(points: Vec<Point2>) -> Vec<Point2> {
    let st = super::polyline::stations(&points);
    let pts = points
        .into_iter()
        .zip(st)
        .map(|(p, s)| OffsetPoint { p, s })
        .collect();
    remove_far_loops(remove_loops(pts))
        .into_iter()
        .map(|o| o.p)
        .collect()
}

/// Cuts out the loops of an offset line: where piece i crosses a later piece j, the vertices in
/// between are replaced by the crossing point.
fn remove_loops(mut pts: Vec<OffsetPoint>) -> Vec<OffsetPoint> {
    let mut i = 0;
    while i + 3 < pts.len() {
        let mut cut = None;
        let mut end = (i + 2 + LOOP_WINDOW).min(pts.len() - 1);
        while end < pts.len() - 1 && pts[end].s - pts[i].s < LOOP_REACH {
            end += 1;
        }
        for j in (i + 2..end).rev() {
            if let Some((t, u)) =
                super::intersect::segments(pts[i].p, pts[i + 1].p, pts[j].p, pts[j + 1].p)
            {
                let p = pts[i].p.lerp(pts[i + 1].p, t);
                let s = pts[j].s + u * (pts[j + 1].s - pts[j].s);
                cut = Some((j, OffsetPoint { p, s }));
                break;
            }
        }
        if let Some((j, crossing)) = cut {
            pts.splice(i + 1..=j, std::iter::once(crossing));
        }
        i += 1;
    }
    pts.dedup_by(|b, a| a.p.distance(b.p) < 1e-6);
    pts
}

/// Cuts out the loops the window above does not reach: on the inside of a hairpin whose arms run
/// closer than the offset's twice for longer than `LOOP_REACH` (way 6249800 in Andorra: 120 m of
/// axis between the crossing pieces), as [`remove_loops`] does, with the pieces found through an
/// index. Rare, so the index is rebuilt after each cut.
fn remove_far_loops(mut pts: Vec<OffsetPoint>) -> Vec<OffsetPoint> {
    // A line that crosses itself holds a loop, a piece of it that turns through more than half a
    // turn one way: the spread of its running turn says whether any piece does (most do not).
    let (mut turn, mut low, mut high) = (0.0f64, 0.0f64, 0.0f64);
    for w in pts.windows(3) {
        turn += super::signed_angle(w[1].p - w[0].p, w[2].p - w[1].p);
        (low, high) = (low.min(turn), high.max(turn));
    }
    if high - low < std::f64::consts::PI {
        return pts;
    }
    let mut i = 0;
    'index: while pts.len() >= 4 {
        let index =
            super::segment_index::SegmentIndex::new(pts.windows(2).map(|w| (w[0].p, w[1].p)));
        while i + 3 < pts.len() {
            let (a, b) = (pts[i].p, pts[i + 1].p);
            let mut later: Vec<usize> = index.near(a, b).filter(|&j| j >= i + 2).collect();
            later.sort_unstable_by(|x, y| y.cmp(x));
            let cut = later.into_iter().find_map(|j| {
                let (t, u) = super::intersect::segments(a, b, pts[j].p, pts[j + 1].p)?;
                let s = pts[j].s + u * (pts[j + 1].s - pts[j].s);
                Some((j, OffsetPoint { p: a.lerp(b, t), s }))
            });
            if let Some((j, crossing)) = cut {
                pts.splice(i + 1..=j, std::iter::once(crossing));
                pts.dedup_by(|b, a| a.p.distance(b.p) < 1e-6);
                i += 1;
                continue 'index;
            }
            i += 1;
        }
        break;
    }
    pts
}

/// The surface along `axis`, `half_width` each side, as a ring: the right edge forward, the left
/// edge back.
pub fn band(axis: &[Point2], half_width: f64) -> Vec<Point2> {
    let right = offset(axis, -half_width).into_iter().map(|o| o.p);
    let left: Vec<Point2> = offset(axis, half_width).into_iter().map(|o| o.p).collect();
    right.chain(left.into_iter().rev()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point2 {
        Point2::new(x, y)
    }

    #[test]
    fn offsets_keep_their_distance() {
        let l = [p(0.0, 0.0), p(10.0, 0.0), p(10.0, 10.0)];
        let left = offset(&l, 2.0);
        assert_eq!(
            left.iter().map(|o| o.p).collect::<Vec<_>>(),
            vec![p(0.0, 2.0), p(8.0, 2.0), p(8.0, 10.0)]
        );
        let right = offset(&l, -2.0);
        assert_eq!(right[1].p, p(12.0, -2.0));
        assert_eq!(point_at(&l, 5.0, 2.0), p(5.0, 2.0));
    }

    #[test]
    fn inner_loops_are_removed() {
        // A hairpin tighter than the offset: the inside offset would loop.
        let l = [
            p(0.0, 0.0),
            p(10.0, 0.0),
            p(11.0, 0.5),
            p(11.0, 1.5),
            p(10.0, 2.0),
            p(0.0, 2.0),
        ];
        let inner = offset(&l, 3.0);
        let pts: Vec<Point2> = inner.iter().map(|o| o.p).collect();
        for a in 0..pts.len() - 1 {
            for b in a + 2..pts.len() - 1 {
                assert!(
                    crate::geometry::intersect::segments(pts[a], pts[a + 1], pts[b], pts[b + 1])
                        .is_none(),
                    "{pts:?}"
                );
            }
        }
        assert!(inner.windows(2).all(|w| w[0].s <= w[1].s));
    }

    #[test]
    fn far_loops_are_removed_from_outlines() {
        // A hairpin whose arms open from 4 to 7 m over 100 m, finely sampled: the insides at 3 m
        // cross where the arms are 6 m apart, 67 m from the tip, farther than the window looks,
        // which an outline must not keep.
        let mut l: Vec<Point2> = (0..=200).map(|k| p(k as f64 * 0.5, 0.0)).collect();
        l.extend(
            (0..=200)
                .rev()
                .map(|k| p(k as f64 * 0.5, 7.0 - k as f64 * 0.015)),
        );
        l.dedup();
        let crossings = |pts: &[Point2]| {
            (0..pts.len() - 1)
                .flat_map(|a| (a + 2..pts.len() - 1).map(move |b| (a, b)))
                .filter(|&(a, b)| {
                    crate::geometry::intersect::segments(pts[a], pts[a + 1], pts[b], pts[b + 1])
                        .is_some()
                })
                .count()
        };
        let windowed: Vec<Point2> = offset(&l, 3.0).iter().map(|o| o.p).collect();
        assert!(
            crossings(&windowed) > 0,
            "the window alone leaves the far loop"
        );
        let outline = without_loops(offset(&l, 3.0).iter().map(|o| o.p).collect());
        assert_eq!(crossings(&outline), 0, "{outline:?}");
        assert_eq!(outline.first(), windowed.first());
        assert_eq!(outline.last(), windowed.last());
    }
}
