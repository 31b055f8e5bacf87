//! The light-count axis of `epigraph bench` (`--light-counts 1,2,4,8`, a suite's
//! `light_counts`): every scene once per count N with its first N lights, each (scene, N) its
//! own scene for the runs, the references and the ground truth; and the rows of one scene,
//! size, scene path, profile and variant gathered by light count for the table, the chart and
//! the report.

use super::bench_charts::frame_time;
use super::bench_measure::Clock;
use super::bench_report::{BenchEnv, BenchRow};
use super::bench_suite::SizeGroup;
use super::bench_suite_file::Checker;
use super::console::Out;
use epigraph_graph::source::PathSeg;
use epigraph_scene::Scene;

/// `scene` with its first `count` lights (at least the first, at most all of them).
pub fn first_lights(scene: &Scene, count: usize) -> Scene {
    let mut scene = scene.clone();
    scene.more_lights.truncate(count.saturating_sub(1));
    scene
}

/// Why scene `name` cannot be run with its first `count` (at least 1) lights, if it cannot.
pub fn count_problem(name: &str, scene: &Scene, count: usize) -> Option<String> {
    let has = scene.light_count();
    (count > has).then(|| {
        let plural = if has == 1 { "" } else { "s" };
        format!("scene `{name}` has {has} light{plural}, fewer than {count}")
    })
}

/// Every scene once per count of `--light-counts`, with its first N lights, in the order
/// given (the scenes as they are without counts); a count twice, or above a scene's light
/// count, is an error naming the scene and its count.
pub fn with_light_counts(
    scenes: Vec<(String, Scene)>,
    counts: &[usize],
) -> Result<Vec<(String, Scene)>, String> {
    if counts.is_empty() {
        return Ok(scenes);
    }
    let mut errors = Vec::new();
    for (i, &n) in counts.iter().enumerate() {
        if n == 0 {
            errors.push("--light-counts 0: a light count must be at least 1".to_owned());
        }
        if counts[..i].contains(&n) {
            errors.push(format!("--light-counts {n}: listed twice"));
        }
        for (name, scene) in &scenes {
            errors
                .extend(count_problem(name, scene, n).map(|p| format!("--light-counts {n}: {p}")));
        }
    }
    if !errors.is_empty() {
        return Err(errors.join("\n"));
    }
    Ok(scenes
        .iter()
        .flat_map(|(name, scene)| {
            counts
                .iter()
                .map(move |&n| (name.clone(), first_lights(scene, n)))
        })
        .collect())
}

/// A suite's `light_counts`: each at least 1, listed once and within every scene's light
/// count, each problem at its entry.
pub fn check_light_counts(check: &mut Checker, counts: &[usize], scenes: &[(String, Scene)]) {
    for (i, &n) in counts.iter().enumerate() {
        let at = [PathSeg::field("light_counts"), PathSeg::Index(i)];
        check.at_least(&at, n, 1);
        if counts[..i].contains(&n) {
            check.at(&at, &format!("`{n}` is listed twice"));
        }
        let problems = scenes
            .iter()
            .filter_map(|(name, s)| count_problem(name, s, n));
        for problem in problems.collect::<Vec<_>>() {
            check.at(&at, &format!("`{n}`: {problem}"));
        }
    }
}

/// A suite's scenes once per light count (checked), every group's scene indices moved to
/// the copies of its scenes, so each (scene, count) runs as a scene of its own.
pub fn expand_suite_scenes(
    scenes: &mut Vec<(String, Scene)>,
    groups: &mut [SizeGroup],
    counts: &[usize],
) {
    if counts.is_empty() {
        return;
    }
    let per = counts.len();
    *scenes = scenes
        .iter()
        .flat_map(|(name, scene)| {
            counts
                .iter()
                .map(|&n| (name.clone(), first_lights(scene, n)))
        })
        .collect();
    for group in groups {
        group.scenes = group
            .scenes
            .iter()
            .flat_map(|&s| (s * per)..(s * per + per))
            .collect();
    }
}

/// `name`, or `name-Nlights` where the bench has a light-count axis: run ids and file names
/// unique per (scene, count).
pub fn scene_tag(name: &str, scene: &Scene, axis: bool) -> String {
    match axis {
        true => format!("{name}-{}lights", scene.light_count()),
        false => name.to_owned(),
    }
}

/// The rows of one scene, size, scene path, profile and variant, by increasing light count.
pub struct Series<'a> {
    /// Scene name.
    pub scene: &'a str,
    /// Width and height.
    pub size: [u32; 2],
    /// `raster` or `raycast`.
    pub path: &'a str,
    /// Profile label.
    pub profile: &'a str,
    /// Variant name.
    pub variant: &'a str,
    /// Its rows, fewest lights first.
    pub rows: Vec<&'a BenchRow>,
}

impl Series<'_> {
    /// `variant / profile`, the series' name in a chart's legend.
    pub fn label(&self) -> String {
        format!("{} / {}", self.variant, self.profile)
    }
}

/// The rows gathered into series, in the order their first rows come.
pub fn series(rows: &[BenchRow]) -> Vec<Series<'_>> {
    let mut out: Vec<Series> = Vec::new();
    for r in rows {
        let key = (
            r.scene.as_str(),
            [r.width, r.height],
            r.scene_path.as_str(),
            r.profile.as_str(),
            r.variant.as_str(),
        );
        match out
            .iter_mut()
            .find(|s| (s.scene, s.size, s.path, s.profile, s.variant) == key)
        {
            Some(s) => s.rows.push(r),
            None => out.push(Series {
                scene: key.0,
                size: key.1,
                path: key.2,
                profile: key.3,
                variant: key.4,
                rows: vec![r],
            }),
        }
    }
    for s in &mut out {
        s.rows.sort_by_key(|r| r.lights);
    }
    out
}

/// The scenes, sizes and scene paths of `rows`, in order: one chart each.
pub fn chart_groups(rows: &[BenchRow]) -> Vec<(&str, [u32; 2], &str)> {
    let mut groups = Vec::new();
    for s in series(rows) {
        let key = (s.scene, s.size, s.path);
        if !groups.contains(&key) {
            groups.push(key);
        }
    }
    groups
}

/// The rows of one chart group.
pub fn rows_of(rows: &[BenchRow], (scene, [w, h], path): (&str, [u32; 2], &str)) -> Vec<BenchRow> {
    rows.iter()
        .filter(|r| {
            (r.scene.as_str(), r.width, r.height, r.scene_path.as_str()) == (scene, w, h, path)
        })
        .cloned()
        .collect()
}

/// One series' figure against light count: `of` of each row over `of` of its first (fewest
/// lights) row, both measured in the same bench.
pub fn over_fewest(s: &Series, of: impl Fn(&BenchRow) -> Option<f64>) -> Vec<Option<f64>> {
    let first = s.rows.first().and_then(|r| of(r));
    s.rows.iter().map(|r| Some(of(r)? / first?)).collect()
}

/// The figures of a light-count axis, printed after the bench's own table: per series and
/// count, the frame time under the clock and over the fewest lights', the scattering time
/// likewise, the plan's allocated MiB and the PSNR against that count's ground truth.
pub fn print_lights_table(rows: &[BenchRow], env: &BenchEnv, out: &mut Out) {
    let time = frame_time(rows, env.clock);
    let scatter = match env.clock {
        Clock::Timestamps => "GPU timestamps",
        Clock::Isolated => "passes run alone, wall clock",
    };
    out.line(format_args!(
        "against light count on {} ({} clock), uniforms bound as {}: frame = {}, scattering \
         = the scattering stages ({scatter}), x = over the same series at its fewest lights, \
         MiB = the plan's allocated bytes",
        env.adapter,
        env.clock.name(),
        env.uniform_binding,
        time.axis
    ));
    let ms = |v: Option<f64>| v.map_or("-".into(), |ms| format!("{ms:.2}"));
    let times = |v: Option<f64>| v.map_or("-".into(), |r| format!("{r:.2}"));
    for s in series(rows) {
        let frame = over_fewest(&s, time.of);
        let scattering = over_fewest(&s, |r| r.scatter_ms);
        for ((r, f), sc) in s.rows.iter().zip(frame).zip(scattering) {
            out.line(format_args!(
                "{:<16} {:>4}x{:<4} {:<7} {:<16} {:<20} lights {:>2}  frame {:>9} ms  x{:<5}  scattering {:>9} ms  x{:<5}  {:>8.2} MiB  psnr {:>6.2} dB",
                s.scene,
                s.size[0],
                s.size[1],
                s.path,
                s.profile,
                s.variant,
                r.lights,
                ms((time.of)(r)),
                times(f),
                ms(r.scatter_ms),
                times(sc),
                r.memory.allocated_bytes as f64 / f64::from(1u32 << 20),
                r.error.psnr_db
            ));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::bench_suite::load_suite;
    use crate::cli::bench_suite_run::truth_image;
    use std::path::Path;

    fn eight() -> Scene {
        epigraph_scene::load(Path::new("graphs/scenes/eight_lights.ron"))
            .unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn a_count_takes_the_first_lights_and_names_the_scene_past_its_count() {
        let scene = eight();
        assert_eq!(scene.light_count(), 8);
        let two = first_lights(&scene, 2);
        assert_eq!(two.light_count(), 2);
        assert_eq!(
            (two.light, two.more_lights[0]),
            (scene.light, scene.more_lights[0])
        );
        let scenes = vec![("eight_lights".to_owned(), scene)];
        let expanded = with_light_counts(scenes.clone(), &[1, 4, 8]).unwrap();
        let counts: Vec<usize> = expanded.iter().map(|(_, s)| s.light_count()).collect();
        assert_eq!(counts, [1, 4, 8]);
        assert!(expanded.iter().all(|(n, _)| n == "eight_lights"));
        assert_eq!(with_light_counts(scenes.clone(), &[]).unwrap().len(), 1);
        assert_eq!(
            with_light_counts(scenes.clone(), &[2, 9]).unwrap_err(),
            "--light-counts 9: scene `eight_lights` has 8 lights, fewer than 9"
        );
        assert_eq!(
            with_light_counts(scenes.clone(), &[0]).unwrap_err(),
            "--light-counts 0: a light count must be at least 1"
        );
        assert_eq!(
            with_light_counts(scenes, &[2, 2]).unwrap_err(),
            "--light-counts 2: listed twice"
        );
    }

    #[test]
    fn every_light_of_the_eight_light_room_reaches_the_view() {
        let scene = eight();
        assert_eq!(
            epigraph_scene::reach::rendered_lights(&scene),
            (0..8).collect::<Vec<_>>()
        );
        assert!(scene.lights().all(|l| l.casts_shadows));
    }

    #[test]
    fn a_suite_runs_each_scene_once_per_count_and_places_a_count_past_a_scene() {
        let file =
            std::env::temp_dir().join(format!("epigraph-light-suite-{}.ron", std::process::id()));
        let suite = |scenes: &str| {
            let text = format!(
                "(version: 1, scenes: [{scenes}], variants: [\"epipolar\"],\n \
                 profiles: [\"lavapipe\"], sizes: [\"32x18\"], scene_paths: [\"raster\"],\n \
                 light_counts: [1, 3])"
            );
            std::fs::write(&file, text).expect("suite");
            let profiles = Path::new("graphs/profiles.ron");
            let loaded = load_suite(file.to_str().unwrap(), Path::new("graphs/scenes"), profiles);
            loaded.and_then(|s| s.runs(profiles).map(|runs| (s, runs)))
        };
        let err = suite("\"three_lights\", \"spot_colonnade\"")
            .err()
            .expect("too many");
        let at = format!(
            "{}:3:20: `3`: scene `spot_colonnade` has 1 light, fewer than 3",
            file.display()
        );
        assert_eq!(err, at);
        let (suite, runs) = suite("\"three_lights\"").unwrap_or_else(|e| panic!("{e}"));
        std::fs::remove_file(&file).expect("remove");
        let counts: Vec<usize> = suite.scenes.iter().map(|(_, s)| s.light_count()).collect();
        assert_eq!(counts, [1, 3]);
        let ids: Vec<&str> = runs.iter().map(|r| r.id.as_str()).collect();
        assert_eq!(
            ids,
            [
                "32x18-raster-three_lights-1lights-lavapipe-brute_force",
                "32x18-raster-three_lights-1lights-lavapipe-epipolar",
                "32x18-raster-three_lights-3lights-lavapipe-brute_force",
                "32x18-raster-three_lights-3lights-lavapipe-epipolar",
            ]
        );
        let truths: Vec<String> = runs.iter().map(|r| truth_image(r, &suite)).collect();
        assert_eq!(
            truths[0],
            "truth-32x18-three_lights-1lights-brute_force.png"
        );
        assert_eq!(
            truths[2],
            "truth-32x18-three_lights-3lights-brute_force.png"
        );
    }
}
