//! Imagery to drape over the terrain: an RGB(A) or grey GeoTIFF (georeference and nodata as for
//! DEMs), or a PNG / JPEG with a world file beside it (`.pgw`, `.pngw`, `.jgw`, `.jpgw`, `.wld`:
//! six numbers, the pixel size, rotation and the centre of the north-western pixel), whose CRS the
//! caller names (a world file does not say).

use crate::geotiff;
use roadgen_ir::{ReadError, SourceCrs, SourceImage};
use std::path::{Path, PathBuf};
use tiff::decoder::DecodingResult;
use tiff::tags::Tag;

/// Reads imagery; `crs` is the EPSG code for a picture with a world file (GeoTIFFs say theirs,
/// which `crs` replaces where given).
pub fn read_imagery(path: &Path, crs: Option<u32>) -> Result<SourceImage, ReadError> {
    let fail = |m: String| ReadError::new(path, m);
    let bytes = std::fs::read(path).map_err(|e| fail(format!("cannot read: {e}")))?;
    match bytes.get(..4) {
        Some([b'I', b'I', 42, 0] | [b'M', b'M', 0, 42]) => read_geotiff_image(path, crs),
        Some([0x89, b'P', b'N', b'G']) => with_world_file(path, crs, decode_png(path, &bytes)?),
        Some([0xFF, 0xD8, 0xFF, _]) => with_world_file(path, crs, decode_jpeg(path, &bytes)?),
        _ => Err(fail(
            "not imagery roadgen reads: give a GeoTIFF, or a PNG or JPEG with a world file".into(),
        )),
    }
}

fn read_geotiff_image(path: &Path, crs: Option<u32>) -> Result<SourceImage, ReadError> {
    let fail = |m: String| ReadError::new(path, m);
    let (mut d, at) = geotiff::open(path, "picture", crs)?;
    let (cols, rows) = d
        .dimensions()
        .map_err(|e| fail(format!("TIFF without dimensions: {e}")))?;
    let (cols, rows) = (cols as usize, rows as usize);
    let nodata = geotiff::nodata(&mut d);
    let bands = d
        .get_tag_u32(Tag::SamplesPerPixel)
        .map_or(1, |v| v as usize);
    let pixels = match d
        .read_image()
        .map_err(|e| fail(format!("cannot decode the pixels: {e}")))?
    {
        DecodingResult::U8(v) => v,
        _ => {
            return Err(fail(
                "only 8-bit imagery is read (a 16-bit or float picture needs scaling first)".into(),
            ));
        }
    };
    if pixels.len() < cols * rows * bands || !matches!(bands, 1 | 3 | 4) {
        return Err(fail(format!(
            "{} values for {cols}×{rows} pixels of {bands} band(s); 1 (grey), 3 (RGB) or 4 (RGBA) are read",
            pixels.len()
        )));
    }
    let (rgb, valid) = split(&pixels, cols * rows, bands, nodata);
    Ok(SourceImage {
        crs: at.crs,
        cols,
        rows,
        x0: at.x0,
        y0: at.y0,
        dx: at.dx,
        dy: at.dy,
        rgb,
        valid,
    })
}

/// RGB and validity from 1, 3 or 4 bands: a pixel is void when every colour band equals the
/// nodata value, or when its alpha is 0.
fn split(pixels: &[u8], n: usize, bands: usize, nodata: Option<f64>) -> (Vec<u8>, Vec<bool>) {
    let mut rgb = Vec::with_capacity(3 * n);
    let mut valid = Vec::with_capacity(n);
    for px in pixels.chunks_exact(bands).take(n) {
        let colour = match bands {
            1 => [px[0]; 3],
            _ => [px[0], px[1], px[2]],
        };
        let void = nodata.is_some_and(|v| colour.iter().all(|&c| f64::from(c) == v))
            || (bands == 4 && px[3] == 0);
        rgb.extend(colour);
        valid.push(!void);
    }
    (rgb, valid)
}

/// The most pixels an image may have (about 2.5 GB once decoded with its mask): a header can
/// claim any size, and a larger picture is better cropped to the network first.
const MAX_PIXELS: usize = 500_000_000;

/// Refuses a picture larger than [`MAX_PIXELS`] before anything is allocated for it.
fn within_limit(path: &Path, cols: usize, rows: usize) -> Result<(), ReadError> {
    if cols.saturating_mul(rows) > MAX_PIXELS {
        return Err(ReadError::new(
            path,
            format!(
                "{cols}×{rows} pixels is more than the {} megapixels roadgen reads; crop the imagery to the roads (gdal_translate -projwin)",
                MAX_PIXELS / 1_000_000
            ),
        ));
    }
    Ok(())
}

struct Decoded {
    cols: usize,
    rows: usize,
    rgb: Vec<u8>,
    valid: Vec<bool>,
}

fn decode_png(path: &Path, bytes: &[u8]) -> Result<Decoded, ReadError> {
    let fail = |m: String| ReadError::new(path, m);
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let mut reader = decoder
        .read_info()
        .map_err(|e| fail(format!("not a readable PNG: {e}")))?;
    let header = reader.info();
    within_limit(path, header.width as usize, header.height as usize)?;
    let mut buf = vec![0; reader.output_buffer_size().unwrap_or(0)];
    let info = reader
        .next_frame(&mut buf)
        .map_err(|e| fail(format!("cannot decode the PNG: {e}")))?;
    let bands = match info.color_type {
        png::ColorType::Grayscale => 1,
        png::ColorType::GrayscaleAlpha => 2,
        png::ColorType::Rgb => 3,
        png::ColorType::Rgba => 4,
        png::ColorType::Indexed => return Err(fail("palette PNG left unexpanded".into())),
    };
    let (cols, rows) = (info.width as usize, info.height as usize);
    let pixels = &buf[..info.buffer_size()];
    let (rgb, valid) = if bands == 2 {
        // Grey and alpha.
        let rgba: Vec<u8> = pixels
            .chunks_exact(2)
            .flat_map(|p| [p[0], p[0], p[0], p[1]])
            .collect();
        split(&rgba, cols * rows, 4, None)
    } else {
        split(pixels, cols * rows, bands, None)
    };
    Ok(Decoded {
        cols,
        rows,
        rgb,
        valid,
    })
}

fn decode_jpeg(path: &Path, bytes: &[u8]) -> Result<Decoded, ReadError> {
    let fail = |m: String| ReadError::new(path, m);
    let options = zune_jpeg::zune_core::options::DecoderOptions::default()
        .jpeg_set_out_colorspace(zune_jpeg::zune_core::colorspace::ColorSpace::RGB);
    let mut d = zune_jpeg::JpegDecoder::new_with_options(bytes, options);
    d.decode_headers()
        .map_err(|e| fail(format!("cannot decode the JPEG: {e:?}")))?;
    if let Some((cols, rows)) = d.dimensions() {
        within_limit(path, cols, rows)?;
    }
    let rgb = d
        .decode()
        .map_err(|e| fail(format!("cannot decode the JPEG: {e:?}")))?;
    let (cols, rows) = d
        .dimensions()
        .ok_or_else(|| fail("JPEG without dimensions".into()))?;
    if rgb.len() < cols * rows * 3 {
        return Err(fail(format!(
            "{} bytes for {cols}×{rows} RGB pixels",
            rgb.len()
        )));
    }
    Ok(Decoded {
        cols,
        rows,
        valid: vec![true; cols * rows],
        rgb,
    })
}

/// The world files a picture may have beside it, in the order looked for.
fn world_file_candidates(path: &Path) -> Vec<PathBuf> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let short = match ext.as_str() {
        "png" => "pgw",
        "jpg" | "jpeg" => "jgw",
        _ => "wld",
    };
    let mut out = vec![
        path.with_extension(short),
        path.with_extension(format!("{ext}w")),
    ];
    out.push(path.with_extension("wld"));
    out
}

fn with_world_file(path: &Path, crs: Option<u32>, img: Decoded) -> Result<SourceImage, ReadError> {
    let fail = |m: String| ReadError::new(path, m);
    let Some(world) = world_file_candidates(path).into_iter().find(|p| p.exists()) else {
        return Err(fail(
            "no world file beside it (.pgw / .jgw / .wld): a PNG or JPEG needs one for its position"
                .into(),
        ));
    };
    let text = std::fs::read_to_string(&world)
        .map_err(|e| ReadError::new(&world, format!("cannot read: {e}")))?;
    let numbers: Vec<f64> = text
        .split_whitespace()
        .map(str::parse)
        .collect::<Result<_, _>>()
        .map_err(|e| ReadError::new(&world, format!("not a world file (six numbers): {e}")))?;
    let [a, d, b, e, c, f] = numbers[..] else {
        return Err(ReadError::new(
            &world,
            format!("a world file has six numbers, this one {}", numbers.len()),
        ));
    };
    if d != 0.0 || b != 0.0 || a <= 0.0 || e >= 0.0 {
        return Err(ReadError::new(
            &world,
            format!("only north-up pictures are read (rotation {d}, {b}; pixel {a} × {e})"),
        ));
    }
    let Some(epsg) = crs else {
        return Err(fail(
            "a world file does not give the CRS: pass --imagery-crs EPSG".into(),
        ));
    };
    Ok(SourceImage {
        crs: SourceCrs::Epsg(epsg),
        cols: img.cols,
        rows: img.rows,
        x0: c,
        y0: f,
        dx: a,
        dy: -e,
        rgb: img.rgb,
        valid: img.valid,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_png_with_a_world_file_is_placed_by_it() {
        let dir = tempfile::tempdir().unwrap();
        let png_path = dir.path().join("ortho.png");
        let mut bytes = Vec::new();
        {
            let mut enc = png::Encoder::new(&mut bytes, 2, 1);
            enc.set_color(png::ColorType::Rgba);
            let mut w = enc.write_header().unwrap();
            w.write_image_data(&[255, 0, 0, 255, 0, 0, 255, 0]).unwrap();
        }
        std::fs::write(&png_path, &bytes).unwrap();
        std::fs::write(dir.path().join("ortho.pgw"), "2\n0\n0\n-2\n100\n200\n").unwrap();
        let img = read_imagery(&png_path, Some(32631)).unwrap();
        assert_eq!(
            (img.cols, img.rows, img.x0, img.y0, img.dx, img.dy),
            (2, 1, 100.0, 200.0, 2.0, 2.0)
        );
        assert_eq!(img.valid, vec![true, false], "alpha 0 is no data");
        assert_eq!(img.sample(100.0, 200.0), Some([255, 0, 0]));
        assert_eq!(
            img.sample(101.0, 200.0),
            Some([255, 0, 0]),
            "the void pixel is not blended"
        );
        assert_eq!(img.sample(102.0, 200.0), None);
        let err = read_imagery(&png_path, None).unwrap_err().to_string();
        assert!(err.contains("--imagery-crs"), "{err}");
    }

    #[test]
    fn a_picture_without_a_world_file_is_an_error_naming_it() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("lost.png");
        let mut bytes = Vec::new();
        {
            let mut enc = png::Encoder::new(&mut bytes, 1, 1);
            enc.set_color(png::ColorType::Rgb);
            enc.write_header()
                .unwrap()
                .write_image_data(&[1, 2, 3])
                .unwrap();
        }
        std::fs::write(&p, &bytes).unwrap();
        let err = read_imagery(&p, Some(4326)).unwrap_err().to_string();
        assert!(
            err.contains("lost.png") && err.contains("world file"),
            "{err}"
        );
    }
}
