//! The generation, as a list of named passes. Each pass takes the state the previous ones left and
//! the pipeline checks the graph invariants ([`crate::validate`]) after every one of them, so a bug
//! is caught at the pass that made it, not in a writer.

pub mod junctions;
pub mod topology;

use crate::BuildError;
use crate::options::BuildOptions;
use roadgen_ir::{RoadGraph, SourceData};
use std::path::Path;

/// What the passes work on.
pub struct Build<'a> {
    pub input: &'a Path,
    pub options: &'a BuildOptions,
    pub source: SourceData,
    /// Set by the topology pass.
    pub graph: Option<RoadGraph>,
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
];
