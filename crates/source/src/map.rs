//! The positions of a RON document's values, by path, and the questions asked of them.

use crate::path::PathSeg;

/// 1-based line and column (in characters) of every value of a RON document, by path.
#[derive(Debug, Clone)]
pub struct SourceMap {
    /// A tree of path segments; node 0 is the root value.
    nodes: Vec<Node>,
}

/// A map key written twice: its text and the line and column of both values.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DuplicateKey {
    /// The key.
    pub key: String,
    /// Where its first value starts.
    pub first: (u32, u32),
    /// Where the value written again starts.
    pub again: (u32, u32),
}

/// One value: where it starts and its nested values.
#[derive(Debug, Clone, Default)]
struct Node {
    start: Option<Start>,
    children: Vec<(PathSeg, NodeId)>,
}

/// Index of a value in [`SourceMap::nodes`].
pub(crate) type NodeId = u32;

/// The root value's node.
pub(crate) const ROOT: NodeId = 0;

/// Where a value starts and whether it is a quoted string.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Start {
    pub line: u32,
    pub column: u32,
    pub quoted: bool,
}

impl Default for SourceMap {
    fn default() -> Self {
        SourceMap {
            nodes: vec![Node::default()],
        }
    }
}

impl SourceMap {
    /// Records where the value of `node` starts.
    pub(crate) fn set_start(&mut self, node: NodeId, start: Start) {
        self.nodes[node as usize].start = Some(start);
    }

    /// Adds a nested value of `parent`, reached through `seg`.
    pub(crate) fn add_child(&mut self, parent: NodeId, seg: PathSeg) -> NodeId {
        let child = NodeId::try_from(self.nodes.len()).unwrap_or(NodeId::MAX);
        self.nodes.push(Node::default());
        self.nodes[parent as usize].children.push((seg, child));
        child
    }

    /// The node at `path`; the last of duplicate keys wins, as in deserialisation.
    fn node(&self, path: &[PathSeg]) -> Option<usize> {
        let mut node = ROOT as usize;
        for seg in path {
            let (_, child) = self.nodes[node]
                .children
                .iter()
                .rev()
                .find(|(s, _)| s == seg)?;
            node = *child as usize;
        }
        Some(node)
    }

    fn start(&self, path: &[PathSeg]) -> Option<Start> {
        self.nodes[self.node(path)?].start
    }

    /// Where the value at `path` starts, if the text has it.
    pub fn locate(&self, path: &[PathSeg]) -> Option<(u32, u32)> {
        self.start(path).map(|s| (s.line, s.column))
    }

    /// Where the text of the value at `path` starts: inside the quotes of a string, so that
    /// a character offset into the string adds to the column.
    pub fn locate_text(&self, path: &[PathSeg]) -> Option<(u32, u32)> {
        self.start(path)
            .map(|s| (s.line, s.column + u32::from(s.quoted)))
    }

    /// Where the value at `path` starts, or else its nearest enclosing value that the text
    /// has (a defaulted field is reported at its struct), or else `1:1`.
    pub fn locate_nearest(&self, path: &[PathSeg]) -> (u32, u32) {
        (0..=path.len())
            .rev()
            .find_map(|n| self.locate(&path[..n]))
            .unwrap_or((1, 1))
    }

    /// Map keys written twice in the map at `path`: the key, where it was first written and
    /// where again (deserialisation silently keeps the last).
    pub fn duplicate_keys(&self, path: &[PathSeg]) -> Vec<DuplicateKey> {
        let Some(node) = self.node(path) else {
            return Vec::new();
        };
        let children = &self.nodes[node].children;
        let at = |i: NodeId| {
            self.nodes[i as usize]
                .start
                .map_or((1, 1), |s| (s.line, s.column))
        };
        let mut out = Vec::new();
        for (k, (seg, child)) in children.iter().enumerate() {
            let PathSeg::Key(key) = seg else { continue };
            if let Some((_, first)) = children[..k].iter().find(|(s, _)| s == seg) {
                out.push(DuplicateKey {
                    key: key.clone(),
                    first: at(*first),
                    again: at(*child),
                });
            }
        }
        out
    }

    /// Number of recorded values.
    pub fn len(&self) -> usize {
        self.nodes.iter().filter(|n| n.start.is_some()).count()
    }

    /// Whether nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(line: u32, column: u32, quoted: bool) -> Start {
        Start {
            line,
            column,
            quoted,
        }
    }

    /// `(p: {"a": 1, "a": "x"})` recorded by hand.
    fn two_keys() -> SourceMap {
        let mut map = SourceMap::default();
        map.set_start(ROOT, at(1, 1, false));
        let p = map.add_child(ROOT, PathSeg::field("p"));
        map.set_start(p, at(1, 5, false));
        let first = map.add_child(p, PathSeg::key("a"));
        map.set_start(first, at(1, 11, false));
        let again = map.add_child(p, PathSeg::key("a"));
        map.set_start(again, at(1, 19, true));
        map
    }

    #[test]
    fn the_last_duplicate_key_wins() {
        let map = two_keys();
        let a = [PathSeg::field("p"), PathSeg::key("a")];
        assert_eq!(map.locate(&a), Some((1, 19)));
        assert_eq!(map.locate_text(&a), Some((1, 20)));
        let found = map.duplicate_keys(&[PathSeg::field("p")]);
        assert_eq!(
            found,
            vec![DuplicateKey {
                key: "a".to_owned(),
                first: (1, 11),
                again: (1, 19),
            }]
        );
        assert!(map.duplicate_keys(&[PathSeg::field("q")]).is_empty());
        assert_eq!(map.len(), 4);
    }

    #[test]
    fn nearest_falls_back_to_the_enclosing_value_then_the_file_start() {
        let map = two_keys();
        let missing = [PathSeg::field("p"), PathSeg::key("b"), PathSeg::Index(0)];
        assert_eq!(map.locate(&missing), None);
        assert_eq!(map.locate_nearest(&missing), (1, 5));
        let empty = SourceMap::default();
        assert!(empty.is_empty());
        assert_eq!(empty.locate_nearest(&missing), (1, 1));
    }
}
