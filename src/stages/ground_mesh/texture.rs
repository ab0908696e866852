//! The picture draped over the terrain, on the local grid, north up: imagery reprojected from its
//! own CRS where it has data ([`drape`]), else a hillshade (light from the north-west, 45° up, as
//! on topographic maps) tinted by height.

use crate::dems::Dems;
use crate::projection::{LocalProjection, ProjectionError};
use rayon::prelude::*;
use roadgen_ir::{BBox, Georef, Ortho, Point2, SourceImage};

/// Sun azimuth (from north, clockwise) and altitude, degrees.
const AZIMUTH: f64 = 315.0;
const ALTITUDE: f64 = 45.0;
/// Colours from the lowest to the highest ground of the area: valley green, slope brown, rock.
const TINTS: [[f64; 3]; 3] = [[0.42, 0.55, 0.30], [0.58, 0.50, 0.36], [0.80, 0.79, 0.76]];

/// A hillshade of `extent`: its larger side `size` pixels (rounded down to a power of two), the
/// other the power of two nearest its share of that.
pub fn hillshade(dems: &Dems, extent: BBox, size: u32) -> Ortho {
    let (w, h) = (extent.max_x - extent.min_x, extent.max_y - extent.min_y);
    let long = power_of_two_at_most(size.max(1) as usize);
    let short = |share: f64| power_of_two_nearest(long as f64 * share);
    let (cols, rows) = if w >= h {
        (long, short(h / w))
    } else {
        (short(w / h), long)
    };
    let (dx, dy) = (w / cols as f64, h / rows as f64);
    let (west, north) = (extent.min_x, extent.max_y);
    // Rows in parallel (four million samples for a 2048² picture); collected in row order.
    let heights: Vec<f64> = (0..rows)
        .into_par_iter()
        .flat_map_iter(|r| {
            (0..cols).map(move |c| {
                let p = Point2::new(west + (c as f64 + 0.5) * dx, north - (r as f64 + 0.5) * dy);
                dems.height(p).unwrap_or(f64::NAN)
            })
        })
        .collect();
    let (lo, hi) = heights
        .iter()
        .filter(|v| !v.is_nan())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let at = |c: usize, r: usize| {
        let v = heights[r.min(rows - 1) * cols + c.min(cols - 1)];
        if v.is_nan() { heights[r * cols + c] } else { v }
    };
    let (zenith, azimuth) = ((90.0 - ALTITUDE).to_radians(), AZIMUTH.to_radians());
    let pixel = |r: usize, c: usize| -> [u8; 3] {
        let z = heights[r * cols + c];
        if z.is_nan() {
            return [128, 128, 128];
        }
        // East and north gradients by central differences (rows run south).
        let (cw, ce) = (c.saturating_sub(1), c + 1);
        let (rn, rs) = (r.saturating_sub(1), r + 1);
        let dzdx = (at(ce, r) - at(cw, r)) / ((ce.min(cols - 1) - cw).max(1) as f64 * dx);
        let dzdy = (at(c, rn) - at(c, rs)) / ((rs.min(rows - 1) - rn).max(1) as f64 * dy);
        let slope = dzdx.hypot(dzdy).atan();
        // Direction the slope faces, clockwise from north.
        let aspect = (-dzdx).atan2(-dzdy);
        let shade = (zenith.cos() * slope.cos()
            + zenith.sin() * slope.sin() * (azimuth - aspect).cos())
        .max(0.0);
        let t = if hi > lo { (z - lo) / (hi - lo) } else { 0.0 };
        mix_tint(t).map(|t| {
            (255.0 * t * (0.35 + 0.65 * shade))
                .round()
                .clamp(0.0, 255.0) as u8
        })
    };
    let rgb: Vec<u8> = (0..rows)
        .into_par_iter()
        .flat_map_iter(|r| (0..cols).flat_map(move |c| pixel(r, c)))
        .collect();
    Ortho {
        west,
        north,
        dx,
        dy,
        cols,
        rows,
        rgb,
        source: "hillshade".into(),
        draped: 0,
    }
}

/// Every this many texture pixels the position in the imagery's CRS is projected exactly; in
/// between it is interpolated (the projection is affine to well under a pixel over that span).
const PROJECTED_EVERY: usize = 8;

/// `base` (a hillshade of the same grid) with the imagery laid over it wherever the imagery has
/// data; the picture counts the pixels that came from the imagery (`draped`).
pub fn drape(
    base: Ortho,
    image: &SourceImage,
    georef: &Georef,
    source: &str,
) -> Result<Ortho, ProjectionError> {
    let local = LocalProjection::from_georef(georef)?;
    let same_crs = image.crs.epsg().is_some() && georef.epsg == image.crs.epsg();
    let to_image = if image.crs.is_wgs84_lonlat() || same_crs {
        None
    } else {
        Some(LocalProjection::of_crs(&image.crs)?)
    };
    let project = |p: Point2| -> Result<Point2, ProjectionError> {
        if same_crs {
            return Ok(Point2::new(p.x + georef.origin.x, p.y + georef.origin.y));
        }
        let (lon, lat) = local.local_to_lonlat(georef, p);
        match &to_image {
            None => Ok(Point2::new(lon, lat)),
            Some(proj) => proj.forward(lon, lat),
        }
    };
    let mut out = base;
    let centre = |c: f64, r: f64| {
        Point2::new(
            out.west + (c + 0.5) * out.dx,
            out.north - (r + 0.5) * out.dy,
        )
    };
    // Exact positions on a coarse grid of pixels, then bilinear in between.
    let (gc, gr) = (
        out.cols.div_ceil(PROJECTED_EVERY) + 1,
        out.rows.div_ceil(PROJECTED_EVERY) + 1,
    );
    let mut grid = Vec::with_capacity(gc * gr);
    for r in 0..gr {
        for c in 0..gc {
            let p = centre((c * PROJECTED_EVERY) as f64, (r * PROJECTED_EVERY) as f64);
            grid.push(project(p)?);
        }
    }
    let mut draped = 0;
    for r in 0..out.rows {
        for c in 0..out.cols {
            let (fc, fr) = (
                c as f64 / PROJECTED_EVERY as f64,
                r as f64 / PROJECTED_EVERY as f64,
            );
            let (c0, r0) = (fc.floor() as usize, fr.floor() as usize);
            let (tx, ty) = (fc - c0 as f64, fr - r0 as f64);
            let g = |c: usize, r: usize| grid[r * gc + c];
            let (a, b, d, e) = (g(c0, r0), g(c0 + 1, r0), g(c0, r0 + 1), g(c0 + 1, r0 + 1));
            let mix = |a: f64, b: f64, d: f64, e: f64| {
                (a * (1.0 - tx) + b * tx) * (1.0 - ty) + (d * (1.0 - tx) + e * tx) * ty
            };
            let (x, y) = (mix(a.x, b.x, d.x, e.x), mix(a.y, b.y, d.y, e.y));
            if let Some(colour) = image.sample(x, y) {
                let i = 3 * (r * out.cols + c);
                out.rgb[i..i + 3].copy_from_slice(&colour);
                draped += 1;
            }
        }
    }
    out.source = source.to_string();
    out.draped = draped;
    Ok(out)
}

fn power_of_two_at_most(n: usize) -> usize {
    1 << (usize::BITS - 1 - n.max(1).leading_zeros())
}

/// The power of two nearest `v` on a log scale, at least 16.
fn power_of_two_nearest(v: f64) -> usize {
    let e = v.max(1.0).log2().round() as u32;
    (1usize << e).max(16)
}

fn mix_tint(t: f64) -> [f64; 3] {
    let (a, b, f) = if t < 0.5 {
        (TINTS[0], TINTS[1], t * 2.0)
    } else {
        (TINTS[1], TINTS[2], (t - 0.5) * 2.0)
    };
    [0, 1, 2].map(|k| a[k] + f * (b[k] - a[k]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn texture_sides_are_powers_of_two() {
        assert_eq!(power_of_two_at_most(2048), 2048);
        assert_eq!(power_of_two_at_most(3000), 2048);
        assert_eq!(power_of_two_nearest(1749.0), 2048);
        assert_eq!(power_of_two_nearest(1200.0), 1024);
        assert_eq!(power_of_two_nearest(3.0), 16);
    }

    #[test]
    fn tints_run_from_green_to_rock() {
        assert_eq!(mix_tint(0.0), TINTS[0]);
        assert_eq!(mix_tint(0.5), TINTS[1]);
        assert_eq!(mix_tint(1.0), TINTS[2]);
    }
}
