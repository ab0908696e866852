//! Pass `roads`: one Road per segment that leads between junctions (segments inside a joined
//! junction belong to its Intersection), with its axis smoothed (centripetal Catmull-Rom through
//! the OSM vertices). Records the largest distance between a smoothed axis and its input.

use super::Build;
use crate::BuildError;
use crate::geometry::{polyline, smooth};
use roadgen_ir::{Diagnostics, LinkId, Network, Point2, Road, RoadGraph, RoadId};

pub fn run(b: &mut Build) -> Result<(), BuildError> {
    let graph = b.graph.as_ref().expect("graph passes ran");
    let mut max_dev: f64 = 0.0;
    let axes: Vec<Vec<Point2>> = graph
        .segments
        .iter()
        .map(|s| {
            let axis = smooth::catmull_rom(&s.points);
            let dev = axis
                .iter()
                .map(|p| polyline::distance_to(&s.points, *p))
                .fold(0.0, f64::max);
            max_dev = max_dev.max(dev);
            axis
        })
        .collect();
    b.stats.max_smoothing_deviation = max_dev;
    b.network = Some(Network {
        georef: graph.georef.clone(),
        roads: roads_of(graph, &axes),
        links: Vec::new(),
        intersections: Vec::new(),
        lanes: Vec::new(),
        ilanes: Vec::new(),
        connectors: Vec::new(),
        conflicts: Vec::new(),
        road_mask: None,
        diagnostics: Diagnostics::default(),
    });
    b.axes = axes;
    Ok(())
}

/// A Road for every segment that is not inside a joined junction, from the smoothed axes.
pub fn roads_of(graph: &RoadGraph, axes: &[Vec<Point2>]) -> Vec<Road> {
    let mut roads = Vec::new();
    for s in graph.segments.iter().filter(|s| s.internal_to.is_none()) {
        let axis = axes[s.id.0 as usize].clone();
        let id = RoadId(roads.len() as u32);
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
            left_link: LinkId(2 * id.0),
            right_link: LinkId(2 * id.0 + 1),
            profile: None,
        });
    }
    roads
}
