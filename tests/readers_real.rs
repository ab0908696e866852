//! The readers on the real Andorra data, against the counts in its SOURCES.md and against each other.

mod common;

use common::{run_tool, shared_data, tool};
use roadgen::summary::SourceSummary;
use roadgen::{BuildOptions, build, pipeline::Silent};
use roadgen_ir::SourceData;
use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

const PBF: &str = "andorra/andorra-2021-06-22.osm.pbf";
const CLIP: &str = "andorra/andorra-la-vella-clip-2021-06-22.osm";

fn summary(path: &Path, format: &'static str, data: &SourceData) -> SourceSummary {
    SourceSummary::of(path, format, data)
}

#[test]
fn pbf_matches_the_sources_counts() {
    let Some(path) = shared_data(PBF) else { return };
    let data = roadgen_osm::read_pbf(&path).unwrap();
    let s = summary(&path, "osm-pbf", &data);
    // SOURCES.md: 246,806 nodes, 12,735 ways; 4,806 highway ways referencing 111,580 nodes;
    // nodes shared by N highway ways (osmium, counting references): 2: 4807, 3: 827, 4: 91, 5: 10, 6: 1, 8: 1.
    assert_eq!((s.nodes_in_file, s.ways_in_file), (246_806, 12_735));
    assert_eq!(s.highway_ways, 4_806);
    assert_eq!(s.highway_node_refs, 111_580);
    let expected: BTreeMap<u32, u64> =
        [(2, 4807), (3, 827), (4, 91), (5, 10), (6, 1), (8, 1)].into();
    assert_eq!(s.nodes_referenced_n_times, expected);
    assert_eq!(s.highway_ways_by_class["residential"], 743);
    assert_eq!(s.highway_ways_by_class["primary"], 515);
    // Only the nodes road ways use are kept, each once, and public transport stops (platforms
    // and poles beside the roads, for `--stops`).
    let used: std::collections::HashSet<i64> = data
        .ways
        .iter()
        .flat_map(|w| w.nodes.iter().copied())
        .collect();
    let beside: Vec<_> = data
        .nodes
        .iter()
        .filter(|n| !used.contains(&n.id))
        .collect();
    assert!(
        beside.iter().all(|n| {
            let t = |k: &str, v: &str| n.tags.get(k).is_some_and(|x| x == v);
            t("highway", "bus_stop")
                || t("railway", "tram_stop")
                || t("public_transport", "platform")
                || t("public_transport", "stop_position")
        }),
        "{beside:?}"
    );
    assert_eq!((data.nodes.len() - beside.len()) as u64, s.highway_nodes);
    // SOURCES.md's tag counts: oneway 790 (the one-way values yes and -1; 224 more say oneway=no),
    // lanes 747, layer 358, bridge 343, tunnel 44.
    let tagged = |k: &str| {
        data.ways
            .iter()
            .filter(|w| w.tags.get(k).is_some_and(|v| v != "no"))
            .count()
    };
    assert_eq!(
        (
            tagged("oneway"),
            tagged("lanes"),
            tagged("layer"),
            tagged("bridge"),
            tagged("tunnel")
        ),
        (790, 747, 358, 343, 44)
    );
}

#[test]
fn xml_clip_matches_the_sources_counts() {
    let Some(path) = shared_data(CLIP) else {
        return;
    };
    let data = roadgen_osm::read_xml(&path).unwrap();
    let s = summary(&path, "osm", &data);
    // SOURCES.md: 23,758 nodes, 2,435 ways; 882 highway ways referencing 7,971 nodes;
    // nodes shared by 3/4/5 highway ways: 144 / 27 / 3.
    assert_eq!((s.nodes_in_file, s.ways_in_file), (23_758, 2_435));
    assert_eq!((s.highway_ways, s.highway_node_refs), (882, 7_971));
    assert_eq!(
        (
            s.nodes_referenced_n_times[&3],
            s.nodes_referenced_n_times[&4],
            s.nodes_referenced_n_times[&5]
        ),
        (144, 27, 3)
    );
    let roundabouts = data
        .ways
        .iter()
        .filter(|w| w.tags.get("junction").is_some_and(|v| v == "roundabout"))
        .count();
    assert_eq!(roundabouts, 23);
}

/// The same data as XML and as PBF (made from the XML by osmium at test time) reads the same.
#[test]
fn xml_and_pbf_readers_agree() {
    let Some(clip) = shared_data(CLIP) else {
        return;
    };
    if !tool("osmium") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let pbf = dir.path().join("clip.osm.pbf");
    run_tool(
        Command::new("osmium")
            .arg("cat")
            .arg(&clip)
            .arg("-o")
            .arg(&pbf),
    );
    let (x, p) = (
        roadgen_osm::read_xml(&clip).unwrap(),
        roadgen_osm::read_pbf(&pbf).unwrap(),
    );
    assert_eq!(x.ways, p.ways, "ways, node lists and tags");
    assert_eq!(
        (x.ways_in_file, x.nodes_in_file),
        (p.ways_in_file, p.nodes_in_file)
    );
    assert_eq!(x.nodes.len(), p.nodes.len());
    for (a, b) in x.nodes.iter().zip(&p.nodes) {
        assert_eq!((a.id, &a.tags), (b.id, &b.tags));
        // PBF stores coordinates in units of 100 nanodegrees, as OSM XML's 7 decimals: the very
        // same numbers, so the two builds give the same bytes.
        assert_eq!((a.x, a.y), (b.x, b.y), "node {}", a.id);
    }
}

/// GeoJSON exported by osmium from the clip gives the same road network as the clip itself:
/// connections come from shared coordinates instead of node ids.
#[test]
fn geojson_export_builds_the_same_network() {
    let Some(clip) = shared_data(CLIP) else {
        return;
    };
    if !tool("osmium") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let geojson = dir.path().join("clip.geojson");
    run_tool(
        Command::new("osmium")
            .args(["export", "--geometry-types=linestring", "-a", "id", "-o"])
            .arg(&geojson)
            .arg(&clip),
    );
    let opts = BuildOptions::default();
    let (a, b) = (
        build(&clip, &opts, &Silent).unwrap(),
        build(&geojson, &opts, &Silent).unwrap(),
    );
    assert_eq!(b.summary().input.format, "geojson");
    let (ga, gb) = (&a.summary().graph, &b.summary().graph);
    assert_eq!(
        (ga.segments, ga.junctions, ga.ways_used),
        (gb.segments, gb.junctions, gb.ways_used)
    );
    assert_eq!(ga.junctions_by_legs, gb.junctions_by_legs);
    assert_eq!(ga.km_by_class, gb.km_by_class);
    let ids = |o: &roadgen::Outcome| {
        o.graph()
            .segments
            .iter()
            .map(|s| s.way_id)
            .collect::<Vec<_>>()
    };
    assert_eq!(
        ids(&a),
        ids(&b),
        "osmium's @id property is read as the way id"
    );
}

/// A shapefile written from the clip's roads (Geofabrik column names, one-letter flags) reads back
/// into the same network.
#[test]
fn shapefile_of_the_clip_builds_the_same_network() {
    use shapefile::dbase::{FieldName, FieldValue, Record, TableWriterBuilder};
    let Some(clip) = shared_data(CLIP) else {
        return;
    };
    let data = roadgen_osm::read_xml(&clip).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let shp = dir.path().join("roads.shp");
    let name = |n: &str| FieldName::try_from(n).unwrap();
    let table = TableWriterBuilder::new()
        .add_numeric_field(name("osm_id"), 12, 0)
        .add_character_field(name("fclass"), 30)
        .add_character_field(name("name"), 80)
        .add_character_field(name("oneway"), 1)
        .add_numeric_field(name("lanes"), 4, 0)
        .add_character_field(name("maxspeed"), 20)
        .add_numeric_field(name("layer"), 4, 0)
        .add_character_field(name("bridge"), 1)
        .add_character_field(name("tunnel"), 1)
        .add_character_field(name("junction"), 20);
    let mut writer = shapefile::Writer::from_path(&shp, table).unwrap();
    for w in &data.ways {
        let pts: Vec<shapefile::Point> = w
            .nodes
            .iter()
            .map(|id| data.node(*id).unwrap())
            .map(|n| shapefile::Point::new(n.x, n.y))
            .collect();
        let t = |k: &str| w.tags.get(k).cloned();
        let flag = |k: &str| {
            FieldValue::Character(Some(
                if t(k).is_some_and(|v| v != "no") {
                    "T"
                } else {
                    "F"
                }
                .to_owned(),
            ))
        };
        // Geofabrik's flags; an untagged way leaves the column empty so implied one-ways stay so.
        let oneway = match t("oneway").as_deref() {
            Some("yes") => Some("F"),
            Some("-1") => Some("T"),
            Some(_) => Some("B"),
            None => None,
        };
        let mut r = Record::default();
        r.insert("osm_id".into(), FieldValue::Numeric(Some(w.id as f64)));
        r.insert("fclass".into(), FieldValue::Character(t("highway")));
        r.insert("name".into(), FieldValue::Character(t("name")));
        r.insert(
            "oneway".into(),
            FieldValue::Character(oneway.map(String::from)),
        );
        r.insert(
            "lanes".into(),
            FieldValue::Numeric(t("lanes").and_then(|v| v.parse().ok())),
        );
        r.insert("maxspeed".into(), FieldValue::Character(t("maxspeed")));
        r.insert(
            "layer".into(),
            FieldValue::Numeric(t("layer").and_then(|v| v.parse().ok())),
        );
        r.insert("bridge".into(), flag("bridge"));
        r.insert("tunnel".into(), flag("tunnel"));
        r.insert("junction".into(), FieldValue::Character(t("junction")));
        writer
            .write_shape_and_record(&shapefile::Polyline::new(pts), &r)
            .unwrap();
    }
    drop(writer);
    std::fs::write(shp.with_extension("prj"), r#"GEOGCS["GCS_WGS_1984",DATUM["D_WGS_1984",SPHEROID["WGS_1984",6378137.0,298.257223563]],PRIMEM["Greenwich",0.0],UNIT["Degree",0.0174532925199433]]"#).unwrap();

    let opts = BuildOptions::default();
    let (a, b) = (
        build(&clip, &opts, &Silent).unwrap(),
        build(&shp, &opts, &Silent).unwrap(),
    );
    assert_eq!(b.summary().input.format, "shapefile");
    assert_eq!(b.summary().input.highway_ways, 882);
    let (ga, gb) = (&a.summary().graph, &b.summary().graph);
    assert_eq!(
        (
            ga.segments,
            ga.junctions,
            ga.oneway_segments,
            ga.bridge_segments
        ),
        (
            gb.segments,
            gb.junctions,
            gb.oneway_segments,
            gb.bridge_segments
        )
    );
    assert_eq!(ga.junctions_by_legs, gb.junctions_by_legs);
    assert_eq!(ga.km_by_class, gb.km_by_class);
    // Lane counts agree wherever the OSM way has no per-direction lane tags (those have no
    // Geofabrik column, so the shapefile cannot carry them).
    let way_tags: BTreeMap<i64, &roadgen_ir::Tags> =
        data.ways.iter().map(|w| (w.id, &w.tags)).collect();
    let mut compared = 0;
    for (sa, sb) in a.graph().segments.iter().zip(&b.graph().segments) {
        assert_eq!(sa.way_id, sb.way_id);
        if !way_tags[&sa.way_id].keys().any(|k| k.starts_with("lanes:")) {
            assert_eq!(
                (sa.attrs.lanes_forward, sa.attrs.lanes_backward),
                (sb.attrs.lanes_forward, sb.attrs.lanes_backward),
                "way {}",
                sa.way_id
            );
            compared += 1;
        }
    }
    assert!(compared > 1000, "{compared}");
}
