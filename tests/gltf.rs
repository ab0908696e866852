//! The glTF writer (issue 7): the Khronos validator passes on the demo and the whole Andorra
//! extract, and read back from the file, the ground-level roads close against the terrain (every
//! boundary edge of the road surface is an edge of the terrain, at the same heights) and no terrain
//! lies above a road, on the ground or under a bridge.

mod common;

use common::glb::{assert_valid, assert_watertight, write};
use common::{demo_3d, glb, shared_data, surface_height_errors};

#[test]
fn demo_glb_is_valid_and_watertight() {
    let dir = tempfile::tempdir().unwrap();
    let o = demo_3d(dir.path());
    let file = write(&o, dir.path());
    assert_valid(&file);
    assert_watertight(&file);
    glb::assert_clean_ground(&file);
}

/// Khlong Toei's Sentinel-2 picture on its DEM (no roads): read back from the file, the colour the
/// terrain's texture coordinates point at is the imagery's colour at the vertex's place. The same
/// comparison with the picture flipped north–south or east–west is far off, so a mirrored or
/// upside-down drape would fail.
#[test]
fn bangkok_imagery_drapes_north_up_unmirrored() {
    let dir = "khlong_toei_bangkok";
    let (Some(dem), Some(imagery)) = (
        shared_data(&format!("{dir}/dem_1arcsec.tif")),
        shared_data(&format!("{dir}/satellite_sentinel2_rgb_10m.tif")),
    ) else {
        return;
    };
    let options = roadgen::BuildOptions {
        dems: vec![dem],
        imagery: Some(imagery.clone()),
        ..roadgen::BuildOptions::default()
    };
    let outcome = roadgen::pipeline::build_terrain(&options, &roadgen::pipeline::Silent).unwrap();
    let net = outcome.network();
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("bangkok.glb");
    let mut f = std::io::BufWriter::new(std::fs::File::create(&file).unwrap());
    roadgen_gltf::write_glb(net, &mut f).unwrap();
    drop(f);
    assert_valid(&file);
    let source = roadgen_dem::read_imagery(&imagery, None).unwrap();
    assert_eq!(net.georef.epsg, source.crs.epsg(), "UTM 47N for both");
    let (w, h, rgb) = glb::texture(&file).expect("a texture");
    let parts = glb::read(&file);
    let terrain = parts.iter().find(|p| p.node == "terrain").unwrap();
    let at = |u: f32, v: f32| {
        let (c, r) = (
            ((u * w as f32) as usize).min(w - 1),
            ((v * h as f32) as usize).min(h - 1),
        );
        let i = 3 * (r * w + c);
        [rgb[i], rgb[i + 1], rgb[i + 2]]
    };
    let diff = |a: [u8; 3], b: [u8; 3]| {
        (0..3)
            .map(|k| (f64::from(a[k]) - f64::from(b[k])).abs())
            .sum::<f64>()
            / 3.0
    };
    let (mut n, mut straight, mut flipped_ns, mut flipped_ew) = (0, 0.0, 0.0, 0.0);
    for (p, uv) in terrain.positions.iter().zip(&terrain.uvs) {
        // glTF z is south: the projected position is (x, -z) plus the origin.
        let (x, y) = (
            f64::from(p[0]) + net.georef.origin.x,
            -f64::from(p[2]) + net.georef.origin.y,
        );
        let Some(expected) = source.sample(x, y) else {
            continue;
        };
        n += 1;
        straight += diff(at(uv[0], uv[1]), expected);
        flipped_ns += diff(at(uv[0], 1.0 - uv[1]), expected);
        flipped_ew += diff(at(1.0 - uv[0], uv[1]), expected);
    }
    let (straight, flipped_ns, flipped_ew) = (
        straight / n as f64,
        flipped_ns / n as f64,
        flipped_ew / n as f64,
    );
    eprintln!(
        "{n} vertices on the imagery: mean colour difference {straight:.1}, flipped N-S {flipped_ns:.1}, flipped E-W {flipped_ew:.1}"
    );
    assert!(n > 1000, "{n} vertices on the imagery");
    assert!(
        straight < 12.0,
        "draped colours {straight:.1} off the imagery's"
    );
    assert!(flipped_ns > 2.0 * straight && flipped_ew > 2.0 * straight);
}

#[test]
fn demo_road_surfaces_in_the_ground_mesh_are_at_their_heights() {
    let dir = tempfile::tempdir().unwrap();
    let o = demo_3d(dir.path());
    let (worst, off, n) = surface_height_errors(o.network());
    eprintln!("{off} of {n} road vertices more than 1 cm off, worst {worst:.4} m");
    assert!(n > 0 && worst <= 0.01, "{worst}");
}

/// The bridge fixture's `.glb` (flat: no terrain, earcut surfaces, the deck's sides) is pinned:
/// its JSON chunk, pretty-printed, holds every node, material, accessor count and bound.
#[test]
fn bridge_fixture_glb_is_pinned() {
    let dir = tempfile::tempdir().unwrap();
    let o = common::fixtures::build(dir.path(), "bridge", &common::fixtures::bridge());
    let file = write(&o, dir.path());
    assert_valid(&file);
    let bytes = std::fs::read(&file).unwrap();
    let json_len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let json: serde_json::Value = serde_json::from_slice(&bytes[20..20 + json_len]).unwrap();
    let text = serde_json::to_string_pretty(&json).unwrap();
    insta::with_settings!({snapshot_path => "../snapshots", prepend_module_to_snapshot => false}, {
        insta::assert_snapshot!("gltf_bridge", text);
    });
}

/// Without a DEM, `--flat-outside H` makes the ground flat at H: the glTF gets a terrain with the
/// roads cut in (watertight, no degenerate triangle), the roads lie at H, and the bridge is lifted
/// over the road it crosses, with room beneath.
#[test]
fn flat_ground_without_a_dem_has_a_terrain_and_a_raised_bridge() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("bridge.osm");
    std::fs::write(&input, common::fixtures::bridge()).unwrap();
    let options = roadgen::BuildOptions {
        flat_outside: Some(80.0),
        ..roadgen::BuildOptions::default()
    };
    let o = roadgen::build(&input, &options, &roadgen::pipeline::Silent).unwrap();
    let net = o.network();
    assert!(net.ground_mesh.is_some(), "a terrain without a DEM");
    assert!(net.intersections.iter().all(|i| i.height == Some(80.0)));
    let elevation = o.summary().network.passes.elevation.as_ref().unwrap();
    assert_eq!(elevation.flat_ground, Some(80.0));
    assert_eq!(elevation.crossings_under_clearance, 0);
    let deck = net.roads.iter().find(|r| r.way_id == 11).unwrap();
    let middle = deck
        .profile
        .as_ref()
        .unwrap()
        .height_at(0.5 * (deck.cut_start + deck.cut_end));
    assert!(
        middle >= 80.0 + 4.5,
        "bridge deck at {middle} m over ground at 80 m"
    );
    let file = write(&o, dir.path());
    assert_valid(&file);
    assert_watertight(&file);
    glb::assert_clean_ground(&file);
}
