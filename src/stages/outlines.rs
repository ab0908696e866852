//! Stage `outlines`: the Link and Intersection polygons cleaned of what GIS validity refuses once
//! a writer rounds them ([`crate::geometry::ring_clean`]): points a centimetre apart, spikes of a
//! few centimetres, points going back and forth on a line. The points two surfaces share (a
//! Link's cut points on its Intersection, the Seg_Axis between a road's two Links) are kept
//! exactly, so the seams hold; a ring that cleaning would leave not simple is left as it was.

use super::ends::cut_points;
use super::{Built, Context};
use crate::BuildError;
use crate::geometry::coincident::PointIndex;
use crate::geometry::polygon::is_simple;
use crate::geometry::ring_clean::{TOLERANCES, clean};
use roadgen_ir::Point2;

/// Points closer than this are one (metres): the seams' own tolerance.
const SAME: f64 = 1e-6;

pub fn run(cx: &mut Context, b: &mut Built) -> Result<(), BuildError> {
    let net = &mut b.network;
    // Points in more than one polygon, and every cut point: within a micrometre, not only bit
    // for bit.
    let (points, ring_of): (Vec<Point2>, Vec<usize>) = net
        .links
        .iter()
        .map(|l| &l.polygon)
        .chain(net.intersections.iter().map(|i| &i.polygon))
        .enumerate()
        .flat_map(|(k, ring)| ring.iter().map(move |p| (*p, k)))
        .unzip();
    let index = PointIndex::new(&points);
    let mut kept: Vec<Point2> = points
        .iter()
        .zip(&ring_of)
        .filter(|&(p, k)| index.within(*p, SAME).any(|j| ring_of[j] != *k))
        .map(|(p, _)| *p)
        .collect();
    for r in &net.roads {
        for at_end in [false, true] {
            let (_, right, left) = cut_points(r, at_end);
            kept.extend([right, left]);
        }
    }
    let kept = PointIndex::new(&kept);
    let keep = |p: Point2| kept.first_within(p, SAME).is_some();
    let mut dropped = 0;
    let mut tidy = |ring: &mut Vec<Point2>| {
        let (cleaned, n) = clean(ring, &keep, TOLERANCES);
        if n > 0 && is_simple(&cleaned) {
            *ring = cleaned;
            dropped += n as u64;
        }
    };
    for l in &mut net.links {
        tidy(&mut l.polygon);
    }
    for i in &mut net.intersections {
        tidy(&mut i.polygon);
    }
    cx.stats.outline_points_dropped = dropped;
    Ok(())
}
