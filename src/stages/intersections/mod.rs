//! Stage `intersections`: the paper's section 3.2, steps 2 to 4. For each pair of angularly
//! neighbouring legs of a junction, a corner arc of radius R = v²/(127(u+i)) tangent to both road
//! boundaries (the smaller design speed governs); each leg is cut across at the farthest tangent
//! point of its two corners; the Intersection polygon runs along the cut lines, the boundaries and
//! the corner arcs (sampled, so the kerb is round).
//!
//! Beyond the paper: a leg is also cut no nearer than where its surface stops overlapping the
//! other legs' (slip roads drawn alongside a carriageway, forks whose boundaries never cross), up
//! to `GORE_MAX`. A kerb's tangent points lie at most its radius from where the two boundaries
//! cross (at an acute corner, a fork or a slip road, the full-radius arc would run tens of metres
//! along both roads and the Intersection would fill the wedge between them: there the kerb is the
//! gore's nose), and never farther than `MAX_CUT` from the junction (plus a joined junction's
//! extent), where they are counted as clamped. Junctions joined by a
//! road too short for both of their Intersections were merged before ([`crate::stages::merge`]);
//! roads that still are too short (roundabout rings, bridges, merges that would grow too large)
//! have their cuts shortened in proportion. The outline (`outline`) falls back to a straight
//! cut-to-cut ring, then to the union of the Intersection's pieces, then to the paper's convex
//! polygon, when the rounded one is not simple.

mod crossings;
pub mod cuts;
mod legs;
mod limits;
mod outline;

use super::ends::straight_ends;
use super::{Built, Context};
use crate::BuildError;
use crate::geometry::{offset, polyline};
use cuts::Cuts;
pub use limits::{GORE_MAX, MAX_CUT, MIN_CUT};
use rayon::prelude::*;
use roadgen_ir::{Intersection, IntersectionId, JunctionId, Point2, Segment};
use std::collections::BTreeMap;

/// The shortest Seg_Axis the cuts leave, where the road is long enough (metres).
const MIN_SEG_AXIS: f64 = 0.8;

/// The stage, from the cuts the merging of short roads left (planned on these roads).
pub fn run(cx: &mut Context, b: &mut Built, cuts: Cuts) -> Result<(), BuildError> {
    let Cuts {
        works,
        want_start,
        want_end,
    } = cuts;
    let Built {
        graph,
        axes,
        network: net,
    } = b;

    // Phase 2: reconcile the two cuts of each road.
    for r in &mut net.roads {
        let len = polyline::length(&r.axis);
        let (a, z) = (want_start[r.id], want_end[r.id]);
        // What the cuts leave of a road: 1 m, or half of a short one, and never under 0.8 m
        // unless the road itself is shorter (OpenDRIVE readers sample roads every half metre;
        // pyxodr fails on a road with fewer than two samples).
        let min_link = (0.5 * len).clamp(MIN_SEG_AXIS, 1.0).min(0.9 * len);
        let room = len - min_link;
        let (a, z) = if a + z > room {
            cx.stats.short_roads += 1;
            let k = room / (a + z);
            (a * k, z * k)
        } else {
            (a, z)
        };
        r.cut_start = a;
        r.cut_end = len - z;
        r.seg_axis = straight_ends(polyline::slice(&r.axis, r.cut_start, r.cut_end));
    }

    // Phase 3: polygons with the final cuts, each junction's on its own (in parallel: a polygon
    // reads the roads' cuts, not their ends), then numbered in junction order.
    let mut internal_of: BTreeMap<JunctionId, Vec<&Segment>> = BTreeMap::new();
    for s in &graph.segments {
        if let Some(j) = s.internal_to {
            internal_of.entry(j).or_default().push(s);
        }
    }
    let polygons: Vec<(Vec<Point2>, u32, bool)> = {
        let roads = &net.roads;
        works
            .par_iter()
            .map(|w| {
                let j = &graph.junctions[w.junction];
                let internal: Vec<Vec<Point2>> = internal_of
                    .get(&j.id)
                    .into_iter()
                    .flatten()
                    .map(|s| offset::band(&axes[s.id], s.attrs.width / 2.0))
                    .collect();
                outline::polygon_of(&w.legs, &w.corners, roads, &internal)
            })
            .collect()
    };
    let mut intersections = Vec::with_capacity(works.len());
    for (w, (polygon, clamped, fallback)) in works.into_iter().zip(polygons) {
        let j = &graph.junctions[w.junction];
        let id = IntersectionId::new(intersections.len());
        for leg in &w.legs {
            let r = &mut net.roads[leg.road];
            if leg.at_end {
                r.end = Some(id)
            } else {
                r.start = Some(id)
            }
        }
        let roundabout = w.legs.iter().any(|l| net.roads[l.road].attrs.roundabout);
        intersections.push(Intersection {
            id,
            junction: j.id,
            nodes: {
                let mut ids: Vec<i64> = j.nodes.iter().map(|n| graph.node(*n).source_id).collect();
                ids.sort_unstable();
                ids
            },
            polygon,
            links: Vec::new(),
            clamped_corners: clamped,
            convex_fallback: fallback,
            traffic_signals: j.traffic_signals,
            tagged_crossings: w.crossings.clone(),
            height: None,
            roundabout,
            all_way_stop: false,
            ilanes: Vec::new(),
            raised: Vec::new(),
            forbidden: Vec::new(),
        });
    }
    cx.stats.clamped_corners = intersections
        .iter()
        .map(|i| u64::from(i.clamped_corners))
        .sum();
    cx.stats.convex_fallbacks = intersections.iter().filter(|i| i.convex_fallback).count() as u64;
    net.intersections = intersections;
    Ok(())
}
