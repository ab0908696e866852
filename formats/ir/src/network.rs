//! The network every writer consumes: the semantic structure ([`crate::semantic`]) in the local
//! CRS of its [`Georef`], with the heights' road mask, the ground mesh and the scene when the
//! stages made them.

use crate::{
    Conflict, Connector, Crossing, DrivingSide, Georef, ILane, Intersection, Lane, Link, Road,
    WalkingArea,
};
use serde::Serialize;

/// The semantic network every writer consumes.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Network {
    pub georef: Georef,
    /// The rule of the road every stage and writer follows (see [`DrivingSide`]).
    pub driving_side: DrivingSide,
    pub roads: Vec<Road>,
    pub links: Vec<Link>,
    pub intersections: Vec<Intersection>,
    pub lanes: Vec<Lane>,
    pub ilanes: Vec<ILane>,
    pub connectors: Vec<Connector>,
    pub conflicts: Vec<Conflict>,
    /// Where pedestrians go inside the Intersections (`walking` stage, with sidewalks).
    pub walking_areas: Vec<WalkingArea>,
    pub crossings: Vec<Crossing>,
    /// Public transport stops on their lanes (`stops` stage, with `--stops`).
    pub stops: Vec<crate::Stop>,
    /// The road surface on a grid (`elevation` stage, with a DEM): where the terrain gives way to the
    /// roads.
    pub road_mask: Option<crate::RoadMask>,
    /// The terrain with the ground-level roads cut into it (`ground_mesh` stage, with a DEM). Not in the
    /// serialised IR: it is a mesh of the whole area.
    #[serde(skip)]
    pub ground_mesh: Option<crate::GroundMesh>,
    /// Bridge decks, tunnel portals, markings and the road surfaces the ground mesh does not
    /// carry (`surfaces` stage). Not serialised, as `ground_mesh`.
    #[serde(skip)]
    pub scene: Option<crate::Scene>,
}

impl Network {
    /// The level of Link `l`'s road: Links on different levels pass over or under each other.
    pub fn link_level(&self, l: crate::LinkId) -> (i8, bool, bool) {
        self.roads[self.links[l.index()].road.index()].attrs.level()
    }

    /// Whether I_Lane `il` turns (not straight on) onto `road` from another road: vehicles that do
    /// give way to pedestrians crossing the road they turn into.
    pub fn turns_onto(&self, il: crate::ILaneId, road: crate::RoadId) -> bool {
        let il = &self.ilanes[il.index()];
        let (from, to) = (
            self.lanes[il.from.index()].road,
            self.lanes[il.to.index()].road,
        );
        to == road && from != road && il.turn != crate::Turn::Straight
    }

    /// A network with nothing in it yet but its georeference.
    pub fn empty(georef: Georef) -> Self {
        Self {
            georef,
            driving_side: DrivingSide::Right,
            roads: Vec::new(),
            links: Vec::new(),
            intersections: Vec::new(),
            lanes: Vec::new(),
            stops: Vec::new(),
            ilanes: Vec::new(),
            connectors: Vec::new(),
            conflicts: Vec::new(),
            walking_areas: Vec::new(),
            crossings: Vec::new(),
            road_mask: None,
            ground_mesh: None,
            scene: None,
        }
    }
}
