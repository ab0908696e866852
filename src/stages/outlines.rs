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
use std::collections::HashMap;

/// Points closer than this are one (metres).
const SAME: f64 = 1e-6;

/// Points in cells of `SAME`, for finding one within `SAME`.
#[derive(Default)]
struct Near(HashMap<(i64, i64), Vec<Point2>>);

impl Near {
    fn cell(p: Point2) -> (i64, i64) {
        ((p.x / SAME).floor() as i64, (p.y / SAME).floor() as i64)
    }

    fn add(&mut self, p: Point2) {
        self.0.entry(Self::cell(p)).or_default().push(p);
    }

    fn holds(&self, p: Point2) -> bool {
        let (cx, cy) = Self::cell(p);
        (-1..=1).any(|dx| {
            (-1..=1).any(|dy| {
                self.0
                    .get(&(cx + dx, cy + dy))
                    .is_some_and(|v| v.iter().any(|q| q.distance(p) <= SAME))
            })
        })
    }
}

pub fn run(cx: &mut Context, b: &mut Built) -> Result<(), BuildError> {
    let net = &mut b.network;
    // Points in more than one polygon, and every cut point: within a micrometre (the seams are
    // measured so), not only bit for bit.
    let mut kept = Near::default();
    let rings: Vec<&Vec<Point2>> = net
        .links
        .iter()
        .map(|l| &l.polygon)
        .chain(net.intersections.iter().map(|i| &i.polygon))
        .collect();
    let mut seen = Near::default();
    for ring in &rings {
        for p in ring.iter() {
            if seen.holds(*p) {
                kept.add(*p);
            }
        }
        for p in ring.iter() {
            seen.add(*p);
        }
    }
    for r in &net.roads {
        for at_end in [false, true] {
            let (_, right, left) = cut_points(r, at_end);
            kept.add(right);
            kept.add(left);
        }
    }
    let keep = |p: Point2| kept.holds(p);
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
