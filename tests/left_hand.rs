//! Left-hand traffic (issue 21). The fixtures `left-t` and `left-roundabout` lie in England, so
//! the country lookup puts them on the left with no option given. Each writer is checked against
//! what left-hand traffic needs: the lanes and turns of a T, and a roundabout that runs clockwise.
//! Rutland's Oakham clip is checked too (real data, flat: it has no DEM).

mod common;

use common::fixtures::named;
use common::{run_checker, shared_data, shared_tool};
use roadgen::{BuildOptions, Outcome, build, pipeline::Silent};
use roadgen_ir::{DrivingSide, Point2, Turn};
use std::path::{Path, PathBuf};

fn build_fixture(dir: &Path, name: &str) -> Outcome {
    let input = dir.join(format!("{name}.osm"));
    std::fs::write(&input, named(name)).unwrap();
    build(&input, &BuildOptions::default(), &Silent).unwrap()
}

/// Writes `o` in one format into `dir` as `NAME.*`; the first file written.
fn write(o: &Outcome, dir: &Path, name: &str, format: &str) -> PathBuf {
    common::write_format(o, dir, name, format).remove(0)
}

/// The total signed turning along a polyline (radians, counter-clockwise positive).
fn turning(points: &[Point2]) -> f64 {
    points
        .windows(3)
        .map(|w| roadgen::geometry::signed_angle(w[1] - w[0], w[2] - w[1]))
        .sum()
}

/// `<lane id="ID" ... shape="x,y x,y ...">` of a `.net.xml`: the points of lane `id`.
fn sumo_lane_shape(net: &str, id: &str) -> Vec<Point2> {
    let at = net
        .find(&format!("<lane id=\"{id}\""))
        .unwrap_or_else(|| panic!("no lane {id}"));
    let rest = &net[at..];
    let shape = &rest[rest.find("shape=\"").unwrap() + 7..];
    let shape = &shape[..shape.find('"').unwrap()];
    shape
        .split_whitespace()
        .map(|p| {
            let v: Vec<f64> = p.split(',').map(|c| c.parse().unwrap()).collect();
            Point2::new(v[0], v[1])
        })
        .collect()
}

/// The attributes of every `<connection .../>` between normal edges, as maps.
fn sumo_connections(net: &str) -> Vec<std::collections::BTreeMap<String, String>> {
    net.lines()
        .filter(|l| l.trim_start().starts_with("<connection ") && !l.contains("from=\":"))
        .map(|l| {
            l.split('"')
                .collect::<Vec<_>>()
                .chunks(2)
                .filter(|c| c.len() == 2)
                .map(|c| {
                    let key = c[0].trim().trim_start_matches("<connection").trim();
                    (key.trim_end_matches('=').to_owned(), c[1].to_owned())
                })
                .collect()
        })
        .collect()
}

fn mean_y(points: &[Point2]) -> f64 {
    points.iter().map(|p| p.y).sum::<f64>() / points.len() as f64
}

#[test]
fn the_country_puts_the_fixtures_on_the_left() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["left-t", "left-roundabout"] {
        let o = build_fixture(dir.path(), name);
        assert_eq!(o.network().driving_side, DrivingSide::Left);
        let why = o.summary().network.passes.driving_side.clone().unwrap();
        assert_eq!((why.from, why.country.as_deref()), ("country", Some("GB")));
    }
    // The same T in Andorra keeps right.
    let t = build_fixture(dir.path(), "t");
    assert_eq!(t.network().driving_side, DrivingSide::Right);
}

#[test]
fn a_left_hand_t_has_its_lanes_and_turns_mirrored() {
    let dir = tempfile::tempdir().unwrap();
    let o = build_fixture(dir.path(), "left-t");
    let n = o.network();
    // Forward lanes left of the axis, backward ones right of it; lane 0 at the kerb.
    for l in &n.lanes {
        assert_eq!(
            l.offset > 0.0,
            l.forward,
            "lane {} offset {}",
            l.id,
            l.offset
        );
        let outer = n
            .lanes
            .iter()
            .filter(|m| m.road == l.road && m.forward == l.forward)
            .all(|m| m.offset.abs() <= l.offset.abs() + 1e-9);
        assert_eq!(outer, l.index_from_kerb == 0, "lane {}", l.id);
    }
    // Left turns from the kerb lane into the kerb lane; right turns from the inner lane.
    for il in &n.ilanes {
        let (from, to) = (&n.lanes[il.from], &n.lanes[il.to]);
        let inner = |l: &roadgen_ir::Lane| {
            n.lanes
                .iter()
                .filter(|m| m.road == l.road && m.forward == l.forward)
                .count() as u8
                - 1
        };
        match il.turn {
            Turn::Left => assert_eq!((from.index_from_kerb, to.index_from_kerb), (0, 0)),
            Turn::Right => assert_eq!(
                (from.index_from_kerb, to.index_from_kerb),
                (inner(from), inner(to))
            ),
            _ => {}
        }
    }

    // SUMO: a `lefthand` net, its lanes in SUMO's order for it (index 0 at the left kerb).
    let net_file = write(&o, dir.path(), "left-t", "sumo");
    let net = std::fs::read_to_string(&net_file).unwrap();
    assert!(net.contains("lefthand=\"true\""));
    // Way 10 runs east from the junction: its forward edge drives on the north side, the
    // backward one (westbound) on the south side, kerb lanes outermost.
    let y = |id: &str| mean_y(&sumo_lane_shape(&net, id));
    let order = [y("10#0_0"), y("10#0_1"), y("-10#0_1"), y("-10#0_0")];
    assert!(order.windows(2).all(|w| w[0] > w[1]), "{order:?}");
    let connections = sumo_connections(&net);
    let lanes_of = |edge: &str| net.matches(&format!("<lane id=\"{edge}_")).count();
    for c in &connections {
        let from_lane: usize = c["fromLane"].parse().unwrap();
        match c["dir"].as_str() {
            "l" => assert_eq!(from_lane, 0, "{c:?}"),
            "r" => assert_eq!(from_lane, lanes_of(&c["from"]) - 1, "{c:?}"),
            _ => {}
        }
    }
    // From the east, the right turn into the side road crosses the oncoming traffic and
    // yields; from the west, the left turn into it is the main road's own.
    let state = |from: &str, dir: &str| {
        connections
            .iter()
            .find(|c| c["from"] == from && c["to"] == "11#0" && c["dir"] == dir)
            .map(|c| c["state"].clone())
            .unwrap_or_else(|| panic!("no {dir} turn from {from}"))
    };
    assert_eq!(state("-10#0", "r"), "m");
    assert_eq!(state("-12#0", "l"), "M");
    if let Some(checker) = shared_tool("check-sumo-net") {
        let r = run_checker(&checker, &[net_file.to_str().unwrap()]);
        assert_eq!(r["result"], "PASS", "{}", r["output"]);
    }

    // OpenDRIVE: every road `rule="LHT"`, forward lanes on the left (positive ids), each
    // connecting road's one lane a left lane; read back, linked lanes meet.
    let xodr_file = write(&o, dir.path(), "left-t", "opendrive");
    let xodr = std::fs::read_to_string(&xodr_file).unwrap();
    let roads: Vec<&str> = xodr.split("<road ").skip(1).collect();
    assert!(!roads.is_empty());
    for r in &roads {
        let head = &r[..r.find('>').unwrap()];
        assert!(head.contains("rule=\"LHT\""), "{head}");
        if !head.contains("junction=\"-1\"") {
            assert!(r.contains("<left>") && !r.contains("<right>"), "{head}");
            assert!(r.contains("<lane id=\"1\" type=\"driving\">"), "{head}");
        }
    }
    let f = common::xodr::measure(n, &xodr);
    assert!(f.link_gap <= 0.01 && f.link_step <= 0.01, "{f:?}");
    assert!(f.lane_borders <= 0.10, "{f:?}");
    if let Some(checker) = shared_tool("check-xodr") {
        let r = run_checker(
            &checker,
            &[
                xodr_file.to_str().unwrap(),
                "--max-gap",
                "0.01",
                "--strict-libopendrive",
            ],
        );
        assert_eq!(r["result"], "PASS", "{}", r["output"]);
    }
}

#[test]
fn a_left_hand_roundabout_runs_clockwise() {
    let dir = tempfile::tempdir().unwrap();
    let o = build_fixture(dir.path(), "left-roundabout");
    let n = o.network();
    let ring: Vec<_> = n
        .lanes
        .iter()
        .filter(|l| n.roads[l.road].attrs.roundabout)
        .collect();
    assert!(!ring.is_empty());
    for l in &ring {
        assert!(
            turning(&l.centre) < -0.1,
            "lane {} turns {}",
            l.id,
            turning(&l.centre)
        );
    }
    // Through each entry, the I_Lanes onto the ring turn left (towards the kerb).
    let entries = n
        .ilanes
        .iter()
        .filter(|il| {
            !n.roads[n.lanes[il.from].road].attrs.roundabout
                && n.roads[n.lanes[il.to].road].attrs.roundabout
        })
        .collect::<Vec<_>>();
    assert!(!entries.is_empty());
    for il in entries {
        assert!(turning(&il.centre) > 0.0, "I_Lane {} turns right", il.id);
    }
    let net_file = write(&o, dir.path(), "left-roundabout", "sumo");
    let net = std::fs::read_to_string(&net_file).unwrap();
    // The ring (way 1) in SUMO: its pieces' lanes turn clockwise too, and none runs backwards.
    let pieces = net.matches("<edge id=\"1#").count();
    assert!(
        pieces >= 4 && !net.contains("<edge id=\"-1#"),
        "{pieces} ring edges"
    );
    for k in 0..pieces {
        let shape = sumo_lane_shape(&net, &format!("1#{k}_0"));
        assert!(turning(&shape) < 0.0, "ring edge 1#{k}");
    }
    if let Some(checker) = shared_tool("check-sumo-net") {
        let r = run_checker(&checker, &[net_file.to_str().unwrap()]);
        assert_eq!(r["result"], "PASS", "{}", r["output"]);
    }
}

/// The left-hand T and roundabout as every writer writes them.
#[test]
fn left_hand_fixtures_are_pinned_in_every_writer() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["left-t", "left-roundabout"] {
        let o = build_fixture(dir.path(), name);
        for format in ["sumo", "opendrive", "geojson", "cityjson", "gltf"] {
            let file = write(&o, dir.path(), name, format);
            let text = if format == "gltf" {
                common::glb_json(&file)
            } else {
                std::fs::read_to_string(&file).unwrap()
            };
            insta::with_settings!({snapshot_path => "../snapshots", prepend_module_to_snapshot => false}, {
                insta::assert_snapshot!(format!("{format}_{name}"), text);
            });
        }
    }
}

/// Rutland's Oakham clip: England by the country lookup, its roundabouts (drawn clockwise in
/// OSM) clockwise in the lanes, and what SUMO, libOpenDRIVE, GEOS and the CityJSON checkers see
/// of it. (The whole county with 1000 trips: `scripts/check-left-hand.sh`.)
#[test]
fn oakham_drives_on_the_left() {
    let Some(clip) = shared_data("rutland/oakham-clip-2022-07-20.osm") else {
        return;
    };
    let o = build(&clip, &BuildOptions::default(), &Silent).unwrap();
    let n = o.network();
    assert_eq!(n.driving_side, DrivingSide::Left);
    let ring: Vec<f64> = n
        .lanes
        .iter()
        .filter(|l| n.roads[l.road].attrs.roundabout)
        .map(|l| turning(&l.centre))
        .collect();
    assert!(ring.len() >= 10, "{} ring lanes", ring.len());
    let anticlockwise = ring.iter().filter(|t| **t > 0.05).count();
    assert_eq!(anticlockwise, 0, "{ring:?}");
    let dir = tempfile::tempdir().unwrap();
    let q = &o.summary().network.quality;
    assert_eq!(
        (q.invalid_link_polygons, q.invalid_intersection_polygons),
        (0, 0),
        "{q:?}"
    );
    let file = |format| write(&o, dir.path(), "oakham", format);
    let checks: [(&str, PathBuf, &[&str]); 4] = [
        ("check-sumo-net", file("sumo"), &[]),
        (
            "check-xodr",
            file("opendrive"),
            &[
                "--libopendrive-only",
                "--strict-libopendrive",
                "--max-gap",
                "0.01",
            ],
        ),
        ("check-geojson", file("geojson"), &[]),
        ("check-cityjson", file("cityjson"), &[]),
    ];
    for (tool, path, args) in checks {
        let Some(checker) = shared_tool(tool) else {
            continue;
        };
        let mut all = vec![path.to_str().unwrap()];
        all.extend(args);
        let r = run_checker(&checker, &all);
        assert_eq!(r["result"], "PASS", "{tool}: {}", r["output"]);
    }
}
