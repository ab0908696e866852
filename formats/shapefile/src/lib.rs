//! ESRI shapefile reader for road axes: Polyline(Z/M) records with their `.dbf` attributes, mapped to
//! road tags by an [`AttributeMapping`], in the CRS that the `.prj` names.

mod prj;

use roadgen_ir::{AttributeMapping, LineSetBuilder, Location, ReadError, SourceCrs, SourceData};
use shapefile::dbase::FieldValue;
use shapefile::{Shape, ShapeReader};
use std::path::{Path, PathBuf};

pub use prj::crs_from_prj;

/// Recognises a `.shp` main file by its file code (9994, big-endian) and version (1000, little-endian).
pub fn sniff(head: &[u8]) -> bool {
    head.len() >= 32 && head[..4] == [0, 0, 0x27, 0x0a] && head[28..32] == [0xe8, 0x03, 0, 0]
}

/// The `.shp` that belongs to `path`, which may name the `.shp` itself or one of its side files.
pub fn main_file(path: &Path) -> PathBuf {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("dbf" | "shx" | "prj" | "cpg") => path.with_extension("shp"),
        _ => path.to_owned(),
    }
}

pub fn read_shapefile(path: &Path, mapping: &AttributeMapping) -> Result<SourceData, ReadError> {
    let shp = main_file(path);
    if !shp.is_file() {
        return Err(ReadError::new(
            &shp,
            format!(
                "the shapefile's geometry (.shp) is missing{}",
                sibling_note(path, &shp)
            ),
        ));
    }
    let dbf = shp.with_extension("dbf");
    if !dbf.is_file() {
        return Err(ReadError::new(
            &dbf,
            "missing: a shapefile's .dbf holds the road attributes (road class, lanes, ...)",
        ));
    }
    let crs = read_prj(&shp)?;
    let err = |e: shapefile::Error| ReadError::new(&shp, format!("invalid shapefile: {e}"));
    let shapes = ShapeReader::from_path(&shp).map_err(err)?;
    let records = shapefile::dbase::Reader::from_path(&dbf)
        .map_err(|e| ReadError::new(&dbf, format!("invalid dBase file: {e}")))?;
    let mut reader = shapefile::Reader::new(shapes, records);

    let mut lines = LineSetBuilder::new();
    for (index, item) in reader.iter_shapes_and_records().enumerate() {
        let at = Location::Record {
            kind: "record",
            index,
        };
        let (shape, record) = item.map_err(|e| match e {
            // A broken record of the .dbf is the .dbf's error, not the .shp's.
            shapefile::Error::DbaseError(e) => {
                ReadError::new(&dbf, format!("invalid dBase file: {e}")).at(at.clone())
            }
            e => err(e).at(at.clone()),
        })?;
        let attributes: Vec<(String, String)> = record
            .into_iter()
            .filter_map(|(name, value)| Some((name, text(value)?)))
            .collect();
        let tags = mapping.to_tags(&attributes);
        if !tags.contains_key("highway") {
            continue;
        }
        let parts: Vec<Vec<(f64, f64)>> = match shape {
            Shape::Polyline(p) => p
                .parts()
                .iter()
                .map(|part| part.iter().map(|q| (q.x, q.y)).collect())
                .collect(),
            Shape::PolylineM(p) => p
                .parts()
                .iter()
                .map(|part| part.iter().map(|q| (q.x, q.y)).collect())
                .collect(),
            Shape::PolylineZ(p) => p
                .parts()
                .iter()
                .map(|part| part.iter().map(|q| (q.x, q.y)).collect())
                .collect(),
            Shape::NullShape => {
                lines
                    .diagnostics
                    .warn("record without geometry (skipped)", || {
                        format!("record #{index}")
                    });
                continue;
            }
            other => {
                return Err(ReadError::new(
                    &shp,
                    format!(
                        "not a line shapefile: found a {} shape; road axes must be Polyline",
                        other.shapetype()
                    ),
                )
                .at(at));
            }
        };
        let id = tags
            .get("@id")
            .and_then(|s| s.parse().ok())
            .unwrap_or(index as i64 + 1);
        for part in parts {
            if crs == SourceCrs::Wgs84
                && part
                    .iter()
                    .any(|(x, y)| !(x.abs() <= 180.0 && y.abs() <= 90.0))
            {
                return Err(ReadError::new(
                    &shp,
                    "coordinates outside ±180/±90 in a lon/lat shapefile (is the .prj wrong or missing?)",
                )
                .at(at));
            }
            lines.add_line(id, part, tags.clone());
        }
    }
    Ok(lines.finish(crs))
}

fn sibling_note(given: &Path, shp: &Path) -> String {
    if given != shp {
        format!(" (given {})", given.display())
    } else {
        String::new()
    }
}

/// The CRS from the `.prj` beside the `.shp`; without one, lon/lat is assumed (and checked later by
/// the coordinate range).
fn read_prj(shp: &Path) -> Result<SourceCrs, ReadError> {
    let prj = shp.with_extension("prj");
    match std::fs::read_to_string(&prj) {
        Ok(wkt) => crs_from_prj(&wkt).map_err(|m| ReadError::new(&prj, m)),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(SourceCrs::Wgs84),
        Err(e) => Err(ReadError::new(&prj, format!("cannot read: {e}"))),
    }
}

fn text(value: FieldValue) -> Option<String> {
    match value {
        FieldValue::Character(s) => s,
        FieldValue::Memo(s) => Some(s),
        FieldValue::Numeric(n) => n.map(|v| v.to_string()),
        FieldValue::Float(n) => n.map(|v| v.to_string()),
        FieldValue::Double(v) | FieldValue::Currency(v) => Some(v.to_string()),
        FieldValue::Integer(v) => Some(v.to_string()),
        FieldValue::Logical(b) => b.map(|b| if b { "yes" } else { "no" }.to_owned()),
        FieldValue::Date(_) | FieldValue::DateTime(_) => None,
    }
}
