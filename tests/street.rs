//! The street fixture (issue 22) with every mode on it: sidewalks, a zebra, a signalised junction
//! with crossings (`tests/sidewalks.rs` walks them), cycle lanes (`--cycleways`: mapped
//! `cycleway=lane` lanes between the carriageway and the sidewalk, for bicycles only, joined
//! through junctions by I_Lanes into the cycle lanes beyond, or the carriageway where the road on
//! has none) and a bus stop (`--stops`: on the kerb lane buses may use). sumo rides a bicycle
//! along the cycle lanes and stops a bus at the stop; every writer's output is pinned.

mod common;

use roadgen::{BuildOptions, build, pipeline::Silent};
use roadgen_ir::{LaneKind, Mode, Modes};

/// The street built with sidewalks, cycle lanes and stops, its file in `dir`.
fn street(dir: &std::path::Path) -> roadgen::Outcome {
    let input = dir.join("street.osm");
    std::fs::write(&input, common::fixtures::street()).unwrap();
    let options = BuildOptions {
        sidewalks: true,
        cycleways: roadgen::options::Cycleways::Mapped,
        stops: true,
        ..BuildOptions::default()
    };
    build(&input, &options, &Silent).unwrap()
}

#[test]
fn cycle_lanes_sit_inside_the_sidewalks_and_run_on_through_junctions() {
    let dir = tempfile::tempdir().unwrap();
    let o = street(dir.path());
    let net = o.network();
    let bike = Modes::of(Mode::Bicycle);
    // Main Street: per direction, the sidewalk, then a 1.5 m cycle lane, then the lane for
    // motor traffic (which bicycles may still use).
    for r in net
        .roads
        .iter()
        .filter(|r| r.way_id == 20 || r.way_id == 21)
    {
        for forward in [true, false] {
            let mut lanes: Vec<_> = net
                .lanes
                .iter()
                .filter(|l| l.road == r.id && l.forward == forward)
                .collect();
            lanes.sort_by_key(|l| l.index_from_kerb);
            let kinds: Vec<_> = lanes.iter().map(|l| l.kind).collect();
            assert_eq!(
                kinds,
                [LaneKind::Sidewalk, LaneKind::CycleLane, LaneKind::Traffic]
            );
            assert_eq!(lanes[1].allowed, bike);
            assert!((lanes[1].width - 1.5).abs() < 1e-9);
            assert!(
                lanes[2].allowed.contains(Mode::Bicycle) && lanes[2].allowed.contains(Mode::Car)
            );
            // In the road's cross-section, the cycle lane lies between the other two.
            let side = |off: f64| off.abs();
            assert!(side(lanes[0].offset) > side(lanes[1].offset));
            assert!(side(lanes[1].offset) > side(lanes[2].offset));
        }
    }
    // The cross street has none.
    assert!(
        net.lanes
            .iter()
            .filter(|l| net.roads[l.road].way_id == 22)
            .all(|l| !l.kind.is_cycleway())
    );
    // At the signalised junction, the eastbound cycle lane goes straight on into the cycle lane
    // beyond, and turns into the cross street's carriageway; bicycles only on each.
    let lane_of = |way: i64, forward: bool, kind: LaneKind| {
        net.lanes
            .iter()
            .find(|l| {
                net.roads[l.road].way_id == way
                    && l.forward == forward
                    && l.kind == kind
                    && (way != 20 || net.roads[l.road].end_node == 3)
            })
            .unwrap()
            .id
    };
    let east_in = lane_of(20, true, LaneKind::CycleLane);
    let from_it: Vec<_> = net.ilanes.iter().filter(|il| il.from == east_in).collect();
    assert!(from_it.iter().all(|il| il.allowed == bike), "{from_it:?}");
    assert!(
        from_it
            .iter()
            .any(|il| il.to == lane_of(21, true, LaneKind::CycleLane))
    );
    assert!(
        from_it
            .iter()
            .any(|il| il.to == lane_of(22, true, LaneKind::Traffic))
    );
    // Cars never enter a cycle lane.
    assert!(
        net.ilanes
            .iter()
            .all(|il| { !net.lanes[il.to].kind.is_cycleway() || il.allowed == bike })
    );
}

/// sumo rides a bicycle east along Main Street's cycle lanes, through the zebra's junction and
/// the signalised one, and a car beside it on the carriageway.
#[test]
fn sumo_rides_the_cycle_lanes() {
    if !common::sumo_present() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let o = street(dir.path());
    common::write_format(&o, dir.path(), "street", "sumo");
    let net_file = dir.path().join("street.net.xml");
    let [text]: [String; 1] = common::run_sumo(
        dir.path(),
        &net_file,
        r#"<routes>
<vType id="bike" vClass="bicycle"/>
<vehicle id="bike" type="bike" depart="0"><route edges="20#0 20#1 21#0"/></vehicle>
<vehicle id="car" depart="0"><route edges="20#0 20#1 21#0"/></vehicle>
</routes>"#,
        &[],
        &["--fcd-output"],
    )
    .try_into()
    .unwrap();
    let lanes = |id: &str| -> std::collections::BTreeSet<String> {
        text.lines()
            .filter(|l| l.trim_start().starts_with(&format!("<vehicle id=\"{id}\"")))
            .filter_map(|l| common::attr(l, "lane").map(str::to_owned))
            .filter(|l| !l.starts_with(':'))
            .collect()
    };
    let want = |lane: &str| ["20#0", "20#1", "21#0"].map(|e| format!("{e}_{lane}"));
    assert_eq!(lanes("bike"), want("1").into_iter().collect(), "{text}");
    assert_eq!(lanes("car"), want("2").into_iter().collect());
}

/// The bus stop mapped on Main Street east of the junction stands on the eastbound kerb lane
/// buses may use (not the cycle lane), 20 m long round the stop; sumo stops a bus there.
#[test]
fn the_bus_stop_is_on_the_kerb_lane_and_a_bus_stops_at_it() {
    let dir = tempfile::tempdir().unwrap();
    let o = street(dir.path());
    let net = o.network();
    assert_eq!(net.stops.len(), 1);
    let s = &net.stops[0];
    assert_eq!((s.node, s.name.as_deref()), (4, Some("Market")));
    let lane = &net.lanes[s.lane.index()];
    assert_eq!(net.roads[lane.road].way_id, 21);
    assert!(lane.forward && lane.kind == LaneKind::Traffic && lane.allowed.contains(Mode::Bus));
    assert!((s.end - s.start - 20.0).abs() < 1e-9);
    // Node 4 lies 60 m east of the junction's node, which the Intersection cuts back.
    let stop_centre = roadgen::geometry::polyline::point_at(&lane.centre, (s.start + s.end) / 2.0);
    let node = o
        .graph()
        .nodes
        .iter()
        .find(|n| n.source_id == 3)
        .unwrap()
        .pos;
    assert!(
        (stop_centre.x - node.x - 60.0).abs() < 0.5,
        "{stop_centre:?} {node:?}"
    );
    if !common::sumo_present() {
        return;
    }
    common::write_format(&o, dir.path(), "street", "sumo");
    let [stops]: [String; 1] = common::run_sumo(
        dir.path(),
        &dir.path().join("street.net.xml"),
        r#"<routes>
<vType id="bus" vClass="bus"/>
<vehicle id="bus" type="bus" depart="0"><route edges="20#0 20#1 21#0"/><stop busStop="stop_4" duration="20"/></vehicle>
</routes>"#,
        &[&dir.path().join("street.add.xml")],
        &["--stop-output"],
    )
    .try_into()
    .unwrap();
    let line = stops
        .lines()
        .find(|l| l.contains("<stopinfo "))
        .unwrap_or_else(|| panic!("the bus did not stop: {stops}"));
    assert_eq!(common::attr(line, "busStop"), Some("stop_4"), "{line}");
}

/// The street as every writer writes it (sidewalks, crossings, cycle lanes, the bus stop).
#[test]
fn the_street_is_pinned_in_every_writer() {
    let dir = tempfile::tempdir().unwrap();
    let o = street(dir.path());
    let files: Vec<std::path::PathBuf> = ["sumo", "opendrive", "geojson", "cityjson", "gltf"]
        .iter()
        .flat_map(|format| common::write_format(&o, dir.path(), "street", format))
        .collect();
    // The SUMO net and its bus stops, the .xodr, .geojson, .city.json and the .glb.
    assert_eq!(files.len(), 6, "{files:?}");
    for file in &files {
        let extension = &file.file_name().unwrap().to_str().unwrap()["street.".len()..];
        let text = if extension == "glb" {
            common::glb_json(file)
        } else {
            std::fs::read_to_string(file).unwrap()
        };
        let name = format!("street_{}", extension.replace('.', "_"));
        insta::with_settings!({snapshot_path => "../snapshots", prepend_module_to_snapshot => false}, {
            insta::assert_snapshot!(name, text);
        });
    }
}

/// On a terrain (flat here) the sidewalks and the walking areas joining them stand a kerb above
/// the carriageway in the ground sheet, and the kerbs' faces close it: the Khronos validator and
/// the ground check read one watertight sheet, and cjval reads the kerbs and sidewalks as
/// auxiliary traffic areas.
#[test]
fn the_kerbs_step_the_ground_sheet_up_and_keep_it_closed() {
    use roadgen_ir::{KERB_HEIGHT, Paving};
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("street.osm");
    std::fs::write(&input, common::fixtures::street()).unwrap();
    let options = BuildOptions {
        sidewalks: true,
        cycleways: roadgen::options::Cycleways::Mapped,
        flat_outside: Some(0.0),
        ..BuildOptions::default()
    };
    let o = build(&input, &options, &Silent).unwrap();
    let net = o.network();
    let g = net.ground_mesh.as_ref().unwrap();
    let count = |p: Paving| g.pavings.iter().filter(|q| **q == p).count();
    assert!(count(Paving::Raised) > 0 && count(Paving::Kerb) > 0);
    // Every raised triangle is a kerb up, every kerb face spans both heights.
    for (t, p) in g.triangles.iter().zip(&g.pavings) {
        let z = t.map(|i| g.positions[i as usize][2]);
        match p {
            Paving::Raised => assert!(z.iter().any(|h| (h - KERB_HEIGHT).abs() < 1e-9), "{z:?}"),
            Paving::Kerb => {
                assert!(z.contains(&0.0) && z.iter().any(|h| (h - KERB_HEIGHT).abs() < 1e-9))
            }
            Paving::Flush => {}
        }
    }
    // The kerb ramps down only where a sidewalk ends with no kerb to go on: at the four dead ends
    // of the fixture's streets, one vertex per sidewalk.
    let mut ramps: Vec<u32> = g
        .triangles
        .iter()
        .zip(&g.pavings)
        .filter(|(_, p)| **p == Paving::Raised)
        .flat_map(|(t, _)| *t)
        .filter(|&i| g.positions[i as usize][2] == 0.0)
        .collect();
    ramps.sort_unstable();
    ramps.dedup();
    assert_eq!(ramps.len(), 8, "{ramps:?}");
    let (worst, off, _) = common::surface_height_errors(net);
    assert_eq!(
        off, 0,
        "road triangles off their surface by up to {worst} m"
    );
    // Both sides of Main Street and the side streets, and the four corners of the signalised
    // junction, are raised.
    assert!(net.links.iter().filter(|l| !l.raised.is_empty()).count() >= 8);
    assert!(
        net.intersections
            .iter()
            .map(|i| i.raised.len())
            .sum::<usize>()
            >= 4
    );
    let files: Vec<_> = ["gltf", "cityjson"]
        .iter()
        .flat_map(|f| common::write_format(&o, dir.path(), "street", f))
        .collect();
    let Some(checker) = common::shared_tool("check-gltf") else {
        return;
    };
    let r = common::run_checker(&checker, &[files[0].to_str().unwrap(), "--ground"]);
    let text = &r["output"];
    assert!(text.contains("validator_result: PASS"), "{text}");
    // The sheet is closed. (Its degenerate count is not read: gltf_ground.py takes the
    // triangles' corners from the unmerged positions by their merged numbers, which reads the
    // wrong points once a road node has vertices the terrain node lacks, as the kerb tops are;
    // the same count on the triangles' own float32 corners is 0 here.)
    assert!(text.contains("hole_edges: 0 in 0 holes"), "{text}");
    assert!(text.contains("nonmanifold_edges: 0"), "{text}");
    assert_eq!(common::ground_degenerate_f32(net), 0);
    assert!(
        text.contains("kerb "),
        "the kerbs are in the ground sheet: {text}"
    );
    let Some(checker) = common::shared_tool("check-cityjson") else {
        return;
    };
    let r = common::run_checker(&checker, &[files[1].to_str().unwrap()]);
    assert!(r["output"].contains("result: PASS"), "{}", r["output"]);
    let city = std::fs::read_to_string(&files[1]).unwrap();
    for function in ["\"sidewalk\"", "\"kerb\"", "\"walking area\""] {
        assert!(city.contains(function), "no {function} in the CityJSON");
    }
}
