//! Reading Andorra's PBF into the road graph (issue 2's "well under a second"). Skips, with a
//! message, where ../shared is not beside the clone.

use criterion::{Criterion, criterion_group, criterion_main};
use roadgen::{BuildOptions, build, pipeline::Silent};
use std::path::Path;

fn andorra(c: &mut Criterion) {
    let pbf = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/data/andorra/andorra-2021-06-22.osm.pbf");
    if !pbf.exists() {
        eprintln!("skipped: {} is not here", pbf.display());
        return;
    }
    let mut group = c.benchmark_group("andorra");
    group.sample_size(20);
    group.bench_function("read_pbf", |b| {
        b.iter(|| roadgen_osm::read_pbf(&pbf).unwrap())
    });
    let options = BuildOptions::default();
    group.bench_function("pbf_to_road_graph", |b| {
        b.iter(|| roadgen::pipeline::build_graph(&pbf, &options, &Silent).unwrap())
    });
    group.sample_size(10);
    group.bench_function("pbf_to_network", |b| {
        b.iter(|| build(&pbf, &options, &Silent).unwrap())
    });
    group.finish();
}

criterion_group!(benches, andorra);
criterion_main!(benches);
