//! How good the profiles are, measured the same way for ours and for the roads draped straight onto
//! the DEM at the same stations (the baseline the paper beats): grades, roughness, distance from the
//! ground, steps at the seams, and clearance where roads on different levels cross.

use super::design::Limits;
use super::stations::{STEP, stations};
use crate::dems::Dems;
use crate::geometry::{intersect, polyline};
use rayon::prelude::*;
use roadgen_ir::{Network, Road};
use serde::Serialize;

#[derive(Clone, Debug, Default, Serialize)]
pub struct ProfileQuality {
    /// Largest and 95th-percentile grade over all station intervals (fractions).
    pub max_grade: f64,
    pub p95_grade: f64,
    /// Roads with an interval steeper than their limit.
    pub roads_over_grade_limit: u64,
    /// RMS of the second difference of h over 5 m steps (metres).
    pub roughness: f64,
    /// 5 m stations where the vertical curve is tighter than the design minimum (crest or sag),
    /// outside bridges and tunnels, and their share of all such stations.
    pub stations_under_vertical_radius: u64,
    pub share_under_vertical_radius: f64,
    /// RMS and largest |h − ground| outside bridges and tunnels (metres).
    pub rms_deviation: f64,
    pub max_deviation: f64,
}

#[derive(Clone, Debug, Default, Serialize)]
pub struct ElevationStats {
    /// The ground's height where no DEM was given (`--flat-outside` alone): the whole ground is
    /// flat at it. `None`: the ground is the DEMs'.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flat_ground: Option<f64>,
    pub ours: ProfileQuality,
    pub draped: ProfileQuality,
    /// Roads whose grade limit the terrain (or the Intersections at its ends) would not allow.
    pub roads_following_steep_terrain: u64,
    /// Largest height step where a road meets its Intersection or a lane its road's end (an
    /// I_Lane, or the turnaround at a dead end), metres.
    pub max_seam_step: f64,
    /// Crossings of roads on different levels without a junction, the smallest vertical
    /// clearance among them (metres), and how many are under `MIN_CLEARANCE`.
    pub level_crossings: u64,
    pub min_clearance: f64,
    pub crossings_under_clearance: u64,
    /// Mean height of bridge decks above the ground under them and of the ground above tunnel
    /// roads (metres, over their interior stations): positive when they do not follow the ground.
    pub bridge_mean_above_ground: f64,
    pub tunnel_mean_below_ground: f64,
    /// Area of the road mask (Ω₁) and of the Link and Intersection polygons it rasterises (m²).
    pub road_mask_area: f64,
    pub road_polygon_area: f64,
}

/// Vertical clearance a crossing of levels should have (metres).
pub const MIN_CLEARANCE: f64 = 4.5;

fn percentile(v: &mut [f64], f: f64) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * f).round() as usize]
}

/// Quality of one set of profiles: `height(road, s)` gives the height at arc length `s`.
fn profile_quality(
    net: &Network,
    limits: &[Limits],
    height: &dyn Fn(&Road, f64, roadgen_ir::Point2) -> f64,
) -> ProfileQuality {
    let mut grades = Vec::new();
    let mut over = 0;
    let (mut rough, mut rough_n) = (0.0, 0usize);
    let (mut tight, mut curve_n) = (0u64, 0u64);
    let (mut dev, mut dev_n, mut dev_max) = (0.0, 0usize, 0.0f64);
    for (r, lim) in net.roads.iter().zip(limits) {
        let (s0, step, n) = stations(r);
        let points = polyline::points_at(&r.axis, (0..n).map(|k| s0 + k as f64 * step));
        let hs: Vec<f64> = (0..n)
            .map(|k| height(r, s0 + k as f64 * step, points[k]))
            .collect();
        let limit = lim.max_grade;
        let mut road_over = false;
        for w in hs.windows(2) {
            let g = (w[1] - w[0]).abs() / step.max(1e-9);
            road_over |= g > limit + 1e-6;
            grades.push(g);
        }
        over += u64::from(road_over);
        // Roughness over exact 5 m steps.
        let len = r.cut_end - r.cut_start;
        let m = (len / STEP).floor() as usize;
        if m >= 2 {
            let at = polyline::points_at(&r.axis, (0..=m).map(|k| s0 + k as f64 * STEP));
            let h5: Vec<f64> = (0..=m)
                .map(|k| height(r, s0 + k as f64 * STEP, at[k]))
                .collect();
            for t in h5.windows(3) {
                let d2 = t[0] - 2.0 * t[1] + t[2];
                rough += d2 * d2;
                rough_n += 1;
                if !(r.attrs.bridge || r.attrs.tunnel) {
                    // Curvature d2 / STEP², negative over a crest.
                    let radius = STEP * STEP / d2.abs().max(1e-12);
                    let min = lim.min_radius(d2);
                    tight += u64::from(radius < min);
                    curve_n += 1;
                }
            }
        }
        // The profile keeps the ground at these very stations.
        if let (false, Some(p)) = (r.attrs.bridge || r.attrs.tunnel, &r.profile) {
            for (h, g) in hs.iter().zip(&p.ground_heights) {
                let d = (h - g).abs();
                dev += d * d;
                dev_n += 1;
                dev_max = dev_max.max(d);
            }
        }
    }
    ProfileQuality {
        max_grade: grades.iter().copied().fold(0.0, f64::max),
        p95_grade: percentile(&mut grades, 0.95),
        roads_over_grade_limit: over,
        roughness: (rough / rough_n.max(1) as f64).sqrt(),
        stations_under_vertical_radius: tight,
        share_under_vertical_radius: tight as f64 / curve_n.max(1) as f64,
        rms_deviation: (dev / dev_n.max(1) as f64).sqrt(),
        max_deviation: dev_max,
    }
}

pub fn measure(net: &Network, dems: &Dems, limits: &[Limits], forced: u64) -> ElevationStats {
    // Heights at arc length `s` of a road, whose point there is `p`.
    let ours = |r: &Road, s: f64, _: roadgen_ir::Point2| {
        r.profile.as_ref().map_or(0.0, |p| p.height_at(s))
    };
    let draped = |_: &Road, _: f64, p: roadgen_ir::Point2| dems.height(p).unwrap_or(0.0);
    // At each road end, what meets there: the Intersection (where the I_Lanes are) and every
    // lane's end (where a reader steps on to an I_Lane, or turns round at a dead end), against
    // the road's height at its cut.
    let mut seam = 0.0f64;
    for r in &net.roads {
        let Some(p) = &r.profile else { continue };
        for (inter, s) in [(r.start, r.cut_start), (r.end, r.cut_end)] {
            if let Some(h) = inter.and_then(|i| net.intersections[i].height) {
                seam = seam.max((p.height_at(s) - h).abs());
            }
        }
    }
    for lane in &net.lanes {
        let (r, Some(h)) = (&net.roads[lane.road], &lane.heights) else {
            continue;
        };
        let Some(p) = &r.profile else { continue };
        let (first, last) = if lane.forward {
            (r.cut_start, r.cut_end)
        } else {
            (r.cut_end, r.cut_start)
        };
        if let (Some(a), Some(b)) = (h.first(), h.last()) {
            seam = seam
                .max((a - p.height_at(first)).abs())
                .max((b - p.height_at(last)).abs());
        }
    }
    let (crossings, min_clearance, under) = clearances(net);
    let structure_gap = |bridge: bool| {
        let (mut sum, mut n) = (0.0, 0usize);
        let roads = net.roads.iter().filter(|r| {
            if bridge {
                r.attrs.bridge
            } else {
                r.attrs.tunnel
            }
        });
        for p in roads.filter_map(|r| r.profile.as_ref()) {
            let m = p.heights.len();
            let interior = p
                .heights
                .iter()
                .zip(&p.ground_heights)
                .skip(1)
                .take(m.saturating_sub(2));
            for (h, g) in interior {
                sum += if bridge { h - g } else { g - h };
                n += 1;
            }
        }
        sum / n.max(1) as f64
    };
    ElevationStats {
        flat_ground: dems.is_flat().then_some(dems.outside).flatten(),
        ours: profile_quality(net, limits, &ours),
        draped: profile_quality(net, limits, &draped),
        roads_following_steep_terrain: forced,
        max_seam_step: seam,
        level_crossings: crossings,
        min_clearance,
        crossings_under_clearance: under,
        bridge_mean_above_ground: structure_gap(true),
        tunnel_mean_below_ground: structure_gap(false),
        road_mask_area: net
            .road_mask
            .as_ref()
            .map_or(0.0, |m| m.cells_on_road() as f64 * m.cell * m.cell),
        road_polygon_area: net
            .links
            .iter()
            .map(|l| &l.polygon)
            .chain(net.intersections.iter().map(|i| &i.polygon))
            .map(|r| crate::geometry::polygon::area(r))
            .sum(),
    }
}

/// Where Seg_Axes of roads on different levels cross: (road, arc length on it) for both.
pub fn crossings(net: &Network) -> Vec<((usize, f64), (usize, f64))> {
    use rstar::primitives::{GeomWithData, Line};
    let mut pieces = Vec::new();
    for (i, r) in net.roads.iter().enumerate() {
        let st = polyline::stations(&r.seg_axis);
        for k in 0..r.seg_axis.len().saturating_sub(1) {
            let (a, b) = (r.seg_axis[k], r.seg_axis[k + 1]);
            pieces.push(GeomWithData::new(
                Line::new([a.x, a.y], [b.x, b.y]),
                (i, r.cut_start + st[k], r.cut_start + st[k + 1]),
            ));
        }
    }
    let tree = rstar::RTree::bulk_load(pieces.clone());
    // Each piece's crossings on their own (in parallel); rayon's collect keeps the pieces' order.
    pieces
        .par_iter()
        .flat_map_iter(|p| {
            let (i, s0, s1) = p.data;
            let env = rstar::RTreeObject::envelope(p.geom());
            let mut hits: Vec<_> = tree.locate_in_envelope_intersecting(env).collect();
            // The R-tree's order is not the input's; the crossings' order must be.
            hits.sort_by(|a, b| a.data.0.cmp(&b.data.0).then(a.data.1.total_cmp(&b.data.1)));
            let mut out = Vec::new();
            for q in hits {
                let (j, t0, t1) = q.data;
                if j <= i || net.roads[j].attrs.level() == net.roads[i].attrs.level() {
                    continue;
                }
                let pt = |l: &Line<[f64; 2]>| {
                    (
                        roadgen_ir::Point2::new(l.from[0], l.from[1]),
                        roadgen_ir::Point2::new(l.to[0], l.to[1]),
                    )
                };
                let ((a0, a1), (b0, b1)) = (pt(p.geom()), pt(q.geom()));
                if let Some((ta, tb)) = intersect::segments(a0, a1, b0, b1) {
                    out.push(((i, s0 + ta * (s1 - s0)), (j, t0 + tb * (t1 - t0))));
                }
            }
            out
        })
        .collect()
}

/// How many crossings of levels, the smallest height difference at them, and how many are under
/// the clearance.
fn clearances(net: &Network) -> (u64, f64, u64) {
    let (mut n, mut min, mut under) = (0u64, f64::INFINITY, 0u64);
    for ((i, si), (j, sj)) in crossings(net) {
        let (Some(pa), Some(pb)) = (&net.roads[i].profile, &net.roads[j].profile) else {
            continue;
        };
        let d = (pa.height_at(si) - pb.height_at(sj)).abs();
        n += 1;
        min = min.min(d);
        under += u64::from(d < MIN_CLEARANCE - 0.01);
    }
    (n, if n == 0 { 0.0 } else { min }, under)
}
