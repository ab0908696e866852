//! What broke: a count, and the first few of them in words.

/// At most this many violations are listed; the count is still exact.
const MAX_LISTED: usize = 20;

#[derive(Debug, Default)]
pub struct Violations {
    pub count: usize,
    pub listed: Vec<String>,
}

impl Violations {
    pub(super) fn add(&mut self, message: impl FnOnce() -> String) {
        self.count += 1;
        if self.listed.len() < MAX_LISTED {
            self.listed.push(message());
        }
    }

    pub fn merge(&mut self, other: Violations) {
        self.count += other.count;
        for l in other.listed {
            if self.listed.len() < MAX_LISTED {
                self.listed.push(l);
            }
        }
    }
}
