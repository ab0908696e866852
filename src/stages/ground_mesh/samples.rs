//! DEM samples for the terrain: a grid at the DEM's own spacing near the roads, every second
//! node farther out and every fourth far away (the triangulation joins the levels), none inside the
//! road area or between a road and its slopes' toes. Without roads, the whole grid.

use super::slopes::{Seam, is_road};
use super::vertex::Cdt;
use crate::dems::Dems;
use roadgen_ir::{BBox, Point2};

/// The finest spacing is used within this many grid steps of a road, the double one within the
/// second; beyond, four steps.
const NEAR_STEPS: f64 = 4.0;
const MID_STEPS: f64 = 16.0;
/// Samples stay this far beyond a slope's toe (metres).
const TOE_CLEARANCE: f64 = 1.0;

pub fn grid(
    extent: BBox,
    dems: &Dems,
    seam: &Seam,
    cdt: &Cdt,
    labels: &[Option<usize>],
) -> Vec<(Point2, f64)> {
    let step = dems.spacing();
    // Nodes on multiples of the step (the same grid whatever the extent), with whole coarse cells.
    let c0 = ((extent.min_x / step).floor() as i64).div_euclid(4) * 4;
    let r0 = ((extent.min_y / step).floor() as i64).div_euclid(4) * 4;
    let c1 = (extent.max_x / step).ceil() as i64;
    let r1 = (extent.max_y / step).ceil() as i64;
    let c1 = c0 + (c1 - c0 + 3) / 4 * 4;
    let r1 = r0 + (r1 - r0 + 3) / 4 * 4;
    let mut out = Vec::new();
    for r in r0..=r1 {
        for c in c0..=c1 {
            let p = Point2::new(c as f64 * step, r as f64 * step);
            let (d, toe) = seam.band(p);
            // Without roads there is nothing to be coarser away from.
            let every = if seam.is_empty() || d < NEAR_STEPS * step {
                1
            } else if d < MID_STEPS * step {
                2
            } else {
                4
            };
            let edge = r == r0 || r == r1 || c == c0 || c == c1;
            if !edge && (c % every != 0 || r % every != 0) {
                continue;
            }
            if d < toe + TOE_CLEARANCE || is_road(cdt, labels, p) {
                continue;
            }
            if let Some(h) = dems.height(p) {
                out.push((p, h));
            }
        }
    }
    out
}
