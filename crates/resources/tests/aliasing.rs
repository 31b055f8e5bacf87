//! Aliasing is real and safe: transients sharing a physical texture give the right answer,
//! and a plan edited to make two live textures share one gives a wrong one.
//!
//! What each test checks:
//! - `transients_sharing_a_texture_give_the_right_answer`: 4 virtual textures in 3 physical ones,
//!   1536 bytes, exact result
//! - `a_broken_lifetime_gives_a_wrong_answer`: the plan edited to put two live textures in one
//!   slot: 127 of 128 texels wrong (55 everywhere)

mod common;

use common::{executor, plan, ramp};
use epigraph_graph::plan::{Placement, Plan};

fn slot_of(plan: &Plan, name: &str) -> usize {
    let r = plan.resources.iter().find(|r| r.name == name).unwrap();
    match r.placement {
        Placement::TextureSlot(s) => s,
        other => panic!("{name} is placed at {other:?}"),
    }
}

fn wrong_texels(ex: &epigraph_resources::Executor, expected: impl Fn(u32, u32) -> f32) -> usize {
    let out = ex.read_f32("out").unwrap();
    (0..out.height)
        .flat_map(|y| (0..out.width).map(move |x| (x, y)))
        .filter(|&(x, y)| out.texel(x, y)[0] != expected(x, y))
        .count()
}

#[test]
fn transients_sharing_a_texture_give_the_right_answer() {
    let plan = plan("alias_chain.ron", &[]);
    assert_eq!(
        slot_of(&plan, "t1"),
        slot_of(&plan, "t2"),
        "t1 and t2 should alias"
    );
    let mut ex = executor(&plan);
    // Four virtual textures in three physical ones.
    assert_eq!(ex.texture_count(), 3);
    assert_eq!(ex.allocated_bytes(), plan.memory.allocated_bytes);
    assert_eq!(ex.allocated_bytes(), 3 * 16 * 8 * 4);
    ex.run_frame().unwrap();
    assert_eq!(wrong_texels(&ex, |x, y| (ramp(x, y) + 10.0) * 2.0 + 1.0), 0);
}

#[test]
fn a_broken_lifetime_gives_a_wrong_answer() {
    let good = plan("alias_overlap.ron", &[]);
    assert_ne!(slot_of(&good, "t1"), slot_of(&good, "t2"));
    let mut ex = executor(&good);
    ex.run_frame().unwrap();
    assert_eq!(wrong_texels(&ex, |x, y| ramp(x, y) * 10.0 + 5.0), 0);

    // Test-only edit: t2 moves into t1's texture while t1 is still alive.
    let mut broken = good.clone();
    let t1_slot = slot_of(&good, "t1");
    let t2 = broken
        .resources
        .iter_mut()
        .find(|r| r.name == "t2")
        .unwrap();
    t2.placement = Placement::TextureSlot(t1_slot);
    let mut ex = executor(&broken);
    ex.run_frame().unwrap();
    // write_t2 overwrote t1 with 5, so combine reads 5 * 10 + 5 everywhere.
    assert_eq!(wrong_texels(&ex, |_, _| 55.0), 0);
    assert_eq!(
        wrong_texels(&ex, |x, y| ramp(x, y) * 10.0 + 5.0),
        16 * 8 - 1
    );
}
