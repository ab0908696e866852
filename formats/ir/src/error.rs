use std::fmt;
use std::path::PathBuf;

/// Where in an input file a problem is. Readers give the most precise place they know.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Location {
    /// Text formats: 1-based line and the byte offset from the file's start.
    Line { line: u64, byte: u64 },
    /// Binary formats: the byte offset of the block or record.
    Byte(u64),
    /// An OSM element (`way 123`, `node 5`).
    Element { kind: &'static str, id: i64 },
    /// A record of a table-like format (shapefile record, GeoJSON feature), 0-based.
    Record { kind: &'static str, index: usize },
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Location::Line { line, byte } => write!(f, "line {line} (byte {byte})"),
            Location::Byte(b) => write!(f, "byte {b}"),
            Location::Element { kind, id } => write!(f, "{kind} {id}"),
            Location::Record { kind, index } => write!(f, "{kind} #{index}"),
        }
    }
}

/// An input that cannot be read. The message always names the file, and the element where known.
#[derive(Debug, thiserror::Error)]
pub struct ReadError {
    pub file: PathBuf,
    pub location: Option<Location>,
    pub message: String,
}

impl ReadError {
    pub fn new(file: impl Into<PathBuf>, message: impl Into<String>) -> Self {
        Self {
            file: file.into(),
            location: None,
            message: message.into(),
        }
    }

    pub fn at(mut self, location: Location) -> Self {
        self.location = Some(location);
        self
    }
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if let Some(loc) = &self.location {
            write!(f, ": {loc}")?;
        }
        write!(f, ": {}", self.message)
    }
}
