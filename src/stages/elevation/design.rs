//! Design limits of a road's longitudinal profile by design speed, after the Chinese highway code
//! the paper follows (JTG B01-2014, "Technical Standard of Highway Engineering", maximum
//! longitudinal grade; the paper's "0.08%" is its 8 % for 30 km/h). We take a road's speed limit
//! as its design speed.
//!
//! | design speed (km/h)            | 120    | 100   | 80    | 60    | 40   | 30   | 20   |
//! | ---                            | ---    | ---   | ---   | ---   | ---  | ---  | ---  |
//! | maximum grade (%)              | 3      | 4     | 5     | 6     | 7    | 8    | 9    |
//! | min. crest curve radius (m)    | 11 000 | 6 500 | 3 000 | 1 400 | 450  | 250  | 100  |
//! | min. sag curve radius (m)      | 4 000  | 3 000 | 2 000 | 1 000 | 450  | 250  | 100  |
//!
//! (the radii are the code's limit values, not its larger recommended ones).

/// (design speed, maximum grade, minimum crest radius, minimum sag radius).
const TABLE: [(f64, f64, f64, f64); 7] = [
    (120.0, 0.03, 11_000.0, 4_000.0),
    (100.0, 0.04, 6_500.0, 3_000.0),
    (80.0, 0.05, 3_000.0, 2_000.0),
    (60.0, 0.06, 1_400.0, 1_000.0),
    (40.0, 0.07, 450.0, 450.0),
    (30.0, 0.08, 250.0, 250.0),
    (20.0, 0.09, 100.0, 100.0),
];

/// The row for a design speed: the nearest tabled speed at or above it (roads slower than
/// 20 km/h get 20 km/h's row, faster than 120 km/h 120 km/h's).
fn row(speed_kmh: f64) -> (f64, f64, f64, f64) {
    TABLE
        .iter()
        .rev()
        .find(|r| r.0 >= speed_kmh - 1e-9)
        .copied()
        .unwrap_or(TABLE[0])
}

/// Maximum grade (a fraction).
pub fn max_grade(speed_kmh: f64) -> f64 {
    row(speed_kmh).1
}

/// Minimum vertical curve radius (metres) of a crest (`crest`) or a sag.
pub fn min_vertical_radius(speed_kmh: f64, crest: bool) -> f64 {
    let r = row(speed_kmh);
    if crest { r.2 } else { r.3 }
}

/// A road's longitudinal limits: the typemap's for its class where it gives them, else the
/// table's at its speed limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    pub max_grade: f64,
    pub min_crest_radius: f64,
    pub min_sag_radius: f64,
}

impl Limits {
    pub fn of(typemap: &crate::typemap::Typemap, attrs: &roadgen_ir::RoadAttrs) -> Self {
        let c = typemap.class(&attrs.class);
        let v = attrs.speed_kmh;
        Self {
            max_grade: c.and_then(|c| c.max_grade).unwrap_or_else(|| max_grade(v)),
            min_crest_radius: c
                .and_then(|c| c.min_crest_radius)
                .unwrap_or_else(|| min_vertical_radius(v, true)),
            min_sag_radius: c
                .and_then(|c| c.min_sag_radius)
                .unwrap_or_else(|| min_vertical_radius(v, false)),
        }
    }

    /// Minimum radius of a vertical curve whose second difference is `d2` (negative: a crest).
    pub fn min_radius(&self, d2: f64) -> f64 {
        if d2 < 0.0 {
            self.min_crest_radius
        } else {
            self.min_sag_radius
        }
    }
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
        assert_eq!(super::min_vertical_radius(50.0, true), 1_400.0);
        assert_eq!(super::min_vertical_radius(50.0, false), 1_000.0);
    }
}
