use crate::Diagnostics;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Tags in OSM's vocabulary (`highway`, `lanes`, `oneway`, ...). Ordered, so output is deterministic.
pub type Tags = BTreeMap<String, String>;

/// The road class of a way with these tags: its `highway` value; else `tram` for a tram track
/// on its own (`railway=tram`), which the typemap describes like a road class. `None`: not a
/// way roadgen builds.
pub fn road_class(tags: &Tags) -> Option<&str> {
    match (tags.get("highway"), tags.get("railway")) {
        (Some(h), _) => Some(h),
        (None, Some(r)) if r == "tram" => Some("tram"),
        _ => None,
    }
}

/// The CRS a reader found its coordinates in.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub enum SourceCrs {
    /// Longitude/latitude on WGS84 (OSM, RFC 7946 GeoJSON, most shapefiles from OSM).
    Wgs84,
    /// A CRS known by its EPSG code (from a `.prj` or a legacy GeoJSON `crs` member).
    Epsg(u32),
    /// A CRS given as a PROJ string.
    Proj(String),
}

impl SourceCrs {
    /// The EPSG code, where the CRS has one (WGS84 lon/lat is 4326).
    pub fn epsg(&self) -> Option<u32> {
        match self {
            SourceCrs::Wgs84 => Some(4326),
            SourceCrs::Epsg(code) => Some(*code),
            SourceCrs::Proj(_) => None,
        }
    }

    /// Longitude/latitude degrees on WGS84, the CRS the networks are georeferenced from.
    pub fn is_wgs84_lonlat(&self) -> bool {
        self.epsg() == Some(4326)
    }
}

impl std::fmt::Display for SourceCrs {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SourceCrs::Wgs84 => write!(f, "EPSG:4326"),
            SourceCrs::Epsg(code) => write!(f, "EPSG:{code}"),
            SourceCrs::Proj(def) => write!(f, "'{def}'"),
        }
    }
}

/// One input vertex. `x`, `y` are in the source CRS (lon, lat for WGS84).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SourceNode {
    pub id: i64,
    pub x: f64,
    pub y: f64,
    pub tags: Tags,
}

/// One input polyline with its attributes, as a list of node ids.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SourceWay {
    pub id: i64,
    pub nodes: Vec<i64>,
    pub tags: Tags,
}

/// What a reader produces: road ways and the nodes they use, sorted by id.
///
/// Readers keep only ways that carry a road class (`highway=*` after attribute mapping) and only the
/// nodes those ways reference; which classes count as drivable is decided later, by the typemap.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct SourceData {
    pub crs: Option<SourceCrs>,
    /// Sorted by id, unique.
    pub nodes: Vec<SourceNode>,
    /// Sorted by id, unique.
    pub ways: Vec<SourceWay>,
    /// Turn restriction relations (OSM readers only), sorted by id.
    pub relations: Vec<SourceRelation>,
    /// Ways the reader saw in the file, roads or not.
    pub ways_in_file: u64,
    /// Nodes the reader saw in the file (for coordinate-based formats: vertices).
    pub nodes_in_file: u64,
    pub diagnostics: Diagnostics,
}

impl SourceData {
    pub fn node(&self, id: i64) -> Option<&SourceNode> {
        self.nodes
            .binary_search_by_key(&id, |n| n.id)
            .ok()
            .map(|i| &self.nodes[i])
    }
}

/// Which source attribute holds each road property, for formats without OSM's tag vocabulary
/// (shapefiles, GeoJSON from other tools). Each field lists candidate attribute names; the first one
/// present in a record wins. Attributes that are not mapped pass through under their own names, so
/// GeoJSON exported from OSM (whose properties are OSM tags) needs no mapping at all.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AttributeMapping {
    pub class: Vec<String>,
    pub id: Vec<String>,
    pub lanes: Vec<String>,
    pub width: Vec<String>,
    pub maxspeed: Vec<String>,
    pub oneway: Vec<String>,
    pub name: Vec<String>,
    #[serde(rename = "ref")]
    pub reference: Vec<String>,
    pub layer: Vec<String>,
    pub bridge: Vec<String>,
    pub tunnel: Vec<String>,
}

fn names(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| (*s).to_owned()).collect()
}

impl Default for AttributeMapping {
    /// OSM tag names first, then the column names of Geofabrik's OSM shapefiles (`fclass`, `osm_id`)
    /// and other common ones.
    fn default() -> Self {
        Self {
            class: names(&["highway", "fclass", "road_class", "class", "type"]),
            id: names(&["osm_id", "@id", "id"]),
            lanes: names(&["lanes", "num_lanes", "nlanes"]),
            width: names(&["width"]),
            maxspeed: names(&["maxspeed", "max_speed", "speed"]),
            oneway: names(&["oneway", "one_way"]),
            name: names(&["name"]),
            reference: names(&["ref"]),
            layer: names(&["layer"]),
            bridge: names(&["bridge"]),
            tunnel: names(&["tunnel"]),
        }
    }
}

impl AttributeMapping {
    /// Turns one record's attributes (name, value as text) into OSM-style tags.
    ///
    /// Mapped attributes are renamed to their OSM key and their values normalised (Geofabrik's
    /// one-letter flags: `oneway` F = with the digitising direction, T = against it, B = both ways;
    /// `bridge`/`tunnel` T/F). Unmapped attributes keep their names. Empty values are dropped.
    pub fn to_tags(&self, attributes: &[(String, String)]) -> Tags {
        let lookup = |candidates: &[String]| -> Option<(usize, &str)> {
            candidates.iter().find_map(|c| {
                attributes
                    .iter()
                    .position(|(k, v)| k.eq_ignore_ascii_case(c) && !v.trim().is_empty())
                    .map(|i| (i, attributes[i].1.trim()))
            })
        };
        let mut used = vec![false; attributes.len()];
        let mut tags = Tags::new();
        let fields: [(&str, &[String]); 11] = [
            ("highway", &self.class),
            ("@id", &self.id),
            ("lanes", &self.lanes),
            ("width", &self.width),
            ("maxspeed", &self.maxspeed),
            ("oneway", &self.oneway),
            ("name", &self.name),
            ("ref", &self.reference),
            ("layer", &self.layer),
            ("bridge", &self.bridge),
            ("tunnel", &self.tunnel),
        ];
        for (key, candidates) in fields {
            if let Some((i, value)) = lookup(candidates) {
                used[i] = true;
                tags.insert(key.to_owned(), normalise(key, value));
            }
        }
        for ((k, v), used) in attributes.iter().zip(used) {
            if !used && !v.trim().is_empty() && !tags.contains_key(k) {
                tags.insert(k.clone(), v.trim().to_owned());
            }
        }
        tags
    }
}

fn normalise(key: &str, value: &str) -> String {
    match (key, value) {
        ("oneway", "F" | "FT") => "yes".into(),
        ("oneway", "T" | "TF") => "-1".into(),
        ("oneway", "B" | "N") => "no".into(),
        ("bridge" | "tunnel", "T" | "t" | "1" | "true" | "True") => "yes".into(),
        ("bridge" | "tunnel", "F" | "f" | "0" | "false" | "False") => "no".into(),
        // Numeric columns often come back as "2.0" from dBase.
        ("lanes" | "layer", v) if v.ends_with(".0") => v.trim_end_matches(".0").into(),
        _ => value.to_owned(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn attrs(list: &[(&str, &str)]) -> Vec<(String, String)> {
        list.iter()
            .map(|(k, v)| ((*k).into(), (*v).into()))
            .collect()
    }

    #[test]
    fn geofabrik_columns_become_osm_tags() {
        let tags = AttributeMapping::default().to_tags(&attrs(&[
            ("osm_id", "42"),
            ("fclass", "primary"),
            ("oneway", "T"),
            ("bridge", "T"),
            ("tunnel", "F"),
            ("layer", "1.0"),
            ("maxspeed", "0"),
            ("code", "5113"),
        ]));
        assert_eq!(tags["highway"], "primary");
        assert_eq!(tags["@id"], "42");
        assert_eq!(tags["oneway"], "-1");
        assert_eq!(tags["bridge"], "yes");
        assert_eq!(tags["tunnel"], "no");
        assert_eq!(tags["layer"], "1");
        assert_eq!(tags["code"], "5113");
        assert!(!tags.contains_key("fclass"));
    }

    #[test]
    fn osm_properties_pass_through_and_first_candidate_wins() {
        let tags = AttributeMapping::default().to_tags(&attrs(&[
            ("highway", "residential"),
            ("fclass", "service"),
            ("lanes:forward", "2"),
            ("name", " "),
        ]));
        assert_eq!(tags["highway"], "residential");
        assert_eq!(tags["lanes:forward"], "2");
        assert_eq!(tags["fclass"], "service");
        assert!(!tags.contains_key("name"));
    }
}

/// What an OSM relation member is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum MemberKind {
    Node,
    Way,
    Relation,
}

/// One member of a relation: what, which, in which role.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Member {
    pub kind: MemberKind,
    pub id: i64,
    pub role: String,
}

/// A relation as the file has it. Readers keep only turn restrictions (`type=restriction` and
/// `type=restriction:<vehicle>`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SourceRelation {
    pub id: i64,
    pub members: Vec<Member>,
    pub tags: Tags,
}
