//! The terrain alone, for `roadgen terrain`: no roads, the DEMs over the imagery's extent where
//! it overlaps them (or their own), textured. Two stages: the extent (which also places the local
//! CRS, as `topology` does for roads) and the mesh over it.

use super::{TerrainStats, build_mesh_over, extent, mesh_draped, picture, read_imagery};
use crate::BuildError;
use crate::dems::Dems;
use crate::stages::Context;
use roadgen_ir::{Network, Point2, SourceImage};

/// What the terrain alone is built from, and the network (no roads) that carries it.
pub struct Alone {
    pub dems: Dems,
    pub image: Option<SourceImage>,
    pub network: Network,
}

/// Stage `TerrainExtent`: reads the DEMs and the imagery, and places the local CRS over their
/// extent.
pub fn extent(cx: &mut Context) -> Result<Alone, BuildError> {
    let options = cx.options;
    let mut dems = Vec::with_capacity(options.dems.len());
    for path in &options.dems {
        dems.push(roadgen_dem::read(path, options.dem_crs)?);
    }
    let image = read_imagery(options)?;
    let lonlat = extent::lonlat(&dems, image.as_ref())?;
    let centre = Point2::new(
        (lonlat.min_x + lonlat.max_x) / 2.0,
        (lonlat.min_y + lonlat.max_y) / 2.0,
    );
    let projection = crate::projection::LocalProjection::new(options.crs, centre)
        .map_err(|e| BuildError::Elevation(format!("CRS: {e}")))?;
    let projected = extent::projected(&projection, lonlat)
        .map_err(|e| BuildError::Elevation(format!("CRS: {e}")))?;
    let georef = projection.georef(projected, lonlat);
    let dems =
        Dems::new(dems, &georef, None).map_err(|e| BuildError::Elevation(format!("DEM: {e}")))?;
    if dems.voids_filled > 0 {
        let n = dems.voids_filled;
        cx.diagnostics
            .warn_many("DEM void cells filled from their neighbours", n, || {
                format!("{n} cells")
            });
    }
    Ok(Alone {
        dems,
        image,
        network: Network::empty(georef),
    })
}

/// Stage `GroundMesh` of the terrain alone: the mesh over the whole extent, textured.
pub fn run(cx: &mut Context, alone: &mut Alone) -> Result<(), BuildError> {
    let net = &mut alone.network;
    let georef = net.georef.clone();
    let mut stats = TerrainStats::default();
    let (mut mesh, _) = build_mesh_over(net, &alone.dems, georef.local_bbox, &mut stats)?;
    mesh.texture = Some(picture(
        &alone.dems,
        mesh.extent,
        &georef,
        cx.options,
        alone.image.as_ref(),
    )?);
    stats.finish(&mesh, 0);
    cx.stats.terrain = Some(stats);
    net.ground_mesh = Some(mesh);
    if cx.options.imagery.is_some() && mesh_draped(net) == 0 {
        cx.diagnostics.warn(
            "imagery that covers none of the terrain (hillshade instead)",
            String::new,
        );
    }
    Ok(())
}
