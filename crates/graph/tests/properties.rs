//! Property tests on random DAGs: aliasing never overlaps live resources, slot counts are
//! optimal per compatibility class, and compilation is deterministic.

use epigraph_graph::plan::{Placement, Plan, ResourceDesc, Role};
use epigraph_graph::{compile, load_str, ParamSet};
use proptest::prelude::*;
use std::fmt::Write;
use std::path::Path;

/// A resource written by one pass and read by some later ones.
#[derive(Debug, Clone)]
struct Res {
    buffer: bool,
    /// Index into the format/size choices (the compatibility class of a texture).
    class: usize,
    size: u32,
    writer: usize,
    readers: Vec<usize>,
    export: bool,
}

fn arb_graph() -> impl Strategy<Value = (usize, Vec<Res>)> {
    (2usize..10).prop_flat_map(|passes| {
        let res = (
            any::<bool>(),
            0usize..4,
            1u32..200,
            0..passes,
            proptest::collection::vec(0..passes, 0..4),
            proptest::bool::weighted(0.2),
        )
            .prop_map(|(buffer, class, size, writer, readers, export)| Res {
                buffer,
                class,
                size,
                writer,
                readers,
                export,
            });
        (Just(passes), proptest::collection::vec(res, 1..12))
    })
}

const FORMATS: [&str; 2] = ["rgba16float", "r32float"];
const EXTENTS: [u32; 2] = [8, 16];

fn ron(passes: usize, res: &[Res]) -> String {
    let mut textures = String::new();
    let mut buffers = String::new();
    let mut uses: Vec<Vec<String>> = vec![Vec::new(); passes];
    let mut exports = Vec::new();
    for (i, r) in res.iter().enumerate() {
        let name = format!("r{i}");
        if r.buffer {
            let _ = writeln!(buffers, "(name: \"{name}\", size: {}),", r.size * 4);
        } else {
            let (f, e) = (FORMATS[r.class % 2], EXTENTS[r.class / 2]);
            let _ = writeln!(
                textures,
                "(name: \"{name}\", format: \"{f}\", width: {e}, height: {e}),"
            );
        }
        uses[r.writer].push(format!("StorageWrite(\"{name}\")"));
        let mut readers: Vec<usize> = r
            .readers
            .iter()
            .copied()
            .filter(|&p| p > r.writer)
            .collect();
        readers.sort();
        readers.dedup();
        for p in readers {
            let access = if r.buffer { "StorageRead" } else { "Sampled" };
            uses[p].push(format!("{access}(\"{name}\")"));
        }
        if r.export {
            exports.push(format!("\"{name}\""));
        }
    }
    let mut text = format!(
        "(version: 1, textures: [{textures}], buffers: [{buffers}], exports: [{}], passes: [",
        exports.join(", ")
    );
    for (i, u) in uses.iter().enumerate() {
        let _ = writeln!(
            text,
            "(name: \"p{i}\", kind: Compute(dispatch: Groups(1, 1, 1)), shader: \"s.wgsl\", \
             entry: \"m\", uses: [{}]),",
            u.join(", ")
        );
    }
    text.push_str("])");
    text
}

/// The range a resource holds memory for: exports and history the whole frame.
fn held(plan: &Plan, i: usize) -> Option<(usize, usize)> {
    let r = &plan.resources[i];
    let l = r.lifetime?;
    Some(match r.role {
        Role::Export | Role::History => (0, plan.passes.len() - 1),
        _ => (l.first, l.last),
    })
}

fn overlap(a: (usize, usize), b: (usize, usize)) -> bool {
    a.0 <= b.1 && b.0 <= a.1
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn aliasing_is_safe_optimal_and_deterministic((passes, res) in arb_graph()) {
        let src = ron(passes, &res);
        let desc = load_str(Path::new("random.ron"), &src).expect("valid by construction");
        let plan = compile(&desc, &ParamSet::default()).expect("compiles");
        let again = compile(&desc, &ParamSet::default()).expect("compiles");
        prop_assert_eq!(format!("{plan:?}"), format!("{again:?}"));

        let n = plan.resources.len();
        for i in 0..n {
            for j in i + 1..n {
                let (Some(a), Some(b)) = (held(&plan, i), held(&plan, j)) else { continue };
                if !overlap(a, b) {
                    continue;
                }
                let (ri, rj) = (&plan.resources[i], &plan.resources[j]);
                match (ri.placement, rj.placement) {
                    (Placement::TextureSlot(x), Placement::TextureSlot(y)) => {
                        prop_assert_ne!(x, y, "{} and {} share a slot while alive", ri.name, rj.name);
                    }
                    (Placement::Arena(x), Placement::Arena(y)) => {
                        let disjoint = x + ri.bytes <= y || y + rj.bytes <= x;
                        prop_assert!(disjoint, "{} and {} overlap in the arena", ri.name, rj.name);
                    }
                    _ => {}
                }
            }
        }
        for r in &plan.resources {
            if let Placement::Arena(o) = r.placement {
                prop_assert_eq!(o % plan.arena.alignment, 0);
                prop_assert!(o + r.bytes <= plan.arena.size);
            }
        }

        // Per class, the slot count is the largest number of its textures alive at once.
        let mut classes: Vec<(String, usize)> = Vec::new();
        for (i, r) in plan.resources.iter().enumerate() {
            let ResourceDesc::Texture(t) = &r.desc else { continue };
            if held(&plan, i).is_none() {
                continue;
            }
            let key = format!("{:?}{:?}", t.format, t.size);
            if !classes.iter().any(|c| c.0 == key) {
                let peak = (0..plan.passes.len())
                    .map(|p| {
                        plan.resources.iter().enumerate().filter(|(k, q)| {
                            matches!(&q.desc, ResourceDesc::Texture(u) if format!("{:?}{:?}", u.format, u.size) == key)
                                && held(&plan, *k).is_some_and(|h| h.0 <= p && p <= h.1)
                        }).count()
                    })
                    .max()
                    .unwrap_or(0);
                classes.push((key, peak));
            }
        }
        for (key, peak) in &classes {
            let slots = plan.texture_slots.iter()
                .filter(|s| format!("{:?}{:?}", s.desc.format, s.desc.size) == *key)
                .count();
            prop_assert_eq!(slots, *peak, "class {}", key);
        }
        prop_assert!(plan.memory.peak_live_bytes <= plan.memory.allocated_bytes);
        prop_assert!(plan.memory.peak_live_bytes <= plan.memory.requested_bytes);
    }
}

/// Characters a mutation may insert: RON punctuation, digits, letters and quotes.
const NOISE: &[char] = &[
    '(', ')', '[', ']', '{', '}', ',', ':', '"', '0', '9', '-', '.', 'x', '/', '*', ' ', '\n', '#',
];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn mutated_graph_files_never_panic(
        edits in proptest::collection::vec((0usize..100_000, 0usize..NOISE.len(), any::<bool>()), 1..4),
        graph in 0usize..3,
    ) {
        let name = ["epipolar.ron", "frame.ron", "profiles.ron"][graph];
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../graphs").join(name);
        let mut chars: Vec<char> = std::fs::read_to_string(&path).expect("read").chars().collect();
        for (at, c, replace) in edits {
            let at = at % chars.len();
            if replace {
                chars[at] = NOISE[c];
            } else {
                chars.insert(at, NOISE[c]);
            }
        }
        let text: String = chars.into_iter().collect();
        // Either outcome is fine; reaching here without a panic is the property.
        if let Ok(desc) = load_str(&path, &text) {
            let _ = compile(&desc, &ParamSet::default());
        }
    }
}
