//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod city;
pub mod fixtures;
pub mod glb;
pub mod xodr;

use std::path::{Path, PathBuf};
use std::process::Command;

/// `input` built with one DEM and the default options, without the terrain mesh (only the glTF
/// needs it, and it is the longest pass).
pub fn build_with_dem(input: &Path, dem: PathBuf) -> roadgen::Outcome {
    let options = roadgen::BuildOptions {
        dems: vec![dem],
        terrain_mesh: false,
        ..roadgen::BuildOptions::default()
    };
    roadgen::build(input, &options, &roadgen::pipeline::Silent).unwrap()
}

/// As [`build_with_dem`], with the terrain mesh.
pub fn build_with_terrain(input: &Path, dem: PathBuf) -> roadgen::Outcome {
    let options = roadgen::BuildOptions {
        dems: vec![dem],
        ..roadgen::BuildOptions::default()
    };
    roadgen::build(input, &options, &roadgen::pipeline::Silent).unwrap()
}

/// The embedded demo on its own DEM (as the README's first command builds it), its files in `dir`.
pub fn demo_3d(dir: &Path) -> roadgen::Outcome {
    let input = dir.join("hilltown.osm");
    std::fs::write(&input, roadgen::demo::HILLTOWN_OSM).unwrap();
    let dem = dir.join("hilltown.dem.tif");
    roadgen_dem::write_geotiff(&roadgen::demo::dem(), &dem).unwrap();
    build_with_terrain(&input, dem)
}

/// A file under `../shared/data`. Outside CI, a missing `../shared` skips the test with a printed
/// reason (a user's clone); in CI (`CI=true`) it fails, so the real-data tests always run there.
pub fn shared_data(relative: &str) -> Option<PathBuf> {
    shared("data", relative)
}

/// A validator script from `../shared/tools`, with the same skip-or-fail rule as [`shared_data`].
pub fn shared_tool(name: &str) -> Option<PathBuf> {
    shared("tools", name)
}

fn shared(folder: &str, relative: &str) -> Option<PathBuf> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../shared")
        .join(folder)
        .join(relative);
    if path.exists() {
        return Some(path);
    }
    if std::env::var("CI").is_ok_and(|v| v == "true" || v == "1") {
        panic!(
            "{} is missing; CI must run with ../shared beside the clone",
            path.display()
        );
    }
    eprintln!(
        "skipped: {} is not here (../shared is not beside this clone)",
        path.display()
    );
    None
}

/// An external tool on PATH; missing is a skip outside CI and a failure in CI (.ci/run installs it).
pub fn tool(name: &str) -> bool {
    let found = Command::new(name)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !found {
        if std::env::var("CI").is_ok_and(|v| v == "true" || v == "1") {
            panic!("{name} is not installed; .ci/run installs it");
        }
        eprintln!("skipped: {name} is not installed");
    }
    found
}

pub fn run_tool(cmd: &mut Command) {
    let out = cmd.output().expect("tool runs");
    assert!(
        out.status.success(),
        "{cmd:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Files in `dir`, names sorted (for checking that a failed run left nothing behind).
pub fn listing(dir: &Path) -> Vec<String> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut names: Vec<String> = entries
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// Every file in `dir` with its bytes, by name (for comparing a directory before and after).
pub fn contents(dir: &Path) -> std::collections::BTreeMap<String, Vec<u8>> {
    listing(dir)
        .into_iter()
        .map(|n| {
            let bytes = std::fs::read(dir.join(&n)).unwrap_or_default();
            (n, bytes)
        })
        .collect()
}

#[allow(unused_imports)]
pub use fixtures::{osm_node, osm_way};

/// Runs a validator script and returns its `key: value` lines (first occurrence of each key),
/// with `result` holding its verdict line.
pub fn run_checker(script: &Path, args: &[&str]) -> std::collections::BTreeMap<String, String> {
    let out = Command::new(script)
        .args(args)
        .output()
        .expect("checker runs");
    let text =
        String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr);
    let mut map = std::collections::BTreeMap::new();
    for line in text.lines().filter(|l| !l.starts_with(' ')) {
        if let Some((k, v)) = line.split_once(": ") {
            map.entry(k.trim().to_owned())
                .or_insert_with(|| v.trim().to_owned());
        }
    }
    map.insert("output".into(), text);
    map
}

/// The value of attribute `key` in one line of XML (`key="value"`), if it has one.
pub fn attr<'a>(line: &'a str, key: &str) -> Option<&'a str> {
    let at = line.find(&format!(" {key}=\""))? + key.len() + 3;
    line[at..].split('"').next()
}

/// The first line of `text` holding `needle`.
pub fn line_with<'a>(text: &'a str, needle: &str) -> &'a str {
    text.lines()
        .find(|l| l.contains(needle))
        .unwrap_or_else(|| panic!("no line with {needle}"))
}

/// `check-sumo-net` on a `.net.xml` and `check-xodr --strict-libopendrive` on a `.xodr`, where
/// the checkers are (`../shared/tools`): both must pass.
#[allow(dead_code)]
pub fn assert_checkers_pass(net: Option<&Path>, xodr: Option<&Path>) {
    let runs = [
        ("check-sumo-net", net, &[][..]),
        ("check-xodr", xodr, &["--strict-libopendrive"][..]),
    ];
    for (name, file, options) in runs {
        let (Some(file), Some(checker)) = (file, shared_tool(name)) else {
            continue;
        };
        let mut args = vec![file.to_str().unwrap()];
        args.extend(options);
        let r = run_checker(&checker, &args);
        assert_eq!(r["result"], "PASS", "{name}: {}", r["output"]);
    }
}

/// Where the SUMO validator installed SUMO's binaries (after `check-sumo-net` ran once).
pub fn sumo_binary(name: &str) -> PathBuf {
    let cache = std::env::var_os("XDG_CACHE_HOME")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(std::env::var_os("HOME").expect("HOME")).join(".cache"));
    cache.join("roadgen-validators/venv/bin").join(name)
}

/// Writes `o` in one output format into `dir` as `NAME.*`; the files written, in the format's
/// order.
pub fn write_format(o: &roadgen::Outcome, dir: &Path, name: &str, format: &str) -> Vec<PathBuf> {
    use roadgen::write::{OUTPUTS, OutputOptions, write_outputs};
    let formats: Vec<_> = OUTPUTS.iter().filter(|f| f.name == format).collect();
    write_outputs(dir, name, &formats, o, &OutputOptions::default()).unwrap()
}

/// Whether sumo is there to run (installed by `check-sumo-net`).
pub fn sumo_present() -> bool {
    shared_tool("check-sumo-net").is_some() && sumo_binary("sumo").exists()
}

/// Runs sumo on `net` with `routes` (a routes file's text) and the additional files `extra` for
/// 600 s, writing each of `outputs` (an option such as `--fcd-output`) into `dir`; their texts.
pub fn run_sumo(
    dir: &Path,
    net: &Path,
    routes: &str,
    extra: &[&Path],
    outputs: &[&str],
) -> Vec<String> {
    let routes_file = dir.join("run.rou.xml");
    std::fs::write(&routes_file, routes).unwrap();
    let mut cmd = Command::new(sumo_binary("sumo"));
    cmd.args(["-n", net.to_str().unwrap(), "-r"])
        .arg(&routes_file);
    for a in extra {
        cmd.arg("-a").arg(a);
    }
    let file = |o: &str| dir.join(format!("{}.xml", o.trim_start_matches('-')));
    for o in outputs {
        cmd.arg(o).arg(file(o));
    }
    let out = cmd
        .args(["--end", "600", "--no-step-log"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{out:?}");
    outputs
        .iter()
        .map(|o| std::fs::read_to_string(file(o)).unwrap())
        .collect()
}

/// A `.glb`'s JSON chunk, pretty-printed: every node, material, accessor count and bound (what
/// the snapshot tests pin of it).
pub fn glb_json(file: &Path) -> String {
    let bytes = std::fs::read(file).unwrap();
    let len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let json: serde_json::Value = serde_json::from_slice(&bytes[20..20 + len]).unwrap();
    serde_json::to_string_pretty(&json).unwrap()
}

/// Triangles of the ground mesh that a reader welding float32 positions sees as degenerate:
/// corners that weld into one, or under 1 mm² (as gltf_ground.py means to count them).
pub fn ground_degenerate_f32(net: &roadgen_ir::Network) -> usize {
    let g = net.ground_mesh.as_ref().expect("a ground mesh");
    g.triangles
        .iter()
        .filter(|t| {
            let [a, b, c] = t.map(|i| g.positions[i as usize].map(|v| f64::from(v as f32)));
            a == b
                || b == c
                || a == c
                || roadgen::geometry::mesh_repair::triangle_area(a, b, c) < 1e-6
        })
        .count()
}

/// How far the road triangles of the ground mesh are from their own surface: at every vertex of
/// a Link's triangles its road's profile across the Seg_Axis, of an Intersection's its one height.
/// A raised triangle's (a sidewalk's) vertices lie a kerb higher, or on it where the kerb ends.
/// The worst vertex, and how many are more than 1 cm off (where two surfaces overlap at different
/// heights, the shared vertex can only have one).
pub fn surface_height_errors(net: &roadgen_ir::Network) -> (f64, usize, usize) {
    use roadgen_ir::Surface;
    let g = net.ground_mesh.as_ref().expect("a ground mesh");
    let (mut worst, mut off, mut n) = (0.0f64, 0, 0);
    for ((t, s), paving) in g.triangles.iter().zip(&g.surfaces).zip(&g.pavings) {
        let lift = match paving {
            roadgen_ir::Paving::Flush => 0.0,
            roadgen_ir::Paving::Raised => roadgen_ir::KERB_HEIGHT,
            // Upright: both heights.
            roadgen_ir::Paving::Kerb => continue,
        };
        // A raised triangle's vertex may be down at the surface where the kerb ends (a ramp).
        let ramp = |d: f64| *paving == roadgen_ir::Paving::Raised && (d - lift).abs() <= 0.01;
        for &v in t {
            let [x, y, h] = g.positions[v as usize];
            let p = roadgen_ir::Point2::new(x, y);
            let want = lift
                + match s {
                    Surface::Terrain => continue,
                    Surface::Link(l) => net.roads[net.links[*l].road.index()]
                        .surface_height(p)
                        .unwrap(),
                    Surface::Intersection(i) => net.intersections[*i].height.unwrap(),
                };
            let mut d = (h - want).abs();
            if ramp(d) {
                d = 0.0;
            }
            n += 1;
            worst = worst.max(d);
            if d > 0.01 {
                off += 1;
            }
        }
    }
    (worst, off, n)
}
