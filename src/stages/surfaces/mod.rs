//! Stage `surfaces`: the 3D model beside the ground mesh, as triangles in the IR ([`Scene`]), so the
//! mesh writers (glTF, CityJSON) draw the same decks, portals and markings: bridge decks with
//! their underside and sides, tunnel portals, the road surfaces the ground mesh does not carry,
//! and the lane markings and tram rails (along the lanes and through the Intersections). Runs after the ground mesh, when an output needs meshes.

mod markings;
mod mesh;
mod structures;

use crate::BuildError;
use crate::stages::{Built, Context};
use mesh::add_polygon;
use rayon::prelude::*;
use roadgen_ir::{Intersection, Network, Part, PartKind, Road, Scene, Surface, TriMesh};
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
    let intersection_rails = net
        .intersections
        .par_iter()
        .map(|i| markings::intersection_rails(net, i))
        .collect();
    net.scene = Some(Scene {
        roads,
        intersections,
        intersection_rails,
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
    push(PartKind::Rail, markings::rails(net, r));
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
