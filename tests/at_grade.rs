//! Ways crossing on one level without a shared node (topology's at-grade repair): a footway drawn
//! across a street with no node where they cross is joined there; two streets are not.

mod common;

use common::{osm_node, osm_way};
use roadgen::{BuildOptions, Outcome, build, pipeline::Silent};

const JOINED: &str = "ways crossing on one level without a shared node (joined where they cross)";
const APART: &str = "roads for cars crossing on one level without a shared node (left apart: a bridge or layer tag may be missing)";

/// A residential street 200 m long west to east and a second way of `class` crossing its middle
/// north to south, with `tags`, sharing no node with it.
fn crossed_by(class: &str, tags: &[(&str, &str)]) -> Outcome {
    let mut s = String::from("<osm version=\"0.6\">\n");
    s += &osm_node(1, 0.0, 0.0);
    s += &osm_node(2, 200.0, 0.0);
    s += &osm_node(3, 100.0, 60.0);
    s += &osm_node(4, 100.0, -60.0);
    s += &osm_way(10, &[1, 2], &[("highway", "residential")]);
    let mut t = vec![("highway", class)];
    t.extend_from_slice(tags);
    s += &osm_way(20, &[3, 4], &t);
    s += "</osm>\n";
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("at_grade.osm");
    std::fs::write(&input, s).unwrap();
    let options = BuildOptions {
        extra_classes: vec!["footway".into()],
        sidewalks: true,
        ..BuildOptions::default()
    };
    build(&input, &options, &Silent).unwrap()
}

#[test]
fn a_footway_across_a_street_without_a_node_is_joined_where_they_cross() {
    let o = crossed_by("footway", &[]);
    // Four legs at one new junction, where the axes cross; no surfaces through each other.
    let g = o.graph();
    let centre = g
        .nodes
        .iter()
        .find(|n| {
            g.segments
                .iter()
                .filter(|s| s.from == n.id || s.to == n.id)
                .count()
                == 4
        })
        .expect("a junction of four legs");
    let at = |id| g.nodes.iter().find(|n| n.source_id == id).unwrap().pos;
    let middle = (at(1) + at(2)) * 0.5;
    assert!(
        centre.pos.distance(middle) < 0.5,
        "{:?} {middle:?}",
        centre.pos
    );
    assert!(
        centre.source_id < 0,
        "a node the repair made: {}",
        centre.source_id
    );
    assert_eq!(
        g.segments.len(),
        4,
        "{:?}",
        g.segments.iter().map(|s| s.way_id).collect::<Vec<_>>()
    );
    assert_eq!(o.diagnostics().count(JOINED), 1, "{:?}", o.diagnostics());
    let s = o.summary();
    assert_eq!(s.network.passes.joined_at_grade, 1);
    assert_eq!(
        s.network.quality.gis_overlapping_pairs, 0,
        "{:?}",
        s.network.quality
    );
}

#[test]
fn a_footway_on_a_bridge_and_a_street_for_cars_stay_apart() {
    for (class, tags, apart) in [
        ("footway", &[("bridge", "yes"), ("layer", "1")][..], 0),
        ("tertiary", &[][..], 1),
    ] {
        let o = crossed_by(class, tags);
        assert_eq!(o.graph().segments.len(), 2, "{class} {tags:?}");
        assert_eq!(o.diagnostics().count(JOINED), 0);
        assert_eq!(o.diagnostics().count(APART), apart, "{class}");
        assert_eq!(o.summary().network.passes.joined_at_grade, 0);
    }
}
