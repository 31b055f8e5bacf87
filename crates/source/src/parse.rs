//! RON parsing with positioned errors.

use crate::error::Error;
use crate::map::SourceMap;
use crate::read::read_text;
use serde::de::DeserializeOwned;
use std::path::Path;

/// RON options every graph, profile and scene file is read with: `Some(..)` may be omitted.
pub fn ron_options() -> ron::Options {
    ron::Options::default().with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
}

/// Parses RON text into `T`; a syntax or schema error becomes `file:line:column: message`.
pub fn parse_ron<T: DeserializeOwned>(file: &Path, src: &str) -> Result<T, Error> {
    ron_options().from_str(src).map_err(|e| {
        let at = e.span.start;
        Error::new(
            file,
            (to_u32(at.line), to_u32(at.col)),
            format!("RON: {}", e.code),
        )
    })
}

/// Reads (with [`read_text`]) and parses a RON file, returning the value and the positions
/// of its text.
pub fn load_ron<T: DeserializeOwned>(file: &Path) -> Result<(T, SourceMap), Error> {
    let src = read_text(file)?;
    let value = parse_ron(file, &src)?;
    Ok((value, SourceMap::build(&src)))
}

fn to_u32(n: usize) -> u32 {
    u32::try_from(n).unwrap_or(u32::MAX).max(1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::path::PathSeg;

    #[derive(serde::Deserialize, Debug)]
    #[serde(deny_unknown_fields)]
    struct Small {
        #[allow(dead_code)]
        a: u32,
        b: Option<String>,
    }

    #[test]
    fn parse_errors_carry_file_line_and_column() {
        let file = Path::new("g.ron");
        let ok: Small = parse_ron(file, "(a: 1, b: \"x\")").expect("valid");
        assert_eq!(ok.b.as_deref(), Some("x"));
        let some: Small = parse_ron(file, "(a: 1, b: Some(\"z\"))").expect("explicit Some");
        assert_eq!(some.b.as_deref(), Some("z"));
        let e = parse_ron::<Small>(file, "(\n  a: 1,\n  c: 2)").expect_err("unknown field");
        assert_eq!((e.location.line, e.location.column), (3, 3));
        assert!(e.to_string().starts_with("g.ron:3:3: RON: "), "{e}");
        assert!(e.message.contains("`c`"), "{}", e.message);
        let e = parse_ron::<Small>(file, "(a: 1,\n b: \"x)").expect_err("open string");
        assert_eq!(e.location.line, 2);
    }

    #[test]
    fn loading_returns_the_value_and_its_positions() {
        let path = std::env::temp_dir().join(format!("epigraph-load-{}.ron", std::process::id()));
        std::fs::write(&path, "(\n  a: 7,\n  b: \"w\",\n)").expect("write");
        let (value, map) = load_ron::<Small>(&path).expect("load");
        std::fs::remove_file(&path).expect("remove");
        assert_eq!(value.b.as_deref(), Some("w"));
        assert_eq!(map.locate(&[PathSeg::field("b")]), Some((3, 6)));
        let e = load_ron::<Small>(Path::new("/nonexistent/graph.ron")).expect_err("missing");
        assert_eq!((e.location.line, e.location.column), (1, 1));
        assert!(e.message.starts_with("cannot read the file"), "{e}");
    }
}
