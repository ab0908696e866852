//! How closely an `.xodr` reproduces the network it was written from, read back from the file and
//! evaluated as readers do.

use roadgen::geometry::{offset, polyline};
use roadgen_ir::{Network, Point2};
use roadgen_opendrive::read_back::{ReadRoad, roads};

/// Sampling step along the reference lines (metres).
const STEP: f64 = 0.25;
/// A Link boundary further than this from the exact offset of its Seg_Axis was cut back by the
/// `clearance` pass (or ends at a crossing of its cut lines): the Douglas–Peucker tolerance, and a
/// little.
const CUT_LINK: f64 = 0.051;

#[derive(Debug, Default)]
pub struct Fidelity {
    pub roads: usize,
    pub connecting_roads: usize,
    /// Largest distance between the reference line and the Seg_Axis, both ways.
    pub reference_line: f64,
    /// Largest distance between the outer lane borders and the Link boundaries, both ways.
    pub lane_borders: f64,
    /// Links cut back by `clearance` or narrowed in a bend (their boundary is not the plain offset
    /// of the Seg_Axis): counted, measured like the others.
    pub cut_links: usize,
    /// Largest |xodr elevation − our profile| along the roads.
    pub elevation: f64,
    /// Largest distance between a connecting road's lane centre and the lane it joins, at both
    /// ends, and the largest height step there.
    pub link_gap: f64,
    pub link_step: f64,
    pub worst_road: String,
    /// The same over the Links that are neither cut back nor on a road bending tighter than half
    /// its width (where lanes, as offsets of the reference line, fold).
    pub lane_borders_regular: f64,
    /// Links whose border is further than 10 cm from the lane border, with examples.
    pub far_links: usize,
    pub far_examples: Vec<String>,
    pub elevation_worst: String,
    /// Road ends where lanes enter a signalised Intersection, and the dynamic signals on the
    /// stop line beside them valid for exactly those lanes; signals found anywhere else.
    pub signalised_entries: usize,
    pub signals_in_place: usize,
    pub stray_signals: usize,
}

fn samples(length: f64) -> Vec<f64> {
    let n = (length / STEP).ceil().max(1.0) as usize;
    (0..=n).map(|k| length * k as f64 / n as f64).collect()
}

/// The samples and the starts of the lane offset and width records between them: a notch a
/// cut-back Link has is a record a few millimetres long, which the samples alone would step over.
fn with_record_starts(samples: &[f64], x: &ReadRoad) -> Vec<f64> {
    let starts = x.lane_offset.iter().chain(x.widths.values().flatten());
    let mut s: Vec<f64> = samples.to_vec();
    s.extend(starts.map(|p| p.s).filter(|v| (0.0..x.length).contains(v)));
    s.sort_by(f64::total_cmp);
    s.dedup();
    s
}

/// Largest distance from `a`'s points to polyline `b` and from `b`'s points to polyline `a`.
fn hausdorff(a: &[Point2], b: &[Point2]) -> f64 {
    let one = |p: &[Point2], q: &[Point2]| {
        p.iter()
            .map(|x| polyline::distance_to(q, *x))
            .fold(0.0, f64::max)
    };
    one(a, b).max(one(b, a))
}

pub fn measure(net: &Network, xml: &str) -> Fidelity {
    let read = roads(xml).expect("our xodr reads back");
    let mut f = Fidelity::default();
    let index: std::collections::HashMap<&str, &ReadRoad> =
        read.iter().map(|r| (r.id.as_str(), r)).collect();
    let by_id = |id: usize| -> &ReadRoad { index[id.to_string().as_str()] };
    let mut worst = 0.0;
    for x in read.iter().filter(|r| r.junction == "-1") {
        f.roads += 1;
        let road = &net.roads[x.id.parse::<usize>().unwrap()];
        let s = samples(x.length);
        let line: Vec<Point2> = s.iter().map(|&s| x.pose(s).0).collect();
        let d = hausdorff(&line, &road.seg_axis);
        f.reference_line = f.reference_line.max(d);
        for (link, right) in [(road.right_link, true), (road.left_link, false)] {
            let link = &net.links[link];
            let half = road.attrs.width / 2.0;
            let exact: Vec<Point2> =
                offset::offset(&road.seg_axis, if right { -half } else { half })
                    .into_iter()
                    .map(|o| o.p)
                    .collect();
            let cut = link
                .boundary
                .iter()
                .any(|p| polyline::distance_to(&exact, *p) > CUT_LINK);
            if cut {
                f.cut_links += 1;
            }
            let border: Vec<Point2> = with_record_starts(&s, x)
                .iter()
                .map(|&s| x.point(s, x.border_t(s, right)))
                .collect();
            let d = hausdorff(&border, &link.boundary);
            if d > worst {
                worst = d;
                f.worst_road = format!("road {} (way {})", x.id, road.way_id);
            }
            f.lane_borders = f.lane_borders.max(d);
            let tight = tightest(&road.seg_axis);
            if !cut && tight >= road.attrs.width / 2.0 {
                f.lane_borders_regular = f.lane_borders_regular.max(d);
            }
            if d > 0.1 {
                f.far_links += 1;
                f.far_examples.push(format!(
                    "way {} {d:.3} m (half width {:.2}, tightest bend {tight:.2}{})",
                    road.way_id,
                    road.attrs.width / 2.0,
                    if cut { ", cut back" } else { "" }
                ));
            }
        }
        check_signals(net, road, x, &mut f);
        if let Some(p) = &road.profile {
            for (&s, q) in s.iter().zip(&line) {
                let u = polyline::project(&road.seg_axis, *q).0;
                let h = p.height_at(road.cut_start + u);
                let e = (x.z(s) - h).abs();
                if e > f.elevation {
                    f.elevation = e;
                    f.elevation_worst = format!(
                        "way {} s {s:.2} of {:.2}, xodr {:.3} profile {h:.3}",
                        road.way_id,
                        x.length,
                        x.z(s)
                    );
                }
            }
        }
    }
    for (k, il) in net.ilanes.iter().enumerate() {
        f.connecting_roads += 1;
        let c = by_id(net.roads.len() + k);
        for (lane, at_start) in [(il.from, true), (il.to, false)] {
            let l = &net.lanes[lane];
            let r = by_id(l.road.index());
            // The end of the lane at this junction, in the road's s.
            let leaves_at_end = l.forward == at_start;
            let s_road = if leaves_at_end { r.length } else { 0.0 };
            let number = lane_number(r, l.offset, s_road);
            let p_road = r.point(s_road, r.lane_centre_t(s_road, number));
            let s_conn = if at_start { 0.0 } else { c.length };
            // The connecting road's one lane travels along it: a right lane under right-hand
            // traffic, a left one under left-hand.
            let own = match net.driving_side {
                roadgen_ir::DrivingSide::Right => -1,
                roadgen_ir::DrivingSide::Left => 1,
            };
            let p_conn = c.point(s_conn, c.lane_centre_t(s_conn, own));
            f.link_gap = f.link_gap.max(p_road.distance(p_conn));
            f.link_step = f.link_step.max((r.z(s_road) - c.z(s_conn)).abs());
        }
    }
    f
}

/// Each end of `road` where its lanes enter a signalised Intersection wants one dynamic signal at
/// that end, beside the outermost entering lane, valid for all of them.
fn check_signals(net: &Network, road: &roadgen_ir::Road, x: &ReadRoad, f: &mut Fidelity) {
    let signalised = |i: Option<roadgen_ir::IntersectionId>| {
        i.is_some_and(|i| net.intersections[i].traffic_signals)
    };
    let lanes = |right: bool| x.widths.keys().filter(|id| (**id < 0) == right).count() as i32;
    let mut placed = 0;
    // The lanes travelling along s (the right ones under right-hand traffic) enter at the end.
    let rht = net.driving_side == roadgen_ir::DrivingSide::Right;
    for (at_end, right) in [(true, rht), (false, !rht)] {
        let n = lanes(right);
        if n == 0 || !signalised(if at_end { road.end } else { road.start }) {
            continue;
        }
        f.signalised_entries += 1;
        let s = if at_end { x.length } else { 0.0 };
        let want = if right { (-n, -1) } else { (1, n) };
        let found = x.signals.iter().filter(|g| {
            g.dynamic
                && g.orientation == if at_end { "+" } else { "-" }
                && (g.s - s).abs() < 1e-6
                && (g.t - x.border_t(s, right)).abs() < 1e-6
                && g.lanes == Some(want)
        });
        if found.count() == 1 {
            f.signals_in_place += 1;
            placed += 1;
        }
    }
    // Static signals are stop and give-way signs, measured by `check_signs`.
    f.stray_signals += x.signals.iter().filter(|g| g.dynamic).count() - placed;
}

/// The xodr lane whose centre is at `offset` (our lane's offset from the axis).
fn lane_number(r: &ReadRoad, offset: f64, s: f64) -> i32 {
    *r.widths
        .keys()
        .min_by(|a, b| {
            let d = |id: i32| (r.lane_centre_t(s, id) - offset).abs();
            d(**a).total_cmp(&d(**b))
        })
        .expect("lanes")
}

/// The tightest bend of a Seg_Axis away from its cut points (the pieces the cuts leave can be
/// a few millimetres long, which says nothing about the bend).
fn tightest(axis: &[Point2]) -> f64 {
    if axis.len() > 3 {
        roadgen::geometry::smooth::tightest_bend(&axis[1..axis.len() - 1])
    } else {
        f64::INFINITY
    }
}
