//! Number and shape formatting shared by the writers. SUMO writes coordinates with two decimals
//! (centimetres); so do we, which also makes the output independent of float noise below that.

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};
use roadgen_ir::Point2;
use std::io::{self, Write};

pub fn f2(v: f64) -> String {
    // `-0.00` and `0.00` are the same number; write it one way.
    let s = format!("{v:.2}");
    if s == "-0.00" { "0.00".to_owned() } else { s }
}

pub fn point(p: Point2) -> String {
    format!("{},{}", f2(p.x), f2(p.y))
}

pub fn shape(points: &[Point2]) -> String {
    let parts: Vec<String> = points.iter().map(|p| point(*p)).collect();
    parts.join(" ")
}

/// A shape with a height per point (`x,y,z`), or 2D when there are no heights.
pub fn shape3(points: &[Point2], heights: Option<&[f64]>) -> String {
    match heights {
        None => shape(points),
        Some(z) => {
            let parts: Vec<String> = points
                .iter()
                .zip(z)
                .map(|(p, z)| format!("{},{}", point(*p), f2(*z)))
                .collect();
            parts.join(" ")
        }
    }
}

/// A writer with SUMO's indentation and the XML declaration written.
pub fn start<W: Write>(out: W) -> io::Result<Writer<W>> {
    let mut w = Writer::new_with_indent(out, b' ', 4);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    Ok(w)
}

/// `<name a="..." .../>`.
pub fn empty<W: Write>(w: &mut Writer<W>, name: &str, attrs: &[(&str, &str)]) -> io::Result<()> {
    w.create_element(name)
        .with_attributes(attrs.iter().copied())
        .write_empty()?;
    Ok(())
}

/// The schema reference every SUMO file carries.
pub const XSI: (&str, &str) = ("xmlns:xsi", "http://www.w3.org/2001/XMLSchema-instance");

pub fn schema(file: &str) -> String {
    format!("http://sumo.dlr.de/xsd/{file}")
}
