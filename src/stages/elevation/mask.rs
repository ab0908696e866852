//! The paper's segmentation of the DEM by the road area (Ω₁): cells of a grid over the network
//! whose centres lie inside a Link or an Intersection, by scanline filling each polygon (even-odd
//! rule on the cell-centre rows it spans). Kept in the network for meshing the terrain.

use roadgen_ir::{Network, Point2, RoadMask};

/// Side of the mask's cells (metres): finer than any DEM we read, coarse enough for a country.
pub const CELL: f64 = 5.0;

pub fn road_mask(net: &Network) -> RoadMask {
    let b = net.georef.local_bbox;
    let margin = 2.0 * CELL;
    let (x0, y0) = (b.min_x - margin, b.min_y - margin);
    let cols = ((b.max_x + margin - x0) / CELL).ceil() as usize;
    let rows = ((b.max_y + margin - y0) / CELL).ceil() as usize;
    let mut on_road = vec![false; cols * rows];
    let rings = net
        .links
        .iter()
        .map(|l| &l.polygon)
        .chain(net.intersections.iter().map(|i| &i.polygon));
    for ring in rings {
        fill(ring, x0, y0, cols, rows, &mut on_road);
    }
    RoadMask {
        cols,
        rows,
        x0,
        y0,
        cell: CELL,
        on_road,
    }
}

fn fill(ring: &[Point2], x0: f64, y0: f64, cols: usize, rows: usize, out: &mut [bool]) {
    let (lo, hi) = ring
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.y), b.max(p.y))
        });
    let r0 = (((lo - y0) / CELL) - 0.5).ceil().max(0.0) as usize;
    let r1 = ((((hi - y0) / CELL) - 0.5).floor() as i64).min(rows as i64 - 1);
    if r1 < r0 as i64 {
        return;
    }
    let mut xs = Vec::new();
    for row in r0..=r1 as usize {
        let y = y0 + (row as f64 + 0.5) * CELL;
        xs.clear();
        for i in 0..ring.len() {
            let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
            if (a.y <= y) != (b.y <= y) {
                xs.push(a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x));
            }
        }
        xs.sort_by(f64::total_cmp);
        for pair in xs.chunks_exact(2) {
            let c0 = (((pair[0] - x0) / CELL) - 0.5).ceil().max(0.0) as usize;
            let c1 = ((((pair[1] - x0) / CELL) - 0.5).floor() as i64).min(cols as i64 - 1);
            for col in c0 as i64..=c1 {
                out[row * cols + col as usize] = true;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_square_fills_the_cells_whose_centres_it_holds() {
        let mut out = vec![false; 16];
        // 4×4 cells of 5 m from (0, 0); a square from 2 to 13 m holds centres 2.5, 7.5, 12.5.
        let sq = [
            Point2::new(2.0, 2.0),
            Point2::new(13.0, 2.0),
            Point2::new(13.0, 13.0),
            Point2::new(2.0, 13.0),
        ];
        fill(&sq, 0.0, 0.0, 4, 4, &mut out);
        assert_eq!(out.iter().filter(|b| **b).count(), 9);
        assert!(!out[3] && out[0] && out[10]);
    }
}
