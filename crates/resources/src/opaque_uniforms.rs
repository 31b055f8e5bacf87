//! Uniform blocks of vertex and fragment stages on lavapipe: uniform buffers read through an
//! index that is always zero, but that no pass before LLVM can prove so.
//!
//! Lavapipe inlines the uniform values that steer a branch and compiles the pipeline again on
//! every bind (Mesa 22), keeping each copy; it inlines only loads at a constant offset. Bound
//! as storage instead, a fragment stage pays a read per lane for every word (llvmpipe cannot
//! assume the first lane is active there). So each block is declared `array<Block, 1>` and
//! read at `[epigraph_opaque_zero]`, a private each entry point sets first to
//! `((v * v) & 3) == 2` for a word `v` of a block it reads: a square is 0 or 1 modulo 4, so
//! the index is 0 whatever `v` holds, which NIR's algebra does not know.

use naga::{Module, ShaderStage, TypeInner};

/// The private the entry points set to zero.
const OPAQUE: &str = "epigraph_opaque_zero";

/// The composed source `text` of `module` (described by `info`) with the uniform globals
/// `names` read through the opaque index, set at the top of the entry points `entries`;
/// `None` where that cannot be done safely (a function, argument or local of a block's
/// name, a block without a named type or a 32-bit first word, an entry point of none of
/// them) or the result does not validate against `capabilities`. The text comes with its
/// parsed module, which wgpu takes as is (no second parse).
pub(crate) fn opaque_uniform_reads(
    text: &str,
    module: &Module,
    info: &naga::valid::ModuleInfo,
    entries: &[(ShaderStage, &str)],
    names: &[String],
    capabilities: naga::valid::Capabilities,
) -> Option<(String, Module)> {
    if names.is_empty() || text.contains(OPAQUE) || shadowed(module, names) {
        return None;
    }
    let mut blocks = Vec::new();
    for name in names {
        let (handle, var) = module
            .global_variables
            .iter()
            .find(|(_, v)| v.name.as_deref() == Some(name.as_str()))?;
        let type_name = module.types[var.ty].name.clone()?;
        blocks.push((
            handle,
            name.as_str(),
            type_name,
            first_word(module, var.ty)?,
        ));
    }
    let ids = identifiers(text);
    let mut edits = identifier_edits(text, &ids, &blocks)?;
    for &(stage, entry) in entries {
        let index = module
            .entry_points
            .iter()
            .position(|e| e.name == entry && e.stage == stage)?;
        let uses = &info.get_entry_point(index);
        // An entry point reading none of the blocks never indexes them.
        let Some((_, name, _, word)) = blocks.iter().find(|b| !uses[b.0].is_empty()) else {
            continue;
        };
        let v = format!("bitcast<u32>({name}[0]{word})");
        let set = format!("\n    {OPAQUE} = u32((({v} * {v}) & 3u) == 2u);");
        edits.push((body_start(text, &ids, entry)?, 0, set));
    }
    edits.sort_by_key(|e| e.0);
    let mut out = String::with_capacity(text.len() + 256);
    let mut at = 0;
    for (start, len, insert) in edits {
        out.push_str(&text[at..start]);
        out.push_str(&insert);
        at = start + len;
    }
    out.push_str(&text[at..]);
    out.push_str(&format!("\nvar<private> {OPAQUE}: u32;\n"));
    let parsed = naga::front::wgsl::parse_str(&out).ok()?;
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), capabilities)
        .validate(&parsed)
        .ok()?;
    Some((out, parsed))
}

/// Whether a function, argument, local or named expression bears a block's name (the text
/// rewrite would index it).
fn shadowed(module: &Module, names: &[String]) -> bool {
    let taken = |n: Option<&String>| n.is_some_and(|n| names.contains(n));
    let functions = module
        .functions
        .iter()
        .map(|(_, f)| f)
        .chain(module.entry_points.iter().map(|e| &e.function));
    for f in functions {
        if taken(f.name.as_ref())
            || f.arguments.iter().any(|a| taken(a.name.as_ref()))
            || f.local_variables
                .iter()
                .any(|(_, l)| taken(l.name.as_ref()))
            || f.named_expressions.values().any(|n| taken(Some(n)))
        {
            return true;
        }
    }
    false
}

/// The access path of a type's first 32-bit word (".view[0].x" of a struct whose first
/// member is a matrix).
fn first_word(module: &Module, ty: naga::Handle<naga::Type>) -> Option<String> {
    match &module.types[ty].inner {
        TypeInner::Scalar(s) if s.width == 4 => Some(String::new()),
        TypeInner::Vector { scalar, .. } if scalar.width == 4 => Some(".x".into()),
        TypeInner::Matrix { scalar, .. } if scalar.width == 4 => Some("[0].x".into()),
        TypeInner::Array { base, .. } => Some(format!("[0]{}", first_word(module, *base)?)),
        TypeInner::Struct { members, .. } => {
            let first = members.first()?;
            Some(format!(
                ".{}{}",
                first.name.as_ref()?,
                first_word(module, first.ty)?
            ))
        }
        _ => None,
    }
}

type Block<'a> = (naga::Handle<naga::GlobalVariable>, &'a str, String, String);

/// Edits (start, length replaced, text inserted) that declare each block as a one-element
/// array and index every read of it; `None` where a block's name is called as a function.
fn identifier_edits(
    text: &str,
    ids: &[(usize, usize)],
    blocks: &[Block],
) -> Option<Vec<(usize, usize, String)>> {
    let mut edits = Vec::new();
    for &(start, end) in ids {
        let word = &text[start..end];
        let Some((_, _, type_name, _)) = blocks.iter().find(|b| b.1 == word) else {
            continue;
        };
        let before = text[..start].trim_end();
        let after = text[end..].trim_start();
        if before.ends_with('.') {
            continue;
        }
        if after.starts_with('(') {
            return None;
        }
        if let Some(rest) = after.strip_prefix(':') {
            // The block's declaration takes the array type; other `name:` are members.
            if before.ends_with("uniform>") {
                let ty_at = text.len() - rest.trim_start().len();
                if !text[ty_at..].starts_with(type_name.as_str()) {
                    return None;
                }
                edits.push((ty_at, type_name.len(), format!("array<{type_name}, 1>")));
            }
            continue;
        }
        edits.push((end, 0, format!("[{OPAQUE}]")));
    }
    Some(edits)
}

/// Byte ranges of the identifiers of `text`, comments skipped.
fn identifiers(text: &str) -> Vec<(usize, usize)> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i..].starts_with(b"//") {
            while i < bytes.len() && bytes[i] != b'\n' {
                i += 1;
            }
        } else if bytes[i..].starts_with(b"/*") {
            let mut depth = 0;
            while i < bytes.len() {
                if bytes[i..].starts_with(b"/*") {
                    depth += 1;
                    i += 2;
                } else if bytes[i..].starts_with(b"*/") {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else if bytes[i].is_ascii_alphabetic() || bytes[i] == b'_' {
            let start = i;
            while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                i += 1;
            }
            out.push((start, i));
        } else if bytes[i].is_ascii_digit() {
            // A number's suffix (1u, 2.0f) is no identifier.
            while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'.') {
                i += 1;
            }
        } else {
            i += 1;
        }
    }
    out
}

/// Byte just inside the opening brace of function `name`'s body (`ids`: the identifiers of
/// `text`).
fn body_start(text: &str, ids: &[(usize, usize)], name: &str) -> Option<usize> {
    let at = ids
        .windows(2)
        .find(|w| &text[w[0].0..w[0].1] == "fn" && &text[w[1].0..w[1].1] == name)?[1]
        .1;
    let bytes = text.as_bytes();
    let mut depth = 0i32;
    let mut i = at;
    while i < bytes.len() {
        match bytes[i] {
            b'(' => depth += 1,
            b')' => depth -= 1,
            b'{' if depth == 0 => return Some(i + 1),
            _ => {}
        }
        i += 1;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    const SOURCE: &str = "struct Steer { count: u32, scale: f32, pad: vec2<f32> }
struct Other { steer: vec4<f32> }
@group(0) @binding(0) var<uniform> steer: Steer;
// steer.count in a comment
fn term(i: u32) -> f32 {
    if steer.count > i { return steer.scale; }
    return 1.0;
}
@fragment
fn main(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {
    let o = Other(vec4(1.0));
    return vec4(term(1u) + o.steer.x, 0.0, 0.0, 1.0);
}
";

    fn rewrite(source: &str) -> Option<String> {
        let module = naga::front::wgsl::parse_str(source).unwrap();
        let info = naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::all(),
        )
        .validate(&module)
        .unwrap();
        opaque_uniform_reads(
            source,
            &module,
            &info,
            &[(ShaderStage::Fragment, "main")],
            &["steer".to_owned()],
            naga::valid::Capabilities::all(),
        )
        .map(|(text, _)| text)
    }

    #[test]
    fn reads_go_through_the_index_set_at_the_entry() {
        let out = rewrite(SOURCE).expect("rewritten");
        assert!(
            out.contains("var<uniform> steer: array<Steer, 1>;"),
            "{out}"
        );
        assert!(
            out.contains("if steer[epigraph_opaque_zero].count > i"),
            "{out}"
        );
        assert!(
            out.contains("return steer[epigraph_opaque_zero].scale;"),
            "{out}"
        );
        // Members and comments of the same name are left alone.
        assert!(out.contains("o.steer.x") && out.contains("struct Other { steer: vec4<f32> }"));
        assert!(out.contains("// steer.count in a comment"));
        let set = "epigraph_opaque_zero = u32(((bitcast<u32>(steer[0].count) * \
                   bitcast<u32>(steer[0].count)) & 3u) == 2u);";
        assert!(out.contains(set), "{out}");
        assert!(out.ends_with("var<private> epigraph_opaque_zero: u32;\n"));
    }

    #[test]
    fn a_local_of_the_blocks_name_leaves_the_text_alone() {
        let local = SOURCE.replace("let o = Other", "let steer = 2.0;\n    let o = Other");
        assert_eq!(rewrite(&local), None);
    }
}
