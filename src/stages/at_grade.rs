//! Ways that cross on one level without a shared node, joined where they cross. Not a stage: a
//! repair the `topology` stage makes before it splits the ways.
//!
//! OSM joins ways that meet by a shared node; a footway drawn across a street with no node where
//! they cross (JOSM's validator calls it "crossing highways") is, read literally, two surfaces on
//! one level through each other: a GIS sees them overlap, a 3D reader sees one surface fighting
//! the other, and a pedestrian router finds no way over. On whole Rutland with its footways these
//! were 43 of the 50 overlapping Link pairs check-geojson found. Where one of the two is a path
//! (a class no car may drive: footway, cycleway, steps, pedestrian street), the crossing is where
//! people cross, so a node is put there in both ways and the `topology` split makes a junction of
//! it. Two roads for cars crossing without a node are left apart and counted: the likelier mistake
//! there is a missing `bridge` or `layer` tag, and joining them would let traffic turn where it
//! cannot.

use crate::geometry::intersect;
use crate::tags;
use roadgen_ir::{Diagnostics, Point2, SourceWay};
use rstar::primitives::{GeomWithData, Line};
use rstar::{RTree, RTreeObject};
use std::collections::HashMap;

/// A crossing this close (metres) to a vertex of a way is taken to be at that vertex: no piece of
/// road shorter than this is made.
const AT_VERTEX: f64 = 0.5;
/// Ways that already share a node this close (metres) to where they cross meet there; the
/// crossing is the drawing's noise beside it.
const ALREADY_MET: f64 = 3.0;

/// What the repair needs of one chosen way.
pub struct Way<'a> {
    pub way: &'a SourceWay,
    /// Whether its class is one for people on foot or on bicycles and not for cars.
    pub path: bool,
    /// Its node ids in order (changed in place).
    pub nodes: &'a mut Vec<i64>,
}

/// One way's piece (from node `k` to `k + 1`) in the index.
type Piece = GeomWithData<Line<[f64; 2]>, (usize, usize)>;

/// Where piece `k` of way `a` crosses piece `m` of way `b`: at `ta`, `tb` along them (0..1).
struct Crossing {
    a: (usize, usize, f64),
    b: (usize, usize, f64),
    at: Point2,
}

/// Joins the ways in `ways` that cross on one level where one of the two is a path: a node where
/// they cross in both, at a vertex within [`AT_VERTEX`] or a new one (its position added to
/// `pos`, its id below every id in `taken_below`). Returns the number of crossings joined.
pub fn join(
    ways: &mut [Way],
    pos: &mut HashMap<i64, Point2>,
    taken_below: i64,
    diag: &mut Diagnostics,
) -> u64 {
    let crossings = find(ways, pos, diag);
    // Per way, the node ids to insert after piece k at t along it.
    let mut inserts: Vec<Vec<(usize, f64, i64)>> = (0..ways.len()).map(|_| Vec::new()).collect();
    let mut next_id = taken_below.min(0) - 1;
    for c in &crossings {
        let vertex_of = |(w, k, t): (usize, usize, f64)| {
            let nodes = &ways[w].nodes;
            let length = pos[&nodes[k]].distance(pos[&nodes[k + 1]]);
            if t * length < AT_VERTEX {
                Some(nodes[k])
            } else if (1.0 - t) * length < AT_VERTEX {
                Some(nodes[k + 1])
            } else {
                None
            }
        };
        let (va, vb) = (vertex_of(c.a), vertex_of(c.b));
        let id = va.or(vb).unwrap_or_else(|| {
            let id = next_id;
            next_id -= 1;
            pos.insert(id, c.at);
            id
        });
        if va.is_none() {
            inserts[c.a.0].push((c.a.1, c.a.2, id));
        }
        if vb != Some(id) {
            inserts[c.b.0].push((c.b.1, c.b.2, id));
        }
        let (wa, wb) = (ways[c.a.0].way.id, ways[c.b.0].way.id);
        diag.warn(
            "ways crossing on one level without a shared node (joined where they cross)",
            || format!("way {wa} and way {wb} at node {id}"),
        );
    }
    for (w, mut list) in inserts.into_iter().enumerate() {
        // From the last piece back, so the earlier indices stay right.
        list.sort_by(|x, y| (y.0, y.1).partial_cmp(&(x.0, x.1)).expect("finite"));
        for (k, _, id) in list {
            let nodes = &mut *ways[w].nodes;
            if nodes[k] != id && nodes[k + 1] != id {
                nodes.insert(k + 1, id);
            }
        }
    }
    crossings.len() as u64
}

/// The crossings to join, in way order; counts the car-road crossings left apart.
fn find(ways: &[Way], pos: &HashMap<i64, Point2>, diag: &mut Diagnostics) -> Vec<Crossing> {
    let level: Vec<(i8, bool, bool)> = ways.iter().map(|w| tags::level(&w.way.tags)).collect();
    let point = |w: usize, k: usize| pos.get(&ways[w].nodes[k]).copied();
    let pieces: Vec<Piece> = ways
        .iter()
        .enumerate()
        .flat_map(|(w, way)| (0..way.nodes.len() - 1).map(move |k| (w, k)))
        .filter_map(|(w, k)| {
            let (p, q) = (point(w, k)?, point(w, k + 1)?);
            Some(GeomWithData::new(Line::new([p.x, p.y], [q.x, q.y]), (w, k)))
        })
        .collect();
    let tree = RTree::bulk_load(pieces.clone());
    let mut out = Vec::new();
    for piece in &pieces {
        let (wa, ka) = piece.data;
        for other in tree.locate_in_envelope_intersecting(piece.envelope()) {
            let (wb, kb) = other.data;
            // Each pair once, and a way against itself not at all (a loop's own crossing is
            // a figure of eight, not a junction).
            if wb <= wa || level[wa] != level[wb] {
                continue;
            }
            let (a, b) = (&ways[wa], &ways[wb]);
            let ends = |w: &Way, k: usize| [w.nodes[k], w.nodes[k + 1]];
            if ends(a, ka).iter().any(|n| ends(b, kb).contains(n)) {
                continue;
            }
            let [p, q] = [piece.geom().from, piece.geom().to].map(|c| Point2::new(c[0], c[1]));
            let [r, s] = [other.geom().from, other.geom().to].map(|c| Point2::new(c[0], c[1]));
            // Strictly inside both: a crossing at a piece's end is at a node already.
            let inside = |x: f64| x > 0.0 && x < 1.0;
            let crossing = intersect::segments(p, q, r, s).filter(|&(t, u)| inside(t) && inside(u));
            let Some((ta, tb)) = crossing else {
                continue;
            };
            let at = p + (q - p) * ta;
            let shared_near = a.nodes.iter().any(|n| {
                b.nodes.contains(n) && pos.get(n).is_some_and(|x| x.distance(at) < ALREADY_MET)
            });
            if shared_near {
                continue;
            }
            if !a.path && !b.path {
                diag.warn(
                    "roads for cars crossing on one level without a shared node (left apart: a bridge or layer tag may be missing)",
                    || format!("way {} and way {}", a.way.id, b.way.id),
                );
                continue;
            }
            out.push(Crossing {
                a: (wa, ka, ta),
                b: (wb, kb, tb),
                at,
            });
        }
    }
    out.sort_by(|x, y| {
        (x.a.0, x.a.1, x.b.0, x.b.1)
            .cmp(&(y.a.0, y.a.1, y.b.0, y.b.1))
            .then(x.a.2.total_cmp(&y.a.2))
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn way(id: i64, tags: &[(&str, &str)]) -> SourceWay {
        SourceWay {
            id,
            nodes: Vec::new(),
            tags: tags
                .iter()
                .map(|(k, v)| (k.to_string(), v.to_string()))
                .collect(),
        }
    }

    #[test]
    fn a_footway_across_a_street_gets_a_node_in_both() {
        let mut pos: HashMap<i64, Point2> = [
            (1, Point2::new(0.0, 0.0)),
            (2, Point2::new(100.0, 0.0)),
            (3, Point2::new(50.0, -20.0)),
            (4, Point2::new(50.0, 20.0)),
        ]
        .into();
        let (street, footway) = (way(10, &[]), way(20, &[]));
        let (mut a, mut b) = (vec![1, 2], vec![3, 4]);
        let mut diag = Diagnostics::default();
        let mut ways = [
            Way {
                way: &street,
                path: false,
                nodes: &mut a,
            },
            Way {
                way: &footway,
                path: true,
                nodes: &mut b,
            },
        ];
        assert_eq!(join(&mut ways, &mut pos, 1, &mut diag), 1);
        assert_eq!((a, b), (vec![1, -1, 2], vec![3, -1, 4]));
        assert!(pos[&-1].distance(Point2::new(50.0, 0.0)) < 1e-9);
    }

    #[test]
    fn two_streets_crossing_stay_apart_and_a_bridge_is_not_joined() {
        let mut pos: HashMap<i64, Point2> = [
            (1, Point2::new(0.0, 0.0)),
            (2, Point2::new(100.0, 0.0)),
            (3, Point2::new(50.0, -20.0)),
            (4, Point2::new(50.0, 20.0)),
        ]
        .into();
        let street = way(10, &[]);
        let other = way(20, &[]);
        let bridge = way(30, &[("bridge", "yes"), ("layer", "1")]);
        let mut diag = Diagnostics::default();
        for (crossing, path) in [(&other, false), (&bridge, true)] {
            let (mut a, mut b) = (vec![1, 2], vec![3, 4]);
            let mut ways = [
                Way {
                    way: &street,
                    path: false,
                    nodes: &mut a,
                },
                Way {
                    way: crossing,
                    path,
                    nodes: &mut b,
                },
            ];
            assert_eq!(join(&mut ways, &mut pos, 1, &mut diag), 0);
            assert_eq!((a, b), (vec![1, 2], vec![3, 4]));
        }
        assert_eq!(
            diag.count(
                "roads for cars crossing on one level without a shared node (left apart: a bridge or layer tag may be missing)"
            ),
            1
        );
    }

    #[test]
    fn a_crossing_by_a_vertex_uses_the_vertex() {
        // The footway has a vertex 0.2 m from the street's line: the street gets that node.
        let mut pos: HashMap<i64, Point2> = [
            (1, Point2::new(0.0, 0.0)),
            (2, Point2::new(100.0, 0.0)),
            (3, Point2::new(50.0, -20.0)),
            (5, Point2::new(50.0, 0.2)),
            (4, Point2::new(50.0, 20.0)),
        ]
        .into();
        let (street, footway) = (way(10, &[]), way(20, &[]));
        let (mut a, mut b) = (vec![1, 2], vec![3, 5, 4]);
        let mut diag = Diagnostics::default();
        let mut ways = [
            Way {
                way: &street,
                path: false,
                nodes: &mut a,
            },
            Way {
                way: &footway,
                path: true,
                nodes: &mut b,
            },
        ];
        assert_eq!(join(&mut ways, &mut pos, 1, &mut diag), 1);
        assert_eq!((a, b), (vec![1, 5, 2], vec![3, 5, 4]));
        assert!(!pos.contains_key(&-1));
    }
}
