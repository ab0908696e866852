//! Invariants of the meshes (ground mesh and scene), from the `ground_mesh` stage on.

use super::violations::Violations;
use roadgen_ir::Network;

/// The ground mesh and the scene: indices in range, finite positions, one entry per triangle,
/// road and Intersection, so the mesh writers can index them without checking.
pub fn check(net: &Network) -> Violations {
    let mut violations = Violations::default();
    let v = &mut violations;
    fn mesh(name: &str, positions: &[[f64; 3]], triangles: &[[u32; 3]], v: &mut Violations) {
        if let Some(p) = positions.iter().find(|p| p.iter().any(|c| !c.is_finite())) {
            v.add(|| format!("{name}: a vertex is not finite: {p:?}"));
        }
        let n = positions.len() as u32;
        if let Some(t) = triangles.iter().find(|t| t.iter().any(|&i| i >= n)) {
            v.add(|| format!("{name}: triangle {t:?} beyond its {n} vertices"));
        }
    }
    if let Some(g) = &net.ground_mesh {
        mesh("ground mesh", &g.positions, &g.triangles, v);
        if g.surfaces.len() != g.triangles.len() || g.pavings.len() != g.triangles.len() {
            v.add(|| "ground mesh: not one surface and paving per triangle".into());
        }
    }
    if let Some(s) = &net.scene {
        if s.roads.len() != net.roads.len() || s.intersections.len() != net.intersections.len() {
            v.add(|| "scene: not one entry per road and per Intersection".into());
        }
        let roads = s.roads.iter().enumerate().map(|(k, p)| ("road", k, p));
        let intersections = s
            .intersections
            .iter()
            .enumerate()
            .map(|(k, p)| ("intersection", k, p));
        for (what, k, parts) in roads.chain(intersections) {
            for part in parts {
                let name = format!("{what} {k} {:?}", part.kind);
                mesh(&name, &part.mesh.positions, &part.mesh.triangles, v);
            }
        }
    }
    violations
}

/// The raised parts (`kerbs` stage on): simple counter-clockwise rings inside their surface, so
/// the mesh stages can carve them out of it.
pub fn check_raised(net: &Network) -> Violations {
    use crate::geometry::polygon;
    let mut v = Violations::default();
    let links = net
        .links
        .iter()
        .map(|l| (format!("link {}", l.id.index()), &l.polygon, &l.raised));
    let intersections = net.intersections.iter().map(|i| {
        (
            format!("intersection {}", i.id.index()),
            &i.polygon,
            &i.raised,
        )
    });
    for (name, owner, raised) in links.chain(intersections) {
        for ring in raised {
            let inside = ring.iter().all(|p| {
                polygon::contains(owner, *p) || polygon::distance_to_boundary(owner, *p) <= 1e-3
            });
            if ring.len() < 3 || polygon::signed_area2(ring) <= 0.0 || !polygon::is_simple(ring) {
                v.add(|| format!("{name}: a raised part is not a simple counter-clockwise ring"));
            } else if !inside {
                v.add(|| format!("{name}: a raised part reaches outside its surface"));
            }
        }
    }
    v
}
