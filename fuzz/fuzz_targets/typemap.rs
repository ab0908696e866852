#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = roadgen::typemap::Typemap::load(&roadgen_fuzz::file("typemap.toml", data));
});
