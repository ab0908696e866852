//! The DEMs of a build: one or more (each in its own CRS) sampled at points of the network's
//! local CRS. Voids are filled from their neighbours when loaded (and counted); a point no DEM
//! covers has no height, which the elevation stage turns into an error naming the way (or a flat
//! height when the user asked for one).

use crate::projection::{LocalProjection, ProjectionError};
use roadgen_ir::{Georef, Point2, SourceDem};

struct Grid {
    dem: SourceDem,
    /// Lon/lat to the DEM's CRS, for projected DEMs in another CRS than the network's.
    to_grid: Option<LocalProjection>,
    /// The DEM is in the network's own projected CRS.
    same_crs: bool,
}

/// The DEMs as one height field over the network: the first that covers a point gives its height.
pub struct Dems {
    grids: Vec<Grid>,
    local: LocalProjection,
    georef: Georef,
    /// Lon/lat of the nodes of a `LONLAT_CELL` grid over the network, interpolated between: the
    /// projection is affine to well under a centimetre over a cell, and a full inverse projection
    /// per sample was most of the elevation stage's time.
    lonlat_grid: LonLatGrid,
    /// Height for points no DEM covers (`--flat-outside`), or `None`: such points are errors.
    pub outside: Option<f64>,
    /// Void cells filled from their neighbours.
    pub voids_filled: u64,
}

impl Dems {
    pub fn new(
        dems: Vec<SourceDem>,
        georef: &Georef,
        outside: Option<f64>,
    ) -> Result<Self, ProjectionError> {
        let mut voids_filled = 0;
        let mut grids = Vec::new();
        for mut dem in dems {
            voids_filled += fill_voids(&mut dem);
            let same_crs = dem.crs.epsg().is_some() && georef.epsg == dem.crs.epsg();
            let to_grid = if dem.crs.is_wgs84_lonlat() || same_crs {
                None
            } else {
                Some(LocalProjection::of_crs(&dem.crs)?)
            };
            grids.push(Grid {
                dem,
                to_grid,
                same_crs,
            });
        }
        let local = LocalProjection::from_georef(georef)?;
        let lonlat_grid = LonLatGrid::new(&local, georef);
        Ok(Self {
            grids,
            lonlat_grid,
            local,
            georef: georef.clone(),
            outside,
            voids_filled,
        })
    }

    /// No DEM at all: the ground is the flat height everywhere.
    pub fn is_flat(&self) -> bool {
        self.grids.is_empty()
    }

    /// The finest DEM's cell size in metres (the geometric mean of its two sides), at least 1 m:
    /// the spacing the terrain mesh samples at near the roads. Flat ground is sampled as a 1"
    /// DEM would be: nothing to follow, but the same density of triangles away from the roads.
    pub fn spacing(&self) -> f64 {
        if self.is_flat() {
            return FLAT_SPACING;
        }
        let lat = (self.georef.lonlat_bbox.min_y + self.georef.lonlat_bbox.max_y) / 2.0;
        let metres = |g: &Grid| {
            let degrees =
                g.dem.crs.is_wgs84_lonlat() || g.to_grid.as_ref().is_some_and(|p| p.is_latlong());
            let (dx, dy) = if degrees {
                let m = 111_320.0;
                (g.dem.dx * m * lat.to_radians().cos(), g.dem.dy * m)
            } else {
                (g.dem.dx, g.dem.dy)
            };
            (dx * dy).sqrt()
        };
        self.grids
            .iter()
            .map(metres)
            .fold(f64::INFINITY, f64::min)
            .max(1.0)
    }

    /// Ground height at a local point: the first DEM that covers it, else the flat height if one
    /// was given.
    pub fn height(&self, p: Point2) -> Option<f64> {
        self.dem_height(p).or(self.outside)
    }

    /// Ground height at a local point from the first DEM that covers it.
    pub fn dem_height(&self, p: Point2) -> Option<f64> {
        let mut lonlat = None;
        for g in &self.grids {
            let v = if g.same_crs {
                g.dem
                    .sample(p.x + self.georef.origin.x, p.y + self.georef.origin.y)
            } else {
                let (lon, lat) = *lonlat.get_or_insert_with(|| {
                    self.lonlat_grid
                        .at(p)
                        .unwrap_or_else(|| self.local.local_to_lonlat(&self.georef, p))
                });
                match &g.to_grid {
                    None => g.dem.sample(lon, lat),
                    Some(proj) => proj
                        .forward(lon, lat)
                        .ok()
                        .and_then(|q| g.dem.sample(q.x, q.y)),
                }
            };
            if v.is_some() {
                return v;
            }
        }
        None
    }
}

/// Sample spacing of flat ground (metres).
const FLAT_SPACING: f64 = 30.0;

/// Side of the cells of [`LonLatGrid`] (metres).
const LONLAT_CELL: f64 = 250.0;

struct LonLatGrid {
    x0: f64,
    y0: f64,
    cols: usize,
    rows: usize,
    /// Row-major from the south-west node.
    nodes: Vec<(f64, f64)>,
}

impl LonLatGrid {
    fn new(local: &LocalProjection, georef: &Georef) -> Self {
        let b = georef.local_bbox;
        let margin = 2.0 * LONLAT_CELL;
        let (x0, y0) = (b.min_x - margin, b.min_y - margin);
        let cols = ((b.max_x + margin - x0) / LONLAT_CELL).ceil() as usize + 1;
        let rows = ((b.max_y + margin - y0) / LONLAT_CELL).ceil() as usize + 1;
        let mut nodes = Vec::with_capacity(cols * rows);
        for r in 0..rows {
            for c in 0..cols {
                let p = Point2::new(x0 + c as f64 * LONLAT_CELL, y0 + r as f64 * LONLAT_CELL);
                nodes.push(local.local_to_lonlat(georef, p));
            }
        }
        Self {
            x0,
            y0,
            cols,
            rows,
            nodes,
        }
    }

    fn at(&self, p: Point2) -> Option<(f64, f64)> {
        let fx = (p.x - self.x0) / LONLAT_CELL;
        let fy = (p.y - self.y0) / LONLAT_CELL;
        if fx < 0.0 || fy < 0.0 {
            return None;
        }
        let (c, r) = (fx.floor() as usize, fy.floor() as usize);
        if c + 1 >= self.cols || r + 1 >= self.rows {
            return None;
        }
        let (tx, ty) = (fx - c as f64, fy - r as f64);
        let n = |c: usize, r: usize| self.nodes[r * self.cols + c];
        let (a, b, d, e) = (n(c, r), n(c + 1, r), n(c, r + 1), n(c + 1, r + 1));
        let mix = |a: f64, b: f64, d: f64, e: f64| {
            (a * (1.0 - tx) + b * tx) * (1.0 - ty) + (d * (1.0 - tx) + e * tx) * ty
        };
        Some((mix(a.0, b.0, d.0, e.0), mix(a.1, b.1, d.1, e.1)))
    }
}

/// Fills every void cell that has data somewhere around it with the mean of its valid neighbours,
/// ring by ring inwards (the voids of SRTM are holes in steep terrain, a few cells wide). Returns
/// how many cells were filled. A DEM with no data at all is left as it is.
pub fn fill_voids(dem: &mut SourceDem) -> u64 {
    let (cols, rows) = (dem.cols as i64, dem.rows as i64);
    let mut filled = 0;
    loop {
        let mut updates = Vec::new();
        for row in 0..rows {
            for col in 0..cols {
                if !dem.cell(col, row).is_nan() {
                    continue;
                }
                let (mut sum, mut n) = (0.0f64, 0);
                for (dc, dr) in [
                    (-1, 0),
                    (1, 0),
                    (0, -1),
                    (0, 1),
                    (-1, -1),
                    (1, 1),
                    (-1, 1),
                    (1, -1),
                ] {
                    let v = dem.cell(col + dc, row + dr);
                    if !v.is_nan() {
                        sum += f64::from(v);
                        n += 1;
                    }
                }
                if n > 0 {
                    updates.push(((row * cols + col) as usize, (sum / f64::from(n)) as f32));
                }
            }
        }
        if updates.is_empty() {
            return filled;
        }
        filled += updates.len() as u64;
        for (i, v) in updates {
            dem.values[i] = v;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn voids_fill_from_the_edge_inwards() {
        let nan = f32::NAN;
        let mut d = SourceDem {
            crs: roadgen_ir::SourceCrs::Epsg(4326),
            cols: 3,
            rows: 3,
            x0: 0.0,
            y0: 2.0,
            dx: 1.0,
            dy: 1.0,
            values: vec![10.0, 10.0, 10.0, 10.0, nan, nan, 10.0, nan, 30.0],
        };
        assert_eq!(fill_voids(&mut d), 3);
        assert!(d.values.iter().all(|v| !v.is_nan()));
        assert!(d.values[4] > 10.0 && d.values[4] < 30.0);
    }
}
