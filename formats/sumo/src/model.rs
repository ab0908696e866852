//! SUMO's view of a roadgen network: one edge per driving direction of each road, one junction per
//! Intersection and per dead end, and at each junction its links (one per I_Lane) in SUMO's index
//! order, with the right-of-way matrices SUMO's `request` rows are made of.

use roadgen_ir::{
    ConflictKind, CrossingId, DrivingSide, IntersectionId, LaneId, MAX_REGULATED_ILANES, Modes,
    Network, Point2, RoadId, Turn, WalkingAreaId,
};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JunctionKind {
    Priority,
    /// A priority junction where some approach has a stop sign: its links stop, then go.
    PriorityStop,
    /// Every approach stops; first come, first go.
    AllWayStop,
    TrafficLight,
    DeadEnd,
    /// Too many links for SUMO's junction logic: no right of way, no request rows.
    Unregulated,
}

impl JunctionKind {
    pub fn sumo_name(self) -> &'static str {
        match self {
            JunctionKind::Priority => "priority",
            JunctionKind::PriorityStop => "priority_stop",
            JunctionKind::AllWayStop => "allway_stop",
            JunctionKind::TrafficLight => "traffic_light",
            JunctionKind::DeadEnd => "dead_end",
            JunctionKind::Unregulated => "unregulated",
        }
    }
}

pub struct Junction {
    pub id: String,
    pub kind: JunctionKind,
    pub pos: Point2,
    /// Outline, first point not repeated.
    pub shape: Vec<Point2>,
    /// Lanes of normal edges ending here, in SUMO's order (edges clockwise, lanes right to left).
    pub inc_lanes: Vec<LaneId>,
    /// In link index order: one per I_Lane, and a turnaround at a dead end of a two-way road.
    pub links: Vec<Link>,
    /// The pedestrians' crossings, links after `links` (as netconvert numbers them), and the
    /// walking areas they lead between (`:J_wK` is `walking_areas[K]`).
    pub crossings: Vec<CrossingId>,
    pub walking_areas: Vec<WalkingAreaId>,
    /// `foes[i][j]`: links i and j cross or merge. `response[i][j]`: link i gives way to j. Both
    /// over the links and then the crossings.
    pub foes: Vec<Vec<bool>>,
    pub response: Vec<Vec<bool>>,
    pub intersection: Option<IntersectionId>,
    /// Height of the junction, when the network has heights.
    pub z: Option<f64>,
}

/// A movement through a junction: SUMO's connection and its internal lane.
pub struct Link {
    pub from: LaneId,
    pub to: LaneId,
    pub turn: Turn,
    /// Who may make it.
    pub allowed: Modes,
    /// The internal lane's centre line and length.
    pub centre: Vec<Point2>,
    pub length: f64,
    /// Heights of `centre` (the Intersection is flat; a turnaround is at its lane's end height).
    pub heights: Option<Vec<f64>>,
}

pub struct Edge {
    pub id: String,
    pub road: RoadId,
    /// Along the road's axis (start to end).
    pub forward: bool,
    pub from: usize,
    pub to: usize,
    /// Index 0 (at the kerb) first.
    pub lanes: Vec<LaneId>,
}

/// SUMO's view of a network: its edges, junctions and links, and where each L_Lane and I_Lane is
/// among them.
pub struct SumoNet<'a> {
    pub(crate) net: &'a Network,
    pub(crate) junctions: Vec<Junction>,
    pub(crate) edges: Vec<Edge>,
    /// Per L_Lane: its edge and its index there.
    pub(crate) lane_place: roadgen_ir::IdVec<roadgen_ir::Lane, (usize, u8)>,
    /// Per I_Lane: its junction and link index.
    pub(crate) link_place: roadgen_ir::IdVec<roadgen_ir::ILane, (usize, usize)>,
}

/// Vehicles turn around at a dead end (as netconvert lets them) on a half circle this far (metres)
/// beyond the road's end at the least.
const TURNAROUND_MIN_RADIUS: f64 = 1.5;

impl SumoNet<'_> {
    /// SUMO's id of an L_Lane: `EDGE_INDEX`.
    pub fn lane_id(&self, lane: LaneId) -> String {
        let (e, i) = self.lane_place[lane];
        format!("{}_{i}", self.edges[e].id)
    }

    /// The internal edge of link `k` of junction `j`: `:JUNCTION_K`.
    pub fn internal_edge_id(&self, j: usize, k: usize) -> String {
        format!(":{}_{k}", self.junctions[j].id)
    }

    /// The edge of crossing `k` of junction `j` (`:JUNCTION_cK`), and its link index.
    pub fn crossing_edge_id(&self, j: usize, k: usize) -> String {
        format!(":{}_c{k}", self.junctions[j].id)
    }

    /// The edges a crossing of junction `j` goes over (SUMO's `crossingEdges`): those of its
    /// road with vehicles (not a one-way road's sidewalk-only edge, which netconvert refuses).
    pub fn crossed_edges(&self, j: usize, c: &roadgen_ir::Crossing) -> Vec<&str> {
        let vehicles = |e: &&Edge| {
            e.lanes
                .iter()
                .any(|l| self.net.lanes[*l].kind.is_vehicle_way())
        };
        self.edges
            .iter()
            .filter(|e| e.road == c.road && (e.from == j || e.to == j))
            .filter(vehicles)
            .map(|e| e.id.as_str())
            .collect()
    }

    pub fn crossing_link(&self, j: usize, k: usize) -> usize {
        self.junctions[j].links.len() + k
    }

    /// The edge of walking area `k` of junction `j`: `:JUNCTION_wK`.
    pub fn walking_edge_id(&self, j: usize, k: usize) -> String {
        format!(":{}_w{k}", self.junctions[j].id)
    }

    /// The position of a walking area among its junction's.
    pub fn walking_index(&self, j: usize, area: WalkingAreaId) -> usize {
        self.junctions[j]
            .walking_areas
            .iter()
            .position(|a| *a == area)
            .expect("a crossing's walking areas are its junction's")
    }

    pub fn edge_of(&self, lane: LaneId) -> &Edge {
        &self.edges[self.lane_place[lane].0]
    }
}

/// SUMO's one-letter direction of a link.
pub fn dir(turn: Turn) -> &'static str {
    match turn {
        Turn::Straight => "s",
        Turn::Right => "r",
        Turn::Left => "l",
        Turn::UTurn => "t",
    }
}

fn node_name(nodes: &[i64]) -> String {
    match nodes {
        [one] => one.to_string(),
        many => {
            let ids: Vec<String> = many.iter().map(i64::to_string).collect();
            format!("cluster_{}", ids.join("_"))
        }
    }
}

/// Area centroid of a ring (its first point if degenerate).
fn centroid(ring: &[Point2]) -> Point2 {
    let (mut a, mut cx, mut cy) = (0.0, 0.0, 0.0);
    let o = ring[0];
    for i in 0..ring.len() {
        let (p, q) = (ring[i] - o, ring[(i + 1) % ring.len()] - o);
        let cross = p.x * q.y - q.x * p.y;
        a += cross;
        cx += (p.x + q.x) * cross;
        cy += (p.y + q.y) * cross;
    }
    if a.abs() < 1e-12 {
        return o;
    }
    Point2::new(o.x + cx / (3.0 * a), o.y + cy / (3.0 * a))
}

/// A dead end's outline: the road's end line and a strip half a metre beyond it.
fn dead_end_shape(axis_end: Point2, outward: Point2, half_width: f64) -> Vec<Point2> {
    let n = outward.left();
    let beyond = axis_end + outward * 0.5;
    vec![
        axis_end + n * half_width,
        axis_end + n * -half_width,
        beyond + n * -half_width,
        beyond + n * half_width,
    ]
}

/// SUMO's order of a lane's links: the kerb-side turn first (right, or left in a `lefthand`
/// net), then straight on, the turn across, the U-turn.
fn turn_rank(t: Turn, side: DrivingSide) -> u8 {
    match t {
        Turn::Straight => 1,
        Turn::UTurn => 3,
        t if t == side.kerb_turn() => 0,
        _ => 2,
    }
}

impl<'a> SumoNet<'a> {
    /// SUMO's view of `net`, for [`crate::write_net`] and [`crate::write_plain`].
    pub fn new(net: &'a Network) -> Self {
        build(net)
    }
}

/// The stop or give-way sign traffic in a lane meets where it leaves its road.
pub fn sign_ahead(net: &Network, lane: LaneId) -> Option<roadgen_ir::ApproachSign> {
    let l = &net.lanes[lane];
    net.roads[l.road].sign_at(l.forward)
}

/// Whether traffic arriving at the Intersection on one of its roads meets a stop sign.
fn has_stop_sign(net: &Network, x: &roadgen_ir::Intersection) -> bool {
    x.links.iter().any(|(l, _)| {
        let r = &net.roads[net.links[*l].road];
        let stop = |at_end: bool| {
            r.sign_at(at_end)
                .is_some_and(|s| s.kind == roadgen_ir::PrioritySign::Stop)
        };
        (r.end == Some(x.id) && stop(true)) || (r.start == Some(x.id) && stop(false))
    })
}

fn build(net: &Network) -> SumoNet<'_> {
    let mut junctions: Vec<Junction> = net
        .intersections
        .iter()
        .map(|x| Junction {
            id: node_name(&x.nodes),
            kind: if x.traffic_signals {
                JunctionKind::TrafficLight
            } else if x.all_way_stop {
                JunctionKind::AllWayStop
            } else if has_stop_sign(net, x) {
                JunctionKind::PriorityStop
            } else {
                JunctionKind::Priority
            },
            pos: centroid(&x.polygon),
            shape: x.polygon.clone(),
            inc_lanes: Vec::new(),
            links: Vec::new(),
            crossings: Vec::new(),
            walking_areas: Vec::new(),
            foes: Vec::new(),
            response: Vec::new(),
            intersection: Some(x.id),
            z: x.height,
        })
        .collect();
    for a in &net.walking_areas {
        junctions[a.intersection.index()].walking_areas.push(a.id);
    }
    for c in &net.crossings {
        junctions[c.intersection.index()].crossings.push(c.id);
    }
    // Dead ends, after the Intersections, in road order.
    let mut start_junction: roadgen_ir::IdVec<roadgen_ir::Road, _> =
        roadgen_ir::IdVec::filled(0usize, net.roads.len());
    let mut end_junction: roadgen_ir::IdVec<roadgen_ir::Road, _> =
        roadgen_ir::IdVec::filled(0usize, net.roads.len());
    for r in &net.roads {
        let half = r.attrs.width / 2.0;
        let (a, z) = (r.seg_axis[0], *r.seg_axis.last().expect("axis"));
        start_junction[r.id] = match r.start {
            Some(i) => i.index(),
            None => {
                let z = r.profile.as_ref().map(|p| p.height_at(r.cut_start));
                junctions.push(dead_end(
                    r.start_node,
                    a,
                    (a - r.seg_axis[1]).unit(),
                    half,
                    z,
                ));
                junctions.len() - 1
            }
        };
        end_junction[r.id] = match r.end {
            Some(i) => i.index(),
            None => {
                let before = r.seg_axis[r.seg_axis.len() - 2];
                let h = r.profile.as_ref().map(|p| p.height_at(r.cut_end));
                junctions.push(dead_end(r.end_node, z, (z - before).unit(), half, h));
                junctions.len() - 1
            }
        };
    }
    // Edges: per road, forward then backward; ids after the way, numbered along it.
    let mut edges = Vec::new();
    let mut lane_place: roadgen_ir::IdVec<roadgen_ir::Lane, _> =
        roadgen_ir::IdVec::filled((usize::MAX, 0u8), net.lanes.len());
    let mut lanes_of: roadgen_ir::IdVec<roadgen_ir::Road, _> =
        roadgen_ir::IdVec::filled([Vec::new(), Vec::new()], net.roads.len());
    for l in &net.lanes {
        lanes_of[l.road][usize::from(!l.forward)].push(l.id);
    }
    let mut piece_of_way = std::collections::HashMap::<i64, u32>::new();
    for r in &net.roads {
        let piece = piece_of_way.entry(r.way_id).or_insert(0);
        let name = format!("{}#{}", r.way_id, *piece);
        *piece += 1;
        for forward in [true, false] {
            let mut lanes = lanes_of[r.id][usize::from(!forward)].clone();
            if lanes.is_empty() {
                continue;
            }
            lanes.sort_by_key(|l| net.lanes[*l].index_from_kerb);
            let (s, e) = (start_junction[r.id], end_junction[r.id]);
            let (from, to) = if forward { (s, e) } else { (e, s) };
            for (i, l) in lanes.iter().enumerate() {
                lane_place[*l] = (edges.len(), i as u8);
            }
            edges.push(Edge {
                id: if forward {
                    name.clone()
                } else {
                    format!("-{name}")
                },
                road: r.id,
                forward,
                from,
                to,
                lanes,
            });
        }
    }
    // Incoming lanes per junction: edges in the Intersection's clockwise Link order (counter-
    // clockwise in a `lefthand` net, SUMO's mirror), lanes from the kerb; at dead ends, in edge
    // order.
    let mut ilanes_from: roadgen_ir::IdVec<roadgen_ir::Lane, _> =
        roadgen_ir::IdVec::filled(Vec::new(), net.lanes.len());
    for il in &net.ilanes {
        ilanes_from[il.from].push(il.id);
    }
    for e in &edges {
        let j = &mut junctions[e.to];
        j.inc_lanes.extend(e.lanes.iter().copied());
    }
    for j in &mut junctions {
        if let Some(i) = j.intersection {
            let mut order: Vec<_> = net.intersections[i].links.iter().map(|(l, _)| *l).collect();
            if net.driving_side == DrivingSide::Left {
                order.reverse();
            }
            j.inc_lanes.sort_by_key(|l| {
                let lane = &net.lanes[*l];
                let at = order
                    .iter()
                    .position(|x| *x == lane.link)
                    .unwrap_or(usize::MAX);
                (at, lane.index_from_kerb)
            });
        }
    }
    // Links: per incoming lane, the kerb-side turns first.
    let mut link_place: roadgen_ir::IdVec<roadgen_ir::ILane, _> =
        roadgen_ir::IdVec::filled((usize::MAX, 0usize), net.ilanes.len());
    for (ji, j) in junctions.iter_mut().enumerate() {
        let dead_end = j.kind == JunctionKind::DeadEnd;
        for l in &j.inc_lanes {
            let mut out = ilanes_from[*l].clone();
            out.sort_by_key(|il| {
                let il = &net.ilanes[*il];
                (
                    turn_rank(il.turn, net.driving_side),
                    net.lanes[il.to].index_from_kerb,
                )
            });
            for il in out {
                link_place[il] = (ji, j.links.len());
                let il = &net.ilanes[il];
                let z = net.intersections[il.intersection].height;
                j.links.push(Link {
                    from: il.from,
                    to: il.to,
                    turn: il.turn,
                    allowed: il.allowed,
                    centre: il.centre.clone(),
                    length: il.length,
                    heights: z.map(|z| vec![z; il.centre.len()]),
                });
            }
        }
        if dead_end && let Some(t) = turnaround(net, &edges, j) {
            j.links.push(t);
            j.kind = JunctionKind::Priority;
        }
        // A signalised junction without links has nothing to signal.
        if j.kind == JunctionKind::TrafficLight && j.links.is_empty() {
            j.kind = JunctionKind::Priority;
        }
        let n = j.links.len() + j.crossings.len();
        if n > MAX_REGULATED_ILANES {
            // The build decided no conflicts here; SUMO would refuse the junction's logic.
            j.kind = JunctionKind::Unregulated;
            j.foes = vec![Vec::new(); n];
            j.response = vec![Vec::new(); n];
            continue;
        }
        j.foes = vec![vec![false; n]; n];
        j.response = vec![vec![false; n]; n];
    }
    for c in &net.conflicts {
        if c.kind == ConflictKind::Diverging {
            continue;
        }
        let ((ja, a), (jb, b)) = (link_place[c.a], link_place[c.b]);
        debug_assert_eq!(ja, jb, "conflicts are within one Intersection");
        let j = &mut junctions[ja];
        j.foes[a][b] = true;
        j.foes[b][a] = true;
        if c.yields == Some(c.a) {
            j.response[a][b] = true;
        } else if c.yields == Some(c.b) {
            j.response[b][a] = true;
        }
    }
    for j in &mut junctions {
        if j.kind == JunctionKind::Unregulated {
            continue;
        }
        for (ci, c) in j.crossings.iter().enumerate() {
            let kc = j.links.len() + ci;
            for f in &net.crossings[c.index()].foes {
                let (_, kv) = link_place[f.ilane];
                j.foes[kc][kv] = true;
                j.foes[kv][kc] = true;
                if f.ilane_yields {
                    j.response[kv][kc] = true;
                } else {
                    j.response[kc][kv] = true;
                }
            }
        }
    }
    SumoNet {
        net,
        junctions,
        edges,
        lane_place,
        link_place,
    }
}

fn dead_end(node: i64, at: Point2, outward: Point2, half_width: f64, z: Option<f64>) -> Junction {
    Junction {
        id: node.to_string(),
        kind: JunctionKind::DeadEnd,
        pos: at,
        shape: dead_end_shape(at, outward, half_width),
        inc_lanes: Vec::new(),
        links: Vec::new(),
        crossings: Vec::new(),
        walking_areas: Vec::new(),
        foes: Vec::new(),
        response: Vec::new(),
        intersection: None,
        z,
    }
}

/// The turnaround at a dead end of a two-way road: from the leftmost lane arriving to the leftmost
/// lane leaving, on a half circle beyond the road's end.
fn turnaround(net: &Network, edges: &[Edge], j: &Junction) -> Option<Link> {
    let &arriving = j
        .inc_lanes
        .iter()
        .max_by_key(|l| net.lanes[**l].index_from_kerb)?;
    let road = net.lanes[arriving].road;
    let back = edges
        .iter()
        .find(|e| e.road == road && !e.lanes.contains(&arriving))?;
    let leaving = *back.lanes.last()?;
    let allowed = net.lanes[arriving]
        .allowed
        .intersection(net.lanes[leaving].allowed);
    if allowed.is_empty() {
        return None;
    }
    let (a, b) = (&net.lanes[arriving].centre, &net.lanes[leaving].centre);
    let (start, end) = (*a.last()?, b[0]);
    let outward = (start - a[a.len() - 2]).unit();
    let across = end - start;
    let radius = (across.norm() / 2.0).max(TURNAROUND_MIN_RADIUS);
    let mid = Point2::new((start.x + end.x) / 2.0, (start.y + end.y) / 2.0);
    let n = across.unit();
    const STEPS: usize = 12;
    let centre: Vec<Point2> = (0..=STEPS)
        .map(|i| {
            let t = std::f64::consts::PI * i as f64 / STEPS as f64;
            let half = across.norm() / 2.0;
            mid + n * (-half * t.cos()) + outward * (radius * t.sin())
        })
        .collect();
    let length = centre.windows(2).map(|w| w[0].distance(w[1])).sum();
    let z = net.lanes[arriving]
        .heights
        .as_ref()
        .and_then(|h| h.last().copied());
    Some(Link {
        from: arriving,
        to: leaving,
        turn: Turn::UTurn,
        allowed,
        heights: z.map(|z| vec![z; centre.len()]),
        centre,
        length,
    })
}
