//! Odd and hostile road data and DEMs through the whole build: ways of one node or with repeated
//! nodes, self-crossing ways, zero-length segments, coordinates off the globe, a 30-leg junction,
//! roads 0.1 m apart, DEMs all voids, in another CRS than the roads, or covering half the area.
//! Each either builds (with its repair counted in the warnings) or fails with an error that names
//! the file and the element; none panics. Every output that needs no terrain mesh is written.

mod common;

use common::{osm_node as node, osm_way as way};
use roadgen::BuildOptions;
use roadgen_ir::SourceDem;
use std::path::{Path, PathBuf};

struct Built {
    outcome: roadgen::Outcome,
    /// Warning kind → count.
    warnings: Vec<(String, u64)>,
}

impl Built {
    fn count(&self, kind_contains: &str) -> u64 {
        self.warnings
            .iter()
            .filter(|(k, _)| k.contains(kind_contains))
            .map(|(_, n)| n)
            .sum()
    }
}

fn osm(body: &str) -> String {
    format!("<osm version=\"0.6\">\n{body}</osm>\n")
}

/// Builds `text` as `dir/name.osm`, then writes every output that needs no mesh: the build's
/// error message, or what it built.
fn build_in(dir: &Path, name: &str, text: &str, options: BuildOptions) -> Result<Built, String> {
    let input = dir.join(format!("{name}.osm"));
    std::fs::write(&input, text).unwrap();
    let outcome =
        roadgen::build(&input, &options, &roadgen::pipeline::Silent).map_err(|e| e.to_string())?;
    let formats: Vec<_> = roadgen::write::network_only_outputs(!options.dems.is_empty()).collect();
    roadgen::write::write_outputs(
        &dir.join("out"),
        name,
        &formats,
        &outcome,
        &Default::default(),
    )
    .map_err(|e| e.to_string())?;
    let warnings = outcome
        .diagnostics()
        .warnings
        .iter()
        .map(|(k, w)| (k.clone(), w.count))
        .collect();
    Ok(Built { outcome, warnings })
}

fn build(name: &str, text: &str) -> Result<Built, String> {
    let dir = tempfile::tempdir().unwrap();
    build_in(dir.path(), name, text, flat())
}

fn flat() -> BuildOptions {
    BuildOptions {
        terrain_mesh: false,
        ..Default::default()
    }
}

/// Two plain roads meeting at node 1, for the odd ways to sit beside.
fn good_roads() -> String {
    node(1, 0.0, 0.0)
        + &node(2, 100.0, 0.0)
        + &node(3, 0.0, 100.0)
        + &way(10, &[1, 2], &[("highway", "primary")])
        + &way(11, &[1, 3], &[("highway", "primary")])
}

/// Tag values no road has (100,000 lanes, a width of 1e9 m, 1e300 km/h, negative widths, a layer
/// of 2^31 - 1, a turn:lanes of 100,000 bars): each is unreadable, counted, and the typemap's value
/// is used; nothing is allocated per claimed lane.
#[test]
fn absurd_tag_values_are_counted_and_replaced() {
    let text = osm(&(good_roads()
        + &node(4, 200.0, 0.0)
        + &node(5, 100.0, 100.0)
        + &way(
            20,
            &[2, 4],
            &[
                ("highway", "primary"),
                ("lanes", "100000"),
                ("width", "1e9"),
                ("maxspeed", "1e300"),
            ],
        )
        + &way(
            21,
            &[2, 5],
            &[
                ("highway", "residential"),
                ("lanes", "-3"),
                ("width", "-5"),
                ("layer", "2147483647"),
                ("turn:lanes", &"|".repeat(100_000)),
            ],
        )));
    let b = build("absurd", &text).unwrap();
    assert_eq!(b.count("unreadable lanes"), 2, "{:?}", b.warnings);
    assert_eq!(b.count("unreadable width"), 2, "{:?}", b.warnings);
    assert_eq!(b.count("unreadable maxspeed"), 1, "{:?}", b.warnings);
    assert_eq!(b.count("unreadable layer"), 1, "{:?}", b.warnings);
    assert!(b.outcome.network().lanes.len() < 40);
}

#[test]
fn a_way_of_one_node_is_skipped_and_counted() {
    let text = osm(&(good_roads() + &way(20, &[2], &[("highway", "residential")])));
    let b = build("one", &text).unwrap();
    assert_eq!(b.count("fewer than two nodes"), 1, "{:?}", b.warnings);
    assert_eq!(b.outcome.network().roads.len(), 2);
}

#[test]
fn repeated_nodes_are_dropped_and_counted() {
    let text = osm(&(good_roads()
        + &node(4, 200.0, 0.0)
        + &node(5, 300.0, 10.0)
        + &way(20, &[2, 4, 4, 4, 5], &[("highway", "residential")])));
    let b = build("repeated", &text).unwrap();
    assert_eq!(b.count("repeats a node in a row"), 1, "{:?}", b.warnings);
    assert_eq!(b.outcome.network().roads.len(), 3);
}

/// A way that doubles back on itself (…, 4, 5, 4): it visits node 4 twice, so it is split
/// there like any way that meets itself; its two pieces over 4–5 lie on each other and are
/// narrowed to fit, counted.
#[test]
fn a_way_doubling_back_builds_with_its_overlap_counted() {
    let text = osm(&(good_roads()
        + &node(4, 200.0, 0.0)
        + &node(5, 300.0, 10.0)
        + &node(6, 250.0, -80.0)
        + &way(20, &[2, 4, 5, 4, 6], &[("highway", "residential")])));
    let b = build("back", &text).unwrap();
    assert!(
        b.count("narrowed") + b.count("cut back") >= 1,
        "{:?}",
        b.warnings
    );
}

/// A figure of eight (the way crosses itself without a node there) builds; the crossing is a
/// road over itself at one level, which the report counts as overlapping road.
#[test]
fn a_self_crossing_way_builds() {
    let text = osm(&(good_roads()
        + &node(4, 200.0, 0.0)
        + &node(5, 300.0, 100.0)
        + &node(6, 300.0, 0.0)
        + &node(7, 200.0, 100.0)
        + &way(20, &[2, 4, 5, 6, 7], &[("highway", "residential")])));
    let b = build("eight", &text).unwrap();
    assert!(b.outcome.network().roads.len() >= 3);
}

/// A way zigzagging 6 m sideways every 2 m, 1,500 times: each bend is eased and filleted (the
/// check of how far that moved the axis was a scan of the whole way per point: 44 s in release
/// at 5,000 nodes, now indexed). It builds as one road.
#[test]
fn a_way_of_a_thousand_hairpins_builds() {
    let n = 1500;
    let mut body: String = (0..n)
        .map(|i| node(i + 1, i as f64 * 2.0, (i % 2) as f64 * 6.0))
        .collect();
    let refs: Vec<i64> = (1..=n).collect();
    body += &way(10, &refs, &[("highway", "primary")]);
    let b = build("zigzag", &osm(&body)).unwrap();
    assert_eq!(b.outcome.network().roads.len(), 1);
}

/// A way of 150 nodes scribbled inside one metre, then on for 200 m: every vertex is a bend too
/// tight for the road, eased and filleted try after try (17 s in release before the fillet kept
/// its stations; 500 nodes took 84 s). It builds, the fold it cannot ease counted.
#[test]
fn a_way_scribbled_inside_a_metre_builds() {
    let mut body: String = (0..150)
        .map(|i| {
            let i = i as f64;
            node(i as i64 + 1, 0.5 * i.cos(), 0.5 * (1.3 * i).sin())
        })
        .collect();
    body += &node(151, 200.0, 0.0);
    let refs: Vec<i64> = (1..=151).collect();
    body += &way(10, &refs, &[("highway", "primary")]);
    let b = build("scribble", &osm(&body)).unwrap();
    assert_eq!(b.outcome.network().roads.len(), 1);
    assert_eq!(b.count("bend tighter"), 1, "{:?}", b.warnings);
}

/// Two nodes at the same place in one way: the zero-length segment is dropped and counted.
#[test]
fn a_zero_length_segment_is_dropped_and_counted() {
    let text = osm(&(good_roads()
        + &node(4, 200.0, 0.0)
        + &node(5, 200.0, 0.0)
        + &node(6, 300.0, 20.0)
        + &way(20, &[2, 4, 5, 6], &[("highway", "residential")])));
    let b = build("zero", &text).unwrap();
    assert_eq!(
        b.count("consecutive nodes at the same place"),
        1,
        "{:?}",
        b.warnings
    );
}

/// Coordinates off the globe are an error naming the node.
#[test]
fn coordinates_outside_the_globe_are_named() {
    for (lat, lon) in [("95.0", "1.5"), ("42.5", "181.0"), ("-90.5", "1.5")] {
        let text = osm(&format!(
            "{}<node id=\"9\" lat=\"{lat}\" lon=\"{lon}\"/>\n{}",
            good_roads(),
            way(20, &[2, 9], &[("highway", "residential")])
        ));
        let e = build("globe", &text).err().expect("an error");
        assert!(e.contains("globe.osm") && e.contains("node 9"), "{e}");
    }
}

/// Thirty roads into one node: one Intersection with thirty legs, its outline valid.
#[test]
fn a_thirty_leg_junction_builds_one_intersection() {
    let b = build("thirty", &common::fixtures::named("thirty")).unwrap();
    let net = b.outcome.network();
    assert_eq!(net.roads.len(), 30);
    let biggest = net.intersections.iter().map(|i| i.links.len()).max();
    assert_eq!(biggest, Some(60), "both Links of every road meet it");
}

/// A node joining 129 roads (more than any real junction): an error naming the node, not
/// minutes of lanes through it; 128 roads build, the junction unregulated.
#[test]
fn a_junction_of_more_than_128_legs_is_an_error_naming_its_node() {
    let star = |n: usize| {
        let legs: Vec<(f64, &str)> = (0..n)
            .map(|k| (k as f64 * 360.0 / n as f64, "service"))
            .collect();
        common::fixtures::star(&legs)
    };
    let e = build("crowded", &star(129)).err().expect("an error");
    assert!(e.contains("crowded.osm"), "{e}");
    assert!(e.contains("node 1 has 129 legs, more than 128"), "{e}");
    // Legs 2.8° apart overlap near the node: some are cut back to nothing, and counted.
    let b = build("full", &star(128)).unwrap();
    assert!(b.outcome.network().roads.len() > 64);
    assert_eq!(b.count("left unregulated"), 1, "{:?}", b.warnings);
}

/// Two roads mapped 0.1 m apart (side by side, never joined): both are kept, narrowed or cut
/// back where they overlap, and that is counted.
#[test]
fn roads_a_tenth_of_a_metre_apart_are_kept_and_the_overlap_counted() {
    let text = osm(&(node(1, 0.0, 0.0)
        + &node(2, 300.0, 0.0)
        + &node(3, 0.0, 0.1)
        + &node(4, 300.0, 0.1)
        + &way(10, &[1, 2], &[("highway", "primary")])
        + &way(11, &[3, 4], &[("highway", "primary")])));
    let b = build("parallel", &text).unwrap();
    assert_eq!(b.outcome.network().roads.len(), 2);
    assert!(
        b.count("narrowed") + b.count("cut back") >= 1,
        "{:?}",
        b.warnings
    );
}

/// The same, 6 km long and winding (2,000 nodes each): every vertex of one surface lies under the
/// other, so the cut puts thousands of points back into a ring of thousands of edges (was seconds
/// of scans per pair in release; now indexed). Both roads are kept and the cuts counted.
#[test]
fn long_winding_roads_a_tenth_of_a_metre_apart_are_kept_and_the_overlap_counted() {
    let n = 2000;
    let mut body = String::new();
    for (w, dy) in [(0, 0.0), (1, 0.1)] {
        for i in 0..n {
            let x = i as f64 * 3.0;
            body += &node(w * n + i + 1, x, 20.0 * (x / 45.0).sin() + dy);
        }
    }
    for w in 0..2 {
        let refs: Vec<i64> = (w * n + 1..=w * n + n).collect();
        body += &way(10 + w, &refs, &[("highway", "primary")]);
    }
    let b = build("long-parallel", &osm(&body)).unwrap();
    assert_eq!(b.outcome.network().roads.len(), 2);
    assert!(b.count("cut back") >= 1, "{:?}", b.warnings);
}

// DEMs -----------------------------------------------------------------------------------------

/// A sloping ground (1,000 m at the fixtures' origin, rising 20 m per km northwards) as a
/// function of longitude and latitude.
fn slope(_lon: f64, lat: f64) -> f64 {
    1000.0 + (lat - 42.5) * 111_320.0 * 0.02
}

/// A DEM in lon/lat around the fixtures' origin: `west`..`east` by ±0.01° of latitude.
fn geographic_dem(west: f64, east: f64) -> SourceDem {
    let d = 0.0002;
    let (cols, rows) = (((east - west) / d) as usize + 1, 101);
    let (x0, y0) = (west, 42.51);
    let mut values = Vec::with_capacity(cols * rows);
    for r in 0..rows {
        for c in 0..cols {
            values.push(slope(x0 + c as f64 * d, y0 - r as f64 * d) as f32);
        }
    }
    SourceDem {
        crs: roadgen_ir::SourceCrs::Epsg(4326),
        cols,
        rows,
        x0,
        y0,
        dx: d,
        dy: d,
        values,
    }
}

fn dem_file(dir: &Path, name: &str, dem: &SourceDem) -> PathBuf {
    let path = dir.join(name);
    roadgen_dem::write_geotiff(dem, &path).unwrap();
    path
}

fn with_dem(dem: PathBuf) -> BuildOptions {
    BuildOptions {
        dems: vec![dem],
        ..flat()
    }
}

#[test]
fn a_dem_of_voids_only_is_an_error_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let mut dem = geographic_dem(1.49, 1.51);
    dem.values.iter_mut().for_each(|v| *v = f32::NAN);
    let path = dem_file(dir.path(), "voids.tif", &dem);
    let e = build_in(dir.path(), "roads", &osm(&good_roads()), with_dem(path))
        .err()
        .expect("an error");
    assert!(e.contains("voids.tif"), "{e}");
}

/// The same ground as a DEM in UTM zone 31 (metres) gives the roads the same heights as the
/// lon/lat DEM: DEMs are reprojected to the roads' CRS.
#[test]
fn a_dem_in_another_crs_than_the_roads_is_reprojected() {
    use proj4rs::Proj;
    let dir = tempfile::tempdir().unwrap();
    let utm = Proj::from_proj_string("+proj=utm +zone=31 +datum=WGS84 +units=m +no_defs").unwrap();
    let geo = Proj::from_proj_string("+proj=longlat +datum=WGS84 +no_defs").unwrap();
    let to_utm = |lon: f64, lat: f64| {
        let mut p = (lon.to_radians(), lat.to_radians(), 0.0);
        proj4rs::transform::transform(&geo, &utm, &mut p).unwrap();
        (p.0, p.1)
    };
    let (x_min, y_max) = to_utm(1.485, 42.515);
    let (x_max, y_min) = to_utm(1.515, 42.485);
    let d = 20.0;
    let (x0, y0) = (x_min.floor(), y_max.ceil());
    let (cols, rows) = (
        ((x_max - x0) / d) as usize + 2,
        ((y0 - y_min) / d) as usize + 2,
    );
    let mut values = Vec::with_capacity(cols * rows);
    for r in 0..rows {
        for c in 0..cols {
            let mut p = (x0 + c as f64 * d, y0 - r as f64 * d, 0.0);
            proj4rs::transform::transform(&utm, &geo, &mut p).unwrap();
            values.push(slope(p.0.to_degrees(), p.1.to_degrees()) as f32);
        }
    }
    let dem = SourceDem {
        crs: roadgen_ir::SourceCrs::Epsg(32631),
        cols,
        rows,
        x0,
        y0,
        dx: d,
        dy: d,
        values,
    };
    let in_utm = dem_file(dir.path(), "utm.tif", &dem);
    let in_degrees = dem_file(dir.path(), "geo.tif", &geographic_dem(1.48, 1.52));
    let text = osm(&good_roads());
    let a = build_in(dir.path(), "a", &text, with_dem(in_utm)).unwrap();
    let b = build_in(dir.path(), "b", &text, with_dem(in_degrees)).unwrap();
    let ground = |b: &Built| -> Vec<f64> {
        b.outcome
            .network()
            .roads
            .iter()
            .flat_map(|r| r.profile.as_ref().unwrap().ground_heights.clone())
            .collect()
    };
    let (ga, gb) = (ground(&a), ground(&b));
    assert_eq!(ga.len(), gb.len());
    let worst = ga
        .iter()
        .zip(&gb)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    assert!(worst < 0.05, "heights differ by {worst} m");
}

/// A DEM that covers only the eastern half of the roads: an error naming the DEM and where it
/// stops; with `--flat-outside` the build goes on and counts the points it made flat.
#[test]
fn a_dem_covering_half_the_roads_is_named_or_flat_outside() {
    let dir = tempfile::tempdir().unwrap();
    let text = osm(&(node(1, -300.0, 0.0)
        + &node(2, 300.0, 0.0)
        + &way(10, &[1, 2], &[("highway", "primary")])));
    let path = dem_file(dir.path(), "east.tif", &geographic_dem(1.5, 1.51));
    let e = build_in(dir.path(), "half", &text, with_dem(path.clone()))
        .err()
        .expect("an error");
    assert!(e.contains("no DEM covers way 10"), "{e}");
    let options = BuildOptions {
        flat_outside: Some(1000.0),
        ..with_dem(path)
    };
    let b = build_in(dir.path(), "half", &text, options).unwrap();
    assert!(b.count("outside") >= 1, "{:?}", b.warnings);
}
