//! Raster readers: DEMs as GeoTIFF (georeference from its GeoKeys, parsed here) and SRTM `.hgt`
//! tiles, plain or zipped; imagery as GeoTIFF or PNG / JPEG with a world file. Each gives a
//! [`SourceDem`] or [`roadgen_ir::SourceImage`] in the file's own CRS; resampling into a network's
//! local CRS is the generation's business.

mod geokeys;
mod geotiff;
mod hgt;
mod imagery;

pub use geotiff::{read_geotiff, write_geotiff};
pub use hgt::{read_hgt, read_hgt_zip};
pub use imagery::read_imagery;

use roadgen_ir::{ReadError, SourceDem};
use std::io::Read;
use std::path::Path;

/// Reads a DEM, recognised by content: TIFF magic, a zip archive (of one `.hgt`), else a bare
/// `.hgt` tile (recognised by its size). `crs`, the user's EPSG code, replaces what a GeoTIFF's
/// GeoKeys say (an `.hgt` tile is lon/lat by definition). A DEM without a single height is an
/// error: there is nothing to fill its voids from.
pub fn read(path: &Path, crs: Option<u32>) -> Result<SourceDem, ReadError> {
    let mut head = [0u8; 4];
    let n = std::fs::File::open(path)
        .and_then(|mut f| f.read(&mut head))
        .map_err(|e| ReadError::new(path, format!("cannot read: {e}")))?;
    let dem = match &head[..n] {
        [b'I', b'I', 42, 0] | [b'M', b'M', 0, 42] => read_geotiff(path, crs),
        [b'P', b'K', 3, 4] => read_hgt_zip(path),
        _ => read_hgt(path),
    }?;
    if dem.values.iter().all(|v| v.is_nan()) {
        return Err(ReadError::new(
            path,
            format!(
                "all {} cells are voids (nodata): no heights to use",
                dem.values.len()
            ),
        ));
    }
    Ok(dem)
}
