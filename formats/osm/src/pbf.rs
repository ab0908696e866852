//! OSM PBF reader on osmpbf. Blobs are read in order, then decoded in parallel twice: once for the
//! road ways, once for the nodes those ways use (PBF stores nodes before ways, so one pass cannot know
//! which nodes to keep).

use crate::collect::{finish, is_restriction, is_road};
use osmpbf::{BlobDecode, BlobReader, Element, PrimitiveBlock};
use rayon::prelude::*;
use roadgen_ir::{
    Diagnostics, Location, Member, MemberKind, ReadError, SourceData, SourceNode, SourceRelation,
    SourceWay, Tags,
};
use std::collections::HashSet;
use std::path::Path;

pub fn read_pbf(path: &Path) -> Result<SourceData, ReadError> {
    let blobs = read_blobs(path)?;
    let decode = |blob: &osmpbf::Blob| -> Result<Option<PrimitiveBlock>, ReadError> {
        let offset = blob.offset().map_or(0, |o| o.0);
        match blob.decode() {
            Ok(BlobDecode::OsmData(block)) => Ok(Some(block)),
            Ok(_) => Ok(None),
            Err(e) => Err(ReadError::new(path, format!("cannot decode PBF blob: {e}"))
                .at(Location::Byte(offset))),
        }
    };

    // Pass 1: road ways, and how many elements the file holds.
    type Block = (Vec<SourceWay>, Vec<SourceRelation>, u64, u64);
    let per_block: Vec<Block> = blobs
        .par_iter()
        .map(|blob| {
            let Some(block) = decode(blob)? else {
                return Ok((Vec::new(), Vec::new(), 0, 0));
            };
            let (mut ways, mut relations, mut n_ways, mut n_nodes) =
                (Vec::new(), Vec::new(), 0u64, 0u64);
            block.for_each_element(|el| match el {
                Element::Way(w) => {
                    n_ways += 1;
                    let tags: Tags = w
                        .tags()
                        .map(|(k, v)| (k.to_owned(), v.to_owned()))
                        .collect();
                    if is_road(&tags) {
                        ways.push(SourceWay {
                            id: w.id(),
                            nodes: w.refs().collect(),
                            tags,
                        });
                    }
                }
                Element::Node(_) | Element::DenseNode(_) => n_nodes += 1,
                Element::Relation(r) => {
                    let tags: Tags = r
                        .tags()
                        .map(|(k, v)| (k.to_owned(), v.to_owned()))
                        .collect();
                    if is_restriction(&tags) {
                        let members = r
                            .members()
                            .map(|m| Member {
                                kind: match m.member_type {
                                    osmpbf::RelMemberType::Node => MemberKind::Node,
                                    osmpbf::RelMemberType::Way => MemberKind::Way,
                                    osmpbf::RelMemberType::Relation => MemberKind::Relation,
                                },
                                id: m.member_id,
                                role: m.role().unwrap_or_default().to_owned(),
                            })
                            .collect();
                        relations.push(SourceRelation {
                            id: r.id(),
                            members,
                            tags,
                        });
                    }
                }
            });
            Ok((ways, relations, n_ways, n_nodes))
        })
        .collect::<Result<_, ReadError>>()?;
    let ways_in_file = per_block.iter().map(|b| b.2).sum();
    let nodes_in_file = per_block.iter().map(|b| b.3).sum();
    let mut ways: Vec<SourceWay> = Vec::new();
    let mut relations: Vec<SourceRelation> = Vec::new();
    for (w, r, _, _) in per_block {
        ways.extend(w);
        relations.extend(r);
    }
    let used: HashSet<i64> = ways.iter().flat_map(|w| w.nodes.iter().copied()).collect();

    // Pass 2: the nodes the ways use, with their tags.
    let nodes: Vec<SourceNode> = blobs
        .par_iter()
        .map(|blob| {
            let Some(block) = decode(blob)? else {
                return Ok(Vec::new());
            };
            let mut nodes = Vec::new();
            let mut keep =
                |id: i64, lat: f64, lon: f64, tags: &mut dyn Iterator<Item = (&str, &str)>| {
                    let tags: Vec<(&str, &str)> = tags.collect();
                    if used.contains(&id) || crate::collect::is_stop(tags.iter().copied()) {
                        let tags = tags
                            .into_iter()
                            .map(|(k, v)| (k.to_owned(), v.to_owned()))
                            .collect();
                        nodes.push(SourceNode {
                            id,
                            x: lon,
                            y: lat,
                            tags,
                        });
                    }
                };
            block.for_each_element(|el| match el {
                // OSM stores 1e-7 degrees; dividing those integers gives the same f64 as parsing
                // the XML's decimal text, so an extract reads the same from .osm and .osm.pbf.
                Element::DenseNode(n) => keep(
                    n.id(),
                    f64::from(n.decimicro_lat()) / 1e7,
                    f64::from(n.decimicro_lon()) / 1e7,
                    &mut n.tags(),
                ),
                Element::Node(n) => keep(
                    n.id(),
                    f64::from(n.decimicro_lat()) / 1e7,
                    f64::from(n.decimicro_lon()) / 1e7,
                    &mut n.tags(),
                ),
                _ => {}
            });
            Ok(nodes)
        })
        .collect::<Result<Vec<_>, ReadError>>()?
        .into_iter()
        .flatten()
        .collect();

    let mut diag = Diagnostics::default();
    for n in &nodes {
        if !(n.y.abs() <= 90.0 && n.x.abs() <= 180.0) {
            return Err(ReadError::new(
                path,
                format!("coordinates out of range: lat {} lon {}", n.y, n.x),
            )
            .at(Location::Element {
                kind: "node",
                id: n.id,
            }));
        }
    }
    if blobs.is_empty() {
        diag.warn("PBF file without data blobs", String::new);
    }
    Ok(finish(
        ways,
        nodes,
        relations,
        ways_in_file,
        nodes_in_file,
        diag,
    ))
}

/// Reads every blob with its byte offset; a truncated or corrupt file fails here with the offset of
/// the blob that could not be read.
fn read_blobs(path: &Path) -> Result<Vec<osmpbf::Blob>, ReadError> {
    let mut reader = BlobReader::seekable_from_path(path)
        .map_err(|e| ReadError::new(path, format!("cannot open: {e}")))?;
    let mut blobs = Vec::new();
    let mut offset = 0u64;
    let mut saw_header = false;
    for blob in &mut reader {
        let blob = blob.map_err(|e| {
            ReadError::new(path, format!("truncated or corrupt PBF blob: {e}"))
                .at(Location::Byte(offset))
        })?;
        if let Some(o) = blob.offset() {
            offset = o.0;
        }
        match blob.get_type() {
            osmpbf::BlobType::OsmHeader => saw_header = true,
            osmpbf::BlobType::OsmData => blobs.push(blob),
            osmpbf::BlobType::Unknown(_) => {}
        }
    }
    if !saw_header {
        return Err(
            ReadError::new(path, "not an OSM PBF file: no OSMHeader blob").at(Location::Byte(0)),
        );
    }
    Ok(blobs)
}
