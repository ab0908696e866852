//! Turn restrictions (OSM `type=restriction` relations): read from the source by the `topology`
//! stage into the graph's [`TurnRestriction`]s, and resolved at each Intersection by the `ilanes`
//! stage into the movements (incoming road → outgoing road) it must not connect. What cannot be
//! applied is skipped, counted and named in the warnings, never a failure.

use crate::access;
use roadgen_ir::{
    Diagnostics, ForbiddenMove, Intersection, JunctionId, MemberKind, Modes, RestrictionKind,
    RoadGraph, RoadId, SourceRelation, TurnRestriction, Via,
};
use std::collections::{BTreeMap, BTreeSet, HashMap};

/// The warning for a restriction that cannot be applied, with its reason.
pub fn skipped(reason: &str) -> String {
    format!("turn restriction skipped ({reason})")
}

/// The turn restrictions among `relations`, one per restriction tag; the others are counted in
/// `diag`.
pub fn read(relations: &[SourceRelation], diag: &mut Diagnostics) -> Vec<TurnRestriction> {
    let mut out = Vec::new();
    for r in relations {
        match restrictions(r) {
            Ok(list) => out.extend(list),
            Err(reason) => diag.warn(&skipped(reason), || format!("relation {}", r.id)),
        }
    }
    out
}

/// The restrictions of relation `r`, one per tag that restricts road users roadgen models, or why
/// there is none (a broken relation, or only road users roadgen does not model). `restriction`
/// binds every vehicle (OSM's default) and walkers, `restriction:<class>` that class (`hgv`, `bus`,
/// `psv`, `bicycle`, ...), and `type=restriction:<class>` makes a plain `restriction` tag that
/// class's. A more specific tag takes its road users from a more general one, and `except=*`
/// takes its road users from all of them.
fn restrictions(r: &SourceRelation) -> Result<Vec<TurnRestriction>, &'static str> {
    let typed = r
        .tags
        .get("type")
        .and_then(|t| t.strip_prefix("restriction:"));
    let tagged: Vec<(Modes, &String)> = r
        .tags
        .iter()
        // Restrictions by time of day (`restriction:conditional`) are not modelled.
        .filter(|(k, _)| !k.ends_with(":conditional"))
        .filter_map(|(k, v)| {
            let modes = match (k.strip_prefix("restriction"), typed) {
                // Every vehicle; and walkers too: they cross junctions on walking areas and
                // crossings, not on a vehicle movement's I_Lanes, so the movement is closed to
                // them as well.
                (Some(""), None) => Modes::ALL,
                (Some(""), Some(class)) => access::modes_of_key(class),
                (Some(rest), _) => access::modes_of_key(rest.strip_prefix(':')?),
                (None, _) => return None,
            };
            Some((modes, v))
        })
        .collect();
    if tagged.is_empty() {
        return if r.tags.keys().any(|k| k.starts_with("restriction")) {
            Err("by time of day only (restriction:conditional, not modelled)")
        } else {
            Err("no restriction tag")
        };
    }
    let except = r.tags.get("except").map_or(Modes::NONE, |e| {
        e.split(';')
            .map(|v| access::modes_of_key(v.trim()))
            .fold(Modes::NONE, Modes::union)
    });
    let (from, via, to) = members(r)?;
    let mut out = Vec::new();
    for &(modes, value) in &tagged {
        let narrower = tagged
            .iter()
            .filter(|(m, _)| *m != modes && m.intersection(modes) == *m)
            .fold(Modes::NONE, |acc, (m, _)| acc.union(*m));
        let modes = modes.without(narrower).without(except);
        if modes.is_empty() {
            continue;
        }
        let kind = if value.starts_with("no_") {
            RestrictionKind::No
        } else if value.starts_with("only_") {
            RestrictionKind::Only
        } else {
            return Err("unknown restriction value");
        };
        out.push(TurnRestriction {
            id: r.id,
            kind,
            modes,
            from,
            via: via.clone(),
            to,
        });
    }
    if out.is_empty() {
        return Err("only for road users roadgen does not model, or all excepted");
    }
    Ok(out)
}

/// The relation's from way, via and to way.
fn members(r: &SourceRelation) -> Result<(i64, Via, i64), &'static str> {
    let of = |role: &str, kind: MemberKind| -> Vec<i64> {
        r.members
            .iter()
            .filter(|m| m.role == role && m.kind == kind)
            .map(|m| m.id)
            .collect()
    };
    let (from, to) = (of("from", MemberKind::Way), of("to", MemberKind::Way));
    let (via_nodes, via_ways) = (of("via", MemberKind::Node), of("via", MemberKind::Way));
    let (&[from], &[to]) = (from.as_slice(), to.as_slice()) else {
        return Err("not one from way and one to way");
    };
    let via = match (via_nodes.as_slice(), via_ways.is_empty()) {
        (&[n], true) => Via::Node(n),
        (&[], false) => Via::Ways(via_ways),
        _ => return Err("no via, or a via node and ways"),
    };
    Ok((from, via, to))
}

/// An incoming or outgoing leg of an Intersection: its road, that road's way, and the node where
/// it meets the Intersection.
pub struct LegEnd {
    pub road: RoadId,
    pub way: i64,
    pub node: i64,
}

/// The movements `restrictions` forbid at `inter` (incoming road, outgoing road, to whom), one
/// per movement and sorted, and the ids of the restrictions applied there; those that concern it
/// but cannot be resolved go to `diag`.
pub fn forbidden_at(
    graph: &RoadGraph,
    restrictions: &[TurnRestriction],
    inter: &Intersection,
    ins: &[LegEnd],
    outs: &[LegEnd],
    diag: &mut Diagnostics,
) -> (Vec<ForbiddenMove>, Vec<i64>) {
    let mut forbidden: BTreeMap<(RoadId, RoadId), Modes> = BTreeMap::new();
    let mut applied = Vec::new();
    for r in restrictions {
        let via_node = match &r.via {
            Via::Node(n) => Some(*n),
            Via::Ways(_) => None,
        };
        // The leg of `way` (arriving or leaving): at the via node where the way has several.
        let pick = |legs: &[LegEnd], way: i64, role: &str| -> Result<RoadId, String> {
            let mut all: Vec<&LegEnd> = legs.iter().filter(|l| l.way == way).collect();
            if all.is_empty() {
                // A from (to) way short enough to lie inside the joined junction: the movement
                // begins (ends) on the leg that meets it there.
                let ends = inside_ends(graph, inter.junction, way);
                all = legs
                    .iter()
                    .filter(|l| ends.contains(&l.node) && Some(l.node) != via_node)
                    .collect();
            }
            let at: Vec<&LegEnd> = match via_node {
                Some(n) if all.len() > 1 => all.iter().copied().filter(|l| l.node == n).collect(),
                _ => all,
            };
            let moving = if role == "from" {
                "arrive by"
            } else {
                "leave by"
            };
            match at.as_slice() {
                [one] => Ok(one.road),
                [] => Err(format!("no lane can {moving} its {role} way there")),
                _ => Err(format!("its {role} way passes through the via")),
            }
        };
        match (pick(ins, r.from, "from"), pick(outs, r.to, "to")) {
            (Ok(from), Ok(to)) => {
                let mut forbid = |to: RoadId| {
                    let m = forbidden.entry((from, to)).or_insert(Modes::NONE);
                    *m = m.union(r.modes);
                };
                match r.kind {
                    RestrictionKind::No => forbid(to),
                    RestrictionKind::Only => outs
                        .iter()
                        .filter(|o| o.road != to)
                        .for_each(|o| forbid(o.road)),
                }
                applied.push(r.id);
            }
            (Err(reason), _) | (_, Err(reason)) => {
                let node = inter.nodes.first().copied().unwrap_or_default();
                diag.warn(&skipped(&reason), || {
                    format!("relation {} at the junction at node {node}", r.id)
                });
            }
        }
    }
    let forbidden = forbidden
        .into_iter()
        .map(|((from, to), modes)| ForbiddenMove { from, to, modes })
        .collect();
    (forbidden, applied)
}

/// The restrictions at each junction: by their via node, or by via ways that lie inside one
/// junction (its internal segments: a dual carriageway's crossing joined into one). A via way
/// from one junction to another (a U-turn across a dual carriageway's median) has no rule in
/// SUMO, whose junctions know only the lane a vehicle arrives by: it is applied where that is
/// exact, as the movement on from the via way at the far junction when the via way is entered
/// from its from way alone ([`across_two`]). The others, and those whose via is not in the
/// network, are skipped with the reason.
pub fn by_junction(
    graph: &RoadGraph,
    diag: &mut Diagnostics,
) -> BTreeMap<JunctionId, Vec<TurnRestriction>> {
    let junction_of: HashMap<i64, JunctionId> = graph
        .nodes
        .iter()
        .map(|n| (n.source_id, n.junction))
        .collect();
    let mut out: BTreeMap<JunctionId, Vec<TurnRestriction>> = BTreeMap::new();
    for r in &graph.restrictions {
        let at = match &r.via {
            Via::Node(n) => junction_of
                .get(n)
                .map(|j| vec![(*j, r.clone())])
                .ok_or("via node not at a junction"),
            Via::Ways(ways) => {
                let inside: BTreeSet<Option<JunctionId>> = graph
                    .segments
                    .iter()
                    .filter(|s| ways.contains(&s.way_id))
                    .map(|s| s.internal_to)
                    .collect();
                match inside.into_iter().collect::<Vec<_>>().as_slice() {
                    [Some(j)] => Ok(vec![(*j, r.clone())]),
                    [] => Err("via way not in the network"),
                    _ => across_two(graph, r),
                }
            }
        };
        match at {
            Ok(list) => {
                for (j, t) in list {
                    out.entry(j).or_default().push(t);
                }
            }
            Err(reason) => diag.warn(&skipped(reason), || format!("relation {}", r.id)),
        }
    }
    out
}

/// A restriction whose one via way runs from junction A, where its from way meets it, to
/// junction B, where its to way leaves it, as restrictions by via node: at B, from the via way
/// onto the to way (`no_*`: forbidden; `only_*`: the only way on), exact when no other way than
/// the from way enters the via way at A (a one-way carriageway's U-turn link); for `only_*` also
/// at A, from the from way onto the via way only. Otherwise the reason it is skipped.
fn across_two(
    graph: &RoadGraph,
    r: &TurnRestriction,
) -> Result<Vec<(JunctionId, TurnRestriction)>, &'static str> {
    let Via::Ways(ways) = &r.via else {
        return Err("no via, or a via node and ways");
    };
    let segs: Vec<_> = graph
        .segments
        .iter()
        .filter(|s| ways.contains(&s.way_id) && s.internal_to.is_none())
        .collect();
    let ([via], [way]) = (segs.as_slice(), ways.as_slice()) else {
        return Err("via ways from one junction to another");
    };
    let junction = |n: roadgen_ir::NodeId| graph.node(n).junction;
    let meets = |way: i64, j: JunctionId| {
        graph.junctions[j].legs.iter().any(|l| {
            let s = &graph.segments[l.segment];
            s.way_id == way && s.id != via.id
        })
    };
    let (ja, jb) = (junction(via.from), junction(via.to));
    // The via way's direction of travel for the restriction: from A (the from way's end).
    let (a, a_node, b, b_node, along) = if meets(r.from, ja) && meets(r.to, jb) {
        (ja, via.from, jb, via.to, true)
    } else if meets(r.from, jb) && meets(r.to, ja) {
        (jb, via.to, ja, via.from, false)
    } else {
        return Err("via way's ends not where its from and to ways meet it");
    };
    if via.attrs.oneway && !along {
        return Err("via way one-way against the restriction");
    }
    let source = |n: roadgen_ir::NodeId| graph.node(n).source_id;
    let mut out = Vec::new();
    if r.kind == RestrictionKind::Only {
        out.push((
            a,
            TurnRestriction {
                via: Via::Node(source(a_node)),
                to: *way,
                ..r.clone()
            },
        ));
    }
    // The ways whose traffic can enter the via way at A: every other leg arriving there.
    let entering: BTreeSet<i64> = graph.junctions[a]
        .legs
        .iter()
        .filter(|l| l.segment != via.id)
        .filter(|l| {
            let s = &graph.segments[l.segment];
            !s.attrs.oneway || l.end == roadgen_ir::End::End
        })
        .map(|l| graph.segments[l.segment].way_id)
        .collect();
    if entering != BTreeSet::from([r.from]) {
        return Err("via way also entered from other ways: SUMO cannot tell its traffic apart");
    }
    out.push((
        b,
        TurnRestriction {
            from: *way,
            via: Via::Node(source(b_node)),
            ..r.clone()
        },
    ));
    Ok(out)
}

/// The input ids of the end nodes of way `way`'s segments inside junction `j`.
fn inside_ends(graph: &RoadGraph, j: JunctionId, way: i64) -> BTreeSet<i64> {
    graph
        .segments
        .iter()
        .filter(|s| s.way_id == way && s.internal_to == Some(j))
        .flat_map(|s| [s.from, s.to])
        .map(|n| graph.node(n).source_id)
        .collect()
}
