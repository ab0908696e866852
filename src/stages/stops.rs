//! Stage `stops`: each mapped public transport stop ([`roadgen_ir::StopPoint`]) on the lane its
//! vehicles stop in. A stop on a road way stands on that road, for its forward traffic (OSM's
//! stop positions rarely say which way, and a pole mapped on the way is usually on the forward
//! kerb); a platform or pole beside a road stands on the side it is on. The lane is the one of
//! that side's direction nearest the kerb that admits the stop's vehicles (a bus lane where there
//! is one; for a tram stop, the lane with rails), and the stop a stretch of its kind's length
//! ([`STOP_LENGTH`], [`TRAM_STOP_LENGTH`]) of it centred where the stop is. A platform beside a
//! one-way track (or road) serves the direction there is.

use super::{Built, Context};
use crate::BuildError;
use crate::geometry::{overlay, polyline};
use roadgen_ir::{DrivingSide, Lane, Mode, Stop, StopId, StopKind};
use rstar::primitives::{GeomWithData, Rectangle};
use rstar::{AABB, RTree};

/// How long a stop is along its lane (metres): a 12 m bus and room to pull in.
pub const STOP_LENGTH: f64 = 20.0;
/// A tram stop's length (metres): a 30 m tram with room.
pub const TRAM_STOP_LENGTH: f64 = 40.0;
/// Stops farther than this from every road (metres) are left out: they serve a road not in the
/// network (a busway, a road of a class not asked for).
pub const STOP_REACH: f64 = 25.0;

pub const TRAM_STOP: &str =
    "tram stop with no tram lanes built (left out; --classes tram builds them)";

pub const UNPLACED: &str = "public transport stop with no lane for it within reach (left out)";

pub fn run(cx: &mut Context, b: &mut Built) -> Result<(), BuildError> {
    let net = &mut b.network;
    if b.graph.stops.is_empty() {
        return Ok(());
    }
    // The roads' Seg_Axes by their boxes: the roads a stop may be on are those whose box is
    // within reach of it.
    let boxes: RTree<GeomWithData<Rectangle<[f64; 2]>, usize>> = RTree::bulk_load(
        net.roads
            .iter()
            .map(|r| {
                let b = overlay::envelope(&r.seg_axis);
                GeomWithData::new(Rectangle::from_aabb(b), r.id.index())
            })
            .collect(),
    );
    let trams = net.lanes.iter().any(|l| l.allowed.contains(Mode::Tram));
    let mut stops = Vec::new();
    for p in &b.graph.stops {
        let (mode, stop_length) = match p.kind {
            StopKind::Bus => (Mode::Bus, STOP_LENGTH),
            StopKind::Tram if trams => (Mode::Tram, TRAM_STOP_LENGTH),
            StopKind::Tram => {
                cx.diagnostics
                    .warn(TRAM_STOP, || format!("node {}", p.node));
                continue;
            }
        };
        // The nearest road with a lane for the stop's vehicles, and where the stop is off its
        // Seg_Axis (left positive).
        let reach = AABB::from_corners(
            [p.pos.x - STOP_REACH, p.pos.y - STOP_REACH],
            [p.pos.x + STOP_REACH, p.pos.y + STOP_REACH],
        );
        let mut near: Vec<usize> = boxes
            .locate_in_envelope_intersecting(reach)
            .map(|g| g.data)
            .collect();
        // In road order: of two roads equally near, the lower-numbered one is taken, whatever
        // order the tree gives them in.
        near.sort_unstable();
        let mut best: Option<(f64, &Lane)> = None;
        for r in near.into_iter().map(|i| &net.roads[i]) {
            let (s, d) = polyline::project(&r.seg_axis, p.pos);
            if d > STOP_REACH || best.is_some_and(|(bd, _)| bd <= d) {
                continue;
            }
            let tangent = polyline::tangent_at(&r.seg_axis, s);
            let left = tangent.cross(p.pos - polyline::point_at(&r.seg_axis, s)) > 0.0;
            // Forward traffic keeps to the right under right-hand traffic.
            let forward = p.on_road || left != (net.driving_side == DrivingSide::Right);
            let serving = |forward: bool| {
                [r.left_link, r.right_link]
                    .iter()
                    .flat_map(|k| &net.links[*k].lanes)
                    .map(|l| &net.lanes[*l])
                    .filter(|l| l.forward == forward && l.kind.is_vehicle_way())
                    .filter(|l| l.allowed.contains(mode))
                    .min_by_key(|l| l.index_from_kerb)
            };
            let lane = serving(forward).or_else(|| serving(!forward).filter(|_| r.attrs.oneway));
            if let Some(lane) = lane {
                best = Some((d, lane));
            }
        }
        let Some((_, lane)) = best else {
            cx.diagnostics.warn(UNPLACED, || format!("node {}", p.node));
            continue;
        };
        let (at, _) = polyline::project(&lane.centre, p.pos);
        let length = polyline::length(&lane.centre);
        let half = (stop_length / 2.0).min(length / 2.0);
        let centre = at.clamp(half, length - half);
        stops.push(Stop {
            id: StopId::new(stops.len()),
            node: p.node,
            name: p.name.clone(),
            kind: p.kind,
            lane: lane.id,
            start: centre - half,
            end: centre + half,
            line: polyline::slice(&lane.centre, centre - half, centre + half),
        });
    }
    net.stops = stops;
    Ok(())
}
