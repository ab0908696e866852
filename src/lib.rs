//! roadgen: 3D road networks from open GIS data.
//!
//! The data's way through the crate, in order ([`pipeline`] drives it):
//! 1. [`read`]: the input formats (readers in `formats/`, recognised by content) give the
//!    format-neutral [`roadgen_ir::SourceData`];
//! 2. [`stages`]: the generation, stage after stage ([`stages::PassId`]): the road graph, the
//!    paper's semantic network (Links, Intersections, lanes), heights, meshes;
//! 3. [`check`]: the invariants after every stage (a violation is a bug, and stops the build);
//!    [`measure`]: the report's quality measures of the result;
//! 4. [`write`]: the output formats (writers in `formats/`), all or nothing;
//! 5. the command line (`src/main.rs`, feature `cli`).
//!
//! Besides: the [`options`] and the [`typemap`] (road classes) with the [`tags`] that refine
//! them, the local metric CRS ([`projection`]), the DEMs as one height field ([`dems`]), the
//! geometry the stages share ([`geometry`]), the [`summary`] (the report) and the [`demo`].

pub mod check;
pub mod demo;
pub mod dems;
pub mod geometry;
pub mod measure;
pub mod options;
pub mod pipeline;
pub mod projection;
pub mod read;
pub mod stages;
pub mod summary;
pub mod tags;
pub mod typemap;
pub mod write;

pub use options::BuildOptions;
pub use pipeline::{Outcome, Progress, build};

use std::path::PathBuf;

/// Why a build failed. Input problems name the file and the element; invariant failures name the
/// stage that broke them (a bug in roadgen).
#[derive(Debug, thiserror::Error)]
pub enum BuildError {
    #[error(transparent)]
    Input(#[from] roadgen_ir::ReadError),
    #[error("{}: no roads found: {detail}", file.display())]
    NoRoads { file: PathBuf, detail: String },
    #[error("{}: {source}", file.display())]
    Projection {
        file: PathBuf,
        source: projection::ProjectionError,
    },
    #[error("internal error: stage '{pass}' broke {count} invariant(s): {}", listed.join("; "))]
    Invariant {
        pass: stages::PassId,
        count: usize,
        listed: Vec<String>,
    },
    /// A node joining more roads than any real junction (a mapping error): its lanes through it
    /// would grow with the square of its legs.
    #[error(
        "{}: the junction at node {node} has {legs} legs, more than {max}: too many to build lanes through (a mapping error? split the node)",
        file.display()
    )]
    JunctionTooLarge {
        file: PathBuf,
        node: i64,
        legs: usize,
        max: usize,
    },
    /// The elevation inputs do not fit the roads (a DEM that does not cover them).
    #[error("{0}")]
    Elevation(String),
}
