//! Parameter values: overrides by name (API, profiles, `--set`), and the resolution of every
//! parameter of a graph from its default expression, with cycle detection.

use crate::error::{Errors, GraphError};
use crate::expr::{Ast, ExprError};
use crate::flat::{ExprAt, GraphDesc};
use crate::plan::Location;
use crate::ranges::{check_overrides, check_ranges};
use crate::source::{load_ron, PathSeg};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One override and where it came from.
#[derive(Debug, Clone, PartialEq)]
struct Override {
    value: f64,
    origin: Location,
    /// From a profile: skipped, not an error, for a graph that lacks the parameter.
    lenient: bool,
}

/// Parameter overrides by name; they win over every default of the graph.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ParamSet {
    values: BTreeMap<String, Override>,
}

/// The profile file: named sets of parameter values.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ProfileFile {
    version: u32,
    profiles: BTreeMap<String, BTreeMap<String, f64>>,
}

impl ParamSet {
    /// Adds (or replaces) an override given in code.
    pub fn with(mut self, name: &str, value: f64) -> Self {
        let origin = Location {
            file: PathBuf::from("<override>"),
            line: 1,
            column: 1,
        };
        self.set(name, value, origin);
        self
    }

    /// Adds (or replaces) an override that came from `origin`.
    pub fn set(&mut self, name: &str, value: f64, origin: Location) {
        let o = Override {
            value,
            origin,
            lenient: false,
        };
        self.values.insert(name.to_owned(), o);
    }

    /// The override of `name`, if any.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.values.get(name).map(|o| o.value)
    }

    /// Where the override of `name` came from (`--set`, a profile, code), if there is one.
    pub fn origin(&self, name: &str) -> Option<&Location> {
        self.values.get(name).map(|o| &o.origin)
    }

    /// Every override, by name.
    pub fn iter(&self) -> impl Iterator<Item = (&str, f64)> {
        self.values.iter().map(|(k, o)| (k.as_str(), o.value))
    }

    /// This set with every override of `other` added on top.
    pub fn merged(mut self, other: &ParamSet) -> Self {
        for (name, o) in &other.values {
            self.values.insert(name.clone(), o.clone());
        }
        self
    }

    /// Every override of this set outside the range `desc` declares for it, as an error at
    /// the override (`--set`, a profile's entry, a script's step). The compiler checks the
    /// values that win; a host that lays its own overrides over these (a variant's switches)
    /// checks them with this, so that a value it replaces is still refused, not dropped.
    /// Parameters the graph does not declare are skipped (the compiler reports those).
    pub fn check_ranges(&self, desc: &GraphDesc) -> Result<(), Errors> {
        check_overrides(
            desc,
            self.values
                .iter()
                .map(|(name, o)| (name.as_str(), o.value, &o.origin)),
        )
    }

    /// The overrides of profile `name` in a profile file (`graphs/profiles.ron`). A graph
    /// that lacks one of its parameters skips it (one profile file serves several graphs).
    pub fn profile(path: &Path, name: &str) -> Result<ParamSet, Errors> {
        let (file, map) = load_ron::<ProfileFile>(path)?;
        let at = |segs: &[PathSeg]| {
            let (line, column) = map.locate_nearest(segs);
            Location {
                file: path.to_path_buf(),
                line,
                column,
            }
        };
        if file.version != crate::schema::SCHEMA_VERSION {
            return Err(GraphError::at(
                &at(&[PathSeg::field("version")]),
                format!(
                    "unsupported profile file version {} (expected {})",
                    file.version,
                    crate::schema::SCHEMA_VERSION
                ),
            )
            .into());
        }
        let Some(values) = file.profiles.get(name) else {
            let known: Vec<&str> = file.profiles.keys().map(String::as_str).collect();
            return Err(GraphError::at(
                &at(&[PathSeg::field("profiles")]),
                format!(
                    "no profile `{name}` (expected one of: {})",
                    known.join(", ")
                ),
            )
            .into());
        };
        let mut set = ParamSet::default();
        for (param, value) in values {
            let segs = [
                PathSeg::field("profiles"),
                PathSeg::key(name),
                PathSeg::key(param),
            ];
            let o = Override {
                value: *value,
                origin: at(&segs),
                lenient: true,
            };
            set.values.insert(param.clone(), o);
        }
        Ok(set)
    }

    /// The profile names of a profile file, sorted.
    pub fn profile_names(path: &Path) -> Result<Vec<String>, Errors> {
        let (file, _) = load_ron::<ProfileFile>(path)?;
        Ok(file.profiles.into_keys().collect())
    }

    /// Adds a `name=value` override from the command line; the value is a constant
    /// expression (`1024`, `2*512`).
    pub fn parse_set(&mut self, arg: &str) -> Result<(), GraphError> {
        let origin = |column: usize| Location {
            file: PathBuf::from("--set"),
            line: 1,
            column: u32::try_from(column + 1).unwrap_or(u32::MAX),
        };
        let Some((name, text)) = arg.split_once('=') else {
            return Err(GraphError::at(
                &origin(0),
                format!("`{arg}`: expected name=value"),
            ));
        };
        let name = name.trim();
        if name.is_empty() {
            return Err(GraphError::at(
                &origin(0),
                format!("`{arg}`: the parameter name is empty"),
            ));
        }
        let value_start = name.chars().count() + 1;
        let value = Ast::parse(text)
            .and_then(|ast| {
                ast.eval(&mut |param, offset| {
                    Err(ExprError {
                        offset,
                        message: format!("`{param}`: a --set value must be a constant"),
                    })
                })
            })
            .map_err(|e| GraphError::at(&origin(value_start + e.offset), e.message))?;
        self.set(name, value, origin(0));
        Ok(())
    }
}

/// Evaluates every parameter of `desc` with `set` on top; reports unknown overrides,
/// expression errors and cycles.
pub(crate) fn resolve(desc: &GraphDesc, set: &ParamSet) -> Result<BTreeMap<String, f64>, Errors> {
    let mut errors = Errors::default();
    for (name, o) in &set.values {
        if !desc.params.contains_key(name) && !o.lenient {
            let known: Vec<&str> = desc.params.keys().map(String::as_str).collect();
            errors.push(GraphError::at(
                &o.origin,
                format!(
                    "unknown parameter `{name}` (the graph declares: {})",
                    known.join(", ")
                ),
            ));
        }
    }
    let mut resolver = Resolver {
        desc,
        set,
        values: BTreeMap::new(),
        stack: Vec::new(),
        errors: Errors::default(),
    };
    for name in desc.params.keys() {
        resolver.value(name);
    }
    errors.0.extend(resolver.errors.0);
    let values: BTreeMap<String, f64> = resolver
        .values
        .into_iter()
        .filter_map(|(k, v)| v.map(|v| (k, v)))
        .collect();
    let origin = |name: &str| set.values.get(name).map(|o| o.origin.clone());
    if let Err(e) = check_ranges(desc, &values, origin) {
        errors.0.extend(e.0);
    }
    errors.into_result(values)
}

struct Resolver<'a> {
    desc: &'a GraphDesc,
    set: &'a ParamSet,
    /// `None` once a parameter failed, so that it is reported once.
    values: BTreeMap<String, Option<f64>>,
    stack: Vec<String>,
    errors: Errors,
}

impl Resolver<'_> {
    fn value(&mut self, name: &str) -> Option<f64> {
        if let Some(v) = self.values.get(name) {
            return *v;
        }
        if let Some(v) = self.set.get(name) {
            self.values.insert(name.to_owned(), Some(v));
            return Some(v);
        }
        let def = &self.desc.params[name];
        self.stack.push(name.to_owned());
        let v = self.eval(&def.value);
        self.stack.pop();
        // A cycle reported deeper may already have settled this one.
        if let Some(settled) = self.values.get(name) {
            return *settled;
        }
        self.values.insert(name.to_owned(), v);
        v
    }

    fn eval(&mut self, e: &ExprAt) -> Option<f64> {
        let ast = match Ast::parse(&e.text) {
            Ok(ast) => ast,
            Err(err) => {
                self.errors
                    .push(GraphError::at(&e.location_at(err.offset), err.message));
                return None;
            }
        };
        let mut failed = false;
        let result = ast.eval(&mut |param, offset| {
            if let Some(start) = self.stack.iter().position(|p| p == param) {
                let mut chain = self.stack[start..].to_vec();
                chain.push(param.to_owned());
                let message = format!("parameter cycle: {}", chain.join(" -> "));
                self.errors
                    .push(GraphError::at(&e.location_at(offset), message));
                for p in &self.stack[start..] {
                    self.values.insert(p.clone(), None);
                }
                failed = true;
                return Ok(f64::NAN);
            }
            if !self.desc.params.contains_key(param) {
                self.errors.push(GraphError::at(
                    &e.location_at(offset),
                    unknown_parameter(param),
                ));
                failed = true;
                return Ok(f64::NAN);
            }
            match self.value(param) {
                Some(v) => Ok(v),
                None => {
                    failed = true;
                    Ok(f64::NAN)
                }
            }
        });
        match result {
            Ok(v) if !failed => Some(v),
            Ok(_) => None,
            Err(err) => {
                self.errors
                    .push(GraphError::at(&e.location_at(err.offset), err.message));
                None
            }
        }
    }
}

/// Evaluates an expression over resolved parameters.
pub(crate) fn eval(e: &ExprAt, params: &BTreeMap<String, f64>) -> Result<f64, GraphError> {
    let ast = Ast::parse(&e.text)
        .map_err(|err| GraphError::at(&e.location_at(err.offset), err.message))?;
    ast.eval(&mut |name, offset| {
        params.get(name).copied().ok_or(ExprError {
            offset,
            message: unknown_parameter(name),
        })
    })
    .map_err(|err| GraphError::at(&e.location_at(err.offset), err.message))
}

/// The error of a name no parameter has; a `/` between names joins them into one (as local
/// parameters are named), which a division without spaces may not mean.
fn unknown_parameter(name: &str) -> String {
    if name.contains('/') {
        format!(
            "unknown parameter `{name}` (a `/` between two names makes one name, as a repeated \
             subgraph's local parameters are named; write ` / ` to divide)"
        )
    } else {
        format!("unknown parameter `{name}`")
    }
}
