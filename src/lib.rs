//! roadgen: 3D road networks from open GIS data.
//!
//! The crate holds what sits between the readers and writers of `formats/`: the generation passes
//! ([`passes`]), their invariants ([`validate`]), the typemap, the projection to a local metric CRS,
//! the format registry, and the command line (feature `cli`).

pub mod demo;
pub mod geometry;
pub mod options;
pub mod output;
pub mod passes;
pub mod pipeline;
pub mod projection;
pub mod registry;
pub mod staging;
pub mod summary;
pub mod tags;
pub mod terrain;
pub mod typemap;
pub mod validate;

pub use options::BuildOptions;
pub use pipeline::{Outcome, Progress, build};

use std::path::PathBuf;

/// Why a build failed. Input problems name the file and the element; invariant failures name the
/// pass that broke them (a bug in roadgen).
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
    #[error("internal error: pass '{pass}' broke {count} invariant(s): {}", listed.join("; "))]
    Invariant {
        pass: &'static str,
        count: usize,
        listed: Vec<String>,
    },
    #[error(transparent)]
    Output(#[from] output::OutputError),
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
