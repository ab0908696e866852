//! What stands off the ground: bridge decks (the road surface, its underside and its sides) and
//! tunnel portals (a head wall with the mouth, where a road goes underground; the tunnel itself is
//! not drawn through the mountain).

use crate::mesh::{Mesh, gl};
use roadgen_ir::{Network, Point2, Road};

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

/// A bridge road's deck surface (its two Links), and its underside and sides.
pub fn bridge(net: &Network, road: &Road) -> (Mesh, Mesh) {
    let mut deck = Mesh::default();
    let mut sides = Mesh::default();
    for link in [road.left_link, road.right_link] {
        let l = &net.links[link.0 as usize];
        deck.add_polygon(&l.polygon, |p| height(road, p));
        sides.add_polygon_facing(&l.polygon, |p| height(road, p) - DECK_DEPTH, false);
        for w in l.boundary.windows(2) {
            let (a, b) = (w[0], w[1]);
            let (ha, hb) = (height(road, a), height(road, b));
            // Both faces: the side is seen from outside and the parapet from the road.
            let outer = [
                gl(a, ha - DECK_DEPTH),
                gl(b, hb - DECK_DEPTH),
                gl(b, hb + PARAPET),
                gl(a, ha + PARAPET),
            ];
            sides.add_quad(outer);
            sides.add_quad([outer[1], outer[0], outer[3], outer[2]]);
        }
    }
    (deck, sides)
}

/// Portals at the ends of a tunnel road where it comes out (a dead end, or an Intersection with a
/// leg that is not in a tunnel): the wall and the mouth.
pub fn portals(net: &Network, road: &Road) -> (Mesh, Mesh) {
    let mut wall = Mesh::default();
    let mut mouth = Mesh::default();
    let (left, right) = (
        &net.links[road.left_link.0 as usize].boundary,
        &net.links[road.right_link.0 as usize].boundary,
    );
    let (Some(profile), false, false) = (&road.profile, left.is_empty(), right.is_empty()) else {
        return (wall, mouth);
    };
    for (end, at_start) in [(road.start, true), (road.end, false)] {
        let comes_out = end.is_none_or(|i| {
            net.intersections[i.0 as usize].links.iter().any(|(l, _)| {
                !net.roads[net.links[l.0 as usize].road.0 as usize]
                    .attrs
                    .tunnel
            })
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
        let along = crate::unit(Point2::new(b.x - a.x, b.y - a.y));
        let (aa, bb) = (
            Point2::new(a.x - along.x * PIER, a.y - along.y * PIER),
            Point2::new(b.x + along.x * PIER, b.y + along.y * PIER),
        );
        let top = h + CLEARANCE + LINTEL;
        for (p, q, lo, hi) in [(aa, a, h, top), (b, bb, h, top), (a, b, h + CLEARANCE, top)] {
            wall.add_quad([gl(p, lo), gl(q, lo), gl(q, hi), gl(p, hi)]);
        }
        mouth.add_quad([
            gl(a, h),
            gl(b, h),
            gl(b, h + CLEARANCE),
            gl(a, h + CLEARANCE),
        ]);
    }
    (wall, mouth)
}
