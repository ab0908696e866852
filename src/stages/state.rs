//! What the stages share and hand on: the [`Context`] every stage gets, the [`Built`] state from
//! `roads` on with each segment's smoothed [`Axes`], and the figures ([`Stats`]) for the report.

use crate::options::BuildOptions;
use roadgen_ir::{Diagnostics, Network, Point2, RoadGraph, SegmentId};
use serde::Serialize;
use std::path::Path;

/// What every stage may read (the input's name, the options) and write (warnings, figures for
/// the report) besides its own input and output: one per build.
pub struct Context<'a> {
    /// The input file, for errors that name it.
    pub input: &'a Path,
    pub options: &'a BuildOptions,
    /// The build's one list of warnings: the reader's first, then each stage's in order.
    pub diagnostics: Diagnostics,
    pub stats: Stats,
}

/// The state from the `roads` stage on: the graph, each segment's smoothed axis, the network.
#[derive(Clone)]
pub struct Built {
    pub graph: RoadGraph,
    pub axes: Axes,
    pub network: Network,
}

/// Figures the stages measure on the way, for the report.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Stats {
    /// Turn restrictions that forbid movements at an Intersection (`ilanes` stage); the others
    /// are in the warnings, by reason.
    pub turn_restrictions_applied: u64,
    /// The side of the road traffic keeps to, and why (`roads` stage).
    pub driving_side: Option<crate::driving_side::Decision>,
    /// Largest distance from a smoothed axis to its input polyline (metres).
    pub max_smoothing_deviation: f64,
    /// Roads whose tight bends were eased (turning tighter than half their width), and the
    /// farthest the easing moved an axis off its spline (metres).
    pub eased_roads: u64,
    pub max_bend_move: f64,
    /// Corner tangent distances shortened for very acute angles (or cuts shortened below them).
    pub clamped_corners: u64,
    /// Intersections drawn as the convex polygon of their cut points (rounded outline not simple).
    pub convex_fallbacks: u64,
    /// Roads too short for both of their cuts, whose cuts were shortened in proportion.
    pub short_roads: u64,
    /// Junctions merged because the road between them was too short for both Intersections.
    pub merged_for_short_roads: u64,
    /// Crossings of a path and another way on one level, mapped without a shared node, joined
    /// (`topology` stage, [`super::at_grade`]).
    pub joined_at_grade: u64,
    /// Paths moved out beside the road they were mapped on, and the largest move (metres)
    /// (`aside` stage).
    pub paths_moved_aside: u64,
    pub max_path_move: f64,
    /// Intersections cut back where they reached over a road passing by that they do not join.
    pub clipped_intersections: u64,
    /// Outline points the `outlines` stage dropped (merged, spikes, back and forth).
    pub outline_points_dropped: u64,
    /// Links with a sidewalk or cycle track behind a kerb, and the walking areas raised to
    /// join them (`kerbs` stage, when meshes are wanted).
    pub kerbed_links: u64,
    pub raised_walking_areas: u64,
    /// The profiles' quality against the draped DEM (only with a DEM).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub elevation: Option<super::elevation::quality::ElevationStats>,
    /// The terrain mesh (only with a DEM).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub terrain: Option<super::ground_mesh::TerrainStats>,
}

/// Every segment's smoothed axis, by segment (those inside a joined junction too: its
/// Intersection's outline covers them): the `roads` stage's, for the Intersections.
#[derive(Clone)]
pub struct Axes(Vec<Vec<Point2>>);

impl Axes {
    /// One axis per segment, in segment order.
    pub fn new(axes: Vec<Vec<Point2>>) -> Self {
        Self(axes)
    }

    /// A segment's axis moved (the `aside` stage).
    pub fn set(&mut self, id: SegmentId, axis: Vec<Point2>) {
        self.0[id.index()] = axis;
    }
}

impl std::ops::Index<SegmentId> for Axes {
    type Output = Vec<Point2>;
    fn index(&self, id: SegmentId) -> &Vec<Point2> {
        &self.0[id.index()]
    }
}
