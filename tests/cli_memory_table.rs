//! `epigraph plan --memory-table`: one row per profile with the technique's bytes.

use std::process::{Command, Output};

fn epigraph(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_epigraph"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs")
}

/// The cells of the row that starts with `profile`.
fn row(stdout: &str, profile: &str) -> Vec<String> {
    stdout
        .lines()
        .find(|l| l.split_whitespace().next() == Some(profile))
        .unwrap_or_else(|| panic!("no row `{profile}` in\n{stdout}"))
        .split_whitespace()
        .map(str::to_owned)
        .collect()
}

#[test]
fn one_row_per_profile_with_totals_and_aliasing() {
    let out = epigraph(&["plan", "graphs/epipolar.ron", "--memory-table"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    // Every profile of the file, sorted; the froxel and march ones set no parameter of
    // epipolar.ron, so their rows are its defaults.
    let profiles = [
        "balanced",
        "froxel_16x64",
        "froxel_32x32",
        "froxel_8x128",
        "gdc2013_high",
        "high_performance",
        "high_quality",
        "lavapipe",
        "low",
        "march_16",
        "march_256",
        "march_64",
        "outdoor_balanced",
        "outdoor_hd_balanced",
        "outdoor_hd_high_performance",
        "outdoor_hd_high_quality",
        "outdoor_high_performance",
        "outdoor_high_quality",
    ];
    // A title, a header and one row per profile.
    assert_eq!(stdout.lines().count(), 2 + profiles.len(), "{stdout}");
    // gdc2013_high: 36 B per sample x 1024^2, the 32 MiB min/max pair, the 4 MiB table, the
    // 2560 x 1600 x 4 fix-up list, 2 x 1024 x 16 per-slice bytes and 40 B of arguments.
    let gdc = row(&stdout, "gdc2013_high");
    let total = 36 * (1 << 20) + (32 << 20) + (4 << 20) + 2560 * 1600 * 4 + 2 * 1024 * 16 + 40;
    assert_eq!(gdc[1], "2560x1600");
    let n = gdc.len();
    assert_eq!(gdc[n - 3], total.to_string());
    // Aliased: the fix-up phase reuses the march list's arena bytes (4 MiB + 40 B of
    // arguments become one 512-byte block pair).
    let aliased = total - 4 * (1 << 20) - 40 + 512;
    assert_eq!(gdc[n - 1], aliased.to_string());
    // The header names the counted resources, and camera z is not among them.
    let header = stdout.lines().nth(1).expect("header");
    assert!(
        header.contains("min_max_tree_a") && header.contains("fixup_list"),
        "{header}"
    );
    assert!(
        !header.contains("camera_z") && !header.contains("scattered"),
        "{header}"
    );
}

#[test]
fn profile_and_size_select_one_row() {
    let args = [
        "plan",
        "graphs/epipolar.ron",
        "--profile",
        "low",
        "--size",
        "1280x720",
        "--memory-table",
    ];
    let out = epigraph(&args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(stdout.lines().count(), 3, "{stdout}");
    let low = row(&stdout, "low");
    let n = low.len();
    assert_eq!(low[n - 4], "5.332", "{stdout}");
    let bad = epigraph(&[
        "plan",
        "graphs/epipolar.ron",
        "--profile",
        "ultra",
        "--memory-table",
    ]);
    assert_eq!(bad.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&bad.stderr);
    assert!(stderr.contains("no profile `ultra`"), "{stderr}");
}

#[test]
fn each_method_reports_only_its_own_resources() {
    let table = |variant: &str, profile: &str| {
        let out = epigraph(&[
            "plan",
            "graphs/frame.ron",
            "--variant",
            variant,
            "--profile",
            profile,
            "--size",
            "1280x720",
            "--memory-table",
        ]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8_lossy(&out.stdout).into_owned()
    };
    // 80 x 45 cells x 64 slices x 8 bytes per volume (the 1280 x 720 output is scene data,
    // as the epipolar one is); no point-light table: the grid evaluates the falloff in closed
    // form.
    let froxel = table("froxel", "froxel_16x64");
    let cells = row(&froxel, "froxel_16x64");
    let n = cells.len();
    let volume = 80 * 45 * 64 * 8;
    assert_eq!(cells[n - 3], (2 * volume).to_string(), "{froxel}");
    let header = froxel.lines().nth(1).expect("header");
    assert!(
        header.contains("froxel/froxel_density") && !header.contains("point_light_table"),
        "{header}"
    );
    assert!(
        !header.contains("scatter/") && !header.contains("march"),
        "{header}"
    );
    // Reprojected: the blend and the history volume besides; the history lives the whole
    // frame, the blend only from the reprojection to the history copy, so aliasing saves one
    // volume (the integrated grid takes the density's slot after the blend has read it).
    let temporal = table("froxel_temporal", "froxel_16x64");
    let cells = row(&temporal, "froxel_16x64");
    let n = cells.len();
    assert_eq!(cells[n - 3], (4 * volume).to_string(), "{temporal}");
    assert_eq!(cells[n - 1], (3 * volume).to_string(), "{temporal}");
    // Half resolution: 640 x 360 rgba32float texels (the output is scene data).
    let march = table("march_half", "march_64");
    let cells = row(&march, "march_64");
    let n = cells.len();
    assert_eq!(cells[n - 3], (640 * 360 * 16).to_string(), "{march}");
}
