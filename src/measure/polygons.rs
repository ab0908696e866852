//! Link and Intersection polygons that are not OGC-valid as a GIS reads them: the ring as the
//! GeoJSON writer writes it (lon/lat rounded to 7 decimals), checked by `geo`'s validation (an
//! implementation of the OGC rules independent of ours, as GEOS applies them). Networks without
//! a projection (local coordinates only) are checked as they are.

use super::quality::Quality;
use crate::projection::LocalProjection;
use geo::Validation;
use rayon::prelude::*;
use roadgen_ir::{Network, Point2};

pub(super) fn count_invalid(net: &Network, q: &mut Quality) {
    let proj = LocalProjection::from_georef(&net.georef).ok();
    let g = &net.georef;
    let invalid = |ring: &Vec<Point2>| {
        let coords: Vec<(f64, f64)> = match &proj {
            Some(proj) => roadgen_geojson::written_ring(&|p| proj.local_to_lonlat(g, p), ring)
                .into_iter()
                .map(|[x, y]| (x, y))
                .collect(),
            None => ring.iter().map(|p| (p.x, p.y)).collect(),
        };
        !geo::Polygon::new(geo::LineString::from(coords), vec![]).is_valid()
    };
    q.invalid_link_polygons = net.links.par_iter().filter(|l| invalid(&l.polygon)).count() as u64;
    q.invalid_intersection_polygons = net
        .intersections
        .par_iter()
        .filter(|i| invalid(&i.polygon))
        .count() as u64;
}
