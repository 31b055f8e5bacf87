//! The overlay's font: a system TrueType font (egui's bundled fonts are not built in), found
//! the way the bench charts find theirs.

/// Where a TrueType font is looked for, after `EPIGRAPH_FONT`.
const FONT_FILES: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
];

/// Makes the first font found egui's proportional and monospace font; an error saying what
/// to install when there is none (the overlay's text would be boxes).
pub fn install_font(ctx: &egui::Context) -> Result<(), String> {
    let candidates = std::env::var("EPIGRAPH_FONT")
        .into_iter()
        .chain(FONT_FILES.iter().map(|s| s.to_string()));
    for path in candidates {
        let Ok(bytes) = std::fs::read(&path) else {
            continue;
        };
        let mut fonts = egui::FontDefinitions::empty();
        fonts.font_data.insert(
            "system".to_owned(),
            std::sync::Arc::new(egui::FontData::from_owned(bytes)),
        );
        for family in [egui::FontFamily::Proportional, egui::FontFamily::Monospace] {
            fonts.families.insert(family, vec!["system".to_owned()]);
        }
        ctx.set_fonts(fonts);
        return Ok(());
    }
    Err(format!(
        "the overlay needs a TrueType font: install fonts-dejavu-core or set EPIGRAPH_FONT \
         (looked in {})",
        FONT_FILES.join(", ")
    ))
}
