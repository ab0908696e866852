//! roadgen's format-neutral model.
//!
//! Readers (crates under `formats/`) turn their files into [`SourceData`]: ways with tags and nodes with
//! coordinates in the source CRS, as close to the input as possible. The generation stages of the root
//! crate turn that into a [`RoadGraph`] in a local metric CRS described by a [`Georef`], and later into
//! the paper's semantic network (Links, Intersections, lanes): the [`Network`] the writers consume.
//! Its parts refer to each other by typed ids ([`Id<T>`], as naga's handles), which index their
//! lists directly (`net.roads[lane.road]`). Points are vectors too (`a - b`, `p + d * t`).
//!
//! This crate knows no file format: no XML, no PBF, no shapefile. It owns the types every format shares
//! and a few rules that are not tied to one format (how source attributes map to tags, how problems are
//! reported).

mod access;
mod builder;
mod diag;
mod error;
mod geom;
mod georef;
mod graph;
mod ground;
mod id;
mod network;
mod raster;
mod restriction;
mod scene;
mod semantic;
mod sign;
mod source;
mod transit;
mod walking;

pub use access::{LaneUse, Mode, Modes};
pub use builder::LineSetBuilder;
pub use diag::{Diagnostics, WarningKind};
pub use error::{Location, ReadError};
pub use geom::{BBox, Point2, polyline_length, polyline_project, samples_to_keep};
pub use georef::Georef;
pub use graph::{
    CycleWay, End, Junction, JunctionId, JunctionKind, Leg, Node, NodeId, RoadAttrs, RoadGraph,
    Segment, SegmentId, StopKind, StopPoint,
};
pub use ground::{GroundMesh, Ortho, Paving, Surface};
pub use id::{Id, IdVec, ids};
pub use network::Network;
pub use raster::{RoadMask, SourceDem, SourceImage};
pub use restriction::{RestrictionKind, TurnRestriction, Via};
pub use scene::{Part, PartKind, Scene, TriMesh};
pub use semantic::{
    Conflict, ConflictKind, Connector, DrivingSide, ForbiddenMove, ILane, ILaneId, Intersection,
    IntersectionId, KERB_HEIGHT, Lane, LaneId, LaneKind, Link, LinkId, MAX_REGULATED_ILANES,
    Profile, Road, RoadId, Side, Sign, Turn,
};
pub use sign::{ApproachSign, CrossingKind, PrioritySign, SegmentCrossing, SegmentSign};
pub use source::{
    AttributeMapping, Member, MemberKind, SourceCrs, SourceData, SourceNode, SourceRelation,
    SourceWay, Tags, road_class,
};
pub use transit::{Stop, StopId};
pub use walking::{Crossing, CrossingFoe, CrossingId, WalkingArea, WalkingAreaId};
