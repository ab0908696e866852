//! The glTF writer (issue 7, in progress): the Khronos validator passes on the demo and the whole
//! Andorra extract, and road surfaces meet their Intersections at the same heights.

mod common;

use common::{build_with_dem, demo_3d, run_checker, shared_data, shared_tool};
use roadgen::Outcome;
use roadgen_gltf::mesh::{intersection_mesh, road_mesh};
use std::path::Path;

/// check-gltf: 0 errors and 0 warnings from the Khronos validator.
fn assert_valid(o: &Outcome, dir: &Path) {
    let Some(checker) = shared_tool("check-gltf") else {
        return;
    };
    let file = dir.join("out.glb");
    let mut f = std::fs::File::create(&file).unwrap();
    roadgen_gltf::write_glb(o.network(), &mut f).unwrap();
    drop(f);
    let r = run_checker(&checker, &[file.to_str().unwrap()]);
    assert_eq!(
        r.get("result").map(String::as_str),
        Some("PASS"),
        "{}",
        r["output"]
    );
    assert_eq!(r["numErrors"], "0", "{}", r["output"]);
    assert_eq!(r["numWarnings"], "0", "{}", r["output"]);
}

/// The largest height difference between a Link's cut points (where it meets an Intersection)
/// in the road mesh and the Intersection's flat surface, and how many such points there are.
fn largest_seam_step(o: &Outcome) -> (f64, usize) {
    let net = o.network();
    let (mut worst, mut seams): (f64, usize) = (0.0, 0);
    for i in &net.intersections {
        let flat = intersection_mesh(&i.polygon, i.height);
        for (link, _) in &i.links {
            let road = &net.roads[net.links[link.0 as usize].road.0 as usize];
            let m = road_mesh(net, road);
            for p in &m.positions {
                // A road vertex on the Intersection's outline (a cut point).
                let on_outline = flat
                    .positions
                    .iter()
                    .any(|q| (q[0] - p[0]).abs() < 1e-3 && (q[2] - p[2]).abs() < 1e-3);
                if on_outline {
                    seams += 1;
                    worst = worst.max((p[1] - flat.positions[0][1]).abs() as f64);
                }
            }
        }
    }
    (worst, seams)
}

#[test]
fn demo_glb_is_valid_and_its_seams_are_level() {
    let dir = tempfile::tempdir().unwrap();
    let o = demo_3d(dir.path());
    assert_valid(&o, dir.path());
    let (step, seams) = largest_seam_step(&o);
    assert!(seams > 0 && step <= 0.01, "{step} over {seams} seam points");
    eprintln!("largest seam step {step} m over {seams} seam points");
}

#[test]
fn andorra_glb_is_valid() {
    let (Some(pbf), Some(tif)) = (
        shared_data("andorra/andorra-2021-06-22.osm.pbf"),
        shared_data("andorra/andorra_srtm3_dem.tif"),
    ) else {
        return;
    };
    let o = build_with_dem(&pbf, tif);
    let dir = tempfile::tempdir().unwrap();
    assert_valid(&o, dir.path());
}
