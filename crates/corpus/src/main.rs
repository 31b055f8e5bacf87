//! `epigraph-corpus [--check] [DIR]`: writes the corpus scenes below the scene directory DIR
//! (default `graphs/scenes`), or with `--check` lists the files that differ from what it
//! would write and exits 1 when any does.

use std::path::PathBuf;
use std::process::ExitCode;

const USAGE: &str = "usage: epigraph-corpus [--check] [SCENE_DIR]   (default graphs/scenes)";

fn main() -> ExitCode {
    let mut check = false;
    let mut dir = None;
    for arg in std::env::args().skip(1) {
        match arg.as_str() {
            "--check" => check = true,
            "-h" | "--help" => {
                println!("{USAGE}");
                return ExitCode::SUCCESS;
            }
            flag if flag.starts_with('-') => {
                eprintln!("unknown option {flag}\n{USAGE}");
                return ExitCode::from(2);
            }
            path if dir.is_none() => dir = Some(PathBuf::from(path)),
            extra => {
                eprintln!("one scene directory only, not also {extra}\n{USAGE}");
                return ExitCode::from(2);
            }
        }
    }
    let dir = dir.unwrap_or_else(|| PathBuf::from("graphs/scenes"));
    let result = if check {
        epigraph_corpus::stale(&dir).map(|stale| {
            for path in &stale {
                println!("differs: {}", path.display());
            }
            stale.is_empty()
        })
    } else {
        epigraph_corpus::write(&dir).map(|written| {
            for path in &written {
                println!("wrote {}", path.display());
            }
            true
        })
    };
    match result {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(e) => {
            eprintln!("epigraph-corpus: {e}");
            ExitCode::FAILURE
        }
    }
}
