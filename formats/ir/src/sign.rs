//! Signs that decide right of way where no traffic light does: stop and give way, as OSM maps
//! them (`highway=stop` / `highway=give_way` nodes, `stop=all` for an all-way stop). The
//! `topology` stage finds them on the ways ([`SegmentSign`]) and on junction nodes
//! ([`crate::Node::sign`]), the `roads` stage gives each Road the sign its traffic meets at
//! either end ([`crate::Road::sign_at_end`]), and the `conflicts` stage decides right of way by
//! them: traffic past a sign gives way to traffic that passes none. Pedestrian crossings mapped on
//! nodes ([`CrossingKind`], [`SegmentCrossing`], [`crate::Node::crossing`]) are found the same
//! way, and decide who waits at the `walking` stage's crossings.

use serde::Serialize;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PrioritySign {
    Stop,
    GiveWay,
}

/// A sign as it governs traffic arriving somewhere.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct ApproachSign {
    pub kind: PrioritySign,
    /// The input's node the sign is mapped on (OSM node id).
    pub node: i64,
    /// `stop=all`: every approach of the junction stops (an all-way stop).
    pub all_way: bool,
}

/// A sign on a segment, between its ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct SegmentSign {
    /// Index into the segment's points.
    pub index: u32,
    /// For traffic towards the segment's end (`Some(true)`), towards its start (`Some(false)`),
    /// or, untagged, for traffic towards the junction nearer to it (`None`).
    pub towards_end: Option<bool>,
    pub sign: ApproachSign,
}

/// How pedestrians cross a road, and so who has right of way: from the crossing's tags
/// (`highway=crossing` with `crossing=*`) where mapped, else from the junction it is at.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CrossingKind {
    /// A marked crossing where vehicles give way to pedestrians (`crossing=zebra`, `marked`).
    Zebra,
    /// Pedestrians have their own signal phase (at a signalised Intersection).
    Signals,
    /// No marking or signal: pedestrians wait for a gap, but vehicles turning into the road they
    /// cross give way to them (the common rule of the road, e.g. the UK's Highway Code rule 170
    /// and Germany's StVO §9(3)).
    Unmarked,
}

/// A mapped pedestrian crossing on a segment, between its ends (near one of them: crossings
/// farther from both split the segment, so they lie on a graph node).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct SegmentCrossing {
    /// Index into the segment's points.
    pub index: u32,
    pub kind: CrossingKind,
}
