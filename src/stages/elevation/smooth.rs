//! The longitudinal profile fit: a Whittaker–Eilers smoother of order 2 (the discrete form of a
//! cubic smoothing spline) over evenly spaced stations, with weights, so that bridge and tunnel
//! stations ignore the ground and pinned ends hold their heights; then the grade limit.
//!
//! Written by hand: the system is symmetric positive definite with two bands either side of the
//! diagonal, which a banded LDLᵀ solves in O(n); the crates that offer this smoother build a
//! general sparse factorisation per call and bring nalgebra and sprs with them.

/// Heights minimising Σ wᵢ(hᵢ − dᵢ)² + λ Σ (hᵢ₋₁ − 2hᵢ + hᵢ₊₁)².
pub fn whittaker(data: &[f64], weights: &[f64], lambda: f64) -> Vec<f64> {
    let n = data.len();
    if n < 3 {
        return data.to_vec();
    }
    // The matrix W + λ DᵀD as its diagonal and the two bands above it.
    let mut d0: Vec<f64> = weights.to_vec();
    let mut d1 = vec![0.0; n - 1];
    let mut d2 = vec![0.0; n - 2];
    let c = [1.0, -2.0, 1.0];
    for r in 0..n - 2 {
        for a in 0..3 {
            d0[r + a] += lambda * c[a] * c[a];
            for b in a + 1..3 {
                let v = lambda * c[a] * c[b];
                if b - a == 1 {
                    d1[r + a] += v;
                } else {
                    d2[r + a] += v;
                }
            }
        }
    }
    // LDLᵀ: l1[i] = L[i][i-1], l2[i] = L[i][i-2].
    let mut dd = vec![0.0; n];
    let mut l1 = vec![0.0; n];
    let mut l2 = vec![0.0; n];
    for i in 0..n {
        if i >= 2 {
            l2[i] = d2[i - 2] / dd[i - 2];
        }
        if i >= 1 {
            let mut a = d1[i - 1];
            if i >= 2 {
                a -= l2[i] * dd[i - 2] * l1[i - 1];
            }
            l1[i] = a / dd[i - 1];
        }
        let mut diag = d0[i];
        if i >= 1 {
            diag -= l1[i] * l1[i] * dd[i - 1];
        }
        if i >= 2 {
            diag -= l2[i] * l2[i] * dd[i - 2];
        }
        dd[i] = diag;
    }
    let mut z: Vec<f64> = (0..n).map(|i| weights[i] * data[i]).collect();
    for i in 0..n {
        if i >= 1 {
            z[i] -= l1[i] * z[i - 1];
        }
        if i >= 2 {
            z[i] -= l2[i] * z[i - 2];
        }
    }
    for i in 0..n {
        z[i] /= dd[i];
    }
    for i in (0..n).rev() {
        if i + 1 < n {
            z[i] -= l1[i + 1] * z[i + 1];
        }
        if i + 2 < n {
            z[i] -= l2[i + 2] * z[i + 2];
        }
    }
    z
}

/// Holds every step within `max_rise` (grade × step) of its neighbours by a sweep from each held
/// end: a fixed end keeps its height, a free end (a dead end) follows. Returns false, and leaves the
/// heights alone, when two fixed ends are too far apart for the limit.
pub fn limit_grade(h: &mut [f64], max_rise: f64, fixed: (bool, bool)) -> bool {
    let n = h.len();
    if n < 2 {
        return true;
    }
    if fixed.0 && fixed.1 && (h[n - 1] - h[0]).abs() > max_rise * (n - 1) as f64 + 1e-9 {
        return false;
    }
    let last = if fixed.1 { n - 1 } else { n };
    if fixed.0 || !fixed.1 {
        for i in 1..last {
            h[i] = h[i].clamp(h[i - 1] - max_rise, h[i - 1] + max_rise);
        }
    }
    if fixed.1 {
        let first = if fixed.0 { 1 } else { 0 };
        for i in (first..n - 1).rev() {
            h[i] = h[i].clamp(h[i + 1] - max_rise, h[i + 1] + max_rise);
        }
    }
    true
}

/// Each height the mean of the `half` heights either side and itself, the window narrowed near
/// the ends so the ends keep their heights. A symmetric mean keeps straight grades as they are and
/// turns a corner between two into a parabola (a vertical curve) `2·half` stations long; every
/// grade it makes is a mean of grades before, so a grade limit still holds.
pub fn round_corners(h: &[f64], half: usize) -> Vec<f64> {
    let n = h.len();
    let mut sum = vec![0.0; n + 1];
    for (i, v) in h.iter().enumerate() {
        sum[i + 1] = sum[i] + v;
    }
    (0..n)
        .map(|i| {
            let k = half.min(i).min(n - 1 - i);
            (sum[i + k + 1] - sum[i - k]) / (2 * k + 1) as f64
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_corner_becomes_a_curve_and_lines_stay() {
        // 5 % then 10 % over 40 stations: the corner at 20 is rounded, the grades stay within
        // 10 %, the ends and the straight runs away from the corner keep their heights.
        let h: Vec<f64> = (0..41)
            .map(|i| {
                if i <= 20 {
                    0.05 * i as f64
                } else {
                    1.0 + 0.1 * (i - 20) as f64
                }
            })
            .collect();
        let r = round_corners(&h, 4);
        assert_eq!((r[0], r[40]), (h[0], h[40]));
        for i in (0..15).chain(26..41) {
            assert!((r[i] - h[i]).abs() < 1e-12, "{i}");
        }
        assert!(r.windows(2).all(|w| w[1] - w[0] <= 0.1 + 1e-12));
        let kink = |v: &[f64]| {
            (1..v.len() - 1)
                .map(|i| (v[i - 1] - 2.0 * v[i] + v[i + 1]).abs())
                .fold(0.0, f64::max)
        };
        assert!(kink(&r) < kink(&h) / 5.0, "{} {}", kink(&r), kink(&h));
    }

    #[test]
    fn a_line_is_its_own_smoothing() {
        let d: Vec<f64> = (0..20).map(|i| 3.0 + 0.5 * i as f64).collect();
        let h = whittaker(&d, &[1.0; 20], 1e4);
        for (a, b) in h.iter().zip(&d) {
            assert!((a - b).abs() < 1e-6, "{a} {b}");
        }
    }

    #[test]
    fn noise_is_smoothed_and_pins_hold() {
        let d: Vec<f64> = (0..50)
            .map(|i| if i % 2 == 0 { 1.0 } else { -1.0 })
            .collect();
        let mut w = vec![1.0; 50];
        w[0] = 1e8;
        w[49] = 1e8;
        let mut pinned = d.clone();
        pinned[0] = 5.0;
        pinned[49] = 5.0;
        let h = whittaker(&pinned, &w, 1e3);
        assert!((h[0] - 5.0).abs() < 1e-4 && (h[49] - 5.0).abs() < 1e-4);
        let rough =
            |v: &[f64]| -> f64 { v.windows(3).map(|t| (t[0] - 2.0 * t[1] + t[2]).abs()).sum() };
        assert!(
            rough(&h) < 0.05 * rough(&pinned),
            "{} {}",
            rough(&h),
            rough(&pinned)
        );
    }

    #[test]
    fn grades_are_limited_between_fixed_ends() {
        let mut h = vec![0.0, 5.0, 5.0, 0.0, 1.0];
        assert!(limit_grade(&mut h, 1.0, (true, true)));
        assert_eq!((h[0], h[4]), (0.0, 1.0));
        assert!(
            h.windows(2).all(|w| (w[1] - w[0]).abs() <= 1.0 + 1e-12),
            "{h:?}"
        );
        let mut steep = vec![0.0, 0.0, 10.0];
        assert!(!limit_grade(&mut steep.clone(), 1.0, (true, true)));
        // A free end follows the limit from the fixed one.
        assert!(limit_grade(&mut steep, 1.0, (true, false)));
        assert_eq!(steep, vec![0.0, 0.0, 1.0]);
    }
}
