use crate::SourceCrs;
use serde::Serialize;

/// A DEM as a reader found it: a grid of heights in the file's own CRS, sampled at a network's
/// points through that CRS. Cell (col, row) has its centre at `(x0 + col·dx, y0 − row·dy)`: row 0 is
/// the northern one, `(x0, y0)` the centre of the north-western cell (PixelIsArea files are
/// shifted half a cell when read).
#[derive(Clone, Debug, PartialEq)]
pub struct SourceDem {
    /// The grid's CRS: an EPSG code (4326 for longitude/latitude degrees), or a PROJ string
    /// where the file defines its CRS by parameters.
    pub crs: SourceCrs,
    pub cols: usize,
    pub rows: usize,
    pub x0: f64,
    pub y0: f64,
    pub dx: f64,
    pub dy: f64,
    /// Row-major heights in metres, north row first; `f32::NAN` marks a void.
    pub values: Vec<f32>,
}

impl SourceDem {
    /// The value of the cell, NaN for a void or outside the grid.
    pub fn cell(&self, col: i64, row: i64) -> f32 {
        if col < 0 || row < 0 || col as usize >= self.cols || row as usize >= self.rows {
            return f32::NAN;
        }
        self.values[row as usize * self.cols + col as usize]
    }

    /// Bilinear interpolation at `(x, y)` in the grid's CRS over the four surrounding cell centres,
    /// renormalised over those that are not voids; `None` outside the grid or when all four are
    /// voids.
    pub fn sample(&self, x: f64, y: f64) -> Option<f64> {
        let grid = Grid {
            x0: self.x0,
            y0: self.y0,
            dx: self.dx,
            dy: self.dy,
            cols: self.cols,
            rows: self.rows,
        };
        let mut sum = 0.0;
        let mut weight = 0.0;
        for (i, w) in grid.around(x, y)? {
            let v = self.values[i];
            if !v.is_nan() {
                sum += w * f64::from(v);
                weight += w;
            }
        }
        (weight > 1e-9).then(|| sum / weight)
    }

    /// Number of void cells.
    pub fn voids(&self) -> usize {
        self.values.iter().filter(|v| v.is_nan()).count()
    }
}

/// Which cells of a regular grid in the local CRS lie on the road surface (Links ∪ Intersections):
/// the paper's Ω₁, kept for meshing the terrain around the roads. Cell (col, row) has its centre at
/// `(x0 + (col + 0.5)·cell, y0 + (row + 0.5)·cell)`, row 0 the southern one.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RoadMask {
    pub cols: usize,
    pub rows: usize,
    pub x0: f64,
    pub y0: f64,
    pub cell: f64,
    /// Row-major, south row first.
    #[serde(skip)]
    pub on_road: Vec<bool>,
}

impl RoadMask {
    pub fn cells_on_road(&self) -> usize {
        self.on_road.iter().filter(|b| **b).count()
    }
}

/// A georeferenced picture as a reader found it (aerial or satellite imagery), in the file's own
/// CRS: pixel (col, row) has its centre at `(x0 + col·dx, y0 − row·dy)`, row 0 the northern one.
#[derive(Clone, Debug, PartialEq)]
pub struct SourceImage {
    /// The picture's CRS.
    pub crs: SourceCrs,
    pub cols: usize,
    pub rows: usize,
    pub x0: f64,
    pub y0: f64,
    pub dx: f64,
    pub dy: f64,
    /// Row-major RGB, north row first.
    pub rgb: Vec<u8>,
    /// Per pixel: false where the file has no data (its nodata value, or transparent).
    pub valid: Vec<bool>,
}

impl SourceImage {
    /// The colour at `(x, y)` in the picture's CRS, bilinear over the valid pixels around it;
    /// `None` outside or where none is valid.
    pub fn sample(&self, x: f64, y: f64) -> Option<[u8; 3]> {
        let grid = Grid {
            x0: self.x0,
            y0: self.y0,
            dx: self.dx,
            dy: self.dy,
            cols: self.cols,
            rows: self.rows,
        };
        let mut sum = [0.0f64; 3];
        let mut weight = 0.0;
        for (i, w) in grid.around(x, y)? {
            if !self.valid[i] {
                continue;
            }
            for (k, total) in sum.iter_mut().enumerate() {
                *total += w * f64::from(self.rgb[3 * i + k]);
            }
            weight += w;
        }
        (weight > 1e-9).then(|| sum.map(|v| (v / weight).round().clamp(0.0, 255.0) as u8))
    }

    /// The extent covered by the pixels' outer edges, in the picture's CRS.
    pub fn bounds(&self) -> crate::BBox {
        crate::BBox {
            min_x: self.x0 - self.dx / 2.0,
            max_x: self.x0 + (self.cols as f64 - 0.5) * self.dx,
            max_y: self.y0 + self.dy / 2.0,
            min_y: self.y0 - (self.rows as f64 - 0.5) * self.dy,
        }
    }
}

/// A north-up grid of cell centres, row 0 the northern one.
struct Grid {
    x0: f64,
    y0: f64,
    dx: f64,
    dy: f64,
    cols: usize,
    rows: usize,
}

impl Grid {
    /// The (up to) four cells around `(x, y)` with their bilinear weights (index row-major, only
    /// cells inside the grid with a weight), or `None` outside the grid's outer cell edges.
    fn around(&self, x: f64, y: f64) -> Option<impl Iterator<Item = (usize, f64)>> {
        let fc = (x - self.x0) / self.dx;
        let fr = (self.y0 - y) / self.dy;
        if fc < -0.5 || fr < -0.5 || fc > self.cols as f64 - 0.5 || fr > self.rows as f64 - 0.5 {
            return None;
        }
        let (c0, r0) = (fc.floor(), fr.floor());
        let (tx, ty) = (fc - c0, fr - r0);
        let (c0, r0) = (c0 as i64, r0 as i64);
        let (cols, rows) = (self.cols as i64, self.rows as i64);
        Some(
            [
                (0, 0, (1.0 - tx) * (1.0 - ty)),
                (1, 0, tx * (1.0 - ty)),
                (0, 1, (1.0 - tx) * ty),
                (1, 1, tx * ty),
            ]
            .into_iter()
            .filter_map(move |(dc, dr, w)| {
                let (c, r) = (c0 + dc, r0 + dr);
                (c >= 0 && r >= 0 && c < cols && r < rows && w > 0.0)
                    .then(|| ((r * cols + c) as usize, w))
            }),
        )
    }
}
