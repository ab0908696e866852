//! Turn restrictions (issue 21): OSM `type=restriction` relations, read by both OSM readers,
//! forbid their movements in every writer; those that cannot be applied are counted and named.

mod common;

use common::{osm_node, osm_way, run_checker, shared_tool};
use roadgen::write::{OUTPUTS, OutputOptions, write_outputs};
use roadgen::{BuildOptions, Outcome, build, pipeline::Silent};
use roadgen_ir::{Mode, Modes};
use std::collections::BTreeSet;
use std::path::Path;

fn relation(id: i64, tags: &[(&str, &str)], members: &[(&str, i64, &str)]) -> String {
    let mut s = format!("<relation id=\"{id}\">");
    for (kind, r, role) in members {
        s += &format!("<member type=\"{kind}\" ref=\"{r}\" role=\"{role}\"/>");
    }
    for (k, v) in tags {
        s += &format!("<tag k=\"{k}\" v=\"{v}\"/>");
    }
    s + "</relation>\n"
}

/// A crossing of two junctions 5 m apart, joined into one (`--junction-join`): node 1 with the
/// west (way 12) and north (way 11) legs, node 5 with the east (way 10) and south (way 13) legs,
/// way 20 between them. West of the west leg's end, way 14 goes on.
fn fixture() -> String {
    let mut s = String::from("<osm version=\"0.6\">\n");
    for (id, x, y) in [
        (1, 0.0, 0.0),
        (5, 5.0, 0.0),
        (2, 80.0, 0.0),
        (3, 0.0, 80.0),
        (4, -80.0, 0.0),
        (6, 5.0, -80.0),
        (7, -160.0, 0.0),
    ] {
        s += &osm_node(id, x, y);
    }
    let primary = [("highway", "primary")];
    let residential = [("highway", "residential")];
    s += &osm_way(10, &[5, 2], &primary);
    s += &osm_way(11, &[1, 3], &residential);
    s += &osm_way(12, &[1, 4], &primary);
    s += &osm_way(13, &[5, 6], &residential);
    s += &osm_way(14, &[4, 7], &primary);
    s += &osm_way(20, &[1, 5], &primary);
    let no = |v| [("type", "restriction"), ("restriction", v)];
    // From the west, no left turn north.
    s += &relation(
        101,
        &no("no_left_turn"),
        &[("way", 12, "from"), ("node", 1, "via"), ("way", 11, "to")],
    );
    // From the south, straight on only (north, across the joined junction's inner way).
    s += &relation(
        102,
        &no("only_straight_on"),
        &[("way", 13, "from"), ("way", 20, "via"), ("way", 11, "to")],
    );
    // From the east, no right turn north, except for buses: it holds for cars, buses may.
    s += &relation(
        103,
        &[
            ("type", "restriction"),
            ("restriction", "no_right_turn"),
            ("except", "bus"),
        ],
        &[("way", 10, "from"), ("node", 5, "via"), ("way", 11, "to")],
    );
    // From the east, no left turn south, except for cars (and taxis, which are cars): it holds
    // for buses and lorries.
    s += &relation(
        104,
        &[
            ("type", "restriction"),
            ("restriction", "no_left_turn"),
            ("except", "motorcar"),
        ],
        &[("way", 10, "from"), ("node", 5, "via"), ("way", 13, "to")],
    );
    // A U-turn ban from the north back north through the west leg and way 14's junction: its via
    // way runs from one junction to another, and the north leg is not the only way into it
    // there: a SUMO junction cannot tell the traffic from the north apart; skipped and named.
    s += &relation(
        105,
        &no("no_u_turn"),
        &[("way", 11, "from"), ("way", 12, "via"), ("way", 14, "to")],
    );
    // Lorries only, straight on into the joined junction's inner way: no lane leaves by it (the
    // movement would end on the east or the south leg), so it cannot be applied.
    s += &relation(
        106,
        &[
            ("type", "restriction:hgv"),
            ("restriction:hgv", "no_straight_on"),
        ],
        &[("way", 12, "from"), ("node", 1, "via"), ("way", 20, "to")],
    );
    // At a dead end (way 14's far end): no Intersection to apply it at; skipped and named.
    s += &relation(
        108,
        &no("no_u_turn"),
        &[("way", 14, "from"), ("node", 7, "via"), ("way", 14, "to")],
    );
    // Broken: no to way.
    s += &relation(
        107,
        &no("no_left_turn"),
        &[("way", 12, "from"), ("node", 1, "via")],
    );
    s + "</osm>\n"
}

fn build_at(dir: &Path, name: &str, text: &str) -> Outcome {
    let input = dir.join(name);
    std::fs::write(&input, text).unwrap();
    build(&input, &BuildOptions::default(), &Silent).unwrap()
}

/// The movements (way in, way out) of every I_Lane.
fn movements(o: &Outcome) -> BTreeSet<(i64, i64)> {
    movements_for(o, Modes::ALL)
}

/// The movements (way in, way out) of the I_Lanes that admit some of `modes`.
fn movements_for(o: &Outcome, modes: Modes) -> BTreeSet<(i64, i64)> {
    let n = o.network();
    n.ilanes
        .iter()
        .filter(|il| !il.allowed.intersection(modes).is_empty())
        .map(|il| {
            let way = |l: roadgen_ir::LaneId| n.roads[n.lanes[l].road].way_id;
            (way(il.from), way(il.to))
        })
        .collect()
}

#[test]
fn restrictions_forbid_their_movements_in_every_writer() {
    let dir = tempfile::tempdir().unwrap();
    let o = build_at(dir.path(), "restricted.osm", &fixture());
    assert_eq!(
        o.network().intersections.len(),
        2,
        "one joined crossing, node 4"
    );
    let cars = movements_for(&o, Modes::of(Mode::Car));
    let buses = movements_for(&o, Modes::of(Mode::Bus));
    // Without restrictions every leg reaches every other (U-turns aside).
    let free = build_at(
        dir.path(),
        "free.osm",
        &fixture()
            .lines()
            .filter(|l| !l.starts_with("<relation"))
            .collect::<Vec<_>>()
            .join("\n"),
    );
    let all = movements(&free);
    assert_eq!(movements_for(&free, Modes::of(Mode::Bus)), all);
    for forbidden in [(12, 11), (13, 10), (13, 12), (10, 11)] {
        assert!(
            all.contains(&forbidden),
            "{forbidden:?} exists unrestricted"
        );
        assert!(!cars.contains(&forbidden), "{forbidden:?} is forbidden");
    }
    // What cars may still do: the only_straight_on's movement, the car exception, the rest.
    for allowed in [
        (13, 11),
        (10, 13),
        (10, 12),
        (12, 10),
        (12, 13),
        (11, 12),
        (12, 14),
    ] {
        assert!(cars.contains(&allowed), "{allowed:?} is allowed");
    }
    assert_eq!(cars.len(), all.len() - 4);
    // Buses: the bus exception's turn is theirs, the car exception's is not.
    assert!(buses.contains(&(10, 11)), "{buses:?}");
    assert!(!buses.contains(&(10, 13)), "{buses:?}");
    let mut bus_expected = cars.clone();
    bus_expected.insert((10, 11));
    bus_expected.remove(&(10, 13));
    assert_eq!(buses, bus_expected);
    // The bus turn's I_Lanes admit no car; the car exception's admit no bus or lorry.
    let n = o.network();
    let way = |l: roadgen_ir::LaneId| n.roads[n.lanes[l].road].way_id;
    for il in &n.ilanes {
        match (way(il.from), way(il.to)) {
            (10, 11) => assert!(!il.allowed.contains(Mode::Car) && il.allowed.contains(Mode::Bus)),
            (10, 13) => assert!(
                il.allowed.contains(Mode::Car)
                    && il.allowed.contains(Mode::Taxi)
                    && !il.allowed.contains(Mode::Bus)
                    && !il.allowed.contains(Mode::Hgv)
            ),
            _ => {}
        }
    }
    let m = movements(&o);
    let s = o.summary();
    assert_eq!(s.network.passes.turn_restrictions_applied, 4);
    let skipped = |reason: &str| {
        let key = roadgen::stages::restrictions::skipped(reason);
        s.warnings.get(&key).map_or(0, |w| w.count)
    };
    assert_eq!(skipped("no lane can leave by its to way there"), 1);
    assert_eq!(
        skipped("via way also entered from other ways: SUMO cannot tell its traffic apart"),
        1
    );
    assert_eq!(skipped("not one from way and one to way"), 1);
    assert_eq!(skipped("its via is on no junction of two or more legs"), 1);

    // The writers: SUMO connections, OpenDRIVE connecting roads, GeoJSON I_Lanes.
    let formats: Vec<_> = OUTPUTS
        .iter()
        .filter(|f| ["sumo", "sumo-plain", "opendrive", "geojson"].contains(&f.name))
        .collect();
    write_outputs(dir.path(), "out", &formats, &o, &OutputOptions::default()).unwrap();
    let net = std::fs::read_to_string(dir.path().join("out.net.xml")).unwrap();
    let way_of_edge = |e: &str| -> i64 {
        e.trim_start_matches('-')
            .split('#')
            .next()
            .unwrap()
            .parse()
            .unwrap()
    };
    let sumo: BTreeSet<(i64, i64)> = net
        .lines()
        .filter(|l| l.contains("<connection from=\"") && !l.contains("from=\":"))
        .map(|l| {
            let attr = |k: &str| {
                l.split(&format!("{k}=\""))
                    .nth(1)
                    .unwrap()
                    .split('"')
                    .next()
                    .unwrap()
            };
            (way_of_edge(attr("from")), way_of_edge(attr("to")))
        })
        .filter(|(a, b)| a != b)
        .collect();
    assert_eq!(sumo, m.iter().copied().filter(|(a, b)| a != b).collect());
    // The bus exception's turn is a bus lane through the junction, in the net and in the plain
    // connections netconvert rebuilds it from (SUMO's router keeps cars off it: they turn round
    // at the next dead end instead, measured with duarouter).
    let via = |from: &str, to: &str| -> String {
        let l = common::line_with(&net, &format!("<connection from=\"{from}\" to=\"{to}\""));
        common::attr(l, "via").unwrap().to_owned()
    };
    let internal = |id: &str| common::line_with(&net, &format!("<lane id=\"{id}\"")).to_owned();
    assert!(internal(&via("-10#0", "11#0")).contains("allow=\"bus coach\""));
    let car_only_left = internal(&via("-10#0", "13#0"));
    assert!(car_only_left.contains("disallow=") && car_only_left.contains(" bus coach "));
    let con = std::fs::read_to_string(dir.path().join("out.con.xml")).unwrap();
    assert!(con.lines().any(
        |l| l.contains("from=\"-10#0\" to=\"11#0\"") && l.contains("permissions=\"bus coach\"")
    ));
    let xodr = std::fs::read_to_string(dir.path().join("out.xodr")).unwrap();
    let n = o.network();
    let odr: BTreeSet<(i64, i64)> = xodr
        .split("<road ")
        .skip(1)
        .filter(|r| !r[..r.find('>').unwrap()].contains("junction=\"-1\""))
        .map(|r| {
            let end = |tag: &str| -> i64 {
                let at = &r[r
                    .find(&format!("<{tag} elementType=\"road\" elementId=\""))
                    .unwrap()..];
                let id: usize = at
                    .split("elementId=\"")
                    .nth(1)
                    .unwrap()
                    .split('"')
                    .next()
                    .unwrap()
                    .parse()
                    .unwrap();
                n.roads[id].way_id
            };
            (end("predecessor"), end("successor"))
        })
        .collect();
    assert_eq!(odr, m);
    let geojson: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("out.geojson")).unwrap())
            .unwrap();
    let ilanes = geojson["features"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|f| f["properties"]["layer"] == "ilanes")
        .count();
    assert_eq!(ilanes, n.ilanes.len());
    let net_file = dir.path().join("out.net.xml");
    common::assert_checkers_pass(Some(&net_file), Some(&dir.path().join("out.xodr")));
    // SUMO's router keeps each class to its own movements: a car from the east turns north by a
    // detour, a bus turns there; a bus may not take the car exception's turn south.
    let duarouter = common::sumo_binary("duarouter");
    if shared_tool("check-sumo-net").is_some() && duarouter.exists() {
        let trips = dir.path().join("trips.xml");
        std::fs::write(
            &trips,
            r#"<routes><vType id="car" vClass="passenger"/><vType id="bus" vClass="bus"/>
<trip id="car_north" type="car" depart="0" from="-10#0" to="11#0"/>
<trip id="bus_north" type="bus" depart="0" from="-10#0" to="11#0"/>
<trip id="car_south" type="car" depart="0" from="-10#0" to="13#0"/>
<trip id="bus_south" type="bus" depart="0" from="-10#0" to="13#0"/></routes>"#,
        )
        .unwrap();
        let routes = dir.path().join("routes.xml");
        let status = std::process::Command::new(&duarouter)
            .args(["-n", net_file.to_str().unwrap(), "-r"])
            .arg(&trips)
            .arg("-o")
            .arg(&routes)
            .output()
            .unwrap();
        assert!(status.status.success(), "{status:?}");
        let text = std::fs::read_to_string(&routes).unwrap();
        let route = |id: &str| -> String {
            let at = text.find(&format!("id=\"{id}\"")).unwrap();
            common::attr(&text[at..], "edges").unwrap().to_owned()
        };
        assert_eq!(route("bus_north"), "-10#0 11#0");
        assert_eq!(route("car_south"), "-10#0 13#0");
        assert!(
            !route("car_north").starts_with("-10#0 11#0"),
            "{}",
            route("car_north")
        );
        assert!(
            !route("bus_south").starts_with("-10#0 13#0"),
            "{}",
            route("bus_south")
        );
    }
}

/// A U-turn ban across a dual carriageway's median: from the northbound carriageway (way 30)
/// through the median link (way 38) onto the southbound one (way 34). The link is entered from
/// the northbound carriageway alone, so the ban is the movement from the link onto the
/// southbound carriageway, in every writer.
#[test]
fn a_via_way_u_turn_ban_across_two_junctions_holds() {
    let dir = tempfile::tempdir().unwrap();
    let mut s = String::from("<osm version=\"0.6\">\n");
    for (id, x, y) in [
        (31, 0.0, -150.0),
        (32, 0.0, 0.0),
        (33, 0.0, 150.0),
        (36, 40.0, 150.0),
        (35, 40.0, 0.0),
        (37, 40.0, -150.0),
    ] {
        s += &osm_node(id, x, y);
    }
    let carriageway = [("highway", "primary"), ("oneway", "yes")];
    s += &osm_way(30, &[31, 32, 33], &carriageway);
    s += &osm_way(34, &[36, 35, 37], &carriageway);
    s += &osm_way(
        38,
        &[32, 35],
        &[("highway", "primary_link"), ("oneway", "yes")],
    );
    let free = s.clone() + "</osm>\n";
    s += &relation(
        201,
        &[("type", "restriction"), ("restriction", "no_u_turn")],
        &[("way", 30, "from"), ("way", 38, "via"), ("way", 34, "to")],
    );
    s += "</osm>\n";
    let o = build_at(dir.path(), "median.osm", &s);
    assert_eq!(o.summary().network.passes.turn_restrictions_applied, 1);
    let m = movements(&o);
    assert!(movements(&build_at(dir.path(), "free.osm", &free)).contains(&(38, 34)));
    assert!(!m.contains(&(38, 34)), "{m:?}");
    assert!(m.contains(&(30, 38)) && m.contains(&(30, 30)) && m.contains(&(34, 34)));
    let formats: Vec<_> = OUTPUTS.iter().filter(|f| f.name == "sumo").collect();
    write_outputs(dir.path(), "out", &formats, &o, &OutputOptions::default()).unwrap();
    let net = std::fs::read_to_string(dir.path().join("out.net.xml")).unwrap();
    assert!(!net.lines().any(|l| l.contains("<connection from=\"38#0\"")));
    if let Some(checker) = shared_tool("check-sumo-net") {
        let r = run_checker(
            &checker,
            &[dir.path().join("out.net.xml").to_str().unwrap()],
        );
        assert_eq!(r["result"], "PASS", "{}", r["output"]);
    }
}

/// The PBF reader reads the same relations as the XML reader (osmium converts the fixture).
#[test]
fn the_pbf_reader_reads_restrictions_too() {
    let dir = tempfile::tempdir().unwrap();
    let xml = dir.path().join("r.osm");
    std::fs::write(&xml, fixture()).unwrap();
    let pbf = dir.path().join("r.osm.pbf");
    let Ok(status) = std::process::Command::new("osmium")
        .arg("cat")
        .arg(&xml)
        .arg("-o")
        .arg(&pbf)
        .status()
    else {
        eprintln!("osmium not found: skipped");
        return;
    };
    assert!(status.success());
    let a = build(&xml, &BuildOptions::default(), &Silent).unwrap();
    let b = build(&pbf, &BuildOptions::default(), &Silent).unwrap();
    assert_eq!(movements(&a), movements(&b));
    assert_eq!(
        b.summary().network.passes.turn_restrictions_applied,
        a.summary().network.passes.turn_restrictions_applied
    );
}
