//! Stage `surfaces`: the 3D model beside the ground mesh, as triangles in the IR ([`Scene`]), so the
//! mesh writers (glTF, CityJSON) draw the same decks, portals and markings: bridge decks with
//! their underside and sides, tunnel portals, the road surfaces the ground mesh does not carry,
//! and the lane markings and tram rails (along the lanes and through the Intersections). Runs after the ground mesh, when an output needs meshes.

mod markings;
mod mesh;
mod structures;
mod walkways;

use crate::BuildError;
use crate::stages::{Built, Context};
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
        .map(|i| intersection_parts(net, i, &in_ground))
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
    // Each Link's surface with its walkways and kerbs carved out, at the profile's heights.
    let decks = || {
        let carved: Vec<walkways::Carved> = links
            .iter()
            .map(|l| {
                let link = &net.links[*l];
                walkways::carve(&link.polygon, &link.raised, |p| {
                    r.surface_height(p).unwrap_or(0.0)
                })
            })
            .collect();
        let mut out: Vec<(PartKind, TriMesh)> = Vec::new();
        let (mut walkway, mut kerb) = (TriMesh::default(), TriMesh::default());
        for c in carved {
            out.push((PartKind::Carriageway, c.carriageway));
            walkway.append(c.walkway);
            kerb.append(c.kerb);
        }
        out.extend([(PartKind::Walkway, walkway), (PartKind::Kerb, kerb)]);
        out
    };
    if r.attrs.tunnel {
        for (kind, mesh) in decks() {
            push(kind, mesh);
        }
        let (wall, mouth) = structures::portals(net, r);
        push(PartKind::PortalWall, wall);
        push(PartKind::PortalMouth, mouth);
        return parts;
    }
    let on_ground = links.iter().any(|l| in_ground.contains(&Surface::Link(*l)));
    if r.attrs.is_elevated() || !on_ground {
        for (kind, mesh) in decks() {
            push(kind, mesh);
        }
    }
    if r.attrs.is_elevated() {
        for link in links {
            let (underside, sides) = structures::deck_structure(net, r, link);
            push(PartKind::DeckUnderside, underside);
            push(PartKind::DeckSide, sides);
        }
    }
    push(PartKind::CycleLane, markings::cycle_lanes(net, r));
    push(PartKind::Marking, markings::markings(net, r));
    push(PartKind::Rail, markings::rails(net, r));
    parts
}

/// An Intersection's parts: its flat surface with its walkways and kerbs where the ground mesh
/// does not carry it (none under the mountain, every leg in a tunnel, when there is a terrain),
/// its crossings' stripes and its rails.
fn intersection_parts(net: &Network, i: &Intersection, in_ground: &BTreeSet<Surface>) -> Vec<Part> {
    let underground = i
        .links
        .iter()
        .all(|(l, _)| net.roads[net.links[*l].road.index()].attrs.tunnel);
    let mut parts = Vec::new();
    let mut push = |kind, mesh: TriMesh| {
        if !mesh.is_empty() {
            parts.push(Part { kind, mesh });
        }
    };
    let drawn_elsewhere = in_ground.contains(&Surface::Intersection(i.id))
        || (underground && net.ground_mesh.is_some());
    if !drawn_elsewhere {
        let c = walkways::carve(&i.polygon, &i.raised, |_| i.height.unwrap_or(0.0));
        push(PartKind::Carriageway, c.carriageway);
        push(PartKind::Walkway, c.walkway);
        push(PartKind::Kerb, c.kerb);
    }
    push(PartKind::Marking, markings::crossing_stripes(net, i));
    push(PartKind::Rail, markings::intersection_rails(net, i));
    parts
}
