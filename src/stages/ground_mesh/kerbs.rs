//! The kerbs' step in the ground sheet. The triangulation has one height per vertex, so the
//! raised faces (sidewalks, cycle tracks, walking areas behind the kerb) come out at their
//! surface's height; here they are lifted by `KERB_HEIGHT`, and where one meets the carriageway
//! (a kerb edge: a raised face on one side, a road face at its own height on the other) its
//! vertices are doubled and an upright face joins the two heights, so the sheet stays closed.
//!
//! Around a vertex, its faces fall into groups joined across edges that are not kerb edges. A
//! group of raised faces (and terrain, which follows whatever it meets) gets the vertex lifted; a
//! group holding the carriageway keeps it. Where a kerb ends (one group holds both, as where a
//! sidewalk ends at a road without one) the walkway ramps down to the carriageway at that vertex.

use roadgen_ir::{GroundMesh, KERB_HEIGHT, Paving, Surface};
use std::collections::HashMap;

/// Lifts the raised faces of `mesh` and adds the kerbs' faces; returns how many triangles those
/// are.
pub(super) fn step_up(mesh: &mut GroundMesh) -> usize {
    let flush_road = |m: &GroundMesh, t: usize| {
        m.pavings[t] == Paving::Flush && m.surfaces[t] != Surface::Terrain
    };
    let raised = |m: &GroundMesh, t: usize| m.pavings[t] == Paving::Raised;
    let n = mesh.positions.len();
    let mut touches = vec![false; n];
    for (t, tri) in mesh.triangles.iter().enumerate() {
        if raised(mesh, t) {
            for &v in tri {
                touches[v as usize] = true;
            }
        }
    }
    let mut around: HashMap<u32, Vec<usize>> = HashMap::new();
    for (t, tri) in mesh.triangles.iter().enumerate() {
        for &v in tri {
            if touches[v as usize] {
                around.entry(v).or_default().push(t);
            }
        }
    }
    // Kerb edges as (raised face, its slots of the edge's two ends, the road face, its ends).
    let mut kerb_edges: Vec<(usize, [usize; 2], usize, [u32; 2])> = Vec::new();
    let mut vertices: Vec<u32> = around.keys().copied().collect();
    vertices.sort_unstable();
    for v in vertices {
        let faces = &around[&v];
        // Faces by the other end of each of their edges at v.
        let mut by_edge: HashMap<u32, Vec<usize>> = HashMap::new();
        for (k, &t) in faces.iter().enumerate() {
            for &w in &mesh.triangles[t] {
                if w != v {
                    by_edge.entry(w).or_default().push(k);
                }
            }
        }
        let mut group: Vec<usize> = (0..faces.len()).collect();
        fn root(g: &mut [usize], mut k: usize) -> usize {
            while g[k] != k {
                g[k] = g[g[k]];
                k = g[k];
            }
            k
        }
        let mut ws: Vec<u32> = by_edge.keys().copied().collect();
        ws.sort_unstable();
        for w in ws {
            let pair = &by_edge[&w];
            let [a, b] = pair[..] else { continue };
            let (ta, tb) = (faces[a], faces[b]);
            let kerb = (raised(mesh, ta) && flush_road(mesh, tb))
                || (raised(mesh, tb) && flush_road(mesh, ta));
            if kerb {
                if v < w {
                    let (r, f) = if raised(mesh, ta) { (ta, tb) } else { (tb, ta) };
                    let slot = |x: u32| {
                        mesh.triangles[r]
                            .iter()
                            .position(|&y| y == x)
                            .expect("on it")
                    };
                    kerb_edges.push((r, [slot(v), slot(w)], f, [v, w]));
                }
                continue;
            }
            let (ra, rb) = (root(&mut group, a), root(&mut group, b));
            group[ra] = rb;
        }
        let roots: Vec<usize> = (0..faces.len()).map(|k| root(&mut group, k)).collect();
        let mut holds_road = vec![false; faces.len()];
        for (k, &t) in faces.iter().enumerate() {
            holds_road[roots[k]] |= flush_road(mesh, t);
        }
        if !holds_road.iter().any(|h| *h) {
            // Only walkway and terrain here: the vertex itself goes up.
            mesh.positions[v as usize][2] += KERB_HEIGHT;
            continue;
        }
        let mut lifted: Option<u32> = None;
        for (k, &t) in faces.iter().enumerate() {
            if holds_road[roots[k]] {
                continue;
            }
            let up = *lifted.get_or_insert_with(|| {
                let [x, y, h] = mesh.positions[v as usize];
                mesh.positions.push([x, y, h + KERB_HEIGHT]);
                (mesh.positions.len() - 1) as u32
            });
            for slot in mesh.triangles[t].iter_mut().filter(|s| **s == v) {
                *slot = up;
            }
        }
    }
    let before = mesh.triangles.len();
    for (r, [sa, sb], f, [a, b]) in kerb_edges {
        let (a_up, b_up) = (mesh.triangles[r][sa], mesh.triangles[r][sb]);
        // The road face is on the left of a → b when it runs that way in it (counter-clockwise
        // from above): the face looks left; otherwise the other way round.
        let tri = mesh.triangles[f];
        let forward = (0..3).any(|i| tri[i] == a && tri[(i + 1) % 3] == b);
        let (a, b, a_up, b_up) = if forward {
            (a, b, a_up, b_up)
        } else {
            (b, a, b_up, a_up)
        };
        // Facing left of a → b: the quad b, a, a↑, b↑, less what is not stepped.
        for t in [[b, a, a_up], [b, a_up, b_up]] {
            if t[0] != t[1] && t[1] != t[2] && t[0] != t[2] {
                mesh.triangles.push(t);
                mesh.surfaces.push(mesh.surfaces[f]);
                mesh.pavings.push(Paving::Kerb);
            }
        }
    }
    mesh.triangles.len() - before
}

#[cfg(test)]
mod tests {
    use super::*;
    use roadgen_ir::{BBox, LinkId};

    /// Edges with one face, each as (from, to) sorted.
    fn free_edges(m: &GroundMesh) -> Vec<(u32, u32)> {
        let mut count: HashMap<(u32, u32), u32> = HashMap::new();
        for t in &m.triangles {
            for i in 0..3 {
                let (a, b) = (t[i], t[(i + 1) % 3]);
                *count.entry((a.min(b), a.max(b))).or_default() += 1;
            }
        }
        let mut free: Vec<_> = count
            .into_iter()
            .filter(|(_, c)| *c == 1)
            .map(|(e, _)| e)
            .collect();
        free.sort_unstable();
        free
    }

    #[test]
    fn a_sidewalk_steps_up_and_the_sheet_stays_closed() {
        // A 3 × 1 grid of squares: carriageway, sidewalk, terrain (x 0..3, y 0..1).
        let positions: Vec<[f64; 3]> = (0..8)
            .map(|k| [f64::from(k % 4), f64::from(k / 4), 10.0])
            .collect();
        let square = |x: u32| [[x, x + 1, x + 5], [x, x + 5, x + 4]];
        let triangles: Vec<[u32; 3]> = (0..3).flat_map(square).collect();
        let link = Surface::Link(LinkId::new(0));
        let mut m = GroundMesh {
            positions,
            triangles,
            surfaces: vec![link, link, link, link, Surface::Terrain, Surface::Terrain],
            pavings: [Paving::Flush, Paving::Flush, Paving::Raised, Paving::Raised]
                .into_iter()
                .chain([Paving::Flush; 2])
                .collect(),
            extent: BBox::EMPTY,
            texture: None,
        };
        let rim = free_edges(&m).len();
        assert_eq!(step_up(&mut m), 2, "one quad along x = 1");
        // The kerb's two ends are doubled; the sidewalk's outer edge (shared with the terrain)
        // is lifted in place.
        assert_eq!(m.positions.len(), 10);
        assert_eq!(m.positions[2][2], 10.0 + KERB_HEIGHT);
        assert_eq!(m.positions[1][2], 10.0);
        assert_eq!(m.positions[8][2], 10.0 + KERB_HEIGHT);
        // The kerb face's new edges close it: the rim grows by the two ends of the step.
        assert_eq!(free_edges(&m).len(), rim + 2);
        // It faces the carriageway (−x).
        let t = m.triangles[6].map(|i| m.positions[i as usize]);
        let (u, w) = (
            [0, 1, 2].map(|k| t[1][k] - t[0][k]),
            [0, 1, 2].map(|k| t[2][k] - t[0][k]),
        );
        assert!(u[1] * w[2] - u[2] * w[1] < 0.0);
        assert!(m.pavings[6..].iter().all(|p| *p == Paving::Kerb));
    }
}
