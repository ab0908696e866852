//! Where a profile has its heights: stations along the Seg_Axis, evenly spaced.

use roadgen_ir::Road;

/// Largest station spacing along a Seg_Axis (metres).
pub const STEP: f64 = 5.0;

/// The stations of a Seg_Axis: arc lengths from cut to cut, evenly spaced, at most `STEP` apart.
pub fn stations(r: &Road) -> (f64, f64, usize) {
    let len = (r.cut_end - r.cut_start).max(0.0);
    let n = ((len / STEP).ceil() as usize).max(1);
    (r.cut_start, len / n as f64, n + 1)
}
