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

    /// Adds `other`'s triangles (with their own vertices).
    pub fn append(&mut self, other: TriMesh) {
        let base = self.positions.len() as u32;
        self.positions.extend(other.positions);
        self.triangles
            .extend(other.triangles.into_iter().map(|t| t.map(|i| base + i)));
    }
}

/// What a [`Part`] is: writers give each kind its material (glTF) or semantic surface (CityJSON).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PartKind {
    /// The road surface where the ground mesh does not carry it: bridge decks, tunnels, and every
    /// road when there is no terrain; behind a kerb, the [`PartKind::Walkway`] beside it. In a
    /// road's parts: one per Link (kept even when empty), the left one first.
    Carriageway,
    /// A sidewalk, cycle track or walking area behind the kerb, [`crate::KERB_HEIGHT`] above
    /// the carriageway, where the ground mesh does not carry it.
    Walkway,
    /// The kerb's upright face from a walkway down to the carriageway (facing the carriageway).
    Kerb,
    /// Painted lines and zebra crossings' stripes, a little above the surface.
    Marking,
    /// A cycle lane's coloured surface on the carriageway, lifted like the markings.
    CycleLane,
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
    /// One entry per Intersection (by index), its parts in drawing order, none empty: its
    /// carriageway and walkways (with their kerbs), flat at its height, where the ground mesh
    /// does not carry it (no terrain, or an Intersection of bridges; none under the mountain,
    /// every leg in a tunnel, when there is a terrain); its crossings' stripes; the rails of its
    /// I_Lanes that admit trams.
    pub intersections: Vec<Vec<Part>>,
}
