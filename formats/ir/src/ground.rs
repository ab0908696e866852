//! The ground as a surface: one triangulation of the terrain with the road area cut into it, so
//! the roads and the terrain share their seam (the `ground_mesh` stage), and the picture draped over it.

use crate::{BBox, IntersectionId, LinkId};

/// What a triangle of the [`GroundMesh`] is part of.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Surface {
    /// Terrain, including the cut and fill slopes beside the roads and the ground under bridges.
    Terrain,
    Link(LinkId),
    Intersection(IntersectionId),
}

/// How a triangle of the [`GroundMesh`] lies on what it is part of.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Paving {
    /// The terrain, a carriageway, an Intersection's carriageway (its crossings included): at
    /// the surface's own height.
    Flush,
    /// A sidewalk or cycle track behind the kerb, or a walking area joining them:
    /// [`crate::KERB_HEIGHT`] above the surface it is part of.
    Raised,
    /// A kerb's face: the upright step from a raised triangle down to the carriageway beside
    /// it, part of what the carriageway is part of.
    Kerb,
}

/// Terrain and ground-level road surfaces as one mesh: every edge between a road triangle and a
/// terrain triangle joins the same two vertices on both sides, so the surface is watertight.
/// Roads on bridges are not in it (they pass over it) and tunnels run under it.
#[derive(Clone, Debug, PartialEq)]
pub struct GroundMesh {
    /// Local x, y and height (metres).
    pub positions: Vec<[f64; 3]>,
    /// Counter-clockwise seen from above.
    pub triangles: Vec<[u32; 3]>,
    /// One per triangle.
    pub surfaces: Vec<Surface>,
    /// One per triangle: the kerbs step the sheet up to the raised walkways and down again, so
    /// it stays watertight.
    pub pavings: Vec<Paving>,
    /// The rectangle the terrain covers (local).
    pub extent: BBox,
    /// The picture draped over the terrain, when there is one.
    pub texture: Option<Ortho>,
}

impl GroundMesh {
    /// The triangles' indices by what they are part of.
    pub fn faces_by_surface(&self) -> std::collections::BTreeMap<Surface, Vec<usize>> {
        let mut out: std::collections::BTreeMap<Surface, Vec<usize>> = Default::default();
        for (f, s) in self.surfaces.iter().enumerate() {
            out.entry(*s).or_default().push(f);
        }
        out
    }
}

/// A north-up RGB picture on the local grid: pixel (col, row) covers
/// `[west + col·dx, west + (col+1)·dx] × [north − (row+1)·dy, north − row·dy]`. Pixels need not
/// be square: both sides are powers of two, as textures are best in every viewer.
#[derive(Clone, Debug, PartialEq)]
pub struct Ortho {
    pub west: f64,
    pub north: f64,
    pub dx: f64,
    pub dy: f64,
    pub cols: usize,
    pub rows: usize,
    /// Row-major RGB, north row first.
    pub rgb: Vec<u8>,
    /// Where the colours come from ("imagery FILE" or "hillshade").
    pub source: String,
    /// Pixels that came from the imagery (the rest are hillshade); 0 for a hillshade.
    pub draped: usize,
}

impl Ortho {
    /// Texture coordinates of a local point: u east, v south, 0..1 over the picture.
    pub fn uv(&self, x: f64, y: f64) -> [f64; 2] {
        [
            (x - self.west) / (self.cols as f64 * self.dx),
            (self.north - y) / (self.rows as f64 * self.dy),
        ]
    }
}
