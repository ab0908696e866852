//! The benchmark's scale series: an extract and its DEM tiled N × N side by side, so the same
//! roads are N² times as many. Each copy moves east and south by the DEM's own extent, its
//! node and way ids shifted past the previous copy's, and the DEM is the real one tiled alike,
//! so every copy lies on its own copy of the terrain.
//!
//! ```text
//! cargo run --release --example tile_extract -- IN.osm.pbf DEM.tif N OUT.opl OUT.dem.tif
//! osmium cat OUT.opl -o OUT.osm.pbf      # what scripts/bench-scale.sh does next
//! ```
//!
//! Written as OPL (osmium's line format) because no crate we use writes PBF; osmium turns it
//! into PBF or XML. Only what roadgen reads is kept: the road ways and their nodes.

use roadgen_ir::{SourceDem, SourceNode, SourceWay, Tags};
use std::io::{BufWriter, Write};
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [input, dem, n, opl, dem_out] = args.as_slice() else {
        eprintln!("usage: tile_extract IN.osm.pbf DEM.tif N OUT.opl OUT.dem.tif");
        std::process::exit(2);
    };
    let n: usize = n.parse()?;
    let input = PathBuf::from(input);
    let options = roadgen::BuildOptions::default();
    let source = (roadgen::read::detect_input(&input)?.read)(&input, &options)?;
    let dem = roadgen_dem::read(&PathBuf::from(dem), None)?;
    if !dem.crs.is_wgs84_lonlat() {
        return Err("the DEM must be in longitude/latitude (EPSG:4326), as the OSM nodes".into());
    }
    let (width, height) = (dem.cols as f64 * dem.dx, dem.rows as f64 * dem.dy);
    let node_step = source.nodes.iter().map(|p| p.id).max().unwrap_or(0) + 1;
    let way_step = source.ways.iter().map(|w| w.id).max().unwrap_or(0) + 1;

    let mut out = BufWriter::new(std::fs::File::create(opl)?);
    // OPL wants the nodes first, then the ways, each in id order.
    for k in 0..n * n {
        let (dx, dy) = ((k % n) as f64 * width, -((k / n) as f64) * height);
        for p in &source.nodes {
            write_node(&mut out, p, k as i64 * node_step, dx, dy)?;
        }
    }
    for k in 0..n * n {
        for w in &source.ways {
            write_way(&mut out, w, k as i64 * way_step, k as i64 * node_step)?;
        }
    }
    out.flush()?;
    roadgen_dem::write_geotiff(&tiled(&dem, n), &PathBuf::from(dem_out))?;
    eprintln!(
        "{n} × {n}: {} nodes, {} ways; DEM {} × {} cells",
        n * n * source.nodes.len(),
        n * n * source.ways.len(),
        dem.cols * n,
        dem.rows * n
    );
    Ok(())
}

fn write_node(
    out: &mut impl Write,
    p: &SourceNode,
    id_shift: i64,
    dx: f64,
    dy: f64,
) -> std::io::Result<()> {
    write!(
        out,
        "n{} v1 x{:.7} y{:.7} T",
        p.id + id_shift,
        p.x + dx,
        p.y + dy
    )?;
    write_tags(out, &p.tags)?;
    writeln!(out)
}

fn write_way(
    out: &mut impl Write,
    w: &SourceWay,
    id_shift: i64,
    node_shift: i64,
) -> std::io::Result<()> {
    write!(out, "w{} v1 T", w.id + id_shift)?;
    write_tags(out, &w.tags)?;
    write!(out, " N")?;
    for (i, n) in w.nodes.iter().enumerate() {
        let sep = if i == 0 { "" } else { "," };
        write!(out, "{sep}n{}", n + node_shift)?;
    }
    writeln!(out)
}

fn write_tags(out: &mut impl Write, tags: &Tags) -> std::io::Result<()> {
    for (i, (k, v)) in tags.iter().enumerate() {
        let sep = if i == 0 { "" } else { "," };
        write!(out, "{sep}{}={}", escape(k), escape(v))?;
    }
    Ok(())
}

/// OPL's escaping: any character but letters, digits and a few safe marks as `%hex%`.
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if c.is_ascii_alphanumeric() || matches!(c, '_' | ':' | '.' | '-' | ';' | '/') {
            out.push(c);
        } else {
            out.push_str(&format!("%{:x}%", c as u32));
        }
    }
    out
}

/// The DEM repeated `n` times east and `n` times south.
fn tiled(dem: &SourceDem, n: usize) -> SourceDem {
    let cols = dem.cols * n;
    let mut values = Vec::with_capacity(cols * dem.rows * n);
    for _ in 0..n {
        for row in 0..dem.rows {
            let line = &dem.values[row * dem.cols..(row + 1) * dem.cols];
            for _ in 0..n {
                values.extend_from_slice(line);
            }
        }
    }
    SourceDem {
        cols,
        rows: dem.rows * n,
        values,
        ..dem.clone()
    }
}
