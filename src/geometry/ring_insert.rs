//! Putting points back into a ring, each on the edge nearest to it, one after another: each point
//! sees the edges the ones before it made, and of edges equally near takes the first in ring order.
//! That is a scan of every edge per point; here it goes through an R-tree of the edges, kept up to
//! date as they split, because a long road cut back by a long neighbour had thousands of points
//! to put back into a ring of thousands of edges (seconds). No crate keeps a ring's order this way.

use roadgen_ir::Point2;
use rstar::RTree;
use rstar::primitives::{GeomWithData, Line};

/// An edge from vertex `.0` to vertex `.1` (ids: the ring's points first, then the inserted ones).
type Edge = GeomWithData<Line<[f64; 2]>, (usize, usize)>;
/// An edge's place in ring order: the ring edge it lies on, then its place among the pieces.
type Rank = (usize, usize);

/// Inserts every point of `points` into `ring`, in turn, on the edge nearest to it.
pub fn insert_on_nearest_edges(ring: &mut Vec<Point2>, points: &[Point2]) {
    // Fewer than two points have no edge: the first points join them as the scan would.
    let mut points = points;
    while ring.len() < 2
        && let Some((q, rest)) = points.split_first()
    {
        ring.push(*q);
        points = rest;
    }
    let n = ring.len();
    if points.is_empty() {
        return;
    }
    let mut vertices: Vec<Point2> = ring.clone();
    // Points put on ring edge k, in ring order; where each inserted vertex sits.
    let mut chains: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut chain_of: Vec<usize> = Vec::new();
    let edge = |v: &[Point2], a: usize, b: usize| -> Edge {
        GeomWithData::new(Line::new([v[a].x, v[a].y], [v[b].x, v[b].y]), (a, b))
    };
    let mut tree = RTree::bulk_load((0..n).map(|k| edge(&vertices, k, (k + 1) % n)).collect());
    for &q in points {
        // The position of an edge in ring order, from its first vertex.
        let rank = |from: usize| -> Rank {
            if from < n {
                (from, 0)
            } else {
                let k = chain_of[from - n];
                let at = chains[k]
                    .iter()
                    .position(|&v| v == from)
                    .expect("in its chain");
                (k, at + 1)
            }
        };
        let mut best: Option<(f64, Rank, (usize, usize))> = None;
        for (e, d2) in tree.nearest_neighbor_iter_with_distance_2([q.x, q.y]) {
            let (a, b) = e.data;
            // The tree's distances are rounded otherwise than the scan's: go on while an edge
            // could still tie with the best by the scan's measure.
            if let Some((d, ..)) = best
                && d2.sqrt() > d * (1.0 + 1e-9) + 1e-12
            {
                break;
            }
            let d = super::polyline::distance_to(&[vertices[a], vertices[b]], q);
            let key = (d, rank(a), (a, b));
            let better =
                best.is_none_or(|(bd, br, _)| d.total_cmp(&bd).then(key.1.cmp(&br)).is_lt());
            if better {
                best = Some(key);
            }
        }
        let (_, (k, at), (a, b)) = best.expect("a ring has edges");
        tree.remove(&edge(&vertices, a, b));
        let v = vertices.len();
        vertices.push(q);
        chain_of.push(k);
        chains[k].insert(at, v);
        tree.insert(edge(&vertices, a, v));
        tree.insert(edge(&vertices, v, b));
    }
    let mut out = Vec::with_capacity(vertices.len());
    for (k, chain) in chains.iter().enumerate() {
        out.push(vertices[k]);
        out.extend(chain.iter().map(|&v| vertices[v]));
    }
    *ring = out;
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The scan it replaces.
    fn by_scan(ring: &mut Vec<Point2>, points: &[Point2]) {
        for &q in points {
            let n = ring.len();
            let nearest = (0..n)
                .min_by(|&i, &j| {
                    let d = |k: usize| {
                        super::super::polyline::distance_to(&[ring[k], ring[(k + 1) % n]], q)
                    };
                    d(i).total_cmp(&d(j))
                })
                .unwrap();
            ring.insert(nearest + 1, q);
        }
    }

    proptest! {
        #[test]
        fn agrees_with_the_scan(
            ring in prop::collection::vec((-6i32..6, -6i32..6), 2..40),
            points in prop::collection::vec((-8i32..8, -8i32..8), 0..40),
        ) {
            // On a grid, so that ties (a point as near two edges) are common.
            let p = |(x, y): (i32, i32)| Point2::new(x as f64 * 0.5, y as f64 * 0.5);
            let ring: Vec<Point2> = ring.into_iter().map(p).collect();
            let points: Vec<Point2> = points.into_iter().map(p).collect();
            let (mut fast, mut slow) = (ring.clone(), ring);
            insert_on_nearest_edges(&mut fast, &points);
            by_scan(&mut slow, &points);
            prop_assert_eq!(fast, slow);
        }
    }
}
