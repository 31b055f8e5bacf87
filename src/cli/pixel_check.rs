//! Every rendered frame is checked before its images are written: a NaN, infinite or unfilled
//! pixel in the final image or the scattering result is an error that names the image, the
//! counts and the first pass (in frame order) whose written texture holds a non-finite value.

use epigraph_frame::FrameDriver;
use epigraph_graph::plan::ResourceDesc;
use epigraph_resources::Readback;

/// Pixels of layer 0 with a NaN or infinite channel, and pixels no pass wrote (alpha is not
/// the 1 every writer stores; fresh textures hold 0).
pub fn bad_pixels(image: &Readback) -> (usize, usize) {
    let c = image.channels as usize;
    let n = image.width as usize * image.height as usize;
    let texels = image.data.chunks_exact(c.max(1)).take(n);
    let (mut non_finite, mut unfilled) = (0, 0);
    for t in texels {
        non_finite += usize::from(t.iter().any(|v| !v.is_finite()));
        unfilled += usize::from(c == 4 && (t[3] - 1.0).abs() > 1e-3);
    }
    (non_finite, unfilled)
}

/// An error naming `what` (`name`) and its counts unless every pixel is finite and filled.
pub fn check_image(what: &str, name: &str, image: &Readback) -> Result<(), String> {
    match bad_pixels(image) {
        (0, 0) => Ok(()),
        (non_finite, unfilled) => Err(format!(
            "{what} `{name}`: {non_finite} of {} pixels NaN or infinite, {unfilled} unfilled",
            image.width as usize * image.height as usize
        )),
    }
}

/// Checks the last frame's final image and scattering result; the error names the first
/// pass that wrote a non-finite value where one can still be read.
pub fn check_frame(driver: &FrameDriver) -> Result<(), String> {
    let scattered = driver.scattered();
    let radiance = driver.radiance().map_err(|e| e.to_string())?;
    let result = check_image("scattering result", scattered, &radiance).and_then(|()| {
        let image = driver.final_image().map_err(|e| e.to_string())?;
        check_image("final image", "back_buffer", &image)
    });
    result.map_err(|message| match first_non_finite(driver) {
        Some((pass, texture)) => format!(
            "{message}; the first pass whose written texture (of those not since overwritten) \
             holds one: `{pass}` (`{texture}`)"
        ),
        None => message,
    })
}

/// The first pass in frame order with a written texture holding a NaN or infinity, and that
/// texture; textures a later slot resident overwrote are passed over.
fn first_non_finite(driver: &FrameDriver) -> Option<(String, String)> {
    let plan = driver.plan();
    plan.passes.iter().find_map(|pass| {
        pass.uses
            .iter()
            .filter(|u| u.access.writes())
            .map(|u| &plan.resources[u.resource.0 as usize])
            .filter(|r| matches!(r.desc, ResourceDesc::Texture(_)))
            .find(|r| {
                driver
                    .read(&r.name)
                    .is_ok_and(|t| t.data.iter().any(|v| !v.is_finite()))
            })
            .map(|r| (pass.name.clone(), r.name.clone()))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_non_finite_and_unfilled_pixels_of_layer_zero() {
        let image = Readback {
            width: 3,
            height: 1,
            layers: 2,
            channels: 4,
            data: [
                [1.0, 2.0, 3.0, 1.0],
                [f32::NAN, 0.0, 0.0, 1.0],
                [0.0, 0.0, 0.0, 0.0],
                [f32::INFINITY, 0.0, 0.0, 0.0],
            ]
            .concat(),
        };
        assert_eq!(bad_pixels(&image), (1, 1));
        assert_eq!(
            check_image("scattering result", "s", &image).unwrap_err(),
            "scattering result `s`: 1 of 3 pixels NaN or infinite, 1 unfilled"
        );
    }
}
