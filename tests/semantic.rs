//! The semantic network of the demo town: turn lanes, signs and their order, roundabout right of
//! way, the bridge.

mod common;

use common::{osm_node, osm_way};
use roadgen::{BuildOptions, Outcome, build, pipeline::Silent};
use roadgen_ir::{ConflictKind, Sign, Turn};

fn demo() -> Outcome {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("hilltown.osm");
    std::fs::write(&input, roadgen::demo::HILLTOWN_OSM).unwrap();
    build(&input, &BuildOptions::default(), &Silent).unwrap()
}

#[test]
fn demo_is_clean() {
    let o = demo();
    let q = &o.summary().network.quality;
    assert_eq!(
        (
            q.invalid_link_polygons,
            q.invalid_intersection_polygons,
            q.overlapping_links,
            q.links_overlapping_foreign_intersections,
            q.seam_gaps
        ),
        (0, 0, 0, 0, 0),
        "{q:?}"
    );
    assert!(
        o.summary().network.passes.max_smoothing_deviation
            <= roadgen::geometry::smooth::MAX_DEVIATION
    );
}

#[test]
fn turn_lanes_decide_which_lane_turns_where() {
    // Way 101 arrives at the X with turn:lanes:forward=left|through;right. It is cut at the T on
    // its way; the tag belongs to the approach at its end only.
    let o = demo();
    let n = o.network();
    let roads: Vec<_> = n.roads.iter().filter(|r| r.way_id == 101).collect();
    assert_eq!(roads.len(), 2);
    assert!(roads[0].attrs.turn_lanes_forward.is_none());
    let road = roads[1];
    let lanes: Vec<_> = n
        .lanes
        .iter()
        .filter(|l| l.road == road.id && l.forward)
        .collect();
    assert_eq!(lanes.len(), 2);
    let turns_from = |index: u8| -> Vec<Turn> {
        let lane = lanes.iter().find(|l| l.index_from_kerb == index).unwrap();
        n.ilanes
            .iter()
            .filter(|i| i.from == lane.id)
            .map(|i| i.turn)
            .collect()
    };
    assert_eq!(
        turns_from(1),
        vec![Turn::Left],
        "the left lane only turns left"
    );
    let right_lane = turns_from(0);
    assert!(
        right_lane.contains(&Turn::Straight)
            && right_lane.contains(&Turn::Right)
            && !right_lane.contains(&Turn::Left),
        "{right_lane:?}"
    );
}

#[test]
fn links_alternate_plus_minus_clockwise() {
    let o = demo();
    let n = o.network();
    for inter in n.intersections.iter().filter(|i| i.links.len() >= 6) {
        let signs: Vec<Sign> = inter.links.iter().map(|(_, s)| *s).collect();
        assert!(
            signs.chunks(2).all(|p| p == [Sign::Plus, Sign::Minus]),
            "{signs:?}"
        );
        // Angles of the Links' cut-line middles around the Intersection go clockwise (decreasing).
        let c: roadgen_ir::BBox = inter.polygon.iter().copied().collect();
        let centre = c.centre();
        let angles: Vec<f64> = inter
            .links
            .iter()
            .map(|(l, _)| {
                let link = &n.links[*l];
                let r = &n.roads[link.road];
                let (p, q) = if r.end == Some(inter.id) {
                    (*link.boundary.last().unwrap(), *r.seg_axis.last().unwrap())
                } else {
                    (link.boundary[0], r.seg_axis[0])
                };
                ((p.y + q.y) / 2.0 - centre.y).atan2((p.x + q.x) / 2.0 - centre.x)
            })
            .collect();
        let k = angles.len();
        let clockwise_steps = (0..k)
            .filter(|&i| {
                (angles[i] - angles[(i + 1) % k]).rem_euclid(std::f64::consts::TAU)
                    < std::f64::consts::PI
            })
            .count();
        assert_eq!(
            clockwise_steps,
            k,
            "intersection {}: {angles:?}",
            inter.id.index()
        );
    }
}

#[test]
fn roundabout_entries_give_way_to_the_ring() {
    let o = demo();
    let n = o.network();
    let ring_inters: Vec<_> = n.intersections.iter().filter(|i| i.roundabout).collect();
    assert_eq!(ring_inters.len(), 4);
    let from_ring = |id: roadgen_ir::ILaneId| {
        n.roads[n.lanes[n.ilanes[id].from.index()].road.index()]
            .attrs
            .roundabout
    };
    let mut checked = 0;
    for c in &n.conflicts {
        let inter = n.ilanes[c.a].intersection;
        if !n.intersections[inter].roundabout || c.kind != ConflictKind::Merging {
            continue;
        }
        if from_ring(c.a) != from_ring(c.b) {
            let yields = c.yields.unwrap();
            assert!(!from_ring(yields), "the entry yields");
            checked += 1;
        }
    }
    assert!(checked >= 4, "{checked}");
}

#[test]
fn the_bridge_is_a_road_of_its_own() {
    let o = demo();
    let n = o.network();
    let bridge: Vec<_> = n.roads.iter().filter(|r| r.attrs.bridge).collect();
    assert_eq!(bridge.len(), 1);
    assert_eq!(bridge[0].attrs.layer, 1);
    // The footpath under it is not part of the vehicle network, so nothing meets the bridge midway.
    assert!(bridge[0].start.is_some() && bridge[0].end.is_some());
}

#[test]
fn roads_crossing_on_different_layers_form_no_intersection() {
    // A bridge over a street, no shared node: two roads, no Intersection, layers kept.
    let text = String::from("<osm version=\"0.6\">\n")
        + &osm_node(1, -50.0, 0.0)
        + &osm_node(2, 50.0, 0.0)
        + &osm_node(3, 0.0, -50.0)
        + &osm_node(4, 0.0, 50.0)
        + &osm_way(
            1,
            &[1, 2],
            &[("highway", "primary"), ("bridge", "yes"), ("layer", "1")],
        )
        + &osm_way(2, &[3, 4], &[("highway", "residential")])
        + "</osm>\n";
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("bridge.osm");
    std::fs::write(&input, text).unwrap();
    let o = build(&input, &BuildOptions::default(), &Silent).unwrap();
    let n = o.network();
    assert_eq!((n.roads.len(), n.intersections.len()), (2, 0));
    assert_eq!(
        n.roads.iter().map(|r| r.attrs.layer).collect::<Vec<_>>(),
        vec![1, 0]
    );
    let q = &o.summary().network.quality;
    assert_eq!(
        (
            q.overlapping_links,
            q.links_overlapping_foreign_intersections
        ),
        (0, 0)
    );
}

/// Two two-lane one-way primaries drawn `apart` metres apart for 400 m between two cross
/// streets.
fn dual_carriageway(apart: f64) -> String {
    let h = apart / 2.0;
    let mut text = String::from("<osm version=\"0.6\">\n");
    for (id, x, y) in [
        (1, -200.0, h),
        (2, 200.0, h),
        (3, 200.0, -h),
        (4, -200.0, -h),
        (5, -200.0, 60.0),
        (6, -200.0, -60.0),
        (7, 200.0, 60.0),
        (8, 200.0, -60.0),
    ] {
        text += &osm_node(id, x, y);
    }
    let one_way = [("highway", "primary"), ("oneway", "yes"), ("lanes", "2")];
    text += &osm_way(1, &[1, 2], &one_way);
    text += &osm_way(2, &[3, 4], &one_way);
    // A cross street at each end meets both carriageways.
    text += &osm_way(3, &[5, 1, 4, 6], &[("highway", "secondary")]);
    text += &osm_way(4, &[7, 2, 3, 8], &[("highway", "secondary")]);
    text += "</osm>\n";
    text
}

#[test]
fn carriageways_drawn_closer_than_their_width_are_narrowed() {
    // 7 m each by the typemap, drawn 6 m apart: both are narrowed so their Links do not
    // overlap, and that is counted.
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("dual.osm");
    std::fs::write(&input, dual_carriageway(6.0)).unwrap();
    let o = build(&input, &BuildOptions::default(), &Silent).unwrap();
    let n = o.network();
    let widths: Vec<f64> = n
        .roads
        .iter()
        .filter(|r| r.way_id <= 2)
        .map(|r| r.attrs.width)
        .collect();
    // 6 m apart, less a 0.2 m gap, leaves 5.8 m for two half widths.
    assert!(widths.iter().all(|w| (*w - 5.8).abs() < 0.05), "{widths:?}");
    assert!(
        o.summary().warnings["road narrowed to fit beside another (mapped closer than its width)"]
            .count
            >= 2
    );
    let q = &o.summary().network.quality;
    assert_eq!(
        (
            q.overlapping_links,
            q.links_overlapping_foreign_intersections
        ),
        (0, 0),
        "{q:?}"
    );
    // Lane widths follow.
    let lane = n
        .lanes
        .iter()
        .find(|l| n.roads[l.road].way_id == 1)
        .unwrap();
    assert!((lane.width - widths[0] / 2.0).abs() < 1e-9);
}

#[test]
fn a_dual_carriageway_gives_up_its_median_walkways_and_keeps_the_outer_ones() {
    // With --sidewalks each half is 7 m of lanes and a 1.5 m verge each side (80 km/h: no
    // guessed sidewalk). 9 m apart, the verges between them do not fit; those outside do, and
    // pedestrians walk along the road on them.
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("dual.osm");
    std::fs::write(&input, dual_carriageway(9.0)).unwrap();
    let options = BuildOptions {
        sidewalks: true,
        ..BuildOptions::default()
    };
    let o = build(&input, &options, &Silent).unwrap();
    let n = o.network();
    for r in n.roads.iter().filter(|r| r.way_id <= 2) {
        let a = &r.attrs;
        // Both halves run with the other on their right: the outer verge is the left one.
        assert_eq!(
            (a.sidewalk_left, a.sidewalk_right),
            (1.5, 0.0),
            "way {}",
            r.way_id
        );
        assert!((a.lane_width - 3.5).abs() < 1e-9, "{}", a.lane_width);
        assert!((a.width - 8.5).abs() < 1e-9, "{}", a.width);
    }
    let q = &o.summary().network.quality;
    assert_eq!(q.overlapping_links, 0, "{q:?}");
}
