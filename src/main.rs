//! The `epigraph` command line: one subcommand per file under `src/cli/`.

mod bundle;
mod cli;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// epigraph: a data-oriented render graph on wgpu, with epipolar light scattering.
#[derive(Parser)]
#[command(name = "epigraph", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

/// Subcommands; each lives in `src/cli/<name>.rs`.
#[derive(Subcommand)]
enum Command {
    /// Compile a graph and print its pass order, culled passes, lifetimes, slots and memory.
    Plan(cli::plan::PlanArgs),
    /// Compile a graph and write Graphviz DOT: passes, resources, physical slots.
    Dot(cli::dot::DotArgs),
    /// Render a scene through the frame graph to a PNG (and linear EXRs) with a timing table.
    Render(cli::render::RenderArgs),
    /// Time every variant x profile on every scene against brute force: CSV, JSON, charts.
    Bench(cli::bench::BenchArgs),
    /// Time the atmosphere's tables at every table size and sample count against the brute-force sky: CSV, chart.
    BenchSky(cli::bench_sky::BenchSkyArgs),
    /// Time the outdoor light shafts at the GPU Pro 5 chapter's profiles, with and without min/max trees, against the brute force: CSV, chart.
    BenchOutdoor(cli::bench_outdoor::BenchOutdoorArgs),
    /// Sweep every failure case against brute force: stability.csv, worst frames, exit code.
    Stability(cli::stability::StabilityArgs),
    /// Render one epipolar frame and write its sample classification, slice end points and fix-up mask.
    DebugViews(cli::debug_views::DebugViewsArgs),
    /// Show a scene in a window: fly camera, overlay, live graph and shader editing, scripts.
    View(cli::view::ViewArgs),
    /// Write a scene's meshes (with its primitives tessellated), materials, camera and light as glTF 2.0.
    ExportGltf(cli::export::ExportArgs),
}

/// `epigraph render` with no arguments.
fn default_render() -> cli::render::RenderArgs {
    let args = RenderCommand::parse_from(["render"]);
    args.args
}

/// Parses `render`'s arguments alone, for the defaults.
#[derive(Parser)]
struct RenderCommand {
    #[command(flatten)]
    args: cli::render::RenderArgs,
}

fn main() -> ExitCode {
    // Shipped graphs and shaders answer for relative paths that are not on disk.
    epigraph_source::set_bundle(bundle::BUNDLE);
    let cli = Cli::parse();
    let mut out = cli::console::Console::stdout();
    let result = match cli.command {
        Some(Command::Plan(args)) => cli::plan::run(&args, &mut out),
        Some(Command::Dot(args)) => cli::dot::run(&args, &mut out),
        Some(Command::Render(args)) => cli::render::run(&args, &mut out),
        Some(Command::Bench(args)) => cli::bench::run(&args, &mut out),
        Some(Command::BenchSky(args)) => cli::bench_sky::run(&args, &mut out),
        Some(Command::BenchOutdoor(args)) => cli::bench_outdoor::run(&args, &mut out),
        Some(Command::Stability(args)) => cli::stability::run(&args, &mut out),
        Some(Command::DebugViews(args)) => cli::debug_views::run(&args, &mut out),
        Some(Command::ExportGltf(args)) => cli::export::run(&args, &mut out),
        Some(Command::View(args)) => cli::view::run(&args),
        // No subcommand renders the default scene with every default.
        None => cli::render::run(&default_render(), &mut out),
    };
    // A failed command's message wins over a failed write of its report.
    match result.and_then(|()| out.finish()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("{message}");
            ExitCode::FAILURE
        }
    }
}
