//! Views of mips and layers on the device: a max pyramid built level by level in one texture,
//! one array layer written per pass and a draw into mip 1 match a CPU model texel by texel.

mod common;

use common::{executor, plan};

/// The seed value of texel (x, y) of mip 0 (tests/shaders/views_seed.wgsl).
fn seed(x: u32, y: u32) -> f32 {
    ((x * 7 + y * 31) % 97) as f32
}

/// The CPU max pyramid of the 16x16 seed, mip by mip, row by row.
fn pyramid() -> Vec<Vec<f32>> {
    let mut levels = vec![(0..256).map(|i| seed(i % 16, i / 16)).collect::<Vec<f32>>()];
    let mut size = 16;
    while size > 1 {
        let finer = levels.last().expect("a level");
        let half = size / 2;
        let at = |x: usize, y: usize| finer[y * size + x];
        let next = (0..half * half)
            .map(|i| {
                let (x, y) = (2 * (i % half), 2 * (i / half));
                at(x, y)
                    .max(at(x + 1, y))
                    .max(at(x, y + 1))
                    .max(at(x + 1, y + 1))
            })
            .collect();
        levels.push(next);
        size = half;
    }
    levels
}

#[test]
fn mips_and_layers_written_through_views_match_the_model() {
    let plan = plan("views.ron", &[]);
    let live: Vec<&str> = plan.passes.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(
        live,
        [
            "seed",
            "down_1",
            "down_2",
            "down_3",
            "down_4",
            "layer_0",
            "layer_1",
            "layer_2",
            "draw_mip_1",
            "gather"
        ]
    );
    let mut ex = executor(&plan);
    ex.run_frame().unwrap();
    let got = ex.read_f32("gathered").unwrap().data;
    let mut expected: Vec<f32> = pyramid().concat();
    for k in 0..3 {
        expected.extend((0..64).map(|i| k as f32 * 1000.0 + (i % 8 + 10 * (i / 8)) as f32));
    }
    expected.extend((0..16).map(|i| (i % 4 + 10 * (i / 4)) as f32 + 0.5));
    assert_eq!(got.len(), expected.len());
    let wrong: Vec<usize> = (0..got.len()).filter(|&i| got[i] != expected[i]).collect();
    assert!(
        wrong.is_empty(),
        "{} of {} values differ, first at {:?}: got {} expected {}",
        wrong.len(),
        got.len(),
        wrong.first(),
        wrong.first().map_or(0.0, |&i| got[i]),
        wrong.first().map_or(0.0, |&i| expected[i])
    );
}
