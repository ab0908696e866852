//! Snapshot tests of the GeoJSON of small fixture junctions (T, X, Y, 5-leg, skewed, roundabout),
//! so any change to the shapes, lanes or relations shows up as a reviewable diff. The preview of
//! each is written next to the snapshots' temporary files for a look when one changes.

mod common;

use common::fixtures::{roundabout, star};
use roadgen::output::{OUTPUTS, OutputOptions, write_outputs};
use roadgen::{BuildOptions, build, pipeline::Silent};

fn check(name: &str, osm: &str) {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join(format!("{name}.osm"));
    std::fs::write(&input, osm).unwrap();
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
    check(
        "t",
        &star(&[(0.0, "primary"), (90.0, "residential"), (180.0, "primary")]),
    );
}

#[test]
fn x_junction() {
    check(
        "x",
        &star(&[
            (0.0, "secondary"),
            (90.0, "residential"),
            (180.0, "secondary"),
            (270.0, "residential"),
        ]),
    );
}

#[test]
fn y_junction() {
    check(
        "y",
        &star(&[(90.0, "tertiary"), (210.0, "tertiary"), (330.0, "tertiary")]),
    );
}

#[test]
fn five_legs() {
    check(
        "five",
        &star(&[
            (0.0, "secondary"),
            (70.0, "residential"),
            (150.0, "residential"),
            (220.0, "secondary"),
            (290.0, "service"),
        ]),
    );
}

#[test]
fn skewed_x() {
    check(
        "skewed",
        &star(&[
            (0.0, "primary"),
            (60.0, "residential"),
            (180.0, "primary"),
            (240.0, "residential"),
        ]),
    );
}

#[test]
fn roundabout_entries() {
    check("roundabout", &roundabout());
}
