//! GeoJSON (RFC 7946) reader for road axes: LineString and MultiLineString features whose properties
//! say they are roads (after [`AttributeMapping`]). Vertices with equal coordinates are connected.

mod write;

use geojson::{Feature, GeoJson, GeometryValue, JsonObject, JsonValue};
use roadgen_ir::{AttributeMapping, LineSetBuilder, Location, ReadError, SourceCrs, SourceData};
use std::fs::File;
use std::io::BufReader;
use std::path::Path;
pub use write::{ToLonLat, write_geojson, written, written_ring};

/// Recognises GeoJSON from the first bytes of a file.
pub fn sniff(head: &[u8]) -> bool {
    let text = String::from_utf8_lossy(head);
    let t = text.trim_start_matches('\u{feff}').trim_start();
    t.starts_with('{') && (t.contains("\"type\"") || t.contains("\"features\""))
}

pub fn read_geojson(path: &Path, mapping: &AttributeMapping) -> Result<SourceData, ReadError> {
    let file = File::open(path).map_err(|e| ReadError::new(path, format!("cannot read: {e}")))?;
    let doc = GeoJson::from_reader(BufReader::new(file))
        .map_err(|e| ReadError::new(path, format!("invalid GeoJSON: {e}")))?;
    let (features, crs) = match doc {
        GeoJson::FeatureCollection(fc) => {
            let crs = fc
                .foreign_members
                .as_ref()
                .and_then(|m| m.get("crs"))
                .map(legacy_crs);
            (
                fc.features,
                crs.transpose().map_err(|m| ReadError::new(path, m))?,
            )
        }
        GeoJson::Feature(f) => (vec![f], None),
        GeoJson::Geometry(_) => {
            return Err(ReadError::new(
                path,
                "a bare GeoJSON geometry has no road attributes; wrap it in a Feature",
            ));
        }
    };
    let crs = crs.unwrap_or(SourceCrs::Wgs84);
    let mut lines = LineSetBuilder::new();
    for (index, feature) in features.iter().enumerate() {
        let at = Location::Record {
            kind: "feature",
            index,
        };
        let tags = mapping.to_tags(&properties(feature.properties.as_ref()));
        if !tags.contains_key("highway") {
            continue;
        }
        let parts = match feature.geometry.as_ref().map(|g| &g.value) {
            Some(GeometryValue::LineString { coordinates }) => vec![coordinates],
            Some(GeometryValue::MultiLineString { coordinates }) => coordinates.iter().collect(),
            other => {
                let kind = other.map_or("no geometry", |g| g.type_name());
                lines
                    .diagnostics
                    .warn("road feature without line geometry (skipped)", || {
                        format!("feature #{index}: {kind}")
                    });
                continue;
            }
        };
        let id = feature_id(feature, &tags).unwrap_or(index as i64 + 1);
        for part in parts {
            let mut coords = Vec::with_capacity(part.len());
            for p in part {
                let [x, y, ..] = p[..] else {
                    return Err(ReadError::new(
                        path,
                        format!("a position needs two numbers or more, found {p:?}"),
                    )
                    .at(at));
                };
                if crs == SourceCrs::Wgs84 && !(x.abs() <= 180.0 && y.abs() <= 90.0) {
                    return Err(ReadError::new(
                        path,
                        format!("coordinate out of range: [{x}, {y}]"),
                    )
                    .at(at));
                }
                coords.push((x, y));
            }
            lines.add_line(id, coords, tags.clone());
        }
    }
    Ok(lines.finish(crs))
}

/// Feature properties as text, the way tags are: booleans become yes/no, nulls are dropped.
fn properties(props: Option<&JsonObject>) -> Vec<(String, String)> {
    let Some(props) = props else {
        return Vec::new();
    };
    props
        .iter()
        .filter_map(|(k, v)| {
            let text = match v {
                JsonValue::Null => return None,
                JsonValue::String(s) => s.clone(),
                JsonValue::Bool(b) => if *b { "yes" } else { "no" }.to_owned(),
                other => other.to_string(),
            };
            Some((k.clone(), text))
        })
        .collect()
}

/// The source id: a mapped id attribute, else the feature id, read as its digits (`w123`, `way/123`).
fn feature_id(feature: &Feature, tags: &roadgen_ir::Tags) -> Option<i64> {
    let digits = |s: &str| {
        s.trim_start_matches(|c: char| !c.is_ascii_digit() && c != '-')
            .parse()
            .ok()
    };
    if let Some(id) = tags.get("@id").and_then(|s| digits(s)) {
        return Some(id);
    }
    match feature.id.as_ref()? {
        geojson::feature::Id::Number(n) => n.as_i64(),
        geojson::feature::Id::String(s) => digits(s),
    }
}

/// The pre-RFC 7946 `crs` member: `{"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::25831"}}`.
fn legacy_crs(value: &JsonValue) -> Result<SourceCrs, String> {
    let name = value
        .pointer("/properties/name")
        .and_then(JsonValue::as_str)
        .unwrap_or_default();
    if name.contains("CRS84") || name.ends_with(":4326") {
        return Ok(SourceCrs::Wgs84);
    }
    name.rsplit(':')
        .next()
        .and_then(|code| code.parse().ok())
        .map(SourceCrs::Epsg)
        .ok_or_else(|| format!("unsupported \"crs\" member: {value}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    fn read(text: &str) -> Result<SourceData, ReadError> {
        let mut f = tempfile::Builder::new()
            .suffix(".geojson")
            .tempfile()
            .unwrap();
        f.write_all(text.as_bytes()).unwrap();
        read_geojson(f.path(), &AttributeMapping::default())
    }

    #[test]
    fn lines_and_multilines_share_nodes_by_coordinates() {
        let d = read(r#"{"type":"FeatureCollection","features":[
          {"type":"Feature","id":"w5","properties":{"highway":"primary","bridge":true,"lanes":2},
           "geometry":{"type":"LineString","coordinates":[[1.5,42.5],[1.501,42.5]]}},
          {"type":"Feature","properties":{"fclass":"residential"},
           "geometry":{"type":"MultiLineString","coordinates":[[[1.501,42.5],[1.501,42.501]],[[1.6,42.6],[1.61,42.6]]]}},
          {"type":"Feature","properties":{"building":"yes"},
           "geometry":{"type":"LineString","coordinates":[[1.5,42.5],[1.7,42.5]]}},
          {"type":"Feature","properties":{"highway":"bus_stop"},"geometry":{"type":"Point","coordinates":[1.5,42.5]}}
        ]}"#)
        .unwrap();
        assert_eq!(d.ways.len(), 3);
        let w5 = d.ways.iter().find(|w| w.id == 5).unwrap();
        assert_eq!(w5.tags["bridge"], "yes");
        assert_eq!(w5.tags["lanes"], "2");
        assert_eq!(d.nodes.len(), 5);
        assert_eq!(
            d.diagnostics
                .count("road feature without line geometry (skipped)"),
            1
        );
    }

    #[test]
    fn out_of_range_coordinates_name_the_feature() {
        let e = read(
            r#"{"type":"FeatureCollection","features":[
          {"type":"Feature","properties":{"highway":"primary"},
           "geometry":{"type":"LineString","coordinates":[[1.5,42.5],[190.0,42.5]]}}]}"#,
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("feature #0") && e.to_string().contains("out of range"),
            "{e}"
        );
    }

    #[test]
    fn syntax_errors_give_the_line() {
        let e =
            read("{\"type\":\"FeatureCollection\",\n\"features\":[\n{\"type\":}]}").unwrap_err();
        assert!(e.to_string().contains("line 3"), "{e}");
    }

    #[test]
    fn legacy_crs_member_is_honoured() {
        let d = read(r#"{"type":"FeatureCollection","crs":{"type":"name","properties":{"name":"urn:ogc:def:crs:EPSG::25831"}},
          "features":[{"type":"Feature","properties":{"highway":"primary"},
           "geometry":{"type":"LineString","coordinates":[[400000,4700000],[400100,4700000]]}}]}"#)
        .unwrap();
        assert_eq!(d.crs, Some(SourceCrs::Epsg(25831)));
    }
}
