//! What independent readers see in the outputs (issue 20), on real data in 3D: the Andorra la
//! Vella clip on its GeoTIFF and the Porto Ribeira clip on its two EU-DEM tiles (EPSG:3035 by
//! parameters). sumolib's 3D seams (`check-sumo-net --max-seam`), the profiles against the DEM
//! (`check-elevation`, which samples the DEM in lon/lat: the EU-DEM is warped with GDAL first,
//! `scripts/dem-to-lonlat.py`), and the report's own seam measure agreeing with them; GEOS on
//! the clip's GeoJSON (`check-geojson`).

mod common;

use common::{run_checker, shared_data, shared_tool, sumo_binary};
use roadgen::write::{OUTPUTS, OutputOptions, write_outputs};
use roadgen::{BuildOptions, Outcome};
use std::path::{Path, PathBuf};

/// The number after `key: ` in a checker's output (check-elevation prints two on some lines).
fn number(report: &std::collections::BTreeMap<String, String>, key: &str) -> f64 {
    let text = &report["output"];
    let at = text
        .find(&format!("{key}: "))
        .unwrap_or_else(|| panic!("no {key}: {text}"));
    let rest = &text[at + key.len() + 2..];
    rest.split_whitespace().next().unwrap().parse().unwrap()
}

fn build_3d(input: &Path, dems: Vec<PathBuf>) -> Outcome {
    let options = BuildOptions {
        dems,
        terrain_mesh: false,
        ..BuildOptions::default()
    };
    roadgen::build(input, &options, &roadgen::pipeline::Silent).unwrap()
}

fn write_net(o: &Outcome, dir: &Path) -> PathBuf {
    let formats: Vec<_> = OUTPUTS.iter().filter(|f| f.name == "sumo").collect();
    write_outputs(dir, "net", &formats, o, &OutputOptions::default()).unwrap();
    dir.join("net.net.xml")
}

/// Every lane meets its internal lanes within 1 cm in height (sumolib, as check-sumo-net reads
/// the net), the net simulates, and the report's seam measure says the same.
fn assert_seamless(o: &Outcome, net: &Path) {
    let report = o.summary().network.passes.elevation.as_ref().unwrap();
    assert!(report.max_seam_step <= 0.01, "{}", report.max_seam_step);
    let Some(checker) = shared_tool("check-sumo-net") else {
        return;
    };
    let r = run_checker(&checker, &[net.to_str().unwrap(), "--max-seam", "0.01"]);
    assert_eq!(r["result"], "PASS", "{}", r["output"]);
    assert!(number(&r, "seam_max_3d_m") <= 0.01, "{}", r["output"]);
}

/// check-elevation's figures for the net on `dem` (warped to lon/lat when projected).
fn elevation_check(
    net: &Path,
    dem: &Path,
    dir: &Path,
) -> std::collections::BTreeMap<String, String> {
    let checker = shared_tool("check-elevation").unwrap();
    // check-elevation installs rasterio into the venv the warp runs in.
    let sample = shared_tool("samples/ref.net.xml").unwrap();
    run_checker(&checker, &[sample.to_str().unwrap(), dem.to_str().unwrap()]);
    let lonlat = dir.join("dem-lonlat.tif");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/dem-to-lonlat.py");
    common::run_tool(
        std::process::Command::new(sumo_binary("python"))
            .arg(&script)
            .arg(dem)
            .arg(&lonlat),
    );
    run_checker(
        &checker,
        &[
            net.to_str().unwrap(),
            lonlat.to_str().unwrap(),
            "--max-seam",
            "0.01",
        ],
    )
}

#[test]
fn andorra_clip_in_3d_has_no_seams() {
    let (Some(clip), Some(tif)) = (
        shared_data("andorra/andorra-la-vella-clip-2021-06-22.osm"),
        shared_data("andorra/andorra_srtm3_dem.tif"),
    ) else {
        return;
    };
    let o = build_3d(&clip, vec![tif.clone()]);
    let dir = tempfile::tempdir().unwrap();
    let net = write_net(&o, dir.path());
    assert_seamless(&o, &net);
    if shared_tool("check-elevation").is_none() {
        return;
    }
    let r = elevation_check(&net, &tif, dir.path());
    eprintln!("{}", r["output"]);
    assert!(number(&r, "seam_step_max_m") <= 0.01, "{}", r["output"]);
    // At least 10× smoother than the DEM draped under the same lanes. (Its p90 distance from
    // the DEM is over 5 m: a tenth of the clip's lanes are the two tubes of the Túnel dels dos
    // Valires, up to 280 m under the mountain.)
    assert!(
        number(&r, "roughness_ratio_draped_over_road") >= 10.0,
        "{}",
        r["output"]
    );
}

/// Porto's steep old town on the EU-DEM: read through its user-defined GeoKeys, the profiles lie
/// on the DEM as GDAL reprojects it (p90 within 5 m), and no lane steps onto its internal lane.
#[test]
fn porto_ribeira_on_the_eu_dem_has_no_seams() {
    let (Some(clip), Some(porto), Some(gaia)) = (
        shared_data("porto/porto-ribeira-clip-2015-06-06.osm"),
        shared_data("porto/porto_eudem_25m_epsg3035.tif"),
        shared_data("porto/gaia_eudem_25m_epsg3035.tif"),
    ) else {
        return;
    };
    let o = build_3d(&clip, vec![porto.clone(), gaia]);
    // No Link over its own Intersection by more than 4 m² (28.5 m² before an Intersection cut in
    // pieces by a Link entering at a shallow angle kept its piece with the cut points), and every
    // polygon valid: a hairpin 4.5 m across on a 5 m road (way 313476528) once gave a Link whose
    // inner boundary crossed its own cut line.
    let q = &o.summary().network.quality;
    assert!(q.max_own_overlap < 4.0, "{q:?}");
    assert_eq!(
        (q.invalid_link_polygons, q.invalid_intersection_polygons),
        (0, 0),
        "{q:?}"
    );
    let dir = tempfile::tempdir().unwrap();
    let net = write_net(&o, dir.path());
    assert_seamless(&o, &net);
    if shared_tool("check-elevation").is_none() {
        return;
    }
    // The clip lies on both tiles, which agree where they overlap: the first is the reference.
    let r = elevation_check(&net, &porto, dir.path());
    eprintln!("{}", r["output"]);
    assert!(number(&r, "seam_step_max_m") <= 0.01, "{}", r["output"]);
    assert!(
        number(&r, "dem_deviation_p90_abs_m") <= 5.0,
        "{}",
        r["output"]
    );
}

/// The clip's GeoJSON read with GEOS (shapely), as PostGIS, QGIS and GDAL read it: every Link and
/// Intersection polygon OGC-valid on the coordinates as written, and the report counting the same.
/// Built with sidewalks (the widest roads, so the closest calls) and so with walking areas, which
/// check-geojson then reads in place of the Intersections from a copy of the file.
/// (Same-level overlaps, which check-geojson also counts, are not yet all gone: the limit here is
/// lifted to look at validity alone.)
#[test]
fn andorra_clip_polygons_are_valid_as_written() {
    let Some(clip) = shared_data("andorra/andorra-la-vella-clip-2021-06-22.osm") else {
        return;
    };
    let options = BuildOptions {
        sidewalks: true,
        ..BuildOptions::default()
    };
    let o = roadgen::build(&clip, &options, &roadgen::pipeline::Silent).unwrap();
    let q = &o.summary().network.quality;
    assert_eq!(
        (q.invalid_link_polygons, q.invalid_intersection_polygons),
        (0, 0)
    );
    // Surfaces on one level apart, the walkways given up where junctions crowd each other.
    assert_eq!(
        (
            q.overlapping_links,
            q.links_overlapping_foreign_intersections,
            q.overlapping_intersections
        ),
        (0, 0, 0),
        "{q:?}"
    );
    assert!(
        o.network().walking_areas.len() > 1000,
        "{}",
        o.network().walking_areas.len()
    );
    let Some(checker) = shared_tool("check-geojson") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let formats: Vec<_> = OUTPUTS.iter().filter(|f| f.name == "geojson").collect();
    write_outputs(dir.path(), "clip", &formats, &o, &OutputOptions::default()).unwrap();
    let file = dir.path().join("clip.geojson");
    let r = run_checker(&checker, &[file.to_str().unwrap(), "--max-overlap", "1e9"]);
    assert_eq!(r["result"], "PASS", "{}", r["output"]);
    assert_eq!(number(&r, "invalid_link_polygons"), 0.0);
    assert_eq!(number(&r, "invalid_intersection_polygons"), 0.0);
    // The walking areas as the layer check-geojson reads for Intersections.
    let walking = dir.path().join("walking.geojson");
    let text = std::fs::read_to_string(&file).unwrap();
    let mut doc: serde_json::Value = serde_json::from_str(&text).unwrap();
    let features = doc["features"].as_array_mut().unwrap();
    let layer = |f: &serde_json::Value| f["properties"]["layer"].as_str().unwrap_or("").to_owned();
    features.retain(|f| matches!(layer(f).as_str(), "links" | "seg_axes" | "walking_areas"));
    for f in features.iter_mut() {
        if layer(f) == "walking_areas" {
            f["properties"]["layer"] = "intersections".into();
        }
    }
    std::fs::write(&walking, serde_json::to_string(&doc).unwrap()).unwrap();
    let r = run_checker(
        &checker,
        &[walking.to_str().unwrap(), "--max-overlap", "1e9"],
    );
    assert_eq!(
        number(&r, "intersection_polygons"),
        o.network().walking_areas.len() as f64
    );
    assert_eq!(
        number(&r, "invalid_intersection_polygons"),
        0.0,
        "{}",
        r["output"]
    );
}
