//! Paths from the root value of a document to a nested one, as serde sees them.

use std::fmt;

/// One step of a path from the root value to a nested one.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PathSeg {
    /// A named struct field (also the named fields of an enum variant).
    Field(String),
    /// A list element, a tuple element or a positional enum-variant payload.
    Index(usize),
    /// A map entry, by the key's text (a string key without its quotes).
    Key(String),
}

impl PathSeg {
    /// `Field(name)`.
    pub fn field(name: &str) -> Self {
        PathSeg::Field(name.to_owned())
    }
    /// `Key(key)`.
    pub fn key(key: &str) -> Self {
        PathSeg::Key(key.to_owned())
    }
}

/// Writes a path the way a user reads it: `passes[2].uses[0]`, `params["shadow.size"]`.
pub struct PathDisplay<'a>(pub &'a [PathSeg]);

impl fmt::Display for PathDisplay<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, seg) in self.0.iter().enumerate() {
            match seg {
                PathSeg::Field(n) if i == 0 => write!(f, "{n}")?,
                PathSeg::Field(n) => write!(f, ".{n}")?,
                PathSeg::Index(k) => write!(f, "[{k}]")?,
                PathSeg::Key(k) => write!(f, "[{k:?}]")?,
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_read_like_rust_expressions() {
        let path = [
            PathSeg::field("passes"),
            PathSeg::Index(0),
            PathSeg::field("enabled_if"),
        ];
        assert_eq!(PathDisplay(&path).to_string(), "passes[0].enabled_if");
        let key = [PathSeg::field("params"), PathSeg::key("a.b")];
        assert_eq!(PathDisplay(&key).to_string(), "params[\"a.b\"]");
    }
}
