//! The stages by name.

/// The stages, in the order the pipeline runs them. The invariants checked after a stage are
/// chosen by it ([`crate::check`]): what a stage makes is checked from then on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum PassId {
    /// Source ways to the road graph: classes chosen, projected, split at shared nodes.
    Topology,
    /// Junction nodes joined by short roads grouped into one junction.
    Junctions,
    /// A Road per segment, its axis smoothed: the network begins.
    Roads,
    /// Paths mapped on a road's surface moved out beside it.
    Aside,
    /// Roads mapped closer than their widths narrowed.
    Widths,
    /// Junctions joined by a road too short for both Intersections merged (a fixed point).
    MergeShortRoads,
    /// Corners, cuts, Seg_Axes and Intersection polygons.
    Intersections,
    /// The two Links of every road.
    Links,
    /// Overlapping surfaces cut back.
    Clearance,
    /// Link and Intersection outlines cleaned of what a writer's rounding makes invalid.
    Outlines,
    /// L_Lanes.
    Lanes,
    /// Bezier I_Lanes and Connectors.
    ILanes,
    /// Conflicts between I_Lanes and right of way.
    Conflicts,
    /// Walking areas and crossings where sidewalks meet an Intersection.
    Walking,
    /// Public transport stops on their lanes.
    Stops,
    /// Heights: flat Intersections, smooth grade-limited profiles (with a DEM).
    Elevation,
    /// Where the kerbs run: the raised parts of Links and Intersections (when meshes are wanted).
    Kerbs,
    /// The terrain over the extent of DEMs and imagery, for `roadgen terrain` (no roads).
    TerrainExtent,
    /// The terrain as one triangulation with the ground-level roads cut in (with a DEM).
    GroundMesh,
    /// Bridge decks, tunnel portals, markings.
    Surfaces,
}

impl PassId {
    /// What progress reports and invariant errors call the stage.
    pub fn name(self) -> &'static str {
        match self {
            PassId::Topology => "topology",
            PassId::Junctions => "junctions",
            PassId::Roads => "roads",
            PassId::Aside => "aside",
            PassId::Widths => "widths",
            PassId::MergeShortRoads => "merging junctions at short roads",
            PassId::Intersections => "intersections",
            PassId::Links => "links",
            PassId::Clearance => "clearance",
            PassId::Outlines => "outlines",
            PassId::Lanes => "lanes",
            PassId::ILanes => "ilanes",
            PassId::Conflicts => "conflicts",
            PassId::Walking => "walking areas",
            PassId::Stops => "stops",
            PassId::Elevation => "elevation",
            PassId::Kerbs => "kerbs",
            PassId::TerrainExtent => "terrain extent",
            PassId::GroundMesh => "terrain",
            PassId::Surfaces => "surfaces",
        }
    }
}

impl std::fmt::Display for PassId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
