//! The generation, as a sequence of stages: [`PassId`] lists them in the order the pipeline
//! ([`crate::pipeline`]) runs them, and the invariants ([`crate::check`]) are checked after every
//! one, so a bug is caught at the stage that made it, not in a writer.
//!
//! | stage | takes | makes |
//! | --- | --- | --- |
//! | [`topology`] | the source ways and nodes | the [`roadgen_ir::RoadGraph`] |
//! | [`junctions`] | the graph | junction nodes joined into junctions |
//! | [`roads`] | the graph | a [`Built`]: the graph, each segment's smoothed [`Axes`], the [`roadgen_ir::Network`]'s Roads |
//! | [`aside`] | the roads | paths mapped on a road's surface moved out beside it |
//! | [`widths`] | the roads | roads mapped too close narrowed |
//! | [`merge`] (driven by the pipeline) | the roads and their planned cuts | junctions at too short roads merged; the final [`intersections::cuts::Cuts`] |
//! | [`intersections`] | the cuts | Seg_Axes and Intersection polygons |
//! | [`links`], [`clearance`] | Seg_Axes, polygons | the Links; overlaps cut back |
//! | [`outlines`] | Link and Intersection polygons | the same, cleaned of centimetre zigzags and spikes |
//! | [`lanes`], [`ilanes`], [`conflicts`] | Links | L_Lanes; I_Lanes and Connectors; right of way |
//! | [`walking`] | sidewalks, I_Lanes | walking areas and crossings, who gives way at them |
//! | [`stops`] | the graph's stop points, the lanes | public transport stops on their lanes |
//! | [`elevation`] | the network, the DEMs | profiles and heights; the [`crate::dems::Dems`] it read |
//! | [`kerbs`] | sidewalks, walking areas | the raised parts of Links and Intersections |
//! | [`ground_mesh`] | the network, the DEMs | the terrain with the roads cut in |
//! | [`surfaces`] | the network and its ground | decks, portals, markings |
//!
//! Each stage is a function of what exists when it runs, and hands on what it makes as a typed
//! value. Every stage reads the options and writes its warnings and figures into the build's one
//! [`Context`]. No stage calls another: the steps several share ([`grouping`], [`ends`],
//! [`roads::roads_of`], [`intersections::cuts::plan`]) are plain functions, and the pipeline
//! drives the one fixed point (merging short roads).

pub mod aside;
pub mod at_grade;
pub mod clearance;
pub mod conflicts;
pub mod elevation;
pub mod ends;
pub mod ground_mesh;
pub mod grouping;
pub mod ilanes;
pub mod intersections;
pub mod junctions;
pub mod kerbs;
pub mod lanes;
pub mod links;
pub mod merge;
pub mod outlines;
mod pass;
pub mod restrictions;
pub mod roads;
mod state;
pub mod stops;
pub mod surfaces;
pub mod topology;
pub mod walking;
pub mod widths;

pub use pass::PassId;
pub use state::{Axes, Built, Context, Stats};
