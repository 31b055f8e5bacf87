//! The `epigraph` command line: one subcommand per file under `src/cli/`.

mod cli;

use clap::{CommandFactory, Parser, Subcommand};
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
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Some(Command::Plan(args)) => cli::plan::run(&args),
        Some(Command::Dot(args)) => cli::dot::run(&args),
        None => {
            // The default (rendering) is not wired yet: show what exists.
            let _ = Cli::command().print_help();
            return ExitCode::SUCCESS;
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("{message}");
            ExitCode::FAILURE
        }
    }
}
