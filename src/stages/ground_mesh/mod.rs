//! Stage `ground_mesh` (with a DEM): the ground as one constrained Delaunay triangulation (spade) with
//! the road area cut into it, so terrain and roads share their seam (the paper stops at a draped
//! DEM; its own list of limitations names the stretched walls where the road leaves the ground).
//!
//! 1. The outlines of the ground-level Links and Intersections, and of bridges, are the
//!    triangulation's constraints (`areas`); the faces inside a ground outline are that road
//!    surface, with the heights of its profile (Links) or its one height (Intersections).
//! 2. Beside every seam edge (road on one side, terrain on the other) a toe point is placed where
//!    a cut or fill slope from the road edge meets the DEM (`slopes`); DEM samples nearer the road
//!    than that are left out, so the slope is one plane and no ground pokes through the road.
//! 3. The DEM is sampled on a grid over the network with a margin, finest near the roads and
//!    coarser away from them (`samples`).
//! 4. Under a bridge the ground is kept below the deck.
//!
//! The texture draped over the result (imagery or a hillshade) is [`texture`].

pub mod alone;
mod areas;
mod constrain;
mod extent;
mod flood;
mod kerbs;
mod samples;
mod slopes;
mod stats;
pub mod texture;
mod vertex;

use super::{Built, Context};
use crate::BuildError;
use crate::dems::Dems;
use crate::geometry::mesh_repair;
use areas::{Areas, Level};
use roadgen_ir::{BBox, GroundMesh, Network, Paving, Point2, Surface};
use spade::Triangulation;
pub use stats::TerrainStats;
use vertex::{Cdt, Kind, Vertex};

/// Terrain around the network's extent (metres).
pub const MARGIN: f64 = 300.0;
/// Bridge outlines are sampled this often, so the ground under a deck follows it (metres).
const BRIDGE_STEP: f64 = 5.0;
/// Road outlines are sampled this often (the profile's own station spacing; metres), and the
/// samples kept where the surface would otherwise leave the profile by more than `ROAD_TOLERANCE`.
const ROAD_STEP: f64 = super::elevation::STEP;
const ROAD_TOLERANCE: f64 = 0.01;
/// Edges and triangles smaller than these are repaired out of the ground mesh: glTF's float32
/// positions are 4 mm apart 40 km from the origin, and the checkers count triangles under 1 mm².
const REPAIR_LIMITS: mesh_repair::Limits = mesh_repair::Limits {
    min_edge: 0.01,
    min_area: 2e-6,
    min_altitude: 0.002,
};
/// The ground stays this far below a bridge's deck surface (deck and a little air, metres).
pub const BRIDGE_DEPTH: f64 = 1.5;

pub fn run(cx: &mut Context, b: &mut Built, dems: &Dems) -> Result<(), BuildError> {
    let net = &mut b.network;
    let mut stats = TerrainStats::default();
    let (mut mesh, leaks) = build_mesh(net, dems, &mut stats)?;
    if leaks > 0 {
        cx.diagnostics.warn_many(
            "road outline pieces that did not close in the terrain (cut out by their polygon instead)",
            leaks as u64,
            || format!("{leaks} outlines"),
        );
    }
    let image = read_imagery(cx.options)?;
    mesh.texture = Some(picture(
        dems,
        mesh.extent,
        &net.georef,
        cx.options,
        image.as_ref(),
    )?);
    stats.finish(&mesh, leaks);
    cx.stats.terrain = Some(stats);
    net.ground_mesh = Some(mesh);
    if let Some(path) = &cx.options.imagery
        && mesh_draped(net) == 0
    {
        cx.diagnostics.warn(
            "imagery that covers none of the terrain (hillshade instead)",
            || path.display().to_string(),
        );
    }
    Ok(())
}

fn mesh_draped(net: &Network) -> usize {
    net.ground_mesh
        .as_ref()
        .and_then(|g| g.texture.as_ref())
        .map_or(0, |t| t.draped)
}

/// The hillshade of `extent`, with the imagery (already read, from `options.imagery`) over it
/// when there is some.
fn picture(
    dems: &Dems,
    extent: BBox,
    georef: &roadgen_ir::Georef,
    options: &crate::BuildOptions,
    image: Option<&roadgen_ir::SourceImage>,
) -> Result<roadgen_ir::Ortho, BuildError> {
    let shade = texture::hillshade(dems, extent, options.texture_size);
    let (Some(path), Some(image)) = (&options.imagery, image) else {
        return Ok(shade);
    };
    let name = path
        .file_name()
        .map_or(String::new(), |n| n.to_string_lossy().into_owned());
    texture::drape(shade, image, georef, &format!("imagery {name}"))
        .map_err(|e| BuildError::Elevation(format!("{}: {e}", path.display())))
}

/// The imagery named in the options, read.
fn read_imagery(
    options: &crate::BuildOptions,
) -> Result<Option<roadgen_ir::SourceImage>, BuildError> {
    match &options.imagery {
        Some(path) => Ok(Some(roadgen_dem::read_imagery(path, options.imagery_crs)?)),
        None => Ok(None),
    }
}

fn build_mesh(
    net: &Network,
    dems: &Dems,
    stats: &mut TerrainStats,
) -> Result<(GroundMesh, usize), BuildError> {
    build_mesh_over(net, dems, terrain_extent(net), stats)
}

fn build_mesh_over(
    net: &Network,
    dems: &Dems,
    extent: BBox,
    stats: &mut TerrainStats,
) -> Result<(GroundMesh, usize), BuildError> {
    let areas = Areas::of(net);
    let mut cdt = Cdt::new();
    let (outlines, skipped) = insert_outlines(&mut cdt, &areas)?;
    settle_split_heights(&mut cdt, &areas);
    let (labels, _) = flood::label(&cdt, &outlines, &areas);
    let mut seam = slopes::Seam::of(&cdt, &labels);
    let toes = seam.toes(&cdt, &labels, dems, stats);
    let grid = samples::grid(extent, dems, &seam, &cdt, &labels);
    stats.toes = toes.len() as u64;
    stats.dem_samples = grid.len() as u64;
    for (p, h) in toes {
        insert(&mut cdt, Vertex::new(p, h, Kind::Toe))?;
    }
    for (p, h) in grid {
        insert(&mut cdt, Vertex::new(p, h, Kind::Ground))?;
    }
    keep_below_bridges(&mut cdt, &areas, dems);
    let (labels, leaks) = flood::label(&cdt, &outlines, &areas);
    stats.outline_pieces_skipped = skipped as u64;
    stats.fills_cut_by_polygon = leaks as u64;
    let mut mesh = to_mesh(&cdt, &labels, &areas, extent);
    let mut labels: Vec<(Surface, Paving)> = mesh
        .surfaces
        .iter()
        .copied()
        .zip(mesh.pavings.iter().copied())
        .collect();
    stats.repaired = mesh_repair::repair(
        &mut mesh.positions,
        &mut mesh.triangles,
        &mut labels,
        REPAIR_LIMITS,
    );
    (mesh.surfaces, mesh.pavings) = labels.into_iter().unzip();
    stats.kerb_faces = kerbs::step_up(&mut mesh) as u64;
    Ok((mesh, leaks + skipped))
}

fn insert(cdt: &mut Cdt, v: Vertex) -> Result<spade::handles::FixedVertexHandle, BuildError> {
    cdt.insert(v)
        .map_err(|e| BuildError::Elevation(format!("terrain triangulation: {e:?} at {:?}", v.pos)))
}

/// Every area's outline as constraints; bridges first, so a ground outline's vertex wins where
/// they share one (a bridge meeting its Intersection). Returns each area's constraint pieces as
/// (from, to) with the area on their left (ground areas only), and how many outline pieces could
/// not be made constraints ([`constrain`]).
fn insert_outlines(cdt: &mut Cdt, areas: &Areas) -> Result<(flood::Outlines, usize), BuildError> {
    let mut order: Vec<usize> = (0..areas.list.len()).collect();
    order.sort_by_key(|&k| (areas.list[k].level == Level::Ground, k));
    let mut rings = Vec::with_capacity(order.len());
    let mut snap = Snap::default();
    for &k in &order {
        let a = &areas.list[k];
        let (ring, kind) = match a.level {
            Level::Ground => (
                densify(
                    &ccw(a.ring.clone()),
                    ROAD_STEP,
                    Some(&|p| areas.height(k, p)),
                ),
                Kind::Road,
            ),
            Level::Bridge => (
                densify(&ccw(a.ring.clone()), BRIDGE_STEP, None),
                Kind::Bridge,
            ),
        };
        let mut handles = Vec::with_capacity(ring.len());
        for p in &ring {
            let p = snap.point(*p);
            handles.push(insert(cdt, Vertex::new(p, areas.height(k, p), kind))?);
        }
        rings.push((k, handles));
    }
    let mut outlines = flood::Outlines::new(areas.list.len());
    let mut skipped = 0;
    for (k, handles) in rings {
        for i in 0..handles.len() {
            let (from, to) = (handles[i], handles[(i + 1) % handles.len()]);
            if from == to {
                continue;
            }
            let pieces = constrain::add(cdt, from, to, &mut skipped)?;
            // Bridges keep the ground under them: only ground outlines bound road faces.
            if areas.list[k].level != Level::Ground {
                continue;
            }
            for (a, b) in pieces {
                outlines.push(k, a, b);
            }
        }
    }
    Ok((outlines, skipped))
}

/// Outline points this close to one seen before are that point (metres): where a Link's corner
/// and its Intersection's are a few millimetres apart, one vertex instead of a sliver.
const SNAP: f64 = 0.005;

#[derive(Default)]
struct Snap {
    cells: std::collections::HashMap<(i64, i64), Vec<Point2>>,
}

impl Snap {
    fn point(&mut self, p: Point2) -> Point2 {
        let cell = |v: f64| (v / SNAP).floor() as i64;
        let (cx, cy) = (cell(p.x), cell(p.y));
        for dx in -1..=1 {
            for dy in -1..=1 {
                for q in self.cells.get(&(cx + dx, cy + dy)).into_iter().flatten() {
                    if q.distance(p) <= SNAP {
                        return *q;
                    }
                }
            }
        }
        self.cells.entry((cx, cy)).or_default().push(p);
        p
    }
}

/// A vertex where outlines cross, or of a bridge outline on or in a ground road (its end along an
/// Intersection), takes the height of the ground road it is on; else it is a point of a bridge
/// outline.
fn settle_split_heights(cdt: &mut Cdt, areas: &Areas) {
    let splits: Vec<_> = cdt
        .fixed_vertices()
        .filter(|&v| matches!(cdt.vertex(v).data().kind, Kind::Split | Kind::Bridge))
        .collect();
    for v in splits {
        let p = cdt.vertex(v).data().point();
        let data = cdt.vertex_data_mut(v);
        if let Some(k) = areas.at(p, Level::Ground, 1e-6) {
            data.h = areas.height(k, p);
            data.kind = Kind::Road;
        } else if data.kind == Kind::Bridge {
            // Its deck height, from when it was inserted.
        } else if let Some(k) = areas.at(p, Level::Bridge, 1e-6) {
            data.h = areas.height(k, p);
            data.kind = Kind::Bridge;
        } else {
            // Cannot happen (a split lies on two outlines); keep it a ground point.
            data.kind = Kind::Bridge;
            data.h = 0.0;
        }
    }
}

/// Ground under a bridge deck: no higher than the deck less `BRIDGE_DEPTH`. Bridge outline
/// points take the ground there first (they were inserted at the deck's height).
fn keep_below_bridges(cdt: &mut Cdt, areas: &Areas, dems: &Dems) {
    let handles: Vec<_> = cdt.fixed_vertices().collect();
    for v in handles {
        let d = *cdt.vertex(v).data();
        if d.kind == Kind::Road {
            continue;
        }
        let p = d.point();
        let Some(k) = areas.at(p, Level::Bridge, 1e-6) else {
            continue;
        };
        let deck = areas.height(k, p) - BRIDGE_DEPTH;
        let base = if d.kind == Kind::Bridge {
            dems.height(p).unwrap_or(deck)
        } else {
            d.h
        };
        cdt.vertex_data_mut(v).h = base.min(deck);
    }
}

fn terrain_extent(net: &Network) -> BBox {
    let b = net.georef.local_bbox;
    BBox {
        min_x: b.min_x - MARGIN,
        min_y: b.min_y - MARGIN,
        max_x: b.max_x + MARGIN,
        max_y: b.max_y + MARGIN,
    }
}

fn to_mesh(cdt: &Cdt, labels: &[Option<usize>], areas: &Areas, extent: BBox) -> GroundMesh {
    let mut index = vec![u32::MAX; cdt.num_vertices()];
    let mut positions = Vec::with_capacity(cdt.num_vertices());
    let mut triangles = Vec::with_capacity(cdt.num_inner_faces());
    let mut surfaces = Vec::with_capacity(cdt.num_inner_faces());
    let mut pavings = Vec::with_capacity(cdt.num_inner_faces());
    for f in cdt.inner_faces() {
        let mut tri = [0u32; 3];
        for (slot, v) in tri.iter_mut().zip(f.vertices()) {
            let i = v.fix().index();
            if index[i] == u32::MAX {
                index[i] = positions.len() as u32;
                let d = v.data();
                positions.push([d.pos.x, d.pos.y, d.h]);
            }
            *slot = index[i];
        }
        triangles.push(tri);
        let area = labels[f.fix().index()].map(|k| &areas.list[k]);
        surfaces.push(area.map_or(Surface::Terrain, |a| a.surface));
        pavings.push(match area {
            Some(a) if a.raised => Paving::Raised,
            _ => Paving::Flush,
        });
    }
    GroundMesh {
        positions,
        triangles,
        surfaces,
        pavings,
        extent,
        texture: None,
    }
}

/// The ring counter-clockwise.
fn ccw(mut ring: Vec<Point2>) -> Vec<Point2> {
    crate::geometry::polygon::make_ccw(&mut ring);
    ring
}

/// The closed ring with points added on every edge longer than `step`: all of them without a
/// `height` (bridge outlines), else those the heights along the edge need (within
/// `ROAD_TOLERANCE`). Each edge is divided from its
/// lexicographically smaller end, so two outlines sharing an edge in opposite directions get the
/// very same points (and the triangulation one vertex for each).
fn densify(ring: &[Point2], step: f64, height: Option<&dyn Fn(Point2) -> f64>) -> Vec<Point2> {
    let mut out = Vec::with_capacity(ring.len());
    for i in 0..ring.len() {
        let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
        out.push(a);
        let n = (a.distance(b) / step).ceil().max(1.0) as usize;
        if n == 1 {
            continue;
        }
        let forward = (a.x, a.y) <= (b.x, b.y);
        let (from, to) = if forward { (a, b) } else { (b, a) };
        let points: Vec<Point2> = (0..=n)
            .map(|k| from.lerp(to, k as f64 / n as f64))
            .collect();
        let keep: Vec<usize> = match height {
            None => (0..=n).collect(),
            Some(height) => {
                let heights: Vec<(f64, f64)> = points
                    .iter()
                    .enumerate()
                    .map(|(k, p)| (k as f64, height(*p)))
                    .collect();
                roadgen_ir::samples_to_keep(&heights, ROAD_TOLERANCE)
            }
        };
        let inner: Vec<Point2> = keep[1..keep.len() - 1].iter().map(|&k| points[k]).collect();
        if forward {
            out.extend(inner);
        } else {
            out.extend(inner.into_iter().rev());
        }
    }
    out
}
