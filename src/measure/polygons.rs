//! Link and Intersection polygons that are not simple (self-touching or self-crossing rings).

use super::quality::Quality;
use crate::geometry::polygon::is_simple;
use rayon::prelude::*;
use roadgen_ir::Network;

pub(super) fn count_invalid(net: &Network, q: &mut Quality) {
    q.invalid_link_polygons = net
        .links
        .par_iter()
        .filter(|l| !is_simple(&l.polygon))
        .count() as u64;
    q.invalid_intersection_polygons = net
        .intersections
        .par_iter()
        .filter(|i| !is_simple(&i.polygon))
        .count() as u64;
}
