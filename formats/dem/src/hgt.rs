//! SRTM height tiles: a square grid of big-endian 16-bit heights, 1201 (3″) or 3601 (1″) samples a
//! side, north row first, samples on the whole-degree lines (so the edges are shared with the
//! neighbouring tiles). The tile's south-west corner is in its name: `N42E001.hgt`. −32768 is a
//! void.

use roadgen_ir::{Location, ReadError, SourceCrs, SourceDem};
use std::io::Read;
use std::path::Path;

const VOID: i16 = -32768;
/// The largest tile (3601² samples of two bytes): more than this is not read, whatever a file or
/// a zip entry claims (a zip bomb stops here).
const MAX_BYTES: u64 = 3601 * 3601 * 2;

/// `N42E001` → (lon 1, lat 42), from a file name or a zip entry name.
fn corner(name: &str) -> Option<(f64, f64)> {
    let stem = name
        .rsplit(['/', '\\'])
        .next()?
        .split('.')
        .next()?
        .to_ascii_uppercase();
    let b = stem.as_bytes();
    if b.len() != 7 {
        return None;
    }
    let lat: f64 = stem[1..3].parse().ok()?;
    let lon: f64 = stem[4..7].parse().ok()?;
    let lat = match b[0] {
        b'N' => lat,
        b'S' => -lat,
        _ => return None,
    };
    let lon = match b[3] {
        b'E' => lon,
        b'W' => -lon,
        _ => return None,
    };
    Some((lon, lat))
}

fn parse(path: &Path, name: &str, bytes: &[u8]) -> Result<SourceDem, ReadError> {
    let (lon, lat) = corner(name).ok_or_else(|| {
        ReadError::new(
            path,
            format!("'{name}' is not an SRTM tile name like N42E001.hgt"),
        )
    })?;
    let samples = bytes.len() / 2;
    let side = (samples as f64).sqrt().round() as usize;
    if side * side * 2 != bytes.len() || !(side == 1201 || side == 3601) {
        return Err(ReadError::new(
            path,
            format!(
                "{name}: {} bytes is not an SRTM tile (1201² or 3601² 16-bit samples)",
                bytes.len()
            ),
        )
        .at(Location::Byte(bytes.len() as u64)));
    }
    let values = bytes
        .chunks_exact(2)
        .map(|c| match i16::from_be_bytes([c[0], c[1]]) {
            VOID => f32::NAN,
            v => f32::from(v),
        })
        .collect();
    let step = 1.0 / (side - 1) as f64;
    Ok(SourceDem {
        crs: SourceCrs::Epsg(4326),
        cols: side,
        rows: side,
        x0: lon,
        y0: lat + 1.0,
        dx: step,
        dy: step,
        values,
    })
}

pub fn read_hgt(path: &Path) -> Result<SourceDem, ReadError> {
    let file =
        std::fs::File::open(path).map_err(|e| ReadError::new(path, format!("cannot read: {e}")))?;
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
    let bytes = read_at_most(path, name, file)?;
    parse(path, name, &bytes)
}

/// A zip archive holding one `.hgt` tile (how NASA and most mirrors ship them).
pub fn read_hgt_zip(path: &Path) -> Result<SourceDem, ReadError> {
    let file =
        std::fs::File::open(path).map_err(|e| ReadError::new(path, format!("cannot read: {e}")))?;
    let mut zip = zip::ZipArchive::new(file)
        .map_err(|e| ReadError::new(path, format!("not a readable zip archive: {e}")))?;
    let index = (0..zip.len())
        .find(|&i| {
            zip.name_for_index(i)
                .is_some_and(|n| n.to_ascii_lowercase().ends_with(".hgt"))
        })
        .ok_or_else(|| ReadError::new(path, "the zip archive holds no .hgt file"))?;
    let mut entry = zip
        .by_index(index)
        .map_err(|e| ReadError::new(path, format!("cannot open the .hgt inside: {e}")))?;
    let name = entry.name().to_owned();
    let bytes = read_at_most(path, &name, &mut entry)?;
    parse(path, &name, &bytes)
}

/// Reads up to one byte more than the largest tile, so a larger input is an error, not memory.
fn read_at_most(path: &Path, name: &str, input: impl Read) -> Result<Vec<u8>, ReadError> {
    let mut bytes = Vec::new();
    input
        .take(MAX_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| ReadError::new(path, format!("{name}: cannot read: {e}")))?;
    if bytes.len() as u64 > MAX_BYTES {
        return Err(ReadError::new(
            path,
            format!("{name}: larger than any SRTM tile ({MAX_BYTES} bytes)"),
        )
        .at(Location::Byte(MAX_BYTES)));
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tile_names() {
        assert_eq!(corner("N42E001.hgt"), Some((1.0, 42.0)));
        assert_eq!(corner("dir/s05w073.hgt"), Some((-73.0, -5.0)));
        assert_eq!(corner("N42E001"), Some((1.0, 42.0)));
        assert_eq!(corner("hill.hgt"), None);
    }

    #[test]
    fn a_tile_is_read_with_voids_and_its_corner() {
        let mut bytes = Vec::new();
        for i in 0..1201 * 1201 {
            let v: i16 = if i == 5 { VOID } else { (i % 1000) as i16 };
            bytes.extend_from_slice(&v.to_be_bytes());
        }
        let d = parse(Path::new("N42E001.hgt"), "N42E001.hgt", &bytes).unwrap();
        assert_eq!((d.cols, d.rows, d.x0, d.y0), (1201, 1201, 1.0, 43.0));
        assert!(d.values[5].is_nan());
        assert_eq!(d.values[6], 6.0);
        assert_eq!(d.voids(), 1);
        // The south-east corner sample sits on 42 N, 2 E.
        assert!(d.sample(2.0, 42.0).is_some());
        assert!(parse(Path::new("x"), "N42E001.hgt", &bytes[..100]).is_err());
    }
}
