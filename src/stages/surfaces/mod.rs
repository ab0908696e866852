//! Stage `surfaces`: the 3D model beside the ground mesh, as triangles in the IR ([`Scene`]), so the
//! mesh writers (glTF, CityJSON) draw the same decks, portals and markings: bridge decks with
//! their underside and sides, tunnel portals, the road surfaces the ground mesh does not carry,
//! and the lane markings. Runs after the ground mesh, when an output needs meshes.

mod markings;
mod structures;

use crate::BuildError;
use crate::stages::{Built, Context};
use rayon::prelude::*;
use roadgen_ir::{Intersection, Network, Part, PartKind, Point2, Road, Scene, Surface, TriMesh};
use std::collections::BTreeSet;

pub fn run(_: &mut Context, b: &mut Built) -> Result<(), BuildError> {
    let net = &mut b.network;
    let in_ground: BTreeSet<Surface> = net
        .ground_mesh
        .as_ref()
        .map(|g| g.surfaces.iter().copied().collect())
        .unwrap_or_default();
    // Each road and Intersection on its own, in parallel (rayon keeps the order).
    let roads = net
        .roads
        .par_iter()
        .map(|r| road_parts(net, r, &in_ground))
        .collect();
    let intersections = net
        .intersections
        .par_iter()
        .map(|i| intersection_surface(net, i, &in_ground))
        .collect();
    net.scene = Some(Scene {
        roads,
        intersections,
    });
    Ok(())
}

/// A road's parts: a tunnel's carriageway and portals; else its deck where the ground mesh does
/// not carry it (with the underside and sides of a bridge), and its markings.
fn road_parts(net: &Network, r: &Road, in_ground: &BTreeSet<Surface>) -> Vec<Part> {
    let mut parts = Vec::new();
    let mut push = |kind, mesh: TriMesh| {
        // A carriageway stays even when empty, so its place tells its Link.
        if !mesh.is_empty() || kind == PartKind::Carriageway {
            parts.push(Part { kind, mesh });
        }
    };
    let links = [r.left_link, r.right_link];
    if r.attrs.tunnel {
        for link in links {
            push(PartKind::Carriageway, structures::deck(net, r, link));
        }
        let (wall, mouth) = structures::portals(net, r);
        push(PartKind::PortalWall, wall);
        push(PartKind::PortalMouth, mouth);
        return parts;
    }
    let on_ground = links.iter().any(|l| in_ground.contains(&Surface::Link(*l)));
    if r.attrs.is_elevated() || !on_ground {
        for link in links {
            push(PartKind::Carriageway, structures::deck(net, r, link));
        }
    }
    if r.attrs.is_elevated() {
        for link in links {
            let (underside, sides) = structures::deck_structure(net, r, link);
            push(PartKind::DeckUnderside, underside);
            push(PartKind::DeckSide, sides);
        }
    }
    push(PartKind::Marking, markings::markings(net, r));
    parts
}

/// An Intersection's flat surface where the ground mesh does not carry it; none under the
/// mountain (every leg in a tunnel) when there is a terrain.
fn intersection_surface(
    net: &Network,
    i: &Intersection,
    in_ground: &BTreeSet<Surface>,
) -> Option<TriMesh> {
    if in_ground.contains(&Surface::Intersection(i.id)) {
        return None;
    }
    let underground = i
        .links
        .iter()
        .all(|(l, _)| net.roads[net.links[*l].road.index()].attrs.tunnel);
    if underground && net.ground_mesh.is_some() {
        return None;
    }
    let mut m = TriMesh::default();
    add_polygon(&mut m, &i.polygon, |_| i.height.unwrap_or(0.0), true);
    Some(m)
}

/// Adds a simple polygon (any orientation, closing point repeated or not) with a height per
/// vertex, facing up or down. On earcut: the invariants hold the polygons simple.
pub(super) fn add_polygon(
    m: &mut TriMesh,
    ring: &[Point2],
    height: impl Fn(Point2) -> f64,
    up: bool,
) {
    let ring = match ring {
        [first, .., last] if first == last => &ring[..ring.len() - 1],
        _ => ring,
    };
    if ring.len() < 3 {
        return;
    }
    let base = m.positions.len() as u32;
    let flat: Vec<[f64; 2]> = ring.iter().map(|p| [p.x, p.y]).collect();
    let mut tris: Vec<u32> = Vec::new();
    earcut::Earcut::new().earcut(flat.iter().copied(), &[], &mut tris);
    for p in ring {
        m.positions.push([p.x, p.y, height(*p)]);
    }
    for t in tris.chunks(3) {
        let (a, b, c) = (
            ring[t[0] as usize],
            ring[t[1] as usize],
            ring[t[2] as usize],
        );
        let ccw = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0.0;
        let (i, j) = if ccw == up {
            (t[1], t[2])
        } else {
            (t[2], t[1])
        };
        m.triangles.push([base + t[0], base + i, base + j]);
    }
}

/// Adds a quad `a b c d` (counter-clockwise seen from the side it faces) as two triangles.
pub(super) fn add_quad(m: &mut TriMesh, corners: [[f64; 3]; 4]) {
    let base = m.positions.len() as u32;
    m.positions.extend(corners);
    m.triangles
        .extend([[base, base + 1, base + 2], [base, base + 2, base + 3]]);
}

/// A local point at a height.
pub(super) fn at(p: Point2, h: f64) -> [f64; 3] {
    [p.x, p.y, h]
}
