//! Degenerate triangles out of a watertight triangle mesh, keeping it watertight and
//! 2-manifold: edges shorter than a limit in plan are collapsed (their two vertices become one),
//! and slivers (a vertex on the opposite edge: the triangle has no area though its edges are long) are
//! flipped away with the triangle across their longest edge. A constrained triangulation makes
//! both where outlines pass millimetres from each other; readers that weld float32 positions see
//! the first as triangles with a repeated vertex, GIS and 3D checkers both as zero-area faces.
//! Written here: the mesh crates at hand (meshopt's simplifier) weld and decimate, but do not
//! promise to keep a labelled seam and the 2-manifold topology the ground check holds.

use std::collections::BTreeSet;

/// What a repair changed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Repaired {
    pub edges_collapsed: u64,
    pub slivers_flipped: u64,
    /// Triangles under `min_area` neither could remove (at the mesh's rim, or where a collapse
    /// would have joined two sheets), left as they were.
    pub left: u64,
}

/// The mesh's limits: edges shorter than `min_edge` in plan (a height field has one height at a
/// point: two vertices a fraction of a millimetre apart at heights a metre apart, where the
/// outlines of two roads side by side at different heights cross, are one point to a reader
/// rounding to float32, and the triangles between them a fold), triangles smaller than
/// `min_area` (3D) or with a vertex nearer than `min_altitude` to the line of its opposite edge
/// (what rounding to float32 makes collinear).
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    pub min_edge: f64,
    pub min_area: f64,
    pub min_altitude: f64,
}

struct Mesh<'a, L> {
    positions: &'a [[f64; 3]],
    triangles: &'a mut Vec<[u32; 3]>,
    labels: &'a mut Vec<L>,
    alive: Vec<bool>,
    /// Live triangles at each vertex.
    around: Vec<Vec<usize>>,
}

/// Repairs the mesh in place (triangles counter-clockwise seen from above); `labels` has one entry
/// per triangle and follows it. Vertices a collapse leaves unused are dropped, and the indices
/// renumbered in their first use order.
pub fn repair<L: Copy>(
    positions: &mut Vec<[f64; 3]>,
    triangles: &mut Vec<[u32; 3]>,
    labels: &mut Vec<L>,
    limits: Limits,
) -> Repaired {
    let mut out = Repaired::default();
    let mut around = vec![Vec::new(); positions.len()];
    for (t, tri) in triangles.iter().enumerate() {
        for &v in tri {
            around[v as usize].push(t);
        }
    }
    let mut m = Mesh {
        positions,
        alive: vec![true; triangles.len()],
        triangles,
        labels,
        around,
    };
    // A cluster of close vertices needs rounds: the edges between what is left of it are new.
    for _ in 0..8 {
        let collapsed = m.collapse_short_edges(limits.min_edge);
        out.edges_collapsed += collapsed;
        if collapsed == 0 {
            break;
        }
    }
    // A flip can leave a sliver behind it (the vertex across was nearly in line too): a few
    // rounds take those.
    for _ in 0..4 {
        let flipped = m.flip_slivers(limits);
        out.slivers_flipped += flipped;
        if flipped == 0 {
            break;
        }
    }
    out.left = (0..m.triangles.len())
        .filter(|&t| {
            let [a, b, c] = m.triangles[t];
            m.alive[t] && (a == b || b == c || a == c || m.area(t) < limits.min_area)
        })
        .count() as u64;
    let alive = std::mem::take(&mut m.alive);
    compact(positions, triangles, labels, &alive);
    out
}

impl<L: Copy> Mesh<'_, L> {
    fn pos(&self, v: u32) -> [f64; 3] {
        self.positions[v as usize]
    }

    fn area(&self, t: usize) -> f64 {
        let [a, b, c] = self.triangles[t].map(|v| self.pos(v));
        triangle_area(a, b, c)
    }

    fn degenerate(&self, t: usize, limits: Limits) -> bool {
        let [a, b, c] = self.triangles[t];
        if a == b || b == c || a == c {
            return true;
        }
        let area = self.area(t);
        let longest = self
            .length(a, b)
            .max(self.length(b, c))
            .max(self.length(c, a));
        area < limits.min_area || 2.0 * area < limits.min_altitude * longest
    }

    fn length(&self, a: u32, b: u32) -> f64 {
        let (p, q) = (self.pos(a), self.pos(b));
        ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
    }

    /// The live triangles with both `a` and `b`.
    fn with_edge(&self, a: u32, b: u32) -> Vec<usize> {
        self.around[a as usize]
            .iter()
            .copied()
            .filter(|&t| self.alive[t] && self.triangles[t].contains(&b))
            .collect()
    }

    fn neighbours(&self, v: u32) -> BTreeSet<u32> {
        self.around[v as usize]
            .iter()
            .filter(|&&t| self.alive[t])
            .flat_map(|&t| self.triangles[t])
            .filter(|&u| u != v)
            .collect()
    }

    /// Whether `v` is on the mesh's rim (an edge of one triangle).
    fn on_rim(&self, v: u32) -> bool {
        self.neighbours(v)
            .into_iter()
            .any(|u| self.with_edge(v, u).len() != 2)
    }

    fn plan_length(&self, a: u32, b: u32) -> f64 {
        let (p, q) = (self.pos(a), self.pos(b));
        (p[0] - q[0]).hypot(p[1] - q[1])
    }

    fn collapse_short_edges(&mut self, min_edge: f64) -> u64 {
        let mut short: Vec<(f64, u32, u32)> = Vec::new();
        for (t, tri) in self.triangles.iter().enumerate() {
            if !self.alive[t] {
                continue;
            }
            for k in 0..3 {
                let (a, b) = (tri[k].min(tri[(k + 1) % 3]), tri[k].max(tri[(k + 1) % 3]));
                let len = self.plan_length(a, b);
                if len < min_edge {
                    short.push((len, a, b));
                }
            }
        }
        short.sort_by(|x, y| x.0.total_cmp(&y.0).then((x.1, x.2).cmp(&(y.1, y.2))));
        short.dedup_by(|x, y| (x.1, x.2) == (y.1, y.2));
        let mut gone = vec![false; self.positions.len()];
        let mut collapsed = 0;
        for (_, a, b) in short {
            if gone[a as usize] || gone[b as usize] {
                continue;
            }
            let shared = self.with_edge(a, b);
            // An inner edge of two triangles, and the link condition: the two vertices'
            // common neighbours are the two apexes, so joining them pinches nothing.
            if shared.len() != 2 || self.on_rim(a) || self.on_rim(b) {
                continue;
            }
            let apexes: BTreeSet<u32> = shared
                .iter()
                .flat_map(|&t| self.triangles[t])
                .filter(|&v| v != a && v != b)
                .collect();
            let common: BTreeSet<u32> = self
                .neighbours(a)
                .intersection(&self.neighbours(b))
                .copied()
                .collect();
            if common != apexes {
                continue;
            }
            // `a` (the earlier vertex) stays where it is; the triangles of `b` turn to it.
            for &t in &shared {
                self.alive[t] = false;
            }
            let moved: Vec<usize> = std::mem::take(&mut self.around[b as usize])
                .into_iter()
                .filter(|&t| self.alive[t])
                .collect();
            for &t in &moved {
                for v in &mut self.triangles[t] {
                    if *v == b {
                        *v = a;
                    }
                }
            }
            self.around[a as usize].extend(moved);
            self.around[a as usize].retain(|&t| self.alive[t]);
            gone[b as usize] = true;
            collapsed += 1;
        }
        collapsed
    }

    fn flip_slivers(&mut self, limits: Limits) -> u64 {
        let mut flipped = 0;
        for t in 0..self.triangles.len() {
            if !self.alive[t] || !self.degenerate(t, limits) {
                continue;
            }
            let tri = self.triangles[t];
            // Rotate to (A, B, C) with AB the longest edge.
            let k = (0..3)
                .max_by(|&i, &j| {
                    let li = self.length(tri[i], tri[(i + 1) % 3]);
                    let lj = self.length(tri[j], tri[(j + 1) % 3]);
                    li.total_cmp(&lj).then(j.cmp(&i))
                })
                .unwrap_or(0);
            let (a, b, c) = (tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]);
            let across: Vec<usize> = self
                .with_edge(a, b)
                .into_iter()
                .filter(|&u| u != t)
                .collect();
            let [u] = across[..] else { continue };
            let other = self.triangles[u];
            let Some(d) = other.iter().copied().find(|&v| v != a && v != b) else {
                continue;
            };
            // The quad A, D, B, C counter-clockwise; its new diagonal D–C.
            let new_t = [a, d, c];
            let new_u = [d, b, c];
            let ccw = |tri: [u32; 3]| {
                let [p, q, r] = tri.map(|v| self.pos(v));
                (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]) > 0.0
            };
            if !ccw(new_t) || !ccw(new_u) || c == d || !self.with_edge(c, d).is_empty() {
                continue;
            }
            self.triangles[t] = new_t;
            self.triangles[u] = new_u;
            // Neither has area from C's side: both are what lay across.
            self.labels[t] = self.labels[u];
            self.around[b as usize].retain(|&x| x != t);
            self.around[a as usize].retain(|&x| x != u);
            self.around[c as usize].push(u);
            self.around[d as usize].push(t);
            flipped += 1;
        }
        flipped
    }
}

/// The area of a triangle in 3D.
pub fn triangle_area(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [
        u[1] * w[2] - u[2] * w[1],
        u[2] * w[0] - u[0] * w[2],
        u[0] * w[1] - u[1] * w[0],
    ];
    0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
}

/// Drops dead triangles and the vertices no live triangle uses; vertices renumbered in their
/// first use order.
fn compact<L: Copy>(
    positions: &mut Vec<[f64; 3]>,
    triangles: &mut Vec<[u32; 3]>,
    labels: &mut Vec<L>,
    alive: &[bool],
) {
    let mut index = vec![u32::MAX; positions.len()];
    let mut new_positions = Vec::with_capacity(positions.len());
    let mut new_triangles = Vec::with_capacity(triangles.len());
    let mut new_labels = Vec::with_capacity(labels.len());
    for (t, tri) in triangles.iter().enumerate() {
        if !alive[t] {
            continue;
        }
        let tri = tri.map(|v| {
            let i = &mut index[v as usize];
            if *i == u32::MAX {
                *i = new_positions.len() as u32;
                new_positions.push(positions[v as usize]);
            }
            *i
        });
        new_triangles.push(tri);
        new_labels.push(labels[t]);
    }
    *positions = new_positions;
    *triangles = new_triangles;
    *labels = new_labels;
}

#[cfg(test)]
mod tests {
    use super::*;

    const LIMITS: Limits = Limits {
        min_edge: 0.01,
        min_area: 1e-6,
        min_altitude: 0.002,
    };

    /// Edges of one triangle, and of two or more (a watertight sheet has none of three).
    fn edge_counts(triangles: &[[u32; 3]]) -> std::collections::BTreeMap<(u32, u32), usize> {
        let mut m = std::collections::BTreeMap::new();
        for t in triangles {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                *m.entry((a.min(b), a.max(b))).or_insert(0) += 1;
            }
        }
        m
    }

    fn area2d(p: &[[f64; 3]], t: [u32; 3]) -> f64 {
        let [a, b, c] = t.map(|v| p[v as usize]);
        0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
    }

    /// A square of four triangles round a centre vertex, with a fifth vertex 1 mm from the
    /// centre (at height `h`) splitting one of them: a 1 mm edge in plan and two tiny triangles.
    fn square_with_a_vertex_beside_its_centre(h: f64) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
        let p = vec![
            [0.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [2.0, 2.0, 0.0],
            [0.0, 2.0, 0.0],
            [1.0, 1.0, 0.0],
            [1.001, 1.0, h],
        ];
        let t = vec![
            [0, 1, 5],
            [0, 5, 4],
            [1, 2, 5],
            [2, 4, 5],
            [2, 3, 4],
            [3, 0, 4],
        ];
        (p, t)
    }

    #[test]
    fn a_short_edge_collapses_and_the_sheet_stays_closed() {
        let (mut p, mut t) = square_with_a_vertex_beside_its_centre(0.0);
        let mut labels: Vec<usize> = (0..t.len()).collect();
        let total: f64 = t.iter().map(|&tri| area2d(&p, tri)).sum();
        let r = repair(&mut p, &mut t, &mut labels, LIMITS);
        assert_eq!(r.edges_collapsed, 1);
        assert_eq!((t.len(), labels.len(), p.len()), (4, 4, 5));
        let after: f64 = t.iter().map(|&tri| area2d(&p, tri)).sum();
        assert!((after - total).abs() < 1e-9, "{after} {total}");
        assert!(t.iter().all(|&tri| area2d(&p, tri) > 0.1));
        // The rim is the square's four edges; every inner edge has two triangles.
        let counts = edge_counts(&t);
        assert_eq!(counts.values().filter(|&&n| n == 1).count(), 4);
        assert!(counts.values().all(|&n| n <= 2));
    }

    /// The same square, with the fifth vertex a metre above the centre (two outlines at
    /// different heights crossing): 1 mm apart in plan, it is collapsed all the same.
    #[test]
    fn an_edge_short_in_plan_collapses_whatever_its_heights() {
        let (mut p, mut t) = square_with_a_vertex_beside_its_centre(1.0);
        let mut labels: Vec<usize> = (0..t.len()).collect();
        let r = repair(&mut p, &mut t, &mut labels, LIMITS);
        assert_eq!((r.edges_collapsed, r.left), (1, 0));
        assert_eq!((t.len(), p.len()), (4, 5));
        assert!(t.iter().all(|&tri| area2d(&p, tri) > 0.1));
        assert!(edge_counts(&t).values().all(|&n| n <= 2));
    }

    /// A triangle whose apex lies on its long edge (a T where an outline meets another) is
    /// flipped with the triangle across: two triangles with area, the label of the one across.
    #[test]
    fn a_sliver_is_flipped_with_the_triangle_across() {
        let mut p = vec![
            [0.0, 0.0, 0.0],
            [4.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [2.0, -2.0, 0.0],
            [2.0, 2.0, 0.0],
        ];
        // The sliver (0, 1, 2) has 2 on its edge 0–1; below it (1, 0, 3), above it two
        // triangles round 2 and 4.
        let mut t = vec![[0, 1, 2], [1, 0, 3], [2, 1, 4], [0, 2, 4]];
        let mut labels = vec!['s', 'r', 't', 't'];
        let r = repair(&mut p, &mut t, &mut labels, LIMITS);
        assert_eq!((r.slivers_flipped, r.left), (1, 0));
        assert_eq!(t.len(), 4);
        assert!(t.iter().all(|&tri| area2d(&p, tri) > 0.1), "{t:?}");
        assert_eq!(labels.iter().filter(|&&l| l == 'r').count(), 2);
        assert!(!labels.contains(&'s'));
        assert!(edge_counts(&t).values().all(|&n| n <= 2));
    }
}
