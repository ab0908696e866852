//! Road markings as thin strips a little above the surface: edge lines and the centre line
//! solid, lines between lanes of one direction broken, but solid beside a lane for other road
//! users (a bus lane); and tram rails, a pair along each lane trams use. Along the Links only
//! (not through Intersections), at the profile's heights.

use super::mesh::at;
use roadgen_ir::{Network, Point2, Road, TriMesh};

/// Line width, the height above the surface, the inset of edge lines from the outer lane edge,
/// and the broken line's dash and gap (metres).
const WIDTH: f64 = 0.15;
pub(super) const LIFT: f64 = 0.03;
const EDGE_INSET: f64 = 0.25;
const DASH: f64 = 3.0;
const GAP: f64 = 6.0;
/// Marking lines are sampled at least this often, so they follow the profile (metres; the
/// profile's own station spacing, as the road surface is).
const STEP: f64 = 5.0;
const TOLERANCE: f64 = 0.01;
/// Standard gauge between the rails' centres (1435 mm between their inner edges, plus a rail
/// head), and a rail head's width (metres).
const RAIL_CENTRES: f64 = 1.435 + 0.07;
const RAIL_WIDTH: f64 = 0.07;
/// A zebra's bars and the gaps between them (along the crossing), and what its bars leave free
/// at each side of the crossing (metres).
const ZEBRA_BAR: f64 = 0.5;
const ZEBRA_GAP: f64 = 0.5;
const STRIPE_MARGIN: f64 = 0.25;
/// Classes with edge lines, and those with a centre line; residential and service streets
/// get only the lines between lanes of one direction (as they are usually painted).
const EDGE_LINED: &[&str] = &["motorway", "trunk", "primary", "secondary", "tertiary"];
const CENTRE_LINED: &[&str] = &[
    "motorway",
    "trunk",
    "primary",
    "secondary",
    "tertiary",
    "unclassified",
];

pub fn markings(net: &Network, road: &Road) -> TriMesh {
    let mut m = TriMesh::default();
    // The carriageway's lanes (cycle lanes included): nothing is painted on a walkway or verge.
    let lanes: Vec<_> = net
        .lanes
        .iter()
        .filter(|l| l.road == road.id && !l.kind.is_walkway() && !l.kind.is_raised())
        .collect();
    if lanes.is_empty() || road.seg_axis.len() < 2 {
        return m;
    }
    let height = lifted_height(road);
    let mut edges: Vec<f64> = lanes
        .iter()
        .flat_map(|l| [l.offset - l.width / 2.0, l.offset + l.width / 2.0])
        .collect();
    edges.sort_by(f64::total_cmp);
    edges.dedup_by(|a, b| (*a - *b).abs() < 0.05);
    let (lo, hi) = (edges[0], edges[edges.len() - 1]);
    let class = road.attrs.class.trim_end_matches("_link");
    let mut lines: Vec<(f64, bool)> = Vec::new();
    if EDGE_LINED.contains(&class) {
        lines.extend([(lo + EDGE_INSET, true), (hi - EDGE_INSET, true)]);
    }
    for &e in &edges[1..edges.len() - 1] {
        // Solid where the directions meet, broken between lanes of one direction.
        let below = lanes
            .iter()
            .find(|l| (l.offset + l.width / 2.0 - e).abs() < 0.05);
        let above = lanes
            .iter()
            .find(|l| (l.offset - l.width / 2.0 - e).abs() < 0.05);
        let divider = match (below, above) {
            (Some(a), Some(b)) => a.forward != b.forward,
            _ => false,
        };
        let reserved = match (below, above) {
            (Some(a), Some(b)) => a.forward == b.forward && a.allowed != b.allowed,
            _ => false,
        };
        if !divider || CENTRE_LINED.contains(&class) {
            lines.push((e, divider || reserved));
        }
    }
    let axis = sample_axis(&road.seg_axis, &height);
    for (offset, solid) in lines {
        let line = offset_line(&axis, offset);
        let pts: Vec<(Point2, f64)> = line.iter().map(|&(p, s)| (p, height(s))).collect();
        if solid {
            ribbon(&mut m, &pts);
        } else {
            for dash in dashes(&pts) {
                ribbon(&mut m, &dash);
            }
        }
    }
    m
}

/// The rails of the lanes of `road` that trams use: two strips each, a gauge apart, centred on
/// the lane.
pub fn rails(net: &Network, road: &Road) -> TriMesh {
    let mut m = TriMesh::default();
    let tracks: Vec<f64> = net
        .lanes
        .iter()
        .filter(|l| l.road == road.id && l.allowed.contains(roadgen_ir::Mode::Tram))
        .map(|l| l.offset)
        .collect();
    if tracks.is_empty() || road.seg_axis.len() < 2 {
        return m;
    }
    let height = lifted_height(road);
    let axis = sample_axis(&road.seg_axis, &height);
    for centre in tracks {
        for side in [-0.5, 0.5] {
            let line = offset_line(&axis, centre + side * RAIL_CENTRES);
            let pts: Vec<(Point2, f64)> = line.iter().map(|&(p, s)| (p, height(s))).collect();
            strip(&mut m, &pts, RAIL_WIDTH);
        }
    }
    m
}

/// The coloured surface of the cycle lanes of `road`, under its lines.
pub fn cycle_lanes(net: &Network, road: &Road) -> TriMesh {
    let mut m = TriMesh::default();
    let lanes: Vec<(f64, f64)> = net
        .lanes
        .iter()
        .filter(|l| l.road == road.id && l.kind == roadgen_ir::LaneKind::CycleLane)
        .map(|l| (l.offset, l.width))
        .collect();
    if lanes.is_empty() || road.seg_axis.len() < 2 {
        return m;
    }
    let height = lifted_height(road);
    let axis = sample_axis(&road.seg_axis, &height);
    for (centre, width) in lanes {
        let line = offset_line(&axis, centre);
        // Half as high as the lines, so the lines beside it stay on top.
        let pts: Vec<(Point2, f64)> = line
            .iter()
            .map(|&(p, s)| (p, height(s) - LIFT / 2.0))
            .collect();
        strip(&mut m, &pts, width);
    }
    m
}

/// The stripes of the marked crossings of Intersection `x`, flat at its height, over the
/// carriageway between the walkways: a zebra's bars along the traffic, a signalised crossing's
/// two broken lines at its sides; none on an unmarked crossing.
pub fn crossing_stripes(net: &Network, x: &roadgen_ir::Intersection) -> TriMesh {
    let mut m = TriMesh::default();
    let h = x.height.unwrap_or(0.0) + LIFT;
    let on_walkway = |p: Point2| {
        x.raised
            .iter()
            .any(|r| crate::geometry::polygon::contains(r, p))
    };
    for c in net.crossings.iter().filter(|c| c.intersection == x.id) {
        let centre: Vec<(Point2, f64)> = c.centre.iter().map(|&p| (p, h)).collect();
        if centre.len() < 2 {
            continue;
        }
        let across = c.width / 2.0 - STRIPE_MARGIN;
        let bars: Vec<Vec<(Point2, f64)>> = match c.kind {
            roadgen_ir::CrossingKind::Unmarked => continue,
            roadgen_ir::CrossingKind::Zebra => pieces(&centre, ZEBRA_BAR, ZEBRA_GAP)
                .into_iter()
                .filter(|bar| !on_walkway(bar[0].0.lerp(bar[bar.len() - 1].0, 0.5)))
                .collect(),
            roadgen_ir::CrossingKind::Signals => [-across, across]
                .iter()
                .flat_map(|&d| pieces(&offset_line(&centre, d), ZEBRA_BAR, ZEBRA_BAR))
                .filter(|dash| !on_walkway(dash[0].0))
                .collect(),
        };
        let width = match c.kind {
            roadgen_ir::CrossingKind::Zebra => 2.0 * across,
            _ => WIDTH,
        };
        for bar in bars {
            strip(&mut m, &bar, width);
        }
    }
    m
}

/// The pieces `on` long every `on + off` along the points, from the start (a zebra's bars, a
/// line's dashes).
fn pieces(pts: &[(Point2, f64)], on: f64, off: f64) -> Vec<Vec<(Point2, f64)>> {
    let line: Vec<Point2> = pts.iter().map(|(p, _)| *p).collect();
    let h = pts[0].1;
    let length = roadgen_ir::polyline_length(&line);
    let mut out = Vec::new();
    let mut s = off / 2.0;
    while s + on <= length {
        let piece = crate::geometry::polyline::slice(&line, s, s + on);
        if piece.len() >= 2 {
            out.push(piece.into_iter().map(|p| (p, h)).collect());
        }
        s += on + off;
    }
    out
}

/// The rails of the I_Lanes that admit trams through Intersection `x`, flat at its height: the
/// track goes on across the junction where its lanes' rails end at the cut lines.
pub fn intersection_rails(net: &Network, x: &roadgen_ir::Intersection) -> TriMesh {
    let mut m = TriMesh::default();
    let h = x.height.unwrap_or(0.0) + LIFT;
    for il in x.ilanes.iter().map(|id| &net.ilanes[id.index()]) {
        if !il.allowed.contains(roadgen_ir::Mode::Tram) || il.centre.len() < 2 {
            continue;
        }
        let centre: Vec<(Point2, f64)> = il.centre.iter().map(|&p| (p, h)).collect();
        for side in [-0.5, 0.5] {
            strip(
                &mut m,
                &offset_line(&centre, side * RAIL_CENTRES),
                RAIL_WIDTH,
            );
        }
    }
    m
}

/// The height of a marking or rail at station `s` of the road's Seg_Axis: its profile there,
/// lifted off the surface.
fn lifted_height(road: &Road) -> impl Fn(f64) -> f64 + '_ {
    move |s| {
        road.profile
            .as_ref()
            .map_or(0.0, |p| p.height_at(road.cut_start + s))
            + LIFT
    }
}

/// The axis with points added on pieces longer than `STEP` where the profile bends (the line
/// stays within `TOLERANCE` of it), each with its station.
fn sample_axis(axis: &[Point2], height: &dyn Fn(f64) -> f64) -> Vec<(Point2, f64)> {
    let mut out = vec![(axis[0], 0.0)];
    let mut s = 0.0;
    for w in axis.windows(2) {
        let len = w[0].distance(w[1]);
        let n = (len / STEP).ceil().max(1.0) as usize;
        let samples: Vec<(f64, f64)> = (0..=n)
            .map(|k| {
                let sk = s + len * k as f64 / n as f64;
                (sk, height(sk))
            })
            .collect();
        for k in roadgen_ir::samples_to_keep(&samples, TOLERANCE)
            .into_iter()
            .skip(1)
        {
            out.push((w[0].lerp(w[1], k as f64 / n as f64), samples[k].0));
        }
        s += len;
    }
    out
}

/// Points `offset` to the left of the axis (right when negative), each with the axis station it
/// is across from. Miter normals at the vertices.
fn offset_line(axis: &[(Point2, f64)], offset: f64) -> Vec<(Point2, f64)> {
    let mut out = Vec::with_capacity(axis.len());
    for i in 0..axis.len() {
        let (a, b) = (
            axis[i.saturating_sub(1)].0,
            axis[(i + 1).min(axis.len() - 1)].0,
        );
        let t = Point2::new(b.x - a.x, b.y - a.y).unit();
        let n = Point2::new(-t.y, t.x);
        let (p, s) = axis[i];
        out.push((Point2::new(p.x + n.x * offset, p.y + n.y * offset), s));
    }
    out
}

/// The broken line's dashes: `DASH` on, `GAP` off, from the start.
fn dashes(pts: &[(Point2, f64)]) -> Vec<Vec<(Point2, f64)>> {
    let period = DASH + GAP;
    let mut out: Vec<Vec<(Point2, f64)>> = Vec::new();
    let mut current: Vec<(Point2, f64)> = Vec::new();
    let mut s = 0.0;
    for w in pts.windows(2) {
        let ((a, ha), (b, hb)) = (w[0], w[1]);
        let len = a.distance(b);
        if len <= 0.0 {
            continue;
        }
        // Split this piece where the pattern switches.
        let mut cuts = vec![0.0];
        let mut next = (s / period).floor() * period;
        while next < s + len {
            for edge in [next, next + DASH] {
                if edge > s && edge < s + len {
                    cuts.push(edge - s);
                }
            }
            next += period;
        }
        cuts.push(len);
        for c in cuts.windows(2) {
            let mid = s + (c[0] + c[1]) / 2.0;
            let on = mid.rem_euclid(period) < DASH;
            let at = |d: f64| (a.lerp(b, d / len), ha + (hb - ha) * d / len);
            if on {
                if current.is_empty() {
                    current.push(at(c[0]));
                }
                current.push(at(c[1]));
            } else if !current.is_empty() {
                out.push(std::mem::take(&mut current));
            }
        }
        s += len;
    }
    if current.len() > 1 {
        out.push(current);
    }
    out
}

/// A marking line: a strip `WIDTH` wide along the points.
fn ribbon(m: &mut TriMesh, pts: &[(Point2, f64)]) {
    strip(m, pts, WIDTH);
}

/// A strip `width` wide along the points, facing up: two vertices per point (miter normals).
fn strip(m: &mut TriMesh, pts: &[(Point2, f64)], width: f64) {
    let pts: Vec<(Point2, f64)> = pts
        .iter()
        .enumerate()
        .filter(|(i, (p, _))| *i == 0 || pts[i - 1].0.distance(*p) > 1e-6)
        .map(|(_, q)| *q)
        .collect();
    if pts.len() < 2 {
        return;
    }
    let base = m.positions.len() as u32;
    for i in 0..pts.len() {
        let (a, b) = (
            pts[i.saturating_sub(1)].0,
            pts[(i + 1).min(pts.len() - 1)].0,
        );
        let t = Point2::new(b.x - a.x, b.y - a.y).unit();
        let n = Point2::new(-t.y * width / 2.0, t.x * width / 2.0);
        let (p, h) = pts[i];
        m.positions.push(at(Point2::new(p.x - n.x, p.y - n.y), h));
        m.positions.push(at(Point2::new(p.x + n.x, p.y + n.y), h));
    }
    for i in 0..pts.len() as u32 - 1 {
        let (r0, l0, r1, l1) = (
            base + 2 * i,
            base + 2 * i + 1,
            base + 2 * i + 2,
            base + 2 * i + 3,
        );
        m.triangles.extend([[r0, r1, l1], [r0, l1, l0]]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_broken_line_is_three_on_six_off() {
        let pts: Vec<(Point2, f64)> = (0..=20)
            .map(|i| (Point2::new(f64::from(i), 0.0), 0.0))
            .collect();
        let d = dashes(&pts);
        let spans: Vec<(f64, f64)> = d
            .iter()
            .map(|s| (s[0].0.x, s.last().unwrap().0.x))
            .collect();
        assert_eq!(spans, vec![(0.0, 3.0), (9.0, 12.0), (18.0, 20.0)]);
    }
}
