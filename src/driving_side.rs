//! Which side of the road traffic keeps to, from where the data is: the country at the centre of
//! the data (looked up offline in the `country-boundaries` crate's world raster, derived from
//! OpenStreetMap's borders) against the countries and territories that drive on the left.
//! `--driving-side` overrides it; out at sea, or where no country is found, traffic keeps right.

use roadgen_ir::{BBox, DrivingSide};
use serde::Serialize;

/// ISO 3166-1 alpha-2 codes of the countries and territories that drive on the left.
const LEFT_HAND: &[&str] = &[
    "AG", "AI", "AU", "BB", "BD", "BM", "BN", "BS", "BT", "BW", "CC", "CK", "CX", "CY", "DM", "FJ",
    "FK", "GB", "GD", "GG", "GY", "HK", "ID", "IE", "IM", "IN", "IO", "JE", "JM", "JP", "KE", "KI",
    "KN", "KY", "LC", "LK", "LS", "MO", "MS", "MT", "MU", "MV", "MW", "MY", "MZ", "NA", "NF", "NP",
    "NR", "NU", "NZ", "PG", "PK", "PN", "SB", "SC", "SG", "SH", "SR", "SZ", "TC", "TH", "TK", "TL",
    "TO", "TT", "TV", "TZ", "UG", "VC", "VG", "VI", "WS", "ZA", "ZM", "ZW",
];

/// The side and why, for the report.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Decision {
    pub side: DrivingSide,
    /// `option` (`--driving-side`), `country` or `default` (no country found).
    pub from: &'static str,
    /// The country (ISO 3166-1 alpha-2) at the data's centre, when one was found.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub country: Option<String>,
}

/// The side for data spanning `lonlat` (x = lon, y = lat): `asked` if given, else the country's.
pub fn decide(asked: Option<DrivingSide>, lonlat: &BBox) -> Decision {
    let country = country_at(
        (lonlat.min_y + lonlat.max_y) / 2.0,
        (lonlat.min_x + lonlat.max_x) / 2.0,
    );
    match (asked, &country) {
        (Some(side), _) => Decision {
            side,
            from: "option",
            country,
        },
        (None, Some(c)) => Decision {
            side: if LEFT_HAND.contains(&c.as_str()) {
                DrivingSide::Left
            } else {
                DrivingSide::Right
            },
            from: "country",
            country,
        },
        (None, None) => Decision {
            side: DrivingSide::Right,
            from: "default",
            country,
        },
    }
}

/// The country (ISO 3166-1 alpha-2) at a point, if any: a territory of its own where it has a
/// code (Hong Kong, not China), its subdivisions' codes (`GB-ENG`) skipped.
pub fn country_at(lat: f64, lon: f64) -> Option<String> {
    use country_boundaries::{BOUNDARIES_ODBL_360X180, CountryBoundaries, LatLon};
    let boundaries = CountryBoundaries::from_reader(BOUNDARIES_ODBL_360X180).ok()?;
    let at = LatLon::new(lat, lon).ok()?;
    boundaries
        .ids(at)
        .into_iter()
        .find(|id| id.len() == 2)
        .map(str::to_owned)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn around(lat: f64, lon: f64) -> BBox {
        BBox {
            min_x: lon - 0.01,
            min_y: lat - 0.01,
            max_x: lon + 0.01,
            max_y: lat + 0.01,
        }
    }

    #[test]
    fn the_country_decides_unless_asked() {
        // Oakham (England), Andorra la Vella, Porto, Bangkok, Tokyo, Sydney.
        let cases = [
            (52.67, -0.73, "GB", DrivingSide::Left),
            (42.51, 1.52, "AD", DrivingSide::Right),
            (41.14, -8.61, "PT", DrivingSide::Right),
            (13.75, 100.50, "TH", DrivingSide::Left),
            (35.68, 139.76, "JP", DrivingSide::Left),
            (-33.87, 151.21, "AU", DrivingSide::Left),
        ];
        for (lat, lon, country, side) in cases {
            let d = decide(None, &around(lat, lon));
            assert_eq!(
                (d.side, d.from, d.country.as_deref()),
                (side, "country", Some(country))
            );
        }
        let asked = decide(Some(DrivingSide::Right), &around(52.67, -0.73));
        assert_eq!((asked.side, asked.from), (DrivingSide::Right, "option"));
        // The middle of the Atlantic: no country, right-hand traffic.
        let sea = decide(None, &around(30.0, -40.0));
        assert_eq!(
            (sea.side, sea.from, sea.country),
            (DrivingSide::Right, "default", None)
        );
    }
}
