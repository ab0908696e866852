//! Reading back what the glTF writer wrote (with the `gltf` crate) and measuring it: whether the
//! ground-level road surfaces close against the terrain, and whether the terrain stays below the
//! roads.

use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};

pub struct Part {
    pub node: String,
    pub extras: serde_json::Value,
    pub material: String,
    pub positions: Vec<[f32; 3]>,
    pub uvs: Vec<[f32; 2]>,
    pub indices: Vec<u32>,
}

impl Part {
    pub fn triangles(&self) -> impl Iterator<Item = [[f32; 3]; 3]> + '_ {
        self.indices
            .chunks(3)
            .map(|t| [0, 1, 2].map(|k| self.positions[t[k] as usize]))
    }

    fn flag(&self, name: &str) -> bool {
        self.extras.get(name).and_then(serde_json::Value::as_bool) == Some(true)
    }

    /// A road or Intersection surface cut out of the terrain.
    pub fn is_ground_surface(&self) -> bool {
        self.flag("ground") && self.material.contains("asphalt")
    }

    /// The deck surface of a bridge or another elevated road.
    pub fn is_deck(&self) -> bool {
        self.flag("elevated") && self.material == "asphalt"
    }
}

pub fn read(path: &Path) -> Vec<Part> {
    let bytes = std::fs::read(path).unwrap();
    let g = gltf::Gltf::from_slice(&bytes).unwrap();
    let blob = g.blob.clone().expect("a .glb has its buffer");
    let mut out = Vec::new();
    for node in g.nodes() {
        let Some(mesh) = node.mesh() else { continue };
        let extras: serde_json::Value = node
            .extras()
            .as_ref()
            .map(|r| serde_json::from_str(r.get()).unwrap())
            .unwrap_or_default();
        for p in mesh.primitives() {
            let reader = p.reader(|_| Some(&blob[..]));
            out.push(Part {
                node: node.name().unwrap_or("").to_string(),
                extras: extras.clone(),
                material: p.material().name().unwrap_or("").to_string(),
                positions: reader.read_positions().unwrap().collect(),
                uvs: reader
                    .read_tex_coords(0)
                    .map(|t| t.into_f32().collect())
                    .unwrap_or_default(),
                indices: reader.read_indices().unwrap().into_u32().collect(),
            });
        }
    }
    out
}

/// The first image in the file, decoded: width, height, RGB rows from the top.
pub fn texture(path: &Path) -> Option<(usize, usize, Vec<u8>)> {
    let bytes = std::fs::read(path).unwrap();
    let g = gltf::Gltf::from_slice(&bytes).unwrap();
    let blob = g.blob.clone()?;
    let image = g.images().next()?;
    let gltf::image::Source::View { view, .. } = image.source() else {
        return None;
    };
    let png = &blob[view.offset()..view.offset() + view.length()];
    let mut reader = png::Decoder::new(std::io::Cursor::new(png))
        .read_info()
        .unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb);
    buf.truncate(info.buffer_size());
    Some((info.width as usize, info.height as usize, buf))
}

/// What [`measure`] found.
#[derive(Debug, Default)]
pub struct SeamReport {
    pub road_triangles: usize,
    pub terrain_triangles: usize,
    /// Edges of the ground-level road surface with no road triangle on one side.
    pub boundary_edges: usize,
    /// Of those, the ones that are not also an edge of the terrain (same ends in 3D).
    pub boundary_edges_off_seam: usize,
    /// Where some of them are, and of the ground points in terrain (local x, y).
    pub off_seam_examples: Vec<[f64; 2]>,
    /// Largest height difference between a road boundary vertex and the nearest in height of the
    /// terrain vertices at the same place (two roads touching at different heights have two).
    pub max_seam_mismatch: f64,
    /// Where the worst of them are (local x, y, metres apart).
    pub mismatch_examples: Vec<[f64; 3]>,
    /// Road surface sample points (triangle centroids, ground roads and bridge decks) that lie in
    /// a terrain triangle, and of those, the ones where the terrain is above the road by > 1 cm.
    pub road_points_over_terrain: usize,
    pub terrain_above_road: usize,
    pub ground_points_in_terrain: usize,
    /// Deck points with terrain above them beside a higher ground-level road within 5 m (OSM
    /// maps that road over the deck without a bridge): counted, not a fault of the terrain.
    pub decks_under_ground_roads: usize,
    /// Where the terrain is above a road (local x, y, metres above).
    pub above_examples: Vec<[f64; 3]>,
}

type Key = (i64, i64);

fn key(p: [f32; 3]) -> Key {
    // Millimetres in the horizontal plane (x east, z south).
    (
        (p[0] as f64 * 1000.0).round() as i64,
        (p[2] as f64 * 1000.0).round() as i64,
    )
}

type Key3 = (i64, i64, i64);

fn key3(p: [f32; 3]) -> Key3 {
    let mm = |v: f32| (f64::from(v) * 1000.0).round() as i64;
    (mm(p[0]), mm(p[1]), mm(p[2]))
}

fn edge3(a: [f32; 3], b: [f32; 3]) -> (Key3, Key3) {
    let (a, b) = (key3(a), key3(b));
    if a <= b { (a, b) } else { (b, a) }
}

pub fn measure(parts: &[Part]) -> SeamReport {
    let mut r = SeamReport::default();
    let terrain: Vec<[[f32; 3]; 3]> = parts
        .iter()
        .filter(|p| p.node == "terrain")
        .flat_map(|p| p.triangles().collect::<Vec<_>>())
        .collect();
    r.terrain_triangles = terrain.len();
    let mut terrain_edges = HashSet::new();
    let mut terrain_heights: HashMap<Key, Vec<f32>> = HashMap::new();
    for t in &terrain {
        for k in 0..3 {
            terrain_edges.insert(edge3(t[k], t[(k + 1) % 3]));
            terrain_heights.entry(key(t[k])).or_default().push(t[k][1]);
        }
    }
    // Each edge: how many road triangles use it, and its two ends.
    type Uses = (u32, [[f32; 3]; 2]);
    let mut counts: HashMap<(Key3, Key3), Uses> = HashMap::new();
    for p in parts.iter().filter(|p| p.is_ground_surface()) {
        for t in p.triangles() {
            r.road_triangles += 1;
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                counts.entry(edge3(a, b)).or_insert((0, [a, b])).0 += 1;
            }
        }
    }
    for (e, (n, ends)) in &counts {
        if *n != 1 {
            continue;
        }
        r.boundary_edges += 1;
        // The same edge in 3D (to the millimetre) is a triangle of the terrain's.
        if !terrain_edges.contains(e) {
            r.boundary_edges_off_seam += 1;
            if r.off_seam_examples.len() < 10 {
                r.off_seam_examples
                    .push([f64::from(ends[0][0]), -f64::from(ends[0][2])]);
            }
        }
        for end in ends {
            // The terrain vertex nearest in height among those at this place.
            let k = key(*end);
            let Some(hs) = terrain_heights.get(&k) else {
                continue;
            };
            let d = hs
                .iter()
                .map(|h| (h - end[1]).abs())
                .fold(f32::MAX, f32::min) as f64;
            if d > 0.01 && r.mismatch_examples.len() < 10 {
                r.mismatch_examples
                    .push([f64::from(end[0]), -f64::from(end[2]), d]);
            }
            r.max_seam_mismatch = r.max_seam_mismatch.max(d);
        }
    }
    // Terrain triangles bucketed by the 50 m cells their boxes touch.
    const CELL: f32 = 50.0;
    let mut buckets: HashMap<(i32, i32), Vec<usize>> = HashMap::new();
    for (i, t) in terrain.iter().enumerate() {
        let (x0, x1) = (
            t.iter().map(|p| p[0]).fold(f32::MAX, f32::min),
            t.iter().map(|p| p[0]).fold(f32::MIN, f32::max),
        );
        let (z0, z1) = (
            t.iter().map(|p| p[2]).fold(f32::MAX, f32::min),
            t.iter().map(|p| p[2]).fold(f32::MIN, f32::max),
        );
        for cx in (x0 / CELL).floor() as i32..=(x1 / CELL).floor() as i32 {
            for cz in (z0 / CELL).floor() as i32..=(z1 / CELL).floor() as i32 {
                buckets.entry((cx, cz)).or_default().push(i);
            }
        }
    }
    let mut road_vertices: HashMap<(i32, i32), Vec<[f32; 3]>> = HashMap::new();
    for p in parts.iter().filter(|p| p.is_ground_surface()) {
        for v in &p.positions {
            let cell = ((v[0] / CELL).floor() as i32, (v[2] / CELL).floor() as i32);
            road_vertices.entry(cell).or_default().push(*v);
        }
    }
    for p in parts
        .iter()
        .filter(|p| p.is_ground_surface() || p.is_deck())
    {
        let ground = p.is_ground_surface();
        for t in p.triangles() {
            let c = [0, 1, 2].map(|k| (t[0][k] + t[1][k] + t[2][k]) / 3.0);
            let cell = ((c[0] / CELL).floor() as i32, (c[2] / CELL).floor() as i32);
            for &i in buckets.get(&cell).into_iter().flatten() {
                let Some(h) = height_in(&terrain[i], c[0], c[2]) else {
                    continue;
                };
                r.road_points_over_terrain += 1;
                if ground {
                    r.ground_points_in_terrain += 1;
                    if r.off_seam_examples.len() < 10 {
                        r.off_seam_examples.push([c[0] as f64, -c[2] as f64]);
                    }
                }
                if h > c[1] + 0.01 {
                    // A deck that OSM runs under a ground-level road's end (no bridge mapped for
                    // that road): the terrain there carries the higher road, not the deck.
                    if !ground && under_a_ground_road(&road_vertices, c) {
                        r.decks_under_ground_roads += 1;
                        continue;
                    }
                    r.terrain_above_road += 1;
                    if r.above_examples.len() < 10 {
                        r.above_examples.push([
                            f64::from(c[0]),
                            -f64::from(c[2]),
                            f64::from(h - c[1]),
                        ]);
                    }
                }
            }
        }
    }
    r
}

/// Whether a ground-level road surface within `NEAR_GROUND_ROAD` of `c` is higher than it.
fn under_a_ground_road(road_vertices: &HashMap<(i32, i32), Vec<[f32; 3]>>, c: [f32; 3]) -> bool {
    const NEAR_GROUND_ROAD: f32 = 5.0;
    let (cx, cz) = ((c[0] / 50.0).floor() as i32, (c[2] / 50.0).floor() as i32);
    (cx - 1..=cx + 1).any(|x| {
        (cz - 1..=cz + 1).any(|z| {
            road_vertices
                .get(&(x, z))
                .into_iter()
                .flatten()
                .any(|v| (v[0] - c[0]).hypot(v[2] - c[2]) < NEAR_GROUND_ROAD && v[1] > c[1])
        })
    })
}

/// The height of the triangle at (x, z), if that lies inside it.
fn height_in(t: &[[f32; 3]; 3], x: f32, z: f32) -> Option<f32> {
    let (a, b, c) = (t[0], t[1], t[2]);
    let d = (b[2] - c[2]) * (a[0] - c[0]) + (c[0] - b[0]) * (a[2] - c[2]);
    if d.abs() < 1e-12 {
        return None;
    }
    let l1 = ((b[2] - c[2]) * (x - c[0]) + (c[0] - b[0]) * (z - c[2])) / d;
    let l2 = ((c[2] - a[2]) * (x - c[0]) + (a[0] - c[0]) * (z - c[2])) / d;
    let l3 = 1.0 - l1 - l2;
    // Inside by 5 mm from every edge: float32 positions of a country 30 km across are rounded to
    // 1 mm, so a sliver's centroid on a shared edge can land that far in the neighbour.
    let inside = [(a, b, l3), (b, c, l1), (c, a, l2)]
        .iter()
        .all(|&(p, q, l)| {
            let len = (q[0] - p[0]).hypot(q[2] - p[2]);
            l > 0.0 && l * d.abs() / len.max(1e-9) > 5e-3
        });
    inside.then(|| l1 * a[1] + l2 * b[1] + l3 * c[1])
}

pub fn write(o: &roadgen::Outcome, dir: &Path) -> PathBuf {
    let file = dir.join("out.glb");
    let mut f = std::io::BufWriter::new(std::fs::File::create(&file).unwrap());
    roadgen_gltf::write_glb(o.network(), &mut f).unwrap();
    drop(f);
    file
}

/// check-gltf: 0 errors and 0 warnings from the Khronos validator.
pub fn assert_valid(file: &Path) {
    let Some(checker) = super::shared_tool("check-gltf") else {
        return;
    };
    let r = super::run_checker(&checker, &[file.to_str().unwrap()]);
    assert_eq!(
        r.get("result").map(String::as_str),
        Some("PASS"),
        "{}",
        r["output"]
    );
    assert_eq!(r["numErrors"], "0", "{}", r["output"]);
    assert_eq!(r["numWarnings"], "0", "{}", r["output"]);
}

pub fn assert_watertight(file: &Path) {
    let parts = read(file);
    let r = measure(&parts);
    eprintln!("{r:#?}");
    assert!(r.road_triangles > 0 && r.terrain_triangles > 0 && r.boundary_edges > 0);
    assert_eq!(
        r.boundary_edges_off_seam, 0,
        "road edges with neither road nor terrain beside"
    );
    assert!(
        r.max_seam_mismatch <= 0.01,
        "seam heights {} m apart",
        r.max_seam_mismatch
    );
    assert_eq!(
        r.ground_points_in_terrain, 0,
        "terrain inside the road area"
    );
    assert_eq!(r.terrain_above_road, 0, "terrain above a road");
}

/// No degenerate triangle and no edge of three or more triangles in the ground ([`ground_topology`]).
pub fn assert_clean_ground(file: &Path) {
    assert_eq!(
        ground_topology(&read(file)),
        (0, 0),
        "degenerate triangles, edges of 3+ triangles"
    );
}

/// The ground as `check-gltf --ground` reads it: the terrain and every `ground` node but the
/// markings, positions welded where their float32 values are equal. Returns the triangles under
/// 1 mm² or with a repeated vertex, and the edges of more than two triangles. (Computed here on
/// the welded positions themselves: the checker's area test indexes its welded vertex ids into
/// the unwelded positions.)
pub fn ground_topology(parts: &[Part]) -> (usize, usize) {
    let mut ids: HashMap<[u32; 3], u32> = HashMap::new();
    let mut welded: Vec<[f64; 3]> = Vec::new();
    let mut id = |p: [f32; 3]| {
        *ids.entry(p.map(f32::to_bits)).or_insert_with(|| {
            welded.push(p.map(f64::from));
            welded.len() as u32 - 1
        })
    };
    let mut triangles = Vec::new();
    for p in parts {
        let ground = p.node == "terrain" || p.flag("ground");
        if !ground || p.material == "road marking" {
            continue;
        }
        for t in p.indices.chunks(3) {
            triangles.push([0, 1, 2].map(|k| id(p.positions[t[k] as usize])));
        }
    }
    let area = |t: [u32; 3]| {
        let [a, b, c] = t.map(|v| welded[v as usize]);
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let n = [
            u[1] * w[2] - u[2] * w[1],
            u[2] * w[0] - u[0] * w[2],
            u[0] * w[1] - u[1] * w[0],
        ];
        0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
    };
    let mut degenerate = 0;
    let mut edges: HashMap<(u32, u32), usize> = HashMap::new();
    for t in triangles {
        let [a, b, c] = t;
        let repeated = a == b || b == c || a == c;
        if repeated || area(t) < 1e-6 {
            degenerate += 1;
        }
        if repeated {
            continue;
        }
        for (u, v) in [(a, b), (b, c), (c, a)] {
            *edges.entry((u.min(v), u.max(v))).or_insert(0) += 1;
        }
    }
    (degenerate, edges.values().filter(|&&n| n > 2).count())
}
