#![no_main]
// Whole builds on small made-up road networks: every pass and every writer that needs no DEM.
// The input is structure (nodes on a 0.11 m grid, ways over them, a few tags), so the fuzzer
// spends its time on geometry and topology (self-crossing ways, repeated and one-node ways,
// roads 0.1 m apart, many legs at one node) rather than on XML syntax, which `osm_xml` covers.

use arbitrary::Arbitrary;
use std::fmt::Write;

#[derive(Arbitrary, Debug)]
struct Net {
    nodes: Vec<(u16, u16)>,
    ways: Vec<Way>,
}

#[derive(Arbitrary, Debug)]
struct Way {
    nodes: Vec<u8>,
    class: u8,
    oneway: bool,
    lanes: u8,
    layer: i8,
    bridge: bool,
    roundabout: bool,
}

const CLASSES: &[&str] = &["primary", "secondary", "residential", "service", "motorway", "track"];

fn xml(net: &Net) -> String {
    let mut s = String::from("<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6'>\n");
    for (i, (x, y)) in net.nodes.iter().take(64).enumerate() {
        let lat = 42.5 + *y as f64 * 1e-6;
        let lon = 1.5 + *x as f64 * 1.5e-6;
        let _ = writeln!(s, "<node id='{}' lat='{lat:.7}' lon='{lon:.7}'/>", i + 1);
    }
    for (i, w) in net.ways.iter().take(16).enumerate() {
        let _ = writeln!(s, "<way id='{}'>", i + 1);
        for n in w.nodes.iter().take(16) {
            let _ = writeln!(s, "<nd ref='{}'/>", *n as usize % 66 + 1);
        }
        let class = CLASSES[w.class as usize % CLASSES.len()];
        let _ = writeln!(s, "<tag k='highway' v='{class}'/>");
        if w.oneway {
            s.push_str("<tag k='oneway' v='yes'/>\n");
        }
        if w.lanes % 8 != 0 {
            let _ = writeln!(s, "<tag k='lanes' v='{}'/>", w.lanes % 8);
        }
        if w.layer != 0 {
            let _ = writeln!(s, "<tag k='layer' v='{}'/>", w.layer % 4);
        }
        if w.bridge {
            s.push_str("<tag k='bridge' v='yes'/>\n");
        }
        if w.roundabout {
            s.push_str("<tag k='junction' v='roundabout'/>\n");
        }
        s.push_str("</way>\n");
    }
    s.push_str("</osm>\n");
    s
}

libfuzzer_sys::fuzz_target!(|net: Net| {
    let path = roadgen_fuzz::file("net.osm", xml(&net).as_bytes());
    let options = roadgen::BuildOptions {
        allow_missing_nodes: true,
        ..Default::default()
    };
    let Ok(outcome) = roadgen::build(&path, &options, &roadgen::pipeline::Silent) else {
        return;
    };
    let out = roadgen::write::OutputOptions::default();
    let formats: Vec<_> = roadgen::write::network_only_outputs(false).collect();
    let prepared = roadgen::write::Prepared::new(&outcome, &out, &formats);
    for format in formats {
        for file in format.files {
            let _ = (file.write)(&prepared, &mut std::io::sink());
        }
    }
});
