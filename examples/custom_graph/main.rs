//! A render graph of its own passes, outside the scattering technique: bloom over a
//! procedural HDR image (bright pass, separable Gaussian blur, tone map) compiled from
//! `bloom.ron`, run on the GPU, read back and written as a PNG.
//!
//!     cargo run --example custom_graph -- [OUTPUT.png] [name=value ...]
//!
//! `name=value` overrides a graph parameter (`width=640 radius=12`); the default output is
//! `out/custom_graph.png`.

mod pipeline;

use epigraph_graph::plan::{Placement, Plan};
use epigraph_graph::ParamSet;
use epigraph_resources::{save_png, Gpu, GpuRequest, ToneMap};
use pipeline::{Result, Settings};
use std::path::PathBuf;
use std::process::ExitCode;

/// The command line: where the PNG goes and the parameter overrides.
struct Args {
    output: PathBuf,
    params: ParamSet,
}

impl Args {
    fn parse(words: impl Iterator<Item = String>) -> Result<Args> {
        let mut args = Args {
            output: PathBuf::from("out/custom_graph.png"),
            params: ParamSet::default(),
        };
        for word in words {
            match word.split_once('=') {
                Some((name, value)) => {
                    let value: f64 = value
                        .parse()
                        .map_err(|_| format!("`{word}`: the value of `{name}` is not a number"))?;
                    args.params = args.params.with(name, value);
                }
                None => args.output = PathBuf::from(word),
            }
        }
        Ok(args)
    }
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<()> {
    let args = Args::parse(std::env::args().skip(1))?;
    let plan = pipeline::compile(&args.params)?;
    print_plan(&plan);

    let gpu = Gpu::new(&GpuRequest {
        features: plan.features,
        ..Default::default()
    })?;
    println!("device: {gpu}");
    let rendered = pipeline::render(&gpu, &plan, &Settings::DEFAULT)?;
    println!("{}", rendered.stats);

    let display = rendered.executor.read_f32("display")?;
    if let Some(dir) = args.output.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    // The readback is already tone-mapped linear light: clamping at exposure 1 keeps it.
    save_png(&display, &args.output, ToneMap::Clamp { exposure: 1.0 })?;
    println!(
        "wrote {} ({}x{})",
        args.output.display(),
        display.width,
        display.height
    );
    Ok(())
}

/// The pass order, the memory report and which virtual textures share a physical one.
fn print_plan(plan: &Plan) {
    let params: Vec<String> = plan
        .params
        .iter()
        .map(|(k, v)| format!("{k} {v}"))
        .collect();
    println!("graph: bloom.ron ({})", params.join(", "));
    let order: Vec<&str> = plan.passes.iter().map(|p| p.name.as_str()).collect();
    println!("passes: {}", order.join(" -> "));
    let m = &plan.memory;
    println!(
        "memory: {} bytes requested, {} allocated after aliasing (peak live {}), {} imported",
        m.requested_bytes, m.allocated_bytes, m.peak_live_bytes, m.imported_bytes
    );
    for (i, slot) in plan.texture_slots.iter().enumerate() {
        let names: Vec<&str> = plan
            .resources
            .iter()
            .filter(|r| r.placement == Placement::TextureSlot(i))
            .map(|r| r.name.as_str())
            .collect();
        let [w, h, _] = slot.desc.size;
        println!(
            "  slot {i}: {:?} {w}x{h}, {} bytes: {}",
            slot.desc.format,
            slot.bytes,
            names.join(", ")
        );
    }
}
