//! The report's HTML pieces: sections, tables and cells with escaped text, and the number
//! formats its tables use.

use super::bench_report::BenchRow;
use std::fmt::Write;

/// `<section id=ID><h2>TITLE</h2>BODY</section>`.
pub fn section(id: &str, title: &str, body: &str) -> String {
    format!(
        "<section id=\"{id}\"><h2>{}</h2>\n{body}\n</section>\n",
        esc(title)
    )
}

/// A table: `head` is HTML text (no header row when empty), each cell a finished `<td>` or
/// plain text (right-aligned).
pub fn table(head: &[&str], rows: &[Vec<String>]) -> String {
    let mut out = String::from("<table>");
    if !head.is_empty() {
        out.push_str("<tr>");
        for h in head {
            let _ = write!(out, "<th>{h}</th>");
        }
        out.push_str("</tr>\n");
    }
    for row in rows {
        out.push_str("<tr>");
        for cell in row {
            match cell.starts_with("<td") {
                true => out.push_str(cell),
                false => {
                    let _ = write!(out, "<td>{}</td>", esc(cell));
                }
            }
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</table>");
    out
}

/// A left-aligned cell of plain text.
pub fn left(text: &str) -> String {
    format!("<td class=\"l\">{}</td>", esc(text))
}

/// A left-aligned cell of HTML.
pub fn left_html(html: &str) -> String {
    format!("<td class=\"l\">{html}</td>")
}

/// `text` with `&`, `<`, `>` and `"` escaped.
pub fn esc(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Milliseconds to three decimals, `-` for none.
pub fn ms(v: Option<f64>) -> String {
    v.map_or("-".to_owned(), |v| format!("{v:.3}"))
}

/// A ratio to three decimals, `-` for none.
pub fn times(v: Option<f64>) -> String {
    v.map_or("-".to_owned(), |v| format!("{v:.3}"))
}

/// Mebibytes to three decimals.
pub fn mib(bytes: u64) -> String {
    format!("{:.3}", bytes as f64 / f64::from(1u32 << 20))
}

/// The headings of [`labels`].
pub const LABELS: [&str; 6] = [
    "scene",
    "lights",
    "size",
    "scene path",
    "profile",
    "variant",
];

/// [`LABELS`] then `more`.
pub fn head<'a>(more: &[&'a str]) -> Vec<&'a str> {
    LABELS.iter().copied().chain(more.iter().copied()).collect()
}

/// Scene, light count, size, scene path, profile, variant as left-aligned cells.
pub fn labels(r: &BenchRow) -> Vec<String> {
    let size = format!("{}x{}", r.width, r.height);
    let lights = r.lights.to_string();
    [
        &r.scene,
        &lights,
        &size,
        &r.scene_path,
        &r.profile,
        &r.variant,
    ]
    .map(|s| left(s))
    .to_vec()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_is_escaped_and_plain_cells_right_aligned() {
        assert_eq!(esc("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
        let t = table(&["x"], &[vec![left("<s>"), "1 & 2".to_owned()]]);
        assert!(
            t.contains("<td class=\"l\">&lt;s&gt;</td><td>1 &amp; 2</td>"),
            "{t}"
        );
    }
}
