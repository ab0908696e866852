//! GeoJSON (RFC 7946, WGS84) of the semantic network: one FeatureCollection, each feature with a
//! `layer` property (links, intersections, seg_axes, lanes, ilanes, connectors, and with sidewalks
//! walking_areas and crossings, with stops stops), its id and its relations, for checking in QGIS or geojson.io.
//! Written feature by feature.

use roadgen_ir::{Network, Point2, Sign};
use serde_json::{Value, json};
use std::io::{self, Write};

/// Local coordinates to lon/lat degrees; the writer knows no projection.
pub type ToLonLat<'a> = &'a dyn Fn(Point2) -> (f64, f64);

/// A point as written: lon/lat to 7 decimals (about a centimetre, as OSM stores coordinates).
pub fn written(f: ToLonLat, p: Point2) -> [f64; 2] {
    let (lon, lat) = f(p);
    let r = |v: f64| (v * 1e7).round() / 1e7;
    [r(lon), r(lat)]
}

fn coord(f: ToLonLat, p: Point2) -> Value {
    json!(written(f, p))
}

/// A polygon's ring as written, closed: its points rounded, and a point rounded onto the one
/// before it left out (a repeated point is a self-intersection to GEOS).
pub fn written_ring(f: ToLonLat, ring: &[Point2]) -> Vec<[f64; 2]> {
    let mut out: Vec<[f64; 2]> = Vec::with_capacity(ring.len() + 1);
    for p in ring {
        let c = written(f, *p);
        if out.last() != Some(&c) {
            out.push(c);
        }
    }
    while out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    if let Some(first) = out.first().copied() {
        out.push(first);
    }
    out
}

fn line(f: ToLonLat, pts: &[Point2]) -> Value {
    json!({"type": "LineString", "coordinates": pts.iter().map(|p| coord(f, *p)).collect::<Vec<_>>()})
}

fn polygon(f: ToLonLat, ring: &[Point2]) -> Value {
    json!({"type": "Polygon", "coordinates": [written_ring(f, ring)]})
}

fn sign(s: Sign) -> &'static str {
    match s {
        Sign::Plus => "+",
        Sign::Minus => "-",
    }
}

pub fn write_geojson(net: &Network, to_lonlat: ToLonLat, out: &mut dyn Write) -> io::Result<()> {
    let f = to_lonlat;
    out.write_all(b"{\"type\":\"FeatureCollection\",\"features\":[\n")?;
    let mut first = true;
    let mut feature = |out: &mut dyn Write, geometry: Value, properties: Value| -> io::Result<()> {
        if !first {
            out.write_all(b",\n")?;
        }
        first = false;
        serde_json::to_writer(
            &mut *out,
            &json!({"type": "Feature", "geometry": geometry, "properties": properties}),
        )?;
        Ok(())
    };
    for i in &net.intersections {
        let links: Vec<String> = i
            .links
            .iter()
            .map(|(l, s)| format!("{}{}", l.index(), sign(*s)))
            .collect();
        // The level its roads share (a junction on a bridge lies over what passes under it, as
        // the Seg_Axes' levels say for roads); null where its legs are on different levels (the
        // end of a bridge).
        let mut levels = i.links.iter().map(|(l, _)| net.link_level(*l));
        let first_level = levels.next();
        let level = first_level.filter(|f| levels.all(|x| x == *f));
        feature(
            out,
            polygon(f, &i.polygon),
            json!({
                "layer": "intersections", "id": i.id.index(), "junction": i.junction.index(), "links": links,
                "clamped_corners": i.clamped_corners, "convex_fallback": i.convex_fallback,
                "traffic_signals": i.traffic_signals, "roundabout": i.roundabout, "ilanes": i.ilanes.len(),
                "all_way_stop": i.all_way_stop,
                "layer_index": level.map(|x| x.0), "bridge": level.map(|x| x.1), "tunnel": level.map(|x| x.2),
            }),
        )?;
    }
    for l in &net.links {
        let r = &net.roads[l.road];
        let lanes: Vec<usize> = l.lanes.iter().map(|x| x.index()).collect();
        feature(
            out,
            polygon(f, &l.polygon),
            json!({
                "layer": "links", "id": l.id.index(), "road": r.id.index(), "way_id": r.way_id, "side": format!("{:?}", l.side).to_lowercase(),
                "class": r.attrs.class, "name": r.attrs.name, "lanes": lanes,
                "start_intersection": r.start.map(|x| x.index()), "end_intersection": r.end.map(|x| x.index()),
            }),
        )?;
    }
    for r in &net.roads {
        let a = &r.attrs;
        feature(
            out,
            line(f, &r.seg_axis),
            json!({
                "layer": "seg_axes", "road": r.id.index(), "way_id": r.way_id, "class": a.class, "name": a.name, "ref": a.reference,
                "lanes_forward": a.lanes_forward, "lanes_backward": a.lanes_backward, "oneway": a.oneway,
                "width": (a.width * 100.0).round() / 100.0, "speed_kmh": a.speed_kmh, "layer_index": a.layer,
                "bridge": a.bridge, "tunnel": a.tunnel, "roundabout": a.roundabout,
                "left_link": r.left_link.index(), "right_link": r.right_link.index(),
                "start_intersection": r.start.map(|x| x.index()), "end_intersection": r.end.map(|x| x.index()),
                "driving_side": net.driving_side,
                "sign_at_start": r.sign_at_start, "sign_at_end": r.sign_at_end,
            }),
        )?;
    }
    for l in &net.lanes {
        feature(
            out,
            line(f, &l.centre),
            json!({
                "layer": "lanes", "id": l.id.index(), "road": l.road.index(), "link": l.link.index(), "forward": l.forward,
                "index": l.index_from_kerb, "width": (l.width * 100.0).round() / 100.0,
                "from_intersection": l.from.map(|x| x.index()), "to_intersection": l.to.map(|x| x.index()), "turns": l.turns,
                "allowed": l.allowed, "destination_only": l.destination_only, "speed_kmh": l.speed_kmh,
                "kind": l.kind,
            }),
        )?;
    }
    for il in &net.ilanes {
        feature(
            out,
            line(f, &il.centre),
            json!({
                "layer": "ilanes", "id": il.id.index(), "intersection": il.intersection.index(), "from_lane": il.from.index(), "to_lane": il.to.index(),
                "turn": format!("{:?}", il.turn).to_lowercase(), "length": (il.length * 100.0).round() / 100.0,
                "allowed": il.allowed,
            }),
        )?;
    }
    for c in &net.connectors {
        // Drawn from the middle of one Link's cut line to the other's, across the Intersection.
        let at = |link: roadgen_ir::LinkId| -> Point2 {
            let l = &net.links[link];
            let r = &net.roads[l.road];
            let p = if r.end == Some(c.intersection) {
                *l.boundary.last().expect("boundary")
            } else {
                l.boundary[0]
            };
            let q = if r.end == Some(c.intersection) {
                *r.seg_axis.last().expect("axis")
            } else {
                r.seg_axis[0]
            };
            Point2::new((p.x + q.x) / 2.0, (p.y + q.y) / 2.0)
        };
        feature(
            out,
            line(f, &[at(c.from), at(c.to)]),
            json!({
                "layer": "connectors", "intersection": c.intersection.index(), "from_link": c.from.index(), "to_link": c.to.index(),
            }),
        )?;
    }
    for a in &net.walking_areas {
        feature(
            out,
            polygon(f, &a.polygon),
            json!({
                "layer": "walking_areas", "id": a.id.index(), "intersection": a.intersection.index(),
                "lanes": a.lanes.iter().map(|l| l.index()).collect::<Vec<_>>(),
            }),
        )?;
    }
    for c in &net.crossings {
        // The strip the pedestrians walk: the centre line widened to both sides.
        let (a, b) = (c.centre[0], *c.centre.last().expect("centre"));
        let side = (b - a).unit().left() * (c.width / 2.0);
        feature(
            out,
            polygon(f, &[a - side, b - side, b + side, a + side]),
            json!({
                "layer": "crossings", "id": c.id.index(), "intersection": c.intersection.index(), "road": c.road.index(),
                "from_area": c.from.index(), "to_area": c.to.index(), "kind": c.kind, "width": c.width,
                "foes": c.foes.len(),
            }),
        )?;
    }
    for s in &net.stops {
        feature(
            out,
            line(f, &s.line),
            json!({
                "layer": "stops", "id": s.id.index(), "osm_id": s.node, "name": s.name,
                "kind": s.kind, "lane": s.lane.index(), "start": s.start, "end": s.end,
            }),
        )?;
    }
    out.write_all(b"\n]}\n")
}
