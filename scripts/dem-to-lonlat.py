"""Warps a projected DEM to EPSG:4326 (bilinear, with rasterio: GDAL), for check-elevation, which
samples its DEM in lon/lat. Run with the Python of the checkers' venv (check-elevation installs
rasterio there):
    ~/.cache/roadgen-validators/venv/bin/python scripts/dem-to-lonlat.py IN.tif OUT.tif
Copies a DEM already in lon/lat unchanged (resampled on its own grid)."""

import sys

import rasterio
from rasterio.warp import Resampling, calculate_default_transform, reproject

src_path, dst_path = sys.argv[1], sys.argv[2]
with rasterio.open(src_path) as src:
    t, w, h = calculate_default_transform(src.crs, "EPSG:4326", src.width, src.height, *src.bounds)
    profile = src.profile.copy()
    profile.update(crs="EPSG:4326", transform=t, width=w, height=h, nodata=-32768.0)
    with rasterio.open(dst_path, "w", **profile) as dst:
        reproject(
            rasterio.band(src, 1),
            rasterio.band(dst, 1),
            src_nodata=src.nodata,
            dst_nodata=-32768.0,
            resampling=Resampling.bilinear,
        )
