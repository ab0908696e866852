//! The ground mesh as a 3D reader sees it: positions welded where their float32 values are equal
//! (glTF's precision, as `check-gltf --ground` welds them), triangles under 1 mm² or with a
//! repeated vertex, and edges of more than two triangles.

use super::quality::Quality;
use crate::geometry::mesh_repair::triangle_area;
use roadgen_ir::Network;
use std::collections::HashMap;

/// Smaller triangles are degenerate (m², as the checkers count them).
const MIN_AREA: f64 = 1e-6;

pub(super) fn ground_topology(net: &Network, q: &mut Quality) {
    let Some(g) = &net.ground_mesh else { return };
    // Welded as float32, as the glTF writer writes them (x, height, y).
    let mut weld: HashMap<[u32; 3], u32> = HashMap::with_capacity(g.positions.len());
    let mut welded = Vec::with_capacity(g.positions.len());
    let ids: Vec<u32> = g
        .positions
        .iter()
        .map(|p| {
            let f = [p[0] as f32, p[2] as f32, p[1] as f32];
            *weld.entry(f.map(f32::to_bits)).or_insert_with(|| {
                welded.push(f.map(f64::from));
                welded.len() as u32 - 1
            })
        })
        .collect();
    let mut edges: HashMap<(u32, u32), u32> = HashMap::with_capacity(g.triangles.len() * 2);
    for (t, tri) in g.triangles.iter().enumerate() {
        let [a, b, c] = tri.map(|v| ids[v as usize]);
        if a == b
            || b == c
            || a == c
            || triangle_area(welded[a as usize], welded[b as usize], welded[c as usize]) < MIN_AREA
        {
            q.ground_degenerate_triangles += 1;
            let p = g.positions[tri[0] as usize];
            super::quality::example(q, "ground_degenerate_triangles", || {
                format!("triangle {t} at ({:.2}, {:.2})", p[0], p[1])
            });
            if a == b || b == c || a == c {
                continue;
            }
        }
        for (u, v) in [(a, b), (b, c), (c, a)] {
            *edges.entry((u.min(v), u.max(v))).or_insert(0) += 1;
        }
    }
    let mut crowded: Vec<(u32, u32)> = edges
        .into_iter()
        .filter(|&(_, n)| n > 2)
        .map(|(e, _)| e)
        .collect();
    crowded.sort_unstable();
    q.ground_nonmanifold_edges = crowded.len() as u64;
    for (u, _) in crowded {
        let p = welded[u as usize];
        super::quality::example(q, "ground_nonmanifold_edges", || {
            format!("edge at ({:.2}, {:.2})", p[0], p[2])
        });
    }
}
