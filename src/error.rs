//! Why a build fails.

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
        source: crate::projection::ProjectionError,
    },
    #[error("internal error: stage '{pass}' broke {count} invariant(s): {}", listed.join("; "))]
    Invariant {
        pass: crate::stages::PassId,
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
