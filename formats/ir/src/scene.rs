//! The 3D model beside the ground mesh (the `surfaces` stage): what stands off the ground or lies on the
//! roads, as triangles, for the mesh writers (glTF, CityJSON) to share.

/// Triangles in local coordinates: x east, y north, height up (metres). Each triangle is
/// counter-clockwise seen from the side it faces.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriMesh {
    pub positions: Vec<[f64; 3]>,
    pub triangles: Vec<[u32; 3]>,
}

impl TriMesh {
    pub fn is_empty(&self) -> bool {
        self.triangles.is_empty()
    }
}

/// What a [`Part`] is: writers give each kind its material (glTF) or semantic surface (CityJSON).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PartKind {
    /// The road surface where the ground mesh does not carry it: bridge decks, tunnels, and every
    /// road when there is no terrain. One part per Link (kept even when empty), the left one first.
    Carriageway,
    /// Painted lines, a little above the surface.
    Marking,
    /// Tram rails along the lanes trams use, a little above the surface (the glTF draws them;
    /// CityJSON's transportation surfaces have no kind for them).
    Rail,
    /// A bridge deck's underside.
    DeckUnderside,
    /// A bridge deck's sides with their parapet (both faces).
    DeckSide,
    /// A tunnel portal's head wall, and the opening in it.
    PortalWall,
    PortalMouth,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    pub kind: PartKind,
    pub mesh: TriMesh,
}

/// The `surfaces` stage's output.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// One entry per road (by index), its parts in drawing order; only carriageways may be empty.
    pub roads: Vec<Vec<Part>>,
    /// One entry per Intersection (by index): its surface, flat at its height, where the ground
    /// mesh does not carry it (no terrain, or an Intersection of bridges); `None` where the ground
    /// mesh has it, and under the mountain (every leg in a tunnel) when there is a terrain.
    pub intersections: Vec<Option<TriMesh>>,
    /// One entry per Intersection (by index): the rails of its I_Lanes that admit trams, on its
    /// surface; empty where none does.
    pub intersection_rails: Vec<TriMesh>,
}
