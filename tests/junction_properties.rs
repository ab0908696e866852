//! Property tests: random junctions of 3 to 8 legs, angles down to 15° apart, random widths and
//! road classes, always give valid, non-overlapping shapes that meet without gaps, and complete
//! lane connections (the build's own invariant checks cover the connections).

use proptest::prelude::*;
use roadgen::{BuildOptions, build, pipeline::Silent};
use std::io::Write;

const CLASSES: &[&str] = &[
    "primary",
    "secondary",
    "tertiary",
    "residential",
    "service",
    "trunk",
];

/// Legs as (angle in degrees, width in metres, class index, one-way inbound/outbound/two-way).
fn junction_osm(legs: &[(f64, f64, usize, u8)]) -> String {
    let mut s = String::from("<osm version=\"0.6\">\n<node id=\"1\" lat=\"42.5\" lon=\"1.5\"/>\n");
    let to_ll = |x: f64, y: f64| {
        (
            42.5 + y / 111_320.0,
            1.5 + x / (111_320.0 * 42.5f64.to_radians().cos()),
        )
    };
    for (i, (angle, ..)) in legs.iter().enumerate() {
        let (lat, lon) = to_ll(
            120.0 * angle.to_radians().cos(),
            120.0 * angle.to_radians().sin(),
        );
        s += &format!(
            "<node id=\"{}\" lat=\"{lat:.9}\" lon=\"{lon:.9}\"/>\n",
            i + 2
        );
    }
    for (i, (_, width, class, dir)) in legs.iter().enumerate() {
        let (a, b) = if *dir == 1 { (i + 2, 1) } else { (1, i + 2) };
        let oneway = if *dir == 2 {
            ""
        } else {
            "<tag k=\"oneway\" v=\"yes\"/>"
        };
        s += &format!(
            "<way id=\"{}\"><nd ref=\"{a}\"/><nd ref=\"{b}\"/><tag k=\"highway\" v=\"{}\"/><tag k=\"width\" v=\"{width:.1}\"/>{oneway}</way>\n",
            i + 10,
            CLASSES[*class]
        );
    }
    s + "</osm>\n"
}

/// 3 to 8 legs whose directions are at least 15° apart.
fn legs() -> impl Strategy<Value = Vec<(f64, f64, usize, u8)>> {
    (3usize..=8).prop_flat_map(|k| {
        let spare = 360.0 - 15.0 * k as f64;
        (
            proptest::collection::vec(0.0f64..1.0, k),
            0.0f64..360.0,
            proptest::collection::vec((3.0f64..12.0, 0..CLASSES.len(), 0u8..=4), k),
        )
            .prop_map(move |(weights, start, attrs)| {
                let total: f64 = weights.iter().sum::<f64>().max(1e-9);
                let mut angle = start;
                weights
                    .iter()
                    .zip(attrs)
                    .map(|(w, (width, class, dir))| {
                        let this = angle;
                        angle += 15.0 + spare * w / total;
                        // Mostly two-way; some one-way in or out.
                        (this, width, class, if dir >= 2 { 2 } else { dir })
                    })
                    .collect()
            })
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, .. ProptestConfig::default() })]

    #[test]
    fn random_junctions_give_clean_shapes(legs in legs()) {
        let text = junction_osm(&legs);
        let mut f = tempfile::Builder::new().suffix(".osm").tempfile().unwrap();
        f.write_all(text.as_bytes()).unwrap();
        let o = build(f.path(), &BuildOptions::default(), &Silent).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let q = &o.summary().network.quality;
        prop_assert_eq!(o.summary().network.intersections, 1);
        prop_assert_eq!(q.invalid_intersection_polygons, 0, "{:?}", q);
        prop_assert_eq!(q.invalid_link_polygons, 0, "{:?}", q);
        prop_assert_eq!(q.overlapping_links, 0, "{:?}", q);
        prop_assert_eq!(q.seam_gaps, 0, "{:?}", q);
        // No oversized Intersection: within the gore limit around the node.
        let area = q.intersection_area_max;
        prop_assert!(area < 2.0 * 80.0 * 80.0, "area {}", area);
        // Every lane that can legally turn somewhere has an I_Lane (checked by the build), and there
        // are I_Lanes at all when some leg brings traffic in and another takes it out.
        let n = o.network();
        let ins = n.lanes.iter().filter(|l| l.to.is_some()).map(|l| l.road).collect::<std::collections::BTreeSet<_>>();
        let outs = n.lanes.iter().filter(|l| l.from.is_some()).map(|l| l.road).collect::<std::collections::BTreeSet<_>>();
        if ins.iter().any(|r| outs.iter().any(|s| s != r)) {
            prop_assert!(!n.ilanes.is_empty());
        }
    }
}
