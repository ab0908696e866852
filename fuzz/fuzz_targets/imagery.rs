#![no_main]
// GeoTIFF imagery, or PNG / JPEG (told by their magic) with a world file beside them.
const WORLD: &[u8] = b"0.0001\n0\n0\n-0.0001\n1.5\n42.5\n";

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let (image, world) = if data.starts_with(b"\x89PNG") {
        ("in.png", Some("in.pgw"))
    } else if data.starts_with(&[0xff, 0xd8]) {
        ("in.jpg", Some("in.jgw"))
    } else {
        ("in.tif", None)
    };
    if let Some(world) = world {
        roadgen_fuzz::file(world, WORLD);
    }
    let path = roadgen_fuzz::file(image, data);
    let _ = roadgen_dem::read_imagery(&path, Some(4326));
});
