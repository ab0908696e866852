//! Segments indexed by their boxes (an R-tree), for the all-pairs and ray-against-ring queries
//! that were quadratic on long rings: a 9 km road cut back along its whole length (a fuzzed
//! network) took 6.6 s in the clearance stage, and longer than the fuzzer's timeout with checks on.

use roadgen_ir::Point2;
use rstar::RTree;
use rstar::primitives::{GeomWithData, Rectangle};

/// Boxes are grown by this much (metres), so a crossing the arithmetic finds a hair outside a
/// segment's exact box is still a candidate: the index only ever prunes pairs that cannot meet.
const SLACK: f64 = 1e-6;

pub struct SegmentIndex {
    tree: RTree<GeomWithData<Rectangle<[f64; 2]>, usize>>,
}

fn grown_box(a: Point2, b: Point2) -> Rectangle<[f64; 2]> {
    Rectangle::from_corners(
        [a.x.min(b.x) - SLACK, a.y.min(b.y) - SLACK],
        [a.x.max(b.x) + SLACK, a.y.max(b.y) + SLACK],
    )
}

impl SegmentIndex {
    /// The segments, numbered in the order given.
    pub fn new(segments: impl IntoIterator<Item = (Point2, Point2)>) -> Self {
        let boxes = segments
            .into_iter()
            .enumerate()
            .map(|(i, (a, b))| GeomWithData::new(grown_box(a, b), i))
            .collect();
        Self {
            tree: RTree::bulk_load(boxes),
        }
    }

    /// The numbers of the segments whose boxes meet the box of `a`–`b` (in no particular order).
    pub fn near(&self, a: Point2, b: Point2) -> impl Iterator<Item = usize> + '_ {
        let query = grown_box(a, b);
        self.tree
            .locate_in_envelope_intersecting(rstar::AABB::from_corners(
                query.lower(),
                query.upper(),
            ))
            .map(|g| g.data)
    }
}
