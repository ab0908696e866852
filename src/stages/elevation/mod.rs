//! Stage `elevation`: the paper's section 3.3. Only when DEMs are given (`--dem`), or a flat
//! ground height (`--flat-outside` without a DEM: every station sees that height, so the profiles
//! are flat but for the bumps that give bridges their clearance).
//!
//! 1. Each Intersection is flat, at the mean ground height of its outline's vertices (the paper's
//!    rule). An Intersection whose legs all are bridges or tunnels has no ground under it: it takes
//!    the mean height of the Intersections its roads lead to.
//! 2. Each Seg_Axis is sampled every `STEP` metres or less; its profile is a smoothing spline of the
//!    ground heights (Whittaker–Eilers, order 2) with both ends pinned to the heights of the
//!    Intersections it meets, so Links and Intersections meet without a step. Bridge and tunnel
//!    stations do not see the ground: the deck spans between its ends.
//! 3. The grade is then held to the limit for the road's design speed where that costs no more
//!    than `MAX_CUT_FILL` of cut or fill; where the terrain itself is steeper the profile follows
//!    it and the road is counted.
//!
//! 4. The road area on a 5 m grid (the paper's Ω₁, [`mask`]) is kept for meshing the terrain.
//!
//! The measured quality of our profiles and of the same roads draped onto the DEM is in
//! [`quality`].

mod design;
pub mod mask;
pub mod quality;
mod smooth;
mod stations;

use super::{Built, Context};
use crate::BuildError;
use crate::dems::Dems;
use crate::geometry::polyline;
use rayon::prelude::*;
use roadgen_ir::{IntersectionId, Network, Point2, Profile, Road};
pub use stations::{STEP, stations};

/// The smoother's length scale (metres): ground features shorter than this are smoothed away.
const SMOOTHING_LENGTH: f64 = 50.0;
/// Rounds of quadrupling the smoothing where vertical curves are too tight, and how far from the
/// ground (metres) that may take the profile.
const SMOOTHING_ROUNDS: usize = 4;
const MAX_SMOOTHING_DEVIATION: f64 = 4.0;
/// Weight of a pinned end against the ground samples' 1.
const PIN: f64 = 1e8;
/// Rounds of smoothing the corners the grade limit leaves.
const LIMIT_ROUNDS: usize = 3;
/// Half the length of the vertical curve that rounds a corner left at the grade limit (metres).
const CORNER_HALF_LENGTH: f64 = 20.0;
/// The grade limit is kept only where it changes no height by more than this (metres).
const MAX_CUT_FILL: f64 = 3.0;
/// Steepest road allowed between two Intersections' heights, and the rounds spent getting there.
const RELAX_GRADE: f64 = 0.25;
const RELAX_ROUNDS: usize = 50;
/// A bump that makes room for a clearance spreads over this far either side (metres), and needs
/// at least the smaller distance to the road's ends.
const BUMP_HALF_WIDTH: f64 = 80.0;
const BUMP_MIN_HALF_WIDTH: f64 = 15.0;

/// The stage: the heights of the network, and the DEMs it read, for the ground mesh (`None`
/// without a DEM or a flat height: the network stays flat, without heights).
pub fn run(cx: &mut Context, b: &mut Built) -> Result<Option<Dems>, BuildError> {
    if cx.options.dems.is_empty() && cx.options.flat_outside.is_none() {
        return Ok(None);
    }
    let net = &mut b.network;
    let mut sources = Vec::with_capacity(cx.options.dems.len());
    for path in &cx.options.dems {
        sources.push(roadgen_dem::read(path, cx.options.dem_crs)?);
    }
    let dems = Dems::new(sources, &net.georef, cx.options.flat_outside)
        .map_err(|e| BuildError::Elevation(format!("DEM: {e}")))?;
    if dems.voids_filled > 0 {
        let n = dems.voids_filled;
        cx.diagnostics
            .warn_many("DEM void cells filled from their neighbours", n, || {
                format!("{n} cells")
            });
    }
    let georef = net.georef.clone();
    // For naming places in messages; without a projection they are given in local metres.
    let proj = crate::projection::LocalProjection::from_georef(&georef).ok();
    let lonlat = |p: Point2| {
        proj.as_ref()
            .map_or((p.x, p.y), |q| q.local_to_lonlat(&georef, p))
    };
    let ground = |p: Point2, way: i64| {
        dems.height(p).ok_or_else(|| {
            let (lon, lat) = lonlat(p);
            BuildError::Elevation(format!(
                "no DEM covers way {way} at {lon:.6}, {lat:.6} (give a DEM that covers the roads, or --flat-outside HEIGHT)"
            ))
        })
    };
    intersection_heights(net, &ground)?;
    let limits: Vec<design::Limits> = net
        .roads
        .iter()
        .map(|r| design::Limits::of(&cx.options.typemap, &r.attrs))
        .collect();
    // Each road's profile on its own (in parallel); taken in road order, so the first error and
    // the warnings are those one thread would give.
    let fitted: Vec<Result<_, BuildError>> = {
        let net = &*net;
        net.roads
            .par_iter()
            .zip(&limits)
            .map(|(r, lim)| fit(r, *lim, net, &ground))
            .collect()
    };
    let mut forced = Vec::new();
    let mut profiles = Vec::with_capacity(net.roads.len());
    for (r, f) in net.roads.iter().zip(fitted) {
        let (profile, kept_limit) = f?;
        if !kept_limit {
            forced.push(r.way_id);
        }
        profiles.push(profile);
    }
    for (r, p) in net.roads.iter_mut().zip(profiles) {
        r.profile = Some(p);
    }
    if dems.outside.is_some() && !dems.is_flat() {
        // Counted by road (its axis' vertices), not by sample: a summary, not a census.
        for r in &net.roads {
            if let Some(p) = r.axis.iter().find(|p| dems.dem_height(**p).is_none()) {
                let (lon, lat) = lonlat(*p);
                cx.diagnostics.warn(
                    "road outside every DEM (given the --flat-outside height there)",
                    || format!("way {} at {lon:.6}, {lat:.6}", r.way_id),
                );
            }
        }
    }
    for way in &forced {
        cx.diagnostics.warn(
            "road steeper than its grade limit where the terrain is (profile follows the ground)",
            || format!("way {way}"),
        );
    }
    for (way, other, short) in clear_crossings(net) {
        cx.diagnostics.warn(
            "crossing of levels without room for the clearance (too near a junction)",
            || format!("way {way} over way {other}: {short:.1} m short"),
        );
    }
    lane_heights(net);
    net.road_mask = Some(mask::road_mask(net));
    cx.stats.elevation = Some(quality::measure(net, &dems, &limits, forced.len() as u64));
    Ok(Some(dems))
}

fn intersection_heights(
    net: &mut Network,
    ground: &dyn Fn(Point2, i64) -> Result<f64, BuildError>,
) -> Result<(), BuildError> {
    let mut heights: Vec<Option<f64>> = vec![None; net.intersections.len()];
    let mut by_intersection: Vec<Vec<usize>> = vec![Vec::new(); net.intersections.len()];
    for (k, r) in net.roads.iter().enumerate() {
        for i in [r.start, r.end].into_iter().flatten() {
            by_intersection[i.index()].push(k);
        }
    }
    // The paper's rule: the mean ground height of the outline's vertices.
    let outline_mean = |x: usize| -> Result<f64, BuildError> {
        let way = by_intersection[x]
            .first()
            .map_or(0, |&k| net.roads[k].way_id);
        let poly = &net.intersections[x].polygon;
        let mut sum = 0.0;
        for v in poly {
            sum += ground(*v, way)?;
        }
        Ok(sum / poly.len() as f64)
    };
    for (x, legs) in by_intersection.iter().enumerate() {
        let grounded = legs.iter().any(|&k| {
            let a = &net.roads[k].attrs;
            !(a.bridge || a.tunnel)
        });
        if grounded || legs.is_empty() {
            heights[x] = Some(outline_mean(x)?);
        }
    }
    // Intersections on bridges or in tunnels: the mean of their neighbours, spread a few rounds.
    for _ in 0..8 {
        let mut changed = false;
        for x in 0..heights.len() {
            if heights[x].is_some() {
                continue;
            }
            let near: Vec<f64> = by_intersection[x]
                .iter()
                .filter_map(|&k| {
                    let r = &net.roads[k];
                    let other = if r.start == Some(IntersectionId::new(x)) {
                        r.end
                    } else {
                        r.start
                    };
                    other.and_then(|o| heights[o.index()])
                })
                .collect();
            if !near.is_empty() {
                heights[x] = Some(near.iter().sum::<f64>() / near.len() as f64);
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    // Still none (a structure with no grounded neighbour): its own outline after all.
    let mut heights: Vec<f64> = heights
        .iter()
        .enumerate()
        .map(|(x, h)| h.map_or_else(|| outline_mean(x), Ok))
        .collect::<Result<_, _>>()?;
    relax(net, &mut heights);
    for (inter, h) in net.intersections.iter_mut().zip(heights) {
        inter.height = Some(h);
    }
    Ok(())
}

/// Two Intersections joined by a short road may sit at ground heights the road cannot climb
/// between them (a Link of a few metres between junctions 5 m apart in height). Such pairs are
/// moved towards each other, each by half the excess, until no road between two Intersections is
/// steeper than `RELAX_GRADE` (or the rounds run out): the rule for when an Intersection leaves its
/// own ground height. Intersections stay flat.
fn relax(net: &Network, heights: &mut [f64]) {
    for _ in 0..RELAX_ROUNDS {
        let mut worst = 0.0f64;
        for r in &net.roads {
            let (Some(a), Some(b)) = (r.start, r.end) else {
                continue;
            };
            let (a, b) = (a.index(), b.index());
            if a == b {
                continue;
            }
            let room = RELAX_GRADE * (r.cut_end - r.cut_start).max(0.0);
            let rise = heights[b] - heights[a];
            let excess = rise.abs() - room;
            if excess > 1e-6 {
                let shift = excess / 2.0 * rise.signum();
                heights[a] += shift;
                heights[b] -= shift;
                worst = worst.max(excess);
            }
        }
        if worst < 0.01 {
            break;
        }
    }
}

/// The profile of one road, and whether its grade limit could be kept.
fn fit(
    r: &Road,
    limits: design::Limits,
    net: &Network,
    ground: &dyn Fn(Point2, i64) -> Result<f64, BuildError>,
) -> Result<(Profile, bool), BuildError> {
    let (s0, step, n) = stations(r);
    let structure = r.attrs.bridge || r.attrs.tunnel;
    let mut data = Vec::with_capacity(n);
    let mut ground_at = Vec::with_capacity(n);
    let mut weights = vec![if structure { 0.0 } else { 1.0 }; n];
    let points = polyline::points_at(&r.axis, (0..n).map(|k| s0 + k as f64 * step));
    for (k, &p) in points.iter().enumerate() {
        let g = ground(p, r.way_id)?;
        ground_at.push(g);
        data.push(if structure && k > 0 && k + 1 < n {
            0.0
        } else {
            g
        });
    }
    let pin = |i: Option<IntersectionId>| i.and_then(|i| net.intersections[i].height);
    let (a, z) = (pin(r.start), pin(r.end));
    if let Some(h) = a {
        data[0] = h;
        weights[0] = PIN;
    } else {
        weights[0] = weights[0].max(1.0);
    }
    if let Some(h) = z {
        data[n - 1] = h;
        weights[n - 1] = PIN;
    } else {
        weights[n - 1] = weights[n - 1].max(1.0);
    }
    // Smoother and smoother until every vertical curve is as wide as the design speed asks, while
    // the profile stays within `MAX_SMOOTHING_DEVIATION` of the ground.
    let base = (SMOOTHING_LENGTH / step.max(0.5)).powi(4);
    let mut h = if n < 3 {
        data.clone()
    } else {
        smooth::whittaker(&data, &weights, base)
    };
    for round in 1..=SMOOTHING_ROUNDS {
        let tight = h.windows(3).any(|t| {
            let d2 = t[0] - 2.0 * t[1] + t[2];
            step * step / d2.abs().max(1e-12) < limits.min_radius(d2)
        });
        if !tight || n < 3 {
            break;
        }
        let smoother = smooth::whittaker(&data, &weights, base * 4f64.powi(round as i32));
        let off = smoother
            .iter()
            .zip(&data)
            .zip(&weights)
            .filter(|(_, w)| **w == 1.0)
            .map(|((a, b), _)| (a - b).abs())
            .fold(0.0, f64::max);
        if off > MAX_SMOOTHING_DEVIATION {
            break;
        }
        h = smoother;
    }
    // Pinned ends exactly at their Intersections' heights: no step at the seams.
    if let Some(v) = a {
        h[0] = v;
    }
    if let Some(v) = z {
        h[n - 1] = v;
    }
    let grade = limits.max_grade;
    let mut limited = h.clone();
    let feasible = smooth::limit_grade(&mut limited, grade * step, (a.is_some(), z.is_some()));
    let small = limited
        .iter()
        .zip(&h)
        .all(|(a, b)| (a - b).abs() <= MAX_CUT_FILL);
    let kept = if feasible && small {
        // The limit clips the profile into straight grades with corners where it starts to
        // hold: smoothed again round them (ends pinned) and held again, a few rounds, the
        // corners become vertical curves.
        let mut pins = vec![1.0; n];
        if a.is_some() {
            pins[0] = PIN;
        }
        if z.is_some() {
            pins[n - 1] = PIN;
        }
        for _ in 0..LIMIT_ROUNDS {
            if n < 3 {
                break;
            }
            let mut again = smooth::whittaker(&limited, &pins, base);
            if let Some(v) = a {
                again[0] = v;
            }
            if let Some(v) = z {
                again[n - 1] = v;
            }
            if !smooth::limit_grade(&mut again, grade * step, (a.is_some(), z.is_some())) {
                break;
            }
            limited = again;
        }
        h = limited;
        true
    } else {
        h.windows(2)
            .all(|w| (w[1] - w[0]).abs() <= grade * step + 1e-9)
    };
    // What corners are left (where the limit starts to hold, or where the profile follows a
    // ground steeper than it) become vertical curves.
    let h = smooth::round_corners(&h, (CORNER_HALF_LENGTH / step).round() as usize);
    Ok((
        Profile {
            s0,
            step,
            heights: h,
            ground_heights: ground_at,
        },
        kept,
    ))
}

/// Where a road passes over another (higher `layer`, a bridge over a road, a road over a tunnel)
/// with less than `MIN_CLEARANCE` between them, the upper road's profile is raised there by a
/// smooth bump (raised cosine) that vanishes before its ends, so its Intersections stay where they
/// are. Returns the crossings where the bump has no room: (upper way, lower way, metres missing).
fn clear_crossings(net: &mut Network) -> Vec<(i64, i64, f64)> {
    let mut short = Vec::new();
    for ((i, si), (j, sj)) in quality::crossings(net) {
        let (ri, rj) = (&net.roads[i], &net.roads[j]);
        let rank = |r: &Road| {
            (
                r.attrs.layer,
                i8::from(r.attrs.bridge) - i8::from(r.attrs.tunnel),
            )
        };
        let ((up, su), (down, sd)) = if rank(ri) >= rank(rj) {
            ((i, si), (j, sj))
        } else {
            ((j, sj), (i, si))
        };
        let (Some(pu), Some(pd)) = (&net.roads[up].profile, &net.roads[down].profile) else {
            continue;
        };
        // A few centimetres more: the bump's top falls between stations.
        let deficit = quality::MIN_CLEARANCE + 0.05 - (pu.height_at(su) - pd.height_at(sd));
        if deficit <= 0.0 {
            continue;
        }
        let r = &net.roads[up];
        let half = (su - r.cut_start).min(r.cut_end - su).min(BUMP_HALF_WIDTH);
        if half < BUMP_MIN_HALF_WIDTH {
            short.push((r.way_id, net.roads[down].way_id, deficit));
            continue;
        }
        let p = net.roads[up].profile.as_mut().expect("profile");
        for (k, h) in p.heights.iter_mut().enumerate() {
            let s = p.s0 + k as f64 * p.step;
            let x = (s - su) / half;
            if x.abs() < 1.0 {
                *h += deficit * (0.5 + 0.5 * (std::f64::consts::PI * x).cos());
            }
        }
    }
    short
}

/// How far (metres) a lane's heights may leave linear interpolation between its points.
const LANE_HEIGHT_TOLERANCE: f64 = 0.002;

/// Over this length (metres) from each end of a lane its heights are eased onto its road's
/// height at the cut: linearly, so a lane shorter than twice this takes the two ends' corrections
/// as one straight change of grade, and a longer one bends by no more than a correction over
/// this length (on a steep street the correction is the grade times the cut's skew, decimetres).
const LANE_END_EASING: f64 = 50.0;

/// Heights of every lane point from its road's profile (station of the nearest axis point), its
/// ends on the road's heights at its cuts exactly: the Intersections' heights, or the dead end's,
/// where the I_Lanes beyond start and end. A lane's end point projects onto the axis off the cut
/// where the cut is skewed to the road or the road bends there, which was a step of up to a metre
/// on a steep road (and two directions ending at different heights at a dead end).
fn lane_heights(net: &mut Network) {
    for lane in &mut net.lanes {
        let r = &net.roads[lane.road];
        let profile = r.profile.as_ref().expect("every road has a profile");
        lane.centre = densify(&lane.centre, STEP);
        // Backward lanes run against the axis: project them in the axis' direction.
        let mut along: Vec<Point2> = lane.centre.clone();
        if !lane.forward {
            along.reverse();
        }
        let stations = smooth_stations(&along, polyline::project_along(&r.axis, &along));
        let mut heights: Vec<f64> = stations
            .into_iter()
            .map(|s| profile.height_at(s.clamp(r.cut_start, r.cut_end)))
            .collect();
        if !lane.forward {
            heights.reverse();
        }
        let (first, last) = if lane.forward {
            (r.cut_start, r.cut_end)
        } else {
            (r.cut_end, r.cut_start)
        };
        ease_ends(
            &lane.centre,
            &mut heights,
            profile.height_at(first),
            profile.height_at(last),
        );
        let keep = needed(&lane.centre, &heights);
        lane.centre = keep.iter().map(|&k| lane.centre[k]).collect();
        lane.heights = Some(keep.iter().map(|&k| heights[k]).collect());
    }
}

/// Lane points every `step` or less along each segment, marked: a reader interpolates heights
/// linearly between a lane's points, and a long straight lane has few (the 2D shape needs no
/// more), so its profile's vertical curves need points of their own.
fn densify(line: &[Point2], step: f64) -> Vec<Point2> {
    let mut out = Vec::with_capacity(line.len());
    for (k, w) in line.windows(2).enumerate() {
        let (a, b) = (w[0], w[1]);
        let n = (a.distance(b) / step).ceil().max(1.0) as usize;
        if k == 0 {
            out.push(a);
        }
        for j in 1..=n {
            out.push(if j == n {
                b
            } else {
                a.lerp(b, j as f64 / n as f64)
            });
        }
    }
    if line.len() == 1 {
        out.push(line[0]);
    }
    out
}

/// The points of a densified lane that its heights need (within `LANE_HEIGHT_TOLERANCE` of linear
/// interpolation between those kept), with every point where the 2D line bends.
fn needed(line: &[Point2], heights: &[f64]) -> Vec<usize> {
    let n = line.len();
    if n <= 2 {
        return (0..n).collect();
    }
    let along = polyline::stations(line);
    // Runs between bends: the points where the direction changes stay, and so do those beside a
    // segment of no length (no direction to compare: a bend right after a repeated point read as
    // straight, was dropped, and cut its corner off the lane, which then ended short of a stop).
    let bends: Vec<usize> = (0..n)
        .filter(|&k| k == 0 || k == n - 1 || turns(line[k - 1], line[k], line[k + 1]))
        .collect();
    let mut out = Vec::with_capacity(bends.len());
    for w in bends.windows(2) {
        let (a, b) = (w[0], w[1]);
        let samples: Vec<(f64, f64)> = (a..=b).map(|k| (along[k], heights[k])).collect();
        let keep = roadgen_ir::samples_to_keep(&samples, LANE_HEIGHT_TOLERANCE);
        for k in keep {
            if out.last() != Some(&(a + k)) {
                out.push(a + k);
            }
        }
    }
    out
}

/// Whether a line through `a`, `b`, `c` changes direction at `b` (by more than a nanoradian), or
/// has no direction on one side of it.
fn turns(a: Point2, b: Point2, c: Point2) -> bool {
    let (u, w) = (b - a, c - b);
    let scale = u.norm() * w.norm();
    scale < 1e-18 || u.cross(w).abs() > 1e-9 * scale || u.dot(w) < 0.0
}

/// Lane points are found on the axis by their nearest point, which sticks at the axis' vertices
/// outside a bend and jumps inside one: heights taken there rise in steps on a steep street. The
/// stations are smoothed along the lane instead (a local linear fit, Gaussian weights of
/// `STATION_SMOOTHING`), which keeps a straight run's stations as they are.
const STATION_SMOOTHING: f64 = 2.5;

fn smooth_stations(line: &[Point2], stations: Vec<f64>) -> Vec<f64> {
    let n = line.len();
    if n < 3 {
        return stations;
    }
    let d = polyline::stations(line);
    let reach = 3.0 * STATION_SMOOTHING;
    let mut out = Vec::with_capacity(n);
    let mut lo = 0;
    for i in 0..n {
        while d[i] - d[lo] > reach {
            lo += 1;
        }
        // Weighted least squares of s ≈ a + b·(d − dᵢ); the station is a.
        let (mut sw, mut sx, mut sxx, mut sy, mut sxy) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for j in lo..n {
            let x = d[j] - d[i];
            if x > reach {
                break;
            }
            let w = (-0.5 * (x / STATION_SMOOTHING).powi(2)).exp();
            sw += w;
            sx += w * x;
            sxx += w * x * x;
            sy += w * stations[j];
            sxy += w * x * stations[j];
        }
        let det = sw * sxx - sx * sx;
        out.push(if det.abs() > 1e-12 * sw * sw {
            (sxx * sy - sx * sxy) / det
        } else {
            sy / sw
        });
    }
    out
}

/// Moves the first and last height onto `first` and `last`, the change fading out linearly over
/// `LANE_END_EASING` along the line, or over the whole of a shorter one.
fn ease_ends(line: &[Point2], heights: &mut [f64], first: f64, last: f64) {
    let (Some(&h0), Some(&h1)) = (heights.first(), heights.last()) else {
        return;
    };
    let (d0, d1) = (first - h0, last - h1);
    let at = polyline::stations(line);
    let length = at.last().copied().unwrap_or(0.0);
    let reach = LANE_END_EASING.min(length);
    let weight = |d: f64| {
        if reach <= 0.0 {
            return 1.0;
        }
        (1.0 - d / reach).clamp(0.0, 1.0)
    };
    for (h, s) in heights.iter_mut().zip(at) {
        *h += d0 * weight(s) + d1 * weight(length - s);
    }
    // Exactly, whatever the rounding above.
    let n = heights.len();
    heights[0] = first;
    if n > 1 {
        heights[n - 1] = last;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bend_after_a_repeated_point_is_kept() {
        let p = |x, y| Point2::new(x, y);
        let line = [p(0.0, 0.0), p(1.0, 0.0), p(1.0, 0.0), p(1.0, 1.0)];
        // Heights on one straight grade: only the shape needs points.
        let heights = [0.0, 1.0, 1.0, 2.0];
        let keep = needed(&line, &heights);
        let kept: Vec<Point2> = keep.iter().map(|&k| line[k]).collect();
        assert!((polyline::length(&kept) - 2.0).abs() < 1e-12, "{kept:?}");
    }

    #[test]
    fn straight_runs_lose_the_points_their_heights_do_not_need() {
        let line: Vec<Point2> = (0..=10).map(|k| Point2::new(k as f64, 0.0)).collect();
        let heights: Vec<f64> = (0..=10).map(|k| 0.05 * k as f64).collect();
        assert_eq!(needed(&line, &heights), vec![0, 10]);
    }
}
