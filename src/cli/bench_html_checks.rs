//! The report's checked sections: memory per profile and size against the suite's budgets
//! and per run against the plan's own figures, the stability cases against their bounds, and every run's image with its
//! error map next to the scene's ground truth.

use super::bench_html::ReportInput;
use super::bench_html_table::{esc, head, labels, left, mib, section, table};
use super::bench_images::{png_data_uri, shown_width, ERROR_FULL_SCALE};
use super::bench_report::BenchRow;
use super::bench_stability::CaseLine;
use super::bench_suite::{Budget, StabilitySpec};
use super::bench_suite_run::truth_image;
use epigraph_frame::Variant;
use std::fmt::Write;

/// A check's cell: `pass` or `fail` with the class the tests and the eye look for.
fn verdict(ok: bool) -> String {
    match ok {
        true => "<td class=\"pass\">pass</td>".to_owned(),
        false => "<td class=\"fail\">fail</td>".to_owned(),
    }
}

/// The budget that applies to a row: its profile's at the smallest size that holds it.
fn budget_of<'a>(row: &BenchRow, budgets: &'a [Budget]) -> Option<&'a Budget> {
    budget_at(budgets, &row.profile, [row.width, row.height])
}

/// The budget of `profile` at the smallest size no narrower and no lower than `size`.
fn budget_at<'a>(budgets: &'a [Budget], profile: &str, [w, h]: [u32; 2]) -> Option<&'a Budget> {
    budgets
        .iter()
        .filter(|b| b.profile == profile && w <= b.size[0] && h <= b.size[1])
        .min_by_key(|b| u64::from(b.size[0]) * u64::from(b.size[1]))
}

/// Whether a row's memory holds: the executor allocated what the plan says, aliasing never
/// holds less than what is alive at once, and the technique fits its budget if it has one.
pub fn memory_checks(row: &BenchRow, budgets: &[Budget]) -> [bool; 3] {
    let m = &row.memory;
    let budget = budget_of(row, budgets);
    [
        row.bytes == m.allocated_bytes,
        m.peak_live_bytes <= m.allocated_bytes,
        budget.is_none_or(|b| m.technique_bytes as f64 <= b.mib * f64::from(1u32 << 20)),
    ]
}

/// One row per run: the technique's memory (the slides' rule) with and without aliasing, the
/// plan's requested, allocated and peak-live bytes, what the executor allocated, the budget
/// and the checks.
pub fn memory_section(rows: &[BenchRow], budgets: &[Budget]) -> String {
    let head = head(&[
        "technique MiB",
        "aliased MiB",
        "plan requested MiB",
        "plan allocated MiB",
        "peak live MiB",
        "executor MiB",
        "budget MiB",
        "executor = plan",
        "peak &le; allocated",
        "within budget",
    ]);
    let body: Vec<Vec<String>> = rows
        .iter()
        .map(|r| {
            let m = &r.memory;
            let budget = budget_of(r, budgets);
            let mut cells = labels(r);
            cells.extend([
                mib(m.technique_bytes),
                mib(m.technique_aliased_bytes),
                mib(m.requested_bytes),
                mib(m.allocated_bytes),
                mib(m.peak_live_bytes),
                mib(r.bytes),
                budget.map_or("-".to_owned(), |b| format!("{}", b.mib)),
            ]);
            cells.extend(memory_checks(r, budgets).map(verdict));
            cells
        })
        .collect();
    let mut note = String::from(
        "<p>Technique memory counts the technique's own resources as the GDC 2013 slides do \
         (no back buffer, depth, shadow map, light colour or camera z; \
         <code>epigraph plan --memory-table</code>). The executor must allocate exactly the \
         plan's figure, and the aliased allocation must hold the most bytes alive at once.",
    );
    match budgets.is_empty() {
        true => note.push_str(" The suite declares no budgets."),
        false => {
            note.push_str(" Budgets (technique MiB, at the size given and every smaller one):");
            for b in budgets {
                let _ = write!(
                    note,
                    " {} {} MiB at {}x{}{};",
                    esc(&b.profile),
                    b.mib,
                    b.size[0],
                    b.size[1],
                    match b.note.is_empty() {
                        true => String::new(),
                        false => format!(" ({})", esc(&b.note)),
                    }
                );
            }
        }
    }
    note.push_str("</p>");
    let summary = budget_table(rows, budgets);
    let per_run = table(&head, &body);
    section(
        "memory",
        "Memory",
        &format!("{note}{summary}<p>Every run:</p>{per_run}"),
    )
}

/// Per profile, size and variant (brute force left out): the most technique memory over the
/// suite's scenes and scene paths, the budget and whether it holds.
fn budget_table(rows: &[BenchRow], budgets: &[Budget]) -> String {
    let technique = |r: &&BenchRow| Variant::by_name(&r.variant).is_ok_and(|v| !v.brute_force);
    let mut keys: Vec<(&str, u32, u32, &str)> = Vec::new();
    for r in rows.iter().filter(technique) {
        let key = (r.profile.as_str(), r.width, r.height, r.variant.as_str());
        if !keys.contains(&key) {
            keys.push(key);
        }
    }
    let body: Vec<Vec<String>> = keys
        .into_iter()
        .map(|(profile, w, h, variant)| {
            let of = rows.iter().filter(|r| {
                (r.profile.as_str(), r.width, r.height, r.variant.as_str())
                    == (profile, w, h, variant)
            });
            let most = of
                .clone()
                .map(|r| r.memory.technique_bytes)
                .max()
                .unwrap_or(0);
            let aliased = of
                .map(|r| r.memory.technique_aliased_bytes)
                .max()
                .unwrap_or(0);
            let budget = budget_at(budgets, profile, [w, h]);
            let within = budget.map(|b| most as f64 <= b.mib * f64::from(1u32 << 20));
            vec![
                left(profile),
                left(&format!("{w}x{h}")),
                left(variant),
                mib(most),
                mib(aliased),
                budget.map_or("-".to_owned(), |b| format!("{}", b.mib)),
                within.map_or("no budget".to_owned(), verdict),
            ]
        })
        .collect();
    let head = [
        "profile",
        "size",
        "variant",
        "technique MiB",
        "aliased MiB",
        "budget MiB",
        "within budget",
    ];
    format!(
        "<p>Per profile and size, the most over the scenes:</p>{}",
        table(&head, &body)
    )
}

/// One line per variant and case, or a note that the suite runs none.
pub fn stability_section(spec: Option<&StabilitySpec>, lines: &[CaseLine]) -> String {
    let Some(spec) = spec else {
        return section(
            "stability",
            "Stability",
            "<p>The suite runs no stability cases.</p>",
        );
    };
    let head = [
        "variant",
        "case",
        "item",
        "scene",
        "positions",
        "max error",
        "max moved",
        "bound",
        "max temporal",
        "bound",
        "broken pixels",
        "pass",
    ];
    let body: Vec<Vec<String>> = lines
        .iter()
        .map(|l| {
            vec![
                left(&l.variant),
                left(&l.case),
                l.item.to_string(),
                left(&l.scene),
                l.positions.to_string(),
                format!("{:.4}", l.max_error),
                format!("{:.4}", l.max_moved_error),
                format!("{}", l.error_bound),
                format!("{:.3}", l.max_temporal),
                format!("{}", l.temporal_bound),
                l.broken_pixels.to_string(),
                verdict(l.pass),
            ]
        })
        .collect();
    let note = format!(
        "<p>The failure cases of docs/technique.md section 7 (docs/stability.md) at {}x{}, \
         {} positions each, profile {}: inscattering error over the brute force's peak at \
         each position and after a small move, and the frame-to-frame change over the brute \
         force's.</p>",
        spec.size[0],
        spec.size[1],
        spec.positions,
        esc(&spec.profile)
    );
    section(
        "stability",
        "Stability",
        &format!("{note}{}", table(&head, &body)),
    )
}

/// Per size and scene the ground truth, then every run's image and error map.
pub fn images_section(input: &ReportInput) -> Result<String, String> {
    let mut body = format!(
        "<p>Thumbnails of the linear radiance (Reinhard-tone-mapped) and, per pixel, the \
         largest tone-mapped channel difference to the ground truth (black none, red, \
         yellow, white at {ERROR_FULL_SCALE} or more; the largest of each block where the \
         thumbnail is smaller than the frame).</p>"
    );
    let runs: Vec<_> = input.runs.iter().zip(input.rows).collect();
    let key = |r: &BenchRow| (r.scene.clone(), r.lights, r.width, r.height);
    let mut scenes = Vec::new();
    for (_, row) in &runs {
        if !scenes.contains(&key(row)) {
            scenes.push(key(row));
        }
    }
    let axis = !input.suite.light_counts.is_empty();
    for k in scenes {
        let (scene, lights, w, h) = &k;
        let count = match axis {
            true if *lights == 1 => " with 1 light".to_owned(),
            true => format!(" with {lights} lights"),
            false => String::new(),
        };
        let _ = write!(body, "<h3>{}{count} at {w}x{h}</h3>", esc(scene));
        let width = shown_width(*w);
        let of: Vec<_> = runs.iter().filter(|(_, r)| key(r) == k).collect();
        let mut truths: Vec<(String, &str)> = Vec::new();
        for (run, _) in &of {
            let truth = (truth_image(run, input.suite), run.variant.reference().name);
            if !truths.contains(&truth) {
                truths.push(truth);
            }
        }
        for (truth, reference) in truths {
            let uri = png_data_uri(&input.store.file(&truth))?;
            body.push_str(&figure(&format!("ground truth ({reference})"), &uri, width));
        }
        body.push_str("<br>");
        for (run, row) in of {
            let label = format!("{} {} {}", row.scene_path, row.profile, row.variant);
            let image = png_data_uri(&input.store.file(&format!("{}.png", run.id)))?;
            let error = png_data_uri(&input.store.file(&format!("{}.error.png", run.id)))?;
            body.push_str(&figure(&label, &image, width));
            body.push_str(&figure(&format!("{label}: error"), &error, width));
        }
    }
    Ok(section("images", "Images and error maps", &body))
}

fn figure(caption: &str, uri: &str, width: u32) -> String {
    format!(
        "<figure><img alt=\"{0}\" width=\"{width}\" src=\"{uri}\"><figcaption>{0}</figcaption></figure>",
        esc(caption)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_smallest_budget_that_holds_the_size_applies() {
        let budget = |size: [u32; 2], mib: f64| Budget {
            profile: "p".to_owned(),
            size,
            mib,
            note: String::new(),
        };
        let budgets = [budget([2560, 1600], 88.0), budget([1280, 720], 20.0)];
        let fits = |size| budget_at(&budgets, "p", size).map(|b| b.mib);
        assert_eq!(fits([64, 36]), Some(20.0));
        assert_eq!(fits([1280, 720]), Some(20.0));
        // Wider than 1280 but lower than 720: only the larger budget holds it.
        assert_eq!(fits([1920, 700]), Some(88.0));
        assert_eq!(fits([4096, 2160]), None);
        assert!(budget_at(&budgets, "q", [64, 36]).is_none());
    }
}
