//! Streaming OSM XML reader on quick-xml. Gzip-compressed files are read through flate2.

use crate::collect::{finish, is_restriction, is_road};
use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};
use roadgen_ir::{
    Diagnostics, Location, Member, MemberKind, ReadError, SourceData, SourceNode, SourceRelation,
    SourceWay, Tags,
};
use std::fs::File;
use std::io::{BufRead, BufReader, Read};
use std::path::Path;

/// Reads an OSM XML file (plain or gzip, told apart by content).
pub fn read_xml(path: &Path) -> Result<SourceData, ReadError> {
    let input = open(path)?;
    let mut parser = Parser::new(path, input);
    parser.run().map_err(|e| parser.locate(e))?;
    Ok(finish(
        parser.ways,
        parser.nodes,
        parser.relations,
        parser.ways_in_file,
        parser.nodes_in_file,
        parser.diag,
    ))
}

fn open(path: &Path) -> Result<Box<dyn BufRead>, ReadError> {
    let io = |e: std::io::Error| ReadError::new(path, format!("cannot read: {e}"));
    let mut file = BufReader::with_capacity(1 << 16, File::open(path).map_err(io)?);
    let gz = file.fill_buf().map_err(io)?.starts_with(&[0x1f, 0x8b]);
    Ok(if gz {
        Box::new(BufReader::with_capacity(
            1 << 16,
            flate2::bufread::MultiGzDecoder::new(file),
        ))
    } else {
        Box::new(file)
    })
}

/// An error found while parsing, before it is given its line number.
struct ParseError {
    byte: u64,
    element: Option<Location>,
    message: String,
}

/// The element being read, with what has been gathered for it so far.
enum Current {
    None,
    Node(SourceNode),
    Way(SourceWay),
    Relation(SourceRelation),
    Other,
}

struct Parser<'p> {
    path: &'p Path,
    reader: Reader<Box<dyn BufRead>>,
    nodes: Vec<SourceNode>,
    ways: Vec<SourceWay>,
    relations: Vec<SourceRelation>,
    ways_in_file: u64,
    nodes_in_file: u64,
    diag: Diagnostics,
    current: Current,
}

impl<'p> Parser<'p> {
    fn new(path: &'p Path, input: Box<dyn BufRead>) -> Self {
        let mut reader = Reader::from_reader(input);
        reader.config_mut().trim_text(true);
        Self {
            path,
            reader,
            nodes: Vec::new(),
            ways: Vec::new(),
            relations: Vec::new(),
            ways_in_file: 0,
            nodes_in_file: 0,
            diag: Diagnostics::default(),
            current: Current::None,
        }
    }

    fn fail(&self, message: impl Into<String>) -> ParseError {
        let element = match &self.current {
            Current::Node(n) => Some(Location::Element {
                kind: "node",
                id: n.id,
            }),
            Current::Way(w) => Some(Location::Element {
                kind: "way",
                id: w.id,
            }),
            _ => None,
        };
        ParseError {
            byte: self.reader.buffer_position(),
            element,
            message: message.into(),
        }
    }

    fn run(&mut self) -> Result<(), ParseError> {
        let mut buf = Vec::with_capacity(4096);
        let mut depth = 0usize;
        let mut seen_osm = false;
        loop {
            buf.clear();
            let event = match self.reader.read_event_into(&mut buf) {
                Ok(e) => e,
                Err(e) => {
                    let byte = self.reader.error_position();
                    // Every syntax error but one is "X not closed before the end of input".
                    let truncated = matches!(&e, quick_xml::Error::Syntax(s)
                        if *s != quick_xml::errors::SyntaxError::InvalidBangMarkup);
                    let hint = if truncated {
                        " (the file ends early: truncated?)"
                    } else {
                        ""
                    };
                    return Err(ParseError {
                        byte,
                        element: None,
                        message: format!("invalid XML: {e}{hint}"),
                    });
                }
            };
            match event {
                Event::Start(e) => {
                    if depth == 0 {
                        if e.local_name().as_ref() != "osm" {
                            return Err(self.fail("the root element is not <osm>"));
                        }
                        seen_osm = true;
                    } else {
                        self.element(&e, depth)?;
                    }
                    depth += 1;
                }
                Event::Empty(e) => {
                    if depth == 0 {
                        return Err(self.fail("the <osm> element is empty or not the root"));
                    }
                    self.element(&e, depth)?;
                    self.close(depth);
                }
                Event::End(_) => {
                    depth -= 1;
                    self.close(depth);
                }
                Event::Eof => break,
                _ => {}
            }
        }
        if !seen_osm {
            return Err(self.fail("no <osm> element"));
        }
        if depth > 0 {
            return Err(self.fail(format!(
                "the file ends inside an element (truncated?): {depth} element(s) not closed"
            )));
        }
        Ok(())
    }

    /// Handles an opening (or self-closing) element at `depth` (1 = child of `<osm>`).
    fn element(&mut self, e: &BytesStart, depth: usize) -> Result<(), ParseError> {
        match (depth, e.local_name().as_ref()) {
            (1, "node") => {
                self.nodes_in_file += 1;
                let (id, lat, lon) = self.node_attrs(e)?;
                self.current = Current::Node(SourceNode {
                    id,
                    x: lon,
                    y: lat,
                    tags: Tags::new(),
                });
            }
            (1, "way") => {
                self.ways_in_file += 1;
                let id = self.required_i64(e, "id")?;
                self.current = Current::Way(SourceWay {
                    id,
                    nodes: Vec::new(),
                    tags: Tags::new(),
                });
            }
            (1, "relation") => {
                let id = self.required_i64(e, "id")?;
                self.current = Current::Relation(SourceRelation {
                    id,
                    members: Vec::new(),
                    tags: Tags::new(),
                });
            }
            (1, _) => self.current = Current::Other,
            (2, "tag") => {
                let (k, v) = (self.required_str(e, "k")?, self.required_str(e, "v")?);
                match &mut self.current {
                    Current::Node(n) => drop(n.tags.insert(k, v)),
                    Current::Way(w) => drop(w.tags.insert(k, v)),
                    Current::Relation(r) => drop(r.tags.insert(k, v)),
                    _ => {}
                }
            }
            (2, "member") => {
                if matches!(self.current, Current::Relation(_)) {
                    let kind = match self.required_str(e, "type")?.as_str() {
                        "node" => MemberKind::Node,
                        "way" => MemberKind::Way,
                        _ => MemberKind::Relation,
                    };
                    let id = self.required_i64(e, "ref")?;
                    let role = self.attr(e, "role")?.unwrap_or_default();
                    if let Current::Relation(r) = &mut self.current {
                        r.members.push(Member { kind, id, role });
                    }
                }
            }
            (2, "nd") => {
                if matches!(self.current, Current::Way(_)) {
                    let r = self.required_i64(e, "ref")?;
                    if let Current::Way(w) = &mut self.current {
                        w.nodes.push(r);
                    }
                }
            }
            _ => {}
        }
        Ok(())
    }

    /// Called when the element that was open at `depth` closes.
    fn close(&mut self, depth: usize) {
        if depth != 1 {
            return;
        }
        match std::mem::replace(&mut self.current, Current::None) {
            Current::Node(n) => self.nodes.push(n),
            Current::Way(w) if is_road(&w.tags) => self.ways.push(w),
            Current::Relation(r) if is_restriction(&r.tags) => self.relations.push(r),
            _ => {}
        }
    }

    fn attr(&self, e: &BytesStart, name: &str) -> Result<Option<String>, ParseError> {
        for a in e.attributes() {
            let a = a.map_err(|err| self.fail(format!("invalid attribute: {err}")))?;
            if a.key.as_ref() == name {
                let v = a
                    .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                    .map_err(|err| self.fail(format!("invalid attribute value: {err}")))?;
                return Ok(Some(v.into_owned()));
            }
        }
        Ok(None)
    }

    fn required_str(&self, e: &BytesStart, name: &str) -> Result<String, ParseError> {
        let tag = e.local_name().as_ref().to_owned();
        self.attr(e, name)?
            .ok_or_else(|| self.fail(format!("<{tag}> without the '{}' attribute", name)))
    }

    fn required_i64(&self, e: &BytesStart, name: &str) -> Result<i64, ParseError> {
        let text = self.required_str(e, name)?;
        text.trim()
            .parse()
            .map_err(|_| self.fail(format!("'{}' is not an integer: {text:?}", name)))
    }

    fn node_attrs(&mut self, e: &BytesStart) -> Result<(i64, f64, f64), ParseError> {
        let id = self.required_i64(e, "id")?;
        self.current = Current::Node(SourceNode {
            id,
            x: 0.0,
            y: 0.0,
            tags: Tags::new(),
        });
        let coord = |s: &Self, name: &str, limit: f64| -> Result<f64, ParseError> {
            let text = s.required_str(e, name)?;
            match text.trim().parse::<f64>() {
                Ok(v) if v.is_finite() && v.abs() <= limit => Ok(v),
                _ => Err(s.fail(format!(
                    "'{}' must be a number within ±{limit}: {text:?}",
                    name
                ))),
            }
        };
        Ok((id, coord(self, "lat", 90.0)?, coord(self, "lon", 180.0)?))
    }

    /// Turns a parse error into a `ReadError` that names the file, line, byte and element.
    fn locate(&self, e: ParseError) -> ReadError {
        let line = line_at(self.path, e.byte);
        let mut err =
            ReadError::new(self.path, e.message).at(Location::Line { line, byte: e.byte });
        if let Some(el) = e.element {
            err.message = format!("in {el}: {}", err.message);
        }
        err
    }
}

/// The 1-based line of a byte offset, counted by reading the (decompressed) file again. Only runs
/// on errors, so the normal path pays nothing for line tracking.
fn line_at(path: &Path, byte: u64) -> u64 {
    let Ok(input) = open(path) else { return 0 };
    let mut line = 1;
    let mut buf = [0u8; 1 << 16];
    let mut left = byte;
    let mut input = input.take(byte);
    while left > 0 {
        let Ok(n) = input.read(&mut buf) else { break };
        if n == 0 {
            break;
        }
        line += buf[..n].iter().filter(|&&b| b == b'\n').count() as u64;
        left -= n as u64;
    }
    line
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    fn read_str(text: &str) -> Result<SourceData, ReadError> {
        let mut f = tempfile::Builder::new().suffix(".osm").tempfile().unwrap();
        f.write_all(text.as_bytes()).unwrap();
        read_xml(f.path())
    }

    const SMALL: &str = r#"<?xml version='1.0' encoding='UTF-8'?>
<osm version="0.6">
  <node id="1" lat="42.5" lon="1.5"/>
  <node id="2" lat="42.501" lon="1.5"><tag k="highway" v="traffic_signals"/></node>
  <node id="3" lat="42.502" lon="1.5"/>
  <node id="9" lat="42.6" lon="1.6"/>
  <way id="10"><nd ref="1"/><nd ref="2"/><nd ref="3"/><tag k="highway" v="residential"/><tag k="name" v="A &amp; B"/></way>
  <way id="11"><nd ref="9"/><nd ref="3"/><tag k="building" v="yes"/></way>
  <relation id="5"><member type="way" ref="10" role=""/></relation>
</osm>
"#;

    #[test]
    fn keeps_roads_and_their_nodes() {
        let d = read_str(SMALL).unwrap();
        assert_eq!(d.ways.len(), 1);
        assert_eq!(d.ways[0].nodes, vec![1, 2, 3]);
        assert_eq!(d.ways[0].tags["name"], "A & B");
        assert_eq!(
            d.nodes.iter().map(|n| n.id).collect::<Vec<_>>(),
            vec![1, 2, 3]
        );
        assert_eq!(d.node(2).unwrap().tags["highway"], "traffic_signals");
        assert_eq!((d.ways_in_file, d.nodes_in_file), (2, 4));
    }

    #[test]
    fn gzip_is_read_by_content() {
        use flate2::{Compression, write::GzEncoder};
        let mut f = tempfile::Builder::new().suffix(".osm").tempfile().unwrap();
        let mut gz = GzEncoder::new(Vec::new(), Compression::default());
        gz.write_all(SMALL.as_bytes()).unwrap();
        f.write_all(&gz.finish().unwrap()).unwrap();
        assert_eq!(read_xml(f.path()).unwrap(), read_str(SMALL).unwrap());
    }

    #[test]
    fn truncated_file_names_line_and_element() {
        let cut = &SMALL[..SMALL.find("<nd ref=\"3\"").unwrap()];
        let e = read_str(cut).unwrap_err().to_string();
        assert!(e.contains("truncated"), "{e}");
        assert!(e.contains("line 7"), "{e}");
    }

    #[test]
    fn bad_coordinate_names_node() {
        let e = read_str(&SMALL.replace("lat=\"42.501\"", "lat=\"142.5\""))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("node 2") && e.contains("line 4") && e.contains("lat"),
            "{e}"
        );
    }

    #[test]
    fn mismatched_tag_is_invalid_xml() {
        let e = read_str(&SMALL.replace("</way>\n  <way id=\"11\">", "</wy>\n  <way id=\"11\">"))
            .unwrap_err();
        assert!(e.to_string().contains("invalid XML"), "{e}");
        assert!(
            matches!(e.location, Some(Location::Line { line: 7, .. })),
            "{e}"
        );
    }
}
