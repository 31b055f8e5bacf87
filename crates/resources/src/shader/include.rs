//! A minimal preprocessor: `#include "path.wgsl"` on a line of its own pastes that file
//! (relative to the shader root) once per composed shader, and `#if NAME` / `#if !NAME` /
//! `#else` / `#endif` keep or drop lines by a define of the pass (non-zero is true), so that
//! one file serves every permutation and each binds only what it reads. A line table maps
//! every line of the composed text back to its file and line, so error positions stay exact.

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

/// Reads `file` (relative to `root`) and pastes its includes, each file at most once, keeping
/// the lines the conditionals select with `defines` (name, value).
pub fn compose(
    root: &Path,
    file: &Path,
    defines: &[(String, f64)],
) -> Result<Composed, ShaderError> {
    let mut out = Composed {
        text: String::new(),
        lines: LineMap::default(),
        files: Vec::new(),
    };
    let mut state = State {
        seen: BTreeSet::new(),
        next_line: 1,
        defines,
    };
    paste(root, file, &mut state, &mut out)?;
    Ok(out)
}

/// What composing carries across files.
struct State<'a> {
    seen: BTreeSet<PathBuf>,
    next_line: u32,
    defines: &'a [(String, f64)],
}

/// An open `#if`: where it is, whether its current branch is kept, whether `#else` was seen.
struct Open {
    line: u32,
    column: u32,
    keep: bool,
    in_else: bool,
}

fn paste(
    root: &Path,
    file: &Path,
    state: &mut State,
    out: &mut Composed,
) -> Result<(), ShaderError> {
    state.seen.insert(file.to_owned());
    out.files.push(file.to_owned());
    let full = root.join(file);
    // Through the bounded reader, which also serves shaders bundled into a binary.
    let text = epigraph_source::read_text(&full).map_err(|e| ShaderError::Io {
        path: full.clone(),
        source: std::io::Error::other(e.message),
    })?;
    let mut open: Vec<Open> = Vec::new();
    for (index, line) in text.lines().enumerate() {
        let src_line = index as u32 + 1;
        let keep = open.iter().all(|o| o.keep);
        let err =
            |c: char, message: String| ShaderError::at(file, src_line, column_of(line, c), message);
        match parse_directive(line) {
            Directive::If { name, negated } => {
                let value = state
                    .defines
                    .iter()
                    .find(|(n, _)| n == name)
                    .map(|(_, v)| *v)
                    .ok_or_else(|| err('#', unknown_define(name, state.defines)))?;
                open.push(Open {
                    line: src_line,
                    column: column_of(line, '#'),
                    keep: (value != 0.0) != negated,
                    in_else: false,
                });
            }
            Directive::Else => match open.last_mut() {
                Some(o) if !o.in_else => {
                    o.keep = !o.keep;
                    o.in_else = true;
                }
                Some(_) => return Err(err('#', "a second `#else` for one `#if`".to_owned())),
                None => return Err(err('#', "`#else` without an `#if`".to_owned())),
            },
            Directive::EndIf => {
                if open.pop().is_none() {
                    return Err(err('#', "`#endif` without an `#if`".to_owned()));
                }
            }
            _ if !keep => {}
            Directive::None => {
                out.text.push_str(line);
                out.text.push('\n');
                out.lines.push(state.next_line, file, src_line);
                state.next_line += 1;
            }
            Directive::Include(target) => {
                let target = PathBuf::from(target);
                if !state.seen.contains(&target) {
                    if !epigraph_source::file_exists(&root.join(&target)) {
                        return Err(err(
                            '"',
                            format!(
                                "included file {:?} not found under the shader root {}",
                                target.display(),
                                root.display()
                            ),
                        ));
                    }
                    paste(root, &target, state, out)?;
                }
            }
            Directive::Malformed(what) => return Err(err('#', format!("malformed {what}"))),
        }
    }
    if let Some(o) = open.last() {
        return Err(ShaderError::at(
            file,
            o.line,
            o.column,
            "`#if` without an `#endif` before the end of the file".to_owned(),
        ));
    }
    Ok(())
}

fn unknown_define(name: &str, defines: &[(String, f64)]) -> String {
    let known: Vec<&str> = defines.iter().map(|(n, _)| n.as_str()).collect();
    if known.is_empty() {
        format!("`#if {name}`: the pass defines nothing (a pass's `defines` set the names)")
    } else {
        format!(
            "`#if {name}`: the pass defines no `{name}` (it defines {})",
            known.join(", ")
        )
    }
}

enum Directive<'a> {
    None,
    Include(&'a str),
    If {
        name: &'a str,
        negated: bool,
    },
    Else,
    EndIf,
    /// What was expected.
    Malformed(&'static str),
}

fn parse_directive(line: &str) -> Directive<'_> {
    let trimmed = line.trim();
    if let Some(rest) = trimmed.strip_prefix("#include") {
        let rest = rest.trim();
        return match rest.strip_prefix('"').and_then(|r| r.strip_suffix('"')) {
            Some(path) if !path.is_empty() && !path.contains('"') => Directive::Include(path),
            _ => Directive::Malformed("include: expected `#include \"path.wgsl\"`"),
        };
    }
    if let Some(rest) = trimmed.strip_prefix("#if") {
        let rest = rest.trim();
        let (negated, name) = match rest.strip_prefix('!') {
            Some(name) => (true, name.trim()),
            None => (false, rest),
        };
        return if is_identifier(name) {
            Directive::If { name, negated }
        } else {
            Directive::Malformed("condition: expected `#if NAME` or `#if !NAME`")
        };
    }
    match trimmed {
        "#else" => Directive::Else,
        "#endif" => Directive::EndIf,
        _ if trimmed.starts_with("#else") || trimmed.starts_with("#endif") => {
            Directive::Malformed("condition: `#else` and `#endif` stand alone on their line")
        }
        _ => Directive::None,
    }
}

fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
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
        let c = compose(&root, Path::new("main_a.wgsl"), &[]).unwrap();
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
        let err = compose(&root, Path::new("main_b.wgsl"), &[]).unwrap_err();
        let text = err.to_string();
        assert!(
            text.starts_with("main_b.wgsl:2:12: included file"),
            "{text}"
        );
    }

    #[test]
    fn malformed_include_is_an_error() {
        let root = tree(&[("main_c.wgsl", "#include nope.wgsl\n")]);
        let text = compose(&root, Path::new("main_c.wgsl"), &[])
            .unwrap_err()
            .to_string();
        assert!(
            text.starts_with("main_c.wgsl:1:1: malformed include"),
            "{text}"
        );
    }

    fn defines(pairs: &[(&str, f64)]) -> Vec<(String, f64)> {
        pairs.iter().map(|(n, v)| ((*n).to_owned(), *v)).collect()
    }

    #[test]
    fn conditionals_keep_the_branch_the_defines_select_and_skip_its_includes() {
        let root = tree(&[
            (
                "main_d.wgsl",
                "// d\n#if POINT\n#include \"p.wgsl\"\n#else\n#include \"s.wgsl\"\n#endif\n\
                 #if !COLORED\nfn white() {}\n#if POINT\nfn both() {}\n#endif\n#endif\nfn end() {}\n",
            ),
            ("p.wgsl", "fn point() {}\n"),
            ("s.wgsl", "fn sun() {}\n"),
        ]);
        let point = compose(
            &root,
            Path::new("main_d.wgsl"),
            &defines(&[("COLORED", 0.0), ("POINT", 1.0)]),
        )
        .unwrap();
        assert_eq!(
            point.text,
            "// d\nfn point() {}\nfn white() {}\nfn both() {}\nfn end() {}\n"
        );
        assert_eq!(point.files.len(), 2);
        // Composed line 4 is main_d.wgsl's line 10, after the skipped lines.
        assert_eq!(point.lines.resolve(4), Some((Path::new("main_d.wgsl"), 10)));
        let sun = compose(
            &root,
            Path::new("main_d.wgsl"),
            &defines(&[("COLORED", 2.0), ("POINT", 0.0)]),
        )
        .unwrap();
        assert_eq!(sun.text, "// d\nfn sun() {}\nfn end() {}\n");
        assert_eq!(
            sun.files,
            vec![PathBuf::from("main_d.wgsl"), PathBuf::from("s.wgsl")]
        );
    }

    #[test]
    fn conditional_errors_name_file_line_and_column() {
        let root = tree(&[
            ("main_e.wgsl", "fn a() {}\n  #if LIGHT\nfn b() {}\n#endif\n"),
            ("e_open.wgsl", "#if A\n#if !A\n#endif\n"),
            ("e_else.wgsl", "#if A\n#else\n#else\n#endif\n"),
            ("e_stray.wgsl", "fn a() {}\n #endif\n"),
            ("e_bad.wgsl", "#if A B\n#endif\n"),
        ]);
        let error = |file: &str, d: &[(&str, f64)]| {
            compose(&root, Path::new(file), &defines(d))
                .unwrap_err()
                .to_string()
        };
        assert_eq!(
            error("main_e.wgsl", &[("POINT", 1.0)]),
            "main_e.wgsl:2:3: `#if LIGHT`: the pass defines no `LIGHT` (it defines POINT)"
        );
        assert!(error("main_e.wgsl", &[])
            .starts_with("main_e.wgsl:2:3: `#if LIGHT`: the pass defines nothing"));
        assert_eq!(
            error("e_open.wgsl", &[("A", 1.0)]),
            "e_open.wgsl:1:1: `#if` without an `#endif` before the end of the file"
        );
        assert_eq!(
            error("e_else.wgsl", &[("A", 1.0)]),
            "e_else.wgsl:3:1: a second `#else` for one `#if`"
        );
        assert_eq!(
            error("e_stray.wgsl", &[]),
            "e_stray.wgsl:2:2: `#endif` without an `#if`"
        );
        assert!(
            error("e_bad.wgsl", &[("A", 1.0)]).starts_with("e_bad.wgsl:1:1: malformed condition")
        );
    }
}
