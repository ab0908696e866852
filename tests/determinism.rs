//! The same input gives the same bytes in every output, on every run and at every thread count:
//! the Andorra la Vella clip with its DEM, in 3D, built three times (one thread, two, two again)
//! in this process, every writer's files compared. (The demo's CLI test compares 1 and 2 threads
//! through the command line.)

mod common;

use common::shared_data;
use std::collections::BTreeMap;
use std::path::Path;

fn build_and_write(
    input: &Path,
    dem: &Path,
    threads: usize,
    out: &Path,
) -> BTreeMap<String, Vec<u8>> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        let options = roadgen::BuildOptions {
            dems: vec![dem.to_owned()],
            allow_missing_nodes: true,
            ..Default::default()
        };
        let outcome = roadgen::build(input, &options, &roadgen::pipeline::Silent).unwrap();
        let formats: Vec<_> = roadgen::write::OUTPUTS
            .iter()
            .filter(|f| f.in_all)
            .collect();
        roadgen::write::write_outputs(out, "clip", &formats, &outcome, &Default::default())
            .unwrap();
    });
    common::contents(out)
}

#[test]
fn the_clip_in_3d_is_byte_identical_on_every_run_and_thread_count() {
    let (Some(input), Some(dem)) = (
        shared_data("andorra/andorra-la-vella-clip-2021-06-22.osm"),
        shared_data("andorra/N42E001.hgt.zip"),
    ) else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let one = build_and_write(&input, &dem, 1, &dir.path().join("one"));
    assert!(one.len() >= 10, "{:?}", one.keys());
    for (run, threads) in [("two", 2), ("again", 2)] {
        let other = build_and_write(&input, &dem, threads, &dir.path().join(run));
        assert_eq!(
            one.keys().collect::<Vec<_>>(),
            other.keys().collect::<Vec<_>>()
        );
        for (name, bytes) in &one {
            assert!(
                bytes == &other[name],
                "{name} differs between one thread and {threads} ({run})"
            );
        }
    }
}
