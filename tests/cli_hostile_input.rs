//! Input the command line must refuse or survive: counts of 0, bounds that are not finite,
//! a reader that closes the pipe, a machine whose only adapter is GL, and a headless
//! environment without XDG_RUNTIME_DIR.

mod cli_support;

use cli_support::{epigraph, epigraph_in_env, scratch, spawn, text, TINY_RENDER};

#[test]
fn counts_of_zero_are_usage_errors() {
    let cases = [
        (
            vec!["render", "--frames", "0"],
            "'0' for '--frames <FRAMES>'",
        ),
        (
            vec!["bench", "--frames", "0"],
            "'0' for '--frames <FRAMES>'",
        ),
        (
            vec!["stability", "--positions", "0"],
            "'0' for '--positions <POSITIONS>'",
        ),
    ];
    for (args, what) in cases {
        let out = epigraph(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let stderr = text(&out.stderr);
        let line = format!("error: invalid value {what}: must be at least 1\n");
        assert!(stderr.starts_with(&line), "{args:?}: {stderr}");
    }
}

#[test]
fn bounds_that_are_not_finite_or_negative_are_usage_errors() {
    let cases = [
        (
            "--error-bound=NaN",
            "'NaN' for '--error-bound <ERROR_BOUND>': must be a finite number",
        ),
        (
            "--error-bound=inf",
            "'inf' for '--error-bound <ERROR_BOUND>': must be a finite number",
        ),
        (
            "--error-bound=-1",
            "'-1' for '--error-bound <ERROR_BOUND>': must not be negative",
        ),
        (
            "--temporal-bound=NaN",
            "'NaN' for '--temporal-bound <TEMPORAL_BOUND>': must be a finite number",
        ),
    ];
    for (arg, what) in cases {
        let out = epigraph(&["stability", arg]);
        assert_eq!(out.status.code(), Some(2), "{arg}");
        let stderr = text(&out.stderr);
        assert!(
            stderr.starts_with(&format!("error: invalid value {what}\n")),
            "{arg}: {stderr}"
        );
    }
}

/// Runs `epigraph args` with its standard output a pipe whose reader is gone before the
/// first write.
fn with_closed_pipe(args: &[&str]) -> std::process::Output {
    let mut child = spawn(args);
    drop(child.stdout.take());
    child.wait_with_output().expect("exits")
}

#[test]
fn a_closed_pipe_ends_every_printing_command_quietly() {
    let dir = scratch("hostile_pipe");
    let png = dir.join("p.png");
    let runs = [
        vec!["plan", "graphs/epipolar.ron"],
        vec!["plan", "graphs/epipolar.ron", "--json"],
        vec!["plan", "graphs/epipolar.ron", "--memory-table"],
        vec!["dot", "graphs/epipolar.ron"],
        [&TINY_RENDER[..], &["--out", png.to_str().unwrap()]].concat(),
    ];
    for args in runs {
        let out = with_closed_pipe(&args);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{args:?}: {}",
            text(&out.stderr)
        );
        assert_eq!(text(&out.stderr), "", "{args:?}");
    }
    assert!(png.exists());
}

#[test]
fn a_gl_only_adapter_without_the_features_names_the_vulkan_packages() {
    let out = epigraph_in_env(
        &["render", "--size", "16x16"],
        &[("EPIGRAPH_ADAPTER", "gl")],
        &[],
    );
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains(
            "(GL) lacks features the graph needs: float32_filterable, float32_blendable; a Vulkan \
             adapter has them"
        ),
        "{stderr}"
    );
    assert!(
        stderr.contains("`apt-get install mesa-vulkan-drivers libvulkan1`"),
        "{stderr}"
    );
}

#[test]
fn a_headless_render_prints_no_xdg_runtime_dir_line() {
    let dir = scratch("hostile_headless");
    let png = dir.join("h.png");
    let out = epigraph_in_env(
        &[&TINY_RENDER[..], &["--out", png.to_str().unwrap()]].concat(),
        &[],
        &["XDG_RUNTIME_DIR", "NODEVICE_SELECT"],
    );
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert_eq!(text(&out.stderr), "");
}
