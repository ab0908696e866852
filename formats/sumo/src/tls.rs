//! A fixed-time program for a signalised junction, grouped as netconvert's default plans are:
//! approaches from opposite directions get green together (their through and right-turn links
//! `G`, links that must yield to an oncoming one, such as left turns, `g`: green but yield), then
//! yellow, while every other link is red. An approach with no opposite one, or whose links would
//! cross the opposite's with neither giving way, runs alone. Users who want real plans load them
//! from their own `.tll.xml`.

use crate::model::{Junction, SumoNet};
use roadgen_ir::Point2;

pub const GREEN_S: u32 = 31;
pub const YELLOW_S: u32 = 4;
/// Two approaches are opposite when their directions into the junction differ by at least this
/// (radians: 135°).
const OPPOSITE: f64 = std::f64::consts::PI * 0.75;

/// Phases as (duration in seconds, state string with one letter per link).
pub fn phases(m: &SumoNet, j: &Junction) -> Vec<(u32, String)> {
    // Links grouped by the edge they come from, groups in link order, with the direction in
    // which the edge enters the junction.
    let mut groups: Vec<(usize, Vec<usize>, Point2)> = Vec::new();
    for (k, link) in j.links.iter().enumerate() {
        let edge = m.lane_place[link.from].0;
        match groups.iter_mut().find(|(e, _, _)| *e == edge) {
            Some((_, ks, _)) => ks.push(k),
            None => groups.push((edge, vec![k], entry_direction(&link.centre))),
        }
    }
    // Each approach with its most opposite free partner, in link order.
    let mut taken = vec![false; groups.len()];
    let mut sets: Vec<Vec<usize>> = Vec::new();
    for a in 0..groups.len() {
        if taken[a] {
            continue;
        }
        let partner = (a + 1..groups.len())
            .filter(|&b| !taken[b])
            .map(|b| (b, angle(groups[a].2, groups[b].2)))
            .filter(|&(b, turn)| turn >= OPPOSITE && compatible(j, &groups[a].1, &groups[b].1))
            .max_by(|x, y| x.1.total_cmp(&y.1))
            .map(|(b, _)| b);
        taken[a] = true;
        let mut links = groups[a].1.clone();
        if let Some(b) = partner {
            taken[b] = true;
            links.extend(&groups[b].1);
        }
        sets.push(links);
    }
    let n = j.links.len();
    let mut out = Vec::new();
    for ks in &sets {
        let mut green = vec!['r'; n];
        let mut yellow = vec!['r'; n];
        for &k in ks {
            let yields = ks
                .iter()
                .any(|&o| o != k && j.foes[k][o] && j.response[k][o]);
            green[k] = if yields { 'g' } else { 'G' };
            yellow[k] = 'y';
        }
        out.push((GREEN_S, green.into_iter().collect()));
        out.push((YELLOW_S, yellow.into_iter().collect()));
    }
    out
}

/// The direction an internal lane leaves its incoming lane in.
fn entry_direction(centre: &[Point2]) -> Point2 {
    match centre {
        [a, b, ..] => (*b - *a).unit(),
        _ => Point2::new(0.0, 0.0),
    }
}

/// The angle between two directions, in [0, π].
fn angle(a: Point2, b: Point2) -> f64 {
    a.dot(b).clamp(-1.0, 1.0).acos()
}

/// Whether two approaches may be green together: every pair of their links that cross or merge
/// has one that gives way to the other.
fn compatible(j: &Junction, a: &[usize], b: &[usize]) -> bool {
    a.iter().all(|&k| {
        b.iter()
            .all(|&o| !j.foes[k][o] || j.response[k][o] || j.response[o][k])
    })
}
