//! Design limits of a road's longitudinal profile by design speed, after the Chinese highway code
//! the paper follows (JTG B01-2014, "Technical Standard of Highway Engineering", maximum
//! longitudinal grade; the paper's "0.08%" is its 8 % for 30 km/h). We take a road's speed limit
//! as its design speed.
//!
//! | design speed (km/h) | 120 | 100 | 80 | 60 | 40 | 30 | 20 |
//! | ---                 | --- | --- | -- | -- | -- | -- | -- |
//! | maximum grade (%)   | 3   | 4   | 5  | 6  | 7  | 8  | 9  |

const TABLE: [(f64, f64); 7] = [
    (120.0, 0.03),
    (100.0, 0.04),
    (80.0, 0.05),
    (60.0, 0.06),
    (40.0, 0.07),
    (30.0, 0.08),
    (20.0, 0.09),
];

/// Maximum grade (a fraction) for a design speed: the row of the nearest tabled speed at or
/// above it (slower roads than 20 km/h get 20 km/h's 9 %).
pub fn max_grade(speed_kmh: f64) -> f64 {
    TABLE
        .iter()
        .rev()
        .find(|(v, _)| *v >= speed_kmh - 1e-9)
        .map_or(TABLE[0].1, |(_, g)| *g)
}

#[cfg(test)]
mod tests {
    #[test]
    fn table_rows() {
        use super::max_grade;
        assert_eq!(max_grade(130.0), 0.03);
        assert_eq!(max_grade(100.0), 0.04);
        assert_eq!(max_grade(50.0), 0.06);
        assert_eq!(max_grade(30.0), 0.08);
        assert_eq!(max_grade(10.0), 0.09);
    }
}
