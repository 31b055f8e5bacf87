//! Medians over several frames' GPU timestamps, per pass and per frame.

use epigraph_resources::FrameStats;

/// One pass's median GPU time over the frames, `None` where it was not timed.
#[derive(Debug, Clone, PartialEq)]
pub struct PassMedian {
    /// Pass name.
    pub name: String,
    /// Median GPU milliseconds.
    pub gpu_ms: Option<f64>,
    /// Median CPU record microseconds.
    pub cpu_record_us: f64,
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
            let gpu: Vec<f64> = frames
                .iter()
                .filter_map(|f| f.passes.get(i).and_then(|q| q.gpu).map(|g| g.ms()))
                .collect();
            let cpu: Vec<f64> = frames
                .iter()
                .filter_map(|f| f.passes.get(i).map(|q| q.cpu_record_us))
                .collect();
            PassMedian {
                name: p.name.clone(),
                gpu_ms: median(&gpu),
                cpu_record_us: median(&cpu).unwrap_or(0.0),
            }
        })
        .collect()
}

/// Median over frames of the summed per-pass GPU time; `None` without timestamps.
pub fn frame_median_ms(frames: &[FrameStats]) -> Option<f64> {
    let totals: Vec<f64> = frames.iter().filter_map(FrameStats::gpu_ms).collect();
    median(&totals)
}

#[cfg(test)]
mod tests {
    use super::*;
    use epigraph_resources::{GpuSpan, PassStats};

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
                })
                .collect(),
            cpu_record_us: 2.0,
            timestamps: true,
        }
    }

    #[test]
    fn medians_per_pass_and_per_frame() {
        let frames = [frame(&[1.0, 4.0]), frame(&[3.0, 2.0]), frame(&[2.0, 9.0])];
        let m = pass_medians(&frames);
        assert_eq!(m[0].gpu_ms, Some(2.0));
        assert_eq!(m[1].gpu_ms, Some(4.0));
        // Frame totals 5, 5, 11.
        assert_eq!(frame_median_ms(&frames), Some(5.0));
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), Some(2.5));
        assert_eq!(median(&[]), None);
    }
}
