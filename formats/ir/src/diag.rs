use serde::Serialize;
use std::collections::BTreeMap;

/// Recoverable oddities found while reading or building, repaired and counted.
///
/// Each kind keeps a count and the first few examples (element ids), so a summary can say
/// "12 ways with one node (way 1, way 7, ...)" without growing with the input.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Diagnostics {
    pub warnings: BTreeMap<String, WarningKind>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct WarningKind {
    pub count: u64,
    pub examples: Vec<String>,
}

const MAX_EXAMPLES: usize = 5;

impl Diagnostics {
    /// Count one occurrence of `kind`, remembering `example` if there is room.
    pub fn warn(&mut self, kind: &str, example: impl FnOnce() -> String) {
        let entry = self.warnings.entry(kind.to_owned()).or_default();
        entry.count += 1;
        if entry.examples.len() < MAX_EXAMPLES {
            entry.examples.push(example());
        }
    }

    /// Count `count` occurrences of `kind` at once (a DEM's void cells), with one example.
    pub fn warn_many(&mut self, kind: &str, count: u64, example: impl FnOnce() -> String) {
        let entry = self.warnings.entry(kind.to_owned()).or_default();
        entry.count += count;
        if entry.examples.len() < MAX_EXAMPLES {
            entry.examples.push(example());
        }
    }

    pub fn merge(&mut self, other: Diagnostics) {
        for (kind, w) in other.warnings {
            let entry = self.warnings.entry(kind).or_default();
            entry.count += w.count;
            for e in w.examples {
                if entry.examples.len() < MAX_EXAMPLES {
                    entry.examples.push(e);
                }
            }
        }
    }

    pub fn total(&self) -> u64 {
        self.warnings.values().map(|w| w.count).sum()
    }

    pub fn count(&self, kind: &str) -> u64 {
        self.warnings.get(kind).map_or(0, |w| w.count)
    }
}
