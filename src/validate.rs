//! Invariants of the road graph, checked after every pass. A violation is a bug in roadgen, not in
//! the input: inputs are repaired (and counted) before they reach the graph.

use roadgen_ir::{End, JunctionKind, Network, RoadGraph, Side};

/// At most this many violations are listed; the count is still exact.
const MAX_LISTED: usize = 20;

#[derive(Debug, Default)]
pub struct Violations {
    pub count: usize,
    pub listed: Vec<String>,
}

impl Violations {
    fn add(&mut self, message: impl FnOnce() -> String) {
        self.count += 1;
        if self.listed.len() < MAX_LISTED {
            self.listed.push(message());
        }
    }
}

pub fn check_graph(g: &RoadGraph) -> Violations {
    let mut v = Violations::default();
    let (n_nodes, n_junctions) = (g.nodes.len(), g.junctions.len());
    let mut incident = vec![0u32; n_nodes];
    for (i, n) in g.nodes.iter().enumerate() {
        if n.id.0 as usize != i {
            v.add(|| format!("node #{i} has id {}", n.id.0));
        }
        if !(n.pos.x.is_finite() && n.pos.y.is_finite()) {
            v.add(|| format!("node {} has a non-finite position", n.source_id));
        }
        match g.junctions.get(n.junction.0 as usize) {
            Some(j) if j.nodes.binary_search(&n.id).is_ok() => {}
            _ => v.add(|| {
                format!(
                    "node {} is not in its junction {}",
                    n.source_id, n.junction.0
                )
            }),
        }
    }
    for (i, s) in g.segments.iter().enumerate() {
        let name = || format!("segment {} (way {})", s.id.0, s.way_id);
        if s.id.0 as usize != i {
            v.add(|| format!("{}: stored at #{i}", name()));
        }
        if s.from.0 as usize >= n_nodes || s.to.0 as usize >= n_nodes {
            v.add(|| format!("{}: end node out of range", name()));
            continue;
        }
        incident[s.from.0 as usize] += 1;
        incident[s.to.0 as usize] += 1;
        if s.from == s.to {
            v.add(|| format!("{}: starts and ends at the same node", name()));
        }
        if s.points.len() < 2 {
            v.add(|| format!("{}: fewer than two points", name()));
            continue;
        }
        if s.points[0] != g.node(s.from).pos
            || *s.points.last().expect("two points") != g.node(s.to).pos
        {
            v.add(|| format!("{}: ends are not at its nodes", name()));
        }
        if s.points.windows(2).any(|w| w[0] == w[1]) {
            v.add(|| format!("{}: two consecutive equal points", name()));
        }
        if s.points
            .iter()
            .any(|p| !(p.x.is_finite() && p.y.is_finite()))
        {
            v.add(|| format!("{}: non-finite point", name()));
        }
        let a = &s.attrs;
        if a.lanes_forward == 0 || (a.oneway != (a.lanes_backward == 0)) {
            v.add(|| {
                format!(
                    "{}: lanes {}+{} with oneway={}",
                    name(),
                    a.lanes_forward,
                    a.lanes_backward,
                    a.oneway
                )
            });
        }
        if !(a.width.is_finite() && a.width > 0.0 && a.speed_kmh > 0.0) {
            v.add(|| format!("{}: width {} speed {}", name(), a.width, a.speed_kmh));
        }
        if let Some(j) = s.internal_to
            && (g.node(s.from).junction != j || g.node(s.to).junction != j)
        {
            v.add(|| {
                format!(
                    "{}: internal to junction {} but an end lies outside it",
                    name(),
                    j.0
                )
            });
        }
    }
    for n in &g.nodes {
        if incident[n.id.0 as usize] == 0 {
            v.add(|| format!("node {} has no segment", n.source_id));
        }
    }
    let mut leg_seen = vec![[false; 2]; g.segments.len()];
    for (i, j) in g.junctions.iter().enumerate() {
        if j.id.0 as usize != i || j.nodes.is_empty() || !j.nodes.windows(2).all(|w| w[0] < w[1]) {
            v.add(|| format!("junction #{i}: bad id or node list"));
        }
        let expected = match j.legs.len() {
            0 | 1 => JunctionKind::DeadEnd,
            2 => JunctionKind::Continuation,
            _ => JunctionKind::Junction,
        };
        if j.kind != expected {
            v.add(|| format!("junction {i}: kind {:?} with {} legs", j.kind, j.legs.len()));
        }
        for leg in &j.legs {
            let Some(seen) = leg_seen.get_mut(leg.segment.0 as usize) else {
                v.add(|| format!("junction {i}: leg of unknown segment {}", leg.segment.0));
                continue;
            };
            let slot = usize::from(leg.end == End::End);
            if std::mem::replace(&mut seen[slot], true) {
                v.add(|| format!("segment {} end {:?} is a leg twice", leg.segment.0, leg.end));
            }
            if g.junction_at(*leg).0 as usize != i {
                v.add(|| {
                    format!(
                        "junction {i}: leg {} {:?} is at another junction",
                        leg.segment.0, leg.end
                    )
                });
            }
        }
    }
    if n_junctions > 0 {
        for (s, seen) in g.segments.iter().zip(&leg_seen) {
            if s.internal_to.is_none() && !(seen[0] && seen[1]) {
                v.add(|| format!("segment {}: an end is not a leg of its junction", s.id.0));
            }
            if s.internal_to.is_some() && (seen[0] || seen[1]) {
                v.add(|| format!("segment {}: internal but also a leg", s.id.0));
            }
        }
    }
    v
}

impl Violations {
    pub fn merge(&mut self, other: Violations) {
        self.count += other.count;
        for l in other.listed {
            if self.listed.len() < MAX_LISTED {
                self.listed.push(l);
            }
        }
    }
}

/// Whether the pass at `index` in [`crate::passes::PASSES`] comes after the one named `name`.
fn after(index: usize, name: &str) -> bool {
    crate::passes::PASSES
        .iter()
        .position(|p| p.name == name)
        .is_some_and(|p| index >= p)
}

/// Headings of I_Lane ends and their lanes agree within this (radians): 0.5°.
const HEADING_TOLERANCE: f64 = 0.5 * std::f64::consts::PI / 180.0;
/// I_Lane ends lie on their lanes' ends within this (metres).
const POSITION_TOLERANCE: f64 = 1e-3;

/// Structural invariants of the semantic network, for the passes that have run (`index`).
pub fn check_network(net: &Network, g: &RoadGraph, index: usize) -> Violations {
    use crate::geometry::{sub, unit};
    let mut v = Violations::default();
    for (i, r) in net.roads.iter().enumerate() {
        if r.id.0 as usize != i || r.seg_axis.len() < 2 || r.cut_start >= r.cut_end {
            v.add(|| {
                format!(
                    "road {i} (way {}): bad id, Seg_Axis or cuts {}..{}",
                    r.way_id, r.cut_start, r.cut_end
                )
            });
        }
        let seg = g.segment(r.segment);
        for (end, at) in [(r.start, seg.from), (r.end, seg.to)] {
            let j = g.junction(g.node(at).junction);
            let expect = j.legs.len() >= 2;
            match end {
                Some(id)
                    if !expect
                        || net
                            .intersections
                            .get(id.0 as usize)
                            .is_none_or(|x| x.junction != j.id) =>
                {
                    v.add(|| format!("road {i}: end at the wrong Intersection"))
                }
                None if expect && after(index, "intersections") => {
                    v.add(|| format!("road {i}: end without its Intersection"))
                }
                _ => {}
            }
        }
        if after(index, "links") {
            for (id, side) in [(r.left_link, Side::Left), (r.right_link, Side::Right)] {
                match net.links.get(id.0 as usize) {
                    Some(l) if l.road == r.id && l.side == side && l.polygon.len() >= 3 => {}
                    _ => v.add(|| format!("road {i}: its {side:?} Link is missing or wrong")),
                }
            }
        }
    }
    if after(index, "links") {
        for inter in &net.intersections {
            let legs = g.junction(inter.junction).legs.len();
            if inter.links.len() != 2 * legs {
                v.add(|| {
                    format!(
                        "intersection {}: {} Links for {legs} legs",
                        inter.id.0,
                        inter.links.len()
                    )
                });
            }
        }
    }
    for (i, l) in net.lanes.iter().enumerate() {
        let r = &net.roads[l.road.0 as usize];
        let (from, to) = if l.forward {
            (r.start, r.end)
        } else {
            (r.end, r.start)
        };
        if l.id.0 as usize != i
            || l.centre.len() < 2
            || (from, to) != (l.from, l.to)
            || ![r.left_link, r.right_link].contains(&l.link)
        {
            v.add(|| {
                format!(
                    "lane {i} (way {}): bad id, centre line, ends or Link",
                    r.way_id
                )
            });
        }
    }
    for (i, il) in net.ilanes.iter().enumerate() {
        let (f, t) = (&net.lanes[il.from.0 as usize], &net.lanes[il.to.0 as usize]);
        if f.to != Some(il.intersection) || t.from != Some(il.intersection) {
            v.add(|| format!("I_Lane {i}: its lanes do not meet at its Intersection"));
            continue;
        }
        let (fe, ts) = (*f.centre.last().expect("lane"), t.centre[0]);
        let (ie, is) = (*il.centre.last().expect("curve"), il.centre[0]);
        if fe.distance(is) > POSITION_TOLERANCE || ts.distance(ie) > POSITION_TOLERANCE {
            v.add(|| {
                format!(
                    "I_Lane {i}: ends {:.4} m / {:.4} m from its lanes",
                    fe.distance(is),
                    ts.distance(ie)
                )
            });
        }
        let angle = |a: roadgen_ir::Point2, b: roadgen_ir::Point2| {
            crate::geometry::signed_angle(a, b).abs()
        };
        let n = f.centre.len();
        let f_dir = unit(sub(f.centre[n - 1], f.centre[n - 2]));
        let t_dir = unit(sub(t.centre[1], t.centre[0]));
        let i_start = unit(sub(il.control[1], il.control[0]));
        let i_end = unit(sub(il.control[3], il.control[2]));
        if angle(f_dir, i_start) > HEADING_TOLERANCE || angle(t_dir, i_end) > HEADING_TOLERANCE {
            v.add(|| format!("I_Lane {i}: heading differs from its lanes by more than 0.5°"));
        }
    }
    if after(index, "ilanes") {
        let mut exits = vec![0u32; net.lanes.len()];
        let mut entries = vec![0u32; net.lanes.len()];
        for il in &net.ilanes {
            exits[il.from.0 as usize] += 1;
            entries[il.to.0 as usize] += 1;
        }
        // Per Intersection, the roads that lanes leave it on and arrive on.
        let mut leaving: Vec<Vec<roadgen_ir::RoadId>> = vec![Vec::new(); net.intersections.len()];
        let mut arriving: Vec<Vec<roadgen_ir::RoadId>> = vec![Vec::new(); net.intersections.len()];
        for l in &net.lanes {
            if let Some(i) = l.from {
                leaving[i.0 as usize].push(l.road);
            }
            if let Some(i) = l.to {
                arriving[i.0 as usize].push(l.road);
            }
        }
        for l in &net.lanes {
            // A lane with no exit is fine only where every exit would be a U-turn (no lane leaves the
            // Intersection on another road), and likewise for entries.
            if let Some(i) = l.to
                && exits[l.id.0 as usize] == 0
                && leaving[i.0 as usize].iter().any(|r| *r != l.road)
            {
                v.add(|| {
                    format!(
                        "lane {} (way {}) has no I_Lane out of intersection {}",
                        l.id.0, net.roads[l.road.0 as usize].way_id, i.0
                    )
                });
            }
            if let Some(i) = l.from
                && entries[l.id.0 as usize] == 0
                && arriving[i.0 as usize].iter().any(|r| *r != l.road)
            {
                v.add(|| {
                    format!(
                        "lane {} (way {}) is reached by no I_Lane in intersection {}",
                        l.id.0, net.roads[l.road.0 as usize].way_id, i.0
                    )
                });
            }
        }
    }
    if after(index, "terrain") {
        check_meshes(net, &mut v);
    }
    v
}

/// The ground mesh and the scene: indices in range, finite positions, one entry per triangle,
/// road and Intersection, so the mesh writers can index them without checking.
fn check_meshes(net: &Network, v: &mut Violations) {
    fn mesh(name: &str, positions: &[[f64; 3]], triangles: &[[u32; 3]], v: &mut Violations) {
        if let Some(p) = positions.iter().find(|p| p.iter().any(|c| !c.is_finite())) {
            v.add(|| format!("{name}: a vertex is not finite: {p:?}"));
        }
        let n = positions.len() as u32;
        if let Some(t) = triangles.iter().find(|t| t.iter().any(|&i| i >= n)) {
            v.add(|| format!("{name}: triangle {t:?} beyond its {n} vertices"));
        }
    }
    if let Some(g) = &net.ground {
        mesh("ground mesh", &g.positions, &g.triangles, v);
        if g.surfaces.len() != g.triangles.len() {
            v.add(|| "ground mesh: not one surface per triangle".into());
        }
    }
    if let Some(s) = &net.scene {
        if s.roads.len() != net.roads.len() || s.intersections.len() != net.intersections.len() {
            v.add(|| "scene: not one entry per road and per Intersection".into());
        }
        for (r, parts) in s.roads.iter().enumerate() {
            for part in parts {
                mesh(
                    &format!("road {r} {:?}", part.kind),
                    &part.mesh.positions,
                    &part.mesh.triangles,
                    v,
                );
            }
        }
        for (i, m) in s.intersections.iter().enumerate() {
            if let Some(m) = m {
                mesh(&format!("intersection {i}"), &m.positions, &m.triangles, v);
            }
        }
    }
}

/// Overlaps below this area (m²) are rounding, not overlaps.
pub const OVERLAP_TOLERANCE: f64 = 0.1;

/// Geometric quality of the network: counted, reported, and held at zero by the tests on the demo
/// and on real data (they are not fatal: a user's odd input should still give a network).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct Quality {
    pub invalid_link_polygons: u64,
    pub invalid_intersection_polygons: u64,
    /// Pairs of Links of different roads on one level whose polygons overlap, and the largest
    /// such area (m²).
    pub overlapping_links: u64,
    pub max_link_overlap: f64,
    /// Links overlapping an Intersection that is not at either end of their road (same layer).
    pub links_overlapping_foreign_intersections: u64,
    pub max_foreign_overlap: f64,
    /// Pairs of Intersections sharing a level whose polygons overlap, and the largest such area.
    pub overlapping_intersections: u64,
    pub max_intersection_overlap: f64,
    /// Link cut points that are not vertices of their Intersection's polygon.
    pub seam_gaps: u64,
    /// Intersection areas (m²): median, 95th percentile, largest.
    pub intersection_area_median: f64,
    pub intersection_area_p95: f64,
    pub intersection_area_max: f64,
    /// The first few places behind each non-zero counter, by OSM way id, to look at.
    pub examples: std::collections::BTreeMap<String, Vec<String>>,
}

fn overlap(a: &geo::Polygon<f64>, b: &geo::Polygon<f64>) -> f64 {
    use geo::{Area, BooleanOps};
    a.intersection(b).unsigned_area()
}

const MAX_EXAMPLES: usize = 50;

fn example(q: &mut Quality, counter: &str, what: impl FnOnce() -> String) {
    let list = q.examples.entry(counter.to_owned()).or_default();
    if list.len() < MAX_EXAMPLES {
        list.push(what());
    }
}

pub fn measure(net: &Network, graph: &RoadGraph) -> Quality {
    use crate::geometry::overlay::{envelope, to_geo};
    // Where an Intersection is, for people: the OSM id of its (first) junction node.
    let node_of = |i: roadgen_ir::IntersectionId| {
        graph
            .node(
                graph
                    .junction(net.intersections[i.0 as usize].junction)
                    .nodes[0],
            )
            .source_id
    };
    use crate::geometry::polygon::{area, is_simple};
    use rayon::prelude::*;
    // The costly tests (simplicity, polygon overlaps) run in parallel; the counters and examples
    // are then taken in the same order as one thread would, so the report does not change.
    let mut q = Quality {
        invalid_link_polygons: net
            .links
            .par_iter()
            .filter(|l| !is_simple(&l.polygon))
            .count() as u64,
        invalid_intersection_polygons: net
            .intersections
            .par_iter()
            .filter(|i| !is_simple(&i.polygon))
            .count() as u64,
        ..Quality::default()
    };
    let link_polys: Vec<geo::Polygon<f64>> =
        net.links.par_iter().map(|l| to_geo(&l.polygon)).collect();
    // Links of different roads on one level, wherever they are (not only around a shared
    // Intersection: parallel roads mapped too close overlap without meeting).
    let link_tree = rstar::RTree::bulk_load(
        net.links
            .iter()
            .map(|l| {
                rstar::primitives::GeomWithData::new(
                    rstar::primitives::Rectangle::from_aabb(envelope(&l.polygon)),
                    l.id.0 as usize,
                )
            })
            .collect(),
    );
    let link_overlaps: Vec<Vec<(usize, f64)>> = net
        .links
        .par_iter()
        .enumerate()
        .map(|(a, link)| {
            let ra = &net.roads[link.road.0 as usize];
            link_tree
                .locate_in_envelope_intersecting(envelope(&link.polygon))
                .filter_map(|hit| {
                    let b = hit.data;
                    let rb = &net.roads[net.links[b].road.0 as usize];
                    if b <= a || ra.id == rb.id || ra.attrs.level() != rb.attrs.level() {
                        return None;
                    }
                    let o = overlap(&link_polys[a], &link_polys[b]);
                    (o > OVERLAP_TOLERANCE).then_some((b, o))
                })
                .collect()
        })
        .collect();
    for (a, hits) in link_overlaps.into_iter().enumerate() {
        let ra = &net.roads[net.links[a].road.0 as usize];
        for (b, o) in hits {
            let rb = &net.roads[net.links[b].road.0 as usize];
            q.overlapping_links += 1;
            q.max_link_overlap = q.max_link_overlap.max(o);
            let shared = [ra.start, ra.end]
                .into_iter()
                .flatten()
                .find(|i| rb.start == Some(*i) || rb.end == Some(*i));
            example(&mut q, "overlapping_links", || match shared {
                Some(i) => format!(
                    "ways {} and {} at node {}: {o:.2} m²",
                    ra.way_id,
                    rb.way_id,
                    node_of(i)
                ),
                None => format!("ways {} and {}: {o:.2} m²", ra.way_id, rb.way_id),
            });
        }
    }
    for inter in &net.intersections {
        let ids: Vec<usize> = inter.links.iter().map(|(l, _)| l.0 as usize).collect();
        // Seams: every Link's two cut points at this Intersection are polygon vertices.
        for &l in &ids {
            let link = &net.links[l];
            let r = &net.roads[link.road.0 as usize];
            let at_end = r.end == Some(inter.id);
            let (_, right, left) = crate::passes::intersections::cut_points(r, at_end);
            for p in [right, left] {
                if !inter.polygon.iter().any(|v| v.distance(p) < 1e-6) {
                    q.seam_gaps += 1;
                    example(&mut q, "seam_gaps", || {
                        format!("way {} at node {}", r.way_id, node_of(inter.id))
                    });
                }
            }
        }
    }
    // Links against Intersections away from their own road's ends, on the same level.
    let tree = rstar::RTree::bulk_load(
        net.intersections
            .iter()
            .map(|i| {
                rstar::primitives::GeomWithData::new(
                    rstar::primitives::Rectangle::from_aabb(envelope(&i.polygon)),
                    i.id,
                )
            })
            .collect(),
    );
    let foreign: Vec<Vec<(roadgen_ir::IntersectionId, f64)>> = net
        .links
        .par_iter()
        .enumerate()
        .map(|(li, link)| {
            let r = &net.roads[link.road.0 as usize];
            tree.locate_in_envelope_intersecting(envelope(&link.polygon))
                .filter_map(|hit| {
                    let id = hit.data;
                    if r.start == Some(id) || r.end == Some(id) {
                        return None;
                    }
                    let inter = &net.intersections[id.0 as usize];
                    let same_level = inter.links.iter().any(|(l, _)| {
                        net.roads[net.links[l.0 as usize].road.0 as usize]
                            .attrs
                            .level()
                            == r.attrs.level()
                    });
                    if !same_level {
                        return None;
                    }
                    let o = overlap(&link_polys[li], &to_geo(&inter.polygon));
                    (o > OVERLAP_TOLERANCE).then_some((id, o))
                })
                .collect()
        })
        .collect();
    for (li, hits) in foreign.into_iter().enumerate() {
        let r = &net.roads[net.links[li].road.0 as usize];
        for (id, o) in hits {
            q.links_overlapping_foreign_intersections += 1;
            q.max_foreign_overlap = q.max_foreign_overlap.max(o);
            example(&mut q, "links_overlapping_foreign_intersections", || {
                format!(
                    "way {} over the junction at node {}: {o:.2} m²",
                    r.way_id,
                    node_of(id)
                )
            });
        }
    }
    // Intersections against each other, on a shared level.
    let inter_polys: Vec<geo::Polygon<f64>> = net
        .intersections
        .iter()
        .map(|i| to_geo(&i.polygon))
        .collect();
    let levels = |x: &roadgen_ir::Intersection| {
        x.links
            .iter()
            .map(|(l, _)| {
                net.roads[net.links[l.0 as usize].road.0 as usize]
                    .attrs
                    .level()
            })
            .collect::<std::collections::BTreeSet<_>>()
    };
    for (a, x) in net.intersections.iter().enumerate() {
        for hit in tree.locate_in_envelope_intersecting(envelope(&x.polygon)) {
            let b = hit.data.0 as usize;
            if b <= a || levels(x).is_disjoint(&levels(&net.intersections[b])) {
                continue;
            }
            let o = overlap(&inter_polys[a], &inter_polys[b]);
            if o > OVERLAP_TOLERANCE {
                q.overlapping_intersections += 1;
                q.max_intersection_overlap = q.max_intersection_overlap.max(o);
                example(&mut q, "overlapping_intersections", || {
                    format!(
                        "junctions at nodes {} and {}: {o:.2} m²",
                        node_of(x.id),
                        node_of(net.intersections[b].id)
                    )
                });
            }
        }
    }
    let mut areas: Vec<f64> = net.intersections.iter().map(|i| area(&i.polygon)).collect();
    areas.sort_by(f64::total_cmp);
    let pick = |f: f64| {
        areas
            .get(((areas.len() as f64 - 1.0) * f).round() as usize)
            .copied()
            .unwrap_or(0.0)
    };
    q.intersection_area_median = pick(0.5);
    q.intersection_area_p95 = pick(0.95);
    q.intersection_area_max = areas.last().copied().unwrap_or(0.0);
    q
}
