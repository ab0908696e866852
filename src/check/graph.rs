//! Invariants of the road graph, from the `topology` stage on.

use super::violations::Violations;
use roadgen_ir::{End, JunctionKind, RoadGraph};

/// Ids in order, ends at their nodes, finite points, lane counts that agree with one-way, every
/// node in its junction, every segment end a leg of its junction unless internal to it.
pub fn check(g: &RoadGraph) -> Violations {
    let mut v = Violations::default();
    let (n_nodes, n_junctions) = (g.nodes.len(), g.junctions.len());
    let mut incident = vec![0u32; n_nodes];
    for (i, n) in g.nodes.iter().enumerate() {
        if n.id.index() != i {
            v.add(|| format!("node #{i} has id {}", n.id.index()));
        }
        if !(n.pos.x.is_finite() && n.pos.y.is_finite()) {
            v.add(|| format!("node {} has a non-finite position", n.source_id));
        }
        match g.junctions.get(n.junction.index()) {
            Some(j) if j.nodes.binary_search(&n.id).is_ok() => {}
            _ => v.add(|| {
                format!(
                    "node {} is not in its junction {}",
                    n.source_id,
                    n.junction.index()
                )
            }),
        }
    }
    for (i, s) in g.segments.iter().enumerate() {
        let name = || format!("segment {} (way {})", s.id.index(), s.way_id);
        if s.id.index() != i {
            v.add(|| format!("{}: stored at #{i}", name()));
        }
        if s.from.index() >= n_nodes || s.to.index() >= n_nodes {
            v.add(|| format!("{}: end node out of range", name()));
            continue;
        }
        incident[s.from.index()] += 1;
        incident[s.to.index()] += 1;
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
                    j.index()
                )
            });
        }
    }
    for n in &g.nodes {
        if incident[n.id.index()] == 0 {
            v.add(|| format!("node {} has no segment", n.source_id));
        }
    }
    let mut leg_seen = vec![[false; 2]; g.segments.len()];
    for (i, j) in g.junctions.iter().enumerate() {
        if j.id.index() != i || j.nodes.is_empty() || !j.nodes.windows(2).all(|w| w[0] < w[1]) {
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
            let Some(seen) = leg_seen.get_mut(leg.segment.index()) else {
                v.add(|| {
                    format!(
                        "junction {i}: leg of unknown segment {}",
                        leg.segment.index()
                    )
                });
                continue;
            };
            let slot = usize::from(leg.end == End::End);
            if std::mem::replace(&mut seen[slot], true) {
                v.add(|| {
                    format!(
                        "segment {} end {:?} is a leg twice",
                        leg.segment.index(),
                        leg.end
                    )
                });
            }
            if g.junction_at(*leg).index() != i {
                v.add(|| {
                    format!(
                        "junction {i}: leg {} {:?} is at another junction",
                        leg.segment.index(),
                        leg.end
                    )
                });
            }
        }
    }
    if n_junctions > 0 {
        for (s, seen) in g.segments.iter().zip(&leg_seen) {
            if s.internal_to.is_none() && !(seen[0] && seen[1]) {
                v.add(|| {
                    format!(
                        "segment {}: an end is not a leg of its junction",
                        s.id.index()
                    )
                });
            }
            if s.internal_to.is_some() && (seen[0] || seen[1]) {
                v.add(|| format!("segment {}: internal but also a leg", s.id.index()));
            }
        }
    }
    v
}
