//! Runs a case's sweep on a GPU through the frame driver: at each position the variant and
//! the brute force render the scene there and moved by [`MOTION`]. A temporally reprojected
//! variant settles over one jitter period at the position, then renders the moved scene as
//! the next frame of the same driver: its history must follow the motion.

use super::bounds::{for_case, Bounds};
use super::cases::{positions, Case, MOTION};
use super::figures::{frame_figures, skip_either, temporal_ratio};
use super::outdoor_cases::sun_disc_pixels;
use super::report::Row;
use crate::history::JITTER_PERIOD;
use crate::{FrameDriver, FrameError, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_resources::{Gpu, Readback};
use epigraph_scene::Scene;
use std::path::PathBuf;

/// What to run: where the graphs live, which variant against brute force, the parameter
/// overrides (profile and size), how many positions, and the bounds.
#[derive(Debug, Clone)]
pub struct Settings {
    /// Repository root (`graphs/`, `shaders/`).
    pub root: PathBuf,
    /// The variant held against its brute-force reference.
    pub variant: &'static Variant,
    /// Overrides: the profile's values and the screen size.
    pub params: ParamSet,
    /// Width and height.
    pub size: [u32; 2],
    /// Sweep positions per case.
    pub positions: usize,
    /// The bounds the rows are held to, an outdoor case's error at most
    /// [`OUTDOOR_ERROR`](super::bounds::OUTDOOR_ERROR) ([`for_case`]).
    pub bounds: Bounds,
}

/// A case's rows and the radiance of its worst frame (variant, brute force).
pub struct CaseRun {
    /// One row per sweep position.
    pub rows: Vec<Row>,
    /// Radiance images at the position nearest to failing.
    pub worst: Option<WorstFrame>,
}

/// The radiance of the worst frame of a case: at the sweep position, or after its move where
/// that frame is further from the brute force.
pub struct WorstFrame {
    /// Index of the sweep position.
    pub position: usize,
    /// The variant's radiance.
    pub variant: Readback,
    /// The brute force's radiance.
    pub reference: Readback,
}

/// Radiance and inscattering of one frame.
struct Frame {
    radiance: Readback,
    inscatter: Readback,
}

fn render(
    gpu: &Gpu,
    scene: &Scene,
    variant: &'static Variant,
    s: &Settings,
) -> Result<Frame, FrameError> {
    let mut driver = FrameDriver::new(gpu, scene, &spec(variant, s))?;
    driver.run_frame()?;
    last_frame(&driver)
}

fn spec(variant: &'static Variant, s: &Settings) -> FrameSpec {
    let mut spec = FrameSpec::new(&s.root, variant);
    spec.params = s.params.clone();
    spec
}

fn last_frame(driver: &FrameDriver) -> Result<Frame, FrameError> {
    Ok(Frame {
        radiance: driver.radiance()?,
        inscatter: driver.inscatter()?,
    })
}

/// The variant's frames at `here` and at `moved`: each its own first frame, or for a
/// temporally reprojected variant the frame after one jitter period at `here` and the one
/// after it at `moved`.
fn render_pair(
    gpu: &Gpu,
    here: &Scene,
    moved: &Scene,
    variant: &'static Variant,
    s: &Settings,
) -> Result<(Frame, Frame), FrameError> {
    if !variant.temporal() {
        return Ok((
            render(gpu, here, variant, s)?,
            render(gpu, moved, variant, s)?,
        ));
    }
    let spec = spec(variant, s);
    let mut driver = FrameDriver::new(gpu, here, &spec)?;
    driver.run_frames(JITTER_PERIOD as usize, |_| {})?;
    let settled = last_frame(&driver)?;
    match driver.set_scene(gpu, moved) {
        // A sweep that changes the light's kind or the glass needs another plan.
        Err(FrameError::SceneNeedsPlan { .. }) => driver.recompile(gpu, moved, &spec)?,
        other => other?,
    }
    driver.run_frame()?;
    Ok((settled, last_frame(&driver)?))
}

/// The scene file of `case`.
pub fn base_scene(case: &Case, settings: &Settings) -> Result<Scene, FrameError> {
    let path = settings
        .root
        .join("graphs/scenes")
        .join(format!("{}.ron", case.scene));
    Ok(epigraph_scene::load(&path)?)
}

/// Every position of `case`: four frames each (variant and brute force, at t and t + MOTION).
pub fn run_case(gpu: &Gpu, case: &Case, settings: &Settings) -> Result<CaseRun, FrameError> {
    let base = base_scene(case, settings)?;
    let aspect = f64::from(settings.size[0]) / f64::from(settings.size[1]);
    let reference = settings.variant.reference();
    let mut rows = Vec::new();
    let mut worst: Option<(f64, WorstFrame)> = None;
    for (i, t) in positions(settings.positions).into_iter().enumerate() {
        let here = case.scene_at(&base, t, aspect).map_err(FrameError::View)?;
        let moved = case
            .scene_at(&base, t + MOTION, aspect)
            .map_err(FrameError::View)?;
        let (v0, v1) = render_pair(gpu, &here, &moved, settings.variant, settings)?;
        let b0 = render(gpu, &here, reference, settings)?;
        let b1 = render(gpu, &moved, reference, settings)?;
        let (disc0, disc1) = (
            sun_disc_pixels(&here, settings.size),
            sun_disc_pixels(&moved, settings.size),
        );
        let row = Row {
            case: case.name,
            item: case.item,
            scene: case.scene,
            position: i,
            t,
            figures: frame_figures(
                &v0.radiance,
                &v0.inscatter,
                &b0.inscatter,
                &b0.radiance,
                &disc0,
            ),
            moved: frame_figures(
                &v1.radiance,
                &v1.inscatter,
                &b1.inscatter,
                &b1.radiance,
                &disc1,
            ),
            temporal: temporal_ratio(
                [&v0.inscatter, &v1.inscatter],
                [&b0.inscatter, &b1.inscatter],
                &b0.radiance,
                &skip_either(&disc0, &disc1),
            ),
            bounds: for_case(case, settings.bounds),
        };
        let severity = row.severity();
        if worst.as_ref().is_none_or(|(s, _)| severity > *s) {
            // The frame after the move where it is the further from brute force (a lagging
            // history shows there).
            let (variant, reference) = if row.moved.error > row.figures.error {
                (v1.radiance, b1.radiance)
            } else {
                (v0.radiance, b0.radiance)
            };
            let frame = WorstFrame {
                position: i,
                variant,
                reference,
            };
            worst = Some((severity, frame));
        }
        rows.push(row);
    }
    Ok(CaseRun {
        rows,
        worst: worst.map(|(_, w)| w),
    })
}

/// Every case the variant runs ([`cases_for`](super::cases_for): [`CASES`](super::CASES),
/// then the outdoor ones for epipolar sampling and brute force) in order, `each` called with
/// a case and its run (to keep its worst frames); the rows of all of them, or the first
/// error, named by its case.
pub fn run_all(
    gpu: &Gpu,
    settings: &Settings,
    each: impl FnMut(&Case, &CaseRun) -> Result<(), String>,
) -> Result<Vec<Row>, String> {
    run_cases(gpu, settings, super::cases_for(settings.variant), each)
}

/// [`run_all`] over `cases` alone.
pub fn run_cases<'a>(
    gpu: &Gpu,
    settings: &Settings,
    cases: impl IntoIterator<Item = &'a Case>,
    mut each: impl FnMut(&Case, &CaseRun) -> Result<(), String>,
) -> Result<Vec<Row>, String> {
    let mut rows = Vec::new();
    for case in cases {
        let run = run_case(gpu, case, settings).map_err(|e| format!("{}: {e}", case.name))?;
        each(case, &run)?;
        rows.extend(run.rows);
    }
    Ok(rows)
}
