//! Public transport stops: where OSM maps one (`highway=bus_stop`, `public_transport=platform` or
//! `stop_position`, `railway=tram_stop`), the `topology` stage keeps it as a [`StopPoint`] of the
//! road graph ([`crate::graph`]), and the `stops` stage puts it on the lane its vehicles stop in: a [`Stop`], a
//! stretch of that lane (SUMO's `busStop`, OpenDRIVE's `station`).

use crate::{Id, LaneId, Point2, StopKind};
use serde::Serialize;

pub type StopId = Id<Stop>;

/// A stop on a lane: where the vehicles stand while their passengers board.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Stop {
    pub id: StopId,
    /// The input's node id it was mapped on (OSM).
    pub node: i64,
    pub name: Option<String>,
    pub kind: StopKind,
    /// The lane the vehicles stop in: the one nearest the kerb that admits them, on the side
    /// of the road the stop is on.
    pub lane: LaneId,
    /// Where along the lane's centre line (metres from its start), `start < end`.
    pub start: f64,
    pub end: f64,
    /// That stretch of the lane's centre line.
    pub line: Vec<Point2>,
}
