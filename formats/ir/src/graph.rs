//! The road graph: the paper's input, road centre axes split into segments between junctions.

use crate::{Georef, Id, Point2};
use serde::Serialize;

pub type NodeId = Id<Node>;
pub type SegmentId = Id<Segment>;
pub type JunctionId = Id<Junction>;

/// Which end of a segment.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum End {
    Start,
    End,
}

/// A graph node: the end of at least one segment, at a point shared by roads or at a dead end.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Node {
    pub id: NodeId,
    /// The input's node id (OSM id, or a synthetic id for coordinate-based formats).
    pub source_id: i64,
    pub pos: Point2,
    /// `highway=traffic_signals` on this node.
    pub traffic_signals: bool,
    /// `highway=stop` / `give_way` on this node: where it is a junction, it governs the
    /// approaches other than the main road's (see [`crate::sign`]).
    pub sign: Option<crate::ApproachSign>,
    /// A pedestrian crossing mapped on this node (`highway=crossing`).
    pub crossing: Option<crate::CrossingKind>,
    pub junction: JunctionId,
}

/// Road properties of a segment, from its tags with the typemap as fallback.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RoadAttrs {
    /// The road class (`highway` value).
    pub class: String,
    pub name: Option<String>,
    #[serde(rename = "ref")]
    pub reference: Option<String>,
    /// Lanes along the segment's direction (start to end) and against it.
    pub lanes_forward: u8,
    pub lanes_backward: u8,
    /// True when traffic runs only start to end (`oneway=-1` ways are reversed when read).
    pub oneway: bool,
    /// Surface width in metres: the carriageway (`width` tag, else lanes × lane width) and the
    /// sidewalks beside it.
    pub width: f64,
    /// Each carriageway lane's width.
    pub lane_width: f64,
    /// Widths of the sidewalks left and right of the carriageway, looking along the segment
    /// (metres, within `width`; 0: none). Only when sidewalks are asked for
    /// (`BuildOptions::sidewalks`).
    pub sidewalk_left: f64,
    pub sidewalk_right: f64,
    /// Those walkways are verges: level with the carriageway, without a kerb, where pedestrians
    /// walk along a road that has no sidewalk (a rural road).
    pub verges: bool,
    /// Cycle lanes or tracks on the left and right, looking along the segment (within
    /// `width`, between the carriageway and the sidewalk), each running with the traffic of its
    /// side. Only when cycleways are asked for (`BuildOptions::cycleways`).
    pub cycle_left: Option<CycleWay>,
    pub cycle_right: Option<CycleWay>,
    /// Speed limit in km/h (`maxspeed`, else the typemap's default for the class).
    pub speed_kmh: f64,
    /// The paper's design speed v (km/h), side friction u and superelevation i for corner radii.
    pub design_speed_kmh: f64,
    pub side_friction: f64,
    pub superelevation: f64,
    /// Right-of-way rank of the class (larger wins), as SUMO's edge priority.
    pub priority: i32,
    /// `turn:lanes:forward` / `turn:lanes:backward` (or `turn:lanes` on one-ways), lanes left to right.
    pub turn_lanes_forward: Option<String>,
    pub turn_lanes_backward: Option<String>,
    /// What each lane admits (access tags, bus lanes), one entry per lane as `turn_lanes_*`
    /// lists them: left to right looking along the lane's direction.
    pub lane_use_forward: Vec<crate::LaneUse>,
    pub lane_use_backward: Vec<crate::LaneUse>,
    /// Each lane's speed limit (km/h), listed as `lane_use_*`: `maxspeed:lanes`, else its
    /// direction's (`maxspeed:forward|backward`), else `speed_kmh`, capped by an advisory speed.
    pub lane_speed_forward: Vec<f64>,
    pub lane_speed_backward: Vec<f64>,
    /// `maxspeed=none`: no limit. `speed_kmh` is the typemap's speed for it (130 km/h, the
    /// German advisory speed), which the writers write: SUMO needs a number, and OpenDRIVE's
    /// `no limit` is for road types only, which netconvert does not read.
    pub speed_unlimited: bool,
    pub roundabout: bool,
    pub bridge: bool,
    pub tunnel: bool,
    pub layer: i8,
}

/// A cycle lane beside a carriageway: painted on it (`cycleway=lane`), or a track behind its
/// kerb (`cycleway=track`), for bicycles only.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CycleWay {
    pub width: f64,
    pub track: bool,
}

impl RoadAttrs {
    /// The width of the carriageway's lanes for motor traffic: the surface without its
    /// sidewalks and cycle lanes.
    pub fn carriageway_width(&self) -> f64 {
        self.width - self.sidewalk_left - self.sidewalk_right - self.cycle_width()
    }

    /// The width the cycle lanes take, both sides.
    pub fn cycle_width(&self) -> f64 {
        [self.cycle_left, self.cycle_right]
            .iter()
            .flatten()
            .map(|c| c.width)
            .sum()
    }

    /// The level a road is on: roads on different levels pass over or under each other.
    pub fn level(&self) -> (i8, bool, bool) {
        (self.layer, self.bridge, self.tunnel)
    }

    /// Off the ground, over whatever is below: a bridge, or a road mapped on a higher layer (a
    /// ramp or viaduct over another road that OSM did not tag `bridge`). Such roads are drawn as
    /// decks over the terrain, not cut into it.
    pub fn is_elevated(&self) -> bool {
        !self.tunnel && (self.bridge || self.layer > 0)
    }
}

/// A piece of road centre axis between two graph nodes, with no graph node inside.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Segment {
    pub id: SegmentId,
    /// The source way it was cut from.
    pub way_id: i64,
    pub from: NodeId,
    pub to: NodeId,
    /// Local coordinates, `from` first. At least two points, no two consecutive equal.
    pub points: Vec<Point2>,
    /// Indices into `points` of interior `highway=traffic_signals` nodes.
    pub signals: Vec<u32>,
    /// Stop and give-way signs on interior nodes.
    pub signs: Vec<crate::SegmentSign>,
    /// Pedestrian crossings mapped on interior nodes.
    pub crossings: Vec<crate::SegmentCrossing>,
    pub attrs: RoadAttrs,
    /// Set when both ends lie in one joined junction: the segment is part of that junction's area.
    pub internal_to: Option<JunctionId>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum JunctionKind {
    /// One leg.
    DeadEnd,
    /// Two legs: roads meet end to end (a change of tags), no choice of way.
    Continuation,
    /// Three or more legs.
    Junction,
}

/// A segment end at a junction.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Leg {
    pub segment: SegmentId,
    pub end: End,
}

/// One physical junction: one graph node, or several joined (dual carriageways, short links).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Junction {
    pub id: JunctionId,
    /// Sorted.
    pub nodes: Vec<NodeId>,
    /// Mean of the nodes' positions.
    pub centre: Point2,
    /// Segment ends that lead out of the junction, counter-clockwise by their direction from the centre,
    /// starting from east. Internal segments are not legs.
    pub legs: Vec<Leg>,
    pub kind: JunctionKind,
    pub traffic_signals: bool,
}

/// The road graph in a local metric CRS.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RoadGraph {
    pub georef: Georef,
    pub nodes: Vec<Node>,
    pub segments: Vec<Segment>,
    pub junctions: Vec<Junction>,
    /// The turn restrictions for cars the input maps (the `topology` stage reads them).
    pub restrictions: Vec<crate::TurnRestriction>,
    /// The public transport stops the input maps (with `--stops`).
    pub stops: Vec<StopPoint>,
}

impl RoadGraph {
    pub fn node(&self, id: NodeId) -> &Node {
        &self.nodes[id]
    }

    pub fn segment(&self, id: SegmentId) -> &Segment {
        &self.segments[id]
    }

    pub fn junction(&self, id: JunctionId) -> &Junction {
        &self.junctions[id]
    }

    /// The input id of a junction's first node: how messages name the junction.
    pub fn junction_node_id(&self, id: JunctionId) -> i64 {
        self.node(self.junction(id).nodes[0]).source_id
    }

    /// The junction a segment end belongs to.
    pub fn junction_at(&self, leg: Leg) -> JunctionId {
        let s = self.segment(leg.segment);
        let node = match leg.end {
            End::Start => s.from,
            End::End => s.to,
        };
        self.node(node).junction
    }
}

/// Who stops there.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StopKind {
    Bus,
    Tram,
}

/// A stop as mapped: a node on a road way (a stop position), or beside it (a platform, a pole).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StopPoint {
    /// The input's node id (OSM).
    pub node: i64,
    pub pos: Point2,
    pub name: Option<String>,
    pub kind: StopKind,
    /// The node is a node of a road way (the vehicles stop on it, not beside it).
    pub on_road: bool,
}
