//! The OpenDRIVE plan view of real roads: every Seg_Axis of the Andorra la Vella clip as
//! `paramPoly3` records within 5 cm of it, G1 continuous, their lengths summing to the axis length.

mod common;

use roadgen::{BuildOptions, build, pipeline::Silent};
use roadgen_opendrive::read_back::{deviation, fit};

#[test]
fn clip_reference_lines_within_5_cm() {
    let Some(clip) = common::shared_data("andorra/andorra-la-vella-clip-2021-06-22.osm") else {
        return;
    };
    let o = build(&clip, &BuildOptions::default(), &Silent).unwrap();
    let (mut records, mut worst) = (0usize, 0.0f64);
    for r in &o.network().roads {
        let fitted = fit(&r.seg_axis, 0.05).records;
        let d = deviation(&r.seg_axis, &fitted);
        worst = worst.max(d);
        records += fitted.len();
        for w in fitted.windows(2) {
            assert!(
                (w[0].heading(1.0) - w[1].hdg).rem_euclid(std::f64::consts::TAU) < 1e-6
                    || (w[0].heading(1.0) - w[1].hdg).rem_euclid(std::f64::consts::TAU)
                        > std::f64::consts::TAU - 1e-6
            );
        }
        let total: f64 = fitted.iter().map(|g| g.length).sum();
        let axis = roadgen::geometry::polyline::length(&r.seg_axis);
        // The records are smooth where the polyline has corners, so a little shorter.
        assert!(
            (total - axis).abs() <= 0.02 + 0.005 * axis,
            "way {}: {total} vs {axis}",
            r.way_id
        );
    }
    eprintln!(
        "{} roads, {records} records, largest deviation {worst:.4} m",
        o.network().roads.len()
    );
    assert!(worst <= 0.05);
}
