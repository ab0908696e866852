//! OpenDRIVE's view of the network's parts, as the model builds them and the writer writes them:
//! roads, connecting roads and where they meet, junctions with their boundaries. Types only, so
//! the modules that build them (model, junction, signals) need not know each other.

use crate::plan::ReferenceLine;
use crate::profile::Poly3;
use roadgen_ir::{Intersection, Lane, Road};

pub struct OdrRoad<'a> {
    pub road: &'a Road,
    /// The rule of the road: which side's lanes travel along s.
    pub side: roadgen_ir::DrivingSide,
    pub line: ReferenceLine,
    /// t of the border between the right and the left lanes: the divider of
    /// a two-way road, the far edge of a one-way one.
    pub lane_offset: Vec<Poly3>,
    /// Right lanes from the centre out (ids −1, −2, ...), then left lanes from the centre out.
    pub right: Vec<&'a Lane>,
    pub left: Vec<&'a Lane>,
    /// The width of all right (left) lanes together, from the Link boundaries; each lane takes
    /// its share of it (`share`).
    pub right_width: Vec<Poly3>,
    pub left_width: Vec<Poly3>,
    pub elevation: Vec<Poly3>,
    /// The junctions (= Intersection ids) the road's start and end are linked to: none where it
    /// ends at an Intersection no connecting road leaves or enters.
    pub predecessor: Option<usize>,
    pub successor: Option<usize>,
}

/// Where a connecting road meets an ordinary road.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Contact {
    /// Index into the network's roads (`OdrNet::roads`, = the xodr road id).
    pub road: usize,
    pub at_end: bool,
    pub lane: i32,
}

pub struct Connecting {
    pub id: usize,
    pub side: roadgen_ir::DrivingSide,
    pub junction: usize,
    pub line: ReferenceLine,
    pub width: (f64, f64),
    pub height: f64,
    pub from: Contact,
    pub to: Contact,
    pub speed_kmh: f64,
    /// Who may use it: its I_Lane's road users.
    pub allowed: roadgen_ir::Modes,
}

/// A piece of a junction's 1.8 boundary, counter-clockwise.
#[derive(Clone, Debug, PartialEq)]
pub enum Segment {
    /// Across a road's end, from one outer lane to the other.
    Joint {
        road: usize,
        at_end: bool,
        from_lane: i32,
        to_lane: i32,
    },
    /// Along the outer edge of a connecting road's lane.
    Lane {
        road: usize,
        lane: i32,
        /// Walked from the road's end to its start.
        reversed: bool,
    },
}

pub struct OdrJunction<'a> {
    /// The junction id: its Intersection's.
    pub id: usize,
    pub intersection: &'a Intersection,
    /// Indices into the network's connecting roads (`OdrNet::connecting`).
    pub connecting: Vec<usize>,
    /// (high, low) connecting road ids: `low` gives way.
    pub priorities: Vec<(usize, usize)>,
    /// Empty when a road loops back to the same junction (its two ends cannot be told apart).
    pub boundary: Vec<Segment>,
}
