//! The generation, as a list of named passes. Each pass takes the state the previous ones left and
//! the pipeline checks the invariants ([`crate::validate`]) after every one of them, so a bug is
//! caught at the pass that made it, not in a writer.

pub mod clearance;
pub mod conflicts;
pub mod elevation;
pub mod ilanes;
pub mod intersections;
pub mod junctions;
pub mod lanes;
pub mod links;
pub mod roads;
pub mod surfaces;
pub mod terrain;
pub mod topology;
pub mod widths;

use crate::BuildError;
use crate::options::BuildOptions;
use roadgen_ir::{Network, RoadGraph, SourceData};
use serde::Serialize;
use std::path::Path;

/// Figures the passes measure on the way, for the report.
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
    pub terrain: Option<terrain::TerrainStats>,
}

/// What the passes work on.
pub struct Build<'a> {
    pub input: &'a Path,
    pub options: &'a BuildOptions,
    pub source: SourceData,
    /// Set by the topology pass.
    pub graph: Option<RoadGraph>,
    /// Set by the roads pass: the smoothed axis of every segment, and the network.
    pub axes: Vec<Vec<roadgen_ir::Point2>>,
    pub network: Option<Network>,
    /// Set by the elevation pass: the DEMs, for the terrain pass.
    pub ground: Option<crate::terrain::Terrain>,
    pub stats: Stats,
}

impl Build<'_> {
    pub fn graph_mut(&mut self) -> &mut RoadGraph {
        self.graph.as_mut().expect("the topology pass runs first")
    }
}

pub struct Pass {
    pub name: &'static str,
    pub run: fn(&mut Build) -> Result<(), BuildError>,
}

/// In order.
pub const PASSES: &[Pass] = &[
    Pass {
        name: "topology",
        run: topology::run,
    },
    Pass {
        name: "junctions",
        run: junctions::run,
    },
    Pass {
        name: "roads",
        run: roads::run,
    },
    Pass {
        name: "widths",
        run: widths::run,
    },
    Pass {
        name: "intersections",
        run: intersections::run,
    },
    Pass {
        name: "links",
        run: links::run,
    },
    Pass {
        name: "clearance",
        run: clearance::run,
    },
    Pass {
        name: "lanes",
        run: lanes::run,
    },
    Pass {
        name: "ilanes",
        run: ilanes::run,
    },
    Pass {
        name: "conflicts",
        run: conflicts::run,
    },
    Pass {
        name: "elevation",
        run: elevation::run,
    },
    Pass {
        name: "terrain",
        run: terrain::run,
    },
    Pass {
        name: "surfaces",
        run: surfaces::run,
    },
];
