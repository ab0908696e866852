//! The longitudinal profile as OpenDRIVE `elevation` records. Our profile is heights at stations,
//! linear between them; the records are cubic Hermite pieces through the stations (exact there,
//! slopes from the neighbours, so the elevation is C¹ except at kinks of the profile, which are
//! kept), each spanning as many stations as it can
//! while the profile between stays within [`ELEVATION_TOLERANCE`]. Long even grades become one
//! record; vertical curves a few.

/// `a + b·ds + c·ds² + d·ds³` from `s` on (`ds = s' − s`): elevation, laneOffset and width records.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Poly3 {
    pub s: f64,
    pub a: f64,
    pub b: f64,
    pub c: f64,
    pub d: f64,
}

impl Poly3 {
    pub fn constant(s: f64, a: f64) -> Self {
        Self {
            s,
            a,
            b: 0.0,
            c: 0.0,
            d: 0.0,
        }
    }

    pub fn at(&self, s: f64) -> f64 {
        let ds = s - self.s;
        self.a + ds * (self.b + ds * (self.c + ds * self.d))
    }

    /// From `v0` to `v1` over `length` with zero slope at both ends (smoothstep): lane widths that
    /// change through a junction.
    pub fn ease(s: f64, v0: f64, v1: f64, length: f64) -> Self {
        let dv = v1 - v0;
        let l = length.max(1e-9);
        Self {
            s,
            a: v0,
            b: 0.0,
            c: 3.0 * dv / (l * l),
            d: -2.0 * dv / (l * l * l),
        }
    }
}

/// How far the records may stray from the profile (metres), at stations and between them.
pub const ELEVATION_TOLERANCE: f64 = 0.006;

/// Records for heights `h` at increasing road coordinates `s` (at least one station).
pub fn elevation(stations: &[(f64, f64)]) -> Vec<Poly3> {
    cubic_pieces(stations, ELEVATION_TOLERANCE)
}

/// Piecewise cubic records through values at increasing `s` (linear between them), within
/// `tolerance` of them: elevations, lane offsets, lane widths.
pub fn cubic_pieces(stations: &[(f64, f64)], tolerance: f64) -> Vec<Poly3> {
    // Stations closer than a µm say nothing the neighbours do not.
    let mut st: Vec<(f64, f64)> = Vec::with_capacity(stations.len());
    for &(s, h) in stations {
        match st.last() {
            Some(&(ls, _)) if s - ls < 1e-6 => {}
            _ => st.push((s, h)),
        }
    }
    if st.len() < 2 {
        return vec![Poly3::constant(0.0, st.first().map_or(0.0, |p| p.1))];
    }
    // Readers look the first record up at s = 0.
    st[0].0 = 0.0;
    // Slopes leaving (`out_slope`) and reaching (`in_slope`) each station: the same (C¹) except
    // where one cubic over a single interval would stray from our linear profile by more than the
    // tolerance (a kink: a grade limit, a bridge end); that interval is then written straight, as
    // our profile has it, and the elevation keeps the kink.
    let mut out_slope = slopes(&st);
    let mut in_slope = out_slope.clone();
    for k in 0..st.len() - 1 {
        if !fits(&st, &out_slope, &in_slope, k, k + 1, tolerance) {
            let secant = (st[k + 1].1 - st[k].1) / (st[k + 1].0 - st[k].0);
            out_slope[k] = secant;
            in_slope[k + 1] = secant;
        }
    }
    let mut out = Vec::new();
    let mut i = 0;
    let last = st.len() - 1;
    let fits_to = |i: usize, j: usize| fits(&st, &out_slope, &in_slope, i, j, tolerance);
    while i < last {
        // Each record as long as it fits: one station at a time, then, past `STEP_ALONE`
        // stations (a cut-back Link's width has one every 25 cm over kilometres: each check
        // costs the length, so stepping was quadratic), by doubling and halving the step.
        let mut j = i + 1;
        while j < last && j - i < STEP_ALONE && fits_to(i, j + 1) {
            j += 1;
        }
        if j - i == STEP_ALONE && j < last && fits_to(i, j + 1) {
            let (mut lo, mut step) = (j + 1, STEP_ALONE);
            let mut hi = loop {
                let next = (lo + step).min(last);
                if next == lo {
                    break lo + 1;
                }
                if !fits_to(i, next) {
                    break next;
                }
                lo = next;
                step *= 2;
            };
            // The last that fits between `lo` (fits) and `hi` (does not, or past the end).
            while hi - lo > 1 {
                let mid = (lo + hi) / 2;
                if fits_to(i, mid) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            j = lo;
        }
        out.push(hermite(st[i], st[j], out_slope[i], in_slope[j]));
        i = j;
    }
    out
}

/// Records are grown station by station up to this many stations, then by bisection.
const STEP_ALONE: usize = 64;

/// Slope at each station: the distance-weighted mean of the two neighbouring secants (the ends
/// take their one secant).
fn slopes(st: &[(f64, f64)]) -> Vec<f64> {
    let n = st.len();
    let secant = |k: usize| (st[k + 1].1 - st[k].1) / (st[k + 1].0 - st[k].0);
    (0..n)
        .map(|k| {
            if k == 0 {
                secant(0)
            } else if k == n - 1 {
                secant(n - 2)
            } else {
                let (dl, dr) = (st[k].0 - st[k - 1].0, st[k + 1].0 - st[k].0);
                (secant(k - 1) * dr + secant(k) * dl) / (dl + dr)
            }
        })
        .collect()
}

fn hermite(p0: (f64, f64), p1: (f64, f64), m0: f64, m1: f64) -> Poly3 {
    let l = p1.0 - p0.0;
    let delta = (p1.1 - p0.1) / l;
    Poly3 {
        s: p0.0,
        a: p0.1,
        b: m0,
        c: (3.0 * delta - 2.0 * m0 - m1) / l,
        d: (m0 + m1 - 2.0 * delta) / (l * l),
    }
}

/// Whether one Hermite piece from station `i` to `j` keeps every station between, and the middle
/// quarter points of every interval (where the data is linear), within `tolerance`.
fn fits(
    st: &[(f64, f64)],
    out_slope: &[f64],
    in_slope: &[f64],
    i: usize,
    j: usize,
    tolerance: f64,
) -> bool {
    let h = hermite(st[i], st[j], out_slope[i], in_slope[j]);
    (i..j).all(|k| {
        let ((s0, v0), (s1, v1)) = (st[k], st[k + 1]);
        (k == i || (h.at(s0) - v0).abs() <= tolerance)
            && [0.25, 0.5, 0.75]
                .iter()
                .all(|f| (h.at(s0 + f * (s1 - s0)) - (v0 + f * (v1 - v0))).abs() <= tolerance)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Twenty thousand stations, two grades meeting at station 10,000: past `STEP_ALONE` stations
    /// a record grows by bisection, and still ends at the kink; every station within tolerance.
    #[test]
    fn long_profiles_grow_by_bisection_and_keep_their_kink() {
        let st: Vec<(f64, f64)> = (0..20_000)
            .map(|k| {
                let s = k as f64 * 0.25;
                let h = if k <= 10_000 {
                    0.02 * s
                } else {
                    50.0 - 0.03 * (s - 2500.0)
                };
                (s, h)
            })
            .collect();
        let r = cubic_pieces(&st, 0.01);
        // One record up to the kink, one easing over it (a few stations), one after.
        assert_eq!(r.len(), 3, "{r:?}");
        assert!(r[1].s > 2499.0 && r[2].s < 2503.0, "{r:?}");
        let value = |s: f64| r.iter().rev().find(|p| p.s <= s).unwrap().at(s);
        for (s, h) in &st {
            assert!((value(*s) - h).abs() <= 0.01 + 1e-9, "{s}");
        }
    }

    #[test]
    fn an_even_grade_is_one_record_and_exact() {
        let st: Vec<(f64, f64)> = (0..=40)
            .map(|k| (k as f64 * 5.0, 100.0 + 0.06 * k as f64 * 5.0))
            .collect();
        let r = elevation(&st);
        assert_eq!(r.len(), 1);
        assert!((r[0].b - 0.06).abs() < 1e-12 && r[0].c.abs() < 1e-12 && r[0].d.abs() < 1e-12);
    }

    #[test]
    fn a_kink_is_kept_not_rounded() {
        // Level, then 20 % up from s = 50 m: a cubic through the kink would stray centimetres.
        let st: Vec<(f64, f64)> = (0..=20)
            .map(|k| {
                let s = k as f64 * 5.0;
                (s, 0.2 * (s - 50.0).max(0.0))
            })
            .collect();
        let r = elevation(&st);
        assert_eq!(r.len(), 2, "{r:?}");
        let at = |s: f64| r[r.partition_point(|p| p.s <= s).saturating_sub(1)].at(s);
        for k in 0..=200 {
            let s = k as f64 * 0.5;
            assert!((at(s) - 0.2 * (s - 50.0).max(0.0)).abs() < 1e-9, "{s}");
        }
    }

    #[test]
    fn a_vertical_curve_stays_within_tolerance_and_is_c1() {
        // A crest: +8 % to −8 % over a 600 m radius, sampled every 5 m.
        let st: Vec<(f64, f64)> = (0..=80)
            .map(|k| {
                let s = k as f64 * 5.0;
                (s, 0.08 * s - s * s / 1200.0)
            })
            .collect();
        let r = elevation(&st);
        assert!(r.len() > 1 && r.len() < 40, "{}", r.len());
        let at = |s: f64| r[r.partition_point(|p| p.s <= s).saturating_sub(1)].at(s);
        for w in st.windows(2) {
            assert!((at(w[0].0) - w[0].1).abs() <= ELEVATION_TOLERANCE);
            let mid = (w[0].0 + w[1].0) / 2.0;
            assert!((at(mid) - (w[0].1 + w[1].1) / 2.0).abs() <= ELEVATION_TOLERANCE);
        }
        for w in r.windows(2) {
            let l = w[1].s - w[0].s;
            let end = w[0].at(w[1].s);
            let slope = w[0].b + l * (2.0 * w[0].c + 3.0 * l * w[0].d);
            assert!((end - w[1].a).abs() < 1e-9 && (slope - w[1].b).abs() < 1e-9);
        }
    }
}
