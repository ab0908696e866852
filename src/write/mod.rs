//! Writing: the output formats, one row each (as pandoc's writers), and how their files reach the
//! directory: all or nothing ([`staging`]). Each writer takes the [`Outcome`] of a build, so it
//! only ever sees a checked network.

pub mod staging;

use crate::pipeline::Outcome;
use staging::Staging;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// Settings some writers take.
#[derive(Clone, Copy, Debug)]
pub struct OutputOptions {
    /// The preview's extent in lon/lat degrees (min lon, min lat, max lon, max lat); `None`: all.
    pub preview_bbox: Option<[f64; 4]>,
    /// The preview's larger side in pixels.
    pub preview_size: u32,
}

impl Default for OutputOptions {
    fn default() -> Self {
        Self {
            preview_bbox: None,
            preview_size: 2048,
        }
    }
}

/// One file an output format writes.
pub struct OutputFile {
    /// Appended to the output name: `NAME.report.json`.
    pub extension: &'static str,
    pub write: fn(&Prepared, &mut dyn Write) -> io::Result<()>,
    /// Written only when the network has something for it (the stops' additional file); every
    /// run writes the others.
    pub only_if: Option<fn(&Outcome) -> bool>,
}

/// What one run's files are written from: the build's outcome, the options, and what several
/// files share, made once: the SUMO model that the `.net.xml` and the four plain XML files are
/// written from.
pub struct Prepared<'a> {
    pub outcome: &'a Outcome,
    pub options: &'a OutputOptions,
    sumo: Option<roadgen_sumo::SumoNet<'a>>,
}

impl<'a> Prepared<'a> {
    /// For writing `formats`' files of `outcome`.
    pub fn new(
        outcome: &'a Outcome,
        options: &'a OutputOptions,
        formats: &[&OutputFormat],
    ) -> Self {
        let sumo = formats
            .iter()
            .any(|f| f.sumo_model)
            .then(|| roadgen_sumo::SumoNet::new(outcome.network()));
        Self {
            outcome,
            options,
            sumo,
        }
    }

    fn sumo(&self) -> io::Result<&roadgen_sumo::SumoNet<'a>> {
        self.sumo
            .as_ref()
            .ok_or_else(|| io::Error::other("the SUMO model was not prepared for this format"))
    }
}

pub struct OutputFormat {
    pub name: &'static str,
    pub description: &'static str,
    /// Written by `--formats all` (the default); others only when named.
    pub in_all: bool,
    /// Needs the 3D meshes (the ground mesh and surfaces stages run only when some output does).
    pub needs_meshes: bool,
    /// Seconds its files took to write for the whole Andorra extract with its DEM (as measured
    /// once): the longest start first when the writers run side by side.
    pub cost: f32,
    /// Written from the SUMO model (made once for all such formats of a run).
    pub sumo_model: bool,
    /// Most formats are one file; SUMO's plain XML is four.
    pub files: &'static [OutputFile],
}

pub const OUTPUTS: &[OutputFormat] = &[
    OutputFormat {
        name: "report",
        description: "what was read and built: counts, lengths, junctions, quality checks, warnings (JSON)",
        in_all: true,
        needs_meshes: false,
        cost: 0.0,
        sumo_model: false,
        files: &[OutputFile {
            extension: "report.json",
            write: write_report,
            only_if: None,
        }],
    },
    OutputFormat {
        name: "geojson",
        description: "Links, Intersections, Seg_Axes, lanes, I_Lanes, Connectors as GeoJSON layers (WGS84)",
        in_all: true,
        needs_meshes: false,
        cost: 1.0,
        sumo_model: false,
        files: &[OutputFile {
            extension: "geojson",
            write: write_geojson,
            only_if: None,
        }],
    },
    OutputFormat {
        name: "preview",
        description: "a picture of the network: Intersections, Links, lanes, I_Lanes (PNG)",
        in_all: true,
        needs_meshes: false,
        cost: 0.27,
        sumo_model: false,
        files: &[OutputFile {
            extension: "preview.png",
            write: write_preview,
            only_if: None,
        }],
    },
    OutputFormat {
        name: "profiles",
        description: "longitudinal profiles of the longest roads against the ground (PNG; needs --dem)",
        in_all: false,
        needs_meshes: false,
        cost: 0.1,
        sumo_model: false,
        files: &[OutputFile {
            extension: "profiles.png",
            write: write_profiles,
            only_if: None,
        }],
    },
    OutputFormat {
        name: "sumo",
        description: "SUMO network with our junction shapes, lanes and internal lanes (sumo -n)",
        in_all: true,
        needs_meshes: false,
        cost: 0.49,
        sumo_model: true,
        files: &[
            OutputFile {
                extension: "net.xml",
                write: write_sumo,
                only_if: None,
            },
            OutputFile {
                extension: "add.xml",
                write: |p, out| roadgen_sumo::write_additional(p.sumo()?, out),
                only_if: Some(|o| !o.network().stops.is_empty()),
            },
        ],
    },
    OutputFormat {
        name: "opendrive",
        description: "ASAM OpenDRIVE 1.8: roads, lanes, elevation, junctions with connecting roads",
        in_all: true,
        needs_meshes: false,
        cost: 4.39,
        sumo_model: false,
        files: &[OutputFile {
            extension: "xodr",
            write: |p, out| roadgen_opendrive::write_xodr(p.outcome.network(), out),
            only_if: None,
        }],
    },
    OutputFormat {
        name: "gltf",
        description: "glTF 2.0 binary: textured terrain with the roads cut in, markings, bridge decks, tunnel portals (terrain needs --dem, or --flat-outside for flat ground)",
        in_all: true,
        needs_meshes: true,
        cost: 1.06,
        sumo_model: false,
        files: &[OutputFile {
            extension: "glb",
            write: |p, out| roadgen_gltf::write_glb(p.outcome.network(), out),
            only_if: None,
        }],
    },
    OutputFormat {
        name: "cityjson",
        description: "CityJSON 2.0: Roads (per OSM way, with their sections and Intersections), TIN terrain, bridges, tunnel portals (terrain needs --dem, or --flat-outside for flat ground)",
        in_all: true,
        needs_meshes: true,
        cost: 1.39,
        sumo_model: false,
        files: &[OutputFile {
            extension: "city.json",
            write: |p, out| roadgen_cityjson::write_city_json(p.outcome.network(), out),
            only_if: None,
        }],
    },
    OutputFormat {
        name: "sumo-plain",
        description: "SUMO plain XML (nodes, edges, connections, traffic lights) for netconvert to rebuild",
        in_all: true,
        needs_meshes: false,
        cost: 0.53,
        sumo_model: true,
        files: &[
            OutputFile {
                extension: "nod.xml",
                write: |p, out| {
                    roadgen_sumo::write_plain(p.sumo()?, roadgen_sumo::PlainFile::Nodes, out)
                },
                only_if: None,
            },
            OutputFile {
                extension: "edg.xml",
                write: |p, out| {
                    roadgen_sumo::write_plain(p.sumo()?, roadgen_sumo::PlainFile::Edges, out)
                },
                only_if: None,
            },
            OutputFile {
                extension: "con.xml",
                write: |p, out| {
                    roadgen_sumo::write_plain(p.sumo()?, roadgen_sumo::PlainFile::Connections, out)
                },
                only_if: None,
            },
            OutputFile {
                extension: "tll.xml",
                write: |p, out| {
                    roadgen_sumo::write_plain(
                        p.sumo()?,
                        roadgen_sumo::PlainFile::TrafficLights,
                        out,
                    )
                },
                only_if: None,
            },
        ],
    },
];

/// Roads drawn in the profile picture: the longest with a profile.
const PROFILES_SHOWN: usize = 6;

fn write_profiles(p: &Prepared, out: &mut dyn Write) -> io::Result<()> {
    let mut roads: Vec<&roadgen_ir::Road> = p
        .outcome
        .network()
        .roads
        .iter()
        .filter(|r| r.profile.is_some())
        .collect();
    // Longest first; ties by id, so the picture is the same every time.
    roads.sort_by(|a, b| {
        (b.cut_end - b.cut_start)
            .total_cmp(&(a.cut_end - a.cut_start))
            .then(a.id.cmp(&b.id))
    });
    let profiles: Vec<&roadgen_ir::Profile> = roads
        .iter()
        .take(PROFILES_SHOWN)
        .filter_map(|r| r.profile.as_ref())
        .collect();
    if profiles.is_empty() {
        return Err(io::Error::other(
            "no road has a profile: --formats profiles needs --dem",
        ));
    }
    let png = roadgen_preview::render_profiles_png(&profiles, 1600).map_err(io::Error::other)?;
    out.write_all(&png)
}

fn write_sumo(p: &Prepared, out: &mut dyn Write) -> io::Result<()> {
    roadgen_sumo::write_net(p.sumo()?, out)
}

fn write_report(p: &Prepared, out: &mut dyn Write) -> io::Result<()> {
    serde_json::to_writer_pretty(&mut *out, p.outcome.summary())?;
    out.write_all(b"\n")
}

fn projection(outcome: &Outcome) -> io::Result<crate::projection::LocalProjection> {
    crate::projection::LocalProjection::from_georef(&outcome.network().georef)
        .map_err(io::Error::other)
}

fn write_geojson(p: &Prepared, out: &mut dyn Write) -> io::Result<()> {
    let outcome = p.outcome;
    let proj = projection(outcome)?;
    let g = &outcome.network().georef;
    roadgen_geojson::write_geojson(outcome.network(), &|p| proj.local_to_lonlat(g, p), out)
}

fn write_preview(p: &Prepared, out: &mut dyn Write) -> io::Result<()> {
    let (outcome, options) = (p.outcome, p.options);
    let bbox = match options.preview_bbox {
        Some([w, s, e, n]) => {
            let proj = projection(outcome)?;
            let g = &outcome.network().georef;
            let a = proj.lonlat_to_local(g, w, s).map_err(io::Error::other)?;
            let b = proj.lonlat_to_local(g, e, n).map_err(io::Error::other)?;
            Some([a, b].into_iter().collect())
        }
        None => None,
    };
    let view = roadgen_preview::View {
        bbox,
        size: options.preview_size,
    };
    let png = roadgen_preview::render_png(outcome.network(), view).map_err(io::Error::other)?;
    out.write_all(&png)
}

pub use staging::OutputError;

/// The formats written from the network alone, for checking many builds quickly (the `network`
/// fuzz target, the odd-network tests): none that needs the meshes, not the preview (its picture
/// takes longer than a small build), and the profiles only with a DEM (they are an error without).
pub fn network_only_outputs(has_dem: bool) -> impl Iterator<Item = &'static OutputFormat> {
    OUTPUTS.iter().filter(move |f| {
        !f.needs_meshes && f.name != "preview" && (f.name != "profiles" || has_dem)
    })
}

/// `all`, or a comma-separated list of output format names.
pub fn parse_formats(list: &str) -> Result<Vec<&'static OutputFormat>, String> {
    if list.trim() == "all" {
        return Ok(OUTPUTS.iter().filter(|f| f.in_all).collect());
    }
    let mut chosen = Vec::new();
    for name in list.split(',').map(str::trim).filter(|n| !n.is_empty()) {
        let f = OUTPUTS.iter().find(|f| f.name == name).ok_or_else(|| {
            let known: Vec<&str> = OUTPUTS.iter().map(|f| f.name).collect();
            format!(
                "unknown output format '{name}'; known: {}, or all",
                known.join(", ")
            )
        })?;
        if !chosen.iter().any(|c: &&OutputFormat| c.name == f.name) {
            chosen.push(f);
        }
    }
    if chosen.is_empty() {
        return Err("no output format given".into());
    }
    Ok(chosen)
}

/// Writes `NAME.<ext>` for each format into `dir` (created if missing). All or nothing.
pub fn write_outputs(
    dir: &Path,
    name: &str,
    formats: &[&OutputFormat],
    outcome: &Outcome,
    options: &OutputOptions,
) -> Result<Vec<PathBuf>, OutputError> {
    use rayon::prelude::*;
    let staging = Staging::open(dir)?;
    let prepared = Prepared::new(outcome, options, formats);
    // The writers only read the finished network, so they run side by side (on Andorra with
    // every writer, writing was half the run). Results are taken in order: a failure reported is
    // the first a sequential run would have met, and the outputs do not depend on the threads.
    let mut files: Vec<(usize, &OutputFormat, &OutputFile)> = formats
        .iter()
        .flat_map(|f| f.files.iter().map(move |file| (f, file)))
        .filter(|(_, file)| file.only_if.is_none_or(|wanted| wanted(outcome)))
        .enumerate()
        .map(|(i, (f, file))| (i, *f, file))
        .collect();
    // The longest first, so no thread is left with one at the end.
    files.sort_by(|a, b| b.1.cost.total_cmp(&a.1.cost).then(a.0.cmp(&b.0)));
    let mut staged: Vec<(usize, Result<_, OutputError>)> = files
        .par_iter()
        .map(|(i, _, file)| {
            let file_name = format!("{name}.{}", file.extension);
            let r = staging.stage(&file_name, &|w| (file.write)(&prepared, w));
            (*i, r)
        })
        .collect();
    staged.sort_by_key(|(i, _)| *i);
    staging.commit(staged.into_iter().map(|(_, r)| r).collect())
}

/// One file written the same way (temporary file, then renamed into place).
pub fn write_one(
    dir: &Path,
    file_name: &str,
    write: &dyn Fn(&mut dyn Write) -> io::Result<()>,
) -> Result<PathBuf, OutputError> {
    let staging = Staging::open(dir)?;
    let staged = staging.stage(file_name, write);
    Ok(staging.commit(vec![staged])?.remove(0))
}
