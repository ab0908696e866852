//! Broken and hostile files for every reader: truncated at many offsets, wrong magic, invalid
//! UTF-8, XML entity bombs and deep nesting, a PBF blob that claims a huge size, a zip bomb, NaN
//! and infinite coordinates. Each gives an error that names the file, or reads; none panics, and
//! none reads more than its stated limit.

mod common;

use common::shared_data;
use roadgen_ir::{AttributeMapping, ReadError};
use std::path::{Path, PathBuf};

fn write(dir: &Path, name: &str, bytes: &[u8]) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

/// The lengths to cut a file to: every one of its first 64 bytes, then 48 spread over the rest.
fn cuts(len: usize) -> Vec<usize> {
    let mut v: Vec<usize> = (0..len.min(64)).collect();
    v.extend((1..48).map(|k| len * k / 48));
    v.push(len.saturating_sub(1));
    v.sort();
    v.dedup();
    v.retain(|&k| k < len);
    v
}

/// Reads `bytes` cut at every [`cuts`] length as `name`: each read is an error naming the file, or
/// (where the cut happens to leave a well-formed file) a success. Returns how many were errors.
fn truncated<T>(bytes: &[u8], name: &str, read: impl Fn(&Path) -> Result<T, ReadError>) -> usize {
    truncated_in(tempfile::tempdir().unwrap().path(), bytes, name, read)
}

/// [`truncated`], the cut files written in `dir` (beside the files they go with).
fn truncated_in<T>(
    dir: &Path,
    bytes: &[u8],
    name: &str,
    read: impl Fn(&Path) -> Result<T, ReadError>,
) -> usize {
    let mut errors = 0;
    for k in cuts(bytes.len()) {
        let path = write(dir, name, &bytes[..k]);
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| read(&path)))
            .unwrap_or_else(|_| panic!("{name} cut to {k} bytes: the reader panicked"));
        if let Err(e) = r {
            let text = e.to_string();
            assert!(text.contains(name), "{name} cut to {k}: {text}");
            errors += 1;
        }
    }
    errors
}

fn error_of<T>(r: Result<T, ReadError>) -> String {
    match r {
        Ok(_) => panic!("expected an error"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn osm_xml_truncated_anywhere_is_an_error_naming_the_file() {
    let bytes = roadgen::demo::HILLTOWN_OSM.as_bytes();
    let n = cuts(bytes.len()).len();
    let errors = truncated(bytes, "town.osm", roadgen_osm::read_xml);
    // Only the empty file and cuts inside the trailing whitespace could be read; every other cut
    // leaves an unclosed element.
    assert!(errors >= n - 2, "{errors} errors of {n} cuts");
}

#[test]
fn osm_pbf_truncated_anywhere_is_an_error_or_the_blobs_before_the_cut() {
    let Some(pbf) = shared_data("andorra/andorra-2021-06-22.osm.pbf") else {
        return;
    };
    let bytes = std::fs::read(pbf).unwrap();
    let n = cuts(bytes.len()).len();
    let errors = truncated(&bytes, "cut.osm.pbf", roadgen_osm::read_pbf);
    // The empty file, and a cut that falls between two blobs, are well-formed (PBF has no end
    // marker): they read as what they hold.
    assert!(errors >= n - 2, "{errors} errors of {n} cuts");
}

/// A blob header that claims a blob of 2 GiB: refused at the format's limit (32 MiB), not read.
#[test]
fn pbf_blob_claiming_a_huge_size_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    // BlobHeader { type = "OSMHeader" (field 1), datasize = 2^31 - 1 (field 3) }.
    let mut header = vec![0x0a, 9];
    header.extend_from_slice(b"OSMHeader");
    header.extend_from_slice(&[0x18, 0xff, 0xff, 0xff, 0xff, 0x07]);
    let mut bytes = (header.len() as u32).to_be_bytes().to_vec();
    bytes.extend_from_slice(&header);
    bytes.extend_from_slice(&[0u8; 100]);
    let text = error_of(roadgen_osm::read_pbf(&write(
        dir.path(),
        "huge.osm.pbf",
        &bytes,
    )));
    assert!(text.contains("huge.osm.pbf"), "{text}");
    // A header that claims to be 4 GiB long itself.
    let mut bytes = vec![0xff, 0xff, 0xff, 0xff];
    bytes.extend_from_slice(&[0u8; 100]);
    let text = error_of(roadgen_osm::read_pbf(&write(
        dir.path(),
        "header.osm.pbf",
        &bytes,
    )));
    assert!(text.contains("header.osm.pbf"), "{text}");
}

const XML_HEAD: &str = "<?xml version='1.0' encoding='UTF-8'?>\n";

/// A "billion laughs" DTD: the reader does not expand entities it was not told of, so the bomb is
/// an error at its first use, in bounded memory.
#[test]
fn xml_entity_bomb_is_not_expanded() {
    let mut dtd = String::from("<!DOCTYPE osm [\n<!ENTITY a0 'lol'>\n");
    for k in 1..10 {
        let refs = format!("&a{};", k - 1).repeat(10);
        dtd += &format!("<!ENTITY a{k} '{refs}'>\n");
    }
    dtd += "]>\n";
    let osm = format!(
        "{XML_HEAD}{dtd}<osm version='0.6'>\n<node id='1' lat='42.5' lon='1.5'>\
         <tag k='name' v='&a9;'/></node>\n</osm>\n"
    );
    let dir = tempfile::tempdir().unwrap();
    let text = error_of(roadgen_osm::read_xml(&write(
        dir.path(),
        "bomb.osm",
        osm.as_bytes(),
    )));
    assert!(text.contains("bomb.osm: line 15"), "{text}");
}

/// A million nested elements: the reader streams, so it neither recurses nor fails on depth; the
/// file simply has no roads.
#[test]
fn deeply_nested_xml_streams() {
    let depth = 1_000_000;
    let osm = format!(
        "{XML_HEAD}<osm version='0.6'>{}{}</osm>\n",
        "<x>".repeat(depth),
        "</x>".repeat(depth)
    );
    let dir = tempfile::tempdir().unwrap();
    let data = roadgen_osm::read_xml(&write(dir.path(), "deep.osm", osm.as_bytes())).unwrap();
    assert!(data.ways.is_empty());
}

/// Invalid UTF-8 inside a tag value is an error naming the line, not a panic or mojibake.
#[test]
fn invalid_utf8_in_osm_xml_names_the_line() {
    let mut bytes = format!(
        "{XML_HEAD}<osm version='0.6'>\n<node id='1' lat='42.5' lon='1.5'/>\n\
         <node id='2' lat='42.501' lon='1.5'/>\n<way id='7'><nd ref='1'/><nd ref='2'/>\
         <tag k='highway' v='residential'/><tag k='name' v='"
    )
    .into_bytes();
    bytes.extend_from_slice(&[0xff, 0xfe, b'x']);
    bytes.extend_from_slice(b"'/></way>\n</osm>\n");
    let dir = tempfile::tempdir().unwrap();
    let r = roadgen_osm::read_xml(&write(dir.path(), "bytes.osm", &bytes));
    let text = error_of(r);
    assert!(text.contains("bytes.osm: line 5"), "{text}");
}

#[test]
fn geotiff_truncated_anywhere_is_an_error_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let tif = dir.path().join("whole.tif");
    roadgen_dem::write_geotiff(&roadgen::demo::dem(), &tif).unwrap();
    let bytes = std::fs::read(&tif).unwrap();
    let n = cuts(bytes.len()).len();
    assert_eq!(
        truncated(&bytes, "cut.tif", |p| roadgen_dem::read_geotiff(p, None)),
        n
    );
    // Wrong magic: a PNG signature where the TIFF header should be.
    let mut png = bytes.clone();
    png[..8].copy_from_slice(b"\x89PNG\r\n\x1a\n");
    let text = error_of(roadgen_dem::read_geotiff(
        &write(dir.path(), "png.tif", &png),
        None,
    ));
    assert!(text.contains("png.tif"), "{text}");
}

fn hgt_tile() -> Vec<u8> {
    (0..1201 * 1201)
        .flat_map(|i: i32| ((i % 2000) as i16).to_be_bytes())
        .collect()
}

#[test]
fn hgt_of_the_wrong_size_is_an_error() {
    let tile = hgt_tile();
    let n = cuts(tile.len()).len();
    assert_eq!(truncated(&tile, "N42E001.hgt", roadgen_dem::read_hgt), n);
    // Larger than any tile: refused after reading one byte past the limit.
    let dir = tempfile::tempdir().unwrap();
    let big = vec![0u8; 3601 * 3601 * 2 + 2];
    let text = error_of(roadgen_dem::read_hgt(&write(
        dir.path(),
        "N42E001.hgt",
        &big,
    )));
    assert!(text.contains("larger than any SRTM tile"), "{text}");
}

fn zip_of(name: &str, content: &[u8]) -> Vec<u8> {
    use std::io::Write;
    let mut buf = std::io::Cursor::new(Vec::new());
    let mut zip = zip::ZipWriter::new(&mut buf);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .large_file(content.len() > u32::MAX as usize);
    zip.start_file(name, options).unwrap();
    zip.write_all(content).unwrap();
    zip.finish().unwrap();
    buf.into_inner()
}

#[test]
fn hgt_zip_truncated_or_a_bomb_is_an_error() {
    let zipped = zip_of("N42E001.hgt", &hgt_tile());
    assert!(
        roadgen_dem::read_hgt_zip(&write(
            tempfile::tempdir().unwrap().path(),
            "N42E001.hgt.zip",
            &zipped
        ))
        .is_ok()
    );
    let n = cuts(zipped.len()).len();
    assert_eq!(
        truncated(&zipped, "N42E001.hgt.zip", roadgen_dem::read_hgt_zip),
        n
    );
    // 200 MB of zeros deflate to about 200 kB: unpacking stops at the largest tile's size.
    let bomb = zip_of("N42E001.hgt", &vec![0u8; 200_000_000]);
    assert!(bomb.len() < 1_000_000);
    let dir = tempfile::tempdir().unwrap();
    let text = error_of(roadgen_dem::read_hgt_zip(&write(
        dir.path(),
        "bomb.hgt.zip",
        &bomb,
    )));
    assert!(
        text.contains("bomb.hgt.zip") && text.contains("larger than any SRTM tile"),
        "{text}"
    );
}

const GEOJSON: &str = r#"{"type": "FeatureCollection", "features": [
 {"type": "Feature", "properties": {"highway": "residential", "osm_id": 7},
  "geometry": {"type": "LineString", "coordinates": [[1.5, 42.5], [1.501, 42.5], [1.502, 42.501]]}},
 {"type": "Feature", "properties": {"highway": "primary"},
  "geometry": {"type": "LineString", "coordinates": [[1.5, 42.5], [1.5, 42.502]]}}
]}
"#;

fn read_geojson(path: &Path) -> Result<roadgen_ir::SourceData, ReadError> {
    roadgen_geojson::read_geojson(path, &AttributeMapping::default())
}

#[test]
fn geojson_truncated_anywhere_is_an_error_naming_the_file() {
    let n = cuts(GEOJSON.len()).len();
    let errors = truncated(GEOJSON.as_bytes(), "cut.geojson", read_geojson);
    // Only a cut in the final newline leaves a whole document.
    assert!(errors >= n - 1, "{errors} errors of {n} cuts");
}

/// NaN, infinite and out-of-range numbers in coordinates, and invalid UTF-8: each an error
/// naming the file (JSON has no NaN; a number too large for a double is refused by the parser).
#[test]
fn geojson_with_nan_inf_or_bad_bytes_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    for (name, text) in [
        ("nan.geojson", GEOJSON.replacen("1.501", "NaN", 1)),
        ("inf.geojson", GEOJSON.replacen("1.501", "1e999", 1)),
        (
            "infinity.geojson",
            GEOJSON.replacen("1.501", "-Infinity", 1),
        ),
    ] {
        let e = error_of(read_geojson(&write(dir.path(), name, text.as_bytes())));
        assert!(e.contains(name), "{e}");
    }
    let mut bytes = GEOJSON.as_bytes().to_vec();
    let at = GEOJSON.find("residential").unwrap();
    bytes[at] = 0xff;
    let e = error_of(read_geojson(&write(dir.path(), "bytes.geojson", &bytes)));
    assert!(e.contains("bytes.geojson"), "{e}");
}

fn shapefile_in(dir: &Path) -> PathBuf {
    use shapefile::dbase::{FieldName, FieldValue, Record, TableWriterBuilder};
    let shp = dir.join("roads.shp");
    let table =
        TableWriterBuilder::new().add_character_field(FieldName::try_from("fclass").unwrap(), 20);
    let mut writer = shapefile::Writer::from_path(&shp, table).unwrap();
    for k in 0..3 {
        let x = 1.5 + k as f64 * 0.001;
        let line = shapefile::Polyline::new(vec![
            shapefile::Point::new(x, 42.5),
            shapefile::Point::new(x, 42.501),
            shapefile::Point::new(x + 0.001, 42.502),
        ]);
        let mut r = Record::default();
        r.insert(
            "fclass".into(),
            FieldValue::Character(Some("residential".into())),
        );
        writer.write_shape_and_record(&line, &r).unwrap();
    }
    drop(writer);
    shp
}

/// The .shp and the .dbf each truncated at every cut, the other file whole.
#[test]
fn shapefile_truncated_anywhere_is_an_error_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let shp = shapefile_in(dir.path());
    let mapping = AttributeMapping::default();
    assert!(roadgen_shapefile::read_shapefile(&shp, &mapping).is_ok());
    let shp_bytes = std::fs::read(&shp).unwrap();
    let dbf_bytes = std::fs::read(shp.with_extension("dbf")).unwrap();
    for (ext, bytes, other_ext, other) in [
        ("shp", &shp_bytes, "dbf", &dbf_bytes),
        ("dbf", &dbf_bytes, "shp", &shp_bytes),
    ] {
        let cut_dir = tempfile::tempdir().unwrap();
        write(cut_dir.path(), &format!("cut.{other_ext}"), other);
        let errors = truncated_in(cut_dir.path(), bytes, &format!("cut.{ext}"), |p| {
            roadgen_shapefile::read_shapefile(&p.with_extension("shp"), &mapping)
        });
        // A .dbf without its last byte (the optional end-of-file marker 0x1A) is whole.
        let whole = usize::from(ext == "dbf" && bytes.last() == Some(&0x1a));
        let n = cuts(bytes.len()).len();
        assert_eq!(errors, n - whole, "{ext}: {errors} errors of {n} cuts");
    }
}

#[test]
fn typemap_truncated_or_not_utf8_is_an_error_naming_the_file() {
    let text = include_str!("../src/typemap.toml");
    // The typemap's own error, not prefixed with the path here: it must name the file itself.
    let load = |p: &Path| {
        roadgen::typemap::Typemap::load(p).map_err(|e| ReadError::new(Path::new(""), e.to_string()))
    };
    truncated(text.as_bytes(), "types.toml", load);
    let dir = tempfile::tempdir().unwrap();
    let mut bytes = text.as_bytes().to_vec();
    bytes.insert(40, 0xff);
    let e = error_of(load(&write(dir.path(), "bad.toml", &bytes)));
    assert!(e.contains("bad.toml") && e.contains("UTF-8"), "{e}");
    // Any file can be named as the typemap: only its first mebibyte is read.
    let huge = "# padding\n".repeat(200_000);
    let e = error_of(load(&write(dir.path(), "huge.toml", huge.as_bytes())));
    assert!(
        e.contains("huge.toml") && e.contains("not a typemap"),
        "{e}"
    );
}

/// CRC-32 (ISO-HDLC), as PNG chunks carry it.
fn crc32(bytes: &[u8]) -> u32 {
    let mut c = !0u32;
    for &b in bytes {
        c ^= u32::from(b);
        for _ in 0..8 {
            c = if c & 1 == 1 {
                0xedb8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
    }
    !c
}

fn png_chunk(kind: &[u8; 4], data: &[u8]) -> Vec<u8> {
    let mut body = kind.to_vec();
    body.extend_from_slice(data);
    let mut chunk = (data.len() as u32).to_be_bytes().to_vec();
    chunk.extend_from_slice(&body);
    chunk.extend_from_slice(&crc32(&body).to_be_bytes());
    chunk
}

/// A PNG whose header claims 100,000 × 100,000 pixels (30 GB decoded), followed by a first
/// scrap of data: refused before any buffer is made for it.
#[test]
fn imagery_claiming_a_huge_size_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let mut ihdr = 100_000u32.to_be_bytes().repeat(2);
    ihdr.extend_from_slice(&[8, 2, 0, 0, 0]);
    let mut bytes = b"\x89PNG\r\n\x1a\n".to_vec();
    bytes.extend(png_chunk(b"IHDR", &ihdr));
    bytes.extend(png_chunk(b"IDAT", &[0x78, 0x9c, 0x03, 0x00]));
    let png = write(dir.path(), "huge.png", &bytes);
    write(dir.path(), "huge.pgw", b"1\n0\n0\n-1\n0\n0\n");
    let e = error_of(roadgen_dem::read_imagery(&png, Some(32631)));
    assert!(e.contains("huge.png") && e.contains("megapixels"), "{e}");
}
