//! The file's vertex list: integer millimetres from the local origin, each position once.

use std::collections::HashMap;

/// `transform.scale`: millimetres.
pub const SCALE: f64 = 0.001;

#[derive(Default)]
pub struct Vertices {
    index: HashMap<[i64; 3], u32>,
    pub list: Vec<[i64; 3]>,
    /// Triangles left out because two corners fell on one millimetre vertex.
    pub degenerate: usize,
}

impl Vertices {
    /// The triangle's vertex indices, or `None` (and nothing added) when two of its corners round
    /// to the same vertex: such a ring would repeat a point.
    pub fn triangle(&mut self, corners: [[f64; 3]; 3]) -> Option<[u32; 3]> {
        let keys = corners.map(|p| p.map(|c| (c / SCALE).round() as i64));
        if keys[0] == keys[1] || keys[1] == keys[2] || keys[0] == keys[2] {
            self.degenerate += 1;
            return None;
        }
        Some(keys.map(|k| {
            *self.index.entry(k).or_insert_with(|| {
                self.list.push(k);
                (self.list.len() - 1) as u32
            })
        }))
    }

    /// Lowest and highest corner, in the file's integers (`None` when empty).
    pub fn bounds(&self) -> Option<([i64; 3], [i64; 3])> {
        let first = *self.list.first()?;
        Some(self.list.iter().fold((first, first), |(lo, hi), v| {
            (
                [0, 1, 2].map(|k| lo[k].min(v[k])),
                [0, 1, 2].map(|k| hi[k].max(v[k])),
            )
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shared_corners_are_one_vertex_and_slivers_are_dropped() {
        let mut v = Vertices::default();
        let a = v.triangle([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
        let b = v.triangle([[1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0001, 1.0, 0.0]]);
        assert_eq!(a, Some([0, 1, 2]));
        assert_eq!(b, Some([1, 3, 2]));
        let sliver = v.triangle([[5.0, 5.0, 5.0], [5.0004, 5.0, 5.0], [6.0, 5.0, 5.0]]);
        assert_eq!(sliver, None);
        assert_eq!((v.list.len(), v.degenerate), (4, 1));
    }
}
