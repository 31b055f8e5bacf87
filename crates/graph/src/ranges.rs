//! Parameter values against the ranges the graph declares for them.

use crate::error::{Errors, GraphError};
use crate::flat::{At, GraphDesc};
use crate::plan::Location;
use crate::schema::RangeDecl;
use std::collections::BTreeMap;

/// Every resolved value outside its declared range, at the override that set it (`from`
/// gives it) or else at its default; a range of an undeclared parameter is an error too.
pub(crate) fn check_ranges(
    desc: &GraphDesc,
    values: &BTreeMap<String, f64>,
    from: impl Fn(&str) -> Option<Location>,
) -> Result<(), Errors> {
    let mut errors = Errors::default();
    for (name, range) in &desc.ranges {
        let Some(def) = desc.params.get(name) else {
            errors.push(GraphError::at(
                &range.location,
                format!("range of unknown parameter `{name}` (declare it in `params`)"),
            ));
            continue;
        };
        let Some(&v) = values.get(name) else {
            continue;
        };
        let (at, source) = match from(name) {
            Some(at) => (at, "set"),
            None => (def.value.location.clone(), "its default"),
        };
        if let Some(e) = out_of_range(name, v, range, &at, source) {
            errors.push(e);
        }
    }
    errors.into_result(())
}

/// Every override outside the range `desc` declares for it, at the override: what a host
/// checks of overrides another set of its own replaces before the compiler sees them.
pub(crate) fn check_overrides<'a>(
    desc: &GraphDesc,
    overrides: impl Iterator<Item = (&'a str, f64, &'a Location)>,
) -> Result<(), Errors> {
    let mut errors = Errors::default();
    for (name, v, at) in overrides {
        let Some(range) = desc.ranges.get(name) else {
            continue;
        };
        if let Some(e) = out_of_range(name, v, range, at, "set") {
            errors.push(e);
        }
    }
    errors.into_result(())
}

/// The error for `name` at `v` (from `source`, written at `at`) where `range` excludes it.
fn out_of_range(
    name: &str,
    v: f64,
    range: &At<RangeDecl>,
    at: &Location,
    source: &str,
) -> Option<GraphError> {
    if within(&range.value, v) {
        return None;
    }
    Some(GraphError::at(
        at,
        format!(
            "parameter `{name}` is {v} ({source}): expected {} (its range, declared at {})",
            describe(&range.value),
            range.location
        ),
    ))
}

fn within(r: &RangeDecl, v: f64) -> bool {
    !v.is_nan()
        && r.min.is_none_or(|m| v >= m)
        && r.max.is_none_or(|m| v <= m)
        && (!r.integer || v.fract() == 0.0)
}

/// `a whole number from 0 to 1`, `at least 0`, `any number`.
fn describe(r: &RangeDecl) -> String {
    let bounds = match (r.min, r.max) {
        (Some(a), Some(b)) => format!("from {a} to {b}"),
        (Some(a), None) => format!("at least {a}"),
        (None, Some(b)) => format!("at most {b}"),
        (None, None) => String::new(),
    };
    match (r.integer, bounds.is_empty()) {
        (true, true) => "a whole number".to_owned(),
        (true, false) => format!("a whole number {bounds}"),
        (false, true) => "a number".to_owned(),
        (false, false) => bounds,
    }
}
