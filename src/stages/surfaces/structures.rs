//! What stands off the ground: bridge decks (the road surface, its underside and its sides) and
//! tunnel portals (a head wall with the mouth, where a road goes underground; the tunnel itself is
//! not modelled through the mountain).

use super::mesh::{add_polygon, add_quad, at};
use roadgen_ir::{LinkId, Network, Point2, Road, TriMesh};

/// Depth of a deck below its surface, and the parapet above it (metres).
pub const DECK_DEPTH: f64 = 1.0;
const PARAPET: f64 = 0.9;
/// A portal's opening above the road, its wall above that and beside the road (metres).
const CLEARANCE: f64 = 5.0;
const LINTEL: f64 = 1.5;
const PIER: f64 = 1.5;

fn height(road: &Road, p: Point2) -> f64 {
    road.surface_height(p).unwrap_or(0.0)
}

/// Under one Link of a bridge deck: its underside, and its outer side with the parapet.
pub fn deck_structure(net: &Network, road: &Road, link: LinkId) -> (TriMesh, TriMesh) {
    let l = &net.links[link];
    let mut underside = TriMesh::default();
    let mut sides = TriMesh::default();
    add_polygon(
        &mut underside,
        &l.polygon,
        |p| height(road, p) - DECK_DEPTH,
        false,
    );
    for w in l.boundary.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (ha, hb) = (height(road, a), height(road, b));
        // Both faces: the side is seen from outside and the parapet from the road.
        let outer = [
            at(a, ha - DECK_DEPTH),
            at(b, hb - DECK_DEPTH),
            at(b, hb + PARAPET),
            at(a, ha + PARAPET),
        ];
        add_quad(&mut sides, outer);
        add_quad(&mut sides, [outer[1], outer[0], outer[3], outer[2]]);
    }
    (underside, sides)
}

/// Portals at the ends of a tunnel road where it comes out (a dead end, or an Intersection with a
/// leg that is not in a tunnel): the wall and the mouth.
pub fn portals(net: &Network, road: &Road) -> (TriMesh, TriMesh) {
    let mut wall = TriMesh::default();
    let mut mouth = TriMesh::default();
    let (left, right) = (
        &net.links[road.left_link].boundary,
        &net.links[road.right_link].boundary,
    );
    let (Some(profile), false, false) = (&road.profile, left.is_empty(), right.is_empty()) else {
        return (wall, mouth);
    };
    for (end, at_start) in [(road.start, true), (road.end, false)] {
        let comes_out = end.is_none_or(|i| {
            net.intersections[i]
                .links
                .iter()
                .any(|(l, _)| !net.roads[net.links[*l].road.index()].attrs.tunnel)
        });
        if !comes_out {
            continue;
        }
        let (a, b, s) = if at_start {
            (left[0], right[0], road.cut_start)
        } else {
            (*left.last().unwrap(), *right.last().unwrap(), road.cut_end)
        };
        let h = profile.height_at(s);
        let along = Point2::new(b.x - a.x, b.y - a.y).unit();
        let (aa, bb) = (
            Point2::new(a.x - along.x * PIER, a.y - along.y * PIER),
            Point2::new(b.x + along.x * PIER, b.y + along.y * PIER),
        );
        let top = h + CLEARANCE + LINTEL;
        for (p, q, lo, hi) in [(aa, a, h, top), (b, bb, h, top), (a, b, h + CLEARANCE, top)] {
            add_quad(&mut wall, [at(p, lo), at(q, lo), at(q, hi), at(p, hi)]);
        }
        add_quad(
            &mut mouth,
            [
                at(a, h),
                at(b, h),
                at(b, h + CLEARANCE),
                at(a, h + CLEARANCE),
            ],
        );
    }
    (wall, mouth)
}
