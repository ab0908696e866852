//! What both OSM readers share: which ways are roads, and keeping only the nodes they use.

use roadgen_ir::{Diagnostics, SourceData, SourceNode, SourceRelation, SourceWay};
use std::collections::HashSet;

pub(crate) fn is_road(tags: &roadgen_ir::Tags) -> bool {
    roadgen_ir::road_class(tags).is_some()
}

/// A node that may map a public transport stop (the `topology` stage decides which kind, and
/// whether it is asked for): kept even when no road way uses it, as a platform beside the road.
pub(crate) fn is_stop<'a>(mut tags: impl Iterator<Item = (&'a str, &'a str)>) -> bool {
    tags.any(|(k, v)| {
        matches!(
            (k, v),
            ("highway", "bus_stop")
                | ("railway", "tram_stop")
                | ("public_transport", "platform")
                | ("public_transport", "stop_position")
        )
    })
}

/// A turn restriction relation: `type=restriction` or `type=restriction:<vehicle>`.
pub(crate) fn is_restriction(tags: &roadgen_ir::Tags) -> bool {
    tags.get("type")
        .is_some_and(|t| t == "restriction" || t.starts_with("restriction:"))
}

/// Sorts ways and nodes by id, drops duplicates, and keeps only nodes that a way references, and
/// stops.
/// Missing nodes are left for the road graph to report, where it knows the way they belong to.
pub(crate) fn finish(
    mut ways: Vec<SourceWay>,
    mut nodes: Vec<SourceNode>,
    mut relations: Vec<SourceRelation>,
    ways_in_file: u64,
    nodes_in_file: u64,
    mut diagnostics: Diagnostics,
) -> SourceData {
    ways.sort_by_key(|w| w.id);
    let before = ways.len();
    ways.dedup_by_key(|w| w.id);
    for _ in ways.len()..before {
        diagnostics.warn("duplicate way id (first kept)", String::new);
    }
    let used: HashSet<i64> = ways.iter().flat_map(|w| w.nodes.iter().copied()).collect();
    nodes.retain(|n| {
        used.contains(&n.id) || is_stop(n.tags.iter().map(|(k, v)| (k.as_str(), v.as_str())))
    });
    nodes.sort_by_key(|n| n.id);
    nodes.dedup_by_key(|n| n.id);
    relations.sort_by_key(|r| r.id);
    relations.dedup_by_key(|r| r.id);
    SourceData {
        crs: Some(roadgen_ir::SourceCrs::Wgs84),
        nodes,
        ways,
        relations,
        ways_in_file,
        nodes_in_file,
        diagnostics,
    }
}
