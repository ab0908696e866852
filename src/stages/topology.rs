//! Stage `topology`: from source ways to the road graph. Selects the road classes that count, projects
//! to the local metric CRS, and splits every way at each node it shares with another way (or with
//! itself), so that segments meet only at their ends. Dead ends are kept.

use super::Context;
use super::at_grade;
use super::grouping;
use crate::BuildError;
use crate::options::BuildOptions;
use crate::projection::{LocalProjection, ToLonLat};
use crate::tags::{self, Direction};
use roadgen_ir::{
    BBox, Diagnostics, Location, Mode, Node, NodeId, Point2, ReadError, RoadGraph, Segment,
    SegmentId, SourceData, SourceWay,
};
use std::collections::{BTreeMap, HashMap};
use std::path::Path;

/// Points closer than this are one point: a zero-length piece of road has no direction.
const SAME_POINT: f64 = 1e-3;

/// What the stage reads: the source and how to take it.
struct Input<'a> {
    input: &'a Path,
    options: &'a BuildOptions,
    source: &'a SourceData,
}

pub fn run(cx: &mut Context, source: &SourceData) -> Result<RoadGraph, BuildError> {
    let b = &Input {
        input: cx.input,
        options: cx.options,
        source,
    };
    let mut diag = Diagnostics::default();
    let mut ways = select_ways(b, &mut diag);
    if ways.is_empty() {
        return Err(no_roads(b));
    }
    let mut positions = project(b, &ways)?;
    cx.stats.joined_at_grade = join_at_grade(b, &mut ways, &mut positions.local, &mut diag);
    // The rule of the road, from where the data is: the tags are read under it (which kerb a
    // bus lane is at).
    let side = crate::driving_side::decide(cx.options.driving_side, &positions.georef.lonlat_bbox);
    let driving = side.side;
    let country = side.country.clone();
    cx.stats.driving_side = Some(side);
    let mut graph = split(
        b,
        &ways,
        &positions.local,
        positions.georef,
        (driving, country),
        &mut diag,
    )?;
    if graph.segments.is_empty() {
        // Every road way was repaired away (missing nodes, one node, zero length): an empty
        // network would have no extent to place it by.
        let repairs: Vec<String> = diag
            .warnings
            .iter()
            .map(|(kind, w)| format!("{} × {kind}", w.count))
            .collect();
        return Err(BuildError::NoRoads {
            file: b.input.to_owned(),
            detail: format!(
                "{} road way{}, none left after the repairs: {}",
                ways.len(),
                if ways.len() == 1 { "" } else { "s" },
                repairs.join("; ")
            ),
        });
    }
    graph.restrictions = super::restrictions::read(&b.source.relations, &mut diag);
    if b.options.stops {
        let projection = (&positions.to_lonlat, &positions.target, graph.georef.origin);
        graph.stops = stop_points(b, &ways, projection)?;
    }
    cx.diagnostics.merge(diag);
    grouping::regroup(&mut graph, None);
    Ok(graph)
}

/// A way chosen for the network, in forward order (`oneway=-1` reversed), with repeated nodes removed.
struct Chosen<'a> {
    way: &'a SourceWay,
    class: &'a str,
    nodes: Vec<i64>,
    reversed: bool,
}

fn select_ways<'a>(b: &'a Input, diag: &mut Diagnostics) -> Vec<Chosen<'a>> {
    let typemap = &b.options.typemap;
    let mut chosen = Vec::new();
    for way in &b.source.ways {
        let Some(class) = roadgen_ir::road_class(&way.tags) else {
            continue;
        };
        let Some(spec) = typemap.class(class) else {
            diag.warn("highway class not in the typemap (way skipped)", || {
                format!("way {}: {class}", way.id)
            });
            continue;
        };
        if !b.options.is_included(class) {
            continue;
        }
        if way.tags.get("area").is_some_and(|v| v == "yes") {
            diag.warn("highway area, not a road axis (way skipped)", || {
                format!("way {}", way.id)
            });
            continue;
        }
        let mut nodes = way.nodes.clone();
        nodes.dedup();
        if nodes.len() < way.nodes.len() {
            diag.warn("way repeats a node in a row (repeat removed)", || {
                format!("way {}", way.id)
            });
        }
        if nodes.len() < 2 {
            diag.warn("way with fewer than two nodes (dropped)", || {
                format!("way {}", way.id)
            });
            continue;
        }
        let reversed = tags::direction(&way.tags, spec) == Direction::Backward;
        if reversed {
            nodes.reverse();
        }
        chosen.push(Chosen {
            way,
            class,
            nodes,
            reversed,
        });
    }
    chosen
}

/// Ways crossing on one level without a shared node joined where they cross ([`at_grade`]).
fn join_at_grade(
    b: &Input,
    ways: &mut [Chosen],
    pos: &mut HashMap<i64, Point2>,
    diag: &mut Diagnostics,
) -> u64 {
    let typemap = &b.options.typemap;
    let lowest = b.source.nodes.iter().map(|n| n.id).min().unwrap_or(0);
    let mut repair: Vec<at_grade::Way> = ways
        .iter_mut()
        .map(|w| at_grade::Way {
            way: w.way,
            path: typemap.class(w.class).is_some_and(|s| {
                let (on_foot, cycling) = (
                    s.allow.contains(Mode::Pedestrian),
                    s.allow.contains(Mode::Bicycle),
                );
                !s.allow.contains(Mode::Car) && (on_foot || cycling)
            }),
            nodes: &mut w.nodes,
        })
        .collect();
    at_grade::join(&mut repair, pos, lowest, diag)
}

fn no_roads(b: &Input) -> BuildError {
    let mut classes: BTreeMap<&str, u64> = BTreeMap::new();
    for w in &b.source.ways {
        if let Some(c) = roadgen_ir::road_class(&w.tags) {
            *classes.entry(c).or_default() += 1;
        }
    }
    let seen = if classes.is_empty() {
        format!(
            "the file has {} ways, none with a road class (highway=*)",
            b.source.ways_in_file
        )
    } else {
        let list: Vec<String> = classes.iter().map(|(c, n)| format!("{c} {n}")).collect();
        format!(
            "road classes present but not drivable: {}; --classes adds them",
            list.join(", ")
        )
    };
    BuildError::NoRoads {
        file: b.input.to_owned(),
        detail: seen,
    }
}

struct Positions {
    local: HashMap<i64, Point2>,
    georef: roadgen_ir::Georef,
    /// The source's CRS to lon/lat, and lon/lat to the local CRS, for points off the ways.
    to_lonlat: ToLonLat,
    target: LocalProjection,
}

/// The public transport stops of the source in local coordinates, those on a road way marked.
fn stop_points(
    b: &Input,
    ways: &[Chosen],
    (to_lonlat, target, origin): (&ToLonLat, &LocalProjection, Point2),
) -> Result<Vec<roadgen_ir::StopPoint>, BuildError> {
    let on_road: std::collections::HashSet<i64> =
        ways.iter().flat_map(|w| w.nodes.iter().copied()).collect();
    let mut out = Vec::new();
    for n in &b.source.nodes {
        let Some(kind) = tags::stop_kind(&n.tags) else {
            continue;
        };
        let fail = |e| BuildError::Projection {
            file: b.input.to_owned(),
            source: e,
        };
        let (lon, lat) = to_lonlat.apply(n.x, n.y).map_err(fail)?;
        let q = target.forward(lon, lat).map_err(fail)?;
        out.push(roadgen_ir::StopPoint {
            node: n.id,
            pos: Point2::new(q.x - origin.x, q.y - origin.y),
            name: n.tags.get("name").cloned(),
            kind,
            on_road: on_road.contains(&n.id),
        });
    }
    Ok(out)
}

/// Local coordinates of every node the chosen ways use.
fn project(b: &Input, ways: &[Chosen]) -> Result<Positions, BuildError> {
    let crs = b
        .options
        .source_crs
        .clone()
        .or_else(|| b.source.crs.clone())
        .unwrap_or(roadgen_ir::SourceCrs::Wgs84);
    let to_lonlat = ToLonLat::new(&crs).map_err(|e| BuildError::Projection {
        file: b.input.to_owned(),
        source: e,
    })?;
    let mut lonlat: HashMap<i64, Point2> = HashMap::new();
    let mut lonlat_bbox = BBox::EMPTY;
    for w in ways {
        for &id in &w.nodes {
            if lonlat.contains_key(&id) {
                continue;
            }
            let Some(n) = b.source.node(id) else {
                if b.options.allow_missing_nodes {
                    continue;
                }
                return Err(BuildError::Input(
                    ReadError::new(
                        b.input,
                        format!("references node {id}, which is not in the file (a clipped extract? --allow-missing-nodes cuts such ways)"),
                    )
                    .at(Location::Element { kind: "way", id: w.way.id }),
                ));
            };
            let (lon, lat) = to_lonlat
                .apply(n.x, n.y)
                .map_err(|e| BuildError::Projection {
                    file: b.input.to_owned(),
                    source: e,
                })?;
            if !(lon.abs() <= 180.0 && lat.abs() <= 90.0) {
                return Err(BuildError::Input(
                    ReadError::new(
                        b.input,
                        format!(
                            "coordinates out of range after conversion to lon/lat: {lon}, {lat}"
                        ),
                    )
                    .at(Location::Element { kind: "node", id }),
                ));
            }
            let p = Point2::new(lon, lat);
            lonlat_bbox.include(p);
            lonlat.insert(id, p);
        }
    }
    let target = LocalProjection::new(b.options.crs, lonlat_bbox.centre()).map_err(|e| {
        BuildError::Projection {
            file: b.input.to_owned(),
            source: e,
        }
    })?;
    let mut projected = HashMap::with_capacity(lonlat.len());
    let mut projected_bbox = BBox::EMPTY;
    for (&id, p) in &lonlat {
        let q = target
            .forward(p.x, p.y)
            .map_err(|e| BuildError::Projection {
                file: b.input.to_owned(),
                source: e,
            })?;
        projected_bbox.include(q);
        projected.insert(id, q);
    }
    let georef = target.georef(projected_bbox, lonlat_bbox);
    let origin = georef.origin;
    let local = projected
        .into_iter()
        .map(|(id, q)| (id, Point2::new(q.x - origin.x, q.y - origin.y)))
        .collect();
    Ok(Positions {
        local,
        georef,
        to_lonlat,
        target,
    })
}

/// Splits the chosen ways into segments at shared nodes.
fn split(
    b: &Input,
    ways: &[Chosen],
    pos: &HashMap<i64, Point2>,
    georef: roadgen_ir::Georef,
    (side, country): (roadgen_ir::DrivingSide, Option<String>),
    diag: &mut Diagnostics,
) -> Result<RoadGraph, BuildError> {
    // A way cut at missing nodes (only with --allow-missing-nodes) becomes several runs.
    let mut runs: Vec<(&Chosen, Vec<i64>)> = Vec::new();
    for w in ways {
        let mut run = Vec::new();
        for &id in &w.nodes {
            if pos.contains_key(&id) {
                run.push(id);
            } else {
                diag.warn("way cut at a node missing from the file", || {
                    format!("way {} at node {id}", w.way.id)
                });
                if run.len() >= 2 {
                    runs.push((w, std::mem::take(&mut run)));
                }
                run.clear();
            }
        }
        if run.len() >= 2 {
            runs.push((w, run));
        }
    }

    // Nodes used more than once (by two ways, or twice by one) and every run's ends split.
    let mut uses: HashMap<i64, u32> = HashMap::new();
    for (_, run) in &runs {
        for &id in run {
            *uses.entry(id).or_default() += 1;
        }
        *uses.entry(run[0]).or_default() += 1;
        *uses.entry(*run.last().expect("two nodes")).or_default() += 1;
    }
    // With sidewalks, a mapped crossing far from both ends of its piece becomes a graph node of
    // its own (a junction of two legs where the crossing is); nearer one, it belongs to the
    // junction there.
    let mid_block = if b.options.sidewalks {
        mid_block_crossings(&runs, &uses, pos, |id| {
            b.source.node(id).and_then(|n| crossing_kind(&n.tags))
        })
    } else {
        Default::default()
    };
    let splits = |id: i64| uses[&id] >= 2 || mid_block.contains(&id);

    // Pieces between split nodes, with the source node ids along them.
    let mut pieces: Vec<(&Chosen, Vec<i64>)> = Vec::new();
    for (w, run) in &runs {
        let mut start = 0;
        for i in 1..run.len() {
            if splits(run[i]) {
                let piece = run[start..=i].to_vec();
                if piece[0] == piece[piece.len() - 1] {
                    // A loop closing on itself (a turning loop, a ring with one exit): cut it in
                    // two at its middle node so no segment starts and ends at the same node.
                    let mid = piece.len() / 2;
                    pieces.push((w, piece[..=mid].to_vec()));
                    pieces.push((w, piece[mid..].to_vec()));
                } else {
                    pieces.push((w, piece));
                }
                start = i;
            }
        }
    }

    // Graph nodes, numbered in source id order.
    let mut node_ids: BTreeMap<i64, NodeId> = BTreeMap::new();
    for (_, piece) in &pieces {
        node_ids.insert(piece[0], NodeId::new(0));
        node_ids.insert(piece[piece.len() - 1], NodeId::new(0));
    }
    let mut nodes = Vec::with_capacity(node_ids.len());
    for (i, (&sid, nid)) in node_ids.iter_mut().enumerate() {
        *nid = NodeId::new(i);
        // A node the at-grade repair added has no tags.
        let no_tags = roadgen_ir::Tags::default();
        let tags = b.source.node(sid).map_or(&no_tags, |n| &n.tags);
        let crossing = crossing_kind(tags).filter(|_| b.options.sidewalks);
        nodes.push(Node {
            id: *nid,
            source_id: sid,
            pos: pos[&sid],
            // A crossing with its own lights, mapped apart from any junction's signals.
            traffic_signals: is_signal(tags) || crossing == Some(roadgen_ir::CrossingKind::Signals),
            sign: priority_sign(tags, sid),
            crossing,
            junction: roadgen_ir::JunctionId::new(0),
        });
    }

    let mut segments = Vec::with_capacity(pieces.len());
    let mut attrs_cache: HashMap<i64, roadgen_ir::RoadAttrs> = HashMap::new();
    for (w, piece) in pieces {
        let spec = b
            .options
            .typemap
            .class(w.class)
            .expect("selected ways have a class");
        let attrs = attrs_cache
            .entry(w.way.id)
            .or_insert_with(|| {
                let way = tags::Way {
                    id: w.way.id,
                    tags: &w.way.tags,
                    class: w.class,
                    spec,
                    reversed: w.reversed,
                    country: country.as_deref(),
                };
                let mut attrs = tags::road_attrs(&way, &b.options.typemap, side, diag);
                if b.options.sidewalks {
                    crate::sidewalks::add(&mut attrs, &way, diag);
                }
                if b.options.is_included("tram") {
                    crate::trams::embed(&mut attrs, &way, side);
                }
                if b.options.cycleways.any() {
                    let guess = b.options.cycleways == crate::options::Cycleways::Guessed;
                    crate::cycleways::add(&mut attrs, &way, side, guess, diag);
                }
                attrs
            })
            .clone();
        let mut points: Vec<Point2> = Vec::with_capacity(piece.len());
        let mut signals = Vec::new();
        let mut signs = Vec::new();
        let mut crossings = Vec::new();
        let last = piece.len() - 1;
        let mut merged_at = None;
        for (i, &sid) in piece.iter().enumerate() {
            let p = pos[&sid];
            if let Some(prev) = points.last()
                && prev.distance(p) < SAME_POINT
            {
                merged_at.get_or_insert(sid);
                if i == last {
                    // Keep the end node's own position so the segment ends exactly on it.
                    *points.last_mut().expect("nonempty") = p;
                }
                continue;
            }
            if i > 0 && i < last && b.source.node(sid).is_some_and(|n| is_signal(&n.tags)) {
                signals.push(points.len() as u32);
            }
            if b.options.sidewalks
                && i > 0
                && i < last
                && let Some(kind) = b.source.node(sid).and_then(|n| crossing_kind(&n.tags))
            {
                crossings.push(roadgen_ir::SegmentCrossing {
                    index: points.len() as u32,
                    kind,
                });
            }
            if i > 0
                && i < last
                && let Some(n) = b.source.node(sid)
                && let Some(sign) = priority_sign(&n.tags, sid)
            {
                // direction=* is relative to the way as mapped; a reversed way runs the other way.
                let towards_end = match n.tags.get("direction").map(String::as_str) {
                    Some("forward") => Some(!w.reversed),
                    Some("backward") => Some(w.reversed),
                    _ => None,
                };
                signs.push(roadgen_ir::SegmentSign {
                    index: points.len() as u32,
                    towards_end,
                    sign,
                });
            }
            points.push(p);
        }
        if points.len() < 2 {
            diag.warn("zero-length segment (dropped)", || {
                format!("way {} at node {}", w.way.id, piece[0])
            });
            continue;
        }
        if let Some(node) = merged_at {
            diag.warn(
                "way with consecutive nodes at the same place (one point kept)",
                || format!("way {} at node {node}", w.way.id),
            );
        }
        // turn:lanes describe the approach to the junction at the way's end (forward) or start
        // (backward), not every junction along the way.
        let mut attrs = attrs;
        if piece[last] != *w.nodes.last().expect("two nodes") {
            attrs.turn_lanes_forward = None;
        }
        if piece[0] != w.nodes[0] {
            attrs.turn_lanes_backward = None;
        }
        segments.push(Segment {
            id: SegmentId::new(segments.len()),
            way_id: w.way.id,
            from: node_ids[&piece[0]],
            to: node_ids[&piece[last]],
            points,
            signals,
            signs,
            crossings,
            attrs,
            internal_to: None,
        });
    }

    // Nodes left without segments (all theirs were zero-length) are dropped and renumbered.
    let mut used = vec![false; nodes.len()];
    for s in &segments {
        used[s.from.index()] = true;
        used[s.to.index()] = true;
    }
    if used.iter().any(|u| !u) {
        let mut renumber: Vec<Option<NodeId>> = vec![None; nodes.len()];
        let mut kept = Vec::new();
        for (n, u) in nodes.into_iter().zip(&used) {
            if *u {
                let id = NodeId::new(kept.len());
                renumber[n.id.index()] = Some(id);
                kept.push(Node { id, ..n });
            }
        }
        let new = |id: NodeId| renumber[id.index()].expect("a segment's nodes are used");
        for s in &mut segments {
            s.from = new(s.from);
            s.to = new(s.to);
        }
        nodes = kept;
    }

    Ok(RoadGraph {
        georef,
        nodes,
        segments,
        junctions: Vec::new(),
        restrictions: Vec::new(),
        stops: Vec::new(),
    })
}

/// A `highway=stop` or `highway=give_way` node's sign (`stop=all`: an all-way stop).
fn priority_sign(tags: &roadgen_ir::Tags, node: i64) -> Option<roadgen_ir::ApproachSign> {
    use roadgen_ir::PrioritySign;
    let kind = match tags.get("highway").map(String::as_str) {
        Some("stop") => PrioritySign::Stop,
        Some("give_way") => PrioritySign::GiveWay,
        _ => return None,
    };
    Some(roadgen_ir::ApproachSign {
        kind,
        node,
        all_way: kind == PrioritySign::Stop && tags.get("stop").is_some_and(|v| v == "all"),
    })
}

/// Mapped crossings nearer than this to a junction along their road (metres) are that
/// junction's crossing over the road (where pedestrians cross beside it); farther ones stand on
/// their own.
pub const CROSSING_AT_JUNCTION: f64 = 20.0;

/// The crossing mapped on a node, by how it is marked: `highway=crossing` (or a signal node with
/// `crossing=*`) with `crossing=*`, `crossing:markings=*`, `crossing:signals=*` or
/// `crossing_ref=*`. Untagged, or unknown values: unmarked (no right of way is assumed).
/// `crossing=no` and `informal` are not crossings.
pub fn crossing_kind(tags: &roadgen_ir::Tags) -> Option<roadgen_ir::CrossingKind> {
    use roadgen_ir::CrossingKind::{Signals, Unmarked, Zebra};
    let value = |k: &str| tags.get(k).map(String::as_str);
    let crossing = value("crossing");
    let on_node = match value("highway") {
        Some("crossing") => true,
        Some("traffic_signals") => crossing.is_some(),
        _ => false,
    };
    if !on_node || matches!(crossing, Some("no" | "informal")) {
        return None;
    }
    let signals = crossing == Some("traffic_signals")
        || value("crossing:signals") == Some("yes")
        || value("highway") == Some("traffic_signals");
    let marked = matches!(crossing, Some("zebra" | "marked" | "uncontrolled"))
        || value("crossing_ref") == Some("zebra")
        || value("crossing:markings").is_some_and(|m| m != "no");
    Some(if signals {
        Signals
    } else if marked {
        Zebra
    } else {
        Unmarked
    })
}

/// The crossing nodes of the runs that lie at least [`CROSSING_AT_JUNCTION`] along the run from
/// every node that splits it (and from its ends).
fn mid_block_crossings(
    runs: &[(&Chosen, Vec<i64>)],
    uses: &HashMap<i64, u32>,
    pos: &HashMap<i64, Point2>,
    kind: impl Fn(i64) -> Option<roadgen_ir::CrossingKind>,
) -> std::collections::HashSet<i64> {
    let mut out = std::collections::HashSet::new();
    for (_, run) in runs {
        let pts: Vec<Point2> = run.iter().map(|id| pos[id]).collect();
        let st = crate::geometry::polyline::stations(&pts);
        let split_at: Vec<f64> = (0..run.len())
            .filter(|&i| uses[&run[i]] >= 2)
            .map(|i| st[i])
            .collect();
        for i in 1..run.len() - 1 {
            if kind(run[i]).is_none() {
                continue;
            }
            let clear = split_at
                .iter()
                .all(|s| (s - st[i]).abs() >= CROSSING_AT_JUNCTION);
            if clear {
                out.insert(run[i]);
            }
        }
    }
    out
}

fn is_signal(tags: &roadgen_ir::Tags) -> bool {
    tags.get("highway").is_some_and(|v| v == "traffic_signals")
}
