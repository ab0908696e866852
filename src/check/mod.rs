//! Invariants, checked by the pipeline after every stage. A violation is a bug in roadgen, not in
//! the input: inputs are repaired (and counted) before they reach the graph. What is checked
//! depends on the state a stage hands on ([`Checked`]) and on the stage ([`PassId`]): each part
//! of the network is checked from the stage that makes it on.
//!
//! The report's quality measures (how good the geometry is, never fatal) are
//! [`crate::measure`].

mod graph;
mod meshes;
mod network;
mod violations;
mod walking;

use crate::stages::ground_mesh::alone::Alone;
use crate::stages::{Built, PassId};
use roadgen_ir::RoadGraph;
pub use violations::Violations;

/// A state a stage hands on, with its invariants.
pub trait Checked {
    /// The invariants that hold once the stage `after` has run.
    fn violations(&self, after: PassId) -> Violations;
}

/// The graph stages' state.
impl Checked for RoadGraph {
    fn violations(&self, _: PassId) -> Violations {
        graph::check(self)
    }
}

/// From `roads` on: the graph and the network.
impl Checked for Built {
    fn violations(&self, after: PassId) -> Violations {
        let mut v = graph::check(&self.graph);
        v.merge(network::check(&self.network, &self.graph, after));
        v
    }
}

/// The terrain alone: its meshes.
impl Checked for Alone {
    fn violations(&self, _: PassId) -> Violations {
        meshes::check(&self.network)
    }
}
