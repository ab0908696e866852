//! The area of a terrain-only run: the imagery's extent where it overlaps the DEMs, else the DEMs'
//! own, in lon/lat; and that area in the local CRS.

use crate::BuildError;
use crate::projection::{LocalProjection, ProjectionError};
use roadgen_ir::{BBox, Point2, SourceCrs, SourceDem, SourceImage};

/// Points along each side of a box projected to find its extent in another CRS.
const SIDE_SAMPLES: usize = 16;

pub fn lonlat(dems: &[SourceDem], image: Option<&SourceImage>) -> Result<BBox, BuildError> {
    let mut dem_box = BBox::EMPTY;
    for d in dems {
        let b = BBox {
            min_x: d.x0 - d.dx / 2.0,
            max_x: d.x0 + (d.cols as f64 - 0.5) * d.dx,
            min_y: d.y0 - (d.rows as f64 - 0.5) * d.dy,
            max_y: d.y0 + d.dy / 2.0,
        };
        dem_box = dem_box.union(to_lonlat(&d.crs, b)?);
    }
    let Some(img) = image else {
        return Ok(dem_box);
    };
    let b = to_lonlat(&img.crs, img.bounds())?;
    let overlap = BBox {
        min_x: b.min_x.max(dem_box.min_x),
        min_y: b.min_y.max(dem_box.min_y),
        max_x: b.max_x.min(dem_box.max_x),
        max_y: b.max_y.min(dem_box.max_y),
    };
    if overlap.min_x >= overlap.max_x || overlap.min_y >= overlap.max_y {
        return Err(BuildError::Elevation(
            "the imagery and the DEMs do not overlap".into(),
        ));
    }
    Ok(overlap)
}

/// A box in `crs` as a lon/lat box (its sides sampled, so a projected box's curved image is
/// covered).
fn to_lonlat(crs: &SourceCrs, b: BBox) -> Result<BBox, BuildError> {
    if crs.is_wgs84_lonlat() {
        return Ok(b);
    }
    let proj =
        LocalProjection::of_crs(crs).map_err(|e| BuildError::Elevation(format!("{crs}: {e}")))?;
    let mut out = BBox::EMPTY;
    for p in sides(b) {
        let (lon, lat) = proj
            .inverse(p)
            .map_err(|e| BuildError::Elevation(format!("{crs}: {e}")))?;
        out.include(Point2::new(lon, lat));
    }
    Ok(out)
}

/// The lon/lat box in the projection's CRS (projected, not yet local).
pub fn projected(proj: &LocalProjection, lonlat: BBox) -> Result<BBox, ProjectionError> {
    let mut out = BBox::EMPTY;
    for p in sides(lonlat) {
        out.include(proj.forward(p.x, p.y)?);
    }
    Ok(out)
}

fn sides(b: BBox) -> Vec<Point2> {
    let mut out = Vec::with_capacity(4 * SIDE_SAMPLES);
    for k in 0..SIDE_SAMPLES {
        let t = k as f64 / SIDE_SAMPLES as f64;
        let (x, y) = (
            b.min_x + t * (b.max_x - b.min_x),
            b.min_y + t * (b.max_y - b.min_y),
        );
        out.extend([
            Point2::new(x, b.min_y),
            Point2::new(x, b.max_y),
            Point2::new(b.min_x, y),
            Point2::new(b.max_x, y),
        ]);
    }
    out.push(Point2::new(b.max_x, b.max_y));
    out
}
