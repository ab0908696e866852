//! Cut and fill slopes: the terrain beside a road is brought to the road edge's height by a
//! plane from the edge down (fill) or up (cut) to where it meets the DEM, the toe. A toe is put
//! beside every piece of the seam; DEM samples between the seam and the toes are left out
//! ([`Seam::band`]), so the slope is not bent by a stray sample into a wall or a spike through the
//! road.

use super::vertex::Cdt;
use crate::dems::Dems;
use rayon::prelude::*;
use roadgen_ir::Point2;
use rstar::primitives::{GeomWithData, Line};
use rstar::{PointDistance, RTree};
use spade::{PositionInTriangulation, Triangulation};

/// Horizontal run per metre of height of a fill (embankment) and of a cut slope: 2:3 and 1:1.
const FILL_RUN: f64 = 1.5;
const CUT_RUN: f64 = 1.0;
/// Nearest and farthest a toe is from the road edge (metres): past the farthest the slope
/// steepens rather than reaching over the valley.
const MIN_TOE: f64 = 1.0;
const MAX_TOE: f64 = 40.0;
/// Seam pieces get a toe at least this often (metres).
const TOE_STEP: f64 = 10.0;

/// An edge between a road triangle and a terrain triangle, the road on its left, with its toe
/// distance (the larger of its toes').
type SeamPiece = GeomWithData<Line<[f64; 2]>, f64>;

pub struct Seam {
    pieces: Vec<(Point2, Point2, f64, f64)>,
    tree: RTree<SeamPiece>,
}

/// What one seam piece gives: its toes (with the DEM height), how far they reach, the slopes
/// steepened, and each toe's cut or fill height with where it is.
#[derive(Default)]
struct PieceToes {
    toes: Vec<(Point2, f64)>,
    reach: f64,
    steepened: u64,
    heights: Vec<(f64, Point2)>,
}

impl Seam {
    /// The seam of the road area: constraint edges with a road face on exactly one side.
    pub fn of(cdt: &Cdt, labels: &[Option<usize>]) -> Self {
        let mut pieces = Vec::new();
        for e in cdt.undirected_edges() {
            if !e.is_constraint_edge() {
                continue;
            }
            let d = e.as_directed();
            let here = labels[d.face().fix().index()].is_some();
            let there = labels[d.rev().face().fix().index()].is_some();
            if here == there {
                continue;
            }
            // Road on the left.
            let d = if here { d } else { d.rev() };
            let (a, b) = (*d.from().data(), *d.to().data());
            pieces.push((a.point(), b.point(), a.h, b.h));
        }
        Self {
            pieces,
            tree: RTree::new(),
        }
    }

    /// Toe points (with the DEM height there) beside the seam, and the seam indexed with its toe
    /// distances for [`Seam::band`]. `stats` gets the slopes' figures.
    pub fn toes(
        &mut self,
        cdt: &Cdt,
        labels: &[Option<usize>],
        dems: &Dems,
        stats: &mut super::TerrainStats,
    ) -> Vec<(Point2, f64)> {
        let plain: RTree<GeomWithData<Line<[f64; 2]>, ()>> = RTree::bulk_load(
            self.pieces
                .iter()
                .map(|(a, b, _, _)| GeomWithData::new(Line::new([a.x, a.y], [b.x, b.y]), ()))
                .collect(),
        );
        stats.seam_pieces = self.pieces.len() as u64;
        // Each piece's toes on their own (in parallel), then gathered in piece order, so the mesh
        // and the figures are the same on any number of threads.
        let per_piece: Vec<PieceToes> = self
            .pieces
            .par_iter()
            .map(|&(a, b, ha, hb)| {
                let outward = (b - a).unit().left() * -1.0;
                let n = (a.distance(b) / TOE_STEP).ceil().max(1.0) as usize;
                let mut piece = PieceToes {
                    reach: MIN_TOE,
                    ..PieceToes::default()
                };
                for k in 0..n {
                    let t = (k as f64 + 0.5) / n as f64;
                    let s = a.lerp(b, t);
                    let h = ha + t * (hb - ha);
                    let Some((toe, g, d)) = toe(s, h, outward, dems) else {
                        continue;
                    };
                    // Another road nearer the toe than its own edge: the slopes would cross.
                    let nearest = plain
                        .nearest_neighbor([toe.x, toe.y])
                        .map_or(f64::INFINITY, |l| {
                            l.geom().distance_2(&[toe.x, toe.y]).sqrt()
                        });
                    if nearest < 0.9 * d || is_road(cdt, labels, toe) {
                        continue;
                    }
                    piece.reach = piece.reach.max(d);
                    piece.toes.push((toe, g));
                    let height = (g - h).abs();
                    if d >= MAX_TOE && height * CUT_RUN.min(FILL_RUN) > MAX_TOE {
                        piece.steepened += 1;
                    }
                    piece.heights.push((height, s));
                }
                piece
            })
            .collect();
        let mut toes = Vec::new();
        let mut indexed = Vec::with_capacity(self.pieces.len());
        for (&(a, b, _, _), piece) in self.pieces.iter().zip(per_piece) {
            toes.extend(piece.toes);
            stats.slopes_steepened += piece.steepened;
            for (height, s) in piece.heights {
                if height > stats.largest_cut_fill {
                    stats.largest_cut_fill = height;
                    stats.largest_cut_fill_at = [s.x, s.y];
                }
            }
            indexed.push(GeomWithData::new(
                Line::new([a.x, a.y], [b.x, b.y]),
                piece.reach,
            ));
        }
        self.tree = RTree::bulk_load(indexed);
        toes
    }

    /// No roads on the ground.
    pub fn is_empty(&self) -> bool {
        self.pieces.is_empty()
    }

    /// Distance from `p` to the seam and the toe distance of the nearest seam piece (infinite
    /// without roads).
    pub fn band(&self, p: Point2) -> (f64, f64) {
        match self.tree.nearest_neighbor([p.x, p.y]) {
            Some(l) => (l.geom().distance_2(&[p.x, p.y]).sqrt(), l.data),
            None => (f64::INFINITY, 0.0),
        }
    }
}

/// The toe beside seam point `s` at road height `h`: the point along `outward` where the slope
/// meets the DEM (a few rounds of moving to where the height difference says), its DEM height and
/// its distance.
fn toe(s: Point2, h: f64, outward: Point2, dems: &Dems) -> Option<(Point2, f64, f64)> {
    let mut d = MIN_TOE;
    for _ in 0..4 {
        let g = dems.height(s + outward * d)?;
        let run = if g > h { CUT_RUN } else { FILL_RUN };
        d = ((g - h).abs() * run).clamp(MIN_TOE, MAX_TOE);
    }
    let p = s + outward * d;
    Some((p, dems.height(p)?, d))
}

/// Whether `p` falls in a road triangle of the triangulation as it stands.
pub fn is_road(cdt: &Cdt, labels: &[Option<usize>], p: Point2) -> bool {
    let face = match cdt.locate(spade::Point2::new(p.x, p.y)) {
        PositionInTriangulation::OnFace(f) => f.index(),
        PositionInTriangulation::OnEdge(e) => cdt.directed_edge(e).face().fix().index(),
        PositionInTriangulation::OnVertex(_) => return true,
        _ => return false,
    };
    labels.get(face).copied().flatten().is_some()
}
