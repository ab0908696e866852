//! Read, run the passes with their checks, summarise.

use crate::passes::{Build, PASSES, Stats};
use crate::summary::Summary;
use crate::{BuildError, BuildOptions, registry, validate};
use roadgen_ir::{Network, RoadGraph};
use std::path::Path;

/// Told when each step starts and ends, so a front end can show progress. The library prints nothing.
pub trait Progress {
    fn start(&self, _step: &str) {}
    fn finish(&self, _step: &str) {}
}

/// No progress reporting.
pub struct Silent;
impl Progress for Silent {}

/// What a build produces: the graph and the semantic network, checked after every pass, and their
/// summary. Only [`build`] makes one, so a writer that takes an `Outcome` only ever sees a
/// validated network.
pub struct Outcome {
    graph: RoadGraph,
    network: Network,
    summary: Summary,
}

impl Outcome {
    pub fn graph(&self) -> &RoadGraph {
        &self.graph
    }

    pub fn network(&self) -> &Network {
        &self.network
    }

    pub fn summary(&self) -> &Summary {
        &self.summary
    }
}

/// Reads `input` (format by content, then extension) and runs every pass.
pub fn build(
    input: &Path,
    options: &BuildOptions,
    progress: &dyn Progress,
) -> Result<Outcome, BuildError> {
    let (mut b, source_summary) = read(input, options, progress)?;
    run_passes(&mut b, PASSES.len(), progress)?;
    let mut graph = b.graph.take().expect("built");
    let network = b.network.take().expect("built");
    progress.start("measuring");
    let quality = validate::measure(&network, &graph);
    progress.finish("measuring");
    let mut diagnostics = b.source.diagnostics;
    diagnostics.merge(std::mem::take(&mut graph.diagnostics));
    graph.diagnostics = diagnostics;
    let summary = Summary::new(source_summary, &graph, &network, &b.stats, quality);
    Ok(Outcome {
        graph,
        network,
        summary,
    })
}

/// Reads `input` and runs only the road-graph passes (topology, junctions), for callers that need
/// no more; the reading benchmark measures this.
pub fn build_graph(
    input: &Path,
    options: &BuildOptions,
    progress: &dyn Progress,
) -> Result<RoadGraph, BuildError> {
    let (mut b, _) = read(input, options, progress)?;
    let graph_passes = PASSES
        .iter()
        .position(|p| p.name == "roads")
        .unwrap_or(PASSES.len());
    run_passes(&mut b, graph_passes, progress)?;
    Ok(b.graph.take().expect("built"))
}

fn read<'a>(
    input: &'a Path,
    options: &'a BuildOptions,
    progress: &dyn Progress,
) -> Result<(Build<'a>, crate::summary::SourceSummary), BuildError> {
    let format = registry::detect_input(input)?;
    let step = format!("reading {} ({})", input.display(), format.name);
    progress.start(&step);
    let source = (format.read)(input, options)?;
    progress.finish(&step);
    let source_summary = crate::summary::SourceSummary::of(input, format.name, &source);
    let b = Build {
        input,
        options,
        source,
        graph: None,
        network: None,
        axes: Vec::new(),
        ground: None,
        stats: Stats::default(),
    };
    Ok((b, source_summary))
}

/// Runs the first `count` passes, checking the invariants after each.
fn run_passes(b: &mut Build, count: usize, progress: &dyn Progress) -> Result<(), BuildError> {
    for (index, pass) in PASSES.iter().enumerate().take(count) {
        progress.start(pass.name);
        (pass.run)(b)?;
        let graph = b.graph.as_ref().expect("topology builds the graph");
        let mut v = validate::check_graph(graph);
        if let Some(net) = &b.network {
            v.merge(validate::check_network(net, graph, index));
        }
        if v.count > 0 {
            return Err(BuildError::Invariant {
                pass: pass.name,
                count: v.count,
                listed: v.listed,
            });
        }
        progress.finish(pass.name);
    }
    Ok(())
}
