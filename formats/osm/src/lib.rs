//! OpenStreetMap readers: XML (`.osm`, `.osm.gz`) and PBF (`.osm.pbf`).
//!
//! Both keep the `highway=*` ways and the nodes they reference, with all their tags, and nothing else;
//! deciding which road classes are drivable is the road graph's job.

mod collect;
mod pbf;
mod xml;

pub use pbf::read_pbf;
pub use xml::read_xml;

/// What the first bytes of a file say it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sniffed {
    Xml,
    GzipXml,
    Pbf,
}

/// Recognises OSM content from the first bytes of a file (at least 64 are best).
pub fn sniff(head: &[u8]) -> Option<Sniffed> {
    if head.starts_with(&[0x1f, 0x8b]) {
        return Some(Sniffed::GzipXml);
    }
    // A PBF starts with a 4-byte big-endian BlobHeader length, then the BlobHeader whose first field
    // is the blob type string "OSMHeader".
    if head.len() >= 16
        && head[4..head.len().min(32)]
            .windows(9)
            .any(|w| w == b"OSMHeader")
    {
        return Some(Sniffed::Pbf);
    }
    let text = String::from_utf8_lossy(head);
    let trimmed = text.trim_start_matches('\u{feff}').trim_start();
    if trimmed.starts_with("<osm") || (trimmed.starts_with("<?xml") && text.contains("<osm")) {
        return Some(Sniffed::Xml);
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sniffs_each_kind() {
        assert_eq!(
            sniff(b"<?xml version='1.0'?>\n<osm version=\"0.6\">"),
            Some(Sniffed::Xml)
        );
        assert_eq!(sniff(b"  <osm version=\"0.6\">"), Some(Sniffed::Xml));
        assert_eq!(sniff(&[0x1f, 0x8b, 8, 0]), Some(Sniffed::GzipXml));
        assert_eq!(
            sniff(b"\0\0\0\x0d\x0a\x09OSMHeader\x18\x7c"),
            Some(Sniffed::Pbf)
        );
        assert_eq!(sniff(b"<?xml version='1.0'?><kml>"), None);
        assert_eq!(sniff(b"{\"type\":"), None);
    }
}
