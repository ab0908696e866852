//! Each bad input gives a clear message naming the file and the element, a non-zero exit, no panic,
//! and leaves nothing in the output directory.

mod common;

use assert_cmd::Command;
use common::{listing, shared_data};
use std::path::Path;

struct Failure {
    stderr: String,
    code: Option<i32>,
}

/// Runs `roadgen build INPUT -o DIR/out` and returns what it said; the run must fail cleanly.
fn build_fails(input: &Path, out: &Path, extra: &[&str]) -> Failure {
    let output = Command::cargo_bin("roadgen")
        .unwrap()
        .arg("build")
        .arg(input)
        .arg("-o")
        .arg(out)
        .args(extra)
        .arg("--quiet")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert!(
        !output.status.success(),
        "expected a failure, got success: {stderr}"
    );
    assert!(!stderr.contains("panicked"), "panic: {stderr}");
    assert!(
        stderr.starts_with("error: ")
            && stderr.lines().filter(|l| l.starts_with("error: ")).count() == 1,
        "{stderr}"
    );
    assert_eq!(
        listing(out),
        Vec::<String>::new(),
        "the output directory must stay empty"
    );
    Failure {
        stderr,
        code: output.status.code(),
    }
}

fn write(dir: &Path, name: &str, bytes: &[u8]) -> std::path::PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

const GOOD: &str = r#"<?xml version='1.0' encoding='UTF-8'?>
<osm version="0.6">
  <node id="1" lat="42.5" lon="1.5"/>
  <node id="2" lat="42.501" lon="1.5"/>
  <node id="3" lat="42.502" lon="1.5"/>
  <way id="10"><nd ref="1"/><nd ref="2"/><nd ref="3"/><tag k="highway" v="residential"/></way>
</osm>
"#;

#[test]
fn truncated_xml_names_the_line() {
    let dir = tempfile::tempdir().unwrap();
    let cut = &GOOD[..GOOD.find("<nd ref=\"3\"").unwrap() + 6];
    let f = build_fails(
        &write(dir.path(), "cut.osm", cut.as_bytes()),
        &dir.path().join("out"),
        &[],
    );
    assert!(
        f.stderr.contains("cut.osm: line 6 (byte 218)"),
        "{}",
        f.stderr
    );
    assert!(f.stderr.contains("truncated?"), "{}", f.stderr);
    assert_eq!(f.code, Some(1));
}

#[test]
fn truncated_real_xml_clip() {
    let Some(clip) = shared_data("andorra/andorra-la-vella-clip-2021-06-22.osm") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let bytes = std::fs::read(clip).unwrap();
    let input = write(dir.path(), "clip.osm", &bytes[..2_000_000]);
    let f = build_fails(&input, &dir.path().join("out"), &[]);
    // The cut falls on line 22,498 of the clip.
    assert!(
        f.stderr.contains("clip.osm: line 22498 (byte 1999932)"),
        "{}",
        f.stderr
    );
    assert!(f.stderr.contains("truncated?"), "{}", f.stderr);
}

#[test]
fn invalid_xml_names_line_and_byte() {
    let dir = tempfile::tempdir().unwrap();
    let bad = GOOD.replace("</way>", "</wya>");
    let f = build_fails(
        &write(dir.path(), "bad.osm", bad.as_bytes()),
        &dir.path().join("out"),
        &[],
    );
    assert!(f.stderr.contains("bad.osm: line 6 (byte"), "{}", f.stderr);
    assert!(f.stderr.contains("invalid XML"), "{}", f.stderr);
}

#[test]
fn truncated_pbf_names_the_byte_offset() {
    let Some(pbf) = shared_data("andorra/andorra-2021-06-22.osm.pbf") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let bytes = std::fs::read(pbf).unwrap();
    let input = write(dir.path(), "cut.osm.pbf", &bytes[..bytes.len() / 2]);
    let f = build_fails(&input, &dir.path().join("out"), &[]);
    assert!(f.stderr.contains("cut.osm.pbf: byte "), "{}", f.stderr);
    assert!(
        f.stderr.contains("truncated or corrupt PBF"),
        "{}",
        f.stderr
    );
}

#[test]
fn way_with_a_missing_node_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let bad = GOOD.replace("<nd ref=\"3\"/>", "<nd ref=\"3\"/><nd ref=\"77\"/>");
    let input = write(dir.path(), "missing.osm", bad.as_bytes());
    let f = build_fails(&input, &dir.path().join("out"), &[]);
    assert!(
        f.stderr.contains("missing.osm: way 10: references node 77"),
        "{}",
        f.stderr
    );
    // The same file builds when asked to cut such ways, with the repair counted.
    let out = dir.path().join("ok");
    let ok = Command::cargo_bin("roadgen")
        .unwrap()
        .arg("build")
        .arg(&input)
        .arg("-o")
        .arg(&out)
        .arg("--allow-missing-nodes")
        .assert()
        .success();
    let stderr = String::from_utf8_lossy(&ok.get_output().stderr).into_owned();
    assert!(
        stderr.contains("1 × way cut at a node missing from the file (way 10 at node 77)"),
        "{stderr}"
    );
}

#[test]
fn shapefile_without_its_shp() {
    let dir = tempfile::tempdir().unwrap();
    let dbf = write(
        dir.path(),
        "roads.dbf",
        b"\x03\x7d\x01\x01\0\0\0\0\x21\0\x01\0",
    );
    let f = build_fails(&dbf, &dir.path().join("out"), &[]);
    assert!(
        f.stderr
            .contains("roads.shp: the shapefile's geometry (.shp) is missing (given "),
        "{}",
        f.stderr
    );
    let f = build_fails(&dir.path().join("roads.shp"), &dir.path().join("out"), &[]);
    assert!(f.stderr.contains("roads.shp: cannot open"), "{}", f.stderr);
}

#[test]
fn no_roads_says_what_there_was() {
    let dir = tempfile::tempdir().unwrap();
    let paths = GOOD.replace("v=\"residential\"", "v=\"footway\"");
    let f = build_fails(
        &write(dir.path(), "paths.osm", paths.as_bytes()),
        &dir.path().join("out"),
        &[],
    );
    assert!(f.stderr.contains("paths.osm: no roads found: road classes present but not drivable: footway 1; --classes adds them"), "{}", f.stderr);
    let buildings = GOOD.replace(
        "k=\"highway\" v=\"residential\"",
        "k=\"building\" v=\"yes\"",
    );
    let f = build_fails(
        &write(dir.path(), "b.osm", buildings.as_bytes()),
        &dir.path().join("out"),
        &[],
    );
    assert!(
        f.stderr
            .contains("b.osm: no roads found: the file has 1 ways, none with a road class"),
        "{}",
        f.stderr
    );
}

#[test]
fn unknown_format_lists_the_known_ones() {
    let dir = tempfile::tempdir().unwrap();
    let f = build_fails(
        &write(dir.path(), "roads.bin", b"\x89PNG\r\n\x1a\nsomething else"),
        &dir.path().join("out"),
        &[],
    );
    assert!(
        f.stderr.contains(
            "roads.bin: unknown input format; known formats: osm-pbf (osm.pbf, pbf); osm ("
        ),
        "{}",
        f.stderr
    );
    let f = build_fails(
        &write(dir.path(), "fake.osm.pbf", b"<html>not a pbf</html>"),
        &dir.path().join("out"),
        &[],
    );
    assert!(
        f.stderr
            .contains("fake.osm.pbf: the name says osm-pbf but the content is not"),
        "{}",
        f.stderr
    );
    let f = build_fails(
        &write(dir.path(), "empty.osm", b""),
        &dir.path().join("out"),
        &[],
    );
    assert!(
        f.stderr.contains("empty.osm: the file is empty"),
        "{}",
        f.stderr
    );
}

#[test]
fn unwritable_output_directory() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "good.osm", GOOD.as_bytes());
    // A regular file where the output directory should be: even root cannot create a directory in it.
    let blocker = write(dir.path(), "blocker", b"keep me");
    let f = build_fails(&input, &blocker.join("out"), &[]);
    assert!(
        f.stderr
            .contains("blocker/out: cannot create the output directory"),
        "{}",
        f.stderr
    );
    assert_eq!(std::fs::read(&blocker).unwrap(), b"keep me");
}

#[test]
fn unknown_output_format_and_bad_typemap() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "good.osm", GOOD.as_bytes());
    let f = build_fails(
        &input,
        &dir.path().join("out"),
        &["--formats", "report,dxf"],
    );
    assert!(
        f.stderr
            .contains("unknown output format 'dxf'; known: report"),
        "{}",
        f.stderr
    );
    let tm = write(
        dir.path(),
        "types.toml",
        b"[classes.residential]\nlanes = 0\n",
    );
    let f = build_fails(
        &input,
        &dir.path().join("out"),
        &["--typemap", tm.to_str().unwrap()],
    );
    assert!(
        f.stderr
            .contains("types.toml: class 'residential': 'lanes' must be at least 1"),
        "{}",
        f.stderr
    );
}

#[test]
fn a_good_build_writes_only_its_outputs() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "good.osm", GOOD.as_bytes());
    let out = dir.path().join("out");
    Command::cargo_bin("roadgen")
        .unwrap()
        .arg("build")
        .arg(&input)
        .arg("-o")
        .arg(&out)
        .arg("-q")
        .assert()
        .success();
    assert_eq!(
        listing(&out),
        vec![
            "good.city.json",
            "good.con.xml",
            "good.edg.xml",
            "good.geojson",
            "good.glb",
            "good.net.xml",
            "good.nod.xml",
            "good.preview.png",
            "good.report.json",
            "good.tll.xml",
            "good.xodr"
        ]
    );
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = std::fs::metadata(out.join("good.report.json"))
            .unwrap()
            .permissions()
            .mode();
        assert_eq!(mode & 0o777, 0o644);
    }
}

/// Good outputs from an earlier run stay as they were, byte for byte, when a later run fails:
/// in the build (a broken input) or while writing (a directory where one output must go, so the
/// files written before it must be taken back).
#[test]
fn a_failed_run_leaves_the_earlier_outputs_as_they_were() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "good.osm", GOOD.as_bytes());
    let out = dir.path().join("out");
    let run = |input: &Path| {
        Command::cargo_bin("roadgen")
            .unwrap()
            .arg("build")
            .arg(input)
            .arg("-o")
            .arg(&out)
            .args(["-q", "--formats", "report,sumo,opendrive,geojson"])
            .output()
            .unwrap()
    };
    assert!(run(&input).status.success());
    let snapshot = || common::contents(&out);
    let before = snapshot();
    // The same name, other roads: a run that succeeded would change every file.
    let other = GOOD.replace("42.502", "42.503");
    let broken = write(dir.path(), "good.osm", &other.as_bytes()[..other.len() / 2]);
    let failed = run(&broken);
    assert_eq!(failed.status.code(), Some(1));
    assert_eq!(snapshot(), before, "a failed build changed the outputs");
    write(dir.path(), "good.osm", other.as_bytes());
    // The last file in the order they are put in place is blocked by a directory.
    std::fs::remove_file(out.join("good.geojson")).unwrap();
    std::fs::create_dir(out.join("good.geojson")).unwrap();
    let before = snapshot();
    let failed = run(&input);
    let stderr = String::from_utf8_lossy(&failed.stderr);
    assert_eq!(failed.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("good.geojson"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(snapshot(), before, "a failed write changed the outputs");
}

#[test]
fn profiles_without_a_dem_is_a_clear_error_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "good.osm", GOOD.as_bytes());
    let out = dir.path().join("out");
    let f = Command::cargo_bin("roadgen")
        .unwrap()
        .arg("build")
        .arg(&input)
        .arg("--formats")
        .arg("report,profiles")
        .arg("-o")
        .arg(&out)
        .arg("-q")
        .assert()
        .failure();
    let stderr = String::from_utf8_lossy(&f.get_output().stderr);
    assert!(
        stderr.contains("good.profiles.png") && stderr.contains("needs --dem"),
        "{stderr}"
    );
    assert!(listing(&out).is_empty(), "{:?}", listing(&out));
}

/// Imagery that cannot be placed (a PNG without its world file) fails the build naming the file,
/// before anything is written; the same picture with a world file and its CRS drapes.
#[test]
fn imagery_without_a_world_file_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "good.osm", GOOD.as_bytes());
    let dem = dir.path().join("hill.tif");
    roadgen_dem::write_geotiff(&roadgen::demo::dem(), &dem).unwrap();
    let mut png_bytes = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut png_bytes, 2, 2);
        enc.set_color(png::ColorType::Rgb);
        enc.write_header()
            .unwrap()
            .write_image_data(&[200; 12])
            .unwrap();
    }
    let picture = write(dir.path(), "ortho.png", &png_bytes);
    let dem_arg = dem.to_str().unwrap();
    let f = build_fails(
        &input,
        &dir.path().join("out"),
        &[
            "--dem",
            dem_arg,
            "--flat-outside",
            "100",
            "--imagery",
            picture.to_str().unwrap(),
        ],
    );
    assert!(
        f.stderr.contains("ortho.png") && f.stderr.contains("world file"),
        "{}",
        f.stderr
    );
    assert_eq!(f.code, Some(1));
}

/// `roadgen terrain` writes the terrain alone from a DEM.
#[test]
fn terrain_alone_from_a_dem() {
    let dir = tempfile::tempdir().unwrap();
    let dem = dir.path().join("hill.tif");
    roadgen_dem::write_geotiff(&roadgen::demo::dem(), &dem).unwrap();
    let out = dir.path().join("out");
    Command::cargo_bin("roadgen")
        .unwrap()
        .args(["terrain", "--dem", dem.to_str().unwrap(), "-q", "-o"])
        .arg(&out)
        .assert()
        .success();
    assert_eq!(listing(&out), vec!["hill.glb"]);
}

/// `--dem-crs` takes only a CRS roadgen can project from: an unknown code is refused before
/// anything is read.
#[test]
fn an_unknown_dem_crs_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "good.osm", GOOD.as_bytes());
    let f = build_fails(&input, &dir.path().join("out"), &["--dem-crs", "99999"]);
    assert!(
        f.stderr.contains("--dem-crs") && f.stderr.contains("EPSG:99999"),
        "{}",
        f.stderr
    );
    assert_eq!(f.code, Some(2));
}
