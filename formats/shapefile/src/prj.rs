//! Reading a `.prj` (ESRI WKT) far enough to know the CRS. A full WKT parser is not needed: either
//! the WKT names its EPSG code, or it is lon/lat, or it is a UTM zone with a known datum. Anything else
//! is an error that says how to proceed.

use roadgen_ir::SourceCrs;

pub fn crs_from_prj(wkt: &str) -> Result<SourceCrs, String> {
    let wkt = wkt.trim();
    // The outermost AUTHORITY is the last one, followed only by the closing bracket(s).
    const KEY: &str = "AUTHORITY[\"EPSG\",";
    if let Some(pos) = wkt.rfind(KEY) {
        let rest = &wkt[pos + KEY.len()..];
        let code = rest.trim_start().trim_start_matches('"');
        let digits: String = code.chars().take_while(char::is_ascii_digit).collect();
        let tail = rest.split_once(']').map_or("", |(_, t)| t);
        if let (Ok(code), true) = (digits.parse::<u32>(), tail.trim().chars().all(|c| c == ']')) {
            return Ok(if code == 4326 {
                SourceCrs::Wgs84
            } else {
                SourceCrs::Epsg(code)
            });
        }
    }
    if wkt.starts_with("GEOGCS") || wkt.starts_with("GEOGCRS") {
        return Ok(SourceCrs::Wgs84);
    }
    let upper = wkt.to_ascii_uppercase().replace([' ', '-'], "_");
    if let Some(i) = upper.find("UTM_ZONE_") {
        let rest = &upper[i + 9..];
        let digits: String = rest.chars().take_while(char::is_ascii_digit).collect();
        let zone: u32 = digits
            .parse()
            .map_err(|_| format!("cannot read the UTM zone in the .prj: {wkt}"))?;
        let north = !rest[digits.len()..].starts_with('S');
        let base = if upper.contains("ETRS") {
            25800
        } else if upper.contains("NAD_1983") || upper.contains("NAD83") {
            26900
        } else if upper.contains("WGS_1984") || upper.contains("WGS84") || upper.contains("WGS_84")
        {
            if north { 32600 } else { 32700 }
        } else {
            return Err(format!(
                "a UTM zone on an unknown datum in the .prj; pass --source-crs EPSG:<code>: {wkt}"
            ));
        };
        return Ok(SourceCrs::Epsg(base + zone));
    }
    Err(format!(
        "cannot tell the CRS from the .prj; pass --source-crs EPSG:<code>: {wkt}"
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_common_prj_files() {
        let wgs = r#"GEOGCS["GCS_WGS_1984",DATUM["D_WGS_1984",SPHEROID["WGS_1984",6378137.0,298.257223563]],PRIMEM["Greenwich",0.0],UNIT["Degree",0.0174532925199433]]"#;
        assert_eq!(crs_from_prj(wgs), Ok(SourceCrs::Wgs84));
        let etrs = r#"PROJCS["ETRS_1989_UTM_Zone_31N",GEOGCS["GCS_ETRS_1989",DATUM["D_ETRS_1989",SPHEROID["GRS_1980",6378137.0,298.257222101]],PRIMEM["Greenwich",0.0],UNIT["Degree",0.0174532925199433]],PROJECTION["Transverse_Mercator"],PARAMETER["False_Easting",500000.0],UNIT["Meter",1.0]]"#;
        assert_eq!(crs_from_prj(etrs), Ok(SourceCrs::Epsg(25831)));
        let utm_s = r#"PROJCS["WGS 84 / UTM zone 47S",GEOGCS["WGS 84",DATUM["WGS_1984"]]]"#;
        assert_eq!(crs_from_prj(utm_s), Ok(SourceCrs::Epsg(32747)));
        let with_authority = r#"PROJCS["RGF93 / Lambert-93",GEOGCS["RGF93",AUTHORITY["EPSG","4171"]],UNIT["metre",1,AUTHORITY["EPSG","9001"]],AUTHORITY["EPSG","2154"]]"#;
        assert_eq!(crs_from_prj(with_authority), Ok(SourceCrs::Epsg(2154)));
        assert!(
            crs_from_prj(r#"PROJCS["Local grid",UNIT["Meter",1.0]]"#)
                .unwrap_err()
                .contains("--source-crs")
        );
    }
}
