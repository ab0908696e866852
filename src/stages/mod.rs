//! The generation, as a sequence of stages ([`PassId`], in order). The pipeline
//! ([`crate::pipeline`]) runs them and checks the invariants ([`crate::check::invariants`]) after
//! every one, so a bug is caught at the stage that made it, not in a writer.
//!
//! Each stage is a function of what exists when it runs, and hands on what it makes as a typed
//! value: `topology` makes the [`RoadGraph`]; `roads` makes the [`Network`] and each segment's
//! smoothed axis ([`Axes`]), together a [`Built`]; merging short roads hands the final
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
mod pass;
pub mod roads;
mod state;
pub mod surfaces;
pub mod topology;
pub mod widths;

pub use pass::PassId;
pub use state::{Axes, Built, Context, Stats};
