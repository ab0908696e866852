//! A fixed-time program for a signalised junction, grouped as netconvert's default plans are:
//! approaches from opposite directions get green together (their through and right-turn links
//! `G`, links that must yield to an oncoming one, such as left turns, `g`: green but yield), then
//! yellow, while every other link is red. An approach with no opposite one, or whose links would
//! cross the opposite's with neither giving way, runs alone. A crossing is green while every
//! vehicle over it is stopped or turns onto the road it crosses (giving way: `g`); crossings that
//! never are get a phase of their own. Users who want real plans load them from their own
//! `.tll.xml`.

use crate::model::{Junction, SumoNet};
use roadgen_ir::Point2;

pub const GREEN_S: u32 = 31;
pub const YELLOW_S: u32 = 4;
/// A phase for pedestrians alone, where no vehicle phase lets them cross.
pub const PEDESTRIAN_S: u32 = 15;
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
    let n = j.links.len() + j.crossings.len();
    let mut out = Vec::new();
    let mut crossing_green = vec![false; j.crossings.len()];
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
        for (ci, walks) in crossing_green.iter_mut().enumerate() {
            *walks |= pedestrians_green(m, j, ci, &mut green);
        }
        out.push((GREEN_S, green.into_iter().collect()));
        out.push((YELLOW_S, yellow.into_iter().collect()));
    }
    // Crossings whose foes are never all stopped or turning get a phase of their own, every
    // vehicle stopped.
    if crossing_green.iter().any(|g| !g) {
        let mut walk = vec!['r'; n];
        for c in &mut walk[j.links.len()..] {
            *c = 'G';
        }
        out.push((PEDESTRIAN_S, walk.into_iter().collect()));
    }
    out
}

/// Green for crossing `ci` in a phase whose vehicle states are `state`, if every vehicle over it
/// is stopped or turns onto the road it crosses (and those give way: `g`); then the state is
/// changed so.
fn pedestrians_green(m: &SumoNet, j: &Junction, ci: usize, state: &mut [char]) -> bool {
    let net = m.net;
    let c = &net.crossings[j.crossings[ci].index()];
    let clear = c.foes.iter().all(|f| {
        let k = m.link_place[f.ilane].1;
        state[k] == 'r' || (f.ilane_yields && net.turns_onto(f.ilane, c.road))
    });
    if clear {
        for f in &c.foes {
            let k = m.link_place[f.ilane].1;
            if state[k] != 'r' {
                state[k] = 'g';
            }
        }
        state[j.links.len() + ci] = 'G';
    }
    clear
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
