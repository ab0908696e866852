//! Cycle lanes (issue 22, `--cycleways`): mapped `cycleway=lane` lanes between the carriageway and
//! the sidewalk, for bicycles only, joined through junctions by I_Lanes into the cycle lanes
//! beyond (or the carriageway where the road on has none); sumo rides a bicycle along them.

mod common;

use roadgen::write::{OUTPUTS, OutputOptions, write_outputs};
use roadgen::{BuildOptions, build, pipeline::Silent};
use roadgen_ir::{LaneKind, Mode, Modes};

fn street(dir: &std::path::Path) -> roadgen::Outcome {
    let input = dir.join("street.osm");
    std::fs::write(&input, common::fixtures::street()).unwrap();
    let options = BuildOptions {
        sidewalks: true,
        cycleways: true,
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
    let sumo = common::sumo_binary("sumo");
    if common::shared_tool("check-sumo-net").is_none() || !sumo.exists() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let o = street(dir.path());
    let formats: Vec<_> = OUTPUTS.iter().filter(|f| f.name == "sumo").collect();
    write_outputs(
        dir.path(),
        "street",
        &formats,
        &o,
        &OutputOptions::default(),
    )
    .unwrap();
    let net_file = dir.path().join("street.net.xml");
    let routes = dir.path().join("ride.rou.xml");
    std::fs::write(
        &routes,
        r#"<routes>
<vType id="bike" vClass="bicycle"/>
<vehicle id="bike" type="bike" depart="0"><route edges="20#0 20#1 21#0"/></vehicle>
<vehicle id="car" depart="0"><route edges="20#0 20#1 21#0"/></vehicle>
</routes>"#,
    )
    .unwrap();
    let fcd = dir.path().join("fcd.xml");
    let out = std::process::Command::new(&sumo)
        .args(["-n", net_file.to_str().unwrap(), "-r"])
        .arg(&routes)
        .arg("--fcd-output")
        .arg(&fcd)
        .args(["--end", "300", "--no-step-log"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{out:?}");
    let text = std::fs::read_to_string(&fcd).unwrap();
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
