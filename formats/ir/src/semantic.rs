//! The paper's semantic structure (sections 3.1 and 4): Roads with their Seg_Axis, the two Links of
//! each road, Intersections, lanes inside Links (L_Lanes), lanes through Intersections (I_Lanes),
//! Connectors between Links, and the conflicts between I_Lanes that right of way is decided on.
//!
//! All geometry is in the local metric CRS of the network's [`crate::Georef`].

use crate::{Id, JunctionId, Point2, RoadAttrs, SegmentId};
use serde::Serialize;

pub type RoadId = Id<Road>;
pub type LinkId = Id<Link>;
pub type IntersectionId = Id<Intersection>;
pub type LaneId = Id<Lane>;
pub type ILaneId = Id<ILane>;

/// Which half of a road, looking along its axis (start to end).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize)]
pub enum Side {
    Left,
    Right,
}

impl Side {
    /// The other half.
    pub fn other(self) -> Side {
        match self {
            Side::Left => Side::Right,
            Side::Right => Side::Left,
        }
    }
}

/// The side of the road traffic keeps to: the network's rule of the road (OpenDRIVE's `rule`,
/// SUMO's `lefthand`). Left-hand traffic mirrors what the right-hand rule decides, and nothing
/// else: a road's forward lanes lie left of its axis and its backward lanes right, lanes are
/// counted from the left kerb, the turn towards the kerb (crossing no oncoming traffic) is the
/// left one, and traffic from the left has priority where no sign or class decides.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum DrivingSide {
    #[default]
    Right,
    Left,
}

impl DrivingSide {
    /// The side of its axis a road's forward lanes lie on.
    pub fn forward_side(self) -> Side {
        match self {
            DrivingSide::Right => Side::Right,
            DrivingSide::Left => Side::Left,
        }
    }

    /// +1 under right-hand traffic, −1 under left-hand: what turns a rule stated for the right
    /// (an offset or an angle, left positive) into its mirror.
    pub fn sign(self) -> f64 {
        match self {
            DrivingSide::Right => 1.0,
            DrivingSide::Left => -1.0,
        }
    }

    /// The turn towards the kerb: right under right-hand traffic, left under left-hand.
    pub fn kerb_turn(self) -> Turn {
        match self {
            DrivingSide::Right => Turn::Right,
            DrivingSide::Left => Turn::Left,
        }
    }

    /// The turn across the oncoming traffic: the mirror of [`DrivingSide::kerb_turn`].
    pub fn far_turn(self) -> Turn {
        match self {
            DrivingSide::Right => Turn::Left,
            DrivingSide::Left => Turn::Right,
        }
    }
}

/// The paper's signed Link–Intersection (and L_Lane–Intersection) relation: `Plus` when traffic
/// in the Link flows into the Intersection, `Minus` when it flows out of it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Sign {
    Plus,
    Minus,
}

/// One road segment between two junctions, as the generation sees it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Road {
    pub id: RoadId,
    pub segment: SegmentId,
    pub way_id: i64,
    pub attrs: RoadAttrs,
    /// The smoothed centre axis of the whole segment, junction node to junction node.
    pub axis: Vec<Point2>,
    /// Where the Intersections cut the axis: arc lengths along `axis` (start cut < end cut).
    pub cut_start: f64,
    pub cut_end: f64,
    /// The part of `axis` between the cuts: the paper's Seg_Axis.
    pub seg_axis: Vec<Point2>,
    /// The input's ids of the graph nodes at the axis' two ends (OSM node ids), for writers that
    /// name junctions after them.
    pub start_node: i64,
    pub end_node: i64,
    /// Intersection at each end; `None` at a dead end.
    pub start: Option<IntersectionId>,
    pub end: Option<IntersectionId>,
    pub left_link: LinkId,
    pub right_link: LinkId,
    /// The stop or give-way sign traffic on this road meets where it arrives at its start
    /// (`sign_at_start`, the backward lanes) or its end Intersection (`sign_at_end`).
    pub sign_at_start: Option<crate::ApproachSign>,
    pub sign_at_end: Option<crate::ApproachSign>,
    /// The longitudinal profile of the Seg_Axis, when a DEM was given (`elevation` stage).
    pub profile: Option<Profile>,
}

impl Road {
    /// The height of a point of this road's surface: the profile where the point is across from
    /// the Seg_Axis (the cross-section is level); `None` without a profile. Linear in the
    /// Seg_Axis' length: callers with many points index the axis themselves.
    pub fn surface_height(&self, p: crate::Point2) -> Option<f64> {
        let profile = self.profile.as_ref()?;
        // On the Seg_Axis (not the whole axis: a hairpin's other leg may be nearer).
        let (u, _) = crate::polyline_project(&self.seg_axis, p);
        Some(profile.height_at((self.cut_start + u).clamp(self.cut_start, self.cut_end)))
    }

    /// The sign traffic meets arriving at the road's end (`at_end`) or its start.
    pub fn sign_at(&self, at_end: bool) -> Option<crate::ApproachSign> {
        if at_end {
            self.sign_at_end
        } else {
            self.sign_at_start
        }
    }

    /// On a bridge or in a tunnel: not on the ground.
    pub fn is_structure(&self) -> bool {
        self.attrs.bridge || self.attrs.tunnel
    }
}

/// Heights along a Seg_Axis at evenly spaced stations: `heights[k]` at arc length
/// `s0 + k·step` of the road's axis; the first and last are the heights at the two cuts.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Profile {
    pub s0: f64,
    pub step: f64,
    pub heights: Vec<f64>,
    /// The DEM's ground height at the same stations (what a draped road would follow).
    pub ground_heights: Vec<f64>,
}

impl Profile {
    /// Height at arc length `s` of the axis, linear between stations, clamped to the ends.
    pub fn height_at(&self, s: f64) -> f64 {
        let n = self.heights.len();
        if n == 1 || self.step <= 0.0 {
            return self.heights[0];
        }
        let t = ((s - self.s0) / self.step).clamp(0.0, (n - 1) as f64);
        let k = (t.floor() as usize).min(n - 2);
        let f = t - k as f64;
        self.heights[k] * (1.0 - f) + self.heights[k + 1] * f
    }
}

/// Half a road: the area between its Seg_Axis and one outer boundary, closed by the two cut lines.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Link {
    pub id: LinkId,
    pub road: RoadId,
    pub side: Side,
    /// The outer boundary between the cuts, in the axis direction, compressed (Douglas–Peucker).
    pub boundary: Vec<Point2>,
    /// Closed ring (first point not repeated), counter-clockwise: the paper's
    /// {q1..qM (Seg_Axis), q̃N..q̃1 (boundary)} up to orientation.
    pub polygon: Vec<Point2>,
    /// The lanes inside this Link.
    pub lanes: Vec<LaneId>,
    /// The part of `polygon` behind the kerb (its sidewalk, and a cycle track beside it), as
    /// simple counter-clockwise rings inside it, [`KERB_HEIGHT`] above the carriageway; empty
    /// without one (`kerbs` stage, when an output needs meshes).
    pub raised: Vec<Vec<Point2>>,
}

/// How far sidewalks, cycle tracks and the walking areas joining them stand above the
/// carriageway (metres): the kerb's step, in every writer that draws or states heights.
pub const KERB_HEIGHT: f64 = 0.15;

/// Where Links meet: one per junction of two or more legs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Intersection {
    pub id: IntersectionId,
    pub junction: JunctionId,
    /// The input's ids of the graph nodes joined into it (OSM node ids), sorted.
    pub nodes: Vec<i64>,
    /// Closed ring (first point not repeated), counter-clockwise, kerb corners sampled round.
    pub polygon: Vec<Point2>,
    /// The Links that touch it with their signs, clockwise.
    pub links: Vec<(LinkId, Sign)>,
    /// Corner tangent distances that had to be shortened (very acute angles), and corners that
    /// could not be rounded at all.
    pub clamped_corners: u32,
    /// The polygon fell back to the convex hull of the cut points (the paper's convex polygon).
    pub convex_fallback: bool,
    pub traffic_signals: bool,
    /// The legs with a pedestrian crossing mapped on or beside them (sorted by road, one each),
    /// and how it is marked: the `walking` stage crosses them, even where it would not guess a
    /// crossing (a junction of two legs).
    pub tagged_crossings: Vec<(RoadId, crate::CrossingKind)>,
    /// The Intersection's one height (it is flat), when a DEM was given (`elevation` stage).
    pub height: Option<f64>,
    /// Every leg is a roundabout ring or enters one.
    pub roundabout: bool,
    /// Every approach stops (`stop=all`, or a stop sign on each): first come, first go.
    pub all_way_stop: bool,
    pub ilanes: Vec<ILaneId>,
    /// The walking areas behind the kerb (those joining only sidewalks and cycle tracks), as
    /// simple counter-clockwise rings inside `polygon`, [`KERB_HEIGHT`] above its height; the
    /// rest is carriageway, crossings included (`kerbs` stage, when an output needs meshes).
    pub raised: Vec<Vec<Point2>>,
    /// Movements that turn restrictions forbid here, to whom: no I_Lane of the movement admits
    /// them (`ilanes` stage). Sorted by movement, one entry per movement.
    pub forbidden: Vec<ForbiddenMove>,
}

/// A movement through an Intersection (incoming road → outgoing road) that turn restrictions
/// forbid to the road users `modes`: the I_Lanes of the movement admit none of them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize)]
pub struct ForbiddenMove {
    pub from: RoadId,
    pub to: RoadId,
    pub modes: crate::Modes,
}

impl Intersection {
    /// The road users turn restrictions forbid the movement from road `from` to road `to` here.
    pub fn forbidden_to(&self, from: RoadId, to: RoadId) -> crate::Modes {
        self.forbidden
            .binary_search_by(|m| (m.from, m.to).cmp(&(from, to)))
            .map_or(crate::Modes::NONE, |k| self.forbidden[k].modes)
    }
}

/// A lane inside a Link (the paper's L_Lane), in its direction of travel.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Lane {
    pub id: LaneId,
    pub road: RoadId,
    pub link: LinkId,
    /// True when it runs along the road axis (start to end).
    pub forward: bool,
    /// 0 is the lane at the kerb: the rightmost in its direction of travel under right-hand
    /// traffic, the leftmost under left-hand (SUMO's index 0 in both).
    pub index_from_kerb: u8,
    /// Signed offset of the lane centre from the axis, left positive (metres).
    pub offset: f64,
    pub width: f64,
    /// Centre line in the direction of travel.
    pub centre: Vec<Point2>,
    /// Intersection it leaves (relation −) and enters (relation +); `None` at a dead end.
    pub from: Option<IntersectionId>,
    pub to: Option<IntersectionId>,
    /// The lane's entry of `turn:lanes`, when tagged (`left`, `through;right`, ...).
    pub turns: Option<String>,
    /// Who may use it, and who only to reach a destination on it.
    pub allowed: crate::Modes,
    pub destination_only: crate::Modes,
    /// Its speed limit (km/h; see [`crate::RoadAttrs::lane_speed_forward`]).
    pub speed_kmh: f64,
    /// A lane of the carriageway, or a sidewalk beside it.
    pub kind: LaneKind,
    /// Height of each point of `centre`, when a DEM was given (`elevation` stage).
    pub heights: Option<Vec<f64>>,
}

/// What a lane is part of.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum LaneKind {
    /// The carriageway (vehicles, and whoever its access tags admit).
    Traffic,
    /// A sidewalk at the carriageway's edge, raised by a kerb, for pedestrians only. It runs
    /// along its road's direction like the lanes beside it (SUMO's pedestrians walk it both
    /// ways); an Intersection's walking areas join the sidewalks around it, not I_Lanes.
    Sidewalk,
    /// A verge at the carriageway's edge, level with it, where pedestrians walk along a road
    /// without a sidewalk; otherwise as a sidewalk.
    Verge,
    /// A cycle lane painted on the carriageway at its edge, for bicycles only; it runs through
    /// Intersections on I_Lanes like the carriageway's lanes.
    CycleLane,
    /// A cycle track behind the kerb, raised like the sidewalk beside it; otherwise as a cycle
    /// lane.
    CycleTrack,
}

impl LaneKind {
    /// A sidewalk or a verge: for pedestrians, beside the carriageway.
    pub fn is_walkway(self) -> bool {
        matches!(self, LaneKind::Sidewalk | LaneKind::Verge)
    }

    /// A cycle lane or track.
    pub fn is_cycleway(self) -> bool {
        matches!(self, LaneKind::CycleLane | LaneKind::CycleTrack)
    }

    /// Lanes vehicles (bicycles included) drive, which I_Lanes join through Intersections.
    pub fn is_vehicle_way(self) -> bool {
        self == LaneKind::Traffic || self.is_cycleway()
    }

    /// Raised above the carriageway by a kerb: sidewalks and cycle tracks.
    pub fn is_raised(self) -> bool {
        matches!(self, LaneKind::Sidewalk | LaneKind::CycleTrack)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Turn {
    Straight,
    Right,
    Left,
    /// Back the way it came (only where asked for).
    UTurn,
}

/// A lane through an Intersection (the paper's I_Lane): a cubic Bezier from the end of an incoming
/// L_Lane to the start of an outgoing one, tangent to both.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ILane {
    pub id: ILaneId,
    pub intersection: IntersectionId,
    pub from: LaneId,
    pub to: LaneId,
    pub turn: Turn,
    /// Who may make the movement: what both its lanes admit (never empty).
    pub allowed: crate::Modes,
    /// The Bezier control points.
    pub control: [Point2; 4],
    /// The curve sampled for drawing and measuring.
    pub centre: Vec<Point2>,
    pub length: f64,
}

/// Two Links that an I_Lane joins (topology only).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Connector {
    pub intersection: IntersectionId,
    pub from: LinkId,
    pub to: LinkId,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum ConflictKind {
    /// The two curves cross inside the Intersection.
    Crossing,
    /// They end on the same lane.
    Merging,
    /// They start from the same lane (no right of way needed, recorded for completeness).
    Diverging,
}

/// Right of way is decided only at Intersections with at most this many I_Lanes; a larger one is
/// left unregulated, without conflicts, as netconvert leaves it: SUMO's junction logic holds at
/// most 256 links (`sumo` refuses a larger one), and the pairs to check grow with the square of
/// the count (a 300-leg junction has 90,000 I_Lanes).
pub const MAX_REGULATED_ILANES: usize = 256;

/// A pair of I_Lanes of one Intersection that meet, and which of them gives way.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Conflict {
    pub a: ILaneId,
    pub b: ILaneId,
    pub kind: ConflictKind,
    /// The I_Lane that yields; `None` for diverging pairs.
    pub yields: Option<ILaneId>,
}
