//! The generation, as a sequence of stages ([`PassId`], in order). The pipeline
//! ([`crate::pipeline`]) runs them and checks the invariants ([`crate::check::invariants`]) after
//! every one, so a bug is caught at the stage that made it, not in a writer.
//!
//! Each stage is a function of what exists when it runs, and hands on what it makes as a typed
//! value: `topology` makes the [`RoadGraph`]; `roads` makes the [`Network`] and each segment's
//! smoothed axis ([`roads::Axes`]), together a [`Built`]; merging short roads hands the final
//! cuts ([`intersections::cuts::Cuts`]) to `intersections`; `elevation` hands the DEMs it read
//! ([`crate::dems::Dems`]) to `ground_mesh`. Every stage reads the options and writes its warnings
//! and figures into one [`Context`]. No stage calls another: the steps several of them share
//! ([`grouping`], [`roads::roads_of`], [`intersections::cuts::plan`]) are plain functions.

pub mod clearance;
pub mod conflicts;
pub mod elevation;
pub mod ground_mesh;
pub mod grouping;
pub mod ilanes;
pub mod intersections;
pub mod junctions;
pub mod lanes;
pub mod links;
pub mod merge;
pub mod roads;
pub mod surfaces;
pub mod topology;
pub mod widths;

use crate::options::BuildOptions;
use roadgen_ir::{Diagnostics, Network, RoadGraph};
use serde::Serialize;
use std::path::Path;

/// The stages, in the order the pipeline runs them. The invariants checked after a stage are
/// chosen by it ([`crate::check::invariants`]): what a stage makes is checked from then on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum PassId {
    /// Source ways to the road graph: classes chosen, projected, split at shared nodes.
    Topology,
    /// Junction nodes joined by short roads grouped into one junction.
    Junctions,
    /// A Road per segment, its axis smoothed: the network begins.
    Roads,
    /// Roads mapped closer than their widths narrowed.
    Widths,
    /// Junctions joined by a road too short for both Intersections merged (a fixed point).
    MergeShortRoads,
    /// Corners, cuts, Seg_Axes and Intersection polygons.
    Intersections,
    /// The two Links of every road.
    Links,
    /// Overlapping surfaces cut back.
    Clearance,
    /// L_Lanes.
    Lanes,
    /// Bezier I_Lanes and Connectors.
    ILanes,
    /// Conflicts between I_Lanes and right of way.
    Conflicts,
    /// Heights: flat Intersections, smooth grade-limited profiles (with a DEM).
    Elevation,
    /// The terrain over the extent of DEMs and imagery, for `roadgen terrain` (no roads).
    TerrainExtent,
    /// The terrain as one triangulation with the ground-level roads cut in (with a DEM).
    GroundMesh,
    /// Bridge decks, tunnel portals, markings.
    Surfaces,
}

impl PassId {
    /// What progress reports and invariant errors call the stage.
    pub fn name(self) -> &'static str {
        match self {
            PassId::Topology => "topology",
            PassId::Junctions => "junctions",
            PassId::Roads => "roads",
            PassId::Widths => "widths",
            PassId::MergeShortRoads => "merging junctions at short roads",
            PassId::Intersections => "intersections",
            PassId::Links => "links",
            PassId::Clearance => "clearance",
            PassId::Lanes => "lanes",
            PassId::ILanes => "ilanes",
            PassId::Conflicts => "conflicts",
            PassId::Elevation => "elevation",
            PassId::TerrainExtent => "terrain extent",
            PassId::GroundMesh => "terrain",
            PassId::Surfaces => "surfaces",
        }
    }
}

impl std::fmt::Display for PassId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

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
pub struct Built {
    pub graph: RoadGraph,
    pub axes: roads::Axes,
    pub network: Network,
}

/// Figures the stages measure on the way, for the report.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Stats {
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
    /// Intersections cut back where they reached over a road passing by that they do not join.
    pub clipped_intersections: u64,
    /// The profiles' quality against the draped DEM (only with a DEM).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub elevation: Option<elevation::quality::ElevationStats>,
    /// The terrain mesh (only with a DEM).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub terrain: Option<ground_mesh::TerrainStats>,
}
