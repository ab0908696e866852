//! GeoTIFF DEMs: pixels through the `tiff` crate, georeference from the GeoTIFF tags, parsed here
//! (no maintained crate reads GeoKeys without GDAL): `ModelPixelScale` and `ModelTiepoint` give the
//! grid, the GeoKey directory the CRS (`GTModelType`, `GTRasterType` PixelIsArea/PixelIsPoint,
//! `GeographicType`, `ProjectedCSType`), and GDAL's `GDAL_NODATA` tag the void value.

use roadgen_ir::{ReadError, SourceCrs, SourceDem};
use std::path::Path;
use tiff::decoder::{Decoder, DecodingResult};
use tiff::tags::Tag;

use crate::geokeys::{
    GEO_ASCII_PARAMS, GEO_DOUBLE_PARAMS, GEOGRAPHIC_TYPE, GT_MODEL_TYPE, GT_RASTER_TYPE, GeoKeys,
    MODEL_GEOGRAPHIC, MODEL_PROJECTED, PROJECTED_CS_TYPE, RASTER_PIXEL_IS_POINT,
};

/// Where a GeoTIFF's pixels are: its CRS, the centre of its north-western pixel and the pixel
/// size; and the factor that turns its values into metres (its vertical unit).
pub(crate) struct Placement {
    pub crs: SourceCrs,
    pub vertical: f64,
    pub x0: f64,
    pub y0: f64,
    pub dx: f64,
    pub dy: f64,
}

/// Opens a GeoTIFF and reads its georeference; `what` names the kind of file in errors ("DEM").
/// `crs`, the user's EPSG code, replaces what the GeoKeys say (or do not say).
pub(crate) fn open(
    path: &Path,
    what: &str,
    crs: Option<u32>,
) -> Result<(Decoder<std::io::BufReader<std::fs::File>>, Placement), ReadError> {
    let fail = |m: String| ReadError::new(path, m);
    let file = std::fs::File::open(path).map_err(|e| fail(format!("cannot read: {e}")))?;
    let mut d = Decoder::new(std::io::BufReader::new(file))
        .map_err(|e| fail(format!("not a readable TIFF: {e}")))?;
    let scale = d.get_tag_f64_vec(Tag::ModelPixelScaleTag).map_err(|_| {
        fail(format!(
            "no ModelPixelScale tag: a GeoTIFF {what} needs its pixel size"
        ))
    })?;
    let tie = d.get_tag_f64_vec(Tag::ModelTiepointTag).map_err(|_| {
        fail(format!(
            "no ModelTiepoint tag: a GeoTIFF {what} needs its position"
        ))
    })?;
    if scale.len() < 2 || tie.len() < 6 || scale[0] <= 0.0 || scale[1] <= 0.0 {
        return Err(fail(format!(
            "unusable georeference: pixel scale {scale:?}, tiepoint {tie:?}"
        )));
    }
    let dir = d
        .get_tag_u16_vec(Tag::GeoKeyDirectoryTag)
        .map_err(|_| fail(format!("no GeoKey directory: the {what}'s CRS is unknown")))?;
    let doubles = d
        .get_tag_f64_vec(Tag::Unknown(GEO_DOUBLE_PARAMS))
        .unwrap_or_default();
    let ascii = d
        .get_tag_ascii_string(Tag::Unknown(GEO_ASCII_PARAMS))
        .unwrap_or_default();
    let keys = GeoKeys::parse(&dir, &doubles, &ascii);
    let key = |id: u16| keys.short(id);
    let (crs, vertical) = match crs {
        Some(code) => (SourceCrs::Epsg(code), keys.crs().map_or(1.0, |(_, v)| v)),
        None => keys.crs().map_err(|e| {
            fail(format!(
                "the {what}'s CRS: {e} (--{}-crs EPSG names it)",
                if what == "DEM" { "dem" } else { "imagery" }
            ))
        })?,
    };
    let pixel_is_point = key(GT_RASTER_TYPE) == Some(RASTER_PIXEL_IS_POINT);
    let (dx, dy) = (scale[0], scale[1]);
    // The tiepoint maps raster (i, j) to model (x, y): the pixel's corner (PixelIsArea) or its
    // centre (PixelIsPoint).
    let (i, j, x, y) = (tie[0], tie[1], tie[3], tie[4]);
    let half = if pixel_is_point { 0.0 } else { 0.5 };
    let placement = Placement {
        crs,
        vertical,
        x0: x - i * dx + half * dx,
        y0: y + j * dy - half * dy,
        dx,
        dy,
    };
    Ok((d, placement))
}

/// GDAL's nodata value, if the file has one.
pub(crate) fn nodata(d: &mut Decoder<std::io::BufReader<std::fs::File>>) -> Option<f64> {
    d.get_tag_ascii_string(Tag::GdalNodata)
        .ok()
        .and_then(|s| s.trim().trim_end_matches('\0').parse().ok())
}

/// Heights beyond this many metres from sea level are voids, whatever the file's nodata says:
/// float DEMs mark voids with −3.4·10³⁸ or −10¹⁰ and often write their nodata rounded, and
/// integer ones use 32767 or −32767 (the Earth's surface lies within −11 km to +9 km).
const IMPLAUSIBLE_HEIGHT: f64 = 20_000.0;

/// Reads a GeoTIFF DEM; `crs`, the user's EPSG code, replaces what its GeoKeys say.
pub fn read_geotiff(path: &Path, crs: Option<u32>) -> Result<SourceDem, ReadError> {
    let fail = |what: String| ReadError::new(path, what);
    let (mut d, at) = open(path, "DEM", crs)?;
    let (cols, rows) = d
        .dimensions()
        .map_err(|e| fail(format!("TIFF without dimensions: {e}")))?;
    let nodata = nodata(&mut d);
    let samples = usize::from(d.get_tag_u32(Tag::SamplesPerPixel).map_or(1, |v| v as u16));
    let image = d
        .read_image()
        .map_err(|e| fail(format!("cannot decode the pixels: {e}")))?;
    let raw: Vec<f64> = match image {
        DecodingResult::U8(v) => v.into_iter().map(f64::from).collect(),
        DecodingResult::U16(v) => v.into_iter().map(f64::from).collect(),
        DecodingResult::U32(v) => v.into_iter().map(f64::from).collect(),
        DecodingResult::I8(v) => v.into_iter().map(f64::from).collect(),
        DecodingResult::I16(v) => v.into_iter().map(f64::from).collect(),
        DecodingResult::I32(v) => v.into_iter().map(f64::from).collect(),
        DecodingResult::F32(v) => v.into_iter().map(f64::from).collect(),
        DecodingResult::F64(v) => v,
        _ => return Err(fail("pixel type not supported for a DEM".into())),
    };
    let (cols, rows) = (cols as usize, rows as usize);
    if raw.len() < cols * rows * samples {
        return Err(fail(format!(
            "{} values for a {cols}×{rows} grid of {samples} band(s)",
            raw.len()
        )));
    }
    // Nodata compared at the pixels' own precision: GDAL writes a float32 file's nodata as the
    // decimal of its float32 value, which need not parse back to the same f64.
    let is_nodata = |v: f64| nodata.is_some_and(|n| v == n || v as f32 == n as f32);
    // The first band holds the heights.
    let values = raw
        .iter()
        .step_by(samples)
        .take(cols * rows)
        .map(|&v| {
            if !v.is_finite() || is_nodata(v) || v.abs() * at.vertical > IMPLAUSIBLE_HEIGHT {
                f32::NAN
            } else {
                (v * at.vertical) as f32
            }
        })
        .collect();
    Ok(SourceDem {
        crs: at.crs,
        cols,
        rows,
        x0: at.x0,
        y0: at.y0,
        dx: at.dx,
        dy: at.dy,
        values,
    })
}

/// Writes a DEM as a float32 GeoTIFF (PixelIsPoint, the grid's EPSG code, NaN voids as the GDAL
/// nodata value −9999), readable by [`read_geotiff`] and by GDAL.
pub fn write_geotiff(dem: &SourceDem, path: &Path) -> Result<(), ReadError> {
    use tiff::encoder::{TiffEncoder, colortype};
    let fail = |e: tiff::TiffError| ReadError::new(path, format!("cannot write the GeoTIFF: {e}"));
    let file = std::fs::File::create(path)
        .map_err(|e| ReadError::new(path, format!("cannot create: {e}")))?;
    let mut enc = TiffEncoder::new(std::io::BufWriter::new(file)).map_err(fail)?;
    let mut img = enc
        .new_image::<colortype::Gray32Float>(dem.cols as u32, dem.rows as u32)
        .map_err(fail)?;
    let e = img.encoder();
    e.write_tag(Tag::ModelPixelScaleTag, &[dem.dx, dem.dy, 0.0][..])
        .map_err(fail)?;
    e.write_tag(
        Tag::ModelTiepointTag,
        &[0.0, 0.0, 0.0, dem.x0, dem.y0, 0.0][..],
    )
    .map_err(fail)?;
    let epsg = match dem.crs {
        SourceCrs::Wgs84 => 4326,
        SourceCrs::Epsg(code) => code,
        SourceCrs::Proj(_) => {
            return Err(ReadError::new(
                path,
                "only DEMs in an EPSG CRS are written as GeoTIFF".to_string(),
            ));
        }
    };
    let (model, crs_key) = if epsg == 4326 {
        (MODEL_GEOGRAPHIC, GEOGRAPHIC_TYPE)
    } else {
        (MODEL_PROJECTED, PROJECTED_CS_TYPE)
    };
    let code = u16::try_from(epsg)
        .map_err(|_| ReadError::new(path, format!("EPSG {epsg} does not fit a GeoKey")))?;
    let keys: [u16; 16] = [
        1,
        1,
        0,
        3,
        GT_MODEL_TYPE,
        0,
        1,
        model,
        GT_RASTER_TYPE,
        0,
        1,
        RASTER_PIXEL_IS_POINT,
        crs_key,
        0,
        1,
        code,
    ];
    e.write_tag(Tag::GeoKeyDirectoryTag, &keys[..])
        .map_err(fail)?;
    e.write_tag(Tag::GdalNodata, "-9999").map_err(fail)?;
    let data: Vec<f32> = dem
        .values
        .iter()
        .map(|v| if v.is_nan() { -9999.0 } else { *v })
        .collect();
    img.write_data(&data).map_err(fail)
}
