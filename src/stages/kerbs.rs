//! Stage `kerbs` (when an output needs meshes): where the kerb runs, as the raised part of each
//! surface. A Link's raised part lies between the kerb (the inner edge of the sidewalk and cycle
//! track at its outer edge) and its outer boundary; an Intersection's are the walking areas that
//! join only sidewalks and cycle tracks (a walking area over the mouth of a road pedestrians walk
//! on stays at the carriageway's height, as that road does). The crossings stay on the
//! carriageway: pedestrians step down to them, as the kerb the mesh writers draw shows.
//!
//! Each raised part is cut to its surface's polygon (the clearance and outline stages may have cut
//! that since the lanes were laid), so a mesh writer carves it out of the surface exactly.

use super::links::offset_line;
use super::{Built, Context};
use crate::BuildError;
use crate::geometry::{overlay, polygon, polyline};
use geo::BooleanOps;
use rayon::prelude::*;
use roadgen_ir::{Link, Network, Point2, Side};

/// Raised pieces smaller than this are rounding where a kerb line grazes a cut (m²).
const MIN_AREA: f64 = 0.05;
/// A lane at road level beyond the kerb by more than this stops the kerb (metres).
const BEYOND: f64 = 0.01;

pub fn run(cx: &mut Context, b: &mut Built) -> Result<(), BuildError> {
    let net = &mut b.network;
    let links: Vec<Vec<Vec<Point2>>> = net.links.par_iter().map(|l| link_raised(net, l)).collect();
    let mut walking: Vec<Vec<usize>> = vec![Vec::new(); net.intersections.len()];
    for (k, a) in net.walking_areas.iter().enumerate() {
        walking[a.intersection.index()].push(k);
    }
    let intersections: Vec<Vec<Vec<Point2>>> = net
        .intersections
        .par_iter()
        .zip(&walking)
        .map(|(x, areas)| {
            areas
                .iter()
                .map(|&k| &net.walking_areas[k])
                .filter(|a| {
                    !a.lanes.is_empty() && a.lanes.iter().all(|l| net.lanes[*l].kind.is_raised())
                })
                .flat_map(|a| clip(&a.polygon, &x.polygon))
                .collect()
        })
        .collect();
    cx.stats.kerbed_links = links.iter().filter(|r| !r.is_empty()).count() as u64;
    cx.stats.raised_walking_areas = intersections.iter().map(|r| r.len() as u64).sum();
    for (l, raised) in net.links.iter_mut().zip(links) {
        l.raised = raised;
    }
    for (x, raised) in net.intersections.iter_mut().zip(intersections) {
        x.raised = raised;
    }
    Ok(())
}

/// How far the kerb on `link`'s side lies from its road's axis: the inner edge of the raised
/// lanes at the Link's outer edge; `None` without any, or where a lane at road level (a verge)
/// lies beyond them.
pub fn kerb_distance(net: &Network, link: &Link) -> Option<f64> {
    let sign = match link.side {
        Side::Left => 1.0,
        Side::Right => -1.0,
    };
    let lanes = || link.lanes.iter().map(|l| &net.lanes[*l]);
    let kerb = lanes()
        .filter(|l| l.kind.is_raised())
        .map(|l| sign * l.offset - l.width / 2.0)
        .min_by(f64::total_cmp)?;
    let flush_beyond = lanes()
        .filter(|l| !l.kind.is_raised())
        .any(|l| sign * l.offset + l.width / 2.0 > kerb + BEYOND);
    let half = net.roads[link.road].attrs.width / 2.0;
    (!flush_beyond && kerb > BEYOND && kerb < half - BEYOND).then_some(kerb)
}

/// The raised part of a Link: from its kerb line to its outer boundary, cut to its polygon.
fn link_raised(net: &Network, link: &Link) -> Vec<Vec<Point2>> {
    let Some(kerb) = kerb_distance(net, link) else {
        return Vec::new();
    };
    let r = &net.roads[link.road];
    let d = match link.side {
        Side::Left => kerb,
        Side::Right => -kerb,
    };
    let mut ring: Vec<Point2> = offset_line(r, d)
        .into_iter()
        .chain(link.boundary.iter().rev().copied())
        .collect();
    polyline::dedup(&mut ring);
    if ring.len() < 3 {
        return Vec::new();
    }
    polygon::make_ccw(&mut ring);
    clip(&ring, &link.polygon)
}

/// `ring` cut to `owner`: the simple pieces of their intersection, counter-clockwise, their
/// vertices put back on the two rings' own where the overlay moved them.
fn clip(ring: &[Point2], owner: &[Point2]) -> Vec<Vec<Point2>> {
    let cut = overlay::to_geo(ring).intersection(&overlay::to_geo(owner));
    let exact: Vec<Point2> = ring.iter().chain(owner).copied().collect();
    cut.0
        .iter()
        .filter_map(|p| {
            let mut piece = overlay::outer_ring(p, &exact);
            polyline::dedup(&mut piece);
            if piece.len() > 2 && piece.first() == piece.last() {
                piece.pop();
            }
            polygon::make_ccw(&mut piece);
            (piece.len() >= 3 && polygon::area(&piece) >= MIN_AREA && polygon::is_simple(&piece))
                .then_some(piece)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point2 {
        Point2::new(x, y)
    }

    #[test]
    fn a_strip_is_cut_to_its_surface() {
        // A 10 m strip along a surface cut back to 6 m long.
        let strip = [p(0.0, 2.0), p(10.0, 2.0), p(10.0, 4.0), p(0.0, 4.0)];
        let surface = [p(0.0, 0.0), p(6.0, 0.0), p(6.0, 4.0), p(0.0, 4.0)];
        let pieces = clip(&strip, &surface);
        assert_eq!(pieces.len(), 1);
        assert!((polygon::area(&pieces[0]) - 12.0).abs() < 1e-9);
        assert!(pieces[0].contains(&p(0.0, 4.0)), "{:?}", pieces[0]);
        // Only grazing it: nothing.
        let apart = [p(6.0, 0.0), p(9.0, 0.0), p(9.0, 4.0), p(6.0, 4.0)];
        assert!(clip(&apart, &surface).is_empty());
    }
}
