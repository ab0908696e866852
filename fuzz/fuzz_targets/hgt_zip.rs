#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = roadgen_dem::read_hgt_zip(&roadgen_fuzz::file("N42E001.hgt.zip", data));
});
