//! Outline edges as constraints of the triangulation, split where they cross constraints already
//! there. Hand-written over spade's `try_add_constraint`: its own splitting insertion
//! (`add_constraint_and_split`) panics on some of the near-collinear overlaps real road polygons
//! have (an assertion in spade 2.15 on the whole Andorra extract), and a panic is no answer to
//! a user's map.

use super::vertex::{Cdt, Kind, Vertex};
use crate::BuildError;
use spade::Triangulation;
use spade::handles::FixedVertexHandle;

/// Rounds of splitting one outline edge before its rest is given up (counted in `skipped`).
const MAX_DEPTH: usize = 4;

/// Makes `from`–`to` a constraint, split at the constraints it crosses (which are split there as
/// well). Returns the pieces made, in order from `from`.
pub fn add(
    cdt: &mut Cdt,
    from: FixedVertexHandle,
    to: FixedVertexHandle,
    skipped: &mut usize,
) -> Result<Vec<(FixedVertexHandle, FixedVertexHandle)>, BuildError> {
    let mut out = Vec::new();
    add_at(cdt, from, to, 0, skipped, &mut out)?;
    Ok(out)
}

fn add_at(
    cdt: &mut Cdt,
    from: FixedVertexHandle,
    to: FixedVertexHandle,
    depth: usize,
    skipped: &mut usize,
    out: &mut Vec<(FixedVertexHandle, FixedVertexHandle)>,
) -> Result<(), BuildError> {
    if from == to {
        return Ok(());
    }
    let made = cdt.try_add_constraint(from, to);
    if !made.is_empty() {
        out.extend(made.into_iter().map(|e| {
            let e = cdt.directed_edge(e);
            (e.from().fix(), e.to().fix())
        }));
        return Ok(());
    }
    if cdt.exists_constraint(from, to) {
        out.push((from, to));
        return Ok(());
    }
    if depth >= MAX_DEPTH {
        *skipped += 1;
        return Ok(());
    }
    // Where it crosses constraints already there: split both at each crossing.
    let (a, b) = (cdt.vertex(from).position(), cdt.vertex(to).position());
    let mut crossings: Vec<(f64, FixedVertexHandle, FixedVertexHandle)> = cdt
        .get_conflicting_edges_between_vertices(from, to)
        .filter_map(|e| {
            let (c, d) = (e.from().position(), e.to().position());
            crossing(a, b, c, d).map(|t| (t, e.from().fix(), e.to().fix()))
        })
        .collect();
    crossings.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut at = from;
    for (t, c, d) in crossings {
        let p = spade::Point2::new(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y));
        let v = cdt
            .insert(Vertex {
                pos: p,
                h: f64::NAN,
                kind: Kind::Split,
            })
            .map_err(|e| BuildError::Elevation(format!("terrain triangulation: {e:?} at {p:?}")))?;
        // The new vertex may have landed beside the crossed edge rather than on it: then the
        // edge is still whole and is remade through the vertex.
        if let Some(e) = cdt
            .get_edge_from_neighbors(c, d)
            .map(|e| e.as_undirected().fix())
            && cdt.is_constraint_edge(e)
        {
            cdt.remove_constraint_edge(e);
            let mut ignored = Vec::new();
            add_at(cdt, c, v, depth + 1, skipped, &mut ignored)?;
            add_at(cdt, v, d, depth + 1, skipped, &mut ignored)?;
        }
        add_at(cdt, at, v, depth + 1, skipped, out)?;
        at = v;
    }
    add_at(cdt, at, to, depth + 1, skipped, out)
}

/// Where segment a–b crosses c–d, as the parameter along a–b (strictly inside both).
fn crossing(
    a: spade::Point2<f64>,
    b: spade::Point2<f64>,
    c: spade::Point2<f64>,
    d: spade::Point2<f64>,
) -> Option<f64> {
    let (rx, ry) = (b.x - a.x, b.y - a.y);
    let (sx, sy) = (d.x - c.x, d.y - c.y);
    let den = rx * sy - ry * sx;
    if den.abs() < 1e-18 {
        return None;
    }
    let t = ((c.x - a.x) * sy - (c.y - a.y) * sx) / den;
    let u = ((c.x - a.x) * ry - (c.y - a.y) * rx) / den;
    (t > 0.0 && t < 1.0 && u > 0.0 && u < 1.0).then_some(t)
}
