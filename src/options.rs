use crate::typemap::Typemap;
use roadgen_ir::SourceCrs;

/// Everything the generation can be told, with netconvert-like defaults.
#[derive(Clone, Debug)]
pub struct BuildOptions {
    pub typemap: Typemap,
    /// Classes to include even where the typemap says they are not drivable (`--classes`).
    pub extra_classes: Vec<String>,
    /// EPSG code of the local metric CRS; `None`: the UTM zone of the data's centre.
    pub crs: Option<u32>,
    /// Overrides the CRS the reader found (shapefiles with an unreadable `.prj`).
    pub source_crs: Option<SourceCrs>,
    /// Junction nodes joined by a road shorter than this (metres) form one junction; 0 disables.
    pub junction_join: f64,
    /// Ways that reference nodes missing from the file are cut at them instead of failing.
    pub allow_missing_nodes: bool,
    /// Douglas–Peucker tolerance for Link boundaries (metres).
    pub simplify_tolerance: f64,
    /// DEM files (GeoTIFF, SRTM .hgt / .hgt.zip); the first that covers a point gives its height.
    /// Empty (and no `flat_outside`): the network stays flat (no heights).
    pub dems: Vec<std::path::PathBuf>,
    /// Height for road points no DEM covers; `None`: such points are an error. Without DEMs, the
    /// ground is flat at this height (a network in 3D, with a terrain mesh).
    pub flat_outside: Option<f64>,
    /// Build the 3D meshes: the terrain (`ground_mesh` stage, with a DEM) and the decks,
    /// portals and markings (`surfaces` stage). Only the mesh outputs (glTF, CityJSON) need them; the command
    /// line turns this off for runs without one, as the terrain is the longest stage.
    pub terrain_mesh: bool,
    /// Larger side of the terrain's texture in pixels (glTF).
    pub texture_size: u32,
    /// Imagery draped over the terrain (GeoTIFF, or PNG / JPEG with a world file); without it,
    /// a hillshade of the DEM.
    pub imagery: Option<std::path::PathBuf>,
    /// The imagery's CRS when a world file gives its position, or to replace what a GeoTIFF's
    /// GeoKeys say.
    pub imagery_crs: Option<u32>,
    /// The CRS of the GeoTIFF DEMs, replacing what their GeoKeys say (for files that say nothing
    /// or say it wrongly).
    pub dem_crs: Option<u32>,
    /// The side of the road traffic keeps to (`--driving-side`); `None`: the side of the country
    /// the data lies in ([`crate::driving_side`]).
    pub driving_side: Option<roadgen_ir::DrivingSide>,
    /// Sidewalks beside the carriageways: from `sidewalk=*` tags, else the typemap's guess for the
    /// class (`sidewalks`, on roads of 50 km/h or less, as netconvert's `--sidewalks.guess`).
    /// With them, verges, walking areas, crossings. Off by default: they widen every road they
    /// are on, which a network for motor traffic alone does not want.
    pub sidewalks: bool,
    /// Cycle lanes and tracks where `cycleway=*` tags map them (as netconvert's
    /// `--osm.bike-access`), and, when guessed, where the typemap's class has them; with their
    /// I_Lanes through Intersections.
    pub cycleways: Cycleways,
    /// Public transport stops (`highway=bus_stop`, platforms, stop positions, tram stops) on
    /// the lanes their vehicles stop in.
    pub stops: bool,
}

/// Which cycle lanes a build has.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Cycleways {
    /// None: bicycles share the carriageway.
    #[default]
    None,
    /// Those OSM maps.
    Mapped,
    /// Those OSM maps, and guessed ones on roads with none mapped of the typemap's `cycle_lanes`
    /// classes (as netconvert's `--bikelanes.guess`): a painted lane at each kerb, so bicycles
    /// do not hold up the cars behind them.
    Guessed,
}

impl Cycleways {
    pub fn any(self) -> bool {
        self != Cycleways::None
    }
}

impl Default for BuildOptions {
    fn default() -> Self {
        Self {
            typemap: Typemap::built_in(),
            extra_classes: Vec::new(),
            crs: None,
            source_crs: None,
            junction_join: 10.0,
            allow_missing_nodes: false,
            simplify_tolerance: 0.05,
            dems: Vec::new(),
            flat_outside: None,
            terrain_mesh: true,
            texture_size: 2048,
            imagery: None,
            sidewalks: false,
            cycleways: Cycleways::None,
            stops: false,
            imagery_crs: None,
            dem_crs: None,
            driving_side: None,
        }
    }
}

impl BuildOptions {
    pub fn is_included(&self, class: &str) -> bool {
        self.typemap.class(class).is_some_and(|c| c.drivable)
            || self.extra_classes.iter().any(|c| c == class)
    }
}
