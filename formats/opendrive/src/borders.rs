//! Lane borders that follow the Link boundaries. Each boundary (cut into pieces of at most
//! a metre) is located in the road's own coordinates (s along the reference line as
//! readers evaluate it, t across it), and the lane offset and the lane widths are fitted to those
//! as cubic records. Where the `clearance` stage cut a Link back, or a bend's inner kerb lost its
//! loop, the lanes narrow with the Link instead of running over its edge.

use crate::plan::ReferenceLine;
use crate::profile::{Poly3, cubic_pieces};
use roadgen_ir::Point2;

/// How far fitted borders may stray from the Link boundaries (metres).
pub const BORDER_TOLERANCE: f64 = 0.02;
/// Boundary pieces are sampled at least this often (metres), and more often where that leaves
/// more than this much of s between samples (the inside of a bend, where s runs faster than the
/// kerb).
const SAMPLE_SPACING: f64 = 1.0;
/// Halvings of a boundary piece at most, for that.
const MAX_HALVINGS: u32 = 5;
/// Boundaries this close to the nominal width everywhere (metres) get the nominal width: that is
/// the Links' own Douglas–Peucker tolerance, so the difference says nothing about the road.
pub const NOMINAL_SLACK: f64 = 0.05;
/// Lanes never get narrower than this (metres): a zero width would make OpenDRIVE lanes vanish.
pub const MIN_WIDTH: f64 = 0.05;

/// Evaluates a chain of records at `s` (the last one starting at or before it); no records is 0,
/// as OpenDRIVE reads an absent `laneOffset` or `elevation`.
pub fn at(records: &[Poly3], s: f64) -> f64 {
    if records.is_empty() {
        return 0.0;
    }
    let k = records.partition_point(|p| p.s <= s).saturating_sub(1);
    records[k].at(s)
}

/// (s, t) of the boundary's points, sorted by s. `half_width` bounds how far the boundary is from
/// the line (for the nearby search: boundary points follow each other along the road).
pub fn road_coordinates(
    line: &ReferenceLine,
    boundary: &[Point2],
    half_width: f64,
) -> Vec<(f64, f64)> {
    let hint = std::cell::Cell::new(0usize);
    let locate = |b: Point2| {
        let (u, piece) = line.project_near(b, hint.get(), half_width + 1.0);
        hint.set(piece);
        locate_from(line, b, u)
    };
    let lerp =
        |a: Point2, b: Point2, f: f64| Point2::new(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y));
    let mut out = Vec::new();
    for w in boundary.windows(2) {
        let n = (w[0].distance(w[1]) / SAMPLE_SPACING).ceil().max(1.0) as usize;
        for k in 0..n {
            let (a, b) = (
                lerp(w[0], w[1], k as f64 / n as f64),
                lerp(w[0], w[1], (k + 1) as f64 / n as f64),
            );
            sample(&locate, a, b, locate(a), locate(b), MAX_HALVINGS, &mut out);
        }
    }
    if let Some(&last) = boundary.last() {
        out.push(locate(last));
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// Pushes the piece `a`–`b` (located at `la`, `lb`) without its end, halved while its two ends
/// are further apart in s than the sample spacing.
fn sample(
    locate: &dyn Fn(Point2) -> (f64, f64),
    a: Point2,
    b: Point2,
    la: (f64, f64),
    lb: (f64, f64),
    halvings: u32,
    out: &mut Vec<(f64, f64)>,
) {
    if halvings == 0 || (lb.0 - la.0).abs() <= SAMPLE_SPACING {
        out.push(la);
        return;
    }
    let m = Point2::new((a.x + b.x) / 2.0, (a.y + b.y) / 2.0);
    let lm = locate(m);
    sample(locate, a, m, la, lm, halvings - 1, out);
    sample(locate, m, b, lm, lb, halvings - 1, out);
}

/// A point in road coordinates: from its nearest point `u` on our polyline, the reader's s
/// refined until the offset is square to the reference line.
fn locate_from(line: &ReferenceLine, b: Point2, u: f64) -> (f64, f64) {
    let mut s = line.s_at(u);
    for _ in 0..6 {
        let (p, h) = line.pose(s);
        let ds = (b.x - p.x) * h.cos() + (b.y - p.y) * h.sin();
        let next = (s + ds).clamp(0.0, line.length);
        let done = (next - s).abs() < 1e-7;
        s = next;
        if done {
            break;
        }
    }
    let (p, h) = line.pose(s);
    (s, -(b.x - p.x) * h.sin() + (b.y - p.y) * h.cos())
}

/// Records for a width (or offset) measured at `samples`, never under `min`: the `nominal` value
/// where every sample is within [`NOMINAL_SLACK`] of it (the Link is the plain offset of its
/// Seg_Axis), else cubic pieces through them.
pub fn fit(samples: impl IntoIterator<Item = (f64, f64)>, min: f64, nominal: f64) -> Vec<Poly3> {
    let st: Vec<(f64, f64)> = samples.into_iter().map(|(s, v)| (s, v.max(min))).collect();
    if st.iter().all(|(_, v)| (v - nominal).abs() <= NOMINAL_SLACK) {
        return vec![Poly3::constant(0.0, nominal)];
    }
    cubic_pieces(&st, BORDER_TOLERANCE)
}

/// The width between an offset line (`offset` records) and a boundary given as (s, t) samples, on
/// its `outward` side (−1 right, +1 left): sampled at the boundary's samples and at the s of
/// `also` (the offset line's own samples: where it steps, the width must step with it), the
/// boundary's t taken linearly between its samples there.
pub fn width_from(
    offset: &[Poly3],
    boundary: &[(f64, f64)],
    also: &[(f64, f64)],
    outward: f64,
    min: f64,
    nominal: f64,
) -> Vec<Poly3> {
    let mut sorted = boundary.to_vec();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let t_at = |s: f64| {
        let k = sorted.partition_point(|p| p.0 < s);
        match (k.checked_sub(1).map(|j| sorted[j]), sorted.get(k)) {
            (Some(a), Some(b)) if b.0 > a.0 => a.1 + (b.1 - a.1) * (s - a.0) / (b.0 - a.0),
            (_, Some(b)) => b.1,
            (Some(a), None) => a.1,
            (None, None) => 0.0,
        }
    };
    let mut samples: Vec<(f64, f64)> = boundary.to_vec();
    samples.extend(also.iter().map(|&(s, _)| (s, t_at(s))));
    samples.sort_by(|a, b| a.0.total_cmp(&b.0));
    samples.dedup_by(|b, a| (b.0 - a.0).abs() < 1e-9);
    fit(
        samples
            .into_iter()
            .map(|(s, t)| (s, outward * (t - at(offset, s)))),
        min,
        nominal,
    )
}
