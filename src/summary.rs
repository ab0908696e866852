//! The model summary: what the input held and what the graph made of it. It is the `.report.json`,
//! the table `roadgen info` prints, and what the snapshot tests pin. No times, no absolute paths:
//! the same input gives the same summary on every machine.

use roadgen_ir::{BBox, Diagnostics, JunctionKind, RoadGraph, SourceData, WarningKind};
use serde::Serialize;
use std::collections::{BTreeMap, HashMap, HashSet};
use std::path::Path;

#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    pub roadgen: &'static str,
    pub input: SourceSummary,
    pub crs: CrsSummary,
    pub graph: GraphSummary,
    pub network: NetworkSummary,
    pub warnings: BTreeMap<String, WarningKind>,
}

/// The semantic network: counts, what the stages measured (`passes`), and the geometric quality
/// measures.
#[derive(Clone, Debug, Serialize)]
pub struct NetworkSummary {
    /// The rule of the road (why: `passes.driving_side`).
    pub driving_side: roadgen_ir::DrivingSide,
    pub roads: u64,
    pub links: u64,
    pub intersections: u64,
    pub lanes: u64,
    pub ilanes: u64,
    pub ilanes_by_turn: BTreeMap<String, u64>,
    pub connectors: u64,
    pub conflicts_by_kind: BTreeMap<String, u64>,
    /// Pedestrians' walking areas and crossings at the Intersections (with sidewalks only).
    #[serde(skip_serializing_if = "is_zero")]
    pub walking_areas: u64,
    #[serde(skip_serializing_if = "is_zero")]
    pub crossings: u64,
    pub passes: crate::stages::Stats,
    pub quality: crate::measure::Quality,
}

#[derive(Clone, Debug, Serialize)]
pub struct SourceSummary {
    /// The file name without its directories.
    pub file: String,
    pub format: &'static str,
    pub ways_in_file: u64,
    pub nodes_in_file: u64,
    /// Ways with a road class (`highway=*`), of every class.
    pub highway_ways: u64,
    pub highway_ways_by_class: BTreeMap<String, u64>,
    /// Distinct nodes those ways reference, and the references (a closed way names its first node twice).
    pub highway_nodes: u64,
    pub highway_node_refs: u64,
    /// How many nodes are shared by exactly N distinct highway ways.
    pub nodes_shared_by_n_ways: BTreeMap<u32, u64>,
    /// How many nodes highway ways reference exactly N times, N ≥ 2 (a closed way's first node counts
    /// twice): the junction-candidate count of the data's SOURCES.md, made with osmium.
    pub nodes_referenced_n_times: BTreeMap<u32, u64>,
}

impl SourceSummary {
    pub fn of(path: &Path, format: &'static str, s: &SourceData) -> Self {
        let mut by_class: BTreeMap<String, u64> = BTreeMap::new();
        let mut ways_per_node: HashMap<i64, u32> = HashMap::new();
        let mut refs_per_node: HashMap<i64, u32> = HashMap::new();
        let mut highway_ways = 0;
        for w in &s.ways {
            let Some(class) = roadgen_ir::road_class(&w.tags) else {
                continue;
            };
            highway_ways += 1;
            *by_class.entry(class.to_owned()).or_default() += 1;
            for &id in &w.nodes {
                *refs_per_node.entry(id).or_default() += 1;
            }
            let distinct: HashSet<i64> = w.nodes.iter().copied().collect();
            for id in distinct {
                *ways_per_node.entry(id).or_default() += 1;
            }
        }
        let histogram = |per_node: &HashMap<i64, u32>| {
            let mut h: BTreeMap<u32, u64> = BTreeMap::new();
            for &n in per_node.values().filter(|&&n| n >= 2) {
                *h.entry(n).or_default() += 1;
            }
            h
        };
        Self {
            file: path
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default(),
            format,
            ways_in_file: s.ways_in_file,
            nodes_in_file: s.nodes_in_file,
            highway_ways,
            highway_ways_by_class: by_class,
            highway_nodes: ways_per_node.len() as u64,
            highway_node_refs: refs_per_node.values().map(|&n| u64::from(n)).sum(),
            nodes_shared_by_n_ways: histogram(&ways_per_node),
            nodes_referenced_n_times: histogram(&refs_per_node),
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct CrsSummary {
    pub epsg: Option<u32>,
    pub proj: String,
    /// Projected coordinates of local (0, 0).
    pub origin: [f64; 2],
    pub lonlat_bbox: [f64; 4],
    pub local_bbox: [f64; 4],
}

#[derive(Clone, Debug, Serialize)]
pub struct GraphSummary {
    pub ways_used: u64,
    pub segments: u64,
    pub nodes: u64,
    pub junctions: u64,
    /// Junctions by number of legs (1 = dead end, 2 = continuation).
    pub junctions_by_legs: BTreeMap<u32, u64>,
    /// Junctions made of more than one node, the nodes in them, and the segments inside them.
    pub joined_junctions: u64,
    pub nodes_in_joined_junctions: u64,
    pub internal_segments: u64,
    pub traffic_signal_junctions: u64,
    pub oneway_segments: u64,
    pub roundabout_segments: u64,
    pub bridge_segments: u64,
    pub tunnel_segments: u64,
    pub km: f64,
    pub km_by_class: BTreeMap<String, f64>,
    /// Length times lanes, both directions.
    pub lane_km: f64,
}

fn round(v: f64, decimals: i32) -> f64 {
    let f = 10f64.powi(decimals);
    (v * f).round() / f
}

fn bbox(b: &BBox, decimals: i32) -> [f64; 4] {
    [
        round(b.min_x, decimals),
        round(b.min_y, decimals),
        round(b.max_x, decimals),
        round(b.max_y, decimals),
    ]
}

impl Summary {
    pub fn new(
        input: SourceSummary,
        g: &RoadGraph,
        net: &roadgen_ir::Network,
        stats: &crate::stages::Stats,
        quality: crate::measure::Quality,
        diagnostics: &Diagnostics,
    ) -> Self {
        let mut by_legs: BTreeMap<u32, u64> = BTreeMap::new();
        let (mut joined, mut in_joined, mut signals) = (0, 0, 0);
        for j in &g.junctions {
            *by_legs.entry(j.legs.len() as u32).or_default() += 1;
            if j.nodes.len() > 1 {
                joined += 1;
                in_joined += j.nodes.len() as u64;
            }
            if j.traffic_signals && j.kind == JunctionKind::Junction {
                signals += 1;
            }
        }
        let mut km_by_class: BTreeMap<String, f64> = BTreeMap::new();
        let (mut km, mut lane_km) = (0.0, 0.0);
        let count =
            |f: fn(&roadgen_ir::Segment) -> bool| g.segments.iter().filter(|s| f(s)).count() as u64;
        for s in &g.segments {
            let len = roadgen_ir::polyline_length(&s.points) / 1000.0;
            km += len;
            lane_km += len * f64::from(s.attrs.lanes_forward + s.attrs.lanes_backward);
            *km_by_class.entry(s.attrs.class.clone()).or_default() += len;
        }
        let ways_used = g
            .segments
            .iter()
            .map(|s| s.way_id)
            .collect::<HashSet<_>>()
            .len() as u64;
        let gr = &g.georef;
        Summary {
            roadgen: env!("CARGO_PKG_VERSION"),
            input,
            crs: CrsSummary {
                epsg: gr.epsg,
                proj: gr.proj.clone(),
                origin: [gr.origin.x, gr.origin.y],
                lonlat_bbox: bbox(&gr.lonlat_bbox, 7),
                local_bbox: bbox(&gr.local_bbox, 3),
            },
            graph: GraphSummary {
                ways_used,
                segments: g.segments.len() as u64,
                nodes: g.nodes.len() as u64,
                junctions: g.junctions.len() as u64,
                junctions_by_legs: by_legs,
                joined_junctions: joined,
                nodes_in_joined_junctions: in_joined,
                internal_segments: count(|s| s.internal_to.is_some()),
                traffic_signal_junctions: signals,
                oneway_segments: count(|s| s.attrs.oneway),
                roundabout_segments: count(|s| s.attrs.roundabout),
                bridge_segments: count(|s| s.attrs.bridge),
                tunnel_segments: count(|s| s.attrs.tunnel),
                km: round(km, 3),
                km_by_class: km_by_class
                    .into_iter()
                    .map(|(k, v)| (k, round(v, 3)))
                    .collect(),
                lane_km: round(lane_km, 3),
            },
            network: network_summary(net, stats, quality),
            warnings: diagnostics.warnings.clone(),
        }
    }

    /// The warning summary, one line per kind: "12 × way with fewer than two nodes (way 1, way 7, ...)".
    pub fn warning_lines(&self) -> Vec<String> {
        self.warnings
            .iter()
            .map(|(kind, w)| {
                let examples: Vec<&str> = w
                    .examples
                    .iter()
                    .map(String::as_str)
                    .filter(|e| !e.is_empty())
                    .collect();
                let more = if (w.count as usize) > examples.len() && !examples.is_empty() {
                    ", ..."
                } else {
                    ""
                };
                if examples.is_empty() {
                    format!("{} × {kind}", w.count)
                } else {
                    format!("{} × {kind} ({}{more})", w.count, examples.join(", "))
                }
            })
            .collect()
    }
}

fn network_summary(
    net: &roadgen_ir::Network,
    stats: &crate::stages::Stats,
    quality: crate::measure::Quality,
) -> NetworkSummary {
    let mut by_turn: BTreeMap<String, u64> = BTreeMap::new();
    for il in &net.ilanes {
        *by_turn
            .entry(format!("{:?}", il.turn).to_lowercase())
            .or_default() += 1;
    }
    let mut by_kind: BTreeMap<String, u64> = BTreeMap::new();
    for c in &net.conflicts {
        *by_kind
            .entry(format!("{:?}", c.kind).to_lowercase())
            .or_default() += 1;
    }
    let mut passes = stats.clone();
    passes.max_smoothing_deviation = round(passes.max_smoothing_deviation, 3);
    passes.max_bend_move = round(passes.max_bend_move, 3);
    let mut quality = quality;
    for v in [
        &mut quality.max_link_overlap,
        &mut quality.max_foreign_overlap,
        &mut quality.max_intersection_overlap,
        &mut quality.intersection_area_median,
        &mut quality.intersection_area_p95,
        &mut quality.intersection_area_max,
    ] {
        *v = round(*v, 2);
    }
    NetworkSummary {
        driving_side: net.driving_side,
        roads: net.roads.len() as u64,
        links: net.links.len() as u64,
        intersections: net.intersections.len() as u64,
        lanes: net.lanes.len() as u64,
        ilanes: net.ilanes.len() as u64,
        ilanes_by_turn: by_turn,
        connectors: net.connectors.len() as u64,
        conflicts_by_kind: by_kind,
        walking_areas: net.walking_areas.len() as u64,
        crossings: net.crossings.len() as u64,
        passes,
        quality,
    }
}

/// The summary as the table `roadgen info` prints.
pub fn table(s: &Summary) -> String {
    use std::fmt::Write;
    let mut t = String::new();
    let i = &s.input;
    let g = &s.graph;
    let _ = writeln!(t, "input            {} ({})", i.file, i.format);
    let _ = writeln!(
        t,
        "in the file      {} ways, {} nodes",
        i.ways_in_file, i.nodes_in_file
    );
    let _ = writeln!(
        t,
        "highway ways     {} ({} node references, {} distinct nodes)",
        i.highway_ways, i.highway_node_refs, i.highway_nodes
    );
    let _ = writeln!(t, "\nhighway ways by class");
    let mut classes: Vec<_> = i.highway_ways_by_class.iter().collect();
    classes.sort_by(|a, b| b.1.cmp(a.1).then(a.0.cmp(b.0)));
    for (class, n) in classes {
        let km = g
            .km_by_class
            .get(class)
            .map_or(String::from("not in network"), |km| format!("{km:.1} km"));
        let _ = writeln!(t, "  {class:<18} {n:>6}   {km}");
    }
    let _ = writeln!(
        t,
        "\njunction candidates   nodes shared by N ways   nodes referenced N times"
    );
    let ns: std::collections::BTreeSet<&u32> = i
        .nodes_shared_by_n_ways
        .keys()
        .chain(i.nodes_referenced_n_times.keys())
        .collect();
    for n in ns {
        let by_ways = i.nodes_shared_by_n_ways.get(n).copied().unwrap_or(0);
        let by_refs = i.nodes_referenced_n_times.get(n).copied().unwrap_or(0);
        let _ = writeln!(t, "  N = {n:<16} {by_ways:>8} {by_refs:>26}");
    }
    let _ = writeln!(
        t,
        "\nnetwork          {} segments from {} ways, {:.1} km, {:.1} lane-km",
        g.segments, g.ways_used, g.km, g.lane_km
    );
    let _ = writeln!(
        t,
        "                 {} nodes in {} junctions ({} joined from {} nodes)",
        g.nodes, g.junctions, g.joined_junctions, g.nodes_in_joined_junctions
    );
    let _ = writeln!(
        t,
        "                 one-way {}, roundabout {}, bridge {}, tunnel {} segments; {} signalised junctions",
        g.oneway_segments,
        g.roundabout_segments,
        g.bridge_segments,
        g.tunnel_segments,
        g.traffic_signal_junctions
    );
    let _ = writeln!(t, "\njunctions by legs");
    for (legs, count) in &g.junctions_by_legs {
        let what = match legs {
            0 | 1 => " (dead end)",
            2 => " (continuation)",
            _ => "",
        };
        let _ = writeln!(t, "  {:<18} {count:>6}", format!("{legs}{what}"));
    }
    let n = &s.network;
    let q = &n.quality;
    let _ = writeln!(
        t,
        "\nsemantic network {} roads, {} Links, {} Intersections, {} lanes, {} I_Lanes, {} Connectors",
        n.roads, n.links, n.intersections, n.lanes, n.ilanes, n.connectors
    );
    let _ = writeln!(
        t,
        "                 Intersection area median {:.0} m², 95th percentile {:.0} m², largest {:.0} m²",
        q.intersection_area_median, q.intersection_area_p95, q.intersection_area_max
    );
    let _ = writeln!(
        t,
        "                 axis smoothing moved the axes by at most {:.2} m; tight bends of {} roads eased, by at most {:.2} m",
        n.passes.max_smoothing_deviation, n.passes.eased_roads, n.passes.max_bend_move
    );
    if let Some(e) = &n.passes.elevation {
        let _ = writeln!(
            t,
            "elevation        roughness {:.3} m (draped on the DEM {:.3} m), grade p95 {:.1} % ({:.1} %), {} roads over their limit where the terrain is steeper",
            e.ours.roughness,
            e.draped.roughness,
            100.0 * e.ours.p95_grade,
            100.0 * e.draped.p95_grade,
            e.roads_following_steep_terrain
        );
        let _ = writeln!(
            t,
            "                 {:.2} m RMS from the ground (largest {:.1} m), seams {:.3} m, {} crossings of levels ({} under 4.5 m)",
            e.ours.rms_deviation,
            e.ours.max_deviation,
            e.max_seam_step,
            e.level_crossings,
            e.crossings_under_clearance
        );
    }
    let _ = writeln!(
        t,
        "checks           invalid polygons {} Links / {} Intersections, overlapping Link pairs {}, Links over other Intersections {} / over their own {}, overlapping Intersection pairs {}, seam gaps {}",
        q.invalid_link_polygons,
        q.invalid_intersection_polygons,
        q.overlapping_links,
        q.links_overlapping_foreign_intersections,
        q.links_overlapping_own_intersections,
        q.overlapping_intersections,
        q.seam_gaps
    );
    let _ = writeln!(
        t,
        "                 as a GIS check sees them: {} overlapping pairs over {} m² ({} of them ground Links by junctions on bridges or in tunnels)",
        q.gis_overlapping_pairs,
        crate::measure::GIS_OVERLAP,
        q.gis_pairs_off_ground_intersections
    );
    if s.network.passes.terrain.is_some() {
        let _ = writeln!(
            t,
            "                 ground mesh: degenerate triangles {}, edges of 3+ triangles {}",
            q.ground_degenerate_triangles, q.ground_nonmanifold_edges
        );
    }
    for (counter, places) in &q.examples {
        let _ = writeln!(t, "  {}: {}", counter.replace('_', " "), places.join("; "));
    }
    let c = &s.crs;
    let b = c.lonlat_bbox;
    let _ = writeln!(
        t,
        "\nbbox (lon/lat)   {:.6}, {:.6} - {:.6}, {:.6}",
        b[0], b[1], b[2], b[3]
    );
    let crs = c
        .epsg
        .map_or_else(|| c.proj.clone(), |e| format!("EPSG:{e} ({})", c.proj));
    let _ = writeln!(t, "local CRS        {crs}");
    let _ = writeln!(t, "local origin     {:.0}, {:.0}", c.origin[0], c.origin[1]);
    t
}

fn is_zero(n: &u64) -> bool {
    *n == 0
}
