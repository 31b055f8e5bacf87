//! Hostile scene files through `epigraph render` at a tiny size: every shipped scene, mutated
//! at random (a number replaced by an extreme, a character dropped or doubled, a line
//! repeated), either renders a finite, filled image with exit 0 or fails with exit 1 and a
//! message at `file:line:column`; never a panic, a hang or a non-finite pixel with exit 0.
//! The mutations come from a fixed seed, so a failure names a case that reruns the same.

mod cli_support;

use cli_support::{run_bounded, scratch, text};
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Mutations per shipped scene.
const CASES_PER_SCENE: usize = 10;
/// A render at 16x9 takes well under a second here; far past that is a hang.
const DEADLINE: Duration = Duration::from_secs(120);

/// Values a number of the scene may be replaced with: out of f32, tiny, zero, negative.
const EXTREMES: &[&str] = &[
    "0.0", "-1.0", "1e39", "-1e39", "1e-39", "1e30", "1e-30", "1e155", "NaN", "inf", "-inf",
    "65504.0", "1e7", "0.001", "89.999", "180.0",
];

/// A small xorshift: reproducible without a dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// Byte ranges of the numeric literals in `text`.
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let starts = bytes[i].is_ascii_digit()
            || (bytes[i] == b'-' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit));
        let in_word = i > 0 && (bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_');
        if starts && !in_word {
            let start = i;
            i += 1;
            while i < bytes.len()
                && (bytes[i].is_ascii_alphanumeric() || b".-+".contains(&bytes[i]))
            {
                i += 1;
            }
            out.push((start, i));
        } else {
            i += 1;
        }
    }
    out
}

/// One mutation of `text`, and what it did.
fn mutate(text: &str, rng: &mut Rng) -> (String, String) {
    let numbers = numbers(text);
    match rng.below(4) {
        0 | 1 => {
            let (start, end) = numbers[rng.below(numbers.len())];
            let value = EXTREMES[rng.below(EXTREMES.len())];
            let what = format!("number `{}` at byte {start} -> {value}", &text[start..end]);
            (format!("{}{value}{}", &text[..start], &text[end..]), what)
        }
        2 => {
            let at = rng.below(text.len());
            let at = (0..=at)
                .rev()
                .find(|&i| text.is_char_boundary(i))
                .unwrap_or(0);
            let c = text[at..].chars().next().unwrap_or(' ');
            let mut out = text.to_owned();
            if rng.below(2) == 0 {
                out.remove(at);
                (out, format!("dropped {c:?} at byte {at}"))
            } else {
                out.insert(at, c);
                (out, format!("doubled {c:?} at byte {at}"))
            }
        }
        _ => {
            let lines: Vec<&str> = text.lines().collect();
            let line = rng.below(lines.len());
            let mut out: Vec<&str> = lines.clone();
            out.insert(line, lines[line]);
            (out.join("\n"), format!("repeated line {}", line + 1))
        }
    }
}

/// Whether a message starts at a position in `file`: `file:LINE:COLUMN: `.
fn positioned(stderr: &str, file: &Path) -> bool {
    let prefix = format!("{}:", file.display());
    stderr.lines().any(|line| {
        line.strip_prefix(&prefix).is_some_and(|rest| {
            let mut parts = rest.splitn(3, ':');
            let number = |p: Option<&str>| p.is_some_and(|s| s.parse::<u32>().is_ok());
            number(parts.next()) && number(parts.next()) && parts.next().is_some()
        })
    })
}

/// Every value of the EXR is finite and every pixel's alpha is 1 (filled).
fn finite_and_filled(exr: &Path) -> Result<(), String> {
    let image = image::open(exr).map_err(|e| format!("{}: {e}", exr.display()))?;
    let pixels = image.to_rgba32f();
    let bad = pixels
        .pixels()
        .filter(|p| p.0.iter().any(|v| !v.is_finite()))
        .count();
    let unfilled = pixels.pixels().filter(|p| p.0[3] != 1.0).count();
    if bad > 0 || unfilled > 0 {
        return Err(format!("{bad} non-finite and {unfilled} unfilled pixels"));
    }
    Ok(())
}

fn shipped_scenes() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("graphs/scenes");
    let mut all: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("graphs/scenes")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    all.sort();
    all
}

#[test]
fn mutated_scenes_render_finite_images_or_fail_at_a_position() {
    let dir = scratch("mutated_scenes");
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut rendered, mut rejected) = (0, 0);
    let mut failures = Vec::new();
    for scene in shipped_scenes() {
        let original = std::fs::read_to_string(&scene).expect("scene");
        for case in 0..CASES_PER_SCENE {
            let (mutated, what) = mutate(&original, &mut rng);
            let stem = scene.file_stem().expect("stem").to_string_lossy();
            let file = dir.join(format!("{stem}_{case}.ron"));
            std::fs::write(&file, &mutated).expect("write the mutated scene");
            let (png, exr) = (file.with_extension("png"), file.with_extension("exr"));
            let args = [
                "render",
                "--scene",
                file.to_str().expect("UTF-8"),
                "--size",
                "16x9",
                "--profile",
                "lavapipe",
                "--out",
                png.to_str().expect("UTF-8"),
                "--exr",
                exr.to_str().expect("UTF-8"),
            ];
            let label = format!("{} ({what})", file.display());
            let Some(out) = run_bounded(&args, DEADLINE) else {
                failures.push(format!("{label}: still running after {DEADLINE:?}"));
                continue;
            };
            let stderr = text(&out.stderr);
            match out.status.code() {
                Some(0) => match finite_and_filled(&exr) {
                    Ok(()) => rendered += 1,
                    Err(e) => failures.push(format!("{label}: exit 0 but {e}")),
                },
                Some(1) if positioned(&stderr, &file) => rejected += 1,
                code => failures.push(format!("{label}: exit {code:?}: {stderr}")),
            }
        }
    }
    eprintln!("{rendered} rendered, {rejected} rejected at a position");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // The mix shows that both outcomes were exercised.
    assert!(
        rendered > 0 && rejected > 0,
        "{rendered} rendered, {rejected} rejected"
    );
}
