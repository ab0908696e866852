//! Speed limits per lane (issue 21): `maxspeed:forward|backward`, `maxspeed:lanes` and
//! `maxspeed=none` in the IR, SUMO and OpenDRIVE.

mod common;

use common::{osm_node, osm_way};
use roadgen::write::{OUTPUTS, OutputOptions, write_outputs};
use roadgen::{BuildOptions, build, pipeline::Silent};

#[test]
fn lanes_carry_their_own_limits_in_every_writer() {
    let dir = tempfile::tempdir().unwrap();
    let mut s = String::from("<osm version=\"0.6\">\n");
    for (id, x) in [(1, 0.0), (2, 300.0), (3, 600.0), (4, 900.0)] {
        s += &osm_node(id, x, 0.0);
    }
    s += &osm_way(
        10,
        &[1, 2],
        &[
            ("highway", "motorway"),
            ("lanes", "3"),
            ("maxspeed:lanes", "120|100|80"),
        ],
    );
    s += &osm_way(
        11,
        &[2, 3],
        &[("highway", "motorway"), ("maxspeed", "none")],
    );
    s += &osm_way(
        12,
        &[3, 4],
        &[
            ("highway", "motorway"),
            ("oneway", "no"),
            ("lanes", "2"),
            ("maxspeed:forward", "70"),
            ("maxspeed:backward", "90"),
        ],
    );
    s += "</osm>\n";
    let input = dir.path().join("speeds.osm");
    std::fs::write(&input, s).unwrap();
    let o = build(&input, &BuildOptions::default(), &Silent).unwrap();
    let n = o.network();
    let speeds = |way: i64, forward: bool| -> Vec<f64> {
        let mut v: Vec<_> = n
            .lanes
            .iter()
            .filter(|l| n.roads[l.road].way_id == way && l.forward == forward)
            .map(|l| (l.index_from_kerb, l.speed_kmh))
            .collect();
        v.sort_by_key(|x| x.0);
        v.into_iter().map(|x| x.1).collect()
    };
    // Listed left to right: the kerb lane (right under right-hand traffic) is the last.
    assert_eq!(speeds(10, true), [80.0, 100.0, 120.0]);
    assert_eq!(speeds(12, true), [70.0]);
    assert_eq!(speeds(12, false), [90.0]);

    let formats: Vec<_> = OUTPUTS
        .iter()
        .filter(|f| ["sumo", "opendrive"].contains(&f.name))
        .collect();
    write_outputs(dir.path(), "out", &formats, &o, &OutputOptions::default()).unwrap();
    let net = std::fs::read_to_string(dir.path().join("out.net.xml")).unwrap();
    let speed = |lane: &str| -> String {
        let l = common::line_with(&net, &format!("<lane id=\"{lane}\""));
        common::attr(l, "speed").unwrap().to_owned()
    };
    assert_eq!(
        [speed("10#0_0"), speed("10#0_1"), speed("10#0_2")],
        ["22.22", "27.78", "33.33"]
    );
    assert_eq!([speed("12#0_0"), speed("-12#0_0")], ["19.44", "25.00"]);
    let xodr = std::fs::read_to_string(dir.path().join("out.xodr")).unwrap();
    // maxspeed=none is the typemap's speed for it: OpenDRIVE's "no limit" is only for a road
    // type's speed, and netconvert reads no such value.
    assert!(!xodr.contains("no limit"));
    for v in ["120", "100", "80", "70", "90", "130"] {
        assert!(
            xodr.contains(&format!("<speed sOffset=\"0\" max=\"{v}\"")),
            "{v}"
        );
    }
    common::assert_checkers_pass(
        Some(&dir.path().join("out.net.xml")),
        Some(&dir.path().join("out.xodr")),
    );
}
