//! OpenDRIVE's view of a roadgen network, built once before writing:
//! - a `road` per road segment, its reference line the Seg_Axis, right lanes (negative ids) the
//!   forward L_Lanes and left lanes the backward ones (`rule="RHT"`; under left-hand traffic,
//!   `rule="LHT"`, the other way round, as the standard has it), a `laneOffset` where
//!   the divider is not on the axis (one-way roads, uneven lane counts), the lane widths following
//!   the Link boundaries where those are not the plain offset of the axis ([`crate::borders`]),
//!   the elevation as a reader sees our profile ([`crate::profile`]);
//! - a `junction` per Intersection, a connecting road per I_Lane: its reference line the I_Lane's
//!   Bezier, started and ended on the lane centres the incoming and outgoing roads' records give
//!   (so linked lanes meet to float precision), one lane centred on it travelling along it (`-1`,
//!   or `1` under left-hand traffic; `laneOffset` = half its width, widths eased from the incoming
//!   to the outgoing lane's);
//! - priorities from the I_Lane conflicts, the 1.8 `boundary` around each junction, and a
//!   `junctionGroup` per roundabout.

use crate::borders;
use crate::geometry::{self, ParamPoly3};
use crate::junction;
use crate::plan::ReferenceLine;
use crate::profile::{self, Poly3};
use crate::signals::{self, Controller, Signal};
use crate::types::{Connecting, Contact, OdrJunction, OdrRoad};
use rayon::prelude::*;
use roadgen_ir::{ILane, Lane, Network, Point2, Road};

/// Largest distance between a Seg_Axis and its records (metres). The limit is 5 cm; lane
/// borders add the records' heading error times the lane offset, so the axis gets less.
pub const REFERENCE_LINE_TOLERANCE: f64 = 0.02;

/// The profile is sampled this often along the reference line for its elevation records (metres).
const ELEVATION_SAMPLING: f64 = 1.0;

pub struct OdrNet<'a> {
    pub roads: Vec<OdrRoad<'a>>,
    pub connecting: Vec<Connecting>,
    pub junctions: Vec<OdrJunction<'a>>,
    /// Junction ids of each roundabout, for `junctionGroup type="roundabout"`.
    pub roundabouts: Vec<Vec<usize>>,
    pub signals: Vec<Signal>,
    pub controllers: Vec<Controller>,
}

impl<'a> OdrNet<'a> {
    pub fn new(net: &'a Network) -> Self {
        // Fitting the reference lines and lane borders is most of the writer's time; each road
        // on its own, in parallel (rayon keeps the order).
        let mut roads: Vec<OdrRoad> = net.roads.par_iter().map(|r| road(net, r)).collect();
        let mut lane_place: roadgen_ir::IdVec<roadgen_ir::Lane, _> =
            roadgen_ir::IdVec::filled((0usize, 0i32), net.lanes.len());
        for (i, r) in roads.iter().enumerate() {
            for (k, l) in r.right.iter().enumerate() {
                lane_place[l.id] = (i, -(k as i32 + 1));
            }
            for (k, l) in r.left.iter().enumerate() {
                lane_place[l.id] = (i, k as i32 + 1);
            }
        }
        let connecting: Vec<Connecting> = net
            .ilanes
            .par_iter()
            .enumerate()
            .map(|(k, il)| connecting_road(net, &roads, &lane_place, roads.len() + k, il))
            .collect();
        let mut junctions = junction::junctions(net, &roads, &connecting);
        // An Intersection no connecting road crosses (two one-way roads that both end at a
        // node, say) joins nothing: readers warn of such a junction (libOpenDRIVE: "0
        // connections"), so it is not written, and its roads end there without a link.
        let mut joins = vec![true; net.intersections.len()];
        for j in &junctions {
            joins[j.id] = !j.connecting.is_empty();
        }
        junctions.retain(|j| joins[j.id]);
        for r in &mut roads {
            r.predecessor = r.predecessor.filter(|&j| joins[j]);
            r.successor = r.successor.filter(|&j| joins[j]);
        }
        let (signals, controllers) = signals::signals(net, &roads);
        let mut roundabouts = junction::roundabouts(net);
        for group in &mut roundabouts {
            group.retain(|&j| joins[j]);
        }
        roundabouts.retain(|g| g.len() > 1);
        Self {
            signals,
            controllers,
            roundabouts,
            roads,
            connecting,
            junctions,
        }
    }
}

fn road<'a>(net: &'a Network, r: &'a Road) -> OdrRoad<'a> {
    let line = ReferenceLine::fit(&r.seg_axis, REFERENCE_LINE_TOLERANCE, cut_tangents(net, r));
    // Right lanes (forward under right-hand traffic, backward under left-hand, as the `rule`
    // says) from the centre out, then the left ones. By direction, not by Link: the lanes of a
    // one-way road span both of its Links.
    let rht = net.driving_side == roadgen_ir::DrivingSide::Right;
    let lanes: Vec<&Lane> = [r.left_link, r.right_link]
        .iter()
        .flat_map(|l| net.links[*l].lanes.iter())
        .map(|id| &net.lanes[*id])
        .collect();
    let mut right: Vec<&Lane> = lanes.iter().copied().filter(|l| l.forward == rht).collect();
    right.sort_by(|a, b| b.offset.total_cmp(&a.offset));
    let mut left: Vec<&Lane> = lanes.iter().copied().filter(|l| l.forward != rht).collect();
    left.sort_by(|a, b| a.offset.total_cmp(&b.offset));
    let boundary = |link: roadgen_ir::LinkId| {
        borders::road_coordinates(&line, &net.links[link].boundary, r.attrs.width / 2.0)
    };
    let (right_b, left_b) = (boundary(r.right_link), boundary(r.left_link));
    let min = borders::MIN_WIDTH;
    let total = |lanes: &[&Lane]| lanes.iter().map(|l| l.width).sum::<f64>();
    let (rt, lt) = (total(&right), total(&left));
    // The lane offset: the divider of a two-way road (constant), or the far edge of a one-way
    // one (following that Link's boundary); each side's lanes are as wide as from it to their
    // boundary.
    let (lane_offset, right_width, left_width) = match (right.first(), left.first()) {
        (Some(l), Some(_)) => {
            let d = vec![Poly3::constant(0.0, l.offset + l.width / 2.0)];
            let rw = borders::width_from(&d, &right_b, &[], -1.0, min, rt);
            let lw = borders::width_from(&d, &left_b, &[], 1.0, min, lt);
            (d, rw, lw)
        }
        (Some(l), None) => {
            let d = l.offset + l.width / 2.0;
            let lo = borders::fit(left_b.iter().copied(), f64::NEG_INFINITY, d);
            let rw = borders::width_from(&lo, &right_b, &left_b, -1.0, min, rt);
            (lo, rw, Vec::new())
        }
        (None, Some(l)) => {
            let d = l.offset - l.width / 2.0;
            let lo = borders::fit(right_b.iter().copied(), f64::NEG_INFINITY, d);
            let lw = borders::width_from(&lo, &left_b, &right_b, 1.0, min, lt);
            (lo, Vec::new(), lw)
        }
        (None, None) => (vec![Poly3::constant(0.0, 0.0)], Vec::new(), Vec::new()),
    };
    let elevation = match &r.profile {
        Some(p) => {
            // What a reader sees: at each s, our profile's height where the reference line is;
            // sampled evenly and at the profile's own stations (where its grade may change).
            let n = (line.length / ELEVATION_SAMPLING).ceil().max(1.0) as usize;
            let mut at: Vec<f64> = (0..=n).map(|k| line.length * k as f64 / n as f64).collect();
            at.extend(
                (0..p.heights.len()).map(|k| line.s_at(p.s0 + k as f64 * p.step - r.cut_start)),
            );
            at.sort_by(f64::total_cmp);
            let mut hint = 0;
            let stations: Vec<(f64, f64)> = at
                .into_iter()
                .map(|s| {
                    // The reference line is within centimetres of the polyline.
                    let (u, piece) = line.project_near(line.pose(s).0, hint, 0.5);
                    hint = piece;
                    (s, p.height_at(r.cut_start + u))
                })
                .collect();
            profile::elevation(&stations)
        }
        None => vec![Poly3::constant(0.0, 0.0)],
    };
    OdrRoad {
        road: r,
        side: net.driving_side,
        line,
        lane_offset,
        right,
        left,
        right_width,
        left_width,
        elevation,
        predecessor: r.start.map(|j| j.index()),
        successor: r.end.map(|j| j.index()),
    }
}

/// The road's direction square to its two cut lines (from the Links' cut points, which the
/// Intersections share), so lane borders end on the cut lines.
fn cut_tangents(net: &Network, r: &Road) -> Option<(Point2, Point2)> {
    let (left, right) = (
        &net.links[r.left_link].boundary,
        &net.links[r.right_link].boundary,
    );
    let square = |l: Point2, rt: Point2| {
        let (dx, dy) = (l.x - rt.x, l.y - rt.y);
        let len = dx.hypot(dy);
        // Rotating the right-to-left normal a quarter turn clockwise gives the direction.
        (len > 1e-6).then(|| Point2::new(dy / len, -dx / len))
    };
    Some((
        square(*left.first()?, *right.first()?)?,
        square(*left.last()?, *right.last()?)?,
    ))
}

impl OdrRoad<'_> {
    /// A lane's share of its side's width (by its nominal width), and the shares of the lanes
    /// between it and the centre.
    fn shares(&self, lane: i32) -> (f64, f64) {
        let lanes = if lane < 0 { &self.right } else { &self.left };
        let total: f64 = lanes.iter().map(|l| l.width).sum();
        let k = lane.unsigned_abs() as usize - 1;
        let inner: f64 = lanes[..k].iter().map(|l| l.width).sum();
        (lanes[k].width / total, inner / total)
    }

    /// A lane's width records: its share of its side's.
    pub fn lane_width(&self, lane: i32) -> Vec<Poly3> {
        let (share, _) = self.shares(lane);
        let side = if lane < 0 {
            &self.right_width
        } else {
            &self.left_width
        };
        side.iter()
            .map(|p| Poly3 {
                s: p.s,
                a: p.a * share,
                b: p.b * share,
                c: p.c * share,
                d: p.d * share,
            })
            .collect()
    }

    /// t of a lane's centre at `s`, from the records as written.
    pub fn lane_centre_t(&self, lane: i32, s: f64) -> f64 {
        let (share, inner) = self.shares(lane);
        let (side, sign) = if lane < 0 {
            (&self.right_width, -1.0)
        } else {
            (&self.left_width, 1.0)
        };
        borders::at(&self.lane_offset, s) + sign * (inner + share / 2.0) * borders::at(side, s)
    }

    /// A lane's width at `s`.
    pub fn lane_width_at(&self, lane: i32, s: f64) -> f64 {
        let side = if lane < 0 {
            &self.right_width
        } else {
            &self.left_width
        };
        self.shares(lane).0 * borders::at(side, s)
    }

    /// The road's s at its start or end.
    pub fn end_s(&self, at_end: bool) -> f64 {
        if at_end { self.line.length } else { 0.0 }
    }

    /// A lane's centre and its direction of travel where it meets a junction.
    fn lane_end(&self, lane: i32, at_end: bool) -> (Point2, f64) {
        let s = self.end_s(at_end);
        let (_, hdg) = self.line.pose(s);
        let travel = if (lane < 0) == self.right_forward() {
            hdg
        } else {
            hdg + std::f64::consts::PI
        };
        (self.line.point(s, self.lane_centre_t(lane, s)), travel)
    }

    /// Whether the right lanes travel along s (right-hand traffic) or the left ones do.
    pub fn right_forward(&self) -> bool {
        self.side == roadgen_ir::DrivingSide::Right
    }

    pub fn lane_count(&self) -> (i32, i32) {
        (self.right.len() as i32, self.left.len() as i32)
    }
}

fn connecting_road<'a>(
    net: &'a Network,
    roads: &[OdrRoad],
    lane_place: &roadgen_ir::IdVec<Lane, (usize, i32)>,
    id: usize,
    il: &'a ILane,
) -> Connecting {
    let (lf, lt) = (&net.lanes[il.from], &net.lanes[il.to]);
    let (rf, nf) = lane_place[il.from];
    let (rt, nt) = lane_place[il.to];
    // A forward lane leaves its road at the road's end and enters one at its start.
    let from = Contact {
        road: rf,
        at_end: lf.forward,
        lane: nf,
    };
    let to = Contact {
        road: rt,
        at_end: !lt.forward,
        lane: nt,
    };
    let (p0, h0) = roads[rf].lane_end(nf, from.at_end);
    let (p3, h3) = roads[rt].lane_end(nt, to.at_end);
    // Keep the I_Lane's handle lengths: its shape, on the ends the records give.
    let c = &il.control;
    let chord = p0.distance(p3);
    let handle = |d: f64| if d > 1e-3 { d } else { chord / 3.0 };
    let (k0, k1) = (handle(c[0].distance(c[1])), handle(c[2].distance(c[3])));
    let control = [
        p0,
        Point2::new(p0.x + k0 * h0.cos(), p0.y + k0 * h0.sin()),
        Point2::new(p3.x - k1 * h3.cos(), p3.y - k1 * h3.sin()),
        p3,
    ];
    let record: ParamPoly3 = geometry::bezier(0.0, &control);
    let intersection = &net.intersections[il.intersection];
    let speed = |l: &Lane| l.speed_kmh;
    Connecting {
        id,
        side: net.driving_side,
        junction: intersection.id.index(),
        line: ReferenceLine::single(record),
        width: (
            roads[rf].lane_width_at(nf, roads[rf].end_s(from.at_end)),
            roads[rt].lane_width_at(nt, roads[rt].end_s(to.at_end)),
        ),
        height: intersection.height.unwrap_or(0.0),
        from,
        to,
        speed_kmh: speed(lf).min(speed(lt)),
        allowed: il.allowed,
    }
}

impl Connecting {
    /// Its one lane: `-1` (a right lane) under right-hand traffic, `1` under left-hand, so that
    /// it travels along the reference line either way.
    pub fn lane_id(&self) -> i32 {
        match self.side {
            roadgen_ir::DrivingSide::Right => -1,
            roadgen_ir::DrivingSide::Left => 1,
        }
    }

    /// Half the lane's width towards the lane's side: its centre on the reference line.
    pub fn lane_offset(&self) -> Poly3 {
        let mut p = self.lane_width();
        let k = -f64::from(self.lane_id()) / 2.0;
        p.a *= k;
        p.b *= k;
        p.c *= k;
        p.d *= k;
        p
    }

    pub fn lane_width(&self) -> Poly3 {
        Poly3::ease(0.0, self.width.0, self.width.1, self.line.length)
    }
}
