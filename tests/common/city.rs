//! Reads a written `.city.json` back (as plain JSON, independent of the writer's types) and
//! measures what the tests hold it to: the hierarchy, and whether the ground-level road surfaces
//! close on the TIN terrain.

use serde_json::Value;
use std::collections::{BTreeMap, HashMap, HashSet};
use std::path::{Path, PathBuf};

pub fn read(path: &Path) -> Value {
    serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap()
}

#[derive(Debug, Default)]
pub struct CityReport {
    /// City Objects by type and `class` attribute (`Road/section`, `Road/intersection`, `Road`).
    pub objects: BTreeMap<String, usize>,
    /// Triangles under each semantic surface type (`TINRelief` for the terrain).
    pub surfaces: BTreeMap<String, usize>,
    /// Sections without exactly one parent way, or whose way lacks the same `osm_id`.
    pub orphan_sections: usize,
    /// Edges on the outline of the ground-level road area (the union of every section and
    /// Intersection with `ground: true`), and those of them that are not TIN edges.
    pub road_boundary_edges: usize,
    pub boundary_edges_off_tin: usize,
    /// Vertices not referenced by any surface, and repeated vertices.
    pub unused_vertices: usize,
    pub duplicate_vertices: usize,
}

fn triangles(g: &Value) -> impl Iterator<Item = (Vec<u64>, Option<&str>)> + '_ {
    let sem = g.get("semantics");
    g["boundaries"]
        .as_array()
        .unwrap()
        .iter()
        .enumerate()
        .map(move |(k, surface)| {
            let ring: Vec<u64> = surface[0]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_u64().unwrap())
                .collect();
            let kind = sem.and_then(|s| {
                let i = s["values"][k].as_u64()? as usize;
                s["surfaces"][i]["type"].as_str()
            });
            (ring, kind)
        })
}

fn edge(a: u64, b: u64) -> (u64, u64) {
    (a.min(b), a.max(b))
}

pub fn measure(city: &Value) -> CityReport {
    let mut r = CityReport::default();
    let objects = city["CityObjects"].as_object().unwrap();
    let mut tin: HashSet<(u64, u64)> = HashSet::new();
    let mut road_edges: HashMap<(u64, u64), usize> = HashMap::new();
    let mut used: HashSet<u64> = HashSet::new();
    for (id, o) in objects {
        let kind = o["type"].as_str().unwrap();
        let class = o["attributes"]["class"].as_str();
        let key = class.map_or(kind.to_string(), |c| format!("{kind}/{c}"));
        *r.objects.entry(key).or_default() += 1;
        if class == Some("section") {
            let parents = o["parents"].as_array().map_or(0, Vec::len);
            let way = o["parents"][0].as_str().and_then(|p| objects.get(p));
            let same = way.is_some_and(|w| {
                w["attributes"]["osm_id"] == o["attributes"]["osm_id"]
                    && w["children"]
                        .as_array()
                        .is_some_and(|c| c.iter().any(|c| c == id))
            });
            if parents != 1 || !same {
                r.orphan_sections += 1;
            }
        }
        let ground = o["attributes"]["ground"] == true;
        for g in o["geometry"].as_array().into_iter().flatten() {
            for (ring, semantic) in triangles(g) {
                used.extend(&ring);
                let name = semantic.unwrap_or(kind).to_string();
                *r.surfaces.entry(name).or_default() += 1;
                let edges = [0, 1, 2].map(|k| edge(ring[k], ring[(k + 1) % 3]));
                if kind == "TINRelief" {
                    tin.extend(edges);
                } else if ground && semantic == Some("TrafficArea") {
                    for e in edges {
                        *road_edges.entry(e).or_default() += 1;
                    }
                }
            }
        }
    }
    for (e, n) in road_edges {
        if n == 1 {
            r.road_boundary_edges += 1;
            if !tin.contains(&e) {
                r.boundary_edges_off_tin += 1;
            }
        }
    }
    let vertices = city["vertices"].as_array().unwrap();
    r.unused_vertices = (0..vertices.len() as u64)
        .filter(|i| !used.contains(i))
        .count();
    let distinct: HashSet<Vec<i64>> = vertices
        .iter()
        .map(|v| {
            v.as_array()
                .unwrap()
                .iter()
                .map(|c| c.as_i64().unwrap())
                .collect()
        })
        .collect();
    r.duplicate_vertices = vertices.len() - distinct.len();
    r
}

pub fn write(o: &roadgen::Outcome, dir: &Path) -> PathBuf {
    let file = dir.join("out.city.json");
    let mut f = std::fs::File::create(&file).unwrap();
    roadgen_cityjson::write_city_json(o.network(), &mut f).unwrap();
    file
}

/// check-cityjson with `--fail-on-warning`: cjval reports no error and no warning, cjio loads it.
pub fn assert_valid(file: &Path) {
    let Some(checker) = super::shared_tool("check-cityjson") else {
        return;
    };
    let r = super::run_checker(&checker, &[file.to_str().unwrap(), "--fail-on-warning"]);
    assert_eq!(
        r.get("result").map(String::as_str),
        Some("PASS"),
        "{}",
        r["output"]
    );
    assert_eq!(r["cjval_errors"], "0", "{}", r["output"]);
    assert_eq!(r["cjval_warnings"], "0", "{}", r["output"]);
}
