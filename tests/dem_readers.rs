//! DEM readers on real files (the Andorra GeoTIFF clip and its SRTM tile, two Bangkok DEMs, with
//! the figures of their SOURCES.md) and on synthetic GeoTIFFs written here (projected CRS,
//! PixelIsPoint, float32, a nodata tag).

mod common;

use common::shared_data;
use roadgen_ir::SourceDem;
use tiff::encoder::{TiffEncoder, colortype};
use tiff::tags::Tag;

fn nearest(d: &SourceDem, x: f64, y: f64) -> f32 {
    let col = ((x - d.x0) / d.dx).round() as i64;
    let row = ((d.y0 - y) / d.dy).round() as i64;
    d.cell(col, row)
}

fn range(d: &SourceDem) -> (f32, f32) {
    d.values
        .iter()
        .filter(|v| !v.is_nan())
        .fold((f32::MAX, f32::MIN), |(a, b), &v| (a.min(v), b.max(v)))
}

#[test]
fn andorra_geotiff_and_srtm_tile() {
    let (Some(tif), Some(hgt)) = (
        shared_data("andorra/andorra_srtm3_dem.tif"),
        shared_data("andorra/N42E001.hgt.zip"),
    ) else {
        return;
    };
    let t = roadgen_dem::read(&tif, None).unwrap();
    assert_eq!(
        (t.crs.epsg().unwrap(), t.cols, t.rows, t.voids()),
        (4326, 552, 372, 785)
    );
    assert_eq!(range(&t), (752.0, 3100.0));
    let h = roadgen_dem::read(&hgt, None).unwrap();
    assert_eq!(
        (h.crs.epsg().unwrap(), h.cols, h.rows, h.voids()),
        (4326, 1201, 1201, 7652)
    );
    assert_eq!(range(&h), (349.0, 3100.0));
    // SOURCES.md's check sample, and the clip's cells sit on the tile's samples.
    assert_eq!(nearest(&t, 1.5218, 42.5063), 1024.0);
    assert_eq!(nearest(&h, 1.5218, 42.5063), 1024.0);
    let offset = (t.x0 - h.x0) / h.dx;
    assert!((offset - offset.round()).abs() < 1e-6, "{offset}");
    // Bilinear sampling stays between its neighbours and is None outside.
    let v = t.sample(1.5218, 42.5063).unwrap();
    assert!((v - 1024.0).abs() < 60.0, "{v}");
    assert_eq!(t.sample(0.5, 42.5), None);
}

#[test]
fn bangkok_geotiffs_with_polygon_masks() {
    let (Some(one), Some(three)) = (
        shared_data("khlong_toei_bangkok/dem_1arcsec.tif"),
        shared_data("khlong_toei_bangkok/dem_3arcsec_bangkok.tif"),
    ) else {
        return;
    };
    let a = roadgen_dem::read(&one, None).unwrap();
    assert_eq!(
        (a.crs.epsg().unwrap(), a.cols, a.rows, a.voids()),
        (4326, 182, 164, 15_515)
    );
    assert_eq!(range(&a), (0.0, 44.0));
    let b = roadgen_dem::read(&three, None).unwrap();
    assert_eq!(
        (b.crs.epsg().unwrap(), b.cols, b.rows, b.voids()),
        (4326, 731, 552, 213_018)
    );
    // Its extent, from SOURCES.md: 100.328750, 13.494584 – 100.937917, 13.954584 (cell edges).
    assert!((b.x0 - b.dx / 2.0 - 100.328750).abs() < 1e-5);
    assert!((b.y0 + b.dy / 2.0 - 13.954584).abs() < 1e-5);
}

/// A 4×3 float32 GeoTIFF in UTM 31N (EPSG:32631) with 10 m cells.
fn synthetic(
    dir: &std::path::Path,
    pixel_is_point: bool,
    nodata: Option<&str>,
) -> std::path::PathBuf {
    let path = dir.join(if pixel_is_point {
        "point.tif"
    } else {
        "area.tif"
    });
    let mut enc = TiffEncoder::new(std::fs::File::create(&path).unwrap()).unwrap();
    let mut img = enc.new_image::<colortype::Gray32Float>(4, 3).unwrap();
    let e = img.encoder();
    e.write_tag(Tag::ModelPixelScaleTag, &[10.0f64, 10.0, 0.0][..])
        .unwrap();
    e.write_tag(
        Tag::ModelTiepointTag,
        &[0.0f64, 0.0, 0.0, 370_000.0, 4_700_000.0, 0.0][..],
    )
    .unwrap();
    let raster_type = if pixel_is_point { 2 } else { 1 };
    let keys: [u16; 16] = [
        1,
        1,
        0,
        3,
        1024,
        0,
        1,
        1,
        1025,
        0,
        1,
        raster_type,
        3072,
        0,
        1,
        32631,
    ];
    e.write_tag(Tag::GeoKeyDirectoryTag, &keys[..]).unwrap();
    if let Some(n) = nodata {
        e.write_tag(Tag::GdalNodata, n).unwrap();
    }
    let data: Vec<f32> = (0..12)
        .map(|i| if i == 5 { -9999.0 } else { 100.0 + i as f32 })
        .collect();
    img.write_data(&data).unwrap();
    path
}

#[test]
fn synthetic_projected_float_geotiffs() {
    let dir = tempfile::tempdir().unwrap();
    let p = roadgen_dem::read(&synthetic(dir.path(), true, Some("-9999")), None).unwrap();
    assert_eq!((p.crs.epsg().unwrap(), p.cols, p.rows), (32631, 4, 3));
    // PixelIsPoint: the tiepoint is the first cell's centre.
    assert_eq!(
        (p.x0, p.y0, p.dx, p.dy),
        (370_000.0, 4_700_000.0, 10.0, 10.0)
    );
    assert!(p.values[5].is_nan());
    assert_eq!(p.voids(), 1);
    assert_eq!(p.sample(370_010.0, 4_700_000.0), Some(101.0));
    // Between cells 0 and 1 of the first row.
    assert_eq!(p.sample(370_005.0, 4_700_000.0), Some(100.5));
    // PixelIsArea: the tiepoint is the first cell's corner, so its centre is half a cell in.
    let a = roadgen_dem::read(&synthetic(dir.path(), false, None), None).unwrap();
    assert_eq!((a.x0, a.y0), (370_005.0, 4_699_995.0));
    assert_eq!(a.voids(), 0, "without a nodata tag -9999 is a height");
}

#[test]
fn not_a_dem_is_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("N42E001.hgt");
    std::fs::write(&bad, b"not heights").unwrap();
    let e = roadgen_dem::read(&bad, None).unwrap_err().to_string();
    assert!(
        e.contains("N42E001.hgt") && e.contains("not an SRTM tile"),
        "{e}"
    );
    let plain = dir.path().join("plain.tif");
    let mut enc = TiffEncoder::new(std::fs::File::create(&plain).unwrap()).unwrap();
    enc.write_image::<colortype::Gray16>(2, 2, &[1, 2, 3, 4])
        .unwrap();
    let e = roadgen_dem::read(&plain, None).unwrap_err().to_string();
    assert!(
        e.contains("plain.tif") && e.contains("ModelPixelScale"),
        "{e}"
    );
}

/// The EU-DEM tiles define ETRS89 / LAEA Europe (EPSG:3035) by its parameters in the GeoKeys
/// (ProjectedCSType 32767), as GDAL writes Copernicus products; float32 with nodata −3.4·10³⁸.
/// Figures from rasterio (GDAL) on the same file.
#[test]
fn eu_dem_with_a_user_defined_projection() {
    let Some(path) = shared_data("porto/porto_eudem_25m_epsg3035.tif") else {
        return;
    };
    let d = roadgen_dem::read(&path, None).unwrap();
    let roadgen_ir::SourceCrs::Proj(def) = &d.crs else {
        panic!("{:?}", d.crs)
    };
    assert!(
        def.starts_with("+proj=laea +lat_0=52 +lon_0=10 +x_0=4321000 +y_0=3210000 +ellps=GRS80"),
        "{def}"
    );
    assert_eq!((d.cols, d.rows, d.voids()), (734, 509, 78_855));
    // rasterio: row 200, column 400 holds 118.14816, centred at (2770387.5, 2200487.5).
    assert_eq!(d.values[200 * 734 + 400], 118.14816);
    assert_eq!(nearest(&d, 2_770_387.5, 2_200_487.5), 118.14816);
    // The Sé cathedral (41.1428 N, 8.6112 W) through roadgen's projection of that CRS: rasterio
    // and pyproj put it in row 336, column 373, at 70.66 m.
    let proj = roadgen::projection::LocalProjection::of_crs(&d.crs).unwrap();
    let p = proj.forward(-8.6112, 41.1428).unwrap();
    assert!(
        (p.x - 2_769_702.41).abs() < 0.01 && (p.y - 2_197_086.85).abs() < 0.01,
        "{p:?}"
    );
    assert_eq!(nearest(&d, p.x, p.y), 70.66272);
}

/// A GeoTIFF whose GeoKeys give the model type and nothing else.
fn without_crs(dir: &std::path::Path, nodata: &str) -> std::path::PathBuf {
    let path = dir.join("no-crs.tif");
    let mut enc = TiffEncoder::new(std::fs::File::create(&path).unwrap()).unwrap();
    let mut img = enc.new_image::<colortype::Gray32Float>(2, 2).unwrap();
    let e = img.encoder();
    e.write_tag(Tag::ModelPixelScaleTag, &[10.0f64, 10.0, 0.0][..])
        .unwrap();
    e.write_tag(
        Tag::ModelTiepointTag,
        &[0.0f64, 0.0, 0.0, 370_000.0, 4_700_000.0, 0.0][..],
    )
    .unwrap();
    let keys: [u16; 8] = [1, 1, 0, 1, 1024, 0, 1, 1];
    e.write_tag(Tag::GeoKeyDirectoryTag, &keys[..]).unwrap();
    e.write_tag(Tag::GdalNodata, nodata).unwrap();
    img.write_data(&[f32::MIN, 10.0, 1e10, 12.0]).unwrap();
    path
}

#[test]
fn dem_crs_names_what_the_geokeys_do_not() {
    let dir = tempfile::tempdir().unwrap();
    // The nodata written rounded, as some tools do: still the float32 minimum.
    let path = without_crs(dir.path(), "-3.40282e+38");
    let e = roadgen_dem::read(&path, None).unwrap_err().to_string();
    assert!(
        e.contains("no-crs.tif") && e.contains("no ProjectedCSType") && e.contains("--dem-crs"),
        "{e}"
    );
    let d = roadgen_dem::read(&path, Some(32631)).unwrap();
    assert_eq!(d.crs, roadgen_ir::SourceCrs::Epsg(32631));
    // −3.4·10³⁸ (the nodata) and 10¹⁰ (no height on Earth) are voids.
    assert_eq!(d.voids(), 2);
    assert_eq!((d.values[1], d.values[3]), (10.0, 12.0));
}
