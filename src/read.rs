//! Reading: the input formats, one row each (as GDAL's drivers or pandoc's readers), recognised
//! by content first and by extension second. Each reader (a crate in `formats/`) gives the
//! format-neutral [`SourceData`]. The output formats are [`crate::write`].

use crate::options::BuildOptions;
use roadgen_ir::{ReadError, SourceData};
use std::io::Read;
use std::path::Path;

pub struct InputFormat {
    pub name: &'static str,
    pub description: &'static str,
    /// Lower-case, without the dot; `osm.pbf` matches `x.osm.pbf`.
    pub extensions: &'static [&'static str],
    pub sniff: fn(&[u8]) -> bool,
    pub read: fn(&Path, &BuildOptions) -> Result<SourceData, ReadError>,
}

fn sniff_osm(head: &[u8]) -> bool {
    matches!(
        roadgen_osm::sniff(head),
        Some(roadgen_osm::Sniffed::Xml | roadgen_osm::Sniffed::GzipXml)
    )
}

pub const INPUTS: &[InputFormat] = &[
    InputFormat {
        name: "osm-pbf",
        description: "OpenStreetMap PBF",
        extensions: &["osm.pbf", "pbf"],
        sniff: |h| roadgen_osm::sniff(h) == Some(roadgen_osm::Sniffed::Pbf),
        read: |p, _| roadgen_osm::read_pbf(p),
    },
    InputFormat {
        name: "osm",
        description: "OpenStreetMap XML, plain or gzip-compressed",
        extensions: &["osm", "osm.gz", "xml"],
        sniff: sniff_osm,
        read: |p, _| roadgen_osm::read_xml(p),
    },
    InputFormat {
        name: "shapefile",
        description: "ESRI shapefile of line axes (.shp with .dbf, optional .prj)",
        extensions: &["shp", "dbf", "shx"],
        sniff: roadgen_shapefile::sniff,
        read: |p, o| roadgen_shapefile::read_shapefile(p, &o.typemap.attributes),
    },
    InputFormat {
        name: "geojson",
        description: "GeoJSON LineString/MultiLineString features (RFC 7946)",
        extensions: &["geojson", "json"],
        sniff: roadgen_geojson::sniff,
        read: |p, o| roadgen_geojson::read_geojson(p, &o.typemap.attributes),
    },
];

pub fn input_by_name(name: &str) -> Option<&'static InputFormat> {
    INPUTS.iter().find(|f| f.name == name)
}

fn list_inputs() -> String {
    INPUTS
        .iter()
        .map(|f| format!("{} ({})", f.name, f.extensions.join(", ")))
        .collect::<Vec<_>>()
        .join("; ")
}

/// Picks the input format of `path`: by its first bytes, then by its extension.
pub fn detect_input(path: &Path) -> Result<&'static InputFormat, ReadError> {
    let sniffed_path = roadgen_shapefile::main_file(path);
    let mut head = Vec::with_capacity(64);
    match std::fs::File::open(&sniffed_path) {
        Ok(f) => {
            f.take(64)
                .read_to_end(&mut head)
                .map_err(|e| ReadError::new(path, format!("cannot read: {e}")))?;
        }
        Err(e) if sniffed_path != path && e.kind() == std::io::ErrorKind::NotFound => {
            // A shapefile side file without its .shp: the reader says what is missing.
            return Ok(input_by_name("shapefile").expect("registered"));
        }
        Err(e) => return Err(ReadError::new(path, format!("cannot open: {e}"))),
    }
    if let Some(f) = INPUTS.iter().find(|f| (f.sniff)(&head)) {
        return Ok(f);
    }
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    let by_extension = INPUTS.iter().find(|f| {
        f.extensions
            .iter()
            .any(|e| name.ends_with(&format!(".{e}")))
    });
    match by_extension {
        Some(f) if !head.is_empty() => Err(ReadError::new(
            path,
            format!(
                "the name says {} but the content is not; known formats: {}",
                f.name,
                list_inputs()
            ),
        )),
        _ if head.is_empty() => Err(ReadError::new(path, "the file is empty")),
        _ => Err(ReadError::new(
            path,
            format!("unknown input format; known formats: {}", list_inputs()),
        )),
    }
}
