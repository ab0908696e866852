#![no_main]
// OSM XML, plain or gzip (told apart by content, as the reader does).
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = roadgen_osm::read_xml(&roadgen_fuzz::file("in.osm", data));
});
