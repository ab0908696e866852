//! The road graph on small hand-made inputs: splitting, junction joining, directions, repairs.

mod common;

use roadgen::{BuildOptions, Outcome, build, pipeline::Silent};
use roadgen_ir::{End, JunctionKind};
use std::io::Write;

/// Builds OSM XML made of nodes at `(id, x, y)` metres east/north of 42.5N 1.5E and ways
/// `(id, nodes, tags)`.
/// A way: id, node ids, tags.
type Way<'a> = (i64, &'a [i64], &'a [(&'a str, &'a str)]);

fn osm(nodes: &[(i64, f64, f64)], ways: &[Way]) -> String {
    let mut s = String::from("<osm version=\"0.6\">\n");
    for (id, x, y) in nodes {
        s += &common::osm_node(*id, *x, *y);
    }
    for (id, refs, tags) in ways {
        s += &common::osm_way(*id, refs, tags);
    }
    s + "</osm>\n"
}

fn run(text: &str, options: &BuildOptions) -> Outcome {
    let mut f = tempfile::Builder::new().suffix(".osm").tempfile().unwrap();
    f.write_all(text.as_bytes()).unwrap();
    build(f.path(), options, &Silent).unwrap()
}

const RES: &[(&str, &str)] = &[("highway", "residential")];

#[test]
fn ways_split_at_shared_nodes_and_legs_go_counter_clockwise() {
    // A diagonal cross: way 1 south-west to north-east through node 2, way 2 south-east to
    // north-west. (Diagonal, so that the UTM grid's slight rotation cannot move a leg across east.)
    let text = osm(
        &[
            (1, -100.0, -100.0),
            (2, 0.0, 0.0),
            (3, 100.0, 100.0),
            (4, 100.0, -100.0),
            (5, -100.0, 100.0),
        ],
        &[(1, &[1, 2, 3], RES), (2, &[4, 2, 5], RES)],
    );
    let o = run(&text, &BuildOptions::default());
    let g = &o.graph();
    assert_eq!(g.segments.len(), 4);
    let centre = g.junctions.iter().find(|j| j.legs.len() == 4).unwrap();
    assert_eq!(centre.kind, JunctionKind::Junction);
    // North-east, north-west, south-west, south-east.
    let far_ends: Vec<i64> = centre
        .legs
        .iter()
        .map(|l| {
            let s = g.segment(l.segment);
            g.node(if l.end == End::Start { s.to } else { s.from })
                .source_id
        })
        .collect();
    assert_eq!(far_ends, vec![3, 5, 1, 4]);
    assert_eq!(o.summary().graph.junctions_by_legs, [(1, 4), (4, 1)].into());
}

#[test]
fn dual_carriageway_crossing_is_one_junction() {
    // Two one-way carriageways 8 m apart, crossed by a street: nodes 2 and 5 join.
    let oneway = &[("highway", "primary"), ("oneway", "yes")][..];
    let text = osm(
        &[
            (1, -100.0, 0.0),
            (2, 0.0, 0.0),
            (3, 100.0, 0.0),
            (4, 100.0, 8.0),
            (5, 0.0, 8.0),
            (6, -100.0, 8.0),
            (7, 0.0, -100.0),
            (8, 0.0, 100.0),
        ],
        &[
            (1, &[1, 2, 3], oneway),
            (2, &[4, 5, 6], oneway),
            (3, &[7, 2, 5, 8], RES),
        ],
    );
    let o = run(&text, &BuildOptions::default());
    let joined: Vec<_> = o
        .graph()
        .junctions
        .iter()
        .filter(|j| j.nodes.len() > 1)
        .collect();
    assert_eq!(joined.len(), 1);
    assert_eq!(joined[0].legs.len(), 6);
    assert_eq!(o.summary().graph.internal_segments, 1);
    assert_eq!(o.summary().network.passes.merged_for_short_roads, 0);
    // With joining off the junction pass leaves the two nodes apart, but the 8 m road between them
    // cannot hold both Intersections, so the intersections pass merges them all the same.
    let apart = run(
        &text,
        &BuildOptions {
            junction_join: 0.0,
            ..BuildOptions::default()
        },
    );
    assert_eq!(apart.summary().network.passes.merged_for_short_roads, 1);
    assert_eq!(
        apart.summary().graph.junctions_by_legs,
        [(1, 6), (6, 1)].into()
    );
    // Farther apart (40 m), both junctions keep their own Intersection.
    let far = text.replace("lat=\"42.500071", "lat=\"42.500359");
    let far = run(&far, &BuildOptions::default());
    assert_eq!(
        far.summary().network.intersections,
        2,
        "{:?}",
        far.summary().graph.junctions_by_legs
    );
}

#[test]
fn roundabout_ring_nodes_are_not_joined() {
    // A tiny ring of radius 4 m with three entries: ring pieces are short but stay separate junctions.
    let ring: Vec<(i64, f64, f64)> = (0..6)
        .map(|k| {
            let a = (k as f64) * std::f64::consts::TAU / 6.0;
            (10 + k, 4.0 * a.cos(), 4.0 * a.sin())
        })
        .collect();
    let mut nodes = ring.clone();
    nodes.extend([(1, 100.0, 0.0), (2, -50.0, 86.0), (3, -50.0, -86.0)]);
    let ring_ids = [10, 11, 12, 13, 14, 15, 10];
    let rb = &[("highway", "tertiary"), ("junction", "roundabout")][..];
    let text = osm(
        &nodes,
        &[
            (1, &ring_ids, rb),
            (2, &[10, 1], RES),
            (3, &[12, 2], RES),
            (4, &[14, 3], RES),
        ],
    );
    let o = run(&text, &BuildOptions::default());
    assert_eq!(o.summary().graph.joined_junctions, 0);
    assert_eq!(o.summary().graph.junctions_by_legs[&3], 3);
    assert!(
        o.graph()
            .segments
            .iter()
            .filter(|s| s.attrs.roundabout)
            .all(|s| s.attrs.oneway)
    );
}

#[test]
fn reversed_oneway_runs_from_its_last_node() {
    let text = osm(
        &[(1, 0.0, 0.0), (2, 50.0, 0.0), (3, 100.0, 0.0)],
        &[(
            1,
            &[1, 2, 3],
            &[
                ("highway", "secondary"),
                ("oneway", "-1"),
                ("lanes:backward", "2"),
            ],
        )],
    );
    let o = run(&text, &BuildOptions::default());
    let s = &o.graph().segments[0];
    assert_eq!(
        (
            o.graph().node(s.from).source_id,
            o.graph().node(s.to).source_id
        ),
        (3, 1)
    );
    assert_eq!(
        (
            s.attrs.lanes_forward,
            s.attrs.lanes_backward,
            s.attrs.oneway
        ),
        (2, 0, true)
    );
    assert!(s.points[0].x > s.points[2].x);
}

#[test]
fn repairs_are_counted_not_fatal() {
    let text = osm(
        &[
            (1, 0.0, 0.0),
            (2, 50.0, 0.0),
            (3, 100.0, 0.0),
            (4, 100.0, 50.0),
            (5, 0.0, 50.0),
            (6, 30.0, 30.0),
        ],
        &[
            (1, &[1, 2, 2, 3], RES),    // repeated node
            (2, &[6], RES),             // one node
            (3, &[3, 4, 5, 1, 3], RES), // closes on itself (and shares 3 and 1 with way 1)
            (4, &[5, 6], &[("highway", "construction")]),
            (5, &[4, 6], &[("highway", "pedestrian"), ("area", "yes")]),
        ],
    );
    let o = run(
        &text,
        &BuildOptions {
            extra_classes: vec!["pedestrian".into()],
            ..BuildOptions::default()
        },
    );
    let w = &o.summary().warnings;
    assert_eq!(w["way repeats a node in a row (repeat removed)"].count, 1);
    assert_eq!(w["way with fewer than two nodes (dropped)"].count, 1);
    assert_eq!(
        w["highway class not in the typemap (way skipped)"].examples,
        vec!["way 4: construction"]
    );
    assert_eq!(w["highway area, not a road axis (way skipped)"].count, 1);
    // Way 3 is split at 1 and 3 (shared with way 1): no self-loop appears.
    assert!(o.graph().segments.iter().all(|s| s.from != s.to));
    // Way 1 is one segment 1-3 (node 2 is shared with nobody); way 3 is cut at 1: 3-4-5-1 and 1-3.
    assert_eq!(o.graph().segments.len(), 3);
}

#[test]
fn same_input_same_summary() {
    let text = osm(
        &[
            (1, 0.0, 0.0),
            (2, 50.0, 0.0),
            (3, 50.0, 50.0),
            (4, 100.0, 0.0),
        ],
        &[(1, &[1, 2, 4], RES), (2, &[3, 2], RES)],
    );
    let mut f = tempfile::Builder::new().suffix(".osm").tempfile().unwrap();
    f.write_all(text.as_bytes()).unwrap();
    let once = || build(f.path(), &BuildOptions::default(), &Silent).unwrap();
    let (a, b) = (once(), once());
    assert_eq!(
        serde_json::to_string(&a.summary()).unwrap(),
        serde_json::to_string(&b.summary()).unwrap()
    );
    assert_eq!(a.graph(), b.graph());
}

#[test]
fn a_network_is_never_swallowed_by_one_junction() {
    // Two nodes 6 m apart joined by three short ways (each node has three legs): joining them
    // would leave a junction with no road out and three roads gone, so they stay apart.
    let text = osm(
        &[(1, 0.0, 0.0), (2, 6.0, 0.0), (3, 3.0, 2.0), (4, 3.0, -2.0)],
        &[
            (1, &[1, 2], RES),
            (2, &[1, 3, 2], RES),
            (3, &[1, 4, 2], RES),
        ],
    );
    let o = run(&text, &BuildOptions::default());
    assert_eq!(o.summary().graph.joined_junctions, 0);
    assert_eq!(o.summary().network.roads, 3);
    assert!(!o.summary().graph.junctions_by_legs.contains_key(&0));
}

/// A cross of two residential ways through node 2 with `highway=traffic_signals` on the nodes
/// listed (10: 15 m west of the centre, 11: 15 m east, 12: 40 m north).
fn cross_with_lights(lit: &[i64]) -> String {
    let nodes = [
        (1, -100.0, 0.0),
        (10, -15.0, 0.0),
        (2, 0.0, 0.0),
        (11, 15.0, 0.0),
        (3, 100.0, 0.0),
        (4, 0.0, -100.0),
        (12, 0.0, 40.0),
        (5, 0.0, 100.0),
    ];
    let mut s = String::from("<osm version=\"0.6\">\n");
    for (id, x, y) in nodes {
        let n = common::osm_node(id, x, y);
        s += &if lit.contains(&id) {
            n.replace(
                "/>\n",
                "><tag k=\"highway\" v=\"traffic_signals\"/></node>\n",
            )
        } else {
            n
        };
    }
    s += &common::osm_way(1, &[1, 10, 2, 11, 3], RES);
    s += &common::osm_way(2, &[4, 2, 12, 5], RES);
    s + "</osm>\n"
}

#[test]
fn lights_on_the_approaches_signal_the_junction() {
    let signalised = |lit: &[i64]| {
        let o = run(&cross_with_lights(lit), &BuildOptions::default());
        let g = o.graph();
        let centre = g.junctions.iter().find(|j| j.legs.len() == 4).unwrap();
        centre.traffic_signals
    };
    // Stop-line lights on two approaches, within 25 m: the junction's lights.
    assert!(signalised(&[10, 11]));
    // One light alone is a pedestrian crossing's; one 40 m out belongs to no junction.
    assert!(!signalised(&[10]));
    assert!(!signalised(&[10, 12]));
    assert!(!signalised(&[]));
}
