//! Snapshot tests (insta, files in `snapshots/`): the model summary of the demo town and of the
//! Andorra la Vella clip. A change to either shows up as a reviewable diff.

mod common;

use roadgen::{BuildOptions, build, pipeline::Silent};

fn settings() -> insta::Settings {
    let mut s = insta::Settings::clone_current();
    s.set_snapshot_path("../snapshots");
    s.set_prepend_module_to_snapshot(false);
    s
}

#[test]
fn demo_summary() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("hilltown.osm");
    std::fs::write(&input, roadgen::demo::HILLTOWN_OSM).unwrap();
    let outcome = build(&input, &BuildOptions::default(), &Silent).unwrap();
    settings().bind(|| insta::assert_yaml_snapshot!("demo_summary", outcome.summary()));
}

#[test]
fn andorra_clip_summary() {
    let Some(clip) = common::shared_data("andorra/andorra-la-vella-clip-2021-06-22.osm") else {
        return;
    };
    let outcome = build(&clip, &BuildOptions::default(), &Silent).unwrap();
    settings().bind(|| insta::assert_yaml_snapshot!("andorra_clip_summary", outcome.summary()));
}
