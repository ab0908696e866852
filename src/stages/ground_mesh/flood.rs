//! Which triangles are road: from each area's constraint pieces (the area on their left) across
//! every edge that is not a constraint. Faces inside two overlapping areas go to the first.

use super::areas::Areas;
use super::vertex::Cdt;
use crate::geometry::polygon;
use roadgen_ir::Point2;
use spade::Triangulation;
use spade::handles::FixedVertexHandle;

pub struct Outlines {
    pieces: Vec<Vec<(FixedVertexHandle, FixedVertexHandle)>>,
}

impl Outlines {
    pub fn new(areas: usize) -> Self {
        Self {
            pieces: vec![Vec::new(); areas],
        }
    }

    pub fn push(&mut self, area: usize, from: FixedVertexHandle, to: FixedVertexHandle) {
        self.pieces[area].push((from, to));
    }
}

/// The area each face (by index, outer face included) lies in, if any. Where an outline does not
/// close the fill (a ring that touches itself after snapping, say) the fill would run out over
/// the terrain: when it covers more than the ring's own area, only the faces whose centroid is
/// inside the ring are kept. Returns the labels and how many areas needed that.
pub fn label(cdt: &Cdt, outlines: &Outlines, areas: &Areas) -> (Vec<Option<usize>>, usize) {
    let n = cdt.num_all_faces();
    let mut labels: Vec<Option<usize>> = vec![None; n];
    let mut seen = vec![u32::MAX; n];
    let mut stack = Vec::new();
    let mut leaks = 0;
    for (k, pieces) in outlines.pieces.iter().enumerate() {
        for &(from, to) in pieces {
            // A later insertion may have split the piece; its parts seed as well as it would.
            let Some(e) = cdt.get_edge_from_neighbors(from, to) else {
                continue;
            };
            if let Some(f) = e.face().as_inner() {
                stack.push(f.fix());
            }
        }
        let mut filled = Vec::new();
        let mut covered = 0.0;
        while let Some(f) = stack.pop() {
            let i = f.index();
            if seen[i] == k as u32 {
                continue;
            }
            seen[i] = k as u32;
            let face = cdt.face(f);
            covered += face.area();
            filled.push(f);
            for e in face.adjacent_edges() {
                if cdt.is_constraint_edge(e.as_undirected().fix()) {
                    continue;
                }
                if let Some(g) = e.rev().face().as_inner()
                    && seen[g.fix().index()] != k as u32
                {
                    stack.push(g.fix());
                }
            }
        }
        if filled.is_empty() {
            continue;
        }
        let ring = &areas.list[k].ring;
        let leaked = covered > 1.01 * polygon::area(ring) + 1.0;
        if leaked {
            leaks += 1;
        }
        for f in filled {
            let i = f.index();
            if labels[i].is_some() {
                continue;
            }
            if leaked {
                let c = cdt.face(f).center();
                if !polygon::contains(ring, Point2::new(c.x, c.y)) {
                    continue;
                }
            }
            labels[i] = Some(k);
        }
    }
    (labels, leaks)
}
