//! Stop and give-way signs (issue 21): `highway=stop` / `highway=give_way` nodes decide right of
//! way where no light does, in the IR, SUMO (junction types, link states) and OpenDRIVE
//! (signals, junction priorities).

mod common;

use common::{osm_node, osm_way};
use roadgen::write::{OUTPUTS, OutputOptions, write_outputs};
use roadgen::{BuildOptions, Outcome, build, pipeline::Silent};
use roadgen_ir::PrioritySign;
use std::path::Path;

/// A crossing at node 1 of a primary road (ways 10 east, 12 west) and a residential street
/// (11 north, 13 south). `north` and `south` are the tags of a node 8 m up each side street.
fn crossing(north: &[(&str, &str)], south: &[(&str, &str)], centre: &[(&str, &str)]) -> String {
    let mut s = String::from("<osm version=\"0.6\">\n");
    let tagged = |id: i64, x: f64, y: f64, tags: &[(&str, &str)]| {
        let n = osm_node(id, x, y);
        if tags.is_empty() {
            return n;
        }
        let mut t = n.trim_end().trim_end_matches("/>").to_owned() + ">";
        for (k, v) in tags {
            t += &format!("<tag k=\"{k}\" v=\"{v}\"/>");
        }
        t + "</node>\n"
    };
    s += &tagged(1, 0.0, 0.0, centre);
    s += &osm_node(2, 100.0, 0.0);
    s += &osm_node(3, 0.0, 100.0);
    s += &osm_node(4, -100.0, 0.0);
    s += &osm_node(5, 0.0, -100.0);
    s += &tagged(20, 0.0, 8.0, north);
    s += &tagged(21, 0.0, -8.0, south);
    let (primary, residential) = ([("highway", "primary")], [("highway", "residential")]);
    s += &osm_way(10, &[1, 2], &primary);
    s += &osm_way(11, &[1, 20, 3], &residential);
    s += &osm_way(12, &[1, 4], &primary);
    s += &osm_way(13, &[1, 21, 5], &residential);
    s + "</osm>\n"
}

fn build_at(dir: &Path, name: &str, text: &str) -> Outcome {
    let input = dir.join(name);
    std::fs::write(&input, text).unwrap();
    build(&input, &BuildOptions::default(), &Silent).unwrap()
}

fn write(dir: &Path, o: &Outcome) -> (String, String) {
    let formats: Vec<_> = OUTPUTS
        .iter()
        .filter(|f| ["sumo", "opendrive"].contains(&f.name))
        .collect();
    write_outputs(dir, "out", &formats, o, &OutputOptions::default()).unwrap();
    (
        std::fs::read_to_string(dir.join("out.net.xml")).unwrap(),
        std::fs::read_to_string(dir.join("out.xodr")).unwrap(),
    )
}

/// The states of the SUMO connections leaving each edge.
fn states(net: &str, from_edge: &str) -> Vec<String> {
    net.lines()
        .filter(|l| l.contains(&format!("<connection from=\"{from_edge}\"")))
        .map(|l| common::attr(l, "state").unwrap().to_owned())
        .collect()
}

fn checkers(dir: &Path) {
    common::assert_checkers_pass(Some(&dir.join("out.net.xml")), Some(&dir.join("out.xodr")));
}

#[test]
fn a_stop_sign_makes_the_minor_road_stop() {
    let dir = tempfile::tempdir().unwrap();
    // A stop sign north (untagged direction: for the junction nearer to it), a give-way sign
    // south facing traffic towards node 1 (way 13 runs from node 1: backward).
    let o = build_at(
        dir.path(),
        "stop.osm",
        &crossing(
            &[("highway", "stop")],
            &[("highway", "give_way"), ("direction", "backward")],
            &[],
        ),
    );
    let n = o.network();
    let road = |way: i64| n.roads.iter().find(|r| r.way_id == way).unwrap();
    let stop = road(11).sign_at_start.expect("stop sign on way 11");
    assert_eq!((stop.kind, stop.node), (PrioritySign::Stop, 20));
    let give = road(13).sign_at_start.expect("give-way sign on way 13");
    assert_eq!((give.kind, give.node), (PrioritySign::GiveWay, 21));
    assert!(road(10).sign_at_start.is_none() && road(11).sign_at_end.is_none());
    // Every conflict between the side street and the primary road: the side street yields.
    let way_of = |il: roadgen_ir::ILaneId| n.roads[n.lanes[n.ilanes[il].from].road].way_id;
    let mut minor_major = 0;
    for c in &n.conflicts {
        let (a, b) = (way_of(c.a), way_of(c.b));
        let minor = |w| w == 11 || w == 13;
        if let Some(y) = c.yields
            && minor(a) != minor(b)
        {
            minor_major += 1;
            assert!(minor(way_of(y)), "{a} vs {b}: {} yields", way_of(y));
        }
    }
    assert!(minor_major > 0);

    let (net, xodr) = write(dir.path(), &o);
    assert!(net.contains("type=\"priority_stop\""));
    // Traffic from the north (edge -11, towards node 1) stops; from the south it gives way
    // where it must; the primary road has the right of way.
    let north = states(&net, "-11#0");
    assert!(
        !north.is_empty() && north.iter().all(|s| s == "s"),
        "{north:?}"
    );
    let south = states(&net, "-13#0");
    assert!(south.iter().any(|s| s == "m") && !south.iter().any(|s| s == "s"));
    assert!(states(&net, "-10#0").iter().any(|s| s == "M"));
    // OpenDRIVE: a stop sign (206) and a give-way sign (205) on the side streets' stop lines,
    // against s (their traffic arrives at their start).
    let signal = |kind: &str| -> Vec<&str> {
        xodr.split("<signal ")
            .skip(1)
            .filter(|s| s.contains(&format!("type=\"{kind}\"")))
            .collect()
    };
    for (kind, name) in [("206", "stop"), ("205", "give way")] {
        let found = signal(kind);
        assert_eq!(found.len(), 1, "{name}");
        assert!(found[0].contains("dynamic=\"no\"") && found[0].contains("orientation=\"-\""));
        assert!(found[0].contains("s=\"0\"") && found[0].contains("country=\"DE\""));
    }
    checkers(dir.path());
}

#[test]
fn an_all_way_stop_lets_the_first_go_first() {
    let dir = tempfile::tempdir().unwrap();
    let o = build_at(
        dir.path(),
        "allway.osm",
        &crossing(&[], &[], &[("highway", "stop"), ("stop", "all")]),
    );
    let n = o.network();
    assert!(n.intersections.iter().any(|i| i.all_way_stop));
    assert!(n.roads.iter().all(|r| r.sign_at_start.is_some()));
    let (net, xodr) = write(dir.path(), &o);
    assert!(net.contains("type=\"allway_stop\""));
    for edge in ["-10#0", "-11#0", "-12#0", "-13#0"] {
        let s = states(&net, edge);
        assert!(!s.is_empty() && s.iter().all(|s| s == "w"), "{edge}: {s:?}");
    }
    assert_eq!(xodr.matches("type=\"206\"").count(), 4);
    checkers(dir.path());
}
