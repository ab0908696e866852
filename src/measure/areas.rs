//! How large the Intersections are: median, 95th percentile, largest.

use super::quality::Quality;
use crate::geometry::polygon::area;
use roadgen_ir::Network;

pub(super) fn intersection_areas(net: &Network, q: &mut Quality) {
    let mut areas: Vec<f64> = net.intersections.iter().map(|i| area(&i.polygon)).collect();
    areas.sort_by(f64::total_cmp);
    let pick = |f: f64| {
        areas
            .get(((areas.len() as f64 - 1.0) * f).round() as usize)
            .copied()
            .unwrap_or(0.0)
    };
    q.intersection_area_median = pick(0.5);
    q.intersection_area_p95 = pick(0.95);
    q.intersection_area_max = areas.last().copied().unwrap_or(0.0);
}
