#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let mapping = roadgen_ir::AttributeMapping::default();
    let _ = roadgen_geojson::read_geojson(&roadgen_fuzz::file("in.geojson", data), &mapping);
});
