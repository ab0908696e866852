//! Sidewalks (issue 22, first step: `--sidewalks`): from `sidewalk=*` tags and the class's guess,
//! a pedestrian lane at each kerb, the carriageway between them closed to pedestrians, mirrored
//! under left-hand traffic; the SUMO and OpenDRIVE checkers pass with pedestrians walking.

mod common;

use common::{osm_node, osm_way};
use roadgen::write::{OUTPUTS, OutputOptions, write_outputs};
use roadgen::{BuildOptions, build, pipeline::Silent};
use roadgen_ir::{DrivingSide, LaneKind, Mode, Network};

/// A crossing of four legs: west (way 10, `sidewalk=both`), east (11, untagged residential: both
/// guessed), south (12, one-way away from the junction, `sidewalk=both`), north (13, tertiary
/// drawn towards the junction, `sidewalk=right` 3 m wide: its west side).
fn fixture() -> String {
    let mut s = String::from("<osm version=\"0.6\">\n");
    for (id, x, y) in [
        (1, -100.0, 0.0),
        (2, 0.0, 0.0),
        (3, 100.0, 0.0),
        (4, 0.0, -100.0),
        (5, 0.0, 100.0),
    ] {
        s += &osm_node(id, x, y);
    }
    s += &osm_way(
        10,
        &[1, 2],
        &[("highway", "residential"), ("sidewalk", "both")],
    );
    s += &osm_way(11, &[2, 3], &[("highway", "residential")]);
    s += &osm_way(
        12,
        &[2, 4],
        &[
            ("highway", "residential"),
            ("oneway", "yes"),
            ("sidewalk", "both"),
        ],
    );
    s += &osm_way(
        13,
        &[5, 2],
        &[
            ("highway", "tertiary"),
            ("sidewalk", "right"),
            ("sidewalk:right:width", "3"),
        ],
    );
    s + "</osm>\n"
}

fn build_with(dir: &std::path::Path, side: Option<DrivingSide>) -> roadgen::Outcome {
    let input = dir.join("walk.osm");
    std::fs::write(&input, fixture()).unwrap();
    let options = BuildOptions {
        sidewalks: true,
        driving_side: side,
        ..BuildOptions::default()
    };
    build(&input, &options, &Silent).unwrap()
}

/// (forward, index from the kerb, offset from the axis, width, kind) of way `way`'s lanes.
fn lanes_of(net: &Network, way: i64) -> Vec<(bool, u8, f64, f64, LaneKind)> {
    let mut v: Vec<_> = net
        .lanes
        .iter()
        .filter(|l| net.roads[l.road].way_id == way)
        .map(|l| {
            let r = |x: f64| (x * 100.0).round() / 100.0;
            (
                l.forward,
                l.index_from_kerb,
                r(l.offset),
                r(l.width),
                l.kind,
            )
        })
        .collect();
    v.sort_by(|a, b| a.2.total_cmp(&b.2));
    v
}

#[test]
fn sidewalks_sit_at_each_kerb_and_mirror_on_the_left() {
    let dir = tempfile::tempdir().unwrap();
    let right = build_with(dir.path(), Some(DrivingSide::Right));
    let net = right.network();
    use LaneKind::{Sidewalk, Traffic};
    // Two-way, both sides: 2 + 3 + 3 + 2 m, sidewalks index 0 of their direction.
    let west = vec![
        (true, 0, -4.0, 2.0, Sidewalk),
        (true, 1, -1.5, 3.0, Traffic),
        (false, 1, 1.5, 3.0, Traffic),
        (false, 0, 4.0, 2.0, Sidewalk),
    ];
    assert_eq!(lanes_of(net, 10), west);
    assert_eq!(
        lanes_of(net, 11),
        west,
        "guessed on an untagged residential road"
    );
    // One-way: the far sidewalk is the other direction's only lane.
    assert_eq!(
        lanes_of(net, 12),
        vec![
            (true, 0, -2.5, 2.0, Sidewalk),
            (true, 1, 0.0, 3.0, Traffic),
            (false, 0, 2.5, 2.0, Sidewalk),
        ]
    );
    // The right side only, 3 m: the forward direction's kerb.
    let north = lanes_of(net, 13);
    assert_eq!(
        north.iter().map(|l| (l.0, l.1, l.4)).collect::<Vec<_>>(),
        vec![(true, 0, Sidewalk), (true, 1, Traffic), (false, 0, Traffic)]
    );
    assert_eq!(north[0].3, 3.0);
    for l in &net.lanes {
        match l.kind {
            Sidewalk => assert_eq!(l.allowed, roadgen_ir::Modes::of(Mode::Pedestrian)),
            Traffic => assert!(!l.allowed.contains(Mode::Pedestrian), "lane {:?}", l.id),
        }
    }
    // No I_Lane starts or ends on a sidewalk (walking areas will join them).
    assert!(
        net.ilanes
            .iter()
            .all(|il| net.lanes[il.from].kind == Traffic && net.lanes[il.to].kind == Traffic)
    );

    // Left-hand traffic: the forward direction's kerb is its left.
    let left = build_with(dir.path(), Some(DrivingSide::Left));
    assert_eq!(
        lanes_of(left.network(), 10),
        vec![
            (false, 0, -4.0, 2.0, Sidewalk),
            (false, 1, -1.5, 3.0, Traffic),
            (true, 1, 1.5, 3.0, Traffic),
            (true, 0, 4.0, 2.0, Sidewalk),
        ]
    );
}

#[test]
fn sumo_and_opendrive_read_the_sidewalks() {
    let dir = tempfile::tempdir().unwrap();
    let o = build_with(dir.path(), None);
    let formats: Vec<_> = OUTPUTS
        .iter()
        .filter(|f| ["sumo", "opendrive"].contains(&f.name))
        .collect();
    write_outputs(dir.path(), "walk", &formats, &o, &OutputOptions::default()).unwrap();
    let net = std::fs::read_to_string(dir.path().join("walk.net.xml")).unwrap();
    // SUMO's sidewalk: lane 0, pedestrians only.
    let lane = |id: &str| {
        net.lines()
            .find(|l| l.contains(&format!("<lane id=\"{id}\"")))
            .unwrap_or_else(|| panic!("no lane {id}"))
            .to_owned()
    };
    assert!(lane("10#0_0").contains("allow=\"pedestrian\""));
    assert!(lane("10#0_1").contains("disallow=\"pedestrian "));
    assert!(lane("-12#0_0").contains("allow=\"pedestrian\""));
    let xodr = std::fs::read_to_string(dir.path().join("walk.xodr")).unwrap();
    // OpenDRIVE: a walking lane raised by the kerb, behind the carriageway's edge line.
    let walking: Vec<&str> = xodr
        .split("<lane id=")
        .skip(1)
        .filter(|l| l.contains("type=\"walking\""))
        .collect();
    let sidewalks = o
        .network()
        .lanes
        .iter()
        .filter(|l| l.kind == LaneKind::Sidewalk)
        .count();
    assert_eq!(walking.len(), sidewalks);
    assert!(
        walking
            .iter()
            .all(|l| l.contains("<height sOffset=\"0\" inner=\"0.15\" outer=\"0.15\"/>"))
    );
    let Some(checker) = common::shared_tool("check-sumo-net") else {
        return;
    };
    let r = common::run_checker(
        &checker,
        &[
            dir.path().join("walk.net.xml").to_str().unwrap(),
            "--persons",
            "50",
        ],
    );
    assert_eq!(r["result"], "PASS", "{}", r["output"]);
    assert_eq!(r["persons_arrived"], "50", "{}", r["output"]);
    common::assert_checkers_pass(None, Some(&dir.path().join("walk.xodr")));
}
