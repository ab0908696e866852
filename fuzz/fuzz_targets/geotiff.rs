#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = roadgen_dem::read_geotiff(&roadgen_fuzz::file("in.tif", data), None);
});
