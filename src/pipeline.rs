//! The way through: read the input ([`crate::read`]), run the stages ([`crate::stages`]) in
//! order with the invariants ([`crate::check`]) checked after each, measure the result
//! ([`crate::measure`]) and summarise it ([`crate::summary`]). Only this module makes an
//! [`Outcome`], so a writer that takes one only ever sees a checked network.

use crate::check::Checked;
use crate::geometry::overlay::OVERLAP_TOLERANCE;
use crate::stages::ground_mesh::alone;
use crate::stages::intersections::cuts::{self, Cuts};
use crate::stages::{
    Built, Context, PassId, Stats, aside, clearance, conflicts, elevation, ground_mesh, grouping,
    ilanes, intersections, junctions, kerbs, lanes, links, merge, outlines, roads, stops, surfaces,
    topology, walking, widths,
};
use crate::summary::{SourceSummary, Summary};
use crate::{BuildError, BuildOptions};
use roadgen_ir::{Diagnostics, Network, RoadGraph, SegmentId, Side, SourceData};
use std::collections::BTreeSet;
use std::path::Path;

/// Told when each step starts and ends, so a front end can show progress. The library prints nothing.
pub trait Progress {
    fn start(&self, _step: &str) {}
    fn finish(&self, _step: &str) {}
}

/// No progress reporting.
pub struct Silent;
impl Progress for Silent {}

/// What a build produces: the graph and the semantic network, checked after every stage, the
/// build's warnings, and their summary.
pub struct Outcome {
    graph: RoadGraph,
    network: Network,
    diagnostics: Diagnostics,
    summary: Summary,
}

impl Outcome {
    pub fn graph(&self) -> &RoadGraph {
        &self.graph
    }

    pub fn network(&self) -> &Network {
        &self.network
    }

    /// Every warning of the build: the reader's, then each stage's.
    pub fn diagnostics(&self) -> &Diagnostics {
        &self.diagnostics
    }

    pub fn summary(&self) -> &Summary {
        &self.summary
    }
}

/// Reads `input` (format by content, then extension) and runs every stage: the road network,
/// with its heights and meshes when the options ask for them.
pub fn build(
    input: &Path,
    options: &BuildOptions,
    progress: &dyn Progress,
) -> Result<Outcome, BuildError> {
    let (mut source, source_summary) = read(input, options, progress)?;
    let mut run = Run::new(input, options, progress, &mut source);
    let graph = run.graph_stages(&source)?;
    drop(source);
    let mut b = run.make(PassId::Roads, |cx| roads::run(cx, graph))?;
    run.apply(PassId::Aside, &mut b, aside::run)?;
    run.apply(PassId::Widths, &mut b, widths::run)?;
    let cuts = run.merge_short_roads(&mut b)?;
    let mut b = run.make_room(b, cuts)?;
    run.apply(PassId::Outlines, &mut b, outlines::run)?;
    run.apply(PassId::Lanes, &mut b, lanes::run)?;
    run.apply(PassId::ILanes, &mut b, ilanes::run)?;
    run.apply(PassId::Conflicts, &mut b, conflicts::run)?;
    run.apply(PassId::Walking, &mut b, walking::run)?;
    run.apply(PassId::Stops, &mut b, stops::run)?;
    let dems = run.apply(PassId::Elevation, &mut b, elevation::run)?;
    if options.terrain_mesh {
        run.apply(PassId::Kerbs, &mut b, kerbs::run)?;
        if let Some(dems) = &dems {
            run.apply(PassId::GroundMesh, &mut b, |cx, b| {
                ground_mesh::run(cx, b, dems)
            })?;
        }
        run.apply(PassId::Surfaces, &mut b, surfaces::run)?;
    }
    drop(dems);
    Ok(run.finish(b.graph, b.network, source_summary))
}

/// Reads `input` and runs only the road-graph stages (topology, junctions), for callers that
/// need no more; the reading benchmark measures this.
pub fn build_graph(
    input: &Path,
    options: &BuildOptions,
    progress: &dyn Progress,
) -> Result<RoadGraph, BuildError> {
    let (mut source, _) = read(input, options, progress)?;
    Run::new(input, options, progress, &mut source).graph_stages(&source)
}

/// The terrain alone, from the options' DEMs and imagery (no roads): for `roadgen terrain`. The
/// network has no roads and the graph no nodes; the ground mesh covers the imagery's extent
/// where it overlaps the DEMs, else theirs.
pub fn build_terrain(
    options: &BuildOptions,
    progress: &dyn Progress,
) -> Result<Outcome, BuildError> {
    let Some(first) = options.dems.first() else {
        return Err(BuildError::Elevation(
            "the terrain needs at least one DEM".into(),
        ));
    };
    let mut run = Run {
        cx: Context {
            input: first,
            options,
            diagnostics: Diagnostics::default(),
            stats: Default::default(),
        },
        progress,
    };
    let mut ground = run.make(PassId::TerrainExtent, alone::extent)?;
    run.apply(PassId::GroundMesh, &mut ground, alone::run)?;
    let graph = RoadGraph {
        georef: ground.network.georef.clone(),
        nodes: Vec::new(),
        segments: Vec::new(),
        junctions: Vec::new(),
        restrictions: Vec::new(),
        stops: Vec::new(),
    };
    let source = SourceSummary::of(first, "dem", &SourceData::default());
    Ok(run.finish(graph, ground.network, source))
}

fn read(
    input: &Path,
    options: &BuildOptions,
    progress: &dyn Progress,
) -> Result<(SourceData, SourceSummary), BuildError> {
    let format = crate::read::detect_input(input)?;
    let step = format!("reading {} ({})", input.display(), format.name);
    progress.start(&step);
    let source = (format.read)(input, options)?;
    progress.finish(&step);
    let summary = SourceSummary::of(input, format.name, &source);
    Ok((source, summary))
}

/// One build under way: the context every stage shares, and where progress goes.
struct Run<'a> {
    cx: Context<'a>,
    progress: &'a dyn Progress,
}

impl<'a> Run<'a> {
    /// The run of `source`: its reader's warnings are the first of the build's.
    fn new(
        input: &'a Path,
        options: &'a BuildOptions,
        progress: &'a dyn Progress,
        source: &mut SourceData,
    ) -> Self {
        Self {
            cx: Context {
                input,
                options,
                diagnostics: std::mem::take(&mut source.diagnostics),
                stats: Default::default(),
            },
            progress,
        }
    }

    /// A stage that makes the state the next ones work on, checked.
    fn make<S: Checked>(
        &mut self,
        id: PassId,
        stage: impl FnOnce(&mut Context<'a>) -> Result<S, BuildError>,
    ) -> Result<S, BuildError> {
        self.progress.start(id.name());
        let state = stage(&mut self.cx)?;
        check(id, &state)?;
        self.progress.finish(id.name());
        Ok(state)
    }

    /// A stage that changes the state in place (and may hand on a value of its own), checked.
    fn apply<S: Checked, T>(
        &mut self,
        id: PassId,
        state: &mut S,
        stage: impl FnOnce(&mut Context<'a>, &mut S) -> Result<T, BuildError>,
    ) -> Result<T, BuildError> {
        self.progress.start(id.name());
        let out = stage(&mut self.cx, state)?;
        check(id, state)?;
        self.progress.finish(id.name());
        Ok(out)
    }

    /// `topology` and `junctions`: the road graph.
    fn graph_stages(&mut self, source: &SourceData) -> Result<RoadGraph, BuildError> {
        let mut graph = self.make(PassId::Topology, |cx| topology::run(cx, source))?;
        self.apply(PassId::Junctions, &mut graph, junctions::run)?;
        Ok(graph)
    }

    /// Stage `MergeShortRoads`, a fixed point the pipeline drives: plan the cuts; where a road is
    /// too short for the cuts of both its ends, merge its two junctions (grouping step) and make
    /// the roads again (roads step); again until no merge is left, at most
    /// [`merge::MERGE_ROUNDS`] times. Hands the last cuts, planned on the final roads, to the
    /// intersections stage.
    fn merge_short_roads(&mut self, b: &mut Built) -> Result<Cuts, BuildError> {
        let id = PassId::MergeShortRoads;
        self.progress.start(id.name());
        let mut round = 0;
        let cuts = loop {
            let cuts = cuts::plan(&b.graph, &b.network.roads);
            let merge = if round < merge::MERGE_ROUNDS {
                merge::short_roads(&b.graph, &b.network.roads, &cuts)
            } else {
                None
            };
            let Some(merge) = merge else {
                break cuts;
            };
            self.cx.stats.merged_for_short_roads += merge.merged;
            grouping::regroup(&mut b.graph, Some(merge.group));
            b.network.roads = roads::roads_of(&b.graph, &b.axes);
            check(id, b)?;
            round += 1;
        };
        // Junctions merged for short roads between them have the legs of all.
        grouping::check_legs(&b.graph, self.cx.input)?;
        check(id, b)?;
        self.progress.finish(id.name());
        Ok(cuts)
    }

    /// Stages `intersections`, `links` and `clearance`, and a fixed point the pipeline drives
    /// around them: where surfaces still overlap after the cuts (a slip road mapped past a
    /// junction's corner, a service road beside a mid-block crossing), the walkways and cycle
    /// lanes on the crowded sides are given up and the three stages run again from the roads as
    /// they were, with cuts planned anew; at most [`MAKE_ROOM_ROUNDS`] times. Narrower roads need
    /// shorter cuts, so the junctions merged for short roads stay as they are.
    fn make_room(&mut self, b: Built, cuts: Cuts) -> Result<Built, BuildError> {
        let saved = (
            b.clone(),
            self.cx.diagnostics.clone(),
            self.cx.stats.clone(),
        );
        let mut given_up = BTreeSet::new();
        // The last round's result and its overlap left: a round that leaves no less is undone
        // (walkways given up for nothing).
        let mut last: Option<(f64, (Built, Diagnostics, Stats))> = None;
        let (mut b, mut cuts) = (b, cuts);
        for round in 0.. {
            self.apply(PassId::Intersections, &mut b, |cx, b| {
                intersections::run(cx, b, cuts)
            })?;
            self.apply(PassId::Links, &mut b, links::run)?;
            let overlaps = self.apply(PassId::Clearance, &mut b, clearance::run)?;
            let (left, crowded) = overlaps.crowding(&b.network);
            if let Some((before, state)) = last.take()
                && left >= before - OVERLAP_TOLERANCE
            {
                (b, self.cx.diagnostics, self.cx.stats) = state;
                break;
            }
            let crowded: Vec<_> = crowded
                .into_iter()
                .filter(|&(s, side)| has_side_ways(&b.graph.segment(s).attrs, side))
                .filter(|k| !given_up.contains(k))
                .collect();
            if round == MAKE_ROOM_ROUNDS || crowded.is_empty() {
                break;
            }
            let state = (b, self.cx.diagnostics.clone(), self.cx.stats.clone());
            last = Some((left, state));
            given_up.extend(crowded);
            (b, self.cx.diagnostics, self.cx.stats) = saved.clone();
            give_up(&mut b, &given_up, &mut self.cx.diagnostics);
            cuts = cuts::plan(&b.graph, &b.network.roads);
        }
        Ok(b)
    }

    /// Measures the checked network and summarises the build.
    fn finish(self, graph: RoadGraph, network: Network, source: SourceSummary) -> Outcome {
        self.progress.start("measuring");
        let quality = crate::measure::measure(&network, &graph);
        self.progress.finish("measuring");
        let Context {
            diagnostics, stats, ..
        } = self.cx;
        let summary = Summary::new(source, &graph, &network, &stats, quality, &diagnostics);
        Outcome {
            graph,
            network,
            diagnostics,
            summary,
        }
    }
}

/// Rounds of giving up walkways where surfaces overlap (each round is the Intersections, Links
/// and cuts again); two take what Andorra and Porto need.
const MAKE_ROOM_ROUNDS: usize = 2;

/// The warning for a walkway or cycle lane given up to make room.
pub const MADE_ROOM: &str =
    "walkway or cycle lane given up where the road surfaces still overlapped (mapped too close)";

/// Whether `attrs` has a walkway or a cycle lane on `side`.
fn has_side_ways(attrs: &roadgen_ir::RoadAttrs, side: Side) -> bool {
    match side {
        Side::Left => attrs.sidewalk_left > 0.0 || attrs.cycle_left.is_some(),
        Side::Right => attrs.sidewalk_right > 0.0 || attrs.cycle_right.is_some(),
    }
}

/// Takes the walkways and cycle lanes off the `sides` of their segments (each has some), in the
/// graph and in the roads made of them, each a warning.
fn give_up(b: &mut Built, sides: &BTreeSet<(SegmentId, Side)>, diagnostics: &mut Diagnostics) {
    for &(s, side) in sides {
        let attrs = &mut b.graph.segments[s.index()].attrs;
        widths::give_up_side(attrs, side == Side::Left, f64::INFINITY);
        let attrs = attrs.clone();
        let way = b.graph.segments[s.index()].way_id;
        for r in b.network.roads.iter_mut().filter(|r| r.segment == s) {
            r.attrs = attrs.clone();
        }
        diagnostics.warn(MADE_ROOM, || {
            format!(
                "way {way}, {} side",
                if side == Side::Left { "left" } else { "right" }
            )
        });
    }
}

/// The invariants after stage `id`, as an error naming the stage when one is broken.
fn check<S: Checked>(id: PassId, state: &S) -> Result<(), BuildError> {
    let v = state.violations(id);
    if v.count == 0 {
        return Ok(());
    }
    Err(BuildError::Invariant {
        pass: id,
        count: v.count,
        listed: v.listed,
    })
}
