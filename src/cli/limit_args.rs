//! `--limits` and `--budget`: plan against another device's limits, and cap what a plan may
//! allocate.

use clap::Args;
use epigraph_graph::plan::Location;
use epigraph_graph::{Errors, GraphError, Limits, LIMIT_SETS};
use std::path::{Path, PathBuf};

/// Limits the plan must fit besides the device's.
#[derive(Args, Debug, Clone, Default)]
pub struct LimitArgs {
    /// Device limits to plan against: `default` (wgpu's defaults, which WebGPU guarantees),
    /// `downlevel`, `webgl2`, or a RON limits file (`(base: "downlevel",
    /// max_texture_dimension_2d: 4096)`); with a device the plan must fit both.
    #[arg(long, value_name = "SET|FILE")]
    pub limits: Option<String>,
    /// Most bytes the plan may allocate in all: a whole number of bytes, or with KiB, MiB or
    /// GiB (e.g. 64MiB, 1.5GiB).
    #[arg(long, value_name = "SIZE")]
    pub budget: Option<String>,
}

impl LimitArgs {
    /// The limits asked for, `None` when neither option is given.
    pub fn limits(&self) -> Result<Option<Limits>, Errors> {
        let mut limits = match self.limits.as_deref() {
            None => None,
            Some(name) => Some(match Limits::named(name) {
                Some(l) => l,
                None if Path::new(name).extension().is_some_and(|e| e == "ron") => {
                    Limits::load(Path::new(name))?
                }
                None => {
                    return Err(flag_error(
                        "--limits",
                        format!(
                            "`{name}`: expected one of {} or a .ron limits file",
                            LIMIT_SETS.join(", ")
                        ),
                    ))
                }
            }),
        };
        if let Some(text) = &self.budget {
            let bytes = parse_bytes(text).ok_or_else(|| {
                flag_error(
                    "--budget",
                    format!("`{text}`: expected bytes, e.g. 1048576, 64MiB or 1.5GiB"),
                )
            })?;
            limits = Some(limits.unwrap_or_default().with_budget(bytes));
        }
        Ok(limits)
    }
}

fn flag_error(flag: &str, message: String) -> Errors {
    let at = Location {
        file: PathBuf::from(flag),
        line: 1,
        column: 1,
    };
    GraphError::at(&at, message).into()
}

/// Bytes from `1048576`, `64MiB`, `1.5GiB` or `512KiB`; `None` for anything else, zero,
/// or more than u64 holds.
fn parse_bytes(text: &str) -> Option<u64> {
    let text = text.trim();
    let (number, unit) = [
        ("GiB", 1u64 << 30),
        ("MiB", 1 << 20),
        ("KiB", 1 << 10),
        ("B", 1),
    ]
    .iter()
    .find_map(|(suffix, unit)| text.strip_suffix(suffix).map(|n| (n.trim(), *unit)))
    .unwrap_or((text, 1));
    let value: f64 = number.parse().ok()?;
    let bytes = value * unit as f64;
    (value.is_finite() && bytes >= 1.0 && bytes < u64::MAX as f64).then(|| bytes.round() as u64)
}

#[cfg(test)]
mod tests {
    use super::parse_bytes;

    #[test]
    fn sizes_parse_with_and_without_units() {
        assert_eq!(parse_bytes("1048576"), Some(1 << 20));
        assert_eq!(parse_bytes("64MiB"), Some(64 << 20));
        assert_eq!(parse_bytes("1.5GiB"), Some(3 << 29));
        assert_eq!(parse_bytes("512 KiB"), Some(512 << 10));
        assert_eq!(parse_bytes("0"), None);
        assert_eq!(parse_bytes("-5MiB"), None);
        assert_eq!(parse_bytes("NaN"), None);
        assert_eq!(parse_bytes("1e30GiB"), None);
        assert_eq!(parse_bytes("lots"), None);
    }
}
