use crate::{BBox, Point2};
use serde::Serialize;

/// How the local coordinates of a network map back to the Earth.
///
/// Local coordinates are `projected - origin`, in metres of the CRS given by `proj`. Writers derive what
/// their format needs from this: SUMO's `location` (netOffset = -origin, projParameter = proj),
/// OpenDRIVE's `geoReference` and `offset`, CityJSON's `referenceSystem` and `transform`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Georef {
    /// PROJ string of the projected CRS.
    pub proj: String,
    /// The EPSG code of that CRS, when it has one.
    pub epsg: Option<u32>,
    /// Projected coordinates of local (0, 0).
    pub origin: Point2,
    /// Extent of the data in lon/lat degrees (x = lon, y = lat).
    pub lonlat_bbox: BBox,
    /// Extent of the data in local coordinates.
    pub local_bbox: BBox,
}
