//! Snapshot tests of the GeoJSON of small fixture junctions (T, X, Y, 5-leg, skewed, roundabout),
//! so any change to the shapes, lanes or relations shows up as a reviewable diff. The preview of
//! each is written next to the snapshots' temporary files for a look when one changes.

mod common;

use common::fixtures::named;
use roadgen::write::{OUTPUTS, OutputOptions, write_outputs};
use roadgen::{BuildOptions, build, pipeline::Silent};

fn check(name: &str) {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join(format!("{name}.osm"));
    std::fs::write(&input, named(name)).unwrap();
    let outcome = build(&input, &BuildOptions::default(), &Silent).unwrap();
    let q = &outcome.summary().network.quality;
    assert_eq!(
        (
            q.invalid_intersection_polygons,
            q.overlapping_links,
            q.seam_gaps
        ),
        (0, 0, 0),
        "{name}: {q:?}"
    );
    let formats: Vec<_> = OUTPUTS.iter().filter(|f| f.name == "geojson").collect();
    let written = write_outputs(
        dir.path(),
        name,
        &formats,
        &outcome,
        &OutputOptions::default(),
    )
    .unwrap();
    let text = std::fs::read_to_string(&written[0]).unwrap();
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path("../snapshots");
    settings.set_prepend_module_to_snapshot(false);
    settings.bind(|| insta::assert_snapshot!(format!("geojson_{name}"), text));
}

#[test]
fn t_junction() {
    check("t");
}

#[test]
fn x_junction() {
    check("x");
}

#[test]
fn y_junction() {
    check("y");
}

#[test]
fn five_legs() {
    check("five");
}

#[test]
fn skewed_x() {
    check("skewed");
}

#[test]
fn roundabout_entries() {
    check("roundabout");
}
