//! Sidewalks (issue 22, `--sidewalks`): from `sidewalk=*` tags and the class's guess, a pedestrian
//! lane at each kerb, the carriageway between them closed to pedestrians, mirrored under left-hand
//! traffic; walking areas at the junction's corners and crossings over its legs, in SUMO's model
//! (sumo walks people over them); the SUMO and OpenDRIVE checkers pass with pedestrians walking.

mod common;

use common::{osm_node, osm_way};
use roadgen::write::{OUTPUTS, OutputOptions, write_outputs};
use roadgen::{BuildOptions, build, pipeline::Silent};
use roadgen_ir::{DrivingSide, LaneKind, Mode, Network};

/// A crossing of four legs: west (way 10, `sidewalk=both`), east (11, untagged residential: both
/// guessed), south (12, one-way away from the junction, `sidewalk=both`), north (13, tertiary
/// drawn towards the junction, `sidewalk=right` 3 m wide: its west side).
fn fixture(signals: bool) -> String {
    let mut s = String::from("<osm version=\"0.6\">\n");
    for (id, x, y) in [
        (1, -100.0, 0.0),
        (3, 100.0, 0.0),
        (4, 0.0, -100.0),
        (5, 0.0, 100.0),
    ] {
        s += &osm_node(id, x, y);
    }
    let centre = osm_node(2, 0.0, 0.0);
    s += &if signals {
        centre.replace("/>", "><tag k=\"highway\" v=\"traffic_signals\"/></node>")
    } else {
        centre
    };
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
    build_fixture(dir, side, false)
}

fn build_fixture(
    dir: &std::path::Path,
    side: Option<DrivingSide>,
    signals: bool,
) -> roadgen::Outcome {
    let input = dir.join("walk.osm");
    std::fs::write(&input, fixture(signals)).unwrap();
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
            Sidewalk | LaneKind::Verge => {
                assert_eq!(l.allowed, roadgen_ir::Modes::of(Mode::Pedestrian))
            }
            Traffic => assert!(!l.allowed.contains(Mode::Pedestrian), "lane {:?}", l.id),
            LaneKind::CycleLane | LaneKind::CycleTrack => panic!("no cycle lanes asked for"),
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

/// Walking areas fill the four corners, each joining the two sidewalks there; a crossing goes over
/// each leg between the corners beside it. Unmarked, only vehicles turning into the road crossed
/// give way to it; signalised, all of them do (the signal decides when).
#[test]
fn walking_areas_fill_the_corners_and_crossings_cross_every_leg() {
    let dir = tempfile::tempdir().unwrap();
    for signals in [false, true] {
        let o = build_fixture(dir.path(), None, signals);
        let net = o.network();
        let x = net
            .intersections
            .iter()
            .find(|x| x.nodes == [2])
            .expect("the junction");
        let areas: Vec<_> = net
            .walking_areas
            .iter()
            .filter(|a| a.intersection == x.id)
            .collect();
        let crossings: Vec<_> = net
            .crossings
            .iter()
            .filter(|c| c.intersection == x.id)
            .collect();
        assert_eq!((areas.len(), crossings.len()), (4, 4));
        let way = |l: roadgen_ir::LaneId| net.roads[net.lanes[l].road].way_id;
        let mut crossed: Vec<i64> = Vec::new();
        for c in &crossings {
            crossed.push(net.roads[c.road].way_id);
            // Its two walking areas each hold a sidewalk of the road crossed (north has one).
            let ends = [c.from, c.to].map(|a| {
                net.walking_areas[a.index()]
                    .lanes
                    .iter()
                    .any(|l| net.roads[net.lanes[*l].road].id == c.road)
            });
            assert!(ends.iter().filter(|e| **e).count() >= 1, "{ends:?}");
            assert!((c.width - 3.0).abs() < 1e-9);
            for f in &c.foes {
                let il = &net.ilanes[f.ilane];
                let onto = net.lanes[il.to].road == c.road && il.turn != roadgen_ir::Turn::Straight;
                assert_eq!(f.ilane_yields, signals || onto, "{il:?}");
            }
            // Every I_Lane from or onto the road crossed passes over it.
            let over = x
                .ilanes
                .iter()
                .filter(|il| {
                    let il = &net.ilanes[**il];
                    [il.from, il.to]
                        .iter()
                        .any(|l| net.lanes[*l].road == c.road)
                })
                .count();
            assert_eq!(c.foes.len(), over);
        }
        crossed.sort();
        assert_eq!(crossed, [10, 11, 12, 13]);
        // A corner joins the sidewalks of its two legs; north has none on its east side.
        let mut joined: Vec<Vec<i64>> = areas
            .iter()
            .map(|a| {
                assert!(
                    a.lanes
                        .iter()
                        .all(|l| net.lanes[*l].kind == LaneKind::Sidewalk)
                );
                let mut ways: Vec<i64> = a.lanes.iter().map(|l| way(*l)).collect();
                ways.sort();
                ways
            })
            .collect();
        joined.sort();
        assert_eq!(joined, [vec![10, 12], vec![10, 13], vec![11], vec![11, 12]]);
    }
}

/// The edges sumo walks each person of `persons` (a routes file's text) along on `net_file`, as
/// its fcd output records them.
fn walked_edges(
    net_file: &std::path::Path,
    persons: &str,
) -> std::collections::BTreeMap<String, std::collections::BTreeSet<String>> {
    let dir = net_file.parent().unwrap();
    let [fcd]: [String; 1] = common::run_sumo(dir, net_file, persons, &[], &["--fcd-output"])
        .try_into()
        .unwrap();
    let mut walked = std::collections::BTreeMap::<_, std::collections::BTreeSet<_>>::new();
    for line in fcd.lines() {
        if line.trim_start().starts_with("<person ")
            && let (Some(id), Some(edge)) = (common::attr(line, "id"), common::attr(line, "edge"))
        {
            walked
                .entry(id.to_owned())
                .or_default()
                .insert(edge.to_owned());
        }
    }
    walked
}

/// The id of the crossing edge over `way`'s edge (`10#0`) in a `.net.xml`.
fn crossing_over(net_file: &std::path::Path, edge: &str) -> String {
    let net = std::fs::read_to_string(net_file).unwrap();
    let line = net
        .lines()
        .find(|l| {
            l.contains("function=\"crossing\"")
                && common::attr(l, "crossingEdges")
                    .is_some_and(|e| e.split(' ').any(|e| e.trim_start_matches('-') == edge))
        })
        .unwrap_or_else(|| panic!("no crossing over {edge}"));
    common::attr(line, "id").unwrap().to_owned()
}

/// sumo walks people over the crossings: along the west leg's southern sidewalk, over the west
/// leg to its northern one, and over the south leg to the east; at the signalised junction too.
#[test]
fn sumo_walks_people_over_the_crossings() {
    if !common::sumo_present() {
        return;
    }
    for signals in [false, true] {
        let dir = tempfile::tempdir().unwrap();
        let o = build_fixture(dir.path(), None, signals);
        let formats: Vec<_> = OUTPUTS.iter().filter(|f| f.name == "sumo").collect();
        write_outputs(dir.path(), "walk", &formats, &o, &OutputOptions::default()).unwrap();
        let net_file = dir.path().join("walk.net.xml");
        let walked = walked_edges(
            &net_file,
            r#"<routes>
<person id="over_west" depart="0"><walk from="10#0" to="-10#0" arrivalPos="50"/></person>
<person id="to_east" depart="0"><walk from="10#0" to="11#0" arrivalPos="50"/></person>
</routes>"#,
        );
        let (west, south) = (
            crossing_over(&net_file, "10#0"),
            crossing_over(&net_file, "12#0"),
        );
        let a = &walked["over_west"];
        assert!(a.contains(&west), "signals {signals}: {a:?}");
        assert!(a.contains("-10#0"), "{a:?}");
        let b = &walked["to_east"];
        assert!(b.contains(&south), "signals {signals}: {b:?}");
        assert!(b.contains("11#0"), "{b:?}");
    }
}

/// The street fixture: its mapped zebra becomes a junction of two legs with one crossing, where
/// vehicles give way to pedestrians; the signalised junction gets a crossing over each leg; sumo
/// walks one person over each.
#[test]
fn mapped_zebra_and_signalised_crossings_are_walked_over() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("street.osm");
    std::fs::write(&input, common::fixtures::street()).unwrap();
    let options = BuildOptions {
        sidewalks: true,
        ..BuildOptions::default()
    };
    let o = build(&input, &options, &Silent).unwrap();
    let net = o.network();
    let at = |node: i64| {
        net.intersections
            .iter()
            .find(|x| x.nodes == [node])
            .unwrap_or_else(|| panic!("no junction at node {node}"))
    };
    let crossings_at = |node: i64| -> Vec<&roadgen_ir::Crossing> {
        let x = at(node).id;
        net.crossings
            .iter()
            .filter(|c| c.intersection == x)
            .collect()
    };
    let zebra = crossings_at(2);
    assert_eq!(zebra.len(), 1, "{zebra:?}");
    assert_eq!(zebra[0].kind, roadgen_ir::CrossingKind::Zebra);
    assert!(!zebra[0].foes.is_empty() && zebra[0].foes.iter().all(|f| f.ilane_yields));
    let signals = crossings_at(3);
    assert_eq!(signals.len(), 4);
    assert!(
        signals
            .iter()
            .all(|c| c.kind == roadgen_ir::CrossingKind::Signals)
    );
    if !common::sumo_present() {
        return;
    }
    common::write_format(&o, dir.path(), "street", "sumo");
    let net_file = dir.path().join("street.net.xml");
    // Both start on Main Street's south side walking east: one crosses at the zebra, at the end
    // of its first edge; the other 10 m before the junction, at the junction's west crossing.
    let walked = walked_edges(
        &net_file,
        r#"<routes>
<person id="zebra" depart="0"><walk from="20#0" to="-20#0" arrivalPos="50"/></person>
<person id="signals" depart="0" departPos="60"><walk from="20#1" to="-20#1" arrivalPos="30"/></person>
</routes>"#,
    );
    let zebra = crossing_over(&net_file, "20#0");
    assert!(walked["zebra"].contains(&zebra), "{walked:?}");
    assert!(walked["zebra"].contains("-20#0"), "{walked:?}");
    let west = crossing_over(&net_file, "20#1");
    assert!(walked["signals"].contains(&west), "{walked:?}");
    assert!(walked["signals"].contains("-20#1"), "{walked:?}");
}

/// A road pedestrians may walk that has no sidewalk gets verges they walk on, level with its
/// carriageway (closed to them); a living street's carriageway is theirs to share, a
/// `sidewalk=separate` road leaves them to its footway; a trunk road has verges too (OSM's default
/// access admits walkers there), a motorroad admits none.
#[test]
fn roads_without_sidewalks_get_verges_unless_shared_or_closed() {
    let dir = tempfile::tempdir().unwrap();
    let mut s = String::from("<osm version=\"0.6\">\n");
    for (id, x) in [
        (1, -200.0),
        (2, 0.0),
        (3, 200.0),
        (4, 400.0),
        (5, 600.0),
        (6, 800.0),
    ] {
        s += &osm_node(id, x, 0.0);
    }
    s += &osm_way(20, &[1, 2], &[("highway", "secondary")]);
    s += &osm_way(21, &[2, 3], &[("highway", "living_street")]);
    s += &osm_way(
        22,
        &[3, 4],
        &[("highway", "secondary"), ("sidewalk", "separate")],
    );
    s += &osm_way(23, &[4, 5], &[("highway", "trunk")]);
    s += &osm_way(24, &[5, 6], &[("highway", "trunk"), ("motorroad", "yes")]);
    s += "</osm>\n";
    let input = dir.path().join("verges.osm");
    std::fs::write(&input, s).unwrap();
    let options = BuildOptions {
        sidewalks: true,
        ..BuildOptions::default()
    };
    let o = build(&input, &options, &Silent).unwrap();
    let net = o.network();
    use LaneKind::{Traffic, Verge};
    assert_eq!(
        lanes_of(net, 20),
        vec![
            (true, 0, -4.0, 1.5, Verge),
            (true, 1, -1.63, 3.25, Traffic),
            (false, 1, 1.63, 3.25, Traffic),
            (false, 0, 4.0, 1.5, Verge),
        ]
    );
    assert_eq!(
        lanes_of(net, 23),
        vec![
            (true, 0, -7.75, 1.5, Verge),
            (true, 1, -5.25, 3.5, Traffic),
            (true, 2, -1.75, 3.5, Traffic),
            (false, 2, 1.75, 3.5, Traffic),
            (false, 1, 5.25, 3.5, Traffic),
            (false, 0, 7.75, 1.5, Verge),
        ]
    );
    for l in net
        .lanes
        .iter()
        .filter(|l| [20, 23].contains(&net.roads[l.road].way_id))
    {
        assert_eq!(
            l.allowed.contains(Mode::Pedestrian),
            l.kind == Verge,
            "{l:?}"
        );
    }
    for way in [21, 22, 24] {
        let lanes = lanes_of(net, way);
        assert!(lanes.iter().all(|l| l.4 == Traffic), "way {way}: {lanes:?}");
    }
    let walks = |way: i64| {
        net.lanes
            .iter()
            .filter(|l| net.roads[l.road].way_id == way)
            .any(|l| l.allowed.contains(Mode::Pedestrian))
    };
    assert!(walks(21) && walks(22) && walks(23) && !walks(24));
}

/// A T-junction of two residential streets with sidewalks (way 10 along x, way 11 north from
/// it) and a service road (12) drawn 9 m beside way 11, its dead end 2 m from way 10's axis: the
/// junction's north-east corner and way 10's north walkway reach over it. The build gives up way
/// 10's walkway on that side east of the junction (its left), keeps the others, and leaves no same-level overlap.
#[test]
fn a_walkway_under_a_road_mapped_past_the_corner_gives_way() {
    let mut s = String::from("<osm version=\"0.6\">\n");
    for (id, x, y) in [
        (1, -100.0, 0.0),
        (2, 0.0, 0.0),
        (3, 100.0, 0.0),
        (4, 0.0, 100.0),
        (5, 9.0, 100.0),
        (6, 9.0, 2.0),
    ] {
        s += &osm_node(id, x, y);
    }
    let street = [("highway", "residential"), ("sidewalk", "both")];
    s += &osm_way(10, &[1, 2, 3], &street);
    s += &osm_way(11, &[2, 4], &street);
    s += &osm_way(12, &[5, 6], &[("highway", "service")]);
    s += "</osm>\n";
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("corner.osm");
    std::fs::write(&input, s).unwrap();
    let options = BuildOptions {
        sidewalks: true,
        ..BuildOptions::default()
    };
    let o = build(&input, &options, &Silent).unwrap();
    let warnings = &o.summary().warnings;
    let made_room = warnings
        .get(roadgen::pipeline::MADE_ROOM)
        .unwrap_or_else(|| panic!("{warnings:?}"));
    assert_eq!(made_room.count, 1, "{made_room:?}");
    let net = o.network();
    let walkways = |from: i64, to: i64| {
        let r = net
            .roads
            .iter()
            .find(|r| (r.start_node, r.end_node) == (from, to));
        let a = &r.unwrap().attrs;
        (a.sidewalk_left > 0.0, a.sidewalk_right > 0.0)
    };
    // Way 10 east of the junction gives up its north (left) walkway; west of it and way 11 keep
    // both.
    assert_eq!(walkways(2, 3), (false, true));
    assert_eq!(walkways(1, 2), (true, true));
    assert_eq!(walkways(2, 4), (true, true));
    let q = &o.summary().network.quality;
    assert_eq!(
        (
            q.overlapping_links,
            q.overlapping_intersections,
            q.gis_overlapping_pairs
        ),
        (0, 0, 0),
        "{q:?}"
    );
    // The service road's last cut, which puts its Seg_Axis end back, is refused where the
    // rounding check cannot vouch for it (a spike there folds once written): a sliver of it
    // stays over the junction, under what a GIS check counts.
    assert!(
        q.max_foreign_overlap < roadgen::measure::GIS_OVERLAP,
        "{q:?}"
    );
}
