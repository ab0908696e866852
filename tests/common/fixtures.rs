//! Small OSM fixtures the snapshot tests share: junctions of given legs, a roundabout, a bridge.
//! [`named`] lists them all; `examples/fixture_files.rs` writes them out (for comparing every
//! writer's files between two builds of roadgen: `scripts/same-outputs.sh`).

/// An OSM XML node `x`, `y` metres east and north of 42.5 N, 1.5 E (the fixtures' origin).
pub fn osm_node(id: i64, x: f64, y: f64) -> String {
    node_near(id, x, y, (42.5, 1.5))
}

/// An OSM XML node `x`, `y` metres east and north of `origin` (lat, lon).
pub fn node_near(id: i64, x: f64, y: f64, origin: (f64, f64)) -> String {
    let lat = origin.0 + y / 111_320.0;
    let lon = origin.1 + x / (111_320.0 * origin.0.to_radians().cos());
    format!("<node id=\"{id}\" lat=\"{lat:.9}\" lon=\"{lon:.9}\"/>\n")
}

/// Where the left-hand fixtures lie: Oakham, England (the country decides the driving side).
pub const ENGLAND: (f64, f64) = (52.67, -0.73);

/// An OSM XML way.
pub fn osm_way(id: i64, refs: &[i64], tags: &[(&str, &str)]) -> String {
    let mut s = format!("<way id=\"{id}\">");
    for r in refs {
        s += &format!("<nd ref=\"{r}\"/>");
    }
    for (k, v) in tags {
        s += &format!("<tag k=\"{k}\" v=\"{v}\"/>");
    }
    s + "</way>\n"
}

use osm_node as node;
use osm_way as way;

/// Every fixture by name: the snapshot tests' junctions (`t`, `x`, `y`, `five`, `skewed`),
/// `roundabout`, `bridge`, SUMO's `t-dead-ends` and the 30-leg `thirty`.
pub fn named(name: &str) -> String {
    match name {
        "t" => star(&[(0.0, "primary"), (90.0, "residential"), (180.0, "primary")]),
        "x" => star(&[
            (0.0, "secondary"),
            (90.0, "residential"),
            (180.0, "secondary"),
            (270.0, "residential"),
        ]),
        "y" => star(&[(90.0, "tertiary"), (210.0, "tertiary"), (330.0, "tertiary")]),
        "five" => star(&[
            (0.0, "secondary"),
            (70.0, "residential"),
            (150.0, "residential"),
            (220.0, "secondary"),
            (290.0, "service"),
        ]),
        "skewed" => star(&[
            (0.0, "primary"),
            (60.0, "residential"),
            (180.0, "primary"),
            (240.0, "residential"),
        ]),
        "roundabout" => roundabout(),
        "trams" => trams(),
        "left-t" => left_t(),
        "left-roundabout" => left_roundabout(),
        "bridge" => bridge(),
        "t-dead-ends" => t_dead_ends(),
        "street" => street(),
        "thirty" => {
            let legs: Vec<(f64, &str)> =
                (0..30).map(|k| (k as f64 * 12.0, "residential")).collect();
            star(&legs)
        }
        _ => panic!("no fixture named {name}"),
    }
}

/// The names [`named`] knows.
pub const NAMES: &[&str] = &[
    "t",
    "x",
    "y",
    "five",
    "skewed",
    "roundabout",
    "left-t",
    "left-roundabout",
    "bridge",
    "t-dead-ends",
    "thirty",
    "street",
    "trams",
];

/// A T: a secondary road east-west, a residential road from the south, a dead end on each leg.
pub fn t_dead_ends() -> String {
    let mut s = String::from("<osm version=\"0.6\">\n");
    s += &node(1, 0.0, 0.0);
    s += &node(2, -60.0, 0.0);
    s += &node(3, 60.0, 0.0);
    s += &node(4, 0.0, -60.0);
    s += &way(
        10,
        &[2, 1, 3],
        &[("highway", "secondary"), ("name", "Main")],
    );
    s += &way(11, &[4, 1], &[("highway", "residential")]);
    s + "</osm>\n"
}

/// A junction at the origin with legs 60 m long at the given angles (degrees) and classes.
pub fn star(legs: &[(f64, &str)]) -> String {
    let mut s = String::from("<osm version=\"0.6\">\n") + &node(1, 0.0, 0.0);
    for (i, (a, _)) in legs.iter().enumerate() {
        s += &node(
            i as i64 + 2,
            60.0 * a.to_radians().cos(),
            60.0 * a.to_radians().sin(),
        );
    }
    for (i, (_, class)) in legs.iter().enumerate() {
        s += &way(i as i64 + 10, &[1, i as i64 + 2], &[("highway", class)]);
    }
    s + "</osm>\n"
}

/// A town street (built with sidewalks): Main Street (ways 20 and 21, `sidewalk=both`,
/// `cycleway=lane`, 50 km/h) runs west to east through a signalised junction at the origin with
/// a residential cross street (22 north, 23 south, `sidewalk=both`); 70 m west of the junction a
/// zebra (`highway=crossing`, `crossing=zebra`) crosses it, and a bus stop stands beside it east
/// of the junction.
pub fn street() -> String {
    let mut s = String::from("<osm version=\"0.6\">\n");
    let tagged = |id: i64, x: f64, y: f64, tags: &[(&str, &str)]| {
        let n = node(id, x, y);
        let tags: String = tags
            .iter()
            .map(|(k, v)| format!("<tag k=\"{k}\" v=\"{v}\"/>"))
            .collect();
        n.replace("/>", &format!(">{tags}</node>"))
    };
    s += &node(1, -160.0, 0.0);
    s += &tagged(
        2,
        -70.0,
        0.0,
        &[("highway", "crossing"), ("crossing", "zebra")],
    );
    s += &tagged(3, 0.0, 0.0, &[("highway", "traffic_signals")]);
    s += &tagged(4, 60.0, 0.0, &[("highway", "bus_stop"), ("name", "Market")]);
    s += &node(5, 160.0, 0.0);
    s += &node(6, 0.0, 120.0);
    s += &node(7, 0.0, -120.0);
    let main = [
        ("highway", "tertiary"),
        ("name", "Main Street"),
        ("maxspeed", "50"),
        ("sidewalk", "both"),
        ("cycleway", "lane"),
    ];
    s += &way(20, &[1, 2, 3], &main);
    s += &way(21, &[3, 4, 5], &main);
    let side = [("highway", "residential"), ("sidewalk", "both")];
    s += &way(22, &[3, 6], &side);
    s += &way(23, &[7, 3], &side);
    s + "</osm>\n"
}

/// Trams, as OSM's tram mapping guide draws them: Tram Street carries its rails on the
/// carriageway (`embedded_rails=tram`) from the west to a junction with a cross street, where the
/// track leaves the street for an alignment of its own (`railway=tram`, one track used both
/// ways) that crosses another street at a level crossing 200 m on and ends 200 m beyond it, with
/// a tram stop on it 100 m after the crossing.
pub fn trams() -> String {
    let mut s = String::from("<osm version=\"0.6\">\n");
    s += &node(1, -200.0, 0.0);
    s += &node(2, 0.0, 0.0);
    s += &node(3, 200.0, 0.0).replace(
        "/>",
        "><tag k=\"railway\" v=\"tram_level_crossing\"/></node>",
    );
    s += &node(4, 400.0, 0.0);
    s += &node(5, 0.0, 120.0);
    s += &node(6, 0.0, -120.0);
    s += &node(7, 200.0, 120.0);
    s += &node(8, 200.0, -120.0);
    s += &node(9, 300.0, 0.0).replace(
        "/>",
        "><tag k=\"railway\" v=\"tram_stop\"/><tag k=\"name\" v=\"Depot\"/></node>",
    );
    s += &way(
        30,
        &[1, 2],
        &[
            ("highway", "residential"),
            ("name", "Tram Street"),
            ("embedded_rails", "tram"),
        ],
    );
    s += &way(31, &[5, 2, 6], &[("highway", "residential")]);
    s += &way(
        32,
        &[2, 3, 9, 4],
        &[("railway", "tram"), ("railway:preferred_direction", "both")],
    );
    s += &way(33, &[7, 3, 8], &[("highway", "residential")]);
    s + "</osm>\n"
}

pub fn roundabout() -> String {
    ring_of_four(false, (42.5, 1.5))
}

/// The roundabout in England: its ring drawn clockwise, as left-hand traffic runs round it.
pub fn left_roundabout() -> String {
    ring_of_four(true, ENGLAND)
}

/// A T in England: a primary road east-west with two lanes each way, a residential road from
/// the north.
pub fn left_t() -> String {
    let mut s = String::from("<osm version=\"0.6\">\n");
    for (id, x, y) in [
        (1, 0.0, 0.0),
        (2, 60.0, 0.0),
        (3, 0.0, 60.0),
        (4, -60.0, 0.0),
    ] {
        s += &node_near(id, x, y, ENGLAND);
    }
    let primary = [("highway", "primary"), ("lanes", "4")];
    s += &way(10, &[1, 2], &primary);
    s += &way(11, &[1, 3], &[("highway", "residential")]);
    s += &way(12, &[1, 4], &primary);
    s + "</osm>\n"
}

/// A ring of twelve nodes 15 m from the centre (counter-clockwise, or clockwise), four secondary
/// legs 70 m long.
fn ring_of_four(clockwise: bool, origin: (f64, f64)) -> String {
    let node = |id, x, y| node_near(id, x, y, origin);
    let mut s = String::from("<osm version=\"0.6\">\n");
    let ring: Vec<i64> = (0..12).map(|k| 100 + k).collect();
    for (k, id) in ring.iter().enumerate() {
        let a = (k as f64 * 30.0).to_radians();
        s += &node(*id, 15.0 * a.cos(), 15.0 * a.sin());
    }
    let mut refs = ring.clone();
    refs.push(ring[0]);
    if clockwise {
        refs.reverse();
    }
    s += &way(
        1,
        &refs,
        &[("highway", "tertiary"), ("junction", "roundabout")],
    );
    for (i, k) in [0usize, 3, 6, 9].iter().enumerate() {
        let a = (*k as f64 * 30.0).to_radians();
        s += &node(i as i64 + 2, 70.0 * a.cos(), 70.0 * a.sin());
        s += &way(
            i as i64 + 10,
            &[ring[*k], i as i64 + 2],
            &[("highway", "secondary")],
        );
    }
    s + "</osm>\n"
}

/// A primary road east-west whose middle piece is a bridge (layer 1) over a residential road
/// north-south that it does not meet.
pub fn bridge() -> String {
    let mut s = String::from("<osm version=\"0.6\">\n");
    for (id, x, y) in [
        (1, -120.0, 0.0),
        (2, -40.0, 0.0),
        (3, 40.0, 0.0),
        (4, 120.0, 0.0),
        (5, 0.0, -80.0),
        (6, 0.0, 80.0),
    ] {
        s += &node(id, x, y);
    }
    s += &way(10, &[1, 2], &[("highway", "primary")]);
    s += &way(
        11,
        &[2, 3],
        &[("highway", "primary"), ("bridge", "yes"), ("layer", "1")],
    );
    s += &way(12, &[3, 4], &[("highway", "primary")]);
    s += &way(13, &[5, 6], &[("highway", "residential")]);
    s + "</osm>\n"
}

/// A fixture's OSM text built with the default options (flat: no DEM), its file in `dir`.
pub fn build(dir: &std::path::Path, name: &str, osm: &str) -> roadgen::Outcome {
    let input = dir.join(format!("{name}.osm"));
    std::fs::write(&input, osm).unwrap();
    roadgen::build(
        &input,
        &roadgen::BuildOptions::default(),
        &roadgen::pipeline::Silent,
    )
    .unwrap()
}
