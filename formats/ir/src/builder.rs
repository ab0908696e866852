//! Building [`SourceData`] from plain polylines, for formats that have no node ids (shapefile,
//! GeoJSON): vertices with exactly the same coordinates become one node, which is how those formats
//! express that two roads are connected.

use crate::{Diagnostics, SourceCrs, SourceData, SourceNode, SourceWay, Tags};
use std::collections::HashMap;

#[derive(Default)]
pub struct LineSetBuilder {
    node_ids: HashMap<(u64, u64), i64>,
    nodes: Vec<SourceNode>,
    ways: Vec<SourceWay>,
    vertices: u64,
    pub diagnostics: Diagnostics,
}

impl LineSetBuilder {
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a polyline. Ids need not be unique across calls; duplicates are renumbered past the
    /// largest id at [`LineSetBuilder::finish`].
    pub fn add_line(&mut self, id: i64, coords: impl IntoIterator<Item = (f64, f64)>, tags: Tags) {
        let mut nodes = Vec::new();
        for (x, y) in coords {
            self.vertices += 1;
            // -0.0 and 0.0 are the same place.
            let key = ((x + 0.0).to_bits(), (y + 0.0).to_bits());
            let next = self.nodes.len() as i64 + 1;
            let nid = *self.node_ids.entry(key).or_insert(next);
            if nid == next {
                self.nodes.push(SourceNode {
                    id: nid,
                    x,
                    y,
                    tags: Tags::new(),
                });
            }
            nodes.push(nid);
        }
        self.ways.push(SourceWay { id, nodes, tags });
    }

    pub fn finish(mut self, crs: SourceCrs) -> SourceData {
        let ways_in_file = self.ways.len() as u64;
        self.ways.sort_by_key(|w| w.id);
        let mut next = self.ways.last().map_or(1, |w| w.id + 1);
        for i in 1..self.ways.len() {
            if self.ways[i].id == self.ways[i - 1].id {
                let old = self.ways[i].id;
                self.diagnostics
                    .warn("duplicate feature id (renumbered)", || format!("id {old}"));
                self.ways[i].id = next;
                next += 1;
            }
        }
        self.ways.sort_by_key(|w| w.id);
        SourceData {
            crs: Some(crs),
            nodes: self.nodes,
            ways: self.ways,
            relations: Vec::new(),
            ways_in_file,
            nodes_in_file: self.vertices,
            diagnostics: self.diagnostics,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shared_coordinates_become_one_node_and_ids_stay_unique() {
        let mut b = LineSetBuilder::new();
        b.add_line(7, [(0.0, 0.0), (1.0, 0.0)], Tags::new());
        b.add_line(7, [(1.0, 0.0), (1.0, 1.0)], Tags::new());
        b.add_line(3, [(-0.0, 0.0), (1.0, 1.0)], Tags::new());
        let d = b.finish(SourceCrs::Wgs84);
        assert_eq!(d.nodes.len(), 3);
        let ids: Vec<i64> = d.ways.iter().map(|w| w.id).collect();
        assert_eq!(ids, vec![3, 7, 8]);
        assert_eq!(d.ways[0].nodes, vec![1, 3]);
        assert_eq!(d.diagnostics.count("duplicate feature id (renumbered)"), 1);
    }
}
