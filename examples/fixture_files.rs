//! Writes every test fixture (`tests/common/fixtures.rs`) as `DIR/NAME.osm`, so scripts can run
//! the command line on them: `cargo run --example fixture_files -- DIR`.
//! `scripts/same-outputs.sh` compares every writer's files on them between two builds.

#[allow(dead_code)]
#[path = "../tests/common/fixtures.rs"]
mod fixtures;

fn main() {
    let dir = std::env::args_os()
        .nth(1)
        .map(std::path::PathBuf::from)
        .expect("usage: fixture_files DIR");
    std::fs::create_dir_all(&dir).expect("the directory can be made");
    for name in fixtures::NAMES {
        let path = dir.join(format!("{name}.osm"));
        std::fs::write(&path, fixtures::named(name)).expect("the fixture can be written");
        println!("{}", path.display());
    }
}
