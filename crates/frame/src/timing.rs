//! Medians over several frames' GPU timestamps and wall clock, per pass and per frame.

use epigraph_resources::{FrameStats, PassStats};

/// One pass's median GPU time over the frames, `None` where it was not timed.
#[derive(Debug, Clone, PartialEq)]
pub struct PassMedian {
    /// Pass name.
    pub name: String,
    /// Median GPU milliseconds.
    pub gpu_ms: Option<f64>,
    /// Median CPU record microseconds.
    pub cpu_record_us: f64,
    /// Median wall-clock milliseconds of the pass run alone, `None` where frames were not
    /// run isolated.
    pub wall_ms: Option<f64>,
}

/// The median of `values` (mean of the middle two for an even count); `None` when empty.
pub fn median(values: &[f64]) -> Option<f64> {
    let mut v: Vec<f64> = values.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    match n {
        0 => None,
        _ if n % 2 == 1 => Some(v[n / 2]),
        _ => Some(0.5 * (v[n / 2 - 1] + v[n / 2])),
    }
}

/// Per-pass medians, in the first frame's pass order.
pub fn pass_medians(frames: &[FrameStats]) -> Vec<PassMedian> {
    let Some(first) = frames.first() else {
        return Vec::new();
    };
    first
        .passes
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let of_pass = |value: fn(&PassStats) -> Option<f64>| {
                let values: Vec<f64> = frames
                    .iter()
                    .filter_map(|f| f.passes.get(i).and_then(value))
                    .collect();
                median(&values)
            };
            PassMedian {
                name: p.name.clone(),
                gpu_ms: of_pass(|q| q.gpu.map(|g| g.ms())),
                cpu_record_us: of_pass(|q| Some(q.cpu_record_us)).unwrap_or(0.0),
                wall_ms: of_pass(|q| q.wall_ms),
            }
        })
        .collect()
}

/// Median over frames of the summed per-pass GPU time; `None` without timestamps.
pub fn frame_median_ms(frames: &[FrameStats]) -> Option<f64> {
    let totals: Vec<f64> = frames.iter().filter_map(FrameStats::gpu_ms).collect();
    median(&totals)
}

/// Median over frames of the frame's wall clock (submit to completion); `None` without frames.
pub fn frame_wall_median_ms(frames: &[FrameStats]) -> Option<f64> {
    let walls: Vec<f64> = frames.iter().map(|f| f.wall_ms).collect();
    median(&walls)
}

#[cfg(test)]
mod tests {
    use super::*;
    use epigraph_resources::GpuSpan;

    fn frame(ms: &[f64]) -> FrameStats {
        FrameStats {
            passes: ms
                .iter()
                .enumerate()
                .map(|(i, &m)| PassStats {
                    name: format!("p{i}"),
                    gpu: Some(GpuSpan {
                        begin_ns: 0.0,
                        end_ns: m * 1e6,
                    }),
                    cpu_record_us: 1.0,
                    wall_ms: None,
                })
                .collect(),
            cpu_record_us: 2.0,
            timestamps: true,
            wall_ms: 10.0 * ms.iter().sum::<f64>(),
        }
    }

    /// A frame run isolated: per-pass wall times, no GPU spans, the frame's wall their sum.
    fn isolated(walls: &[f64]) -> FrameStats {
        let mut f = frame(walls);
        for (p, &w) in f.passes.iter_mut().zip(walls) {
            p.gpu = None;
            p.wall_ms = Some(w);
        }
        f.timestamps = false;
        f.wall_ms = walls.iter().sum();
        f
    }

    #[test]
    fn medians_per_pass_and_per_frame() {
        let frames = [frame(&[1.0, 4.0]), frame(&[3.0, 2.0]), frame(&[2.0, 9.0])];
        let m = pass_medians(&frames);
        assert_eq!(m[0].gpu_ms, Some(2.0));
        assert_eq!(m[1].gpu_ms, Some(4.0));
        assert_eq!((m[0].wall_ms, m[1].wall_ms), (None, None));
        // Frame totals 5, 5, 11.
        assert_eq!(frame_median_ms(&frames), Some(5.0));
        assert_eq!(frame_wall_median_ms(&frames), Some(50.0));
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), Some(2.5));
        assert_eq!(median(&[]), None);
    }

    #[test]
    fn wall_medians_of_isolated_frames() {
        let frames = [isolated(&[1.0, 4.0]), isolated(&[3.0, 2.0])];
        let m = pass_medians(&frames);
        assert_eq!((m[0].wall_ms, m[1].wall_ms), (Some(2.0), Some(3.0)));
        assert_eq!((m[0].gpu_ms, m[1].gpu_ms), (None, None));
        assert_eq!(frame_median_ms(&frames), None);
        // Totals 5 and 5; with two frames the median is the mean, so the passes' medians
        // add up to the frame's.
        assert_eq!(frame_wall_median_ms(&frames), Some(5.0));
        assert_eq!(frame_wall_median_ms(&[]), None);
    }
}
