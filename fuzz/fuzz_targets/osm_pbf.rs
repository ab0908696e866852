#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = roadgen_osm::read_pbf(&roadgen_fuzz::file("in.osm.pbf", data));
});
