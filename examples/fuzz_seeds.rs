//! Writes the fuzz targets' seed inputs (`fuzz/seeds/<target>/`): one small well-formed file per
//! reader, so libFuzzer starts from the format's structure. Run from the repository root:
//! `cargo run --example fuzz_seeds`. PBF seeds need osmium (Debian's osmium-tool).

use roadgen_ir::SourceDem;
use std::io::Write;
use std::path::{Path, PathBuf};

const OSM: &str = r#"<?xml version='1.0' encoding='UTF-8'?>
<osm version="0.6">
  <node id="1" lat="42.5" lon="1.5"/>
  <node id="2" lat="42.501" lon="1.5"><tag k="highway" v="traffic_signals"/></node>
  <node id="3" lat="42.502" lon="1.501"/>
  <node id="4" lat="42.501" lon="1.502"/>
  <way id="10"><nd ref="1"/><nd ref="2"/><nd ref="3"/><tag k="highway" v="primary"/><tag k="lanes" v="2"/></way>
  <way id="11"><nd ref="2"/><nd ref="4"/><tag k="highway" v="residential"/><tag k="oneway" v="yes"/><tag k="bridge" v="yes"/><tag k="layer" v="1"/></way>
</osm>
"#;

const GEOJSON: &str = r#"{"type": "FeatureCollection", "features": [
 {"type": "Feature", "properties": {"highway": "residential", "osm_id": 7, "lanes": 2},
  "geometry": {"type": "LineString", "coordinates": [[1.5, 42.5], [1.501, 42.5]]}},
 {"type": "Feature", "properties": {"highway": "primary", "oneway": "yes"},
  "geometry": {"type": "MultiLineString", "coordinates": [[[1.5, 42.5], [1.5, 42.502]]]}}
]}
"#;

fn seed(target: &str, name: &str, bytes: &[u8]) -> PathBuf {
    let dir = Path::new("fuzz/seeds").join(target);
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path
}

fn small_dem() -> SourceDem {
    let (cols, rows) = (8, 6);
    SourceDem {
        crs: roadgen_ir::SourceCrs::Epsg(4326),
        cols,
        rows,
        x0: 1.5,
        y0: 42.51,
        dx: 0.001,
        dy: 0.001,
        values: (0..cols * rows)
            .map(|i| if i == 5 { f32::NAN } else { 1000.0 + i as f32 })
            .collect(),
    }
}

fn shapefile_pair() -> (Vec<u8>, Vec<u8>) {
    use shapefile::dbase::{FieldName, FieldValue, Record, TableWriterBuilder};
    let dir = tempfile::tempdir().unwrap();
    let shp = dir.path().join("roads.shp");
    let table = TableWriterBuilder::new()
        .add_character_field(FieldName::try_from("fclass").unwrap(), 12)
        .add_numeric_field(FieldName::try_from("lanes").unwrap(), 2, 0);
    let mut writer = shapefile::Writer::from_path(&shp, table).unwrap();
    let line = shapefile::Polyline::new(vec![
        shapefile::Point::new(1.5, 42.5),
        shapefile::Point::new(1.501, 42.5),
    ]);
    let mut r = Record::default();
    r.insert(
        "fclass".into(),
        FieldValue::Character(Some("primary".into())),
    );
    r.insert("lanes".into(), FieldValue::Numeric(Some(2.0)));
    writer.write_shape_and_record(&line, &r).unwrap();
    drop(writer);
    (
        std::fs::read(&shp).unwrap(),
        std::fs::read(shp.with_extension("dbf")).unwrap(),
    )
}

fn small_png() -> Vec<u8> {
    let mut bytes = Vec::new();
    let mut enc = png::Encoder::new(&mut bytes, 4, 4);
    enc.set_color(png::ColorType::Rgb);
    let mut w = enc.write_header().unwrap();
    w.write_image_data(&[120; 48]).unwrap();
    drop(w);
    bytes
}

fn zip_of(name: &str, content: &[u8]) -> Vec<u8> {
    let mut buf = std::io::Cursor::new(Vec::new());
    let mut zip = zip::ZipWriter::new(&mut buf);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    zip.start_file(name, options).unwrap();
    zip.write_all(content).unwrap();
    zip.finish().unwrap();
    buf.into_inner()
}

fn main() {
    let osm = seed("osm_xml", "two-ways.osm", OSM.as_bytes());
    let pbf = Path::new("fuzz/seeds/osm_pbf/two-ways.osm.pbf");
    std::fs::create_dir_all(pbf.parent().unwrap()).unwrap();
    let made = std::process::Command::new("osmium")
        .args(["cat", "--overwrite", "-o"])
        .arg(pbf)
        .arg(&osm)
        .status();
    if !made.is_ok_and(|s| s.success()) {
        eprintln!("fuzz_seeds: no osmium, no PBF seed");
    }
    seed("geojson", "two-features.geojson", GEOJSON.as_bytes());
    seed(
        "typemap",
        "typemap.toml",
        include_str!("../src/typemap.toml").as_bytes(),
    );
    // The shapefile target splits its input: two bytes (little-endian) give the .shp's length.
    let (shp, dbf) = shapefile_pair();
    let mut pair = (shp.len() as u16).to_le_bytes().to_vec();
    pair.extend_from_slice(&shp);
    pair.extend_from_slice(&dbf);
    seed("shapefile", "one-line", &pair);
    let dir = tempfile::tempdir().unwrap();
    let tif = dir.path().join("dem.tif");
    roadgen_dem::write_geotiff(&small_dem(), &tif).unwrap();
    let tif = std::fs::read(tif).unwrap();
    seed("geotiff", "dem.tif", &tif);
    seed("imagery", "dem.tif", &tif);
    seed("imagery", "ortho.png", &small_png());
    // A real tile is 2.9 MB, too large to be a useful seed: the zip holds a short one, which the
    // reader refuses by size after unpacking.
    seed(
        "hgt_zip",
        "short.hgt.zip",
        &zip_of("N42E001.hgt", &[0, 1, 0, 2]),
    );
    seed("hgt", "short.hgt", &[0, 1, 0, 2]);
    // The network target takes structure (`arbitrary`), so any bytes will do as a start.
    seed("network", "zeros", &[0u8; 64]);
    println!("fuzz_seeds: written under fuzz/seeds");
}
