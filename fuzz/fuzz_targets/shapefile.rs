#![no_main]
// The .shp and the .dbf from one input (see `split`), with a .prj in neither: the reader's
// default CRS.
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let (shp, dbf) = roadgen_fuzz::split(data);
    let path = roadgen_fuzz::file("in.shp", shp);
    roadgen_fuzz::file("in.dbf", dbf);
    let mapping = roadgen_ir::AttributeMapping::default();
    let _ = roadgen_shapefile::read_shapefile(&path, &mapping);
});
