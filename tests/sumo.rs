//! The SUMO writers: the `.net.xml` of a small fixture is pinned by a snapshot, and the networks of
//! the demo, the Andorra la Vella clip and the whole Andorra extract pass `check-sumo-net` (SUMO's
//! XSD, a netconvert re-read, random trips simulated by sumo). The plain XML of the demo rebuilds
//! with netconvert into a network that passes too.

mod common;

use common::{run_checker, shared_data, shared_tool};
use roadgen::write::{OUTPUTS, OutputOptions, write_outputs};
use roadgen::{BuildOptions, Outcome, build, pipeline::Silent};
use std::path::{Path, PathBuf};

fn build_osm(dir: &Path, name: &str, osm: &str) -> Outcome {
    let input = dir.join(name);
    std::fs::write(&input, osm).unwrap();
    build(&input, &BuildOptions::default(), &Silent).unwrap()
}

/// Writes the SUMO outputs of `o` into `dir` as `NAME.*`; returns the `.net.xml`.
fn write_sumo(o: &Outcome, dir: &Path, name: &str) -> PathBuf {
    let formats: Vec<_> = OUTPUTS
        .iter()
        .filter(|f| f.name == "sumo" || f.name == "sumo-plain")
        .collect();
    write_outputs(dir, name, &formats, o, &OutputOptions::default()).unwrap();
    dir.join(format!("{name}.net.xml"))
}

#[test]
fn t_junction_net_xml() {
    let dir = tempfile::tempdir().unwrap();
    let o = build_osm(dir.path(), "t.osm", &common::fixtures::named("t-dead-ends"));
    let net = write_sumo(&o, dir.path(), "t");
    let text = std::fs::read_to_string(net).unwrap();
    insta::with_settings!({snapshot_path => "../snapshots", prepend_module_to_snapshot => false}, {
        insta::assert_snapshot!("sumo_t_junction", text);
    });
}

fn number(report: &std::collections::BTreeMap<String, String>, key: &str) -> f64 {
    let v = report
        .get(key)
        .unwrap_or_else(|| panic!("no {key}: {}", report["output"]));
    v.split_whitespace().next().unwrap().parse().unwrap()
}

/// Runs check-sumo-net on `net` and asserts a clean pass: every vehicle arrives, no collision, no
/// teleport, no XSD or re-read error.
fn assert_simulates(checker: &Path, net: &Path, args: &[&str]) {
    let mut all = vec![net.to_str().unwrap()];
    all.extend(args);
    let r = run_checker(checker, &all);
    assert_eq!(
        r.get("result").map(String::as_str),
        Some("PASS"),
        "{}",
        r["output"]
    );
    assert_eq!(number(&r, "xsd_errors"), 0.0);
    assert_eq!(number(&r, "netconvert_errors"), 0.0);
    assert_eq!(number(&r, "arrived_pct"), 100.0, "{}", r["output"]);
    assert_eq!(number(&r, "collisions"), 0.0, "{}", r["output"]);
    assert_eq!(number(&r, "teleports"), 0.0, "{}", r["output"]);
}

/// Thirty roads into one node: 870 I_Lanes, more than SUMO's junction logic holds (256). The
/// junction is written unregulated, without request rows (as netconvert leaves it), and the net
/// simulates; with right of way it was refused by `sumo` ("junction logic is larger than allowed").
#[test]
fn a_thirty_leg_junction_is_unregulated_and_simulates() {
    let dir = tempfile::tempdir().unwrap();
    let o = build_osm(dir.path(), "thirty.osm", &common::fixtures::named("thirty"));
    let warned = &o.diagnostics().warnings;
    assert_eq!(warned[roadgen::stages::conflicts::UNREGULATED].count, 1);
    let net = write_sumo(&o, dir.path(), "thirty");
    let text = std::fs::read_to_string(&net).unwrap();
    assert_eq!(text.matches("type=\"unregulated\"").count(), 1);
    assert!(!text.contains("<request index=\"256\""));
    let Some(checker) = shared_tool("check-sumo-net") else {
        return;
    };
    assert_simulates(&checker, &net, &[]);
}

#[test]
fn demo_net_and_its_plain_rebuild_simulate() {
    let Some(checker) = shared_tool("check-sumo-net") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let o = build_osm(dir.path(), "hilltown.osm", roadgen::demo::HILLTOWN_OSM);
    let net = write_sumo(&o, dir.path(), "hilltown");
    assert_simulates(&checker, &net, &[]);
    // The plain files rebuild into a network netconvert accepts and sumo runs.
    let rebuilt = dir.path().join("rebuilt.net.xml");
    let p = |ext: &str| dir.path().join(format!("hilltown.{ext}"));
    common::run_tool(
        std::process::Command::new(common::sumo_binary("netconvert"))
            .arg("--node-files")
            .arg(p("nod.xml"))
            .arg("--edge-files")
            .arg(p("edg.xml"))
            .arg("--connection-files")
            .arg(p("con.xml"))
            .arg("--tllogic-files")
            .arg(p("tll.xml"))
            .arg("-o")
            .arg(&rebuilt),
    );
    assert_simulates(&checker, &rebuilt, &[]);
}

#[test]
fn andorra_clip_net_simulates() {
    let (Some(checker), Some(clip)) = (
        shared_tool("check-sumo-net"),
        shared_data("andorra/andorra-la-vella-clip-2021-06-22.osm"),
    ) else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let o = build(&clip, &BuildOptions::default(), &Silent).unwrap();
    let net = write_sumo(&o, dir.path(), "clip");
    assert_simulates(&checker, &net, &[]);
}

/// The acceptance run: the whole extract, 1000 random trips, as netconvert's network was
/// measured (1000 of 1000 arrived, 0 teleports, 0 collisions, mean time loss 143 s).
#[test]
fn andorra_whole_net_simulates_like_netconvert() {
    let (Some(checker), Some(pbf)) = (
        shared_tool("check-sumo-net"),
        shared_data("andorra/andorra-2021-06-22.osm.pbf"),
    ) else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let o = build(&pbf, &BuildOptions::default(), &Silent).unwrap();
    let net = write_sumo(&o, dir.path(), "andorra");
    let r = run_checker(
        &checker,
        &[
            net.to_str().unwrap(),
            "--trips",
            "1000",
            "--period-end",
            "1000",
            "--end",
            "7200",
        ],
    );
    assert_eq!(
        r.get("result").map(String::as_str),
        Some("PASS"),
        "{}",
        r["output"]
    );
    assert_eq!(number(&r, "arrived_pct"), 100.0, "{}", r["output"]);
    assert_eq!(number(&r, "collisions"), 0.0, "{}", r["output"]);
    // At most 0.5 % of the trips teleport, and the time lost stays within 20 % of netconvert's.
    assert!(number(&r, "teleports") <= 5.0, "{}", r["output"]);
    assert!(
        number(&r, "mean_timeloss_s") <= 1.2 * 143.0,
        "{}",
        r["output"]
    );
}
