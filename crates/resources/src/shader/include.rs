//! A minimal include scheme: `#include "path.wgsl"` on a line of its own pastes that file
//! (relative to the shader root) once per composed shader. A line table maps every line of
//! the composed text back to its file and line, so error positions stay exact.

use super::ShaderError;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// A run of consecutive composed lines copied from one file.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Segment {
    /// First composed line (1-based).
    out_line: u32,
    /// Source file, relative to the shader root.
    file: PathBuf,
    /// Its first source line (1-based).
    src_line: u32,
    /// Number of lines.
    len: u32,
}

/// Maps composed lines back to source files and lines.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct LineMap {
    segments: Vec<Segment>,
}

impl LineMap {
    /// The file and source line of a composed 1-based line.
    pub fn resolve(&self, out_line: u32) -> Option<(&Path, u32)> {
        self.segments
            .iter()
            .find(|s| out_line >= s.out_line && out_line < s.out_line + s.len)
            .map(|s| (s.file.as_path(), s.src_line + (out_line - s.out_line)))
    }

    fn push(&mut self, out_line: u32, file: &Path, src_line: u32) {
        if let Some(last) = self.segments.last_mut() {
            if last.file == file
                && last.out_line + last.len == out_line
                && last.src_line + last.len == src_line
            {
                last.len += 1;
                return;
            }
        }
        self.segments.push(Segment {
            out_line,
            file: file.to_owned(),
            src_line,
            len: 1,
        });
    }
}

/// Composed WGSL text and its line table.
#[derive(Debug, Clone)]
pub struct Composed {
    /// The text naga parses.
    pub text: String,
    /// Composed line -> source file and line.
    pub lines: LineMap,
    /// Every file that went in, the root first.
    pub files: Vec<PathBuf>,
}

/// Reads `file` (relative to `root`) and pastes its includes, each file at most once.
pub fn compose(root: &Path, file: &Path) -> Result<Composed, ShaderError> {
    let mut out = Composed {
        text: String::new(),
        lines: LineMap::default(),
        files: Vec::new(),
    };
    let mut seen = BTreeSet::new();
    let mut next_line = 1;
    paste(root, file, &mut seen, &mut out, &mut next_line)?;
    Ok(out)
}

fn paste(
    root: &Path,
    file: &Path,
    seen: &mut BTreeSet<PathBuf>,
    out: &mut Composed,
    next_line: &mut u32,
) -> Result<(), ShaderError> {
    seen.insert(file.to_owned());
    out.files.push(file.to_owned());
    let full = root.join(file);
    // Through the bounded reader, which also serves shaders bundled into a binary.
    let text = epigraph_source::read_text(&full).map_err(|e| ShaderError::Io {
        path: full.clone(),
        source: std::io::Error::other(e.message),
    })?;
    for (index, line) in text.lines().enumerate() {
        let src_line = index as u32 + 1;
        match parse_directive(line) {
            Directive::None => {
                out.text.push_str(line);
                out.text.push('\n');
                out.lines.push(*next_line, file, src_line);
                *next_line += 1;
            }
            Directive::Include(target) => {
                let target = PathBuf::from(target);
                if !seen.contains(&target) {
                    if !epigraph_source::file_exists(&root.join(&target)) {
                        return Err(ShaderError::at(
                            file,
                            src_line,
                            column_of(line, '"'),
                            format!(
                                "included file {:?} not found under the shader root {}",
                                target.display(),
                                root.display()
                            ),
                        ));
                    }
                    paste(root, &target, seen, out, next_line)?;
                }
            }
            Directive::Malformed => {
                return Err(ShaderError::at(
                    file,
                    src_line,
                    column_of(line, '#'),
                    "malformed include: expected `#include \"path.wgsl\"`".to_owned(),
                ));
            }
        }
    }
    Ok(())
}

enum Directive<'a> {
    None,
    Include(&'a str),
    Malformed,
}

fn parse_directive(line: &str) -> Directive<'_> {
    let Some(rest) = line.trim_start().strip_prefix("#include") else {
        return Directive::None;
    };
    let rest = rest.trim();
    match rest.strip_prefix('"').and_then(|r| r.strip_suffix('"')) {
        Some(path) if !path.is_empty() && !path.contains('"') => Directive::Include(path),
        _ => Directive::Malformed,
    }
}

fn column_of(line: &str, c: char) -> u32 {
    line.find(c).map_or(1, |i| i as u32 + 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tree(files: &[(&str, &str)]) -> PathBuf {
        let dir = std::env::temp_dir().join(format!(
            "epigraph-include-{}-{}",
            std::process::id(),
            files[0].0.replace('/', "_")
        ));
        for (name, text) in files {
            let path = dir.join(name);
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(path, text).unwrap();
        }
        dir
    }

    #[test]
    fn include_once_and_line_table() {
        let root = tree(&[
            (
                "main_a.wgsl",
                "// a\n#include \"lib/x.wgsl\"\n#include \"lib/x.wgsl\"\nfn a() {}\n",
            ),
            ("lib/x.wgsl", "fn x() {}\nfn y() {}\n"),
        ]);
        let c = compose(&root, Path::new("main_a.wgsl")).unwrap();
        assert_eq!(c.text, "// a\nfn x() {}\nfn y() {}\nfn a() {}\n");
        assert_eq!(c.lines.resolve(1), Some((Path::new("main_a.wgsl"), 1)));
        assert_eq!(c.lines.resolve(3), Some((Path::new("lib/x.wgsl"), 2)));
        assert_eq!(c.lines.resolve(4), Some((Path::new("main_a.wgsl"), 4)));
        assert_eq!(c.lines.resolve(5), None);
        assert_eq!(c.files.len(), 2);
    }

    #[test]
    fn missing_include_names_file_line_and_column() {
        let root = tree(&[("main_b.wgsl", "fn a() {}\n  #include \"nope.wgsl\"\n")]);
        let err = compose(&root, Path::new("main_b.wgsl")).unwrap_err();
        let text = err.to_string();
        assert!(
            text.starts_with("main_b.wgsl:2:12: included file"),
            "{text}"
        );
    }

    #[test]
    fn malformed_include_is_an_error() {
        let root = tree(&[("main_c.wgsl", "#include nope.wgsl\n")]);
        let text = compose(&root, Path::new("main_c.wgsl"))
            .unwrap_err()
            .to_string();
        assert!(
            text.starts_with("main_c.wgsl:1:1: malformed include"),
            "{text}"
        );
    }
}
