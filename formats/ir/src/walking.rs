//! Where pedestrians go inside an Intersection: walking areas at its corners join the sidewalks
//! (and the lanes of roads without sidewalks that pedestrians walk in) that meet there, and
//! crossings over its legs lead from one walking area to another (the paper's
//! I_Lanes, for walkers). A crossing knows the I_Lanes that pass over it and who gives way, as a
//! [`crate::Conflict`] knows it for two I_Lanes. The network lists them by Intersection, in the
//! Intersection's clockwise order. The Intersection's polygon still holds all of it
//! (walking areas at its corners, crossings at its legs' mouths); writers that draw the street
//! carve them out of it.

use crate::{CrossingKind, ILaneId, Id, IntersectionId, LaneId, Point2, RoadId};
use serde::Serialize;

pub type WalkingAreaId = Id<WalkingArea>;
pub type CrossingId = Id<Crossing>;

/// The paved corner of an Intersection between two legs, where their sidewalks and the crossings
/// beside them meet; it reaches over the mouths of legs pedestrians walk on (roads without
/// sidewalks), and is the whole Intersection where every leg is such.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WalkingArea {
    pub id: WalkingAreaId,
    pub intersection: IntersectionId,
    /// Closed ring (first point not repeated), counter-clockwise: the sidewalks' ends at the legs'
    /// cut lines, the Intersection's kerb corner between them, and the carriageway's edge.
    pub polygon: Vec<Point2>,
    /// The lanes pedestrians walk in that end or start here, in the Intersection's clockwise
    /// order of Links: sidewalks, and the kerb lanes of roads without one that admit them.
    pub lanes: Vec<LaneId>,
}

/// A crossing over one leg of an Intersection, at its mouth, from one walking area to another.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Crossing {
    pub id: CrossingId,
    pub intersection: IntersectionId,
    /// The leg it crosses.
    pub road: RoadId,
    pub from: WalkingAreaId,
    pub to: WalkingAreaId,
    /// Centre line, from `from` to `to`.
    pub centre: Vec<Point2>,
    pub width: f64,
    pub kind: CrossingKind,
    /// The I_Lanes that pass over it.
    pub foes: Vec<CrossingFoe>,
}

/// An I_Lane over a crossing, and whether its vehicles give way to the crossing's pedestrians (if
/// not, the pedestrians wait for them).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct CrossingFoe {
    pub ilane: ILaneId,
    pub ilane_yields: bool,
}

impl Crossing {
    /// Vehicles give way to every pedestrian on it (a zebra, or at a signal whose phase is the
    /// pedestrians').
    pub fn pedestrians_first(&self) -> bool {
        self.kind != CrossingKind::Unmarked
    }
}
