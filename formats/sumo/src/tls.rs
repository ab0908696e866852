//! A fixed-time program for a signalised junction: each incoming edge in turn gets green for all of
//! its links, then yellow, while every other link is red. Approaches never run together, so no two
//! green links can be foes except links of one edge, and those keep their order of right of way
//! (`g`: green but yield). Slow for big junctions, but safe: users who want real plans load them
//! from their own `.tll.xml`.

use crate::model::{Junction, SumoNet};

pub const GREEN_S: u32 = 31;
pub const YELLOW_S: u32 = 4;

/// Phases as (duration in seconds, state string with one letter per link).
pub fn phases(m: &SumoNet, j: &Junction) -> Vec<(u32, String)> {
    // Links grouped by the edge they come from, groups in link order.
    let mut groups: Vec<(usize, Vec<usize>)> = Vec::new();
    for (k, link) in j.links.iter().enumerate() {
        let edge = m.lane_place[link.from].0;
        match groups.iter_mut().find(|(e, _)| *e == edge) {
            Some((_, ks)) => ks.push(k),
            None => groups.push((edge, vec![k])),
        }
    }
    let n = j.links.len();
    let mut out = Vec::new();
    for (_, ks) in &groups {
        let mut green = vec!['r'; n];
        let mut yellow = vec!['r'; n];
        for &k in ks {
            let yields = ks.iter().any(|&o| j.response[k][o]);
            green[k] = if yields { 'g' } else { 'G' };
            yellow[k] = 'y';
        }
        out.push((GREEN_S, green.into_iter().collect()));
        out.push((YELLOW_S, yellow.into_iter().collect()));
    }
    out
}
