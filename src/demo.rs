//! The embedded demo: a small fictional hill town authored for roadgen (`demo/make_hilltown.py`
//! writes `demo/hilltown.osm`), and a DEM of its hill computed here, so `roadgen demo` works on a
//! fresh clone with no other files.

use crate::projection::LocalProjection;
use roadgen_ir::{Georef, Point2, Raster};

/// OSM XML of the town.
pub const HILLTOWN_OSM: &str = include_str!("demo/hilltown.osm");
pub const NAME: &str = "hilltown";

/// The town square, where the layout's metres are measured from.
const SQUARE_LONLAT: (f64, f64) = (6.0, 45.0);
const CELL: f64 = 10.0;
const MARGIN: f64 = 150.0;

/// Terrain height (m) at `(x, y)` metres from the square: a hill to the north, a valley floor
/// rising gently northwards, and a river bed under the bridge at y = -380.
pub fn terrain_height(x: f64, y: f64) -> f64 {
    let hill = 60.0 * (-(x * x + (y - 500.0).powi(2)) / (2.0 * 300.0_f64.powi(2))).exp();
    let river = -10.0 * (-(y + 380.0).powi(2) / (2.0 * 20.0_f64.powi(2))).exp();
    620.0 + 0.04 * y + hill + river
}

/// A DEM over the network's extent plus a margin, in its local CRS, on a 10 m grid.
pub fn dem(georef: &Georef) -> Raster {
    let square = LocalProjection::new(georef.epsg, Point2::new(SQUARE_LONLAT.0, SQUARE_LONLAT.1))
        .and_then(|p| p.forward(SQUARE_LONLAT.0, SQUARE_LONLAT.1))
        .map(|q| Point2::new(q.x - georef.origin.x, q.y - georef.origin.y))
        .expect("the demo's CRS is a UTM zone");
    let b = georef.local_bbox;
    let (x0, y0) = (b.min_x - MARGIN, b.min_y - MARGIN);
    let cols = ((b.max_x + MARGIN - x0) / CELL).ceil() as usize;
    let rows = ((b.max_y + MARGIN - y0) / CELL).ceil() as usize;
    let mut values = Vec::with_capacity(cols * rows);
    for row in 0..rows {
        let y = y0 + (rows - row) as f64 * CELL - CELL / 2.0;
        for col in 0..cols {
            let x = x0 + (col as f64 + 0.5) * CELL;
            values.push(terrain_height(x - square.x, y - square.y) as f32);
        }
    }
    Raster {
        cols,
        rows,
        x0,
        y0,
        dx: CELL,
        dy: CELL,
        values,
    }
}
