//! What a name and a number are in expression text, shared by the parser ([`crate::expr`])
//! and the loader's rewriting of names (a repeat's index bound to its value, a repeated
//! subgraph's local parameters given its prefix), so that both read a text alike.

use std::ops::Range;

/// Whether `c` starts a parameter or function name.
pub(crate) fn starts_name(c: char) -> bool {
    c.is_alphabetic() || c == '_'
}

/// Whether `c` continues a name when `next` follows it. Names hold dots (`screen.w`), and a
/// `/` between two names joins them: that is how a repeated subgraph's local parameters are
/// named (`light_3/point_light`); `a / b` and `a/2` divide.
pub(crate) fn continues_name(c: char, next: Option<char>) -> bool {
    c.is_alphanumeric() || c == '_' || c == '.' || (c == '/' && next.is_some_and(starts_name))
}

/// Whether `c` continues a number whose text so far is `so_far` (digits, `.`, `_`, an
/// exponent and its sign).
pub(crate) fn continues_number(c: char, so_far: &str) -> bool {
    let sign = matches!(c, '+' | '-') && so_far.ends_with(['e', 'E']);
    c.is_ascii_digit() || c == '.' || c == '_' || matches!(c, 'e' | 'E') || sign
}

/// The byte ranges of the parameter names in `text`: not numbers (`1e5`), function names
/// (a name before `(`) or `true` and `false`.
fn param_spans(text: &str) -> Vec<Range<usize>> {
    let chars: Vec<(usize, char)> = text.char_indices().collect();
    let byte = |i: usize| chars.get(i).map_or(text.len(), |&(b, _)| b);
    let mut spans = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i].1;
        let start = i;
        if c.is_ascii_digit() || c == '.' {
            while i < chars.len() && continues_number(chars[i].1, &text[byte(start)..byte(i)]) {
                i += 1;
            }
        } else if starts_name(c) {
            while i < chars.len() && continues_name(chars[i].1, chars.get(i + 1).map(|p| p.1)) {
                i += 1;
            }
            let name = &text[byte(start)..byte(i)];
            let call = text[byte(i)..].trim_start().starts_with('(');
            if !call && name != "true" && name != "false" {
                spans.push(byte(start)..byte(i));
            }
        } else {
            i += 1;
        }
    }
    spans
}

/// `text` with each parameter name that `replace` gives a replacement for replaced by it.
pub(crate) fn rename(text: &str, replace: impl Fn(&str) -> Option<String>) -> String {
    let mut out = String::with_capacity(text.len());
    let mut done = 0;
    for span in param_spans(text) {
        if let Some(new) = replace(&text[span.clone()]) {
            out.push_str(&text[done..span.start]);
            out.push_str(&new);
            done = span.end;
        }
    }
    out.push_str(&text[done..]);
    out
}

/// The parameter names `text` refers to, in the order written.
pub(crate) fn referenced(text: &str) -> impl Iterator<Item = &str> {
    param_spans(text).into_iter().map(move |span| &text[span])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_read_as_the_parser_reads_them() {
        let names: Vec<&str> =
            referenced("max(screen.w, 1e5 * e) + light_3/point_light / 2").collect();
        assert_eq!(names, ["screen.w", "e", "light_3/point_light"]);
        // A slash before a digit, a space or a parenthesis divides.
        let names: Vec<&str> = referenced("a/2 + a / b + a/(b) + true").collect();
        assert_eq!(names, ["a", "a", "b", "a", "b"]);
        assert_eq!(
            rename("!flag && flag.x + f(flag)", |n| (n == "flag")
                .then(|| "s/flag".into())),
            "!s/flag && flag.x + f(s/flag)"
        );
    }
}
