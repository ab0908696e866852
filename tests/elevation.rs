//! Elevation on real data: the whole Andorra extract on its SRTM GeoTIFF clip, and the Andorra la
//! Vella clip on the original `.hgt.zip` tile. Seams have no step, profiles are at least ten times
//! smoother than the roads draped on the DEM, stay within a few metres of the ground outside
//! bridges and tunnels, and bridges and tunnels leave the ground.

mod common;

use common::shared_data;
use roadgen::{BuildOptions, build, pipeline::Silent};

fn elevation(
    input: &std::path::Path,
    dem: std::path::PathBuf,
) -> roadgen::stages::elevation::quality::ElevationStats {
    let o = common::build_with_dem(input, dem);
    // Every lane point has a height.
    assert!(o.network().lanes.iter().all(|l| {
        l.heights
            .as_ref()
            .is_some_and(|h| h.len() == l.centre.len())
    }));
    o.summary()
        .network
        .passes
        .elevation
        .clone()
        .expect("elevation ran")
}

#[test]
fn andorra_on_the_srtm_geotiff() {
    let (Some(pbf), Some(tif)) = (
        shared_data("andorra/andorra-2021-06-22.osm.pbf"),
        shared_data("andorra/andorra_srtm3_dem.tif"),
    ) else {
        return;
    };
    let e = elevation(&pbf, tif);
    assert!(e.max_seam_step <= 0.01, "{e:?}");
    assert!(e.ours.roughness * 10.0 <= e.draped.roughness, "{e:?}");
    // Bound, as measured: RMS 2.3 m, largest 15.9 m (where a grade limit was kept).
    assert!(
        e.ours.rms_deviation <= 3.0 && e.ours.max_deviation <= 20.0,
        "{e:?}"
    );
    assert!(e.ours.p95_grade < e.draped.p95_grade, "{e:?}");
    assert!(
        e.ours.roads_over_grade_limit < e.draped.roads_over_grade_limit,
        "{e:?}"
    );
    // Over the limit only where the terrain forces it, or where a bump makes room over a road.
    assert!(
        e.ours.roads_over_grade_limit <= e.roads_following_steep_terrain + e.level_crossings,
        "{e:?}"
    );
    // Crossings of levels keep 4.5 m unless too near a junction for a bump (5 measured; the fifth,
    // 0.1 m short, since merged junctions are held to 25 m: way 764357533 over way 361530087).
    assert!(e.crossings_under_clearance <= 5, "{e:?}");
    assert!(e.bridge_mean_above_ground > 1.0, "{e:?}");
    assert!(e.tunnel_mean_below_ground > 10.0, "{e:?}");
    assert!(e.level_crossings > 0);
    // The road mask (Ω₁) covers the road polygons' area to within 2 % (overlaps count once).
    assert!(
        (e.road_mask_area - e.road_polygon_area).abs() <= 0.02 * e.road_polygon_area,
        "{e:?}"
    );
}

#[test]
fn andorra_clip_on_the_hgt_zip_tile() {
    let (Some(clip), Some(hgt)) = (
        shared_data("andorra/andorra-la-vella-clip-2021-06-22.osm"),
        shared_data("andorra/N42E001.hgt.zip"),
    ) else {
        return;
    };
    let e = elevation(&clip, hgt.clone());
    assert!(e.max_seam_step <= 0.01, "{e:?}");
    // Several DEMs: one that covers nothing here first, then the tile: the same heights.
    if let Some(bangkok) = shared_data("khlong_toei_bangkok/dem_1arcsec.tif") {
        let options = BuildOptions {
            dems: vec![bangkok, hgt],
            terrain_mesh: false,
            ..BuildOptions::default()
        };
        let both = build(&clip, &options, &Silent).unwrap();
        let b = both.summary().network.passes.elevation.clone().unwrap();
        assert_eq!(b.ours.roughness, e.ours.roughness);
        assert_eq!(b.ours.rms_deviation, e.ours.rms_deviation);
    }
    assert!(e.ours.roughness * 10.0 <= e.draped.roughness, "{e:?}");
    assert!(e.ours.rms_deviation <= 3.0, "{e:?}");
}

#[test]
fn a_dem_that_does_not_cover_the_roads_is_an_error_naming_a_way() {
    let Some(bangkok) = shared_data("khlong_toei_bangkok/dem_1arcsec.tif") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("hilltown.osm");
    std::fs::write(&input, roadgen::demo::HILLTOWN_OSM).unwrap();
    let options = BuildOptions {
        dems: vec![bangkok.clone()],
        terrain_mesh: false,
        ..BuildOptions::default()
    };
    let Err(e) = build(&input, &options, &Silent) else {
        panic!("a DEM of Bangkok covers no road of the demo town");
    };
    let e = e.to_string();
    assert!(e.contains("no DEM covers way"), "{e}");
    // With a flat height for what no DEM covers, it builds.
    let options = BuildOptions {
        dems: vec![bangkok],
        flat_outside: Some(600.0),
        terrain_mesh: false,
        ..BuildOptions::default()
    };
    let o = build(&input, &options, &Silent).unwrap();
    assert!(
        o.network()
            .intersections
            .iter()
            .all(|i| i.height == Some(600.0))
    );
}

/// The demo town on its own DEM; with a typemap that allows 50 % grades no road is over its limit.
#[test]
fn grade_limits_come_from_the_typemap_where_it_gives_them() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("hilltown.osm");
    std::fs::write(&input, roadgen::demo::HILLTOWN_OSM).unwrap();
    let dem = dir.path().join("hill.tif");
    roadgen_dem::write_geotiff(&roadgen::demo::dem(), &dem).unwrap();
    let options = BuildOptions {
        dems: vec![dem],
        terrain_mesh: false,
        ..BuildOptions::default()
    };
    let built_in = elevation_of(&input, &options);
    assert!(built_in.ours.roads_over_grade_limit > 0, "{built_in:?}");
    assert!(
        built_in.ours.roughness * 10.0 <= built_in.draped.roughness,
        "{built_in:?}"
    );
    let toml = dir.path().join("steep.toml");
    let classes = [
        "residential",
        "tertiary",
        "secondary",
        "primary",
        "service",
        "unclassified",
    ];
    let text: String = classes
        .iter()
        .map(|c| format!("[classes.{c}]\nmax_grade = 0.5\n"))
        .collect();
    std::fs::write(&toml, text).unwrap();
    let steep = BuildOptions {
        typemap: roadgen::typemap::Typemap::load(&toml).unwrap(),
        ..options
    };
    let e = elevation_of(&input, &steep);
    assert_eq!(e.ours.roads_over_grade_limit, 0, "{e:?}");
}

fn elevation_of(
    input: &std::path::Path,
    options: &BuildOptions,
) -> roadgen::stages::elevation::quality::ElevationStats {
    let o = build(input, options, &Silent).unwrap();
    o.summary().network.passes.elevation.clone().unwrap()
}
