//! The stability report: one row per case and sweep position, as CSV and as a summary table.

use super::bounds::Bounds;
use super::figures::FrameFigures;
use std::fmt::Write;

/// One case at one sweep position.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Case name.
    pub case: &'static str,
    /// Item of docs/technique.md section 7.
    pub item: u32,
    /// Scene file stem.
    pub scene: &'static str,
    /// Index of the sweep position.
    pub position: usize,
    /// Sweep parameter in [0, 1].
    pub t: f64,
    /// Figures of the frame at `t`.
    pub figures: FrameFigures,
    /// Figures of the frame at `t + MOTION` against the brute force there: for a temporally
    /// reprojected variant the first frame after the move, so its error bounds the lag of the
    /// history.
    pub moved: FrameFigures,
    /// Variant change over brute-force change from `t` to `t + MOTION`.
    pub temporal: f64,
    /// The bounds it is held to.
    pub bounds: Bounds,
}

impl Row {
    /// No NaN/Inf, no unfilled pixel in either frame, both frames' errors and the temporal
    /// ratio within their bounds.
    pub fn pass(&self) -> bool {
        self.non_finite() == 0
            && self.unfilled() == 0
            && self.figures.error <= self.bounds.error
            && self.moved.error <= self.bounds.error
            && self.temporal <= self.bounds.temporal
    }

    /// NaN/Inf pixels of both frames.
    pub fn non_finite(&self) -> usize {
        self.figures.non_finite + self.moved.non_finite
    }

    /// Unfilled pixels of both frames.
    pub fn unfilled(&self) -> usize {
        self.figures.unfilled + self.moved.unfilled
    }

    /// How close to failing: the larger of the two figures over its bound (infinite for a
    /// NaN, Inf or unfilled pixel).
    pub fn severity(&self) -> f64 {
        let error = self.figures.error.max(self.moved.error);
        let broken = self.non_finite() > 0 || self.unfilled() > 0;
        if broken
            || self.figures.error.is_nan()
            || self.moved.error.is_nan()
            || self.temporal.is_nan()
        {
            return f64::INFINITY;
        }
        (error / self.bounds.error).max(self.temporal / self.bounds.temporal)
    }
}

/// The CSV header.
pub const CSV_HEADER: &str =
    "case,item,scene,position,t,non_finite,unfilled,scale,error,moved_error,error_bound,temporal,temporal_bound,pass";

/// The rows as CSV with [`CSV_HEADER`].
pub fn csv(rows: &[Row]) -> String {
    let mut out = format!("{CSV_HEADER}\n");
    for r in rows {
        out.push_str(&csv_line(r));
        out.push('\n');
    }
    out
}

/// The CSV lines (no header) of the rows that fail their bounds.
pub fn failing(rows: &[Row]) -> Vec<String> {
    rows.iter().filter(|r| !r.pass()).map(csv_line).collect()
}

fn csv_line(r: &Row) -> String {
    let f = &r.figures;
    format!(
        "{},{},{},{},{:.4},{},{},{:.4e},{:.6},{:.6},{},{:.4},{},{}",
        r.case,
        r.item,
        r.scene,
        r.position,
        r.t,
        r.non_finite(),
        r.unfilled(),
        f.scale,
        f.error,
        r.moved.error,
        r.bounds.error,
        r.temporal,
        r.bounds.temporal,
        r.pass()
    )
}

/// The row of `case` nearest to failing.
pub fn worst<'a>(rows: &'a [Row], case: &str) -> Option<&'a Row> {
    rows.iter()
        .filter(|r| r.case == case)
        .max_by(|a, b| a.severity().total_cmp(&b.severity()))
}

/// One line per case: positions, worst error at t and after the move, worst temporal ratio,
/// pass.
pub fn summary(rows: &[Row]) -> String {
    let mut cases: Vec<&str> = Vec::new();
    for r in rows {
        if !cases.contains(&r.case) {
            cases.push(r.case);
        }
    }
    // The case column as wide as the longest name (the outdoor ones pass 30 characters).
    let width = cases.iter().map(|c| c.len()).max().unwrap_or(0).max(30);
    let mut out = format!(
        "{:<width$} {:>4} {:>9} {:>10} {:>10} {:>9} {:>8} {:>9}  pass\n",
        "case", "item", "positions", "max error", "max moved", "bound", "max temp", "bound"
    );
    for case in cases {
        let of: Vec<&Row> = rows.iter().filter(|r| r.case == case).collect();
        let error = of.iter().map(|r| r.figures.error).fold(0.0, f64::max);
        let moved = of.iter().map(|r| r.moved.error).fold(0.0, f64::max);
        let temporal = of.iter().map(|r| r.temporal).fold(0.0, f64::max);
        let _ = writeln!(
            out,
            "{:<width$} {:>4} {:>9} {:>10.4} {:>10.4} {:>9} {:>8.3} {:>9}  {}",
            case,
            of[0].item,
            of.len(),
            error,
            moved,
            of[0].bounds.error,
            temporal,
            of[0].bounds.temporal,
            of.iter().all(|r| r.pass())
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(position: usize, error: f64, temporal: f64, unfilled: usize) -> Row {
        Row {
            case: "c",
            item: 1,
            scene: "s",
            position,
            t: position as f64 * 0.5,
            figures: FrameFigures {
                non_finite: 0,
                unfilled,
                error,
                scale: 1.0,
            },
            moved: FrameFigures {
                non_finite: 0,
                unfilled: 0,
                error: error / 2.0,
                scale: 1.0,
            },
            temporal,
            bounds: Bounds {
                error: 0.1,
                temporal: 2.0,
            },
        }
    }

    #[test]
    fn pass_needs_every_figure_within_bounds() {
        assert!(row(0, 0.1, 2.0, 0).pass());
        assert!(!row(0, 0.11, 1.0, 0).pass());
        assert!(!row(0, 0.01, 2.1, 0).pass());
        assert!(!row(0, 0.01, 1.0, 1).pass());
        // The frame after the move is held to the same error bound, and its pixels count.
        let mut lagging = row(0, 0.01, 1.0, 0);
        lagging.moved.error = 0.11;
        assert!(!lagging.pass());
        let mut broken = row(0, 0.01, 1.0, 0);
        broken.moved.non_finite = 1;
        assert!(!broken.pass());
        assert_eq!(broken.severity(), f64::INFINITY);
    }

    #[test]
    fn csv_has_one_line_per_row_with_the_pass_column() {
        let rows = [row(0, 0.05, 1.0, 0), row(1, 0.2, 1.0, 0)];
        let text = csv(&rows);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 3);
        assert_eq!(
            lines[1],
            "c,1,s,0,0.0000,0,0,1.0000e0,0.050000,0.025000,0.1,1.0000,2,true"
        );
        assert!(lines[2].ends_with(",false"), "{}", lines[2]);
        // The failing row alone, as its CSV line.
        assert_eq!(failing(&rows), [lines[2]]);
    }

    #[test]
    fn worst_row_is_the_one_nearest_to_failing() {
        // 0.05 / 0.1 = 0.5 < 1.8 / 2 = 0.9; an unfilled pixel beats both.
        let rows = [
            row(0, 0.05, 1.0, 0),
            row(1, 0.01, 1.8, 0),
            row(2, 0.0, 0.0, 3),
        ];
        assert_eq!(worst(&rows[..2], "c").map(|r| r.position), Some(1));
        assert_eq!(worst(&rows, "c").map(|r| r.position), Some(2));
        assert!(summary(&rows).lines().nth(1).unwrap().ends_with("false"));
    }
}
