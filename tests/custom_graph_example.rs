//! The custom_graph example at 20x12, radius 3: its plan aliases the bright pass's texture
//! with the bloom's, and its GPU output matches a CPU bright pass, blur and tone map.

#[path = "../examples/custom_graph/pipeline.rs"]
mod pipeline;

use epigraph_graph::plan::{Placement, Plan};
use epigraph_graph::ParamSet;
use epigraph_resources::{Gpu, GpuRequest};
use pipeline::{scene_texel, Settings};
use std::fmt::Debug;
use std::sync::OnceLock;

const W: u32 = 20;
const H: u32 = 12;
const RADIUS: i64 = 3;

/// Bytes per texel of the formats the graph declares.
const RGBA32F: u64 = 16;
const RGBA16F: u64 = 8;
const RGBA8: u64 = 4;

/// A texel as f64 channels; images are row-major W x H.
type Texel = [f64; 4];

fn small_plan() -> Plan {
    let params = ParamSet::default()
        .with("width", W as f64)
        .with("height", H as f64)
        .with("radius", RADIUS as f64);
    pipeline::compile(&params).unwrap_or_else(|e| panic!("{e}"))
}

/// The test device: a hardware adapter or lavapipe; no adapter fails the test loudly.
fn gpu() -> &'static Gpu {
    static GPU: OnceLock<Gpu> = OnceLock::new();
    GPU.get_or_init(|| {
        Gpu::new(&GpuRequest::default())
            .unwrap_or_else(|e| panic!("GPU tests need an adapter: {e}"))
    })
}

fn slot_of(plan: &Plan, name: &str) -> usize {
    match plan.resource(name).map(|r| r.placement) {
        Some(Placement::TextureSlot(slot)) => slot,
        other => panic!("{name} is placed at {other:?}"),
    }
}

#[test]
fn bright_and_bloom_share_one_texture_and_the_bytes_add_up() {
    let plan = small_plan();
    assert_eq!(slot_of(&plan, "bright"), slot_of(&plan, "bloom"));
    assert_ne!(slot_of(&plan, "bright"), slot_of(&plan, "blurred_h"));
    assert_ne!(slot_of(&plan, "bright"), slot_of(&plan, "display"));
    assert_eq!(plan.texture_slots.len(), 3);

    let texels = (W * H) as u64;
    let m = &plan.memory;
    // Three rgba16float transients and the rgba8 export, each on its own.
    assert_eq!(m.requested_bytes, texels * (3 * RGBA16F + RGBA8));
    assert_eq!(m.requested_bytes, 6720);
    // bright and bloom in one texture.
    assert_eq!(m.allocated_bytes, texels * (2 * RGBA16F + RGBA8));
    assert_eq!(m.allocated_bytes, 4800);
    assert_eq!(m.imported_bytes, texels * RGBA32F);

    let rendered =
        pipeline::render(gpu(), &plan, &Settings::DEFAULT).unwrap_or_else(|e| panic!("{e}"));
    let order: Vec<&str> = rendered
        .stats
        .passes
        .iter()
        .map(|p| p.name.as_str())
        .collect();
    assert_eq!(order, ["bright_pass", "blur_h", "blur_v", "tonemap"]);
    let ex = &rendered.executor;
    assert_eq!(ex.allocated_bytes(), m.allocated_bytes);
    assert_eq!(ex.texture_count(), 3);
    // One physical texture: bright reads back as its last resident, the bloom, left it.
    assert_eq!(
        ex.read_bytes("bright").unwrap(),
        ex.read_bytes("bloom").unwrap()
    );
}

/// The normalised Gaussian weights of taps -radius..=radius, sigma = radius / 2 as in the graph.
fn weights(radius: i64) -> Vec<f64> {
    let sigma = radius as f64 / 2.0;
    let raw: Vec<f64> = (-radius..=radius)
        .map(|i| (-((i * i) as f64) / (2.0 * sigma * sigma)).exp())
        .collect();
    let total: f64 = raw.iter().sum();
    raw.iter().map(|w| w / total).collect()
}

/// One blur direction with edge texels repeated past the border.
fn blur(src: &[Texel], (ax, ay): (i64, i64)) -> Vec<Texel> {
    let w = weights(RADIUS);
    let (wi, hi) = (W as i64, H as i64);
    let at = |x: i64, y: i64| src[(y.clamp(0, hi - 1) * wi + x.clamp(0, wi - 1)) as usize];
    (0..hi)
        .flat_map(|y| (0..wi).map(move |x| (x, y)))
        .map(|(x, y)| {
            let mut sum = [0.0; 4];
            for (k, wk) in w.iter().enumerate() {
                let i = k as i64 - RADIUS;
                let t = at(x + i * ax, y + i * ay);
                for c in 0..4 {
                    sum[c] += wk * t[c];
                }
            }
            sum
        })
        .collect()
}

fn scene() -> Vec<Texel> {
    (0..H)
        .flat_map(|y| (0..W).map(move |x| scene_texel(x, y, W, H).map(f64::from)))
        .collect()
}

fn cpu_bloom(s: &Settings) -> Vec<Texel> {
    let threshold = s.threshold as f64;
    let bright: Vec<Texel> = scene()
        .iter()
        .map(|t| {
            let excess = |c: f64| (c - threshold).max(0.0);
            [excess(t[0]), excess(t[1]), excess(t[2]), 1.0]
        })
        .collect();
    blur(&blur(&bright, (1, 0)), (0, 1))
}

/// The 8-bit sRGB code of a linear value in [0, 1].
fn srgb_code(linear: f64) -> u8 {
    let encoded = if linear <= 0.0031308 {
        12.92 * linear
    } else {
        1.055 * linear.powf(1.0 / 2.4) - 0.055
    };
    (encoded * 255.0).round() as u8
}

fn cpu_display(s: &Settings, bloom: &[f64]) -> Vec<u8> {
    let map = |scene: f64, bloom: f64| {
        let y = (scene + s.strength as f64 * bloom) * s.exposure as f64;
        srgb_code(y / (1.0 + y))
    };
    scene()
        .iter()
        .zip(bloom.chunks_exact(4))
        .flat_map(|(t, b)| [map(t[0], b[0]), map(t[1], b[1]), map(t[2], b[2]), 255])
        .collect()
}

/// Fails with the count and the first few (index, gpu, cpu) triples where `close` is false.
fn assert_all_close<G: Copy + Debug, C: Copy + Debug>(
    what: &str,
    gpu: &[G],
    cpu: &[C],
    close: impl Fn(G, C) -> bool,
) {
    assert_eq!(gpu.len(), cpu.len(), "{what}: lengths");
    let off: Vec<(usize, G, C)> = gpu
        .iter()
        .zip(cpu)
        .enumerate()
        .filter(|(_, (&g, &c))| !close(g, c))
        .map(|(i, (&g, &c))| (i, g, c))
        .collect();
    assert!(
        off.is_empty(),
        "{} {what} off, first (index, gpu, cpu): {:?}",
        off.len(),
        &off[..off.len().min(5)]
    );
}

#[test]
fn bloom_and_display_match_a_cpu_blur_and_tone_map_texel_by_texel() {
    let settings = Settings::DEFAULT;
    let rendered =
        pipeline::render(gpu(), &small_plan(), &settings).unwrap_or_else(|e| panic!("{e}"));
    let ex = &rendered.executor;

    // The bloom went through three rgba16float stores (bright, blurred_h, bloom), each
    // within 2^-11 relative; 2e-3 covers them plus the GPU's exp and summation order.
    let bloom = ex.read_f32("bloom").unwrap();
    assert_eq!((bloom.width, bloom.height, bloom.channels), (W, H, 4));
    let cpu_bloom: Vec<f64> = cpu_bloom(&settings).into_iter().flatten().collect();
    assert_all_close("bloom values", &bloom.data, &cpu_bloom, |gpu, cpu| {
        (gpu as f64 - cpu).abs() <= 2e-3 * cpu.abs() + 1e-6
    });

    // One code of the 8-bit sRGB display: the bloom's f16 error and the GPU's own rounding
    // when it encodes the sRGB target.
    let display = ex.read_bytes("display").unwrap();
    let cpu_display = cpu_display(&settings, &cpu_bloom);
    assert_all_close("display codes", &display, &cpu_display, |gpu, cpu| {
        gpu.abs_diff(cpu) <= 1
    });
}

#[test]
fn the_schema_doc_lists_the_example_graph_letter_for_letter() {
    let root = env!("CARGO_MANIFEST_DIR");
    let graph = std::fs::read_to_string(format!("{root}/examples/custom_graph/bloom.ron"))
        .expect("the example graph");
    let doc = std::fs::read_to_string(format!("{root}/docs/schema.md")).expect("docs/schema.md");
    let listing = format!("```ron\n{graph}```");
    assert!(
        doc.contains(&listing),
        "docs/schema.md's complete example is not examples/custom_graph/bloom.ron"
    );
}
