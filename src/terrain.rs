//! The ground: one or more DEMs (each in its own CRS) sampled at points of the network's local CRS.
//! Voids are filled from their neighbours when loaded (and counted); a point no DEM covers has no
//! height, which the elevation pass turns into an error naming the way (or a flat height when the
//! user asked for one).

use crate::projection::{LocalProjection, ProjectionError};
use roadgen_ir::{Georef, Point2, SourceDem};

struct Grid {
    dem: SourceDem,
    /// Lon/lat to the DEM's CRS, for projected DEMs in another CRS than the network's.
    to_grid: Option<LocalProjection>,
    /// The DEM is in the network's own projected CRS.
    same_crs: bool,
}

pub struct Terrain {
    grids: Vec<Grid>,
    local: LocalProjection,
    georef: Georef,
    /// Height for points no DEM covers (`--flat-outside`), or `None`: such points are errors.
    pub outside: Option<f64>,
    /// Void cells filled from their neighbours.
    pub voids_filled: u64,
}

impl Terrain {
    pub fn new(
        dems: Vec<SourceDem>,
        georef: &Georef,
        outside: Option<f64>,
    ) -> Result<Self, ProjectionError> {
        let mut voids_filled = 0;
        let mut grids = Vec::new();
        for mut dem in dems {
            voids_filled += fill_voids(&mut dem);
            let same_crs = georef.epsg == Some(dem.epsg);
            let to_grid = if dem.epsg == 4326 || same_crs {
                None
            } else {
                Some(LocalProjection::new(Some(dem.epsg), Point2::new(0.0, 0.0))?)
            };
            grids.push(Grid {
                dem,
                to_grid,
                same_crs,
            });
        }
        Ok(Self {
            grids,
            local: LocalProjection::from_georef(georef)?,
            georef: georef.clone(),
            outside,
            voids_filled,
        })
    }

    /// Ground height at a local point: the first DEM that covers it, else the flat height if one
    /// was given.
    pub fn height(&self, p: Point2) -> Option<f64> {
        let mut lonlat = None;
        for g in &self.grids {
            let v = if g.same_crs {
                g.dem
                    .sample(p.x + self.georef.origin.x, p.y + self.georef.origin.y)
            } else {
                let (lon, lat) =
                    *lonlat.get_or_insert_with(|| self.local.local_to_lonlat(&self.georef, p));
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
        self.outside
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
            epsg: 4326,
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
