//! roadgen: 3D road networks from open GIS data.
//!
//! The data's way through the crate, in order ([`pipeline`] drives it):
//! 1. [`read`]: the input formats (readers in `formats/`, recognised by content) give the
//!    format-neutral [`roadgen_ir::SourceData`];
//! 2. [`stages`]: the generation, stage after stage ([`stages::PassId`]): the road graph, the
//!    paper's semantic network (Links, Intersections, lanes), heights, meshes;
//! 3. [`check`]: the invariants after every stage (a violation is a bug, and stops the build);
//!    [`measure`]: the report's quality measures of the result;
//! 4. [`write`](mod@write): the output formats (writers in `formats/`), all or nothing;
//! 5. the command line (`src/main.rs`, feature `cli`).
//!
//! Besides: the [`options`] and the [`typemap`] (road classes) with the [`tags`] that refine
//! them (and [`access`]: who may use each lane; [`sidewalks`]: the sidewalks beside it), the local metric CRS ([`projection`]), the DEMs as one height field ([`dems`]), the
//! geometry the stages share ([`geometry`]), the [`summary`] (the report) and the [`demo`].

pub mod access;
pub mod check;
pub mod cycleways;
pub mod demo;
pub mod dems;
pub mod driving_side;
mod error;
pub mod geometry;
pub mod measure;
pub mod options;
pub mod pipeline;
pub mod projection;
pub mod read;
pub mod sidewalks;
pub mod stages;
pub mod summary;
pub mod tag_values;
pub mod tags;
pub mod trams;
pub mod typemap;
pub mod write;

pub use error::BuildError;
pub use options::BuildOptions;
pub use pipeline::{Outcome, Progress, build};
