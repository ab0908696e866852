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
        if g.surfaces.len() != g.triangles.len() {
            v.add(|| "ground mesh: not one surface per triangle".into());
        }
    }
    if let Some(s) = &net.scene {
        if s.roads.len() != net.roads.len()
            || s.intersections.len() != net.intersections.len()
            || s.intersection_rails.len() != net.intersections.len()
        {
            v.add(|| "scene: not one entry per road and per Intersection".into());
        }
        for (r, parts) in s.roads.iter().enumerate() {
            for part in parts {
                mesh(
                    &format!("road {r} {:?}", part.kind),
                    &part.mesh.positions,
                    &part.mesh.triangles,
                    v,
                );
            }
        }
        for (i, m) in s.intersections.iter().enumerate() {
            if let Some(m) = m {
                mesh(&format!("intersection {i}"), &m.positions, &m.triangles, v);
            }
        }
        for (i, m) in s.intersection_rails.iter().enumerate() {
            mesh(
                &format!("intersection {i} rails"),
                &m.positions,
                &m.triangles,
                v,
            );
        }
    }
    violations
}
