//! The `roadgen` command line.

use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use roadgen::pipeline::{Outcome, Progress};
use roadgen::write as output;
use roadgen::{BuildOptions, read, typemap::Typemap};
use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

#[derive(Parser)]
#[command(
    name = "roadgen",
    version,
    about = "3D road networks from open GIS data: OSM, shapefile or GeoJSON road axes in; SUMO, OpenDRIVE, glTF, CityJSON and GeoJSON out."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// No progress output on stderr (errors and the warning summary are still printed).
    #[arg(long, short, global = true)]
    quiet: bool,
}

#[derive(Subcommand)]
enum Command {
    /// Build the network from INPUT and write the outputs.
    #[command(after_help = "Examples:
  roadgen build andorra.osm.pbf -o out
  roadgen build andorra.osm.pbf --dem N42E001.hgt.zip --formats sumo,profiles -o out
  roadgen build andorra.osm.pbf --dem andorra_dem.tif --formats opendrive -o out
  roadgen build roads.shp --crs 25831 --formats report -o out
  roadgen build city.osm --typemap my-types.toml --classes track --name city -o out
  roadgen build oakham.osm --driving-side left --formats sumo,opendrive -o out
  roadgen build city.osm.pbf --sidewalks --cycleways guess --stops \\
      --classes footway,pedestrian,steps,cycleway,tram --formats sumo -o out   # every mode")]
    Build {
        /// Road axes: .osm, .osm.gz, .osm.pbf, .shp (with .dbf and .prj), .geojson.
        input: PathBuf,
        /// Output directory (created if missing).
        #[arg(short, long, default_value = ".")]
        output: PathBuf,
        /// Output formats, comma-separated, or `all` (see `roadgen formats`).
        #[arg(long, default_value = "all")]
        formats: String,
        /// Output file name stem (default: the input's name without extensions).
        #[arg(long)]
        name: Option<String>,
        #[command(flatten)]
        graph: GraphArgs,
        #[command(flatten)]
        out: OutArgs,
    },
    /// Describe what INPUT holds: roads by class, nodes, junctions by legs, km, extent, CRS.
    #[command(after_help = "Examples:
  roadgen info andorra.osm.pbf
  roadgen info roads.geojson --json")]
    Info {
        input: PathBuf,
        /// Print the summary as JSON instead of a table.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        graph: GraphArgs,
    },
    /// Build the embedded sample town (no input files needed).
    #[command(after_help = "Example:\n  roadgen demo -o out")]
    Demo {
        #[arg(short, long, default_value = "out")]
        output: PathBuf,
        #[arg(long, default_value = "all")]
        formats: String,
        #[command(flatten)]
        out: OutArgs,
    },
    /// The terrain alone, from DEMs and optional imagery, as a glTF (no roads): to check a drape
    /// or to make a textured ground tile. Covers the imagery (or the DEM without one).
    #[command(after_help = "Examples:
  roadgen terrain --dem dem_1arcsec.tif --imagery satellite.tif -o out
  roadgen terrain --dem N42E001.hgt.zip --texture-size 4096 --name andorra -o out")]
    Terrain {
        /// DEM files (GeoTIFF, SRTM .hgt or .hgt.zip); the first that covers a point gives its
        /// height.
        #[arg(long = "dem", value_name = "FILE", required = true)]
        dems: Vec<PathBuf>,
        #[arg(long, value_name = "FILE")]
        imagery: Option<PathBuf>,
        #[arg(long, value_name = "EPSG", value_parser = parse_epsg)]
        imagery_crs: Option<u32>,
        /// CRS of the GeoTIFF DEMs, for files whose GeoKeys say nothing or say it wrongly.
        #[arg(long, value_name = "EPSG", value_parser = parse_known_epsg)]
        dem_crs: Option<u32>,
        /// Local metric CRS (default: the UTM zone of the area's centre).
        #[arg(long, value_name = "EPSG", value_parser = parse_epsg)]
        crs: Option<u32>,
        #[arg(long, default_value_t = 2048, value_name = "PIXELS", value_parser = clap::value_parser!(u32).range(16..=16384))]
        texture_size: u32,
        #[arg(short, long, default_value = ".")]
        output: PathBuf,
        /// Output file name stem (default: the imagery's or the first DEM's name).
        #[arg(long)]
        name: Option<String>,
    },
    /// List the input and output formats.
    Formats,
}

#[derive(Args)]
struct OutArgs {
    /// Draw only this area in the preview: min lon, min lat, max lon, max lat.
    #[arg(
        long,
        value_delimiter = ',',
        value_name = "W,S,E,N",
        allow_negative_numbers = true
    )]
    bbox: Option<Vec<f64>>,
    /// The preview's larger side, in pixels.
    #[arg(long, default_value_t = 2048, value_name = "PIXELS")]
    preview_size: u32,
}

impl OutArgs {
    fn options(&self) -> Result<output::OutputOptions> {
        let preview_bbox = match self.bbox.as_deref() {
            None => None,
            Some([w, s, e, n]) if w < e && s < n => Some([*w, *s, *e, *n]),
            Some(_) => bail!(
                "--bbox takes min lon, min lat, max lon, max lat (west < east, south < north)"
            ),
        };
        if !(16..=16384).contains(&self.preview_size) {
            bail!("--preview-size must be 16 to 16384 pixels");
        }
        Ok(output::OutputOptions {
            preview_bbox,
            preview_size: self.preview_size,
        })
    }
}

#[derive(Args)]
struct GraphArgs {
    /// Typemap TOML merged over the built-in one (lane widths, lanes, speeds, design parameters).
    #[arg(long, value_name = "FILE")]
    typemap: Option<PathBuf>,
    /// Road classes to include beyond the drivable ones, comma-separated (e.g. track,footway).
    #[arg(long, value_delimiter = ',', value_name = "LIST")]
    classes: Vec<String>,
    /// Local metric CRS as an EPSG code (default: the UTM zone of the data's centre).
    #[arg(long, value_name = "EPSG", value_parser = parse_epsg)]
    crs: Option<u32>,
    /// CRS of the input coordinates, when the file does not say (or says wrongly).
    #[arg(long, value_name = "EPSG", value_parser = parse_epsg)]
    source_crs: Option<u32>,
    /// Join junction nodes connected by a road shorter than this many metres (0: never).
    #[arg(long, default_value_t = 10.0, value_name = "METRES")]
    junction_join: f64,
    /// Cut ways at nodes missing from the file instead of failing (clipped extracts).
    #[arg(long)]
    allow_missing_nodes: bool,
    /// Douglas–Peucker tolerance for Link boundaries, in metres.
    #[arg(long, default_value_t = 0.05, value_name = "METRES")]
    simplify: f64,
    /// DEM for the heights: GeoTIFF, SRTM .hgt or .hgt.zip; repeat for several tiles (the first
    /// that covers a point gives its height). Without one the network is flat.
    #[arg(long = "dem", value_name = "FILE")]
    dems: Vec<PathBuf>,
    /// CRS of the GeoTIFF DEMs, for files whose GeoKeys say nothing or say it wrongly (GeoKeys
    /// with an EPSG code or a user-defined CRS by its parameters are read without it).
    #[arg(long, value_name = "EPSG", value_parser = parse_known_epsg)]
    dem_crs: Option<u32>,
    /// Height (m) for road points no DEM covers, instead of failing. Without --dem, the ground is
    /// flat at this height everywhere: the roads get profiles (bridges lifted over what they
    /// cross) and the glTF a terrain with the roads cut in.
    #[arg(long, value_name = "METRES")]
    flat_outside: Option<f64>,
    /// Larger side, in pixels, of the picture draped over the terrain in the glTF.
    #[arg(long, default_value_t = 2048, value_name = "PIXELS", value_parser = clap::value_parser!(u32).range(16..=16384))]
    texture_size: u32,
    /// Imagery to drape over the terrain in the glTF: a GeoTIFF, or a PNG / JPEG with a world
    /// file (.pgw / .jgw / .wld) beside it. Reprojected to the network's CRS; where it has no
    /// data, and without it, the terrain shows a hillshade of the DEM.
    #[arg(long, value_name = "FILE")]
    imagery: Option<PathBuf>,
    /// CRS of imagery placed by a world file (world files do not say), or replacing what a
    /// GeoTIFF's GeoKeys say.
    #[arg(long, value_name = "EPSG", value_parser = parse_epsg)]
    imagery_crs: Option<u32>,
    /// The side of the road traffic keeps to (default: the side of the country the data's centre
    /// lies in; the report says which and why).
    #[arg(long, value_name = "SIDE")]
    driving_side: Option<SideArg>,
    /// Sidewalks beside the carriageways, from `sidewalk=*` tags, else guessed for the class on
    /// roads of 50 km/h or less (the typemap's `sidewalks`); verges on walkable roads without
    /// them; walking areas and crossings at the junctions (and where `highway=crossing` maps one).
    #[arg(long)]
    sidewalks: bool,
    /// Cycle lanes and tracks where `cycleway=*` tags map them (`lane`, `track`,
    /// `opposite_lane`, per side with `cycleway:left|right`), between the carriageway and the
    /// sidewalk, joined through junctions. `--cycleways guess` also paints 1.5 m lanes at the
    /// kerbs of roads with none mapped, of more than 20 and up to 80 km/h, that bicycles ride (the
    /// typemap's `cycle_lanes`; as netconvert's `--bikelanes.guess`)
    #[arg(long, value_name = "WHICH", num_args = 0..=1, default_missing_value = "mapped")]
    cycleways: Option<CyclewaysArg>,
    /// Bus and tram stops where OSM maps them (`highway=bus_stop`, `public_transport=platform`
    /// or `stop_position`, `railway=tram_stop`), on the kerb lane of their side of the road
    /// (a tram stop on the lane with rails, with `--classes tram`): SUMO `busStop`s in
    /// NAME.add.xml, OpenDRIVE stations, a GeoJSON layer.
    #[arg(long)]
    stops: bool,
}

/// `--cycleways`' values.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum CyclewaysArg {
    /// Only those OSM maps.
    Mapped,
    /// Those OSM maps, and guessed ones where the typemap's class has them.
    Guess,
}

/// `--driving-side`'s values.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum SideArg {
    Left,
    Right,
}

/// An EPSG code roadgen can project from (its CRS table), for the rasters' CRSs.
fn parse_known_epsg(s: &str) -> Result<u32, String> {
    let code = parse_epsg(s)?;
    roadgen::projection::epsg_definition(code).map_err(|e| e.to_string())?;
    Ok(code)
}

fn parse_epsg(s: &str) -> Result<u32, String> {
    let digits = s
        .trim()
        .trim_start_matches("EPSG:")
        .trim_start_matches("epsg:");
    digits
        .parse()
        .map_err(|_| format!("'{s}' is not an EPSG code (e.g. 32631 or EPSG:32631)"))
}

impl GraphArgs {
    fn options(&self) -> Result<BuildOptions> {
        let typemap = match &self.typemap {
            Some(p) => Typemap::load(p)?,
            None => Typemap::built_in(),
        };
        for c in &self.classes {
            if typemap.class(c).is_none() {
                bail!("--classes: '{c}' is not a class of the typemap; add it to a --typemap file");
            }
        }
        if !(self.simplify.is_finite() && self.simplify >= 0.0) {
            bail!(
                "--simplify must be a distance in metres, not {}",
                self.simplify
            );
        }
        if !(self.junction_join.is_finite() && self.junction_join >= 0.0) {
            bail!(
                "--junction-join must be a distance in metres, not {}",
                self.junction_join
            );
        }
        Ok(BuildOptions {
            typemap,
            extra_classes: self.classes.clone(),
            crs: self.crs,
            source_crs: self.source_crs.map(roadgen_ir::SourceCrs::Epsg),
            junction_join: self.junction_join,
            allow_missing_nodes: self.allow_missing_nodes,
            simplify_tolerance: self.simplify,
            dems: self.dems.clone(),
            flat_outside: self.flat_outside,
            terrain_mesh: true,
            texture_size: self.texture_size,
            imagery: self.imagery.clone(),
            imagery_crs: self.imagery_crs,
            dem_crs: self.dem_crs,
            driving_side: self.driving_side.map(|s| match s {
                SideArg::Left => roadgen_ir::DrivingSide::Left,
                SideArg::Right => roadgen_ir::DrivingSide::Right,
            }),
            sidewalks: self.sidewalks,
            cycleways: match self.cycleways {
                None => roadgen::options::Cycleways::None,
                Some(CyclewaysArg::Mapped) => roadgen::options::Cycleways::Mapped,
                Some(CyclewaysArg::Guess) => roadgen::options::Cycleways::Guessed,
            },
            stops: self.stops,
        })
    }
}

/// A spinner per step on stderr, with the time each step took.
struct Spinners {
    quiet: bool,
    current: RefCell<Option<(ProgressBar, Instant)>>,
}

impl Progress for Spinners {
    fn start(&self, step: &str) {
        if self.quiet {
            return;
        }
        let bar = ProgressBar::new_spinner().with_message(step.to_owned());
        bar.set_style(
            ProgressStyle::with_template("{spinner} {msg} {elapsed}").expect("valid template"),
        );
        bar.enable_steady_tick(Duration::from_millis(100));
        *self.current.borrow_mut() = Some((bar, Instant::now()));
    }

    fn finish(&self, step: &str) {
        if let Some((bar, t)) = self.current.borrow_mut().take() {
            bar.finish_and_clear();
            eprintln!("  {step}: {:.2} s", t.elapsed().as_secs_f64());
        }
    }
}

fn stem(input: &Path) -> String {
    let name = input
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "roads".into());
    let lower = name.to_ascii_lowercase();
    for ext in [
        ".osm.pbf", ".osm.gz", ".osm", ".pbf", ".shp", ".dbf", ".shx", ".geojson", ".json", ".xml",
    ] {
        if lower.ends_with(ext) && name.len() > ext.len() {
            return name[..name.len() - ext.len()].to_owned();
        }
    }
    name
}

fn build_and_write(
    input: &Path,
    dir: &Path,
    name: &str,
    formats: &str,
    options: &BuildOptions,
    out: &output::OutputOptions,
    progress: &Spinners,
) -> Result<Outcome> {
    let formats = output::parse_formats(formats).map_err(anyhow::Error::msg)?;
    let options = &BuildOptions {
        terrain_mesh: formats.iter().any(|f| f.needs_meshes),
        ..options.clone()
    };
    let outcome = roadgen::build(input, options, progress)?;
    progress.start("writing");
    let written = output::write_outputs(dir, name, &formats, &outcome, out)?;
    progress.finish("writing");
    let g = &outcome.summary().graph;
    if !progress.quiet {
        eprintln!(
            "built {} segments ({:.1} km), {} junctions from {} ways",
            g.segments, g.km, g.junctions, g.ways_used
        );
        for path in &written {
            eprintln!("wrote {}", path.display());
        }
    }
    print_warnings(&outcome);
    Ok(outcome)
}

fn print_warnings(outcome: &Outcome) {
    let lines = outcome.summary().warning_lines();
    if !lines.is_empty() {
        eprintln!("warnings (repaired or skipped):");
        for l in lines {
            eprintln!("  {l}");
        }
    }
}

fn run(cli: Cli) -> Result<()> {
    let progress = Spinners {
        quiet: cli.quiet,
        current: RefCell::new(None),
    };
    match cli.command {
        Command::Build {
            input,
            output,
            formats,
            name,
            graph,
            out,
        } => {
            let options = graph.options()?;
            let out = out.options()?;
            let name = name.unwrap_or_else(|| stem(&input));
            build_and_write(&input, &output, &name, &formats, &options, &out, &progress)?;
        }
        Command::Info { input, json, graph } => {
            let options = graph.options()?;
            let outcome = roadgen::build(&input, &options, &progress)?;
            if json {
                println!("{}", serde_json::to_string_pretty(outcome.summary())?);
            } else {
                print!("{}", roadgen::summary::table(outcome.summary()));
            }
            print_warnings(&outcome);
        }
        Command::Demo {
            output,
            formats,
            out,
        } => {
            let out = out.options()?;
            std::fs::create_dir_all(&output).with_context(|| {
                format!("{}: cannot create the output directory", output.display())
            })?;
            let input = output.join(format!("{}.osm", roadgen::demo::NAME));
            std::fs::write(&input, roadgen::demo::HILLTOWN_OSM)
                .with_context(|| format!("{}: cannot write the demo input", input.display()))?;
            let dem_path = output.join(format!("{}.dem.tif", roadgen::demo::NAME));
            let dem = roadgen::demo::dem();
            roadgen_dem::write_geotiff(&dem, &dem_path)?;
            if !cli.quiet {
                eprintln!(
                    "demo DEM: {} x {} cells of 10 m, written to {}",
                    dem.cols,
                    dem.rows,
                    dem_path.display()
                );
            }
            let options = BuildOptions {
                dems: vec![dem_path],
                ..BuildOptions::default()
            };
            build_and_write(
                &input,
                &output,
                roadgen::demo::NAME,
                &formats,
                &options,
                &out,
                &progress,
            )?;
        }
        Command::Terrain {
            dems,
            imagery,
            imagery_crs,
            dem_crs,
            crs,
            texture_size,
            output,
            name,
        } => {
            let options = BuildOptions {
                dems: dems.clone(),
                imagery: imagery.clone(),
                imagery_crs,
                dem_crs,
                crs,
                texture_size,
                ..BuildOptions::default()
            };
            let name = name.unwrap_or_else(|| {
                let file = imagery.as_ref().unwrap_or(&dems[0]);
                file.file_stem()
                    .map_or("terrain".into(), |s| s.to_string_lossy().into_owned())
            });
            let outcome = roadgen::pipeline::build_terrain(&options, &progress)?;
            let path = output::write_one(&output, &format!("{name}.glb"), &|out| {
                roadgen_gltf::write_glb(outcome.network(), out)
            })?;
            println!("wrote {}", path.display());
            for (what, w) in &outcome.diagnostics().warnings {
                eprintln!("  {} × {what}", w.count);
            }
        }
        Command::Formats => {
            println!("Inputs (recognised by content, then by extension):");
            for f in read::INPUTS {
                println!(
                    "  {:<10} {} [{}]",
                    f.name,
                    f.description,
                    f.extensions.join(", ")
                );
            }
            println!("Outputs (--formats):");
            for f in output::OUTPUTS {
                let files: Vec<String> = f
                    .files
                    .iter()
                    .map(|x| format!("NAME.{}", x.extension))
                    .collect();
                println!("  {:<10} {}: {}", f.name, files.join(", "), f.description);
            }
        }
    }
    Ok(())
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}
