//! What the ground mesh stage measures of what it built, for the report.

use roadgen_ir::{GroundMesh, Surface};

/// What the ground mesh stage built, for the report.
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct TerrainStats {
    pub vertices: u64,
    pub triangles: u64,
    /// Triangles that are road surface (ground-level Links and Intersections).
    pub road_triangles: u64,
    /// Edges between road and terrain, DEM samples and slope toes put in.
    pub seam_pieces: u64,
    pub dem_samples: u64,
    pub toes: u64,
    /// Toes that reached `MAX_TOE` before the ground (the slope is steeper there).
    pub slopes_steepened: u64,
    /// The largest height between a road edge and the ground at its toe (metres), and where.
    pub largest_cut_fill: f64,
    pub largest_cut_fill_at: [f64; 2],
    /// Outline pieces that could not be made constraints, or outlines the fill ran out of: the
    /// sum, and each.
    pub outlines_not_closed: u64,
    pub outline_pieces_skipped: u64,
    pub fills_cut_by_polygon: u64,
    /// Degenerate triangles repaired out of the mesh (edges collapsed, slivers flipped) and
    /// those left.
    pub repaired: crate::geometry::mesh_repair::Repaired,
    /// Triangles of the kerbs' faces, stepping the sheet up to the raised walkways.
    pub kerb_faces: u64,
    /// The picture: "hillshade" or "imagery FILE", its size, and its pixels from the imagery.
    pub texture: String,
    pub texture_size: [usize; 2],
    pub draped_pixels: usize,
}

/// The stage, over the network and its margin, from the DEMs the elevation stage read.
impl TerrainStats {
    pub(super) fn finish(&mut self, mesh: &GroundMesh, not_closed: usize) {
        self.vertices = mesh.positions.len() as u64;
        self.triangles = mesh.triangles.len() as u64;
        self.road_triangles = mesh
            .surfaces
            .iter()
            .filter(|s| **s != Surface::Terrain)
            .count() as u64;
        self.outlines_not_closed = not_closed as u64;
        if let Some(t) = &mesh.texture {
            self.texture = t.source.clone();
            self.texture_size = [t.cols, t.rows];
            self.draped_pixels = t.draped;
        }
    }
}
