//! Stage `outlines`: the Link and Intersection polygons cleaned of what GIS validity refuses once
//! a writer rounds them ([`crate::geometry::ring_clean`]): points a centimetre apart, spikes of a
//! few centimetres, points going back and forth on a line. The points two surfaces share (a
//! Link's cut points on its Intersection, the Seg_Axis between a road's two Links) are kept
//! exactly, so the seams hold; a ring that cleaning would leave not simple is left as it was.

use super::ends::cut_points;
use super::{Built, Context};
use crate::BuildError;
use crate::geometry::polygon::is_simple;
use crate::geometry::ring_clean::{TOLERANCES, clean};
use roadgen_ir::Point2;
use std::collections::{HashMap, HashSet};

fn key(p: Point2) -> (u64, u64) {
    (p.x.to_bits(), p.y.to_bits())
}

pub fn run(cx: &mut Context, b: &mut Built) -> Result<(), BuildError> {
    let net = &mut b.network;
    // Points in more than one polygon, and every cut point.
    let mut seen: HashMap<(u64, u64), u32> = HashMap::new();
    let rings = net
        .links
        .iter()
        .map(|l| &l.polygon)
        .chain(net.intersections.iter().map(|i| &i.polygon));
    for ring in rings {
        let mine: HashSet<(u64, u64)> = ring.iter().map(|p| key(*p)).collect();
        for k in mine {
            *seen.entry(k).or_insert(0) += 1;
        }
    }
    let mut kept: HashSet<(u64, u64)> = seen
        .into_iter()
        .filter(|&(_, n)| n > 1)
        .map(|(k, _)| k)
        .collect();
    for r in &net.roads {
        for at_end in [false, true] {
            let (_, right, left) = cut_points(r, at_end);
            kept.insert(key(right));
            kept.insert(key(left));
        }
    }
    let keep = |p: Point2| kept.contains(&key(p));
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
