//! Helpers shared by the graph tests.
#![allow(dead_code)]

/// 1-based line and column of the first occurrence of `needle` in `src`.
pub fn pos(src: &str, needle: &str) -> (u32, u32) {
    let byte = src
        .find(needle)
        .unwrap_or_else(|| panic!("`{needle}` not in source"));
    let before = &src[..byte];
    let line = before.matches('\n').count() as u32 + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) as u32 + 1;
    (line, column)
}
