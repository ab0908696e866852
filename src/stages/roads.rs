//! Stage `roads`: one Road per segment that leads between junctions (segments inside a joined
//! junction belong to its Intersection), with its axis smoothed (centripetal Catmull-Rom through
//! the OSM vertices), then its bends eased where they turn tighter than half the road's width plus
//! a kerb radius (a corner drawn with one vertex), and further where a hairpin would still fold
//! the road's lanes. Records the largest distance between a smoothed axis and its
//! input.

use super::{Axes, Built, Context};
use crate::BuildError;
use crate::geometry::{fillet, polyline, smooth};
use rayon::prelude::*;
use roadgen_ir::{LinkId, Network, Point2, Road, RoadGraph, RoadId};

/// The kerb on the inside of a bend keeps at least this radius (metres): the axis bends no
/// tighter than half the road's width plus this.
const MIN_INNER_RADIUS: f64 = 2.0;
/// How far (metres) easing a tight bend may move the axis off the spline through the input.
pub const MAX_BEND_MOVE: f64 = 3.0;
/// A bend still tighter than half the road's width plus this (metres) after easing within
/// `MAX_BEND_MOVE` is eased again up to `HAIRPIN_MOVE` further, then filleted
/// (`geometry::fillet`) up to `FILLET_MOVE` off that.
const FOLD_MARGIN: f64 = 0.25;
pub const HAIRPIN_MOVE: f64 = 5.0;
/// How far (metres) a hairpin's fillet may lie from the eased axis. OSM draws some switchbacks as
/// spikes whose legs run about one road width apart for ten metres or more; no curve the road can
/// take (its inner edge's radius at least zero) fits in them, so the fillet cuts the spike back to
/// where the legs are far enough apart, which can be several metres from its drawn tip.
pub const FILLET_MOVE: f64 = 12.0;
/// The warning for a bend that could not be eased enough.
pub const TIGHT_BEND: &str =
    "bend tighter than half the road's width even after easing (lane borders fold on its inside)";

/// One segment's smoothed axis, its spline's largest distance from the input, the way when a
/// bend stays tighter than half the road, and how far easing moved it (when it did).
struct Smoothed {
    axis: Vec<Point2>,
    deviation: f64,
    tight: Option<i64>,
    moved: Option<f64>,
}

pub fn run(cx: &mut Context, graph: RoadGraph) -> Result<Built, BuildError> {
    // Each segment's axis on its own (in parallel), with what it measured; gathered in segment
    // order, so the warnings and figures are those of one thread.
    let smoothed: Vec<Smoothed> = graph
        .segments
        .par_iter()
        .map(|s| {
            let spline = smooth::catmull_rom(&s.points);
            // Indexed: a way of thousands of nodes made this a scan of every piece per point.
            let source = crate::geometry::nearest::PolylineIndex::new(&s.points);
            let dev = spline
                .iter()
                .map(|p| source.project(*p).1)
                .fold(0.0, f64::max);
            let mut axis = spline.clone();
            let min_radius = s.attrs.width / 2.0 + MIN_INNER_RADIUS;
            let (mut tightest, mut moved) =
                smooth::widen_bends(&mut axis, min_radius, MAX_BEND_MOVE);
            let fold = s.attrs.width / 2.0 + FOLD_MARGIN;
            if tightest < fold {
                // A hairpin drawn tighter than the road: its lanes would fold whatever the kerb
                // radius; eased further, just to clear folding.
                let (t, m) = smooth::widen_bends(&mut axis, fold, HAIRPIN_MOVE);
                (tightest, moved) = (t, moved + m);
            }
            if tightest < fold {
                // Easing pulls a hairpin's apex together rather than round; a fillet as wide as
                // its legs allow.
                let before = axis.clone();
                if fillet::fillet_tight_bends(&mut axis, fold, FILLET_MOVE, smooth::bend_radius) > 0
                {
                    tightest = smooth::tightest_bend(&axis);
                    let before = crate::geometry::nearest::PolylineIndex::new(&before);
                    let m = axis
                        .iter()
                        .map(|p| before.project(*p).1)
                        .fold(0.0, f64::max);
                    moved += m;
                }
            }
            let tight = (tightest < s.attrs.width / 2.0).then_some(s.way_id);
            let eased = axis != spline;
            if eased {
                // The eased bend as a curve again, sampled as finely as the spline is.
                axis = smooth::catmull_rom(&axis);
            }
            Smoothed {
                axis,
                deviation: dev,
                tight,
                moved: eased.then_some(moved),
            }
        })
        .collect();
    let mut max_dev: f64 = 0.0;
    let mut tight = Vec::new();
    let (mut eased, mut max_move) = (0u64, 0.0f64);
    let mut axes: Vec<Vec<Point2>> = Vec::with_capacity(smoothed.len());
    for s in smoothed {
        max_dev = max_dev.max(s.deviation);
        tight.extend(s.tight);
        if let Some(m) = s.moved {
            eased += 1;
            max_move = max_move.max(m);
        }
        axes.push(s.axis);
    }
    cx.stats.max_smoothing_deviation = max_dev;
    cx.stats.eased_roads = eased;
    cx.stats.max_bend_move = max_move;
    for way in tight {
        cx.diagnostics.warn(TIGHT_BEND, || format!("way {way}"));
    }
    let axes = Axes::new(axes);
    // Decided by the topology stage; a graph made otherwise (tests) is decided here.
    let side = match &cx.stats.driving_side {
        Some(d) => d.side,
        None => {
            let d = crate::driving_side::decide(cx.options.driving_side, &graph.georef.lonlat_bbox);
            let side = d.side;
            cx.stats.driving_side = Some(d);
            side
        }
    };
    let network = Network {
        roads: roads_of(&graph, &axes),
        driving_side: side,
        ..Network::empty(graph.georef.clone())
    };
    Ok(Built {
        graph,
        axes,
        network,
    })
}

/// A stop or give-way sign stands this close to the junction it governs (metres): OSM maps it
/// at the stop line, a few metres before the junction node, or on the junction node itself.
const SIGN_REACH: f64 = 40.0;

/// The sign on a segment that traffic arriving at its end (`at_end`) or start meets: within
/// `SIGN_REACH` of that end, facing that way (`direction=*`), or untagged and nearer to that end.
fn sign_at(s: &roadgen_ir::Segment, at_end: bool) -> Option<roadgen_ir::ApproachSign> {
    if s.signs.is_empty() {
        return None;
    }
    let st = polyline::stations(&s.points);
    let total = st[st.len() - 1];
    s.signs
        .iter()
        .filter_map(|g| {
            let along = st[g.index as usize];
            let from_end = if at_end { total - along } else { along };
            let faces = match g.towards_end {
                Some(t) => t == at_end,
                None => from_end <= total - from_end,
            };
            (faces && from_end <= SIGN_REACH).then_some((from_end, g.sign))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, sign)| sign)
}

/// A Road for every segment that is not inside a joined junction, from the smoothed axes: the
/// stage's own step, and the roads step of the pipeline's merging fixed point.
pub fn roads_of(graph: &RoadGraph, axes: &Axes) -> Vec<Road> {
    let mut roads = Vec::new();
    for s in graph.segments.iter().filter(|s| s.internal_to.is_none()) {
        let axis = axes[s.id].clone();
        let id = RoadId::new(roads.len());
        roads.push(Road {
            id,
            segment: s.id,
            way_id: s.way_id,
            start_node: graph.node(s.from).source_id,
            end_node: graph.node(s.to).source_id,
            attrs: s.attrs.clone(),
            cut_start: 0.0,
            cut_end: polyline::length(&axis),
            seg_axis: axis.clone(),
            axis,
            start: None,
            end: None,
            left_link: LinkId::new(2 * id.index()),
            right_link: LinkId::new(2 * id.index() + 1),
            sign_at_start: sign_at(s, false),
            sign_at_end: sign_at(s, true),
            profile: None,
        });
    }
    roads
}
