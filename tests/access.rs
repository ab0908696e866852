//! Access and vehicle classes (issue 21): who may use each lane, from OSM's access tags and bus
//! lanes, in the IR and in every writer's terms.

mod common;

use common::{osm_node, osm_way};
use roadgen::write::{OUTPUTS, OutputOptions, write_outputs};
use roadgen::{BuildOptions, Outcome, build, pipeline::Silent};
use roadgen_ir::{Mode, Modes};
use std::path::Path;

/// A crossing at node 1: from the west a one-way primary with a bus lane at the kerb (way 10),
/// on to the east a plain primary (way 12), north a busway (way 11), south a street closed to
/// motor vehicles (way 13). At the east end (node 2) a one-way street cyclists may ride both
/// ways (way 14) and a plain one north (way 15).
fn fixture() -> String {
    let mut s = String::from("<osm version=\"0.6\">\n");
    for (id, x, y) in [
        (1, 0.0, 0.0),
        (2, 120.0, 0.0),
        (3, 0.0, 100.0),
        (4, -100.0, 0.0),
        (5, 0.0, -100.0),
        (6, 220.0, 0.0),
        (7, 120.0, 100.0),
    ] {
        s += &osm_node(id, x, y);
    }
    s += &osm_way(
        10,
        &[4, 1],
        &[
            ("highway", "primary"),
            ("oneway", "yes"),
            ("lanes", "2"),
            ("bus:lanes", "|designated"),
        ],
    );
    s += &osm_way(11, &[1, 3], &[("highway", "busway")]);
    s += &osm_way(12, &[1, 2], &[("highway", "primary")]);
    s += &osm_way(
        13,
        &[1, 5],
        &[("highway", "residential"), ("motor_vehicle", "no")],
    );
    s += &osm_way(
        14,
        &[2, 6],
        &[
            ("highway", "residential"),
            ("oneway", "yes"),
            ("oneway:bicycle", "no"),
        ],
    );
    s += &osm_way(15, &[2, 7], &[("highway", "residential")]);
    s + "</osm>\n"
}

fn build_at(dir: &Path, text: &str) -> Outcome {
    let input = dir.join("access.osm");
    std::fs::write(&input, text).unwrap();
    build(&input, &BuildOptions::default(), &Silent).unwrap()
}

fn bus() -> Modes {
    Modes::of(Mode::Bus).with(Mode::Emergency, true)
}

fn soft() -> Modes {
    Modes::of(Mode::Bicycle).with(Mode::Pedestrian, true)
}

/// Each way's lanes (forward first, from the kerb) with whom they admit.
fn lanes_of(o: &Outcome, way: i64) -> Vec<(bool, Modes)> {
    let n = o.network();
    let mut v: Vec<_> = n
        .lanes
        .iter()
        .filter(|l| n.roads[l.road].way_id == way)
        .map(|l| (!l.forward, l.index_from_kerb, l.allowed))
        .collect();
    v.sort_by_key(|(b, k, _)| (*b, *k));
    v.into_iter().map(|(b, _, m)| (!b, m)).collect()
}

#[test]
fn lanes_admit_whom_the_tags_say_in_every_writer() {
    let dir = tempfile::tempdir().unwrap();
    let o = build_at(dir.path(), &fixture());
    assert_eq!(lanes_of(&o, 10), [(true, bus()), (true, Modes::ALL)]);
    assert_eq!(lanes_of(&o, 11), [(true, bus()), (false, bus())]);
    assert_eq!(lanes_of(&o, 13), [(true, soft()), (false, soft())]);
    assert_eq!(
        lanes_of(&o, 14),
        [(true, Modes::ALL), (false, Modes::of(Mode::Bicycle))]
    );
    // I_Lanes admit what both their lanes admit: no car enters the busway or way 13, the bus
    // lane goes on at the kerb of way 12, and nothing joins the bus lane to way 13.
    let n = o.network();
    let way = |l: roadgen_ir::LaneId| n.roads[n.lanes[l].road].way_id;
    for il in &n.ilanes {
        let (f, t) = (way(il.from), way(il.to));
        assert_eq!(
            il.allowed,
            n.lanes[il.from]
                .allowed
                .intersection(n.lanes[il.to].allowed)
        );
        if t == 11 || f == 11 {
            assert!(!il.allowed.contains(Mode::Car), "{f} -> {t}");
        }
        if t == 13 || f == 13 {
            assert_eq!(il.allowed.intersection(soft()), il.allowed, "{f} -> {t}");
        }
    }
    let from_bus_lane: Vec<_> = n
        .ilanes
        .iter()
        .filter(|il| way(il.from) == 10 && n.lanes[il.from].allowed == bus())
        .map(|il| (way(il.to), n.lanes[il.to].index_from_kerb, il.allowed))
        .collect();
    assert!(from_bus_lane.contains(&(12, 0, bus())), "{from_bus_lane:?}");
    assert!(from_bus_lane.iter().all(|(w, _, _)| *w != 13));
    // Cars from way 10 still reach way 12 and turn nowhere else.
    let car_moves: std::collections::BTreeSet<_> = n
        .ilanes
        .iter()
        .filter(|il| way(il.from) == 10 && il.allowed.contains(Mode::Car))
        .map(|il| way(il.to))
        .collect();
    assert_eq!(car_moves, [12].into());

    // The .glb's markings: the line beside the bus lane is solid, not broken as it is between
    // two general lanes (the same road without its bus lane has the broken one).
    let marking_area = |o: &Outcome| -> f64 {
        let n = o.network();
        let road = n.roads.iter().find(|r| r.way_id == 10).unwrap().id.index();
        let scene = n.scene.as_ref().expect("the surfaces stage's scene");
        scene.roads[road]
            .iter()
            .filter(|p| p.kind == roadgen_ir::PartKind::Marking)
            .flat_map(|p| p.mesh.triangles.iter().map(move |t| (p, t)))
            .map(|(p, t)| {
                let [a, b, c] = t.map(|i| p.mesh.positions[i as usize]);
                let (u, v) = ([b[0] - a[0], b[1] - a[1]], [c[0] - a[0], c[1] - a[1]]);
                ((u[0] * v[1] - u[1] * v[0]) / 2.0).abs()
            })
            .sum()
    };
    let plain = build_at(
        dir.path(),
        &fixture().replace("<tag k=\"bus:lanes\" v=\"|designated\"/>", ""),
    );
    assert_eq!(
        lanes_of(&plain, 10),
        [(true, Modes::ALL), (true, Modes::ALL)]
    );
    let (with_bus, without) = (marking_area(&o), marking_area(&plain));
    assert!(with_bus > without * 1.2, "{with_bus} against {without} m²");

    let formats: Vec<_> = OUTPUTS
        .iter()
        .filter(|f| ["sumo", "opendrive", "geojson", "cityjson"].contains(&f.name))
        .collect();
    write_outputs(dir.path(), "out", &formats, &o, &OutputOptions::default()).unwrap();

    // SUMO: allow / disallow per lane, in SUMO's vehicle classes.
    let net = std::fs::read_to_string(dir.path().join("out.net.xml")).unwrap();
    let lane_attr = |id: &str, key: &str| -> Option<String> {
        let line = net
            .lines()
            .find(|l| l.contains(&format!("<lane id=\"{id}\"")))
            .unwrap_or_else(|| {
                let ids: Vec<_> = net
                    .lines()
                    .filter(|l| l.contains("<lane id=\"") && !l.contains("id=\":"))
                    .collect();
                panic!("lane {id} not in {ids:#?}")
            });
        line.split(&format!(" {key}=\""))
            .nth(1)
            .map(|v| v.split('"').next().unwrap().to_owned())
    };
    assert_eq!(
        lane_attr("10#0_0", "allow").as_deref(),
        Some("emergency authority army vip bus coach")
    );
    assert!(lane_attr("10#0_1", "disallow").unwrap().starts_with("tram"));
    assert!(lane_attr("11#0_0", "allow").unwrap().ends_with("bus coach"));
    assert_eq!(
        lane_attr("13#0_0", "allow").as_deref(),
        Some("pedestrian bicycle")
    );
    assert_eq!(lane_attr("-14#0_0", "allow").as_deref(), Some("bicycle"));
    assert!(lane_attr("14#0_0", "disallow").is_some());

    // OpenDRIVE: lane types and access rules.
    let xodr = std::fs::read_to_string(dir.path().join("out.xodr")).unwrap();
    let road_of_way = |w: i64| -> String {
        let id = n.roads.iter().find(|r| r.way_id == w).unwrap().id.index();
        xodr.split("<road ")
            .find(|r| r.starts_with(&format!("id=\"{id}\"")) && r.contains("junction=\"-1\""))
            .unwrap()
            .to_owned()
    };
    let r10 = road_of_way(10);
    assert!(r10.contains("type=\"bus\""), "a bus lane on way 10");
    assert!(r10.contains("type=\"driving\""));
    assert!(r10.contains("<access sOffset=\"0\" rule=\"allow\" restriction=\"bus\"/>"));
    assert!(road_of_way(11).matches("type=\"bus\"").count() >= 2);
    assert!(road_of_way(13).matches("type=\"biking\"").count() >= 2);
    assert!(road_of_way(14).contains("type=\"biking\""));
    assert!(road_of_way(14).contains("type=\"driving\""));

    // GeoJSON and CityJSON say who may use each lane.
    let geojson: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("out.geojson")).unwrap())
            .unwrap();
    let bus_lanes = geojson["features"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|f| {
            f["properties"]["layer"] == "lanes"
                && f["properties"]["allowed"] == serde_json::json!(["bus", "emergency"])
        })
        .count();
    assert_eq!(bus_lanes, 3, "way 10's bus lane and the busway's two");
    let city = std::fs::read_to_string(dir.path().join("out.city.json")).unwrap();
    assert!(city.contains("\"lane_access\""));

    common::assert_checkers_pass(
        Some(&dir.path().join("out.net.xml")),
        Some(&dir.path().join("out.xodr")),
    );
}
