//! Trams (issue 22), on the fixture `common::fixtures::trams`: rails in a street's innermost
//! lanes (`embedded_rails=tram`), a track of its own leaving the street at a junction, and a
//! level crossing with another street. The tram lanes are joined to each other through the
//! junctions and to nothing else; they conflict with the street traffic they cross; the tram
//! stop is on the track; sumo runs a tram along the line, stopping there, and back; every
//! writer's output is pinned.

mod common;

use roadgen::{BuildOptions, build, pipeline::Silent};
use roadgen_ir::{Mode, Modes, Network};

fn trams(dir: &std::path::Path) -> roadgen::Outcome {
    let input = dir.join("trams.osm");
    std::fs::write(&input, common::fixtures::trams()).unwrap();
    let options = BuildOptions {
        extra_classes: vec!["tram".into()],
        stops: true,
        ..BuildOptions::default()
    };
    build(&input, &options, &Silent).unwrap()
}

/// The lanes of way `way`'s roads: (forward, index from the kerb, what it admits).
fn lanes_of(net: &Network, way: i64) -> Vec<(bool, u8, Modes)> {
    let mut v: Vec<_> = net
        .lanes
        .iter()
        .filter(|l| net.roads[l.road].way_id == way)
        .map(|l| (l.forward, l.index_from_kerb, l.allowed))
        .collect();
    v.sort_by_key(|(f, k, _)| (!*f, *k));
    v
}

#[test]
fn tram_lanes_are_in_the_street_and_on_their_own_track_and_join_only_each_other() {
    let dir = tempfile::tempdir().unwrap();
    let o = trams(dir.path());
    let net = o.network();
    // Tram Street: one lane each way, open to the street's traffic and to trams.
    for (_, _, modes) in lanes_of(net, 30) {
        assert!(
            modes.contains(Mode::Tram) && modes.contains(Mode::Car),
            "{modes:?}"
        );
    }
    // The cross streets carry no rails; the track only trams, a lane each way (both).
    for way in [31, 33] {
        assert!(lanes_of(net, way).iter().all(|l| !l.2.contains(Mode::Tram)));
    }
    // The track, in two roads either side of the level crossing: a tram lane each way.
    let track = lanes_of(net, 32);
    assert_eq!(track.len(), 4, "{track:?}");
    assert!(track.iter().all(|l| l.2 == Modes::TRAM), "{track:?}");
    assert_eq!(track.iter().filter(|l| l.0).count(), 2);
    // Trams go on from the street onto the track and back, nowhere else; nobody else does.
    let way_of = |lane: roadgen_ir::LaneId| net.roads[net.lanes[lane].road].way_id;
    let mut tram_moves: Vec<(i64, i64)> = net
        .ilanes
        .iter()
        .filter(|il| il.allowed.contains(Mode::Tram))
        .map(|il| (way_of(il.from), way_of(il.to)))
        .collect();
    tram_moves.sort();
    tram_moves.dedup();
    assert_eq!(tram_moves, [(30, 32), (32, 30), (32, 32)]);
    for il in &net.ilanes {
        let ways = (way_of(il.from), way_of(il.to));
        if ways.0 == 32 || ways.1 == 32 {
            assert_eq!(il.allowed, Modes::TRAM, "{ways:?}");
        }
    }
    // At the level crossing the trams' I_Lanes conflict with the street's.
    let crossing = net
        .ilanes
        .iter()
        .filter(|il| way_of(il.from) == 32 && way_of(il.to) == 32)
        .map(|il| il.id)
        .collect::<Vec<_>>();
    assert_eq!(crossing.len(), 2);
    let street_foes = net
        .conflicts
        .iter()
        .filter(|c| {
            let (a, b) = (c.a, c.b);
            (crossing.contains(&a) && way_of(net.ilanes[b].from) == 33)
                || (crossing.contains(&b) && way_of(net.ilanes[a].from) == 33)
        })
        .count();
    assert!(street_foes >= 4, "{street_foes}");
    // The tram stop stands on the track's eastbound lane, 40 m long round its node.
    assert_eq!(net.stops.len(), 1);
    let stop = &net.stops[0];
    let lane = &net.lanes[stop.lane.index()];
    assert_eq!((stop.node, stop.name.as_deref()), (9, Some("Depot")));
    assert!(lane.forward && lane.allowed == Modes::TRAM, "{lane:?}");
    assert!((stop.end - stop.start - 40.0).abs() < 1e-9);
}

/// sumo drives a tram from the west end of Tram Street along the track to its end and back.
#[test]
fn sumo_runs_a_tram_along_the_line_and_back() {
    if !common::sumo_present() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let o = trams(dir.path());
    common::write_format(&o, dir.path(), "trams", "sumo");
    let net_file = dir.path().join("trams.net.xml");
    let net = std::fs::read_to_string(&net_file).unwrap();
    // The track's lanes admit trams alone, the street's trams with the rest.
    assert_eq!(
        common::attr(common::line_with(&net, "<lane id=\"32#0_0\""), "allow"),
        Some("tram")
    );
    let street = common::line_with(&net, "<lane id=\"30#0_0\"");
    assert!(
        !common::attr(street, "disallow").unwrap().contains("tram"),
        "{street}"
    );
    let [trips]: [String; 1] = common::run_sumo(
        dir.path(),
        &net_file,
        r#"<routes>
<vType id="tram" vClass="tram"/>
<vehicle id="out" type="tram" depart="0"><route edges="30#0 32#0 32#1"/><stop busStop="stop_9" duration="20"/></vehicle>
<vehicle id="back" type="tram" depart="0"><route edges="-32#1 -32#0 -30#0"/></vehicle>
</routes>"#,
        &[&dir.path().join("trams.add.xml")],
        &["--tripinfo-output"],
    )
    .try_into()
    .unwrap();
    for id in ["out", "back"] {
        let line = trips
            .lines()
            .find(|l| l.contains(&format!("<tripinfo id=\"{id}\"")))
            .unwrap_or_else(|| panic!("tram {id} did not arrive: {trips}"));
        let length: f64 = common::attr(line, "routeLength").unwrap().parse().unwrap();
        assert!(length > 550.0, "{line}");
        // The tram out stops 20 s at the stop; the one back passes it.
        let stopped: f64 = common::attr(line, "stopTime").unwrap().parse().unwrap();
        assert_eq!(stopped > 0.0, id == "out", "{line}");
    }
}

/// The trams fixture as every writer writes it.
#[test]
fn the_trams_are_pinned_in_every_writer() {
    let dir = tempfile::tempdir().unwrap();
    let o = trams(dir.path());
    let files: Vec<std::path::PathBuf> = ["sumo", "opendrive", "geojson", "cityjson", "gltf"]
        .iter()
        .flat_map(|format| common::write_format(&o, dir.path(), "trams", format))
        .collect();
    for file in &files {
        let extension = &file.file_name().unwrap().to_str().unwrap()["trams.".len()..];
        let text = if extension == "glb" {
            common::glb_json(file)
        } else {
            std::fs::read_to_string(file).unwrap()
        };
        if extension == "xodr" {
            // The track's lanes are OpenDRIVE's tram lanes.
            assert!(text.contains("type=\"tram\""));
        }
        let name = format!("trams_{}", extension.replace('.', "_"));
        insta::with_settings!({snapshot_path => "../snapshots", prepend_module_to_snapshot => false}, {
            insta::assert_snapshot!(name, text);
        });
    }
}

/// On a flat terrain the rails go on through both junctions the line crosses (nodes of their
/// own, beside the junction's surface), and they stay off the ground sheet: check-gltf finds it
/// closed (no hole edges, no non-manifold edge) with the rails drawn.
#[test]
fn rails_cross_the_junctions_over_a_closed_ground() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("trams.osm");
    std::fs::write(&input, common::fixtures::trams()).unwrap();
    let options = BuildOptions {
        extra_classes: vec!["tram".into()],
        flat_outside: Some(0.0),
        ..BuildOptions::default()
    };
    let o = build(&input, &options, &Silent).unwrap();
    let scene = o.network().scene.as_ref().unwrap();
    let crossed = scene
        .intersections
        .iter()
        .filter(|parts| {
            parts
                .iter()
                .any(|p| p.kind == roadgen_ir::PartKind::Rail && !p.mesh.is_empty())
        })
        .count();
    assert_eq!(crossed, 2);
    let glb = common::write_format(&o, dir.path(), "trams", "gltf");
    let Some(checker) = common::shared_tool("check-gltf") else {
        return;
    };
    let r = common::run_checker(&checker, &[glb[0].to_str().unwrap(), "--ground"]);
    let text = &r["output"];
    assert!(text.contains("validator_result: PASS"), "{text}");
    assert!(text.contains("hole_edges: 0 in 0 holes"), "{text}");
    assert!(text.contains("nonmanifold_edges: 0"), "{text}");
}
