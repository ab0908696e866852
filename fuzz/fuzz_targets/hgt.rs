#![no_main]
// The tile's place comes from its name; its resolution from its size.
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = roadgen_dem::read_hgt(&roadgen_fuzz::file("N42E001.hgt", data));
});
