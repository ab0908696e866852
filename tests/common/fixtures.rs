//! Small OSM fixtures the snapshot tests share: junctions of given legs, a roundabout, a bridge.

use super::{osm_node as node, osm_way as way};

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

pub fn roundabout() -> String {
    let mut s = String::from("<osm version=\"0.6\">\n");
    let ring: Vec<i64> = (0..12).map(|k| 100 + k).collect();
    for (k, id) in ring.iter().enumerate() {
        let a = (k as f64 * 30.0).to_radians();
        s += &node(*id, 15.0 * a.cos(), 15.0 * a.sin());
    }
    let mut refs = ring.clone();
    refs.push(ring[0]);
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
