//! Traffic lights: a dynamic signal where a road's lanes enter a signalised Intersection (OSM's
//! `highway=traffic_signals` on one of its nodes), beside the road's outer edge on the stop line,
//! valid for the lanes that enter there; and one `controller` per such junction grouping them,
//! which the junction references (what netconvert, CARLA and esmini group a junction's lights by).
//!
//! OSM does not say which lights show what when, so every light of a junction is in its one
//! controller; phases are left to the simulator (netconvert builds its own programme).
//!
//! Stop and give-way signs are static signals in the same place, where an approach without
//! lights has one ([`roadgen_ir::Road::sign_at_end`]): the German catalogue's 206 (stop) and 205
//! (give way), the codes OpenDRIVE readers (CARLA, esmini, netconvert) know whatever the
//! country; `country="DE"` names that catalogue.

use crate::borders;
use crate::types::OdrRoad;
use roadgen_ir::Network;

/// The catalogue code readers know for a vehicle traffic light (three lights, no arrows): the
/// German catalogue's 1000001 with subtype −1, which OpenDRIVE tools read whatever the country.
pub const TRAFFIC_LIGHT_TYPE: &str = "1000001";
/// Mounting of the light (metres): its lower edge above the road, its size.
pub const Z_OFFSET: f64 = 2.5;
pub const HEIGHT: f64 = 0.9;
pub const WIDTH: f64 = 0.3;
/// Catalogue codes of the stop and give-way signs, their lower edge and size (metres).
pub const STOP_TYPE: &str = "206";
pub const GIVE_WAY_TYPE: &str = "205";
pub const SIGN_Z_OFFSET: f64 = 1.5;
pub const SIGN_SIZE: f64 = 0.9;

/// What a signal is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SignalKind {
    TrafficLight,
    Sign(roadgen_ir::PrioritySign),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Signal {
    /// A number, unique among the file's signals: OpenDRIVE types ids as strings, but
    /// CommonRoad, RoadRunner and most readers parse signal and controller ids as integers.
    pub id: usize,
    /// Index into the network's roads (`OdrNet::roads`, = the xodr road id).
    pub road: usize,
    pub s: f64,
    pub t: f64,
    /// `+` for traffic along the reference line (right lanes, at the road's end), `-` against it.
    pub forward: bool,
    /// The lanes it is valid for, from the centre out (`fromLane` ≤ `toLane` as ids go).
    pub lanes: (i32, i32),
    pub kind: SignalKind,
}

pub struct Controller {
    /// The junction (= Intersection) id.
    pub junction: usize,
    /// Indices into the signals.
    pub signals: Vec<usize>,
}

/// The signals of all roads, in road order, and a controller per signalised junction in
/// junction order.
pub fn signals(net: &Network, roads: &[OdrRoad]) -> (Vec<Signal>, Vec<Controller>) {
    let signalised = |i: Option<usize>| {
        i.map(roadgen_ir::IntersectionId::new)
            .filter(|i| net.intersections[*i].traffic_signals)
    };
    let mut out = Vec::new();
    let mut per_junction: roadgen_ir::IdVec<roadgen_ir::Intersection, _> =
        roadgen_ir::IdVec::filled(Vec::new(), net.intersections.len());
    for (k, r) in roads.iter().enumerate() {
        // The lanes travelling along s enter the junction at the road's end, the others at its
        // start; the signal stands at the kerb beside them (right lanes travel along s under
        // right-hand traffic, left lanes under left-hand).
        let ends = [(r.successor, true), (r.predecessor, false)];
        for (junction, at_end) in ends {
            let Some(j) = junction else { continue };
            let kind = if signalised(Some(j)).is_some() {
                SignalKind::TrafficLight
            } else if let Some(sign) = r.road.sign_at(at_end) {
                SignalKind::Sign(sign.kind)
            } else {
                continue;
            };
            let on_right = at_end == r.right_forward();
            let lanes = if on_right {
                r.right.len()
            } else {
                r.left.len()
            };
            if lanes == 0 {
                continue;
            }
            let s = r.end_s(at_end);
            let offset = borders::at(&r.lane_offset, s);
            let (t, ids) = if on_right {
                (
                    offset - borders::at(&r.right_width, s),
                    (-(lanes as i32), -1),
                )
            } else {
                (offset + borders::at(&r.left_width, s), (1, lanes as i32))
            };
            if kind == SignalKind::TrafficLight {
                per_junction[roadgen_ir::IntersectionId::new(j)].push(out.len());
            }
            out.push(Signal {
                id: out.len(),
                road: k,
                s,
                t,
                forward: at_end,
                lanes: ids,
                kind,
            });
        }
    }
    let controllers = per_junction
        .into_iter()
        .enumerate()
        .filter(|(_, s)| !s.is_empty())
        .map(|(junction, signals)| Controller { junction, signals })
        .collect();
    (out, controllers)
}
