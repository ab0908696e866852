use serde::Serialize;

/// A regular grid of values (a DEM) in the local CRS: cell (col, row) has its centre at
/// `(x0 + (col + 0.5) * dx, y0 + (rows - row - 0.5) * dy)`, row 0 being the northern edge.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Raster {
    pub cols: usize,
    pub rows: usize,
    /// Local x of the western edge, local y of the southern edge.
    pub x0: f64,
    pub y0: f64,
    pub dx: f64,
    pub dy: f64,
    /// Row-major values, north row first. `f32::NAN` marks a void.
    #[serde(skip)]
    pub values: Vec<f32>,
}

impl Raster {
    pub fn get(&self, col: usize, row: usize) -> f32 {
        self.values[row * self.cols + col]
    }

    /// Smallest and largest non-void value, or `None` when every cell is void.
    pub fn range(&self) -> Option<(f32, f32)> {
        self.values
            .iter()
            .filter(|v| !v.is_nan())
            .fold(None, |acc, &v| match acc {
                None => Some((v, v)),
                Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
            })
    }
}
