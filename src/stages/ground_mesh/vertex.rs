//! The vertices of the ground's triangulation: where each comes from, and its height.

use roadgen_ir::Point2;
use spade::{ConstrainedDelaunayTriangulation, HasPosition};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Kind {
    /// A vertex of a ground road outline, at the road's height.
    Road,
    /// Where two outlines cross (made by the triangulation); its height comes from what it is on.
    Split,
    /// A vertex of a bridge outline: ground, kept below the deck.
    Bridge,
    /// Where a cut or fill slope meets the ground.
    Toe,
    /// A DEM sample.
    Ground,
}

#[derive(Clone, Copy, Debug)]
pub(super) struct Vertex {
    pub(super) pos: spade::Point2<f64>,
    pub(super) h: f64,
    pub(super) kind: Kind,
}

impl HasPosition for Vertex {
    type Scalar = f64;
    fn position(&self) -> spade::Point2<f64> {
        self.pos
    }
}

impl Vertex {
    pub(super) fn new(p: Point2, h: f64, kind: Kind) -> Self {
        Self {
            pos: spade::Point2::new(p.x, p.y),
            h,
            kind,
        }
    }

    pub(super) fn point(&self) -> Point2 {
        Point2::new(self.pos.x, self.pos.y)
    }
}

pub(super) type Cdt = ConstrainedDelaunayTriangulation<Vertex>;
