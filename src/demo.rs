//! The embedded demo: a small fictional hill town authored for roadgen (`demo/make_hilltown.py`
//! writes `demo/hilltown.osm`), and a DEM of its hill computed here, so `roadgen demo` works on a
//! fresh clone with no other files, in 3D.

use roadgen_ir::SourceDem;

/// OSM XML of the town.
pub const HILLTOWN_OSM: &str = include_str!("demo/hilltown.osm");
pub const NAME: &str = "hilltown";

/// The town square, where the layout's metres are measured from.
const SQUARE_LONLAT: (f64, f64) = (6.0, 45.0);
const CELL: f64 = 10.0;
/// Half the side of the DEM's square (metres).
const EXTENT: f64 = 1500.0;

/// Terrain height (m) at `(x, y)` metres from the square: a hill to the north, a valley floor
/// rising gently northwards, and a river bed under the bridge at y = -380.
pub fn terrain_height(x: f64, y: f64) -> f64 {
    let hill = 60.0 * (-(x * x + (y - 500.0).powi(2)) / (2.0 * 300.0_f64.powi(2))).exp();
    let river = -10.0 * (-(y + 380.0).powi(2) / (2.0 * 20.0_f64.powi(2))).exp();
    620.0 + 0.04 * y + hill + river
}

/// The hill's DEM in longitude/latitude (EPSG:4326), 10 m cells, 1.5 km around the square: the
/// demo writes it beside its OSM file and builds with it.
pub fn dem() -> SourceDem {
    let (lon0, lat0) = SQUARE_LONLAT;
    let m_per_deg_lat = 111_320.0;
    let m_per_deg_lon = m_per_deg_lat * lat0.to_radians().cos();
    let (dx, dy) = (CELL / m_per_deg_lon, CELL / m_per_deg_lat);
    let cells = (2.0 * EXTENT / CELL) as usize + 1;
    let (x0, y0) = (lon0 - EXTENT / m_per_deg_lon, lat0 + EXTENT / m_per_deg_lat);
    let mut values = Vec::with_capacity(cells * cells);
    for row in 0..cells {
        let lat = y0 - row as f64 * dy;
        for col in 0..cells {
            let lon = x0 + col as f64 * dx;
            let (x, y) = ((lon - lon0) * m_per_deg_lon, (lat - lat0) * m_per_deg_lat);
            values.push(terrain_height(x, y) as f32);
        }
    }
    SourceDem {
        crs: roadgen_ir::SourceCrs::Epsg(4326),
        cols: cells,
        rows: cells,
        x0,
        y0,
        dx,
        dy,
        values,
    }
}
