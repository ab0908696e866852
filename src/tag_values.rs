//! Reading OSM tag values: lane counts, widths, speeds (with the typemap's zone codes). A leaf
//! module: the road attributes ([`crate::tags`]) and the lane uses ([`crate::access`]) both read
//! values with it.

use crate::typemap::Typemap;

/// `2`, `2;3` (first value). Zero and absurd counts are unreadable.
pub fn parse_lanes(v: &str) -> Option<u8> {
    let first = v.split(';').next()?.trim();
    first.parse::<u8>().ok().filter(|n| (1..=16).contains(n))
}

/// `7`, `7.5 m`, `7m`, `12'6"` (feet and inches), `3 ft`. Metres.
pub fn parse_width(v: &str) -> Option<f64> {
    let v = v.trim().replace(',', ".");
    let metres = if let Some((ft, rest)) = v.split_once('\'') {
        let inches: f64 = rest
            .trim()
            .trim_end_matches('"')
            .trim()
            .parse()
            .unwrap_or(0.0);
        ft.trim().parse::<f64>().ok()? * 0.3048 + inches * 0.0254
    } else if let Some(ft) = v.strip_suffix("ft") {
        ft.trim().parse::<f64>().ok()? * 0.3048
    } else {
        v.trim_end_matches('m').trim().parse::<f64>().ok()?
    };
    // Footpaths can be 0.3 m wide; nothing is 100 m.
    (metres.is_finite() && (0.3..100.0).contains(&metres)).then_some(metres)
}

/// `50`, `30 mph`, `10 knots`, `50;30` (first), zone codes (`FR:urban`, `none`, `DE:zone30`) from the
/// typemap. km/h.
pub fn parse_maxspeed(v: &str, typemap: &Typemap) -> Option<f64> {
    let v = v.split(';').next()?.trim();
    if let Some(&kmh) = typemap.maxspeed.get(v) {
        return Some(kmh);
    }
    if let Some((country, zone)) = v
        .rsplit_once(":zone")
        .or_else(|| v.strip_prefix("zone").map(|n| ("", n)))
    {
        // Zones count in the country's unit: GB:zone20 is 20 mph.
        let factor = if matches!(country, "GB" | "US") {
            1.609_344
        } else {
            1.0
        };
        return zone
            .trim()
            .parse::<f64>()
            .ok()
            .filter(|s| *s > 0.0)
            .map(|s| s * factor);
    }
    let (number, factor) = if let Some(n) = v.strip_suffix("mph") {
        (n, 1.609_344)
    } else if let Some(n) = v.strip_suffix("knots") {
        (n, 1.852)
    } else {
        (
            v.strip_suffix("km/h")
                .or_else(|| v.strip_suffix("kmh"))
                .unwrap_or(v),
            1.0,
        )
    };
    let kmh = number.trim().parse::<f64>().ok()? * factor;
    (kmh.is_finite() && kmh > 0.0 && kmh <= 300.0).then_some(kmh)
}
